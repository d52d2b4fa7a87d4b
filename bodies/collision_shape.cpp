// Extruded collision shapes; see collision_shape.h.
#include "bodies/collision_shape.h"

#include <btBulletDynamicsCommon.h>

#include <algorithm>
#include <limits>
#include <stdexcept>

namespace isphbs {
namespace {

constexpr double half_span = 0.5;  // unit span: loads and masses are per metre
constexpr double margin_fraction = 0.01;

std::unique_ptr<btCollisionShape> polygon_hull(const std::vector<Vec2>& vertices) {
  if (vertices.size() < 3) throw std::invalid_argument("collision polygon needs three vertices");
  auto hull = std::make_unique<btConvexHullShape>();
  Vec2 lo = Vec2::Constant(std::numeric_limits<double>::max()), hi = -lo;
  for (const Vec2& p : vertices) {
    hull->addPoint(btVector3(p.x(), p.y(), -half_span), false);
    hull->addPoint(btVector3(p.x(), p.y(), half_span), false);
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  hull->recalcLocalAabb();
  hull->setMargin(margin_fraction * (hi - lo).minCoeff());
  return hull;
}

}  // namespace

std::unique_ptr<btCollisionShape> make_collision_shape(const BodyShape& shape) {
  switch (shape.type) {
    case BodyShape::Type::box: {
      auto box =
          std::make_unique<btBoxShape>(btVector3(0.5 * shape.width, 0.5 * shape.height, half_span));
      box->setMargin(margin_fraction * std::min(shape.width, shape.height));
      return box;
    }
    case BodyShape::Type::circle: {
      auto cylinder =
          std::make_unique<btCylinderShapeZ>(btVector3(shape.radius, shape.radius, half_span));
      cylinder->setMargin(margin_fraction * 2.0 * shape.radius);
      return cylinder;
    }
    case BodyShape::Type::polygon:
      return polygon_hull(shape.polygon);
  }
  throw std::invalid_argument("unknown body shape type");
}

}  // namespace isphbs
