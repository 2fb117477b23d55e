#include "verification.hpp"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "lgp/core/error.hpp"
#include "lgp/io/verification_json.hpp"
#include "lgp/physics/simulate.hpp"

namespace lgp::app {

void VerifyFlags::add(CLI::App* cmd, const std::string& p) {
  cmd->add_option("--" + p + "seconds", seconds, "Simulated seconds (default 3)");
  cmd->add_option("--" + p + "max-displacement", maxDisplacement,
                  "An object moved when its centre ends farther than this from its start, m "
                  "(default 0.02)");
  cmd->add_option("--" + p + "max-tilt", maxTilt,
                  "... or its axis ends tilted by more than this, degrees (default 10)");
  cmd->add_option("--" + p + "friction", friction,
                  "Coulomb friction of every contact (default 0.5, wood on wood)");
}

physics::Options VerifyFlags::options(const std::string& p) const {
  physics::Options o;
  if (!(seconds > 0 && seconds <= 600))
    throw InputError("--" + p + "seconds", "expected simulated seconds in (0, 600]");
  if (!(maxDisplacement > 0) || !std::isfinite(maxDisplacement))
    throw InputError("--" + p + "max-displacement", "expected a positive number of metres");
  if (!(maxTilt > 0 && maxTilt < 180))
    throw InputError("--" + p + "max-tilt", "expected degrees in (0, 180)");
  if (!(friction >= 0 && friction <= 10))
    throw InputError("--" + p + "friction", "expected a coefficient in [0, 10]");
  o.seconds = seconds;
  o.maxDisplacement = maxDisplacement;
  o.maxTiltDegrees = maxTilt;
  o.friction = friction;
  std::string why;
  if (!o.IsValid(&why)) throw InputError("options", why);
  return o;
}

namespace {

std::string length(double metres) {
  char b[32];
  if (!std::isfinite(metres))
    std::snprintf(b, sizeof b, "nan");
  else if (metres < 1.0)
    std::snprintf(b, sizeof b, "%.1f mm", metres * 1e3);
  else
    std::snprintf(b, sizeof b, "%.2f m", metres);
  return b;
}

}  // namespace

void printVerification(const physics::Report& r, const std::vector<physics::Body>& bodies,
                       const physics::Options& o) {
  size_t width = 6;
  for (const physics::Body& b : bodies) width = std::max(width, b.name.size());
  for (size_t i = 0; i < r.bodies.size(); ++i) {
    const physics::BodyResult& b = r.bodies[i];
    if (b.isStatic) continue;
    std::printf("  %-*s  moved %10s  tilted %6.1f deg%s\n", static_cast<int>(width), b.name.c_str(),
                length(b.displacement).c_str(), b.tiltDegrees, b.moved ? "  MOVED" : "");
  }
  std::printf(
      "verdict    %s (%.3g s simulated in %.3f s, steps of 1/%.0f s for %d levels; limits %s, %g "
      "deg; friction %g)\n",
      r.message.c_str(), r.simulatedSeconds, r.seconds, 1.0 / r.timeStep, r.stackLevels,
      length(o.maxDisplacement).c_str(), o.maxTiltDegrees, o.friction);
}

void printMargin(const physics::MarginResult& m) {
  const std::string limiting = m.limiting.empty() ? "" : "; limiting: " + m.limiting;
  if (!m.message.empty())
    std::printf("margin     not computed: %s\n", m.message.c_str());
  else if (!m.equilibrium)
    std::printf("margin     none: compressive contact forces cannot balance every object%s%s\n",
                m.unsupported.empty() ? "" : " (some rest on nothing)", limiting.c_str());
  else
    std::printf(
        "margin     %s of static equilibrium (every contact patch shrunk by it still carries "
        "its load%s%s)\n",
        length(m.margin).c_str(), m.margin >= physics::MarginOptions().maxMargin ? ", or more" : "",
        limiting.c_str());
}

int verifyBest(const scene::Scene& scene, const search::Candidate* best,
               std::string* planDocument) {
  if (!best) {
    std::printf("verify     nothing to verify (no candidate)\n");
    return 1;
  }
  const physics::Options options;
  const std::vector<physics::Body> bodies =
      physics::bodiesFromScene(scene, best->levels.level1.poses);
  const physics::Report r = physics::simulate(bodies, options);
  if (r.verdict == physics::Verdict::kInvalidInput)
    throw std::logic_error("the end configuration cannot be simulated: " + r.message);
  std::printf("verify     the best end configuration, %g s of rigid-body physics\n",
              r.simulatedSeconds);
  printVerification(r, bodies, options);
  const physics::MarginResult margin = physics::equilibriumMargin(bodies);
  printMargin(margin);
  if (planDocument) *planDocument = io::withVerification(*planDocument, r, options, 0, &margin);
  return r.stands() ? 0 : 1;
}

}  // namespace lgp::app
