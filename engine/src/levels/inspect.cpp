#include "lgp/levels/inspect.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <tuple>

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
  solver.recordTrace = true;
  solver.recordIterates = true;
  out.result = solveEndSpace(scene, out.structure, solver, rng, options);
  out.solveSeconds = clock.seconds();
  out.feasibilityTolerance = options.feasibilityTolerance;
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

std::vector<Violation> level1Violations(const scene::Scene& scene,
                                        const Level1Inspection& inspection, int max) {
  const EndSpaceResult& r = inspection.result;
  if (r.feasible) return {};  // as levels 2 and 3: nothing to explain
  const double tol = inspection.feasibilityTolerance;
  // One entry per term (kind, body, other): its largest row.
  std::map<std::tuple<int, int, int>, Violation> byTerm;
  for (size_t i = 0; i < r.terms.size() && static_cast<Eigen::Index>(i) < r.termValues.size();
       ++i) {
    const TermInfo& info = r.terms[i];
    const double phi = r.termValues[static_cast<Eigen::Index>(i)];
    double violation = 0;
    if (info.type == optim::TermType::kEq)
      violation = std::abs(phi);
    else if (info.type == optim::TermType::kIneq)
      violation = std::max(0.0, phi);
    else
      continue;
    if (!(violation > 0.01 * tol)) continue;
    const auto key = std::make_tuple(static_cast<int>(info.kind), info.body, info.other);
    auto it = byTerm.find(key);
    const double value = violation / info.scale;
    if (it != byTerm.end() && it->second.value >= value) continue;
    Violation v;
    v.term = termKindName(info.kind);
    v.type = info.type == optim::TermType::kEq ? "eq" : "ineq";
    v.label = termLabel(scene, info);
    for (int b : {info.body, info.other})
      if (b >= 0) {
        v.names.push_back(bodyName(scene, b));
        v.bodies.push_back(b);
      }
    v.slice = -1;
    v.value = value;
    v.tolerance = tol / info.scale;
    byTerm[key] = std::move(v);
  }
  std::vector<Violation> out;
  for (auto& [key, v] : byTerm) out.push_back(std::move(v));
  std::stable_sort(out.begin(), out.end(),
                   [](const Violation& a, const Violation& b) { return a.value > b.value; });
  if (static_cast<int>(out.size()) > max) out.resize(static_cast<size_t>(std::max(0, max)));
  return out;
}

}  // namespace lgp::levels
