// `lgp bench quality`: the plans the planner modes find on generated tower problems (issues #10
// and #21). For every generator variant (the default one; blocks and a cup: `--blocks 0.4
// --cylinders 0.3 --cup`), object count and seed it generates the problem and runs each mode
// (the default `guided`, UCT `mcts`, the paper's `random`) on it as `lgp plan` does, one thread,
// levels 1-3 by default (the multi-bound search, docs/search.md): whether a plan passed every
// level, best reward, depth, the bound of the pieces (levels::rewardBound), actions, time to the
// first feasible level-1 candidate, to the first plan and to the end, refinements, and whether
// the plan's end configuration stands in the physics verifier (engine/physics: Bullet,
// docs/verify.md). Medians per variant, object count and mode; --check exits 1 when the guided
// search misses a target: median depth >= 90 % of the bound up to 30 objects, >= 75 % above,
// >= 95 % of its plans standing, and with levels 2-3 a plan on >= 99 % of the problems, the
// median first plan within 1 s at 20 objects and 5 s at 50, the whole run within 10 s at 50.
// Then the scenes of other robots (`--robot-scenes`, default the Panda's shipped scenes), one
// problem each, a row each: their plans count for the plan, stand and margin rates, their depth
// and times are reported only.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>
#include <map>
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
#include "lgp/physics/equilibrium.hpp"
#include "lgp/physics/simulate.hpp"
#include "lgp/planner/evaluators.hpp"
#include "lgp/planner/refine.hpp"
#include "lgp/scene/generator.hpp"
#include "lgp/search/mcts.hpp"

namespace lgp::app {
namespace {

using json = nlohmann::ordered_json;

// The depth targets of the issue: fraction of the bound the median depth must reach.
double depthTarget(int objects) { return objects <= 30 ? 0.9 : 0.75; }

// The stand-rate target of the issue: the share of the guided search's plans that stand.
constexpr double kStandTarget = 0.95;
// Issue #21: the share of problems with a plan that passes every requested level, and the
// medians of the time to the first plan (<= 20 objects: 1 s; <= 50: 5 s) and of the whole run
// (50 objects: 10 s).
constexpr double kPlanTarget = 0.99;
double firstPlanTarget(int objects) { return objects <= 20 ? 1.0 : objects <= 50 ? 5.0 : 60.0; }
constexpr double kRunTarget50 = 10.0;

/// What the physics says of the plan's end configuration: does it stand (the verifier with its
/// default options), and its static-equilibrium margin (physics/equilibrium.hpp; -1: none).
struct Verified {
  bool stands = false;
  double margin = -1;
};
/// The check (nullopt: not checked, "-" in the table), unless --no-verify.
using StandCheck =
    std::function<std::optional<Verified>(const scene::Scene&, const search::Candidate& best)>;
// Issue #21: every plan's equilibrium margin at least this (m).
constexpr double kMarginTarget = 0.005;

struct QualityArgs {
  std::string objects = "8,12,20,30,50";
  int seeds = 6;
  int firstSeed = 100;
  std::string modes = "guided,mcts,random";
  std::string variants = "default,blocks-cup";
  int levels = 3;       // levels a plan must pass (lgp plan --levels)
  double seconds = 10;  // per problem and mode
  int rollouts = 0;     // 0: the scene's planner block (lgp plan's default)
  std::string domain;
  std::vector<std::string> robotScenes;  // empty: kRobotScenes; {"none"}: none
  std::string json;
  bool check = false;
  bool noVerify = false;
  double margin = -1;     // >= 0: the objective's stability_margin instead of the default
  double clearance = -1;  // >= 0: the objective's clearance instead of the default
  StandCheck stands;      // optional; see StandCheck
  // > 0: the guided search again with this many times the iterations and seconds, level 1 only,
  // the reward of its best feasible end configuration the reference of each problem.
  int reference = 0;
};
// Issue #21: the blocks-and-cup plans' reward against a 50x budget's.
constexpr double kReferenceTarget = 0.97;

struct Run {
  std::string variant;
  int objects = 0;
  uint64_t seed = 0;
  search::Mode mode{};
  levels::RewardBound bound;
  bool found = false, feasible = false;
  double reward = 0, score = 0;
  int depth = 0, actions = 0, iterations = 0, simplifications = 0;
  double seconds = 0, firstFeasible = -1, best = -1;
  bool plan = false;      // a candidate passed every requested level
  double firstPlan = -1;  // search time of the first plan (levels >= 2), s
  int refinements = 0, refuted = 0, repaired = 0;
  // The near-miss repairs that made refined candidates pass (their first word: starts,
  // clearance, margins), one entry per repaired candidate.
  std::vector<std::string> repairs;
  std::string stop;
  std::optional<bool> stands;
  double margin = -1;  // of the plan's end configuration (-1: not in equilibrium or not checked)
  double referenceReward = -1;  // the --reference run's best feasible reward (-1: not run)
};

std::string secondsText(double s) {
  if (s < 0) return "-";
  char b[32];
  std::snprintf(b, sizeof b, "%.2f s", s);
  return b;
}

// "min / median" of margins in mm ("-" when none; "none" for -1: not in equilibrium).
std::string marginText(std::vector<double> m) {
  if (m.empty()) return "-";
  std::sort(m.begin(), m.end());
  auto mm = [](double v) {
    char b[32];
    if (v < 0)
      std::snprintf(b, sizeof b, "none");
    else
      std::snprintf(b, sizeof b, "%.1f mm", v * 1e3);
    return std::string(b);
  };
  return mm(m.front()) + " / " + mm(median(m));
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
  if (a.levels < 1 || a.levels > 3) throw InputError("--levels", "1, 2 or 3 expected");
  const std::vector<GeneratorVariant> variants = parseVariants(a.variants, "--variants");
  TowerProblemSet set;
  set.domain = a.domain;
  const auto domain = set.validateAndLoadDomain();
  const std::vector<scene::Scene> robotScenes = loadRobotScenes(a.robotScenes);

  std::printf(
      "lgp bench quality: variants %s, objects %s x %d seeds (from %d), modes %s, levels 1-%d, "
      "%g s per run%s; %s\n",
      a.variants.c_str(), a.objects.c_str(), a.seeds, a.firstSeed, a.modes.c_str(), a.levels,
      a.seconds,
      a.rollouts > 0 ? (", " + std::to_string(a.rollouts) + " rollouts").c_str()
                     : ", the scene's rollouts",
      cpuModel().c_str());
  std::fflush(stdout);
  std::vector<Run> runs;
  // One problem under every mode.
  auto runProblem = [&](const std::string& name, int n, uint64_t seed, const scene::Scene& sc,
                        const logic::Problem& problem) {
    for (search::Mode mode : modes) {
      // What `lgp plan SCENE --mode M --seconds S` does.
      search::Options o = planner::searchOptionsFromScene(sc);
      o.mode = mode;
      o.seconds = a.seconds;
      if (a.rollouts > 0) o.rollouts = a.rollouts;
      search::Mcts mcts(
          problem, planner::level1Evaluator(sc, problem, planner::searchEndSpaceSolverOptions()),
          o);
      planner::configureSearch(mcts, sc, problem);  // as lgp plan
      planner::RefineOptions ro;
      ro.levels = a.levels;
      if (a.levels >= 2) mcts.setRefiner(planner::refiner(sc, problem, ro), ro.top);
      Stopwatch clock;
      mcts.run();
      const search::Report rep = mcts.report();
      Run r;
      r.variant = name;
      r.objects = n;
      r.seed = seed;
      r.mode = mode;
      r.bound = levels::rewardBound(sc);
      r.seconds = clock.seconds();
      r.iterations = rep.counters.iterations;
      r.simplifications = rep.counters.simplifications;
      r.firstFeasible = rep.counters.firstFeasibleSeconds;
      r.best = rep.counters.bestSeconds;
      r.stop = search::stopReasonName(rep.stop);
      r.refinements = rep.counters.refinements;
      r.refuted = rep.counters.refuted;
      r.repaired = rep.counters.repaired;
      for (const search::Candidate& c : rep.candidates)
        if (c.refined && !c.refuted() && !c.repair.empty())
          r.repairs.push_back(c.repair.substr(0, c.repair.find(' ')));
      r.firstPlan = a.levels >= 2 ? rep.counters.firstPlanSeconds : r.firstFeasible;
      // The plan: the best candidate that passed every requested level (lgp plan's).
      const int planIndex = planner::bestPlan(rep.candidates, a.levels);
      r.plan = planIndex >= 0;
      const search::Candidate* b =
          a.levels >= 2 ? (r.plan ? &rep.candidates[static_cast<size_t>(planIndex)] : nullptr)
                        : rep.best();
      if (b) {
        r.found = true;
        const search::Level1Result& e = b->levels.level1;
        r.feasible = e.feasible();
        // An infeasible plan counts as depth 0: it does not stand.
        r.depth = r.feasible ? e.depth : 0;
        r.reward = r.feasible ? e.reward : 0;
        r.score = e.score;
        r.actions = static_cast<int>(b->actions.size());
        if (a.stands)
          if (const std::optional<Verified> v = a.stands(sc, *b)) {
            r.stands = v->stands;
            r.margin = v->margin;
          }
      }
      if (a.reference > 0 && mode == search::Mode::kGuided) {
        // The same search with `reference` times the budget, level 1 (the reward is its).
        search::Options big = o;
        big.rollouts = o.rollouts * a.reference;
        big.seconds = o.seconds * a.reference;
        search::Mcts ref(
            problem, planner::level1Evaluator(sc, problem, planner::searchEndSpaceSolverOptions()),
            big);
        planner::configureSearch(ref, sc, problem);
        ref.run();
        r.referenceReward = 0;
        for (const search::Candidate& c : ref.candidates())
          if (c.levels.level1.feasible())
            r.referenceReward = std::max(r.referenceReward, c.levels.level1.reward);
      }
      runs.push_back(r);
      std::fprintf(stderr, "\r  %s, %d objects, seed %llu, %s: depth %d of %d%s   ", name.c_str(),
                   n, static_cast<unsigned long long>(seed), search::modeName(mode), r.depth,
                   r.bound.depth, a.levels >= 2 && !r.plan ? ", no plan" : "");
      std::fflush(stderr);
    }
  };
  for (const GeneratorVariant& variant : variants) {
    for (int n : counts) {
      for (int k = 0; k < a.seeds; ++k) {
        const scene::GeneratorOptions g =
            variant.options(n, static_cast<uint64_t>(a.firstSeed + k), set.domain);
        scene::Scene sc = scene::generateTowerProblem(g);
        if (a.margin >= 0) sc.objective.stabilityMargin = a.margin;
        if (a.clearance >= 0) sc.objective.clearance = a.clearance;
        runProblem(variant.name, n, g.seed, sc, levels::towerProblem(sc, domain));
      }
    }
  }
  // The other robots' scenes: one problem each, its own domain and seed.
  for (scene::Scene sc : robotScenes) {
    if (a.margin >= 0) sc.objective.stabilityMargin = a.margin;
    if (a.clearance >= 0) sc.objective.clearance = a.clearance;
    const auto own = std::make_shared<const logic::Domain>(logic::loadDomain(sc.domain));
    runProblem(sc.name, static_cast<int>(sc.objects.size()), sc.planner.seed, sc,
               levels::towerProblem(sc, own));
  }
  std::fprintf(stderr, "\r%60s\r", "");

  std::printf(
      "\n| variant | objects | mode | problems | plans | median depth | bound | %% of bound | "
      "median reward | reward bound | actions | first feasible | first plan | time | "
      "refinements | refuted | repaired | stands | margin (min / median) |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  bool met = true, depthMet = true, timeMet = true;
  int guidedChecked = 0, guidedStanding = 0;    // the stand rate over all of the guided plans
  int guidedMargins = 0, guidedMarginsMet = 0;  // plans checked, with margin >= the target
  int guidedRuns = 0, guidedPlans = 0;          // problems and plans of the guided search
  json rows = json::array();
  // The rows: each variant and object count, then each robot scene (reported, its depth and
  // times not among the targets: those are the generated problems').
  struct Group {
    std::string name;
    int n = 0;
    bool cup = false, robot = false;
  };
  std::vector<Group> groups;
  for (const GeneratorVariant& variant : variants)
    for (int n : counts) groups.push_back({variant.name, n, variant.cup, false});
  for (const scene::Scene& sc : robotScenes)
    groups.push_back({sc.name, static_cast<int>(sc.objects.size()),
                      sc.objective.type == scene::ObjectiveType::kCupHeight, true});
  for (const Group& gr : groups) {
    const int n = gr.n;
    {
      for (search::Mode mode : modes) {
        std::vector<Run> group;
        for (const Run& r : runs)
          if (r.variant == gr.name && r.objects == n && r.mode == mode) group.push_back(r);
        const double depth = medianOf(group, [](const Run& r) { return r.depth; });
        const double bound = medianOf(group, [](const Run& r) { return r.bound.depth; });
        const double share = bound > 0 ? depth / bound : 1.0;
        const double reward = medianOf(group, [](const Run& r) { return r.reward; });
        const double rewardBound = medianOf(group, [](const Run& r) { return r.bound.reward; });
        const double actions = medianOf(group, [](const Run& r) { return r.actions; });
        const double first = medianOf(group, [](const Run& r) { return r.firstFeasible; });
        // A problem without a plan counts as never: +inf in the median.
        const double firstPlan = medianOf(group, [](const Run& r) {
          return r.plan && r.firstPlan >= 0 ? r.firstPlan : std::numeric_limits<double>::infinity();
        });
        const double time = medianOf(group, [](const Run& r) { return r.seconds; });
        int feasible = 0, plans = 0, standsChecked = 0, standing = 0, refinements = 0, refuted = 0,
            repaired = 0, marginsMet = 0;
        std::vector<double> margins;
        for (const Run& r : group) {
          if (r.stands) {
            margins.push_back(r.margin);
            marginsMet += r.margin >= kMarginTarget - 1e-9;
          }
          feasible += r.feasible ? 1 : 0;
          plans += r.plan ? 1 : 0;
          refinements += r.refinements;
          refuted += r.refuted;
          repaired += r.repaired;
          if (r.stands) {
            ++standsChecked;
            standing += *r.stands ? 1 : 0;
          }
        }
        const std::string stands =
            standsChecked ? std::to_string(standing) + "/" + std::to_string(standsChecked) : "-";
        const bool guided = mode == search::Mode::kGuided;
        if (guided) {
          guidedChecked += standsChecked;
          guidedStanding += standing;
          guidedRuns += static_cast<int>(group.size());
          guidedMargins += static_cast<int>(margins.size());
          guidedMarginsMet += marginsMet;
          guidedPlans += a.levels >= 2 ? plans : feasible;
        }
        // The depth targets are the tower objective's (cup_height rewards the cup's height).
        const bool ok = !guided || gr.cup || gr.robot || share >= depthTarget(n) - 1e-12;
        // With levels 2-3: the time targets of the first plan and of the whole run.
        const bool timeOk = !guided || a.levels < 2 || gr.robot ||
                            (firstPlan <= firstPlanTarget(n) && (n != 50 || time <= kRunTarget50));
        depthMet = depthMet && ok;
        timeMet = timeMet && timeOk;
        met = met && ok && timeOk;
        std::printf(
            "| %s | %d | %s | %zu | %d | %.1f | %.0f | %.0f%%%s | %.1f | %.1f | %.1f | %s | %s%s | "
            "%s | %d | %d | %d | %s | %s |\n",
            gr.name.c_str(), n, search::modeName(mode), group.size(),
            a.levels >= 2 ? plans : feasible, depth, bound, 100 * share, ok ? "" : " (missed)",
            reward, rewardBound, actions, secondsText(first).c_str(),
            std::isfinite(firstPlan) ? secondsText(firstPlan).c_str() : "never",
            timeOk ? "" : " (missed)", secondsText(time).c_str(), refinements, refuted, repaired,
            stands.c_str(), marginText(margins).c_str());
        json samples = json::array();
        for (const Run& r : group)
          samples.push_back({{"seed", r.seed},
                             {"feasible", r.feasible},
                             {"plan", r.plan},
                             {"first_plan_seconds", r.firstPlan},
                             {"refinements", r.refinements},
                             {"refuted", r.refuted},
                             {"repaired", r.repaired},
                             {"repairs", r.repairs},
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
                             {"stands", r.stands ? json(*r.stands) : json(nullptr)},
                             {"margin", r.stands ? json(r.margin) : json(nullptr)},
                             {"reference_reward",
                              r.referenceReward >= 0 ? json(r.referenceReward) : json(nullptr)}});
        rows.push_back({{"variant", gr.name},
                        {"robot_scene", gr.robot},
                        {"objects", n},
                        {"mode", search::modeName(mode)},
                        {"plans", a.levels >= 2 ? plans : feasible},
                        {"median_first_plan_seconds",
                         std::isfinite(firstPlan) ? json(firstPlan) : json(nullptr)},
                        {"median_depth", depth},
                        {"bound_depth", bound},
                        {"share_of_bound", share},
                        {"median_reward", reward},
                        {"median_seconds", time},
                        {"target_met", ok && timeOk},
                        {"runs", samples}});
      }
    }
  }
  std::printf(
      "\ndepth targets of the guided search (tower objective: >= 90%% of the bound up to 30 "
      "objects, >= 75%% above): %s\n",
      depthMet ? "met" : "MISSED");
  if (guidedRuns > 0) {
    const double rate = static_cast<double>(guidedPlans) / guidedRuns;
    const bool planMet = rate >= kPlanTarget - 1e-12;
    std::printf(
        "plans of the guided search (levels 1-%d, >= %.0f%% of the problems): %d/%d = %.1f%%: %s\n",
        a.levels, 100 * kPlanTarget, guidedPlans, guidedRuns, 100 * rate,
        planMet ? "met" : "MISSED");
    if (a.levels >= 2)
      std::printf(
          "time targets (median first plan <= 1 s up to 20 objects, <= 5 s up to 50; whole run "
          "<= 10 s at 50): %s\n",
          timeMet ? "met" : "MISSED (see the rows marked missed)");
    met = met && planMet;
  }
  {
    // Which near-miss repairs made candidates pass, over every run (docs/search.md).
    std::map<std::string, int> byStrategy;
    int refutedAll = 0;
    for (const Run& r : runs) {
      refutedAll += r.refuted;
      for (const std::string& name : r.repairs) ++byStrategy[name];
    }
    std::string list;
    for (const auto& [name, n] : byStrategy)
      list += (list.empty() ? "" : ", ") + name + " " + std::to_string(n);
    if (a.levels >= 2)
      std::printf("near-miss repairs that passed: %s; refuted candidates: %d\n",
                  list.empty() ? "none" : list.c_str(), refutedAll);
  }
  if (a.reference > 0) {
    // Per variant: the median over its guided runs of reward / the reference's reward.
    for (const GeneratorVariant& variant : variants) {
      std::vector<double> ratios;
      for (const Run& r : runs)
        if (r.variant == variant.name && r.referenceReward > 0)
          ratios.push_back(r.reward / r.referenceReward);
      if (ratios.empty()) continue;
      const double m = median(ratios);
      const bool refMet = !variant.cup || m >= kReferenceTarget - 1e-12;
      std::printf(
          "reward against %dx the budget (%s): median %.1f%%, lowest %.1f%%%s\n", a.reference,
          variant.name.c_str(), 100 * m, 100 * *std::min_element(ratios.begin(), ratios.end()),
          variant.cup ? (refMet ? " (target >= 97%: met)" : " (target >= 97%: MISSED)") : "");
      met = met && refMet;
    }
  }
  if (guidedMargins > 0) {
    const bool marginMet = guidedMarginsMet == guidedMargins;
    std::printf("equilibrium margin of the guided search's plans (>= %.0f mm): %d/%d: %s\n",
                kMarginTarget * 1e3, guidedMarginsMet, guidedMargins, marginMet ? "met" : "MISSED");
    met = met && marginMet;
  }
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
        {"levels", a.levels},
        {"variants", a.variants},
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
  cmd->add_option("--variants", a->variants,
                  "Generator variants, comma-separated: default (cylinders and boards), "
                  "blocks-cup (--blocks 0.4 --cylinders 0.3 --cup) (default both)");
  cmd->add_option("--levels", a->levels,
                  "Levels a plan must pass, as lgp plan --levels (default 3)");
  cmd->add_option("--seconds", a->seconds, "Wall-clock budget per problem and mode (default 10)");
  cmd->add_option("--rollouts", a->rollouts,
                  "Iteration budget per run (default 0: the scene's, as lgp plan)");
  cmd->add_option("--domain", a->domain, "The tower domain (default: assets/domains/tower.pddl)");
  cmd->add_option("--robot-scenes", a->robotScenes, robotScenesHelp())->delimiter(',');
  cmd->add_option("--json", a->json, "Write the results as JSON to this file (atomically)");
  cmd->add_flag("--check", a->check,
                "Exit 1 when the guided search misses a target (depth, stand rate, plans, time "
                "to the first plan, run time)");
  cmd->add_option("--stability-margin", a->margin,
                  "The objective's stability_margin in metres (default: the scene format's)")
      ->check(CLI::Range(0.0, 0.1));
  cmd->add_option("--clearance", a->clearance,
                  "The objective's clearance in metres (default: the scene format's)")
      ->check(CLI::Range(0.0, 0.05));
  cmd->add_option("--reference", a->reference,
                  "Also run the guided search with K times the budget (level 1) and report the "
                  "plans' reward against it (issue #21: blocks-cup >= 97% of 50x; default 0: off)")
      ->check(CLI::Range(0, 1000));
  cmd->add_flag("--no-verify", a->noVerify,
                "Do not simulate the best plans (the stand-rate column stays empty)");
  cmd->callback([&run, a] {
    if (!a->noVerify)
      a->stands = [](const scene::Scene& sc,
                     const search::Candidate& best) -> std::optional<Verified> {
        const std::vector<Pose>& poses = best.levels.level1.poses;
        if (poses.empty()) return std::nullopt;
        const std::vector<physics::Body> bodies = physics::bodiesFromScene(sc, poses);
        Verified v;
        v.stands = physics::simulate(bodies).stands();
        v.margin = physics::equilibriumMargin(bodies).margin;
        return v;
      };
    run = [a] { return benchQuality(*a); };
  });
}

}  // namespace lgp::app
