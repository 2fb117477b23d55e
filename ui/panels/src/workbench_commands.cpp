// The workbench's commands: planner control, loading and generating problems, level-1 re-runs
// and the exports (the physics replay: workbench_physics.cpp).
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <future>
#include <stdexcept>
#include <utility>

#include "lgp/core/error.hpp"
#include "lgp/core/file.hpp"
#include "lgp/io/plan_json.hpp"
#include "lgp/logic/ground_action.hpp"
#include "lgp/scene/generator.hpp"
#include "lgp/search/rollout.hpp"
#include "lgp/ui/workbench.hpp"

namespace lgp::ui {
namespace {
std::uint64_t newGeneration() {
  static std::atomic<std::uint64_t> counter{0};
  return ++counter;
}
}  // namespace

void Workbench::replacePlanner(scene::Scene scene, std::string scenePath) {
  // The search stops at the bound of this scene's pieces and rolls out for its objective.
  planner::fitToScene(options_.search, scene);
  planner::fitToScene(ui_.options, scene);
  // Build the new planner first: a bad domain leaves the old one running.
  auto fresh = std::make_unique<planner::Planner>(scene, options_);
  if (planner_) {
    // Joining a search thread waits for its pending evaluations; do it off the UI thread.
    retiring_.push_back(
        std::async(std::launch::async, [old = std::move(planner_)]() mutable { old.reset(); }));
  }
  if (inspection_.valid()) inspection_.wait();  // it holds copies only, but keep order simple
  inspection_ = {};
  if (physics_.valid()) physics_.wait();  // the same
  physics_ = {};
  ui_.physicsPending = false;
  ui_.physicsClip.reset();
  ui_.playback.showPhysics = false;
  planner_ = std::move(fresh);
  scene_ = std::move(scene);
  scenePath_ = std::move(scenePath);
  nodeStates_ = std::make_unique<NodeStates>(planner_->problem());
  snapshot_.reset();
  lastVersion_ = ~0ull;
  lastState_ = planner::RunState::kIdle;
  ui_.candidateChosen = false;
  ui_.selectedNode = ui_.selectedCandidate = ui_.ghostCandidate = ui_.selectedBody = -1;
  ui_.inspection.reset();
  ui_.inspectionPending = false;
  ui_.lastPath.clear();
  ui_.cameraFrameRequested = ui_.treeFitRequested = true;
  ui_.generation = newGeneration();
  ui_.objective = scene_.objective.type;
  ui_.sceneHasCup = !scene_.objectsOfKind(scene::ObjectKind::Cup).empty();
  ui_.sceneLabel = scene_.name + (scenePath_.empty() ? " (generated)" : " (" + scenePath_ + ")");
  if (ui_.scenePath.empty()) ui_.scenePath = scenePath_;
  thumbnails_.clear();
  viewportKey_.clear();
  takeSnapshot();
  ui_.addLog(LogLevel::kInfo, "loaded " + ui_.sceneLabel + ": " +
                                  std::to_string(scene_.objects.size()) + " objects, objective " +
                                  scene::objectiveTypeName(scene_.objective.type));
}

void Workbench::apply(const Command& c) {
  using K = Command::Kind;
  const planner::RunState state = snapshot_->state;
  try {
    switch (c.kind) {
      case K::kRun:
        planner_->start();
        break;
      case K::kPause:
        planner_->pause();
        break;
      case K::kToggleRun:
        if (state == planner::RunState::kRunning)
          planner_->pause();
        else
          planner_->start();
        break;
      case K::kStep:
        planner_->step(std::max(1, c.count));
        break;
      case K::kReset:
        planner_->reset();
        nodeStates_->clear();
        ui_.generation = newGeneration();
        ui_.selectedNode = ui_.selectedCandidate = ui_.ghostCandidate = -1;
        ui_.inspection.reset();
        ui_.lastPath.clear();
        ui_.candidateChosen = false;
        ui_.treeFitRequested = true;
        ui_.addLog(LogLevel::kInfo, "reset");
        break;
      case K::kApplyOptions: {
        planner::Options o = options_;
        o.search = ui_.options;
        std::string why;
        if (!o.IsValid(&why)) throw InputError("options", why);
        options_ = o;
        if (ui_.objective != scene_.objective.type) {
          scene::Scene s = scene_;
          s.objective.type = ui_.objective;
          scene::validateScene(s);
          replacePlanner(std::move(s), scenePath_);
        } else {
          planner_->setOptions(options_);
        }
        ui_.addLog(LogLevel::kInfo, "options applied (mode, seed: at the next reset)");
        break;
      }
      case K::kLoadScene: {
        scene::Scene s = scene::loadScene(ui_.scenePath);
        options_.search = planner::searchOptionsFromScene(s);
        applyRunBudget(options_.search);
        ui_.options = options_.search;
        replacePlanner(std::move(s), ui_.scenePath);
        break;
      }
      case K::kGenerate: {
        scene::GeneratorOptions g;
        g.objects = ui_.generateObjects;
        g.seed = static_cast<std::uint64_t>(ui_.generateSeed);
        g.cup = ui_.generateCup;
        g.domain = scene_.domain;  // absolute since loadScene
        std::string why;
        if (!g.IsValid(&why)) throw InputError("generate", why);
        scene::Scene s = scene::generateTowerProblem(g);
        options_.search.seed = s.planner.seed;
        ui_.options = options_.search;
        replacePlanner(std::move(s), "");
        break;
      }
      case K::kRerunLevel1:
        startInspection();
        break;
      case K::kSimulate:
        startPhysics();
        break;
      case K::kScreenshot:
        screenshotRequested_ = true;
        break;
      case K::kExport:
        exportRequested_ = true;
        break;
      case K::kQuit:
        quit_ = true;
        break;
    }
  } catch (const std::exception& e) {
    // Bad input from the UI (a scene file, options) is reported, never fatal.
    ui_.addLog(LogLevel::kError, e.what());
  }
}

void Workbench::startInspection() {
  const planner::Snapshot& s = *snapshot_;
  const int id = ui_.selectedNode;
  if (id < 0 || id >= nodeStates_->size() || ui_.inspectionPending) return;
  // Which final state to solve: the best candidate whose sequence passes through the node (the
  // search's best evaluation through it, as far as the snapshot knows), else the node's own
  // state as if the sequence ended there.
  NodeInspection base;
  base.node = id;
  logic::State state = nodeStates_->state(id);
  const logic::Problem& problem = nodeStates_->problem();
  base.source = "the node's own state (as if the sequence ended here)";
  for (std::size_t k = 0; k < s.candidates.size(); ++k) {
    const search::Candidate& cand = s.candidates[k].candidate;
    const std::vector<int> path = pathTo(s, cand.node);
    if (std::find(path.begin(), path.end(), id) == path.end()) continue;
    state = cand.finalState;
    base.source = "candidate #" + std::to_string(k + 1) + "'s final state (" +
                  std::to_string(cand.actions.size()) + " actions, through this node)";
    base.actions = cand.actionTexts;
    break;
  }
  if (base.actions.empty())
    for (int n : pathTo(s, id))
      if (n > 0) base.actions.push_back(s.nodes[n].action);
  base.facts = logic::facts(problem, state);
  const std::uint64_t seed = search::evaluationSeed(s.options.seed, state.hash());
  ui_.inspectionPending = true;
  // The task holds copies: the planner may be replaced while it runs.
  inspection_ = std::async(std::launch::async, [scene = scene_, problem, state = std::move(state),
                                                seed, base = std::move(base)]() mutable {
    try {
      base.level1 = levels::inspectLevel1(scene, problem, state, seed);
      base.violations = levels::level1Violations(scene, base.level1);  // "Why infeasible"
    } catch (const std::exception& e) {
      base.error = e.what();
    }
    return std::move(base);
  });
}

void Workbench::pollInspection(bool wait) {
  if (!inspection_.valid()) return;
  if (!wait && inspection_.wait_for(std::chrono::seconds(0)) != std::future_status::ready) return;
  ui_.inspection = inspection_.get();
  ui_.inspectionPending = false;
  ui_.solverIteration = -1;
  ui_.solverScrubbed = false;
  const NodeInspection& in = *ui_.inspection;
  if (!in.error.empty()) {
    ui_.addLog(LogLevel::kError,
               "level-1 re-run of node " + std::to_string(in.node) + ": " + in.error);
  } else {
    const levels::EndSpaceResult& r = in.level1.result;
    char line[200];
    std::snprintf(line, sizeof line, "level-1 re-run of node %d: r - f = %.4g, %s, %d iterations",
                  in.node, r.score, r.feasible ? "feasible" : "infeasible", r.report.iterations);
    ui_.addLog(LogLevel::kInfo, line);
  }
}

void Workbench::finishInspection() { pollInspection(true); }

std::string Workbench::exportStem() const {
  return (std::filesystem::path(ui_.exportDir) / (scene_.name.empty() ? "scene" : scene_.name))
      .string();
}

scene::Scene Workbench::sceneWithOptions() const {
  scene::Scene s = scene_;
  const search::Options& o = snapshot_->options;
  s.planner.rollouts = o.rollouts;
  s.planner.seed = o.seed;
  s.planner.threads = o.threads;
  s.planner.maxDepth = o.maxDepth;
  // An unlimited time budget (headless runs) has no scene form: keep the scene's own.
  if (std::isfinite(o.seconds)) s.planner.seconds = o.seconds;
  return s;
}

std::vector<std::string> Workbench::exportAll(const render::Image& shot) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (!fs::is_directory(ui_.exportDir, ec))
    throw InputError("export", "the export directory '" + ui_.exportDir + "' does not exist");
  const std::string stem = exportStem();
  const planner::Snapshot& s = *snapshot_;
  std::vector<std::string> files;

  const std::string scenePath = stem + "-scene.yaml";
  const std::string yaml = scene::writeScene(sceneWithOptions(), scenePath);
  scene::parseScene(yaml, scenePath);  // what `lgp plan` will read: fail before writing
  writeFileAtomic(scenePath, yaml);
  files.push_back(scenePath);

  search::Report report;
  report.stop = s.stop;
  report.message = s.message;
  report.counters = s.counters;
  for (const planner::CandidateView& c : s.candidates) report.candidates.push_back(c.candidate);
  const std::string planPath = stem + "-plan.json";
  writeFileAtomic(planPath, io::planJson(scene_, io::PlanRun{scenePath, s.options}, report));
  files.push_back(planPath);

  const std::string treePath = stem + "-tree.json";
  writeFileAtomic(treePath, io::snapshotJson(s));
  files.push_back(treePath);

  if (!shot.empty()) {
    const std::string png = stem + "-screenshot.png";
    render::writePng(png, shot);
    files.push_back(png);
  }
  return files;
}

}  // namespace lgp::ui
