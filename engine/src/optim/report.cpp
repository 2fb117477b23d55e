#include "lgp/optim/report.hpp"

#include <cstdio>

namespace lgp::optim {

std::string_view terminationName(Termination t) {
  switch (t) {
    case Termination::kConverged:
      return "converged";
    case Termination::kInfeasible:
      return "infeasible";
    case Termination::kMaxIterations:
      return "max iterations";
    case Termination::kCancelled:
      return "cancelled";
    case Termination::kStopped:
      return "stopped";
    case Termination::kNumericalFailure:
      return "numerical failure";
    case Termination::kInvalidInput:
      return "invalid input";
  }
  return "?";
}

std::string_view linearSolverName(LinearSolver s) {
  switch (s) {
    case LinearSolver::kAuto:
      return "auto";
    case LinearSolver::kDense:
      return "dense";
    case LinearSolver::kSparse:
      return "sparse";
    case LinearSolver::kBanded:
      return "banded";
  }
  return "?";
}

std::string Report::summary() const {
  char buf[320];
  std::snprintf(buf, sizeof buf,
                "%s: cost %.10g, eq %.2e, ineq %.2e, %d iterations (%d outer), %d evaluations, "
                "%.3f ms, %s",
                std::string(terminationName(termination)).c_str(), cost, maxEqViolation,
                maxIneqViolation, iterations, outerIterations, evaluations, seconds * 1e3,
                std::string(linearSolverName(linearSolver)).c_str());
  return std::string(buf) + (message.empty() ? "" : " (" + message + ")");
}

}  // namespace lgp::optim
