// Scene writing: YAML text by hand, so that the output is deterministic byte for byte (field
// order fixed, numbers in their shortest exact form, no library version in the loop).
#include <charconv>
#include <cmath>
#include <filesystem>
#include <locale>
#include <sstream>

#include "source_map.hpp"

namespace lgp::scene {

namespace detail {

std::string formatNumber(double x) {
  if (x == 0) return "0";  // also -0
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, x);  // shortest round-trip form
  return std::string(buf, r.ptr);
}

}  // namespace detail

namespace {

namespace fs = std::filesystem;
using detail::formatNumber;

std::string num(double x) { return formatNumber(x); }

std::string list(const VecX& v) {
  std::string s = "[";
  for (int i = 0; i < v.size(); ++i) s += (i ? ", " : "") + num(v[i]);
  return s + "]";
}

// A joint's values: one number for a joint of one coordinate, else a list.
std::string coordinates(const VecX& v) { return v.size() == 1 ? num(v[0]) : list(v); }

// Plain scalars where YAML reads them back as the same text, double-quoted otherwise.
std::string str(const std::string& s) {
  bool plain = !s.empty() && s != "true" && s != "false" && s != "null" && s != "~" && s != "yes" &&
               s != "no" && s.front() != '-';
  for (char c : s)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.' ||
          c == '/'))
      plain = false;
  double ignored;
  if (plain && std::from_chars(s.data(), s.data() + s.size(), ignored).ptr == s.data() + s.size())
    plain = false;  // would read back as a number
  if (plain) return s;
  std::string q = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') q += '\\';
    if (c == '\n') {
      q += "\\n";
      continue;
    }
    q += c;
  }
  return q + "\"";
}

class Writer {
 public:
  explicit Writer(const std::string& outputPath) {
    out_.imbue(std::locale::classic());  // integers without digit grouping, whatever the user's
    if (!outputPath.empty()) {
      std::error_code ec;
      base_ = fs::absolute(fs::path(outputPath), ec).parent_path().lexically_normal();
    }
  }

  std::string write(const Scene& s) {
    out_ << "# LGP Workbench scene: the format is described in docs/scene-format.md.\n";
    out_ << "name: " << str(s.name) << "\n";
    out_ << "domain: " << str(path(s.domain)) << "\n";
    objective(s.objective);
    out_ << "tables:\n";
    for (const Table& t : s.tables) {
      out_ << "  - name: " << str(t.name) << "\n";
      out_ << "    size: " << list(t.size) << "\n";
      pose(t.pose, "    ", true);
      if (t.buildSite) out_ << "    build_site: true\n";
    }
    out_ << (s.objects.empty() ? "objects: []\n" : "objects:\n");
    for (const Object& o : s.objects) {
      out_ << "  - name: " << str(o.name) << "\n";
      out_ << "    kind: " << objectKindName(o.kind) << "\n";
      if (o.isRound()) {
        out_ << "    radius: " << num(o.radius()) << "\n";
        out_ << "    height: " << num(o.size.y()) << "\n";
      } else {
        out_ << "    size: " << list(o.size) << "\n";
      }
      if (!o.mesh.empty()) out_ << "    mesh: " << str(path(o.mesh)) << "\n";
      if (o.density > 0) out_ << "    density: " << num(o.density) << "\n";
      pose(o.pose, "    ", true);
      out_ << "    on: " << str(o.on) << "\n";
    }
    if (!s.obstacles.empty()) {
      out_ << "obstacles:\n";
      for (const Obstacle& o : s.obstacles) {
        out_ << "  - name: " << str(o.name) << "\n";
        shape(o.shape, "    ", "    ", true);
      }
    }
    if (!s.urdf.empty()) {
      // The reference, not the links it expands to: reading it again expands it the same way.
      out_ << "robot:\n  urdf: " << str(path(s.urdf.file)) << "\n";
      const Pose& b = s.urdf.basePose;
      if (b.pos != Vec3::Zero() || b.rot.coeffs() != Quat::Identity().coeffs()) {
        out_ << "  base_pose:\n";
        pose(b, "    ", false);
      }
      effector(s.endEffector);
      if (!s.urdf.jointLimits.empty()) out_ << "  joint_limits:\n";
      for (const JointLimitOverride& o : s.urdf.jointLimits) {
        out_ << "    " << str(o.joint) << ":\n";
        const std::pair<const VecX*, const char*> fields[] = {{&o.lower, "lower"},
                                                              {&o.upper, "upper"},
                                                              {&o.velocity, "velocity"},
                                                              {&o.acceleration, "acceleration"},
                                                              {&o.effort, "effort"}};
        for (const auto& [v, key] : fields)
          if (v->size() > 0) out_ << "      " << key << ": " << coordinates(*v) << "\n";
      }
      start(s.robot, true);
      disabled(s);
    } else if (!s.robot.empty()) {
      out_ << "robot:\n  links:\n";
      for (const RobotLink& l : s.robot) link(l);
      effector(s.endEffector);
      start(s.robot, false);
      disabled(s);
    }
    const PlannerOptions& p = s.planner;
    out_ << "planner:\n";
    out_ << "  rollouts: " << p.rollouts << "\n";
    out_ << "  seed: " << p.seed << "\n";
    out_ << "  threads: " << p.threads << "\n";
    out_ << "  seconds: " << num(p.seconds) << "\n";
    out_ << "  max_depth: " << p.maxDepth << "\n";
    if (!(s.motion == MotionSettings())) {
      out_ << "motion:\n";
      out_ << "  approach_slices: " << s.motion.approachSlices << "\n";
      out_ << "  approach_height: " << num(s.motion.approachHeight) << "\n";
      out_ << "  approach_lateral: " << num(s.motion.approachLateral) << "\n";
    }
    return out_.str();
  }

 private:
  std::string path(const std::string& p) const {
    if (base_.empty() || !fs::path(p).is_absolute()) return p;
    const fs::path rel = fs::path(p).lexically_relative(base_);
    return rel.empty() ? p : rel.generic_string();
  }

  void objective(const Objective& o) {
    out_ << "objective:\n";
    out_ << "  type: " << objectiveTypeName(o.type) << "\n";
    if (o.type == ObjectiveType::kCupHeight && !o.cup.empty())
      out_ << "  cup: " << str(o.cup) << "\n";
    out_ << "  support_precision: " << num(o.supportPrecision) << "\n";
    out_ << "  spread_weight: " << num(o.spreadWeight) << "\n";
    out_ << "  centring_weight_single: " << num(o.centringWeightSingle) << "\n";
    out_ << "  centring_weight_several: " << num(o.centringWeightSeveral) << "\n";
    out_ << "  support_reward: " << num(o.supportReward) << "\n";
    out_ << "  formulation: " << formulationName(o.formulation) << "\n";
    out_ << "  stability_margin: " << num(o.stabilityMargin) << "\n";
    out_ << "  clearance: " << num(o.clearance) << "\n";
    if (o.type == ObjectiveType::kTower)
      out_ << "  depth_reward: " << num(o.depthReward) << "\n";
    else
      out_ << "  height_reward: " << num(o.heightReward) << "\n";
  }

  // position always where required, else only when non-zero; the rotation as yaw where that
  // reads back bit for bit, else as a quaternion; nothing for the identity.
  void pose(const Pose& p, const std::string& indent, bool positionRequired) {
    if (positionRequired || p.pos != Vec3::Zero())
      out_ << indent << "position: " << list(p.pos) << "\n";
    const Quat& q = p.rot;
    if (q.coeffs() == Quat::Identity().coeffs()) return;
    if (q.x() == 0 && q.y() == 0) {
      // The shortest decimal yaw that gives this quaternion bit for bit ("0.3" for a yaw read
      // as 0.3, where atan2 would give 0.30000000000000004).
      const double yaw = 2.0 * std::atan2(q.z(), q.w());
      for (int digits = 1; digits <= 17; ++digits) {
        char buf[64];
        const auto r =
            std::to_chars(buf, buf + sizeof buf, yaw, std::chars_format::general, digits);
        double back = 0;
        std::from_chars(buf, r.ptr, back);
        if (Pose::fromXYZYaw(Vec3::Zero(), back).rot.coeffs() == q.coeffs()) {
          out_ << indent << "yaw: " << num(back) << "\n";
          return;
        }
      }
    }
    out_ << indent << "quat: " << list(quatToWxyz(q)) << "\n";
  }

  void effector(const EndEffector& e) {
    if (e.link.empty()) return;
    out_ << "  end_effector:\n    link: " << str(e.link) << "\n    point: " << list(e.point)
         << "\n";
    if (e.rotation.coeffs() != Quat::Identity().coeffs())
      out_ << "    quat: " << list(quatToWxyz(e.rotation)) << "\n";
  }

  // robot.start: the links that have a start, keyed by their URDF joint's name or their own.
  void disabled(const Scene& s) {
    if (s.disabledCollisions.empty()) return;
    out_ << "  disabled_collisions:\n";
    for (const auto& [a, b] : s.disabledCollisions)
      out_ << "    - [" << str(a) << ", " << str(b) << "]\n";
  }

  void start(const std::vector<RobotLink>& links, bool byJoint) {
    bool any = false;
    for (const RobotLink& l : links) {
      if (l.start.size() == 0) continue;
      if (!any) out_ << "  start:\n";
      any = true;
      out_ << "    " << str(byJoint ? l.jointName : l.name) << ": " << coordinates(l.start) << "\n";
    }
  }

  void link(const RobotLink& l) {
    out_ << "    - name: " << str(l.name) << "\n";
    out_ << "      parent: " << str(l.parent) << "\n";
    out_ << "      joint: " << kin::jointTypeName(l.joint) << "\n";
    if (!l.jointName.empty()) out_ << "      joint_name: " << str(l.jointName) << "\n";
    if (l.joint == kin::JointType::kHinge || l.joint == kin::JointType::kPrismatic)
      out_ << "      axis: " << list(l.axis) << "\n";
    pose(l.origin, "      ", false);
    if (l.lower.size() > 0 || l.upper.size() > 0 || l.maxVelocity.size() > 0 ||
        l.maxAcceleration.size() > 0 || l.maxEffort.size() > 0) {
      out_ << "      limits:\n";
      if (l.lower.size() > 0 || l.upper.size() > 0) {
        out_ << "        lower: " << list(l.lower) << "\n";
        out_ << "        upper: " << list(l.upper) << "\n";
      }
      if (l.maxVelocity.size() > 0) out_ << "        velocity: " << list(l.maxVelocity) << "\n";
      if (l.maxAcceleration.size() > 0)
        out_ << "        acceleration: " << list(l.maxAcceleration) << "\n";
      if (l.maxEffort.size() > 0) out_ << "        effort: " << list(l.maxEffort) << "\n";
    }
    if (!l.shapes.empty()) out_ << "      shapes:\n";
    for (const LinkShape& s : l.shapes) shape(s, "        - ", "          ", false);
    if (!l.visuals.empty()) out_ << "      visuals:\n";
    for (const LinkShape& s : l.visuals) {
      shape(s, "        - ", "          ", false);
      if (s.rgba != Vec4::Zero()) out_ << "          rgba: " << list(s.rgba) << "\n";
    }
  }

  // A shape's fields: the type line after `typePrefix` (it may open the list item), the others
  // at indent `in`. Obstacles always write their position (the world pose is required).
  void shape(const LinkShape& s, const std::string& typePrefix, const std::string& in,
             bool positionRequired) {
    out_ << typePrefix << "type: " << geom::shapeTypeName(s.type) << "\n";
    switch (s.type) {
      case geom::ShapeType::kBox:
        out_ << in << "size: " << list(s.size) << "\n";
        break;
      case geom::ShapeType::kCylinder:
        out_ << in << "radius: " << num(s.size.x()) << "\n";
        out_ << in << "height: " << num(s.size.y()) << "\n";
        break;
      case geom::ShapeType::kSphere:
        out_ << in << "radius: " << num(s.size.x()) << "\n";
        break;
      case geom::ShapeType::kCapsule:
        out_ << in << "radius: " << num(s.size.x()) << "\n";
        out_ << in << "length: " << num(s.size.y()) << "\n";
        break;
      case geom::ShapeType::kMesh:
        out_ << in << "mesh: " << str(path(s.mesh)) << "\n";
        if (s.scale != Vec3::Ones()) out_ << in << "scale: " << list(s.scale) << "\n";
        break;
    }
    pose(s.local, in, positionRequired);
  }

  fs::path base_;
  std::ostringstream out_;
};

}  // namespace

std::string writeScene(const Scene& scene, const std::string& outputPath) {
  return Writer(outputPath).write(scene);
}

}  // namespace lgp::scene
