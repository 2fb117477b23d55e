#include "lgp/levels/symbolic.hpp"

#include <string>

#include "lgp/core/error.hpp"

namespace lgp::levels {
namespace {

// Names the domain file and the section where the missing declaration belongs (the (define ...)
// where the domain has no such section).
[[noreturn]] void failDomain(const logic::Domain& d, const logic::SourceLocation& section,
                             const std::string& field, const std::string& message) {
  const logic::SourceLocation& at = section.line > 0 ? section : d.sections().define;
  throw InputError(d.fileName(), at.line, at.column, field, message);
}

logic::TypeId requireType(const logic::Domain& d, const char* name) {
  const auto t = d.findType(name);
  if (!t)
    failDomain(d, d.sections().types, "types",
               std::string("the tower domain needs a type '") + name + "'");
  return *t;
}

void requirePredicate(const logic::Domain& d, const char* name) {
  if (!d.findPredicate(name))
    failDomain(d, d.sections().predicates, "predicates",
               std::string("the tower domain needs a predicate '") + name + "'");
}

const char* typeOf(scene::ObjectKind k) {
  switch (k) {
    case scene::ObjectKind::kBlock:
      return "block";
    case scene::ObjectKind::kCylinder:
      return "cylinder";
    case scene::ObjectKind::kBoard:
      return "board";
    case scene::ObjectKind::kCup:
      return "cup";
  }
  return "object";
}

std::string levelName(int i) { return "lvl" + std::to_string(i); }

}  // namespace

logic::Problem towerProblem(const scene::Scene& scene,
                            std::shared_ptr<const logic::Domain> domain) {
  const logic::Domain& d = *domain;
  for (const char* t : {"table", "board", "cylinder", "block", "cup", "level"}) requireType(d, t);
  for (const char* p : {"supports", "build-site", "depth", "next", "free", "movable"})
    requirePredicate(d, p);
  logic::Problem problem(std::move(domain), scene.name);
  const int levels = static_cast<int>(scene.objects.size()) + 1;
  for (const scene::Table& t : scene.tables) problem.addObject(t.name, "table");
  for (const scene::Object& o : scene.objects) problem.addObject(o.name, typeOf(o.kind));
  for (int i = 0; i < levels; ++i) {
    if (problem.findObject(levelName(i)))
      throw InputError("objects", "the name '" + levelName(i) +
                                      "' is reserved for the depth levels of the tower domain");
    problem.addObject(levelName(i), "level");
  }
  for (int i = 0; i + 1 < levels; ++i) problem.addInit("next", {levelName(i), levelName(i + 1)});
  const std::string& site = scene.buildSite().name;
  problem.addInit("build-site", {site});
  problem.addInit("depth", {site, levelName(0)});
  for (const scene::Object& o : scene.objects) problem.addInit("supports", {o.on, o.name});
  for (const scene::Object& o : scene.objects) {
    if (o.kind != scene::ObjectKind::kCylinder && o.kind != scene::ObjectKind::kBlock) continue;
    bool carries = false;
    for (const scene::Object& other : scene.objects) carries |= other.on == o.name;
    if (!carries) problem.addInit("free", {o.name});
  }
  return problem;
}

std::vector<logic::ObjectId> bodyObjects(const scene::Scene& scene, const logic::Problem& problem) {
  std::vector<logic::ObjectId> out;
  out.reserve(scene.tables.size() + scene.objects.size());
  auto find = [&](const std::string& name) {
    const auto id = problem.findObject(name);
    if (!id) throw std::invalid_argument("bodyObjects: '" + name + "' is not in the logic problem");
    return *id;
  };
  for (const scene::Table& t : scene.tables) out.push_back(find(t.name));
  for (const scene::Object& o : scene.objects) out.push_back(find(o.name));
  return out;
}

Structure structureFromState(const scene::Scene& scene, const logic::Problem& problem,
                             const logic::State& state) {
  const std::vector<logic::ObjectId> objects = bodyObjects(scene, problem);
  std::vector<int> bodyOf(problem.numObjects(), -1);
  for (size_t b = 0; b < objects.size(); ++b) bodyOf[objects[b]] = static_cast<int>(b);
  Structure s;
  s.numTables = static_cast<int>(scene.tables.size());
  s.supporters.assign(objects.size(), {});
  s.placed.assign(objects.size(), 0);
  const logic::Domain& d = problem.domain();
  for (const logic::Atom& a : state.atoms(*d.findPredicate("supports"))) {
    const int below = bodyOf[a.arg(0)], above = bodyOf[a.arg(1)];
    if (below >= 0 && above >= 0) s.supporters[above].push_back(below);
  }
  for (const logic::Atom& a : state.atoms(*d.findPredicate("movable"))) {
    const int b = bodyOf[a.arg(0)];
    if (b >= s.numTables) s.placed[b] = 1;
  }
  return s;
}

}  // namespace lgp::levels
