#pragma once
// hypre's BiCGSTAB with a BoomerAMG V-cycle as preconditioner (fluid/hypre_pressure_solver.cpp),
// built only with ISPHBS_WITH_HYPRE; PressureSolver::create makes it for bicgstab + boomeramg.
#include <memory>

#include "fluid/pressure_solver.h"

namespace isphbs {

std::unique_ptr<PressureSolver> make_boomeramg_solver(const PressureSolverSettings& settings);

}  // namespace isphbs
