#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "lgp/core/error.hpp"
#include "lgp/geom/shape.hpp"

namespace lgp::geom {
namespace {

TEST(Shape, ExtentsAndSupportAreas) {
  const Shape board = Shape::box(0.4, 0.6, 0.02);
  EXPECT_TRUE(board.halfExtents().isApprox(Vec3(0.2, 0.3, 0.01)));
  EXPECT_DOUBLE_EQ(board.topHeight(), 0.01);
  EXPECT_TRUE(board.supportHalfExtents().isApprox(Vec2(0.2, 0.3)));
  const Shape cyl = Shape::cylinder(0.05, 0.2);
  EXPECT_TRUE(cyl.halfExtents().isApprox(Vec3(0.05, 0.05, 0.1)));
  EXPECT_NEAR(cyl.supportHalfExtents().x(), 0.05 / std::sqrt(2.0), 1e-15);
  EXPECT_NEAR(cyl.volume(), M_PI * 0.0025 * 0.2, 1e-15);
  const Shape cap = Shape::capsule(0.1, 0.5);
  EXPECT_DOUBLE_EQ(cap.topHeight(), 0.35);
  EXPECT_TRUE(Shape::sphere(0.2).supportHalfExtents().isZero());
  EXPECT_STREQ(shapeTypeName(ShapeType::kCapsule), "capsule");
}

class MeshFile : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() / "lgp_geom_test";
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::string write(const std::string& name, const std::string& text) {
    const auto p = dir_ / name;
    std::ofstream(p) << text;
    return p.string();
  }
  std::filesystem::path dir_;
};

TEST_F(MeshFile, LoadsAnObjQuadAsTwoTrianglesWithScale) {
  const std::string path = write("quad.obj",
                                 "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0.5\n"
                                 "f 1 2 3 4\n");
  const auto mesh = loadMesh(path, 2.0);
  EXPECT_EQ(mesh->triangles.size(), 2u);
  EXPECT_EQ(mesh->vertices.size(), 4u);
  EXPECT_TRUE(mesh->upper().isApprox(Vec3(2, 2, 1)));
  EXPECT_TRUE(mesh->lower().isApprox(Vec3(0, 0, 0)));
  const Shape s = Shape::fromMesh(mesh);
  EXPECT_DOUBLE_EQ(s.topHeight(), 1.0);
  EXPECT_EQ(mesh->source, path);
}

TEST_F(MeshFile, MissingAndGarbageFilesAreInputErrorsNamingTheFile) {
  const std::string missing = (dir_ / "nope.stl").string();
  try {
    loadMesh(missing);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), missing);
    EXPECT_EQ(e.field(), "mesh");
    EXPECT_NE(std::string(e.what()).find("does not exist"), std::string::npos);
  }
  const std::string garbage = write("garbage.obj", "this is not a mesh\n\x01\x02");
  EXPECT_THROW(loadMesh(garbage), InputError);
  const std::string noTriangles = write("points.obj", "v 0 0 0\nv 1 0 0\n");
  EXPECT_THROW(loadMesh(noTriangles), InputError);
}

}  // namespace
}  // namespace lgp::geom
