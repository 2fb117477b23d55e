#pragma once
// Level 1 of one final symbolic state, re-run with everything the workbench's node inspector
// shows: the structure, every term's value and violation, the solver's per-iteration trace and
// timings. The search runs the same solve without a trace (planner::searchEndSpaceSolverOptions);
// with the same seed the result is the same end configuration.

#include <cstdint>
#include <string>
#include <vector>

#include "lgp/core/motion_record.hpp"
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
  double feasibilityTolerance = EndSpaceOptions().feasibilityTolerance;  // of the re-run
                                                                         // (scaled units)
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

/// Level 1's explanation in the workbench's terms (core/motion_record.hpp): the violated
/// constraints of `inspection.result`, largest first, at most `max`. A term of several rows (the
/// 4 or 16 rows of a support area, the rows of a stability hull) appears once, with its largest
/// row. term: termKindName; label: termLabel; names and bodies: the term's body and other body;
/// slice -1; value: the violation with the term's scale divided out (metres), tolerance: the
/// feasibility tolerance likewise. Empty when the result is feasible; otherwise rows within a
/// hundredth of the tolerance are not listed (as for levels 2 and 3).
std::vector<Violation> level1Violations(const scene::Scene& scene,
                                        const Level1Inspection& inspection, int max = 20);

}  // namespace lgp::levels
