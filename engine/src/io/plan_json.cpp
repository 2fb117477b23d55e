#include "lgp/io/plan_json.hpp"

#include <cmath>
#include <nlohmann/json.hpp>

namespace lgp::io {
namespace {

// ordered_json keeps the documented field order (docs/plan-json.md) in the output.
using json = nlohmann::ordered_json;

// Non-finite numbers (an unlimited seconds budget, -inf best values of unvisited nodes) are
// written as null, which is what JSON can express.
json number(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }

json vec3(const Vec3& v) { return json::array({v.x(), v.y(), v.z()}); }

json shapeJson(const planner::Body& b) {
  json s;
  if (b.shape == geom::ShapeType::Cylinder) {
    s = {{"type", "cylinder"}, {"radius", b.size.x()}, {"height", b.size.y()}};
  } else {
    s = {{"type", "box"}, {"size", vec3(b.size)}};
  }
  if (!b.mesh.empty()) s["mesh"] = b.mesh;
  return s;
}

json bodiesJson(const std::vector<planner::Body>& bodies) {
  json out = json::array();
  for (const planner::Body& b : bodies) {
    const Quat q = b.pose.rot.normalized();
    json o = {{"name", b.name}, {"kind", b.kind}, {"shape", shapeJson(b)}};
    if (b.kind != "table") o["mass"] = b.mass;  // kg; tables are fixed in the world
    o["position"] = vec3(b.pose.pos);
    o["quaternion"] = json::array({q.w(), q.x(), q.y(), q.z()});
    out.push_back(std::move(o));
  }
  return out;
}

json optionsJson(const search::Options& o) {
  return {{"mode", search::modeName(o.mode)},
          {"rollouts", o.rollouts},
          {"seconds", number(o.seconds)},
          {"seed", o.seed},
          {"threads", o.threads},
          {"max_depth", o.maxDepth},
          {"rollout_stop", o.rolloutStop},
          {"exploration", o.exploration},
          {"infeasible_penalty", o.infeasiblePenalty},
          {"top_k", o.topK},
          {"cache", o.cache}};
}

json searchJson(const search::Counters& c, search::StopReason stop, const std::string& message) {
  return {{"iterations", c.iterations},
          {"rollouts", c.rollouts},
          {"rollout_steps", c.rolloutSteps},
          {"nodes", c.nodes},
          {"cache_hits", c.cacheHits},
          {"cache_entries", c.cacheEntries},
          {"evaluations", c.evaluations},
          {"feasible_evaluations", c.feasibleEvaluations},
          {"seconds", c.seconds},
          {"stop", search::stopReasonName(stop)},
          {"exhausted", c.exhausted},
          {"message", message}};
}

json levelsJson(const search::Counters& c) {
  return {{"1",
           {{"evaluations", c.evaluations},
            {"median_seconds", c.level1MedianSeconds},
            {"max_seconds", c.level1MaxSeconds},
            {"total_seconds", c.level1Seconds}}}};
}

json rolloutTimesJson(const search::Counters& c) {
  return {{"count", c.rollouts},
          {"median_seconds", c.rolloutMedianSeconds},
          {"max_seconds", c.rolloutMaxSeconds},
          {"total_seconds", c.rolloutSeconds}};
}

json candidateJson(const search::Candidate& c, const std::vector<planner::Body>& bodies) {
  const search::Evaluation& e = c.evaluation;
  return {{"actions", c.actionTexts},
          {"reward", e.reward},
          {"cost", e.cost},
          {"score", e.score},
          {"depth", e.depth},
          {"height", e.height},
          {"feasible", e.feasible},
          {"max_eq_violation", e.maxEqViolation},
          {"max_ineq_violation", e.maxIneqViolation},
          {"solver",
           {{"termination", e.termination},
            {"iterations", e.solverIterations},
            {"seconds", e.seconds}}},
          {"iteration", c.iteration},
          {"facts", c.facts},
          {"objects", bodiesJson(bodies)}};
}

std::string dump(const json& j) { return j.dump(2) + "\n"; }

}  // namespace

std::string planJson(const scene::Scene& scene, const PlanRun& run, const search::Report& report) {
  json candidates = json::array();
  for (const search::Candidate& c : report.candidates)
    candidates.push_back(candidateJson(c, planner::bodiesAt(scene, c.evaluation.poses)));
  json j = {{"format", "lgp-plan"},
            {"version", 1},
            {"scene", run.scenePath},
            {"scene_name", scene.name},
            {"objective", scene::objectiveTypeName(scene.objective.type)},
            {"formulation", scene::formulationName(scene.objective.formulation)},
            {"seed", run.options.seed},
            {"options", optionsJson(run.options)},
            {"search", searchJson(report.counters, report.stop, report.message)},
            {"best", candidates.empty() ? json(nullptr) : candidates.front()},
            {"candidates", candidates},
            {"levels", levelsJson(report.counters)},
            {"rollout_times", rolloutTimesJson(report.counters)}};
  return dump(j);
}

std::string snapshotJson(const planner::Snapshot& s) {
  json nodes = json::array();
  for (const planner::TreeNode& n : s.nodes) {
    json levels = json::object();
    for (int l = 0; l < search::kNumLevels; ++l) {
      const search::LevelStats& st = n.levels[static_cast<size_t>(l)];
      if (st.evaluations == 0) continue;
      levels[std::to_string(l + 1)] = {
          {"evaluations", st.evaluations}, {"feasible", st.feasible},   {"cost", st.cost},
          {"reward", st.reward},           {"violation", st.violation}, {"seconds", st.seconds}};
    }
    nodes.push_back({{"id", n.id},
                     {"parent", n.parent},
                     {"depth", n.depth},
                     {"action", n.action},
                     {"visits", n.visits},
                     {"in_flight", n.inFlight},
                     {"mean", number(n.mean)},
                     {"best", n.visits > 0 ? number(n.best) : json(nullptr)},
                     {"children", n.children},
                     {"untried", n.untried},
                     {"terminal", n.terminal},
                     {"exhausted", n.exhausted},
                     {"levels", levels}});
  }
  json candidates = json::array();
  for (const planner::CandidateView& c : s.candidates)
    candidates.push_back(candidateJson(c.candidate, c.bodies));
  json j = {{"format", "lgp-snapshot"},
            {"version", 1},
            {"snapshot", s.version},
            {"scene_name", s.sceneName},
            {"state", planner::runStateName(s.state)},
            {"message", s.message},
            {"options", optionsJson(s.options)},
            {"search", searchJson(s.counters, s.stop, s.message)},
            {"levels", levelsJson(s.counters)},
            {"rollout_times", rolloutTimesJson(s.counters)},
            {"best", candidates.empty() ? json(nullptr) : candidates.front()},
            {"candidates", candidates},
            {"total_nodes", s.totalNodes},
            {"nodes", nodes},
            {"initial_objects", bodiesJson(s.initialBodies)}};
  return dump(j);
}

}  // namespace lgp::io
