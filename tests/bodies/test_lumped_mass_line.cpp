// The lumped-mass line on its own, fairlead held by hand: released straight and damped it
// settles onto the elastic catenary; it never pushes; save/restore is exact
// (bodies/lumped_mass_line.h, method.md eqs. 27–30).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <stdexcept>

#include "bodies/elastic_catenary.h"
#include "bodies/lumped_mass_line.h"

namespace isphbs {
namespace {

/// The moored-box line of references.md §5 (DualSPHysics' MoorDyn example).
LumpedLineProperties reference_line() {
  LumpedLineProperties p;
  p.length = 0.45;
  p.mass_per_length = 0.0607;
  p.EA = 2.9e3;
  p.diameter = 3.656e-3;
  p.cdn = 1.6;
  p.cdt = 0.05;
  p.can = 1.0;
  p.segments = 20;
  // 80 % of a segment's critical axial damping, c_a = 2 ζ l₀ √(EA m) (MoorDyn's usual
  // BA = −0.8), so that axial ringing dies within a few tens of milliseconds.
  p.axial_damping = 2.0 * 0.8 * (p.length / p.segments) * std::sqrt(p.EA * p.mass_per_length);
  return p;
}

constexpr double substep = 1.0e-4;  // the Bullet substep of a scene

/// Holds the fairlead still at `fairlead` for `duration` seconds; returns the mean
/// fairlead load over the last `window` seconds.
Vec2 settle(LumpedMassLine& line, const Vec2& fairlead, double duration, double window,
            double* mean_anchor_tension = nullptr) {
  const int steps = static_cast<int>(std::lround(duration / substep));
  const int averaged = static_cast<int>(std::lround(window / substep));
  Vec2 load = Vec2::Zero();
  double anchor = 0.0;
  for (int k = 0; k < steps; ++k) {
    const Vec2 f = line.pull(substep, fairlead, Vec2::Zero());
    if (k >= steps - averaged) {
      load += f;
      anchor += line.tensions().anchor;
    }
  }
  if (mean_anchor_tension) *mean_anchor_tension = anchor / averaged;
  return load / averaged;
}

struct Geometry {
  Vec2 fairlead;  ///< above the anchor at the origin
  bool seabed;
  CatenarySolution::Regime regime;
};

// Part of the line on the seabed, and a line without seabed that sags below its anchor.
const Geometry geometries[] = {{{0.20, 0.35}, true, CatenarySolution::Regime::touchdown},
                               {{0.30, 0.25}, false, CatenarySolution::Regime::suspended}};

CatenarySolution catenary_of(const LumpedLineProperties& p, const LumpedMassLine& line,
                             const Geometry& g) {
  return solve_elastic_catenary({p.length, line.submerged_weight_per_length(), p.EA, g.seabed},
                                g.fairlead.x(), g.fairlead.y());
}

TEST(LumpedMassLine, ReleasedStraightAndDampedSettlesWithin5PercentOfTheElasticCatenary) {
  // Issue requirement: released from the straight chord, with only its physical damping
  // (drag C_dn = 1.6, C_dt = 0.05 and 80 % critical axial damping), the line's fairlead
  // tension settles within 5 % of the elastic catenary of the same line and geometry.
  // 20 s is 15 pendulum periods 2π √(L/g) ≈ 1.3 s; the mean over the last second smooths
  // what swinging is left, which quadratic drag damps only slowly at small amplitude
  // (measured gap −0.17 % and −0.04 %: the rest is discretisation, see the next test).
  const MooringEnvironment env{1000.0, Vec2(0.0, -9.81)};
  for (const Geometry& g : geometries) {
    LumpedLineProperties p = reference_line();
    p.seabed = g.seabed;
    LumpedMassLine line(p, env, Vec2::Zero(), g.fairlead);
    const CatenarySolution exact = catenary_of(p, line, g);
    ASSERT_EQ(exact.regime, g.regime);

    double anchor_tension = 0.0;
    const Vec2 load = settle(line, g.fairlead, 20.0, 1.0, &anchor_tension);
    const double tension = load.norm();
    EXPECT_NEAR(tension, exact.fairlead_tension, 0.05 * exact.fairlead_tension)
        << "seabed " << g.seabed;
    // The two components, to the same 5 % of the fairlead tension.
    EXPECT_NEAR(-load.x(), exact.horizontal_tension, 0.05 * exact.fairlead_tension);
    EXPECT_NEAR(-load.y(), exact.vertical_tension, 0.05 * exact.fairlead_tension);
    // The anchor's (first segment's) tension, to 5 % of the fairlead tension as well.
    EXPECT_NEAR(anchor_tension, exact.anchor_tension, 0.05 * exact.fairlead_tension);
    std::printf("seabed %d: fairlead tension %.6f N, catenary %.6f N (%+.3f %%); anchor "
                "%.6f N vs %.6f N\n",
                g.seabed, tension, exact.fairlead_tension,
                100.0 * (tension / exact.fairlead_tension - 1.0), anchor_tension,
                exact.anchor_tension);
  }
}

TEST(LumpedMassLine, RelaxedLineIsAtRestInHorizontalBalanceOnTheCatenary) {
  // After settle() the line is static: then nothing horizontal acts on it but its two ends
  // (no drag at rest, a frictionless floor), so the first segment's horizontal pull equals
  // the fairlead's, to the rounding of the settled state (1e-9 of the tension). The static
  // chain of 20 segments differs from the continuous catenary by its discretisation,
  // O((l₀/L)²) — a quarter of a per cent here (measured −0.17 %, −0.04 %) — so 0.5 %.
  const MooringEnvironment env{1000.0, Vec2(0.0, -9.81)};
  for (const Geometry& g : geometries) {
    LumpedLineProperties p = reference_line();
    p.seabed = g.seabed;
    LumpedMassLine line(p, env, Vec2::Zero(), g.fairlead);
    line.settle(g.fairlead, 10.0, substep);
    const Vec2 load = line.pull(substep, g.fairlead, Vec2::Zero());
    double speed = 0.0;
    for (const Vec2& v : line.velocities()) speed = std::max(speed, v.norm());
    EXPECT_LT(speed, 1.0e-9);  // m/s: at rest (a swing of 1e-9 m/s moves nothing in a run)

    const Vec2 first = line.positions()[1] - line.positions()[0];
    const double tension = load.norm();
    EXPECT_NEAR(line.tensions().anchor * first.x() / first.norm(), -load.x(), 1.0e-9 * tension);
    const CatenarySolution exact = catenary_of(p, line, g);
    EXPECT_NEAR(tension, exact.fairlead_tension, 0.005 * exact.fairlead_tension);
    // The shape too: every node within 0.5 % of L of the catenary at its arc length.
    for (int i = 0; i <= p.segments; ++i) {
      const Vec2 on_catenary = catenary_point({p.length, line.submerged_weight_per_length(),
                                               p.EA, g.seabed},
                                              exact, g.fairlead.x(), g.fairlead.y(),
                                              p.length * i / p.segments);
      EXPECT_LT((line.positions()[static_cast<std::size_t>(i)] - on_catenary).norm(),
                0.005 * p.length)
          << "node " << i;
    }
  }
}

TEST(LumpedMassLine, SegmentsNeverPushTheFairlead) {
  // A fairlead driven fast toward the anchor compresses the chord: tension-only segments
  // with their damping clamped at zero must never push the fairlead away from the line.
  // Without drag the fairlead's load is the last segment's pull plus its half node's weight
  // w l₀/2 (above the seabed), so the load less that weight must point into the line, or
  // vanish.
  const MooringEnvironment env{1000.0, Vec2(0.0, -9.81)};
  LumpedLineProperties p = reference_line();
  p.cdn = p.cdt = 0.0;
  LumpedMassLine line(p, env, Vec2::Zero(), Vec2(0.4, 0.2));
  const Vec2 half_weight(0.0, -0.5 * line.submerged_weight_per_length() * p.length / p.segments);
  const Vec2 velocity(-2.0, -1.0);
  Vec2 fairlead(0.4, 0.2);
  int slack_substeps = 0;
  for (int k = 0; k < 1500; ++k, fairlead += substep * velocity) {
    const Vec2 pull = line.pull(substep, fairlead, velocity) - half_weight;
    const Vec2 into_line = line.positions()[line.positions().size() - 2] - fairlead;
    EXPECT_GE(pull.dot(into_line), 0.0) << "substep " << k;
    if (pull.norm() == 0.0) ++slack_substeps;
    EXPECT_GE(line.tensions().anchor, 0.0);
  }
  EXPECT_GT(slack_substeps, 100);  // the line did go slack: the check was not vacuous
}

TEST(LumpedMassLine, SubcyclesKeepTheExplicitStepBelowTheAxialStabilityLimit) {
  // ω_max = 2 √(EA/(m l₀²)) ≈ 1.9e4 rad/s for this line: the 1e-4 s substep is beyond the
  // symplectic-Euler limit 2/ω ≈ 1e-4 s, so the line must subcycle.
  const LumpedMassLine line(reference_line(), {}, Vec2::Zero(), Vec2(0.25, 0.35));
  const double l0 = 0.45 / 20, omega = 2.0 * std::sqrt(2.9e3 / (0.0607 * l0 * l0));
  EXPECT_LT(line.stable_step(), 2.0 / omega);
  EXPECT_GT(line.subcycles_for(substep), 1);
  EXPECT_LE(substep / line.subcycles_for(substep), line.stable_step());
}

TEST(LumpedMassLine, RestoreThenPullRepeatsThePullBitForBit) {
  LumpedMassLine line(reference_line(), {}, Vec2::Zero(), Vec2(0.25, 0.35));
  for (int k = 0; k < 200; ++k) line.pull(substep, Vec2(0.25, 0.35), Vec2::Zero());
  const SavedState saved = line.save();
  const Vec2 first = line.pull(substep, Vec2(0.251, 0.35), Vec2(0.1, 0.0));
  const LineTensions first_tensions = line.tensions();
  line.restore(saved);
  const Vec2 again = line.pull(substep, Vec2(0.251, 0.35), Vec2(0.1, 0.0));
  EXPECT_EQ(first, again);
  EXPECT_EQ(first_tensions.fairlead, line.tensions().fairlead);
  EXPECT_EQ(first_tensions.anchor, line.tensions().anchor);
  EXPECT_THROW(line.restore(SavedState{{1.0, 2.0}}), std::invalid_argument);
}

TEST(LumpedMassLine, AFairleadBelowTheSeabedIsRefused) {
  // The seabed is the floor at the anchor's height (eq. 30); without one the line may hang
  // below its anchor.
  LumpedLineProperties p = reference_line();
  EXPECT_THROW(LumpedMassLine(p, {}, Vec2(0.0, 0.1), Vec2(0.3, 0.0)), std::invalid_argument);
  p.seabed = false;
  EXPECT_NO_THROW(LumpedMassLine(p, {}, Vec2(0.0, 0.1), Vec2(0.3, 0.0)));
}

TEST(LumpedMassLine, SubmergedWeightIsMassLessDisplacedWater) {
  // Eq. (27) for the reference line: (0.0607 − 1000 π 0.003656²/4) 9.81 N/m.
  const LumpedMassLine line(reference_line(), {}, Vec2::Zero(), Vec2(0.25, 0.35));
  const double area = 0.25 * std::numbers::pi * 3.656e-3 * 3.656e-3;
  EXPECT_DOUBLE_EQ(line.submerged_weight_per_length(), (0.0607 - 1000.0 * area) * 9.81);
}

}  // namespace
}  // namespace isphbs
