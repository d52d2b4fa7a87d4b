#pragma once
// Two-dimensional vectors and tensors used throughout the fluid module.
#include <Eigen/Core>
#include <Eigen/LU>

namespace isphbs {

using Vec2 = Eigen::Vector2d;
using Mat2 = Eigen::Matrix2d;

/// z-component of the 2D cross product a × b.
inline double cross(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

/// The vector ω ẑ × r for a scalar rate ω about z.
inline Vec2 perp_times(double omega, const Vec2& r) { return {-omega * r.y(), omega * r.x()}; }

}  // namespace isphbs
