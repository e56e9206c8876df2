#include <dwmpc/solver/subsystem_solver.hpp>

namespace dwmpc {

const char* toString(SolverStatus status) {
  switch (status) {
    case SolverStatus::Converged:
      return "converged";
    case SolverStatus::StepTaken:
      return "step taken";
    case SolverStatus::MaxIterations:
      return "max iterations";
    case SolverStatus::LineSearchFailed:
      return "line search failed";
    case SolverStatus::LinearSolveFailed:
      return "linear solve failed";
    case SolverStatus::NumericalError:
      return "numerical error";
    case SolverStatus::NotSetUp:
      return "not set up";
  }
  return "unknown";
}

}  // namespace dwmpc
