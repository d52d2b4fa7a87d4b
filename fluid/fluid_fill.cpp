#include "fluid/fluid_fill.h"

#include <algorithm>
#include <cmath>

#include "fluid/polyline.h"

namespace isphbs {

std::vector<Vec2> fill_box(const Vec2& min, const Vec2& max, double dx, const std::optional<CosineTop>& top) {
  std::vector<Vec2> out;
  const int nx = static_cast<int>(std::lround((max.x() - min.x()) / dx));
  const int ny = std::max(1, static_cast<int>(std::lround((max.y() - min.y()) / dx)));
  for (int i = 0; i < nx; ++i) {
    const double x = min.x() + (i + 0.5) * dx;
    // Under a cosine top every column keeps the ny particles of the flat block, spaced
    // evenly up to its own top: the water a column stands for then ends at y_top exactly.
    // Clipping a lattice at y_top instead rounds each column to whole spacings, a
    // staircase whose error (up to dx/2) is as large as a small wave: a 0.8 dx standing
    // wave started with a third harmonic of a quarter of its amplitude.
    double height = max.y() - min.y();
    if (top) height += top->amplitude * std::cos(top->wavenumber * x + top->phase);
    if (height <= 0.0) continue;
    const double dy = top ? height / ny : dx;
    for (int j = 0; j < ny; ++j) out.emplace_back(x, min.y() + (j + 0.5) * dy);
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
