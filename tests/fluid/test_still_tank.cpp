// A still tank advanced with IsphStep (fluid/isph_step.h): the whole projection step —
// neighbours, prediction, free-surface detection, PPE, correction, shifting — must keep
// water at rest under hydrostatic pressure, and give the same numbers on 1 and 2 threads.
#include <gtest/gtest.h>
#include <omp.h>

#include <chrono>
#include <cmath>
#include <iostream>
#include <string>
#include <vector>

#include "fluid/fluid_fill.h"
#include "fluid/isph_step.h"
#include "fluid/particles.h"
#include "fluid/polyline.h"
#include "fluid/wall_particles.h"

namespace isphbs {
namespace {

constexpr double kL = 0.4, kD = 0.2, kDx = 0.01;
// Δt = 2 ms, well below the acceleration limit 0.25 √(h/g) = 9.1 ms of method.md §7 (the
// CFL limit is inactive at rest). 100 steps: ~0.3 s per run on an idle machine.
constexpr double kDt = 0.002, kDuration = 0.2;

FluidParameters tank_parameters() {
  FluidParameters p;  // ρ = 1000, g = −9.81 ŷ, Wendland C2, shifting A = 2, BiCGSTAB/Jacobi 1e-8
  p.dx = kDx;
  p.kernel = Kernel(Kernel::Type::wendland_c2, 1.3 * kDx);
  return p;
}

/// 0.4 m × 0.2 m of water on a 40 × 20 lattice in a tank whose walls rise 5 dx above it.
ParticleSet still_tank(const FluidParameters& p) {
  ParticleSet ps;
  const std::vector<Vec2> wall = {{0.0, kD + 5 * kDx}, {0.0, 0.0}, {kL, 0.0}, {kL, kD + 5 * kDx}};
  add_wall_particles(ps, WallSpec{wall, false}, kDx, dummy_layers_for(p.kernel.support(), kDx));
  auto fluid = fill_box({0.0, 0.0}, {kL, kD}, kDx, std::nullopt);
  clip(fluid, [&](const Vec2& x) { return signed_distance(x, wall, false); }, wall_clearance_fraction * kDx);
  for (const Vec2& x : fluid) ps.add(Kind::fluid, x);
  return ps;
}

struct TankRun {
  ParticleSet ps;
  int steps = 0;
  bool all_converged = true, all_finite = true;
  double max_speed = 0.0;  ///< max over fluid and over all steps
  int min_free_surface = 1 << 30, max_free_surface = 0;
};

/// Hydrostatic initial state: P = ρg(D − y) and ∇P = ρg on the fluid, as the previous
/// step would have left them.
void set_hydrostatic(ParticleSet& ps, const FluidParameters& p) {
  for (std::size_t i = 0; i < ps.size(); ++i)
    if (is_fluid(ps.kind[i])) {
      ps.pressure[i] = p.density * -p.gravity.y() * (kD - ps.position[i].y());
      ps.pressure_gradient[i] = p.density * p.gravity;
    }
}

TankRun run_still_tank(int threads, bool hot_start = false) {
  const int saved = omp_get_max_threads();
  omp_set_num_threads(threads);
  const FluidParameters p = tank_parameters();
  TankRun r;
  r.ps = still_tank(p);
  if (hot_start) set_hydrostatic(r.ps, p);
  IsphStep step(p);
  const int n = static_cast<int>(std::lround(kDuration / kDt));
  for (int s = 0; s < n; ++s) {
    const StepReport rep = step.advance(r.ps, kDt);
    r.all_converged = r.all_converged && rep.solve.converged;
    r.all_finite = r.all_finite && rep.finite;
    r.max_speed = std::max(r.max_speed, rep.max_speed);
    r.min_free_surface = std::min(r.min_free_surface, rep.free_surface);
    r.max_free_surface = std::max(r.max_free_surface, rep.free_surface);
    ++r.steps;
  }
  omp_set_num_threads(saved);
  return r;
}

/// rms of (P − ρg(D − y)) over the fluid, relative to the rms of ρg(D − y).
double hydrostatic_rms_error(const ParticleSet& ps, const FluidParameters& p) {
  double err = 0.0, ref = 0.0;
  for (std::size_t i = 0; i < ps.size(); ++i) {
    if (!is_fluid(ps.kind[i])) continue;
    const double exact = p.density * -p.gravity.y() * (kD - ps.position[i].y());
    err += std::pow(ps.pressure[i] - exact, 2);
    ref += exact * exact;
  }
  return std::sqrt(err / ref);
}

TEST(StillTank, StaysAtRestUnderHydrostaticPressureAndIsThreadCountIndependent) {
  const auto t0 = std::chrono::steady_clock::now();
  const FluidParameters p = tank_parameters();
  const TankRun one = run_still_tank(1);
  const TankRun two = run_still_tank(2);
  ASSERT_EQ(one.steps, 100);
  EXPECT_TRUE(one.all_converged);
  EXPECT_TRUE(one.all_finite);

  // Exactly the top row (40 particles) is free surface at every step: no interior
  // particle is misdetected (the classic ISPH noise source, method.md §3).
  EXPECT_EQ(one.min_free_surface, 40);
  EXPECT_EQ(one.max_free_surface, 40);

  // Hydrostatics: the PPE reproduces ρgd exactly on the initial lattice (test_ppe); after
  // 0.2 s the pressure may deviate by 0.5 % rms at most — the bound asked for (observed
  // 1e-5, the residue of the corner disturbance below).
  const double e_p = hydrostatic_rms_error(one.ps, p);
  EXPECT_LT(e_p, 0.005);

  // Particles stay on their lattice sites: no collapse, settling or drift. Observed max
  // displacement 0.016 dx; bound 0.05 dx (a spurious current at the 1e-3 √(gD) bound for
  // 0.2 s would move a particle 0.03 dx).
  const TankRun start{still_tank(p)};
  double moved = 0.0;
  for (std::size_t i = 0; i < one.ps.size(); ++i)
    moved = std::max(moved, (one.ps.position[i] - start.ps.position[i]).norm());
  EXPECT_LT(moved, 0.05 * kDx);

  // At rest: spurious currents below 1e-3 √(gD) = 1.4 mm/s at every step. Observed
  // 3.6e-4 √(gD), all of it at the two top-corner particles beside the side walls, excited
  // in the first step (see HotStartIsAtRestToSolverTolerance) and ∝ Δt (7.2e-4 at 4 ms).
  const double u_ref = std::sqrt(-p.gravity.y() * kD);
  EXPECT_LT(one.max_speed, 1e-3 * u_ref);

  // The floor carries the weight of the water: wall pressure on the floor away from the
  // corners within 1 % of ρgD (the wall rows are what a body feels, method.md §4;
  // observed 2e-4).
  double floor_err = 0.0;
  int floor_count = 0;
  for (std::size_t i = 0; i < one.ps.size(); ++i)
    if (one.ps.kind[i] == Kind::wall && std::abs(one.ps.position[i].y()) < 1e-12 &&
        one.ps.position[i].x() > 2 * kDx && one.ps.position[i].x() < kL - 2 * kDx) {
      floor_err = std::max(floor_err, std::abs(one.ps.pressure[i] / (p.density * 9.81 * kD) - 1.0));
      ++floor_count;
    }
  EXPECT_GT(floor_count, 30);
  EXPECT_LT(floor_err, 0.01);

  // Thread-count independence: every loop writes per-particle results, the only
  // reductions are max/&&/integer sums, and Eigen's row-major mat-vec is row-parallel, so
  // the two runs must agree to round-off; 1e-12 relative to each field's scale (asked
  // for) — in practice they are bit-identical.
  ASSERT_EQ(two.ps.size(), one.ps.size());
  double dp = 0.0, dxp = 0.0, du = 0.0;
  for (std::size_t i = 0; i < one.ps.size(); ++i) {
    dp = std::max(dp, std::abs(one.ps.pressure[i] - two.ps.pressure[i]));
    dxp = std::max(dxp, (one.ps.position[i] - two.ps.position[i]).norm());
    du = std::max(du, (one.ps.velocity[i] - two.ps.velocity[i]).norm());
    EXPECT_EQ(one.ps.free_surface[i], two.ps.free_surface[i]);
  }
  EXPECT_LE(dp, 1e-12 * p.density * 9.81 * kD);
  EXPECT_LE(dxp, 1e-12 * kL);
  EXPECT_LE(du, 1e-12 * u_ref);

  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  RecordProperty("hydrostatic_rms_error", std::to_string(e_p));
  RecordProperty("max_speed_over_sqrt_gD", std::to_string(one.max_speed / u_ref));
  RecordProperty("floor_pressure_error", std::to_string(floor_err));
  RecordProperty("max_displacement_over_dx", std::to_string(moved / kDx));
  RecordProperty("seconds", std::to_string(seconds));
  std::cout << "still tank: pressure rms error " << e_p << ", max |u|/sqrt(gD) " << one.max_speed / u_ref
            << ", max displacement/dx " << moved / kDx
            << ", floor pressure error " << floor_err << ", thread differences P " << dp << " x " << dxp
            << " u " << du << ", " << seconds << " s\n";
}

TEST(StillTank, HotStartIsAtRestToSolverTolerance) {
  // Started from the hydrostatic state the previous step would have produced, the step
  // has nothing to correct: u* = gΔt everywhere (walls included, eq. 18), ∇·u* = 0, the PPE
  // returns ρg(D − y) exactly (every row is exact for linear P) and the SFDI gradient gives
  // back ρg. What remains is the PPE solver tolerance (relative residual 1e-8): an error
  // of ~1e-8·κ in P, observed max |u| = 1.4e-9 √(gD) and pressure rms error 3e-11.
  // Bounds: 1e-6 √(gD) and 1e-6 — three orders of magnitude above round-off, three below
  // the cold-start disturbance (3.6e-4), so a step that is not exactly still fails.
  //
  // The cold start (pressure_gradient = 0) differs only in the first step's free-surface
  // normal at the two top-corner particles, which falls back to −∇C/|∇C|; ∇C is tilted
  // there (the dry wall above the water line is excluded), so eq. (15) sets P = δρg·n_y
  // 10.6 % low (43.84 Pa instead of 49.05 Pa) and kicks those particles by ≈ 2 % g·Δt.
  const FluidParameters p = tank_parameters();
  const TankRun hot = run_still_tank(1, true);
  EXPECT_TRUE(hot.all_converged);
  const double u_ref = std::sqrt(-p.gravity.y() * kD);
  EXPECT_LT(hot.max_speed, 1e-6 * u_ref);
  const double e_p = hydrostatic_rms_error(hot.ps, p);
  EXPECT_LT(e_p, 1e-6);
  std::cout << "hot-start still tank: max |u|/sqrt(gD) " << hot.max_speed / u_ref << ", pressure rms error " << e_p << "\n";
}

}  // namespace
}  // namespace isphbs
