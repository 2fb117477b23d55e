// The physics replay (Command::kSimulate): the physics verifier simulates the configuration on
// display (ui.display: a candidate's end configuration, a node's level-1 one) under gravity on
// std::async, with copies of the scene and the poses (the planner may be replaced meanwhile), on
// demand only, so the search is not slowed. The finished report becomes ui.physicsClip, which the
// timeline plays with the body that moved most highlighted. A new selection drops it, and the
// explain list's selected row.
#include <chrono>
#include <cstdio>
#include <future>

#include "lgp/physics/body.hpp"
#include "lgp/physics/simulate.hpp"
#include "lgp/ui/workbench.hpp"

namespace lgp::ui {

void Workbench::startPhysics() {
  const planner::Snapshot& s = *snapshot_;
  const Display& d = ui_.display;
  if (ui_.physicsPending || d.source == DisplaySource::kScene) return;
  // What is on display: a candidate (the robot where its plan left it: the last keyframe of
  // level 3 or 2, else home), or a node's level-1 end configuration (the robot at home).
  physicsFor_.candidate = d.source == DisplaySource::kCandidate ? d.candidate : -1;
  physicsFor_.hash = displayKey();
  physicsFor_.label = d.label;
  physicsFor_.robot = shownRobot();
  if (physicsFor_.robot.size() != s.model->robot.coordinates()) physicsFor_.robot = VecX();
  ui_.physicsPending = true;
  ui_.physicsClip.reset();
  ui_.playback.showPhysics = false;
  physics_ = std::async(std::launch::async, [scene = scene_, poses = shownPoses()]() {
    try {
      return physics::simulate(physics::bodiesFromScene(scene, poses));
    } catch (const std::exception& e) {
      // bodiesFromScene loads cup meshes; a missing one is a report, not a crash.
      physics::Report r;
      r.verdict = physics::Verdict::kInvalidInput;
      r.message = e.what();
      return r;
    }
  });
}

void Workbench::pollPhysics(bool wait) {
  if (!physics_.valid()) return;
  if (!wait && physics_.wait_for(std::chrono::seconds(0)) != std::future_status::ready) return;
  const physics::Report report = physics_.get();
  ui_.physicsPending = false;
  // The display may have moved on while it ran (updateDisplay runs before the panels).
  const bool current = displayKey() == physicsFor_.hash;
  const std::string line = "physics replay of " + physicsFor_.label + ": " + report.message;
  ui_.addLog(report.verdict == physics::Verdict::kStands ? LogLevel::kInfo : LogLevel::kWarning,
             line);
  if (!current) return;  // the user moved on while it ran
  auto clip = std::make_shared<Clip>(physicsClip(report, physicsFor_.robot, physicsFor_.candidate));
  clip->key = physicsFor_.hash;
  Playback& p = ui_.playback;
  if (!clip->empty()) {
    p.showPhysics = true;
    p.time = 0;
    p.playing = true;
    p.violation = -1;
    p.highlightBodies.clear();
    p.highlightLinks.clear();
    // Only a body that fell is flagged: in a tower that stands the "worst" one barely moved.
    if (clip->markedBody >= 0 && !report.stands()) p.highlightBodies.push_back(clip->markedBody);
  }
  ui_.physicsClip = std::move(clip);
}

void Workbench::finishPhysics() { pollPhysics(true); }

void Workbench::followSelection() {
  const std::uint64_t hash = displayKey();
  const std::uint64_t key =
      hash * 0x9E3779B97F4A7C15ull ^ static_cast<std::uint64_t>(ui_.selectedNode + 1);
  Playback& p = ui_.playback;
  if (ui_.physicsClip && ui_.physicsClip->key != hash) {
    ui_.physicsClip.reset();
    p.showPhysics = false;
  }
  if (key != selectionKey_) {
    // The explain rows belong to the old selection.
    p.violation = -1;
    p.highlightBodies.clear();
    p.highlightLinks.clear();
    selectionKey_ = key;
  }
  // The fallen body stays highlighted only while its replay is what plays.
  if (!p.showPhysics && p.violation < 0 && !p.highlightBodies.empty()) p.highlightBodies.clear();
  if (p.violation < 0) p.highlightLinks.clear();
}

}  // namespace lgp::ui
