#include "coupling/outline_checks.h"

#include <algorithm>
#include <cmath>

#include "coupling/case_scalar.h"

namespace isphbs {
namespace {

/// Sign of the turn a → b → c: > 0 left, < 0 right, 0 collinear.
double orientation(const Vec2& a, const Vec2& b, const Vec2& c) {
  return cross(b - a, c - a);
}

/// c lies within the bounding box of [a, b] (used once a, b, c are known to be collinear).
bool within(const Vec2& a, const Vec2& b, const Vec2& c) {
  return std::min(a.x(), b.x()) <= c.x() && c.x() <= std::max(a.x(), b.x()) &&
         std::min(a.y(), b.y()) <= c.y() && c.y() <= std::max(a.y(), b.y());
}

std::string point_text(const Vec2& p) {
  // Appended piecewise: GCC 12 warns falsely (-Wrestrict, bug 105651) on "[" + std::string.
  std::string text("[");
  text += format_number(p.x()) + ", " + format_number(p.y()) + "]";
  return text;
}

double extent(const std::vector<Vec2>& points) {
  Vec2 lo = points.front(), hi = points.front();
  for (const Vec2& p : points) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  return (hi - lo).norm();
}

}  // namespace

double signed_area(const std::vector<Vec2>& polygon) {
  double twice_area = 0.0;
  for (std::size_t i = 0; i < polygon.size(); ++i)
    twice_area += cross(polygon[i], polygon[(i + 1) % polygon.size()]);
  return 0.5 * twice_area;
}

Vec2 polygon_centroid(const std::vector<Vec2>& polygon) {
  // c = 1/(6A) Σ (p_i + p_{i+1}) (p_i × p_{i+1})
  Vec2 sum = Vec2::Zero();
  for (std::size_t i = 0; i < polygon.size(); ++i) {
    const Vec2& p = polygon[i];
    const Vec2& q = polygon[(i + 1) % polygon.size()];
    sum += (p + q) * cross(p, q);
  }
  return sum / (6.0 * signed_area(polygon));
}

bool segments_touch(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d) {
  const double o1 = orientation(a, b, c), o2 = orientation(a, b, d);
  const double o3 = orientation(c, d, a), o4 = orientation(c, d, b);
  if (((o1 > 0 && o2 < 0) || (o1 < 0 && o2 > 0)) && ((o3 > 0 && o4 < 0) || (o3 < 0 && o4 > 0)))
    return true;
  return (o1 == 0 && within(a, b, c)) || (o2 == 0 && within(a, b, d)) ||
         (o3 == 0 && within(c, d, a)) || (o4 == 0 && within(c, d, b));
}

std::optional<std::string> polygon_defect(const std::vector<Vec2>& polygon) {
  const std::size_t n = polygon.size();
  if (n < 3) return "needs at least 3 vertices, got " + std::to_string(n);
  for (std::size_t j = 1; j < n; ++j)
    for (std::size_t i = 0; i < j; ++i)
      if (!((polygon[j] - polygon[i]).norm() > 0.0))  // == or too close for a distance
        return "vertices " + std::to_string(i) + " and " + std::to_string(j) + " coincide at " +
               point_text(polygon[i]);
  auto edge = [&](std::size_t i) { return std::pair(polygon[i], polygon[(i + 1) % n]); };
  for (std::size_t i = 0; i < n; ++i) {
    // Neighbouring edges share a vertex; they are wrong only when they fold back onto each other.
    const auto [a, b] = edge(i);
    const Vec2& c = polygon[(i + 2) % n];
    const Vec2 d0 = (b - a).normalized(), d1 = (c - b).normalized();
    if (std::abs(cross(d0, d1)) < 1e-9 && d0.dot(d1) < 0)
      return "edges " + std::to_string(i) + " and " + std::to_string((i + 1) % n) +
             " fold back onto each other at " + point_text(b);
    for (std::size_t j = i + 2; j < n; ++j) {
      if (i == 0 && j == n - 1) continue;  // neighbours through the closing vertex
      const auto [c0, d0] = edge(j);
      if (segments_touch(a, b, c0, d0))
        return "edges " + std::to_string(i) + " and " + std::to_string(j) +
               " cross: the outline must not intersect itself";
    }
  }
  const double area = signed_area(polygon);
  const double scale = extent(polygon);
  if (std::abs(area) <= 1e-12 * scale * scale) return std::string("has zero area");
  if (area < 0)
    return "is clockwise (signed area " + format_number(area) +
           "); list the vertices counter-clockwise";
  return std::nullopt;
}

std::optional<std::string> polyline_defect(const std::vector<Vec2>& polyline) {
  const std::size_t n = polyline.size();
  if (n < 2) return "needs at least 2 points, got " + std::to_string(n);
  // Not only ==: points 1e-300 apart differ, but their distance underflows to 0.
  for (std::size_t i = 0; i + 1 < n; ++i)
    if (!((polyline[i + 1] - polyline[i]).norm() > 0.0))
      return "points " + std::to_string(i) + " and " + std::to_string(i + 1) + " coincide at " +
             point_text(polyline[i]) + " (a zero-length segment)";
  for (std::size_t j = 2; j < n; ++j)
    for (std::size_t i = 0; i + 1 < j; ++i) {
      const bool closes_loop = i == 0 && j == n - 1 && n >= 4;
      if (polyline[i] == polyline[j] && !closes_loop)
        return "point " + std::to_string(j) + " repeats point " + std::to_string(i) + " at " +
               point_text(polyline[i]);
    }
  // A wall that turns back along itself has no side for the fluid at the turn.
  for (std::size_t i = 0; i + 2 < n; ++i) {
    const Vec2 d0 = (polyline[i + 1] - polyline[i]).normalized();
    const Vec2 d1 = (polyline[i + 2] - polyline[i + 1]).normalized();
    if (std::abs(cross(d0, d1)) < 1e-9 && d0.dot(d1) < 0.0)
      return "segments " + std::to_string(i) + " and " + std::to_string(i + 1) +
             " fold back onto each other at " + point_text(polyline[i + 1]);
  }
  return std::nullopt;
}

}  // namespace isphbs
