#include "tests/bench/step_timing.h"

#include <omp.h>
#include <sys/resource.h>
#include <unistd.h>

#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <sstream>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include "coupling/resident_memory.h"
#include "fluid/isph_step.h"
#include "tests/bench/still_tank.h"

namespace isphbs::bench {
namespace {

struct Options {
  long steps = 100;
  long particles = 80000;
  int threads = 0;  ///< 0: OpenMP default
  long warmup = 20;
  double dt = 1.0e-3;
  std::string json;  ///< empty: no file
  std::string case_file;
  std::string state_out;  ///< empty: none
  bool seed_walls = false;
  // Scaling mode: one child process per (size, threads, repeat).
  bool scaling = false;
  std::vector<long> sizes = {20000, 80000, 320000};
  std::vector<int> thread_counts = {1, 2};
  int repeat = 1;
};

std::vector<long> parse_list(const std::string& text) {
  std::vector<long> v;
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t end = std::min(text.find(',', start), text.size());
    v.push_back(std::stol(text.substr(start, end - start)));
    start = end + 1;
  }
  return v;
}

void usage(std::ostream& out) {
  out << "usage: isphbs_bench --steps N --particles P [--threads T] [--warmup W] [--dt S]\n"
         "                    [--json FILE|-] [--case FILE] [--seed-walls] [--state-out FILE]\n"
         "       isphbs_bench --scaling [--sizes 20000,80000,320000] [--thread-counts 1,2] [--repeat R]\n"
         "                    [--steps N] [--warmup W] [--json FILE|-] [--case FILE] [--seed-walls]\n"
         "       isphbs_bench [google benchmark options]   (micro-benchmarks)\n"
         "Run with OMP_WAIT_POLICY=passive on shared cores.\n";
}

Options parse(int argc, char** argv) {
  Options o;
  for (int i = 1; i < argc; ++i) {
    const std::string_view a = argv[i];
    if (a == "-h" || a == "--help") {
      usage(std::cout);
      std::exit(0);
    }
    if (a == "--seed-walls") {
      o.seed_walls = true;
      continue;
    }
    if (a == "--scaling") {
      o.scaling = true;
      continue;
    }
    if (i + 1 >= argc) throw std::invalid_argument("missing value after " + std::string(a));
    const char* v = argv[++i];
    if (a == "--steps") o.steps = std::stol(v);
    else if (a == "--particles") o.particles = std::stol(v);
    else if (a == "--threads") o.threads = std::stoi(v);
    else if (a == "--warmup") o.warmup = std::stol(v);
    else if (a == "--dt") o.dt = std::stod(v);
    else if (a == "--json") o.json = v;
    else if (a == "--case") o.case_file = v;
    else if (a == "--state-out") o.state_out = v;
    else if (a == "--sizes") o.sizes = parse_list(v);
    else if (a == "--thread-counts") {
      o.thread_counts.clear();
      for (long t : parse_list(v)) o.thread_counts.push_back(static_cast<int>(t));
    } else if (a == "--repeat") o.repeat = std::stoi(v);
    else throw std::invalid_argument("unknown option " + std::string(a));
  }
  for (long n : o.sizes)
    if (n < 100) throw std::invalid_argument("need --sizes >= 100");
  for (int t : o.thread_counts)
    if (t < 1) throw std::invalid_argument("need --thread-counts >= 1");
  if (o.repeat < 1) throw std::invalid_argument("need --repeat >= 1");
  if (o.steps < 1 || o.particles < 100 || o.threads < 0 || o.warmup < 0 || !(o.dt > 0.0))
    throw std::invalid_argument("need --steps >= 1, --particles >= 100, --threads >= 0, --warmup >= 0, --dt > 0");
  return o;
}

/// Bytes held by the particle arrays (capacities).
double particle_bytes(const ParticleSet& ps) {
  const auto b = [](const auto& v) {
    return static_cast<double>(v.capacity() * sizeof(typename std::decay_t<decltype(v)>::value_type));
  };
  return b(ps.position) + b(ps.velocity) + b(ps.pressure) + b(ps.kind) + b(ps.body) + b(ps.free_surface) +
         b(ps.pressure_gradient) + b(ps.normal) + b(ps.area) + b(ps.acceleration) + b(ps.wall_of) + b(ps.local) +
         b(ps.local_normal);
}

/// User + system CPU seconds of the whole process (all threads).
double cpu_seconds() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return static_cast<double>(u.ru_utime.tv_sec + u.ru_stime.tv_sec) +
         1e-6 * static_cast<double>(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

/// The 1-minute load average, to judge whether other work shared the cores.
double load_average() {
  std::ifstream in("/proc/loadavg");
  double l = -1.0;
  in >> l;
  return l;
}

/// Resets VmHWM to the current RSS (Linux ≥ 4.0: "5" > /proc/self/clear_refs).
bool reset_peak_rss() {
  std::ofstream out("/proc/self/clear_refs");
  out << "5";
  out.flush();
  return static_cast<bool>(out);
}

/// FNV-1a hash of the bytes of positions, velocities and pressures: equal digests mean
/// bit-identical states (builds and thread counts are compared with it).
std::string state_digest(const ParticleSet& ps) {
  std::uint64_t h = 1469598103934665603ull;
  const auto mix = [&](const void* data, std::size_t bytes) {
    const auto* p = static_cast<const unsigned char*>(data);
    for (std::size_t k = 0; k < bytes; ++k) h = (h ^ p[k]) * 1099511628211ull;
  };
  mix(ps.position.data(), ps.position.size() * sizeof(Vec2));
  mix(ps.velocity.data(), ps.velocity.size() * sizeof(Vec2));
  mix(ps.pressure.data(), ps.pressure.size() * sizeof(double));
  char text[17];
  std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(h));
  return text;
}

PhaseTimes minus(const PhaseTimes& a, const PhaseTimes& b) {
  return {a.neighbours - b.neighbours, a.operators - b.operators, a.ppe_assembly - b.ppe_assembly,
          a.ppe_solve - b.ppe_solve, a.rest - b.rest};
}

/// Scaling mode: every (size, thread count) pair timed in a fresh child process of this
/// executable (so that each has its own peak memory and cache state), `repeat` times; the
/// fastest repeat counts (on shared cores the slower ones measure the neighbours).
int run_scaling(const Options& o) {
  char exe[4096];
  const ssize_t len = readlink("/proc/self/exe", exe, sizeof exe - 1);
  if (len <= 0) {
    std::cerr << "isphbs_bench: cannot find its own executable\n";
    return 1;
  }
  exe[len] = '\0';
  const std::string tmp = "/tmp/isphbs_bench_scaling_" + std::to_string(getpid()) + ".json";
  nlohmann::ordered_json runs = nlohmann::ordered_json::array(), best = nlohmann::ordered_json::object();
  std::map<std::pair<long, int>, double> us;  // (size, threads) → fastest µs per particle-step
  for (long n : o.sizes)
    for (int t : o.thread_counts)
      for (int r = 0; r < o.repeat; ++r) {
        std::ostringstream cmd;
        cmd << '"' << exe << "\" --steps " << o.steps << " --warmup " << o.warmup << " --particles " << n
            << " --threads " << t << " --dt " << o.dt << " --json " << tmp;
        if (!o.case_file.empty()) cmd << " --case \"" << o.case_file << '"';
        if (o.seed_walls) cmd << " --seed-walls";
        cmd << " > /dev/null";
        if (std::system(cmd.str().c_str()) != 0) {
          std::cerr << "isphbs_bench: failed: " << cmd.str() << '\n';
          return 1;
        }
        std::ifstream in(tmp);
        const nlohmann::ordered_json j = nlohmann::ordered_json::parse(in);
        const double wall = j["wall_seconds"].get<double>(), cpu = j["cpu_seconds"].get<double>();
        nlohmann::ordered_json row = {{"target_fluid", n},
                                      {"particles", j["particles"]["total"]},
                                      {"threads", t},
                                      {"repeat", r},
                                      {"us_per_particle_step", j["us_per_particle_step"]},
                                      {"cpu_utilisation", cpu / (wall * t)},
                                      {"load_average_before", j["load_average_before"]},
                                      {"ppe_iterations_mean", j["ppe_iterations_mean"]},
                                      {"peak_memory_bytes_per_particle", j["peak_memory_bytes_per_particle"]},
                                      {"state_digest", j["state_digest"]}};
        const double total = j["us_per_particle_step"]["total"].get<double>();
        const auto key = std::make_pair(n, t);
        if (!us.count(key) || total < us[key]) us[key] = total;
        runs.push_back(row);
        if (o.json != "-")
          std::printf("%7ld fluid, %d thread%s, repeat %d: %.3f us/particle-step (CPU utilisation %.2f, load %.2f)\n", n,
                      t, t > 1 ? "s" : "", r, total, cpu / (wall * t), j["load_average_before"].get<double>());
      }
  std::remove(tmp.c_str());
  nlohmann::ordered_json summary = nlohmann::ordered_json::array();
  for (long n : o.sizes) {
    nlohmann::ordered_json s = {{"target_fluid", n}};
    for (int t : o.thread_counts) s["us_per_particle_step_" + std::to_string(t) + "_threads"] = us[{n, t}];
    if (o.thread_counts.size() > 1)
      s["speedup_" + std::to_string(o.thread_counts.back()) + "_vs_" + std::to_string(o.thread_counts.front())] =
          us[{n, o.thread_counts.front()}] / us[{n, o.thread_counts.back()}];
    summary.push_back(s);
  }
  nlohmann::ordered_json growth = nlohmann::ordered_json::object();
  if (o.sizes.size() > 1)
    for (int t : o.thread_counts)
      growth[std::to_string(t) + "_threads"] = us[{o.sizes.back(), t}] / us[{o.sizes.front(), t}] - 1.0;
  const nlohmann::ordered_json j = {{"runs", runs},
                                    {"fastest", summary},
                                    {"cost_growth_smallest_to_largest", growth},
                                    {"note", "fastest of the repeats; CPU utilisation well below 1 means shared cores"}};
  if (o.json == "-") {
    std::cout << j.dump(2) << '\n';
    return 0;
  }
  for (const auto& s : summary) std::printf("%s\n", s.dump().c_str());
  std::printf("cost growth %ld -> %ld: %s\n", o.sizes.front(), o.sizes.back(), growth.dump().c_str());
  if (!o.json.empty()) {
    std::ofstream out(o.json);
    out << j.dump(2) << '\n';
    if (!out) {
      std::cerr << "isphbs_bench: cannot write " << o.json << '\n';
      return 1;
    }
  }
  return 0;
}

}  // namespace

bool wants_step_timing(int argc, char** argv) {
  for (int i = 1; i < argc; ++i)
    if (!std::strcmp(argv[i], "--steps") || !std::strcmp(argv[i], "--particles") || !std::strcmp(argv[i], "--scaling"))
      return true;
  return false;
}

int run_step_timing(int argc, char** argv) {
  Options o;
  try {
    o = parse(argc, argv);
  } catch (const std::exception& e) {
    std::cerr << "isphbs_bench: " << e.what() << '\n';
    usage(std::cerr);
    return 2;
  }
  if (o.scaling) return run_scaling(o);
  if (o.threads > 0) omp_set_num_threads(o.threads);
  const int threads = omp_get_max_threads();

  const double rss_start = resident_bytes();  // executable, libraries, allocator
  const auto setup0 = std::chrono::steady_clock::now();
  const FluidParameters params = still_water_parameters(0.01, o.case_file);
  StillTank tank = make_still_tank(static_cast<std::size_t>(o.particles), params, o.seed_walls);
  ParticleSet& ps = tank.particles;
  IsphStep step(params);
  const auto warm0 = std::chrono::steady_clock::now();
  bool ok = true;
  std::vector<int> warmup_iterations;  // the first steps start from P = 0 on the walls
  for (long s = 0; s < o.warmup; ++s) {
    const StepReport r = step.advance(ps, o.dt);
    ok = ok && r.finite;
    warmup_iterations.push_back(r.solve.iterations);
  }
  const double setup_seconds = std::chrono::duration<double>(warm0 - setup0).count();
  const double warmup_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - warm0).count();

  // The peak so far includes the cold start (the first solve may fall back to UMFPACK);
  // reset it to see the steady-state peak of the timed steps separately.
  const double peak_warmup = peak_resident_bytes();
  const bool peak_reset = reset_peak_rss();

  const PhaseTimes before = step.times();
  long iterations = 0, fallbacks = 0, unconverged = 0;
  double max_speed = 0.0;
  const double load_before = load_average();
  const double cpu0 = cpu_seconds();
  const auto t0 = std::chrono::steady_clock::now();
  for (long s = 0; s < o.steps; ++s) {
    const StepReport r = step.advance(ps, o.dt);
    iterations += r.solve.iterations;
    fallbacks += r.direct_fallback;
    unconverged += !r.solve.converged;
    max_speed = std::max(max_speed, r.max_speed);
    ok = ok && r.finite;
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const double cpu = cpu_seconds() - cpu0;
  const PhaseTimes t = minus(step.times(), before);

  const double total = static_cast<double>(tank.total());
  const double particle_steps = total * static_cast<double>(o.steps);
  const double us = 1e6 / particle_steps;  // seconds → µs per particle-step
  const double phase_total = t.total();
  const double peak_timed = peak_resident_bytes();
  const double peak = std::max(peak_warmup, peak_timed);

  nlohmann::ordered_json j;
  j["scene"] = tank.describe();
  j["particles"] = {{"fluid", tank.fluid}, {"wall", tank.wall}, {"dummy", tank.dummy}, {"total", tank.total()}};
  j["threads"] = threads;
  j["steps"] = o.steps;
  j["warmup_steps"] = o.warmup;
  j["seed_walls"] = o.seed_walls;
  j["dt"] = o.dt;
  j["setup_seconds"] = setup_seconds;
  j["warmup_seconds"] = warmup_seconds;
  j["warmup_ppe_iterations"] = warmup_iterations;
  j["wall_seconds"] = wall;
  // CPU seconds / (wall × threads) well below 1 with a load above the thread count: the
  // cores were shared and the timings are pessimistic.
  j["cpu_seconds"] = cpu;
  j["load_average_before"] = load_before;
  j["load_average_after"] = load_average();
  // Per particle-step over all particles (fluid + wall + dummy); the fluid-only figure beside it.
  j["us_per_particle_step"] = {{"total", wall * us},
                               {"neighbours", t.neighbours * us},
                               {"operators", t.operators * us},
                               {"ppe_assembly", t.ppe_assembly * us},
                               {"ppe_solve", t.ppe_solve * us},
                               {"rest", t.rest * us}};
  // CPU time per particle-step (all threads): ≈ the wall figure × threads when the cores
  // were not shared; a lower bound of threads × uncontended wall time when they were.
  j["cpu_us_per_particle_step"] = cpu * us;
  j["us_per_fluid_particle_step"] = wall * 1e6 / (static_cast<double>(tank.fluid) * static_cast<double>(o.steps));
  j["share"] = {{"neighbours", t.neighbours / phase_total},
                {"operators", t.operators / phase_total},
                {"ppe_assembly", t.ppe_assembly / phase_total},
                {"ppe_solve", t.ppe_solve / phase_total},
                {"rest", t.rest / phase_total}};
  j["ppe_iterations_mean"] = static_cast<double>(iterations) / static_cast<double>(o.steps);
  j["ppe_unconverged_steps"] = unconverged;
  j["ppe_direct_fallbacks"] = fallbacks;
  j["max_speed"] = max_speed;
  j["finite"] = ok;
  j["state_digest"] = state_digest(ps);
  if (!o.state_out.empty()) {
    // Raw doubles: n, then x y of every position, u v of every velocity, every pressure.
    std::ofstream out(o.state_out, std::ios::binary);
    const double n = static_cast<double>(ps.size());
    out.write(reinterpret_cast<const char*>(&n), sizeof n);
    out.write(reinterpret_cast<const char*>(ps.position.data()), static_cast<std::streamsize>(ps.size() * sizeof(Vec2)));
    out.write(reinterpret_cast<const char*>(ps.velocity.data()), static_cast<std::streamsize>(ps.size() * sizeof(Vec2)));
    out.write(reinterpret_cast<const char*>(ps.pressure.data()), static_cast<std::streamsize>(ps.size() * sizeof(double)));
    if (!out) {
      std::cerr << "isphbs_bench: cannot write " << o.state_out << '\n';
      return 1;
    }
  }
  j["peak_memory_bytes"] = peak;
  j["peak_memory_bytes_per_particle"] = peak / total;
  // VmHWM over the timed steps only (null if it could not be reset).
  j["peak_memory_timed_bytes_per_particle"] = peak_reset ? nlohmann::ordered_json(peak_timed / total) : nullptr;
  // Where it goes, bytes per particle: the process before the tank is built (code,
  // libraries), the particle arrays, and the step's own storage (capacities, between
  // steps); the rest of the timed peak is transient (the PPE solver's vectors, per-thread
  // row buffers) and allocator slack.
  const StepMemory m = step.memory_use();
  const double known = rss_start + particle_bytes(ps) + static_cast<double>(m.total());
  j["memory_bytes_per_particle"] = {{"process_at_start", rss_start / total},
                                    {"particles", particle_bytes(ps) / total},
                                    {"neighbours", static_cast<double>(m.neighbours) / total},
                                    {"step_work_arrays", static_cast<double>(m.work_arrays) / total},
                                    {"ppe_system", static_cast<double>(m.ppe_system) / total},
                                    {"transient_and_slack_timed", (peak_timed - known) / total},
                                    {"peak_timed", peak_timed / total},
                                    {"peak_with_cold_start", peak / total}};

  if (o.json == "-") {
    std::cout << j.dump(2) << '\n';
  } else {
    std::printf("%s\n", tank.describe().c_str());
    std::printf("threads %d, %ld steps of dt = %g s after %ld warm-up steps, %.3f s wall, %.3f s CPU (load %.2f)\n",
                threads, o.steps, o.dt, o.warmup, wall, cpu, load_before);
    std::printf("setup %.2f s, warm-up %.2f s (PPE iterations:", setup_seconds, warmup_seconds);
    for (int it : warmup_iterations) std::printf(" %d", it);
    std::printf(")\n");
    std::printf("us per particle-step: %.4f total (%.4f per fluid particle-step; CPU %.4f)\n", wall * us,
                j["us_per_fluid_particle_step"].get<double>(), cpu * us);
    const std::pair<const char*, double> phases[] = {{"neighbours", t.neighbours},
                                                     {"operators", t.operators},
                                                     {"ppe_assembly", t.ppe_assembly},
                                                     {"ppe_solve", t.ppe_solve},
                                                     {"rest", t.rest}};
    for (const auto& [name, sec] : phases)
      std::printf("  %-13s %8.4f us  %5.1f %%\n", name, sec * us, 100.0 * sec / phase_total);
    std::printf("PPE iterations per step: %.2f (unconverged %ld, direct fallbacks %ld); max |u| %.3g m/s%s\n",
                j["ppe_iterations_mean"].get<double>(), unconverged, fallbacks, max_speed, ok ? "" : "  NON-FINITE");
    std::printf("state digest %s\n", j["state_digest"].get<std::string>().c_str());
    std::printf("peak memory (VmHWM): %.1f MB, %.0f bytes per particle", peak / 1048576.0, peak / total);
    if (peak_reset) std::printf("; timed steps only: %.1f MB, %.0f bytes per particle", peak_timed / 1048576.0, peak_timed / total);
    std::printf("\n");
    if (!o.json.empty()) {
      std::ofstream out(o.json);
      out << j.dump(2) << '\n';
      if (!out) {
        std::cerr << "isphbs_bench: cannot write " << o.json << '\n';
        return 1;
      }
    }
  }
  return ok ? 0 : 1;
}

}  // namespace isphbs::bench
