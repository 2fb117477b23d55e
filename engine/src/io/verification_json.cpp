#include "lgp/io/verification_json.hpp"

#include <cmath>
#include <nlohmann/json.hpp>

#include "document_text.hpp"

namespace lgp::io {
namespace {

// ordered_json: the documented field order (docs/plan-json.md), and the plan document's own
// order kept when it is read and written again.
using json = nlohmann::ordered_json;

json number(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }

json verificationJson(const physics::Report& r, const physics::Options& o, int candidate) {
  json objects = json::array();
  for (const physics::BodyResult& b : r.bodies) {
    if (b.isStatic) continue;
    objects.push_back({{"name", b.name},
                       {"displacement", number(b.displacement)},
                       {"tilt_degrees", number(b.tiltDegrees)},
                       {"moved", b.moved},
                       {"max_displacement", number(b.maxDisplacement)},
                       {"max_tilt_degrees", number(b.maxTiltDegrees)}});
  }
  return {{"candidate", candidate},
          {"stands", r.stands()},
          {"message", r.message},
          {"seconds_simulated", r.simulatedSeconds},
          {"time_step", r.timeStep},
          {"stack_levels", r.stackLevels},
          {"thresholds", {{"displacement", o.maxDisplacement}, {"tilt_degrees", o.maxTiltDegrees}}},
          {"friction", o.friction},
          {"restitution", o.restitution},
          {"worst", r.worstBody >= 0 ? json(r.bodies[static_cast<size_t>(r.worstBody)].name)
                                     : json(nullptr)},
          {"objects", objects},
          {"wall_seconds", r.seconds}};
}

}  // namespace

std::string withVerification(const std::string& planText, const physics::Report& report,
                             const physics::Options& options, int candidate,
                             const physics::MarginResult* margin) {
  json doc = json::parse(planText);
  doc["verification"] = verificationJson(report, options, candidate);
  if (margin)
    doc["verification"]["equilibrium"] = {
        {"in_equilibrium", margin->equilibrium},
        {"margin", margin->margin},
        {"limiting", margin->limiting.empty() ? json(nullptr) : json(margin->limiting)},
        {"contacts", margin->contacts.size()}};
  return detail::documentText(doc);
}

}  // namespace lgp::io
