#include "fluid/hypre_pressure_solver.h"

#include <HYPRE.h>
#include <HYPRE_krylov.h>
#include <HYPRE_parcsr_ls.h>
#include <mpi.h>

#include <cstdlib>
#include <numeric>
#include <stdexcept>
#include <type_traits>
#include <vector>

namespace isphbs {
namespace {

/// MPI for hypre: one rank, MPI_COMM_SELF, in a plain serial executable (no mpirun).
/// Initialised at the first BoomerAMG solver, finalised at exit unless the host program
/// owns MPI (it was initialised before us).
void ensure_mpi() {
  static const bool ready = [] {
    int initialised = 0;
    MPI_Initialized(&initialised);
    if (!initialised) {
      if (MPI_Init(nullptr, nullptr) != MPI_SUCCESS) throw std::runtime_error("boomeramg: MPI_Init failed");
      std::atexit([] {
        HYPRE_Finalize();
        int finalised = 0;
        MPI_Finalized(&finalised);
        if (!finalised) MPI_Finalize();
      });
    }
    HYPRE_Init();
    return true;
  }();
  (void)ready;
}

/// Copies of an index array in hypre's global-index type (a no-op view when it is int).
template <class T>
const HYPRE_BigInt* as_big(const T* p, std::size_t n, std::vector<HYPRE_BigInt>& store) {
  if constexpr (std::is_same_v<T, HYPRE_BigInt>) {
    (void)n, (void)store;
    return p;
  } else {
    store.assign(p, p + n);
    return store.data();
  }
}

/// BiCGSTAB (the PPE matrix is not symmetric) right-preconditioned by one BoomerAMG
/// V-cycle. The hierarchy is built per matrix, lazily, as in IterativePressureSolver: a warm
/// start that already meets the tolerance costs one residual; resolve() reuses it.
class BoomerAmgPressureSolver final : public WarmStartedIterativeSolver {
 public:
  explicit BoomerAmgPressureSolver(const PressureSolverSettings& s)
      : WarmStartedIterativeSolver(s.tolerance), max_iterations_(s.max_iterations) {
    ensure_mpi();
  }
  ~BoomerAmgPressureSolver() override { release(); }
  BoomerAmgPressureSolver(const BoomerAmgPressureSolver&) = delete;
  BoomerAmgPressureSolver& operator=(const BoomerAmgPressureSolver&) = delete;

 private:
  bool set_up(const SparseMatrixR& a) override {
    build(a);
    return krylov_ != nullptr;  // a failed set-up: not converged, the caller falls back
  }

  int iterate(const SparseMatrixR&, const Eigen::VectorXd& b, Eigen::VectorXd& x) override {
    if (!x.allFinite()) x.setZero();  // hypre refuses a non-finite guess
    const auto n = static_cast<HYPRE_Int>(b.size());
    HYPRE_IJVectorSetValues(b_ij_, n, rows_.data(), b.data());
    HYPRE_IJVectorSetValues(x_ij_, n, rows_.data(), x.data());
    HYPRE_BiCGSTABSetTol(krylov_, tolerance());
    HYPRE_ParCSRBiCGSTABSolve(krylov_, a_par_, b_par_, x_par_);
    HYPRE_ClearAllErrors();  // non-convergence is an error code; judged on the true residual
    HYPRE_Int iterations = 0;
    HYPRE_BiCGSTABGetNumIterations(krylov_, &iterations);
    HYPRE_IJVectorGetValues(x_ij_, n, rows_.data(), x.data());
    return iterations;
  }

  /// The ParCSR copy of A, the vectors, BoomerAMG's hierarchy and BiCGSTAB's work space —
  /// all per matrix (its size and pattern change every step).
  void build(const SparseMatrixR& a) {
    release();
    if (!a.isCompressed() || a.rows() != a.cols()) return;
    const auto n = static_cast<HYPRE_Int>(a.rows());
    rows_.resize(static_cast<std::size_t>(n));
    std::iota(rows_.begin(), rows_.end(), HYPRE_BigInt{0});
    std::vector<HYPRE_Int> lengths(static_cast<std::size_t>(n));
    const int* outer = a.outerIndexPtr();
    for (HYPRE_Int i = 0; i < n; ++i) lengths[static_cast<std::size_t>(i)] = outer[i + 1] - outer[i];
    const std::vector<HYPRE_Int> offd(static_cast<std::size_t>(n), 0);  // one rank: all "diagonal block"
    std::vector<HYPRE_BigInt> cols_store;
    const HYPRE_BigInt* cols = as_big(a.innerIndexPtr(), static_cast<std::size_t>(a.nonZeros()), cols_store);

    HYPRE_IJMatrixCreate(MPI_COMM_SELF, 0, n - 1, 0, n - 1, &a_ij_);
    HYPRE_IJMatrixSetObjectType(a_ij_, HYPRE_PARCSR);
    HYPRE_IJMatrixSetDiagOffdSizes(a_ij_, lengths.data(), offd.data());
    HYPRE_IJMatrixInitialize(a_ij_);
    HYPRE_IJMatrixSetValues(a_ij_, n, lengths.data(), rows_.data(), cols, a.valuePtr());
    HYPRE_IJMatrixAssemble(a_ij_);
    HYPRE_IJMatrixGetObject(a_ij_, reinterpret_cast<void**>(&a_par_));
    const auto vector = [&](HYPRE_IJVector& ij, HYPRE_ParVector& par) {
      HYPRE_IJVectorCreate(MPI_COMM_SELF, 0, n - 1, &ij);
      HYPRE_IJVectorSetObjectType(ij, HYPRE_PARCSR);
      HYPRE_IJVectorInitialize(ij);
      HYPRE_IJVectorAssemble(ij);
      HYPRE_IJVectorGetObject(ij, reinterpret_cast<void**>(&par));
    };
    vector(b_ij_, b_par_);
    vector(x_ij_, x_par_);

    // Settings measured on the dam break (a/dx = 40 and 80, docs/method.md §1): HMIS
    // coarsening with one level of aggressive coarsening keeps the hierarchy small
    // (operator complexity ≈ 1.06 at 14k unknowns); without it a strength threshold of 0.25
    // let BiCGSTAB diverge on one step in a hundred. Hybrid symmetric Gauss–Seidel needs
    // fewer iterations than l1-Jacobi (4.9 against 10.6) for about the same cost each.
    HYPRE_BoomerAMGCreate(&amg_);
    HYPRE_BoomerAMGSetPrintLevel(amg_, 0);
    HYPRE_BoomerAMGSetCoarsenType(amg_, 10);      // HMIS
    HYPRE_BoomerAMGSetAggNumLevels(amg_, 1);      // aggressive coarsening on the first level
    HYPRE_BoomerAMGSetInterpType(amg_, 6);        // extended+i (multipass on the aggressive level)
    HYPRE_BoomerAMGSetPMaxElmts(amg_, 4);         // interpolation truncated to 4 per row
    HYPRE_BoomerAMGSetStrongThreshold(amg_, 0.25);
    HYPRE_BoomerAMGSetRelaxType(amg_, 6);         // hybrid symmetric Gauss–Seidel
    HYPRE_BoomerAMGSetNumSweeps(amg_, 1);
    HYPRE_BoomerAMGSetMaxIter(amg_, 1);           // one V-cycle per application
    HYPRE_BoomerAMGSetTol(amg_, 0.0);

    HYPRE_ParCSRBiCGSTABCreate(MPI_COMM_SELF, &krylov_);
    HYPRE_BiCGSTABSetMaxIter(krylov_, max_iterations_);
    HYPRE_BiCGSTABSetTol(krylov_, tolerance());
    HYPRE_BiCGSTABSetAbsoluteTol(krylov_, 0.0);
    HYPRE_BiCGSTABSetPrintLevel(krylov_, 0);
    HYPRE_BiCGSTABSetLogging(krylov_, 0);
    HYPRE_ParCSRBiCGSTABSetPrecond(krylov_, HYPRE_BoomerAMGSolve, HYPRE_BoomerAMGSetup, amg_);
    const HYPRE_Int status = HYPRE_ParCSRBiCGSTABSetup(krylov_, a_par_, b_par_, x_par_);
    HYPRE_ClearAllErrors();
    if (status != 0) release();
  }

  void release() {
    if (krylov_) HYPRE_ParCSRBiCGSTABDestroy(krylov_);
    if (amg_) HYPRE_BoomerAMGDestroy(amg_);
    if (a_ij_) HYPRE_IJMatrixDestroy(a_ij_);
    if (b_ij_) HYPRE_IJVectorDestroy(b_ij_);
    if (x_ij_) HYPRE_IJVectorDestroy(x_ij_);
    krylov_ = amg_ = nullptr;
    a_ij_ = nullptr;
    b_ij_ = x_ij_ = nullptr;
    a_par_ = nullptr;
    b_par_ = x_par_ = nullptr;
  }

  int max_iterations_;
  std::vector<HYPRE_BigInt> rows_;
  HYPRE_IJMatrix a_ij_ = nullptr;
  HYPRE_ParCSRMatrix a_par_ = nullptr;
  HYPRE_IJVector b_ij_ = nullptr, x_ij_ = nullptr;
  HYPRE_ParVector b_par_ = nullptr, x_par_ = nullptr;
  HYPRE_Solver amg_ = nullptr, krylov_ = nullptr;
};

}  // namespace

std::unique_ptr<PressureSolver> make_boomeramg_solver(const PressureSolverSettings& settings) {
  return std::make_unique<BoomerAmgPressureSolver>(settings);
}

}  // namespace isphbs
