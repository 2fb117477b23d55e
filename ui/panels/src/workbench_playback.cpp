// The workbench's playback: the selected candidate's clip, built once per record, and the time
// the timeline plays it at.
#include <algorithm>
#include <cmath>

#include "lgp/ui/workbench.hpp"

namespace lgp::ui {

void Workbench::updateClip() {
  const planner::Snapshot& s = *snapshot_;
  const int n = static_cast<int>(s.candidates.size());
  const int index =
      ui_.selectedCandidate >= 0 && ui_.selectedCandidate < n ? ui_.selectedCandidate : -1;
  ClipSourceKey key;
  key.candidate = index;
  if (index >= 0) {
    const search::Candidate& c = s.candidates[index].candidate;
    key.stateHash = c.stateHash;
    key.path = c.motions[1].get();
    key.keyframes = c.motions[0].get();
    key.trajectory = c.trajectory.get();
    key.keyframesFirst = ui_.playback.showKeyframes;
  }
  if (!(key == clipSource_)) {
    clipSource_ = key;
    ui_.pathClip.reset();
    if (index >= 0) {
      auto clip = std::make_shared<Clip>(
          pathClip(s.candidates[index], index, s.model.get(), key.keyframesFirst));
      if (!clip->empty()) ui_.pathClip = std::move(clip);
    }
  }
  // The ghost candidate's clip, played at the same time as the shown one's.
  const int g = ui_.ghostCandidate;
  ClipSourceKey ghostKey;
  if (g >= 0 && g < n && g != index) {
    const search::Candidate& c = s.candidates[g].candidate;
    ghostKey = {g,
                c.stateHash,
                c.motions[1].get(),
                c.motions[0].get(),
                c.trajectory.get(),
                ui_.playback.showKeyframes};
  }
  if (!(ghostKey == ghostSource_)) {
    ghostSource_ = ghostKey;
    ui_.ghostClip.reset();
    if (ghostKey.candidate >= 0) {
      auto clip = std::make_shared<Clip>(
          pathClip(s.candidates[g], g, s.model.get(), ghostKey.keyframesFirst));
      if (!clip->empty()) ui_.ghostClip = std::move(clip);
    }
  }
  Playback& p = ui_.playback;
  ui_.clip = p.showPhysics && ui_.physicsClip ? ui_.physicsClip : ui_.pathClip;
  if (ui_.clip == playedClip_) return;
  // Another clip. Of the same candidate (a level arrived, path and physics switched): keep the
  // time, inside the new clip. Of another candidate: show its end, paused, as a selection did
  // before there were clips; P plays it from the start.
  const bool sameCandidate = ui_.clip && playedClip_ && clipSource_.stateHash == playedHash_;
  if (!ui_.clip) {
    p.playing = false;
    p.time = 0;
  } else if (!sameCandidate) {
    p.playing = false;
    p.time = ui_.clip->duration();
  } else if (!p.playing && p.time >= playedClip_->duration() - 1e-9) {
    // Paused at the old clip's end (the finished structure, as a selection shows it): the end
    // of the new one. Keeping the time would open a longer level-3 path mid-motion (issue #23:
    // 8.50 of 32 s, the level-2 clip's length).
    p.time = ui_.clip->duration();
  } else {
    p.time = std::clamp(p.time, 0.0, ui_.clip->duration());
  }
  playedClip_ = ui_.clip;
  playedHash_ = clipSource_.stateHash;
}

void Workbench::advancePlayback(double dt) {
  Playback& p = ui_.playback;
  const Clip* clip = ui_.clip.get();
  if (!clip || clip->empty()) {
    p.playing = false;
    p.time = 0;
    return;
  }
  const double duration = clip->duration();
  if (!std::isfinite(p.time)) p.time = 0;
  if (p.playing) {
    p.time += dt * std::clamp(static_cast<double>(p.speed), 0.1, 4.0);
    if (p.time >= duration) {
      if (p.loop && duration > 0) {
        p.time = std::fmod(p.time, duration);
      } else {
        p.time = duration;
        p.playing = false;
      }
    }
  }
  p.time = std::clamp(p.time, 0.0, duration);
}

}  // namespace lgp::ui
