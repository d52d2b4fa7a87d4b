#pragma once
// A mooring of a scene (docs/case-format.md, `moorings:`; method.md §9): a line model of
// mooring_line.h tied to a Bullet body at a body-frame fairlead, applied as a force element
// before every Bullet substep. Each substep it reads the fairlead's world position and
// velocity from the body, x_f = x_c + R r_f, v_f = v_c + ω ẑ × R r_f, asks the line for its
// force F on the fairlead over the substep, and applies F at x_f (force and moment
// (R r_f) × F about the centre of mass). Types by name:
//   spring   → LinearSpringLine        (spring_line.h)
//   catenary → QuasiStaticCatenaryLine (catenary_line.h)
//   lumped   → LumpedMassLine          (lumped_mass_line.h)
//
// Use, from the scene (nothing here is wired into coupling/ yet):
//   auto line = attach_mooring(world, body_model, config.moorings[i], {rho_w, world.gravity()});
//   … world.step(t, dt) applies it at every substep …
//   row of moorings.csv: t, line->name(), line->tensions().fairlead, line->tensions().anchor
// A mooring registers its line's state with the world (BulletWorld::add_saved_state), so
// that BulletWorld::save()/restore() — coupling sub-iterations, checkpoints — carry it (a
// lumped line has node positions and velocities of its own); save()/restore() here are the
// same state on its own.
#include <memory>
#include <string>

#include "bodies/bullet_world.h"
#include "bodies/mooring_line.h"
#include "coupling/body_model.h"
#include "coupling/case_config.h"

class btRigidBody;

namespace isphbs {

class Mooring {
 public:
  /// Adds the substep hook; `body` must outlive the mooring. Throws std::invalid_argument
  /// for a null body or line.
  Mooring(std::string name, BulletWorld& world, btRigidBody* body, const Vec2& fairlead,
          std::unique_ptr<MooringLine> line);
  ~Mooring();
  Mooring(const Mooring&) = delete;
  Mooring& operator=(const Mooring&) = delete;

  const std::string& name() const { return name_; }
  /// Tensions of the last substep (moorings.csv).
  LineTensions tensions() const { return line_->tensions(); }
  /// The fairlead's current world position.
  Vec2 fairlead_position() const;
  const MooringLine& line() const { return *line_; }
  SavedState save() const { return line_->save(); }
  void restore(const SavedState& state) { line_->restore(state); }

 private:
  void apply(double h) const;

  std::string name_;
  BulletWorld& world_;
  btRigidBody* body_;
  Vec2 fairlead_;  ///< body frame, relative to the centre of mass
  std::unique_ptr<MooringLine> line_;
  BulletWorld::HookId hook_ = 0;
  BulletWorld::HookId state_ = 0;
};

/// The line model config.type names, for a fairlead now at `fairlead_world` (where a lumped
/// line's straight initial chord ends). Submerged weight from mass_per_length and diameter,
/// eq. (27). Throws std::invalid_argument, prefixed by config.key_path, for an unknown type
/// or properties the model rejects.
std::unique_ptr<MooringLine> make_mooring_line(const MooringConfig& config,
                                               const MooringEnvironment& environment,
                                               const Vec2& fairlead_world);

/// A mooring on `body`, which must be a BulletBody of `world` (rigid, prescribed or fixed:
/// the latter two feel nothing, but their lines still report tensions). The environment's
/// gravity must be the world's. The line is pulled once over an empty substep at the
/// fairlead's initial position and velocity, so that tensions() is the initial state's;
/// what that pull throws (a catenary that cannot reach, a fairlead below its seabed) is
/// rethrown as std::invalid_argument prefixed by config.key_path.
std::unique_ptr<Mooring> attach_mooring(BulletWorld& world, BodyModel& body,
                                        const MooringConfig& config,
                                        const MooringEnvironment& environment);

}  // namespace isphbs
