// The `lgp plan` JSON document (docs/plan-json.md): every documented field is there, with the
// values of the search's report; the end configuration lists every body in the world frame.
#include "lgp/io/plan_json.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <nlohmann/json.hpp>

#include "lgp/levels/symbolic.hpp"
#include "lgp/logic/domain.hpp"
#include "lgp/planner/planner.hpp"
#include "lgp/scene/scene.hpp"

namespace lgp::io {
namespace {

using nlohmann::json;

struct Tower3Plan : ::testing::Test {
  void SetUp() override {
    scene = scene::loadScene(std::string(LGP_SOURCE_DIR) + "/assets/scenes/tower3.yaml");
    options.seed = 1;
    options.rollouts = 30;
    options.mode = search::Mode::kMcts;
    report = planner::planScene(scene, options);
    doc = json::parse(planJson(scene, PlanRun{"assets/scenes/tower3.yaml", options}, report));
  }
  scene::Scene scene;
  search::Options options;
  search::Report report;
  json doc;
};

TEST_F(Tower3Plan, TopLevelFields) {
  EXPECT_EQ(doc["format"], "lgp-plan");
  EXPECT_EQ(doc["version"], 2);
  EXPECT_EQ(doc["scene"], "assets/scenes/tower3.yaml");
  EXPECT_EQ(doc["objective"], "tower");
  EXPECT_EQ(doc["formulation"], "stable");
  EXPECT_EQ(doc["seed"], 1);
  EXPECT_EQ(doc["options"]["mode"], "mcts");
  EXPECT_EQ(doc["options"]["rollouts"], 30);
  const json& s = doc["search"];
  for (const char* k : {"iterations", "rollouts", "nodes", "cache_hits", "seconds", "evaluations"})
    EXPECT_TRUE(s.contains(k)) << k;
  EXPECT_EQ(s["iterations"], report.counters.iterations);
  EXPECT_EQ(s["nodes"], report.counters.nodes);
  EXPECT_EQ(s["cache_hits"], report.counters.cacheHits);
  EXPECT_EQ(s["stop"], "exhausted");
  EXPECT_EQ(s["interrupted"], 0);  // no budget ran out
  const json& l1 = doc["levels"]["1"];
  EXPECT_EQ(l1["evaluations"], report.counters.levels[0].evaluations);
  EXPECT_GT(l1["median_seconds"].get<double>(), 0.0);
  EXPECT_GE(l1["max_seconds"].get<double>(), l1["median_seconds"].get<double>());
  EXPECT_EQ(l1["feasible"], report.counters.levels[0].feasible);
  EXPECT_FALSE(doc["levels"].contains("2"));  // levels 2 and 3 did not run
  EXPECT_EQ(doc["candidates"].size(), report.candidates.size());
}

TEST_F(Tower3Plan, BestPlanAndEndConfiguration) {
  const json& best = doc["best"];
  const search::Candidate& c = *report.best();
  EXPECT_EQ(best["actions"].get<std::vector<std::string>>(), c.actionTexts);
  EXPECT_EQ(best["actions"][0].get<std::string>().rfind("(place-pillar-on-table ", 0), 0u);
  // The results per level, nested: level 1 from the search, 2 and 3 not requested.
  const nlohmann::ordered_json ordered = nlohmann::ordered_json::parse(
      planJson(scene, PlanRun{"assets/scenes/tower3.yaml", options}, report));
  std::vector<std::string> keys;  // in the documented order
  for (const auto& [k, v] : ordered["best"].items()) keys.push_back(k);
  EXPECT_EQ(keys, (std::vector<std::string>{"actions", "iteration", "facts", "levels", "objects"}));
  const json& l1 = best["levels"]["1"];
  EXPECT_EQ(l1["status"], "feasible");
  EXPECT_EQ(l1["reason"], "");
  EXPECT_DOUBLE_EQ(l1["reward"].get<double>(), c.levels.level1.reward);
  EXPECT_DOUBLE_EQ(l1["cost"].get<double>(), c.levels.level1.cost);
  EXPECT_DOUBLE_EQ(l1["score"].get<double>(), c.levels.level1.score);
  EXPECT_EQ(l1["depth"], 3);
  EXPECT_NEAR(l1["height"].get<double>(), 0.42, 1e-6);  // 0.2 + 0.02 + 0.2 above the table
  EXPECT_EQ(l1["solver"]["termination"], "converged");
  EXPECT_EQ(l1["solver"]["iterations"], c.levels.level1.solverIterations);
  EXPECT_EQ(best["levels"]["2"], json({{"status", "not requested"}}));
  EXPECT_EQ(best["levels"]["3"], json({{"status", "not requested"}}));
  EXPECT_FALSE(best.contains("trajectory"));  // the search computes none
  const json& objects = best["objects"];
  ASSERT_EQ(objects.size(), 5u);  // tables, then objects
  EXPECT_EQ(objects[0]["name"], "table");
  EXPECT_EQ(objects[0]["kind"], "table");
  EXPECT_EQ(objects[0]["shape"]["type"], "box");
  EXPECT_EQ(objects[1]["name"], "build_table");
  EXPECT_EQ(objects[2]["name"], "cyl1");
  EXPECT_EQ(objects[2]["kind"], "cylinder");
  EXPECT_EQ(objects[2]["shape"]["type"], "cylinder");
  EXPECT_DOUBLE_EQ(objects[2]["shape"]["radius"].get<double>(), 0.05);
  EXPECT_DOUBLE_EQ(objects[2]["shape"]["height"].get<double>(), 0.2);
  EXPECT_EQ(objects[4]["kind"], "board");
  EXPECT_EQ(objects[4]["shape"]["size"].get<std::vector<double>>(),
            (std::vector<double>{0.3, 0.5, 0.02}));
  for (size_t i = 0; i < objects.size(); ++i) {
    const auto p = objects[i]["position"].get<std::vector<double>>();
    const auto q = objects[i]["quaternion"].get<std::vector<double>>();
    ASSERT_EQ(p.size(), 3u);
    ASSERT_EQ(q.size(), 4u);
    EXPECT_NEAR(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3], 1.0, 1e-9);
    const Pose& pose = c.levels.level1.poses[i];
    EXPECT_NEAR(p[0], pose.pos.x(), 1e-12);
    EXPECT_NEAR(p[2], pose.pos.z(), 1e-12);
  }
  // everything placed stands on the build table (x = 1.3): the board centre 0.61 m above the
  // floor + 0.2 (cylinder) = 0.81... shape centres, world frame
  EXPECT_NEAR(objects[4]["position"][0].get<double>(), 1.3, 0.3);
  EXPECT_NEAR(objects[4]["position"][2].get<double>(), 0.6 + 0.2 + 0.01, 1e-9);
}

// The text: indented, but an array of numbers on one line (a 100-object plan with its path was
// 147 MB with a line per number, past the reader's limit; 41 MB so). Same document either way.
TEST_F(Tower3Plan, ArraysOfNumbersStayOnOneLine) {
  const std::string text = planJson(scene, PlanRun{"assets/scenes/tower3.yaml", options}, report);
  EXPECT_EQ(json::parse(text), doc);
  EXPECT_EQ(text.rfind("{\n  \"format\": \"lgp-plan\",\n", 0), 0u) << text.substr(0, 80);
  int poses = 0;
  for (std::size_t at = text.find("\"position\": ["); at != std::string::npos;
       at = text.find("\"position\": [", at + 1)) {
    const std::size_t end = text.find('\n', at);
    const std::string line = text.substr(at, end - at);
    EXPECT_EQ(std::count(line.begin(), line.end(), ','), 3) << line;  // 3 numbers, a trailing ','
    ++poses;
  }
  EXPECT_GT(poses, 0);
}

TEST(PlanJson, NothingEvaluatedGivesNullBest) {
  const scene::Scene s =
      scene::loadScene(std::string(LGP_SOURCE_DIR) + "/assets/scenes/tower3.yaml");
  search::Report empty;
  const json doc = json::parse(planJson(s, PlanRun{"x.yaml", search::Options()}, empty));
  EXPECT_TRUE(doc["best"].is_null());
  EXPECT_TRUE(doc["candidates"].empty());
  EXPECT_EQ(doc["search"]["iterations"], 0);
}

TEST(SnapshotJson, TreeCandidatesAndState) {
  planner::Options o;
  o.search.rollouts = 30;
  planner::Planner p(scene::loadScene(std::string(LGP_SOURCE_DIR) + "/assets/scenes/tower3.yaml"),
                     o);
  p.step(4);
  const auto s = p.waitFor(
      [](const planner::Snapshot& x) { return x.state == planner::RunState::kPaused; }, 60.0);
  ASSERT_EQ(s->state, planner::RunState::kPaused) << s->message;
  const json doc = json::parse(snapshotJson(*s));
  EXPECT_EQ(doc["format"], "lgp-snapshot");
  EXPECT_EQ(doc["version"], 2);
  EXPECT_EQ(doc["state"], "paused");
  EXPECT_EQ(doc["snapshot"], s->version);
  EXPECT_EQ(doc["search"]["iterations"], 4);
  EXPECT_EQ(doc["total_nodes"], s->totalNodes);
  ASSERT_EQ(doc["nodes"].size(), s->nodes.size());
  EXPECT_EQ(doc["nodes"][0]["parent"], -1);
  EXPECT_EQ(doc["nodes"][0]["visits"], 4);
  EXPECT_EQ(doc["nodes"][0]["levels"]["1"]["evaluations"], 4);
  EXPECT_EQ(doc["nodes"][1]["action"], s->nodes[1].action);
  EXPECT_EQ(doc["initial_objects"].size(), 5u);
  EXPECT_EQ(doc["initial_objects"][2]["position"][0], -0.35);  // cyl1 where the scene has it
  ASSERT_FALSE(doc["candidates"].empty());
  EXPECT_EQ(doc["best"], doc["candidates"][0]);
  EXPECT_EQ(doc["best"]["objects"].size(), 5u);
}

}  // namespace
}  // namespace lgp::io
