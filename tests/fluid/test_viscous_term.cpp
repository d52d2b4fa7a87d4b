// The viscous term of the momentum equation (fluid/sph_operators.h, docs/method.md eqs. 13
// and 13b): Morris et al.'s form, and the fluid–body pairs at a viscosity of their own.
#include <gtest/gtest.h>

#include <cmath>

#include "fluid/fluid_fill.h"
#include "fluid/fluid_parameters.h"
#include "fluid/neighbour_search.h"
#include "fluid/polyline.h"
#include "fluid/sph_operators.h"
#include "fluid/wall_particles.h"

namespace isphbs {
namespace {

constexpr double kDx = 0.01;

/// Fluid over a body's flat bottom plate (y = 0, |x| ≤ 0.1 m), the fluid streaming past
/// the resting plate at a uniform speed U: a slip velocity at the wall, as at a body
/// moving through the fluid. The fluid–fluid pairs of a uniform stream cancel exactly
/// (uᵢ − uⱼ = 0), so all that is left of ν∇²u is what the body's particles exert.
struct StreamOverABodyPlate {
  FluidParameters p = [] {
    FluidParameters q;
    q.dx = kDx;
    q.kernel = Kernel{Kernel::Type::wendland_c2, 1.3 * kDx};
    return q;
  }();
  const Kernel& kernel = p.kernel;
  ParticleSet ps;
  NeighbourList nl;
  Vec2 stream{0.2, 0.0};

  StreamOverABodyPlate() {
    const std::vector<Vec2> wall{{-0.1, 0.0}, {0.1, 0.0}};
    add_wall_particles(ps, WallSpec{wall, false, Kind::body_wall, Kind::body_dummy, 0}, kDx,
                       dummy_layers_for(kernel.support(), kDx));
    auto fluid = fill_box({-0.1, 0.0}, {0.1, 0.1}, kDx, std::nullopt);
    clip(fluid, [&](const Vec2& x) { return signed_distance(x, wall, false); }, wall_clearance_fraction * kDx);
    for (const Vec2& x : fluid) ps.add(Kind::fluid, x);
    for (std::size_t i = 0; i < ps.size(); ++i) ps.velocity[i] = is_fluid(ps.kind[i]) ? stream : Vec2::Zero();
    nl = brute_force_neighbours(ps.position, kernel.support());
  }
  bool of_body(std::size_t j) const { return is_body(ps.kind[j]); }
  /// Fluid particles whose support holds no edge of the fluid block (|x| and y − h small).
  bool interior(std::size_t i) const {
    return is_fluid(ps.kind[i]) && std::abs(ps.position[i].x()) < 0.05 && ps.position[i].y() < 0.05;
  }
  Vec2 split(std::size_t i, double nu, double nu_body) const {
    return viscous_acceleration(i, ps.position, nl.of(i), kernel, p.volume(), p.eta2(), nu, nu_body,
                                [&](std::size_t j) { return of_body(j); },
                                [&](std::size_t j) { return ps.velocity[j]; });
  }
  Vec2 single(std::size_t i, double nu) const {
    return viscous_acceleration(i, ps.position, nl.of(i), kernel, p.volume(), p.eta2(), nu,
                                [&](std::size_t j) { return ps.velocity[j]; });
  }
};

TEST(ViscousTerm, AFluidStreamingPastABodyFeelsTheBodyViscosityAloneAndNoneAtZero) {
  // Eq. (13b) splits the sum by pair, so: (a) with ν_b = ν it is eq. (13) (the same terms
  // summed in two parts: round-off, 10⁻¹² of the wall term); (b) the force on the stream
  // is linear in ν_b and independent of the fluid's ν, since the fluid pairs of a uniform
  // stream vanish identically; (c) with ν_b = 0 the plate is free-slip: no viscous force at
  // all (exact zero up to the uniform stream's round-off); (d) the force opposes the slip
  // (a drag) within the kernel's reach of the plate, and is zero beyond it.
  const StreamOverABodyPlate s;
  const double nu = 3.0e-4, nu_body = 1.0e-6;
  const double scale = nu * s.stream.norm() / (kDx * kDx);  // ν U / dx², the wall term's size at ν
  int near = 0, far = 0;
  for (std::size_t i = 0; i < s.ps.size(); ++i) {
    if (!s.interior(i)) continue;
    const Vec2 a_same = s.split(i, nu, nu);
    EXPECT_LE((a_same - s.single(i, nu)).norm(), 1e-12 * scale) << "(a) at " << s.ps.position[i].transpose();
    const Vec2 a_body = s.split(i, nu, nu_body);
    EXPECT_LE((s.split(i, 7.0 * nu, nu_body) - a_body).norm(), 1e-12 * scale) << "(b) fluid nu";
    EXPECT_LE((a_same * (nu_body / nu) - a_body).norm(), 1e-12 * scale) << "(b) linear in nu_b";
    EXPECT_LE(s.split(i, nu, 0.0).norm(), 1e-12 * scale) << "(c) free slip";
    bool reached = false;  // a body particle inside the kernel's support
    for (int j : s.nl.of(i))
      reached = reached || (s.of_body(static_cast<std::size_t>(j)) &&
                            (s.ps.position[i] - s.ps.position[static_cast<std::size_t>(j)]).norm() < s.kernel.support());
    if (reached) {
      EXPECT_LT(a_same.dot(s.stream), 0.0) << "(d) drag at " << s.ps.position[i].transpose();
      ++near;
    } else {
      EXPECT_EQ(a_same.norm(), 0.0) << "(d) beyond the plate's reach";
      ++far;
    }
  }
  EXPECT_GT(near, 0);
  EXPECT_GT(far, 0);
}

TEST(ViscousTerm, TheScaledMorrisSumIsExactForAQuadraticShearFlowOnTheLattice) {
  // u = (y², x²): ∇²u = (2, 2) exactly. On the full lattice the Morris sum (13) gives
  // c₀∇²u, c₀ = 0.963 the lattice factor of eq. (9b) (a 3.7 % low viscosity); IsphStep
  // divides ν by c₀, so ν/c₀ must return 2ν to round-off (10⁻¹⁰ of 2ν: O(20) terms of
  // size 1/dx² times dx²). The unscaled sum is checked to be off by c₀, so the scale
  // is not a no-op.
  FluidParameters p;
  p.dx = kDx;
  p.kernel = Kernel{Kernel::Type::wendland_c2, 1.3 * kDx};
  std::vector<Vec2> x, u;
  for (int i = -6; i <= 6; ++i)
    for (int j = -6; j <= 6; ++j) {
      x.emplace_back(i * kDx + 0.3, j * kDx - 0.2);  // off the origin: only differences count
      u.emplace_back(std::pow(x.back().y(), 2), std::pow(x.back().x(), 2));
    }
  const std::size_t centre = 6 * 13 + 6;
  std::vector<int> nbrs;
  for (std::size_t j = 0; j < x.size(); ++j)
    if (j != centre && (x[j] - x[centre]).norm() < p.kernel.support()) nbrs.push_back(static_cast<int>(j));
  const double nu = 3.0e-4, c0 = p.laplacian_scale();
  const auto velocity = [&](std::size_t j) { return u[j]; };
  const Vec2 scaled = viscous_acceleration(centre, x, nbrs, p.kernel, p.volume(), p.eta2(), nu / c0, velocity);
  EXPECT_NEAR(scaled.x(), 2.0 * nu, 1e-10 * 2.0 * nu);
  EXPECT_NEAR(scaled.y(), 2.0 * nu, 1e-10 * 2.0 * nu);
  const Vec2 raw = viscous_acceleration(centre, x, nbrs, p.kernel, p.volume(), p.eta2(), nu, velocity);
  EXPECT_NEAR(raw.x(), 2.0 * nu * c0, 1e-10 * 2.0 * nu);
  EXPECT_LT(c0, 0.97);
}

}  // namespace
}  // namespace isphbs
