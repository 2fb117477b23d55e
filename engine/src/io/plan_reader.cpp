#include "lgp/io/plan_reader.hpp"

#include <climits>
#include <cmath>
#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <vector>

#include "lgp/core/error.hpp"
#include "lgp/core/input_file.hpp"
#include "lgp/core/magnitudes.hpp"
#include "lgp/io/limits.hpp"
#include "lgp/io/plan_json.hpp"
#include "lgp/scene/limits.hpp"
#include "lgp/scene/scene.hpp"

namespace lgp::io {
namespace {

using json = nlohmann::json;

// The 1-based line and column of byte offset `byte` (1-based, as nlohmann reports it).
std::pair<int, int> lineAndColumn(const std::string& text, std::size_t byte) {
  int line = 1, column = 1;
  for (std::size_t i = 0; i + 1 < byte && i < text.size(); ++i) {
    if (text[i] == '\n') {
      ++line;
      column = 1;
    } else {
      ++column;
    }
  }
  return {line, column};
}

// A first pass over the text (nlohmann's SAX interface) that the document tree never sees: the
// nesting limit (the tree, and every recursive walk of it such as dump(), would otherwise go
// as deep as the text), duplicate keys (the tree keeps the last one silently), and numbers
// beyond the range of a double, each with the field it is in.
class Checker final : public nlohmann::json_sax<json> {
 public:
  explicit Checker(const std::string& text) : text_(text) {}

  // The error found, or "" with the field empty.
  const std::string& what() const { return what_; }
  const std::string& field() const { return field_; }
  int line() const { return line_; }
  int column() const { return column_; }

  bool null() override { return value(); }
  bool boolean(bool) override { return value(); }
  bool number_integer(number_integer_t) override { return value(); }
  bool number_unsigned(number_unsigned_t) override { return value(); }
  bool number_float(number_float_t, const string_t&) override { return value(); }
  bool string(string_t&) override { return value(); }
  bool binary(binary_t&) override { return value(); }
  bool start_object(std::size_t) override { return open(true); }
  bool key(string_t& k) override {
    Frame& f = stack_.back();
    if (!f.keys.insert(k).second) {
      f.key = k;
      return error("the key \"" + printable(k) + "\" appears twice in this object");
    }
    f.key = k;
    return true;
  }
  bool end_object() override { return close(); }
  bool start_array(std::size_t) override { return open(false); }
  bool end_array() override { return close(); }
  bool parse_error(std::size_t position, const std::string&,
                   const nlohmann::detail::exception& ex) override {
    std::tie(line_, column_) = lineAndColumn(text_, position);
    field_ = path();
    // 406: a number that overflows a double (1e999, 400 digits).
    what_ = ex.id == 406 ? "a number beyond the range of a double (about 1.8e308)"
                         : "not valid JSON (" + printable(ex.what(), 200) + ")";
    return false;
  }

 private:
  struct Frame {
    bool object = false;
    std::set<std::string> keys;
    std::string key;
    std::size_t index = 0;  // arrays: the element being read
  };
  bool value() {
    if (!stack_.empty() && !stack_.back().object) ++stack_.back().index;
    return true;
  }
  bool open(bool object) {
    if (static_cast<int>(stack_.size()) >= kMaxPlanNesting)
      return error("the JSON is nested more than " + std::to_string(kMaxPlanNesting) +
                   " deep (the limit of the plan reader)");
    stack_.push_back(Frame{});
    stack_.back().object = object;
    return true;
  }
  bool close() {
    stack_.pop_back();
    return value();
  }
  bool error(std::string what) {
    field_ = path();
    what_ = std::move(what);
    return false;
  }
  std::string path() const {
    std::string p;
    for (const Frame& f : stack_) {
      if (f.object) {
        if (f.key.empty()) continue;
        if (!p.empty()) p += '.';
        p += printable(f.key);
      } else {
        p += '[';
        p += std::to_string(f.index);
        p += ']';
      }
    }
    return p;
  }

  const std::string& text_;
  std::vector<Frame> stack_;
  std::string what_, field_;
  int line_ = 0, column_ = 0;
};

// Every error names the file and the field path, e.g. "best.objects[3].position".
class Reader {
 public:
  Reader(const std::string& path, int version) : path_(path), version_(version) {}

  [[noreturn]] void fail(const std::string& field, const std::string& what) const {
    throw InputError(path_, 0, 0, field, what);
  }

  const json& member(const json& obj, const std::string& field, const char* key,
                     const char* expected) const {
    const auto it = obj.find(key);
    if (it == obj.end()) fail(join(field, key), std::string("missing; expected ") + expected);
    return *it;
  }

  std::string string(const json& obj, const std::string& field, const char* key) const {
    const json& v = member(obj, field, key, "a string");
    if (!v.is_string()) fail(join(field, key), "expected a string");
    return v.get<std::string>();
  }

  double positive(const json& obj, const std::string& field, const char* key) const {
    const json& v = member(obj, field, key, "a positive number");
    if (!v.is_number() || !(v.get<double>() > 0) || !std::isfinite(v.get<double>()))
      fail(join(field, key), "expected a positive number");
    return v.get<double>();
  }

  // An array of n finite numbers.
  std::vector<double> numbers(const json& obj, const std::string& field, const char* key,
                              size_t n) const {
    const std::string expected = "expected " + std::to_string(n) + " numbers";
    const auto it = obj.find(key);
    if (it == obj.end()) fail(join(field, key), "missing; " + expected);
    if (!it->is_array() || it->size() != n) fail(join(field, key), expected);
    std::vector<double> out;
    for (const json& x : *it) {
      if (!x.is_number() || !std::isfinite(x.get<double>())) fail(join(field, key), expected);
      out.push_back(x.get<double>());
    }
    return out;
  }

  planner::Body body(const json& o, const std::string& field) const {
    if (!o.is_object()) fail(field, "expected an object");
    planner::Body b;
    b.name = string(o, field, "name");
    if (b.name.empty()) fail(join(field, "name"), "expected a non-empty name");
    text(b.name, join(field, "name"), scene::kMaxNameLength, "a name");
    b.kind = string(o, field, "kind");
    scene::ObjectKind kind = scene::ObjectKind::kBlock;
    if (b.kind != "table" && !scene::parseObjectKind(b.kind, &kind))
      fail(join(field, "kind"),
           "expected table, block, cylinder, board or cup, got '" + b.kind + "'");

    const std::string sf = join(field, "shape");
    const json& s = member(o, field, "shape", "a shape object");
    if (!s.is_object()) fail(sf, "expected an object with a type");
    const std::string type = string(s, sf, "type");
    geom::Shape shape;
    if (type == "box") {
      const std::vector<double> v = numbers(s, sf, "size", 3);
      if (!(v[0] > 0 && v[1] > 0 && v[2] > 0))
        fail(join(sf, "size"), "expected 3 positive numbers");
      for (size_t k = 0; k < 3; ++k)
        inRange(v[k], index(join(sf, "size"), k), magnitudes::lengthProblem, "a size");
      b.shape = geom::ShapeType::kBox;
      b.size = Vec3(v[0], v[1], v[2]);
      shape = geom::Shape::box(v[0], v[1], v[2]);
    } else if (type == "cylinder") {
      b.shape = geom::ShapeType::kCylinder;
      b.size = Vec3(positive(s, sf, "radius"), positive(s, sf, "height"), 0);
      inRange(b.size.x(), join(sf, "radius"), magnitudes::lengthProblem, "the radius");
      inRange(b.size.y(), join(sf, "height"), magnitudes::lengthProblem, "the height");
      shape = geom::Shape::cylinder(b.size.x(), b.size.y());
    } else {
      fail(join(sf, "type"), "expected box or cylinder, got '" + type + "'");
    }
    if (s.contains("mesh")) b.mesh = string(s, sf, "mesh");

    const std::vector<double> p = numbers(o, field, "position", 3);
    for (size_t k = 0; k < 3; ++k)
      inRange(p[k], index(join(field, "position"), k), magnitudes::coordinateProblem,
              "a coordinate");
    const std::vector<double> q = numbers(o, field, "quaternion", 4);
    const Quat rot(q[0], q[1], q[2], q[3]);
    if (!(rot.norm() > 1e-9)) fail(join(field, "quaternion"), "expected a non-zero quaternion");
    b.pose = Pose(Vec3(p[0], p[1], p[2]), rot.normalized());

    if (b.kind == "table") {
      b.mass = 0;
    } else if (o.contains("mass")) {
      b.mass = positive(o, field, "mass");
      inRange(b.mass, join(field, "mass"), magnitudes::massProblem, "the mass");
    } else {
      b.mass = scene::defaultDensity(kind) * shape.volume();  // documents before `mass`
    }
    return b;
  }

  // Text that reaches terminals and the UI (names, actions): printable ASCII or UTF-8 only (no
  // control character, no terminal escape), at most `limit` bytes.
  void text(const std::string& t, const std::string& field, std::size_t limit,
            const char* what) const {
    if (t.size() > limit)
      fail(field, std::string(what) + " of " + std::to_string(t.size()) +
                      " characters; the limit is " + std::to_string(limit));
    for (unsigned char c : t)
      if (c < 0x20 || c == 0x7f)
        fail(field, std::string(what) + " with a control character: '" + printable(t) + "'");
  }

  void inRange(double x, const std::string& field, std::string (*problem)(double),
               const char* what) const {
    if (const std::string why = problem(x); !why.empty())
      fail(field, std::string(what) + " " + why);
  }

  // An integer that fits an int (a larger one is refused, never truncated).
  static bool fitsInt(const json& v) {
    if (v.is_number_unsigned())
      return v.get<std::uint64_t>() <= static_cast<std::uint64_t>(INT_MAX);
    if (v.is_number_integer())
      return v.get<std::int64_t>() >= INT_MIN && v.get<std::int64_t>() <= INT_MAX;
    return false;
  }

  // An array of at most `limit` entries (the plan reader's limits, io/limits.hpp).
  void atMost(const json& a, const std::string& field, std::size_t limit, const char* what) const {
    if (a.size() > limit)
      fail(field,
           std::to_string(a.size()) + " " + what + "; the limit is " + std::to_string(limit));
  }

  // An optional number of the right kind: absent keeps *out.
  void optionalNumber(const json& obj, const std::string& field, const char* key,
                      double* out) const {
    const auto it = obj.find(key);
    if (it == obj.end()) return;
    if (!it->is_number() || !std::isfinite(it->get<double>()))
      fail(join(field, key), "expected a number");
    *out = it->get<double>();
  }
  void optionalInt(const json& obj, const std::string& field, const char* key, int* out) const {
    const auto it = obj.find(key);
    if (it == obj.end()) return;
    if (!it->is_number_integer()) fail(join(field, key), "expected an integer");
    if (!fitsInt(*it))
      fail(join(field, key), "expected an integer between " + std::to_string(INT_MIN) + " and " +
                                 std::to_string(INT_MAX) + ", got " + it->dump());
    *out = it->get<int>();
  }
  void optionalString(const json& obj, const std::string& field, const char* key,
                      std::string* out) const {
    const auto it = obj.find(key);
    if (it == obj.end()) return;
    if (!it->is_string()) fail(join(field, key), "expected a string");
    *out = it->get<std::string>();
  }

  // The fields a level shares (version 2: inside levels["N"]; version 1: the candidate itself,
  // with the status from "feasible").
  void levelFields(const json& o, const std::string& field, search::LevelResult* r) const {
    optionalString(o, field, "reason", &r->reason);
    optionalNumber(o, field, "cost", &r->cost);
    optionalNumber(o, field, "max_eq_violation", &r->maxEqViolation);
    optionalNumber(o, field, "max_ineq_violation", &r->maxIneqViolation);
    if (const auto s = o.find("solver"); s != o.end()) {
      const std::string sf = join(field, "solver");
      if (!s->is_object()) fail(sf, "expected an object");
      optionalString(*s, sf, "termination", &r->termination);
      optionalInt(*s, sf, "iterations", &r->solverIterations);
      optionalNumber(*s, sf, "seconds", &r->seconds);
    }
  }
  void level1Fields(const json& o, const std::string& field, search::Level1Result* r) const {
    levelFields(o, field, r);
    optionalNumber(o, field, "reward", &r->reward);
    optionalNumber(o, field, "score", &r->score);
    optionalInt(o, field, "depth", &r->depth);
    optionalNumber(o, field, "height", &r->height);
  }

  void levels(const json& c, const std::string& field, search::LevelResults* out) const {
    if (version_ == 1) {
      // Flat level-1 fields; a document without them (a hand-made one) has no level results.
      const auto f = c.find("feasible");
      if (f == c.end()) return;
      if (!f->is_boolean()) fail(join(field, "feasible"), "expected true or false");
      out->level1.status =
          f->get<bool>() ? search::LevelStatus::kFeasible : search::LevelStatus::kInfeasible;
      level1Fields(c, field, &out->level1);
      return;
    }
    const auto l = c.find("levels");
    if (l == c.end()) return;
    const std::string lf = join(field, "levels");
    if (!l->is_object()) fail(lf, "expected an object with \"1\", \"2\", \"3\"");
    for (const auto& [key, v] : l->items()) {
      const std::string vf = lf + "." + key;
      if (key != "1" && key != "2" && key != "3") fail(vf, "expected a level 1, 2 or 3");
      if (!v.is_object()) fail(vf, "expected an object with a status");
      const int level = key[0] - '0';
      search::LevelResult& r = out->at(level);
      const std::string status = string(v, vf, "status");
      if (!search::parseLevelStatus(status, &r.status))
        fail(join(vf, "status"),
             "expected not requested, pending, running, feasible, infeasible or failed, got '" +
                 status + "'");
      if (level == 1)
        level1Fields(v, vf, &out->level1);
      else
        levelFields(v, vf, &r);
    }
  }

  // 7 finite numbers: position, quaternion (w, x, y, z) not all 0.
  Pose pose7(const json& v, const std::string& field) const {
    if (!v.is_array() || v.size() != 7) fail(field, "expected 7 numbers (x, y, z, qw, qx, qy, qz)");
    double x[7];
    for (size_t i = 0; i < 7; ++i) {
      if (!v[i].is_number() || !std::isfinite(v[i].get<double>()))
        fail(field, "expected 7 numbers (x, y, z, qw, qx, qy, qz)");
      x[i] = v[i].get<double>();
    }
    const Quat q(x[3], x[4], x[5], x[6]);
    if (!(q.norm() > 1e-9)) fail(field, "expected a non-zero quaternion");
    return Pose(Vec3(x[0], x[1], x[2]), q.normalized());
  }

  Trajectory trajectory(const json& t, const std::string& field, int bodies) const {
    if (!t.is_object()) fail(field, "expected an object with dt, phases and slices");
    Trajectory out;
    out.dt = positive(t, field, "dt");
    const std::string pf = join(field, "phases");
    const json& phases = member(t, field, "phases", "an array of phases");
    if (!phases.is_array()) fail(pf, "expected an array of phases");
    atMost(phases, pf, kMaxPlanActions, "phases");
    for (size_t i = 0; i < phases.size(); ++i) {
      const std::string f = index(pf, i);
      const json& p = phases[i];
      if (!p.is_object()) fail(f, "expected an object");
      TrajectoryPhase ph;
      ph.action = string(p, f, "action");
      text(ph.action, join(f, "action"), kMaxActionText, "an action");
      member(p, f, "first_slice", "an integer");
      member(p, f, "last_slice", "an integer");
      member(p, f, "held_body", "an integer (-1: none)");
      optionalInt(p, f, "first_slice", &ph.firstSlice);
      optionalInt(p, f, "last_slice", &ph.lastSlice);
      optionalInt(p, f, "held_body", &ph.heldBody);
      out.phases.push_back(std::move(ph));
    }
    const std::string sf = join(field, "slices");
    const json& slices = member(t, field, "slices", "an array of slices");
    if (!slices.is_array()) fail(sf, "expected an array of slices");
    atMost(slices, sf, kMaxPlanSlices, "slices");
    for (size_t i = 0; i < slices.size(); ++i) {
      const std::string f = index(sf, i);
      const json& s = slices[i];
      if (!s.is_object()) fail(f, "expected an object");
      TrajectorySlice sl;
      member(s, f, "time", "a number");
      optionalNumber(s, f, "time", &sl.time);
      const json& q = member(s, f, "robot", "an array of numbers");
      if (!q.is_array()) fail(join(f, "robot"), "expected an array of numbers");
      atMost(q, join(f, "robot"), kMaxRobotCoordinates, "robot coordinates");
      sl.robot.resize(static_cast<Eigen::Index>(q.size()));
      for (size_t k = 0; k < q.size(); ++k) {
        if (!q[k].is_number()) fail(index(join(f, "robot"), k), "expected a number");
        sl.robot[static_cast<Eigen::Index>(k)] = q[k].get<double>();
      }
      const json& b = member(s, f, "bodies", "an array of poses");
      if (!b.is_array()) fail(join(f, "bodies"), "expected an array of poses");
      atMost(b, join(f, "bodies"), kMaxPlanBodies, "body poses");
      for (size_t k = 0; k < b.size(); ++k)
        sl.bodies.push_back(pose7(b[k], index(join(f, "bodies"), k)));
      sl.manipulationFrame =
          pose7(member(s, f, "manipulation_frame", "7 numbers"), join(f, "manipulation_frame"));
      out.slices.push_back(std::move(sl));
    }
    std::string why;
    if (!out.IsValid(&why, bodies)) fail(field, why);
    return out;
  }

  PlanCandidate candidate(const json& c, const std::string& field) const {
    if (!c.is_object()) fail(field, "expected an object");
    PlanCandidate out;
    if (const auto a = c.find("actions"); a != c.end()) {
      if (!a->is_array()) fail(join(field, "actions"), "expected an array of strings");
      atMost(*a, join(field, "actions"), kMaxPlanActions, "actions");
      for (size_t i = 0; i < a->size(); ++i) {
        if (!(*a)[i].is_string()) fail(index(join(field, "actions"), i), "expected a string");
        out.actions.push_back((*a)[i].get<std::string>());
        text(out.actions.back(), index(join(field, "actions"), i), kMaxActionText, "an action");
      }
    }
    const json& objects = member(c, field, "objects", "an array of objects");
    if (!objects.is_array() || objects.empty())
      fail(join(field, "objects"), "expected a non-empty array of objects");
    atMost(objects, join(field, "objects"), kMaxPlanBodies, "objects");
    for (size_t i = 0; i < objects.size(); ++i)
      out.objects.push_back(body(objects[i], index(join(field, "objects"), i)));
    levels(c, field, &out.levels);
    if (const auto t = c.find("trajectory"); t != c.end() && version_ >= 2)
      out.trajectory =
          trajectory(*t, join(field, "trajectory"), static_cast<int>(out.objects.size()));
    return out;
  }

  static std::string join(const std::string& field, const char* key) {
    return field.empty() ? key : field + "." + key;
  }
  static std::string index(const std::string& field, size_t i) {
    return field + "[" + std::to_string(i) + "]";
  }

 private:
  std::string path_;
  int version_;
};

}  // namespace

PlanDocument parsePlan(const std::string& text, const std::string& path) {
  checkText(text, path, kMaxPlanBytes);
  Checker checker(text);
  if (!json::sax_parse(text, &checker)) {
    if (checker.what().empty())  // the SAX parser stopped without a reason: not JSON
      throw InputError(path, 0, 0, "", "not valid JSON");
    throw InputError(path, checker.line(), checker.column(), checker.field(), checker.what());
  }
  const json doc = json::parse(text);
  if (!doc.is_object())
    throw InputError(path, 0, 0, "", "expected a JSON object (an lgp-plan document)");
  const auto format = doc.find("format");
  // A workbench session (session_json.hpp) carries its plan as the member "plan": that plan,
  // its fields named from the session's top ("plan.best.objects[3]").
  if (format != doc.end() && format->is_string() && *format == "lgp-session") {
    const auto plan = doc.find("plan");
    if (plan == doc.end() || !plan->is_object())
      throw InputError(path, 0, 0, "plan", "expected the session's plan (an lgp-plan document)");
    try {
      return parsePlan(plan->dump(), path);
    } catch (const InputError& e) {
      throw InputError(path, 0, 0, e.field().empty() ? "plan" : "plan." + e.field(), e.message());
    }
  }
  if (format == doc.end() || !format->is_string() || *format != "lgp-plan")
    throw InputError(path, 0, 0, "format",
                     "expected \"lgp-plan\" (a document written by `lgp plan --json`) or "
                     "\"lgp-session\" (a workbench session)");
  const auto version = doc.find("version");
  if (version == doc.end() || !version->is_number_integer() || !Reader::fitsInt(*version) ||
      version->get<int>() < 1 || version->get<int>() > kPlanFormatVersion)
    throw InputError(path, 0, 0, "version",
                     "expected 1 or " + std::to_string(kPlanFormatVersion) +
                         " (this build reads plan documents of those versions)");
  const Reader r(path, version->get<int>());

  PlanDocument out;
  out.path = path;
  out.version = version->get<int>();
  out.text = text;
  if (const auto n = doc.find("scene_name"); n != doc.end() && n->is_string()) {
    out.sceneName = n->get<std::string>();
    r.text(out.sceneName, "scene_name", scene::kMaxNameLength, "a name");
  }
  const json& best = r.member(doc, "", "best", "a candidate object or null");
  if (!best.is_null()) out.best = r.candidate(best, "best");
  if (const auto c = doc.find("candidates"); c != doc.end()) {
    if (!c->is_array()) r.fail("candidates", "expected an array of candidates");
    r.atMost(*c, "candidates", kMaxPlanCandidates, "candidates");
    for (size_t i = 0; i < c->size(); ++i)
      out.candidates.push_back(r.candidate((*c)[i], Reader::index("candidates", i)));
  }
  return out;
}

PlanDocument readPlan(const std::string& path) {
  return parsePlan(readTextFile(path, kMaxPlanBytes, "the plan file"), path);
}

}  // namespace lgp::io
