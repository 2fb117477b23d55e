#include "lgp/io/plan_reader.hpp"

#include <cmath>
#include <nlohmann/json.hpp>

#include "lgp/core/error.hpp"
#include "lgp/core/file.hpp"
#include "lgp/scene/scene.hpp"

namespace lgp::io {
namespace {

using json = nlohmann::json;

// Every error names the file and the field path, e.g. "best.objects[3].position".
class Reader {
 public:
  explicit Reader(const std::string& path) : path_(path) {}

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
    b.kind = string(o, field, "kind");
    scene::ObjectKind kind = scene::ObjectKind::Block;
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
      b.shape = geom::ShapeType::Box;
      b.size = Vec3(v[0], v[1], v[2]);
      shape = geom::Shape::box(v[0], v[1], v[2]);
    } else if (type == "cylinder") {
      b.shape = geom::ShapeType::Cylinder;
      b.size = Vec3(positive(s, sf, "radius"), positive(s, sf, "height"), 0);
      shape = geom::Shape::cylinder(b.size.x(), b.size.y());
    } else {
      fail(join(sf, "type"), "expected box or cylinder, got '" + type + "'");
    }
    if (s.contains("mesh")) b.mesh = string(s, sf, "mesh");

    const std::vector<double> p = numbers(o, field, "position", 3);
    const std::vector<double> q = numbers(o, field, "quaternion", 4);
    const Quat rot(q[0], q[1], q[2], q[3]);
    if (!(rot.norm() > 1e-9)) fail(join(field, "quaternion"), "expected a non-zero quaternion");
    b.pose = Pose(Vec3(p[0], p[1], p[2]), rot.normalized());

    if (b.kind == "table") {
      b.mass = 0;
    } else if (o.contains("mass")) {
      b.mass = positive(o, field, "mass");
    } else {
      b.mass = scene::defaultDensity(kind) * shape.volume();  // documents before `mass`
    }
    return b;
  }

  PlanCandidate candidate(const json& c, const std::string& field) const {
    if (!c.is_object()) fail(field, "expected an object");
    PlanCandidate out;
    if (const auto a = c.find("actions"); a != c.end()) {
      if (!a->is_array()) fail(join(field, "actions"), "expected an array of strings");
      for (size_t i = 0; i < a->size(); ++i) {
        if (!(*a)[i].is_string()) fail(index(join(field, "actions"), i), "expected a string");
        out.actions.push_back((*a)[i].get<std::string>());
      }
    }
    const json& objects = member(c, field, "objects", "an array of objects");
    if (!objects.is_array() || objects.empty())
      fail(join(field, "objects"), "expected a non-empty array of objects");
    for (size_t i = 0; i < objects.size(); ++i)
      out.objects.push_back(body(objects[i], index(join(field, "objects"), i)));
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
};

}  // namespace

PlanDocument parsePlan(const std::string& text, const std::string& path) {
  json doc;
  try {
    doc = json::parse(text);
  } catch (const json::parse_error& e) {
    // e.byte: the 1-based offset where parsing failed; turn it into line and column.
    int line = 1, column = 1;
    for (size_t i = 0; i + 1 < e.byte && i < text.size(); ++i) {
      if (text[i] == '\n') {
        ++line;
        column = 1;
      } else {
        ++column;
      }
    }
    throw InputError(path, line, column, "", "not valid JSON (" + std::string(e.what()) + ")");
  }
  const Reader r(path);
  if (!doc.is_object()) r.fail("", "expected a JSON object (an lgp-plan document)");
  const auto format = doc.find("format");
  if (format == doc.end() || !format->is_string() || *format != "lgp-plan")
    r.fail("format", "expected \"lgp-plan\" (a document written by `lgp plan --json`)");

  PlanDocument out;
  out.path = path;
  out.text = text;
  if (const auto n = doc.find("scene_name"); n != doc.end() && n->is_string())
    out.sceneName = n->get<std::string>();
  const json& best = r.member(doc, "", "best", "a candidate object or null");
  if (!best.is_null()) out.best = r.candidate(best, "best");
  if (const auto c = doc.find("candidates"); c != doc.end()) {
    if (!c->is_array()) r.fail("candidates", "expected an array of candidates");
    for (size_t i = 0; i < c->size(); ++i)
      out.candidates.push_back(r.candidate((*c)[i], Reader::index("candidates", i)));
  }
  return out;
}

PlanDocument readPlan(const std::string& path) { return parsePlan(readFile(path), path); }

}  // namespace lgp::io
