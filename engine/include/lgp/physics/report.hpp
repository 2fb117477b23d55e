#pragma once
// What the physics verifier found: the verdict, each body's motion, and the trajectory to replay.

#include <string>
#include <vector>

#include "lgp/core/pose.hpp"

namespace lgp::physics {

enum class Verdict {
  kStands,        // no free body moved beyond the thresholds
  kFalls,         // at least one did (Report::worstBody names the one that moved most)
  kInvalidInput,  // bad Options or bodies: Report::message says what; nothing was simulated
};
/// "stands", "falls", "invalid input".
const char* verdictName(Verdict v);

/// The motion of one body between the start and the end of the simulation.
struct BodyResult {
  std::string name;
  bool isStatic = false;         // a table: never moves, never judged
  double displacement = 0.0;     // |centre(end) - centre(start)|, metres
  double tiltDegrees = 0.0;      // angle between the body's z axis at the start and the end, deg
  double maxDisplacement = 0.0;  // the largest displacement over the run, metres
  double maxTiltDegrees = 0.0;   // the largest tilt over the run, degrees
  bool moved = false;            // displacement or tilt at the end beyond Options' thresholds
};

struct Report {
  Verdict verdict = Verdict::kInvalidInput;
  std::string message;             // one line: the verdict, and the worst body with its motion
  std::vector<BodyResult> bodies;  // one per input body, in input order
  // The free body with the largest motion relative to the thresholds (max of displacement /
  // maxDisplacement and tilt / maxTiltDegrees), -1 when there is none.
  int worstBody = -1;
  std::vector<double> times;  // simulated time of each trajectory sample, s
  // trajectory[k][i]: world pose of body i at times[k] (static bodies included), for replay.
  std::vector<std::vector<Pose>> trajectory;
  double simulatedSeconds = 0.0;  // steps x timeStep, s
  // The step taken, s: Options::timeStep, divided for deep stacks (docs/verify.md).
  double timeStep = 0.0;
  int stackLevels = 0;   // physics::stackLevels of the input: its deepest chain of resting bodies
  int steps = 0;         // integration steps taken
  double seconds = 0.0;  // wall time of the simulation, s

  bool stands() const { return verdict == Verdict::kStands; }
};

}  // namespace lgp::physics
