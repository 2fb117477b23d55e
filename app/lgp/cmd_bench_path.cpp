// `lgp bench path`: the paper's Figure 3(b). For random tower problems of 10-30 objects, the
// planner's own best level-1 sequence (the default guided search), built bottom-up, then its
// keyframes (level 2) and its full path (level 3, 20 slices per pick and per place): wall time,
// evaluations, Newton iterations, feasibility, where the time went (kinematics, collision,
// other features, linear algebra) and the path's cost per slice and evaluation (constant when
// the work grows linearly in T). The 2015 figures beside them; `--check` exits 1 on a missed
// target (keyframes: median <= 0.5 s over 10-29 objects; path: median <= 2 s at 25 objects;
// every feasible path within the robot's rate limits and the approach rule, levels::checkMotion).
// Then the same on the scenes of other robots (`--robot-scenes`, default the shipped scenes of
// the Panda on its mobile base), whose motions count for the motion target.
#include <algorithm>
#include <cstdio>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "bench.hpp"
#include "lgp/core/error.hpp"
#include "lgp/core/file.hpp"
#include "lgp/core/stats.hpp"
#include "lgp/levels/motion.hpp"
#include "lgp/levels/motion_check.hpp"
#include "lgp/levels/symbolic.hpp"
#include "lgp/logic/domain.hpp"
#include "lgp/planner/evaluators.hpp"
#include "lgp/planner/refine.hpp"

namespace lgp::app {
namespace {

using json = nlohmann::ordered_json;

constexpr double kKeyframeTarget = 0.5;  // seconds, median over problems of 10-29 objects
constexpr double kPathTarget = 2.0;      // seconds, median over problems of 25 objects
constexpr int kPathTargetObjects = 25;

struct PathArgs {
  TowerProblemSet set;
  std::vector<std::string> robotScenes;  // empty: kRobotScenes; {"none"}: none
  bool check = false;
  std::string json;
};

struct Row {
  std::string scene;  // a robot scene's name; empty for a generated problem
  int objects = 0, seed = 0, actions = 0;
  levels::MotionResult keyframes, path;
  bool ranPath = false;
  levels::MotionCheck motion;  // of a feasible path: the rate limits and the approach rule
  // When the first solves missed: the planner's refinement with its near-miss repairs
  // (planner::refine), "" when not needed; else the repair that passed or "none".
  std::string repair;
  bool repaired = false;
};

double median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  return v.size() % 2 ? v[v.size() / 2] : (v[v.size() / 2 - 1] + v[v.size() / 2]) / 2;
}

json motionJson(const levels::MotionResult& m) {
  return {{"feasible", m.feasible},
          {"reason", m.reason},
          {"termination", m.termination},
          {"seconds", m.seconds},
          {"evaluations", m.evaluations},
          {"newton_iterations", m.iterations},
          {"outer_iterations", m.outerIterations},
          {"slices", m.slices},
          {"variables", m.variables},
          {"cost", m.cost},
          {"max_eq_violation", m.maxEqViolation},
          {"max_ineq_violation", m.maxIneqViolation},
          {"seconds_kinematics", m.kinematicsSeconds},
          {"seconds_collision", m.collisionSeconds},
          {"seconds_features", m.featureSeconds},
          {"seconds_linear", m.linearSeconds},
          {"seconds_record", m.recordSeconds}};
}

int benchPath(PathArgs& a) {
  checkOutputFile(a.json, "--json");  // before any work, not after it
  std::shared_ptr<const logic::Domain> domain = a.set.validateAndLoadDomain();
  // The robot scenes, read before any work (a bad one exits 2 naming its file and field).
  const std::vector<scene::Scene> robotScenes = loadRobotScenes(a.robotScenes);
  std::printf(
      "lgp bench path: random tower problems of %d-%d objects (step %d), %d seed%s each; the "
      "default search's best plan, built bottom-up; %s\n",
      a.set.minObjects, a.set.maxObjects, a.set.stepObjects, a.set.seeds,
      a.set.seeds == 1 ? "" : "s", cpuModel().c_str());
  std::printf(
      "\n| objects | seed | actions | keyframes | evals | iters | feasible | path | slices | "
      "evals | iters | feasible | kinematics | collision | features | linear algebra | per "
      "slice and evaluation |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  std::fflush(stdout);
  std::vector<Row> rows;
  const levels::MotionOptions defaults;
  // One problem: the default search's best plan, its keyframes and its path.
  auto run = [&](const scene::Scene& s, const std::shared_ptr<const logic::Domain>& dom, Row r) {
    levels::MotionOptions options = defaults;
    options.applyScene(s.motion);
    const std::string label = r.scene.empty() ? std::to_string(r.objects)
                                              : std::to_string(r.objects) + " (" + r.scene + ")";
    const std::string seed = r.scene.empty() ? std::to_string(r.seed) : "-";
    const logic::Problem problem = levels::towerProblem(s, dom);
    const search::Report report = planner::planScene(s, planner::searchOptionsFromScene(s));
    const search::Candidate* best = report.best();
    if (!best || !best->levels.level1.feasible()) {
      std::printf("| %s | %s | - | no feasible level-1 plan |\n", label.c_str(), seed.c_str());
      return;
    }
    const std::vector<logic::GroundAction> actions =
        levels::bottomUpOrder(s, problem, best->actions);
    const std::vector<levels::Manipulation> manips = levels::manipulations(s, problem, actions);
    r.actions = static_cast<int>(manips.size());
    const std::vector<Pose>& end = best->levels.level1.poses;
    r.keyframes = levels::solveKeyframes(s, manips, end, options);
    if (r.keyframes.feasible) {
      r.path = levels::solvePath(s, manips, end, r.keyframes, options);
      r.ranPath = true;
      if (r.path.feasible)
        r.motion =
            levels::checkMotion(planner::toTrajectory(r.path), levels::motionRules(s, options));
    }
    const levels::MotionResult& p = r.path;
    char perSlice[32] = "-";
    if (r.ranPath && p.evaluations > 0)
      std::snprintf(perSlice, sizeof perSlice, "%.1f us",
                    1e6 * p.seconds / (static_cast<double>(p.evaluations) * p.slices));
    std::printf(
        "| %s | %s | %d | %s | %d | %d | %s | %s | %d | %d | %d | %s | %s | %s | %s | %s | %s "
        "|\n",
        label.c_str(), seed.c_str(), r.actions, benchTime(r.keyframes.seconds).c_str(),
        r.keyframes.evaluations, r.keyframes.iterations, r.keyframes.feasible ? "yes" : "no",
        r.ranPath ? benchTime(p.seconds).c_str() : "-", p.slices, p.evaluations, p.iterations,
        r.ranPath ? (p.feasible ? "yes" : "no") : "-",
        r.ranPath ? benchTime(p.kinematicsSeconds).c_str() : "-",
        r.ranPath ? benchTime(p.collisionSeconds).c_str() : "-",
        r.ranPath ? benchTime(p.featureSeconds).c_str() : "-",
        r.ranPath ? benchTime(p.linearSeconds).c_str() : "-", perSlice);
    for (const levels::MotionBreach& b : r.motion.breaches)
      std::printf("|   | | | motion: %s |\n", b.text.c_str());
    if (!r.keyframes.feasible || (r.ranPath && !p.feasible)) {
      std::printf("|   | | | %s |\n",
                  (!r.keyframes.feasible ? "keyframes: " + r.keyframes.reason : "path: " + p.reason)
                      .c_str());
      // What the planner does with such a miss: the near-miss repairs (docs/search.md).
      const planner::Refinement fixed =
          planner::refine(s, problem, *best, planner::RefineOptions());
      r.repaired = !fixed.refuted() && fixed.level3.feasible();
      r.repair = r.repaired ? fixed.repair : "none";
      std::printf("|   | | | repaired by the planner: %s |\n",
                  r.repaired ? fixed.repair.c_str() : "no");
    }
    std::fflush(stdout);
    rows.push_back(std::move(r));
  };
  for (int n = a.set.minObjects; n <= a.set.maxObjects; n += a.set.stepObjects)
    for (int k = 0; k < a.set.seeds; ++k) {
      Row r;
      r.objects = n;
      r.seed = static_cast<int>(TowerProblemSet::seedOf(n, k));
      run(a.set.generate(n, k), domain, std::move(r));
    }
  for (const scene::Scene& s : robotScenes) {
    Row r;
    r.scene = s.name;
    r.objects = static_cast<int>(s.objects.size());
    run(s, std::make_shared<const logic::Domain>(logic::loadDomain(s.domain)), std::move(r));
  }
  std::vector<double> keyTimes, pathTimes;
  for (const Row& r : rows) {
    if (!r.scene.empty()) continue;  // the targets are the generated problems'
    if (r.objects >= 10 && r.objects <= 29) keyTimes.push_back(r.keyframes.seconds);
    if (r.objects == kPathTargetObjects && r.ranPath) pathTimes.push_back(r.path.seconds);
  }
  const double keyMedian = median(keyTimes), pathMedian = median(pathTimes);
  const bool keyMet = keyTimes.empty() || keyMedian <= kKeyframeTarget;
  const bool pathMet = pathTimes.empty() || pathMedian <= kPathTarget;
  int keyFeasible = 0, pathFeasible = 0, paths = 0, repaired = 0, breaches = 0, windows = 0;
  double lateral = 0, velocityRatio = 0, accelerationRatio = 0;
  for (const Row& r : rows) {
    breaches += r.motion.breachCount;
    windows += r.motion.windows;
    lateral = std::max(lateral, r.motion.maxLateral);
    velocityRatio = std::max(velocityRatio, r.motion.maxVelocityRatio);
    accelerationRatio = std::max(accelerationRatio, r.motion.maxAccelerationRatio);
    repaired += r.repaired;
    keyFeasible += r.keyframes.feasible;
    paths += r.ranPath;
    pathFeasible += r.ranPath && r.path.feasible;
  }
  std::printf(
      "\nkeyframes: median %s over %zu problems of 10-29 objects (target <= %s: %s; 2015: median "
      "11-13 s, 1.0-66.6 s), %d of %zu feasible\n",
      benchTime(keyMedian).c_str(), keyTimes.size(), benchTime(kKeyframeTarget).c_str(),
      keyTimes.empty() ? "no problem of that size" : (keyMet ? "met" : "MISSED"), keyFeasible,
      rows.size());
  std::printf(
      "path:      median %s over %zu problems of %d objects (target <= %s: %s; 2015: 8.2-9.5 s "
      "for 10-12 objects, 48.6 s for 25), %d of %d feasible\n",
      benchTime(pathMedian).c_str(), pathTimes.size(), kPathTargetObjects,
      benchTime(kPathTarget).c_str(),
      pathTimes.empty() ? "no problem of that size" : (pathMet ? "met" : "MISSED"), pathFeasible,
      paths);
  std::printf(
      "plans:     %d of %zu problems with feasible keyframes and path, %d of them after the "
      "planner's near-miss repair (not in the times above)\n",
      pathFeasible + repaired, rows.size(), repaired);
  const bool motionMet = breaches == 0;
  std::printf(
      "motion:    held objects at most %.2f mm sideways per slice over %d approach and retreat "
      "windows (limit %.2f mm); rates at most %.0f%% (velocity) and %.0f%% (acceleration) of the "
      "limits; %d breaches (target: none: %s)\n",
      1e3 * lateral, windows, 1e3 * defaults.approachLateral, 100 * velocityRatio,
      100 * accelerationRatio, breaches, motionMet ? "met" : "MISSED");
  // What the workbench's record (levels::MotionResult::sliceCost .. closest) costs, included in
  // the times above.
  double keyRecord = 0, keySeconds = 0, pathRecord = 0, pathSeconds = 0;
  for (const Row& r : rows) {
    keyRecord += r.keyframes.recordSeconds;
    keySeconds += r.keyframes.seconds;
    if (!r.ranPath) continue;
    pathRecord += r.path.recordSeconds;
    pathSeconds += r.path.seconds;
  }
  std::printf("record:    keyframes %s of %s (%.1f%%), paths %s of %s (%.1f%%)\n",
              benchTime(keyRecord).c_str(), benchTime(keySeconds).c_str(),
              keySeconds > 0 ? 100 * keyRecord / keySeconds : 0.0, benchTime(pathRecord).c_str(),
              benchTime(pathSeconds).c_str(),
              pathSeconds > 0 ? 100 * pathRecord / pathSeconds : 0.0);
  if (!a.json.empty()) {
    json j = {{"benchmark", "path"},
              {"cpu", cpuModel()},
              {"keyframes_median_seconds", keyMedian},
              {"path_median_seconds_25", pathMedian},
              {"max_lateral_per_slice", lateral},
              {"max_velocity_ratio", velocityRatio},
              {"max_acceleration_ratio", accelerationRatio},
              {"motion_breaches", breaches},
              {"targets_met", keyMet && pathMet && motionMet},
              {"rows", json::array()}};
    for (const Row& r : rows) {
      json row = {{"objects", r.objects},
                  {"scene", r.scene},
                  {"seed", r.seed},
                  {"actions", r.actions},
                  {"keyframes", motionJson(r.keyframes)}};
      if (r.ranPath) row["path"] = motionJson(r.path);
      if (r.ranPath) row["motion_breaches"] = r.motion.breachCount;
      if (!r.repair.empty()) row["repair"] = r.repair;
      j["rows"].push_back(row);
    }
    writeFileAtomic(a.json, j.dump(2) + "\n");
    std::printf("wrote %s\n", a.json.c_str());
  }
  return !a.check || (keyMet && pathMet && motionMet) ? 0 : 1;
}

}  // namespace

void registerBenchPath(CLI::App& bench, Runner& run) {
  CLI::App* cmd = bench.add_subcommand(
      "path",
      "Levels 2 and 3 (paper Fig. 3b): keyframe and full-path optimization times of the "
      "planner's best plans on random problems of 10-30 objects");
  auto a = std::make_shared<PathArgs>();
  a->set.minObjects = 10;
  a->set.maxObjects = 30;
  a->set.stepObjects = 5;
  a->set.seeds = 2;
  a->set.addOptions(*cmd);
  cmd->add_option("--robot-scenes", a->robotScenes, robotScenesHelp())->delimiter(',');
  cmd->add_flag("--check", a->check, "Exit 1 when a target is missed");
  cmd->add_option("--json", a->json, "Write the results as JSON to this file (atomically)");
  cmd->callback([&run, a] { run = [a] { return benchPath(*a); }; });
}

}  // namespace lgp::app
