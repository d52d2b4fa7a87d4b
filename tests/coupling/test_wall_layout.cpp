// The wall layout of docs/method.md eq. (15c), `fluid.wall_layout: behind`: wall particles
// dx/2 behind the surface they stand for. Beside a flat wall the wall and dummy particles
// then continue the fluid lattice, so that the hydrostatic fill has the full-lattice number
// density σ₀ everywhere below its free surface and the density-relaxation source of eq. (3)
// vanishes there; the surface lengths and the pressure carried to the surface (21b) keep
// the hydrostatic load of the outline itself.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <optional>
#include <vector>

#include "coupling/body_outline.h"
#include "coupling/run_measures.h"
#include "fluid/fluid_fill.h"
#include "fluid/fluid_parameters.h"
#include "fluid/polyline.h"
#include "fluid/wall_particles.h"

namespace isphbs {
namespace {

constexpr double kDx = 0.02;
constexpr double kRho = 1000.0, kG = 9.81;

FluidParameters parameters() {
  FluidParameters p;
  p.dx = kDx;
  p.kernel = Kernel(Kernel::Type::wendland_c2, 1.3 * kDx);
  return p;
}

/// Largest |σᵢ/σ₀ − 1| over the fill of a 1 m × 0.4 m tank whose kernel support lies below
/// the free surface; σᵢ = Σⱼ Vⱼ Wᵢⱼ over every fluid, wall and dummy particle, self included.
double worst_fill_density(double behind) {
  const FluidParameters p = parameters();
  const std::vector<Vec2> polyline{{0.0, 0.6}, {0.0, 0.0}, {1.0, 0.0}, {1.0, 0.6}};
  ParticleSet ps;
  add_wall_particles(ps, WallSpec{polyline, false, Kind::wall, Kind::dummy, -1, behind}, kDx,
                     dummy_layers_for(p.kernel.support(), kDx));
  for (const Vec2& x : fill_box({0.0, 0.0}, {1.0, 0.4}, kDx, std::nullopt)) ps.add(Kind::fluid, x);
  const double sigma0 = p.lattice_kernel_sum();
  double worst = 0.0;
  for (std::size_t i = 0; i < ps.size(); ++i) {
    if (!is_fluid(ps.kind[i]) || ps.position[i].y() > 0.4 - p.kernel.support()) continue;
    double sigma = 0.0;
    for (std::size_t j = 0; j < ps.size(); ++j) sigma += p.volume() * p.kernel.value((ps.position[i] - ps.position[j]).norm());
    worst = std::max(worst, std::abs(sigma / sigma0 - 1.0));
  }
  return worst;
}

TEST(WallLayout, BehindTheSurfaceTheTankContinuesTheLatticeSoTheFillHasItsDensity) {
  // Wall particles on the surface stand dx/2 from the first fluid row instead of dx: there
  // σ exceeds σ₀ by over 20 % (measured 1.28 σ₀, docs/validation.md), which is why density
  // relaxation moved a still tank. Behind it, floor, side walls and the concave corners'
  // dummies are lattice points and σ = σ₀ to round-off.
  EXPECT_GT(worst_fill_density(0.0), 0.2);
  EXPECT_LT(worst_fill_density(0.5 * kDx), 1e-12);
}

TEST(WallLayout, TankWallParticlesStandHalfASpacingBehindThePolyline) {
  // A floor, a 1:2.5 slope and two side walls: every wall particle half a spacing behind the
  // polyline (at a concave vertex, o√2-like, further from the vertex itself), and the surface
  // vectors Σ ΔSᵢ nᵢ those of the polyline's segments, Σ Lₛ nₛ, not of the line behind it.
  const FluidParameters p = parameters();
  const std::vector<Vec2> polyline{{0.0, 0.6}, {0.0, 0.0}, {0.5, 0.0}, {1.0, 0.2}, {1.0, 0.6}};
  const double behind = 0.5 * kDx;
  ParticleSet ps;
  add_wall_particles(ps, WallSpec{polyline, false, Kind::wall, Kind::dummy, -1, behind}, kDx,
                     dummy_layers_for(p.kernel.support(), kDx));
  Vec2 expected = Vec2::Zero(), surface = Vec2::Zero();
  for (std::size_t k = 0; k + 1 < polyline.size(); ++k)
    expected += (polyline[k + 1] - polyline[k]).norm() * left_normal(polyline[k], polyline[k + 1]);
  int on_faces = 0;
  for (std::size_t i = 0; i < ps.size(); ++i) {
    if (!is_wall(ps.kind[i])) continue;
    const double d = -signed_distance(ps.position[i], polyline, false);
    EXPECT_GE(d, behind - 1e-12) << "particle " << i;
    if (std::abs(d - behind) < 1e-12) ++on_faces;
    surface += ps.area[i] * ps.normal[i];
  }
  // All but the three concave vertices and the two open ends, carried on along their segment.
  EXPECT_EQ(on_faces, static_cast<int>(ps.count(Kind::wall)) - 5);
  EXPECT_NEAR((surface - expected).norm(), 0.0, 1e-12);
}

/// Load on a body fully submerged under a level at y = 1, its wall particles hydrostatic:
/// Pᵢ = ρg(1 − yᵢ), ∇Pᵢ = ρg.
BodyLoad hydrostatic_load(const BodyShape& shape, double behind) {
  const FluidParameters p = parameters();
  ParticleSet ps;
  BodyKinematics pose;
  pose.position = Vec2(0.5, 0.5);
  add_body_particles(ps, body_outline(shape, kDx, behind), pose, 0, kDx, dummy_layers_for(p.kernel.support(), kDx),
                     behind);
  for (std::size_t i = 0; i < ps.size(); ++i) {
    ps.pressure[i] = kRho * kG * (1.0 - ps.position[i].y());
    ps.pressure_gradient[i] = Vec2(0.0, -kRho * kG);
  }
  return pressure_load(ps, 0, pose.position);
}

TEST(WallLayout, BehindTheSurfaceABodyFeelsTheBuoyancyOfItsOutline) {
  // Issue #3 asks buoyancy = displaced weight within 0.5 %. Each wall particle carries its
  // pressure to the point of the outline it stands for (21b), vertices to the vertex, with
  // the outline's own surface lengths: on every side that is the trapezoidal rule, exact
  // for the linear hydrostatic pressure, so the load is the polygon's ρgA to round-off.
  // Placed at the particles instead, the sides' lever arms shrink by dx/L: a box heeled 15°
  // then lost 9 % of its righting moment (docs/validation.md, Session 9).
  BodyShape box;
  box.type = BodyShape::Type::box;
  box.width = 0.3;
  box.height = 0.2;
  BodyShape circle;
  circle.type = BodyShape::Type::circle;
  circle.radius = 0.1;
  for (const BodyShape& shape : {box, circle}) {
    const std::vector<Vec2> outline = body_outline(shape, kDx, 0.5 * kDx);
    const double weight = kRho * kG * signed_area(outline);
    const BodyLoad load = hydrostatic_load(shape, 0.5 * kDx);
    EXPECT_NEAR(load.force.y(), weight, 1e-9 * weight);
    EXPECT_NEAR(load.force.x(), 0.0, 1e-9 * weight);
    EXPECT_NEAR(load.moment, 0.0, 1e-9 * weight);
  }
}

TEST(WallLayout, BehindTheSurfaceADeckThinnerThanTheDummyRingsKeepsThemInsideTheOutline) {
  // The single body of cases/locked_pontoons: two hulls joined by a deck 0.04 m = 2 dx
  // thick over a slot of water. The dummy rings (eq. 15c) reach `layers` spacings behind
  // the wall line; across the deck they meet the wall line of the opposite face and, before
  // the rings were held to their own depth, ran on outside the outline: 40 dummies stood
  // above the deck and in the slot, 3–5 cm above its water, and the run with the
  // moving-body settings blew up at 0.49 s. Every dummy must stand inside the outline,
  // at least dx/2 behind every part of the wall line, and no closer than dx/2 to a wall
  // particle (a coincident pair makes a singular SFDI row).
  BodyShape catamaran;
  catamaran.type = BodyShape::Type::polygon;
  catamaran.polygon = {{-0.2, -0.1}, {-0.05, -0.1}, {-0.05, 0.06}, {0.05, 0.06},
                       {0.05, -0.1},  {0.2, -0.1},   {0.2, 0.1},   {-0.2, 0.1}};
  const double behind = 0.5 * kDx;
  const std::vector<Vec2> outline = body_outline(catamaran, kDx, behind);
  // Walked clockwise the fluid is on the left, where signed_distance is positive.
  const std::vector<Vec2> clockwise(outline.rbegin(), outline.rend());
  const std::vector<Vec2> wall_line = offset_behind(clockwise, true, behind);
  ParticleSet ps;
  BodyKinematics pose;
  pose.position = Vec2(0.5, 0.5);
  const int layers = dummy_layers_for(parameters().kernel.support(), kDx);
  add_body_particles(ps, outline, pose, 0, kDx, layers, behind);
  std::vector<Vec2> walls, dummies;
  for (std::size_t i = 0; i < ps.size(); ++i)
    (ps.kind[i] == Kind::body_wall ? walls : dummies).push_back(ps.position[i] - pose.position);
  ASSERT_GT(dummies.size(), 60u) << "the hulls below the deck have room for their rings";
  for (const Vec2& d : dummies) {
    EXPECT_LT(signed_distance(d, clockwise, true), -behind) << "dummy at " << d.transpose() << " outside the outline";
    EXPECT_LE(signed_distance(d, wall_line, true), -0.5 * kDx + 1e-12) << "dummy at " << d.transpose();
    for (const Vec2& w : walls) EXPECT_GT((d - w).norm(), 0.5 * kDx) << "dummy at " << d.transpose();
  }
}

TEST(WallLayout, ABodyThinnerThanOneSpacingCannotHaveItsWallBehindTheSurface) {
  const std::vector<Vec2> plate{{-0.2, -0.004}, {0.2, -0.004}, {0.2, 0.004}, {-0.2, 0.004}};
  EXPECT_THROW(offset_behind(std::vector<Vec2>(plate.rbegin(), plate.rend()), true, 0.5 * kDx), std::invalid_argument);
  EXPECT_NO_THROW(offset_behind(std::vector<Vec2>(plate.rbegin(), plate.rend()), true, 0.001));
}

}  // namespace
}  // namespace isphbs
