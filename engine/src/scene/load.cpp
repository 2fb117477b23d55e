// Scene loading: the only file that includes yaml-cpp. It checks syntax, fields and types,
// resolves and reads the files a scene names (domain, meshes), and leaves the semantic checks
// to validate.cpp, handing it the position of every field.
#include <yaml-cpp/depthguard.h>
#include <yaml-cpp/yaml.h>

#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>

#include "lgp/core/error.hpp"
#include "lgp/core/file.hpp"
#include "lgp/core/input_file.hpp"
#include "lgp/scene/limits.hpp"
#include "lgp/scene/urdf.hpp"
#include "lgp/search/worker_pool.hpp"
#include "source_map.hpp"
#include "unclosed_quote.hpp"

namespace lgp::scene {
namespace {

namespace fs = std::filesystem;

// A node with where it is: its field path and the mark to report (the value's own, or its
// key's where the value is empty, since yaml-cpp marks an empty value at the next token).
struct Value {
  YAML::Node node;
  YAML::Mark mark;
  std::string path;
};

std::string describe(const YAML::Node& n) {
  switch (n.Type()) {
    case YAML::NodeType::Null:
    case YAML::NodeType::Undefined:
      return "nothing";
    case YAML::NodeType::Sequence:
      return "a list";
    case YAML::NodeType::Map:
      return "a map";
    case YAML::NodeType::Scalar:
      break;
  }
  const std::string s = printable(n.Scalar(), 37);
  return (n.Tag() == "!" ? "the quoted string \"" : "'") + s + (n.Tag() == "!" ? "\"" : "'");
}

std::string joinKeys(const std::vector<std::string>& keys) {
  std::string s;
  for (const std::string& k : keys) s += (s.empty() ? "" : ", ") + k;
  return s;
}

class Parser;

// The entries of a map node, checked against the fields it may have.
class Map {
 public:
  const Value* get(const std::string& key) const {
    for (const auto& [k, v] : entries_)
      if (k == key) return &v;
    return nullptr;
  }
  const std::string& path() const { return self_.path; }
  const YAML::Mark& mark() const { return self_.mark; }
  std::string field(const std::string& key) const {
    return self_.path.empty() ? key : self_.path + "." + key;
  }

 private:
  friend class Parser;
  Value self_;
  std::vector<std::pair<std::string, Value>> entries_;
  std::vector<YAML::Mark> keyMarks_;  // per entry: where its key is
};

const std::vector<std::string> kRootKeys = {"name",      "domain", "objective", "tables", "objects",
                                            "obstacles", "robot",  "planner",   "motion"};
const std::vector<std::string> kObjectiveKeys = {"type",
                                                 "support_precision",
                                                 "spread_weight",
                                                 "centring_weight_single",
                                                 "centring_weight_several",
                                                 "support_reward",
                                                 "depth_reward",
                                                 "height_reward",
                                                 "cup",
                                                 "formulation",
                                                 "stability_margin",
                                                 "clearance"};
const std::vector<std::string> kTableKeys = {"name", "size", "position",
                                             "yaw",  "quat", "build_site"};
const std::vector<std::string> kObjectKeys = {
    "name", "kind", "size", "radius", "height", "position", "yaw", "quat", "on", "mesh", "density"};
const std::vector<std::string> kRobotKeys = {
    "links", "urdf", "base_pose", "end_effector", "joint_limits", "start", "disabled_collisions"};
const std::vector<std::string> kEffectorKeys = {"link", "point", "quat"};
const std::vector<std::string> kPoseKeys = {"position", "yaw", "quat"};
const std::vector<std::string> kLinkKeys = {"name", "parent", "joint",    "joint_name",
                                            "axis", "limits", "position", "yaw",
                                            "quat", "shapes", "visuals"};
const std::vector<std::string> kLimitKeys = {"lower", "upper", "velocity", "acceleration",
                                             "effort"};
const std::vector<std::string> kShapeKeys = {"type", "size",  "radius",   "height", "length",
                                             "mesh", "scale", "position", "yaw",    "quat"};
const std::vector<std::string> kVisualKeys = {"type",   "size", "radius", "height",
                                              "length", "mesh", "scale",  "position",
                                              "yaw",    "quat", "rgba"};
const std::vector<std::string> kObstacleKeys = {"name",     "type",   "size", "radius",
                                                "height",   "length", "mesh", "scale",
                                                "position", "yaw",    "quat"};
const std::vector<std::string> kMotionKeys = {"approach_slices", "approach_height",
                                              "approach_lateral"};
const std::vector<std::string> kPlannerKeys = {"rollouts", "seed", "threads", "seconds",
                                               "max_depth"};

class Parser {
 public:
  explicit Parser(const std::string& file) : file_(file), where_(file) {
    std::error_code ec;
    dir_ = fs::absolute(fs::path(file).parent_path(), ec).lexically_normal();
  }

  Scene parse(const std::string& yaml) {
    checkText(yaml, file_, kMaxSceneBytes);
    YAML::Node root;
    try {
      root = YAML::Load(yaml);
    } catch (const YAML::DeepRecursion& e) {
      fail(e.mark, "", nestingMessage());
    } catch (const YAML::Exception& e) {
      // yaml-cpp's message for a quote left open is misleading ("end of map not found").
      if (const auto open = detail::findUnclosedQuote(yaml))
        throw InputError(file_, open->line, open->column, "", unclosedQuoteMessage(*open));
      fail(e.mark, "", "malformed YAML: " + e.msg);
    }
    // yaml-cpp 0.7 reads a double quote left open as a string to the end of the file.
    if (const auto open = detail::findUnclosedQuote(yaml); open && open->runsOver == 0)
      throw InputError(file_, open->line, open->column, "", unclosedQuoteMessage(*open));
    checkShape(root);
    if (root.IsNull() || !root.IsDefined())
      throw InputError(file_, 1, 1, "",
                       "the scene is empty: expected a map with the fields " + joinKeys(kRootKeys));
    Value top{root, root.Mark(), ""};
    if (!root.IsMap()) fail(top, "expected a map with the fields " + joinKeys(kRootKeys));
    const Map m = map(top, kRootKeys, "");

    Scene s;
    s.name = name(need(m, "name", "the scene's name"));
    s.domain = domainFile(need(m, "domain",
                               "the logic domain file (PDDL), e.g. "
                               "../domains/tower.pddl"));
    if (const Value* v = m.get("objective")) s.objective = objective(*v);
    for (const Value& v : sequence(need(m, "tables", "a list of tables"), kMaxTables, "tables"))
      s.tables.push_back(table(v));
    if (const Value* v = m.get("objects"))
      for (const Value& o : sequence(*v, kMaxObjects, "objects")) s.objects.push_back(object(o));
    if (const Value* v = m.get("obstacles"))
      for (const Value& o : sequence(*v, kMaxObstacles, "obstacles"))
        s.obstacles.push_back(obstacle(o));
    if (const Value* v = m.get("robot")) robot(*v, s);
    if (const Value* v = m.get("planner")) s.planner = planner(*v);
    if (const Value* v = m.get("motion")) s.motion = motion(*v);
    detail::validate(s, where_);
    return s;
  }

 private:
  [[noreturn]] void fail(const YAML::Mark& mk, const std::string& field,
                         const std::string& message) const {
    const bool known = !mk.is_null() && mk.line >= 0;
    throw InputError(file_, known ? mk.line + 1 : 0, known ? mk.column + 1 : 0, field, message);
  }
  [[noreturn]] void fail(const Value& v, const std::string& message) const {
    fail(v.mark, v.path, message);
  }

  static std::string nestingMessage() {
    return "the YAML is nested more than " + std::to_string(kMaxYamlNesting) +
           " maps or lists deep here (the nesting limit of the scene reader)";
  }
  static std::string unclosedQuoteMessage(const detail::OpenQuote& q) {
    if (q.runsOver == 0) return "this quoted string is never closed (a quote is missing)";
    return "this quoted string is probably not closed where it should be: it runs on over line " +
           std::to_string(q.runsOver) + ", which looks like a new field (a quote is missing)";
  }

  // Depth and size of the document, iteratively (aliases are walked where they point, so the
  // count also bounds what an alias bomb expands to).
  void checkShape(const YAML::Node& root) const {
    std::vector<std::pair<YAML::Node, int>> stack{{root, 1}};
    std::size_t values = 0;
    while (!stack.empty()) {
      const auto [n, depth] = stack.back();
      stack.pop_back();
      if (++values > kMaxYamlValues)
        fail(n.Mark(), "",
             "the YAML has more than " + std::to_string(kMaxYamlValues) +
                 " values (aliases expanded; the size limit of the scene reader)");
      if (!n.IsMap() && !n.IsSequence()) continue;
      if (depth > kMaxYamlNesting) fail(n.Mark(), "", nestingMessage());
      for (const auto& item : n) {
        if (n.IsMap()) {
          stack.emplace_back(item.first, depth + 1);
          stack.emplace_back(item.second, depth + 1);
        } else {
          stack.emplace_back(item, depth + 1);
        }
      }
    }
  }

  void record(const Value& v) {
    if (!v.mark.is_null() && v.mark.line >= 0)
      where_.add(v.path, v.mark.line + 1, v.mark.column + 1);
  }

  // `anyKey`: the keys are names (robot.start, robot.joint_limits), not fields.
  Map map(const Value& v, const std::vector<std::string>& known, const char* what,
          bool anyKey = false) {
    if (!v.node.IsMap())
      fail(v, std::string("expected ") + (*what ? what : "a map") +
                  (anyKey ? std::string() : " with the fields " + joinKeys(known)) + ", got " +
                  describe(v.node));
    Map m;
    m.self_ = v;
    record(v);
    for (const auto& kv : v.node) {
      const YAML::Node& key = kv.first;
      if (!key.IsScalar())
        fail(key.Mark(), v.path, "a field name must be a plain word, got " + describe(key));
      const std::string k = key.Scalar();
      const std::string fieldPath = m.field(k);
      if (m.get(k)) {
        const int first = where_.locate(fieldPath).first;
        fail(key.Mark(), fieldPath,
             "duplicate field '" + printable(k) + "'" +
                 (first > 0 ? " (first given at line " + std::to_string(first) + ")" : ""));
      }
      if (!anyKey && std::find(known.begin(), known.end(), k) == known.end()) {
        const std::string close = detail::closestMatch(k, known);
        fail(key.Mark(), fieldPath,
             "unknown field '" + printable(k) + "'" +
                 (close.empty() ? "" : " (did you mean '" + close + "'?)") +
                 "; known fields here: " + joinKeys(known));
      }
      const YAML::Node& val = kv.second;
      const bool empty = val.IsNull() || val.Mark().is_null();
      Value entry{val, empty ? key.Mark() : val.Mark(), fieldPath};
      record(entry);
      m.entries_.emplace_back(k, entry);
      m.keyMarks_.push_back(key.Mark());
    }
    return m;
  }

  Value need(const Map& m, const std::string& key, const std::string& what) {
    if (const Value* v = m.get(key)) return *v;
    fail(m.mark(), m.field(key), "missing required field '" + key + "': " + what);
  }

  std::vector<Value> sequence(const Value& v) {
    if (!v.node.IsSequence())
      fail(v, "expected a list (- item per line, or [a, b]), got " + describe(v.node));
    std::vector<Value> out;
    size_t i = 0;
    for (const auto& item : v.node) {
      Value e{item, item.Mark().is_null() ? v.mark : item.Mark(),
              v.path + "[" + std::to_string(i++) + "]"};
      record(e);
      out.push_back(e);
    }
    return out;
  }

  const std::string& scalar(const Value& v, const char* expected) {
    if (!v.node.IsScalar())
      fail(v, std::string("expected ") + expected + ", got " + describe(v.node));
    return v.node.Scalar();
  }

  std::string text(const Value& v) {
    const std::string& s = scalar(v, "a text");
    if (s.empty()) fail(v, "expected a non-empty text");
    return s;
  }

  // A name (scene, table, object, obstacle, link): a text of at most kMaxNameLength characters.
  std::string name(const Value& v) {
    std::string s = text(v);
    if (s.size() > kMaxNameLength)
      fail(v, "the name is " + std::to_string(s.size()) + " characters long; the limit is " +
                  std::to_string(kMaxNameLength));
    return s;
  }

  // A list of at most `limit` items, e.g. the objects.
  std::vector<Value> sequence(const Value& v, int limit, const char* what) {
    if (v.node.IsSequence() && v.node.size() > static_cast<std::size_t>(limit)) {
      const YAML::Node extra = v.node[static_cast<std::size_t>(limit)];
      fail(extra.Mark().is_null() ? v.mark : extra.Mark(),
           v.path + "[" + std::to_string(limit) + "]",
           "too many " + std::string(what) + ": " + std::to_string(v.node.size()) +
               "; the limit is " + std::to_string(limit));
    }
    return sequence(v);
  }

  double number(const Value& v) {
    const std::string& s = scalar(v, "a number");
    if (v.node.Tag() == "!")
      fail(v, "expected a number, got " + describe(v.node) + " (remove the quotes)");
    const char* b = s.data();
    const char* e = s.data() + s.size();
    if (b != e && *b == '+') ++b;
    double x = 0;
    const auto r = std::from_chars(b, e, x);
    if (r.ec != std::errc() || r.ptr != e || !std::isfinite(x))
      fail(v, "expected a number, got " + describe(v.node));
    return x;
  }

  int64_t integer(const Value& v, int64_t lo, int64_t hi, const char* what) {
    const std::string& s = scalar(v, what);
    const char* b = s.data();
    const char* e = s.data() + s.size();
    if (b != e && *b == '+') ++b;
    int64_t x = 0;
    const auto r = std::from_chars(b, e, x);
    if (v.node.Tag() == "!" || r.ec != std::errc() || r.ptr != e || x < lo || x > hi)
      fail(v, std::string("expected ") + what + ", got " + describe(v.node));
    return x;
  }

  uint64_t unsignedInteger(const Value& v, const char* what) {
    const std::string& s = scalar(v, what);
    uint64_t x = 0;
    const auto r = std::from_chars(s.data(), s.data() + s.size(), x);
    if (v.node.Tag() == "!" || r.ec != std::errc() || r.ptr != s.data() + s.size())
      fail(v, std::string("expected ") + what + ", got " + describe(v.node));
    return x;
  }

  bool boolean(const Value& v) {
    const std::string& s = scalar(v, "true or false");
    if (v.node.Tag() != "!") {
      if (s == "true" || s == "True" || s == "TRUE") return true;
      if (s == "false" || s == "False" || s == "FALSE") return false;
    }
    fail(v, "expected true or false, got " + describe(v.node));
  }

  VecX numbers(const Value& v, int n, const char* shape) {
    if (!v.node.IsSequence())
      fail(v, "expected a list of " + std::to_string(n) + " numbers " + shape + ", got " +
                  describe(v.node));
    const std::vector<Value> items = sequence(v);
    if (static_cast<int>(items.size()) != n)
      fail(v, "expected a list of " + std::to_string(n) + " numbers " + shape + ", got " +
                  std::to_string(items.size()) + " number" + (items.size() == 1 ? "" : "s"));
    VecX x(n);
    for (int i = 0; i < n; ++i) x[i] = number(items[i]);
    return x;
  }

  Vec3 vec3(const Value& v, const char* shape) { return numbers(v, 3, shape); }

  // position (optional where `positionRequired` is false), then yaw or quat (optional).
  Pose pose(const Map& m, bool positionRequired) {
    Pose p;
    if (const Value* v = m.get("position"))
      p.pos = vec3(*v, "[x, y, z] in metres");
    else if (positionRequired)
      need(m, "position", "the centre [x, y, z] in metres, world frame");
    const Value* yaw = m.get("yaw");
    const Value* quat = m.get("quat");
    if (yaw && quat) fail(*quat, "give either 'yaw' or 'quat', not both");
    if (yaw) p.rot = Pose::fromXYZYaw(Vec3::Zero(), number(*yaw)).rot;
    if (quat) {
      const VecX q = numbers(*quat, 4, "[w, x, y, z]");
      const double n2 = q.squaredNorm();
      if (!(n2 > 1e-18)) fail(*quat, "the quaternion [w, x, y, z] must not be zero");
      p.rot = quatFromWxyz(Vec4(q));
      // Keep a unit quaternion bit for bit, so that a written scene reads back equal.
      if (std::abs(n2 - 1.0) > 1e-12) p.rot.normalize();
    }
    return p;
  }

  fs::path resolve(const std::string& p) const {
    const fs::path path(p);
    return (path.is_absolute() ? path : dir_ / path).lexically_normal();
  }

  std::string domainFile(const Value& v) {
    const fs::path p = resolve(text(v));
    // Named for what it is; a FIFO is never opened (that would block until a writer comes).
    const std::string is = describeNonRegularFile(p.string());
    if (is == "does not exist")
      fail(v, "the domain file '" + printable(p.string(), 200) +
                  "' does not exist (relative paths start at the scene file's directory)");
    if (!is.empty()) fail(v, "the domain file '" + printable(p.string(), 200) + "' " + is);
    std::ifstream in(p);
    if (!in) fail(v, "the domain file '" + printable(p.string(), 200) + "' cannot be read");
    return p.string();
  }

  std::string meshFile(const Value& v, std::shared_ptr<const geom::TriangleMesh>* data,
                       const Vec3& scale = Vec3::Ones()) {
    const fs::path p = resolve(text(v));
    try {
      *data = geom::loadMesh(p.string(), scale);
    } catch (const InputError& e) {
      fail(v, "cannot load the mesh '" + p.string() + "': " + e.message() +
                  " (relative paths start at the scene file's directory)");
    }
    return p.string();
  }

  void forbid(const Map& m, const std::string& key, const std::string& why) {
    if (const Value* v = m.get(key)) fail(*v, "'" + key + "' does not apply here: " + why);
  }

  Objective objective(const Value& v) {
    const Map m = map(v, kObjectiveKeys, "the objective: a map");
    Objective o;
    const Value type = need(m, "type", "tower or cup_height");
    const std::string t = text(type);
    if (t == "tower")
      o.type = ObjectiveType::kTower;
    else if (t == "cup_height")
      o.type = ObjectiveType::kCupHeight;
    else {
      const std::string close = detail::closestMatch(t, {"tower", "cup_height"});
      fail(type, "unknown objective type '" + printable(t) + "'" +
                     (close.empty() ? "" : " (did you mean '" + close + "'?)") +
                     "; expected tower or cup_height");
    }
    auto read = [&](const char* key, double* x) {
      if (const Value* e = m.get(key)) *x = number(*e);
    };
    read("support_precision", &o.supportPrecision);
    read("spread_weight", &o.spreadWeight);
    read("centring_weight_single", &o.centringWeightSingle);
    read("centring_weight_several", &o.centringWeightSeveral);
    read("support_reward", &o.supportReward);
    if (const Value* e = m.get("formulation")) {
      const std::string f = text(*e);
      if (f == "stable")
        o.formulation = Formulation::kStable;
      else if (f == "paper")
        o.formulation = Formulation::kPaper;
      else {
        const std::string close = detail::closestMatch(f, {"stable", "paper"});
        fail(*e, "unknown formulation '" + printable(f) + "'" +
                     (close.empty() ? "" : " (did you mean '" + close + "'?)") +
                     "; expected stable or paper");
      }
    }
    read("stability_margin", &o.stabilityMargin);
    read("clearance", &o.clearance);
    if (o.type == ObjectiveType::kTower) {
      read("depth_reward", &o.depthReward);
      forbid(m, "height_reward", "it belongs to objective type cup_height");
      forbid(m, "cup", "it belongs to objective type cup_height");
    } else {
      forbid(m, "depth_reward", "it belongs to objective type tower");
      read("height_reward", &o.heightReward);
      if (const Value* e = m.get("cup")) o.cup = text(*e);
    }
    return o;
  }

  Table table(const Value& v) {
    const Map m = map(v, kTableKeys, "a table: a map");
    Table t;
    t.name = name(need(m, "name", "the table's name"));
    t.size = vec3(need(m, "size", "the box size [sx, sy, sz] in metres"), "[sx, sy, sz] in metres");
    t.pose = pose(m, true);
    if (const Value* e = m.get("build_site")) t.buildSite = boolean(*e);
    return t;
  }

  Object object(const Value& v) {
    const Map m = map(v, kObjectKeys, "an object: a map");
    Object o;
    o.name = name(need(m, "name", "the object's name"));
    const Value kind = need(m, "kind", "block, cylinder, board or cup");
    const std::string k = text(kind);
    if (!parseObjectKind(k, &o.kind)) {
      const std::string close = detail::closestMatch(k, {"block", "cylinder", "board", "cup"});
      fail(kind, "unknown object kind '" + printable(k) + "'" +
                     (close.empty() ? "" : " (did you mean '" + close + "'?)") +
                     "; expected block, cylinder, board or cup");
    }
    const std::string kindName = objectKindName(o.kind);
    if (o.isRound()) {
      forbid(m, "size", "a " + kindName + " has 'radius' and 'height'");
      const double r = number(need(m, "radius", "the radius in metres"));
      const double h = number(need(m, "height", "the height in metres"));
      o.size = Vec3(r, h, 0);
    } else {
      forbid(m, "radius", "a " + kindName + " has 'size: [sx, sy, sz]'");
      forbid(m, "height", "a " + kindName + " has 'size: [sx, sy, sz]'");
      o.size =
          vec3(need(m, "size", "the box size [sx, sy, sz] in metres"), "[sx, sy, sz] in metres");
    }
    if (const Value* e = m.get("mesh")) {
      if (o.kind != ObjectKind::kCup) fail(*e, "only cups have a mesh");
      o.mesh = meshFile(*e, &o.meshData);
    }
    if (const Value* e = m.get("density")) {
      o.density = number(*e);
      if (!(o.density > 0) || !std::isfinite(o.density))
        fail(*e, "the density must be a positive number (kg/m^3)");
    }
    o.pose = pose(m, true);
    o.on = text(need(m, "on", "the table or object it rests on"));
    return o;
  }

  // robot: {links: [...]} or {urdf: FILE, base_pose, joint_limits}, then end_effector and start.
  void robot(const Value& v, Scene& s) {
    const Map m = map(v, kRobotKeys, "the robot: a map");
    const Value* links = m.get("links");
    const Value* urdf = m.get("urdf");
    if (links && urdf)
      fail(*urdf,
           "give either 'links' (the chain written here) or 'urdf' (a robot from a URDF file), "
           "not both");
    if (links) {
      forbid(m, "base_pose",
             "it places a robot from a URDF file (urdf:); a link's position places it");
      forbid(m, "joint_limits",
             "it sets the limits of a URDF file's joints (urdf:); a link has its own 'limits'");
      for (const Value& l : sequence(*links, kMaxRobotLinks, "links")) s.robot.push_back(link(l));
    } else if (urdf) {
      s.urdf.file = urdfFile(*urdf);
      if (const Value* b = m.get("base_pose"))
        s.urdf.basePose = pose(map(*b, kPoseKeys, "base_pose: a map"), false);
      s.robot = loadUrdf(s.urdf.file, s.urdf.basePose);
      if (const Value* l = m.get("joint_limits")) jointLimits(*l, s);
    } else {
      need(m, "links", "the list of links, parents first, or 'urdf: FILE' (a URDF file)");
    }
    if (const Value* ev = m.get("end_effector")) {
      const Map em = map(*ev, kEffectorKeys, "end_effector: a map");
      s.endEffector.link = text(need(em, "link", "the robot link that holds the end effector"));
      s.endEffector.point =
          vec3(need(em, "point", "the grasp point [x, y, z] in the link frame"), "[x, y, z]");
      if (em.get("quat")) s.endEffector.rotation = pose(em, false).rot;
    }
    if (const Value* st = m.get("start")) start(*st, s);
    if (const Value* d = m.get("disabled_collisions"))
      for (const Value& pair :
           sequence(*d, kMaxRobotLinks * kMaxRobotLinks, "disabled_collisions")) {
        const std::vector<Value> names = sequence(pair, 2, "a pair");
        if (names.size() != 2) fail(pair, "a pair of link names [a, b] is expected");
        s.disabledCollisions.emplace_back(text(names[0]), text(names[1]));
      }
  }

  std::string urdfFile(const Value& v) {
    const fs::path p = resolve(text(v));
    const std::string is = describeNonRegularFile(p.string());
    if (is == "does not exist")
      fail(v, "the URDF file '" + printable(p.string(), 200) +
                  "' does not exist (relative paths start at the scene file's directory)");
    if (!is.empty()) fail(v, "the URDF file '" + printable(p.string(), 200) + "' " + is);
    return p.string();
  }

  // A number for a joint of one coordinate, else a list of one number per coordinate.
  VecX coordinates(const Value& v, int dim, const std::string& shape) {
    if (dim == 1 && v.node.IsScalar()) return VecX::Constant(1, number(v));
    return numbers(v, dim, shape.c_str());
  }

  // The link that a robot.start or robot.joint_limits key names: a URDF joint's name (a robot
  // from a URDF file) or a link's name (links written here).
  RobotLink& linkNamed(Scene& s, const std::string& key, const Value& at, bool byJoint) {
    // `at` is the key (its name is what is wrong here), with the entry's field path.
    std::vector<std::string> names;
    for (RobotLink& l : s.robot) {
      const std::string& n = byJoint ? l.jointName : l.name;
      if (n == key) {
        if (kin::jointDim(l.joint) == 0)
          fail(at, std::string(byJoint ? "joint '" : "link '") + printable(key) +
                       (byJoint ? "' is fixed in the robot (a fixed joint, or a mimic joint, "
                                  "which is fixed at its offset): it has no coordinates"
                                : "' has a fixed joint: it has no coordinates"));
        return l;
      }
      if (!n.empty() && kin::jointDim(l.joint) > 0) names.push_back(n);
    }
    const std::string close = detail::closestMatch(key, names);
    fail(at, std::string(byJoint ? "no joint named '" : "no link named '") + printable(key) + "'" +
                 (byJoint ? " in " + printable(s.urdf.file, 200) : std::string()) +
                 (close.empty() ? "" : " (did you mean '" + close + "'?)") +
                 (byJoint ? "; keys here are the URDF's joint names" : ""));
  }

  // robot.joint_limits: {JOINT: {lower, upper, velocity, acceleration, effort}}, MoveIt style.
  void jointLimits(const Value& v, Scene& s) {
    const Map m = map(v, {}, "joint_limits: a map from URDF joint names to limits", true);
    for (size_t i = 0; i < m.entries_.size(); ++i) {
      const auto& [key, value] = m.entries_[i];
      RobotLink& l = linkNamed(s, key, Value{value.node, m.keyMarks_[i], value.path}, true);
      const int dim = kin::jointDim(l.joint);
      const Map lm = map(value, kLimitKeys, "the joint's limits: a map");
      const std::string shape = dim == 1 ? "(or one number: the joint has one coordinate)"
                                         : "(one per coordinate of the " +
                                               std::string(kin::jointTypeName(l.joint)) + " joint)";
      JointLimitOverride o;
      o.joint = key;
      const Value* lower = lm.get("lower");
      const Value* upper = lm.get("upper");
      if (lower) o.lower = coordinates(*lower, dim, shape);
      if (upper) o.upper = coordinates(*upper, dim, shape);
      if ((lower == nullptr) != (upper == nullptr) && l.lower.size() == 0)
        fail(lower ? *lower : *upper,
             "joint '" + printable(key) +
                 "' has no position limits in the URDF: give 'lower' and 'upper' together");
      if (const Value* e = lm.get("velocity")) o.velocity = coordinates(*e, dim, shape);
      if (const Value* e = lm.get("acceleration")) o.acceleration = coordinates(*e, dim, shape);
      if (const Value* e = lm.get("effort")) o.effort = coordinates(*e, dim, shape);
      if (o.lower.size()) l.lower = o.lower;
      if (o.upper.size()) l.upper = o.upper;
      if (o.velocity.size()) l.maxVelocity = o.velocity;
      if (o.acceleration.size()) l.maxAcceleration = o.acceleration;
      if (o.effort.size()) l.maxEffort = o.effort;
      s.urdf.jointLimits.push_back(std::move(o));
    }
  }

  // robot.start: {JOINT or LINK: value or [values]}; quaternions normalized as poses are.
  void start(const Value& v, Scene& s) {
    const bool byJoint = !s.urdf.empty();
    const Map m = map(v, {},
                      byJoint ? "start: a map from URDF joint names to start values"
                              : "start: a map from link names to start values",
                      true);
    for (size_t i = 0; i < m.entries_.size(); ++i) {
      const auto& [key, value] = m.entries_[i];
      RobotLink& l = linkNamed(s, key, Value{value.node, m.keyMarks_[i], value.path}, byJoint);
      const int dim = kin::jointDim(l.joint);
      const std::string shape =
          dim == 1 ? "(or one number: the joint has one coordinate)"
                   : "(the " + std::string(kin::jointTypeName(l.joint)) + " joint's coordinates" +
                         (l.joint == kin::JointType::kBall   ? ": a quaternion [w, x, y, z])"
                          : l.joint == kin::JointType::kFree ? ": x, y, z, then a quaternion)"
                                                             : ")");
      VecX q = coordinates(value, dim, shape);
      const int quat = l.joint == kin::JointType::kBall   ? 0
                       : l.joint == kin::JointType::kFree ? 3
                                                          : -1;
      if (quat >= 0) {
        const double n2 = q.segment(quat, 4).squaredNorm();
        if (!(n2 > 1e-18)) fail(value, "the start quaternion [w, x, y, z] must not be zero");
        // Keep a unit quaternion bit for bit, so that a written scene reads back equal.
        if (std::abs(n2 - 1.0) > 1e-12) q.segment(quat, 4) /= std::sqrt(n2);
      }
      l.start = q;
    }
  }

  RobotLink link(const Value& v) {
    const Map m = map(v, kLinkKeys, "a link: a map");
    RobotLink l;
    l.name = name(need(m, "name", "the link's name"));
    if (const Value* e = m.get("parent")) l.parent = text(*e);
    if (const Value* e = m.get("joint_name")) l.jointName = text(*e);
    const Value joint =
        need(m, "joint", "fixed, hinge, prismatic, trans3, transXYPhi, ball or free");
    const std::string j = text(joint);
    static const kin::JointType kTypes[] = {kin::JointType::kFixed,      kin::JointType::kHinge,
                                            kin::JointType::kPrismatic,  kin::JointType::kTrans3,
                                            kin::JointType::kTransXYPhi, kin::JointType::kBall,
                                            kin::JointType::kFree};
    bool found = false;
    std::vector<std::string> names;
    for (kin::JointType t : kTypes) {
      names.push_back(kin::jointTypeName(t));
      if (j == kin::jointTypeName(t)) {
        l.joint = t;
        found = true;
      }
    }
    if (!found) {
      const std::string close = detail::closestMatch(j, names);
      fail(joint, "unknown joint type '" + printable(j) + "'" +
                      (close.empty() ? "" : " (did you mean '" + close + "'?)") + "; expected " +
                      joinKeys(names));
    }
    const bool axial = l.joint == kin::JointType::kHinge || l.joint == kin::JointType::kPrismatic;
    if (const Value* e = m.get("axis")) {
      if (!axial) fail(*e, "'axis' applies to hinge and prismatic joints only");
      l.axis = vec3(*e, "[x, y, z]");
    } else if (axial) {
      need(m, "axis", "the joint axis [x, y, z] in the origin frame");
    }
    if (const Value* e = m.get("limits")) {
      const int dim = kin::jointDim(l.joint);
      if (dim == 0) fail(*e, "a fixed joint has no coordinates to limit");
      const Map lm = map(*e, kLimitKeys, "limits: a map");
      const std::string shape =
          "(one per coordinate of the " + std::string(kin::jointTypeName(l.joint)) + " joint)";
      // Position limits come as a pair; the rate limits on their own.
      if (lm.get("lower") || lm.get("upper") ||
          (!lm.get("velocity") && !lm.get("acceleration") && !lm.get("effort"))) {
        l.lower = numbers(need(lm, "lower", "the lower limits"), dim, shape.c_str());
        l.upper = numbers(need(lm, "upper", "the upper limits"), dim, shape.c_str());
      }
      if (const Value* r = lm.get("velocity")) l.maxVelocity = numbers(*r, dim, shape.c_str());
      if (const Value* r = lm.get("acceleration"))
        l.maxAcceleration = numbers(*r, dim, shape.c_str());
      if (const Value* r = lm.get("effort")) l.maxEffort = numbers(*r, dim, shape.c_str());
    }
    l.origin = pose(m, false);
    if (const Value* e = m.get("shapes"))
      for (const Value& s : sequence(*e)) l.shapes.push_back(linkShape(s));
    if (const Value* e = m.get("visuals"))
      for (const Value& s : sequence(*e)) l.visuals.push_back(visual(s));
    return l;
  }

  LinkShape linkShape(const Value& v) {
    return shapeFields(map(v, kShapeKeys, "a shape: a map"), false);
  }

  // A link's visual: a shape drawn, never collided, with an optional colour.
  LinkShape visual(const Value& v) {
    const Map m = map(v, kVisualKeys, "a visual: a map");
    LinkShape s = shapeFields(m, false);
    if (const Value* e = m.get("rgba")) s.rgba = numbers(*e, 4, "[r, g, b, a], each in [0, 1]");
    return s;
  }

  Obstacle obstacle(const Value& v) {
    const Map m = map(v, kObstacleKeys, "an obstacle: a map");
    Obstacle o;
    o.name = name(need(m, "name", "the obstacle's name"));
    o.shape = shapeFields(m, true);
    return o;
  }

  // The fields of a shape (a link's, or an obstacle's with its required world position).
  LinkShape shapeFields(const Map& m, bool positionRequired) {
    LinkShape s;
    const Value type = need(m, "type", "box, cylinder, sphere, capsule or mesh");
    const std::string t = text(type);
    const std::vector<std::string> names = {"box", "cylinder", "sphere", "capsule", "mesh"};
    const auto it = std::find(names.begin(), names.end(), t);
    if (it == names.end()) {
      const std::string close = detail::closestMatch(t, names);
      fail(type, "unknown shape type '" + printable(t) + "'" +
                     (close.empty() ? "" : " (did you mean '" + close + "'?)") +
                     "; expected box, cylinder, sphere, capsule or mesh");
    }
    s.type = static_cast<geom::ShapeType>(it - names.begin());
    // Which size fields each type takes, in the order of geom::Shape::size.
    std::vector<std::string> wanted;
    switch (s.type) {
      case geom::ShapeType::kBox:
        wanted = {"size"};
        break;
      case geom::ShapeType::kCylinder:
        wanted = {"radius", "height"};
        break;
      case geom::ShapeType::kSphere:
        wanted = {"radius"};
        break;
      case geom::ShapeType::kCapsule:
        wanted = {"radius", "length"};
        break;
      case geom::ShapeType::kMesh:
        wanted = {"mesh"};
        break;
    }
    for (const char* key : {"size", "radius", "height", "length", "mesh"})
      if (std::find(wanted.begin(), wanted.end(), key) == wanted.end())
        forbid(m, key, "a " + t + " shape has " + joinKeys(wanted));
    if (s.type != geom::ShapeType::kMesh) forbid(m, "scale", "only a mesh shape has a scale");
    if (s.type == geom::ShapeType::kBox) {
      s.size =
          vec3(need(m, "size", "the box size [sx, sy, sz] in metres"), "[sx, sy, sz] in metres");
    } else if (s.type == geom::ShapeType::kMesh) {
      if (const Value* e = m.get("scale")) {
        s.scale = vec3(*e, "[sx, sy, sz], factors > 0");
        if (!(s.scale.minCoeff() > 0)) fail(*e, "the scale factors must be positive numbers");
      }
      s.mesh = meshFile(need(m, "mesh", "the mesh file"), &s.meshData, s.scale);
    } else {
      for (size_t k = 0; k < wanted.size(); ++k)
        s.size[static_cast<int>(k)] = number(need(m, wanted[k], "in metres"));
    }
    s.local = pose(m, positionRequired);
    return s;
  }

  MotionSettings motion(const Value& v) {
    const Map m = map(v, kMotionKeys, "the motion settings: a map");
    MotionSettings s;
    if (const Value* e = m.get("approach_slices"))
      s.approachSlices = static_cast<int>(integer(
          *e, 0, MotionSettings::kMaxApproachSlices,
          ("an integer in 0.." + std::to_string(MotionSettings::kMaxApproachSlices)).c_str()));
    if (const Value* e = m.get("approach_height")) s.approachHeight = number(*e);
    if (const Value* e = m.get("approach_lateral")) s.approachLateral = number(*e);
    return s;
  }

  PlannerOptions planner(const Value& v) {
    const Map m = map(v, kPlannerKeys, "the planner options: a map");
    PlannerOptions p;
    constexpr int64_t kMaxInt = std::numeric_limits<int>::max();
    if (const Value* e = m.get("rollouts"))
      p.rollouts = static_cast<int>(integer(*e, 1, kMaxInt, "a positive integer"));
    if (const Value* e = m.get("seed")) p.seed = unsignedInteger(*e, "a non-negative integer");
    if (const Value* e = m.get("threads")) {
      const std::string range = "an integer in 1.." + std::to_string(search::kMaxThreads);
      p.threads = static_cast<int>(integer(*e, 1, search::kMaxThreads, range.c_str()));
    }
    if (const Value* e = m.get("seconds")) p.seconds = number(*e);
    if (const Value* e = m.get("max_depth"))
      p.maxDepth = static_cast<int>(integer(*e, 1, kMaxInt, "a positive integer"));
    return p;
  }

  std::string file_;
  detail::SourceMap where_;
  fs::path dir_;
};

}  // namespace

Scene parseScene(const std::string& yamlText, const std::string& path) {
  try {
    return Parser(path).parse(yamlText);
  } catch (const InputError&) {
    throw;
  } catch (const YAML::Exception& e) {
    // Anything yaml-cpp throws past the parse step (e.g. on a malformed alias).
    throw InputError(path, e.mark.is_null() ? 0 : e.mark.line + 1,
                     e.mark.is_null() ? 0 : e.mark.column + 1, "", "malformed YAML: " + e.msg);
  }
}

Scene loadScene(const std::string& path) {
  return parseScene(readTextFile(path, kMaxSceneBytes, "the scene file"), path);
}

}  // namespace lgp::scene
