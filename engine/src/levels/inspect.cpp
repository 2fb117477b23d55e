#include "lgp/levels/inspect.hpp"

#include <algorithm>
#include <cmath>

#include "lgp/core/rng.hpp"
#include "lgp/core/timer.hpp"
#include "lgp/levels/symbolic.hpp"

namespace lgp::levels {

std::string termLabel(const scene::Scene& scene, const TermInfo& info) {
  std::string label = termKindName(info.kind);
  if (info.body >= 0) label += ": " + bodyName(scene, info.body);
  if (info.other >= 0) {
    // Support terms relate an object to what carries it; the others are symmetric pairs.
    const bool pair = info.kind == TermKind::kNonPenetration;
    label += (pair ? " / " : " on ") + bodyName(scene, info.other);
  }
  return label;
}

Level1Inspection inspectLevel1(const scene::Scene& scene, const logic::Problem& problem,
                               const logic::State& state, std::uint64_t seed,
                               const EndSpaceOptions& options) {
  Level1Inspection out;
  Stopwatch clock;
  out.structure = structureFromState(scene, problem, state);
  out.buildSeconds = clock.seconds();
  Rng rng(seed);
  clock.reset();
  optim::Options solver = defaultEndSpaceSolverOptions();
  solver.record_trace = true;
  solver.record_iterates = true;
  out.result = solveEndSpace(scene, out.structure, solver, rng, options);
  out.solveSeconds = clock.seconds();
  if (!out.result.report.iterates.empty()) {
    EndSpaceProblem problem(scene, out.structure, options);
    out.iteratePoses.reserve(out.result.report.iterates.size());
    for (const VecX& x : out.result.report.iterates)
      out.iteratePoses.push_back(problem.bodyPoses(x));
    out.result.report.iterates.clear();  // the poses say it; x is not needed twice
  }
  const EndSpaceResult& r = out.result;
  out.terms.reserve(r.terms.size());
  for (size_t i = 0; i < r.terms.size(); ++i) {
    TermReport t;
    t.info = r.terms[i];
    t.label = termLabel(scene, t.info);
    t.value = r.termValues[static_cast<Eigen::Index>(i)];
    switch (t.info.type) {
      case optim::TermType::kSos:
        t.contribution = t.value * t.value;
        break;
      case optim::TermType::kF:
        t.contribution = t.value;
        break;
      case optim::TermType::kEq:
        t.violation = std::abs(t.value);
        break;
      case optim::TermType::kIneq:
        t.violation = std::max(0.0, t.value);
        break;
    }
    out.terms.push_back(std::move(t));
  }
  return out;
}

}  // namespace lgp::levels
