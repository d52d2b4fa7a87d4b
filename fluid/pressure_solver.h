#pragma once
// Linear solvers for the PPE: BiCGSTAB (ILU(0) / Jacobi / ILUT preconditioner, or hypre's
// BoomerAMG when built with it), CG, or the SuiteSparse UMFPACK direct solver — chosen by
// name, warm-started from the last pressure.
#include <Eigen/SparseCore>
#include <memory>
#include <string>

#include "fluid/fluid_parameters.h"

namespace isphbs {

using SparseMatrixR = Eigen::SparseMatrix<double, Eigen::RowMajor, int>;

/// ‖b − Ax‖/‖b‖ (‖b − Ax‖ when b = 0).
double relative_residual(const SparseMatrixR& a, const Eigen::VectorXd& b, const Eigen::VectorXd& x);

struct SolveReport {
  int iterations = 0;
  double residual = 0.0;  ///< relative, ‖b − Ax‖/‖b‖
  bool converged = false;
  /// The preconditioner or LU factorisation failed (a zero pivot: a singular or
  /// non-finite matrix); `residual` is then that of the initial guess.
  bool factorization_failed = false;
};

class PressureSolver {
 public:
  virtual ~PressureSolver() = default;
  /// Solves A x = b; x holds the initial guess on entry.
  SolveReport solve(const SparseMatrixR& a, const Eigen::VectorXd& b, Eigen::VectorXd& x) {
    if (!factor(a)) {
      SolveReport r;
      r.residual = b.size() ? relative_residual(a, b, x) : 0.0;
      r.factorization_failed = true;
      return r;
    }
    return solve_factored(a, b, x);
  }
  /// Solves A x = b for the matrix of the last solve() — its preconditioner or LU factors
  /// are reused: the implicit coupling solves one matrix for several right-hand sides.
  /// `tolerance` (relative residual) overrides the solver's own when positive.
  SolveReport resolve(const SparseMatrixR& a, const Eigen::VectorXd& b, Eigen::VectorXd& x, double tolerance = 0.0) {
    if (tolerance <= 0.0) return solve_factored(a, b, x);
    const double own = set_tolerance(tolerance);
    const SolveReport r = solve_factored(a, b, x);
    set_tolerance(own);
    return r;
  }
  /// Throws std::invalid_argument for an unknown method or preconditioner, or one this
  /// build lacks (boomeramg without hypre): the message of unavailable().
  static std::unique_ptr<PressureSolver> create(const PressureSolverSettings& settings);
  /// Why create() would refuse these settings; empty when it would not.
  static std::string unavailable(const PressureSolverSettings& settings);
  /// The settings a run solves with for these as written: ILU(0), the default, is not
  /// symmetric, so CG takes Jacobi in its place (case-format.md, fluid.solver).
  static PressureSolverSettings effective(PressureSolverSettings settings);

 private:
  /// Preconditioner set-up or factorisation; false when it fails.
  virtual bool factor(const SparseMatrixR& a) = 0;
  virtual SolveReport solve_factored(const SparseMatrixR& a, const Eigen::VectorXd& b, Eigen::VectorXd& x) = 0;
  /// Sets the relative-residual tolerance; returns the previous one.
  virtual double set_tolerance(double tolerance) = 0;
};

/// An iterative solver whose set-up (preconditioner, AMG hierarchy) is made lazily, at the
/// first solve whose warm start is not already converged — a tank at rest costs one
/// residual, not a factorisation — and reused by resolve(). A solve is judged on the true
/// relative residual, with 10× slack for the round-off of forming it (the solvers' own
/// checks use recurrences or the preconditioned residual).
class WarmStartedIterativeSolver : public PressureSolver {
 public:
  explicit WarmStartedIterativeSolver(double tolerance) : tolerance_(tolerance) {}

 protected:
  double tolerance() const { return tolerance_; }

 private:
  /// Builds the set-up for A; false when it fails (the solve then reports not converged and
  /// factorization_failed).
  virtual bool set_up(const SparseMatrixR& a) = 0;
  /// Iterates from the guess in x towards tolerance(); returns the iterations taken.
  virtual int iterate(const SparseMatrixR& a, const Eigen::VectorXd& b, Eigen::VectorXd& x) = 0;

  bool factor(const SparseMatrixR&) final {
    pending_ = true;
    return true;
  }
  SolveReport solve_factored(const SparseMatrixR& a, const Eigen::VectorXd& b, Eigen::VectorXd& x) final;
  double set_tolerance(double tolerance) final {
    const double previous = tolerance_;
    tolerance_ = tolerance;
    return previous;
  }

  double tolerance_;
  bool pending_ = false;  ///< the matrix of the last solve() is not set up yet
};

}  // namespace isphbs
