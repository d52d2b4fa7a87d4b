#pragma once
// Building a scene from a validated case: the fluid parameters, the particles of walls,
// bodies and fluid blocks, and the body models with their shared world. Only what the
// case declares is built (docs/architecture.md); `isphbs check` prints describe().
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "bodies/joint.h"
#include "bodies/mooring.h"
#include "coupling/body_model.h"
#include "coupling/case_reader.h"
#include "fluid/fluid_parameters.h"
#include "coupling/wave_maker.h"
#include "fluid/particles.h"
#include "fluid/relaxation_zone.h"

namespace isphbs {

struct SceneBody {
  std::string name;
  std::unique_ptr<BodyModel> model;
  std::vector<Vec2> outline;  ///< body frame, counter-clockwise
  BodyKinematics initial;
};

struct Scene {
  FluidParameters fluid;
  ParticleSet particles;
  std::unique_ptr<BodyWorld> world;  ///< null when the case has no bodies
  std::vector<SceneBody> bodies;     ///< index = the particles' `body` field
  /// In case order; each registers its forces and its state with `world`, so that
  /// BulletWorld::save()/restore() (coupling sub-iterations) carry them. Declared after
  /// the bodies and the world: destroyed before them.
  std::vector<std::unique_ptr<Mooring>> moorings;
  std::vector<std::unique_ptr<Joint>> joints;
  /// A piston or flap `waves.maker`, whose wall particles the run moves every step.
  std::unique_ptr<PaddleWall> paddle;
  /// The relaxation maker and absorbers, applied to the fluid after every completed step.
  std::vector<RelaxationZone> relaxation_zones;
  double still_water_level = 0.0;
  Vec2 domain_min = Vec2::Zero(), domain_max = Vec2::Zero();  ///< particles beyond are lost
  /// Bounding box of the walls' polylines (empty without walls): the tank whose water the
  /// front and column measures read (run_measures.h).
  Eigen::AlignedBox2d walls_box;
  /// One line per thing built, for `isphbs check` and the log.
  std::vector<std::string> description;
  /// Settings the scene cannot honour in full; printed by `check` and `run`, kept in summary.json.
  std::vector<std::string> warnings;
};

/// Throws CaseError (with the key path and line) for geometry that cannot be built:
/// bodies outside the tank or overlapping, blocks left empty by the walls, anchors and
/// joints outside the tank, waves outside their theory or a maker that does not fit the
/// tank, and scenes of more than max_scene_particles particles (checked before any is made).
Scene build_scene(const LoadedCase& loaded);

/// Most particles (fluid, walls, dummies) a scene may hold: beyond it the neighbour lists
/// and the PPE matrix alone need tens of GB (docs/user-guide.md).
constexpr double max_scene_particles = 2.0e7;

/// An upper estimate of the particles build_scene would make, from the case alone (block
/// areas, wall and body perimeters, the paddle), in double: cheap, and no overflow
/// whatever the sizes and dx.
struct ParticleEstimate {
  double total = 0.0;
  std::string largest_part;  ///< key path of the block, wall, body or maker that gives the most
  double largest_count = 0.0;
};
ParticleEstimate estimated_particles(const CaseConfig& config);

FluidParameters fluid_parameters(const CaseConfig& config);

}  // namespace isphbs
