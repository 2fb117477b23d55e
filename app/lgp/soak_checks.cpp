#include "soak_checks.hpp"

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <set>

#include "lgp/collision/collision.hpp"
#include "lgp/core/error.hpp"
#include "lgp/core/input_file.hpp"
#include "lgp/io/plan_reader.hpp"
#include "lgp/kin/data.hpp"
#include "lgp/kin/model.hpp"
#include "lgp/levels/motion_check.hpp"

namespace lgp::app {
namespace {

using json = nlohmann::json;

// The fields docs/plan-json.md allows to be null (a JSON pointer each): no plan, no candidate
// passed, an unlimited time budget, and per candidate a refinement without a failed level. A
// null anywhere else is a non-finite number.
bool nullable(const std::string& where) {
  static const std::set<std::string> fields{"/best", "/best_index", "/options/seconds"};
  static const std::string failedLevel = "/refinement/failed_level";
  return fields.count(where) > 0 ||
         (where.size() > failedLevel.size() &&
          where.compare(where.size() - failedLevel.size(), failedLevel.size(), failedLevel) == 0);
}

void findNonFinite(const json& j, const std::string& where, std::vector<std::string>* out) {
  if (j.is_object()) {
    for (auto it = j.begin(); it != j.end(); ++it) findNonFinite(*it, where + "/" + it.key(), out);
  } else if (j.is_array()) {
    for (size_t i = 0; i < j.size(); ++i) findNonFinite(j[i], where + "/" + std::to_string(i), out);
  } else if (j.is_null() && !nullable(where)) {
    out->push_back("null (a non-finite number) at " + where);
  } else if (j.is_number_float() && !std::isfinite(j.get<double>())) {
    out->push_back("non-finite number at " + where);
  }
}

}  // namespace

std::vector<Overlap> overlaps(const std::vector<planner::Body>& bodies, double tolerance) {
  // One frame per body at its world pose, one shape per frame: shapes on different frames are
  // all paired, so the proximity query at margin 0 reports every penetrating pair. Each frame
  // has a translation joint (q = 0: the pose) for the confirmation below.
  kin::Model km;
  for (const planner::Body& b : bodies) {
    kin::Frame f;
    f.name = b.name;
    f.origin = b.pose;
    f.joint.type = kin::JointType::kTrans3;
    const geom::Shape shape = b.shape == geom::ShapeType::kCylinder
                                  ? geom::Shape::cylinder(b.size.x(), b.size.y())
                                  : geom::Shape::box(b.size.x(), b.size.y(), b.size.z());
    f.shapes.push_back({shape, Pose()});  // identity
    km.addFrame(std::move(f));
  }
  kin::Data kd(km);
  kin::forward(km, kd, VecX::Zero(km.nq()));
  const collision::Model cm(km);
  collision::Data cd(cm);
  collision::update(cm, cd, km, kd);
  std::vector<collision::Proximity> near;
  collision::proximities(cm, cd, km, kd, collision::ProximityOptions{}, near);
  // Confirmation: the penetration depth changes by at most |t| when one body moves by t, so a
  // real overlap deeper than the tolerance stays deeper than tolerance - 1 um when body B moves
  // by 1 um along +-x, +-y, +-z. The narrow phase can answer wrongly for shapes that exactly
  // touch (FCL's EPA on the origin of the Minkowski difference: a cylinder standing on a box
  // was reported 0.465 m deep, and 1 um higher or lower, 1 um apart or deep, as it should be);
  // the smallest depth of the seven queries is the one kept.
  constexpr double kNudge = 1e-6;  // metres
  std::vector<Overlap> out;
  for (const collision::Proximity& p : near) {
    if (p.result.distance >= -tolerance) continue;
    double depth = -p.result.distance;
    const int qb = km.frame(cm.frameOf(p.shapeB)).joint.qIndex;
    for (int axis = 0; axis < 3 && depth > tolerance - kNudge; ++axis) {
      for (double sign : {-1.0, 1.0}) {
        VecX q = VecX::Zero(km.nq());
        q[qb + axis] = sign * kNudge;
        kin::forward(km, kd, q);
        collision::update(cm, cd, km, kd);
        collision::DistanceResult r;
        depth = std::min(depth, -collision::signedDistance(cm, cd, p.shapeA, p.shapeB, &r));
      }
    }
    if (depth > tolerance - kNudge)
      out.push_back({bodies[static_cast<size_t>(cm.frameOf(p.shapeA))].name,
                     bodies[static_cast<size_t>(cm.frameOf(p.shapeB))].name, depth});
  }
  std::sort(out.begin(), out.end(),
            [](const Overlap& x, const Overlap& y) { return x.depth > y.depth; });
  return out;
}

PlanCheck checkPlan(const std::string& text, const std::string& path, int levels, int exitCode,
                    double overlapTolerance) {
  PlanCheck c;
  io::PlanDocument doc;
  try {
    doc = io::parsePlan(text, path);
  } catch (const InputError& e) {
    c.findings.push_back(std::string("the plan document does not read back: ") + e.what());
    return c;
  }
  const json j = json::parse(text, nullptr, /*allow_exceptions=*/false);
  findNonFinite(j, "", &c.findings);

  c.feasible = doc.best.has_value();
  for (int l = 1; l <= levels && c.feasible; ++l) c.feasible = doc.best->levels.at(l).feasible();
  const int expected = c.feasible ? 0 : 1;
  if (exitCode != expected)
    c.findings.push_back("exit code " + std::to_string(exitCode) + ", but best is " +
                         (c.feasible ? "feasible" : "not feasible") + " at levels 1-" +
                         std::to_string(levels) + " (expected exit " + std::to_string(expected) +
                         ")");
  if (c.feasible && levels >= 3) {
    // The path (read back, so its slices, times and phases are consistent already): present
    // exactly when there are actions, a reach and a carry per action, each naming an action of
    // the plan, and its last slice is the end configuration that level 1 found.
    const io::PlanCandidate& b = *doc.best;
    if (b.actions.empty() != !b.trajectory.has_value())
      c.findings.push_back(b.actions.empty() ? "a plan without actions has a trajectory"
                                             : "a feasible level-3 plan has no trajectory");
    if (b.trajectory && !b.actions.empty()) {
      const Trajectory& t = *b.trajectory;
      if (t.phases.size() != 2 * b.actions.size())
        c.findings.push_back("the trajectory has " + std::to_string(t.phases.size()) +
                             " phases for " + std::to_string(b.actions.size()) +
                             " actions (expected a reach and a carry each)");
      for (const TrajectoryPhase& ph : t.phases)
        if (std::find(b.actions.begin(), b.actions.end(), ph.action) == b.actions.end()) {
          c.findings.push_back("a trajectory phase names '" + printable(ph.action, 80) +
                               "', which is not an action of the plan");
          break;
        }
      // Held objects leave their picks and come down into their places vertically (level 3's
      // approach and retreat rows, checked from the path's values).
      const levels::MotionCheck motion = levels::checkMotion(t, levels::MotionRules());
      if (!motion.ok())
        c.findings.push_back("the path breaks the approach rule " +
                             std::to_string(motion.breachCount) +
                             " times; first: " + motion.breaches.front().text);
      const TrajectorySlice& last = t.slices.back();
      for (size_t k = 0; k < b.objects.size() && k < last.bodies.size(); ++k) {
        const double d = (last.bodies[k].pos - b.objects[k].pose.pos).norm();
        if (d > 1e-3) {
          char miss[32];
          std::snprintf(miss, sizeof miss, "%.2f mm", d * 1e3);
          c.findings.push_back("the path ends with " + b.objects[k].name + " " + miss +
                               " from its place in the end configuration");
          break;
        }
      }
    }
  }
  if (c.feasible) {
    for (const Overlap& o : overlaps(doc.best->objects, overlapTolerance)) {
      char depth[32];
      std::snprintf(depth, sizeof depth, "%.2f mm", o.depth * 1e3);
      c.findings.push_back("the feasible plan's end configuration has " + o.a + " and " + o.b +
                           " overlapping by " + depth);
    }
  }
  return c;
}

}  // namespace lgp::app
