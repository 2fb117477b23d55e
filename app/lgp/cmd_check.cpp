// `lgp check SCENE.yaml`: validate a scene and print what it contains.
#include <algorithm>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "commands.hpp"
#include "lgp/kin/model.hpp"
#include "lgp/levels/symbolic.hpp"
#include "lgp/logic/domain.hpp"
#include "lgp/logic/grounder.hpp"
#include "lgp/scene/scene.hpp"

namespace lgp::app {
namespace {

using scene::ObjectKind;

std::string num(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", x);
  return buf;
}

std::string sizeText(const Vec3& s) { return num(s.x()) + " x " + num(s.y()) + " x " + num(s.z()); }

std::string objectiveText(const scene::Objective& o) {
  std::string s = scene::objectiveTypeName(o.type);
  if (o.type == scene::ObjectiveType::kCupHeight)
    s += " (cup " + (o.cup.empty() ? std::string("the only cup") : "'" + o.cup + "'") + ")";
  s += ": support_precision " + num(o.supportPrecision) + ", spread_weight " + num(o.spreadWeight) +
       ", centring_weight_single " + num(o.centringWeightSingle) + ", centring_weight_several " +
       num(o.centringWeightSeveral) + ", support_reward " + num(o.supportReward);
  if (o.type == scene::ObjectiveType::kTower)
    s += ", depth_reward " + num(o.depthReward);
  else
    s += ", height_reward " + num(o.heightReward) + " per m";
  return s;
}

int check(const std::string& path) {
  // Everything is read and checked before anything is printed.
  const scene::Scene s = scene::loadScene(path);
  const kin::Model model = scene::buildKinematics(s);
  const auto domain = std::make_shared<const logic::Domain>(logic::loadDomain(s.domain));
  const logic::Problem problem = levels::towerProblem(s, domain);
  std::vector<logic::GroundAction> initial;
  logic::Grounder(problem).applicable(problem.initialState(), initial);

  std::printf("scene      %s (%s)\n", s.name.c_str(), path.c_str());
  std::printf("domain     %s (%zu actions, %zu predicates)\n", s.domain.c_str(),
              domain->actions().size(), domain->predicates().size());
  std::printf("logic      %d problem objects, %zu initial facts, %zu actions applicable\n",
              problem.numObjects(), problem.initialState().size(), initial.size());
  std::printf("objective  %s\n", objectiveText(s.objective).c_str());

  std::printf("tables     %zu\n", s.tables.size());
  size_t width = 0;
  for (const auto& t : s.tables) width = std::max(width, t.name.size());
  for (const auto& t : s.tables)
    std::printf("  %-*s  %s m, top at z = %s%s\n", static_cast<int>(width), t.name.c_str(),
                sizeText(t.size).c_str(), num(t.topZ()).c_str(),
                t.buildSite ? "  [build site]" : "");

  std::printf("objects    %zu\n", s.objects.size());
  for (ObjectKind k :
       {ObjectKind::kCylinder, ObjectKind::kBoard, ObjectKind::kBlock, ObjectKind::kCup}) {
    const auto list = s.objectsOfKind(k);
    if (list.empty()) continue;
    std::string names;
    for (size_t i = 0; i < list.size() && i < 8; ++i) names += (i ? ", " : "") + list[i]->name;
    if (list.size() > 8) names += ", ... (" + std::to_string(list.size() - 8) + " more)";
    std::printf("  %-8s  %3zu  %s\n", scene::objectKindName(k), list.size(), names.c_str());
  }

  // Obstacles only where a scene has them (the tower scenes' summaries stay as they were).
  if (!s.obstacles.empty()) {
    std::printf("obstacles  %zu\n", s.obstacles.size());
    width = 0;
    for (const auto& o : s.obstacles) width = std::max(width, o.name.size());
    for (const auto& o : s.obstacles) {
      const geom::ShapeType type = o.shape.type;
      std::string size;
      switch (type) {
        case geom::ShapeType::kBox:
          size = sizeText(o.shape.size) + " m";
          break;
        case geom::ShapeType::kSphere:
          size = "radius " + num(o.shape.size.x()) + " m";
          break;
        case geom::ShapeType::kCylinder:
        case geom::ShapeType::kCapsule:
          size = "radius " + num(o.shape.size.x()) + " m, " +
                 (type == geom::ShapeType::kCylinder ? "height " : "length ") +
                 num(o.shape.size.y()) + " m";
          break;
        case geom::ShapeType::kMesh:
          size = o.shape.mesh;
          break;
      }
      const Vec3& p = o.shape.local.pos;
      std::printf("  %-*s  %s, %s, centre at (%s, %s, %s)\n", static_cast<int>(width),
                  o.name.c_str(), geom::shapeTypeName(type), size.c_str(), num(p.x()).c_str(),
                  num(p.y()).c_str(), num(p.z()).c_str());
    }
  }

  if (s.robot.empty()) {
    std::printf("robot      none\n");
  } else {
    std::printf("robot      %zu links, %d coordinates%s%s\n", s.robot.size(), s.robotCoordinates(),
                s.urdf.empty() ? "" : ", from the URDF file ", s.urdf.file.c_str());
    width = 0;
    for (const auto& l : s.robot) width = std::max(width, l.name.size());
    const size_t parentWidth = std::max<size_t>(width, 5);  // "world"
    for (const auto& l : s.robot)
      std::printf("  %-*s  %-10s  parent %-*s  %d coordinates, %zu shape%s\n",
                  static_cast<int>(width), l.name.c_str(), kin::jointTypeName(l.joint),
                  static_cast<int>(parentWidth), l.parent.c_str(), kin::jointDim(l.joint),
                  l.shapes.size(), l.shapes.size() == 1 ? "" : "s");
  }

  int dof = 0;
  for (const auto& f : model.frames()) dof += kin::jointDof(f.joint.type);
  std::printf(
      "kinematics %d frames, %d configuration coordinates, %d degrees of freedom, %d shapes\n",
      model.numFrames(), model.nq(), dof, model.numShapes());
  const auto& p = s.planner;
  std::printf("planner    rollouts %d, seed %llu, threads %d, seconds %s, max_depth %d\n",
              p.rollouts, static_cast<unsigned long long>(p.seed), p.threads,
              num(p.seconds).c_str(), p.maxDepth);
  std::printf("ok\n");
  return 0;
}

}  // namespace

void registerCheckCommand(CLI::App& app, Runner& run) {
  CLI::App* cmd = app.add_subcommand(
      "check", "Validate a scene file and print a summary (exit 0 if valid, 2 otherwise)");
  auto path = std::make_shared<std::string>();
  cmd->add_option("scene", *path, "The scene file (YAML, docs/scene-format.md)")->required();
  cmd->callback([&run, path] { run = [path] { return check(*path); }; });
}

}  // namespace lgp::app
