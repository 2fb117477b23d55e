#pragma once
// The constrained NLP solver every LGP level uses: an augmented-Lagrangian outer loop around a
// Gauss-Newton / Levenberg-Marquardt inner loop with a backtracking line search and projected
// steps for box bounds. The Newton matrix is factorized dense, sparse (symbolic analysis once)
// or banded, see Options::linearSolver and docs/solver.md.

#include "lgp/optim/options.hpp"
#include "lgp/optim/problem.hpp"
#include "lgp/optim/report.hpp"

namespace lgp::optim {

/// Start point for the multipliers and the penalty, e.g. from a previous Report.
struct WarmStart {
  VecX multipliers;  // size m (Report::multipliers); entries of f and sos terms are ignored
  double mu = 0.0;   // penalty to start with; <= 0: Options::muInit
};

/// Solves `problem` from x (size n, projected onto the bounds first); on return x holds the
/// last accepted iterate (unchanged on kInvalidInput). Always fills *report (when not null):
/// outcomes such as infeasible or NaN are reported, not thrown.
void solve(Problem& problem, const Options& options, VecX& x, Report* report,
           const WarmStart* warm_start = nullptr);

}  // namespace lgp::optim
