// The bodies' side of the blow-up diagnosis (coupling/blow_up.h): a body whose state or
// load is not finite, whose acceleration the step cannot resolve, whose outline has gone
// through a wall or whose centre of mass has left the domain stops the run, and the
// message names the body and the cause. A body at rest in the tank does not.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "coupling/blow_up.h"

namespace isphbs {
namespace {

/// A body model whose kinematics the test sets.
class Puppet : public BodyModel {
 public:
  BodyKinematics k;
  void begin_step(double, double, const BodyLoad&) override {}
  void end_step() override {}
  BodyKinematics kinematics() const override { return k; }
  MassProperties mass_properties() const override { return {1.0, 1.0}; }
  bool responds_to_load() const override { return true; }
  SavedState save() const override { return {}; }
  void restore(const SavedState&) override {}
};

constexpr double kDt = 1e-3, kH = 0.013;

/// A 1 m x 0.6 m tank, one 0.2 m x 0.1 m box at rest in the middle.
struct Tank {
  Scene scene;
  Puppet* body = nullptr;
  std::vector<WallConfig> walls{WallConfig{{{0.0, 0.6}, {0.0, 0.0}, {1.0, 0.0}, {1.0, 0.6}}, "walls.0"}};
  std::vector<BodyLoad> loads{BodyLoad{}};

  Tank() {
    auto puppet = std::make_unique<Puppet>();
    body = puppet.get();
    body->k.position = {0.5, 0.3};
    SceneBody b;
    b.name = "box";
    b.model = std::move(puppet);
    b.outline = {{-0.1, -0.05}, {0.1, -0.05}, {0.1, 0.05}, {-0.1, 0.05}};
    scene.bodies.push_back(std::move(b));
    scene.domain_min = {-0.1, -0.1};
    scene.domain_max = {1.1, 0.7};
  }
  std::string why() const { return body_blow_up(scene, loads, walls, kDt, kH); }
};

TEST(BodyBlowUp, ABodyAtRestInTheTankIsFine) {
  Tank t;
  EXPECT_EQ(t.why(), "");
  t.body->k.acceleration = {0.0, -9.81};  // free fall: a dt^2 = 1e-5 m, far below h
  EXPECT_EQ(t.why(), "");
}

TEST(BodyBlowUp, NonFiniteStateOrLoadStopsTheRun) {
  Tank t;
  t.body->k.velocity.y() = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(t.why(), "body 'box': non-finite position, velocity or acceleration");
  t.body->k.velocity.y() = 0.0;
  t.body->k.angle = std::numeric_limits<double>::infinity();
  EXPECT_NE(t.why().find("non-finite"), std::string::npos);
  t.body->k.angle = 0.0;
  t.loads[0].moment = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(t.why(), "body 'box': non-finite hydrodynamic load");
}

TEST(BodyBlowUp, AnAccelerationTheStepCannotResolveStopsTheRun) {
  Tank t;
  t.body->k.acceleration = {0.0, 2.0 * kH / (kDt * kDt)};
  EXPECT_NE(t.why().find("body 'box': acceleration"), std::string::npos) << t.why();
  EXPECT_NE(t.why().find("> h = 0.013 m"), std::string::npos) << t.why();
  // An angular acceleration counts at the outline's farthest point (0.112 m from the centre).
  t.body->k.acceleration = Vec2::Zero();
  t.body->k.angular_acceleration = 2.0 * kH / (kDt * kDt) / 0.1;
  EXPECT_NE(t.why().find("acceleration"), std::string::npos) << t.why();
}

TEST(BodyBlowUp, ABodyThroughTheFloorStopsTheRunNamingTheWall) {
  Tank t;
  t.body->k.position = {0.5, 0.04};  // its bottom at y = -0.01
  const std::string why = t.why();
  EXPECT_NE(why.find("body 'box' penetrates walls.0"), std::string::npos) << why;
  EXPECT_NE(why.find("0.01 m behind the wall"), std::string::npos) << why;
  t.body->k.position = {0.5, 0.3};
  t.body->k.angle = 1.2;  // turned in place: clear of the walls
  EXPECT_EQ(t.why(), "");
  t.body->k.position = {0.93, 0.3};  // turned against the right wall
  EXPECT_NE(t.why().find("penetrates walls.0"), std::string::npos) << t.why();
}

TEST(BodyBlowUp, ABodyOutsideTheDomainStopsTheRun) {
  Tank t;
  t.walls.clear();  // an open domain: only the domain's box holds the body
  t.body->k.position = {0.5, 2.0};
  EXPECT_EQ(t.why(), "body 'box' left the domain (centre of mass at [0.5, 2])");
}

}  // namespace
}  // namespace isphbs
