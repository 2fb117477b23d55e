// `lgp bench nlp`: the reference problems (Hock-Schittkowski set, Rosenbrock, the banded
// trajectory) through optim::solve and through IPOPT in one run; median wall times over
// --repeat solves, printed as a table and written as JSON (--json).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "bench.hpp"
#include "bench_ipopt.hpp"
#include "lgp/core/error.hpp"
#include "lgp/core/file.hpp"
#include "lgp/core/stats.hpp"
#include "lgp/core/timer.hpp"
#include "lgp/optim/solver.hpp"
#include "lgp/optim/test_problems.hpp"

namespace lgp::app {
namespace {

using nlohmann::json;

// Targets of issue #3, checked with --check.
constexpr double kTrajectoryTarget = 0.2;  // lgp / IPOPT time on the banded problem
constexpr double kHsTarget = 2.0;          // lgp / IPOPT time on every small problem

struct NlpArgs {
  const CLI::App* cmd = nullptr;  // to ask which flags were given
  std::string problems = "all";
  int repeat = 5;
  int steps = 1000;
  int dofs = 15;
  double tolerance = optim::Options().constraintTolerance;
  std::string linearSolver = "auto";
  bool gaussNewton = false;
  bool noIpopt = false;
  bool check = false;
  std::string json;
};

struct Run {
  std::vector<double> seconds;  // every timed repetition
  double median = 0.0;
  int iterations = 0;
  int evaluations = 0;
  double cost = 0.0;
  double violation = 0.0;
  std::string status;
  bool ok = false;  // converged (ours) / succeeded (IPOPT)
  json extra;       // solver-specific numbers for the JSON
};

std::vector<std::string> split(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream ss(s);
  std::string item;
  while (std::getline(ss, item, ','))
    if (!item.empty()) out.push_back(item);
  return out;
}

optim::ReferenceProblem make(const std::string& name, const NlpArgs& a) {
  if (name == "trajectory") return optim::makeTrajectoryProblem(a.steps, a.dofs);
  return optim::makeReferenceProblem(name);  // throws InputError for unknown names
}

Run runOurs(const std::string& name, const NlpArgs& a, const optim::Options& options) {
  Run run;
  optim::Report report;
  for (int rep = 0; rep <= a.repeat; ++rep) {  // repetition 0 warms caches, untimed
    optim::ReferenceProblem ref = make(name, a);
    VecX x = ref.x0;
    Stopwatch clock;
    optim::solve(*ref.problem, options, x, &report);
    if (rep > 0) run.seconds.push_back(clock.seconds());
  }
  run.median = median(run.seconds);
  run.iterations = report.iterations;
  run.evaluations = report.evaluations;
  run.cost = report.cost;
  run.violation = std::max(report.maxEqViolation, report.maxIneqViolation);
  run.status = std::string(optim::terminationName(report.termination));
  run.ok = report.converged();
  run.extra = {{"outer_iterations", report.outerIterations},
               {"factorizations", report.factorizations},
               {"linear_solver", std::string(optim::linearSolverName(report.linearSolver))},
               {"bandwidth", report.bandwidth},
               {"term_hessians", report.usedTermHessian},
               {"seconds_evaluate", report.secondsEvaluate},
               {"seconds_linear", report.secondsLinear},
               {"message", report.message}};
  return run;
}

Run runIpopt(const std::string& name, const NlpArgs& a, IpoptSolver& ipopt) {
  Run run;
  IpoptResult r;
  for (int rep = 0; rep <= a.repeat; ++rep) {
    optim::ReferenceProblem ref = make(name, a);
    r = ipopt.solve(*ref.problem, ref.x0);
    if (rep > 0) run.seconds.push_back(r.seconds);
  }
  run.median = median(run.seconds);
  run.iterations = r.iterations;
  run.cost = r.cost;
  run.violation = r.maxViolation;
  run.status = r.status;
  run.ok = r.succeeded;
  run.extra = {{"hessian", r.hessian}};
  return run;
}

json runJson(const Run& r) {
  json j = {{"seconds_median", r.median},
            {"seconds", r.seconds},
            {"iterations", r.iterations},
            {"cost", r.cost},
            {"max_violation", r.violation},
            {"status", r.status},
            {"ok", r.ok}};
  if (r.evaluations > 0) j["evaluations"] = r.evaluations;
  j.update(r.extra);
  return j;
}

int benchNlp(const NlpArgs& a) {
  checkOutputFile(a.json, "--json");  // before any work, not after it
  if (a.repeat < 1 || a.repeat > 1000)
    throw InputError("--repeat", "1..1000 repetitions expected, got " + std::to_string(a.repeat));
  if (a.steps < 8) throw InputError("--steps", "at least 8 steps expected");
  if (a.dofs < 2) throw InputError("--dofs", "at least 2 dofs expected");
  optim::Options options;
  options.constraintTolerance = a.tolerance;
  options.useTermHessians = !a.gaussNewton;
  options.recordTrace = false;
  const std::vector<std::string> solvers{"auto", "dense", "sparse", "banded"};
  const auto it = std::find(solvers.begin(), solvers.end(), a.linearSolver);
  if (it == solvers.end())
    throw InputError("--linear-solver",
                     "auto, dense, sparse or banded expected, got '" + a.linearSolver + "'");
  const auto sparse_solver = static_cast<optim::LinearSolver>(it - solvers.begin());
  std::string why;
  if (!options.IsValid(&why)) throw InputError("--tolerance", why);

  std::vector<std::string> names;
  for (const std::string& item : split(a.problems)) {
    if (item == "all" || item == "hs") {
      for (const std::string& n : optim::referenceProblemNames()) names.push_back(n);
      if (item == "all") names.push_back("trajectory");
    } else {
      try {
        make(item, a);  // unknown names fail here, before anything runs
      } catch (const InputError& e) {
        throw InputError("--problems", e.message());
      }
      names.push_back(item);
    }
  }
  if (names.empty()) throw InputError("--problems", "no problem named");
  // The trajectory's flags without the trajectory would be ignored: bad usage, named.
  if (std::find(names.begin(), names.end(), "trajectory") == names.end())
    for (const char* flag : {"--steps", "--dofs"})
      if (a.cmd->count(flag) > 0)
        throw InputError(flag, "has no effect without the trajectory problem in --problems");

  const bool with_ipopt = ipoptAvailable() && !a.noIpopt;
  IpoptSettings settings;
  settings.constraintTolerance = a.tolerance;
  settings.tolerance = options.gradientTolerance;
  std::unique_ptr<IpoptSolver> ipopt;
  if (with_ipopt) ipopt = std::make_unique<IpoptSolver>(settings);

  std::printf("lgp bench nlp: median of %d solves each; constraint tolerance %g; %s\n", a.repeat,
              a.tolerance,
              with_ipopt ? ("IPOPT " + ipoptVersion() + " (MUMPS), tol " +
                            std::to_string(settings.tolerance).substr(0, 8))
                               .c_str()
                         : "IPOPT not available/used");
  std::printf("%-11s %6s %6s %6s | %9s %5s %15s %8s | %9s %5s %15s %8s %-6s | %9s\n", "problem",
              "n", "eq", "ineq", "lgp ms", "it", "lgp cost", "viol", "ipopt ms", "it", "ipopt cost",
              "viol", "hess", "lgp/ipopt");

  json problems = json::array();
  bool all_ok = true;
  double hs_worst = 0.0, trajectory_ratio = -1.0;
  for (const std::string& name : names) {
    optim::ReferenceProblem ref = make(name, a);
    const auto types = ref.problem->termTypes();
    const auto count = [&](optim::TermType t) {
      return static_cast<int>(std::count(types.begin(), types.end(), t));
    };
    optim::Options o = options;
    if (ref.problem->jacobianFormat() == optim::JacobianFormat::kSparse)
      o.linearSolver = sparse_solver;
    const Run ours = runOurs(name, a, o);
    bool ok = ours.ok;
    if (std::isfinite(ref.optimalCost))
      ok = ok &&
           std::abs(ours.cost - ref.optimalCost) <= 1e-5 * std::max(1.0, std::abs(ref.optimalCost));
    all_ok = all_ok && ok;

    json entry = {{"name", name},
                  {"description", ref.description},
                  {"n", ref.problem->dimension()},
                  {"m_eq", count(optim::TermType::kEq)},
                  {"m_ineq", count(optim::TermType::kIneq)},
                  {"m_sos", count(optim::TermType::kSos)},
                  {"m_f", count(optim::TermType::kF)},
                  {"lgp", runJson(ours)},
                  {"lgp_matches_optimum", ok}};
    if (std::isfinite(ref.optimalCost)) entry["optimal_cost"] = ref.optimalCost;
    char line[400];
    std::snprintf(line, sizeof line, "%-11s %6d %6d %6d | %9.3f %5d %15.9g %8.1e%s|", name.c_str(),
                  ref.problem->dimension(), count(optim::TermType::kEq),
                  count(optim::TermType::kIneq), ours.median * 1e3, ours.iterations, ours.cost,
                  ours.violation, ok ? " " : "!");
    std::string row = line;
    if (with_ipopt) {
      const Run theirs = runIpopt(name, a, *ipopt);
      const double ratio = ours.median / theirs.median;
      entry["ipopt"] = runJson(theirs);
      entry["time_ratio"] = ratio;  // lgp / IPOPT, < 1: lgp faster
      if (name == "trajectory")
        trajectory_ratio = ratio;
      else
        hs_worst = std::max(hs_worst, ratio);
      std::snprintf(line, sizeof line, " %9.3f %5d %15.9g %8.1e %-6s | %9.3f%s",
                    theirs.median * 1e3, theirs.iterations, theirs.cost, theirs.violation,
                    theirs.extra.at("hessian").get<std::string>().substr(0, 6).c_str(), ratio,
                    theirs.ok ? "" : (" (ipopt: " + theirs.status + ")").c_str());
      row += line;
    }
    std::printf("%s\n", row.c_str());
    std::fflush(stdout);
    problems.push_back(entry);
  }

  bool targets_met = true;
  json summary = json::object();
  if (with_ipopt) {
    if (hs_worst > 0.0) {
      const bool met = hs_worst <= kHsTarget;
      targets_met = targets_met && met;
      summary["small_worst_ratio"] = hs_worst;
      std::printf("small problems: worst lgp/IPOPT time ratio %.3f (target <= %.1f: %s)\n",
                  hs_worst, kHsTarget, met ? "met" : "MISSED");
    }
    if (trajectory_ratio > 0.0) {
      const bool met = trajectory_ratio <= kTrajectoryTarget;
      targets_met = targets_met && met;
      summary["trajectory_ratio"] = trajectory_ratio;
      std::printf("trajectory: lgp/IPOPT time ratio %.3f, %.1fx faster (target >= %.0fx: %s)\n",
                  trajectory_ratio, 1.0 / trajectory_ratio, 1.0 / kTrajectoryTarget,
                  met ? "met" : "MISSED");
    }
  }
  if (!all_ok) std::printf("lgp missed the optimum or did not converge where marked '!'\n");

  if (!a.json.empty()) {
    json j = {{"benchmark", "nlp"},
              {"repeat", a.repeat},
              {"constraint_tolerance", a.tolerance},
              {"gradient_tolerance", options.gradientTolerance},
              {"use_term_hessians", options.useTermHessians},
              {"linear_solver", a.linearSolver},
              {"trajectory", {{"steps", a.steps}, {"dofs", a.dofs}}},
              {"cpu", cpuModel()},
              {"ipopt",
               {{"used", with_ipopt},
                {"version", ipoptVersion()},
                {"tol", settings.tolerance},
                {"constr_viol_tol", settings.constraintTolerance},
                {"linear_solver", "mumps"}}},
              {"problems", problems},
              {"summary", summary}};
    writeFileAtomic(a.json, j.dump(2) + "\n");
    std::printf("wrote %s\n", a.json.c_str());
  }
  return all_ok && (!a.check || targets_met) ? 0 : 1;
}

}  // namespace

void registerBenchNlp(CLI::App& bench, Runner& run) {
  CLI::App* cmd = bench.add_subcommand(
      "nlp",
      "Constrained NLP solver vs IPOPT on Hock-Schittkowski problems and a banded "
      "1000 x 15 trajectory");
  auto a = std::make_shared<NlpArgs>();
  a->cmd = cmd;
  cmd->add_option("--problems", a->problems,
                  "Comma-separated problem names, 'hs' (the small set) or 'all' (default)");
  cmd->add_option("--repeat", a->repeat, "Timed solves per problem and solver (median; default 5)");
  cmd->add_option("--steps", a->steps, "Time steps of the trajectory problem (default 1000)");
  cmd->add_option("--dofs", a->dofs, "Joints of the trajectory problem (default 15)");
  cmd->add_option("--tolerance", a->tolerance,
                  "Constraint tolerance of both solvers (default 1e-6)");
  cmd->add_option("--linear-solver", a->linearSolver,
                  "auto, dense, sparse or banded for sparse problems (default auto)");
  cmd->add_flag("--gauss-newton", a->gaussNewton,
                "Gauss-Newton only (rai's method), no problem second derivatives");
  cmd->add_flag("--no-ipopt", a->noIpopt, "Run our solver only");
  cmd->add_flag("--check", a->check,
                "Exit 1 when a target is missed (trajectory >= 5x faster, small <= 2x slower)");
  cmd->add_option("--json", a->json, "Write the results as JSON to this file (atomically)");
  cmd->callback([&run, a] { run = [a] { return benchNlp(*a); }; });
}

}  // namespace lgp::app
