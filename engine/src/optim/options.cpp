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
  if (!positive(constraint_tolerance, "constraint_tolerance")) return false;
  if (!positive(gradient_tolerance, "gradient_tolerance")) return false;
  if (!(std::isfinite(cost_tolerance) && cost_tolerance >= 0.0))
    return fail(why, "cost_tolerance must be a finite number >= 0, got " + num(cost_tolerance));
  if (!atLeast(cost_stall_steps, 1, "cost_stall_steps")) return false;
  if (!(std::isfinite(step_tolerance) && step_tolerance >= 0.0))
    return fail(why, "step_tolerance must be a finite number >= 0, got " + num(step_tolerance));
  if (!atLeast(max_iterations, 1, "max_iterations")) return false;
  if (!atLeast(max_evaluations, 1, "max_evaluations")) return false;
  if (!atLeast(max_outer_iterations, 1, "max_outer_iterations")) return false;
  if (!atLeast(max_line_search_steps, 1, "max_line_search_steps")) return false;
  if (!atLeast(infeasible_stall_iterations, 1, "infeasible_stall_iterations")) return false;
  if (!positive(mu_init, "mu_init")) return false;
  if (!(std::isfinite(mu_increase) && mu_increase >= 1.0))
    return fail(why,
                "mu_increase must be >= 1 (the penalty never decreases), got " + num(mu_increase));
  if (!(std::isfinite(mu_max) && mu_max >= mu_init))
    return fail(why, "mu_max must be >= mu_init (" + num(mu_init) + "), got " + num(mu_max));
  if (!(mu_progress >= 0.0 && mu_progress <= 1.0))
    return fail(why, "mu_progress must be in [0, 1], got " + num(mu_progress));
  if (!(std::isfinite(damping) && damping >= 0.0))
    return fail(why, "damping must be a finite number >= 0, got " + num(damping));
  if (!positive(damping_min, "damping_min")) return false;
  if (!(std::isfinite(damping_max) && damping_max > damping_min && damping_max >= damping))
    return fail(why, "damping_max must be > damping_min and >= damping, got " + num(damping_max));
  if (!std::isfinite(max_step)) return fail(why, "max_step must be finite (<= 0 for no bound)");
  if (!(std::isfinite(step_increase) && step_increase >= 1.0))
    return fail(why, "step_increase must be >= 1, got " + num(step_increase));
  if (!(step_decrease > 0.0 && step_decrease < 1.0))
    return fail(why, "step_decrease must be in (0, 1), got " + num(step_decrease));
  if (!(wolfe > 0.0 && wolfe < 0.5))
    return fail(why, "wolfe must be in (0, 0.5), got " + num(wolfe));
  if (!(std::isfinite(banded_fill_ratio) && banded_fill_ratio >= 1.0))
    return fail(why, "banded_fill_ratio must be >= 1, got " + num(banded_fill_ratio));
  return true;
}

}  // namespace lgp::optim
