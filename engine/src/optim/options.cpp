#include "lgp/optim/options.hpp"

#include <cmath>
#include <sstream>

namespace lgp::optim {

namespace {

bool fail(std::string* why, const std::string& text) {
  if (why) *why = text;
  return false;
}

std::string num(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

}  // namespace

bool Options::IsValid(std::string* why) const {
  auto positive = [&](double v, const char* name) {
    return (std::isfinite(v) && v > 0.0) ||
           fail(why, std::string(name) + " must be a finite number > 0, got " + num(v));
  };
  auto atLeast = [&](int v, int lo, const char* name) {
    return v >= lo || fail(why, std::string(name) + " must be >= " + std::to_string(lo) + ", got " +
                                    std::to_string(v));
  };
  if (!positive(constraintTolerance, "constraintTolerance")) return false;
  if (!positive(gradientTolerance, "gradientTolerance")) return false;
  if (!(std::isfinite(costTolerance) && costTolerance >= 0.0))
    return fail(why, "costTolerance must be a finite number >= 0, got " + num(costTolerance));
  if (!atLeast(costStallSteps, 1, "costStallSteps")) return false;
  if (!(std::isfinite(stepTolerance) && stepTolerance >= 0.0))
    return fail(why, "stepTolerance must be a finite number >= 0, got " + num(stepTolerance));
  if (!atLeast(maxIterations, 1, "maxIterations")) return false;
  if (!atLeast(maxEvaluations, 1, "maxEvaluations")) return false;
  if (!atLeast(maxOuterIterations, 1, "maxOuterIterations")) return false;
  if (!atLeast(maxLineSearchSteps, 1, "maxLineSearchSteps")) return false;
  if (!atLeast(infeasibleStallIterations, 1, "infeasibleStallIterations")) return false;
  if (!positive(muInit, "muInit")) return false;
  if (!(std::isfinite(muIncrease) && muIncrease >= 1.0))
    return fail(why,
                "muIncrease must be >= 1 (the penalty never decreases), got " + num(muIncrease));
  if (!(std::isfinite(muMax) && muMax >= muInit))
    return fail(why, "muMax must be >= muInit (" + num(muInit) + "), got " + num(muMax));
  if (!(muProgress >= 0.0 && muProgress <= 1.0))
    return fail(why, "muProgress must be in [0, 1], got " + num(muProgress));
  if (!(std::isfinite(damping) && damping >= 0.0))
    return fail(why, "damping must be a finite number >= 0, got " + num(damping));
  if (!positive(dampingMin, "dampingMin")) return false;
  if (!(std::isfinite(dampingMax) && dampingMax > dampingMin && dampingMax >= damping))
    return fail(why, "dampingMax must be > dampingMin and >= damping, got " + num(dampingMax));
  if (!std::isfinite(maxStep)) return fail(why, "maxStep must be finite (<= 0 for no bound)");
  if (!(std::isfinite(stepIncrease) && stepIncrease >= 1.0))
    return fail(why, "stepIncrease must be >= 1, got " + num(stepIncrease));
  if (!(stepDecrease > 0.0 && stepDecrease < 1.0))
    return fail(why, "stepDecrease must be in (0, 1), got " + num(stepDecrease));
  if (!(wolfe > 0.0 && wolfe < 0.5))
    return fail(why, "wolfe must be in (0, 0.5), got " + num(wolfe));
  if (!(std::isfinite(bandedFillRatio) && bandedFillRatio >= 1.0))
    return fail(why, "bandedFillRatio must be >= 1, got " + num(bandedFillRatio));
  return true;
}

}  // namespace lgp::optim
