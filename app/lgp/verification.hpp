#pragma once
// What `lgp verify` and `lgp plan --verify` share: the verifier's flags, the output check and
// the printed table of a physics report (docs/verify.md).

#include <CLI/CLI.hpp>
#include <string>
#include <vector>

#include "lgp/physics/body.hpp"
#include "lgp/physics/equilibrium.hpp"
#include "lgp/physics/options.hpp"
#include "lgp/physics/report.hpp"
#include "lgp/scene/scene.hpp"
#include "lgp/search/mcts.hpp"

namespace lgp::app {

/// The verifier's command-line flags, defaulting to physics::Options.
struct VerifyFlags {
  double seconds = physics::Options().seconds;
  double maxDisplacement = physics::Options().maxDisplacement;
  double maxTilt = physics::Options().maxTiltDegrees;
  double friction = physics::Options().friction;

  /// Adds --seconds, --max-displacement, --max-tilt and --friction to `cmd`, each with
  /// `prefix` before its name ("" for `lgp verify`, "verify-" for `lgp plan`).
  void add(CLI::App* cmd, const std::string& prefix);
  /// The options; throws InputError naming the flag that is out of range.
  physics::Options options(const std::string& prefix) const;
};

/// Prints one line per free body (displacement, tilt, MOVED) and the verdict line.
void printVerification(const physics::Report& report, const std::vector<physics::Body>& bodies,
                       const physics::Options& options);

/// Prints the static-equilibrium margin line (physics/equilibrium.hpp).
void printMargin(const physics::MarginResult& margin);

/// `lgp plan --verify`: simulates `best`'s end configuration in `scene` with the default
/// options, prints the table and the verdict, and sets `verification` in `*planDocument` (the
/// plan JSON text; null: none). Returns 0 when it stands, 1 when it falls or there is no best.
int verifyBest(const scene::Scene& scene, const search::Candidate* best, std::string* planDocument);

}  // namespace lgp::app
