#pragma once
// Plane geometry of walls and fluid blocks: signed distance to a polyline, polygon area
// and containment. A polyline's fluid side is to the left of its direction of travel.
#include <span>
#include <vector>

#include "fluid/vec2.h"

namespace isphbs {

/// Unit normal to the left of segment a→b (the fluid side of a wall).
inline Vec2 left_normal(const Vec2& a, const Vec2& b) {
  const Vec2 t = (b - a).normalized();
  return {-t.y(), t.x()};
}

/// Signed distance from p to an open (or, with `closed`, closed) polyline: positive on
/// the left (fluid) side. At a vertex the sign comes from the bisector of the two
/// adjacent normals, so convex and concave corners are both classified correctly.
double signed_distance(const Vec2& p, std::span<const Vec2> polyline, bool closed);

/// Shoelace area, positive for counter-clockwise polygons.
double signed_area(std::span<const Vec2> polygon);

/// Even-odd point-in-polygon test.
bool contains(std::span<const Vec2> polygon, const Vec2& p);

/// Whether any two non-adjacent edges of a closed polygon cross.
bool self_intersects(std::span<const Vec2> polygon);

}  // namespace isphbs
