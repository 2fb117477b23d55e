// Levels 2 and 3: the result of a solve and its record for the workbench (motion_builder.hpp).
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "lgp/core/timer.hpp"
#include "lgp/komo/problem.hpp"
#include "lgp/optim/report.hpp"
#include "motion_builder.hpp"

namespace lgp::levels::detail {

namespace {

std::string format(const char* fmt, double a, double b = 0, double c = 0) {
  char buf[128];
  std::snprintf(buf, sizeof buf, fmt, a, b, c);
  return buf;
}

std::string joined(const std::vector<std::string>& names) {
  std::string out;
  for (const std::string& n : names) out += (out.empty() ? "" : " / ") + n;
  return out;
}

}  // namespace

// The record of a solved motion (MotionResult's sliceCost .. closest) and, when infeasible, the
// reason: one evaluation of the path at the result and one pass of near pairs, each about what
// one of the solver's ~100 evaluations costs.
void explain(const MotionBuilder& B, const MotionOptions& opt, MotionResult& r) {
  Stopwatch watch;
  const komo::Path& path = B.path();
  const World& w = B.world();
  const std::vector<TermTag>& tags = B.tags();
  const int T = path.slices();
  komo::PathProblem problem(path);
  VecX phi;
  problem.evaluateSparse(r.x, phi, nullptr);
  const std::vector<std::vector<komo::NearPair>> near =
      problem.nearPairs(r.x, opt.margin, MotionResult::kClosestWithin);

  std::vector<int> bodyOf(static_cast<size_t>(w.base->numFrames()), -1);
  for (size_t b = 0; b < w.bodyFrame.size(); ++b) bodyOf[w.bodyFrame[b]] = static_cast<int>(b);
  auto frameName = [&](int f) { return w.base->frame(f).name; };

  r.closest.assign(T, {});
  for (int t = 0; t < T; ++t)
    for (const komo::NearPair& n : near[t]) {
      if (static_cast<int>(r.closest[t].size()) == MotionResult::kMaxClosest) break;
      ClosestPair c;
      c.a = frameName(n.pair.frameA);
      c.b = frameName(n.pair.frameB);
      c.bodyA = bodyOf[n.pair.frameA];
      c.bodyB = bodyOf[n.pair.frameB];
      c.pointA = n.result.pointA;
      c.pointB = n.result.pointB;
      c.distance = n.result.distance;
      c.margin = n.margin;
      r.closest[t].push_back(std::move(c));
    }

  // Per slice cost and violation; per (term, slice) its worst row (the one listed).
  struct Row {
    int term = 0, slice = 0, row = 0;  // row: within the term's rows at the slice
    double value = 0;                  // unscaled
  };
  std::vector<Row> rows;
  Row top{-1, -1, 0, 0.0};  // the worst row of all (the reason)
  r.sliceCost.assign(T, 0.0);
  r.sliceViolation.assign(T, 0.0);
  for (size_t i = 0; i < path.terms().size(); ++i) {
    const komo::Term& term = path.terms()[i];
    for (int t = term.first; t <= term.last; ++t) {
      const auto [first, end] = problem.rows(static_cast<int>(i), t);
      Row worst{static_cast<int>(i), t, 0, 0.0};
      for (int k = first; k < end; ++k) {
        if (term.type == TermType::kSos) r.sliceCost[t] += phi[k] * phi[k];
        if (term.type != TermType::kEq && term.type != TermType::kIneq) continue;
        // In metres / radians: the precision divided out, as for maxEqViolation.
        const double v = term.type == TermType::kEq ? std::abs(phi[k]) : std::max(0.0, phi[k]);
        const double u = v / kPrecision;
        r.sliceViolation[t] = std::max(r.sliceViolation[t], u);
        if (u > worst.value) worst.row = k - first, worst.value = u;
      }
      if (worst.value > top.value) top = worst;
      if (worst.value > 0.01 * opt.tolerance) rows.push_back(worst);
    }
  }

  auto typeName = [](TermType t) { return t == TermType::kEq ? "eq" : "ineq"; };
  auto namesOf = [&](const std::vector<int>& bodies) {
    std::vector<std::string> names;
    for (int b : bodies) names.push_back(frameName(w.bodyFrame[b]));
    return names;
  };
  auto pairEntry = [&](const komo::NearPair& n, int t, double value) {
    Violation v;
    v.term = "collision";
    v.type = "ineq";
    v.names = {frameName(n.pair.frameA), frameName(n.pair.frameB)};
    for (int f : {n.pair.frameA, n.pair.frameB})
      if (bodyOf[f] >= 0) v.bodies.push_back(bodyOf[f]);
    v.slice = t;
    v.value = value;
    v.tolerance = opt.tolerance;
    const double d = n.result.distance;
    v.label =
        "collision: " + joined(v.names) + " at slice " + std::to_string(t) + ", " +
        (d >= 0 ? format("%.1f mm inside the %g mm margin", 1e3 * (n.margin - d), 1e3 * n.margin)
                : format("%.1f mm deep (margin %g mm)", -1e3 * d, 1e3 * n.margin));
    return v;
  };
  if (!r.feasible) {
    const double listed = 0.01 * opt.tolerance;
    for (const Row& row : rows) {
      const komo::Term& term = path.terms()[row.term];
      const TermTag& tag = tags[row.term];
      if (term.feature->usesCollision()) {
        // One entry per pair of frames that eats into its margin beyond the slack (the row is
        // their sum): its deepest shape pair, the first in the near list.
        const size_t before = r.worst.size();
        for (const komo::NearPair& n : near[row.slice]) {
          const double value = n.margin - n.result.distance - kCollisionSlack;
          const bool listedAlready =
              std::any_of(near[row.slice].data(), &n, [&](const komo::NearPair& m) {
                return std::minmax(m.pair.frameA, m.pair.frameB) ==
                       std::minmax(n.pair.frameA, n.pair.frameB);
              });
          if (value > listed && !listedAlready) r.worst.push_back(pairEntry(n, row.slice, value));
        }
        if (r.worst.size() == before && !near[row.slice].empty())
          r.worst.push_back(pairEntry(near[row.slice].front(), row.slice, row.value));
        continue;
      }
      Violation v;
      v.term = tag.name;
      v.type = typeName(term.type);
      v.bodies =
          row.row < static_cast<int>(tag.rowBodies.size()) ? tag.rowBodies[row.row] : tag.bodies;
      v.names = namesOf(v.bodies);
      v.slice = row.slice;
      v.value = row.value;
      v.tolerance = opt.tolerance;
      v.label = tag.name + (v.names.empty() ? "" : ": " + joined(v.names)) + " at slice " +
                std::to_string(row.slice) + ", ";
      if (tag.poseRows && row.row < 3)
        v.label += format("%.1f mm off", 1e3 * row.value);
      else if (tag.poseRows)
        v.label += format("%.3g rad off", row.value);
      else
        v.label += format("violated by %.3g (tolerance %g)", row.value, opt.tolerance);
      r.worst.push_back(std::move(v));
    }
    std::stable_sort(r.worst.begin(), r.worst.end(),
                     [](const Violation& a, const Violation& b) { return a.value > b.value; });
    if (static_cast<int>(r.worst.size()) > MotionResult::kMaxWorst)
      r.worst.resize(MotionResult::kMaxWorst);

    // The reason: the worst row, and for a collision row the pair deepest into its margin.
    std::string what;
    if (top.term >= 0) {
      const komo::Term& term = path.terms()[top.term];
      const TermTag& tag = tags[top.term];
      what = tag.name + " at slice " + std::to_string(top.slice);
      if (term.feature->usesCollision() && !near[top.slice].empty()) {
        const komo::NearPair& n = near[top.slice].front();
        char buf[200];
        std::snprintf(buf, sizeof buf, ": %s / %s at %.4f m (margin %.4f m)",
                      frameName(n.pair.frameA).c_str(), frameName(n.pair.frameB).c_str(),
                      n.result.distance, n.margin);
        what += buf;
      } else if (!term.feature->usesCollision()) {
        const std::vector<std::string> names = namesOf(
            top.row < static_cast<int>(tag.rowBodies.size()) ? tag.rowBodies[top.row] : tag.bodies);
        if (!names.empty()) what += ": " + joined(names);
      }
    }
    const bool cancelled = r.termination == optim::terminationName(optim::Termination::kCancelled);
    r.reason = cancelled ? std::string("cancelled")
                         : what + " violated by " + format("%.3g", top.value) + " (tolerance " +
                               std::to_string(opt.tolerance) + ")";
  }
  r.recordSeconds = watch.seconds();
}

MotionResult finish(const MotionBuilder& B, const std::vector<Manipulation>& manips,
                    const MotionOptions& opt, int level, VecX x, const komo::Report& rep,
                    double seconds) {
  const komo::Path& path = B.path();
  const World& w = B.world();
  const Layout& L = B.layout();
  MotionResult r;
  r.level = level;
  r.termination = optim::terminationName(rep.solver.termination);
  r.seconds = seconds;
  r.iterations = rep.solver.iterations;
  r.evaluations = rep.solver.evaluations;
  r.outerIterations = rep.solver.outerIterations;
  r.solverSummary = rep.solver.summary();
  r.kinematicsSeconds = rep.timing.kinematics;
  r.collisionSeconds = rep.timing.collision;
  r.featureSeconds = rep.timing.features;
  r.linearSeconds = rep.solver.secondsLinear;
  r.variables = rep.variables;
  r.slices = path.slices();
  r.dt = path.dt();
  r.keyframes = L.key;
  for (const komo::TermValue& t : rep.terms) r.cost += t.cost;
  for (const optim::IterationRecord& it : rep.solver.trace) {
    r.solverCost.push_back(it.cost);
    r.solverViolation.push_back(std::max(it.maxEqViolation, it.maxIneqViolation) / kPrecision);
  }
  if (rep.terms.size() != path.terms().size()) {
    r.feasible = false;
    r.reason = "the solver did not run: " + rep.solver.message;
    r.x = std::move(x);
    return r;
  }
  if (!x.allFinite()) {
    r.feasible = false;
    r.reason = "the solver produced non-finite values (" + r.termination + ")";
    r.x = std::move(x);
    return r;
  }
  for (size_t i = 0; i < path.terms().size(); ++i) {
    const komo::Term& term = path.terms()[i];
    // In metres / radians of the configuration: the precision divided out (velocity and
    // acceleration rows are differences per slice, so their dt factors stay).
    const double v = rep.terms[i].violation / kPrecision;
    if (term.type == TermType::kEq) r.maxEqViolation = std::max(r.maxEqViolation, v);
    if (term.type == TermType::kIneq) r.maxIneqViolation = std::max(r.maxIneqViolation, v);
  }
  const bool cancelled = rep.solver.termination == optim::Termination::kCancelled;
  r.feasible =
      !cancelled && r.maxEqViolation <= opt.tolerance && r.maxIneqViolation <= opt.tolerance;
  // The reason, the worst rows and the per-slice record come from explain(), once for the kept
  // attempt.
  if (!r.feasible) r.reason = cancelled ? "cancelled" : "infeasible";
  // The trajectory.
  std::vector<int> frames = w.bodyFrame;
  frames.push_back(w.eeFrame);
  frames.push_back(w.graspFrame);
  const auto poses = komo::framePoses(path, x, frames);
  const Pose eePoint = Pose::translation(w.base->frame(w.graspFrame).origin.pos);
  const int nq = path.nq();
  r.robot.resize(path.slices());
  r.bodies.resize(path.slices());
  r.manipulationFrame.resize(path.slices());
  r.endEffector.resize(path.slices());
  for (int t = 0; t < path.slices(); ++t) {
    r.robot[t] = x.segment(t * nq, w.nqRobot);
    r.bodies[t].assign(poses[t].begin(), poses[t].end() - 2);
    r.endEffector[t] = poses[t][poses[t].size() - 2] * eePoint;
    r.manipulationFrame[t] = poses[t].back();
  }
  int start = 0;
  for (size_t k = 0; k < manips.size(); ++k) {
    MotionPhase reach{static_cast<int>(k),        manips[k].actionText, false, -1, start,
                      L.pick(static_cast<int>(k))};
    MotionPhase carry{static_cast<int>(k),
                      manips[k].actionText,
                      true,
                      manips[k].body,
                      std::min(L.pick(static_cast<int>(k)) + 1, L.place(static_cast<int>(k))),
                      L.place(static_cast<int>(k))};
    r.phases.push_back(reach);
    r.phases.push_back(carry);
    start = L.place(static_cast<int>(k)) + 1;
  }
  r.x = std::move(x);
  return r;
}

}  // namespace lgp::levels::detail
