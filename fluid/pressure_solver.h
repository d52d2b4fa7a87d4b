#pragma once
// Linear solvers for the PPE: BiCGSTAB (Jacobi / ILUT preconditioner), CG, or the
// SuiteSparse UMFPACK direct solver — chosen by name, warm-started from the last pressure.
#include <Eigen/SparseCore>
#include <memory>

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
  virtual SolveReport solve(const SparseMatrixR& a, const Eigen::VectorXd& b, Eigen::VectorXd& x) = 0;
  /// Throws std::invalid_argument for an unknown method or preconditioner.
  static std::unique_ptr<PressureSolver> create(const PressureSolverSettings& settings);
};

}  // namespace isphbs
