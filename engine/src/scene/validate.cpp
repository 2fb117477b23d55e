// Semantic checks of a scene: names, sizes, references, supports, overlaps, the robot chain,
// the objective and the planner options. The loader checks syntax and types; everything a
// Scene value can get wrong is checked here, so generated and edited scenes get the same checks.
#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <optional>
#include <unordered_map>

#include "lgp/core/error.hpp"
#include "lgp/core/input_file.hpp"
#include "lgp/core/magnitudes.hpp"
#include "lgp/scene/overlap.hpp"
#include "source_map.hpp"

namespace lgp::scene {
namespace detail {

std::pair<int, int> SourceMap::locate(const std::string& field) const {
  std::string f = field;
  while (!f.empty()) {
    auto it = marks_.find(f);
    if (it != marks_.end()) return it->second;
    const size_t cut = f.find_last_of(".[");
    if (cut == std::string::npos) break;
    f.resize(cut);
  }
  return {0, 0};
}

void SourceMap::fail(const std::string& field, const std::string& message) const {
  const auto [line, column] = locate(field);
  throw InputError(file_, line, column, field, message);
}

// PDDL constants and frame names: a letter, then letters, digits, '_' or '-'.
bool isIdentifier(const std::string& s) {
  if (s.empty() || !std::isalpha(static_cast<unsigned char>(s[0]))) return false;
  return std::all_of(s.begin(), s.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-';
  });
}

namespace {

constexpr double kSupportTolerance = 1e-3;  // metres: bottom on the top face, overlaps
constexpr double kUprightTolerance = 1e-6;  // 1 - cos(tilt)

std::string num(double x) { return formatNumber(x); }

std::string vec(const Vec3& v) {
  std::string s = "[";  // appended, not "[" + ...: GCC 12 warns falsely (-Wrestrict) on that
  s += num(v.x());
  s += ", ";
  s += num(v.y());
  s += ", ";
  s += num(v.z());
  return s += "]";
}

std::string lowercase(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

// lvl<digits>: the logic problem names its depth levels so (levels/symbolic.cpp).
bool isLevelName(const std::string& lower) {
  return lower.size() > 3 && lower.compare(0, 3, "lvl") == 0 &&
         std::all_of(lower.begin() + 3, lower.end(),
                     [](char c) { return std::isdigit(static_cast<unsigned char>(c)); });
}

bool isUpright(const Quat& q) { return (q * Vec3::UnitZ()).z() >= 1.0 - kUprightTolerance; }

bool finite(const Vec3& v) { return v.allFinite(); }

// A footprint on a supporter's top face: an oriented rectangle or a disc (world xy).
struct Footprint {
  Vec2 centre;
  Vec2 axisX, axisY;  // unit axes of a rectangle
  Vec2 half;          // rectangle half extents
  double radius = 0;  // > 0: a disc
  double bound = 0;   // radius of a bounding disc
};

Footprint footprintOf(const Object& o) {
  Footprint f;
  f.centre = o.pose.pos.head<2>();
  if (o.isRound()) {
    f.radius = o.radius();
    f.bound = f.radius;
  } else {
    const Vec3 ax = o.pose.rot * Vec3::UnitX();
    f.axisX = ax.head<2>().normalized();
    f.axisY = Vec2(-f.axisX.y(), f.axisX.x());
    f.half = 0.5 * o.size.head<2>();
    f.bound = f.half.norm();
  }
  return f;
}

// Penetration deeper than the tolerance counts as overlap.
bool overlaps(const Footprint& a, const Footprint& b) {
  const Vec2 d = b.centre - a.centre;
  if (d.norm() >= a.bound + b.bound - kSupportTolerance) return false;
  if (a.radius > 0 && b.radius > 0) return d.norm() < a.radius + b.radius - kSupportTolerance;
  if (a.radius > 0 || b.radius > 0) {
    const Footprint& box = a.radius > 0 ? b : a;
    const Footprint& disc = a.radius > 0 ? a : b;
    const Vec2 rel = disc.centre - box.centre;
    const Vec2 local(rel.dot(box.axisX), rel.dot(box.axisY));
    const Vec2 closest = local.cwiseMax(-box.half).cwiseMin(box.half);
    return (local - closest).norm() < disc.radius - kSupportTolerance;
  }
  // Separating axis test over the four rectangle axes.
  for (const Vec2& u : {a.axisX, a.axisY, b.axisX, b.axisY}) {
    const double ra = a.half.x() * std::abs(a.axisX.dot(u)) + a.half.y() * std::abs(a.axisY.dot(u));
    const double rb = b.half.x() * std::abs(b.axisX.dot(u)) + b.half.y() * std::abs(b.axisY.dot(u));
    if (std::abs(d.dot(u)) >= ra + rb - kSupportTolerance) return false;
  }
  return true;
}

class Validator {
 public:
  Validator(const Scene& s, const SourceMap& w) : scene_(s), where_(w) {}

  void run() {
    if (scene_.name.empty()) fail("name", "the scene needs a name");
    if (scene_.domain.empty()) fail("domain", "the scene needs a logic domain file (PDDL)");
    objectiveNumbers();
    tables();
    objects();
    supports();
    obstacles();
    robot();
    objectiveCup();
    planner();
    interpenetration();
    robotStart();
  }

 private:
  [[noreturn]] void fail(const std::string& field, const std::string& message) const {
    where_.fail(field, message);
  }

  // "objects[0]" or "objects[0] at line 15", to point at another field in a message.
  std::string ref(const std::string& field) const {
    const int line = where_.locate(field).first;
    return line > 0 ? field + " at line " + std::to_string(line) : field;
  }

  // `who` opens the message where the field alone does not say what it is about (a link of a
  // URDF file).
  void name(const std::string& n, const std::string& field, const char* what,
            const std::string& who = "") {
    if (!isIdentifier(n))
      fail(field, who + what +
                      " name starts with a letter and has only letters, "
                      "digits, '_' and '-' (names become PDDL constants and frame names), got '" +
                      printable(n) + "'");
    const std::string key = lowercase(n);
    if (key == "world") fail(field, who + "'world' is reserved for the world frame");
    if (isLevelName(key))
      fail(field, who + "the name '" + n +
                      "' is reserved: lvl0, lvl1, ... are the depth levels of the tower domain");
    auto [it, fresh] = names_.emplace(key, field);
    if (!fresh)
      fail(field, who + "duplicate name '" + n + "': " + ref(it->second) +
                      " has it already (names are compared ignoring case, as in PDDL)");
  }

  // A length within the range policy (core/magnitudes.hpp).
  void positive(double x, const std::string& field, const std::string& what) {
    if (!(x > 0) || !std::isfinite(x))
      fail(field, what + " must be a positive number of metres, got " + num(x));
    if (const std::string why = magnitudes::lengthProblem(x); !why.empty())
      fail(field, "the " + what + " " + why);
  }

  void positiveSize(const Vec3& s, const std::string& field) {
    for (int k = 0; k < 3; ++k) {
      const std::string f = field + "[" + std::to_string(k) + "]";
      if (!(s[k] > 0) || !std::isfinite(s[k]))
        fail(f, "sizes must be positive numbers of metres, got " + vec(s));
      if (const std::string why = magnitudes::lengthProblem(s[k]); !why.empty())
        fail(f, "a size " + why);
    }
  }

  void point(const Vec3& p, const std::string& field, const char* what,
             const std::string& who = "") {
    if (!finite(p)) fail(field, who + what + " must be finite");
    for (int k = 0; k < 3; ++k)
      if (const std::string why = magnitudes::coordinateProblem(p[k]); !why.empty())
        fail(field + "[" + std::to_string(k) + "]", who + "a coordinate " + why);
  }

  void pose(const Pose& p, const std::string& base, bool upright, const char* what,
            const std::string& who = "") {
    point(p.pos, base + ".position", "position", who);
    const std::string rotField = where_.pick({base + ".quat", base + ".yaw"});
    if (!p.rot.coeffs().allFinite() || std::abs(p.rot.norm() - 1.0) > 1e-6)
      fail(rotField, who + "the rotation quaternion must have unit length");
    if (upright && !isUpright(p.rot))
      fail(rotField, std::string(what) +
                         " stand upright: only a rotation about the vertical z "
                         "axis (yaw) is allowed");
  }

  void objectiveNumbers() {
    const Objective& o = scene_.objective;
    auto check = [&](double x, const char* key, bool strictlyPositive) {
      if (!std::isfinite(x) || x < 0 || (strictlyPositive && x == 0))
        fail(std::string("objective.") + key,
             std::string("must be ") + (strictlyPositive ? "a positive" : "a non-negative") +
                 " number, got " + num(x));
    };
    check(o.supportPrecision, "support_precision", true);
    check(o.spreadWeight, "spread_weight", false);
    check(o.centringWeightSingle, "centring_weight_single", false);
    check(o.centringWeightSeveral, "centring_weight_several", false);
    check(o.supportReward, "support_reward", false);
    check(o.depthReward, "depth_reward", false);
    check(o.heightReward, "height_reward", false);
    check(o.stabilityMargin, "stability_margin", false);
    check(o.clearance, "clearance", false);
    if (o.stabilityMargin > 0.1)
      fail("objective.stability_margin",
           "must be at most 0.1 m (a margin wider than the pieces leaves no support region), got " +
               num(o.stabilityMargin));
    if (o.clearance > 0.05)
      fail("objective.clearance", "must be at most 0.05 m, got " + num(o.clearance));
  }

  void tables() {
    if (scene_.tables.empty())
      fail("tables", "a scene needs at least one table, one of them marked 'build_site: true'");
    int site = -1;
    for (size_t i = 0; i < scene_.tables.size(); ++i) {
      const Table& t = scene_.tables[i];
      const std::string f = "tables[" + std::to_string(i) + "]";
      name(t.name, f + ".name", "a table");
      positiveSize(t.size, f + ".size");
      pose(t.pose, f, true, "tables");
      if (t.buildSite) {
        if (site >= 0)
          fail(f + ".build_site", "a second build site: '" + scene_.tables[site].name + "' (" +
                                      ref("tables[" + std::to_string(site) + "]") +
                                      ") is already the build site; mark exactly one table");
        site = static_cast<int>(i);
      }
    }
    if (site < 0)
      fail("tables",
           "no table is the build site: mark the table the tower is built on with "
           "'build_site: true' (exactly one)");
  }

  void objects() {
    for (size_t i = 0; i < scene_.objects.size(); ++i) {
      const Object& o = scene_.objects[i];
      const std::string f = "objects[" + std::to_string(i) + "]";
      name(o.name, f + ".name", "an object");
      if (o.isRound()) {
        positive(o.radius(), f + ".radius", "radius");
        positive(o.size.y(), f + ".height", "height");
      } else {
        positiveSize(o.size, f + ".size");
        if (o.kind == ObjectKind::kBoard && !(o.size.z() < std::min(o.size.x(), o.size.y())))
          fail(f + ".size[2]", "a board lies flat: its thickness size[2] = " + num(o.size.z()) +
                                   " must be smaller than its length and width");
      }
      if (!o.mesh.empty() && o.kind != ObjectKind::kCup) fail(f + ".mesh", "only cups have a mesh");
      if (o.density < 0 || !std::isfinite(o.density))
        fail(f + ".density", "must be a positive number (kg/m^3), got " + num(o.density));
      if (o.density > 0)
        if (const std::string why = magnitudes::densityProblem(o.density); !why.empty())
          fail(f + ".density", "the density " + why);
      pose(o.pose, f, true, "objects");
    }
    // References and cycles after every name is known (names are unique by now).
    const size_t n = scene_.objects.size();
    for (size_t i = 0; i < n; ++i) objectIndex_.emplace(scene_.objects[i].name, i);
    for (const Table& t : scene_.tables) tableOf_.emplace(t.name, &t);
    for (size_t i = 0; i < n; ++i) {
      const Object& o = scene_.objects[i];
      const std::string f = "objects[" + std::to_string(i) + "].on";
      if (o.on.empty()) fail(f, "every object rests on a table or another object");
      if (o.on == o.name) fail(f, "'" + o.name + "' cannot rest on itself");
      if (!tableOf_.count(o.on) && !objectIndex_.count(o.on)) {
        std::vector<std::string> candidates;
        for (const Table& t : scene_.tables) candidates.push_back(t.name);
        for (const Object& x : scene_.objects) candidates.push_back(x.name);
        const std::string close = closestMatch(o.on, candidates);
        fail(f, "no table or object named '" + printable(o.on) + "'" +
                    (close.empty() ? "" : " (did you mean '" + close + "'?)"));
      }
    }
    // Walk each chain of supports down once (linear time): reaching an object already on the
    // current walk closes a cycle, reported at its first member in scene order.
    std::vector<char> state(n, 0);  // 0 unvisited, 1 on the current walk, 2 ends on a table
    for (size_t i = 0; i < n; ++i) {
      std::vector<size_t> walk;
      for (size_t cur = i;;) {
        if (state[cur] == 2) break;
        if (state[cur] == 1) {
          const auto start = std::find(walk.begin(), walk.end(), cur);
          const size_t first = *std::min_element(start, walk.end());
          std::string chain = scene_.objects[first].name;
          size_t k = first;
          do {
            k = objectIndex_.at(scene_.objects[k].on);
            chain += " -> " + scene_.objects[k].name;
          } while (k != first);
          fail("objects[" + std::to_string(first) + "].on",
               "the 'on' relation has a cycle (" + chain +
                   "): every chain of supports must end on a table");
        }
        state[cur] = 1;
        walk.push_back(cur);
        const auto next = objectIndex_.find(scene_.objects[cur].on);
        if (next == objectIndex_.end()) break;  // a table
        cur = next->second;
      }
      for (size_t k : walk) state[k] = 2;
    }
  }

  // Each object's bottom lies on its supporter's top face and its centre is over that face;
  // objects on the same supporter do not intersect.
  void supports() {
    std::map<std::string, std::vector<size_t>> bySupporter;
    for (size_t i = 0; i < scene_.objects.size(); ++i) {
      const Object& o = scene_.objects[i];
      const std::string f = "objects[" + std::to_string(i) + "]";
      Pose sp;
      double top = 0;
      Vec2 half;        // rectangle half extents of the top face, or
      double disc = 0;  // its radius
      if (const auto t = tableOf_.find(o.on); t != tableOf_.end()) {
        sp = t->second->pose;
        top = 0.5 * t->second->size.z();
        half = 0.5 * t->second->size.head<2>();
      } else {
        const Object* s = &scene_.objects[objectIndex_.at(o.on)];
        sp = s->pose;
        top = 0.5 * s->height();
        if (s->isRound())
          disc = s->radius();
        else
          half = 0.5 * s->size.head<2>();
      }
      const double topZ = sp.pos.z() + top;
      const double expected = topZ + 0.5 * o.height();
      if (std::abs(o.pose.pos.z() - expected) > kSupportTolerance)
        fail(f + ".position[2]",
             "'" + o.name + "' rests on '" + o.on + "', whose top face is at z = " + num(topZ) +
                 ", so its centre must be at z = " + num(expected) + " (half its height above; " +
                 "within 1 mm), got z = " + num(o.pose.pos.z()));
      const Vec3 rel = sp.inverse() * o.pose.pos;
      const bool inside =
          disc > 0 ? std::hypot(rel.x(), rel.y()) <= disc + 1e-9
                   : std::abs(rel.x()) <= half.x() + 1e-9 && std::abs(rel.y()) <= half.y() + 1e-9;
      if (!inside) {
        const std::string face = disc > 0 ? "a disc of radius " + num(disc)
                                          : "+-" + num(half.x()) + " along its x axis and +-" +
                                                num(half.y()) + " along its y axis";
        fail(f + ".position", "the centre of '" + o.name + "' is not over the top face of '" +
                                  o.on + "': it is at (" + num(rel.x()) + ", " + num(rel.y()) +
                                  ") from the centre of '" + o.on + "', whose top face is " + face);
      }
      bySupporter[o.on].push_back(i);
    }
    for (const auto& [supporter, members] : bySupporter) {
      std::vector<Footprint> prints;
      for (size_t i : members) prints.push_back(footprintOf(scene_.objects[i]));
      for (size_t b = 1; b < members.size(); ++b)
        for (size_t a = 0; a < b; ++a)
          if (overlaps(prints[a], prints[b])) {
            const Object& oa = scene_.objects[members[a]];
            const Object& ob = scene_.objects[members[b]];
            const std::string fa = "objects[" + std::to_string(members[a]) + "]";
            fail("objects[" + std::to_string(members[b]) + "].position",
                 "'" + ob.name + "' overlaps '" + oa.name + "' (" + ref(fa) + ") on '" + supporter +
                     "': objects resting on the same thing must not intersect");
          }
    }
  }

  // Every pair of bodies, wherever they rest (the check above sees only neighbours on one
  // supporter: a board on a cylinder could pass through a block on the table), by signed
  // distance with a broad phase. Last: it builds the scene's geometry, so the rest is valid.
  void interpenetration() {
    const OverlapChecker checker(scene_);
    const std::optional<BodyOverlap> o = checker.deepestAtStart();
    if (!o) return;
    const int tables = static_cast<int>(scene_.tables.size());
    const int objects = static_cast<int>(scene_.objects.size());
    auto field = [&](int body) {
      if (body < tables) return "tables[" + std::to_string(body) + "].position";
      if (body < tables + objects) return "objects[" + std::to_string(body - tables) + "].position";
      return "obstacles[" + std::to_string(body - tables - objects) + "]";
    };
    char depth[32];
    std::snprintf(depth, sizeof depth, "%.3g mm", o->depth * 1e3);
    fail(field(o->bodyB), "'" + checker.bodyName(o->bodyB) + "' overlaps '" +
                              checker.bodyName(o->bodyA) + "' (" + ref(field(o->bodyA)) + ") by " +
                              depth + ": bodies must not interpenetrate (more than " +
                              num(kOverlapTolerance * 1e3) + " mm) in the start scene");
  }

  // The robot in its start posture, against the bodies and its own links (overlap.hpp): a
  // robot that starts inside a piece would begin every path of levels 2 and 3 there.
  void robotStart() {
    const std::optional<RobotOverlap> o = robotOverlapAtStart(scene_);
    if (!o) return;
    std::string other = o->otherLink >= 0 ? linkField(static_cast<size_t>(o->otherLink), "") : "";
    if (o->otherLink < 0) {
      for (size_t i = 0; i < scene_.tables.size(); ++i)
        if (scene_.tables[i].name == o->other) other = "tables[" + std::to_string(i) + "].position";
      for (size_t i = 0; i < scene_.objects.size(); ++i)
        if (scene_.objects[i].name == o->other)
          other = "objects[" + std::to_string(i) + "].position";
      for (size_t i = 0; i < scene_.obstacles.size(); ++i)
        if (scene_.obstacles[i].name == o->other) other = "obstacles[" + std::to_string(i) + "]";
    }
    char depth[32];
    std::snprintf(depth, sizeof depth, "%.3g mm", o->depth * 1e3);
    const RobotLink& l = scene_.robot[static_cast<size_t>(o->link)];
    bool given = false;
    for (const RobotLink& x : scene_.robot) given = given || x.start.size() > 0;
    fail(linkField(static_cast<size_t>(o->link), ""),
         linkWho(static_cast<size_t>(o->link)) + "link '" + l.name + "' overlaps '" + o->other +
             "' (" + ref(other) + ") by " + depth + " in the robot's start posture (" +
             (given ? "robot.start" : "q = 0") +
             ", where levels 2 and 3 begin): the robot must start clear of every body and of "
             "its own links (by more than " +
             num(kOverlapTolerance * 1e3) + " mm)");
  }

  bool fromUrdf() const { return !scene_.urdf.empty(); }

  // Where link i's field `sub` ("limits.lower[0]", "shapes[1]", "" for the link) is: robot.
  // links[i].sub for links written in the scene. A robot from a URDF file has no such fields:
  // robot.joint_limits.JOINT.key where the scene set that limit, else robot.urdf.LINK.sub
  // (located at robot.urdf), the link named by its URDF name.
  std::string linkField(size_t i, const std::string& sub) const {
    const std::string tail = sub.empty() ? "" : "." + sub;
    if (!fromUrdf()) return "robot.links[" + std::to_string(i) + "]" + tail;
    const RobotLink& l = scene_.robot[i];
    if (sub.rfind("limits.", 0) == 0 && !l.jointName.empty()) {
      std::string key = sub.substr(7);  // "lower[0]"
      const size_t bracket = key.find('[');
      const std::string base = "robot.joint_limits." + l.jointName + "." + key.substr(0, bracket);
      if (where_.has(base))
        return kin::jointDim(l.joint) == 1 || bracket == std::string::npos
                   ? base
                   : base + key.substr(bracket);
    }
    return "robot.urdf." + l.name + tail;
  }

  // "link 'hand' of panda.urdf: " for a link of a URDF file, "" for a link written here.
  std::string linkWho(size_t i) const {
    if (!fromUrdf()) return "";
    const RobotLink& l = scene_.robot[i];
    std::string s = "link '" + l.name + "'";
    if (!l.jointName.empty()) s += " (joint '" + printable(l.jointName) + "')";
    const std::string file = std::filesystem::path(scene_.urdf.file).filename().string();
    return s + " of " + printable(file, 80) + ": ";
  }

  // robot.start.KEY (a URDF joint's name, or a link's), with [k] for joints of several
  // coordinates.
  std::string startField(size_t i, int k) const {
    const RobotLink& l = scene_.robot[i];
    const std::string f = "robot.start." + (fromUrdf() ? l.jointName : l.name);
    return kin::jointDim(l.joint) > 1 ? f + "[" + std::to_string(k) + "]" : f;
  }

  // The link's start posture: its values (or the neutral ones) finite, a unit quaternion, inside
  // its limits. levels 2 and 3 set out from there.
  void start(size_t i) {
    const RobotLink& l = scene_.robot[i];
    const int dim = kin::jointDim(l.joint);
    const std::string who = linkWho(i);
    if (l.start.size() != 0 && l.start.size() != dim)
      fail(startField(i, 0).substr(0, startField(i, 0).find('[')),
           who + "a " + kin::jointTypeName(l.joint) + " joint has " + std::to_string(dim) +
               " coordinates: its start needs " + std::to_string(dim) + " numbers");
    const bool given = l.start.size() == dim && dim > 0;
    VecX q = VecX::Zero(dim);
    if (l.joint == kin::JointType::kBall) q[0] = 1;
    if (l.joint == kin::JointType::kFree) q[3] = 1;
    if (given) q = l.start;
    for (int k = 0; k < dim; ++k) {
      if (!std::isfinite(q[k])) fail(startField(i, k), who + "a start value must be finite");
      if (const std::string why = magnitudes::coordinateProblem(q[k]); !why.empty())
        fail(startField(i, k), who + "a start value " + why);
    }
    const int quat = l.joint == kin::JointType::kBall   ? 0
                     : l.joint == kin::JointType::kFree ? 3
                                                        : -1;
    if (given && quat >= 0 && std::abs(q.segment(quat, 4).norm() - 1.0) > 1e-6)
      fail(startField(i, quat), who + "the start quaternion [w, x, y, z] must have unit length");
    if (l.lower.size() != dim || dim == 0) return;
    for (int k = 0; k < dim; ++k) {
      if (q[k] >= l.lower[k] && q[k] <= l.upper[k]) continue;
      const std::string range = "[" + num(l.lower[k]) + ", " + num(l.upper[k]) + "]";
      if (given)
        fail(startField(i, k), who + "the start value " + num(q[k]) +
                                   (dim > 1 ? " of coordinate " + std::to_string(k) : "") +
                                   " lies outside the joint's limits " + range);
      if (!fromUrdf())
        fail(linkField(i, std::string(q[k] < l.lower[k] ? "limits.lower[" : "limits.upper[") +
                              std::to_string(k) + "]"),
             "the limits " + range + " of coordinate " + std::to_string(k) +
                 " exclude its start value " + num(q[k]) +
                 " (the robot starts at q = 0, the joint's neutral value, where robot.start "
                 "gives none; place the link with its 'position' and give limits relative to "
                 "it, or give its start in robot.start)");
      const double mid = 0.5 * (l.lower[k] + l.upper[k]);
      char example[32];
      std::snprintf(example, sizeof example, "%.3g", mid);
      fail(where_.pick({"robot.start", "robot.urdf"}),
           who + "the limits " + range + (dim > 1 ? " of coordinate " + std::to_string(k) : "") +
               " exclude its start value " + num(q[k]) +
               " (the joint's neutral value: robot.start gives none for it); give one, e.g. "
               "start: {" +
               printable(l.jointName) + ": " + (dim > 1 ? "[...]" : example) + "}");
    }
  }

  void robot() {
    std::unordered_map<std::string, size_t> index;
    for (size_t i = 0; i < scene_.robot.size(); ++i) index.emplace(scene_.robot[i].name, i);
    for (size_t i = 0; i < scene_.robot.size(); ++i) {
      const RobotLink& l = scene_.robot[i];
      auto f = [&](const std::string& sub) { return linkField(i, sub); };
      const std::string who = linkWho(i);
      name(l.name, f("name"), "a link", who);
      if (l.parent != "world") {
        auto it = index.find(l.parent);
        if (it == index.end()) {
          std::string what = "no link named '" + printable(l.parent) + "'";
          if (scene_.findTable(l.parent) || scene_.findObject(l.parent))
            what = "'" + l.parent + "' is a table or object, not a robot link";
          std::vector<std::string> candidates{"world"};
          for (const RobotLink& x : scene_.robot) candidates.push_back(x.name);
          const std::string close = closestMatch(l.parent, candidates);
          fail(f("parent"), who + what + " (a parent is 'world' or an earlier link" +
                                (close.empty() ? "" : "; did you mean '" + close + "'?") + ")");
        }
        if (it->second >= i)
          fail(f("parent"), who + "link '" + l.parent + "' is listed " +
                                (it->second == i ? "as this very link" : "after this link") +
                                ": list each link after its parent");
      }
      const int dim = kin::jointDim(l.joint);
      if (l.joint == kin::JointType::kHinge || l.joint == kin::JointType::kPrismatic)
        if (!l.axis.allFinite() || l.axis.norm() < 1e-9)
          fail(f("axis"), who + "the joint axis must be a non-zero vector");
      if (l.lower.size() != l.upper.size() || (l.lower.size() != 0 && l.lower.size() != dim))
        fail(f("limits"), who + "a " + kin::jointTypeName(l.joint) + " joint has " +
                              std::to_string(dim) + " coordinates: 'lower' and 'upper' need " +
                              std::to_string(dim) + " numbers each");
      for (int k = 0; k < l.lower.size(); ++k) {
        const std::string idx = "[" + std::to_string(k) + "]";
        for (const auto& [bound, key] : {std::pair{l.lower[k], "lower"}, {l.upper[k], "upper"}})
          if (const std::string why = magnitudes::coordinateProblem(bound);
              std::isfinite(bound) && !why.empty())
            fail(f(std::string("limits.") + key + idx), who + "a limit " + why);
        if (!std::isfinite(l.lower[k]) || !std::isfinite(l.upper[k]) || l.lower[k] > l.upper[k])
          fail(where_.has(f("limits.lower" + idx)) || !where_.has(f("limits.upper" + idx))
                   ? f("limits.lower" + idx)
                   : f("limits.upper" + idx),
               who + "lower[" + std::to_string(k) + "] = " + num(l.lower[k]) + " exceeds upper[" +
                   std::to_string(k) + "] = " + num(l.upper[k]));
      }
      // Rate and effort limits: one positive finite number per coordinate (a rate of 0 would
      // freeze the joint: a fixed joint says that).
      for (const auto& [rate, key] : {std::pair{&l.maxVelocity, "velocity"},
                                      {&l.maxAcceleration, "acceleration"},
                                      {&l.maxEffort, "effort"}}) {
        if (rate->size() != 0 && rate->size() != dim)
          fail(f(std::string("limits.") + key),
               who + "a " + kin::jointTypeName(l.joint) + " joint has " + std::to_string(dim) +
                   " coordinates: '" + key + "' needs " + std::to_string(dim) + " numbers");
        for (int k = 0; k < rate->size(); ++k)
          if (!std::isfinite((*rate)[k]) || !((*rate)[k] > 0) || (*rate)[k] > 1e6)
            fail(f(std::string("limits.") + key + "[" + std::to_string(k) + "]"),
                 who + "a" + (key[0] == 'a' || key[0] == 'e' ? "n " : " ") + key +
                     " limit must be a number in (0, 1e6], got " + num((*rate)[k]));
      }
      start(i);
      pose(l.origin, f(""), false, "links", who);
      for (size_t k = 0; k < l.shapes.size(); ++k)
        shape(l.shapes[k], f("shapes[" + std::to_string(k) + "]"));
      for (size_t k = 0; k < l.visuals.size(); ++k) {
        const std::string v = f("visuals[" + std::to_string(k) + "]");
        shape(l.visuals[k], v);
        const Vec4& c = l.visuals[k].rgba;
        if (!c.allFinite() || c.minCoeff() < 0 || c.maxCoeff() > 1)
          fail(v + ".rgba", who + "each of r, g, b, a lies in [0, 1]");
      }
    }
    for (size_t i = 0; i < scene_.urdf.jointLimits.size(); ++i) {
      const std::string& j = scene_.urdf.jointLimits[i].joint;
      const bool known = std::any_of(
          scene_.robot.begin(), scene_.robot.end(),
          [&](const RobotLink& l) { return l.jointName == j && kin::jointDim(l.joint) > 0; });
      if (!known)
        fail("robot.joint_limits." + j, "no joint with coordinates named '" + printable(j) + "'");
    }
    for (size_t i = 0; i < scene_.disabledCollisions.size(); ++i) {
      const auto& [a, b] = scene_.disabledCollisions[i];
      const std::string f = "robot.disabled_collisions[" + std::to_string(i) + "]";
      for (const std::string* n : {&a, &b})
        if (index.find(*n) == index.end()) {
          std::vector<std::string> candidates;
          for (const RobotLink& x : scene_.robot) candidates.push_back(x.name);
          const std::string close = closestMatch(*n, candidates);
          fail(f, "no link named '" + printable(*n) + "'" +
                      (close.empty() ? "" : " (did you mean '" + close + "'?)"));
        }
      if (a == b) fail(f, "a link is paired with itself ('" + printable(a) + "')");
    }
    const EndEffector& e = scene_.endEffector;
    if (e.link.empty()) return;
    if (index.find(e.link) == index.end()) {
      std::vector<std::string> candidates;
      for (const RobotLink& x : scene_.robot) candidates.push_back(x.name);
      const std::string close = closestMatch(e.link, candidates);
      fail("robot.end_effector.link",
           scene_.robot.empty() ? "an end effector needs a robot: the scene has no links"
                                : "no link named '" + printable(e.link) + "'" +
                                      (close.empty() ? "" : " (did you mean '" + close + "'?)"));
    }
    if (!e.point.allFinite())
      fail("robot.end_effector.point", "the point must be three finite numbers");
    point(e.point, "robot.end_effector.point", "the point");
  }

  // Obstacles: named like everything else, a valid shape, posed in the world (any rotation).
  void obstacles() {
    for (size_t i = 0; i < scene_.obstacles.size(); ++i) {
      const Obstacle& o = scene_.obstacles[i];
      const std::string f = "obstacles[" + std::to_string(i) + "]";
      name(o.name, f + ".name", "an obstacle");
      shape(o.shape, f);
    }
  }

  void shape(const LinkShape& s, const std::string& f) {
    switch (s.type) {
      case geom::ShapeType::kBox:
        positiveSize(s.size, f + ".size");
        break;
      case geom::ShapeType::kCylinder:
        positive(s.size.x(), f + ".radius", "radius");
        positive(s.size.y(), f + ".height", "height");
        break;
      case geom::ShapeType::kSphere:
        positive(s.size.x(), f + ".radius", "radius");
        break;
      case geom::ShapeType::kCapsule:
        positive(s.size.x(), f + ".radius", "radius");
        positive(s.size.y(), f + ".length", "length");
        break;
      case geom::ShapeType::kMesh:
        if (s.mesh.empty()) fail(f + ".mesh", "a mesh shape needs a mesh file");
        if (!s.scale.allFinite() || !(s.scale.minCoeff() > 0))
          fail(f + ".scale", "the scale factors must be positive numbers, got " + vec(s.scale));
        break;
    }
    pose(s.local, f, false, "shapes");
  }

  void objectiveCup() {
    const Objective& o = scene_.objective;
    if (o.type == ObjectiveType::kTower) {
      if (!o.cup.empty()) fail("objective.cup", "'cup' applies to objective type cup_height only");
      return;
    }
    if (!o.cup.empty()) {
      const Object* c = scene_.findObject(o.cup);
      if (!c) fail("objective.cup", "no object named '" + printable(o.cup) + "'");
      if (c->kind != ObjectKind::kCup)
        fail("objective.cup", "'" + o.cup + "' is a " + objectKindName(c->kind) + ", not a cup");
      return;
    }
    const auto cups = scene_.objectsOfKind(ObjectKind::kCup);
    if (cups.size() != 1)
      fail("objective.type", "objective type cup_height needs a cup: the scene has " +
                                 std::to_string(cups.size()) +
                                 " objects of kind cup; name the one to lift with 'cup:'");
  }

  void planner() {
    std::string why, field;
    if (!scene_.planner.IsValid(&why, &field)) fail("planner." + field, why);
    if (!scene_.motion.IsValid(&why, &field)) fail("motion." + field, why);
  }

  const Scene& scene_;
  const SourceMap& where_;
  std::unordered_map<std::string, std::string> names_;  // lowercase name -> field that has it
  std::unordered_map<std::string, size_t> objectIndex_;
  std::unordered_map<std::string, const Table*> tableOf_;
};

}  // namespace

void validate(const Scene& scene, const SourceMap& where) { Validator(scene, where).run(); }

// Levenshtein distance, for "did you mean" hints.
static size_t editDistance(const std::string& a, const std::string& b) {
  std::vector<size_t> row(b.size() + 1);
  for (size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (size_t i = 1; i <= a.size(); ++i) {
    size_t diag = row[0];
    row[0] = i;
    for (size_t j = 1; j <= b.size(); ++j) {
      const size_t up = row[j];
      const size_t cost = std::tolower(static_cast<unsigned char>(a[i - 1])) ==
                                  std::tolower(static_cast<unsigned char>(b[j - 1]))
                              ? 0
                              : 1;
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + cost});
      diag = up;
    }
  }
  return row[b.size()];
}

std::string closestMatch(const std::string& word, const std::vector<std::string>& candidates) {
  std::string best;
  size_t bestDistance = std::max<size_t>(2, word.size() / 3) + 1;
  for (const std::string& c : candidates) {
    const size_t d = editDistance(word, c);
    if (d < bestDistance) {
      bestDistance = d;
      best = c;
    }
  }
  return best;
}

}  // namespace detail

void validateScene(const Scene& scene) { detail::validate(scene, detail::SourceMap()); }

}  // namespace lgp::scene
