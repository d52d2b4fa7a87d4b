// Unit tests of the PPE assembly (fluid/ppe_assembly.h) and of the pressure solvers
// (fluid/pressure_solver.h), docs/method.md §2–§4: hydrostatics must be reproduced to
// round-off on any geometry (every row is exact for linear pressure), and a manufactured
// solution must converge as dx is refined.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "fluid/fluid_fill.h"
#include "fluid/fluid_parameters.h"
#include "fluid/neighbour_search.h"
#include "fluid/particles.h"
#include "fluid/polyline.h"
#include "fluid/ppe_assembly.h"
#include "fluid/pressure_solver.h"
#include "fluid/sfdi.h"
#include "fluid/sph_operators.h"
#include "fluid/wall_particles.h"

namespace isphbs {
namespace {

constexpr double kRho = 1000.0;
constexpr double kG = 9.81;
constexpr double kHOverDx = 1.3;
constexpr double kDt = 1e-3;  // only scales the source: Δt/ρ·∇²P in, ∇²P back

Mat2 rotation(double theta) {
  Mat2 r;
  r << std::cos(theta), -std::sin(theta), std::sin(theta), std::cos(theta);
  return r;
}

/// An open tank: walls from `wall` (a polyline, fluid on its left, i.e. traversed
/// down the left wall, along the floor, up the right wall), fluid from a lattice filling
/// [0, L] × [0, D] clipped to the wall clearance, the top row at D − dx/2 marked as free
/// surface (P = 0 at y = D). Everything is then rotated by `theta` about the origin.
struct Tank {
  FluidParameters params;
  ParticleSet ps;
  std::vector<Vec2> surface_normal;
  Mat2 rot = Mat2::Identity();
  double depth = 0.0;
  /// Unrotated coordinates of particle i (the frame the fields are defined in).
  Vec2 local(std::size_t i) const { return rot.transpose() * ps.position[i]; }
};

Tank make_tank(double L, double D, double dx, const std::vector<Vec2>& wall, double theta = 0.0,
               double jitter = 0.0, unsigned seed = 1) {
  Tank t;
  t.depth = D;
  t.rot = rotation(theta);
  t.params.dx = dx;
  t.params.kernel = Kernel(Kernel::Type::wendland_c2, kHOverDx * dx);
  t.params.density = kRho;
  t.params.gravity = t.rot * Vec2(0.0, -kG);
  std::vector<Vec2> v;
  for (const Vec2& p : wall) v.push_back(t.rot * p);
  add_wall_particles(t.ps, WallSpec{v, false}, dx, dummy_layers_for(t.params.kernel.support(), dx));
  auto fluid = fill_box({0.0, 0.0}, {L, D}, dx, std::nullopt);
  clip(fluid, [&](const Vec2& x) { return signed_distance(x, wall, false); }, wall_clearance_fraction * dx);
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-jitter, jitter);
  t.surface_normal.assign(t.ps.size(), Vec2::Zero());
  for (Vec2 x : fluid) {
    const bool top = x.y() > D - dx;
    // Jitter, but keep the top row on y = D − dx/2 (its P = 0 point must lie on y = D)
    // and keep the wall clearance (0.25 dx here) so no particle sits on a wall.
    if (jitter > 0.0) {
      for (int attempt = 0; attempt < 100; ++attempt) {
        const Vec2 y = x + dx * Vec2(u(rng), top ? 0.0 : u(rng));
        if (signed_distance(y, wall, false) > 0.25 * dx && (top || y.y() < D - 0.5 * dx)) { x = y; break; }
      }
    }
    const std::size_t id = t.ps.add(Kind::fluid, t.rot * x);
    t.ps.free_surface[id] = top;
    t.surface_normal.push_back(top ? Vec2(t.rot * Vec2(0.0, 1.0)) : Vec2::Zero());
  }
  return t;
}

std::vector<Vec2> box_walls(double L, double D, double extra) {
  return {{0.0, D + extra}, {0.0, 0.0}, {L, 0.0}, {L, D + extra}};
}

/// Everything assemble_ppe reads besides the particles, built as IsphStep does.
struct Assembly {
  std::vector<Vec2> x;
  std::vector<double> divergence;
  std::vector<SfdiMoment> moment;
  std::vector<std::uint8_t> active;
  std::vector<Vec2> wall_gradient;
  NeighbourList neighbours;
  PpeSystem system;
};

void assemble(const Tank& t, const std::function<double(const Vec2&)>& laplacian_p, Assembly& a) {
  const ParticleSet& ps = t.ps;
  const std::size_t n = ps.size();
  const double dx = t.params.dx;
  a.x = ps.position;
  CellGrid grid;
  grid.build(a.x, 1.1 * t.params.kernel.support());
  grid.neighbours(a.x, a.neighbours);
  // Contact (eq. 19): a wall is active when fluid stands within contact_distance_fraction·dx;
  // a dummy follows its wall particle.
  a.active.assign(n, 1);
  for (std::size_t i = 0; i < n; ++i) {
    if (!is_wall(ps.kind[i])) continue;
    bool wet = false;
    for (int j : a.neighbours.of(i))
      wet = wet || (is_fluid(ps.kind[static_cast<std::size_t>(j)]) &&
                    (a.x[static_cast<std::size_t>(j)] - a.x[i]).norm() < contact_distance_fraction * dx);
    a.active[i] = wet;
  }
  for (std::size_t i = 0; i < n; ++i)
    if (is_dummy(ps.kind[i])) a.active[i] = ps.wall_of[i] >= 0 && a.active[static_cast<std::size_t>(ps.wall_of[i])];
  a.moment.assign(n, SfdiMoment{});
  for (std::size_t i = 0; i < n; ++i) {
    const Kind ki = ps.kind[i];
    if (is_dummy(ki)) continue;
    a.moment[i] = sfdi_moment(a.x[i], a.x, a.neighbours.of(i), t.params.kernel, [&](int j) {
      const auto js = static_cast<std::size_t>(j);
      return a.active[js] && sfdi_uses(ki, ps.kind[js]);
    });
  }
  // The PPE source: ρ∇·u*/Δt = ∇²P, so ∇·u* = (Δt/ρ)∇²P.
  a.divergence.assign(n, 0.0);
  for (std::size_t i = 0; i < n; ++i)
    if (is_fluid(ps.kind[i]) && !ps.free_surface[i]) a.divergence[i] = kDt / kRho * laplacian_p(t.local(i));
  // Fluid at rest: the wall gradient (16) is ρ(g − a_w), the impermeability term is zero.
  a.wall_gradient.assign(n, Vec2::Zero());
  for (std::size_t i = 0; i < n; ++i)
    if (is_wall(ps.kind[i]))
      a.wall_gradient[i] = wall_pressure_gradient(t.params, ps.normal[i], ps.acceleration[i], ps.velocity[i],
                                                  Vec2::Zero(), kDt);
  assemble_ppe(PpeInputs{ps, a.x, a.divergence, {}, t.surface_normal, a.moment, a.active, a.wall_gradient, a.neighbours},
               t.params, kDt, a.system);
}

/// Solves the assembled system from a zero guess; returns pressure by particle (dummies 0).
std::vector<double> solve(const Assembly& a, std::size_t n, const std::string& method,
                          const std::string& preconditioner, SolveReport* report = nullptr) {
  PressureSolverSettings s;
  s.method = method;
  s.preconditioner = preconditioner;
  s.tolerance = 1e-12;
  s.max_iterations = 20000;
  auto solver = PressureSolver::create(s);
  Eigen::VectorXd x = Eigen::VectorXd::Zero(a.system.rhs.size());
  const SolveReport r = solver->solve(a.system.matrix, a.system.rhs, x);
  if (report) *report = r;
  std::vector<double> p(n, 0.0);
  for (std::size_t k = 0; k < a.system.particle_of.size(); ++k)
    p[static_cast<std::size_t>(a.system.particle_of[k])] = x[static_cast<Eigen::Index>(k)];
  return p;
}

/// Largest row residual of the exact pressure, each row relative to the size of its own
/// terms Σₖ|Aᵢₖ pₖ| + |bᵢ| (so that round-off, not the row scaling, sets the yardstick).
double exact_row_residual(const Assembly& a, const std::function<double(std::size_t)>& p_exact) {
  const SparseMatrixR& m = a.system.matrix;
  double worst = 0.0;
  for (Eigen::Index r = 0; r < m.rows(); ++r) {
    double sum = -a.system.rhs[r], scale = std::abs(a.system.rhs[r]);
    for (SparseMatrixR::InnerIterator it(m, r); it; ++it) {
      const double term = it.value() * p_exact(static_cast<std::size_t>(a.system.particle_of[static_cast<std::size_t>(it.col())]));
      sum += term;
      scale += std::abs(term);
    }
    worst = std::max(worst, std::abs(sum) / scale);
  }
  return worst;
}

/// The BiCGSTAB variants, with hypre's BoomerAMG when the build has it.
std::vector<std::pair<std::string, std::string>> iterative_solvers() {
  return {{"bicgstab", "jacobi"}, {"bicgstab", "ilu"}, {"bicgstab", "ilu0"},
#ifdef ISPHBS_HAVE_HYPRE
          {"bicgstab", "boomeramg"},
#endif
  };
}

struct HydrostaticCase {
  std::string name;
  std::vector<Vec2> wall;
  double theta, jitter;
};

TEST(Ppe, HydrostaticPressureIsReproducedToSolverToleranceOnEveryGeometryAndSolver) {
  const double L = 0.4, D = 0.2, dx = 0.01, extra = 3 * dx;
  const std::vector<HydrostaticCase> cases = {
      {"lattice", box_walls(L, D, extra), 0.0, 0.0},
      {"lattice, tank and gravity rotated 30 deg", box_walls(L, D, extra), 0.5235987755982988, 0.0},
      {"jittered", box_walls(L, D, extra), 0.0, 0.3},
      {"jittered, rotated -70 deg", box_walls(L, D, extra), -1.2217304763960306, 0.3},
      {"sloping floor", {{0.0, D + extra}, {0.0, 0.0}, {L, 0.13}, {L, D + extra}}, 0.0, 0.0},
      {"sloping floor, jittered", {{0.0, D + extra}, {0.0, 0.0}, {L, 0.13}, {L, D + extra}}, 0.0, 0.3},
      {"stepped floor", {{0.0, D + extra}, {0.0, 0.0}, {0.2, 0.0}, {0.2, 0.08}, {L, 0.08}, {L, D + extra}}, 0.0, 0.0},
      {"stepped floor off-lattice, jittered",
       {{0.0, D + extra}, {0.0, 0.0}, {0.213, 0.0}, {0.213, 0.071}, {L, 0.071}, {L, D + extra}}, 0.2, 0.25},
  };
  std::vector<std::pair<std::string, std::string>> solvers = iterative_solvers();
  solvers.emplace_back("umfpack", "none");
  // Each geometry twice: with the default wall-row quality, and with fluid.wall_row_quality
  // = 1, which replaces every wall row with a negative coefficient (the water-line wall at
  // least, q = 0.34) by the extrapolation (16c) — exact for hydrostatics too.
  for (const HydrostaticCase& c : cases) {
    for (const double quality : {FluidParameters{}.wall_row_quality, 1.0}) {
      SCOPED_TRACE(c.name + ", wall_row_quality " + std::to_string(quality));
      Tank t = make_tank(L, D, dx, c.wall, c.theta, c.jitter);
      t.params.wall_row_quality = quality;
      Assembly a;
      assemble(t, [](const Vec2&) { return 0.0; }, a);
      // Every wet row has a regular SFDI stencil, and the walls above the water are dry.
      EXPECT_EQ(a.system.singular_rows, 0);
      EXPECT_GT(a.system.dry_walls, 0);
      if (quality == 1.0) {
        EXPECT_GT(a.system.extrapolated_walls, 0);
      }
      // P = ρ g (D − y) in the tank frame, ρ g·(x − x_s) in the rotated one.
      const auto p_exact = [&](std::size_t i) { return kRho * kG * (D - t.local(i).y()); };
      // Each row holds exactly for linear P: SFDI and the corrected Laplacian are exact for
      // linear fields, the dummy extrapolation (17) is exact for hydrostatics, and P vanishes
      // at xᵢ + δn of every free-surface particle. So the exact pressure satisfies every row
      // to round-off: ~100 terms of relative error 1.1e-16 each (observed ≤ 6e-15); bound 1e-12.
      // Dry walls (above the water line) carry P = 0 by design.
      EXPECT_LT(exact_row_residual(a, [&](std::size_t k) { return a.active[k] ? p_exact(k) : 0.0; }), 1e-12);
      for (const auto& [method, pre] : solvers) {
        SCOPED_TRACE(method + "/" + pre);
        SolveReport report;
        const auto p = solve(a, t.ps.size(), method, pre, &report);
        EXPECT_TRUE(report.converged) << "residual " << report.residual << " after " << report.iterations;
        // Solved to a relative residual of 1e-12 (UMFPACK: backward stable); the error in P
        // is at most κ(A)·1e-12, observed ≤ 5e-13 ρgD on these 600–900-unknown systems.
        // Bound: 1e-9 ρgD, which a single wrong coefficient anywhere would exceed by orders.
        double worst = 0.0;
        for (std::size_t i = 0; i < t.ps.size(); ++i)
          if (!is_dummy(t.ps.kind[i]) && a.active[i]) worst = std::max(worst, std::abs(p[i] - p_exact(i)));
        EXPECT_LT(worst, 1e-9 * kRho * kG * D);
      }
    }
  }
}

TEST(Ppe, ClosedBoxHasOnlyNeumannRowsSoPressureIsDefinedUpToAConstant) {
  // A closed loop with the fluid inside is traversed counter-clockwise (fluid on the
  // left). With walls all round and no free surface every row is a Neumann or Laplacian
  // row, so constants lie in the null space: A·1 = 0 and hydrostatic + any constant
  // satisfies every row. This is why the tests above use an open tank, whose free-surface
  // rows fix the level.
  const double L = 0.2, D = 0.1, dx = 0.01;
  Tank t;
  t.params.dx = dx;
  t.params.kernel = Kernel(Kernel::Type::wendland_c2, kHOverDx * dx);
  const std::vector<Vec2> loop = {{0.0, 0.0}, {L, 0.0}, {L, D}, {0.0, D}};
  add_wall_particles(t.ps, WallSpec{loop, true}, dx, dummy_layers_for(t.params.kernel.support(), dx));
  for (std::size_t i = 0; i < t.ps.size(); ++i)
    if (is_wall(t.ps.kind[i])) {  // normals point into the box
      EXPECT_GT(t.ps.normal[i].dot(Vec2(0.5 * L, 0.5 * D) - t.ps.position[i]), 0.0);
      EXPECT_NEAR(t.ps.normal[i].norm(), 1.0, 1e-14);
    }
  for (const Vec2& x : fill_box({0.0, 0.0}, {L, D}, dx, std::nullopt)) t.ps.add(Kind::fluid, x);
  t.surface_normal.assign(t.ps.size(), Vec2::Zero());
  Assembly a;
  assemble(t, [](const Vec2&) { return 0.0; }, a);
  EXPECT_EQ(a.system.singular_rows, 0);
  EXPECT_EQ(a.system.dry_walls, 0);
  // Row sums vanish to round-off (each relative to Σ|Aᵢₖ|; ~100 terms: bound 1e-12).
  double worst = 0.0;
  for (Eigen::Index r = 0; r < a.system.matrix.rows(); ++r) {
    double sum = 0.0, abs_sum = 0.0;
    for (SparseMatrixR::InnerIterator it(a.system.matrix, r); it; ++it) { sum += it.value(); abs_sum += std::abs(it.value()); }
    worst = std::max(worst, std::abs(sum) / abs_sum);
  }
  EXPECT_LT(worst, 1e-12);
  for (double c : {0.0, 1234.5})
    EXPECT_LT(exact_row_residual(a, [&](std::size_t k) { return c + kRho * kG * (D - t.ps.position[k].y()); }), 1e-12);
}

/// A smooth manufactured pressure in the tank frame, P = ρgD [(1 − y/D) + εH φH + εQ Q/c]:
///   φH = sin(πx/L + 0.3) sinh(π(D − y)/L)/sinh(πD/L)  — harmonic, 0 at y = D, with
///        non-zero normal derivative on all three walls;
///   Q  = cos(πx/L) cos(πy/2D)  — ∇²Q = −π²(1/L² + 1/4D²) Q, Q = 0 at y = D and
///        ∂Q/∂n = 0 on the walls (so Q only enters through the PPE source).
/// `c` rescales the Q part: the discrete solution of the problem with source ∇²P (c = 1)
/// converges to the field with c = c₀ when the discrete Laplacian is c₀∇² + o(1).
struct Manufactured {
  double L, D, eps_h, eps_q, c = 1.0;
  double scale() const { return kRho * kG * D; }
  double phi_h(const Vec2& x) const {
    return std::sin(M_PI * x.x() / L + 0.3) * std::sinh(M_PI * (D - x.y()) / L) / std::sinh(M_PI * D / L);
  }
  Vec2 grad_phi_h(const Vec2& x) const {
    const double k = M_PI / L, s = std::sinh(k * D);
    return {k * std::cos(k * x.x() + 0.3) * std::sinh(k * (D - x.y())) / s,
            -k * std::sin(k * x.x() + 0.3) * std::cosh(k * (D - x.y())) / s};
  }
  double q(const Vec2& x) const { return std::cos(M_PI * x.x() / L) * std::cos(0.5 * M_PI * x.y() / D); }
  Vec2 grad_q(const Vec2& x) const {
    return {-M_PI / L * std::sin(M_PI * x.x() / L) * std::cos(0.5 * M_PI * x.y() / D),
            -0.5 * M_PI / D * std::cos(M_PI * x.x() / L) * std::sin(0.5 * M_PI * x.y() / D)};
  }
  double p(const Vec2& x) const { return scale() * ((1.0 - x.y() / D) + eps_h * phi_h(x) + eps_q / c * q(x)); }
  Vec2 grad_p(const Vec2& x) const {
    return scale() * (Vec2(0.0, -1.0 / D) + eps_h * grad_phi_h(x) + eps_q / c * grad_q(x));
  }
  /// ∇²P of the c = 1 field (the source fed to the PPE).
  double laplacian(const Vec2& x) const {
    return scale() * eps_q * -M_PI * M_PI * (1.0 / (L * L) + 0.25 / (D * D)) * q(x);
  }
};

/// The discrete Laplacian's factor c₀ on a full lattice, read off the assembled matrix:
/// the fluid row of the particle nearest the tank centre applied to |x − x_c|² (∇² = 4).
double laplacian_factor(const Tank& t, const Assembly& a, const Vec2& centre) {
  std::size_t ic = 0;
  for (std::size_t i = 0; i < t.ps.size(); ++i)
    if (is_fluid(t.ps.kind[i]) && (t.local(i) - centre).norm() < (t.local(ic) - centre).norm()) ic = i;
  const Eigen::Index r = a.system.unknown_of[ic];
  double lap = 0.0;
  for (SparseMatrixR::InnerIterator it(a.system.matrix, r); it; ++it) {
    const auto j = static_cast<std::size_t>(a.system.particle_of[static_cast<std::size_t>(it.col())]);
    lap -= it.value() * (t.local(j) - t.local(ic)).squaredNorm();  // fluid rows carry sign −1
  }
  return lap / 4.0;
}

struct ManufacturedResult {
  double rms_error;   ///< rms over fluid of (P − P_ref)/ρgD
  double c0;
  std::vector<double> p;  ///< the solved pressure by particle
};

ManufacturedResult run_manufactured(Manufactured m, double dx, bool reference_with_c0, const std::string& method = "umfpack",
                                    const std::string& pre = "none") {
  Tank t = make_tank(m.L, m.D, dx, box_walls(m.L, m.D, 3 * dx));
  // Neumann data through the wall acceleration: ρ n·(g − a_w) = n·∇P, i.e.
  // a_w = g − ∇P(x_w)/ρ, which also makes the dummy extrapolation (17) the first-order
  // Taylor expansion of P about the wall particle.
  for (std::size_t i = 0; i < t.ps.size(); ++i)
    if (is_wall(t.ps.kind[i])) t.ps.acceleration[i] = t.params.gravity - t.rot * m.grad_p(t.local(i)) / kRho;
  Assembly a;
  assemble(t, [&](const Vec2& x) { return m.laplacian(x); }, a);
  EXPECT_EQ(a.system.singular_rows, 0);
  SolveReport report;
  const auto p = solve(a, t.ps.size(), method, pre, &report);
  EXPECT_TRUE(report.converged);
  ManufacturedResult out;
  out.c0 = laplacian_factor(t, a, {0.5 * m.L, 0.5 * m.D});
  if (reference_with_c0) m.c = out.c0;
  double sum = 0.0;
  int count = 0;
  for (std::size_t i = 0; i < t.ps.size(); ++i)
    if (is_fluid(t.ps.kind[i])) {
      sum += std::pow((p[i] - m.p(t.local(i))) / m.scale(), 2);
      ++count;
    }
  out.rms_error = std::sqrt(sum / count);
  out.p = p;
  return out;
}

/// Observed orders log2(e(dx)/e(dx/2)) over the resolutions D/n.
std::vector<double> orders(const std::vector<double>& e) {
  std::vector<double> o;
  for (std::size_t k = 1; k < e.size(); ++k) o.push_back(std::log2(e[k - 1] / e[k]));
  return o;
}

TEST(Ppe, ManufacturedHarmonicPressureConvergesAtFirstOrder) {
  // Zero source, non-linear pressure: every row is consistent, and the truncation error is
  // O(h) — the wall rows use a one-sided first-order SFDI fit of n·∇P and the dummies a
  // linear extrapolation (O(dx²) values under O(1/dx²) weights in a strip of width 2h).
  // Observed rms errors (÷ρgD) at D/8…D/64: 1.66e-3, 7.38e-4, 3.56e-4, 1.77e-4, i.e.
  // orders 1.17, 1.05, 1.01; asserted > 0.8 on every halving (first order, with margin
  // for pre-asymptotic scatter). The finest error is bounded at 3e-4 so that a test
  // converging from a grossly wrong start cannot pass.
  const Manufactured m{0.8, 0.4, 0.2, 0.0};
  std::vector<double> e;
  for (int n : {8, 16, 32, 64}) e.push_back(run_manufactured(m, m.D / n, false).rms_error);
  for (double o : orders(e)) EXPECT_GT(o, 0.8) << "errors " << e[0] << " " << e[1] << " " << e[2] << " " << e[3];
  EXPECT_LT(e.back(), 3e-4);
}

TEST(Ppe, LaplacianRowsAreNormalisedOnTheLattice) {
  // On a full lattice the Shao–Lo sum is c₀∇² (c₀ = 0.9627 for Wendland C2, h/dx = 1.3,
  // η = 0.1h); the assembly divides its weights by c₀ (method eq. 9b), so the factor read
  // off the matrix is 1 up to the round-off of a ~30-term sum (1e-12 relative), at every dx.
  const Manufactured m{0.8, 0.4, 0.2, 0.2};
  for (int n : {16, 32}) EXPECT_NEAR(run_manufactured(m, m.D / n, true).c0, 1.0, 1e-12);
}

// With a non-zero source the PPE solution converges to the exact pressure: observed
// first order on every halving (asserted > 0.8, as for the source-free problem).
TEST(Ppe, ManufacturedPressureWithSourceConvergesToTheExactSolution) {
  const Manufactured m{0.8, 0.4, 0.2, 0.2};
  std::vector<double> e;
  for (int n : {16, 32, 64, 128}) e.push_back(run_manufactured(m, m.D / n, false).rms_error);
  for (double o : orders(e)) EXPECT_GT(o, 0.8) << "errors " << e[0] << " " << e[1] << " " << e[2] << " " << e[3];
}

TEST(Ppe, IterativeSolversAgreeWithUmfpackOnTheManufacturedProblem) {
  // Same system, four or five solvers at relative tolerance 1e-12: the solutions differ by at most
  // κ·1e-12 (observed max 1.1e-13 ρgD); bound 1e-10 ρgD, far below the discretisation
  // error (≈ 2e-3 ρgD) so a solver returning a wrong but plausible field would be caught.
  const Manufactured m{0.8, 0.4, 0.2, 0.2};
  const double dx = m.D / 32;
  const auto ref = run_manufactured(m, dx, false, "umfpack", "none");
  for (const auto& [method, pre] : iterative_solvers()) {
    const auto r = run_manufactured(m, dx, false, method, pre);
    double worst = 0.0;
    for (std::size_t i = 0; i < r.p.size(); ++i) worst = std::max(worst, std::abs(r.p[i] - ref.p[i]));
    EXPECT_LT(worst, 1e-10 * m.scale()) << method << "/" << pre;
  }
}

TEST(Ppe, IterativeSolversReuseTheirSetUpAndSkipAConvergedWarmStart) {
  // The implicit coupling solves one matrix for several right-hand sides (resolve), and a
  // tank at rest starts from a guess that already meets the tolerance.
  const Manufactured m{0.8, 0.4, 0.2, 0.2};
  Tank t = make_tank(m.L, m.D, m.D / 16, box_walls(m.L, m.D, 3 * m.D / 16));
  for (std::size_t i = 0; i < t.ps.size(); ++i)
    if (is_wall(t.ps.kind[i])) t.ps.acceleration[i] = t.params.gravity - t.rot * m.grad_p(t.local(i)) / kRho;
  Assembly a;
  assemble(t, [&](const Vec2& x) { return m.laplacian(x); }, a);
  const Eigen::VectorXd& b = a.system.rhs;
  for (const auto& [method, pre] : iterative_solvers()) {
    SCOPED_TRACE(method + "/" + pre);
    auto solver = PressureSolver::create({method, pre, 1e-10, 2000});
    Eigen::VectorXd x = Eigen::VectorXd::Zero(b.size());
    const SolveReport first = solver->solve(a.system.matrix, b, x);
    EXPECT_TRUE(first.converged) << first.residual;
    EXPECT_GT(first.iterations, 0);
    // Converged guess: no iteration.
    const SolveReport again = solver->solve(a.system.matrix, b, x);
    EXPECT_TRUE(again.converged);
    EXPECT_EQ(again.iterations, 0);
    // A second right-hand side on the same set-up, from a zero guess, at a looser tolerance.
    const Eigen::VectorXd b2 = 0.5 * b + Eigen::VectorXd::Constant(b.size(), 1.0);
    Eigen::VectorXd y = Eigen::VectorXd::Zero(b.size());
    const SolveReport second = solver->resolve(a.system.matrix, b2, y, 1e-6);
    EXPECT_TRUE(second.converged) << second.residual;
    EXPECT_LE(second.residual, 1e-5);
    EXPECT_LT((b2 - a.system.matrix * y).norm(), 1e-5 * b2.norm());
    // And back at the solver's own tolerance.
    const SolveReport third = solver->resolve(a.system.matrix, b2, y);
    EXPECT_TRUE(third.converged) << third.residual;
    EXPECT_LE(third.residual, 1e-9);
  }
}

TEST(Ppe, ASingularMatrixIsReportedAsAFailedFactorisationNotAsAZeroResidual) {
  // A row of zeros (a particle coupled to nothing) has no pivot: ILU(0) and UMFPACK cannot
  // factor it. The report must say so and carry the guess's true residual — a run's
  // blow-up message read "0 iterations, relative residual 0" for this.
  std::vector<Eigen::Triplet<double>> t{{0, 0, 2.0}, {0, 1, -1.0}, {1, 0, -1.0}, {1, 1, 2.0}};
  SparseMatrixR a(3, 3);
  a.setFromTriplets(t.begin(), t.end());
  const Eigen::VectorXd b = Eigen::VectorXd::Ones(3);
  for (const auto& [method, pre] : std::vector<std::pair<std::string, std::string>>{{"bicgstab", "ilu0"}, {"umfpack", "none"}}) {
    SCOPED_TRACE(method + "/" + pre);
    auto solver = PressureSolver::create({method, pre, 1e-8, 100});
    Eigen::VectorXd x = Eigen::VectorXd::Zero(3);
    const SolveReport r = solver->solve(a, b, x);
    EXPECT_FALSE(r.converged);
    EXPECT_TRUE(r.factorization_failed);
    EXPECT_DOUBLE_EQ(r.residual, 1.0);  // ‖b − A·0‖/‖b‖
  }
}

TEST(Ppe, UnavailableSolversAreNamedAndRefused) {
  EXPECT_EQ(PressureSolver::unavailable({"bicgstab", "ilu0", 1e-8, 10}), "");
  EXPECT_NE(PressureSolver::unavailable({"cg", "ilu0", 1e-8, 10}), "");
  EXPECT_EQ(PressureSolver::effective({"cg", "ilu0", 1e-8, 10}).preconditioner, "jacobi");
  EXPECT_EQ(PressureSolver::effective({"bicgstab", "ilu0", 1e-8, 10}).preconditioner, "ilu0");
  EXPECT_THROW(PressureSolver::create({"bicgstab", "amg", 1e-8, 10}), std::invalid_argument);
  EXPECT_THROW(PressureSolver::create({"cg", "boomeramg", 1e-8, 10}), std::invalid_argument);
#ifdef ISPHBS_HAVE_HYPRE
  EXPECT_EQ(PressureSolver::unavailable({"bicgstab", "boomeramg", 1e-8, 10}), "");
#else
  EXPECT_NE(PressureSolver::unavailable({"bicgstab", "boomeramg", 1e-8, 10}).find("built without hypre"), std::string::npos);
  EXPECT_THROW(PressureSolver::create({"bicgstab", "boomeramg", 1e-8, 10}), std::invalid_argument);
#endif
}

TEST(Ppe, SprayAtAConvexCornerGetsBoundedWallPressures) {
  // The first failure of the dam break (docs/validation.md): five free-surface particles of
  // spray beside the top corner of the obstacle, moving onto its face at 1 m/s (positions
  // taken from that run, in units of dx about the corner). The corner's SFDI row had a
  // vanishing diagonal (quality q = Σc/Σ|c| ≈ −0.06), so the Neumann rows amplified the
  // impermeability jump into wall pressures of ±10⁵–10⁶ Pa that pulled the spray into the
  // wall at 6 m/s. With the extrapolation (16c) for weak rows every wall pressure is a
  // weighted mean of P_f + ∇P_w·(x_w − x_f) over its fluid neighbours, and the fluid's
  // are P ≈ 0 or set by its walls: |P| ≤ max|∇P_w|·2h bounds them all (before the fix the
  // corner wall pressure was 2× this bound, 5.2·10⁴ Pa).
  const double dx = 0.01, dt = 1e-3;
  Tank t;
  t.params.dx = dx;
  t.params.kernel = Kernel(Kernel::Type::wendland_c2, kHOverDx * dx);
  t.params.density = kRho;
  const Vec2 corner(0.1, 0.05);
  const std::vector<Vec2> wall = {{0.0, 0.0}, {0.1, 0.0}, corner, {0.15, 0.05}};
  add_wall_particles(t.ps, WallSpec{wall, false}, dx,
                     dummy_layers_for(t.params.kernel.support(), dx));
  const Vec2 u(1.0, 0.0);
  for (const Vec2& d : {Vec2(-1.362, 0.150), Vec2(-0.954, -1.596), Vec2(-2.178, -1.005), Vec2(-1.833, 1.811),
                       Vec2(-1.642, -2.420)}) {
    const std::size_t id = t.ps.add(Kind::fluid, corner + dx * d);
    t.ps.free_surface[id] = 1;
    t.ps.velocity[id] = u;
  }
  t.surface_normal.assign(t.ps.size(), Vec2::Zero());
  Assembly a;
  assemble(t, [](const Vec2&) { return 0.0; }, a);
  // Re-assemble with the approaching fluid's impermeability term (16), ū_f = u here.
  double worst_gradient = 0.0;
  for (std::size_t i = 0; i < t.ps.size(); ++i)
    if (is_wall(t.ps.kind[i])) {
      a.wall_gradient[i] = wall_pressure_gradient(t.params, t.ps.normal[i], Vec2::Zero(), Vec2::Zero(), u, dt);
      if (a.active[i]) worst_gradient = std::max(worst_gradient, a.wall_gradient[i].norm());
    }
  for (std::size_t i = 0; i < t.ps.size(); ++i)
    if (is_fluid(t.ps.kind[i])) {
      const Vec2 gc = concentration_gradient(i, std::span<const Vec2>(a.x), a.neighbours.of(i), t.params.kernel,
                                             t.params.volume(), [&](int j) { return a.active[static_cast<std::size_t>(j)] != 0; });
      t.surface_normal[i] = -gc.normalized();
    }
  assemble_ppe(PpeInputs{t.ps, a.x, a.divergence, {}, t.surface_normal, a.moment, a.active, a.wall_gradient, a.neighbours},
               t.params, dt, a.system);
  EXPECT_GT(a.system.extrapolated_walls, 0);  // the corner at least
  SolveReport report;
  const auto p = solve(a, t.ps.size(), "umfpack", "none", &report);
  ASSERT_TRUE(report.converged);
  const double bound = worst_gradient * t.params.kernel.support();
  for (std::size_t i = 0; i < t.ps.size(); ++i) {
    if (is_dummy(t.ps.kind[i]) || !a.active[i]) continue;
    EXPECT_LE(std::abs(p[i]), bound) << "particle " << i;
  }
}

}  // namespace
}  // namespace isphbs
