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

struct SolveReport {
  int iterations = 0;
  double residual = 0.0;  ///< relative, ‖b − Ax‖/‖b‖
  bool converged = false;
};

class PressureSolver {
 public:
  virtual ~PressureSolver() = default;
  /// Solves A x = b; x holds the initial guess on entry.
  SolveReport solve(const SparseMatrixR& a, const Eigen::VectorXd& b, Eigen::VectorXd& x) {
    if (!factor(a)) return SolveReport{};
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

 private:
  /// Preconditioner set-up or factorisation; false when it fails.
  virtual bool factor(const SparseMatrixR& a) = 0;
  virtual SolveReport solve_factored(const SparseMatrixR& a, const Eigen::VectorXd& b, Eigen::VectorXd& x) = 0;
  /// Sets the relative-residual tolerance; returns the previous one.
  virtual double set_tolerance(double tolerance) = 0;
};

}  // namespace isphbs
