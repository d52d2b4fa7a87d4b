#pragma once
// Two-dimensional vectors and tensors used throughout the fluid module.
#include <algorithm>
#include <cmath>

#include <Eigen/Core>
#include <Eigen/LU>

namespace isphbs {

using Vec2 = Eigen::Vector2d;
using Mat2 = Eigen::Matrix2d;

/// Singular values (largest, smallest) of a 2×2 in closed form: σ² = (s ± √(s² − 4 det²))/2,
/// s = ‖m‖²_F.
inline Vec2 singular_values(const Mat2& m) {
  const double s = m.squaredNorm(), det = m.determinant();
  const double root = std::sqrt(std::max(0.0, s * s - 4.0 * det * det));
  return {std::sqrt(0.5 * (s + root)), std::sqrt(std::max(0.0, 0.5 * (s - root)))};
}

/// z-component of the 2D cross product a × b.
inline double cross(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

/// The vector ω ẑ × r for a scalar rate ω about z.
inline Vec2 perp_times(double omega, const Vec2& r) { return {-omega * r.y(), omega * r.x()}; }

}  // namespace isphbs
