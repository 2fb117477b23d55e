// The session document (io::sessionJson, io::parseSession): what is written reads back field for
// field, hashes keep all 64 bits, the plan inside reads with readPlan, and bad fields are errors
// naming the file, the field and, for broken JSON, the line.
#include "lgp/io/session_json.hpp"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "lgp/core/error.hpp"
#include "lgp/io/plan_json.hpp"
#include "lgp/io/plan_reader.hpp"
#include "lgp/planner/planner.hpp"
#include "lgp/scene/scene.hpp"

namespace lgp::io {
namespace {

using nlohmann::json;

struct SessionDocument : ::testing::Test {
  void SetUp() override {
    scene = scene::loadScene(std::string(LGP_SOURCE_DIR) + "/assets/scenes/tower3.yaml");
    search::Options options;
    options.seed = 1;
    options.rollouts = 30;
    const search::Report report = planner::planScene(scene, options);
    plan = planJson(scene, PlanRun{"tower3.yaml", options}, report);
    session.scenePath = "tower3.yaml";
    session.sceneYaml = scene::writeScene(scene);
    session.mode = search::Mode::kMcts;
    session.exploration = 0.75;
    session.topK = 7;
    session.boundStop = false;
    session.levels = 2;
    session.iterations = 30;
    session.refined = {0xffffffffffffffffull, 0x0123456789abcdefull};
    session.view.candidate = 0x8000000000000001ull;
    session.view.node = 12;
    session.view.clip = "keyframes";
    session.view.time = 2.5;
    session.view.speed = 0.5f;
    session.view.trails = true;
    session.view.camera = true;
    session.view.target[2] = 0.4;
    session.view.distance = 3;
    session.view.elevation = 0.7;
    session.nodes = 31;
    session.candidates = {{0xabcdull, 40.5, true, "feasible", "infeasible"}};
  }
  std::string error(const json& doc) const {
    try {
      parseSession(doc.dump(), "s.json");
    } catch (const InputError& e) {
      return e.what();
    }
    return "(no error)";
  }
  scene::Scene scene;
  std::string plan;
  Session session;
};

TEST_F(SessionDocument, ReadsBackWhatWasWritten) {
  const std::string text = sessionJson(session, plan, R"({"format": "lgp-snapshot"})");
  const Session s = parseSession(text, "s.json");
  EXPECT_EQ(s.scenePath, "tower3.yaml");
  EXPECT_EQ(s.sceneYaml, session.sceneYaml);
  EXPECT_EQ(scene::parseScene(s.sceneYaml, "s.json"), scene);
  EXPECT_EQ(s.mode, search::Mode::kMcts);
  EXPECT_EQ(s.exploration, 0.75);
  EXPECT_EQ(s.topK, 7);
  EXPECT_FALSE(s.boundStop);
  EXPECT_EQ(s.levels, 2);
  EXPECT_EQ(s.iterations, 30);
  EXPECT_EQ(s.refined, session.refined);  // every bit of the hashes
  EXPECT_EQ(s.view.candidate, session.view.candidate);
  EXPECT_FALSE(s.view.ghost);
  EXPECT_EQ(s.view.node, 12);
  EXPECT_EQ(s.view.clip, "keyframes");
  EXPECT_EQ(s.view.time, 2.5);
  EXPECT_EQ(s.view.speed, 0.5f);
  EXPECT_TRUE(s.view.trails);
  EXPECT_TRUE(s.view.camera);
  EXPECT_EQ(s.view.target[2], 0.4);
  EXPECT_EQ(s.view.distance, 3);
  EXPECT_EQ(s.nodes, 31);
  ASSERT_EQ(s.candidates.size(), 1u);
  EXPECT_EQ(s.candidates[0].stateHash, 0xabcdull);
  EXPECT_EQ(s.candidates[0].level3, "infeasible");
  // The plan inside is the plan: `lgp verify SESSION.json` reads it.
  const PlanDocument p = parsePlan(text, "s.json");
  const PlanDocument direct = parsePlan(plan, "plan.json");
  ASSERT_TRUE(p.best && direct.best);
  EXPECT_EQ(p.best->actions, direct.best->actions);
  EXPECT_EQ(p.candidates.size(), direct.candidates.size());
}

TEST_F(SessionDocument, BadFieldsAreNamed) {
  const json good = json::parse(sessionJson(session, plan, "{}"));
  auto with = [&](const json::json_pointer& at, const json& value) {
    json d = good;
    d[at] = value;
    return d;
  };
  EXPECT_NE(error(with("/view/time"_json_pointer, -1)).find("view.time"), std::string::npos);
  EXPECT_NE(error(with("/view/clip"_json_pointer, "physics")).find("view.clip"), std::string::npos);
  EXPECT_NE(error(with("/search/mode"_json_pointer, "greedy")).find("search.mode"),
            std::string::npos);
  EXPECT_NE(error(with("/search/refined/0"_json_pointer, 12)).find("search.refined[0]"),
            std::string::npos);
  EXPECT_NE(error(with("/search/refined/0"_json_pointer, "ABCDEF0123456789"))
                .find("16 lower-case hex digits"),
            std::string::npos);
  EXPECT_NE(error(with("/result/candidates/0/level2"_json_pointer, "fine"))
                .find("result.candidates[0].level2"),
            std::string::npos);
  EXPECT_NE(error(with("/format"_json_pointer, "lgp-plan")).find("lgp-session"), std::string::npos);
  json noView = good;
  noView.erase("view");
  EXPECT_NE(error(noView).find("view"), std::string::npos);
  // Broken JSON: the line.
  try {
    parseSession("{\n  \"format\": \"lgp-session\",\n  oops\n}", "s.json");
    FAIL() << "broken JSON was read";
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), 3) << e.what();
  }
  // A session whose plan is broken names the field inside it.
  json badPlan = good;
  badPlan["plan"]["best"]["objects"][0]["position"] = "here";
  try {
    parsePlan(badPlan.dump(), "s.json");
    FAIL() << "a bad plan inside a session was read";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field().rfind("plan.best.objects[0]", 0), 0u) << e.field();
  }
}

}  // namespace
}  // namespace lgp::io
