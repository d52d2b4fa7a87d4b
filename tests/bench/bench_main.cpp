// isphbs_bench: performance of the fluid core on a still tank (tests/bench/still_tank.h).
//
//   isphbs_bench [--benchmark_filter=...]          Google Benchmark micro-benchmarks:
//       BM_NeighbourSearch/N   CellGrid::build + CellGrid::neighbours
//       BM_IsphAdvance/N       one full IsphStep::advance at dt = 1e-3
//     N = target fluid particles (20k, 80k, 320k; dx = 0.01, L = 2.5 H). items/s and the
//     counter us_per_particle_step count particle-steps over all particles (fluid + wall
//     + dummy). Threads: OMP_NUM_THREADS.
//   isphbs_bench --steps N --particles P [--threads T] [--json FILE]
//       whole-step timing mode (tests/bench/step_timing.h): phases, PPE iterations, peak
//       memory per particle and its breakdown, state digest.
//   isphbs_bench --scaling [--sizes 20000,80000,320000] [--thread-counts 1,2] [--repeat R]
//       the timing mode for every size and thread count, each in a child process.
//
// Recommended: OMP_WAIT_POLICY=passive. libgomp's default spin-wait lets idle workers burn
// the cores between parallel regions, which distorts timings when cores are shared.
// Not registered with ctest.
#include <benchmark/benchmark.h>
#include <omp.h>

#include <map>
#include <memory>

#include "fluid/isph_step.h"
#include "fluid/neighbour_search.h"
#include "tests/bench/step_timing.h"
#include "tests/bench/still_tank.h"

namespace isphbs::bench {
namespace {

constexpr double kDx = 0.01, kDt = 1.0e-3;

const FluidParameters& parameters() {
  static const FluidParameters p = still_water_parameters(kDx);
  return p;
}

/// Tanks are built once per size and shared by the benchmarks. Walls are seeded
/// hydrostatically too, so that the warm-up steps do not pay the cold-start PPE solve.
const StillTank& tank(std::size_t n) {
  static std::map<std::size_t, std::unique_ptr<StillTank>> cache;
  auto& slot = cache[n];
  if (!slot) slot = std::make_unique<StillTank>(make_still_tank(n, parameters(), /*seed_walls=*/true));
  return *slot;
}

void set_counters(benchmark::State& state, const StillTank& t) {
  const double total = static_cast<double>(t.total());
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(t.total()));
  // 1 / (1e-6 · particles · iterations / s) = µs per particle-step.
  state.counters["us_per_particle_step"] =
      benchmark::Counter(1e-6 * total, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
  state.counters["fluid"] = static_cast<double>(t.fluid);
  state.counters["total"] = total;
  state.counters["threads"] = omp_get_max_threads();
}

void BM_NeighbourSearch(benchmark::State& state) {
  const StillTank& t = tank(static_cast<std::size_t>(state.range(0)));
  const double radius = search_skin * parameters().kernel.support();
  CellGrid grid;
  NeighbourList list;
  grid.build(t.particles.position, radius);  // size the buffers once, as in a run
  grid.neighbours(t.particles.position, list);
  for (auto _ : state) {
    grid.build(t.particles.position, radius);
    grid.neighbours(t.particles.position, list);
    benchmark::DoNotOptimize(list.index.data());
    benchmark::ClobberMemory();
  }
  set_counters(state, t);
  state.counters["neighbours_per_particle"] =
      static_cast<double>(list.index.size()) / static_cast<double>(t.total());
}

void BM_IsphAdvance(benchmark::State& state) {
  const StillTank& t = tank(static_cast<std::size_t>(state.range(0)));
  ParticleSet ps = t.particles;
  IsphStep step(parameters());
  for (int s = 0; s < 2; ++s) step.advance(ps, kDt);  // allocate work arrays, settle warm start
  const PhaseTimes before = step.times();
  double iterations = 0.0;
  for (auto _ : state) {
    const StepReport r = step.advance(ps, kDt);
    iterations += r.solve.iterations;
    benchmark::DoNotOptimize(r.max_speed);
  }
  set_counters(state, t);
  const double n = static_cast<double>(state.iterations());
  const PhaseTimes& after = step.times();
  state.counters["ppe_iterations"] = iterations / n;
  const double us = 1e6 / (n * static_cast<double>(t.total()));
  state.counters["us_neighbours"] = (after.neighbours - before.neighbours) * us;
  state.counters["us_operators"] = (after.operators - before.operators) * us;
  state.counters["us_ppe_assembly"] = (after.ppe_assembly - before.ppe_assembly) * us;
  state.counters["us_ppe_solve"] = (after.ppe_solve - before.ppe_solve) * us;
  state.counters["us_rest"] = (after.rest - before.rest) * us;
}

BENCHMARK(BM_NeighbourSearch)->Arg(20000)->Arg(80000)->Arg(320000)->UseRealTime()->Unit(benchmark::kMillisecond);
BENCHMARK(BM_IsphAdvance)->Arg(20000)->Arg(80000)->Arg(320000)->UseRealTime()->Unit(benchmark::kMillisecond)
    ->MinTime(2.0);

}  // namespace
}  // namespace isphbs::bench

int main(int argc, char** argv) {
  if (isphbs::bench::wants_step_timing(argc, argv)) return isphbs::bench::run_step_timing(argc, argv);
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
