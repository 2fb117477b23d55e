// `lgp bench rollout`: symbolic rollouts back to back on the random tower problems of
// `lgp bench endspace` (the same problems and seeds), without the level-1 solves in between:
// what one rollout costs when its data stays in the caches, per object count, median and max.
// `lgp bench endspace` times the same rollouts each right after a level-1 solve.
#include <algorithm>
#include <cstdio>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "bench.hpp"
#include "lgp/core/error.hpp"
#include "lgp/core/file.hpp"
#include "lgp/core/rng.hpp"
#include "lgp/core/stats.hpp"
#include "lgp/core/timer.hpp"
#include "lgp/levels/symbolic.hpp"
#include "lgp/logic/domain.hpp"
#include "lgp/search/rollout.hpp"

namespace lgp::app {
namespace {

using json = nlohmann::ordered_json;

struct RolloutArgs {
  TowerProblemSet set;
  int rollouts = 200;
  std::string json;
};

struct Row {
  int objects = 0;
  int problems = 0;
  std::vector<double> seconds;  // per rollout
  std::vector<double> steps;    // per rollout
};

int benchRollout(RolloutArgs& a) {
  checkOutputFile(a.json, "--json");  // before any work, not after it
  if (a.rollouts < 1 || a.rollouts > 100000) throw InputError("--rollouts", "1..100000 expected");
  TowerProblemSet& set = a.set;
  const auto domain = set.validateAndLoadDomain();

  std::printf("lgp bench rollout: %d..%d objects (step %d) x %d seeds x %d rollouts; %s\n",
              set.minObjects, set.maxObjects, set.stepObjects, set.seeds, a.rollouts,
              cpuModel().c_str());
  std::fflush(stdout);
  std::vector<Row> rows;
  for (int n = set.minObjects; n <= set.maxObjects; n += set.stepObjects) {
    Row row;
    row.objects = n;
    for (int k = 0; k < set.seeds; ++k) {
      // The problems and rollout seeds of `lgp bench endspace`.
      const scene::Scene sc = set.generate(n, k);
      const std::uint64_t seed = TowerProblemSet::seedOf(n, k);
      const logic::Problem problem = levels::towerProblem(sc, domain);
      search::RolloutWorkspace ws(problem);
      std::vector<logic::GroundAction> actions;
      logic::State state;
      for (int r = 0; r < a.rollouts; ++r) {
        Rng rng(search::deriveSeed(seed, 0, static_cast<uint64_t>(r)));
        state = problem.initialState();
        actions.clear();
        Stopwatch clock;
        const int steps = search::rollout(state, set.maxDepth, rng, ws, actions);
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
    json j = {
        {"benchmark", "rollout"},
        {"cpu", cpuModel()},
        {"objects", {{"min", set.minObjects}, {"max", set.maxObjects}, {"step", set.stepObjects}}},
        {"seeds", set.seeds},
        {"rollouts_per_problem", a.rollouts},
        {"max_depth", set.maxDepth},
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
  a->set.addOptions(*cmd);
  cmd->add_option("--rollouts", a->rollouts, "Rollouts per problem (default 200)");
  cmd->add_option("--json", a->json, "Write the results as JSON to this file (atomically)");
  cmd->callback([&run, a] { run = [a] { return benchRollout(*a); }; });
}

}  // namespace lgp::app
