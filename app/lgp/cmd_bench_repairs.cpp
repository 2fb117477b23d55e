// `lgp bench repairs`: what each near-miss repair (planner::refine, RefineOptions::repairs;
// docs/search.md) repairs on its own. For every generator variant, object count and seed it
// runs the default search (the scene's planner block, as `lgp plan` does), refines its best
// level-1-feasible candidates without repairs, and for each one whose keyframes or path miss by
// at most the near miss tries every strategy alone, then all of them in the default order. A
// table row per miss; per strategy, how many it repaired.
#include <cstdio>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "bench.hpp"
#include "lgp/core/error.hpp"
#include "lgp/core/file.hpp"
#include "lgp/levels/symbolic.hpp"
#include "lgp/planner/evaluators.hpp"
#include "lgp/planner/refine.hpp"
#include "lgp/scene/generator.hpp"

namespace lgp::app {
namespace {

using json = nlohmann::ordered_json;

constexpr planner::Repair kStrategies[] = {planner::Repair::kStarts, planner::Repair::kClearance,
                                           planner::Repair::kMargins};

struct RepairsArgs {
  std::string objects = "12,16,20,25,30";
  int seeds = 12;
  int firstSeed = 100;
  std::string variants = "default,blocks-cup";
  int top = 2;  // candidates per problem
  std::string domain;
  std::string json;
};

struct Miss {
  std::string variant;
  int objects = 0;
  std::uint64_t seed = 0;
  int iteration = 0;
  int level = 0;
  double violation = 0;
  bool near = false;
  bool alone[3] = {false, false, false};
  std::string all;  // the strategy that passed in the default order, "" none
};

std::string mm(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.1f mm", v * 1e3);
  return b;
}

int benchRepairs(RepairsArgs& a) {
  checkOutputFile(a.json, "--json");
  const std::vector<int> counts = parseInts(a.objects, "--objects");
  if (a.seeds < 1 || a.seeds > 1000) throw InputError("--seeds", "1..1000 expected");
  if (a.firstSeed < 0) throw InputError("--first-seed", "a non-negative seed is expected");
  if (a.top < 1 || a.top > 100) throw InputError("--top", "1..100 expected");
  const std::vector<GeneratorVariant> variants = parseVariants(a.variants, "--variants");
  TowerProblemSet set;
  set.domain = a.domain;
  const auto domain = set.validateAndLoadDomain();
  std::printf(
      "lgp bench repairs: variants %s, objects %s x %d seeds (from %d), the best %d level-1 "
      "candidates of the default search, levels 2-3 without repairs, then each repair alone "
      "and all in order; %s\n\n",
      a.variants.c_str(), a.objects.c_str(), a.seeds, a.firstSeed, a.top, cpuModel().c_str());
  std::printf(
      "| variant | objects | seed | iteration | level | miss | starts | clearance | margins | "
      "all, in order |\n|---|---|---|---|---|---|---|---|---|---|\n");
  std::fflush(stdout);
  const planner::RefineOptions defaults;
  std::vector<Miss> misses;
  int problems = 0, refined = 0;
  for (const GeneratorVariant& variant : variants)
    for (int n : counts)
      for (int k = 0; k < a.seeds; ++k) {
        const scene::Scene sc = scene::generateTowerProblem(
            variant.options(n, static_cast<std::uint64_t>(a.firstSeed + k), set.domain));
        const logic::Problem problem = levels::towerProblem(sc, domain);
        const search::Report report = planner::planScene(sc, planner::searchOptionsFromScene(sc));
        ++problems;
        int taken = 0;
        for (const search::Candidate& c : report.candidates) {
          if (!c.levels.level1.feasible() || taken >= a.top) continue;
          ++taken;
          ++refined;
          planner::RefineOptions plain;
          plain.repairs.clear();
          const planner::Refinement first = planner::refine(sc, problem, c, plain);
          if (!first.refuted()) continue;
          Miss m;
          m.variant = variant.name;
          m.objects = n;
          m.seed = static_cast<std::uint64_t>(a.firstSeed + k);
          m.iteration = c.iteration;
          m.level = first.level2.feasible() ? 3 : 2;
          m.violation = (m.level == 2 ? first.level2 : first.level3).maxViolation();
          m.near = m.violation <= defaults.nearMiss;
          if (m.near) {
            for (int s = 0; s < 3; ++s) {
              planner::RefineOptions alone;
              alone.repairs = {kStrategies[s]};
              m.alone[s] = !planner::refine(sc, problem, c, alone).refuted();
            }
            const planner::Refinement all = planner::refine(sc, problem, c, defaults);
            if (!all.refuted()) m.all = all.repair.substr(0, all.repair.find(' '));
          }
          auto yes = [&](int s) { return !m.near ? "-" : m.alone[s] ? "yes" : "no"; };
          std::printf("| %s | %d | %llu | %d | %d | %s | %s | %s | %s | %s |\n", m.variant.c_str(),
                      n, static_cast<unsigned long long>(m.seed), m.iteration, m.level,
                      mm(m.violation).c_str(), yes(0), yes(1), yes(2),
                      !m.near         ? "beyond the near miss"
                      : m.all.empty() ? "none"
                                      : m.all.c_str());
          std::fflush(stdout);
          misses.push_back(m);
        }
      }
  int nearMisses = 0, repairedAll = 0, byAlone[3] = {0, 0, 0};
  for (const Miss& m : misses) {
    if (!m.near) continue;
    ++nearMisses;
    if (!m.all.empty()) ++repairedAll;
    for (int s = 0; s < 3; ++s) byAlone[s] += m.alone[s];
  }
  std::printf(
      "\n%d problems, %d candidates refined: %zu missed level 2 or 3, %d of them by at most %s\n",
      problems, refined, misses.size(), nearMisses, mm(defaults.nearMiss).c_str());
  std::printf("repaired alone: starts %d, clearance %d, margins %d; all three in order: %d of %d\n",
              byAlone[0], byAlone[1], byAlone[2], repairedAll, nearMisses);
  if (!a.json.empty()) {
    json rows = json::array();
    for (const Miss& m : misses) {
      json row = {{"variant", m.variant},     {"objects", m.objects},    {"seed", m.seed},
                  {"iteration", m.iteration}, {"failed_level", m.level}, {"violation", m.violation},
                  {"near_miss", m.near}};
      if (m.near) {
        for (int s = 0; s < 3; ++s) row[planner::repairName(kStrategies[s])] = m.alone[s];
        row["all"] = m.all;
      }
      rows.push_back(row);
    }
    const json j = {{"benchmark", "repairs"}, {"variants", a.variants},    {"objects", a.objects},
                    {"seeds", a.seeds},       {"first_seed", a.firstSeed}, {"top", a.top},
                    {"problems", problems},   {"refined", refined},        {"misses", rows}};
    writeFileAtomic(a.json, j.dump(2) + "\n");
    std::printf("wrote %s\n", a.json.c_str());
  }
  return 0;
}

}  // namespace

void registerBenchRepairs(CLI::App& bench, Runner& run) {
  CLI::App* cmd = bench.add_subcommand(
      "repairs",
      "Near-miss repairs: which candidates of the default search miss levels 2-3, and what each "
      "repair alone makes pass");
  auto a = std::make_shared<RepairsArgs>();
  cmd->add_option("--objects", a->objects,
                  "Object counts, comma-separated (default 12,16,20,25,30)");
  cmd->add_option("--seeds", a->seeds, "Problems per object count (default 12)");
  cmd->add_option("--first-seed", a->firstSeed,
                  "Generator seed of the first problem (default 100)");
  cmd->add_option("--variants", a->variants,
                  "Generator variants, comma-separated: default, blocks-cup (default both)");
  cmd->add_option("--top", a->top, "Best level-1 candidates refined per problem (default 2)");
  cmd->add_option("--domain", a->domain, "The tower domain (default: assets/domains/tower.pddl)");
  cmd->add_option("--json", a->json, "Write the results as JSON to this file (atomically)");
  cmd->callback([&run, a] { run = [a] { return benchRepairs(*a); }; });
}

}  // namespace lgp::app
