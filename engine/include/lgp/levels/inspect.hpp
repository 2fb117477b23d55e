#pragma once
// Level 1 of one final symbolic state, re-run with everything the workbench's node inspector
// shows: the structure, every term's value and violation, the solver's per-iteration trace and
// timings. The search runs the same solve without a trace (planner::searchEndSpaceSolverOptions);
// with the same seed the result is the same end configuration.

#include <cstdint>
#include <string>
#include <vector>

#include "lgp/levels/end_space.hpp"
#include "lgp/levels/structure.hpp"
#include "lgp/logic/problem.hpp"
#include "lgp/logic/state.hpp"
#include "lgp/scene/scene.hpp"

namespace lgp::levels {

/// One term of the end-space NLP at the optimum.
struct TermReport {
  TermInfo info;
  std::string label;        // e.g. "support area: cyl1 on table" (body names from the scene)
  double value = 0;         // phi_i at the optimum (scaled units)
  double violation = 0;     // eq: |phi|; ineq: max(0, phi); sos and f: 0
  double contribution = 0;  // to the cost f: sos phi^2, f phi, constraints 0
};

struct Level1Inspection {
  Structure structure;
  EndSpaceResult result;          // report.trace filled (one record per Newton iteration)
  std::vector<TermReport> terms;  // in the NLP's term order
  double buildSeconds = 0;        // structure + NLP construction, seconds
  double solveSeconds = 0;        // solver wall time, seconds
  // World pose of every body after each Newton iteration (one per result.report.trace entry):
  // the end configuration as the solver moved it.
  std::vector<std::vector<Pose>> iteratePoses;
};

/// Runs level 1 on `state` with defaultEndSpaceSolverOptions() (trace on) and the evaluation
/// seed `seed` (search::evaluationSeed(options seed, state.hash()) reproduces the search's solve).
Level1Inspection inspectLevel1(const scene::Scene& scene, const logic::Problem& problem,
                               const logic::State& state, std::uint64_t seed,
                               const EndSpaceOptions& options = EndSpaceOptions());

/// "support area: cyl1 on table", "non-penetration: cyl1 / cyl2", ... for one term.
std::string termLabel(const scene::Scene& scene, const TermInfo& info);

}  // namespace lgp::levels
