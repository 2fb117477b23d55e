// Sessions (io::Session, docs/workbench.md "Sessions"): Save writes what the search was and
// what the workbench showed; Open loads the scene, runs the search again for the recorded
// iterations (deterministic: the same tree), refines the candidates that were refined, restores
// the view and compares the result with the one recorded.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>

#include "lgp/core/error.hpp"
#include "lgp/core/file.hpp"
#include "lgp/io/plan_json.hpp"
#include "lgp/planner/evaluators.hpp"
#include "lgp/ui/workbench.hpp"

namespace lgp::ui {

std::string Workbench::sessionFileName() const { return exportStem() + "-session.json"; }

std::string Workbench::saveSession(const std::string& path) {
  if (path == sessionFileName()) ensureExportDir();
  checkOutputFile(path, "session");
  const std::shared_ptr<const planner::Snapshot> whole = wholeSnapshot();
  const planner::Snapshot& s = *whole;
  io::Session out;
  out.scenePath = scenePath_;
  scene::Scene scene = sceneWithOptions();
  if (s.counters.iterations > 0) scene.planner.rollouts = s.counters.iterations;
  out.sceneYaml = scene::writeScene(scene);  // paths absolute, as loadScene stored them
  out.mode = s.options.mode;
  out.exploration = s.options.exploration;
  out.topK = s.options.topK;
  out.boundStop = s.options.boundStop;
  out.levels = options_.refine.levels;
  out.iterations = s.counters.iterations;
  out.nodes = s.totalNodes;
  for (const planner::CandidateView& v : s.candidates) {
    const search::Candidate& c = v.candidate;
    // Every candidate with a level 2 (asked for or among the best) is refined again.
    if (c.levels.level2.status != search::LevelStatus::kNotRequested)
      out.refined.push_back(c.stateHash);
    out.candidates.push_back({c.stateHash, c.levels.level1.score, c.levels.level1.feasible(),
                              search::levelStatusName(c.levels.level2.status),
                              search::levelStatusName(c.levels.level3.status)});
  }
  io::SessionView& v = out.view;
  const int n = static_cast<int>(s.candidates.size());
  auto hashOf = [&](int k) -> std::optional<std::uint64_t> {
    if (k < 0 || k >= n) return std::nullopt;
    return s.candidates[k].candidate.stateHash;
  };
  if (ui_.candidateChosen) v.candidate = hashOf(ui_.selectedCandidate);
  v.ghost = hashOf(ui_.ghostCandidate);
  v.node = ui_.selectedNode;
  const Playback& p = ui_.playback;
  v.clip = p.showKeyframes ? "keyframes" : "path";
  v.time = std::isfinite(p.time) ? std::max(0.0, p.time) : 0.0;
  v.speed = std::clamp(p.speed, 0.1f, 4.f);
  v.loop = p.loop;
  v.robot = p.showRobot;
  v.trails = p.trails;
  v.follow = p.follow;
  v.pairs = p.markers;
  v.treeAsList = ui_.treeAsList;
  v.camera = true;
  for (int k = 0; k < 3; ++k) v.target[k] = ui_.camera.target[k];
  v.distance = ui_.camera.distance;
  v.azimuth = ui_.camera.azimuth;
  v.elevation = ui_.camera.elevation;

  const search::Report report = reportOf(s);
  const std::string plan =
      io::planJson(scene_, io::PlanRun{scenePath_, s.options, options_.refine.levels}, report);
  writeFileAtomic(path, io::sessionJson(out, plan, io::snapshotJson(s)));
  return path;
}

void Workbench::openSession(const std::string& path) {
  if (path.empty()) throw InputError("session", "no session file given: Browse for one");
  io::Session session = io::readSession(path);
  scene::Scene scene = scene::parseScene(session.sceneYaml, path);
  // The search as it ran: one that is not stopped by time, exactly its iterations, then levels
  // 2 and 3 (during the search they would depend on how fast the refinement thread is).
  planner::Options o = options_;
  o.search = planner::searchOptionsFromScene(scene);
  o.search.mode = session.mode;
  o.search.exploration = session.exploration;
  o.search.topK = session.topK;
  o.search.boundStop = session.boundStop;
  o.search.rollouts = std::max(1, session.iterations);
  o.search.seconds = std::numeric_limits<double>::infinity();
  o.refine.levels = 1;
  std::string why;
  if (!o.IsValid(&why)) throw InputError(path, 0, 0, "scene", why);
  options_ = o;
  ui_.options = o.search;
  const std::string scenePath = session.scenePath;
  replacePlanner(std::move(scene), scenePath);
  ui_.scenePath = scenePath;
  ui_.problemError.clear();
  replay_ = Replay{std::move(session), path, false};
  if (replay_->session.iterations > 0) planner_->start();
  ui_.sessionStatus =
      "replaying the session's " + std::to_string(replay_->session.iterations) + " iterations";
  ui_.addLog(LogLevel::kInfo, "opening session " + path + ": " + ui_.sessionStatus);
}

void Workbench::advanceReplay() {
  if (!replay_) return;
  const planner::Snapshot& s = *snapshot_;
  const io::Session& session = replay_->session;
  if (!replay_->refining) {
    if (session.iterations > 0 && s.state != planner::RunState::kFinished &&
        s.state != planner::RunState::kFailed)
      return;
    // Levels 2 and 3 as the session had them: the best refine.top and those asked for.
    planner::Options o = options_;
    o.refine.levels = session.levels;
    planner_->setOptions(o);
    options_ = o;
    for (std::uint64_t h : session.refined) planner_->refineCandidate(h);
    replay_->refining = true;
    ui_.sessionStatus = "refining the session's candidates";
    return;
  }
  const bool asked = std::all_of(session.refined.begin(), session.refined.end(), [&](auto h) {
    for (const planner::CandidateView& v : s.candidates)
      if (v.candidate.stateHash == h)
        return v.candidate.levels.level2.status != search::LevelStatus::kNotRequested &&
               v.candidate.levels.level2.status != search::LevelStatus::kPending;
    return true;  // not a candidate of the replay: the comparison below says so
  });
  if (s.levels != session.levels || s.refining > 0 || !asked) return;

  // The view.
  const io::SessionView& v = session.view;
  auto indexOf = [&](const std::optional<std::uint64_t>& h) {
    if (!h) return -1;
    for (int i = 0; i < static_cast<int>(s.candidates.size()); ++i)
      if (s.candidates[i].candidate.stateHash == *h) return i;
    return -1;
  };
  ui_.selectedCandidate = indexOf(v.candidate);
  ui_.candidateChosen = ui_.selectedCandidate >= 0;
  if (!ui_.candidateChosen && !s.candidates.empty()) ui_.selectedCandidate = 0;
  ui_.ghostCandidate = indexOf(v.ghost);
  ui_.selectedNode = v.node >= 0 && v.node < static_cast<int>(s.nodes.size()) ? v.node : -1;
  Playback& p = ui_.playback;
  p.showKeyframes = v.clip == "keyframes";
  p.showPhysics = false;
  p.playing = false;
  p.speed = v.speed;
  p.loop = v.loop;
  p.showRobot = v.robot;
  p.trails = v.trails;
  p.follow = v.follow;
  p.markers = v.pairs;
  ui_.treeAsList = v.treeAsList;
  if (v.camera) {
    ui_.camera.target =
        Eigen::Vector3f(static_cast<float>(v.target[0]), static_cast<float>(v.target[1]),
                        static_cast<float>(v.target[2]));
    ui_.camera.distance = static_cast<float>(v.distance);
    ui_.camera.azimuth = static_cast<float>(v.azimuth);
    ui_.camera.elevation = static_cast<float>(v.elevation);
    ui_.cameraFrameRequested = false;
  }
  updateClip();  // the selected candidate's clip, so the time lands inside it
  p.time = ui_.clip ? std::min(v.time, ui_.clip->duration()) : 0.0;

  // The comparison with what was saved.
  std::vector<std::string> differences;
  if (s.counters.iterations != session.iterations)
    differences.push_back(std::to_string(s.counters.iterations) + " iterations (saved " +
                          std::to_string(session.iterations) + ")");
  if (s.totalNodes != session.nodes)
    differences.push_back(std::to_string(s.totalNodes) + " nodes (saved " +
                          std::to_string(session.nodes) + ")");
  const std::size_t count = std::max(s.candidates.size(), session.candidates.size());
  for (std::size_t i = 0; i < count && differences.size() < 6; ++i) {
    const std::string name = "candidate #" + std::to_string(i + 1);
    if (i >= s.candidates.size() || i >= session.candidates.size()) {
      differences.push_back(name + (i >= s.candidates.size() ? " missing" : " is new"));
      continue;
    }
    const search::Candidate& c = s.candidates[i].candidate;
    const io::SessionCandidate& was = session.candidates[i];
    if (c.stateHash != was.stateHash)
      differences.push_back(name + " is another final state");
    else if (std::string(search::levelStatusName(c.levels.level2.status)) != was.level2 ||
             std::string(search::levelStatusName(c.levels.level3.status)) != was.level3)
      differences.push_back(name + ": levels 2 / 3 " +
                            search::levelStatusName(c.levels.level2.status) + " / " +
                            search::levelStatusName(c.levels.level3.status) + " (saved " +
                            was.level2 + " / " + was.level3 + ")");
  }
  // Further searching goes on with the window's budgets.
  planner::Options o = options_;
  applyRunBudget(o.search);
  if (config_.runIterations > 0 || config_.runSeconds > 0) {
    planner_->setOptions(o);
    options_ = o;
    ui_.options = o.search;
  }
  if (differences.empty()) {
    ui_.addLog(LogLevel::kInfo, "session " + replay_->path + " restored: the same " +
                                    std::to_string(s.counters.iterations) + " iterations, " +
                                    std::to_string(s.totalNodes) + " nodes and " +
                                    std::to_string(s.candidates.size()) + " candidates as saved");
    ui_.sessionStatus.clear();
  } else {
    std::string line = "session " + replay_->path + " replayed with differences: ";
    for (std::size_t i = 0; i < differences.size(); ++i) line += (i ? "; " : "") + differences[i];
    ui_.addLog(LogLevel::kWarning, line);
    ui_.sessionStatus = "replayed with differences (see the log)";
  }
  replay_.reset();
}

void Workbench::finishSession() {
  while (replay_) {
    planner_->waitFor(
        [this](const planner::Snapshot& x) {
          if (!replay_->refining)
            return x.state == planner::RunState::kFinished ||
                   x.state == planner::RunState::kFailed || replay_->session.iterations == 0;
          return x.levels == replay_->session.levels && x.refining == 0;
        },
        600);
    takeSnapshot();
    advanceReplay();
  }
}

}  // namespace lgp::ui
