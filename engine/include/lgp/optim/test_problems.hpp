#pragma once
// Reference problems with known optima, shared by the tests and `lgp bench nlp`:
// Hock-Schittkowski problems (W. Hock, K. Schittkowski, "Test Examples for Nonlinear Programming
// Codes", 1981), Rosenbrock, and a banded KOMO-shaped trajectory. Every problem provides exact
// second derivatives (Problem::termHessian), so a reference solver can use an exact Hessian.
//
// HS objectives are written in the term convention: squares of residuals become sos terms, the
// rest (e.g. HS71's x1 x4 (x1 + x2 + x3) + x3) one scalar f term; HS constraints g(x) >= 0
// become ineq terms -g(x) <= 0.

#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "lgp/optim/problem.hpp"

namespace lgp::optim {

struct ReferenceProblem {
  std::string name;         // "hs071", "rosenbrock", "trajectory"
  std::string description;  // one line: what it is and its term counts
  std::unique_ptr<Problem> problem;
  VecX x0;                 // the literature start point
  double optimalCost = 0;  // literature optimum f(x*) (NaN when not known)
  VecX optimalX;           // literature minimiser (empty when unknown or not unique)
};

/// Names of the small dense set, in order: hs001, hs006, ..., hs100, rosenbrock.
std::vector<std::string> referenceProblemNames();

/// One problem of the small set by name. Throws InputError (field "problem") when unknown.
ReferenceProblem makeReferenceProblem(std::string_view name);

/// The banded trajectory: `steps` time slices of a planar chain with `dofs` revolute joints
/// (x = steps * dofs variables, joint limits +-pi), sos joint and end-effector acceleration
/// terms (second-order coupling of whole slices: half-bandwidth 3 dofs - 1, as in KOMO with
/// k = 2), end-effector position equalities at four keyframes,
/// a disc obstacle as one inequality per step, and zero final velocity. Its Jacobian is sparse.
/// steps >= 8, dofs >= 2.
ReferenceProblem makeTrajectoryProblem(int steps = 1000, int dofs = 15);

}  // namespace lgp::optim
