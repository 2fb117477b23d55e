// `lgp soak --problems N --seed S`: random problems, each generated with `lgp gen` and planned
// with `lgp plan` run as child processes of this very executable, with a small budget and a time
// limit. A finding is a child that crashes, is killed by a signal or hangs, an exit code that is
// not the plan's feasibility, a plan document that does not read back or holds a non-finite
// number, or a feasible plan whose end configuration has two bodies overlapping by more than
// 1 mm (soak_checks.hpp). One line per problem, then a summary; exit 0: no finding, 1: findings
// (each problem's scene, flags and output kept with --keep DIR), 2: bad flags.
#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <string>
#include <system_error>
#include <utility>
#include <vector>

#include "assets.hpp"
#include "child_process.hpp"
#include "commands.hpp"
#include "lgp/core/error.hpp"
#include "lgp/core/file.hpp"
#include "lgp/core/rng.hpp"
#include "lgp/core/timer.hpp"
#include "soak_checks.hpp"

namespace lgp::app {
namespace {

namespace fs = std::filesystem;

constexpr double kOverlapTolerance = 1e-3;  // metres: deeper than this is a finding (issue #14)
constexpr int kMaxObjects = 100;            // the soak's problem sizes are 1..100 objects

struct SoakArgs {
  int problems = 20;
  std::string seed = "1";  // parsed here: CLI11 2.1 reads "-3" as a huge unsigned number
  int levels = 1;
  int maxObjects = kMaxObjects;
  int maxRollouts = 30;
  double timeout = 120;  // seconds per child process
  std::string keep;
  std::string workDir;  // where the problems are written while they run (default: a temp dir)
};

// One random problem: the flags of `lgp gen` and of `lgp plan`.
struct Problem {
  int objects = 1;
  std::vector<std::string> gen;   // after "lgp gen"
  std::vector<std::string> plan;  // after "lgp plan"
  std::string label;              // the short description on the problem's line
};

std::string num(double x) {
  char b[32];
  std::snprintf(b, sizeof b, "%.3g", x);
  return b;
}

// A fraction in [0, 1], with the ends (the edge cases of the generator) drawn often.
double fraction(Rng& rng, double hi) {
  const double u = rng.uniform();
  if (u < 0.15) return 0.0;
  if (u < 0.30) return hi;
  return std::round(rng.uniform(0.0, hi) * 100) / 100;
}

// The scene and plan file names in the problem's directory, where the children run (so that
// the flags kept with a failing problem replay in its kept directory).
constexpr const char* kScene = "scene.yaml";
constexpr const char* kPlan = "plan.json";

std::string absolute(const std::string& p) { return fs::absolute(p).lexically_normal().string(); }

Problem drawProblem(Rng& rng, const SoakArgs& a) {
  Problem p;
  // Sizes log-uniform in 1..maxObjects, so that small problems (the edge cases) and large ones
  // (the slow ones) both come often.
  p.objects = std::clamp(static_cast<int>(std::exp(rng.uniform(0.0, std::log(a.maxObjects + 1.0)))),
                         1, a.maxObjects);
  const double cylinders = fraction(rng, 1.0);
  const double blocks = fraction(rng, 1.0 - cylinders);
  const bool cup = rng.bernoulli(0.3);
  const bool cupMesh = cup && rng.bernoulli(0.5);
  const bool domain = rng.bernoulli(0.5);
  const bool name = rng.bernoulli(0.3);
  const uint64_t genSeed = rng.next() % 1000000000;
  p.gen = {"--objects",   std::to_string(p.objects),
           "--seed",      std::to_string(genSeed),
           "--cylinders", num(cylinders),
           "--blocks",    num(blocks),
           "-o",          kScene};
  if (cup) p.gen.push_back("--cup");
  if (cupMesh)
    p.gen.insert(p.gen.end(), {"--cup-mesh", absolute(findAsset("meshes/cup.obj", "--cup-mesh"))});
  if (domain) p.gen.insert(p.gen.end(), {"--domain", absolute(findTowerDomain())});
  if (name) p.gen.insert(p.gen.end(), {"--name", "soak_" + std::to_string(genSeed)});

  static const char* const kModes[] = {"guided", "mcts", "random"};
  const char* mode = kModes[rng.integer(3)];
  const int threads = 1 + rng.integer(2);
  const int rollouts = 1 + rng.integer(a.maxRollouts);
  const bool planSeed = rng.bernoulli(0.5);
  // --seconds: the search's own budget, well inside the child's time limit.
  p.plan = {kScene,       "--json",
            kPlan,        "--quiet",
            "--mode",     mode,
            "--threads",  std::to_string(threads),
            "--rollouts", std::to_string(rollouts),
            "--levels",   std::to_string(a.levels),
            "--seconds",  num(a.timeout / 2)};
  if (planSeed) p.plan.insert(p.plan.end(), {"--seed", std::to_string(rng.next() % 1000000)});

  p.label = std::to_string(p.objects) + " objects, cyl " + num(cylinders) + " blk " + num(blocks) +
            (cup ? (cupMesh ? " cup+mesh" : " cup") : "") + ", " + mode + " t" +
            std::to_string(threads) + " r" + std::to_string(rollouts);
  return p;
}

std::string commandLine(const std::string& sub, const std::vector<std::string>& args) {
  std::string s = "lgp " + sub;
  for (const std::string& a : args) s += " " + a;
  return s;
}

std::string readIfExists(const fs::path& p) {
  std::error_code ec;
  return fs::is_regular_file(p, ec) ? readFile(p.string()) : "";
}

// A sanitizer's report in a child's output (a sanitized build of lgp may exit 1 after one,
// which would pass for "infeasible").
bool hasSanitizerReport(const std::string& output) {
  return output.find("ERROR: AddressSanitizer") != std::string::npos ||
         output.find("ERROR: LeakSanitizer") != std::string::npos ||
         output.find("WARNING: ThreadSanitizer") != std::string::npos ||
         output.find("runtime error: ") != std::string::npos;
}

struct Outcome {
  bool feasible = false;
  bool timedOut = false;
  double seconds = 0;  // gen + plan
  std::vector<std::string> findings;
};

Outcome runProblem(const std::string& exe, const Problem& p, const fs::path& dir, double timeout,
                   int levels) {
  Outcome o;
  std::vector<std::string> gen{exe, "gen"}, plan{exe, "plan"};
  gen.insert(gen.end(), p.gen.begin(), p.gen.end());
  plan.insert(plan.end(), p.plan.begin(), p.plan.end());
  writeFileAtomic((dir / "flags.txt").string(), "# run in this directory\n" +
                                                    commandLine("gen", p.gen) + "\n" +
                                                    commandLine("plan", p.plan) + "\n");

  const ChildResult g = runChild(gen, dir.string(), "gen.out", timeout);
  o.seconds += g.seconds;
  o.timedOut = g.timedOut;
  if (!g.exited() || g.exitCode != 0) {
    o.findings.push_back("lgp gen: " + g.describe());
    return o;
  }
  const ChildResult r = runChild(plan, dir.string(), "plan.out", timeout);
  o.seconds += r.seconds;
  o.timedOut = r.timedOut;
  const std::string output = readIfExists(dir / "plan.out");
  if (hasSanitizerReport(output)) o.findings.push_back("lgp plan: a sanitizer report (plan.out)");
  if (!r.exited()) {
    o.findings.push_back("lgp plan: " + r.describe());
    return o;
  }
  if (r.exitCode != 0 && r.exitCode != 1) {
    o.findings.push_back("lgp plan: " + r.describe() + " (expected 0: feasible, 1: infeasible)");
    return o;
  }
  const fs::path json = dir / kPlan;
  const std::string text = readIfExists(json);
  if (text.empty()) {
    o.findings.push_back("lgp plan: " + r.describe() + " without writing the plan document");
    return o;
  }
  const PlanCheck c = checkPlan(text, json.string(), levels, r.exitCode, kOverlapTolerance);
  o.feasible = c.feasible;
  for (const std::string& f : c.findings) o.findings.push_back("lgp plan: " + f);
  return o;
}

// Checks every flag before any work; throws InputError naming the flag.
uint64_t validate(const SoakArgs& a) {
  if (a.problems < 1 || a.problems > 1000000)
    throw InputError("--problems", "1..1000000 expected, got " + std::to_string(a.problems));
  uint64_t seed = 0;
  const auto r = std::from_chars(a.seed.data(), a.seed.data() + a.seed.size(), seed);
  if (r.ec != std::errc() || r.ptr != a.seed.data() + a.seed.size())
    throw InputError("--seed", "a non-negative integer is expected, got '" + a.seed + "'");
  if (a.levels < 1 || a.levels > 3)
    throw InputError("--levels", "1, 2 or 3 expected, got " + std::to_string(a.levels));
  if (a.maxObjects < 1 || a.maxObjects > kMaxObjects)
    throw InputError("--max-objects", "1.." + std::to_string(kMaxObjects) + " expected, got " +
                                          std::to_string(a.maxObjects));
  if (a.maxRollouts < 1 || a.maxRollouts > 100000)
    throw InputError("--max-rollouts", "1..100000 expected, got " + std::to_string(a.maxRollouts));
  if (!(a.timeout > 0 && a.timeout <= 86400))
    throw InputError("--timeout", "seconds in (0, 86400] expected");
  for (const auto& [dir, flag] : {std::pair{a.keep, "--keep"}, {a.workDir, "--work-dir"}}) {
    std::error_code ec;
    if (!dir.empty() && fs::exists(dir, ec) && !fs::is_directory(dir, ec))
      throw InputError(flag, "'" + dir + "' exists and is not a directory");
  }
  findTowerDomain();  // the problems need it: fail now, not in every child
  findAsset("meshes/cup.obj", "--cup-mesh");
  return seed;
}

int soak(const SoakArgs& a) {
  const uint64_t seed = validate(a);
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (ec) throw std::runtime_error("cannot find this executable: /proc/self/exe: " + ec.message());
  fs::path work = a.workDir;
  if (work.empty()) {
    std::string tmpl = (fs::temp_directory_path() / "lgp-soak-XXXXXX").string();
    if (!mkdtemp(tmpl.data())) throw std::runtime_error("cannot create a temporary directory");
    work = tmpl;
  }
  for (const auto& [dir, flag] : {std::pair{work, "--work-dir"}, {fs::path(a.keep), "--keep"}}) {
    std::error_code created;
    if (!dir.empty() && !fs::create_directories(dir, created) && created)
      throw InputError(flag, "cannot create '" + dir.string() + "': " + created.message());
  }

  std::printf(
      "lgp soak: %d problems, seed %llu, 1-%d objects, levels 1-%d, up to %d rollouts, "
      "%g s per child\n",
      a.problems, static_cast<unsigned long long>(seed), a.maxObjects, a.levels, a.maxRollouts,
      a.timeout);
  std::fflush(stdout);
  Rng rng(seed);
  Stopwatch clock;
  int feasible = 0, infeasible = 0, failing = 0, timeouts = 0;  // the first three: a partition
  double slowest = 0;
  int slowestProblem = 0;
  const int width = static_cast<int>(std::to_string(a.problems).size());
  for (int i = 1; i <= a.problems; ++i) {
    const std::string id = "problem-" + std::to_string(i);
    const fs::path dir = work / id;
    fs::remove_all(dir, ec);
    fs::create_directories(dir);
    const Problem p = drawProblem(rng, a);
    const Outcome o = runProblem(exe.string(), p, dir, a.timeout, a.levels);
    feasible += o.findings.empty() && o.feasible;
    infeasible += o.findings.empty() && !o.feasible;
    timeouts += o.timedOut;
    if (o.seconds > slowest) slowest = o.seconds, slowestProblem = i;
    std::printf("%*d/%d  %-52s %s %6.2f s\n", width, i, a.problems, p.label.c_str(),
                !o.findings.empty() ? "FINDING   "
                : o.feasible        ? "feasible  "
                                    : "infeasible",
                o.seconds);
    for (const std::string& f : o.findings) std::printf("    %s\n", f.c_str());
    if (!o.findings.empty()) {
      ++failing;
      std::string text;
      for (const std::string& f : o.findings) text += f + "\n";
      writeFileAtomic((dir / "findings.txt").string(), text);
      if (!a.keep.empty()) {
        const fs::path kept = fs::path(a.keep) / id;
        fs::remove_all(kept, ec);
        fs::copy(dir, kept, fs::copy_options::recursive, ec);
        if (ec)
          std::printf("    (could not keep it in %s: %s)\n", kept.c_str(), ec.message().c_str());
        else
          std::printf("    kept in %s\n", kept.c_str());
      }
    }
    std::fflush(stdout);
    fs::remove_all(dir, ec);
  }
  if (a.workDir.empty()) fs::remove_all(work, ec);
  std::printf(
      "soak       %d problems: %d with findings, %d feasible, %d infeasible; %d timed out; "
      "%.1f s (slowest: problem %d, %.2f s)\n",
      a.problems, failing, feasible, infeasible, timeouts, clock.seconds(), slowestProblem,
      slowest);
  return failing > 0 ? 1 : 0;
}

}  // namespace

void registerSoakCommand(CLI::App& app, Runner& run) {
  CLI::App* cmd = app.add_subcommand(
      "soak",
      "Generate and plan random problems in child processes; report crashes, hangs, "
      "wrong exit codes, non-finite numbers and overlapping plans");
  auto a = std::make_shared<SoakArgs>();
  cmd->add_option("--problems", a->problems, "Number of random problems (default 20)");
  cmd->add_option("--seed", a->seed,
                  "Random seed of the problems, a non-negative integer "
                  "(default 1)")
      ->type_name("UINT");
  cmd->add_option("--levels", a->levels,
                  "Levels each plan must pass: 1 (default), 2 or 3 (with the motions)");
  cmd->add_option("--max-objects", a->maxObjects, "Largest problem, objects (1..100, default 100)");
  cmd->add_option("--max-rollouts", a->maxRollouts,
                  "Rollouts per problem are drawn from 1..this (default 30)");
  cmd->add_option("--timeout", a->timeout,
                  "Seconds each child (gen, plan) may run before it is killed: a finding "
                  "(default 120)");
  cmd->add_option("--keep", a->keep,
                  "Directory to keep each failing problem in (scene, flags, output, findings)");
  cmd->add_option("--work-dir", a->workDir,
                  "Directory to run the problems in (default: a new temporary directory)");
  cmd->callback([&run, a] { run = [a] { return soak(*a); }; });
}

}  // namespace lgp::app
