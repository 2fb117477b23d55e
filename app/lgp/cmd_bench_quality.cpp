// `lgp bench quality`: the plans the planner modes find on generated tower problems (issue #10,
// part 4). For every object count and seed it generates `lgp gen --objects N --seed S` and runs
// each mode (the default `guided`, UCT `mcts`, the paper's `random`) on it with the same
// budgets, one thread: best reward, depth, the bound of the pieces (levels::rewardBound),
// actions, time to the first feasible plan and to the final best, and whether the best plan's end
// configuration stands in the physics verifier (engine/physics: Bullet, docs/verify.md). Medians
// per object count and mode; --check exits 1 when the guided search misses a target: median depth
// >= 90 % of the bound up to 30 objects, >= 75 % above, and >= 95 % of its plans standing.
#include <algorithm>
#include <cstdio>
#include <functional>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "bench.hpp"
#include "lgp/core/error.hpp"
#include "lgp/core/file.hpp"
#include "lgp/core/stats.hpp"
#include "lgp/core/timer.hpp"
#include "lgp/levels/bound.hpp"
#include "lgp/levels/symbolic.hpp"
#include "lgp/logic/domain.hpp"
#include "lgp/physics/simulate.hpp"
#include "lgp/planner/evaluators.hpp"
#include "lgp/scene/generator.hpp"
#include "lgp/search/mcts.hpp"

namespace lgp::app {
namespace {

using json = nlohmann::ordered_json;

// The depth targets of the issue: fraction of the bound the median depth must reach.
double depthTarget(int objects) { return objects <= 30 ? 0.9 : 0.75; }

// The stand-rate target of the issue: the share of the guided search's plans that stand.
constexpr double kStandTarget = 0.95;

/// Whether the best plan's end configuration stands (nullopt: not checked, "-" in the table):
/// the physics verifier with its default options, unless --no-verify.
using StandCheck =
    std::function<std::optional<bool>(const scene::Scene&, const search::Candidate& best)>;

struct QualityArgs {
  std::string objects = "8,12,20,30,50";
  int seeds = 6;
  int firstSeed = 100;
  std::string modes = "guided,mcts,random";
  double seconds = 10;  // per problem and mode
  int rollouts = 0;     // 0: the scene's planner block (lgp plan's default)
  std::string domain;
  std::string json;
  bool check = false;
  bool noVerify = false;
  double margin = -1;     // >= 0: the objective's stability_margin instead of the default
  double clearance = -1;  // >= 0: the objective's clearance instead of the default
  StandCheck stands;      // optional; see StandCheck
};

struct Run {
  int objects = 0;
  uint64_t seed = 0;
  search::Mode mode{};
  levels::RewardBound bound;
  bool found = false, feasible = false;
  double reward = 0, score = 0;
  int depth = 0, actions = 0, iterations = 0, simplifications = 0;
  double seconds = 0, firstFeasible = -1, best = -1;
  std::string stop;
  std::optional<bool> stands;
};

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

std::string secondsText(double s) {
  if (s < 0) return "-";
  char b[32];
  std::snprintf(b, sizeof b, "%.2f s", s);
  return b;
}

double medianOf(const std::vector<Run>& runs, const std::function<double(const Run&)>& f) {
  std::vector<double> v;
  for (const Run& r : runs) v.push_back(f(r));
  return median(v);
}

int benchQuality(QualityArgs& a) {
  checkOutputFile(a.json, "--json");  // before any work, not after it
  const std::vector<int> counts = parseInts(a.objects, "--objects");
  if (a.seeds < 1 || a.seeds > 1000) throw InputError("--seeds", "1..1000 expected");
  if (!(a.seconds > 0)) throw InputError("--seconds", "a positive number of seconds is expected");
  if (a.rollouts < 0) throw InputError("--rollouts", "0 (the scene's) or a positive count");
  std::vector<search::Mode> modes;
  {
    std::stringstream in(a.modes);
    std::string name;
    while (std::getline(in, name, ',')) {
      search::Mode m;
      if (!search::parseMode(name, &m))
        throw InputError("--modes", "guided, mcts or random expected, got '" + name + "'");
      modes.push_back(m);
    }
    if (modes.empty()) throw InputError("--modes", "at least one mode is expected");
  }
  if (a.check && std::find(modes.begin(), modes.end(), search::Mode::kGuided) == modes.end())
    throw InputError("--check",
                     "has no effect without guided in --modes (the targets are the "
                     "guided search's)");
  TowerProblemSet set;
  set.domain = a.domain;
  const auto domain = set.validateAndLoadDomain();

  std::printf("lgp bench quality: objects %s x %d seeds (from %d), modes %s, %g s per run%s; %s\n",
              a.objects.c_str(), a.seeds, a.firstSeed, a.modes.c_str(), a.seconds,
              a.rollouts > 0 ? (", " + std::to_string(a.rollouts) + " rollouts").c_str()
                             : ", the scene's rollouts",
              cpuModel().c_str());
  std::fflush(stdout);
  std::vector<Run> runs;
  for (int n : counts) {
    for (int k = 0; k < a.seeds; ++k) {
      scene::GeneratorOptions g;
      g.objects = n;
      g.seed = static_cast<uint64_t>(a.firstSeed + k);
      g.domain = set.domain;
      scene::Scene sc = scene::generateTowerProblem(g);
      if (a.margin >= 0) sc.objective.stabilityMargin = a.margin;
      if (a.clearance >= 0) sc.objective.clearance = a.clearance;
      const logic::Problem problem = levels::towerProblem(sc, domain);
      for (search::Mode mode : modes) {
        // What `lgp plan SCENE --mode M --seconds S` does.
        search::Options o = planner::searchOptionsFromScene(sc);
        o.mode = mode;
        o.seconds = a.seconds;
        if (a.rollouts > 0) o.rollouts = a.rollouts;
        search::Mcts mcts(
            problem, planner::level1Evaluator(sc, problem, planner::searchEndSpaceSolverOptions()),
            o);
        Stopwatch clock;
        mcts.run();
        const search::Report rep = mcts.report();
        Run r;
        r.objects = n;
        r.seed = g.seed;
        r.mode = mode;
        r.bound = levels::rewardBound(sc);
        r.seconds = clock.seconds();
        r.iterations = rep.counters.iterations;
        r.simplifications = rep.counters.simplifications;
        r.firstFeasible = rep.counters.firstFeasibleSeconds;
        r.best = rep.counters.bestSeconds;
        r.stop = search::stopReasonName(rep.stop);
        if (const search::Candidate* b = rep.best()) {
          r.found = true;
          const search::Level1Result& e = b->levels.level1;
          r.feasible = e.feasible();
          // An infeasible plan counts as depth 0: it does not stand.
          r.depth = r.feasible ? e.depth : 0;
          r.reward = r.feasible ? e.reward : 0;
          r.score = e.score;
          r.actions = static_cast<int>(b->actions.size());
          if (a.stands) r.stands = a.stands(sc, *b);
        }
        runs.push_back(r);
        std::fprintf(stderr, "\r  %d objects, seed %llu, %s: depth %d of %d   ", n,
                     static_cast<unsigned long long>(g.seed), search::modeName(mode), r.depth,
                     r.bound.depth);
        std::fflush(stderr);
      }
    }
  }
  std::fprintf(stderr, "\r%60s\r", "");

  std::printf(
      "\n| objects | mode | problems | feasible | median depth | bound | %% of bound | median "
      "reward | reward bound | actions | first feasible | best found | time | stands |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  bool met = true;
  int guidedChecked = 0, guidedStanding = 0;  // the stand rate over all of the guided plans
  json rows = json::array();
  for (int n : counts) {
    for (search::Mode mode : modes) {
      std::vector<Run> group;
      for (const Run& r : runs)
        if (r.objects == n && r.mode == mode) group.push_back(r);
      const double depth = medianOf(group, [](const Run& r) { return r.depth; });
      const double bound = medianOf(group, [](const Run& r) { return r.bound.depth; });
      const double share = bound > 0 ? depth / bound : 1.0;
      const double reward = medianOf(group, [](const Run& r) { return r.reward; });
      const double rewardBound = medianOf(group, [](const Run& r) { return r.bound.reward; });
      const double actions = medianOf(group, [](const Run& r) { return r.actions; });
      const double first = medianOf(group, [](const Run& r) { return r.firstFeasible; });
      const double best = medianOf(group, [](const Run& r) { return r.best; });
      const double time = medianOf(group, [](const Run& r) { return r.seconds; });
      int feasible = 0, standsChecked = 0, standing = 0;
      for (const Run& r : group) {
        feasible += r.feasible ? 1 : 0;
        if (r.stands) {
          ++standsChecked;
          standing += *r.stands ? 1 : 0;
        }
      }
      const std::string stands =
          standsChecked ? std::to_string(standing) + "/" + std::to_string(standsChecked) : "-";
      if (mode == search::Mode::kGuided) {
        guidedChecked += standsChecked;
        guidedStanding += standing;
      }
      const bool ok = mode != search::Mode::kGuided || share >= depthTarget(n) - 1e-12;
      met = met && ok;
      std::printf(
          "| %d | %s | %zu | %d | %.1f | %.0f | %.0f%%%s | %.1f | %.1f | %.1f | %s | %s | "
          "%s | %s |\n",
          n, search::modeName(mode), group.size(), feasible, depth, bound, 100 * share,
          ok ? "" : " (missed)", reward, rewardBound, actions, secondsText(first).c_str(),
          secondsText(best).c_str(), secondsText(time).c_str(), stands.c_str());
      json samples = json::array();
      for (const Run& r : group)
        samples.push_back({{"seed", r.seed},
                           {"feasible", r.feasible},
                           {"depth", r.depth},
                           {"bound_depth", r.bound.depth},
                           {"reward", r.reward},
                           {"score", r.score},
                           {"actions", r.actions},
                           {"iterations", r.iterations},
                           {"simplifications", r.simplifications},
                           {"first_feasible_seconds", r.firstFeasible},
                           {"best_seconds", r.best},
                           {"seconds", r.seconds},
                           {"stop", r.stop},
                           {"stands", r.stands ? json(*r.stands) : json(nullptr)}});
      rows.push_back({{"objects", n},
                      {"mode", search::modeName(mode)},
                      {"median_depth", depth},
                      {"bound_depth", bound},
                      {"share_of_bound", share},
                      {"median_reward", reward},
                      {"median_seconds", time},
                      {"target_met", ok},
                      {"runs", samples}});
    }
  }
  std::printf(
      "\ndepth targets of the guided search (>= 90%% of the bound up to 30 objects, "
      ">= 75%% above): %s\n",
      met ? "met" : "MISSED");
  if (guidedChecked > 0) {
    const double rate = static_cast<double>(guidedStanding) / guidedChecked;
    const bool standMet = rate >= kStandTarget - 1e-12;
    std::printf("stand rate of the guided search's plans (>= %.0f%%): %d/%d = %.1f%%: %s\n",
                100 * kStandTarget, guidedStanding, guidedChecked, 100 * rate,
                standMet ? "met" : "MISSED");
    met = met && standMet;
  }
  if (!a.json.empty()) {
    json j = {
        {"benchmark", "quality"},
        {"cpu", cpuModel()},
        {"seeds", a.seeds},
        {"first_seed", a.firstSeed},
        {"seconds", a.seconds},
        {"rollouts", a.rollouts},
        {"verified", !a.noVerify},
        {"guided_stand_rate",
         guidedChecked ? json(static_cast<double>(guidedStanding) / guidedChecked) : json(nullptr)},
        {"rows", rows}};
    writeFileAtomic(a.json, j.dump(2) + "\n");
    std::printf("wrote %s\n", a.json.c_str());
  }
  return !a.check || met ? 0 : 1;
}

}  // namespace

void registerBenchQuality(CLI::App& bench, Runner& run) {
  CLI::App* cmd = bench.add_subcommand(
      "quality", "Plans of the planner modes on generated tower problems against the bound");
  auto a = std::make_shared<QualityArgs>();
  cmd->add_option("--objects", a->objects,
                  "Object counts, comma-separated (default 8,12,20,30,50)");
  cmd->add_option("--seeds", a->seeds, "Problems per object count (default 6)");
  cmd->add_option("--first-seed", a->firstSeed,
                  "Generator seed of the first problem (default 100)");
  cmd->add_option("--modes", a->modes,
                  "Planner modes, comma-separated (default guided,mcts,random)");
  cmd->add_option("--seconds", a->seconds, "Wall-clock budget per problem and mode (default 10)");
  cmd->add_option("--rollouts", a->rollouts,
                  "Iteration budget per run (default 0: the scene's, as lgp plan)");
  cmd->add_option("--domain", a->domain, "The tower domain (default: assets/domains/tower.pddl)");
  cmd->add_option("--json", a->json, "Write the results as JSON to this file (atomically)");
  cmd->add_flag("--check", a->check,
                "Exit 1 when the guided search misses a target (depth, stand rate)");
  cmd->add_option("--stability-margin", a->margin,
                  "The objective's stability_margin in metres (default: the scene format's)")
      ->check(CLI::Range(0.0, 0.1));
  cmd->add_option("--clearance", a->clearance,
                  "The objective's clearance in metres (default: the scene format's)")
      ->check(CLI::Range(0.0, 0.05));
  cmd->add_flag("--no-verify", a->noVerify,
                "Do not simulate the best plans (the stand-rate column stays empty)");
  cmd->callback([&run, a] {
    if (!a->noVerify)
      a->stands = [](const scene::Scene& sc, const search::Candidate& best) -> std::optional<bool> {
        const std::vector<Pose>& poses = best.levels.level1.poses;
        if (poses.empty()) return std::nullopt;
        return physics::simulate(physics::bodiesFromScene(sc, poses)).stands();
      };
    run = [a] { return benchQuality(*a); };
  });
}

}  // namespace lgp::app
