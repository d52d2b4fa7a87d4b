// The Bullet world of a scene: exact substepping, per-substep hooks, bit-for-bit
// save/restore and determinism, with contacts (bodies/bullet_world.h, method.md §6).
#include <gtest/gtest.h>

#include <memory>
#include <vector>

#include "bodies/bullet_world.h"
#include "bodies/mass_properties.h"
#include "bodies/registry.h"

namespace isphbs {
namespace {

BodyConfig box_at(std::string name, Vec2 position, double angle, std::string model) {
  BodyConfig config;
  config.name = std::move(name);
  config.shape.type = BodyShape::Type::box;
  config.shape.width = 0.3;
  config.shape.height = 0.2;
  config.density = 500.0;
  config.position = position;
  config.angle = angle;
  config.model = std::move(model);
  return config;
}

/// Two boxes tumbling onto a fixed floor and onto each other: contacts from ~0.1 s on.
struct PileScene {
  std::unique_ptr<BodyWorld> world = make_body_world(1.0e-4, Vec2(0.0, -9.81));
  std::vector<BodyConfig> configs{box_at("floor", {4.0, -0.1}, 0.0, "fixed"),
                                  box_at("a", {4.0, 0.2}, 0.4, "rigid"),
                                  box_at("b", {4.1, 0.45}, -0.2, "rigid")};
  std::vector<std::unique_ptr<BodyModel>> bodies;
  double t = 0.0;

  PileScene() {
    configs[0].shape.width = 3.0;
    for (const BodyConfig& config : configs)
      bodies.push_back(find_body_model(config.model)(
          {config, mass_properties_of(config), Vec2(0.0, -9.81), *world}));
  }
  void advance(int steps, double dt = 1.0e-3) {
    for (int i = 0; i < steps; ++i, t += dt) {
      const BodyLoad load{Vec2(0.5, 0.0), 0.01};
      for (auto& body : bodies) body->begin_step(t, dt, load);
      world->step(t, dt);
      for (auto& body : bodies) body->end_step();
    }
  }
  std::vector<SavedState> save_models() const {
    std::vector<SavedState> states;
    for (const auto& body : bodies) states.push_back(body->save());
    return states;
  }
  void restore_models(const std::vector<SavedState>& states) {
    for (std::size_t i = 0; i < bodies.size(); ++i) bodies[i]->restore(states[i]);
  }
};

TEST(BulletWorld, StepTakesAnIntegerNumberOfEqualSubstepsCoveringDt) {
  BulletWorld world(1.0e-4, Vec2::Zero());
  EXPECT_EQ(world.substeps_for(1.0e-3), 10);   // a multiple: h = the fixed substep
  EXPECT_EQ(world.substeps_for(1.05e-3), 11);  // otherwise h = dt/n < fixed substep
  EXPECT_EQ(world.substeps_for(3.0e-5), 1);
  std::vector<std::pair<double, double>> calls;
  world.add_substep_hook([&](double t, double h) { calls.emplace_back(t, h); });
  world.step(2.0, 1.05e-3);
  ASSERT_EQ(calls.size(), 11u);
  for (std::size_t k = 0; k < calls.size(); ++k) {
    EXPECT_EQ(calls[k].second, 1.05e-3 / 11);
    EXPECT_DOUBLE_EQ(calls[k].first, 2.0 + k * 1.05e-3 / 11);
  }
}

TEST(BulletWorld, RemovedHookIsNoLongerCalled) {
  BulletWorld world(1.0e-4, Vec2::Zero());
  int first = 0, second = 0;
  const auto id = world.add_substep_hook([&](double, double) { ++first; });
  world.add_substep_hook([&](double, double) { ++second; });
  world.step(0.0, 2.0e-4);
  world.remove_substep_hook(id);
  world.step(2.0e-4, 2.0e-4);
  EXPECT_EQ(first, 2);
  EXPECT_EQ(second, 4);
}

TEST(BulletWorld, SaveAndRestoreRepeatStepsWithContactsBitForBit) {
  PileScene scene;
  scene.advance(300);  // in contact by now
  const SavedState world_state = scene.world->save();
  const auto model_states = scene.save_models();
  const double t_saved = scene.t;
  scene.advance(50);
  const SavedState reference = scene.world->save();
  const BodyKinematics reference_b = scene.bodies[2]->kinematics();

  scene.world->restore(world_state);
  scene.restore_models(model_states);
  scene.t = t_saved;
  scene.advance(50);
  EXPECT_EQ(scene.world->save().values, reference.values);
  EXPECT_EQ(scene.bodies[2]->kinematics().position, reference_b.position);
  EXPECT_EQ(scene.bodies[2]->kinematics().angle, reference_b.angle);
  EXPECT_EQ(scene.bodies[2]->kinematics().acceleration, reference_b.acceleration);
}

TEST(BulletWorld, TwoFreshWorldsGiveIdenticalResults) {
  PileScene first, second;
  // Interleaved, so that no state is shared between live worlds either.
  for (int i = 0; i < 10; ++i) {
    first.advance(40);
    second.advance(40);
  }
  EXPECT_EQ(first.world->save().values, second.world->save().values);
  for (std::size_t i = 0; i < first.bodies.size(); ++i)
    EXPECT_EQ(first.bodies[i]->kinematics().position, second.bodies[i]->kinematics().position);
}

TEST(BulletWorld, BoxesSettleOnTheFloorInsteadOfFallingThrough) {
  PileScene scene;
  scene.advance(1500);
  EXPECT_GT(scene.bodies[1]->kinematics().position.y(), 0.0);
  EXPECT_GT(scene.bodies[2]->kinematics().position.y(), 0.0);
  EXPECT_EQ(scene.bodies[0]->kinematics().position, Vec2(4.0, -0.1));
}

TEST(BulletWorld, RestoreRefusesAStateOfAnotherWorld) {
  PileScene scene;
  BulletWorld empty(1.0e-4, Vec2::Zero());
  EXPECT_THROW(empty.restore(scene.world->save()), std::invalid_argument);
  EXPECT_THROW(BulletWorld(0.0, Vec2::Zero()), std::invalid_argument);
  EXPECT_THROW(empty.step(0.0, 0.0), std::invalid_argument);
}

}  // namespace
}  // namespace isphbs
