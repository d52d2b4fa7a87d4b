#pragma once
// One ISPH_BS time step (docs/method.md §1): neighbours → predict → free surface →
// PPE assemble → solve → correct → shift. Walls and bodies must already stand at
// t + Δt with their velocity and acceleration (the coupling layer moves them).
#include <memory>
#include <vector>

#include "fluid/fluid_parameters.h"
#include "fluid/neighbour_search.h"
#include "fluid/particles.h"
#include "fluid/ppe_assembly.h"
#include "fluid/pressure_solver.h"
#include "fluid/sfdi.h"

namespace isphbs {

/// Wall-clock seconds spent in each phase, accumulated over steps.
struct PhaseTimes {
  double neighbours = 0.0, operators = 0.0, ppe_assembly = 0.0, ppe_solve = 0.0, rest = 0.0;
  double total() const { return neighbours + operators + ppe_assembly + ppe_solve + rest; }
};

struct StepReport {
  SolveReport solve;
  int free_surface = 0;
  int dry_walls = 0;
  int singular_rows = 0;
  int extrapolated_walls = 0;   ///< weak wall rows replaced by the extrapolation (16c)
  double max_speed = 0.0;         ///< max |u| of fluid after the step, m/s
  double max_acceleration = 0.0;  ///< max |Δu/Δt| of fluid, m/s²
  bool finite = true;             ///< every fluid position, velocity and pressure finite
  bool direct_fallback = false;   ///< the iterative PPE solve failed and the fallback (ILU(0)-BiCGSTAB to direct accuracy, else UMFPACK) took over
};

/// Bytes held by an IsphStep between steps (capacities of its arrays), for the benchmark.
struct StepMemory {
  std::size_t neighbours = 0;   ///< neighbour lists (CSR) and the cell grid
  std::size_t work_arrays = 0;  ///< per-particle arrays of the step (r*, u*, Lᵢ, M⁻¹, …)
  std::size_t ppe_system = 0;   ///< PPE matrix storage, right-hand side, numbering, solution, body-wall terms
  std::size_t total() const { return neighbours + work_arrays + ppe_system; }
};

class IsphStep {
 public:
  explicit IsphStep(FluidParameters params);

  /// Advances the fluid particles by dt. Solid particles are read, not moved; their
  /// pressure (walls: PPE unknowns; dummies: eq. 17) is written.
  /// Same as begin_step followed by finish_step.
  StepReport advance(ParticleSet& particles, double dt);

  // The step in two halves, for implicit coupling (method.md §6). Between them the
  // coupling may read the pressure (loads), change the body walls' accelerations
  // (ps.acceleration of body wall particles) and call resolve_pressure, and ask for the
  // pressure response to a unit body acceleration. Positions and velocities of solids
  // must not change in between.

  /// Predicts, assembles and solves the PPE; writes the pressure of every particle.
  StepReport begin_step(ParticleSet& particles, double dt);
  /// Re-solves the PPE (same matrix and preconditioner) after the coupling changed the
  /// body walls' accelerations; rewrites the pressure. `change_tolerance` is the relative
  /// residual asked of the pressure *change*.
  SolveReport resolve_pressure(ParticleSet& particles, double change_tolerance);
  /// The PPE solution for the body-wall accelerations `wall_acceleration` alone (gravity,
  /// ∇·u* and every other source zero), per particle (dummies 0): by linearity of eq.
  /// (16), the pressure changes by this much per unit of that acceleration.
  /// `tolerance` is the relative residual asked of this solve.
  std::vector<double> acceleration_response(const ParticleSet& particles, std::span<const Vec2> wall_acceleration,
                                            double tolerance, SolveReport& report);
  /// Viscous traction μ(∇u + ∇uᵀ)n (eq. 21) at every body wall particle from the velocities
  /// as they stand (zero elsewhere, and everywhere when ν = 0); after begin_step.
  void body_wall_traction(const ParticleSet& particles, std::vector<Vec2>& traction) const;
  /// Projects, moves and shifts the fluid with the pressure as it stands.
  void finish_step(ParticleSet& particles, StepReport& report);

  /// Free-surface flags and pressure-free diagnostics at the current positions, without
  /// stepping (for output at t = 0).
  void detect_free_surface(ParticleSet& particles);

  const FluidParameters& parameters() const { return params_; }
  const PhaseTimes& times() const { return times_; }
  /// Continues the phase clocks of an earlier session (restart). Nothing else carries from
  /// one step to the next: begin_step rebuilds neighbours, gradients, the PPE and its
  /// preconditioner or factors from the particles, and warm-starts the solve from their
  /// pressure, so a restored ParticleSet is all a restarted step needs.
  void restore_times(const PhaseTimes& times) { times_ = times; }
  /// What the step's own storage takes (the solver's transient vectors are not counted).
  StepMemory memory_use() const;
  /// Number density σ₀ of a full lattice support, the reference of the relaxation source.
  double reference_density() const { return sigma0_; }

 private:
  void search_neighbours(const ParticleSet& ps);
  void predict(const ParticleSet& ps, double dt);
  void mark_contact(const ParticleSet& ps, std::span<const Vec2> x);
  void mark_free_surface(ParticleSet& ps, std::span<const Vec2> x);
  void compute_sfdi_moments(const ParticleSet& ps, std::span<const Vec2> x);
  void compute_wall_gradients(const ParticleSet& ps, std::span<const Vec2> x, double dt);
  void assemble_pressure(ParticleSet& ps, double dt, StepReport& report);
  /// Solves ppe_ into solution_ (warm start from it); the matrix is new when `fresh`.
  SolveReport solve_system(bool fresh, bool& direct_fallback, double tolerance = 0.0);
  void write_pressure(ParticleSet& ps);
  /// The PPE's response, from zero, to the change gradient_change_ of the body walls'
  /// imposed gradients alone (eqs. 16–17 are affine in it), with the step's matrix and
  /// preconditioner: its right-hand side and solution; the step's own are left as they are.
  SolveReport solve_gradient_change(double tolerance, Eigen::VectorXd& rhs, Eigen::VectorXd& solution);
  void correct(ParticleSet& ps, double dt, StepReport& report);
  void shift(ParticleSet& ps, double dt);

  FluidParameters params_;
  std::unique_ptr<PressureSolver> solver_;
  CellGrid grid_;
  NeighbourList neighbours_;
  PhaseTimes times_;
  double sigma0_ = 0.0;
  double viscous_scale_ = 1.0;  ///< 1/c₀ of eq. (9b), applied to the viscous sums (13) as to the PPE's
  double dt_ = 0.0;  ///< of the step begun
  // Work arrays kept across steps so the hot loop does not allocate.
  std::vector<Vec2> x_star_, u_star_, surface_normal_, grad_c_, wall_gradient_, matter_centre_, surface_view_;
  std::vector<Vec2> wall_acceleration_used_, gradient_change_;
  std::vector<double> divergence_, density_ratio_;
  std::vector<SfdiMoment> moment_;
  std::vector<Mat2> correction_;  ///< Lᵢ of eq. (8) at r*, fluid particles
  std::vector<std::uint8_t> active_;
  PpeSystem ppe_;
  Eigen::VectorXd solution_;
};

}  // namespace isphbs
