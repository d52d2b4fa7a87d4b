#include "coupling/case_checks.h"

#include <algorithm>
#include <cmath>
#include <fstream>

#include "coupling/case_scalar.h"
#include "coupling/nearest_name.h"
#include "coupling/outline_checks.h"
#include "fluid/pressure_solver.h"
#include "fluid/wave_theory.h"

namespace isphbs {
namespace {

namespace fs = std::filesystem;

std::string indexed(const std::string& list, std::size_t i, const std::string& key = "") {
  const std::string entry = join_path(list, i);
  return key.empty() ? entry : join_path(entry, key);
}

/// Throws when `name` is already taken in a list of named things.
template <class Item>
void require_unique_names(const std::vector<Item>& items, const std::string& list,
                          const CaseDocument& document) {
  for (std::size_t j = 0; j < items.size(); ++j)
    for (std::size_t i = 0; i < j; ++i)
      if (items[i].name == items[j].name)
        throw document.error_at(
            indexed(list, j, "name"),
            "name '" + items[j].name + "' is already used by " + indexed(list, i));
}

template <class Item>
std::vector<std::string> names_of(const std::vector<Item>& items) {
  std::vector<std::string> names;
  for (const Item& item : items) names.push_back(item.name);
  return names;
}

void require_known(const std::string& name, const std::vector<std::string>& known, const char* what,
                   const std::string& path, const CaseDocument& document) {
  if (std::find(known.begin(), known.end(), name) != known.end()) return;
  const std::string hint =
      known.empty() ? std::string(" (the case has none)") : suggestion_for(name, known);
  throw document.error_at(path, std::string("no ") + what + " named '" + name + "'" + hint);
}

void require_polygon(const std::vector<Vec2>& polygon, const std::string& path,
                     const CaseDocument& document) {
  if (const auto defect = polygon_defect(polygon))
    throw document.error_at(path, "polygon " + *defect);
}

/// Runs that could not finish: more snapshots than any disk holds, or more steps than any
/// machine takes (and, at end/dt_max near 1e16, steps too small to advance the clock).
void check_time(const TimeConfig& time, const CaseDocument& document) {
  constexpr double max_snapshots = 1.0e6, max_steps = 1.0e12;
  if (const double n = time.end / time.output_interval; !(n <= max_snapshots))
    throw document.error_at("time.output_interval",
                            "end / output_interval = " + format_number(n) + " snapshots, more than " +
                                format_number(max_snapshots) + ": write them less often");
  if (const double n = time.end / time.dt_max; !(n <= max_steps))
    throw document.error_at("time.dt_max", "end / dt_max = " + format_number(n) + " steps at least, more than " +
                                               format_number(max_steps) + ": raise dt_max or shorten the run");
}

/// gauges.csv beyond any disk; and, since every gauge time ends a step, a run that could
/// not finish.
void check_output(const OutputConfig& output, const TimeConfig& time, const CaseDocument& document) {
  constexpr double max_gauge_rows = 1.0e7;
  if (!output.gauge_interval) return;
  if (const double n = time.end / *output.gauge_interval; !(n <= max_gauge_rows))
    throw document.error_at("output.gauge_interval", "end / gauge_interval = " + format_number(n) +
                                                         " rows of gauges.csv, more than " +
                                                         format_number(max_gauge_rows) + ": write them less often");
}

void check_fluid(const FluidConfig& fluid, const CaseDocument& document) {
  // Every pair through the decision the run makes (scene.cpp, fluid_parameters): what it
  // remaps (cg + ilu0 → jacobi) is solved so; what it cannot solve (cg + ilu, cg +
  // boomeramg, boomeramg without hypre) is said here, at the key, before a run writes
  // anything, rather than when the run sets up its solver.
  const SolverConfig& solver = fluid.solver;
  const PressureSolverSettings written{solver.method, solver.preconditioner, solver.tolerance, solver.max_iterations};
  if (const std::string why = PressureSolver::unavailable(PressureSolver::effective(written)); !why.empty())
    throw document.error_at("fluid.solver.preconditioner", why);
  for (const FluidBlock& block : fluid.blocks) {
    if (block.shape == FluidBlock::Shape::polygon) {
      require_polygon(block.polygon, join_path(block.key_path, "polygon"), document);
      continue;
    }
    for (int axis = 0; axis < 2; ++axis) {
      if (block.min[axis] < block.max[axis]) continue;
      const std::string x = axis == 0 ? "x" : "y";
      throw document.error_at(join_path(block.key_path, "box"),
                              "box is inverted or empty: min." + x + " = " +
                                  format_number(block.min[axis]) + " is not below max." + x +
                                  " = " + format_number(block.max[axis]));
    }
    const double height = block.max.y() - block.min.y();
    if (block.surface && std::abs(block.surface->amplitude) >= height)
      throw document.error_at(join_path(block.key_path, "surface.amplitude"),
                              "cosine amplitude " + format_number(block.surface->amplitude) +
                                  " must be smaller than the box height " + format_number(height));
  }
}

void check_walls(const std::vector<WallConfig>& walls, const CaseDocument& document) {
  for (const WallConfig& wall : walls)
    if (const auto defect = polyline_defect(wall.polyline))
      throw document.error_at(join_path(wall.key_path, "polyline"), "polyline " + *defect);
}

void check_body(const BodyConfig& body, const CaseDocument& document) {
  const std::string& at = body.key_path;
  if (body.shape.type == BodyShape::Type::polygon) {
    const std::string path = join_path(at, "shape.polygon");
    require_polygon(body.shape.polygon, path, document);
    // The body frame's origin is the centre of mass; for a uniform body that is the centroid.
    const Vec2 centroid = polygon_centroid(body.shape.polygon);
    double size = 0.0;
    for (const Vec2& v : body.shape.polygon) size = std::max(size, v.norm());
    if (body.density && centroid.norm() > 1e-3 * size)
      throw document.error_at(path,
                              "a uniform body (density) has its centre of mass at the centroid [" +
                                  format_number(centroid.x()) + ", " + format_number(centroid.y()) +
                                  "], but vertices are in the frame centred on it: shift the "
                                  "vertices by minus the centroid, or give mass and inertia");
  }
  const bool has_motion = body.motion.x || body.motion.y || body.motion.angle || body.motion.table;
  if (body.model == "prescribed" && !has_motion)
    throw document.error_at(join_path(at, "model"),
                            "a prescribed body needs a motion (motion: {y: {amplitude, period}} or "
                            "motion: {table: file.csv})");
  if (body.model != "prescribed" && has_motion)
    throw document.error_at(
        join_path(at, "motion"),
        "motion applies only to prescribed bodies, but model is '" + body.model + "'");
}

void check_moorings(const CaseConfig& config, const CaseDocument& document) {
  require_unique_names(config.moorings, "moorings", document);
  const std::vector<std::string> bodies = names_of(config.bodies);
  for (const MooringConfig& line : config.moorings) {
    require_known(line.body, bodies, "body", join_path(line.key_path, "body"), document);
    if (line.type == "spring") {
      if (line.stiffness <= 0 && line.damping <= 0)
        throw document.error_at(join_path(line.key_path, "stiffness"),
                                "a spring line needs stiffness > 0 (or damping > 0); both are 0");
      continue;
    }
    auto require_positive = [&](double value, const char* key) {
      if (value <= 0)
        throw document.error_at(
            join_path(line.key_path, key),
            "a " + line.type + " line needs " + key + " > 0, got " + format_number(value));
    };
    require_positive(line.length, "length");
    require_positive(line.EA, "EA");
    require_positive(line.mass_per_length, "mass_per_length");
  }
}

void check_joints(const CaseConfig& config, const CaseDocument& document) {
  const std::vector<std::string> bodies = names_of(config.bodies);
  for (const JointConfig& joint : config.joints) {
    for (std::size_t k = 0; k < joint.bodies.size(); ++k)
      require_known(joint.bodies[k], bodies, "body",
                    indexed(join_path(joint.key_path, "bodies"), k), document);
    if (joint.bodies[0] == joint.bodies[1])
      throw document.error_at(
          join_path(joint.key_path, "bodies.1"),
          "a joint needs two different bodies, got '" + joint.bodies[0] + "' twice");
    if (joint.type == "lock" && (joint.stiffness != 0 || joint.damping != 0))
      throw document.error_at(join_path(joint.key_path, joint.stiffness != 0 ? "stiffness" : "damping"),
                              "stiffness and damping apply to a hinge; a lock is rigid");
    const auto held = [&](const std::string& name) {
      for (const BodyConfig& body : config.bodies)
        if (body.name == name) return body.model != "rigid";
      return false;
    };
    if (held(joint.bodies[0]) && held(joint.bodies[1]))
      throw document.error_at(join_path(joint.key_path, "bodies"),
                              "both '" + joint.bodies[0] + "' and '" + joint.bodies[1] +
                                  "' are prescribed or fixed: a joint between them does nothing");
  }
}

/// The wave a maker asks for against its theory (method.md eq. 34): a breaking wave, or one
/// beyond Stokes second order (and so beyond linear theory too), is refused; milder
/// departures are the scene's warnings.
void check_wave_theory(const WaveMakerConfig& maker, double gravity, const CaseDocument& document) {
  if (!(gravity > 0.0))
    throw document.error_at("fluid.gravity", "a wave maker needs gravity, but |gravity| = " + format_number(gravity));
  const auto validity = [&] {
    if (maker.type != "relaxation") {
      PaddleSettings s;
      s.type = maker.type == "flap" ? PaddleType::flap : PaddleType::piston;
      s.height = maker.height;
      s.period = maker.period;
      s.depth = maker.depth;
      s.second_order = maker.theory == "second_order";
      s.hinge_height = maker.hinge_depth;
      s.gravity = gravity;
      return PaddleMotion(s).validity();
    }
    const WaveTheory theory = maker.theory == "stokes2" ? WaveTheory::stokes2 : WaveTheory::linear;
    return RegularWave(maker.height, maker.period, maker.depth, theory, gravity).validity();
  };
  WaveValidity v;
  try {
    v = validity();
  } catch (const std::exception& e) {
    // The dispersion relation has no computable root: ω²d/g overflows or underflows.
    throw document.error_at("waves.maker.period", "no wave of period " + format_number(maker.period) +
                                                      " s in depth " + format_number(maker.depth) +
                                                      " m can be computed (" + e.what() + ")");
  }
  if (v.valid) return;
  const bool madsen = !v.breaking && v.second_harmonic_ratio <= stokes2_max_harmonic_ratio;
  throw document.error_at(madsen ? "waves.maker.theory" : "waves.maker.height",
                          std::string(v.breaking ? "the wave breaks: " : "outside the wave theory: ") + v.diagnosis);
}

std::string interval(double from, double to) {
  return "[" + format_number(from) + ", " + format_number(to) + "]";
}

/// Each absorbing zone: from < to, clear of the other zones and of a relaxation maker's zone
/// (where zones overlap each blends in turn, and an absorber would cancel the generated
/// wave), and ahead of a paddle (no fluid lies behind it, and a zone over it would hold
/// still the water the paddle moves).
void check_absorbers(const WavesConfig& waves, const CaseDocument& document) {
  const std::vector<AbsorberConfig>& zones = waves.absorbers;
  for (std::size_t j = 0; j < zones.size(); ++j) {
    const AbsorberConfig& a = zones[j];
    const std::string from = join_path(a.key_path, "from");
    if (a.from >= a.to)
      throw document.error_at(join_path(a.key_path, "to"), "the absorbing zone needs from < to, got from = " +
                                                               format_number(a.from) + ", to = " + format_number(a.to));
    for (std::size_t i = 0; i < j; ++i)
      if (const AbsorberConfig& b = zones[i]; a.from < b.to && b.from < a.to)
        throw document.error_at(from, "the absorbing zone " + interval(a.from, a.to) + " overlaps " + b.key_path +
                                          " " + interval(b.from, b.to) + ": absorbing zones must not overlap");
    const auto& maker = waves.maker;
    if (!maker) continue;
    if (maker->type == "relaxation" && a.from < maker->to && maker->from < a.to)
      throw document.error_at(from, "the absorbing zone " + interval(a.from, a.to) + " overlaps the generation zone " +
                                        interval(maker->from, maker->to));
    if (maker->type != "relaxation" && a.from <= maker->x) {
      const std::string over = a.to > maker->x ? "the paddle at x = " + format_number(maker->x) +
                                                     " lies inside the absorbing zone " + interval(a.from, a.to) + "; "
                                               : "";
      throw document.error_at(from, over + "the absorbing zone must lie ahead of the paddle (x > " +
                                        format_number(maker->x) + "), got from = " + format_number(a.from));
    }
  }
}

void check_waves(const WavesConfig& waves, double gravity, const CaseDocument& document) {
  if (const auto& maker = waves.maker) {
    const bool relaxation = maker->type == "relaxation";
    if (relaxation && maker->from >= maker->to)
      throw document.error_at("waves.maker.to", "the relaxation zone needs from < to, got from = " +
                                                    format_number(maker->from) +
                                                    ", to = " + format_number(maker->to));
    if (maker->theory == "stokes2" && !relaxation)
      throw document.error_at("waves.maker.theory",
                              "stokes2 waves come from a relaxation maker; a " + maker->type +
                                  " paddle takes linear or second_order");
    if (maker->theory == "second_order" && relaxation)
      throw document.error_at(
          "waves.maker.theory",
          "second_order is paddle theory; a relaxation maker takes linear or stokes2");
    if (maker->type == "flap" && maker->theory == "second_order")
      throw document.error_at("waves.maker.theory",
                              "second-order generation is built for the piston only (Madsen 1971); "
                              "a flap takes theory: linear");
    if (maker->type == "flap" && maker->hinge_depth >= maker->depth)
      throw document.error_at("waves.maker.hinge_depth",
                              "the flap's hinge must lie below the still-water level: hinge_depth " +
                                  format_number(maker->hinge_depth) + " is not below depth " +
                                  format_number(maker->depth));
    check_wave_theory(*maker, gravity, document);
  }
  check_absorbers(waves, document);
}

void check_probes(const CaseConfig& config, const CaseDocument& document) {
  require_unique_names(config.gauges, "gauges", document);
  require_unique_names(config.probes, "probes", document);
  const std::vector<std::string> bodies = names_of(config.bodies);
  for (std::size_t i = 0; i < config.probes.size(); ++i)
    if (config.probes[i].body)
      require_known(*config.probes[i].body, bodies, "body", indexed("probes", i, "body"), document);
}

void check_references(const CaseConfig& config, const CaseDocument& document) {
  require_unique_names(config.references, "reference", document);
  const std::vector<std::string> gauges = names_of(config.gauges), probes = names_of(config.probes);
  for (const ReferenceConfig& ref : config.references) {
    const std::string at = ref.key_path;
    const std::string& q = ref.quantity;
    const std::size_t dot = q.find('.');
    const std::string kind = q.substr(0, dot);
    const std::string target = dot == std::string::npos ? "" : q.substr(dot + 1);
    const bool plain = q == "front" || q == "column_height" || q == "hydrostatic";
    if (!plain && !((kind == "gauge" || kind == "probe" || kind == "period") && !target.empty()))
      throw document.error_at(join_path(at, "quantity"),
                              "unknown quantity '" + q +
                                  "'; allowed: front, column_height, hydrostatic, "
                                  "gauge.<name>, probe.<name>, period.<gauge>");
    if (kind == "gauge" || kind == "period")
      require_known(target, gauges, "gauge", join_path(at, "quantity"), document);
    if (kind == "probe")
      require_known(target, probes, "probe", join_path(at, "quantity"), document);
    if (q != "hydrostatic" && !ref.file && !ref.value)
      throw document.error_at(at,
                              "reference '" + ref.name + "' needs a file (time series) or a value");
    if (ref.t_min >= ref.t_max)
      throw document.error_at(join_path(at, "t_max"), "the time window needs t_min < t_max, got " +
                                                          format_number(ref.t_min) + " and " +
                                                          format_number(ref.t_max));
  }
}

/// Absolute, and checked: a missing table found at run time would waste the whole setup.
std::string resolve_file(const std::string& written, const fs::path& directory,
                         const std::string& path, CaseDocument& document) {
  const fs::path file = fs::path(written).is_absolute() ? fs::path(written) : directory / written;
  const std::string absolute = fs::absolute(file).lexically_normal().string();
  std::error_code ec;
  if (!fs::exists(absolute, ec))
    throw document.error_at(path, "file '" + absolute + "' does not exist");
  if (fs::is_directory(absolute, ec))
    throw document.error_at(path, "'" + absolute + "' is a directory, not a file");
  if (!std::ifstream(absolute).good())
    throw document.error_at(path, "file '" + absolute + "' cannot be read");
  if (CaseNode* node = find_node(document.root, path)) node->text = absolute;
  return absolute;
}

}  // namespace

void resolve_case_files(CaseConfig& config, CaseDocument& document,
                        const fs::path& case_directory) {
  for (BodyConfig& body : config.bodies)
    if (body.motion.table)
      body.motion.table = resolve_file(*body.motion.table, case_directory,
                                       join_path(body.key_path, "motion.table"), document);
  for (ReferenceConfig& ref : config.references)
    if (ref.file)
      ref.file = resolve_file(*ref.file, case_directory, join_path(ref.key_path, "file"), document);
}

void check_case(const CaseConfig& config, const CaseDocument& document) {
  check_time(config.time, document);
  check_fluid(config.fluid, document);
  check_walls(config.walls, document);
  require_unique_names(config.bodies, "bodies", document);
  for (const BodyConfig& body : config.bodies) check_body(body, document);
  check_moorings(config, document);
  check_joints(config, document);
  check_waves(config.waves, config.fluid.gravity.norm(), document);
  check_probes(config, document);
  check_output(config.output, config.time, document);
  check_references(config, document);
}

}  // namespace isphbs
