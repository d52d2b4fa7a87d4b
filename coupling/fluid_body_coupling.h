#pragma once
// One coupled fluid–body step (method.md §6), in the scheme the case asks for:
//   explicit     — staggered: bodies advance under the last step's loads, then the fluid;
//                  watches for the added-mass instability and reports it.
//   implicit     — per-step sub-iterations on the body accelerations q̈, relaxation
//     added_mass — the exact added-mass operator (eq. 41): one PPE solve, the loads'
//                  dependence on q̈ from unit-acceleration responses, Newton in body space;
//     aitken     — fixed-point iterations, each re-solving the PPE for the relaxed q̈
//                  (Küttler & Wall 2008 dynamic relaxation, eq. 42);
//     constant   — the same with a constant relaxation factor.
#include <string>
#include <vector>

#include "coupling/body_set.h"
#include "fluid/isph_step.h"

namespace isphbs {

struct CouplingReport {
  int iterations = 1;       ///< body evaluations that set the step's motion (sub-iterations)
  bool converged = true;    ///< the sub-iterations met coupling.tolerance
  int ppe_iterations = 0;   ///< PPE iterations beyond the step's own solve
  int extra_solves = 0;     ///< PPE solves beyond the step's own (responses, re-solves)
  std::string instability;  ///< non-empty: the explicit scheme diverges, and why
};

/// What a coupling carries from one step to the next (checkpoints): the last loads, the
/// added-mass operator with its age and the pose it was formed at (it is re-formed on a
/// schedule, so a restart must know when it is due), and the explicit-divergence watch.
/// The body states of sub-iterations (BodySet::save) are taken afresh at every step.
struct CouplingState {
  std::vector<BodyLoad> loads;
  Eigen::MatrixXd added_mass;
  long steps = 0, added_mass_age = 0;
  std::vector<Vec2> added_mass_pose;
  Eigen::VectorXd last_acceleration, last_change;
  int growing_oscillation = 0;
  bool warned_added_mass = false;
};

class FluidBodyCoupling {
 public:
  FluidBodyCoupling(const CouplingConfig& config, Scene& scene);

  /// Advances bodies and fluid from t to t + dt.
  StepReport advance(IsphStep& fluid, ParticleSet& particles, double t, double dt, CouplingReport& report);
  /// The hydrodynamic loads of the last step, per scene body.
  const std::vector<BodyLoad>& loads() const { return loads_; }
  /// The scheme as run, e.g. "implicit/added_mass".
  std::string scheme() const;
  /// The last added-mass operator (empty before it is first needed).
  const Eigen::MatrixXd& added_mass() const { return added_mass_; }

  CouplingState state() const;
  /// Restores a state() of a coupling of the same scene; throws std::invalid_argument when
  /// the number of bodies or dofs differs.
  void restore(const CouplingState& state);

 private:
  void advance_bodies_explicit(double t, double dt);
  void move_walls(ParticleSet& particles) const;
  void read_loads(const IsphStep& fluid, const ParticleSet& particles);
  /// The bodies' current kinematics, in scene order.
  std::vector<BodyKinematics> poses() const;
  /// Gives the body walls the accelerations of stacked q̈ at the walls' pose and re-solves
  /// the PPE for the change (method.md (41) step 4, (42)).
  void resolve_for(IsphStep& fluid, ParticleSet& particles, const Eigen::VectorXd& a,
                   const std::vector<BodyKinematics>& pose, StepReport& r, CouplingReport& report) const;
  /// Newton on a = B(f̂ − M_a (a − â)) with the differenced body Jacobian; returns the
  /// number of Newton updates; the bodies end in the accepted state.
  int solve_body_accelerations(double t, double dt, const Eigen::VectorXd& f_hat, const Eigen::VectorXd& a_hat,
                               bool& converged);
  bool within_tolerance(const Eigen::VectorXd& residual, const Eigen::VectorXd& a) const;
  void update_added_mass(IsphStep& fluid, const ParticleSet& particles, CouplingReport& report);
  std::string watch_explicit_divergence();

  CouplingConfig config_;
  Scene& scene_;
  BodySet bodies_;
  std::vector<BodyLoad> loads_;
  std::vector<Vec2> traction_;
  Eigen::MatrixXd added_mass_;
  long steps_ = 0, added_mass_age_ = 0;
  std::vector<Vec2> added_mass_pose_;  ///< body positions when M_a was last formed
  // Explicit-divergence watch: the last two step-to-step changes of q̈ and a run length.
  Eigen::VectorXd last_acceleration_, last_change_;
  int growing_oscillation_ = 0;
  bool warned_added_mass_ = false;
};

}  // namespace isphbs
