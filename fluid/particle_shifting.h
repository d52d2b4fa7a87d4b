#pragma once
// Particle shifting, eq. (6)–(6b) of docs/method.md: the concentration gradient that moves
// a fluid particle toward emptier space, with solids counted where their matter is.
#include <span>
#include <vector>

#include "fluid/kernel.h"
#include "fluid/particles.h"
#include "fluid/vec2.h"

namespace isphbs {

/// Lind et al. (2012) anti-clustering coefficient R of the shifting concentration gradient.
inline constexpr double shifting_anti_clustering = 0.2;

/// Where the matter each particle stands for is centred, eq. (6b): a fluid particle at its
/// position x; a wall particle and its dummies `offset` behind theirs, along the normal of
/// their wall particle. A wall particle sits on the wall's surface and its dummies at whole
/// spacings behind it, while the fluid lattice starts dx/2 in front of it; offset = dx/2
/// continues the fluid lattice through a flat wall. A negative offset moves the solids
/// forward: the free-surface test sees walls that stand behind their surface (15c) there.
void matter_centres(const ParticleSet& ps, std::span<const Vec2> x, double offset, std::vector<Vec2>& centres);

/// ∇Cᵢ = Σⱼ Vⱼ (1 + R (Wᵢⱼ/W(dx))⁴) ∇ᵢWᵢⱼ over the neighbours `use` accepts, with
/// rᵢⱼ = xᵢ − centreⱼ (eq. 6).
template <class Use>
Vec2 shifting_concentration_gradient(const Vec2& xi, std::span<const Vec2> centres, std::span<const int> nbrs,
                                     const Kernel& kernel, double volume, double w_dx, Use&& use) {
  Vec2 gc = Vec2::Zero();
  for (int j : nbrs) {
    if (!use(j)) continue;
    const Vec2 rij = xi - centres[static_cast<std::size_t>(j)];
    const double r = rij.norm();
    double wr = 0.0, dw = 0.0;
    kernel.value_and_derivative(r, wr, dw);  // W and ∇W from one distance
    const double w = wr / w_dx;
    const Vec2 grad_w = r <= 0.0 ? Vec2(Vec2::Zero()) : Vec2((dw / r) * rij);
    gc += volume * (1.0 + shifting_anti_clustering * w * w * w * w) * grad_w;
  }
  return gc;
}

}  // namespace isphbs
