// Reading the plan document back (io::parsePlan) and adding the physics verification to it
// (io::withVerification): what planJson writes is read back body for body; bad documents are
// errors naming the file and the field.
#include "lgp/io/plan_reader.hpp"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "lgp/core/error.hpp"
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
    report = search::planScene(scene, options);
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
  const std::vector<planner::Body> want = planner::bodiesAt(scene, report.best()->evaluation.poses);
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
      scene::defaultDensity(scene::ObjectKind::Cylinder) * 3.14159265358979 * 0.05 * 0.05 * 0.2,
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
