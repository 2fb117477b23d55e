#pragma once
// IPOPT as the reference solver of `lgp bench nlp`: any optim::Problem as an Ipopt::TNLP.
// Only app/ sees IPOPT; the engine does not depend on it. Built only where CMake found
// coinor-libipopt-dev (LGP_HAVE_IPOPT); elsewhere ipoptAvailable() is false.

#include <memory>
#include <string>

#include "lgp/optim/problem.hpp"

namespace lgp::app {

struct IpoptSettings {
  double constraintTolerance = 1e-6;  // constr_viol_tol
  double tolerance = 1e-6;            // tol (IPOPT's scaled optimality error)
  int maxIterations = 3000;           // max_iter
};

struct IpoptResult {
  std::string status;         // IPOPT's ApplicationReturnStatus, e.g. "Solve_Succeeded"
  bool succeeded = false;     // Solve_Succeeded or Solved_To_Acceptable_Level
  double seconds = 0.0;       // wall time of OptimizeTNLP
  int iterations = 0;         // IPOPT iterations
  double cost = 0.0;          // sum f + sum sos^2 at the solution
  double maxViolation = 0.0;  // max over |eq|, max(0, ineq) and bound violations
  std::string hessian;        // "exact" (problem second derivatives) or "limited-memory"
  VecX x;
};

bool ipoptAvailable();
std::string ipoptVersion();  // "3.11.9", or "" without IPOPT

/// One IPOPT application, set up once and reused for every solve (so repeated solves time the
/// algorithm, not option parsing).
class IpoptSolver {
 public:
  explicit IpoptSolver(const IpoptSettings& settings);
  ~IpoptSolver();
  IpoptSolver(const IpoptSolver&) = delete;
  IpoptSolver& operator=(const IpoptSolver&) = delete;

  /// Solves `problem` from x0 with the exact Hessian of the Lagrangian when the problem has
  /// term Hessians, else IPOPT's limited-memory quasi-Newton approximation.
  IpoptResult solve(optim::Problem& problem, const VecX& x0);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace lgp::app
