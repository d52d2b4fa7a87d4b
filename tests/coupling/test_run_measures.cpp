// The free-surface gauge (coupling/run_measures.h): the σ = σ₀/2 line of the fluid's
// kernel sum, against surfaces whose position is known exactly.
#include <gtest/gtest.h>

#include <cmath>

#include "coupling/run_measures.h"

namespace isphbs {
namespace {

FluidParameters fluid_at(double dx) {
  FluidParameters f;
  f.dx = dx;
  f.kernel = Kernel(Kernel::Type::wendland_c2, 1.3 * dx);
  return f;
}

// Columns of `rows` particles at (i + ½)dx, the top one at `top`, for x in [0, width).
ParticleSet lattice(double dx, double width, int rows, double top) {
  ParticleSet ps;
  for (int i = 0; i < static_cast<int>(std::lround(width / dx)); ++i)
    for (int j = 0; j < rows; ++j) ps.add(Kind::fluid, Vec2((i + 0.5) * dx, top - j * dx));
  return ps;
}

TEST(SurfaceGauge, ReadsTheTopRowPlusHalfASpacingOnALattice) {
  // A square lattice is symmetric about the plane dx/2 above its top row, so on that plane
  // the rows below carry half of the full lattice's sum — which off the lattice points is
  // σ₀ only to within the kernel's partition-of-unity error (≈ 1 % at h = 1.3 dx). That
  // bounds the reading to 0.02 dx, against the ±dx/2 of a gauge tied to particle centres.
  const double dx = 0.02;
  const FluidParameters f = fluid_at(dx);
  const ParticleSet ps = lattice(dx, 1.0, 20, 0.39);
  for (double x : {0.3, 0.5011, 0.77})
    EXPECT_NEAR(surface_elevation(ps, x, f, 0.4), 0.0, 0.02 * dx) << "x = " << x;
}

TEST(SurfaceGauge, FollowsARaisedColumnOfTheLatticeByItsHeight) {
  // Shifting every particle up by s moves the σ₀/2 line by s (same 0.02 dx bound as above):
  // the reading is continuous in the particles' positions, not a staircase of rows.
  const double dx = 0.02;
  const FluidParameters f = fluid_at(dx);
  for (double s : {0.003, 0.0071, 0.013}) {
    const ParticleSet ps = lattice(dx, 1.0, 20, 0.39 + s);
    EXPECT_NEAR(surface_elevation(ps, 0.5, f, 0.4), s, 0.02 * dx) << "s = " << s;
  }
}

TEST(SurfaceGauge, IgnoresALoneSplashParticleAboveTheSurface) {
  // A single particle has σ ≤ V W(0) ≈ 0.33 σ₀ < σ₀/2, so it cannot form a surface alone.
  // Two spacings above the top row it raises the reading by less than dx/4 (its kernel
  // overlaps the surface's), where a gauge on the highest particle would jump by 2 dx.
  const double dx = 0.02;
  const FluidParameters f = fluid_at(dx);
  ParticleSet ps = lattice(dx, 1.0, 20, 0.39);
  ps.add(Kind::fluid, Vec2(0.51, 0.39 + 2.0 * dx));
  const double eta = surface_elevation(ps, 0.51, f, 0.4);
  EXPECT_GE(eta, 0.0);
  EXPECT_LT(eta, 0.25 * dx);
  ParticleSet alone;
  alone.add(Kind::fluid, Vec2(0.5, 0.5));
  EXPECT_TRUE(std::isnan(surface_elevation(alone, 0.5, f, 0.4)));
}

TEST(SurfaceGauge, ReadsTheSurfaceBesideAWall) {
  // A wall as the scene builds it: a wall column at x = 0 (dx/2 from the first fluid column)
  // and two dummy columns behind, standing well above the water. Within the kernel's
  // reach of it, the submerged wall completes the fluid's kernel sum and the dry wall above
  // the water must not read as water. Bound: 0.1 dx (the wall column sits dx/2 closer than
  // a lattice column would, which over-fills the sum by a few per cent).
  const double dx = 0.02;
  const FluidParameters f = fluid_at(dx);
  ParticleSet ps = lattice(dx, 1.0, 20, 0.39);
  for (int c = 0; c < 3; ++c)
    for (int j = 0; j < 40; ++j) ps.add(c == 0 ? Kind::wall : Kind::dummy, Vec2(-c * dx, -2 * dx + j * dx));
  for (double x : {0.5 * dx, 1.5 * dx, 2.5 * dx})
    EXPECT_NEAR(surface_elevation(ps, x, f, 0.4), 0.0, 0.1 * dx) << "x = " << x;
}

TEST(SurfaceGauge, IsNanWhereNoFluidStands) {
  const FluidParameters f = fluid_at(0.02);
  EXPECT_TRUE(std::isnan(surface_elevation(lattice(0.02, 1.0, 5, 0.39), 2.0, f, 0.4)));
}

}  // namespace
}  // namespace isphbs
