// Clips (clip.hpp): built once from a candidate's level-3 path, level-2 keyframes or feasible
// trajectory, sampled every frame the timeline plays.
#include "lgp/ui/clip.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace lgp::ui {
namespace {

// Within this of a frame's time, t is at that frame (navigation), seconds.
constexpr double kTimeEps = 1e-9;
// A body whose centre moves less than this over the clip has no trail, metres.
constexpr double kMovedTolerance = 1e-4;

std::uint64_t mix(std::uint64_t h, std::uint64_t v) { return (h ^ v) * 1099511628211ull; }

std::vector<int> quaternionBlocksOf(const kin::Model& m) {
  std::vector<int> out;
  for (const kin::Frame& f : m.frames()) {
    if (f.joint.type == kin::JointType::kBall) out.push_back(f.joint.qIndex);
    if (f.joint.type == kin::JointType::kFree) out.push_back(f.joint.qIndex + 3);
  }
  std::sort(out.begin(), out.end());
  return out;
}

// Between two equal poses exactly that pose: a body at rest must not change in the last bit
// from frame to frame (the renderer keeps what does not move by comparing poses).
Pose interpolate(const Pose& a, const Pose& b, double u) {
  if (a.pos == b.pos && a.rot.coeffs() == b.rot.coeffs()) return a;
  return Pose(a.pos + u * (b.pos - a.pos), a.rot.slerp(u, b.rot).normalized());
}

// The frames of `traj` as a clip of `source`: with a model, a start frame of the scene's initial
// configuration first; a keyframe clip holds each slice kKeyframeHoldSeconds and repeats the last
// one at its end, so the last keyframe is held too.
Clip clipOf(const Trajectory& traj, std::vector<int> keyframeSlices, ClipSource source,
            const planner::SceneModel* model) {
  Clip c;
  const int n = traj.numSlices();
  if (n == 0) return c;
  c.source = source;
  c.stepped = source == ClipSource::kKeyframes;
  const TrajectorySlice& first = traj.slices.front();
  const bool start = model && model->size() == static_cast<int>(first.bodies.size());
  const int off = start ? 1 : 0;
  const bool homeFits = start && model->robot.coordinates() == first.robot.size();

  if (start) {
    c.times.push_back(0.0);
    c.robot.push_back(homeFits ? model->robot.home : first.robot);
    c.bodies.push_back(model->initialPoses);
    c.hand.push_back(first.manipulationFrame);
    c.slice.push_back(-1);
  }
  // Path times are the slices' own unless they do not rise from the start: then dt apart.
  bool rising = first.time > 0.0;
  for (int i = 1; i < n && rising; ++i) rising = traj.slices[i].time > traj.slices[i - 1].time;
  const double dt = traj.dt > 0 ? traj.dt : 0.1;
  for (int i = 0; i < n; ++i) {
    const TrajectorySlice& s = traj.slices[i];
    const double t = c.stepped ? (i + off) * kKeyframeHoldSeconds : rising ? s.time : (i + 1) * dt;
    c.times.push_back(t);
    c.robot.push_back(s.robot);
    c.bodies.push_back(s.bodies);
    c.hand.push_back(s.manipulationFrame);
    c.slice.push_back(i);
  }
  if (c.stepped) {
    c.times.push_back((n + off) * kKeyframeHoldSeconds);
    c.robot.push_back(c.robot.back());
    c.bodies.push_back(c.bodies.back());
    c.hand.push_back(c.hand.back());
    c.slice.push_back(n - 1);
  }
  const int frames = c.numFrames();

  for (const TrajectoryPhase& p : traj.phases) {
    ClipPhase cp;
    cp.label = p.action;
    cp.first = std::clamp(p.firstSlice + off, 0, frames - 1);
    cp.last = std::clamp(p.lastSlice + off, cp.first, frames - 1);
    cp.held = p.heldBody;
    c.phases.push_back(std::move(cp));
  }
  // The first phase starts with the clip (the reach begins at the start frame), the last one
  // lasts to its end (the held last keyframe).
  if (!c.phases.empty()) {
    c.phases.front().first = 0;
    c.phases.back().last = frames - 1;
  }
  if (keyframeSlices.empty())
    for (const TrajectoryPhase& p : traj.phases) keyframeSlices.push_back(p.lastSlice);
  for (int k : keyframeSlices)
    if (k >= 0 && k < n) c.keyframes.push_back(k + off);

  if (homeFits && model->robot.kinematics)
    c.quaternionBlocks = quaternionBlocksOf(*model->robot.kinematics);
  const std::vector<Pose>& b0 = c.bodies.front();
  for (int b = 0; b < static_cast<int>(b0.size()); ++b) {
    for (const std::vector<Pose>& frame : c.bodies) {
      if (b < static_cast<int>(frame.size()) &&
          (frame[b].pos - b0[b].pos).norm() > kMovedTolerance) {
        c.movedBodies.push_back(b);
        break;
      }
    }
  }
  return c;
}

VecX lastKeyframeRobot(const Trajectory& traj, const std::vector<int>& keyframes) {
  const int n = traj.numSlices();
  if (n == 0) return VecX();
  int k = n - 1;
  if (!keyframes.empty())
    k = keyframes.back();
  else if (!traj.phases.empty())
    k = traj.phases.back().lastSlice;
  return traj.slices[std::clamp(k, 0, n - 1)].robot;
}

}  // namespace

const char* clipSourceName(ClipSource s) {
  switch (s) {
    case ClipSource::kNone:
      return "none";
    case ClipSource::kPath:
      return "path (level 3)";
    case ClipSource::kKeyframes:
      return "keyframes (level 2)";
    case ClipSource::kPhysics:
      return "physics replay";
  }
  return "?";
}

ClipSample sampleClip(const Clip& clip, double t) {
  ClipSample s;
  const int n = clip.numFrames();
  if (n == 0) return s;
  if (!(t >= 0.0)) t = 0.0;  // NaN as well
  t = std::min(t, clip.duration());
  const auto next = std::upper_bound(clip.times.begin(), clip.times.end(), t);
  const int f = std::clamp(static_cast<int>(next - clip.times.begin()) - 1, 0, n - 1);
  s.frame = f;
  const bool hold = clip.stepped || f == n - 1;
  const double span = hold ? 0.0 : clip.times[f + 1] - clip.times[f];
  const double u = span > 0 ? std::clamp((t - clip.times[f]) / span, 0.0, 1.0) : 0.0;
  s.fraction = u;
  const int g = hold ? f : f + 1;

  if (f < static_cast<int>(clip.bodies.size())) {
    const std::vector<Pose>& a = clip.bodies[f];
    const std::vector<Pose>& b = g < static_cast<int>(clip.bodies.size()) ? clip.bodies[g] : a;
    s.bodies = a;
    if (u > 0 && b.size() == a.size())
      for (size_t i = 0; i < a.size(); ++i) s.bodies[i] = interpolate(a[i], b[i], u);
  }
  if (f < static_cast<int>(clip.robot.size())) {
    const VecX& a = clip.robot[f];
    const VecX& b = g < static_cast<int>(clip.robot.size()) ? clip.robot[g] : a;
    s.robot = a;
    if (u > 0 && b.size() == a.size()) {
      s.robot = a + u * (b - a);
      // A quaternion block interpolated linearly leaves the unit sphere: back onto it, taking
      // the shorter way round (q and -q are the same rotation).
      for (int k : clip.quaternionBlocks) {
        if (k < 0 || k + 4 > a.size()) continue;
        const Vec4 qa = a.segment<4>(k);
        Vec4 qb = b.segment<4>(k);
        if (qa.dot(qb) < 0) qb = -qb;
        Vec4 q = qa + u * (qb - qa);
        const double norm = q.norm();
        s.robot.segment<4>(k) = norm > 1e-12 ? Vec4(q / norm) : qa;
      }
    }
  }
  if (f < static_cast<int>(clip.hand.size())) {
    const Pose& a = clip.hand[f];
    s.hand = u > 0 && g < static_cast<int>(clip.hand.size()) ? interpolate(a, clip.hand[g], u) : a;
  }
  for (int p = 0; p < static_cast<int>(clip.phases.size()); ++p)
    if (clip.phases[p].first <= f && f <= clip.phases[p].last) {
      s.phase = p;
      break;
    }
  return s;
}

Clip pathClip(const planner::CandidateView& view, int candidateIndex,
              const planner::SceneModel* model, bool keyframes) {
  const search::Candidate& cand = view.candidate;
  const std::shared_ptr<const MotionRecord>& path = cand.motions[1];
  const std::shared_ptr<const MotionRecord>& keys = cand.motions[0];
  Clip c;
  if (keyframes && keys && keys->trajectory.numSlices() > 0) {
    c = clipOf(keys->trajectory, keys->keyframes, ClipSource::kKeyframes, model);
    c.record = keys;
  } else if (path && path->trajectory.numSlices() > 0) {
    c = clipOf(path->trajectory, path->keyframes, ClipSource::kPath, model);
    c.record = path;
  } else if (keys && keys->trajectory.numSlices() > 0) {
    c = clipOf(keys->trajectory, keys->keyframes, ClipSource::kKeyframes, model);
    c.record = keys;
  } else if (cand.trajectory && cand.trajectory->numSlices() > 0) {
    c = clipOf(*cand.trajectory, {}, ClipSource::kPath, model);
  }
  c.candidate = candidateIndex;
  if (!c.empty())
    c.key = mix(mix(cand.stateHash, static_cast<std::uint64_t>(c.source)), c.times.front() == 0);
  return c;
}

CoordinateRates coordinateRates(const Clip& clip, int k) {
  CoordinateRates r;
  if (clip.stepped || clip.empty()) return r;
  const int n = clip.numFrames();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  r.velocity.assign(n, 0.0);
  r.acceleration.assign(n, 0.0);
  auto has = [&](int f) {
    return f < static_cast<int>(clip.robot.size()) && k >= 0 && k < clip.robot[f].size();
  };
  for (int f = 1; f < n; ++f) {
    const double dt = clip.times[f] - clip.times[f - 1];
    r.velocity[f] =
        has(f) && has(f - 1) && dt > 0 ? (clip.robot[f][k] - clip.robot[f - 1][k]) / dt : nan;
    r.acceleration[f] = dt > 0 ? (r.velocity[f] - r.velocity[f - 1]) / dt : nan;
  }
  if (!has(0)) r.velocity[0] = r.acceleration[0] = nan;
  return r;
}

VecX endRobot(const planner::CandidateView& view) {
  const search::Candidate& cand = view.candidate;
  for (int level : {1, 0}) {
    const std::shared_ptr<const MotionRecord>& r = cand.motions[level];
    if (r && r->trajectory.numSlices() > 0) return lastKeyframeRobot(r->trajectory, r->keyframes);
  }
  if (cand.trajectory) return lastKeyframeRobot(*cand.trajectory, {});
  return VecX();
}

double stepFrame(const Clip& clip, double t, int delta) {
  const int n = clip.numFrames();
  if (n == 0) return 0.0;
  const ClipSample s = sampleClip(clip, t);
  const double at = std::clamp(t, 0.0, clip.duration());
  // Between two frames, one step back is the frame at or before t.
  const bool between = at > clip.times[s.frame] + kTimeEps;
  const int target = s.frame + delta + (delta < 0 && between ? 1 : 0);
  return clip.times[std::clamp(target, 0, n - 1)];
}

double jumpKeyframe(const Clip& clip, double t, int direction) {
  if (clip.empty()) return 0.0;
  const double at = std::clamp(std::isnan(t) ? 0.0 : t, 0.0, clip.duration());
  double best = at;
  bool found = false;
  for (int k : clip.keyframes) {
    if (k < 0 || k >= clip.numFrames()) continue;
    const double kt = clip.times[k];
    if (direction > 0 && kt > at + kTimeEps && (!found || kt < best)) {
      best = kt;
      found = true;
    } else if (direction < 0 && kt < at - kTimeEps && (!found || kt > best)) {
      best = kt;
      found = true;
    }
  }
  return best;
}

}  // namespace lgp::ui
