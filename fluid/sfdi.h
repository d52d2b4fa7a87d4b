#pragma once
// Simplified Finite Difference Interpolation (SFDI; Ma 2008, Sriram & Ma 2012): a
// weighted least-squares first-order Taylor fit, docs/method.md eqs. (11)–(12).
// Exact for linear fields on any neighbour layout, including the truncated supports
// next to walls and the free surface — which is why ISPH_BS uses it for the wall rows.
#include <span>

#include "fluid/kernel.h"
#include "fluid/vec2.h"

namespace isphbs {

/// M⁻¹ of eq. (11) at one particle, or `singular` when the neighbours do not span the
/// plane (fewer than two independent directions).
struct SfdiMoment {
  Mat2 inverse = Mat2::Zero();
  bool singular = true;
};

/// Ratio λmin/λmax of M below which it counts as singular: a neighbourhood that is
/// (nearly) a line cannot give a 2D gradient.
inline constexpr double sfdi_min_eigen_ratio = 1.0e-3;

/// Guarded inverse of a symmetric positive semi-definite 2×2 moment matrix.
SfdiMoment invert_sfdi_moment(const Mat2& m);

/// Builds M = Σ wⱼ Δxⱼ⊗Δxⱼ / rⱼ² over the neighbours j of `xi` accepted by `use(j)`.
template <class Use>
SfdiMoment sfdi_moment(const Vec2& xi, std::span<const Vec2> x, std::span<const int> nbrs,
                       const Kernel& kernel, Use&& use) {
  Mat2 m = Mat2::Zero();
  for (int j : nbrs) {
    if (!use(j)) continue;
    const Vec2 d = x[static_cast<std::size_t>(j)] - xi;
    const double r2 = d.squaredNorm();
    const double w = kernel.value(std::sqrt(r2));
    if (w <= 0.0 || r2 <= 0.0) continue;
    m.noalias() += (w / r2) * d * d.transpose();
  }
  return invert_sfdi_moment(m);
}

/// The stencil vector gⱼ = M⁻¹ wⱼ Δxⱼ / rⱼ² of eq. (12): ∇fᵢ ≈ Σⱼ gⱼ (fⱼ − fᵢ).
inline Vec2 sfdi_weight(const Mat2& m_inv, const Vec2& d, const Kernel& kernel) {
  const double r2 = d.squaredNorm();
  if (r2 <= 0.0) return Vec2::Zero();
  const double w = kernel.value(std::sqrt(r2));
  return (w / r2) * (m_inv * d);
}

/// The same from r² = |d|² and w = W(√r²) already at hand (identical result).
inline Vec2 sfdi_weight_from(const Mat2& m_inv, const Vec2& d, double r2, double w) {
  if (r2 <= 0.0) return Vec2::Zero();
  return (w / r2) * (m_inv * d);
}

/// SFDI gradient of a scalar field f at particle i, eq. (12).
template <class Use, class Field>
Vec2 sfdi_gradient(const Vec2& xi, double fi, const SfdiMoment& m, std::span<const Vec2> x,
                   std::span<const int> nbrs, const Kernel& kernel, Use&& use, Field&& f) {
  if (m.singular) return Vec2::Zero();
  Vec2 g = Vec2::Zero();
  for (int j : nbrs) {
    if (!use(j)) continue;
    g += sfdi_weight(m.inverse, x[static_cast<std::size_t>(j)] - xi, kernel) * (f(j) - fi);
  }
  return g;
}

}  // namespace isphbs
