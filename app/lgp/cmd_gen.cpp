// `lgp gen --objects N --seed S -o FILE.yaml`: write a random tower problem.
#include <charconv>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "assets.hpp"
#include "commands.hpp"
#include "lgp/core/error.hpp"
#include "lgp/core/file.hpp"
#include "lgp/levels/symbolic.hpp"
#include "lgp/logic/domain.hpp"
#include "lgp/scene/generator.hpp"

namespace lgp::app {
namespace {

namespace fs = std::filesystem;

struct GenArgs {
  int objects = 0;
  std::string seed = "0";  // parsed here: CLI11 2.1 reads "-3" as a huge unsigned number
  std::string output;
  double cylinders = 0.6;
  double blocks = 0.0;
  double reach = scene::GeneratorOptions::kDefaultReach;
  bool cup = false;
  std::string cupMesh;
  std::string domain;
  std::string name;
};

std::string num(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", x);
  return buf;
}

std::string absolute(const std::string& p) {
  std::error_code ec;
  return fs::absolute(fs::path(p), ec).lexically_normal().string();
}

int gen(const GenArgs& a) {
  checkOutputFile(a.output, "--output");  // before any work, not after it
  scene::GeneratorOptions o;
  o.objects = a.objects;
  const auto r = std::from_chars(a.seed.data(), a.seed.data() + a.seed.size(), o.seed);
  if (r.ec != std::errc() || r.ptr != a.seed.data() + a.seed.size())
    throw InputError("--seed", "a non-negative integer is expected, got '" + a.seed + "'");
  o.cylinderFraction = a.cylinders;
  o.blockFraction = a.blocks;
  o.cup = a.cup;
  o.reach = a.reach;
  o.name = a.name;
  // Flags first, each with the flag's name; IsValid is the last word on the options.
  if (a.objects < 1 || a.objects > 1000)
    throw InputError("--objects",
                     "the number of objects must be in 1..1000, got " + std::to_string(a.objects));
  if (!(a.cylinders >= 0 && a.cylinders <= 1))
    throw InputError("--cylinders", "a fraction in [0, 1] is expected");
  if (!(a.blocks >= 0 && a.blocks <= 1))
    throw InputError("--blocks", "a fraction in [0, 1] is expected");
  if (a.cylinders + a.blocks > 1 + 1e-12)
    throw InputError("--blocks", "--cylinders " + num(a.cylinders) + " and --blocks " +
                                     num(a.blocks) + " sum to more than 1 (the rest are boards)");
  if (!(a.reach >= 0 && a.reach <= 10))
    throw InputError("--reach", "metres in [0, 10] are expected, got " + num(a.reach));
  o.domain = absolute(a.domain.empty() ? findTowerDomain() : a.domain);
  if (!a.cupMesh.empty()) {
    if (!a.cup) throw InputError("--cup-mesh", "needs --cup");
    o.cupMesh = absolute(a.cupMesh);
  }
  std::string why;
  if (!o.IsValid(&why)) throw InputError("options", why);

  const scene::Scene s = scene::generateTowerProblem(o);
  const std::string text = scene::writeScene(s, a.output);
  // Read it back as the file it becomes, with the same checks as `lgp check` (domain and mesh
  // resolved from the output's directory, the domain parsed and fit for the tower problem),
  // before anything is written.
  try {
    const scene::Scene back = scene::parseScene(text, a.output);
    scene::buildKinematics(back);
    const auto domain = std::make_shared<const logic::Domain>(logic::loadDomain(back.domain));
    levels::towerProblem(back, domain);
  } catch (const InputError& e) {
    // The scene's own failures are cited as the generated text's, never as the output file's
    // (it was not written); the domain's and the mesh's name their files.
    if (e.file() != a.output) throw;
    throw InputError(
        e.field().empty() ? "--output" : e.field(),
        "the generated scene fails its check" +
            (e.line() > 0 ? " at its line " + std::to_string(e.line()) : std::string()) + " (" +
            e.message() + "); nothing was written to '" + a.output + "'");
  }
  writeFileAtomic(a.output, text);

  std::string kinds;
  for (scene::ObjectKind k : {scene::ObjectKind::kCylinder, scene::ObjectKind::kBoard,
                              scene::ObjectKind::kBlock, scene::ObjectKind::kCup})
    if (const size_t n = s.objectsOfKind(k).size())
      kinds += (kinds.empty() ? "" : ", ") + std::to_string(n) + " " + scene::objectKindName(k);
  std::printf("wrote %s: %s, %zu objects (%s), seed %llu\n", a.output.c_str(), s.name.c_str(),
              s.objects.size(), kinds.c_str(), static_cast<unsigned long long>(o.seed));
  return 0;
}

}  // namespace

void registerGenCommand(CLI::App& app, Runner& run) {
  CLI::App* cmd = app.add_subcommand(
      "gen", "Write a random tower problem like the paper's experiment (same seed, same bytes)");
  auto a = std::make_shared<GenArgs>();
  cmd->add_option("-n,--objects", a->objects, "Number of objects, the cup included (1..1000)")
      ->required();
  cmd->add_option("-s,--seed", a->seed, "Random seed, a non-negative integer (default 0)")
      ->type_name("UINT");
  cmd->add_option("-o,--output", a->output, "Scene file to write (YAML), atomically")->required();
  cmd->add_option("--cylinders", a->cylinders, "Fraction of cylinders in [0, 1] (default 0.6)");
  cmd->add_option("--blocks", a->blocks,
                  "Fraction of blocks in [0, 1] (default 0); the rest are boards");
  cmd->add_option("--reach", a->reach,
                  "How far the robot's carriage may rise above its start, metres in [0, 10] "
                  "(default " +
                      num(scene::GeneratorOptions::kDefaultReach) + ")");
  cmd->add_flag("--cup", a->cup, "One object is a cup; the objective becomes cup_height");
  cmd->add_option("--cup-mesh", a->cupMesh, "Mesh file for the cup (with --cup)");
  cmd->add_option("--domain", a->domain,
                  "Logic domain file (default: assets/domains/tower.pddl, found from the "
                  "working directory or the executable)");
  cmd->add_option("--name", a->name, "Scene name (default random<N>_seed<S>)");
  cmd->callback([&run, a] { run = [a] { return gen(*a); }; });
}

}  // namespace lgp::app
