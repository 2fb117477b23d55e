// `lgp bench rollout`: symbolic rollouts back to back on the random tower problems of
// `lgp bench endspace` (the same problems and seeds), without the level-1 solves in between:
// what one rollout costs when its data stays in the caches, per object count, median and max.
// `lgp bench endspace` times the same rollouts each right after a level-1 solve.
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "assets.hpp"
#include "bench.hpp"
#include "lgp/core/error.hpp"
#include "lgp/core/file.hpp"
#include "lgp/core/rng.hpp"
#include "lgp/core/stats.hpp"
#include "lgp/core/timer.hpp"
#include "lgp/levels/symbolic.hpp"
#include "lgp/logic/domain.hpp"
#include "lgp/scene/generator.hpp"
#include "lgp/search/rollout.hpp"

namespace lgp::app {
namespace {

namespace fs = std::filesystem;
using json = nlohmann::ordered_json;

struct RolloutArgs {
  int minObjects = 10;
  int maxObjects = 100;
  int stepObjects = 5;
  int seeds = 2;
  int rollouts = 200;
  int maxDepth = 100;
  std::string domain;
  std::string json;
};

struct Row {
  int objects = 0;
  int problems = 0;
  std::vector<double> seconds;  // per rollout
  std::vector<double> steps;    // per rollout
};

int benchRollout(const RolloutArgs& a) {
  if (a.minObjects < 1 || a.maxObjects > 1000 || a.minObjects > a.maxObjects)
    throw InputError("--min-objects/--max-objects", "1 <= min <= max <= 1000 expected");
  if (a.stepObjects < 1) throw InputError("--step", "a positive step is expected");
  if (a.seeds < 1 || a.seeds > 1000) throw InputError("--seeds", "1..1000 expected");
  if (a.rollouts < 1 || a.rollouts > 100000) throw InputError("--rollouts", "1..100000 expected");
  if (a.maxDepth < 1) throw InputError("--max-depth", "a positive integer is expected");
  const std::string domainPath =
      a.domain.empty() ? fs::absolute(findTowerDomain()).lexically_normal().string() : a.domain;
  auto domain = std::make_shared<const logic::Domain>(logic::loadDomain(domainPath));

  std::printf("lgp bench rollout: %d..%d objects (step %d) x %d seeds x %d rollouts; %s\n",
              a.minObjects, a.maxObjects, a.stepObjects, a.seeds, a.rollouts, cpuModel().c_str());
  std::fflush(stdout);
  std::vector<Row> rows;
  for (int n = a.minObjects; n <= a.maxObjects; n += a.stepObjects) {
    Row row;
    row.objects = n;
    for (int k = 0; k < a.seeds; ++k) {
      // The problems and rollout seeds of `lgp bench endspace`.
      scene::GeneratorOptions g;
      g.objects = n;
      g.seed = static_cast<uint64_t>(1000 * n + k);
      g.domain = domainPath;
      const scene::Scene sc = scene::generateTowerProblem(g);
      const logic::Problem problem = levels::towerProblem(sc, domain);
      search::RolloutWorkspace ws(problem);
      std::vector<logic::GroundAction> actions;
      logic::State state;
      for (int r = 0; r < a.rollouts; ++r) {
        Rng rng(search::deriveSeed(g.seed, 0, static_cast<uint64_t>(r)));
        state = problem.initialState();
        actions.clear();
        Stopwatch clock;
        const int steps = search::rollout(state, a.maxDepth, rng, ws, actions);
        row.seconds.push_back(clock.seconds());
        row.steps.push_back(steps);
      }
      ++row.problems;
    }
    rows.push_back(std::move(row));
    std::fprintf(stderr, "\r  %d objects done   ", n);
    std::fflush(stderr);
  }
  std::fprintf(stderr, "\r");

  std::printf("\n| objects | problems | rollouts | steps (median) | median | max | per step |\n");
  std::printf("|---|---|---|---|---|---|---|\n");
  json out = json::array();
  for (const Row& r : rows) {
    const double med = median(r.seconds), steps = median(r.steps);
    const double mx = *std::max_element(r.seconds.begin(), r.seconds.end());
    std::printf("| %d | %d | %zu | %.0f | %s | %s | %s |\n", r.objects, r.problems,
                r.seconds.size(), steps, benchTime(med).c_str(), benchTime(mx).c_str(),
                benchTime(steps > 0 ? med / steps : 0.0).c_str());
    out.push_back({{"objects", r.objects},
                   {"problems", r.problems},
                   {"rollouts", r.seconds.size()},
                   {"median_steps", steps},
                   {"median_seconds", med},
                   {"max_seconds", mx}});
  }
  if (!a.json.empty()) {
    json j = {{"benchmark", "rollout"},
              {"cpu", cpuModel()},
              {"objects", {{"min", a.minObjects}, {"max", a.maxObjects}, {"step", a.stepObjects}}},
              {"seeds", a.seeds},
              {"rollouts_per_problem", a.rollouts},
              {"max_depth", a.maxDepth},
              {"rows", out}};
    writeFileAtomic(a.json, j.dump(2) + "\n");
    std::printf("wrote %s\n", a.json.c_str());
  }
  return 0;
}

}  // namespace

void registerBenchRollout(CLI::App& bench, Runner& run) {
  CLI::App* cmd = bench.add_subcommand(
      "rollout",
      "Symbolic rollouts back to back (no level-1 solves between them) on the problems of "
      "'lgp bench endspace'");
  auto a = std::make_shared<RolloutArgs>();
  cmd->add_option("--min-objects", a->minObjects, "Smallest problem (default 10)");
  cmd->add_option("--max-objects", a->maxObjects, "Largest problem (default 100)");
  cmd->add_option("--step", a->stepObjects, "Object-count step (default 5)");
  cmd->add_option("--seeds", a->seeds, "Random problems per object count (default 2)");
  cmd->add_option("--rollouts", a->rollouts, "Rollouts per problem (default 200)");
  cmd->add_option("--max-depth", a->maxDepth, "Actions per rollout at most (default 100)");
  cmd->add_option("--domain", a->domain, "The tower domain (default: assets/domains/tower.pddl)");
  cmd->add_option("--json", a->json, "Write the results as JSON to this file (atomically)");
  cmd->callback([&run, a] { run = [a] { return benchRollout(*a); }; });
}

}  // namespace lgp::app
