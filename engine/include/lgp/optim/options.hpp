#pragma once
// Options of the augmented-Lagrangian Newton solver (see docs/solver.md). Defaults follow the
// successor's solver (rai/KOMO) where that does not cost accuracy or robustness: mu from 1 times
// 5 per outer iteration, damping 1, step bound 0.2 grown x1.5 and shrunk x0.5, Wolfe 0.01, 1000
// evaluations. Deviations, each measured on the HS set and the 1000 x 15 trajectory:
// tolerances tight enough to reach the Hock-Schittkowski optima (rai stops at steps < 1e-2),
// mu capped at 1e6 instead of 1e4, and Newton on the augmented Lagrangian when the problem
// provides second derivatives (rai is Gauss-Newton only).

#include <atomic>
#include <cstdint>
#include <functional>
#include <string>

#include "lgp/optim/report.hpp"

namespace lgp::optim {

/// What the per-iteration callback asks for.
enum class CallbackResult : std::uint8_t {
  kContinue,
  kStop,    // end now, report Termination::kStopped (x = last accepted iterate)
  kCancel,  // end now, report Termination::kCancelled
};

/// Called after every Newton iteration, on the solving thread.
using IterationCallback = std::function<CallbackResult(const IterationRecord&)>;

struct Options {
  // --- Stopping -------------------------------------------------------------------------------
  /// Converged when max |phi_eq| and max(0, phi_ineq) are at most this, every inequality with a
  /// positive multiplier is within this of active (complementarity), and the inner problem is
  /// stationary (gradientTolerance). Units of phi.
  double constraintTolerance = 1e-6;
  /// The inner (Newton) loop is stationary when the inf-norm of the projected gradient of the
  /// augmented Lagrangian is at most this (units of cost per unit of x). While the constraints
  /// are violated, inner loops stop earlier: at min(1e-2, the violation), tightening by at least
  /// 10x per outer iteration.
  double gradientTolerance = 1e-6;
  /// ... or when a full step that hit no bound changes no x_i by more than
  /// stepTolerance * (1 + |x|_inf). rai stops at 1e-2, far too loose for HS accuracy.
  double stepTolerance = 1e-9;
  /// ... or when `costStallSteps` accepted steps in a row each lowered the augmented
  /// Lagrangian by less than costTolerance * (1 + |merit|) (rai's stopFTolerance, relative).
  /// Ends the slow tails of large-residual problems, where Gauss-Newton converges linearly.
  /// 0 (default): off.
  double costTolerance = 0.0;
  int costStallSteps = 3;
  int maxIterations = 1000;      // Newton iterations in total (accepted and rejected)
  int maxEvaluations = 1000;     // problem evaluations in total (rai: stopEvals 1000)
  int maxOuterIterations = 100;  // multiplier updates
  int maxLineSearchSteps = 10;   // backtracking trials per iteration before it is rejected

  // --- Augmented Lagrangian -------------------------------------------------------------------
  double muInit = 1.0;      // initial penalty (rai muInit)
  double muIncrease = 5.0;  // factor per outer iteration (rai muInc)
  /// Cap of the penalty. rai caps at 1e4; with KOMO-scaled costs (hundreds, multipliers in the
  /// hundreds) the multiplier iteration then cycles between contact patterns, 1e6 converges.
  double muMax = 1e6;
  /// mu grows only when an outer iteration left the violation above muProgress times the
  /// previous one. 0 (default): every outer iteration, as rai does, which measured best here.
  double muProgress = 0.0;
  /// Infeasible when the violation fell by less than 1% in this many consecutive outer
  /// iterations (each with a converged inner solve, mu rising or at muMax).
  int infeasibleStallIterations = 3;

  // --- Newton step ----------------------------------------------------------------------------
  double damping = 1.0;       // initial Levenberg-Marquardt damping (added as damping * I)
  double dampingMin = 1e-9;   // limits of the adaptive damping (gain-ratio rule)
  double dampingMax = 1e12;   // a rejected step above this ends the inner loop (stalled)
  double maxStep = 0.2;       // initial bound on |dx|_inf of one step (<= 0: no bound)
  double stepIncrease = 1.5;  // the bound grows by this after a good full step that hit it
  double stepDecrease = 0.5;  // backtracking factor; the bound shrinks by it on a rejection
  double wolfe = 0.01;        // Armijo constant of the backtracking line search
  /// When the problem provides Problem::termHessian: add the second derivatives of all terms,
  /// weighted by d(merit)/d(phi_i) (sos: 2 phi_i, constraints: the first-order multiplier
  /// estimates), i.e. Newton on the augmented Lagrangian. false: Gauss-Newton as in rai.
  /// f-term Hessians are used either way (without them an f term has no curvature at all).
  bool useTermHessians = true;

  // --- Linear algebra -------------------------------------------------------------------------
  /// kAuto: dense problems use kDense; sparse ones kBanded when the band holds at most
  /// bandedFillRatio times the nonzeros of the Newton matrix's upper triangle, else kSparse.
  /// kSparse and kBanded need a sparse problem; kDense works for both.
  LinearSolver linearSolver = LinearSolver::kAuto;
  double bandedFillRatio = 4.0;

  // --- Monitoring -----------------------------------------------------------------------------
  bool recordTrace = true;                    // fill Report::trace
  bool recordIterates = false;                // fill Report::iterates (x after every iteration)
  IterationCallback callback;                 // may be empty
  const std::atomic<bool>* cancel = nullptr;  // read before every iteration and line-search trial

  /// False, with a sentence in *why (may be null) naming the first bad field and the rule.
  bool IsValid(std::string* why) const;
};

}  // namespace lgp::optim
