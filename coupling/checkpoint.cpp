#include "coupling/checkpoint.h"

#include <stdexcept>
#include <string>

namespace isphbs {
namespace {

/// Every field of a checkpoint's particles has one entry per particle, and the index-valued
/// ones point inside the set: a set that passes can be stepped without reading out of bounds.
void check_particles(const ParticleSet& ps, std::size_t body_count) {
  const std::size_t n = ps.size();
  const bool same_length = ps.velocity.size() == n && ps.pressure.size() == n && ps.kind.size() == n &&
                           ps.body.size() == n && ps.free_surface.size() == n && ps.pressure_gradient.size() == n &&
                           ps.normal.size() == n && ps.area.size() == n && ps.acceleration.size() == n &&
                           ps.wall_of.size() == n && ps.local.size() == n && ps.local_normal.size() == n &&
                           ps.surface_offset.size() == n;
  if (!same_length) throw std::invalid_argument("checkpoint: particle fields of different lengths");
  for (std::size_t i = 0; i < n; ++i) {
    if (static_cast<int>(ps.kind[i]) > static_cast<int>(Kind::body_dummy))
      throw std::invalid_argument("checkpoint: particle " + std::to_string(i) + " has an unknown kind");
    if (ps.body[i] < -1 || ps.body[i] >= static_cast<int>(body_count))
      throw std::invalid_argument("checkpoint: particle " + std::to_string(i) + " belongs to body " +
                                  std::to_string(ps.body[i]) + ", the scene has " + std::to_string(body_count));
    if (ps.wall_of[i] < -1 || ps.wall_of[i] >= static_cast<int>(n))
      throw std::invalid_argument("checkpoint: particle " + std::to_string(i) + " extrapolates from a missing wall particle");
  }
}

}  // namespace

Checkpoint capture_checkpoint(const LoadedCase& loaded, const Scene& scene, const IsphStep& fluid,
                              const FluidBodyCoupling& coupling, const RunState& run) {
  Checkpoint c;
  c.program_version = ISPHBS_VERSION;
  c.case_name = loaded.config.name;
  c.case_yaml = loaded.resolved_yaml;
  c.time_end = loaded.config.time.end;
  c.particles = scene.particles;
  c.run = run;
  c.fluid_times = fluid.times();
  c.coupling = coupling.state();
  for (const SceneBody& b : scene.bodies) {
    c.body_names.push_back(b.name);
    c.body_states.push_back(b.model->save());
  }
  c.has_world = scene.world != nullptr;
  if (scene.world) c.world_state = scene.world->save();
  c.has_paddle = scene.paddle != nullptr;
  if (scene.paddle) c.paddle_particles = scene.paddle->particle_indices();
  c.warnings = scene.warnings;
  return c;
}

void restore_checkpoint(const Checkpoint& c, Scene& scene, IsphStep& fluid, FluidBodyCoupling& coupling,
                        RunState& run) {
  // What can be checked without the models is checked before anything changes; the
  // models, the world and the coupling check their own parts (and the run stops if they throw).
  std::vector<std::string> names;
  for (const SceneBody& b : scene.bodies) names.push_back(b.name);
  if (c.body_names != names || c.body_states.size() != names.size())
    throw std::invalid_argument("checkpoint: saved with " + std::to_string(c.body_names.size()) +
                                " bodies that differ from the scene's " + std::to_string(names.size()));
  if (c.has_world != (scene.world != nullptr) || c.has_paddle != (scene.paddle != nullptr))
    throw std::invalid_argument("checkpoint: saved for a scene with" + std::string(c.has_paddle ? "" : "out") +
                                " a paddle and with" + (c.has_world ? "" : "out") + " a body world");
  if (c.run.extremes.size() != names.size())
    throw std::invalid_argument("checkpoint: body extremes for " + std::to_string(c.run.extremes.size()) + " bodies");
  check_particles(c.particles, names.size());

  scene.particles = c.particles;
  // The world first, then the models' caches, as BodySet::advance rewinds them. A world
  // state of another layout (other moorings) throws here.
  if (scene.world) scene.world->restore(c.world_state);
  for (std::size_t b = 0; b < scene.bodies.size(); ++b) scene.bodies[b].model->restore(c.body_states[b]);
  if (scene.paddle) scene.paddle->restore_indices(c.paddle_particles, scene.particles.size());
  coupling.restore(c.coupling);
  fluid.restore_times(c.fluid_times);
  scene.warnings = c.warnings;
  run = c.run;
}

}  // namespace isphbs
