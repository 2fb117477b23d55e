// `lgp verify PLAN.json`: simulate the end configuration of a plan document (best, or
// --candidate K) with rigid-body physics and say whether it stands (docs/verify.md). Exit 0:
// it stands; 1: something moved; 2: bad input (the file, the field), and nothing is written.
#include <cstdio>
#include <memory>
#include <string>

#include "commands.hpp"
#include "lgp/core/error.hpp"
#include "lgp/core/file.hpp"
#include "lgp/io/plan_reader.hpp"
#include "lgp/io/verification_json.hpp"
#include "lgp/physics/simulate.hpp"
#include "verification.hpp"

namespace lgp::app {
namespace {

struct VerifyArgs {
  std::string plan;
  std::string json;
  int candidate = -1;  // -1: best
  VerifyFlags flags;
};

int verify(const VerifyArgs& a) {
  // Everything is read and checked before anything is simulated or printed.
  checkOutputFile(a.json, "--json");
  const physics::Options options = a.flags.options("");
  const io::PlanDocument doc = io::readPlan(a.plan);
  const io::PlanCandidate* c = nullptr;
  if (a.candidate < 0) {
    if (!doc.best) throw InputError(a.plan, 0, 0, "best", "null: the plan has nothing to verify");
    c = &*doc.best;
  } else {
    if (a.candidate >= static_cast<int>(doc.candidates.size()))
      throw InputError("--candidate", "the plan has " + std::to_string(doc.candidates.size()) +
                                          " candidates, got index " + std::to_string(a.candidate));
    c = &doc.candidates[static_cast<size_t>(a.candidate)];
  }
  const std::vector<physics::Body> bodies = physics::bodiesFromViews(c->objects);
  const physics::Report r = physics::simulate(bodies, options);
  if (r.verdict == physics::Verdict::kInvalidInput) throw InputError(a.plan, 0, 0, "", r.message);

  int fixed = 0;
  for (const physics::Body& b : bodies) fixed += b.isStatic();
  std::printf("lgp verify %s: %s, %s (%zu actions), %d table%s, %zu objects\n", a.plan.c_str(),
              doc.sceneName.empty() ? "(no scene name)" : doc.sceneName.c_str(),
              a.candidate < 0 ? "best" : ("candidate " + std::to_string(a.candidate)).c_str(),
              c->actions.size(), fixed, fixed == 1 ? "" : "s", bodies.size() - fixed);
  printVerification(r, bodies, options);
  const physics::MarginResult margin = physics::equilibriumMargin(bodies);
  printMargin(margin);
  if (!a.json.empty()) {
    writeFileAtomic(a.json,
                    io::withVerification(doc.text, r, options, std::max(0, a.candidate), &margin));
    std::printf("wrote %s\n", a.json.c_str());
  }
  return r.stands() ? 0 : 1;
}

}  // namespace

void registerVerifyCommand(CLI::App& app, Runner& run) {
  CLI::App* cmd = app.add_subcommand(
      "verify", "Simulate a plan's end configuration (rigid-body physics): does it stand?");
  auto a = std::make_shared<VerifyArgs>();
  cmd->add_option("plan", a->plan, "The plan document (lgp plan --json, docs/plan-json.md)")
      ->required();
  cmd->add_option("--candidate", a->candidate,
                  "Verify candidates[K] instead of best (0 is the best)")
      ->check(CLI::Validator(
          [](std::string& v) {
            return !v.empty() && v[0] == '-' ? "a candidate index K >= 0 is expected, got " + v
                                             : std::string();
          },
          "K >= 0"));
  a->flags.add(cmd, "");
  cmd->add_option("--json", a->json,
                  "Write the plan document again with `verification` added (atomically)");
  cmd->callback([&run, a] { run = [a] { return verify(*a); }; });
}

}  // namespace lgp::app
