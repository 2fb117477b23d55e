#include "lgp/physics/options.hpp"

#include <cmath>

#include "lgp/physics/report.hpp"

namespace lgp::physics {
namespace {

bool fail(std::string* why, const std::string& text) {
  if (why) *why = text;
  return false;
}

}  // namespace

bool Options::IsValid(std::string* why) const {
  if (!(seconds > 0) || !std::isfinite(seconds))
    return fail(why, "seconds must be a positive number of simulated seconds");
  if (!(timeStep > 0 && timeStep <= 0.02)) return fail(why, "timeStep must be in (0, 0.02] s");
  // A guard against a typo in seconds: 1e7 steps are 5.8 simulated hours at the default step
  // (1/480 s), where a verification needs a few simulated seconds.
  constexpr double kMaxSteps = 1e7;
  if (seconds / timeStep > kMaxSteps) return fail(why, "seconds / timeStep exceeds 1e7 steps");
  if (!(gravity >= 0) || !std::isfinite(gravity)) return fail(why, "gravity must be >= 0");
  if (!(friction >= 0 && friction <= 10)) return fail(why, "friction must be in [0, 10]");
  if (!(restitution >= 0 && restitution <= 1)) return fail(why, "restitution must be in [0, 1]");
  if (!(margin > 0 && margin <= 0.01)) return fail(why, "margin must be in (0, 0.01] m");
  if (solverIterations < 1 || solverIterations > 10000)
    return fail(why, "solverIterations must be in 1..10000");
  if (!(maxDisplacement > 0) || !std::isfinite(maxDisplacement))
    return fail(why, "maxDisplacement must be a positive number of metres");
  if (!(maxTiltDegrees > 0 && maxTiltDegrees < 180))
    return fail(why, "maxTiltDegrees must be in (0, 180) degrees");
  if (!(recordHz >= 0 && recordHz * timeStep <= 1 + 1e-12))
    return fail(why, "recordHz must be in [0, 1 / timeStep]");
  return true;
}

const char* verdictName(Verdict v) {
  switch (v) {
    case Verdict::kStands:
      return "stands";
    case Verdict::kFalls:
      return "falls";
    case Verdict::kInvalidInput:
      return "invalid input";
  }
  return "?";
}

}  // namespace lgp::physics
