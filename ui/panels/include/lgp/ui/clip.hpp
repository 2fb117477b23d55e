#pragma once
// What the timeline plays (issue 12): a sequence of frames of the robot and the bodies, with the
// phases of the plan, made from a candidate's level-3 path, its level-2 keyframes (a stepped
// animation: each keyframe is held), or the physics verifier's simulation of its end
// configuration. A Clip is a plain value built once when its source arrives; the viewport, the
// timeline, the plots and the headless frame writer all read it.

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "lgp/core/motion_record.hpp"
#include "lgp/core/pose.hpp"
#include "lgp/core/types.hpp"
#include "lgp/planner/snapshot.hpp"

namespace lgp::physics {
struct Report;
}

namespace lgp::ui {

enum class ClipSource {
  kNone,       // nothing to play (no candidate, or no level 2/3 result yet)
  kPath,       // level 3: the full path, one frame per slice
  kKeyframes,  // level 2: one frame per keyframe, each held (stepped)
  kPhysics,    // the verifier's simulation of the end configuration
};
/// "none", "path (level 3)", "keyframes (level 2)", "physics replay".
const char* clipSourceName(ClipSource s);

/// A stretch of frames labelled with its action (a band on the timeline).
struct ClipPhase {
  std::string label;  // the action ("(pick cyl1 table)"), or the physics phase
  int first = 0, last = 0;  // frames, inclusive
  int held = -1;            // model body in the hand during it, -1 none
};

struct Clip {
  ClipSource source = ClipSource::kNone;
  int candidate = -1;      // index into Snapshot::candidates when it was made
  std::uint64_t key = 0;   // identity of what it shows (the candidate's final state and level)
  std::vector<double> times;                // seconds from the clip's start, strictly rising
  std::vector<VecX> robot;                  // per frame (RobotModel layout), may be empty
  std::vector<std::vector<Pose>> bodies;    // per frame: every model body's pose
  std::vector<ClipPhase> phases;            // in time order
  std::vector<int> keyframes;               // frames of the picks and places
  bool stepped = false;                     // hold each frame until the next (level 2)
  std::shared_ptr<const MotionRecord> record;  // levels 2 and 3: costs, violations, pairs
  int markedBody = -1;                      // physics: the body that moved most, -1 none
  std::string caption;                      // one line: "stands" / "falls: cyl3 moved 4.1 cm"

  bool empty() const { return times.empty(); }
  int numFrames() const { return static_cast<int>(times.size()); }
  double duration() const { return times.empty() ? 0.0 : times.back(); }
};

/// The pose of everything at time t of a clip (interpolated between frames unless stepped).
struct ClipSample {
  int frame = 0;           // the frame at or before t
  double fraction = 0.0;   // how far towards frame + 1 (0 when stepped or at the end)
  VecX robot;              // empty when the clip has none
  std::vector<Pose> bodies;
  int phase = -1;          // index into phases, -1 outside every phase
};
ClipSample sampleClip(const Clip& clip, double t);

/// The physics replay of a candidate's end configuration (clip_physics.cpp): one frame per
/// trajectory sample of `report` (times, every body's pose), the robot held at `robot` in every
/// frame (the candidate's last keyframe configuration; empty: no robot frames, drawn at home),
/// one phase "physics: stands" / "physics: falls" over all frames, markedBody = the body that
/// moved most (Report::worstBody), caption "stands" / "falls: cyl3 moved 4.1 cm". `candidate`
/// is the Snapshot::candidates index it was made for. An invalid-input report gives an empty
/// clip whose caption is the report's message.
Clip physicsClip(const physics::Report& report, const VecX& robot, int candidate);

}  // namespace lgp::ui
