// Mass properties of body shapes against closed forms (bodies/mass_properties.h).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include "bodies/mass_properties.h"

namespace isphbs {
namespace {

BodyConfig body_with(BodyShape shape) {
  BodyConfig config;
  config.name = "b";
  config.key_path = "bodies.0";
  config.shape = std::move(shape);
  config.density = 500.0;
  return config;
}

BodyShape box(double w, double h) {
  BodyShape s;
  s.type = BodyShape::Type::box;
  s.width = w;
  s.height = h;
  return s;
}

BodyShape polygon(std::vector<Vec2> vertices) {
  BodyShape s;
  s.type = BodyShape::Type::polygon;
  s.polygon = std::move(vertices);
  return s;
}

std::string message_of(const BodyConfig& config) {
  try {
    mass_properties_of(config);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(MassProperties, BoxHasMassRhoWHAndInertiaMTimesWSquaredPlusHSquaredOver12) {
  const MassProperties p = mass_properties_of(body_with(box(0.3, 0.2)));
  const double m = 500.0 * 0.3 * 0.2;
  EXPECT_NEAR(p.mass, m, 1e-12 * m);
  EXPECT_NEAR(p.inertia, m * (0.09 + 0.04) / 12.0, 1e-12 * p.inertia);
}

TEST(MassProperties, DiscHasInertiaMRSquaredOverTwo) {
  BodyShape disc;
  disc.type = BodyShape::Type::circle;
  disc.radius = 0.15;
  const MassProperties p = mass_properties_of(body_with(disc));
  const double m = 500.0 * std::numbers::pi * 0.15 * 0.15;
  EXPECT_NEAR(p.mass, m, 1e-12 * m);
  EXPECT_NEAR(p.inertia, 0.5 * m * 0.15 * 0.15, 1e-12 * p.inertia);
}

TEST(MassProperties, SquareAsPolygonWithEdgeMidpointsEqualsTheBox) {
  // Eight vertices: the corners and the edge midpoints, counter-clockwise.
  const double a = 0.2;
  const MassProperties as_polygon = mass_properties_of(
      body_with(polygon({{-a, -a}, {0, -a}, {a, -a}, {a, 0}, {a, a}, {0, a}, {-a, a}, {-a, 0}})));
  const MassProperties as_box = mass_properties_of(body_with(box(2 * a, 2 * a)));
  EXPECT_NEAR(as_polygon.mass, as_box.mass, 1e-12 * as_box.mass);
  EXPECT_NEAR(as_polygon.inertia, as_box.inertia, 1e-12 * as_box.inertia);
}

TEST(MassProperties, TriangleAboutItsCentroidHasPolarMomentASumOfSquaredSidesOver36) {
  // Right triangle legs 0.3, 0.6, vertices shifted so the centroid is the origin.
  const Vec2 c(0.1, 0.2);
  const auto shape = polygon({Vec2(0, 0) - c, Vec2(0.3, 0) - c, Vec2(0, 0.6) - c});
  const ShapeMoments moments = shape_moments(shape);
  const double area = 0.5 * 0.3 * 0.6, sides2 = 0.09 + 0.36 + 0.45;
  EXPECT_NEAR(moments.area, area, 1e-14);
  EXPECT_NEAR(moments.polar_moment, area * sides2 / 36.0, 1e-15);
  EXPECT_NEAR(moments.centroid.norm(), 0.0, 1e-15);
}

TEST(MassProperties, GivenMassAndInertiaOverrideTheShape) {
  BodyConfig config = body_with(box(0.3, 0.2));
  config.density.reset();
  config.mass = 12.0;
  EXPECT_NEAR(mass_properties_of(config).inertia, 12.0 * 0.13 / 12.0, 1e-14);
  config.inertia = 0.7;
  EXPECT_EQ(mass_properties_of(config).mass, 12.0);
  EXPECT_EQ(mass_properties_of(config).inertia, 0.7);
}

TEST(MassProperties, ClockwisePolygonIsRejectedNamingTheKeyPath) {
  const std::string msg = message_of(body_with(polygon({{0, 0}, {0, 1}, {1, 0}})));
  EXPECT_NE(msg.find("bodies.0.shape"), std::string::npos) << msg;
  EXPECT_NE(msg.find("counter-clockwise"), std::string::npos) << msg;
}

TEST(MassProperties, UniformPolygonOffItsCentroidIsRejectedUnlessInertiaIsGiven) {
  BodyConfig config = body_with(polygon({{0, 0}, {1, 0}, {1, 1}, {0, 1}}));
  EXPECT_NE(message_of(config).find("centroid"), std::string::npos);
  config.inertia = 2.0;  // a non-uniform body that knows its own inertia
  EXPECT_EQ(mass_properties_of(config).inertia, 2.0);
}

TEST(MassProperties, DensityAndMassAreExclusiveAndOneIsRequired) {
  BodyConfig config = body_with(box(1, 1));
  config.mass = 3.0;
  EXPECT_NE(message_of(config).find("not both"), std::string::npos);
  config.mass.reset();
  config.density.reset();
  EXPECT_NE(message_of(config).find("give density or mass"), std::string::npos);
}

TEST(MassProperties, NonPositiveSizesAreRejected) {
  EXPECT_THROW(mass_properties_of(body_with(box(0.0, 1.0))), std::invalid_argument);
  BodyShape disc;
  disc.type = BodyShape::Type::circle;
  disc.radius = -1.0;
  EXPECT_THROW(mass_properties_of(body_with(disc)), std::invalid_argument);
  EXPECT_THROW(mass_properties_of(body_with(polygon({{0, 0}, {1, 0}}))), std::invalid_argument);
}

}  // namespace
}  // namespace isphbs
