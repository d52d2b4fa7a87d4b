// Model `rigid` in a Bullet world against the discrete and closed-form equations of motion
// (bodies/rigid_body.h, method.md §6).
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>

#include "bodies/bullet_world.h"
#include "bodies/mass_properties.h"
#include "bodies/registry.h"
#include "bodies/rigid_body.h"

namespace isphbs {
namespace {

// Powers of two, so that h·F/m and the sums of such increments are exact in binary.
constexpr double substep = 0x1p-13;     // ≈ 1.22e-4 s
constexpr double coupled_dt = 0x1p-10;  // 8 substeps

BodyConfig box_config(double mass, double inertia) {
  BodyConfig config;
  config.name = "box";
  config.key_path = "bodies.0";
  config.shape.type = BodyShape::Type::box;
  config.shape.width = 0.3;
  config.shape.height = 0.2;
  config.mass = mass;
  config.inertia = inertia;
  config.position = {4.0, 1.0};
  return config;
}

std::unique_ptr<RigidBody> rigid_in(BulletWorld& world, const BodyConfig& config) {
  const BodyModelContext ctx{config, mass_properties_of(config), world.gravity(), world};
  return std::make_unique<RigidBody>(ctx);
}

void advance(BulletWorld& world, BodyModel& body, const BodyLoad& load, int steps,
             double dt = coupled_dt, double t0 = 0.0) {
  for (int i = 0; i < steps; ++i) {
    body.begin_step(t0 + i * dt, dt, load);
    world.step(t0 + i * dt, dt);
    body.end_step();
  }
}

TEST(RigidBody, FreeFallFollowsTheSymplecticEulerSolutionOfTheSubsteps) {
  // Bullet integrates v ← v + g h, then y ← y + v h. After n substeps (t = n h):
  //   y = y₀ + v₀ t + g t²/2 + g h t/2,
  // the exact parabola plus an O(h) term g h t/2 (≈ 2.5e-4 m here, far above 1e-9), so the
  // test checks the discrete solution, to rounding (1e-12 relative), and that the gap to the
  // parabola is that term.
  const Vec2 g(0.0, -9.81);
  BulletWorld world(1.0e-4, g);
  BodyConfig config = box_config(4.0, 0.1);
  config.velocity = {0.5, 2.0};
  auto body = rigid_in(world, config);
  const double dt = 1.0e-3, h = 1.0e-4;
  advance(world, *body, {}, 500, dt);
  const double t = 500 * dt;
  const BodyKinematics k = body->kinematics();
  const double y_discrete = 1.0 + 2.0 * t + 0.5 * g.y() * t * t + 0.5 * g.y() * h * t;
  EXPECT_NEAR(k.position.y(), y_discrete, 1e-12 * std::abs(y_discrete));
  EXPECT_NEAR(k.position.y() - (1.0 + 2.0 * t + 0.5 * g.y() * t * t), 0.5 * g.y() * h * t, 1e-10);
  EXPECT_NEAR(k.position.x(), 4.0 + 0.5 * t, 1e-12 * 4.0);
  EXPECT_NEAR(k.velocity.y(), 2.0 + g.y() * t, 1e-12);
  EXPECT_NEAR(k.acceleration.y(), g.y(), 1e-9);
  EXPECT_NEAR(k.acceleration.x(), 0.0, 1e-9);
}

TEST(RigidBody, ConstantLoadWithoutGravityGivesExactlyFOverM) {
  BulletWorld world(substep, Vec2::Zero());
  auto body = rigid_in(world, box_config(4.0, 0.5));
  const BodyLoad load{Vec2(8.0, -2.0), 0.0};
  advance(world, *body, load, 3);
  EXPECT_EQ(body->kinematics().acceleration, Vec2(2.0, -0.5));
  EXPECT_EQ(body->kinematics().velocity, Vec2(2.0, -0.5) * 3 * coupled_dt);
  EXPECT_EQ(body->kinematics().angular_acceleration, 0.0);
}

TEST(RigidBody, TorqueGivesExactlyMOverI) {
  BulletWorld world(substep, Vec2::Zero());
  auto body = rigid_in(world, box_config(4.0, 0.5));
  advance(world, *body, {Vec2::Zero(), 0.25}, 3);
  EXPECT_EQ(body->kinematics().angular_acceleration, 0.5);
  EXPECT_EQ(body->kinematics().angular_velocity, 0.5 * 3 * coupled_dt);
  EXPECT_EQ(body->kinematics().acceleration, Vec2::Zero());
  EXPECT_EQ(body->kinematics().position, Vec2(4.0, 1.0));
}

TEST(RigidBody, LockedDofsDoNotMoveUnderGravityLoadOrInitialVelocity) {
  BulletWorld world(substep, Vec2(0.0, -9.81));
  BodyConfig heave_locked = box_config(4.0, 0.5);
  heave_locked.dofs = {"x", "rz"};
  heave_locked.velocity = {1.0, 3.0};
  BodyConfig translation_locked = box_config(4.0, 0.5);
  translation_locked.dofs = {"rz"};
  translation_locked.name = "roll";
  translation_locked.position = {2.0, 1.0};  // apart, so that the three never touch
  BodyConfig roll_locked = box_config(4.0, 0.5);
  roll_locked.position = {0.0, 1.0};
  roll_locked.dofs = {"x", "y"};
  roll_locked.angular_velocity = 2.0;
  auto heave = rigid_in(world, heave_locked);
  auto roll_only = rigid_in(world, translation_locked);
  auto no_roll = rigid_in(world, roll_locked);
  const BodyLoad load{Vec2(3.0, 5.0), 0.7};
  for (int i = 0; i < 20; ++i) {
    for (BodyModel* b :
         {static_cast<BodyModel*>(heave.get()), static_cast<BodyModel*>(roll_only.get()),
          static_cast<BodyModel*>(no_roll.get())})
      b->begin_step(i * coupled_dt, coupled_dt, load);
    world.step(i * coupled_dt, coupled_dt);
    heave->end_step();
    roll_only->end_step();
    no_roll->end_step();
  }
  EXPECT_EQ(heave->kinematics().position.y(), 1.0);
  EXPECT_EQ(heave->kinematics().velocity.y(), 0.0);
  EXPECT_GT(heave->kinematics().position.x(), 4.0);
  EXPECT_EQ(roll_only->kinematics().position, Vec2(2.0, 1.0));
  EXPECT_EQ(roll_only->kinematics().velocity, Vec2::Zero());
  EXPECT_GT(roll_only->kinematics().angle, 0.0);
  EXPECT_EQ(no_roll->kinematics().angle, 0.0);
  EXPECT_EQ(no_roll->kinematics().angular_velocity, 0.0);
  EXPECT_LT(no_roll->kinematics().position.y(), 1.0);
}

void expect_planar(const SpatialState& s) {
  EXPECT_EQ(s.position.z(), 0.0);
  EXPECT_EQ(s.linear_velocity.z(), 0.0);
  EXPECT_EQ(s.angular_velocity.x(), 0.0);
  EXPECT_EQ(s.angular_velocity.y(), 0.0);
  // A rotation about z only: third row and column are those of the identity.
  EXPECT_EQ(s.rotation(2, 2), 1.0);
  EXPECT_EQ(s.rotation(0, 2), 0.0);
  EXPECT_EQ(s.rotation(1, 2), 0.0);
  EXPECT_EQ(s.rotation(2, 0), 0.0);
  EXPECT_EQ(s.rotation(2, 1), 0.0);
}

TEST(RigidBody, BodyInThePlaneNeverGetsZMotionOrRotationAboutXOrY) {
  BulletWorld world(1.0e-4, Vec2(0.0, -9.81));
  BodyConfig config = box_config(4.0, 0.05);
  config.velocity = {1.0, 2.0};
  config.angular_velocity = 3.0;
  auto body = rigid_in(world, config);
  advance(world, *body, {Vec2(5.0, -3.0), 0.2}, 300, 1.0e-3);
  expect_planar(body->spatial_state());
}

TEST(RigidBody, TiltedBoxDroppedOnAFixedFloorStaysPlanarAndComesToRest) {
  // Contacts are solved in 3D; the linear and angular factors keep their response planar.
  BulletWorld world(1.0e-4, Vec2(0.0, -9.81));
  BodyConfig floor_config = box_config(1.0, 1.0);
  floor_config.name = "floor";
  floor_config.shape.width = 4.0;
  floor_config.shape.height = 0.5;
  floor_config.position = {4.0, -0.25};  // top at y = 0
  const BodyModelContext floor_ctx{floor_config, {1.0, 1.0}, world.gravity(), world};
  auto floor = find_body_model("fixed")(floor_ctx);
  BodyConfig config = box_config(4.0, 4.0 * 0.13 / 12.0);
  config.position = {4.0, 0.3};
  config.angle = 0.3;
  auto body = rigid_in(world, config);
  for (int i = 0; i < 2000; ++i) {
    body->begin_step(i * 1e-3, 1e-3, {});
    floor->begin_step(i * 1e-3, 1e-3, {});
    world.step(i * 1e-3, 1e-3);
    body->end_step();
    floor->end_step();
  }
  expect_planar(body->spatial_state());
  const BodyKinematics k = body->kinematics();
  // At rest flat on a face: centre at half a side above the floor (within the 1 % margins).
  const double half_side = std::abs(std::cos(k.angle)) > 0.5 ? 0.1 : 0.15;
  EXPECT_NEAR(k.position.y(), half_side, 0.01);
  EXPECT_LT(k.velocity.norm(), 1e-2);
  EXPECT_EQ(floor->kinematics().position, Vec2(4.0, -0.25));
}

TEST(RigidBody, AngleStaysContinuousPastPi) {
  BulletWorld world(1.0e-4, Vec2::Zero());
  BodyConfig config = box_config(4.0, 0.5);
  config.angular_velocity = 10.0;
  auto body = rigid_in(world, config);
  advance(world, *body, {}, 1000, 1.0e-3);  // 10 rad: past π three times
  EXPECT_NEAR(body->kinematics().angle, 10.0, 1e-9);
}

TEST(RigidBody, SaveAndRestoreOfWorldAndModelRepeatAStepBitForBit) {
  BulletWorld world(1.0e-4, Vec2(0.0, -9.81));
  BodyConfig config = box_config(4.0, 0.05);
  config.velocity = {0.3, 0.0};
  auto body = rigid_in(world, config);
  const BodyLoad load{Vec2(1.0, 20.0), 0.1};
  advance(world, *body, load, 10, 1.0e-3);
  const SavedState world_state = world.save(), body_state = body->save();
  advance(world, *body, load, 3, 1.0e-3, 0.01);
  const BodyKinematics first = body->kinematics();
  const SavedState first_world = world.save();

  advance(world, *body, {Vec2(-50.0, 3.0), -2.0}, 2, 1.0e-3, 0.01);  // a rejected iterate
  world.restore(world_state);
  body->restore(body_state);
  advance(world, *body, load, 3, 1.0e-3, 0.01);
  EXPECT_EQ(world.save().values, first_world.values);
  EXPECT_EQ(body->kinematics().position, first.position);
  EXPECT_EQ(body->kinematics().angle, first.angle);
  EXPECT_EQ(body->kinematics().velocity, first.velocity);
  EXPECT_EQ(body->kinematics().acceleration, first.acceleration);
  EXPECT_EQ(body->kinematics().angular_acceleration, first.angular_acceleration);
}

TEST(RigidBody, FactoryRefusesAWorldThatIsNotBullet) {
  struct NoWorld final : BodyWorld {
    void step(double, double) override {}
    SavedState save() const override { return {}; }
    void restore(const SavedState&) override {}
  } no_world;
  const BodyConfig config = box_config(4.0, 0.5);
  const BodyModelContext ctx{config, {4.0, 0.5}, Vec2(0.0, -9.81), no_world};
  try {
    find_body_model("rigid")(ctx);
    FAIL() << "expected an error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("Bullet"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("bodies.0"), std::string::npos) << e.what();
  }
}

TEST(RigidBody, UnknownDofAndMismatchedGravityAreRejected) {
  BulletWorld world(1.0e-4, Vec2(0.0, -9.81));
  BodyConfig config = box_config(4.0, 0.5);
  config.dofs = {"x", "ry"};
  EXPECT_THROW(rigid_in(world, config), std::invalid_argument);
  config.dofs = {"x"};
  const BodyModelContext ctx{config, {4.0, 0.5}, Vec2(0.0, -9.8), world};
  EXPECT_THROW(RigidBody body(ctx), std::invalid_argument);
}

}  // namespace
}  // namespace isphbs
