#include "lgp/core/trajectory.hpp"

#include <cmath>

namespace lgp {

namespace {

bool finite(const Pose& p) {
  return p.pos.allFinite() && std::isfinite(p.rot.w()) && p.rot.vec().allFinite();
}

// Unit length within 1e-6: a plan document writes quaternions with 17 digits, so anything
// further off was not written by the engine.
bool unit(const Quat& q) { return std::abs(q.norm() - 1.0) <= 1e-6; }

}  // namespace

bool Trajectory::IsValid(std::string* why, int bodies) const {
  auto fail = [why](const std::string& m) {
    if (why) *why = m;
    return false;
  };
  if (!(dt > 0) || !std::isfinite(dt)) return fail("dt must be a positive number of seconds");
  if (slices.empty()) return fail("a trajectory needs at least one slice");
  const auto dof = slices.front().robot.size();
  const int n = bodies >= 0 ? bodies : static_cast<int>(slices.front().bodies.size());
  for (size_t k = 0; k < slices.size(); ++k) {
    const TrajectorySlice& s = slices[k];
    const std::string at = "slice " + std::to_string(k) + ": ";
    if (!std::isfinite(s.time)) return fail(at + "time is not finite");
    if (k > 0 && !(s.time > slices[k - 1].time))
      return fail(at + "time " + std::to_string(s.time) + " does not come after the previous " +
                  std::to_string(slices[k - 1].time));
    if (s.robot.size() != dof)
      return fail(at + "robot configuration has " + std::to_string(s.robot.size()) +
                  " coordinates, the first slice " + std::to_string(dof));
    if (!s.robot.allFinite()) return fail(at + "robot configuration is not finite");
    if (static_cast<int>(s.bodies.size()) != n)
      return fail(at + std::to_string(s.bodies.size()) + " body poses, expected " +
                  std::to_string(n));
    for (size_t b = 0; b < s.bodies.size(); ++b)
      if (!finite(s.bodies[b]) || !unit(s.bodies[b].rot))
        return fail(at + "pose of body " + std::to_string(b) +
                    " is not finite or its quaternion is not of unit length");
    if (!finite(s.manipulationFrame) || !unit(s.manipulationFrame.rot))
      return fail(at + "manipulation frame pose is not finite or not of unit length");
  }
  int previousLast = -1;
  for (size_t p = 0; p < phases.size(); ++p) {
    const TrajectoryPhase& ph = phases[p];
    const std::string at = "phase " + std::to_string(p) + ": ";
    if (ph.firstSlice < 0 || ph.lastSlice < ph.firstSlice || ph.lastSlice >= numSlices())
      return fail(at + "slices " + std::to_string(ph.firstSlice) + ".." +
                  std::to_string(ph.lastSlice) + " are not a range within 0.." +
                  std::to_string(numSlices() - 1));
    if (ph.firstSlice < previousLast)
      return fail(at + "starts at slice " + std::to_string(ph.firstSlice) +
                  " before the previous phase ends (" + std::to_string(previousLast) + ")");
    if (ph.heldBody < -1 || ph.heldBody >= n)
      return fail(at + "held body " + std::to_string(ph.heldBody) + " is not -1 or a body index");
    previousLast = ph.lastSlice;
  }
  return true;
}

}  // namespace lgp
