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
  std::string label;        // the action ("(pick cyl1 table)"), or the physics phase
  int first = 0, last = 0;  // frames, inclusive
  int held = -1;            // model body in the hand during it, -1 none
};

struct Clip {
  ClipSource source = ClipSource::kNone;
  int candidate = -1;         // index into Snapshot::candidates when it was made
  std::uint64_t key = 0;      // identity of what it shows (the candidate's final state and level)
  std::vector<double> times;  // seconds from the clip's start, strictly rising
  std::vector<VecX> robot;    // per frame (RobotModel layout), may be empty
  std::vector<std::vector<Pose>> bodies;       // per frame: every model body's pose
  std::vector<ClipPhase> phases;               // in time order
  std::vector<int> keyframes;                  // frames of the picks and places
  bool stepped = false;                        // hold each frame until the next (level 2)
  std::shared_ptr<const MotionRecord> record;  // levels 2 and 3: costs, violations, pairs
  int markedBody = -1;                         // physics: the body that moved most, -1 none
  std::string caption;                         // one line: "stands" / "falls: cyl3 moved 4.1 cm"
  // Added for the viewport (playback branch): per frame, the hand (the manipulation frame,
  // world) for its trail and the camera follow, empty when the source has none; the slice of
  // the record's trajectory the frame shows (-1: the start frame, the scene before the first
  // slice), for the closest pairs; the first coordinate of every unit quaternion (w, x, y, z) in
  // `robot` (Ball and Free joints), renormalized after interpolation; the bodies whose pose
  // changes during the clip (their trails), ascending.
  std::vector<Pose> hand;
  std::vector<int> slice;
  std::vector<int> quaternionBlocks;
  std::vector<int> movedBodies;

  bool empty() const { return times.empty(); }
  int numFrames() const { return static_cast<int>(times.size()); }
  double duration() const { return times.empty() ? 0.0 : times.back(); }
};

/// The first frame of `clip` that shows slice `slice` of its record (Clip::slice; the frame is the
/// slice itself when the clip has no slice map), -1 when no frame does. (explain branch)
inline int frameOfSlice(const Clip& clip, int slice) {
  if (slice < 0) return -1;
  if (clip.slice.empty()) return slice < clip.numFrames() ? slice : -1;
  for (int f = 0; f < static_cast<int>(clip.slice.size()) && f < clip.numFrames(); ++f)
    if (clip.slice[f] == slice) return f;
  return -1;
}
/// The record slice that frame `frame` shows, -1 for the start frame (or no such frame).
inline int sliceOfFrame(const Clip& clip, int frame) {
  if (frame < 0 || frame >= clip.numFrames()) return -1;
  if (clip.slice.empty()) return frame;
  return frame < static_cast<int>(clip.slice.size()) ? clip.slice[frame] : -1;
}

/// Coordinate k of the robot's configuration along a clip, per frame: its rate (q_f - q_{f-1}) /
/// (t_f - t_{f-1}) and the rate's rate (v_f - v_{f-1}) / (t_f - t_{f-1}), as level 3's
/// finite differences and rate limits read a path (the first frame: 0; a frame without a robot
/// configuration: NaN). Empty for a stepped (keyframe) clip: it has no time between frames.
struct CoordinateRates {
  std::vector<double> velocity, acceleration;
};
CoordinateRates coordinateRates(const Clip& clip, int k);

/// The pose of everything at time t of a clip (interpolated between frames unless stepped).
struct ClipSample {
  int frame = 0;          // the frame at or before t
  double fraction = 0.0;  // how far towards frame + 1 (0 when stepped or at the end)
  VecX robot;             // empty when the clip has none
  std::vector<Pose> bodies;
  int phase = -1;  // index into phases, -1 outside every phase
  Pose hand;       // the hand at t (Clip::hand interpolated; identity when it has none)
};
/// t is clamped into [0, duration()] (NaN: 0). An empty clip gives an empty sample (frame 0).
ClipSample sampleClip(const Clip& clip, double t);

/// Seconds each level-2 keyframe is held in a keyframe clip (stepped), so the animation reads.
inline constexpr double kKeyframeHoldSeconds = 0.5;

/// The clip the timeline plays for a candidate: level 3's path (candidate.motions[1], kPath),
/// else level 2's keyframes (motions[0], kKeyframes, stepped: each keyframe held
/// kKeyframeHoldSeconds), else the feasible path (candidate.trajectory, kPath); an empty clip
/// (kNone) when it has none of them. With `model` the clip starts with a frame of the scene's
/// initial configuration (home robot, initial poses) at t = 0 and knows the robot's quaternion
/// coordinates; without it the first slice is frame 0. Phases carry the actions and held bodies;
/// keyframes are the frames of the picks and places. `candidateIndex` is stored in the clip.
/// With `keyframes`, level 2's keyframes come first (the stepped view of a candidate whose
/// level 3 exists; the path when it has no keyframes).
Clip pathClip(const planner::CandidateView& view, int candidateIndex,
              const planner::SceneModel* model = nullptr, bool keyframes = false);

/// The robot's configuration in a candidate's end configuration: the last keyframe of its
/// level-3 record, else of its level-2 record, else the last slice of its trajectory; empty
/// (home) when it has none.
VecX endRobot(const planner::CandidateView& view);

/// Navigation on a clip (the timeline's buttons and shortcuts), times in seconds. stepFrame: the
/// time of the frame `delta` frames from the one at t (clamped to the clip). jumpKeyframe: the
/// time of the first keyframe after t (direction > 0) or the last one before it (< 0), t itself
/// when there is none in that direction. Both return 0 for an empty clip.
double stepFrame(const Clip& clip, double t, int delta);
double jumpKeyframe(const Clip& clip, double t, int direction);

/// The physics replay of a candidate's end configuration (clip_physics.cpp): one frame per
/// trajectory sample of `report` (times, every body's pose), the robot held at `robot` in every
/// frame (the candidate's last keyframe configuration; empty: no robot frames, drawn at home),
/// one phase "physics: stands" / "physics: falls" over all frames, markedBody = the body that
/// moved most (Report::worstBody), caption "stands" / "falls: cyl3 moved 4.1 cm". `candidate`
/// is the Snapshot::candidates index it was made for. An invalid-input report gives an empty
/// clip whose caption is the report's message.
Clip physicsClip(const physics::Report& report, const VecX& robot, int candidate);

}  // namespace lgp::ui
