// Closed-form and shoelace moments of the body shapes; see mass_properties.h.
#include "bodies/mass_properties.h"

#include <cmath>
#include <numbers>
#include <sstream>
#include <stdexcept>

namespace isphbs {
namespace {

[[noreturn]] void fail(const std::string& where, const std::string& what) {
  throw std::invalid_argument(where + ": " + what);
}

ShapeMoments box_moments(const BodyShape& shape, const std::string& where) {
  const double w = shape.width, h = shape.height;
  if (!(w > 0.0) || !(h > 0.0)) fail(where, "box width and height must be positive");
  const double area = w * h;
  return {area, area * (w * w + h * h) / 12.0, Vec2::Zero()};
}

ShapeMoments circle_moments(const BodyShape& shape, const std::string& where) {
  const double r = shape.radius;
  if (!(r > 0.0)) fail(where, "circle radius must be positive");
  const double area = std::numbers::pi * r * r;
  return {area, 0.5 * area * r * r, Vec2::Zero()};
}

ShapeMoments polygon_moments(const BodyShape& shape, const std::string& where) {
  const auto& p = shape.polygon;
  if (p.size() < 3) fail(where, "a polygon needs at least three vertices");
  double twice_area = 0.0, twelve_j = 0.0;
  Vec2 six_a_centroid = Vec2::Zero();
  double extent = 0.0;  // largest vertex distance from the origin, the scale for tolerances
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Vec2& a = p[i];
    const Vec2& b = p[(i + 1) % p.size()];
    const double c = cross(a, b);  // twice the signed area of triangle (0, a, b)
    twice_area += c;
    twelve_j += c * (a.dot(a) + a.dot(b) + b.dot(b));
    six_a_centroid += c * (a + b);
    extent = std::max(extent, a.norm());
  }
  if (!(twice_area > 1.0e-12 * extent * extent))
    fail(where, "polygon must be counter-clockwise with positive area (signed area " +
                    std::to_string(0.5 * twice_area) + " m²)");
  const double area = 0.5 * twice_area;
  return {area, twelve_j / 12.0, six_a_centroid / (6.0 * area)};
}

/// A length scale of the shape, for the centroid tolerance.
double shape_size(const ShapeMoments& m) { return std::sqrt(m.area); }

}  // namespace

ShapeMoments shape_moments(const BodyShape& shape, const std::string& where) {
  switch (shape.type) {
    case BodyShape::Type::box:
      return box_moments(shape, where);
    case BodyShape::Type::circle:
      return circle_moments(shape, where);
    case BodyShape::Type::polygon:
      return polygon_moments(shape, where);
  }
  fail(where, "unknown shape type");
}

MassProperties mass_properties_of(const BodyConfig& config) {
  const std::string& where = config.key_path.empty() ? config.name : config.key_path;
  const ShapeMoments moments = shape_moments(config.shape, where + ".shape");

  if (config.density && config.mass) fail(where, "give density or mass, not both");
  if (!config.density && !config.mass) fail(where, "give density or mass");
  MassProperties props;
  if (config.mass) {
    if (!(*config.mass > 0.0)) fail(where + ".mass", "must be positive");
    props.mass = *config.mass;
  } else {
    if (!(*config.density > 0.0)) fail(where + ".density", "must be positive");
    props.mass = *config.density * moments.area;
  }

  if (config.inertia) {
    if (!(*config.inertia > 0.0)) fail(where + ".inertia", "must be positive");
    props.inertia = *config.inertia;
    return props;
  }
  // Derived inertia: a uniform body, whose centre of mass (the body-frame origin) must then
  // be the centroid of its shape. 0.1 % of the body size forgives hand-rounded vertices.
  if (moments.centroid.norm() > 1.0e-3 * shape_size(moments)) {
    std::ostringstream msg;
    msg << "the polygon centroid (" << moments.centroid.x() << ", " << moments.centroid.y()
        << ") is not at the body-frame origin, which is the centre of mass; centre the "
           "vertices on the centroid, or give the inertia of the non-uniform body";
    fail(where + ".shape", msg.str());
  }
  props.inertia = props.mass * moments.polar_moment / moments.area;
  return props;
}

}  // namespace isphbs
