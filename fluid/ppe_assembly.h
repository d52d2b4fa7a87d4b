#pragma once
// Assembly of the pressure Poisson equation, docs/method.md §3–§4:
//   fluid rows         — corrected Shao–Lo Laplacian = ρ ∇·u*/Δt (+ density relaxation), eqs. (3), (10)
//   free-surface rows  — P = 0 a distance δ outside the particle, eq. (15)
//   wall rows          — SFDI Neumann condition n·∇P = ρ n·(g − a_w), eq. (16)
// Dummy particles are not unknowns: their pressure is the affine extrapolation (17) of
// their wall particle's, so their coefficients land in the wall particle's column.
#include <algorithm>
#include <span>
#include <vector>

#include "fluid/fluid_parameters.h"
#include "fluid/neighbour_search.h"
#include "fluid/particles.h"
#include "fluid/pressure_solver.h"
#include "fluid/sfdi.h"

namespace isphbs {

/// What the assembly reads, at the predicted positions r*.
struct PpeInputs {
  const ParticleSet& particles;              ///< kind, wall_of, normal, acceleration, free_surface
  std::span<const Vec2> position;            ///< r*
  std::span<const double> divergence;        ///< ∇·u* (fluid particles)
  std::span<const double> density_ratio;     ///< σ/σ₀ (fluid; empty when α = 0)
  std::span<const Vec2> surface_normal;      ///< unit outward normal (free-surface particles)
  std::span<const SfdiMoment> moment;        ///< SFDI M⁻¹ per particle
  std::span<const std::uint8_t> active;      ///< solids in contact with fluid, eq. (19)
  std::span<const Vec2> wall_gradient;       ///< ∇P imposed at wall particles, eq. (16)
  const NeighbourList& neighbours;
};

/// One coefficient of a row being built (column = unknown index).
struct PpeEntry {
  int column;
  double value;
};

/// How one right-hand side depends on the gradient imposed at a body wall particle:
/// b[row] += q·∇P_w (from its Neumann row, or from a dummy folded into its column).
struct WallGradientTerm {
  int row;
  int wall;  ///< particle index of the body wall particle
  Vec2 q;
};

struct PpeSystem {
  SparseMatrixR matrix;
  Eigen::VectorXd rhs;
  std::vector<int> unknown_of;   ///< particle → row, −1 for dummies
  std::vector<int> particle_of;  ///< row → particle
  int dry_walls = 0;             ///< wall particles out of contact with the fluid (P = 0)
  int singular_rows = 0;         ///< SFDI fallbacks (guarded M, method.md §2)
  /// The right-hand side is affine in the body walls' imposed gradients (eqs. 16–17):
  /// these terms give its change when the coupling changes a body's acceleration (§6).
  std::vector<WallGradientTerm> body_wall_terms;
  int extrapolated_walls = 0;    ///< weak wall rows replaced by the extrapolation (16c)
  // Work space kept across steps: reallocating tens of MB per step costs more than the
  // assembly itself (fresh pages from the kernel every time). The rows are built in the
  // matrix's own storage (sized to a bound per row, then compacted; the storage is kept).
  std::vector<int> bound, row_size;
  std::vector<std::vector<WallGradientTerm>> thread_terms;
};

/// Whether particle j takes part in the SFDI stencil of particle i (method.md §4):
/// a fluid particle uses every neighbour, a wall particle only fluid and wall particles,
/// so that its Neumann row is not closed by its own extrapolated dummies.
inline bool sfdi_uses(Kind ki, Kind kj) { return is_fluid(ki) || !is_dummy(kj); }

/// Fewest fluid neighbours with which a wet wall particle keeps its SFDI Neumann row (16d):
/// a first-order fit in 2D has three unknowns, and with fewer fluid points than that the
/// row is fitted through wall points it shares with its neighbour rows. Under still water
/// and the thinnest film the lattice gives a wall particle at least three (one row of
/// fluid dx/2 above it reaches ±1.5 dx along the wall within the support of 2.6 dx).
inline constexpr int wall_row_min_fluid = 3;

/// A solid particle is active — takes part in the fluid's operators and carries a Neumann
/// row — when fluid stands within this many dx of it (eq. 19). Walls above the water
/// line are thus at atmospheric pressure and stay out of the fluid's stencils, while the
/// floor under a thin film (fluid dx/2 away) keeps holding it up. 1.5 dx: a lattice cut
/// by a slope leaves wall particles up to about 1.2 dx from the nearest fluid, while the
/// first wall particle above a still water line is √(0.5² + 1.5²) = 1.58 dx away.
inline constexpr double contact_distance_fraction = 1.5;

/// Pressure of dummy particle d relative to its wall particle w, eq. (17): the wall's
/// imposed gradient carried linearly behind it, so dummies agree with the Neumann row.
inline double dummy_pressure_offset(const Vec2& wall_gradient, const Vec2& xd, const Vec2& xw) {
  return wall_gradient.dot(xd - xw);
}

/// The pressure gradient a wall particle imposes, eq. (16):
/// ∇P_w = ρ (g − a_w) + n (ρ/Δt) min(0, n·(ū_f − u_w)).
/// The second term is the impermeability part of the exact projection condition: fluid
/// reaching the wall faster than the wall moves (after an impact, or from the last step's
/// projection error) is stopped; a receding flow separates at P = 0 instead of sticking.
inline Vec2 wall_pressure_gradient(const FluidParameters& p, const Vec2& normal, const Vec2& wall_acceleration,
                                   const Vec2& wall_velocity, const Vec2& fluid_velocity, double dt) {
  const double approach = std::min(0.0, normal.dot(fluid_velocity - wall_velocity));
  return p.density * (p.gravity - wall_acceleration) + (p.density * approach / dt) * normal;
}

void assemble_ppe(const PpeInputs& in, const FluidParameters& params, double dt, PpeSystem& out);

/// b += the change of the right-hand side for a change Δ∇P_w of the body walls' imposed
/// gradients (indexed by particle; only body wall particles are read).
void add_wall_gradient_change(const PpeSystem& system, std::span<const Vec2> gradient_change, Eigen::VectorXd& b);

}  // namespace isphbs
