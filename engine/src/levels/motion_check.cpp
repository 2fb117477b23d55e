// Checking a path against the rate limits and the approach rule (levels/motion_check.hpp).
#include "lgp/levels/motion_check.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "lgp/levels/motion.hpp"

namespace lgp::levels {

bool MotionRules::IsValid(std::string* why) const {
  auto fail = [&](const char* m) {
    if (why) *why = m;
    return false;
  };
  for (const VecX* v : {&maxVelocity, &maxAcceleration})
    for (Eigen::Index i = 0; i < v->size(); ++i)
      if (!((*v)[i] > 0)) return fail("rate limits must be > 0 (+inf: none)");
  if (approachSlices < 0) return fail("approachSlices must be >= 0");
  if (!(approachLateral > 0) || !std::isfinite(approachLateral))
    return fail("approachLateral must be a positive number");
  if (!(slack >= 0) || !std::isfinite(slack)) return fail("slack must be >= 0");
  if (!(verticalSlack >= 0) || !std::isfinite(verticalSlack))
    return fail("verticalSlack must be >= 0");
  return true;
}

namespace {

std::string sentence(const char* fmt, int slice, double a, double b, double c = 0) {
  char buf[200];
  std::snprintf(buf, sizeof buf, fmt, slice, a, b, c);
  return buf;
}

class Checker {
 public:
  Checker(const Trajectory& path, const MotionRules& rules) : p_(path), r_(rules) {}

  MotionCheck run() {
    rates();
    for (size_t i = 0; i < p_.phases.size(); ++i) {
      const TrajectoryPhase& ph = p_.phases[i];
      if (ph.heldBody < 0 || r_.approachSlices == 0) continue;
      const int pick = ph.firstSlice - 1;
      // Retreat: the first approachSlices slices after the pick, rising.
      window(ph, pick + 1, std::min(pick + r_.approachSlices, ph.lastSlice), false);
      // Approach: the last approachSlices + 2 slices up to the place, descending.
      window(ph, std::max(ph.firstSlice, ph.lastSlice - r_.approachSlices - 1), ph.lastSlice, true);
    }
    std::stable_sort(
        out_.breaches.begin(), out_.breaches.end(),
        [](const MotionBreach& a, const MotionBreach& b) { return a.slice < b.slice; });
    return std::move(out_);
  }

 private:
  void breach(MotionBreach b) {
    ++out_.breachCount;
    if (static_cast<int>(out_.breaches.size()) < MotionCheck::kMaxBreaches)
      out_.breaches.push_back(std::move(b));
  }

  std::string actionAt(int t) const {
    for (const TrajectoryPhase& ph : p_.phases)
      if (t >= ph.firstSlice && t <= ph.lastSlice) return ph.action;
    return "";
  }

  void rates() {
    const int T = p_.numSlices();
    const double dt = p_.dt;
    for (const bool velocity : {true, false}) {
      const VecX& limit = velocity ? r_.maxVelocity : r_.maxAcceleration;
      if (limit.size() == 0) continue;
      for (int t = velocity ? 1 : 2; t < T; ++t) {
        const VecX& q = p_.slices[t].robot;
        const VecX& q1 = p_.slices[t - 1].robot;
        const int n = static_cast<int>(std::min<Eigen::Index>(q.size(), limit.size()));
        for (int k = 0; k < n; ++k) {
          if (!std::isfinite(limit[k])) continue;
          const double v = velocity ? (q[k] - q1[k]) / dt
                                    : (q[k] - 2 * q1[k] + p_.slices[t - 2].robot[k]) / (dt * dt);
          const double ratio = std::abs(v) / limit[k];
          double& worst = velocity ? out_.maxVelocityRatio : out_.maxAccelerationRatio;
          worst = std::max(worst, ratio);
          if (ratio <= 1 + r_.slack) continue;
          MotionBreach b;
          b.slice = t;
          b.rule = velocity ? "velocity limit" : "acceleration limit";
          b.coordinate = k;
          b.action = actionAt(t);
          b.value = std::abs(v);
          b.limit = limit[k];
          b.text = sentence(velocity ? "slice %d: coordinate %.0f moves at %.4g /s (limit %g)"
                                     : "slice %d: coordinate %.0f accelerates at %.4g /s^2 "
                                       "(limit %g)",
                            t, k, b.value, b.limit);
          breach(std::move(b));
        }
      }
    }
  }

  // Slices [first, last] of a carry phase: the held body's displacement from the slice before.
  void window(const TrajectoryPhase& ph, int first, int last, bool arriving) {
    if (first < 1 || last < first || last >= p_.numSlices()) return;
    ++out_.windows;
    const int b = ph.heldBody;
    const char* rule = arriving ? "approach" : "retreat";
    for (int t = first; t <= last; ++t) {
      const Vec3 d = p_.slices[t].bodies[b].pos - p_.slices[t - 1].bodies[b].pos;
      const double lateral = d.head<2>().norm();
      out_.maxLateral = std::max(out_.maxLateral, lateral);
      const double wrongWay = arriving ? d.z() : -d.z();
      if (lateral > r_.approachLateral * (1 + r_.slack)) {
        MotionBreach m{t, rule, -1, b, ph.action, lateral, r_.approachLateral, ""};
        m.text =
            sentence("slice %d: the held body moves %.2f mm sideways (limit %.2f mm per slice)", t,
                     1e3 * lateral, 1e3 * r_.approachLateral);
        m.text += std::string(arriving ? " approaching its place" : " leaving its pick");
        breach(std::move(m));
      }
      if (wrongWay > r_.verticalSlack) {
        MotionBreach m{t, rule, -1, b, ph.action, wrongWay, 0.0, ""};
        m.text = sentence(arriving ? "slice %d: the held body rises %.2f mm approaching its place"
                                   : "slice %d: the held body sinks %.2f mm leaving its pick",
                          t, 1e3 * wrongWay, 0);
        breach(std::move(m));
      }
    }
  }

  const Trajectory& p_;
  const MotionRules& r_;
  MotionCheck out_;
};

}  // namespace

MotionCheck checkMotion(const Trajectory& path, const MotionRules& rules) {
  return Checker(path, rules).run();
}

MotionRules motionRules(const scene::Scene& scene, const MotionOptions& options) {
  MotionRules r;
  const kin::Model model = scene::buildKinematics(scene);
  r.maxVelocity = model.velocityLimits();
  r.maxAcceleration = model.accelerationLimits();
  r.approachSlices = options.approachSlices;
  r.approachLateral = options.approachLateral;
  return r;
}

}  // namespace lgp::levels
