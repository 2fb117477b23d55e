// Bad scenes: each fixture under tests/data/scenes/ has one mistake, and the error names the
// file, the 1-based line and column, the field path and what was expected, as the user sees it.
#include <gtest/gtest.h>

#include <filesystem>
#include <set>

#include "lgp/core/rng.hpp"
#include "lgp/scene/overlap.hpp"
#include "lgp/scene/scene.hpp"
#include "scene_test_util.hpp"

namespace lgp::scene {
namespace {

using test::expectInputError;
using test::fixture;

struct BadCase {
  const char* file;  // tests/data/scenes/<file>.yaml
  int line, column;
  const char* field;
  const char* message;  // a part of the message
};

void PrintTo(const BadCase& c, std::ostream* os) { *os << c.file; }

class BadScene : public ::testing::TestWithParam<BadCase> {};

TEST_P(BadScene, NamesFileLineFieldAndWhatWasExpected) {
  const BadCase& c = GetParam();
  const std::string path = fixture(c.file);
  const InputError e = expectInputError([&] { loadScene(path); });
  EXPECT_EQ(e.file(), path);
  EXPECT_EQ(e.line(), c.line);
  EXPECT_EQ(e.column(), c.column);
  EXPECT_EQ(e.field(), c.field);
  EXPECT_CONTAINS(e.message(), c.message);
  // The line the user reads: "file:line:col: 'field': message".
  std::string where = path + ":" + std::to_string(c.line) + ":" + std::to_string(c.column) + ": ";
  if (*c.field) where.append("'").append(c.field).append("': ");
  EXPECT_EQ(std::string(e.what()).substr(0, where.size()), where);
}

const BadCase kCases[] = {
    {"malformed_yaml", 20, 7, "", "malformed YAML: end of sequence flow not found"},
    {"empty", 1, 1, "", "the scene is empty"},
    {"unknown_kind", 16, 11, "objects[0].kind",
     "unknown object kind 'cylindre' (did you mean 'cylinder'?); expected block, cylinder, board "
     "or cup"},
    {"misspelled_field", 17, 5, "objects[0].raduis",
     "unknown field 'raduis' (did you mean 'radius'?); known fields here: name, kind, size"},
    {"duplicate_key", 18, 5, "objects[0].radius",
     "duplicate field 'radius' (first given at line 17)"},
    {"missing_field", 15, 5, "objects[0].height", "missing required field 'height'"},
    {"kind_field", 23, 13, "objects[1].radius",
     "'radius' does not apply here: a board has 'size: [sx, sy, sz]'"},
    {"zero_size", 23, 17, "objects[1].size[1]",
     "sizes must be positive numbers of metres, got [0.3, 0, 0.02]"},
    {"negative_radius", 17, 13, "objects[0].radius",
     "radius must be a positive number of metres, got -0.05"},
    {"string_number", 18, 13, "objects[0].height", "expected a number, got 'tall'"},
    {"quoted_number", 17, 13, "objects[0].radius",
     "expected a number, got the quoted string \"0.05\" (remove the quotes)"},
    {"wrong_length", 24, 15, "objects[1].position",
     "expected a list of 3 numbers [x, y, z] in metres, got 2 numbers"},
    {"scalar_for_list", 8, 11, "tables[0].size",
     "expected a list of 3 numbers [sx, sy, sz] in metres, got '1.0'"},
    {"duplicate_name", 26, 11, "objects[2].name",
     "duplicate name 'cyl1': objects[0].name at line 15 has it already"},
    {"missing_on_target", 20, 9, "objects[0].on",
     "no table or object named 'tabel' (did you mean 'table'?)"},
    {"missing_robot_parent", 44, 15, "robot.links[1].parent",
     "no link named 'bse' (a parent is 'world' or an earlier link; did you mean 'base'?)"},
    {"on_cycle", 25, 9, "objects[1].on",
     "the 'on' relation has a cycle (board1 -> block1 -> board1)"},
    {"missing_mesh", 52, 17, "robot.links[1].shapes[1].mesh",
     "cannot load the mesh '"},  // the path is checked below
    {"garbage_mesh", 52, 17, "robot.links[1].shapes[1].mesh", "mesh has no triangles"},
    {"missing_domain", 3, 9, "domain", "does not exist (relative paths start at the scene file"},
    {"bad_objective", 5, 9, "objective.type",
     "unknown objective type 'towr' (did you mean 'tower'?); expected tower or cup_height"},
    {"no_build_site", 7, 3, "tables",
     "no table is the build site: mark the table the tower is built on with 'build_site: true'"},
    {"two_build_sites", 14, 17, "tables[1].build_site",
     "a second build site: 'table' (tables[0] at line 7) is already the build site"},
    {"floating_object", 19, 27, "objects[0].position[2]",
     "'cyl1' rests on 'table', whose top face is at z = 0.6, so its centre must be at z = 0.7 "
     "(half its height above; within 1 mm), got z = 0.75"},
    {"off_table", 19, 15, "objects[0].position",
     "the centre of 'cyl1' is not over the top face of 'table': it is at (-0.6, 0.2) from the "
     "centre of 'table', whose top face is +-0.5 along its x axis and +-0.4 along its y axis"},
    {"overlap", 24, 15, "objects[1].position",
     "'board1' overlaps 'cyl1' (objects[0] at line 15) on 'table'"},
    {"interpenetrating", 31, 15, "objects[2].position",
     "'block1' overlaps 'board1' (objects[1].position at line 26) by 70 mm: bodies must not "
     "interpenetrate (more than 1 mm) in the start scene"},
    {"robot_start_overlap", 50, 7, "robot.links[1]",
     "link 'arm' overlaps 'lamp' (obstacles[0] at line 34) by 30 mm in the robot's start posture "
     "(q = 0, where levels 2 and 3 begin)"},
    {"robot_start_limits", 40, 23, "robot.links[0].limits.upper[2]",
     "the limits [-0.8, -0.1] of coordinate 2 exclude its start value 0 (the robot starts at q = "
     "0"},
    {"tilted", 20, 11, "objects[0].quat",
     "objects stand upright: only a rotation about the vertical"},
    {"bad_joint", 45, 14, "robot.links[1].joint",
     "unknown joint type 'hinj' (did you mean 'hinge'?)"},
    {"bad_limits", 39, 16, "robot.links[0].limits.upper",
     "expected a list of 3 numbers (one per coordinate of the trans3 joint), got 2 numbers"},
    {"bad_rate_limits", 40, 23, "robot.links[0].limits.velocity[1]",
     "a velocity limit must be a number in (0, 1e6], got 0"},
    {"bad_planner", 55, 13, "planner.rollouts", "expected a positive integer, got '0'"},
    {"bad_density", 18, 14, "objects[0].density", "the density must be a positive number (kg/m^3)"},
    {"bad_formulation", 6, 16, "objective.formulation",
     "unknown formulation 'papr' (did you mean 'paper'?); expected stable or paper"},
    {"reserved_name", 26, 11, "objects[2].name",
     "the name 'lvl2' is reserved: lvl0, lvl1, ... are the depth levels of the tower domain"},
    // Was "missing required field 'domain'" at 1:1 (issue 14, item 6).
    {"unclosed_quote", 2, 7, "", "this quoted string is never closed (a quote is missing)"},
    {"unclosed_single_quote", 2, 7, "",
     "this quoted string is probably not closed where it should be: it runs on over line 3, "
     "which looks like a new field"},
};

INSTANTIATE_TEST_SUITE_P(Fixtures, BadScene, ::testing::ValuesIn(kCases),
                         [](const ::testing::TestParamInfo<BadCase>& i) { return i.param.file; });

TEST(BadScene, EveryFixtureIsCovered) {
  std::set<std::string> covered{"valid"};
  for (const BadCase& c : kCases) covered.insert(c.file);
  for (const auto& entry :
       std::filesystem::directory_iterator(test::sourcePath("tests/data/scenes")))
    if (entry.path().extension() == ".yaml") {
      EXPECT_TRUE(covered.count(entry.path().stem().string())) << entry.path() << " is untested";
    }
}

// Links are checked against each other as levels 2 and 3 count them: a link and its parent
// touch at the joint (valid.yaml's arm sphere sits on the carriage's bottom face, half inside
// it), any other pair must be clear.
TEST(RobotStart, ALinkMayTouchItsParentNotASibling) {
  Scene s = loadScene(fixture("valid"));
  ASSERT_EQ(s.robot.size(), 2u);
  EXPECT_FALSE(robotOverlapAtStart(s));
  RobotLink sibling = s.robot[1];  // a second arm on the carriage, through the first
  sibling.name = "arm2";
  sibling.shapes.resize(1);  // the sphere
  sibling.origin.pos.x() += 0.06;
  s.robot.push_back(sibling);
  const std::optional<RobotOverlap> o = robotOverlapAtStart(s);
  ASSERT_TRUE(o);
  EXPECT_EQ(o->link, 2);
  EXPECT_EQ(o->other, "arm");
  EXPECT_EQ(o->otherLink, 1);
  EXPECT_NEAR(o->depth, 0.04, 1e-6);  // two 0.05 m spheres 0.06 m apart
  const InputError e = expectInputError([&] { validateScene(s); });
  EXPECT_CONTAINS(e.message(), "link 'arm2' overlaps 'arm' (robot.links[1]");
  EXPECT_EQ(e.field(), "robot.links[2]");
}

TEST(BadScene, MissingMeshNamesTheResolvedFile) {
  const InputError e = expectInputError([] { loadScene(fixture("missing_mesh")); });
  EXPECT_CONTAINS(e.message(), test::sourcePath("tests/data/meshes/missing.obj"));
  EXPECT_CONTAINS(e.message(), "does not exist");
}

TEST(BadScene, MissingSceneFile) {
  const std::string path = fixture("no_such_scene");
  const InputError e = expectInputError([&] { loadScene(path); });
  EXPECT_EQ(e.file(), path);
  EXPECT_CONTAINS(e.message(), "does not exist");
}

// Each variant of a valid scene (truncated, garbled, lines dropped or repeated) either loads or
// throws InputError: nothing else escapes and nothing crashes.
TEST(Fuzz, DamagedScenesLoadOrThrowInputError) {
  std::vector<std::pair<std::string, std::string>> variants;  // (text, path)
  for (const std::string& source : {fixture("valid"), test::shippedScene("tower12")}) {
    const std::string text = readFile(source);
    // Parsed as a file beside the source, so that its relative paths resolve.
    const std::string path = (std::filesystem::path(source).parent_path() / "fuzz.yaml").string();
    auto add = [&](const std::string& v) { variants.emplace_back(v, path); };
    for (size_t n = 0; n < text.size(); n += 7) add(text.substr(0, n));
    std::vector<std::string> lines;
    std::istringstream in(text);
    for (std::string l; std::getline(in, l);) lines.push_back(l);
    for (size_t drop = 0; drop < lines.size(); ++drop) {
      std::string without, doubled;
      for (size_t i = 0; i < lines.size(); ++i) {
        if (i != drop) without += lines[i] + "\n";
        doubled += lines[i] + "\n" + (i == drop ? lines[i] + "\n" : "");
      }
      add(without);
      add(doubled);
    }
    Rng rng(2015);
    const std::string alphabet = "[]{}:,-#&*!|>'\"%@` \n\t0123456789.eE+xyz~";
    for (int k = 0; k < 400; ++k) {
      std::string g = text;
      const int edits = 1 + rng.integer(3);
      for (int e = 0; e < edits; ++e) {
        const size_t at = static_cast<size_t>(rng.integer(static_cast<int>(g.size())));
        switch (rng.integer(3)) {
          case 0:
            g[at] = alphabet[rng.integer(static_cast<int>(alphabet.size()))];
            break;
          case 1:
            g.erase(at, 1 + rng.integer(5));
            break;
          default:
            g.insert(at, 1, alphabet[rng.integer(static_cast<int>(alphabet.size()))]);
        }
      }
      add(g);
    }
  }
  int loaded = 0, rejected = 0;
  for (const auto& [v, path] : variants) {
    try {
      parseScene(v, path);
      ++loaded;
    } catch (const InputError& e) {
      ++rejected;
      EXPECT_FALSE(e.message().empty());
    } catch (const std::exception& e) {
      ADD_FAILURE() << "not an InputError: " << e.what() << "\n--- input ---\n" << v;
    }
  }
  EXPECT_GT(loaded, 10);
  EXPECT_GT(rejected, 500);
}

}  // namespace
}  // namespace lgp::scene
