// `lgp plan SCENE.yaml`: search for the best action sequence of a tower scene (guided MCTS, UCT
// or random rollouts, level-1 evaluation of every final state), print a summary, optionally write
// the plan as JSON (docs/plan-json.md). Flags default to the scene's `planner:` block.
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <charconv>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <utility>

#include "commands.hpp"
#include "lgp/core/error.hpp"
#include "lgp/core/file.hpp"
#include "lgp/core/signals.hpp"
#include "lgp/core/timer.hpp"
#include "lgp/io/plan_json.hpp"
#include "lgp/levels/symbolic.hpp"
#include "lgp/logic/domain.hpp"
#include "lgp/planner/evaluators.hpp"
#include "lgp/planner/refine.hpp"
#include "lgp/scene/scene.hpp"
#include "lgp/search/mcts.hpp"
#include "lgp/search/worker_pool.hpp"
#include "verification.hpp"

namespace lgp::app {
namespace {

struct PlanArgs {
  std::string scene;
  std::string json;
  std::string mode = search::modeName(search::Options().mode);
  std::string seed;  // parsed here: CLI11 reads "-3" as a huge unsigned number
  int rollouts = 0;
  double seconds = 0;
  int threads = 0;
  int maxDepth = 0;
  double exploration = search::Options().exploration;
  double rolloutStop = search::Options().rolloutStop;
  int top = search::Options().topK;
  int patience = search::Options().patience;
  double widening = search::Options().widening;
  double stackingEpsilon = search::Options().stackingEpsilon;
  bool noCache = false;
  bool noSimplify = false;
  bool noBoundStop = false;
  bool quiet = false;
  bool verify = false;  // simulate the best end configuration (docs/verify.md)
  int levels = 3;       // the levels a plan must pass
  int refineTop = planner::RefineOptions().top;
  std::string repairs;  // --repairs: "none" or a comma-separated list; empty: the default
  // which flags were given (the rest come from the scene's planner block)
  CLI::Option* rolloutsFlag = nullptr;
  CLI::Option* secondsFlag = nullptr;
  CLI::Option* threadsFlag = nullptr;
  CLI::Option* maxDepthFlag = nullptr;
  const CLI::App* cmd = nullptr;  // to ask which flags were given
};

// The flag of `lgp plan` that sets a search::Options field (IsValid's field name), or "options".
std::string flagOf(const std::string& field) {
  static const std::pair<const char*, const char*> kFlags[] = {
      {"rollouts", "--rollouts"},
      {"seconds", "--seconds"},
      {"threads", "--threads"},
      {"maxDepth", "--max-depth"},
      {"exploration", "--exploration"},
      {"rolloutStop", "--rollout-stop"},
      {"topK", "--top"},
      {"patience", "--patience"},
      {"widening", "--widening"},
      {"stackingEpsilon", "--stacking-epsilon"}};
  for (const auto& [name, flag] : kFlags)
    if (field == name) return flag;
  return "options";
}

// A flag without effect in the chosen search mode, or with the levels asked for, is bad usage
// (exit 2, named), not silently ignored.
void rejectIgnoredFlags(const PlanArgs& a, search::Mode mode) {
  const std::string in = std::string("has no effect in the ") + search::modeName(mode) + " search";
  if (mode != search::Mode::kGuided)
    for (const char* flag : {"--patience", "--widening", "--stacking-epsilon"})
      if (a.cmd->count(flag) > 0) throw InputError(flag, in + " (only with --mode guided)");
  if (mode != search::Mode::kMcts && a.cmd->count("--rollout-stop") > 0)
    throw InputError("--rollout-stop",
                     in + " (only with --mode mcts: guided rollouts stack while a piece is "
                          "left, random ones run to the end)");
  if (mode == search::Mode::kRandom && a.cmd->count("--exploration") > 0)
    throw InputError("--exploration", in + " (random rollouts select nothing)");
  if (a.levels == 1 && a.cmd->count("--refine-top") > 0)
    throw InputError("--refine-top", "has no effect with --levels 1 (nothing is refined)");
  if (a.levels == 1 && a.cmd->count("--repairs") > 0)
    throw InputError("--repairs", "has no effect with --levels 1 (nothing is refined)");
}

std::vector<planner::Repair> parseRepairs(const std::string& text) {
  std::vector<planner::Repair> out;
  if (text == "none") return out;
  size_t start = 0;
  while (true) {
    const size_t comma = text.find(',', start);
    const std::string name = text.substr(start, comma == std::string::npos ? comma : comma - start);
    const std::optional<planner::Repair> r = planner::parseRepair(name);
    if (!r)
      throw InputError("--repairs", "'" + name +
                                        "' is no repair: none, or a comma-separated list of "
                                        "starts, clearance, margins");
    if (std::find(out.begin(), out.end(), *r) != out.end())
      throw InputError("--repairs", "'" + name + "' is named twice");
    out.push_back(*r);
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return out;
}

search::Options searchOptions(const PlanArgs& a, const scene::Scene& s) {
  search::Options o = planner::searchOptionsFromScene(s);
  if (!search::parseMode(a.mode, &o.mode))
    throw InputError("--mode", "guided, mcts or random expected, got '" + a.mode + "'");
  rejectIgnoredFlags(a, o.mode);
  if (a.noBoundStop) {
    o.boundStop = false;
    o.stopDepth = 0;
    o.stopReward = search::Options().stopReward;
  }
  if (a.rolloutsFlag->count()) o.rollouts = a.rollouts;
  if (a.secondsFlag->count()) o.seconds = a.seconds;
  if (!a.seed.empty()) {
    const auto r = std::from_chars(a.seed.data(), a.seed.data() + a.seed.size(), o.seed);
    if (r.ec != std::errc() || r.ptr != a.seed.data() + a.seed.size())
      throw InputError("--seed", "a non-negative integer is expected, got '" + a.seed + "'");
  }
  if (a.threadsFlag->count())
    o.threads =
        a.threads == 0 ? std::min(search::kMaxThreads, search::hardwareThreads()) : a.threads;
  if (a.maxDepthFlag->count()) o.maxDepth = a.maxDepth;
  o.exploration = a.exploration;
  o.rolloutStop = a.rolloutStop;
  o.topK = a.top;
  o.patience = a.patience;
  o.widening = a.widening;
  o.stackingEpsilon = a.stackingEpsilon;
  o.cache = !a.noCache;
  o.simplify = !a.noSimplify;
  // The search's own check (search::Options::IsValid), reported under the flag that sets the
  // field; a field from the scene's planner block that no flag overrode is named as well.
  std::string why, field;
  if (!o.IsValid(&why, &field)) {
    if (field == "threads") why += " (--threads 0: all cores)";
    throw InputError(flagOf(field), why);
  }
  return o;
}

// A one-line progress bar redrawn in place on a terminal, at most every 0.1 s.
class ProgressBar {
 public:
  explicit ProgressBar(const search::Options& o) : options_(o), tty_(isatty(STDERR_FILENO)) {}
  bool operator()(const search::Mcts& m) {
    if (!tty_ || clock_.seconds() < next_) return true;
    next_ = clock_.seconds() + 0.1;
    draw(m);
    return true;
  }
  void finish(const search::Mcts& m) {
    if (!tty_) return;
    draw(m);
    std::fprintf(stderr, "\n");
  }

 private:
  void draw(const search::Mcts& m) {
    const double byRollouts = static_cast<double>(m.iterations()) / options_.rollouts;
    const double bySeconds =
        std::isfinite(options_.seconds) ? clock_.seconds() / options_.seconds : 0;
    const double done = std::min(1.0, std::max(byRollouts, bySeconds));
    constexpr int kWidth = 30;
    const int filled = static_cast<int>(done * kWidth);
    char bar[kWidth + 1];
    for (int i = 0; i < kWidth; ++i) bar[i] = i < filled ? '#' : '.';
    bar[kWidth] = '\0';
    std::string best = "-";
    if (!m.candidates().empty()) {
      char b[64];
      const search::Level1Result& e = m.candidates().front().levels.level1;
      std::snprintf(b, sizeof b, "%.3f%s", e.score, e.feasible() ? "" : " (infeasible)");
      best = b;
    }
    std::fprintf(stderr, "\r[%s] %d/%d rollouts, %d nodes, best %s, %.1f s   ", bar, m.iterations(),
                 options_.rollouts, m.tree().size(), best.c_str(), clock_.seconds());
    std::fflush(stderr);
  }
  search::Options options_;
  bool tty_;
  Stopwatch clock_;
  double next_ = 0;
};

std::string ms(double seconds) {
  char b[32];
  std::snprintf(b, sizeof b, "%.3g ms", seconds * 1e3);
  return b;
}

// Prints a line per refined level on stderr: the refiner's answer for one candidate.
void printRefinement(const search::Candidate& c, const search::Refinement& r, int levels) {
  for (int level = 2; level <= levels; ++level) {
    const search::LevelResult& l = level == 2 ? r.level2 : r.level3;
    if (l.status == search::LevelStatus::kNotRequested) continue;
    std::fprintf(stderr,
                 "level %d    candidate from iteration %d (%zu actions): %s in %.3f s%s%s\n", level,
                 c.iteration, c.actions.size(), search::levelStatusName(l.status), l.seconds,
                 l.reason.empty() ? "" : ": ", l.reason.c_str());
  }
  for (const std::string& line : r.repairs) std::fprintf(stderr, "  repair   %s\n", line.c_str());
}

int plan(const PlanArgs& a) {
  checkOutputFile(a.json, "--json");  // before any work, not after it
  const scene::Scene s = scene::loadScene(a.scene);
  const search::Options options = searchOptions(a, s);
  planner::RefineOptions refineOptions;
  refineOptions.levels = a.levels;
  refineOptions.top = a.refineTop;
  if (a.cmd->count("--repairs") > 0) refineOptions.repairs = parseRepairs(a.repairs);
  if (a.levels < 1 || a.levels > 3)
    throw InputError("--levels", "1, 2 or 3 expected, got " + std::to_string(a.levels));
  if (a.refineTop < 1)
    throw InputError("--refine-top",
                     "a positive integer is expected, got " + std::to_string(a.refineTop));
  auto domain = std::make_shared<const logic::Domain>(logic::loadDomain(s.domain));
  const logic::Problem problem = levels::towerProblem(s, domain);

  search::Mcts mcts(problem,
                    planner::level1Evaluator(s, problem, planner::searchEndSpaceSolverOptions()),
                    options);
  planner::configureSearch(mcts, s, problem);  // diverse candidates, the cup's tallest pieces
  // Levels 2 and 3 inside the search: the candidate at the bound is refined before the search
  // stops there, and a refuted one lets it go on; when a budget ends it, the best are refined
  // until one passes (docs/search.md, the multi-bound search).
  if (a.levels >= 2) {
    mcts.setRefiner(
        [&, inner = planner::refiner(s, problem, refineOptions)](
            const search::Candidate& c, std::chrono::steady_clock::time_point deadline,
            const std::atomic<bool>* cancel) {
          search::Refinement r = inner(c, deadline, cancel);
          if (!a.quiet) printRefinement(c, r, a.levels);
          return r;
        },
        a.refineTop);
  }
  // The first SIGINT/SIGTERM stops the search (and a running refinement) at its next check;
  // the best plan so far is then reported and written, and the exit status says which signal.
  std::atomic<bool> stop{false};
  mcts.setInterrupt(&stop);
  signals::setGracefulStop(&stop);
  struct Ungraceful {
    ~Ungraceful() { signals::setGracefulStop(nullptr); }
  } ungraceful;
  ProgressBar bar(options);
  if (a.quiet) {
    mcts.run();
  } else {
    mcts.run(-1, [&bar](const search::Mcts& m) { return bar(m); });
    bar.finish(mcts);
  }
  search::Report report = mcts.report();
  const int planIndex = a.levels < 2 ? (report.candidates.empty() ? -1 : 0)
                                     : planner::bestPlan(report.candidates, a.levels);
  const search::Counters& c = report.counters;
  if (a.levels >= 2 && !a.quiet)
    std::fprintf(stderr,
                 "refined    %d candidate%s: %d refuted (the search went on), %d passed after a "
                 "near-miss repair\n",
                 c.refinements, c.refinements == 1 ? "" : "s", c.refuted, c.repaired);

  std::printf("lgp plan %s: %s search, seed %llu, %d thread%s\n", s.name.c_str(),
              search::modeName(options.mode), static_cast<unsigned long long>(options.seed),
              options.threads, options.threads == 1 ? "" : "s");
  std::printf("search     %d iterations (stopped: %s), %d nodes, %lld cache hits, %.3f s\n",
              c.iterations, search::stopReasonName(report.stop), c.nodes,
              static_cast<long long>(c.cacheHits), c.seconds);
  if (report.stop == search::StopReason::kSeconds)
    std::printf("budget     the time budget of %g s ran out: %d solve%s stopped unfinished%s\n",
                options.seconds, c.interrupted, c.interrupted == 1 ? "" : "s",
                c.interrupted > 0 ? " (discarded)" : "");
  const search::LevelCounters& l1 = c.levels[0];
  std::printf("level 1    %d solves (%d feasible), median %s, max %s\n", l1.evaluations,
              l1.feasible, ms(l1.medianSeconds).c_str(), ms(l1.maxSeconds).c_str());
  for (int level : {2, 3}) {
    const search::LevelCounters& n = c.levels[static_cast<size_t>(level - 1)];
    if (n.evaluations > 0)
      std::printf("level %d    %d solve%s (%d feasible), median %s, max %s\n", level, n.evaluations,
                  n.evaluations == 1 ? "" : "s", n.feasible, ms(n.medianSeconds).c_str(),
                  ms(n.maxSeconds).c_str());
  }
  const search::Candidate* best =
      planIndex >= 0 ? &report.candidates[static_cast<size_t>(planIndex)] : nullptr;
  if (!best) {
    if (report.candidates.empty())
      std::printf("best       none (nothing was evaluated)\n");
    else if (a.levels > 1 && report.candidates.front().levels.level1.feasible())
      std::printf("best       none: no candidate passed level%s 1-%d (see the lines above)\n",
                  a.levels > 1 ? "s" : "", a.levels);
    else
      std::printf("best       none feasible; the best found: score %.4g, INFEASIBLE at level 1\n",
                  report.candidates.front().levels.level1.score);
  } else {
    const search::Level1Result& e = best->levels.level1;
    std::printf("best       %s: r = %.4g, f = %.4g, score r - f = %.4g, depth %d, height %.3f m\n",
                e.feasible() ? "feasible" : "INFEASIBLE", e.reward, e.cost, e.score, e.depth,
                e.height);
    for (size_t i = 0; i < best->actionTexts.size(); ++i)
      std::printf("  %2zu. %s\n", i + 1, best->actionTexts[i].c_str());
    if (best->actionTexts.empty()) std::printf("  (no action)\n");
    if (best->trajectory) {
      const Trajectory& t = *best->trajectory;
      std::printf("path       %d slices of %.3g s (%.1f s), %zu phases, cost %.4g\n", t.numSlices(),
                  t.dt, t.numSlices() * t.dt, t.phases.size(), best->levels.level3.cost);
    }
  }
  // With level 1 only, a plan infeasible at level 1 is still reported as best (as before);
  // otherwise the best is the candidate that passed every level.
  const int bestIndex = a.levels == 1 ? (report.candidates.empty() ? -1 : 0) : planIndex;
  if (a.levels == 1 && !report.candidates.empty()) best = &report.candidates.front();
  const int signal = signals::received();
  std::string doc =
      a.json.empty()
          ? ""
          : io::planJson(s,
                         io::PlanRun{a.scene, options, a.levels, bestIndex, signals::name(signal)},
                         report);
  const int verified =
      a.verify && signal == 0 ? verifyBest(s, best, a.json.empty() ? nullptr : &doc) : 0;
  if (!a.json.empty()) {
    writeFileAtomic(a.json, doc);
    std::printf("wrote %s\n", a.json.c_str());
  }
  if (signal != 0) {
    std::fprintf(
        stderr, "lgp plan: %s: the search was interrupted; %s\n", signals::name(signal).c_str(),
        a.json.empty()
            ? "the best plan so far is above (no --json to write it to)"
            : ("the best plan so far is in " + a.json + " (search.stop: interrupted)").c_str());
    return signals::exitStatus(signal);
  }
  return best && best->levels.level1.feasible() && verified == 0 ? 0 : 1;
}

}  // namespace

void registerPlanCommand(CLI::App& app, Runner& run) {
  CLI::App* cmd = app.add_subcommand(
      "plan", "Search the best action sequence of a tower scene (MCTS + level-1 end space)");
  auto a = std::make_shared<PlanArgs>();
  a->cmd = cmd;
  cmd->add_option("scene", a->scene, "The scene file (YAML, docs/scene-format.md)")->required();
  a->rolloutsFlag =
      cmd->add_option("--rollouts", a->rollouts, "Rollouts (iterations) to run (scene default)");
  a->secondsFlag = cmd->add_option(
      "--seconds", a->seconds,
      "Wall-clock budget of the search (scene default); the best candidates get levels 2 and "
      "3 after it when no plan has passed them yet");
  cmd->add_option("--seed", a->seed, "Random seed, a non-negative integer (scene default)");
  a->threadsFlag = cmd->add_option("--threads", a->threads,
                                   "Level-1 evaluation threads; 0: all cores (scene default)");
  a->maxDepthFlag =
      cmd->add_option("--max-depth", a->maxDepth, "Actions per sequence at most (scene default)");
  cmd->add_option("--mode", a->mode,
                  "guided (default: stacking rollouts, widening, pruning), mcts (UCT with "
                  "uniform rollouts) or random (the 2015 experiment's rollouts)");
  cmd->add_option("--exploration", a->exploration, "UCT exploration constant (default 1.414)");
  cmd->add_option("--rollout-stop", a->rolloutStop,
                  "MCTS: chance of ending a rollout before each action (default 0.1; 0: full "
                  "rollouts as the paper)");
  cmd->add_option("--top", a->top, "Candidates to keep and write (default 10)");
  cmd->add_option("--patience", a->patience,
                  "Guided: stop after this many iterations without a better plan (0: never)");
  cmd->add_option("--widening", a->widening,
                  "Guided: a node has at most 1 + widening sqrt(visits) children (default 1)");
  cmd->add_option("--stacking-epsilon", a->stackingEpsilon,
                  "Guided: chance of a uniformly random rollout action (default 0.1)");
  cmd->add_flag("--no-bound-stop", a->noBoundStop,
                "Do not stop when the plan reaches the bound of the scene's pieces");
  cmd->add_flag("--no-simplify", a->noSimplify,
                "Keep the best plan as found (no dropping of redundant actions)");
  cmd->add_flag("--no-cache", a->noCache, "Solve every final state, even ones seen before");
  cmd->add_flag("-q,--quiet", a->quiet, "No progress bar");
  cmd->add_flag("--verify", a->verify,
                "Simulate the best end configuration (rigid-body physics, docs/verify.md), add "
                "`verification` to the JSON; exit 1 when it falls");
  cmd->add_option("--levels", a->levels,
                  "Levels a plan must pass: 1 (end configuration), 2 (+ keyframes), 3 (+ the full "
                  "path; default)");
  cmd->add_option("--refine-top", a->refineTop,
                  "Candidates (best first) that get levels 2 and 3 when a budget ends the search "
                  "(default 3; the one at the bound is always refined)");
  cmd->add_option("--repairs", a->repairs,
                  "Near-miss repairs to try, in order: a comma-separated list of starts, "
                  "clearance, margins (default: all three), or none (a candidate whose keyframes "
                  "or path miss is refuted at once; docs/search.md)");
  cmd->add_option("--json", a->json, "Write the plan as JSON to this file (atomically)");
  cmd->callback([&run, a] { run = [a] { return plan(*a); }; });
}

}  // namespace lgp::app
