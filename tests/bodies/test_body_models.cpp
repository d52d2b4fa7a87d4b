// The registry of body models and model `fixed` (bodies/registry.h, bodies/fixed_body.h).
#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

#include "bodies/bullet_world.h"
#include "bodies/registry.h"

namespace isphbs {
namespace {

BodyConfig fixed_pile() {
  BodyConfig config;
  config.name = "pile";
  config.model = "fixed";
  config.shape.type = BodyShape::Type::circle;
  config.shape.radius = 0.1;
  config.position = {3.0, 0.2};
  config.angle = 0.4;
  config.velocity = {1.0, 1.0};  // ignored: a fixed body does not move
  return config;
}

TEST(BodyModelRegistry, KnowsRigidPrescribedAndFixed) {
  EXPECT_EQ(body_model_names(), (std::vector<std::string>{"rigid", "prescribed", "fixed"}));
  for (const std::string& name : body_model_names()) EXPECT_TRUE(find_body_model(name)) << name;
}

TEST(BodyModelRegistry, RefusesAnUnknownNameListingTheKnownOnes) {
  try {
    find_body_model("floating");
    FAIL() << "expected an error";
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()),
              "unknown body model 'floating' (known: rigid, prescribed, fixed)");
  }
}

TEST(BodyModelRegistry, MakesABulletWorldWithTheGivenSubstepAndGravity) {
  auto world = make_body_world(2.0e-4, Vec2(0.0, -9.81));
  auto* bullet = dynamic_cast<BulletWorld*>(world.get());
  ASSERT_NE(bullet, nullptr);
  EXPECT_EQ(bullet->max_substep(), 2.0e-4);
  EXPECT_EQ(bullet->gravity(), Vec2(0.0, -9.81));
}

TEST(FixedBody, NeverMovesUnderLoadOrGravity) {
  auto world = make_body_world(1.0e-4, Vec2(0.0, -9.81));
  const BodyConfig config = fixed_pile();
  auto pile = find_body_model("fixed")({config, {15.7, 0.08}, Vec2(0.0, -9.81), *world});
  EXPECT_FALSE(pile->responds_to_load());
  EXPECT_EQ(pile->mass_properties().mass, 15.7);
  for (int i = 0; i < 20; ++i) {
    pile->begin_step(i * 1e-3, 1e-3, {Vec2(1.0e5, -1.0e5), 1.0e4});
    world->step(i * 1e-3, 1e-3);
    pile->end_step();
  }
  const BodyKinematics k = pile->kinematics();
  EXPECT_EQ(k.position, Vec2(3.0, 0.2));
  EXPECT_EQ(k.angle, 0.4);
  EXPECT_EQ(k.velocity, Vec2::Zero());
  EXPECT_EQ(k.angular_velocity, 0.0);
  EXPECT_EQ(k.acceleration, Vec2::Zero());
  EXPECT_EQ(k.angular_acceleration, 0.0);
  EXPECT_EQ(world->save().values.front(), 1.0);  // its static stand-in, for moorings and joints
  EXPECT_NO_THROW(pile->restore(pile->save()));
}

TEST(BodyModelRegistry, EveryModelInABulletWorldHasABulletBodyForJointsAndMoorings) {
  auto world = make_body_world(1.0e-4, Vec2(0.0, -9.81));
  struct NoWorld final : BodyWorld {
    void step(double, double) override {}
    SavedState save() const override { return {}; }
    void restore(const SavedState&) override {}
  } no_world;
  BodyConfig config = fixed_pile();
  config.motion.y = SineMotion{0.1, 1.0, 0.0};  // used by prescribed only
  for (const std::string& name : body_model_names()) {
    auto model = find_body_model(name)({config, {15.7, 0.08}, Vec2(0.0, -9.81), *world});
    auto* attached = dynamic_cast<BulletBody*>(model.get());
    ASSERT_NE(attached, nullptr) << name;
    EXPECT_NE(attached->bullet_body(), nullptr) << name;
    if (name == "rigid") continue;  // needs a Bullet world
    auto outside = find_body_model(name)({config, {15.7, 0.08}, Vec2(0.0, -9.81), no_world});
    EXPECT_EQ(dynamic_cast<BulletBody*>(outside.get())->bullet_body(), nullptr) << name;
  }
}

}  // namespace
}  // namespace isphbs
