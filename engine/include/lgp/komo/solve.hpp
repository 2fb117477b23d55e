#pragma once
// Solving a path (docs/komo.md) and the helpers around it: initialization by interpolating
// keyframes, and the world poses of frames along a solution.

#include <string>
#include <vector>

#include "lgp/komo/path.hpp"
#include "lgp/komo/problem.hpp"
#include "lgp/optim/options.hpp"
#include "lgp/optim/report.hpp"

namespace lgp::komo {

/// optim::Options as KOMO uses them (docs/komo.md says how they were chosen): the defaults
/// with constraintTolerance 1e-4 (scaled phi: with precision 1e2 that is 1e-6 m) and
/// costTolerance 1e-5, which ends the slow Gauss-Newton tails that the accumulated-collision
/// hinge causes.
optim::Options defaultSolverOptions();

struct Options {
  /// The solver's options (optim::solve); linearSolver kAuto picks the banded path for KOMO.
  optim::Options solver = defaultSolverOptions();

  bool IsValid(std::string* why) const;
};

struct Report {
  optim::Report solver;          // termination, message, cost, violations, counts, linear solver,
                                 // bandwidth, seconds / secondsEvaluate / secondsLinear
  Timing timing;                 // of the evaluations: kinematics, collision, features
  std::vector<TermValue> terms;  // each term's cost and violation at the final x

  int variables = 0;   // T * nq
  int rows = 0;        // terms x slices x rows
  int nonZeros = 0;    // structural nonzeros of the Jacobian
  double seconds = 0;  // wall time of solve (building the problem included)

  bool converged() const { return solver.converged(); }
  /// Largest term violation (eq: |phi|, ineq: max(0, phi)), scaled.
  double maxViolation() const;
  /// One line: the solver's summary and the time split.
  std::string summary() const;
};

/// Solves the path from x (size path.dimension(); use interpolate() for a start). Outcomes
/// (infeasible, NaN, cancelled via options.solver.cancel) are in *report, never thrown; invalid
/// options or a wrong x size give Termination::kInvalidInput with x unchanged.
void solve(const Path& path, const Options& options, VecX& x, Report* report);

/// A configuration the path should pass through at a slice.
struct Keyframe {
  int slice = 0;  // 0..T-1
  VecX q;         // nq values
};

/// x for the path: linear interpolation, per coordinate, from the initial configuration (at
/// slice -1) through the keyframes (ascending slices), held constant after the last keyframe;
/// every quaternion (Ball, Free joints) renormalized. Throws std::invalid_argument for unordered
/// or out-of-range slices or wrong sizes.
VecX interpolate(const Path& path, const std::vector<Keyframe>& keyframes);

/// World poses of `frames` at every slice of x, with each slice's mode kinematics:
/// result[t][i] is frames[i] at slice t.
std::vector<std::vector<Pose>> framePoses(const Path& path, const VecX& x,
                                          const std::vector<int>& frames);

}  // namespace lgp::komo
