#include "coupling/coupled_run.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <span>
#include <sstream>

#include <nlohmann/json.hpp>
#include <omp.h>

#include "coupling/blow_up.h"
#include "coupling/body_outline.h"
#include "coupling/csv_table.h"
#include "coupling/fluid_body_coupling.h"
#include "coupling/reference_error.h"
#include "coupling/run_directory.h"
#include "coupling/run_measures.h"
#include "coupling/snapshot_writer.h"
#include "fluid/isph_step.h"

namespace isphbs {
namespace {

using Clock = std::chrono::steady_clock;

/// Fraction of the fluid that may leave the domain before the run is called a blow-up.
constexpr double lost_fraction_limit = 0.01;
/// A step the limits of eq. (22) cut below this fraction of dt_max is a blow-up: speeds or
/// accelerations a million times beyond what dt_max resolves.
constexpr double min_step_fraction = 1.0e-6;
/// Time-step limits of eq. (22).
constexpr double viscous_limit = 0.125, acceleration_limit = 0.25;
/// Steps between reorderings of the particles by cell, for memory locality.
constexpr int reorder_interval = 50;

struct StepStats {
  long steps = 0;
  long ppe_iterations = 0;
  int ppe_iterations_max = 0;
  int ppe_failures = 0;
  int direct_fallbacks = 0;
  double dt_min = std::numeric_limits<double>::infinity(), dt_sum = 0.0;
  long lost = 0;
  std::map<std::string, long> limit_count;
};

struct BodyExtremes {
  Vec2 min_disp = Vec2::Zero(), max_disp = Vec2::Zero();
  double min_rot = 0.0, max_rot = 0.0;
};

std::string format_time(double s) {
  char buf[32];
  if (!std::isfinite(s)) return "?";
  std::snprintf(buf, sizeof buf, "%dm%02ds", static_cast<int>(s) / 60, static_cast<int>(s) % 60);
  return buf;
}

/// Reorders the particles and tells the paddle, which knows its particles by index.
void reorder_particles(Scene& scene, std::span<const std::size_t> order) {
  const std::size_t old_size = scene.particles.size();
  scene.particles.reorder(order);
  if (scene.paddle) scene.paddle->reindex(order, old_size);
}

/// Removes fluid particles outside the domain; returns how many.
long remove_escaped(Scene& scene, const Vec2& lo, const Vec2& hi) {
  ParticleSet& ps = scene.particles;
  const auto escaped = [&](std::size_t i) {
    const Vec2& x = ps.position[i];
    return is_fluid(ps.kind[i]) && (x.x() < lo.x() || x.y() < lo.y() || x.x() > hi.x() || x.y() > hi.y());
  };
  bool any = false;  // the common case: nothing left, nothing to allocate
  for (std::size_t i = 0; i < ps.size() && !any; ++i) any = escaped(i);
  if (!any) return 0;
  std::vector<std::size_t> keep;
  keep.reserve(ps.size());
  for (std::size_t i = 0; i < ps.size(); ++i)
    if (!escaped(i)) keep.push_back(i);
  const long removed = static_cast<long>(ps.size() - keep.size());
  if (removed > 0) reorder_particles(scene, keep);
  return removed;
}

}  // namespace

RunOutcome run_case(const LoadedCase& loaded, Scene scene, const RunOptions& opt) {
  const CaseConfig& c = loaded.config;
  ParticleSet& ps = scene.particles;
  const FluidParameters& fp = scene.fluid;
  const double h = fp.h(), dx = fp.dx;
  const double g_norm = fp.gravity.norm();

  const auto dir = prepare_run_directory(opt.out_dir);
  { std::ofstream(dir / "case.yaml") << loaded.resolved_yaml; }

  // Outputs: only what the case declares.
  SnapshotWriter snapshots(dir, c.output.fields);
  std::unique_ptr<CsvTable> bodies_csv, moorings_csv, gauges_csv, probes_csv;
  if (!scene.bodies.empty())
    bodies_csv = std::make_unique<CsvTable>(dir / "bodies.csv", std::vector<std::string>{
        "time", "body", "x", "y", "angle", "vx", "vy", "omega", "fx", "fy", "mz", "coupling_iterations"});
  if (!scene.moorings.empty())
    moorings_csv = std::make_unique<CsvTable>(dir / "moorings.csv", std::vector<std::string>{
        "time", "line", "tension_fairlead", "tension_anchor"});
  std::vector<std::string> cols{"time"};
  for (const auto& g : c.gauges) cols.push_back(g.name);
  if (!c.gauges.empty()) gauges_csv = std::make_unique<CsvTable>(dir / "gauges.csv", cols);
  cols = {"time"};
  for (const auto& p : c.probes) cols.push_back(p.name);
  if (!c.probes.empty()) probes_csv = std::make_unique<CsvTable>(dir / "probes.csv", cols);
  std::map<std::string, int> body_index;
  for (std::size_t b = 0; b < scene.bodies.size(); ++b) body_index[scene.bodies[b].name] = static_cast<int>(b);
  bool wants_front = false, wants_column = false;
  for (const auto& r : c.references) {
    wants_front = wants_front || r.quantity == "front";
    wants_column = wants_column || r.quantity == "column_height";
  }

  IsphStep fluid(fp);
  fluid.detect_free_surface(ps);
  const double area0 = fluid_area(ps, fp, fluid.reference_density());
  const double energy0 = fluid_energy(ps, fp);
  const std::size_t fluid0 = ps.count(Kind::fluid);

  FluidBodyCoupling coupling(c.coupling, scene);
  CouplingReport coupled;
  long coupling_iterations = 0, coupling_unconverged = 0, coupling_extra_solves = 0, coupling_ppe_iterations = 0;
  std::vector<BodyExtremes> extremes(scene.bodies.size());

  RecordedSeries recorded;
  StepStats stats;
  double t = 0.0;
  const double t_end = c.time.end;
  RunOutcome outcome;
  const auto wall0 = Clock::now();
  const auto wall_seconds = [&] { return std::chrono::duration<double>(Clock::now() - wall0).count(); };

  auto write_output = [&](double time) {
    snapshots.write(time, ps);
    for (std::size_t b = 0; b < scene.bodies.size(); ++b) {
      const BodyKinematics k = scene.bodies[b].model->kinematics();
      bodies_csv->row(time, scene.bodies[b].name, k.position.x(), k.position.y(), k.angle, k.velocity.x(),
                      k.velocity.y(), k.angular_velocity, coupling.loads()[b].force.x(), coupling.loads()[b].force.y(),
                      coupling.loads()[b].moment, coupled.iterations);
      recorded.add("body." + scene.bodies[b].name + ".x", time, k.position.x());
      recorded.add("body." + scene.bodies[b].name + ".y", time, k.position.y());
      recorded.add("body." + scene.bodies[b].name + ".angle", time, k.angle);
    }
    for (const auto& line : scene.moorings) {
      const LineTensions tension = line->tensions();
      moorings_csv->row(time, line->name(), tension.fairlead, tension.anchor);
      recorded.add("mooring." + line->name() + ".tension_fairlead", time, tension.fairlead);
    }
    if (gauges_csv) {
      std::vector<CsvCell> row{CsvCell(time)};
      for (const auto& g : c.gauges) {
        const double eta = surface_elevation(ps, g.x, dx, scene.still_water_level);
        row.emplace_back(eta);
        recorded.add("gauge." + g.name, time, eta);
      }
      gauges_csv->row(row);
    }
    if (probes_csv) {
      std::vector<CsvCell> row{CsvCell(time)};
      for (const auto& p : c.probes) {
        Vec2 at = p.point;
        if (p.body) {
          const BodyKinematics k = scene.bodies[static_cast<std::size_t>(body_index.at(*p.body))].model->kinematics();
          at = place_outline({p.point}, k.position, k.angle)[0];
        }
        const double pr = pressure_at(ps, at, fp);
        row.emplace_back(pr);
        recorded.add("probe." + p.name, time, pr);
      }
      probes_csv->row(row);
    }
  };
  auto sample_every_step = [&](double time) {
    if (wants_front) recorded.add("front", time, front_position(ps, dx));
    if (wants_column) recorded.add("column_height", time, column_height(ps, dx));
  };

  write_output(0.0);
  sample_every_step(0.0);
  long next_output = 1;
  double max_speed = 0.0, max_accel = 0.0;
  for (const auto& b : scene.bodies) max_speed = std::max(max_speed, b.initial.velocity.norm());

  while (t < t_end * (1.0 - 1e-12)) {
    // Eq. (22): the time step and which limit set it.
    double dt = c.time.dt_max;
    std::string limit = "dt_max";
    auto limit_by = [&](double v, const char* name) { if (v < dt) { dt = v; limit = name; } };
    if (max_speed > 0.0) limit_by(c.time.cfl * h / max_speed, "cfl");
    if (fp.viscosity > 0.0) limit_by(viscous_limit * h * h / fp.viscosity, "viscous");
    if (max_accel > 0.0) limit_by(acceleration_limit * std::sqrt(h / max_accel), "acceleration");
    const double dt_limited = dt;  // before landing on the output time: the step the flow allows
    // Land on the next output time in equal steps: a sliver of a step would give an
    // impulsive pressure ∝ 1/Δt and a spurious acceleration that shrinks the next steps.
    const double t_next_out = std::min(next_output * c.time.output_interval, t_end);
    const double remaining = t_next_out - t;
    if (remaining <= dt * (1.0 + 1e-9)) dt = remaining;
    else dt = remaining / std::ceil(remaining / dt);
    ++stats.limit_count[limit];

    // The paddle to t + Δt (its wall is there when the fluid step starts); then bodies and
    // fluid, t → t + Δt, in the case's coupling scheme (method.md §6); then the relaxation
    // zones blend the completed step's fluid velocities toward their targets at t + Δt
    // (method.md §10).
    StepReport r;
    std::string step_failed;  // a step that throws (a neighbour search on exploded positions) blew up
    try {
      if (scene.paddle) scene.paddle->move(ps, t, dt);
      r = coupling.advance(fluid, ps, t, dt, coupled);
      if (!scene.relaxation_zones.empty()) apply_relaxation(ps, scene.relaxation_zones, t + dt, dt);
    } catch (const std::exception& e) {
      step_failed = e.what();
      r.solve.converged = true;  // not a PPE failure: the step did not get that far, or it says why
    }
    coupling_iterations += coupled.iterations;
    coupling_unconverged += !coupled.converged;
    coupling_extra_solves += coupled.extra_solves;
    coupling_ppe_iterations += coupled.ppe_iterations;
    t += dt;
    ++stats.steps;
    stats.ppe_iterations += r.solve.iterations;
    stats.direct_fallbacks += r.direct_fallback;
    stats.ppe_iterations_max = std::max(stats.ppe_iterations_max, r.solve.iterations);
    stats.dt_min = std::min(stats.dt_min, dt);
    stats.dt_sum += dt;
    max_speed = r.max_speed;
    max_accel = r.max_acceleration;

    for (std::size_t b = 0; b < scene.bodies.size(); ++b) {
      const BodyKinematics k = scene.bodies[b].model->kinematics();
      max_speed = std::max(max_speed, k.velocity.norm());
      BodyExtremes& e = extremes[b];
      const Vec2 d = k.position - scene.bodies[b].initial.position;
      e.min_disp = e.min_disp.cwiseMin(d);
      e.max_disp = e.max_disp.cwiseMax(d);
      e.min_rot = std::min(e.min_rot, k.angle - scene.bodies[b].initial.angle);
      e.max_rot = std::max(e.max_rot, k.angle - scene.bodies[b].initial.angle);
    }

    // Blow-up diagnosis: stop, say when and why; what was written stays readable.
    std::ostringstream why;
    if (!step_failed.empty()) why << "the step failed: " << step_failed;
    else if (!r.finite) why << "non-finite fluid velocity, position or pressure";
    else if (!coupled.instability.empty()) why << coupled.instability;
    else if (!r.solve.converged)
      why << "PPE did not converge (" << r.solve.iterations << " iterations, relative residual " << r.solve.residual << ")";
    else if (max_speed * dt > h)
      why << "particles move more than h in one step (|u|max = " << max_speed << " m/s): the flow is unstable";
    else if (dt_limited < min_step_fraction * c.time.dt_max)
      why << "the time step collapsed to " << dt_limited << " s (" << limit << " limit, dt_max "
          << c.time.dt_max << " s): the flow is unstable";
    else if (const std::string body = body_blow_up(scene, coupling.loads(), c.walls, dt, h); !body.empty())
      why << body;
    if (why.str().empty()) {
      stats.lost += remove_escaped(scene, scene.domain_min, scene.domain_max);
      if (stats.lost > lost_fraction_limit * static_cast<double>(fluid0))
        why << stats.lost << " fluid particles left the domain";
    }
    if (!why.str().empty()) {
      if (!r.solve.converged) ++stats.ppe_failures;
      std::ostringstream s;
      s << "blow-up at t = " << t << " s, step " << stats.steps << ": " << why.str();
      outcome.status = s.str();
      write_output(t);
      break;
    }
    if (stats.steps % reorder_interval == 0) {
      CellGrid grid;
      grid.build(ps.position, fp.kernel.support());
      const std::vector<std::size_t> order(grid.cell_order().begin(), grid.cell_order().end());
      reorder_particles(scene, order);
    }
    sample_every_step(t);
    if (t >= t_next_out - 1e-9 * c.time.output_interval || t >= t_end * (1.0 - 1e-12)) {
      write_output(t);
      next_output = static_cast<long>(std::floor(t / c.time.output_interval + 0.5)) + 1;
      if (!opt.quiet) {
        const double w = wall_seconds();
        std::fprintf(stderr, "[%s] t = %.4f / %.4f s  steps %ld  dt %.2e (%s)  PPE it %d  wall %s  ETA %s\n",
                     c.name.c_str(), t, t_end, stats.steps, dt, limit.c_str(), r.solve.iterations,
                     format_time(w).c_str(), format_time(w * (t_end - t) / t).c_str());
      }
    }
  }

  // Summary.
  const double wall = wall_seconds();
  nlohmann::ordered_json s;
  s["name"] = c.name;
  s["version"] = ISPHBS_VERSION;
  s["status"] = outcome.status;
  s["particles"] = {{"fluid", ps.count(Kind::fluid)},
                    {"wall", ps.count(Kind::wall) + ps.count(Kind::body_wall)},
                    {"dummy", ps.count(Kind::dummy) + ps.count(Kind::body_dummy)}};
  s["threads"] = omp_get_max_threads();
  s["steps"] = stats.steps;
  s["simulated_time"] = t;
  s["wall_time_s"] = wall;
  const double particle_steps = static_cast<double>(stats.steps) * static_cast<double>(ps.size());
  s["us_per_particle_step"] = particle_steps > 0 ? 1e6 * wall / particle_steps : 0.0;
  const PhaseTimes& pt = fluid.times();
  const double fluid_total = pt.total();
  s["phase_seconds"] = {{"neighbours", pt.neighbours}, {"operators", pt.operators}, {"ppe_assembly", pt.ppe_assembly},
                        {"ppe_solve", pt.ppe_solve}, {"rest_of_fluid_step", pt.rest},
                        {"coupling_and_output", wall - fluid_total}};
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
  s["volume_drift"] = area0 > 0 ? area1 / area0 - 1.0 : 0.0;
  s["energy"] = {{"initial", energy0}, {"final", fluid_energy(ps, fp)}};
  nlohmann::ordered_json bodies = nlohmann::ordered_json::array();
  for (std::size_t b = 0; b < scene.bodies.size(); ++b) {
    const BodyKinematics k = scene.bodies[b].model->kinematics();
    const BodyExtremes& e = extremes[b];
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
    const ReferenceResult rr = evaluate_reference(ref, recorded, ps, fp.density, g_norm, scene.still_water_level, dx);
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
    s["coupling"] = {{"iterations_mean", stats.steps > 0 ? static_cast<double>(coupling_iterations) / stats.steps : 0.0},
                     {"unconverged_steps", coupling_unconverged},
                     {"extra_ppe_solves", coupling_extra_solves},
                     {"extra_ppe_iterations", coupling_ppe_iterations}};
  {
    std::ofstream f(dir / "summary.json.tmp");
    f << s.dump(2) << '\n';
  }
  std::filesystem::rename(dir / "summary.json.tmp", dir / "summary.json");
  if (!opt.quiet) {
    std::fprintf(stderr, "[%s] %s: %ld steps in %s, %.2f us/particle-step, PPE %.1f it/step\n", c.name.c_str(),
                 outcome.status.c_str(), stats.steps, format_time(wall).c_str(),
                 s["us_per_particle_step"].get<double>(), s["ppe_iterations_mean"].get<double>());
    for (const auto& j : refs)
      std::fprintf(stderr, "[%s] reference %s (%s): error %s%s\n", c.name.c_str(), j["name"].get<std::string>().c_str(),
                   j["quantity"].get<std::string>().c_str(), j["error"].dump().c_str(),
                   j.contains("tolerance") ? (" (tolerance " + j["tolerance"].dump() + ")").c_str() : "");
  }
  return outcome;
}

}  // namespace isphbs
