#pragma once
// SPH particle operators of docs/method.md §2, each at one particle i over its
// neighbour list. Vⱼ = dx² for every particle (uniform initial lattice).
#include <algorithm>
#include <cmath>
#include <span>
#include <utility>
#include <vector>

#include <Eigen/Eigenvalues>

#include "fluid/kernel.h"
#include "fluid/vec2.h"

namespace isphbs {

/// ∇ᵢWᵢⱼ for the offset rᵢⱼ = xᵢ − xⱼ.
inline Vec2 kernel_gradient(const Vec2& rij, const Kernel& kernel) {
  const double r = rij.norm();
  if (r <= 0.0) return Vec2::Zero();
  return (kernel.derivative(r) / r) * rij;
}

/// Smallest singular value of B = Σⱼ Vⱼ ∇ᵢWᵢⱼ ⊗ rⱼᵢ that Lᵢ inverts as it stands, eq. (8c).
/// On the lattice B has σ = 0.97 on a full support and 0.76, 0.49 at a flat free surface;
/// a particle of spray beside a wall, whose few neighbours nearly line up, has σmin → 0
/// and B⁻¹ entries of 10²–10⁶ (dam break, docs/validation.md).
inline constexpr double gradient_correction_floor = 0.3;

/// Lᵢ = B⁻¹ where B's singular values are at least gradient_correction_floor (then exact for
/// linear fields); otherwise B = UΣVᵀ is inverted with each σ raised to that floor,
/// Lᵢ = V diag(1/max(σₖ, floor)) Uᵀ, eq. (8c): exact along the directions the neighbours
/// resolve, and never amplifying a difference by more than 1/floor along the others.
inline Mat2 invert_gradient_correction(const Mat2& b) {
  const double s = b.squaredNorm();
  if (!(s > 0.0) || !std::isfinite(s)) return Mat2::Identity();
  // The common case, a support that resolves both directions, needs no decomposition.
  if (singular_values(b)(1) >= gradient_correction_floor) return b.inverse();
  // BᵀB = V diag(σ²) Vᵀ (a symmetric 2×2 in closed form), uₖ = B vₖ / σₖ.
  Eigen::SelfAdjointEigenSolver<Mat2> eig;
  eig.computeDirect(b.transpose() * b);
  const Vec2 sigma = eig.eigenvalues().cwiseMax(0.0).cwiseSqrt();  // ascending
  const Vec2 v_max = eig.eigenvectors().col(1), v_min = eig.eigenvectors().col(0);
  const Vec2 u_max = b * v_max / sigma(1);
  // The weakest direction's uₖ: B vₖ/σₖ, or (σₖ ≈ 0) the unit vector orthogonal to u_max.
  const Vec2 u_min = sigma(0) > 1e-12 * sigma(1) ? Vec2(b * v_min / sigma(0)) : Vec2(-u_max.y(), u_max.x());
  return v_max * u_max.transpose() / std::max(sigma(1), gradient_correction_floor) +
         v_min * u_min.transpose() / gradient_correction_floor;
}

/// Bonet & Lok (1999) correction Lᵢ = [Σⱼ Vⱼ ∇ᵢWᵢⱼ ⊗ rⱼᵢ]⁻¹ of eq. (8), so that
/// Σⱼ Vⱼ (fⱼ − fᵢ) Lᵢ∇ᵢWᵢⱼ is exact for linear f. Identity when (nearly) singular.
template <class Use>
Mat2 kernel_gradient_correction(const Vec2& xi, std::span<const Vec2> x, std::span<const int> nbrs,
                                const Kernel& kernel, double volume, Use&& use) {
  Mat2 b = Mat2::Zero();
  for (int j : nbrs) {
    if (!use(j)) continue;
    const Vec2 rij = xi - x[static_cast<std::size_t>(j)];
    b.noalias() -= volume * kernel_gradient(rij, kernel) * rij.transpose();
  }
  return invert_gradient_correction(b);
}

/// A neighbour j with its kernel gradient ∇ᵢWᵢⱼ, kept by the caller for a second operator
/// at the same particle (so that each pair's kernel is evaluated once).
struct NeighbourGradient {
  int j;
  Vec2 g;
};

/// kernel_gradient_correction, recording (j, ∇ᵢWᵢⱼ) of every neighbour taken, in order, in
/// `taken` (cleared first); the same result, bit for bit.
template <class Use>
Mat2 kernel_gradient_correction(const Vec2& xi, std::span<const Vec2> x, std::span<const int> nbrs,
                                const Kernel& kernel, double volume, Use&& use,
                                std::vector<NeighbourGradient>& taken) {
  taken.clear();
  Mat2 b = Mat2::Zero();
  for (int j : nbrs) {
    if (!use(j)) continue;
    const Vec2 rij = xi - x[static_cast<std::size_t>(j)];
    const Vec2 g = kernel_gradient(rij, kernel);
    taken.push_back({j, g});
    b.noalias() -= volume * g * rij.transpose();
  }
  return invert_gradient_correction(b);
}

/// corrected_divergence over the neighbours and kernel gradients recorded above; the same
/// result, bit for bit.
template <class Velocity>
double corrected_divergence(std::size_t i, std::span<const NeighbourGradient> taken, double volume, const Mat2& L,
                            Velocity&& u) {
  double div = 0.0;
  const Vec2 ui = u(i);
  for (const NeighbourGradient& t : taken) {
    const Vec2 g = L * t.g;
    div += volume * (u(static_cast<std::size_t>(t.j)) - ui).dot(g);
  }
  return div;
}

/// Corrected divergence ∇·uᵢ = Σⱼ Vⱼ (uⱼ − uᵢ)·Lᵢ∇ᵢWᵢⱼ, eq. (8).
template <class Use, class Velocity>
double corrected_divergence(std::size_t i, std::span<const Vec2> x, std::span<const int> nbrs,
                            const Kernel& kernel, double volume, const Mat2& L, Use&& use,
                            Velocity&& u) {
  double div = 0.0;
  const Vec2 ui = u(i);
  for (int j : nbrs) {
    if (!use(j)) continue;
    const Vec2 g = L * kernel_gradient(x[i] - x[static_cast<std::size_t>(j)], kernel);
    div += volume * (u(static_cast<std::size_t>(j)) - ui).dot(g);
  }
  return div;
}

/// Corrected gradient ∇fᵢ = Σⱼ Vⱼ (fⱼ − fᵢ) Lᵢ∇ᵢWᵢⱼ, eq. (8b): exact for linear f, and
/// the pressure gradient of the momentum update (a kernel-smoothed difference, unlike the
/// 1/r²-weighted SFDI fit that a close pair dominates).
template <class Use, class Field>
Vec2 corrected_gradient(std::size_t i, std::span<const Vec2> x, std::span<const int> nbrs, const Kernel& kernel,
                        double volume, const Mat2& L, Use&& use, Field&& f) {
  Vec2 g = Vec2::Zero();
  const double fi = f(i);
  for (int j : nbrs) {
    if (!use(j)) continue;
    const auto js = static_cast<std::size_t>(j);
    g += volume * (f(js) - fi) * kernel_gradient(x[i] - x[js], kernel);
  }
  return L * g;
}

/// Position divergence ∇·rᵢ = −Σⱼ Vⱼ rᵢⱼ·∇ᵢWᵢⱼ (≈ 2 in a full 2D support), eq. (14).
template <class Use>
double position_divergence(std::size_t i, std::span<const Vec2> x, std::span<const int> nbrs,
                           const Kernel& kernel, double volume, Use&& use) {
  double div = 0.0;
  for (int j : nbrs) {
    if (!use(j)) continue;
    const Vec2 rij = x[i] - x[static_cast<std::size_t>(j)];
    div -= volume * rij.dot(kernel_gradient(rij, kernel));
  }
  return div;
}

/// Gradient of the particle concentration ∇Cᵢ = Σⱼ Vⱼ ∇ᵢWᵢⱼ; it points away from
/// empty space, so −∇C/|∇C| is the free-surface normal.
template <class Use>
Vec2 concentration_gradient(std::size_t i, std::span<const Vec2> x, std::span<const int> nbrs,
                            const Kernel& kernel, double volume, Use&& use) {
  Vec2 g = Vec2::Zero();
  for (int j : nbrs)
    if (use(j)) g += volume * kernel_gradient(x[i] - x[static_cast<std::size_t>(j)], kernel);
  return g;
}

/// Shao & Lo (2003) Laplacian weight aᵢⱼ = 2Vⱼ rᵢⱼ·∇ᵢWᵢⱼ/(|rᵢⱼ|² + η²) of eq. (9),
/// so that ∇²Pᵢ ≈ Σⱼ aᵢⱼ (Pᵢ − Pⱼ); aᵢⱼ ≤ 0.
/// The same from |rᵢⱼ|², |rᵢⱼ| = √|rᵢⱼ|² and W'(|rᵢⱼ|) already at hand (identical result).
inline double laplacian_weight_from(double r2, double r, double dw, double volume, double eta2) {
  return 2.0 * volume * r * dw / (r2 + eta2);
}
inline double laplacian_weight(const Vec2& rij, const Kernel& kernel, double volume, double eta2) {
  const double r2 = rij.squaredNorm();
  const double r = std::sqrt(r2);
  return laplacian_weight_from(r2, r, kernel.derivative(r), volume, eta2);
}

/// Eq. (13b): Morris et al. (1997) viscous acceleration ν∇²uᵢ = Σⱼ aᵢⱼ (uᵢ − uⱼ) νⱼ, the pairs
/// for which `apart(j)` holds (a body's particles) at their own viscosity ν_b, the others at ν.
template <class Apart, class Velocity>
Vec2 viscous_acceleration(std::size_t i, std::span<const Vec2> x, std::span<const int> nbrs,
                          const Kernel& kernel, double volume, double eta2, double nu, double nu_apart,
                          Apart&& apart, Velocity&& u) {
  Vec2 a = Vec2::Zero(), a_apart = Vec2::Zero();
  const Vec2 ui = u(i);
  for (int j : nbrs) {
    const auto js = static_cast<std::size_t>(j);
    (apart(js) ? a_apart : a) += laplacian_weight(x[i] - x[js], kernel, volume, eta2) * (ui - u(js));
  }
  return nu * a + nu_apart * a_apart;
}

/// Eq. (13): one viscosity for every pair. No pair is set apart, so a_apart stays exactly
/// zero and the result is ν Σⱼ aᵢⱼ (uᵢ − uⱼ) bit for bit.
template <class Velocity>
Vec2 viscous_acceleration(std::size_t i, std::span<const Vec2> x, std::span<const int> nbrs,
                          const Kernel& kernel, double volume, double eta2, double nu, Velocity&& u) {
  return viscous_acceleration(i, x, nbrs, kernel, volume, eta2, nu, 0.0, [](std::size_t) { return false; },
                              std::forward<Velocity>(u));
}

}  // namespace isphbs
