// Moorings on Bullet bodies, applied every substep (bodies/mooring.h, method.md §9): a
// spring-moored body oscillates at √(k/m) and decays at the dashpot's rate, a rope never
// pushes, the catenary force element applies (∓H, −V) at the fairlead, and a lumped line
// on a body is saved and restored with the world.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

#include "bodies/bullet_world.h"
#include "bodies/catenary_line.h"
#include "bodies/elastic_catenary.h"
#include "bodies/mass_properties.h"
#include "bodies/mooring.h"
#include "bodies/rigid_body.h"
#include "bodies/spring_line.h"

namespace isphbs {
namespace {

constexpr double substep = 1.0e-4, coupled_dt = 1.0e-3;

BodyConfig box(double mass, double inertia, std::vector<std::string> dofs) {
  BodyConfig config;
  config.name = "box";
  config.shape.type = BodyShape::Type::box;
  config.shape.width = 0.4;
  config.shape.height = 0.2;
  config.mass = mass;
  config.inertia = inertia;
  config.position = {1.0, 0.4};
  config.dofs = std::move(dofs);
  return config;
}

MooringConfig spring(double k, double c, double length, Vec2 anchor) {
  MooringConfig line;
  line.name = "line1";
  line.type = "spring";
  line.body = "box";
  line.fairlead = {-0.2, 0.0};
  line.anchor = anchor;
  line.stiffness = k;
  line.damping = c;
  line.length = length;
  return line;
}

struct MooredBox {
  BulletWorld world;
  BodyConfig config;
  RigidBody body;
  std::unique_ptr<Mooring> mooring;
  double t = 0.0;

  MooredBox(const BodyConfig& c, const MooringConfig& line, Vec2 gravity = Vec2::Zero())
      : world(substep, gravity),
        config(c),
        body({config, mass_properties_of(config), gravity, world}),
        mooring(attach_mooring(world, body, line, {1000.0, gravity})) {}

  void step(const BodyLoad& load = {}) {
    body.begin_step(t, coupled_dt, load);
    world.step(t, coupled_dt);
    body.end_step();
    t += coupled_dt;
  }
};

/// Times of upward zero crossings of x(t) − x_eq, interpolated linearly between steps.
struct CrossingClock {
  explicit CrossingClock(double level) : x_eq(level) {}
  double x_eq, previous_x = 0.0, previous_t = -1.0;
  std::vector<double> crossings;
  void record(double t, double x) {
    if (previous_t >= 0.0 && previous_x < x_eq && x >= x_eq)
      crossings.push_back(previous_t + (x_eq - previous_x) / (x - previous_x) * (t - previous_t));
    previous_x = x;
    previous_t = t;
  }
  double mean_period() const {
    return (crossings.back() - crossings.front()) / double(crossings.size() - 1);
  }
};

TEST(SpringMooring, MooredBodyOscillatesAtTheSpringFrequency) {
  // m ẍ = −k (x − x_eq): T = 2π √(m/k) = 2π/5 s for m = 2 kg/m, k = 50 N/m/m. The hook
  // applies the spring force of the substep's start, so Bullet's symplectic Euler gives the
  // discrete period T (1 + (ωh)²/24 + …), 1e-8 off for ωh = 5e-4; linear interpolation of
  // the crossing between 1 ms steps errs by O((ω Δt)³/…) < 1e-7 T near a zero of x'' (the
  // crossing). 1e-6 relative is both with margin; a mistake in the fairlead arm or the
  // force direction would show at the per-cent level.
  const double m = 2.0, k = 50.0, L = 1.0;
  const BodyConfig config = box(m, 0.1, {"x"});
  // Fairlead at x − 0.2; the anchor L + 0.1 to its left: released with 0.1 m of stretch,
  // the body swings about x − 0.1, where ℓ = L.
  MooredBox scene(config, spring(k, 0.0, L, {config.position.x() - 0.2 - L - 0.1, 0.4}));
  const double x_rest = config.position.x() - 0.1;
  CrossingClock clock(x_rest);
  for (int i = 0; i < 7000; ++i) {
    scene.step();
    clock.record(scene.t, scene.body.kinematics().position.x());
  }
  ASSERT_GE(clock.crossings.size(), 5u);
  const double period = 2.0 * std::numbers::pi * std::sqrt(m / k);
  EXPECT_NEAR(clock.mean_period(), period, 1.0e-6 * period);
  // The spring's tension is k times the stretch: at most k · 0.1 m.
  EXPECT_LE(std::abs(scene.mooring->tensions().fairlead), k * 0.1 * (1.0 + 1.0e-9));
}

TEST(SpringMooring, DashpotDecaysTheOscillationAtItsLogarithmicDecrement) {
  // ζ = c/(2√(km)) = 0.05: successive maxima shrink by exp(−2πζ/√(1 − ζ²)). The dashpot
  // uses the velocity at each substep's start, an O(ωh) = 5e-4 relative lag in the damping,
  // and maxima are read at 1 ms resolution (O((ωΔt)²/8) = 3e-6 of the amplitude): 0.5 % on
  // the decrement covers both.
  const double m = 2.0, k = 50.0, zeta = 0.05, c = 2.0 * zeta * std::sqrt(k * m), L = 1.0;
  const BodyConfig config = box(m, 0.1, {"x"});
  MooredBox scene(config, spring(k, c, L, {config.position.x() - 0.2 - L - 0.1, 0.4}));
  const double x_rest = config.position.x() - 0.1;
  std::vector<double> maxima;
  double before = 0.0, current = config.position.x() - x_rest;
  for (int i = 0; i < 6000; ++i) {
    scene.step();
    const double next = scene.body.kinematics().position.x() - x_rest;
    if (i > 0 && current > before && current >= next) maxima.push_back(current);
    before = current;
    current = next;
  }
  ASSERT_GE(maxima.size(), 3u);
  const double decrement = std::log(maxima[0] / maxima[2]) / 2.0;
  const double expected = 2.0 * std::numbers::pi * zeta / std::sqrt(1.0 - zeta * zeta);
  EXPECT_NEAR(decrement, expected, 0.005 * expected);
}

TEST(SpringMooring, TensionOnlySpringNeverPushes) {
  // A rope: the body thrown toward the anchor meets no resistance while the rope is slack
  // (velocity unchanged to rounding), and at no substep does the line push (T ≥ 0).
  const double m = 2.0, k = 50.0, L = 1.0;
  BodyConfig config = box(m, 0.1, {"x", "y", "rz"});
  config.velocity = {-1.0, 0.0};
  MooringConfig line = spring(k, 5.0, L, {config.position.x() - 0.2 - L, 0.4});
  line.tension_only = true;
  MooredBox scene(config, line);
  // It passes over the anchor (t = 1 s) and the rope catches it on the far side (t ≈ 2 s).
  bool caught = false;
  for (int i = 0; i < 3000; ++i) {
    scene.step();
    EXPECT_GE(scene.mooring->tensions().fairlead, 0.0);
    caught = caught || scene.mooring->tensions().fairlead > 0.0;
    if (i > 0 && !caught) {
      EXPECT_NEAR(scene.body.kinematics().velocity.x(), -1.0, 1.0e-12) << "step " << i;
    }
  }
  EXPECT_TRUE(caught);
  // And the force element itself, over lengths and fast shortening: never outward.
  LinearSpringLine rope({k, 50.0, L, true}, Vec2::Zero());
  for (double length : {0.5, 0.99, 1.0, 1.001, 1.1})
    for (double rate : {-10.0, -1.0, 0.0, 1.0}) {
      const Vec2 f = rope.pull(substep, Vec2(length, 0.0), Vec2(rate, 0.0));
      EXPECT_LE(f.x(), 0.0) << "length " << length << ", rate " << rate;
      EXPECT_EQ(f.y(), 0.0);
    }
}

TEST(CatenaryMooring, AppliesMinusHMinusVAtTheFairleadEverySubstep) {
  // A body at rest, its weight balanced by a load, held only by the catenary for one
  // coupled step: its
  // momentum changes by the line's impulse, Δv = −(H, V) Δt/m, Δω = (R r_f × F) Δt/I. The
  // body moves ~F Δt²/(2m) ≈ 1e-8 m in that step, changing (H, V) by ~1e-6 relative; 1e-5
  // covers it.
  const double m = 40.0, inertia = 0.5;
  BodyConfig config = box(m, inertia, {"x", "y", "rz"});
  MooringConfig line;
  line.name = "cat";
  line.type = "catenary";
  line.body = "box";
  line.fairlead = {-0.2, -0.1};
  line.anchor = {config.position.x() - 0.2 - 0.3, 0.0};  // span 0.3 m, height 0.3 m
  line.length = 0.5;
  line.mass_per_length = 0.0607;
  line.diameter = 3.656e-3;
  line.EA = 2.9e3;
  const Vec2 g(0.0, -9.81);
  MooredBox scene(config, line, g);
  const auto& element = dynamic_cast<const QuasiStaticCatenaryLine&>(scene.mooring->line());
  scene.step({-m * g, 0.0});
  const CatenarySolution& s = element.solution();
  const Vec2 force(-s.horizontal_tension, -s.vertical_tension);  // toward the anchor, left
  ASSERT_EQ(s.regime, CatenarySolution::Regime::touchdown);
  const Vec2 dv = scene.body.kinematics().velocity;
  EXPECT_NEAR(dv.x(), force.x() * coupled_dt / m, 1.0e-5 * force.norm() * coupled_dt / m);
  EXPECT_NEAR(dv.y(), force.y() * coupled_dt / m, 1.0e-5 * force.norm() * coupled_dt / m);
  const double moment = cross(Vec2(-0.2, -0.1), force);
  EXPECT_NEAR(scene.body.kinematics().angular_velocity, moment * coupled_dt / inertia,
              1.0e-5 * force.norm() * 0.25 * coupled_dt / inertia);
  EXPECT_DOUBLE_EQ(scene.mooring->tensions().fairlead, s.fairlead_tension);
  EXPECT_DOUBLE_EQ(scene.mooring->tensions().anchor, s.horizontal_tension);
}

TEST(Mooring, TensionsBeforeTheFirstStepAreTheInitialStates) {
  // moorings.csv's first row is written before any substep: attach_mooring pulls each line
  // once over an empty substep, so a spring reports k (ℓ − L) and a catenary its solution
  // at the initial fairlead, not zero.
  const BodyConfig config = box(40.0, 0.5, {"x", "y", "rz"});
  const MooredBox sprung(config, spring(50.0, 0.0, 0.3, Vec2(0.3, 0.4)));  // ℓ = 0.5 m
  EXPECT_DOUBLE_EQ(sprung.mooring->tensions().fairlead, 50.0 * (0.5 - 0.3));
  MooringConfig line;
  line.name = "cat";
  line.type = "catenary";
  line.body = "box";
  line.fairlead = {-0.2, -0.1};
  line.anchor = {0.5, 0.0};  // span 0.3 m, height 0.3 m
  line.length = 0.5;
  line.mass_per_length = 0.0607;
  line.diameter = 3.656e-3;
  line.EA = 2.9e3;
  const Vec2 g(0.0, -9.81);
  const MooredBox hanging(config, line, g);
  const double w = submerged_weight(0.0607, 3.656e-3, {1000.0, g});
  const CatenarySolution s = solve_elastic_catenary({0.5, w, 2.9e3, true}, 0.3, 0.3);
  // The fairlead comes back from Bullet's transform with round-off, and Newton stops at a
  // residual of 1e-11 L: 1e-9 relative (as in test_elastic_catenary.cpp).
  EXPECT_NEAR(hanging.mooring->tensions().fairlead, s.fairlead_tension, 1e-9 * s.fairlead_tension);
  EXPECT_NEAR(hanging.mooring->tensions().anchor, s.horizontal_tension, 1e-9 * s.fairlead_tension);
}

TEST(Mooring, ACatenaryFairleadBelowItsSeabedIsRefusedWhenAttached) {
  BodyConfig config = box(40.0, 0.5, {"x", "y", "rz"});
  MooringConfig line;
  line.name = "cat";
  line.type = "catenary";
  line.body = "box";
  line.key_path = "moorings.3";
  line.fairlead = {-0.2, -0.1};  // at y = 0.3
  line.anchor = {0.5, 0.35};
  line.length = 0.5;
  line.mass_per_length = 0.0607;
  line.EA = 2.9e3;
  const Vec2 g(0.0, -9.81);
  try {
    MooredBox scene(config, line, g);
    ADD_FAILURE() << "attached";
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    EXPECT_EQ(what.rfind("moorings.3: the line cannot hang from where its fairlead starts", 0), 0u) << what;
    EXPECT_NE(what.find("below the seabed"), std::string::npos) << what;
    EXPECT_NE(what.find("needs seabed: false"), std::string::npos) << what;
  }
  line.seabed = false;
  EXPECT_NO_THROW(MooredBox(config, line, g));
}

/// The references.md §5 line (DualSPHysics/MoorDyn example) in 10 segments, anchored
/// 0.5 m from the box, with the given drag coefficients.
MooringConfig reference_chain(double cdn, double cdt) {
  MooringConfig line;
  line.name = "chain";
  line.type = "lumped";
  line.body = "box";
  line.fairlead = {-0.2, -0.1};
  line.anchor = {0.5, 0.0};
  line.length = 0.45;
  line.mass_per_length = 0.0607;
  line.diameter = 3.656e-3;
  line.EA = 2.9e3;
  line.cdn = cdn;
  line.cdt = cdt;
  line.segments = 10;
  return line;
}

TEST(LumpedMooring, RestoringTheWorldAndTheLineRepeatsAStepBitForBit) {
  // Coupling sub-iterations restore the world and every mooring; a lumped line carries
  // its own nodes, so both are needed for the retried step to be identical.
  MooredBox scene(box(40.0, 0.5, {"x", "y", "rz"}), reference_chain(1.6, 0.05), Vec2(0.0, -9.81));
  const BodyLoad buoyancy{Vec2(0.0, 40.0 * 9.81), 0.0};
  for (int i = 0; i < 20; ++i) scene.step(buoyancy);
  const SavedState world = scene.world.save(), body = scene.body.save();
  const SavedState chain = scene.mooring->save();
  const double t = scene.t;
  scene.step(buoyancy);
  const BodyKinematics first = scene.body.kinematics();
  const LineTensions first_tensions = scene.mooring->tensions();
  scene.world.restore(world);
  scene.body.restore(body);
  scene.mooring->restore(chain);
  scene.t = t;
  scene.step(buoyancy);
  EXPECT_EQ(scene.body.kinematics().position, first.position);
  EXPECT_EQ(scene.body.kinematics().velocity, first.velocity);
  EXPECT_EQ(scene.mooring->tensions().fairlead, first_tensions.fairlead);
  EXPECT_GT(first_tensions.fairlead, 0.0);
}

TEST(LumpedMooring, TheWorldsSaveCarriesTheLineSoRestoringTheWorldAloneRepeatsAStep) {
  // BodySet (the coupling's sub-iterations) restores the world and the body models only:
  // the mooring registers its line's state with the world, and a perturbed line is put back.
  MooredBox scene(box(40.0, 0.5, {"x", "y", "rz"}), reference_chain(0.0, 0.0), Vec2(0.0, -9.81));
  const BodyLoad buoyancy{Vec2(0.0, 40.0 * 9.81), 0.0};
  for (int i = 0; i < 20; ++i) scene.step(buoyancy);
  const SavedState world = scene.world.save(), body = scene.body.save();
  EXPECT_GT(world.values.size(), scene.mooring->save().values.size());
  const double t = scene.t;
  scene.step(buoyancy);
  const BodyKinematics first = scene.body.kinematics();
  const SavedState first_line = scene.mooring->save();
  // A rejected iterate with another load moves the chain's nodes elsewhere.
  scene.world.restore(world);
  scene.body.restore(body);
  scene.t = t;
  scene.step(BodyLoad{Vec2(30.0, 0.0), 0.0});
  EXPECT_NE(scene.mooring->save().values, first_line.values);
  scene.world.restore(world);
  scene.body.restore(body);
  scene.t = t;
  scene.step(buoyancy);
  EXPECT_EQ(scene.body.kinematics().position, first.position);
  EXPECT_EQ(scene.body.kinematics().velocity, first.velocity);
  EXPECT_EQ(scene.mooring->save().values, first_line.values);
}

TEST(LumpedMooring, AWorldSavedWithoutTheLineIsNotRestoredIntoOneWithIt) {
  BodyConfig config = box(40.0, 0.5, {"x", "y", "rz"});
  BulletWorld world(substep, Vec2::Zero());
  RigidBody body({config, mass_properties_of(config), Vec2::Zero(), world});
  const SavedState bare = world.save();
  auto mooring = attach_mooring(world, body, spring(10.0, 0.0, 1.0, Vec2(0.0, 0.4)), {1000.0, Vec2::Zero()});
  EXPECT_THROW(world.restore(bare), std::invalid_argument);
  EXPECT_NO_THROW(world.restore(world.save()));
}

TEST(Mooring, UnknownTypeIsRefusedWithItsKeyPath) {
  MooringConfig line = spring(1.0, 0.0, 1.0, Vec2::Zero());
  line.type = "chain";
  line.key_path = "moorings.0";
  try {
    make_mooring_line(line, {}, Vec2::Zero());
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("moorings.0: unknown mooring type 'chain'"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace isphbs
