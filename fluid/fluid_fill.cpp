#include "fluid/fluid_fill.h"

#include <algorithm>
#include <cmath>

#include "fluid/polyline.h"

namespace isphbs {

std::vector<Vec2> fill_box(const Vec2& min, const Vec2& max, double dx, const std::optional<CosineTop>& top) {
  std::vector<Vec2> out;
  const double amp = top ? std::abs(top->amplitude) : 0.0;
  const int nx = static_cast<int>(std::lround((max.x() - min.x()) / dx));
  const int ny = static_cast<int>(std::ceil((max.y() + amp - min.y()) / dx - 1e-9));
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const Vec2 p(min.x() + (i + 0.5) * dx, min.y() + (j + 0.5) * dx);
      double y_top = max.y();
      if (top) y_top += top->amplitude * std::cos(top->wavenumber * p.x() + top->phase);
      if (p.y() < y_top) out.push_back(p);
    }
  return out;
}

std::vector<Vec2> fill_polygon(std::span<const Vec2> polygon, double dx) {
  Vec2 lo = polygon[0], hi = polygon[0];
  for (const Vec2& p : polygon) { lo = lo.cwiseMin(p); hi = hi.cwiseMax(p); }
  std::vector<Vec2> out;
  const int nx = static_cast<int>(std::ceil((hi.x() - lo.x()) / dx));
  const int ny = static_cast<int>(std::ceil((hi.y() - lo.y()) / dx));
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const Vec2 p(lo.x() + (i + 0.5) * dx, lo.y() + (j + 0.5) * dx);
      if (contains(polygon, p)) out.push_back(p);
    }
  return out;
}

void clip(std::vector<Vec2>& points, const std::function<double(const Vec2&)>& distance, double clearance) {
  std::erase_if(points, [&](const Vec2& p) { return distance(p) < clearance; });
}

}  // namespace isphbs
