#pragma once
// Sanity of the outlines a case draws (fluid polygons, body polygons, wall polylines),
// checked before any scene exists so that a bad vertex is reported at its line.
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "fluid/vec2.h"

namespace isphbs {

/// Shoelace area of a closed polygon: positive when counter-clockwise.
double signed_area(const std::vector<Vec2>& polygon);

/// Area centroid of a closed polygon of non-zero area.
Vec2 polygon_centroid(const std::vector<Vec2>& polygon);

/// Whether the closed segments [a, b] and [c, d] share at least one point.
bool segments_touch(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d);

/// What is wrong with a closed polygon, counter-clockwise with ≥ 3 vertices as the case
/// format asks: coinciding vertices, edges that cross, touch or fold back, zero area, or a
/// clockwise order. nullopt when it is a simple counter-clockwise polygon.
std::optional<std::string> polygon_defect(const std::vector<Vec2>& polygon);

/// What is wrong with an open wall polyline: zero-length segments, or a point visited
/// twice (except the last closing onto the first). nullopt when fine.
std::optional<std::string> polyline_defect(const std::vector<Vec2>& polyline);

}  // namespace isphbs
