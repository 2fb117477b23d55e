#include "lgp/io/plan_json.hpp"

#include <cmath>
#include <nlohmann/json.hpp>

#include "document_text.hpp"
#include "lgp/io/limits.hpp"

namespace lgp::io {
namespace {

// ordered_json keeps the documented field order (docs/plan-json.md) in the output.
using json = nlohmann::ordered_json;

// Non-finite numbers (an unlimited seconds budget, -inf best values of unvisited nodes) are
// written as null, which is what JSON can express.
json number(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }

json vec3(const Vec3& v) { return json::array({v.x(), v.y(), v.z()}); }

json shapeJson(const planner::BodyModel& b) {
  json s;
  if (b.shape == geom::ShapeType::kCylinder) {
    s = {{"type", "cylinder"}, {"radius", b.size.x()}, {"height", b.size.y()}};
  } else {
    s = {{"type", "box"}, {"size", vec3(b.size)}};
  }
  if (!b.mesh.empty()) s["mesh"] = b.mesh;
  return s;
}

json quaternion(const Quat& rot) {
  const Quat q = rot.normalized();
  return json::array({q.w(), q.x(), q.y(), q.z()});
}

// The bodies of the model at `poses` (one per body).
json bodiesJson(const planner::SceneModel& model, const std::vector<Pose>& poses) {
  json out = json::array();
  for (size_t i = 0; i < model.bodies.size(); ++i) {
    const planner::BodyModel& b = model.bodies[i];
    json o = {{"name", b.name}, {"kind", b.kind}, {"shape", shapeJson(b)}};
    if (b.kind != "table") o["mass"] = b.mass;  // kg; tables are fixed in the world
    o["position"] = vec3(poses[i].pos);
    o["quaternion"] = quaternion(poses[i].rot);
    out.push_back(std::move(o));
  }
  return out;
}

// A pose as 7 numbers: position (x, y, z), quaternion (w, x, y, z): a trajectory has one per
// body and slice, and named fields would triple the document.
json pose7(const Pose& p) {
  const Quat q = p.rot.normalized();
  return json::array({p.pos.x(), p.pos.y(), p.pos.z(), q.w(), q.x(), q.y(), q.z()});
}

json trajectoryJson(const Trajectory& t) {
  json phases = json::array();
  for (const TrajectoryPhase& p : t.phases)
    phases.push_back({{"action", p.action},
                      {"first_slice", p.firstSlice},
                      {"last_slice", p.lastSlice},
                      {"held_body", p.heldBody}});
  json slices = json::array();
  for (const TrajectorySlice& s : t.slices) {
    json bodies = json::array();
    for (const Pose& p : s.bodies) bodies.push_back(pose7(p));
    slices.push_back(
        {{"time", s.time},
         {"robot", std::vector<double>(s.robot.data(), s.robot.data() + s.robot.size())},
         {"bodies", std::move(bodies)},
         {"manipulation_frame", pose7(s.manipulationFrame)}});
  }
  return {{"dt", t.dt}, {"phases", std::move(phases)}, {"slices", std::move(slices)}};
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
  json j = {{"iterations", c.iterations},
            {"rollouts", c.rollouts},
            {"rollout_steps", c.rolloutSteps},
            {"nodes", c.nodes},
            {"cache_hits", c.cacheHits},
            {"cache_entries", c.cacheEntries},
            {"evaluations", c.levels[0].evaluations},
            {"feasible_evaluations", c.levels[0].feasible},
            {"interrupted", c.interrupted},
            {"refinements", c.refinements},
            {"refuted", c.refuted},
            {"repaired", c.repaired},
            {"seconds", c.seconds},
            {"stop", search::stopReasonName(stop)},
            {"exhausted", c.exhausted},
            {"message", message}};
  if (c.firstPlanSeconds >= 0) j["first_plan_seconds"] = c.firstPlanSeconds;
  return j;
}

// Timings per level: "1" always, "2" and "3" once they have run.
json levelsJson(const search::Counters& c) {
  json out = json::object();
  for (int l = 1; l <= search::kNumLevels; ++l) {
    const search::LevelCounters& n = c.levels[static_cast<size_t>(l - 1)];
    if (l > 1 && n.evaluations == 0) continue;
    out[std::to_string(l)] = {{"evaluations", n.evaluations},
                              {"feasible", n.feasible},
                              {"median_seconds", n.medianSeconds},
                              {"max_seconds", n.maxSeconds},
                              {"total_seconds", n.seconds}};
  }
  return out;
}

json rolloutTimesJson(const search::Counters& c) {
  return {{"count", c.rollouts},
          {"median_seconds", c.rolloutMedianSeconds},
          {"max_seconds", c.rolloutMaxSeconds},
          {"total_seconds", c.rolloutSeconds}};
}

// One level of a candidate: its status; once it has run, its solve; level 1 adds r, score,
// depth and height.
json levelJson(const search::LevelResult& r, const search::Level1Result* level1) {
  json o = {{"status", search::levelStatusName(r.status)}};
  if (!r.solved()) return o;
  o["reason"] = r.reason;
  if (level1) o["reward"] = level1->reward;
  o["cost"] = r.cost;
  if (level1) {
    o["score"] = level1->score;
    o["depth"] = level1->depth;
    o["height"] = level1->height;
  }
  o["max_eq_violation"] = r.maxEqViolation;
  o["max_ineq_violation"] = r.maxIneqViolation;
  o["solver"] = {
      {"termination", r.termination}, {"iterations", r.solverIterations}, {"seconds", r.seconds}};
  return o;
}

json candidateJson(const search::Candidate& c, const planner::SceneModel& model,
                   const std::vector<Pose>& poses) {
  const search::LevelResults& l = c.levels;
  json j = {{"actions", c.actionTexts},
            {"iteration", c.iteration},
            {"facts", c.facts},
            {"levels",
             {{"1", levelJson(l.level1, &l.level1)},
              {"2", levelJson(l.level2, nullptr)},
              {"3", levelJson(l.level3, nullptr)}}},
            {"objects", bodiesJson(model, poses)}};
  if (c.refined) {
    const int failed = search::Refinement::refutes(l.level2)   ? 2
                       : search::Refinement::refutes(l.level3) ? 3
                                                               : 0;
    j["refinement"] = {{"refuted", c.refuted()},
                       {"failed_level", failed > 0 ? json(failed) : json(nullptr)},
                       {"repair", c.repair},
                       {"repairs", c.repairs}};
  }
  // A plan without actions has no motion: no trajectory (the reader requires a slice and dt).
  if (c.trajectory && !c.trajectory->slices.empty())
    j["trajectory"] = trajectoryJson(*c.trajectory);
  return j;
}

std::string dump(const json& j) { return detail::documentText(j); }

}  // namespace

std::string planJson(const scene::Scene& scene, const PlanRun& run, const search::Report& report) {
  const std::shared_ptr<const planner::SceneModel> model = planner::sceneModel(scene);
  json candidates = json::array();
  for (const search::Candidate& c : report.candidates) {
    const std::vector<Pose>& poses = c.levels.level1.poses;
    candidates.push_back(candidateJson(c, *model, poses.empty() ? model->initialPoses : poses));
  }
  json j = {{"format", "lgp-plan"},
            {"version", kPlanFormatVersion},
            {"scene", run.scenePath},
            {"scene_name", scene.name},
            {"objective", scene::objectiveTypeName(scene.objective.type)},
            {"formulation", scene::formulationName(scene.objective.formulation)},
            {"seed", run.options.seed},
            {"options", optionsJson(run.options)},
            {"search", searchJson(report.counters, report.stop, report.message)},
            {"levels_requested", run.levels},
            {"best_index", run.best >= 0 && run.best < static_cast<int>(candidates.size())
                               ? json(run.best)
                               : json(nullptr)},
            {"best", run.best >= 0 && run.best < static_cast<int>(candidates.size())
                         ? candidates[static_cast<size_t>(run.best)]
                         : json(nullptr)},
            {"candidates", candidates},
            {"levels", levelsJson(report.counters)},
            {"rollout_times", rolloutTimesJson(report.counters)}};
  if (!run.interruptedBy.empty()) {
    j["search"]["stop"] = "interrupted";
    j["search"]["interrupted_by"] = run.interruptedBy;
  }
  std::string text = dump(j);
  // What is written is read back (io::readPlan's size limit): past it, the other candidates
  // lose their paths (the plan's stays, in best and in its candidate), and the document says so.
  if (text.size() > kMaxPlanBytes) {
    int dropped = 0;
    for (std::size_t i = 0; i < j["candidates"].size(); ++i)
      if (static_cast<int>(i) != run.best && j["candidates"][i].contains("trajectory")) {
        j["candidates"][i].erase("trajectory");
        ++dropped;
      }
    j["trajectories_dropped"] = dropped;
    text = dump(j);
  }
  return text;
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
    candidates.push_back(candidateJson(c.candidate, *s.model, c.poses));
  json j = {{"format", "lgp-snapshot"},
            {"version", kSnapshotFormatVersion},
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
            {"initial_objects", bodiesJson(*s.model, s.model->initialPoses)}};
  return dump(j);
}

}  // namespace lgp::io
