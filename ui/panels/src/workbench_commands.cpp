// The workbench's commands: planner control, loading and generating problems, level-1 re-runs
// and the exports (the physics replay: workbench_physics.cpp).
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <future>
#include <iterator>
#include <map>
#include <stdexcept>
#include <utility>

#include "lgp/core/error.hpp"
#include "lgp/core/file.hpp"
#include "lgp/io/plan_json.hpp"
#include "lgp/logic/problem.hpp"
#include "lgp/scene/generator.hpp"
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
  candidateLevels_.clear();
  snapshot_.reset();
  lastVersion_ = ~0ull;
  lastState_ = planner::RunState::kIdle;
  ui_.candidateChosen = false;
  ui_.selectedNode = ui_.selectedCandidate = ui_.ghostCandidate = ui_.selectedBody = -1;
  ui_.inspection.reset();
  ui_.inspectionPending = false;
  ui_.nodeInfo.reset();
  ui_.lastPath.clear();
  ui_.cameraFrameRequested = ui_.treeFitRequested = true;
  ui_.generation = newGeneration();
  ui_.objective = scene_.objective.type;
  ui_.sceneHasCup = !scene_.objectsOfKind(scene::ObjectKind::kCup).empty();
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
        ui_.generation = newGeneration();
        ui_.selectedNode = ui_.selectedCandidate = ui_.ghostCandidate = -1;
        ui_.inspection.reset();
        ui_.nodeInfo.reset();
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
        if (ui_.scenePath.empty())
          throw InputError("load", "no scene file given: type a path or Browse for one");
        scene::Scene s = scene::loadScene(ui_.scenePath);
        options_.search = planner::searchOptionsFromScene(s);
        applyRunBudget(options_.search);
        ui_.options = options_.search;
        replacePlanner(std::move(s), ui_.scenePath);
        ui_.problemError.clear();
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
        ui_.scenePath.clear();  // the field says the generated problem is not saved
        ui_.problemError.clear();
        break;
      }
      case K::kRerunLevel1:
        startInspection();
        break;
      case K::kSimulate:
        startPhysics();
        break;
      case K::kRefine: {
        const planner::Snapshot& s = *snapshot_;
        if (c.count < 0 || c.count >= static_cast<int>(s.candidates.size())) break;
        const search::Candidate& cand = s.candidates[c.count].candidate;
        if (!cand.levels.level1.feasible()) {
          ui_.addLog(LogLevel::kWarning, "candidate #" + std::to_string(c.count + 1) +
                                             " is infeasible at level 1: nothing to refine");
          break;
        }
        planner_->refineCandidate(cand.stateHash);
        ui_.addLog(LogLevel::kInfo,
                   "refining candidate #" + std::to_string(c.count + 1) + " (levels 2 and 3)");
        break;
      }
      case K::kScreenshot:
        screenshotRequested_ = true;
        break;
      case K::kSaveSession: {
        try {
          const std::string file = saveSession(sessionFileName());
          ui_.addLog(LogLevel::kInfo, "session saved: " + file);
          ui_.exportError.clear();
        } catch (const std::exception& e) {
          ui_.exportError = std::string("Save session failed: ") + e.what();
          throw;
        }
        break;
      }
      case K::kOpenSession:
        openSession(ui_.sessionPath);
        break;
      case K::kExport:
        exportRequested_ = true;
        break;
      case K::kQuit:
        quit_ = true;
        break;
    }
  } catch (const std::exception& e) {
    // Bad input from the UI (a scene file, options) is reported, never fatal: in the log, and
    // beside the field it came from.
    ui_.addLog(LogLevel::kError, e.what());
    if (c.kind == K::kLoadScene || c.kind == K::kGenerate || c.kind == K::kOpenSession)
      ui_.problemError = e.what();
  }
}

void Workbench::updateNodeInfo() {
  const planner::Snapshot& s = *snapshot_;
  const int id = ui_.selectedNode;
  if (id < 0 || id >= static_cast<int>(s.nodes.size())) {
    ui_.nodeInfo.reset();
    return;
  }
  const int evaluation = s.nodes[id].bestEvaluation;
  if (ui_.nodeInfo && ui_.nodeInfo->generation == ui_.generation &&
      ui_.nodeInfo->answer.node == id && ui_.nodeInfo->answer.evaluation == evaluation)
    return;
  SelectedNodeInfo info;
  info.generation = ui_.generation;
  info.answer = planner_->inspect(s, id);
  info.facts = logic::facts(planner_->problem(), info.answer.nodeState);
  ui_.nodeInfo = std::move(info);
}

void Workbench::startInspection() {
  const int id = ui_.selectedNode;
  if (id < 0 || ui_.inspectionPending) return;
  // The planner says which final state explains the node's value (its best evaluation, through
  // the node: its own state, a rollout beyond it or a descendant's) and the seed the search
  // solved it with, so the re-run reproduces the numbers the node shows.
  NodeInspection base;
  base.node = id;
  base.evaluation = planner_->inspect(*snapshot_, id);
  base.source = bestEvaluationText(base.evaluation);
  if (!base.evaluation.evaluated) {
    ui_.addLog(LogLevel::kWarning, "level-1 re-run of node " + std::to_string(id) +
                                       ": nothing to re-run: " + base.evaluation.reason);
    return;
  }
  const logic::Problem& problem = planner_->problem();
  base.facts = logic::facts(problem, base.evaluation.finalState);
  logic::State state = base.evaluation.finalState;
  const std::uint64_t seed = base.evaluation.seed;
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
    std::snprintf(line, sizeof line,
                  "level-1 re-run of node %d: r - f = %.4g, %s, %d iterations (%d actions%s)",
                  in.node, r.score, r.feasible ? "feasible" : "infeasible", r.report.iterations,
                  static_cast<int>(in.evaluation.actions.size()),
                  in.evaluation.fromCache ? ", from the cache" : "");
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
  planner::storeInScene(snapshot_->options, s.planner);
  return s;
}

std::string reproduceCommand(const search::Options& o, const std::string& scenePath) {
  // The scene carries rollouts, seed, threads, max depth and seconds; the rest are flags.
  const search::Options defaults;
  std::string cmd = "lgp plan " + scenePath;
  if (o.mode != defaults.mode) cmd += std::string(" --mode ") + search::modeName(o.mode);
  if (o.mode != search::Mode::kRandom && o.exploration != defaults.exploration) {
    char b[48];
    std::snprintf(b, sizeof b, " --exploration %.17g", o.exploration);
    cmd += b;
  }
  if (o.topK != defaults.topK) cmd += " --top " + std::to_string(o.topK);
  if (!o.boundStop) cmd += " --no-bound-stop";
  return cmd;
}

void Workbench::ensureExportDir() const {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::path dir(ui_.exportDir.empty() ? "." : ui_.exportDir);
  if (fs::is_directory(dir, ec)) return;
  if (fs::exists(dir, ec))
    throw InputError("export", "'" + dir.string() + "' exists and is not a directory");
  // One level is made (as --frames does); a missing parent is more likely a typo.
  const fs::path parent = dir.has_parent_path() ? dir.parent_path() : fs::path(".");
  if (!fs::is_directory(parent, ec))
    throw InputError("export", "the directory '" + parent.string() + "' of the export directory '" +
                                   dir.string() + "' does not exist");
  if (!fs::create_directory(dir, ec) && !fs::is_directory(dir))
    throw InputError("export",
                     "cannot create the export directory '" + dir.string() + "': " + ec.message());
}

search::Report Workbench::reportOf(const planner::Snapshot& s) {
  search::Report report;
  report.stop = s.stop;
  report.message = s.message;
  report.counters = s.counters;
  for (const planner::CandidateView& c : s.candidates) report.candidates.push_back(c.candidate);
  return report;
}

std::shared_ptr<const planner::Snapshot> Workbench::wholeSnapshot() {
  // A running search's snapshot has only the first snapshotNodes: the search pauses for one
  // whole snapshot and goes on.
  std::shared_ptr<const planner::Snapshot> whole = snapshot_;
  if (whole->state == planner::RunState::kRunning &&
      whole->totalNodes > static_cast<int>(whole->nodes.size())) {
    planner_->pause();
    whole = planner_->waitFor(
        [](const planner::Snapshot& x) { return x.state != planner::RunState::kRunning; }, 60);
    if (whole->state == planner::RunState::kPaused) planner_->start();
  }
  return whole;
}

std::vector<std::string> Workbench::exportAll(const render::Image& shot) {
  namespace fs = std::filesystem;
  std::error_code ec;
  ensureExportDir();
  const std::string stem = exportStem();
  // The export holds every node (wholeSnapshot). Everything below (the scene's iterations, the
  // plan, the tree) is of that one snapshot.
  const std::shared_ptr<const planner::Snapshot> whole = wholeSnapshot();
  const planner::Snapshot& s = *whole;
  std::vector<std::string> files;

  const std::string scenePath = stem + "-scene.yaml";
  scene::Scene exported = sceneWithOptions();
  // The iterations the search ran, not the window's budget (a billion): `lgp plan` reruns the
  // same search (one thread: the same tree and plan; the search is deterministic).
  if (s.counters.iterations > 0) exported.planner.rollouts = s.counters.iterations;
  if (ui_.exportSelfContained) {
    // The domain and every mesh copied beside the scene (NAME-FILE), the scene pointing at the
    // copies: the directory can be moved or sent as a whole. Each source is copied once; two
    // sources of one file name get a number.
    std::map<std::string, std::string> copies;  // source -> copy
    auto beside = [&](std::string& file) {
      if (file.empty()) return;
      if (auto it = copies.find(file); it != copies.end()) {
        file = it->second;
        return;
      }
      std::string name = fs::path(file).filename().string();
      std::string copy = stem + "-" + name;
      for (int k = 2; std::any_of(
               copies.begin(), copies.end(),
               [&](const auto& c) { return c.second == fs::path(copy).filename().string(); });
           ++k)
        copy = stem + "-" + std::to_string(k) + "-" + name;
      std::ifstream in(file, std::ios::binary);
      if (!in) throw InputError("export", "cannot read '" + file + "' to copy it beside the scene");
      writeFileAtomic(copy, std::string(std::istreambuf_iterator<char>(in), {}));
      files.push_back(copy);
      // The scene names its copies relative to itself (scene paths resolve against the scene's
      // directory): the copy's file name, wherever the export directory is.
      const std::string besideScene = fs::path(copy).filename().string();
      copies[file] = besideScene;
      file = besideScene;
    };
    beside(exported.domain);
    for (scene::Object& o : exported.objects) beside(o.mesh);
    for (scene::RobotLink& l : exported.robot)
      for (scene::LinkShape& sh : l.shapes) beside(sh.mesh);
  }
  const std::string yaml = scene::writeScene(exported, scenePath);
  try {
    scene::parseScene(yaml, scenePath);  // what `lgp plan` will read: fail before writing
  } catch (...) {
    for (const std::string& f : files) fs::remove(f, ec);  // no copy left without its scene
    throw;
  }
  writeFileAtomic(scenePath, yaml);
  files.insert(files.begin(), scenePath);
  ui_.exportedCommand = reproduceCommand(s.options, scenePath);

  const search::Report report = reportOf(s);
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
