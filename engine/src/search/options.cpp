// The search's options and names: modes, stop reasons, Options::IsValid, evaluation seeds.
#include <cmath>
#include <string>

#include "mcts_impl.hpp"

namespace lgp::search {

const char* modeName(Mode mode) {
  switch (mode) {
    case Mode::kMcts:
      return "mcts";
    case Mode::kRandom:
      return "random";
    case Mode::kGuided:
      return "guided";
  }
  return "mcts";
}

bool parseMode(const std::string& name, Mode* mode) {
  if (name == "mcts") {
    *mode = Mode::kMcts;
  } else if (name == "random") {
    *mode = Mode::kRandom;
  } else if (name == "guided") {
    *mode = Mode::kGuided;
  } else {
    return false;
  }
  return true;
}

const char* stopReasonName(StopReason r) {
  switch (r) {
    case StopReason::kNone:
      return "none";
    case StopReason::kIterations:
      return "iterations";
    case StopReason::kRollouts:
      return "rollouts";
    case StopReason::kSeconds:
      return "seconds";
    case StopReason::kExhausted:
      return "exhausted";
    case StopReason::kStopped:
      return "stopped";
    case StopReason::kBound:
      return "bound";
    case StopReason::kStalled:
      return "stalled";
  }
  return "none";
}

bool endsSearch(StopReason r) {
  return r == StopReason::kRollouts || r == StopReason::kSeconds || r == StopReason::kExhausted ||
         r == StopReason::kBound || r == StopReason::kStalled;
}

bool Options::IsValid(std::string* why, std::string* field) const {
  auto fail = [why, field](const char* name, const std::string& rule) {
    if (why) *why = std::string(name) + " " + rule;
    if (field) *field = name;
    return false;
  };
  if (mode != Mode::kMcts && mode != Mode::kRandom && mode != Mode::kGuided)
    return fail("mode", "must be guided, mcts or random");
  if (rollouts <= 0) return fail("rollouts", "must be > 0, got " + std::to_string(rollouts));
  if (!(seconds > 0)) return fail("seconds", "must be > 0, got " + std::to_string(seconds));
  if (threads < 1 || threads > kMaxThreads)
    return fail("threads", "must be in 1.." + std::to_string(kMaxThreads) + ", got " +
                               std::to_string(threads));
  if (nice < 0 || nice > 19) return fail("nice", "must be in 0..19, got " + std::to_string(nice));
  if (maxDepth <= 0) return fail("maxDepth", "must be > 0, got " + std::to_string(maxDepth));
  if (!(rolloutStop >= 0 && rolloutStop < 1))
    return fail("rolloutStop", "must be in [0, 1), got " + std::to_string(rolloutStop));
  if (!(exploration >= 0) || !std::isfinite(exploration))
    return fail("exploration", "must be finite and >= 0, got " + std::to_string(exploration));
  if (!(infeasiblePenalty >= 0) || !std::isfinite(infeasiblePenalty))
    return fail("infeasiblePenalty",
                "must be finite and >= 0, got " + std::to_string(infeasiblePenalty));
  if (topK <= 0) return fail("topK", "must be > 0, got " + std::to_string(topK));
  if (cacheCapacity <= 0)
    return fail("cacheCapacity", "must be > 0, got " + std::to_string(cacheCapacity));
  if (maxNodes <= 0) return fail("maxNodes", "must be > 0, got " + std::to_string(maxNodes));
  if (!(stackingEpsilon >= 0 && stackingEpsilon <= 1))
    return fail("stackingEpsilon", "must be in [0, 1], got " + std::to_string(stackingEpsilon));
  if (!(widening >= 0) || !std::isfinite(widening))
    return fail("widening", "must be finite and >= 0, got " + std::to_string(widening));
  if (patience < 0) return fail("patience", "must be >= 0, got " + std::to_string(patience));
  if (stackingDepth < 0)
    return fail("stackingDepth", "must be >= 0, got " + std::to_string(stackingDepth));
  if (stopDepth < 0) return fail("stopDepth", "must be >= 0, got " + std::to_string(stopDepth));
  if (std::isnan(stopReward)) return fail("stopReward", "must be a number or +inf");
  if (!(simplifyTolerance >= 0) || !std::isfinite(simplifyTolerance))
    return fail("simplifyTolerance",
                "must be finite and >= 0, got " + std::to_string(simplifyTolerance));
  return true;
}

uint64_t evaluationSeed(uint64_t seed, std::uint64_t stateHash) {
  return deriveSeed(seed, kEvaluationStream, stateHash);
}
}  // namespace lgp::search
