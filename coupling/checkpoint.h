#pragma once
// A restart checkpoint (docs/case-format.md: DIR/checkpoint.h5; docs/user-guide.md,
// "Checkpoint and restart"): everything a run carries from one step to the next, so that a
// run restarted from it continues bit for bit as if it had never stopped.
//
// What that is, and why nothing else is needed:
//  - the particles, every structure-of-arrays field in its current order (the order is part
//    of the state: reductions and neighbour lists run in index order). The pressure is the
//    next PPE's warm start, pressure_gradient the next free-surface normals, acceleration
//    the body and paddle walls' last a_w;
//  - the loop's own state (run_state.h): time, steps (the reorder every 50 steps counts
//    them), the output, gauge and checkpoint schedules, the Δt limits of the last step,
//    statistics, extremes, the initial area/energy/fluid count and the series the
//    references use;
//  - the bodies: each model's save() and the shared world's save() — Bullet's transforms,
//    velocities and interpolation state, then the registered force elements' states (a
//    lumped mooring line's nodes). Bullet keeps nothing else that changes results:
//    bullet_world.h rebuilds contact caches at every step, and Bullet does not warm-start
//    joint rows (each solve starts their impulses from zero);
//  - the coupling's carried state (CouplingState: last loads, added-mass operator, its age
//    and pose, the explicit-divergence watch) and the paddle's particle indices;
//  - the fluid step's phase clocks only: IsphStep rebuilds everything else, preconditioner
//    and factors included, from the particles at every step (isph_step.h).
// Things a case fixes (geometry, mass properties, joint frames, motion laws, relaxation
// zones) are rebuilt from the run's case.yaml, which the checkpoint names by its content.
#include <cstddef>
#include <string>
#include <vector>

#include "coupling/body_model.h"
#include "coupling/case_reader.h"
#include "coupling/fluid_body_coupling.h"
#include "coupling/run_state.h"
#include "coupling/scene.h"
#include "fluid/isph_step.h"
#include "fluid/particles.h"

namespace isphbs {

struct Checkpoint {
  // Which run wrote it.
  std::string program_version;  ///< ISPHBS_VERSION of the writer
  std::string case_name;
  std::string case_yaml;   ///< the run's resolved case (LoadedCase::resolved_yaml)
  double time_end = 0.0;   ///< its time.end, which a restart may change (restart.h)

  ParticleSet particles;
  RunState run;
  PhaseTimes fluid_times;
  CouplingState coupling;
  std::vector<std::string> body_names;  ///< scene order
  std::vector<SavedState> body_states;  ///< BodyModel::save, scene order
  bool has_world = false;
  SavedState world_state;               ///< BodyWorld::save
  bool has_paddle = false;
  std::vector<std::size_t> paddle_particles;
  std::vector<std::string> warnings;    ///< the scene's, run-time ones included
};

/// The state of a run between steps.
Checkpoint capture_checkpoint(const LoadedCase& loaded, const Scene& scene, const IsphStep& fluid,
                              const FluidBodyCoupling& coupling, const RunState& run);

/// Puts a checkpoint's state into a scene freshly built from the same case, with its fluid
/// step and coupling; throws std::invalid_argument when the checkpoint does not fit the
/// scene (other bodies, moorings, paddle, inconsistent particle arrays).
void restore_checkpoint(const Checkpoint& checkpoint, Scene& scene, IsphStep& fluid, FluidBodyCoupling& coupling,
                        RunState& run);

}  // namespace isphbs
