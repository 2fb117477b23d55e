// `lgp bench endspace`: the paper's Figure 3(a) on random tower problems of 10 to 100 objects
// (scene::generateTowerProblem): the time of one purely symbolic random rollout and of one
// level-1 (end-space) optimization of its final state, median and max per object-count bucket,
// side by side with the 2015 system's medians; a table and JSON (--json). Each final state is
// solved twice from the same start: with the scene's stable formulation (the default: psi plus
// static stability and non-penetration with a clearance) and with the paper's psi alone
// (`formulation: paper`), and the table says how the solves of each ended.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <memory>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "bench.hpp"
#include "lgp/core/error.hpp"
#include "lgp/core/file.hpp"
#include "lgp/core/rng.hpp"
#include "lgp/core/stats.hpp"
#include "lgp/core/timer.hpp"
#include "lgp/levels/end_space.hpp"
#include "lgp/levels/symbolic.hpp"
#include "lgp/logic/domain.hpp"
#include "lgp/planner/evaluators.hpp"
#include "lgp/search/rollout.hpp"

namespace lgp::app {
namespace {

using json = nlohmann::ordered_json;

// The 2015 system's medians (its own data files; a 2.8 GHz dual-core laptop), per bucket, and
// the targets of the issue: level 1 at least 10x faster, rollouts at least 100x faster.
struct Bucket {
  const char* name;
  int lo, hi;                          // object counts, inclusive
  double paperRollout, paperEndSpace;  // seconds
};
constexpr Bucket kBuckets[] = {{"<20", 0, 19, 0.002, 0.026},
                               {"20-39", 20, 39, 0.025, 0.080},
                               {"40-59", 40, 59, 0.220, 0.230},
                               {"60-79", 60, 79, 0.670, 0.390},
                               {"80-100", 80, 1000, 3.4, 0.820}};
constexpr double kEndSpaceTarget = 10.0;
constexpr double kRolloutTarget = 100.0;

struct EndspaceArgs {
  TowerProblemSet set;
  int rollouts = 5;
  bool stableOnly = false;  // skip the paper's NLP (e.g. to count the stable one's instructions)
  std::string json;
  bool check = false;
};

// One level-1 solve.
struct Solve {
  double seconds = 0;
  bool feasible = false;
  int iterations = 0;
  optim::Termination termination = optim::Termination::kConverged;
};

struct Sample {
  int objects = 0;
  uint64_t seed = 0;
  int steps = 0;
  double rolloutSeconds = 0;
  int dimension = 0;
  Solve stable, paper;
};

// How the solves of a bucket ended: feasible, infeasible (the solver's verdict, or converged
// with a violation above the feasibility tolerance), at an iteration or evaluation limit.
struct Ends {
  int feasible = 0, infeasible = 0, limit = 0;
  void add(const Solve& s) {
    if (s.feasible)
      ++feasible;
    else if (s.termination == optim::Termination::kMaxIterations)
      ++limit;
    else
      ++infeasible;
  }
  std::string text() const {
    return std::to_string(feasible) + " / " + std::to_string(infeasible) + " / " +
           std::to_string(limit);
  }
  json toJson() const {
    return {{"feasible", feasible}, {"infeasible", infeasible}, {"limit", limit}};
  }
};

double maxOf(const std::vector<double>& v) {
  return v.empty() ? 0.0 : *std::max_element(v.begin(), v.end());
}

int benchEndspace(EndspaceArgs& a) {
  checkOutputFile(a.json, "--json");  // before any work, not after it
  if (a.rollouts < 1 || a.rollouts > 10000) throw InputError("--rollouts", "1..10000 expected");
  TowerProblemSet& set = a.set;
  const auto domain = set.validateAndLoadDomain();
  const optim::Options solver = planner::searchEndSpaceSolverOptions();

  std::printf("lgp bench endspace: %d..%d objects (step %d) x %d seeds x %d rollouts; %s\n",
              set.minObjects, set.maxObjects, set.stepObjects, set.seeds, a.rollouts,
              cpuModel().c_str());
  std::fflush(stdout);
  std::vector<Sample> samples;
  for (int n = set.minObjects; n <= set.maxObjects; n += set.stepObjects) {
    for (int k = 0; k < set.seeds; ++k) {
      scene::Scene sc = set.generate(n, k);
      scene::Scene paperScene = sc;
      sc.objective.formulation = scene::Formulation::kStable;
      paperScene.objective.formulation = scene::Formulation::kPaper;
      const std::uint64_t seed = TowerProblemSet::seedOf(n, k);
      const logic::Problem problem = levels::towerProblem(sc, domain);
      search::RolloutWorkspace ws(problem);
      std::vector<logic::GroundAction> actions;
      for (int r = 0; r < a.rollouts; ++r) {
        Sample s;
        s.objects = n;
        s.seed = seed;
        Rng rng(search::deriveSeed(seed, 0, static_cast<uint64_t>(r)));
        logic::State state = problem.initialState();
        actions.clear();
        Stopwatch clock;
        s.steps = search::rollout(state, set.maxDepth, rng, ws, actions);
        s.rolloutSeconds = clock.seconds();

        // Both formulations from the same start (the same seed), the stable one first.
        for (const scene::Scene* scene : {&sc, &paperScene}) {
          if (a.stableOnly && scene == &paperScene) break;
          clock.reset();
          const levels::Structure st = levels::structureFromState(*scene, problem, state);
          Rng solveRng(search::deriveSeed(seed, 1, static_cast<uint64_t>(r)));
          const levels::EndSpaceResult res = levels::solveEndSpace(*scene, st, solver, solveRng);
          Solve& out = scene == &sc ? s.stable : s.paper;
          out.seconds = clock.seconds();
          out.feasible = res.feasible;
          out.iterations = res.report.iterations;
          out.termination = res.report.termination;
          s.dimension = static_cast<int>(res.x.size());
        }
        samples.push_back(s);
      }
    }
    std::fprintf(stderr, "\r  %d objects done   ", n);
    std::fflush(stderr);
  }
  std::fprintf(stderr, "\r");

  std::printf(
      "\n| objects | problems | samples | rollout median | rollout max | 2015 median | "
      "speed-up (>= %gx) | level 1 median | level 1 max | 2015 median | speed-up "
      "(>= %gx) | ends: feasible / infeasible / limit | paper's NLP median | stable / paper | "
      "paper's ends |\n",
      kRolloutTarget, kEndSpaceTarget);
  std::printf("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  json buckets = json::array();
  bool met = true;
  for (const Bucket& b : kBuckets) {
    std::vector<double> rollout, endspace, paper;
    std::set<std::pair<int, uint64_t>> problems;
    int steps = 0, dims = 0;
    Ends ends, paperEnds;
    for (const Sample& s : samples) {
      if (s.objects < b.lo || s.objects > b.hi) continue;
      rollout.push_back(s.rolloutSeconds);
      endspace.push_back(s.stable.seconds);
      paper.push_back(s.paper.seconds);
      problems.insert({s.objects, s.seed});
      ends.add(s.stable);
      paperEnds.add(s.paper);
      steps = std::max(steps, s.steps);
      dims = std::max(dims, s.dimension);
    }
    if (rollout.empty()) continue;
    const double rMed = median(rollout), eMed = median(endspace), pMed = median(paper);
    const double rRatio = b.paperRollout / rMed, eRatio = b.paperEndSpace / eMed;
    const bool rMet = rRatio >= kRolloutTarget, eMet = eRatio >= kEndSpaceTarget;
    met = met && rMet && eMet;
    std::printf(
        "| %s | %zu | %zu | %s | %s | %s | %.0fx%s | %s | %s | %s | %.1fx%s | %s | %s | %.2f | %s "
        "|\n",
        b.name, problems.size(), rollout.size(), benchTime(rMed).c_str(),
        benchTime(maxOf(rollout)).c_str(), benchTime(b.paperRollout).c_str(), rRatio,
        rMet ? "" : " (missed)", benchTime(eMed).c_str(), benchTime(maxOf(endspace)).c_str(),
        benchTime(b.paperEndSpace).c_str(), eRatio, eMet ? "" : " (missed)", ends.text().c_str(),
        a.stableOnly ? "-" : benchTime(pMed).c_str(), a.stableOnly ? 0.0 : eMed / pMed,
        a.stableOnly ? "-" : paperEnds.text().c_str());
    buckets.push_back({{"bucket", b.name},
                       {"min_objects", b.lo},
                       {"max_objects", std::min(b.hi, 100)},
                       {"problems", problems.size()},
                       {"samples", rollout.size()},
                       {"rollout",
                        {{"median_seconds", rMed},
                         {"max_seconds", maxOf(rollout)},
                         {"max_steps", steps},
                         {"paper_median_seconds", b.paperRollout},
                         {"speedup", rRatio},
                         {"target_speedup", kRolloutTarget},
                         {"met", rMet}}},
                       {"level1",
                        {{"median_seconds", eMed},
                         {"max_seconds", maxOf(endspace)},
                         {"max_dimension", dims},
                         {"feasible", ends.feasible},
                         {"ends", ends.toJson()},
                         {"paper_nlp",
                          {{"median_seconds", pMed},
                           {"max_seconds", maxOf(paper)},
                           {"ends", paperEnds.toJson()}}},
                         {"paper_median_seconds", b.paperEndSpace},
                         {"speedup", eRatio},
                         {"target_speedup", kEndSpaceTarget},
                         {"met", eMet}}}});
  }
  std::printf("\ntargets (rollouts >= %gx, level 1 >= %gx faster than 2015 in every bucket): %s\n",
              kRolloutTarget, kEndSpaceTarget, met ? "met" : "MISSED");

  if (!a.json.empty()) {
    json raw = json::array();
    for (const Sample& s : samples)
      raw.push_back({{"objects", s.objects},
                     {"seed", s.seed},
                     {"rollout_steps", s.steps},
                     {"rollout_seconds", s.rolloutSeconds},
                     {"level1_seconds", s.stable.seconds},
                     {"level1_dimension", s.dimension},
                     {"level1_feasible", s.stable.feasible},
                     {"level1_iterations", s.stable.iterations},
                     {"level1_termination", optim::terminationName(s.stable.termination)},
                     {"paper_nlp_seconds", s.paper.seconds},
                     {"paper_nlp_feasible", s.paper.feasible},
                     {"paper_nlp_iterations", s.paper.iterations},
                     {"paper_nlp_termination", optim::terminationName(s.paper.termination)}});
    json j = {
        {"benchmark", "endspace"},
        {"cpu", cpuModel()},
        {"objects", {{"min", set.minObjects}, {"max", set.maxObjects}, {"step", set.stepObjects}}},
        {"seeds", set.seeds},
        {"rollouts_per_problem", a.rollouts},
        {"max_depth", set.maxDepth},
        {"targets_met", met},
        {"buckets", buckets},
        {"samples", raw}};
    writeFileAtomic(a.json, j.dump(2) + "\n");
    std::printf("wrote %s\n", a.json.c_str());
  }
  return !a.check || met ? 0 : 1;
}

}  // namespace

void registerBenchEndspace(CLI::App& bench, Runner& run) {
  CLI::App* cmd = bench.add_subcommand(
      "endspace",
      "Figure 3(a): one symbolic rollout and one level-1 optimization on random "
      "problems of 10 to 100 objects, vs the 2015 system");
  auto a = std::make_shared<EndspaceArgs>();
  a->set.addOptions(*cmd);
  cmd->add_option("--rollouts", a->rollouts,
                  "Rollouts (each followed by its level-1 solve) per problem (default 5)");
  cmd->add_flag("--stable-only", a->stableOnly,
                "Solve with the stable formulation only, not also with the paper's NLP");
  cmd->add_flag("--check", a->check, "Exit 1 when a target is missed");
  cmd->add_option("--json", a->json, "Write the results as JSON to this file (atomically)");
  cmd->callback([&run, a] { run = [a] { return benchEndspace(*a); }; });
}

}  // namespace lgp::app
