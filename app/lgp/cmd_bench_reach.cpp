// `lgp bench reach`: the successor library's (rai) KOMO reaching test on the shipped 7-link
// chain (assets/scenes/reach7.yaml): T slices over 5 seconds, squared accelerations (weight 1)
// on every slice, at the last slice the end effector on the target and zero joint velocity
// (equalities, precision 1e2), with and without non-collision with the scene's obstacles.
// Median wall time of --repeat solves per row (each from the same start: the chain at rest
// straight up), evaluations, Newton iterations, the final violation, the residual to the
// target, the closest approach to an obstacle, and where the time went; a table and JSON.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "assets.hpp"
#include "bench.hpp"
#include "lgp/collision/collision.hpp"
#include "lgp/core/error.hpp"
#include "lgp/core/file.hpp"
#include "lgp/core/stats.hpp"
#include "lgp/komo/solve.hpp"
#include "lgp/scene/scene.hpp"

namespace lgp::app {
namespace {

using json = nlohmann::ordered_json;

// The benchmark's definition, as in the successor's test: the target point, the duration, the
// precisions, and our collision margin (metres).
const Vec3 kTarget(1.0, -0.5, 1.0);
constexpr double kDuration = 5.0;  // seconds for the whole path: dt = kDuration / T
constexpr double kPrecision = 1e2;
constexpr double kMargin = 0.02;
// The targets at T = 1000: half of the successor's figures on a 2-core machine
// (0.14-0.22 s without collisions, 0.42-0.61 s with): the lower halves, rounded down.
constexpr int kTargetSlices = 1000;
constexpr double kTargetWithout = 0.11, kTargetWith = 0.30;
// What counts as reaching: the end effector within this of the target (metres).
constexpr double kReached = 1e-3;

struct ReachArgs {
  std::string scene;
  std::string slices = "20,100,1000";
  int repeat = 5;
  bool check = false;
  std::string json;
};

struct Row {
  int slices = 0;
  bool collisions = false;
  std::vector<double> seconds;
  double median = 0;
  komo::Report report;  // of the repetition with the median time
  double residual = 0;  // |end effector - target| at the last slice, metres
  double closest = 0;   // smallest signed distance robot-obstacle over all slices, metres
  double target = -1;   // the time target of this row (s), or -1 for none
  bool reached = false, clear = false, met = true;
};

std::vector<int> parseSlices(const std::string& s) {
  std::vector<int> out;
  std::stringstream ss(s);
  std::string item;
  while (std::getline(ss, item, ',')) {
    char* end = nullptr;
    const long v = std::strtol(item.c_str(), &end, 10);
    if (item.empty() || *end != '\0' || v < 3 || v > 100000)
      throw InputError("--slices",
                       "a comma-separated list of slice counts in 3..100000, got '" + s + "'");
    out.push_back(static_cast<int>(v));
  }
  if (out.empty()) throw InputError("--slices", "at least one slice count expected");
  return out;
}

// The collision model of the benchmark: the robot's link shapes against the obstacles only
// (the successor's test checks the obstacle; the chain's links overlap their neighbours' by
// design and the floor is far below the task).
std::shared_ptr<const collision::Model> reachCollisionModel(const scene::Scene& sc,
                                                            const kin::Model& model) {
  auto cm = std::make_shared<collision::Model>(model);
  std::vector<int> links, active;
  for (const scene::RobotLink& l : sc.robot) links.push_back(model.findFrame(l.name));
  for (int f : links)
    for (int s : cm->shapesOfFrame(f)) active.push_back(s);
  for (const scene::Obstacle& o : sc.obstacles)
    for (int s : cm->shapesOfFrame(model.findFrame(o.name))) active.push_back(s);
  cm->setActiveShapes(active);
  for (size_t i = 0; i < links.size(); ++i)
    for (size_t j = i + 1; j < links.size(); ++j) cm->excludeFramePair(links[i], links[j]);
  return cm;
}

struct Setup {
  scene::Scene scene;
  std::shared_ptr<const kin::Model> model;
  std::shared_ptr<const collision::Model> collision;
  scene::EndEffector effector;
  int effectorFrame = -1;
};

komo::Path reachPath(const Setup& s, int T, bool collisions) {
  const kin::Model& m = *s.model;
  VecX q0 = m.neutralConfiguration();  // the robot's coordinates come first (scene.hpp)
  q0.head(s.scene.robotCoordinates()) = s.scene.startConfiguration();
  komo::Path path(s.model, T, kDuration / T, q0);
  path.addTerm(komo::acceleration(), optim::TermType::kSos, 1.0, 0, T - 1);
  path.addTerm(komo::position(s.effectorFrame, s.effector.point, kTarget), optim::TermType::kEq,
               kPrecision, T - 1, T - 1);
  path.addTerm(komo::velocity(), optim::TermType::kEq, kPrecision, T - 1, T - 1);
  if (collisions) {
    path.setCollisionModel(s.collision);
    path.addTerm(komo::collision(kMargin), optim::TermType::kIneq, 1.0, 0, T - 1);
  }
  return path;
}

// The closest approach of the robot's shapes to the obstacles over the path (metres).
double closestApproach(const Setup& s, const komo::Path& path, const VecX& x) {
  const collision::Model& cm = *s.collision;
  collision::Data cd(cm);
  kin::Data kd(*s.model);
  const int nq = path.nq();
  double closest = std::numeric_limits<double>::infinity();
  collision::DistanceResult r;
  for (int t = 0; t < path.slices(); ++t) {
    kin::forward(*s.model, kd, x.segment(static_cast<Eigen::Index>(t) * nq, nq));
    collision::update(cm, cd, *s.model, kd);
    for (int a = 0; a < cm.numShapes(); ++a)
      for (int b = a + 1; b < cm.numShapes(); ++b)
        if (cm.isPairAllowed(a, b))
          closest = std::min(closest, collision::signedDistance(cm, cd, a, b, &r));
  }
  return closest;
}

Row runRow(const Setup& s, int T, bool collisions, int repeat) {
  Row row;
  row.slices = T;
  row.collisions = collisions;
  const komo::Path path = reachPath(s, T, collisions);
  const komo::Options options;
  // Every repetition solves from the same start; the row shows the repetition of median time
  // (its counts are those of every repetition, its time split is that solve's).
  std::vector<std::pair<double, komo::Report>> solves;
  VecX x;
  for (int rep = 0; rep <= repeat; ++rep) {  // repetition 0 warms caches, untimed
    x = komo::interpolate(path, {});
    komo::Report report;
    komo::solve(path, options, x, &report);
    if (rep > 0) {
      row.seconds.push_back(report.seconds);
      solves.emplace_back(report.seconds, std::move(report));
    }
  }
  std::sort(solves.begin(), solves.end(),
            [](const auto& a, const auto& b) { return a.first < b.first; });
  row.report = solves[solves.size() / 2].second;
  row.median = median(row.seconds);
  const auto poses = komo::framePoses(path, x, {s.effectorFrame});
  row.residual = (poses.back()[0] * s.effector.point - kTarget).norm();
  row.closest = closestApproach(s, path, x);
  row.reached = row.report.converged() && row.residual < kReached;
  row.clear = row.closest >= 0.0;
  if (T == kTargetSlices) row.target = collisions ? kTargetWith : kTargetWithout;
  row.met =
      row.reached && (!collisions || row.clear) && (row.target < 0 || row.median <= row.target);
  return row;
}

json rowJson(const Row& r) {
  const komo::Report& k = r.report;
  const optim::Report& o = k.solver;
  return {{"slices", r.slices},
          {"collisions", r.collisions},
          {"median_seconds", r.median},
          {"seconds", r.seconds},
          {"termination", std::string(optim::terminationName(o.termination))},
          {"message", o.message},
          {"evaluations", o.evaluations},
          {"newton_iterations", o.iterations},
          {"outer_iterations", o.outerIterations},
          {"cost", o.cost},
          {"max_eq_violation", o.maxEqViolation},
          {"max_ineq_violation", o.maxIneqViolation},
          {"residual_m", r.residual},
          {"closest_approach_m", r.closest},
          {"variables", k.variables},
          {"jacobian_nonzeros", k.nonZeros},
          {"linear_solver", std::string(optim::linearSolverName(o.linearSolver))},
          {"bandwidth", o.bandwidth},
          {"seconds_kinematics", k.timing.kinematics},
          {"seconds_collision", k.timing.collision},
          {"seconds_features", k.timing.features},
          {"seconds_linear", o.secondsLinear},
          {"seconds_total", k.seconds},
          {"target_seconds", r.target},
          {"met", r.met}};
}

int benchReach(ReachArgs& a) {
  checkOutputFile(a.json, "--json");  // before any work, not after it
  if (a.repeat < 1 || a.repeat > 1000)
    throw InputError("--repeat", "1..1000 repetitions expected, got " + std::to_string(a.repeat));
  const std::vector<int> slices = parseSlices(a.slices);
  if (a.scene.empty()) a.scene = findAsset("scenes/reach7.yaml", "--scene");
  Setup s;
  s.scene = scene::loadScene(a.scene);
  if (s.scene.robot.empty()) throw InputError(a.scene, 0, 0, "robot", "the scene has no robot");
  s.model = std::make_shared<const kin::Model>(scene::buildKinematics(s.scene));
  s.effector = s.scene.effector();
  s.effectorFrame = s.model->findFrame(s.effector.link);
  s.collision = reachCollisionModel(s.scene, *s.model);

  std::printf(
      "lgp bench reach: %s (%d coordinates, %zu obstacles), target (%g, %g, %g), %g s, "
      "median of %d solves; %s\n",
      a.scene.c_str(), s.model->nq(), s.scene.obstacles.size(), kTarget.x(), kTarget.y(),
      kTarget.z(), kDuration, a.repeat, cpuModel().c_str());
  std::printf(
      "\n| T | collisions | median | target | evaluations | Newton iterations | "
      "termination | max violation | residual | closest | kinematics | collision | "
      "features | linear algebra | solver |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  std::fflush(stdout);
  std::vector<Row> rows;
  bool met = true;
  for (int T : slices)
    for (bool collisions : {false, true}) {
      Row r = runRow(s, T, collisions, a.repeat);
      const komo::Report& k = r.report;
      char target[32] = "-", closest[32] = "-";
      if (collisions) std::snprintf(closest, sizeof closest, "%.4f m", r.closest);
      if (r.target > 0) std::snprintf(target, sizeof target, "<= %s", benchTime(r.target).c_str());
      std::printf(
          "| %d | %s | %s%s | %s | %d | %d | %s | %.1e | %.1e m | %s | %s | %s | %s | %s | %s "
          "b=%d |\n",
          T, collisions ? "yes" : "no", benchTime(r.median).c_str(), r.met ? "" : " (missed)",
          target, k.solver.evaluations, k.solver.iterations,
          std::string(optim::terminationName(k.solver.termination)).c_str(),
          std::max(k.solver.maxEqViolation, k.solver.maxIneqViolation), r.residual, closest,
          benchTime(k.timing.kinematics).c_str(), benchTime(k.timing.collision).c_str(),
          benchTime(k.timing.features).c_str(), benchTime(k.solver.secondsLinear).c_str(),
          std::string(optim::linearSolverName(k.solver.linearSolver)).c_str(), k.solver.bandwidth);
      std::fflush(stdout);
      met = met && r.met;
      rows.push_back(std::move(r));
    }
  std::printf(
      "\ntargets (every row reaches the target within %g m, with collisions it stays "
      "clear; T = %d: <= %g s without, <= %g s with collisions): %s\n",
      kReached, kTargetSlices, kTargetWithout, kTargetWith, met ? "met" : "MISSED");
  if (!a.json.empty()) {
    json j = {{"benchmark", "reach"},
              {"cpu", cpuModel()},
              {"scene", a.scene},
              {"target", {kTarget.x(), kTarget.y(), kTarget.z()}},
              {"duration_seconds", kDuration},
              {"precision", kPrecision},
              {"margin_m", kMargin},
              {"repeat", a.repeat},
              {"targets_met", met},
              {"rows", json::array()}};
    for (const Row& r : rows) j["rows"].push_back(rowJson(r));
    writeFileAtomic(a.json, j.dump(2) + "\n");
    std::printf("wrote %s\n", a.json.c_str());
  }
  return !a.check || met ? 0 : 1;
}

}  // namespace

void registerBenchReach(CLI::App& bench, Runner& run) {
  CLI::App* cmd = bench.add_subcommand(
      "reach",
      "KOMO: the successor library's 7-link reaching test (assets/scenes/reach7.yaml), T = 20, "
      "100, 1000, with and without collisions");
  auto a = std::make_shared<ReachArgs>();
  cmd->add_option("--scene", a->scene, "The scene (default: assets/scenes/reach7.yaml)");
  cmd->add_option("--slices", a->slices, "Slice counts T, comma-separated (default 20,100,1000)");
  cmd->add_option("--repeat", a->repeat, "Timed solves per row (median; default 5)");
  cmd->add_flag("--check", a->check, "Exit 1 when a target is missed");
  cmd->add_option("--json", a->json, "Write the results as JSON to this file (atomically)");
  cmd->callback([&run, a] { run = [a] { return benchReach(*a); }; });
}

}  // namespace lgp::app
