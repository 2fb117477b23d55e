// The physics replay as a Clip: the verifier's sampled trajectory of the end configuration under
// gravity, the robot standing where the plan left it.
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "lgp/physics/options.hpp"
#include "lgp/physics/report.hpp"
#include "lgp/ui/clip.hpp"

namespace lgp::ui {

Clip physicsClip(const physics::Report& report, const VecX& robot, int candidate) {
  Clip clip;
  clip.source = ClipSource::kPhysics;
  clip.candidate = candidate;
  if (report.verdict == physics::Verdict::kInvalidInput) {
    clip.caption = "not simulated: " + report.message;
    return clip;
  }
  // Frames keep strictly rising times (the report's are; a repeated sample is dropped).
  for (std::size_t k = 0; k < report.times.size() && k < report.trajectory.size(); ++k) {
    if (!clip.times.empty() && !(report.times[k] > clip.times.back())) continue;
    clip.times.push_back(report.times[k]);
    clip.bodies.push_back(report.trajectory[k]);
  }
  if (robot.size() > 0) clip.robot.assign(clip.times.size(), robot);
  clip.markedBody = report.worstBody;
  const bool stands = report.stands();
  if (stands) {
    clip.caption = "stands";
  } else {
    const int w = report.worstBody;
    char b[160];
    if (w >= 0 && w < static_cast<int>(report.bodies.size())) {
      const physics::BodyResult& r = report.bodies[w];
      std::snprintf(b, sizeof b, "falls: %s moved %.1f cm", r.name.c_str(), r.displacement * 100);
      clip.caption = b;
      // A piece that tips over where it stood moves little: say that it tilted.
      if (r.tiltDegrees > physics::Options().maxTiltDegrees) {
        std::snprintf(b, sizeof b, ", tilted %.0f deg", r.tiltDegrees);
        clip.caption += b;
      }
    } else {
      clip.caption = "falls";
    }
  }
  if (!clip.times.empty())
    clip.phases.push_back(ClipPhase{std::string("physics: ") + (stands ? "stands" : "falls"), 0,
                                    clip.numFrames() - 1, -1});
  return clip;
}

}  // namespace lgp::ui
