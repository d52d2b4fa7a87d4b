// Fluid block fill: a flat box is the lattice; under a cosine top every column stands for
// exactly the water under the cosine (no staircase), which the standing wave needs.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <numbers>

#include "fluid/fluid_fill.h"

namespace isphbs {
namespace {

constexpr double kDx = 0.025;

TEST(FillBox, FlatBoxIsTheLatticeOfSpacingDx) {
  const auto pts = fill_box({0.0, 0.0}, {1.0, 0.5}, kDx, std::nullopt);
  ASSERT_EQ(pts.size(), 40u * 20u);
  for (const Vec2& p : pts) {
    // (i + ½)dx, (j + ½)dx: the fractional part of x/dx − ½ is zero to round-off.
    EXPECT_NEAR(std::remainder(p.x() / kDx - 0.5, 1.0), 0.0, 1e-9);
    EXPECT_NEAR(std::remainder(p.y() / kDx - 0.5, 1.0), 0.0, 1e-9);
  }
}

/// Each column's particles, spaced dy, stand for water up to top + dy/2: that height must be
/// the cosine itself, to round-off, for an amplitude below one spacing (0.8 dx). A lattice
/// clipped at the cosine errs by up to dx/2 = 0.6 A here.
TEST(FillBox, CosineTopColumnsEndOnTheCosine) {
  const CosineTop top{0.02, std::numbers::pi, 0.3};
  const Vec2 lo{0.0, 0.0}, hi{2.0, 1.0};
  const auto pts = fill_box(lo, hi, kDx, top);
  std::map<long, std::vector<double>> columns;
  for (const Vec2& p : pts) columns[std::lround(p.x() / kDx - 0.5)].push_back(p.y());
  ASSERT_EQ(columns.size(), 80u);
  double third_harmonic = 0.0;
  for (auto& [i, ys] : columns) {
    std::sort(ys.begin(), ys.end());
    ASSERT_EQ(ys.size(), 40u) << "column " << i;  // every column keeps the flat block's count
    const double x = (static_cast<double>(i) + 0.5) * kDx;
    const double y_top = hi.y() + top.amplitude * std::cos(top.wavenumber * x + top.phase);
    const double dy = (y_top - lo.y()) / 40.0;
    EXPECT_NEAR(ys.front(), lo.y() + 0.5 * dy, 1e-12);
    EXPECT_NEAR(ys.back() + 0.5 * dy, y_top, 1e-12) << "column " << i;
    third_harmonic += (ys.back() + 0.5 * dy - hi.y()) * std::cos(3.0 * std::numbers::pi * x) * kDx;
  }
  // The filled surface is the single cosine: no third harmonic (the staircase had 0.28 A).
  EXPECT_LT(std::abs(third_harmonic), 1e-12);
}

}  // namespace
}  // namespace isphbs
