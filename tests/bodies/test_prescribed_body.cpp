// Model `prescribed`: sine motions against their analytic derivatives, tables (and the
// bodies.csv of an earlier run) interpolated and differenced, and clear errors
// (bodies/prescribed_body.h, bodies/motion_table.h).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <string>

#include "bodies/mass_properties.h"
#include "bodies/motion_table.h"
#include "bodies/prescribed_body.h"
#include "bodies/registry.h"

namespace isphbs {
namespace {

/// A world that is not Bullet: prescribed bodies need none.
struct NoWorld final : BodyWorld {
  void step(double, double) override {}
  SavedState save() const override { return {}; }
  void restore(const SavedState&) override {}
};

BodyConfig prescribed_box() {
  BodyConfig config;
  config.name = "paddle";
  config.key_path = "bodies.1";
  config.model = "prescribed";
  config.shape.type = BodyShape::Type::box;
  config.shape.width = 0.3;
  config.shape.height = 0.2;
  config.mass = 10.0;
  config.position = {2.0, 0.5};
  config.angle = 0.1;
  return config;
}

std::filesystem::path write_file(const std::string& name, const std::string& text) {
  const auto path = std::filesystem::path(::testing::TempDir()) / name;
  std::ofstream(path) << text;
  return path;
}

std::string error_of(const std::filesystem::path& path, const std::string& body) {
  try {
    MotionTable::read(path, body);
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

void step(BodyModel& body, double t, double dt) {
  body.begin_step(t, dt, {Vec2(1.0e6, 1.0e6), 1.0e6});  // a load that must change nothing
  body.end_step();
}

TEST(PrescribedBody, SineMotionHasAnalyticPositionVelocityAndAcceleration) {
  BodyConfig config = prescribed_box();
  config.motion.y = SineMotion{0.05, 1.2, 0.3};
  config.motion.angle = SineMotion{0.2, 2.0, 0.0};
  NoWorld world;
  auto body = find_body_model("prescribed")({config, {10.0, 0.1}, Vec2(0.0, -9.81), world});
  EXPECT_FALSE(body->responds_to_load());
  EXPECT_DOUBLE_EQ(body->kinematics().position.y(), 0.5 + 0.05 * std::sin(0.3));

  step(*body, 0.3, 0.07);
  const double t = 0.37, w = 2.0 * std::numbers::pi / 1.2, wa = 2.0 * std::numbers::pi / 2.0;
  const BodyKinematics k = body->kinematics();
  EXPECT_EQ(k.position.x(), 2.0);
  EXPECT_EQ(k.velocity.x(), 0.0);
  EXPECT_DOUBLE_EQ(k.position.y(), 0.5 + 0.05 * std::sin(w * t + 0.3));
  EXPECT_DOUBLE_EQ(k.velocity.y(), 0.05 * w * std::cos(w * t + 0.3));
  EXPECT_DOUBLE_EQ(k.acceleration.y(), -0.05 * w * w * std::sin(w * t + 0.3));
  EXPECT_DOUBLE_EQ(k.angle, 0.1 + 0.2 * std::sin(wa * t));
  EXPECT_DOUBLE_EQ(k.angular_velocity, 0.2 * wa * std::cos(wa * t));
  EXPECT_DOUBLE_EQ(k.angular_acceleration, -0.2 * wa * wa * std::sin(wa * t));
}

TEST(PrescribedBody, RestoreReturnsToTheSavedTime) {
  BodyConfig config = prescribed_box();
  config.motion.x = SineMotion{0.1, 1.0, 0.0};
  NoWorld world;
  PrescribedBody body({config, {10.0, 0.1}, Vec2(0.0, -9.81), world});
  step(body, 0.0, 0.1);
  const SavedState saved = body.save();
  const BodyKinematics at_saved = body.kinematics();
  step(body, 0.1, 0.25);
  body.restore(saved);
  EXPECT_EQ(body.kinematics().position, at_saved.position);
  EXPECT_EQ(body.kinematics().velocity, at_saved.velocity);
}

TEST(PrescribedBody, TableOfAnEarlierRunIsFilteredByBodyNameAndInterpolated) {
  // Two bodies interleaved, as bodies.csv has them; body a: x = 1 + 2t, y = t², angle 0.1 t.
  std::string csv = "time,body,x,y,angle,vx,vy,omega,fx,fy,mz,coupling_iterations\n";
  for (int i = 0; i <= 5; ++i) {
    const double t = 0.1 * i;
    csv += std::to_string(t) + ",a," + std::to_string(1 + 2 * t) + "," + std::to_string(t * t) +
           "," + std::to_string(0.1 * t) + ",2," + std::to_string(2 * t) + ",0.1,0,0,0,3\n";
    csv += std::to_string(t) + ",b,7,8,0,0,0,0,0,0,0,3\n";
  }
  BodyConfig config = prescribed_box();
  config.name = "a";
  config.motion.table = write_file("run_bodies.csv", csv).string();
  NoWorld world;
  auto body = find_body_model("prescribed")({config, {10.0, 0.1}, Vec2(0.0, -9.81), world});
  step(*body, 0.2, 0.05);
  const BodyKinematics k = body->kinematics();
  EXPECT_NEAR(k.position.x(), 1.5, 1e-12);
  EXPECT_NEAR(k.position.y(), 0.5 * (0.04 + 0.09), 1e-12);  // linear between the samples
  EXPECT_NEAR(k.angle, 0.025, 1e-12);
  EXPECT_NEAR(k.velocity.y(), 0.5, 1e-12);     // the table's vy, interpolated
  EXPECT_NEAR(k.acceleration.y(), 2.0, 1e-9);  // central difference of vy
  EXPECT_NEAR(k.angular_velocity, 0.1, 1e-12);

  config.name = "b";
  auto other = find_body_model("prescribed")({config, {10.0, 0.1}, Vec2(0.0, -9.81), world});
  EXPECT_EQ(other->kinematics().position, Vec2(7.0, 8.0));
}

TEST(PrescribedBody, ThreePointDifferencesOfAPoseTableAreExactForQuadraticMotion) {
  // x = t² on unevenly spaced samples, no velocity columns: v = 2t and a = 2 at every
  // sample, ends included, and linear between samples.
  const double times[] = {0.0, 0.1, 0.25, 0.3, 0.6};
  std::string csv = "time,x,y,angle\n";
  for (double t : times) csv += std::to_string(t) + "," + std::to_string(t * t) + ",0,0\n";
  const MotionTable table = MotionTable::read(write_file("quadratic.csv", csv), "ignored");
  for (double t : times) {
    EXPECT_NEAR(table.at(t).velocity.x(), 2.0 * t, 1e-12) << t;
    EXPECT_NEAR(table.at(t).acceleration.x(), 2.0, 1e-9) << t;
  }
  EXPECT_NEAR(table.at(0.45).velocity.x(), 0.9, 1e-12);
  EXPECT_NEAR(table.at(0.45).position.x(), 0.5 * (0.09 + 0.36), 1e-12);
  EXPECT_THROW(table.at(0.7), std::runtime_error);
}

TEST(PrescribedBody, TableErrorsNameTheFileAndLine) {
  const auto missing = std::filesystem::path(::testing::TempDir()) / "no_such_table.csv";
  EXPECT_NE(error_of(missing, "a").find("no_such_table.csv"), std::string::npos);

  const auto no_angle = write_file("no_angle.csv", "time,x,y\n0,0,0\n1,1,1\n");
  const std::string no_angle_error = error_of(no_angle, "a");
  EXPECT_NE(no_angle_error.find("missing column(s) angle"), std::string::npos) << no_angle_error;

  const auto two_bodies =
      write_file("two_bodies.csv", "time,body,x,y,angle\n0,a,0,0,0\n0,b,0,0,0\n");
  const std::string absent = error_of(two_bodies, "c");
  EXPECT_NE(absent.find("'c'"), std::string::npos) << absent;
  EXPECT_NE(absent.find("a, b"), std::string::npos) << absent;

  const auto backwards =
      write_file("backwards.csv", "time,x,y,angle\n0,0,0,0\n0.2,0,0,0\n0.1,0,0,0\n");
  const std::string backwards_error = error_of(backwards, "a");
  EXPECT_NE(backwards_error.find("backwards.csv:4"), std::string::npos) << backwards_error;
  EXPECT_NE(backwards_error.find("does not increase"), std::string::npos) << backwards_error;

  const auto ragged = write_file("ragged.csv", "time,x,y,angle\n0,0,0,0\n1,1,1\n");
  EXPECT_NE(error_of(ragged, "a").find("ragged.csv:3"), std::string::npos);
  const auto text = write_file("text.csv", "time,x,y,angle\n0,0,0,0\n1,one,1,1\n");
  EXPECT_NE(error_of(text, "a").find("'one' is not a finite number"), std::string::npos);
  const auto single = write_file("single.csv", "time,x,y,angle\n0,0,0,0\n");
  EXPECT_NE(error_of(single, "a").find("at least two rows"), std::string::npos);
}

TEST(PrescribedBody, QuotedBodyNamesAreReadAsCsvTableWritesThem) {
  const auto quoted = write_file(
      "quoted.csv", "time,body,x,y,angle\n0,\"pontoon, left\",1,2,0\n1,\"pontoon, left\",3,2,0\n");
  EXPECT_NEAR(MotionTable::read(quoted, "pontoon, left").at(0.5).position.x(), 2.0, 1e-15);
}

TEST(PrescribedBody, MotionMustBeASineOrATableNotBothNorNeither) {
  NoWorld world;
  BodyConfig config = prescribed_box();
  EXPECT_THROW(PrescribedBody({config, {}, Vec2::Zero(), world}), std::invalid_argument);
  config.motion.x = SineMotion{0.1, 1.0, 0.0};
  config.motion.table = "somewhere.csv";
  EXPECT_THROW(PrescribedBody({config, {}, Vec2::Zero(), world}), std::invalid_argument);
  config.motion.table.reset();
  config.motion.x->period = 0.0;
  try {
    PrescribedBody body({config, {}, Vec2::Zero(), world});
    FAIL() << "expected an error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("bodies.1.motion.x.period"), std::string::npos)
        << e.what();
  }
}

TEST(PrescribedBody, RisingPlatformInTheBulletWorldLiftsARigidBallRestingOnIt) {
  // The platform's kinematic stand-in carries the ball up by 0.1 m in 0.5 s; without it the
  // ball would fall freely, by g t²/2 ≈ 1.2 m.
  auto world = make_body_world(1.0e-4, Vec2(0.0, -9.81));
  BodyConfig platform = prescribed_box();
  platform.shape.width = 1.0;
  platform.shape.height = 0.1;
  platform.position = {4.0, 0.0};
  platform.angle = 0.0;
  platform.motion.y = SineMotion{0.1, 2.0, 0.0};
  BodyConfig ball;
  ball.name = "ball";
  ball.shape.type = BodyShape::Type::circle;
  ball.shape.radius = 0.05;
  ball.density = 500.0;
  ball.position = {4.0, 0.1};
  const Vec2 g(0.0, -9.81);
  auto lift = find_body_model("prescribed")({platform, mass_properties_of(platform), g, *world});
  auto rider = find_body_model("rigid")({ball, mass_properties_of(ball), g, *world});
  for (int i = 0; i < 500; ++i) {
    lift->begin_step(i * 1e-3, 1e-3, {});
    rider->begin_step(i * 1e-3, 1e-3, {});
    world->step(i * 1e-3, 1e-3);
    lift->end_step();
    rider->end_step();
  }
  EXPECT_NEAR(lift->kinematics().position.y(), 0.1, 1e-12);
  EXPECT_NEAR(rider->kinematics().position.y(), 0.2, 0.01);
}

}  // namespace
}  // namespace isphbs
