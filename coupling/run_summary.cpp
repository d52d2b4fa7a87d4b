#include "coupling/run_summary.h"

#include <cmath>
#include <fstream>

#include <omp.h>

#include "coupling/reference_error.h"
#include "coupling/run_measures.h"

namespace isphbs {

nlohmann::ordered_json run_summary(const CaseConfig& c, const Scene& scene, const IsphStep& fluid,
                                   const FluidBodyCoupling& coupling, const RunState& run, const std::string& status,
                                   double wall, const RunMemory& memory) {
  const ParticleSet& ps = scene.particles;
  const FluidParameters& fp = scene.fluid;
  const StepStats& stats = run.stats;
  nlohmann::ordered_json s;
  s["name"] = c.name;
  s["version"] = ISPHBS_VERSION;
  s["status"] = status;
  s["particles"] = {{"fluid", ps.count(Kind::fluid)},
                    {"wall", ps.count(Kind::wall) + ps.count(Kind::body_wall)},
                    {"dummy", ps.count(Kind::dummy) + ps.count(Kind::body_dummy)}};
  s["threads"] = omp_get_max_threads();
  s["steps"] = stats.steps;
  s["simulated_time"] = run.t;
  s["wall_time_s"] = wall;
  const double particle_steps = static_cast<double>(stats.steps) * static_cast<double>(ps.size());
  s["us_per_particle_step"] = particle_steps > 0 ? 1e6 * wall / particle_steps : 0.0;
  const PhaseTimes& pt = fluid.times();
  const double fluid_total = pt.total();
  s["phase_seconds"] = {{"neighbours", pt.neighbours}, {"operators", pt.operators}, {"ppe_assembly", pt.ppe_assembly},
                        {"ppe_solve", pt.ppe_solve}, {"rest_of_fluid_step", pt.rest},
                        {"checkpoints", run.checkpoint_seconds},
                        {"coupling_and_output", wall - fluid_total - run.checkpoint_seconds}};
  s["ppe_share"] = wall > 0 ? (pt.ppe_assembly + pt.ppe_solve) / wall : 0.0;
  s["ppe_iterations_mean"] = stats.steps > 0 ? static_cast<double>(stats.ppe_iterations) / stats.steps : 0.0;
  s["ppe_iterations_max"] = stats.ppe_iterations_max;
  s["ppe_failures"] = stats.ppe_failures;
  s["ppe_direct_fallbacks"] = stats.direct_fallbacks;
  s["dt_min"] = stats.steps > 0 ? stats.dt_min : 0.0;
  s["dt_mean"] = stats.steps > 0 ? stats.dt_sum / stats.steps : 0.0;
  s["dt_limits"] = stats.limit_count;
  s["particles_lost"] = stats.lost;
  double speed = 0.0;
  for (std::size_t i = 0; i < ps.size(); ++i)
    if (is_fluid(ps.kind[i])) speed = std::max(speed, ps.velocity[i].norm());
  s["fluid_max_speed"] = speed;
  const double area1 = fluid_area(ps, fp, fluid.reference_density());
  s["volume_drift"] = run.area0 > 0 ? area1 / run.area0 - 1.0 : 0.0;
  s["energy"] = {{"initial", run.energy0}, {"final", fluid_energy(ps, fp)}};
  constexpr double mib = 1048576.0;
  s["memory"] = {{"resident_mb_first_output", memory.first_output_bytes / mib},
                 {"resident_mb_end", resident_bytes() / mib},
                 {"peak_resident_mb", peak_resident_bytes() / mib}};
  nlohmann::ordered_json bodies = nlohmann::ordered_json::array();
  for (std::size_t b = 0; b < scene.bodies.size(); ++b) {
    const BodyKinematics k = scene.bodies[b].model->kinematics();
    const BodyExtremes& e = run.extremes[b];
    bodies.push_back({{"name", scene.bodies[b].name},
                      {"final", {{"x", k.position.x()}, {"y", k.position.y()}, {"angle", k.angle},
                                 {"vx", k.velocity.x()}, {"vy", k.velocity.y()}, {"omega", k.angular_velocity}}},
                      {"displacement_min", {e.min_disp.x(), e.min_disp.y()}},
                      {"displacement_max", {e.max_disp.x(), e.max_disp.y()}},
                      {"rotation_min", e.min_rot}, {"rotation_max", e.max_rot}});
  }
  s["bodies"] = bodies;
  nlohmann::ordered_json refs = nlohmann::ordered_json::array();
  for (const auto& ref : c.references) {
    const ReferenceResult rr = evaluate_reference(ref, run.recorded, ps, fp.density, fp.gravity.norm(),
                                                  scene.still_water_level, fp.dx);
    nlohmann::ordered_json j{{"name", rr.name}, {"quantity", rr.quantity}, {"samples", rr.samples}, {"pass", rr.pass}};
    j["error"] = std::isfinite(rr.error) ? nlohmann::ordered_json(rr.error) : nlohmann::ordered_json(nullptr);
    if (rr.tolerance) j["tolerance"] = *rr.tolerance;
    if (!rr.note.empty()) j["note"] = rr.note;
    refs.push_back(j);
  }
  s["references"] = refs;
  s["warnings"] = scene.warnings;
  s["coupling_scheme_used"] = coupling.scheme();
  if (!scene.bodies.empty())
    s["coupling"] = {{"iterations_mean", stats.steps > 0 ? static_cast<double>(run.coupling.iterations) / stats.steps : 0.0},
                     {"unconverged_steps", run.coupling.unconverged},
                     {"extra_ppe_solves", run.coupling.extra_solves},
                     {"extra_ppe_iterations", run.coupling.ppe_iterations}};
  return s;
}

void write_summary(const std::filesystem::path& file, const nlohmann::ordered_json& summary) {
  std::filesystem::path temporary = file;
  temporary += ".tmp";
  {
    std::ofstream f(temporary);
    f << summary.dump(2) << '\n';
  }
  std::filesystem::rename(temporary, file);
}

}  // namespace isphbs
