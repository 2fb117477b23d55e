// `lgp verify PLAN.json`: simulate the end configuration of a plan document (best, or
// --candidate K) with rigid-body physics and say whether it stands, and check its trajectory
// (when it has one) against the approach rule and, with --scene, the robot's rate limits
// (docs/verify.md). Exit 0: it stands and its motion keeps the rules; 1: something moved or a
// rule broke; 2: bad input (the file, the field), and nothing is written.
#include <cstdio>
#include <memory>
#include <optional>
#include <string>

#include "commands.hpp"
#include "lgp/core/error.hpp"
#include "lgp/core/file.hpp"
#include "lgp/io/plan_reader.hpp"
#include "lgp/io/verification_json.hpp"
#include "lgp/levels/motion.hpp"
#include "lgp/levels/motion_check.hpp"
#include "lgp/physics/simulate.hpp"
#include "verification.hpp"

namespace lgp::app {
namespace {

struct VerifyArgs {
  std::string plan;
  std::string json;
  int candidate = -1;  // -1: best
  VerifyFlags flags;
  std::string scene;  // the plan's scene: its robot's rate limits (optional)
  int approachSlices = levels::MotionOptions().approachSlices;
  double approachLateral = levels::MotionOptions().approachLateral;
  bool approachGiven = false;  // either flag given: it overrides the scene's `motion:`
};

// The rules a plan's trajectory is checked against; throws InputError for a scene whose robot
// does not match the trajectory.
levels::MotionRules rulesFor(const VerifyArgs& a, const Trajectory& path) {
  levels::MotionOptions o;
  o.approachSlices = a.approachSlices;
  o.approachLateral = a.approachLateral;
  levels::MotionRules rules;
  rules.approachSlices = o.approachSlices;
  rules.approachLateral = o.approachLateral;
  if (a.scene.empty()) return rules;
  const scene::Scene s = scene::loadScene(a.scene);
  if (!a.approachGiven) {
    o.approachSlices = s.motion.approachSlices;
    o.approachLateral = s.motion.approachLateral;
  }
  const Eigen::Index n = path.slices.front().robot.size();
  if (n != s.robotCoordinates())
    throw InputError("--scene", a.scene + ": its robot has " +
                                    std::to_string(s.robotCoordinates()) +
                                    " coordinates, the plan's trajectory " + std::to_string(n) +
                                    ": not the plan's scene");
  return levels::motionRules(s, o);
}

void printMotion(const levels::MotionCheck& c, const levels::MotionRules& rules, bool rates) {
  char rateText[160] = "rate limits not checked (no --scene)";
  if (rates)
    std::snprintf(rateText, sizeof rateText,
                  "rates at most %.0f%% (velocity) and %.0f%% (acceleration) of the limits",
                  100 * c.maxVelocityRatio, 100 * c.maxAccelerationRatio);
  std::printf(
      "motion     %s: %d approach and retreat windows, held objects at most %.2f mm sideways "
      "per slice (limit %.2f mm); %s\n",
      c.ok() ? "keeps the rules"
             : ("breaks the rules " + std::to_string(c.breachCount) +
                (c.breachCount == 1 ? " time" : " times"))
                   .c_str(),
      c.windows, 1e3 * c.maxLateral, 1e3 * rules.approachLateral, rateText);
  for (const levels::MotionBreach& b : c.breaches)
    std::printf("  %s (%s)\n", b.text.c_str(), b.action.c_str());
  if (c.breachCount > static_cast<int>(c.breaches.size()))
    std::printf("  ... and %d more\n", c.breachCount - static_cast<int>(c.breaches.size()));
}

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
  std::optional<levels::MotionRules> rules;
  if (c->trajectory && !c->trajectory->slices.empty()) rules = rulesFor(a, *c->trajectory);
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
  bool motionOk = true;
  if (rules) {
    const levels::MotionCheck check = levels::checkMotion(*c->trajectory, *rules);
    printMotion(check, *rules, !a.scene.empty());
    motionOk = check.ok();
  } else {
    std::printf("motion     not checked: the candidate has no trajectory\n");
  }
  if (!a.json.empty()) {
    writeFileAtomic(a.json,
                    io::withVerification(doc.text, r, options, std::max(0, a.candidate), &margin));
    std::printf("wrote %s\n", a.json.c_str());
  }
  return r.stands() && motionOk ? 0 : 1;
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
  cmd->add_option("--scene", a->scene,
                  "The plan's scene file: check the trajectory against its robot's velocity and "
                  "acceleration limits too");
  CLI::Option* slices =
      cmd->add_option("--approach-slices", a->approachSlices,
                      "Slices next to each pick and place in which a held object must move "
                      "vertically")
          ->capture_default_str()
          ->check(CLI::Range(0, 1000));
  CLI::Option* lateral =
      cmd->add_option("--approach-lateral", a->approachLateral,
                      "Largest sideways motion per slice of a held object there, metres")
          ->capture_default_str()
          ->check(CLI::PositiveNumber);
  cmd->add_option("--json", a->json,
                  "Write the plan document again with `verification` added (atomically)");
  cmd->callback([&run, a, slices, lateral] {
    a->approachGiven = slices->count() > 0 || lateral->count() > 0;
    run = [a] { return verify(*a); };
  });
}

}  // namespace lgp::app
