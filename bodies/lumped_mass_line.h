#pragma once
// Mooring type `lumped` (docs/case-format.md, `moorings:`): a lumped-mass line after Hall &
// Goupee (2015, Ocean Eng. 104, "MoorDyn"), in the plane, method.md eqs. (27)–(30).
//
// N segments of unstretched length l₀ = L/N join N + 1 nodes; node 0 is pinned at the
// anchor, node N moves with the fairlead, nodes 1 … N−1 are free:
//   (m l₀ I + C_an ρ_w A l₀ (I − q qᵀ)) dvᵢ/dt = T_{i} q_{i} − T_{i−1} q_{i−1}   (segments)
//                                              + w l₀ ĝ                          (weight)
//                                              + D_n + D_t                       (drag)
//                                              + B                               (seabed)
// with qᵢ the unit vector of segment i (node i → i+1), q the node's tangent (the chord of
// its two neighbours), A = π d²/4:
//   segment tension (28b): T = max(0, EA ε + c_a dε/dt) for ε = ℓ/l₀ − 1 > 0, else 0:
//     tension only, with internal (Kelvin–Voigt) damping c_a in N·s;
//   weight (27): w = (m − ρ_w A)|g| per unit length;
//   Morison drag in still water (29): D_n = −½ ρ_w C_dn d l₀ |v_n| v_n,
//     D_t = −½ ρ_w C_dt π d l₀ |v_t| v_t, v_t = (v·q) q, v_n = v − v_t;
//   seabed (30), at the anchor's height y_b, frictionless: B = (k_b l₀ (y_b − y) − c_b l₀ v_y) ŷ
//     while y < y_b, never pulling down, with k_b = EA/(4 l₀²) — a node's seabed spring a
//     quarter of its axial one, so that it does not shorten the stable step much, and the
//     static penetration w/k_b = 4 w l₀²/EA is tiny — and c_b = 2 √(k_b m), critical.
// End nodes carry half of these loads (l₀/2). The line is taken as wholly submerged.
//
// Integration: symplectic Euler (v ← v + δt M⁻¹F, x ← x + δt v) of its own, subcycled
// inside each Bullet substep at δt below the explicit limit of the stiffest axial mode
// (stable_step()), since EA/l₀ of a real line makes that limit shorter than a Bullet
// substep. Over a substep the fairlead node moves at the fairlead's velocity at its start;
// the force the line returns is the mean over the subcycles of the net load on node N
// (segment N−1, its half weight, drag and seabed), which is the impulse the body must
// receive. The node's own inertia (m l₀/2) is not added to the body.
//
// Why a standalone integrator rather than a chain of small Bullet bodies: a tension-only
// axial spring, drag, added mass and a seabed are each a force per node anyway, so a Bullet
// chain would need the same per-substep hook plus stiff spring constraints (which Bullet's
// impulse solver handles only approximately), and would add N bodies to the world's state
// and collision pipeline. Here the line's force on the fairlead is exact per substep and
// read directly for moorings.csv; the price is save()/restore() of the nodes next to the
// world's.
#include <vector>

#include "bodies/mooring_line.h"

namespace isphbs {

struct LumpedLineProperties {
  double length = 0.0;           ///< L, unstretched, m
  double mass_per_length = 0.0;  ///< m, kg/m per metre of span
  double EA = 0.0;               ///< N per metre of span
  double diameter = 0.0;         ///< d, m: buoyancy, drag and added mass
  double axial_damping = 0.0;    ///< c_a, N·s per metre of span (tension per unit strain rate)
  double cdn = 0.0, cdt = 0.0;   ///< normal and tangential drag coefficients
  double can = 0.0;              ///< normal added-mass coefficient
  int segments = 20;
  bool seabed = true;            ///< a floor at the anchor's height
};

class LumpedMassLine final : public MooringLine {
 public:
  /// Nodes start evenly spaced on the straight chord from the anchor to the fairlead, at
  /// rest. Throws std::invalid_argument for non-positive length, mass, EA or segments,
  /// negative diameter, damping or coefficients, or, with a seabed, a fairlead below the
  /// anchor (the seabed's height).
  LumpedMassLine(const LumpedLineProperties& properties, const MooringEnvironment& environment,
                 const Vec2& anchor, const Vec2& fairlead);

  Vec2 pull(double h, const Vec2& position, const Vec2& velocity) override;
  /// Fairlead: |mean load on the body| of the last pull. Anchor: mean tension of the first
  /// segment (at its midpoint, so within w l₀/2 of the end value).
  LineTensions tensions() const override { return tensions_; }
  /// Node positions and velocities, then the tensions: 4(N + 1) + 2 values.
  SavedState save() const override;
  void restore(const SavedState& state) override;

  /// Dynamic relaxation to the static shape (as MoorDyn computes its initial conditions):
  /// holds the fairlead still at `fairlead` for `duration` seconds of substeps h with an
  /// extra linear damping −c_r l v on every node, c_r = 2 (m + C_an ρ_w A) √(|g|/L) —
  /// critical for the line's slowest pendulum mode — which, unlike quadratic drag, also
  /// stops the slow creep of a chain sliding along itself on a frictionless floor. Leaves
  /// the nodes at rest.
  void settle(const Vec2& fairlead, double duration, double h);

  /// Explicit stability limit with a safety factor ½:
  /// δt = ½ (2/ω)(√(1 + ζ²) − ζ), ω² = (4 EA/l₀ + k_b l₀)/(m l₀), ζ = (4 c_a/l₀ + c_b l₀)/(2 m l₀ ω).
  double stable_step() const { return stable_step_; }
  /// Subcycles a substep of length h takes.
  int subcycles_for(double h) const;
  const std::vector<Vec2>& positions() const { return position_; }
  const std::vector<Vec2>& velocities() const { return velocity_; }
  double submerged_weight_per_length() const { return weight_; }

 private:
  /// Loads on every node at the current state; returns the first segment's tension.
  double loads(std::vector<Vec2>& force) const;
  /// Node i's mass matrix applied inversely: M⁻¹ f.
  Vec2 solve_mass(int i, const Vec2& f) const;
  Vec2 tangent(int i) const;

  LumpedLineProperties properties_;
  MooringEnvironment environment_;
  double segment_length_;   ///< l₀
  double weight_;           ///< w
  double seabed_stiffness_; ///< k_b, N/m per m of line
  double seabed_damping_;   ///< c_b, N·s/m per m of line
  double seabed_level_;     ///< y_b
  double stable_step_;
  double relaxation_damping_ = 0.0;  ///< c_r while settle() runs, else 0
  std::vector<Vec2> position_, velocity_;  ///< nodes 0 … N
  LineTensions tensions_;
};

}  // namespace isphbs
