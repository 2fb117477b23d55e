// The limits of the scene reader (lgp/scene/limits.hpp) and of meshes (geom/shape.hpp), and
// what the errors say: the file, the position, the limit.
#include "lgp/scene/limits.hpp"

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "lgp/geom/shape.hpp"
#include "lgp/scene/scene.hpp"
#include "scene_test_util.hpp"

namespace lgp::scene {
namespace {

using test::expectInputError;
using test::fixture;

std::string repeat(const std::string& s, size_t n) {
  std::string out;
  out.reserve(s.size() * n);
  for (size_t i = 0; i < n; ++i) out += s;
  return out;
}

// The valid fixture's text, parsed as a file beside it (relative paths resolve).
std::string validText() { return readFile(fixture("valid")); }
std::string besideFixtures(const std::string& name) {
  return test::sourcePath("tests/data/scenes/" + name);
}

TEST(SceneReaderLimits, TwoHundredThousandNestedListsNameTheLimit) {
  // Was "malformed YAML: bad file" (yaml-cpp's own depth guard).
  const std::string text = repeat("[", 200000) + repeat("]", 200000);
  const InputError e = expectInputError([&] { parseScene(text, "deep.yaml"); });
  EXPECT_EQ(std::string(e.what()).substr(0, 10), "deep.yaml:");
  EXPECT_CONTAINS(e.message(),
                  "the YAML is nested more than 32 maps or lists deep here (the nesting limit of "
                  "the scene reader)");
}

TEST(SceneReaderLimits, NestingBeyondTheLimitButWithinYamlCppsIsCaughtWhereItIs) {
  // 40 levels: yaml-cpp reads them; the scene reader's own check names the innermost too deep.
  const std::string text = "name: x\nplanner: " + repeat("[", 40) + repeat("]", 40) + "\n";
  const InputError e = expectInputError([&] { parseScene(text, "deep.yaml"); });
  EXPECT_EQ(e.line(), 2);
  EXPECT_EQ(e.column(), 10 + kMaxYamlNesting - 1);
  EXPECT_CONTAINS(e.message(), "nested more than 32 maps or lists deep");
}

TEST(SceneReaderLimits, AliasBombIsBoundedByTheValueCount) {
  std::string text = "a: &a [x, x, x, x, x, x, x, x, x, x]\n";
  for (char c = 'b'; c <= 'h'; ++c) {
    const std::string prev(1, static_cast<char>(c - 1));
    text += std::string(1, c) + ": &" + c + " [*" + prev + ", *" + prev + ", *" + prev + ", *" +
            prev + ", *" + prev + ", *" + prev + ", *" + prev + ", *" + prev + ", *" + prev +
            ", *" + prev + "]\n";
  }
  const InputError e = expectInputError([&] { parseScene(text, "bomb.yaml"); });
  EXPECT_CONTAINS(e.message(), "the YAML has more than 1000000 values (aliases expanded");
}

TEST(SceneReaderLimits, BinaryAndOversizedText) {
  const std::string binary("name: x\n\x00\x01\x02", 11);
  EXPECT_EQ(std::string(expectInputError([&] { parseScene(binary, "b.yaml"); }).what()),
            "b.yaml: is not a text file (byte 0x00 at offset 8)");
  const std::string big(kMaxSceneBytes + 1, '#');
  EXPECT_EQ(std::string(expectInputError([&] { parseScene(big, "big.yaml"); }).what()),
            "big.yaml: the file is 16777217 bytes; the limit is 16777216 bytes (16 MB)");
}

TEST(SceneReaderLimits, NameLength) {
  const std::string text =
      test::replaceLine(validText(), 15, "  - name: c" + std::string(kMaxNameLength, 'y'));
  const InputError e =
      expectInputError([&] { parseScene(text, besideFixtures("long_name.yaml")); });
  EXPECT_EQ(e.line(), 15);
  EXPECT_EQ(e.column(), 11);
  EXPECT_EQ(e.field(), "objects[0].name");
  EXPECT_EQ(e.message(), "the name is 129 characters long; the limit is 128");
}

TEST(SceneReaderLimits, TooManyObjectsNamesTheFirstOneBeyondTheLimit) {
  // Was "too many objects (at most 8192)" with no file or position, from the logic problem.
  std::string text = validText();
  text = text.substr(0, text.find("objects:")) + "objects:\n";
  for (int i = 0; i <= kMaxObjects; ++i)
    text += "  - {name: c" + std::to_string(i) +
            ", kind: cylinder, radius: 0.01, height: 0.1, position: [0, 0, 0.65], on: table}\n";
  const InputError e = expectInputError([&] { parseScene(text, besideFixtures("many.yaml")); });
  EXPECT_EQ(e.field(), "objects[2000]");
  EXPECT_EQ(e.line(), 15 + kMaxObjects);
  EXPECT_EQ(e.column(), 5);
  EXPECT_EQ(e.message(), "too many objects: 2001; the limit is 2000");
}

TEST(SceneReaderLimits, DomainOrSceneThatIsADirectoryOrAFifo) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::path(testing::TempDir()) / "scene_limits";
  fs::remove_all(dir);
  fs::create_directories(dir / "domains" / "tower.pddl");  // a directory where the domain is
  fs::create_directories(dir / "scenes");
  const std::string scene = (dir / "scenes" / "s.yaml").string();
  std::ofstream(scene) << validText();
  InputError e = expectInputError([&] { loadScene(scene); });
  EXPECT_EQ(e.line(), 3);
  EXPECT_EQ(e.field(), "domain");
  EXPECT_EQ(e.message(),
            "the domain file '" + (dir / "domains" / "tower.pddl").string() + "' is a directory");
  fs::remove(dir / "domains" / "tower.pddl");
  ASSERT_EQ(::mkfifo((dir / "domains" / "tower.pddl").c_str(), 0600), 0);
  // Not opened: that would block until a writer comes.
  e = expectInputError([&] { loadScene(scene); });
  EXPECT_CONTAINS(e.message(), "is a FIFO (named pipe), not a regular file");
  e = expectInputError([&] { loadScene((dir / "domains" / "tower.pddl").string()); });
  EXPECT_EQ(e.message(), "the scene file is a FIFO (named pipe), not a regular file");
  e = expectInputError([&] { loadScene((dir / "scenes").string()); });
  EXPECT_EQ(e.message(), "the scene file is a directory");
  fs::remove_all(dir);
}

TEST(SceneReaderLimits, RawBytesOfAValueAreEscaped) {
  const std::string text = test::replaceLine(validText(), 5, "  type: \"to\\x7fwer\"");
  const InputError e = expectInputError([&] { parseScene(text, besideFixtures("escaped.yaml")); });
  EXPECT_CONTAINS(e.message(), "unknown objective type 'to\\x7fwer'");
}

TEST(MeshLimits, NonFiniteVertexAndSpecialFiles) {
  const std::string obj = "v 0 0 0\nv 1 0 0\nv 0 1e999 0\nf 1 2 3\n";
  const InputError e = expectInputError([&] { geom::loadMeshFromMemory(obj, "obj", "m.obj"); });
  EXPECT_EQ(std::string(e.what()), "m.obj: 'mesh': a vertex is not a finite number");
  const std::string dir = testing::TempDir() + "/mesh_limits_dir.obj";
  std::filesystem::create_directories(dir);
  EXPECT_EQ(expectInputError([&] { geom::loadMesh(dir); }).message(),
            "the mesh file is a directory");
  // The in-memory path reads what the file path reads.
  const std::string tetra = readFile(test::sourcePath("tests/data/meshes/tetra.obj"));
  EXPECT_EQ(geom::loadMeshFromMemory(tetra, "obj", "t.obj")->triangles,
            geom::loadMesh(test::sourcePath("tests/data/meshes/tetra.obj"))->triangles);
}

}  // namespace
}  // namespace lgp::scene
