// Reading the plan document back (io::parsePlan) and adding the physics verification to it
// (io::withVerification): what planJson writes is read back body for body; bad documents are
// errors naming the file and the field.
#include "lgp/io/plan_reader.hpp"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "lgp/core/error.hpp"
#include "lgp/io/limits.hpp"
#include "lgp/io/plan_json.hpp"
#include "lgp/io/verification_json.hpp"
#include "lgp/physics/simulate.hpp"
#include "lgp/planner/planner.hpp"
#include "lgp/scene/scene.hpp"

namespace lgp::io {
namespace {

using nlohmann::json;

struct Tower3Document : ::testing::Test {
  void SetUp() override {
    scene = scene::loadScene(std::string(LGP_SOURCE_DIR) + "/assets/scenes/tower3.yaml");
    options.seed = 1;
    options.rollouts = 30;
    report = planner::planScene(scene, options);
    text = planJson(scene, PlanRun{"tower3.yaml", options}, report);
  }
  // The error message of parsing `doc` as "plan.json".
  static std::string error(const json& doc) {
    try {
      parsePlan(doc.dump(), "plan.json");
    } catch (const InputError& e) {
      return e.what();
    }
    return "(no error)";
  }
  scene::Scene scene;
  search::Options options;
  search::Report report;
  std::string text;
};

TEST_F(Tower3Document, ReadsBackWhatPlanJsonWrote) {
  const PlanDocument d = parsePlan(text, "plan.json");
  EXPECT_EQ(d.sceneName, "tower3");
  ASSERT_TRUE(d.best.has_value());
  EXPECT_EQ(d.best->actions, report.best()->actionTexts);
  ASSERT_EQ(d.candidates.size(), report.candidates.size());
  const std::vector<planner::Body> want =
      planner::bodiesAt(scene, report.best()->levels.level1.poses);
  ASSERT_EQ(d.best->objects.size(), want.size());
  for (size_t i = 0; i < want.size(); ++i) {
    const planner::Body& a = d.best->objects[i];
    EXPECT_EQ(a.name, want[i].name);
    EXPECT_EQ(a.kind, want[i].kind);
    EXPECT_EQ(a.shape, want[i].shape);
    EXPECT_EQ(a.size, want[i].size);
    EXPECT_DOUBLE_EQ(a.mass, want[i].mass);
    EXPECT_TRUE(a.pose.isApprox(want[i].pose, 1e-12)) << a.name;
  }
  EXPECT_EQ(d.best->objects[0].mass, 0.0);                                           // a table
  EXPECT_NEAR(d.best->objects[2].mass, 600 * 3.14159265 * 0.05 * 0.05 * 0.2, 1e-6);  // cyl1
  // the mass field is written for objects only
  const json doc = json::parse(text);
  EXPECT_FALSE(doc["best"]["objects"][0].contains("mass"));
  EXPECT_TRUE(doc["best"]["objects"][2].contains("mass"));
}

TEST_F(Tower3Document, MissingMassGetsTheKindsDefault) {
  json doc = json::parse(text);
  doc["best"]["objects"][2].erase("mass");
  const PlanDocument d = parsePlan(doc.dump(), "plan.json");
  EXPECT_NEAR(
      d.best->objects[2].mass,
      scene::defaultDensity(scene::ObjectKind::kCylinder) * 3.14159265358979 * 0.05 * 0.05 * 0.2,
      1e-9);
}

TEST_F(Tower3Document, ErrorsNameTheFileAndTheField) {
  json doc = json::parse(text);
  json d = doc;
  d["best"]["objects"][3]["position"] = {1, 2};
  EXPECT_EQ(error(d), "plan.json: 'best.objects[3].position': expected 3 numbers");
  d = doc;
  d["best"]["objects"][1].erase("quaternion");
  EXPECT_EQ(error(d), "plan.json: 'best.objects[1].quaternion': missing; expected 4 numbers");
  d = doc;
  d["best"]["objects"][2]["shape"]["type"] = "sphere";
  EXPECT_EQ(error(d),
            "plan.json: 'best.objects[2].shape.type': expected box or cylinder, got 'sphere'");
  d = doc;
  d["candidates"][1]["objects"][4]["mass"] = -1;
  EXPECT_EQ(error(d), "plan.json: 'candidates[1].objects[4].mass': expected a positive number");
  d = doc;
  d["format"] = "lgp-snapshot";
  EXPECT_NE(error(d).find("'format': expected \"lgp-plan\""), std::string::npos) << error(d);
  d = doc;
  d.erase("best");
  EXPECT_NE(error(d).find("'best': missing"), std::string::npos) << error(d);
  try {
    parsePlan("{\n  \"format\": \"lgp-plan\",\n  \"best\": [1, \n}", "plan.json");
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "plan.json");
    EXPECT_EQ(e.line(), 4);
    EXPECT_NE(std::string(e.what()).find("not valid JSON"), std::string::npos) << e.what();
  }
  EXPECT_THROW(readPlan("/nonexistent/plan.json"), InputError);
}

TEST_F(Tower3Document, ReadsBackTheLevelsOfEveryCandidate) {
  const PlanDocument d = parsePlan(text, "plan.json");
  EXPECT_EQ(d.version, 2);
  ASSERT_EQ(d.candidates.size(), report.candidates.size());
  for (size_t i = 0; i < d.candidates.size(); ++i) {
    const search::LevelResults& got = d.candidates[i].levels;
    const search::LevelResults& want = report.candidates[i].levels;
    EXPECT_EQ(got.level1.status, want.level1.status) << i;
    EXPECT_EQ(got.level1.reason, want.level1.reason) << i;
    EXPECT_DOUBLE_EQ(got.level1.score, want.level1.score) << i;
    EXPECT_DOUBLE_EQ(got.level1.reward, want.level1.reward) << i;
    EXPECT_DOUBLE_EQ(got.level1.cost, want.level1.cost) << i;
    EXPECT_EQ(got.level1.depth, want.level1.depth) << i;
    EXPECT_EQ(got.level1.termination, want.level1.termination) << i;
    EXPECT_EQ(got.level1.solverIterations, want.level1.solverIterations) << i;
    EXPECT_EQ(got.level2.status, search::LevelStatus::kNotRequested) << i;
    EXPECT_EQ(got.level3.status, search::LevelStatus::kNotRequested) << i;
    EXPECT_FALSE(d.candidates[i].trajectory.has_value()) << i;
  }
}

// A synthetic trajectory and level results of every status, written by planJson and read back.
TEST_F(Tower3Document, RoundTripOfNestedLevelsAndATrajectory) {
  search::Report withPath = report;
  search::Candidate& best = withPath.candidates.front();
  best.levels.level2.status = search::LevelStatus::kInfeasible;
  best.levels.level2.reason = "keyframe 3 unreachable";
  best.levels.level2.cost = 1.5;
  best.levels.level2.maxEqViolation = 0.25;
  best.levels.level2.termination = "infeasible";
  best.levels.level2.solverIterations = 12;
  best.levels.level3.status = search::LevelStatus::kPending;
  const int n = static_cast<int>(scene.tables.size() + scene.objects.size());
  Trajectory t;
  t.dt = 0.1;
  for (int k = 0; k < 4; ++k) {
    TrajectorySlice s;
    s.time = 0.1 * k;
    s.robot = VecX::LinSpaced(15, 0.0, 0.01 * k);
    for (int b = 0; b < n; ++b)
      s.bodies.push_back(Pose::fromXYZYaw(Vec3(0.1 * b, 0.01 * k, 0.6), 0.1 * k));
    s.manipulationFrame = Pose::fromXYZYaw(Vec3(0.5, 0, 1.0 - 0.1 * k), 0.2);
    t.slices.push_back(std::move(s));
  }
  t.phases = {{"(pick cyl1)", 0, 1, -1}, {"(place cyl1)", 1, 3, 2}};
  ASSERT_TRUE(t.IsValid(nullptr, n));
  best.trajectory = std::make_shared<const Trajectory>(t);

  const std::string written = planJson(scene, PlanRun{"tower3.yaml", options}, withPath);
  const PlanDocument d = parsePlan(written, "plan.json");
  ASSERT_TRUE(d.best.has_value());
  const search::LevelResults& l = d.best->levels;
  EXPECT_EQ(l.level1.status, search::LevelStatus::kFeasible);
  EXPECT_EQ(l.level2.status, search::LevelStatus::kInfeasible);
  EXPECT_EQ(l.level2.reason, "keyframe 3 unreachable");
  EXPECT_EQ(l.level2.cost, 1.5);
  EXPECT_EQ(l.level2.maxEqViolation, 0.25);
  EXPECT_EQ(l.level2.termination, "infeasible");
  EXPECT_EQ(l.level2.solverIterations, 12);
  EXPECT_EQ(l.level3.status, search::LevelStatus::kPending);
  ASSERT_TRUE(d.best->trajectory.has_value());
  const Trajectory& r = *d.best->trajectory;
  EXPECT_EQ(r.dt, 0.1);
  ASSERT_EQ(r.numSlices(), 4);
  ASSERT_EQ(r.phases.size(), 2u);
  EXPECT_EQ(r.phases[1].action, "(place cyl1)");
  EXPECT_EQ(r.phases[1].firstSlice, 1);
  EXPECT_EQ(r.phases[1].lastSlice, 3);
  EXPECT_EQ(r.phases[1].heldBody, 2);
  EXPECT_EQ(r.phases[0].heldBody, -1);
  for (int k = 0; k < 4; ++k) {
    const TrajectorySlice& a = r.slices[static_cast<size_t>(k)];
    const TrajectorySlice& b = t.slices[static_cast<size_t>(k)];
    EXPECT_EQ(a.time, b.time);
    EXPECT_EQ(a.robot, b.robot);  // 17 significant digits: exact
    ASSERT_EQ(a.bodies.size(), b.bodies.size());
    for (size_t i = 0; i < a.bodies.size(); ++i)
      EXPECT_TRUE(a.bodies[i].isApprox(b.bodies[i], 1e-15)) << k << " " << i;
    EXPECT_TRUE(a.manipulationFrame.isApprox(b.manipulationFrame, 1e-15)) << k;
  }
  // The other candidates carry none, and the document says where it is.
  EXPECT_FALSE(d.candidates[1].trajectory.has_value());
  const json doc = json::parse(written);
  EXPECT_EQ(doc["best"]["trajectory"]["slices"][2]["bodies"].size(), static_cast<size_t>(n));
  EXPECT_EQ(doc["best"]["trajectory"]["slices"][2]["bodies"][0].size(), 7u);
  EXPECT_EQ(doc["best"]["levels"]["3"], json({{"status", "pending"}}));

  // An inconsistent trajectory or level is an error naming the field.
  json bad = doc;
  bad["best"]["trajectory"]["slices"][2]["time"] = 0.05;
  EXPECT_EQ(error(bad),
            "plan.json: 'best.trajectory': slice 2: time 0.050000 does not come after the "
            "previous 0.100000");
  bad = doc;
  bad["best"]["trajectory"]["slices"][1]["bodies"].erase(0);
  EXPECT_EQ(error(bad), "plan.json: 'best.trajectory': slice 1: 4 body poses, expected 5");
  bad = doc;
  bad["best"]["trajectory"]["phases"][1]["held_body"] = 9;
  EXPECT_EQ(error(bad),
            "plan.json: 'best.trajectory': phase 1: held body 9 is not -1 or a body index");
  bad = doc;
  bad["best"]["levels"]["2"]["status"] = "maybe";
  EXPECT_EQ(error(bad),
            "plan.json: 'best.levels.2.status': expected not requested, pending, running, "
            "feasible, infeasible or failed, got 'maybe'");
  bad = doc;
  bad["version"] = 3;
  EXPECT_NE(error(bad).find("'version': expected 1 or 2"), std::string::npos) << error(bad);
}

// Version 1 (flat level-1 fields, written before the levels were nested) is still read.
// The reader's limits (io/limits.hpp), at the limit and one past it: objects per candidate,
// candidates, nesting. Beyond them the document is refused before any walk of its tree.
TEST_F(Tower3Document, LimitsHoldAtTheLimitAndRefuseOnePast) {
  json doc = json::parse(text);
  doc.erase("candidates");
  json best = doc["best"];
  best.erase("trajectory");  // its slices hold a pose per object
  const json object = best["objects"][2];
  auto withObjects = [&](std::size_t n) {
    json d = doc;
    d["best"] = best;
    d["best"]["objects"] = json::array();
    for (std::size_t i = 0; i < n; ++i) {
      json o = object;
      std::string name = "o";
      name += std::to_string(i);
      o["name"] = name;
      d["best"]["objects"].push_back(o);
    }
    return d;
  };
  EXPECT_EQ(error(withObjects(kMaxPlanBodies)), "(no error)");
  EXPECT_NE(error(withObjects(kMaxPlanBodies + 1))
                .find("'best.objects': 2065 objects; the limit is 2064"),
            std::string::npos);
  auto withCandidates = [&](std::size_t n) {
    json d = doc;
    d["best"] = best;
    d["candidates"] = json::array();
    for (std::size_t i = 0; i < n; ++i) d["candidates"].push_back(best);
    return d;
  };
  EXPECT_EQ(error(withCandidates(kMaxPlanCandidates)), "(no error)");
  EXPECT_NE(error(withCandidates(kMaxPlanCandidates + 1))
                .find("'candidates': 1001 candidates; the limit is 1000"),
            std::string::npos);
  // Nesting: the document is one deep, "extra" adds n - 1 more.
  auto nested = [&](int n) {
    std::string t = doc.dump();
    t.pop_back();
    t += ", \"extra\": " + std::string(static_cast<size_t>(n - 1), '[') +
         std::string(static_cast<size_t>(n - 1), ']') + "}";
    try {
      parsePlan(t, "plan.json");
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("(no error)");
  };
  EXPECT_EQ(nested(kMaxPlanNesting), "(no error)");
  EXPECT_NE(nested(kMaxPlanNesting + 1).find("nested more than 32 deep"), std::string::npos);
  // A duplicate key and a number beyond a double: the field, and the line and column.
  std::string dup = doc.dump();
  dup.pop_back();
  dup += ", \"scene_name\": \"x\"}";
  EXPECT_THROW(parsePlan(dup, "plan.json"), InputError);
  std::string huge = text;
  huge.replace(huge.find("\"version\": 2"), 12, "\"version\": 1e999");
  try {
    parsePlan(huge, "plan.json");
    ADD_FAILURE() << "1e999 read";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("'version': a number beyond the range of a double"),
              std::string::npos)
        << e.what();
    EXPECT_EQ(e.line(), 3) << e.what();
  }
}

TEST_F(Tower3Document, ReadsVersionOne) {
  json v1 = json::parse(text);
  ASSERT_GE(v1["candidates"].size(), 3u);
  v1["version"] = 1;
  for (json* c : {&v1["best"], &v1["candidates"][0], &v1["candidates"][1]}) {
    const json l1 = (*c)["levels"]["1"];
    c->erase("levels");
    for (const char* k : {"reward", "cost", "score", "depth", "height", "max_eq_violation",
                          "max_ineq_violation", "solver"})
      (*c)[k] = l1[k];
    (*c)["feasible"] = l1["status"] == "feasible";
  }
  v1["candidates"][1]["feasible"] = false;
  const PlanDocument d = parsePlan(v1.dump(), "plan.json");
  EXPECT_EQ(d.version, 1);
  ASSERT_TRUE(d.best.has_value());
  EXPECT_EQ(d.best->actions, report.best()->actionTexts);
  EXPECT_EQ(d.best->levels.level1.status, search::LevelStatus::kFeasible);
  EXPECT_DOUBLE_EQ(d.best->levels.level1.score, report.best()->levels.level1.score);
  EXPECT_EQ(d.best->levels.level1.depth, report.best()->levels.level1.depth);
  EXPECT_EQ(d.best->levels.level1.termination, "converged");
  EXPECT_EQ(d.best->levels.level2.status, search::LevelStatus::kNotRequested);
  EXPECT_EQ(d.candidates[1].levels.level1.status, search::LevelStatus::kInfeasible);
  // a hand-written version-1 document with objects alone has no level results
  EXPECT_EQ(d.candidates[2].levels.level1.status, search::LevelStatus::kNotRequested);
  EXPECT_EQ(d.best->objects.size(), 5u);
}

TEST_F(Tower3Document, VerificationIsAddedAtTheEnd) {
  const PlanDocument d = parsePlan(text, "plan.json");
  const physics::Options o;
  const physics::Report r = physics::simulate(physics::bodiesFromViews(d.best->objects), o);
  const std::string written = withVerification(text, r, o, 0);
  const nlohmann::ordered_json ordered = nlohmann::ordered_json::parse(written);
  EXPECT_EQ(std::prev(ordered.end()).key(), "verification");  // the last field
  const json doc = json::parse(written);
  const json& v = doc["verification"];
  EXPECT_EQ(v["stands"], r.stands());
  EXPECT_EQ(v["candidate"], 0);
  EXPECT_DOUBLE_EQ(v["seconds_simulated"].get<double>(), 3.0);
  EXPECT_DOUBLE_EQ(v["thresholds"]["displacement"].get<double>(), 0.02);
  EXPECT_DOUBLE_EQ(v["thresholds"]["tilt_degrees"].get<double>(), 10.0);
  EXPECT_DOUBLE_EQ(v["friction"].get<double>(), 0.5);
  ASSERT_EQ(v["objects"].size(), scene.objects.size());  // free bodies only
  EXPECT_EQ(v["objects"][0]["name"], scene.objects[0].name);
  EXPECT_EQ(v["worst"], r.bodies[static_cast<size_t>(r.worstBody)].name);
  for (const char* k : {"displacement", "tilt_degrees", "moved"})
    EXPECT_TRUE(v["objects"][0].contains(k)) << k;
  // everything else is unchanged
  json before = json::parse(text), after = doc;
  after.erase("verification");
  EXPECT_EQ(before, after);
}

}  // namespace
}  // namespace lgp::io
