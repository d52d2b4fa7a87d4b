#pragma once
// Fluid blocks filled with particles on a square lattice of spacing dx, then clipped so
// that no particle stands closer to a wall than the clearance (docs/method.md §4).
#include <functional>
#include <optional>
#include <span>
#include <vector>

#include "fluid/vec2.h"

namespace isphbs {

/// A block's top as y = top + A cos(k x + φ), for standing waves and sloshing.
struct CosineTop {
  double amplitude = 0.0, wavenumber = 0.0, phase = 0.0;
};

/// Lattice points (i + ½)dx, (j + ½)dx from `min` inside the box. Under a cosine top each
/// column's points are stretched evenly up to its top, (j + ½)·(y_top − min.y)/n_y, so the
/// filled surface is the cosine, not a staircase; the spacing then differs from dx by the
/// wave's relative height A/(max.y − min.y).
std::vector<Vec2> fill_box(const Vec2& min, const Vec2& max, double dx, const std::optional<CosineTop>& top);

/// Lattice points inside a polygon, lattice anchored at its bounding box.
std::vector<Vec2> fill_polygon(std::span<const Vec2> polygon, double dx);

/// Fraction of dx a fluid particle must keep from a wall: a lattice point dx/2 off an
/// axis-aligned wall is kept; on slopes, points down to 0.4 dx are kept so that no gap
/// wider than the lattice opens along the wall.
inline constexpr double wall_clearance_fraction = 0.4;

/// Removes the points for which `distance(x)` (signed, positive in the fluid) is below
/// `clearance`.
void clip(std::vector<Vec2>& points, const std::function<double(const Vec2&)>& distance, double clearance);

}  // namespace isphbs
