#include "lgp/io/session_json.hpp"

#include <cmath>
#include <cstdio>
#include <limits>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "document_text.hpp"
#include "lgp/core/error.hpp"
#include "lgp/core/input_file.hpp"
#include "lgp/io/limits.hpp"
#include "lgp/search/evaluation.hpp"

namespace lgp::io {
namespace {

using json = nlohmann::ordered_json;

// Hashes as 16 hex digits: a JSON number is a double in most readers, which a 64-bit hash is
// not.
std::string hex(std::uint64_t h) {
  char b[24];
  std::snprintf(b, sizeof b, "%016llx", static_cast<unsigned long long>(h));
  return b;
}

json optionalHash(const std::optional<std::uint64_t>& h) { return h ? json(hex(*h)) : json(); }

class Reader {
 public:
  explicit Reader(std::string path) : path_(std::move(path)) {}

  [[noreturn]] void fail(const std::string& field, const std::string& what) const {
    throw InputError(path_, 0, 0, field, what);
  }
  const json& member(const json& o, const std::string& field, const char* key,
                     const char* what) const {
    const auto it = o.find(key);
    if (it == o.end()) fail(join(field, key), std::string("missing: expected ") + what);
    return *it;
  }
  const json* optional(const json& o, const char* key) const {
    const auto it = o.find(key);
    return it == o.end() ? nullptr : &*it;
  }
  std::string text(const json& v, const std::string& field, std::size_t maxBytes) const {
    if (!v.is_string()) fail(field, "expected a string");
    const std::string s = v.get<std::string>();
    if (s.size() > maxBytes) fail(field, "longer than " + std::to_string(maxBytes) + " bytes");
    return s;
  }
  std::uint64_t hash(const json& v, const std::string& field) const {
    const std::string s = v.is_string() ? v.get<std::string>() : "";
    std::uint64_t h = 0;
    bool ok = s.size() == 16;
    for (char c : s) {
      const int d = c >= '0' && c <= '9' ? c - '0' : c >= 'a' && c <= 'f' ? c - 'a' + 10 : -1;
      ok = ok && d >= 0;
      h = h * 16 + static_cast<std::uint64_t>(d < 0 ? 0 : d);
    }
    if (!ok) fail(field, "expected a state hash: 16 lower-case hex digits in a string");
    return h;
  }
  std::optional<std::uint64_t> optionalHash(const json& v, const std::string& field) const {
    if (v.is_null()) return std::nullopt;
    return hash(v, field);
  }
  int integer(const json& v, const std::string& field, int lo, int hi) const {
    if (!v.is_number_integer() || v.get<long long>() < lo || v.get<long long>() > hi)
      fail(field, "expected an integer in " + std::to_string(lo) + ".." + std::to_string(hi));
    return static_cast<int>(v.get<long long>());
  }
  double number(const json& v, const std::string& field, double lo, double hi) const {
    if (!v.is_number() || !std::isfinite(v.get<double>()) || v.get<double>() < lo ||
        v.get<double>() > hi) {
      char range[96];
      std::snprintf(range, sizeof range, "expected a finite number in %g..%g", lo, hi);
      fail(field, range);
    }
    return v.get<double>();
  }
  bool boolean(const json& v, const std::string& field) const {
    if (!v.is_boolean()) fail(field, "expected true or false");
    return v.get<bool>();
  }
  static std::string join(const std::string& field, const char* key) {
    return field.empty() ? key : field + "." + key;
  }

 private:
  std::string path_;
};

}  // namespace

std::size_t maxSessionBytes() { return kMaxPlanBytes + (std::size_t{64} << 20); }

std::string sessionJson(const Session& s, const std::string& planJson,
                        const std::string& treeJson) {
  json plan, tree;
  try {
    plan = json::parse(planJson);
    tree = json::parse(treeJson);
  } catch (const json::exception& e) {
    throw std::invalid_argument(std::string("sessionJson: the plan or tree is not JSON: ") +
                                e.what());
  }
  json refined = json::array();
  for (std::uint64_t h : s.refined) refined.push_back(hex(h));
  json candidates = json::array();
  for (const SessionCandidate& c : s.candidates)
    candidates.push_back({{"state", hex(c.stateHash)},
                          {"score", std::isfinite(c.score) ? json(c.score) : json()},
                          {"feasible", c.feasible},
                          {"level2", c.level2},
                          {"level3", c.level3}});
  const SessionView& v = s.view;
  json view = {{"candidate", optionalHash(v.candidate)},
               {"ghost", optionalHash(v.ghost)},
               {"node", v.node},
               {"clip", v.clip},
               {"time", v.time},
               {"speed", v.speed},
               {"loop", v.loop},
               {"robot", v.robot},
               {"trails", v.trails},
               {"follow", v.follow},
               {"pairs", v.pairs},
               {"tree_as_list", v.treeAsList}};
  if (v.camera)
    view["camera"] = {{"target", {v.target[0], v.target[1], v.target[2]}},
                      {"distance", v.distance},
                      {"azimuth", v.azimuth},
                      {"elevation", v.elevation}};
  const json j = {{"format", "lgp-session"},
                  {"version", kSessionFormatVersion},
                  {"scene_path", s.scenePath},
                  {"scene", s.sceneYaml},
                  {"search",
                   {{"mode", search::modeName(s.mode)},
                    {"exploration", s.exploration},
                    {"top_k", s.topK},
                    {"bound_stop", s.boundStop},
                    {"levels", s.levels},
                    {"iterations", s.iterations},
                    {"refined", refined}}},
                  {"view", view},
                  {"result", {{"nodes", s.nodes}, {"candidates", candidates}}},
                  {"plan", plan},
                  {"tree", tree}};
  return detail::documentText(j);
}

Session parseSession(const std::string& text, const std::string& path) {
  checkText(text, path, maxSessionBytes());
  json doc;
  try {
    doc = json::parse(text);
  } catch (const json::parse_error& e) {
    // The line and column of the byte where the parser stopped.
    int line = 1, column = 1;
    for (std::size_t i = 0; i + 1 < e.byte && i < text.size(); ++i) {
      if (text[i] == '\n') {
        ++line;
        column = 1;
      } else {
        ++column;
      }
    }
    throw InputError(path, line, column, "", "not valid JSON");
  }
  const Reader r(path);
  if (!doc.is_object()) r.fail("", "expected a JSON object (an lgp-session document)");
  const auto format = doc.find("format");
  if (format == doc.end() || !format->is_string() || *format != "lgp-session")
    r.fail("format", "expected \"lgp-session\" (a file written by the workbench's Save session)");
  r.integer(r.member(doc, "", "version", "a version number"), "version", 1, kSessionFormatVersion);
  Session s;
  s.scenePath = r.text(r.member(doc, "", "scene_path", "a path (\"\" for a generated scene)"),
                       "scene_path", 4096);
  s.sceneYaml =
      r.text(r.member(doc, "", "scene", "the scene's YAML text"), "scene", std::size_t{64} << 20);
  const json& search = r.member(doc, "", "search", "the search's options and iterations");
  if (!search.is_object()) r.fail("search", "expected an object");
  const std::string mode =
      r.text(r.member(search, "search", "mode", "guided, mcts or random"), "search.mode", 32);
  if (!search::parseMode(mode, &s.mode))
    r.fail("search.mode", "expected guided, mcts or random, got '" + mode + "'");
  s.exploration =
      r.number(r.member(search, "search", "exploration", "a number"), "search.exploration", 0, 1e6);
  s.topK = r.integer(r.member(search, "search", "top_k", "an integer"), "search.top_k", 1, 1000);
  s.boundStop =
      r.boolean(r.member(search, "search", "bound_stop", "true or false"), "search.bound_stop");
  s.levels = r.integer(r.member(search, "search", "levels", "1, 2 or 3"), "search.levels", 1, 3);
  s.iterations = r.integer(r.member(search, "search", "iterations", "an integer"),
                           "search.iterations", 0, std::numeric_limits<int>::max());
  const json& refined = r.member(search, "search", "refined", "an array of state hashes");
  if (!refined.is_array() || refined.size() > kMaxPlanCandidates)
    r.fail("search.refined",
           "expected an array of at most " + std::to_string(kMaxPlanCandidates) + " state hashes");
  for (std::size_t i = 0; i < refined.size(); ++i)
    s.refined.push_back(r.hash(refined[i], "search.refined[" + std::to_string(i) + "]"));

  const json& view = r.member(doc, "", "view", "what the workbench showed");
  if (!view.is_object()) r.fail("view", "expected an object");
  SessionView& v = s.view;
  v.candidate =
      r.optionalHash(r.member(view, "view", "candidate", "a state hash or null"), "view.candidate");
  v.ghost = r.optionalHash(r.member(view, "view", "ghost", "a state hash or null"), "view.ghost");
  v.node = r.integer(r.member(view, "view", "node", "a node id or -1"), "view.node", -1,
                     std::numeric_limits<int>::max());
  v.clip = r.text(r.member(view, "view", "clip", "path or keyframes"), "view.clip", 16);
  if (v.clip != "path" && v.clip != "keyframes")
    r.fail("view.clip", "expected \"path\" or \"keyframes\", got '" + v.clip + "'");
  v.time = r.number(r.member(view, "view", "time", "seconds"), "view.time", 0, 1e7);
  v.speed = static_cast<float>(
      r.number(r.member(view, "view", "speed", "0.1 .. 4"), "view.speed", 0.1, 4));
  v.loop = r.boolean(r.member(view, "view", "loop", "true or false"), "view.loop");
  v.robot = r.boolean(r.member(view, "view", "robot", "true or false"), "view.robot");
  v.trails = r.boolean(r.member(view, "view", "trails", "true or false"), "view.trails");
  v.follow = r.boolean(r.member(view, "view", "follow", "true or false"), "view.follow");
  v.pairs = r.boolean(r.member(view, "view", "pairs", "true or false"), "view.pairs");
  v.treeAsList =
      r.boolean(r.member(view, "view", "tree_as_list", "true or false"), "view.tree_as_list");
  if (const json* c = r.optional(view, "camera")) {
    if (!c->is_object()) r.fail("view.camera", "expected an object");
    const json& t = r.member(*c, "view.camera", "target", "3 numbers");
    if (!t.is_array() || t.size() != 3) r.fail("view.camera.target", "expected 3 numbers");
    for (int k = 0; k < 3; ++k)
      v.target[k] = r.number(t[k], "view.camera.target[" + std::to_string(k) + "]", -1e6, 1e6);
    v.distance = r.number(r.member(*c, "view.camera", "distance", "metres"), "view.camera.distance",
                          1e-4, 1e6);
    v.azimuth = r.number(r.member(*c, "view.camera", "azimuth", "radians"), "view.camera.azimuth",
                         -1e3, 1e3);
    v.elevation = r.number(r.member(*c, "view.camera", "elevation", "radians"),
                           "view.camera.elevation", -1.56, 1.56);
    v.camera = true;
  }

  const json& result = r.member(doc, "", "result", "the recorded result");
  if (!result.is_object()) r.fail("result", "expected an object");
  s.nodes = r.integer(r.member(result, "result", "nodes", "a node count"), "result.nodes", 0,
                      std::numeric_limits<int>::max());
  const json& candidates = r.member(result, "result", "candidates", "an array");
  if (!candidates.is_array() || candidates.size() > kMaxPlanCandidates)
    r.fail("result.candidates",
           "expected an array of at most " + std::to_string(kMaxPlanCandidates) + " candidates");
  for (std::size_t i = 0; i < candidates.size(); ++i) {
    const std::string f = "result.candidates[" + std::to_string(i) + "]";
    const json& c = candidates[i];
    if (!c.is_object()) r.fail(f, "expected an object");
    SessionCandidate out;
    out.stateHash = r.hash(r.member(c, f, "state", "a state hash"), f + ".state");
    const json& score = r.member(c, f, "score", "a number or null");
    out.score = score.is_null() ? std::numeric_limits<double>::quiet_NaN()
                                : r.number(score, f + ".score", -1e300, 1e300);
    out.feasible = r.boolean(r.member(c, f, "feasible", "true or false"), f + ".feasible");
    for (const char* level : {"level2", "level3"}) {
      const std::string name = r.text(r.member(c, f, level, "a level status"), f + "." + level, 32);
      search::LevelStatus st;
      if (!search::parseLevelStatus(name, &st))
        r.fail(f + "." + level, "expected a level status (\"feasible\", \"not requested\", ...)");
      (std::string(level) == "level2" ? out.level2 : out.level3) = name;
    }
    s.candidates.push_back(std::move(out));
  }
  return s;
}

Session readSession(const std::string& path) {
  return parseSession(readTextFile(path, maxSessionBytes(), "the session file"), path);
}

}  // namespace lgp::io
