#pragma once
// What a solve did: why it stopped, where it ended, and a per-iteration trace to plot.

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "lgp/core/types.hpp"

namespace lgp::optim {

enum class Termination : std::uint8_t {
  kConverged,      // constraints within tolerance and the inner problem stationary
  kInfeasible,     // violation stopped decreasing at the largest penalty: no feasible point found
  kMaxIterations,  // an iteration or evaluation limit of Options was reached
  kCancelled,      // the cancel flag was set or the callback returned kCancel
  kStopped,        // the callback returned kStop: x is the last accepted iterate
  kNumericalFailure,  // NaN/Inf from the problem (message names the term) or a failed linear solve
  kInvalidInput,      // bad Options, sizes or bounds (message says what); x is unchanged
};

/// "converged", "infeasible", "max iterations", "cancelled", "stopped", "numerical failure",
/// "invalid input".
std::string_view terminationName(Termination t);

/// Which linear solver the Newton steps used.
enum class LinearSolver : std::uint8_t {
  kAuto,    // Options only: dense for dense problems, banded or sparse for sparse ones
  kDense,   // Eigen::LLT on the n x n matrix
  kSparse,  // Eigen::SimplicialLDLT, symbolic analysis once, numeric factorization per step
  kBanded,  // band Cholesky (BandedCholesky), bandwidth detected from the pattern
};
std::string_view linearSolverName(LinearSolver s);  // "auto", "dense", "sparse", "banded"

/// One Newton iteration (an accepted step, or a rejected one with alpha = 0).
struct IterationRecord {
  int iteration = 0;              // 0-based over the whole solve
  int outer = 0;                  // augmented-Lagrangian outer iteration it belongs to
  double cost = 0.0;              // sum f + sum sos^2 at the iterate
  double merit = 0.0;             // augmented Lagrangian (the inner objective) at the iterate
  double maxEqViolation = 0.0;    // max |phi_eq|
  double maxIneqViolation = 0.0;  // max(0, max phi_ineq)
  double gradient = 0.0;          // inf-norm of the merit's projected gradient where the step began
  double mu = 0.0;                // penalty parameter
  double damping = 0.0;           // Levenberg-Marquardt damping used for the step
  double alpha = 0.0;             // accepted line-search fraction (0: step rejected)
  double step = 0.0;              // inf-norm of the accepted change of x
  int evaluations = 0;            // problem evaluations so far
  double seconds = 0.0;           // wall time since the solve started
};

struct Report {
  Termination termination = Termination::kInvalidInput;
  std::string message;  // one line that says why it stopped (names the term on NaN)

  double cost = 0.0;              // final sum f + sum sos^2
  double maxEqViolation = 0.0;    // final max |phi_eq|
  double maxIneqViolation = 0.0;  // final max(0, max phi_ineq)

  int outerIterations = 0;   // augmented-Lagrangian updates (multipliers, mu)
  int iterations = 0;        // Newton iterations in total (accepted and rejected)
  int evaluations = 0;       // problem evaluations (each with the Jacobian)
  int factorizations = 0;    // numeric factorizations (including damping retries)
  int symbolicAnalyses = 0;  // sparsity analyses (1 unless the Jacobian pattern changed)

  LinearSolver linearSolver = LinearSolver::kAuto;  // what was actually used
  int bandwidth = -1;            // half-bandwidth of the Newton matrix (sparse problems), else -1
  bool usedTermHessian = false;  // problem second derivatives entered the Newton matrix

  double seconds = 0.0;          // wall time of the whole solve
  double secondsEvaluate = 0.0;  // of which in Problem::evaluate* and termHessian*
  double secondsLinear = 0.0;    // of which assembling and factorizing the Newton matrix

  VecX multipliers;  // size m: eq kappa, ineq lambda >= 0, 0 for f and sos (warm start input)
  double mu = 0.0;   // final penalty parameter (warm start input)

  std::vector<IterationRecord> trace;  // one per Newton iteration (Options::recordTrace)
  // The iterate x after each Newton iteration, as trace (Options::recordIterates): what the
  // workbench shows when its solver slider scrubs the iterations.
  std::vector<VecX> iterates;

  bool converged() const { return termination == Termination::kConverged; }
  /// One line: termination, cost, violations, iteration counts, time.
  std::string summary() const;
};

}  // namespace lgp::optim
