#include "fluid/polyline.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace isphbs {

double signed_distance(const Vec2& p, std::span<const Vec2> v, bool closed) {
  const std::size_t nv = v.size();
  const std::size_t segments = closed ? nv : nv - 1;
  double best = std::numeric_limits<double>::infinity();
  double sign = 1.0;
  for (std::size_t s = 0; s < segments; ++s) {
    const Vec2 a = v[s], b = v[(s + 1) % nv];
    const Vec2 ab = b - a;
    const double len2 = ab.squaredNorm();
    if (len2 <= 0.0) continue;
    const double t = std::clamp((p - a).dot(ab) / len2, 0.0, 1.0);
    const Vec2 q = a + t * ab;
    const double d = (p - q).norm();
    if (d >= best) continue;
    Vec2 n = left_normal(a, b);
    // At an end point shared with a neighbouring segment, use the vertex bisector.
    const bool at_start = t <= 0.0 && (closed || s > 0);
    const bool at_end = t >= 1.0 && (closed || s + 1 < segments);
    if (at_start) n = (n + left_normal(v[(s + nv - 1) % nv], a)).normalized();
    if (at_end) n = (n + left_normal(b, v[(s + 2) % nv])).normalized();
    best = d;
    sign = (p - q).dot(n) >= 0.0 ? 1.0 : -1.0;
  }
  return sign * best;
}

double signed_area(std::span<const Vec2> poly) {
  double a = 0.0;
  for (std::size_t i = 0; i < poly.size(); ++i) a += cross(poly[i], poly[(i + 1) % poly.size()]);
  return 0.5 * a;
}

bool contains(std::span<const Vec2> poly, const Vec2& p) {
  bool inside = false;
  for (std::size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++) {
    const Vec2 a = poly[i], b = poly[j];
    if ((a.y() > p.y()) != (b.y() > p.y()) &&
        p.x() < (b.x() - a.x()) * (p.y() - a.y()) / (b.y() - a.y()) + a.x())
      inside = !inside;
  }
  return inside;
}

namespace {
bool segments_cross(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d) {
  const double d1 = cross(b - a, c - a), d2 = cross(b - a, d - a);
  const double d3 = cross(d - c, a - c), d4 = cross(d - c, b - c);
  return ((d1 > 0) != (d2 > 0)) && ((d3 > 0) != (d4 > 0)) && d1 != 0 && d2 != 0 && d3 != 0 && d4 != 0;
}
}  // namespace

bool self_intersects(std::span<const Vec2> poly) {
  const std::size_t n = poly.size();
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 2; j < n; ++j) {
      if (i == 0 && j == n - 1) continue;  // adjacent through the closing edge
      if (segments_cross(poly[i], poly[(i + 1) % n], poly[j], poly[(j + 1) % n])) return true;
    }
  return false;
}

}  // namespace isphbs
