// `lgp bench <benchmark>`: the group of benchmarks; each one lives in its own cmd_bench_*.cpp.
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "assets.hpp"
#include "bench.hpp"
#include "lgp/core/error.hpp"
#include "lgp/scene/generator.hpp"

namespace lgp::app {

const std::vector<std::string> kRobotScenes = {"scenes/tower6-panda.yaml",
                                               "scenes/tower12-panda.yaml"};

std::vector<scene::Scene> loadRobotScenes(const std::vector<std::string>& given) {
  std::vector<scene::Scene> scenes;
  if (given.size() == 1 && given[0] == "none") return scenes;
  std::vector<std::string> files = given;
  if (files.empty())
    for (const std::string& f : kRobotScenes) files.push_back(findAsset(f, "--robot-scenes"));
  for (const std::string& f : files) scenes.push_back(scene::loadScene(f));
  return scenes;
}

std::string robotScenesHelp() {
  std::string shipped;
  for (const std::string& f : kRobotScenes) shipped += (shipped.empty() ? "" : ", ") + f;
  return "Scene files of other robots, run after the generated problems (default: the shipped " +
         shipped + " below assets/; 'none': none)";
}

void registerBenchCommand(CLI::App& app, Runner& run) {
  CLI::App* bench = app.add_subcommand(
      "bench", "Benchmarks: time the engine's solvers, side by side with reference solvers");
  bench->require_subcommand(1);
  registerBenchNlp(*bench, run);
  registerBenchEndspace(*bench, run);
  registerBenchRollout(*bench, run);
  registerBenchQuality(*bench, run);
  registerBenchReach(*bench, run);
  registerBenchPath(*bench, run);
  registerBenchRepairs(*bench, run);
}

namespace {
const GeneratorVariant kVariants[] = {{"default", 0.6, 0.0, false}, {"blocks-cup", 0.3, 0.4, true}};
}  // namespace

scene::GeneratorOptions GeneratorVariant::options(int objects, std::uint64_t seed,
                                                  const std::string& domain) const {
  scene::GeneratorOptions g;
  g.objects = objects;
  g.seed = seed;
  g.domain = domain;
  g.cylinderFraction = cylinders;
  g.blockFraction = blocks;
  g.cup = cup;
  return g;
}

std::vector<GeneratorVariant> parseVariants(const std::string& text, const char* flag) {
  std::vector<GeneratorVariant> out;
  std::stringstream in(text);
  std::string name;
  while (std::getline(in, name, ',')) {
    const GeneratorVariant* v = nullptr;
    for (const GeneratorVariant& k : kVariants)
      if (k.name == name) v = &k;
    if (!v) throw InputError(flag, "default or blocks-cup expected, got '" + name + "'");
    out.push_back(*v);
  }
  if (out.empty()) throw InputError(flag, "at least one variant is expected");
  return out;
}

std::vector<int> parseInts(const std::string& text, const char* flag) {
  std::vector<int> out;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) {
    try {
      size_t used = 0;
      out.push_back(std::stoi(item, &used));
      if (used != item.size()) throw std::invalid_argument(item);
    } catch (const std::exception&) {
      throw InputError(flag, "a comma-separated list of integers is expected, got '" + text + "'");
    }
    if (out.back() < 1 || out.back() > 1000) throw InputError(flag, "1..1000 objects expected");
  }
  if (out.empty()) throw InputError(flag, "at least one object count is expected");
  return out;
}

std::string cpuModel() {
  std::ifstream in("/proc/cpuinfo");
  std::string line;
  while (std::getline(in, line))
    if (line.rfind("model name", 0) == 0) return line.substr(line.find(':') + 2);
  return "";
}

std::string benchTime(double s) {
  char b[32];
  if (s < 1e-3)
    std::snprintf(b, sizeof b, "%.1f us", s * 1e6);
  else
    std::snprintf(b, sizeof b, "%.2f ms", s * 1e3);
  return b;
}

void TowerProblemSet::addOptions(CLI::App& cmd) {
  cmd.add_option("--min-objects", minObjects, "Smallest problem (default 10)");
  cmd.add_option("--max-objects", maxObjects, "Largest problem (default 100)");
  cmd.add_option("--step", stepObjects, "Object-count step (default 5)");
  cmd.add_option("--seeds", seeds, "Random problems per object count (default 2)");
  cmd.add_option("--max-depth", maxDepth, "Actions per rollout at most (default 100)");
  cmd.add_option("--domain", domain, "The tower domain (default: assets/domains/tower.pddl)");
}

std::shared_ptr<const logic::Domain> TowerProblemSet::validateAndLoadDomain() {
  if (minObjects < 1 || maxObjects > 1000 || minObjects > maxObjects)
    throw InputError("--min-objects/--max-objects", "1 <= min <= max <= 1000 expected");
  if (stepObjects < 1) throw InputError("--step", "a positive step is expected");
  if (seeds < 1 || seeds > 1000) throw InputError("--seeds", "1..1000 expected");
  if (maxDepth < 1) throw InputError("--max-depth", "a positive integer is expected");
  if (domain.empty())
    domain = std::filesystem::absolute(findTowerDomain()).lexically_normal().string();
  return std::make_shared<const logic::Domain>(logic::loadDomain(domain));
}

scene::Scene TowerProblemSet::generate(int n, int k) const {
  scene::GeneratorOptions g;
  g.objects = n;
  g.seed = seedOf(n, k);
  g.domain = domain;
  return scene::generateTowerProblem(g);
}

}  // namespace lgp::app
