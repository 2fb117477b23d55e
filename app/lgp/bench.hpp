#pragma once
// `lgp bench ...`: cmd_bench.cpp creates the group; each benchmark registers itself from its
// own file (cmd_bench_nlp.cpp: `lgp bench nlp`, cmd_bench_endspace.cpp: `lgp bench endspace`,
// cmd_bench_rollout.cpp: `lgp bench rollout`, cmd_bench_quality.cpp: `lgp bench quality`,
// cmd_bench_reach.cpp: `lgp bench reach`).

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "commands.hpp"
#include "lgp/logic/domain.hpp"
#include "lgp/scene/generator.hpp"
#include "lgp/scene/scene.hpp"

namespace lgp::app {

void registerBenchNlp(CLI::App& bench, Runner& run);       // lgp bench nlp
void registerBenchEndspace(CLI::App& bench, Runner& run);  // lgp bench endspace
void registerBenchRollout(CLI::App& bench, Runner& run);   // lgp bench rollout
void registerBenchQuality(CLI::App& bench, Runner& run);   // lgp bench quality
void registerBenchReach(CLI::App& bench, Runner& run);     // lgp bench reach
void registerBenchPath(CLI::App& bench, Runner& run);      // lgp bench path
void registerBenchRepairs(CLI::App& bench, Runner& run);   // lgp bench repairs

/// The CPU's model name from /proc/cpuinfo ("" where there is none), for benchmark headers.
std::string cpuModel();
/// A duration for a table: "12.3 us" below a millisecond, else "4.56 ms".
std::string benchTime(double seconds);

/// A generator variant of the benchmarks on generated problems: "default" (cylinders 0.6,
/// boards) or "blocks-cup" (lgp gen --blocks 0.4 --cylinders 0.3 --cup).
struct GeneratorVariant {
  std::string name;
  double cylinders, blocks;
  bool cup;
  /// The generator's options of problem (objects, seed) of this variant.
  scene::GeneratorOptions options(int objects, std::uint64_t seed, const std::string& domain) const;
};
/// A comma-separated list of variant names; throws InputError naming `flag`.
std::vector<GeneratorVariant> parseVariants(const std::string& text, const char* flag);
/// A comma-separated list of object counts (1..1000); throws InputError naming `flag`.
std::vector<int> parseInts(const std::string& text, const char* flag);

/// The shipped scenes of robots other than the paper's, below assets/ (the Panda's).
extern const std::vector<std::string> kRobotScenes;
/// `--robot-scenes`: the scene files given (empty: kRobotScenes, found as the tower domain is;
/// {"none"}: none), each loaded (a bad one throws InputError naming its file and field).
std::vector<scene::Scene> loadRobotScenes(const std::vector<std::string>& given);
/// The flag's help text.
std::string robotScenesHelp();

/// The random tower problems that `lgp bench endspace` and `lgp bench rollout` share: object
/// counts min..max by step, `seeds` problems each (generator seed 1000 n + k), rollouts of at
/// most `maxDepth` actions, the tower domain.
struct TowerProblemSet {
  int minObjects = 10;
  int maxObjects = 100;
  int stepObjects = 5;
  int seeds = 2;
  int maxDepth = 100;
  std::string domain;  // empty: assets/domains/tower.pddl

  /// --min-objects, --max-objects, --step, --seeds, --max-depth, --domain.
  void addOptions(CLI::App& cmd);
  /// Throws InputError naming the first bad flag; loads the domain (the path made absolute).
  std::shared_ptr<const logic::Domain> validateAndLoadDomain();
  /// Problem k (0 <= k < seeds) of n objects.
  scene::Scene generate(int n, int k) const;
  static std::uint64_t seedOf(int n, int k) { return static_cast<std::uint64_t>(1000 * n + k); }
};

}  // namespace lgp::app
