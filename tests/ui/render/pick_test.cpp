// CPU picking against every primitive: hit distances, misses just outside, nearest of several.
#include "lgp/render/pick.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace lgp::render {
namespace {

DrawItem item(Primitive p, Eigen::Vector3f size, Eigen::Vector3f position, int id = 1) {
  DrawItem it;
  it.primitive = p;
  it.size = size;
  it.position = position;
  it.id = id;
  return it;
}

// Along -x from x = 5 at height z (and y).
Ray alongX(float y, float z) { return Ray{{5.f, y, z}, {-1.f, 0.f, 0.f}}; }
// Straight down from z = 5.
Ray down(float x, float y) { return Ray{{x, y, 5.f}, {0.f, 0.f, -1.f}}; }

TEST(Pick, Box) {
  const DrawItem box = item(Primitive::kBox, {0.4f, 0.2f, 0.6f}, {1.f, 0.f, 0.3f});
  EXPECT_NEAR(*intersect(box, alongX(0.f, 0.3f)), 5.f - 1.2f, 1e-5f);
  EXPECT_NEAR(*intersect(box, down(1.f, 0.f)), 5.f - 0.6f, 1e-5f);
  EXPECT_FALSE(intersect(box, alongX(0.11f, 0.3f)));  // half width in y is 0.1
  EXPECT_TRUE(intersect(box, alongX(0.09f, 0.3f)));
  EXPECT_FALSE(intersect(box, Ray{{5.f, 0.f, 0.3f}, {1.f, 0.f, 0.f}}));  // pointing away
}

TEST(Pick, RotatedBox) {
  DrawItem box = item(Primitive::kBox, {0.4f, 0.2f, 0.6f}, {0.f, 0.f, 0.f});
  box.rotation = Eigen::AngleAxisf(static_cast<float>(M_PI / 2), Eigen::Vector3f::UnitZ());
  // After a quarter turn about z the 0.2 extent lies along x.
  EXPECT_NEAR(*intersect(box, alongX(0.f, 0.f)), 5.f - 0.1f, 1e-5f);
  EXPECT_TRUE(intersect(box, alongX(0.19f, 0.f)));
  EXPECT_FALSE(intersect(box, alongX(0.21f, 0.f)));
}

TEST(Pick, Sphere) {
  const DrawItem s = item(Primitive::kSphere, {0.25f, 0, 0}, {0.f, 0.f, 1.f});
  EXPECT_NEAR(*intersect(s, alongX(0.f, 1.f)), 4.75f, 1e-5f);
  EXPECT_FALSE(intersect(s, alongX(0.26f, 1.f)));
  // From inside, the exit point counts.
  EXPECT_NEAR(*intersect(s, Ray{{0.f, 0.f, 1.f}, {1.f, 0.f, 0.f}}), 0.25f, 1e-5f);
}

TEST(Pick, CylinderSideAndCaps) {
  const DrawItem c = item(Primitive::kCylinder, {0.1f, 0.5f, 0}, {0.f, 0.f, 0.25f});
  EXPECT_NEAR(*intersect(c, alongX(0.f, 0.25f)), 4.9f, 1e-5f);  // side
  EXPECT_NEAR(*intersect(c, down(0.05f, 0.f)), 4.5f, 1e-5f);    // top cap at z = 0.5
  EXPECT_FALSE(intersect(c, alongX(0.f, 0.51f)));               // above the top
  EXPECT_FALSE(intersect(c, down(0.11f, 0.f)));                 // outside the radius
  // Lying on its side (axis along x): the cap faces the ray.
  DrawItem lying = c;
  lying.rotation = Eigen::AngleAxisf(static_cast<float>(M_PI / 2), Eigen::Vector3f::UnitY());
  EXPECT_NEAR(*intersect(lying, alongX(0.f, 0.25f)), 4.75f, 1e-5f);
}

TEST(Pick, CapsuleBodyAndCaps) {
  const DrawItem c = item(Primitive::kCapsule, {0.1f, 0.4f, 0}, {0.f, 0.f, 0.5f});
  EXPECT_NEAR(*intersect(c, alongX(0.f, 0.5f)), 4.9f, 1e-5f);     // body
  EXPECT_NEAR(*intersect(c, down(0.f, 0.f)), 5.f - 0.8f, 1e-5f);  // top of the upper cap
  // Beside the body's end but inside the cap's sphere: a rounded end, not a flat one.
  EXPECT_NEAR(*intersect(c, down(0.06f, 0.f)), 5.f - (0.7f + std::sqrt(0.01f - 0.0036f)), 1e-5f);
  EXPECT_FALSE(intersect(c, down(0.11f, 0.f)));
  EXPECT_FALSE(intersect(c, alongX(0.f, 0.81f)));
}

TEST(Pick, MeshTrianglesAndBoundingBoxFallback) {
  // A single upward triangle in the plane z = 0.2 covering x, y in [0, 1] below the diagonal.
  MeshData tri;
  tri.vertices = {{0, 0, 0.2f}, {1, 0, 0.2f}, {0, 1, 0.2f}};
  tri.triangles = {{0, 1, 2}};
  DrawItem m = item(Primitive::kMesh, {1, 1, 1}, {0, 0, 0});
  m.mesh = 0;
  EXPECT_NEAR(*intersect(m, down(0.2f, 0.2f), &tri), 4.8f, 1e-5f);
  EXPECT_FALSE(intersect(m, down(0.8f, 0.8f), &tri));  // beyond the hypotenuse
  // Scale applies to the vertices.
  m.size = {2, 2, 2};
  EXPECT_NEAR(*intersect(m, down(0.8f, 0.8f), &tri), 4.6f, 1e-5f);
  // Without MeshData: the unit cube scaled by size.
  EXPECT_NEAR(*intersect(m, down(0.f, 0.f)), 4.f, 1e-5f);
}

TEST(Pick, NearestItemWinsAndReportsIdIndexPoint) {
  DrawList scene;
  scene.items.push_back(item(Primitive::kBox, {0.2f, 0.2f, 0.2f}, {-1.f, 0, 0}, 10));
  scene.items.push_back(item(Primitive::kSphere, {0.1f, 0, 0}, {1.f, 0, 0}, 20));
  scene.items.push_back(item(Primitive::kCylinder, {0.1f, 0.2f, 0}, {0.f, 0, 0}, 30));
  scene.items[2].style = Style::kGhost;  // ghosts are pickable too
  const std::optional<Hit> hit = pick(scene, alongX(0.f, 0.f));
  ASSERT_TRUE(hit);
  EXPECT_EQ(hit->id, 20);
  EXPECT_EQ(hit->index, 1);
  EXPECT_NEAR(hit->distance, 3.9f, 1e-5f);
  EXPECT_NEAR((hit->point - Eigen::Vector3f(1.1f, 0, 0)).norm(), 0.f, 1e-5f);
  // From the other side the box is nearest.
  const std::optional<Hit> back = pick(scene, Ray{{-5.f, 0, 0}, {1.f, 0, 0}});
  ASSERT_TRUE(back);
  EXPECT_EQ(back->id, 10);
  EXPECT_FALSE(pick(scene, alongX(0.f, 1.f)));
  EXPECT_FALSE(pick(DrawList{}, alongX(0.f, 0.f)));
}

TEST(Pick, MeshUsesDrawListMeshes) {
  MeshData tri;
  tri.vertices = {{-1, -1, 0}, {1, -1, 0}, {0, 1, 0}};
  tri.triangles = {{0, 1, 2}};
  DrawList scene;
  scene.meshes = {&tri};
  DrawItem m = item(Primitive::kMesh, {1, 1, 1}, {0, 0, 1.f}, 7);
  m.mesh = 0;
  scene.items = {m};
  ASSERT_TRUE(pick(scene, down(0.f, 0.f)));
  EXPECT_NEAR(pick(scene, down(0.f, 0.f))->distance, 4.f, 1e-5f);
  EXPECT_FALSE(pick(scene, down(0.9f, 0.9f)));  // inside the box, outside the triangle
  // Bounds follow the mesh too.
  const Bounds b = scene.bounds();
  EXPECT_NEAR(b.min.y(), -1.f, 1e-6f);
  EXPECT_NEAR(b.max.y(), 1.f, 1e-6f);
  EXPECT_NEAR(b.min.z(), 1.f, 1e-6f);
}

TEST(Pick, BoundsOfRotatedAndCapsuleItems) {
  DrawList scene;
  DrawItem c = item(Primitive::kCapsule, {0.1f, 0.4f, 0}, {0, 0, 1});
  c.rotation = Eigen::AngleAxisf(static_cast<float>(M_PI / 2), Eigen::Vector3f::UnitY());
  scene.items = {c};
  const Bounds b = scene.bounds();
  EXPECT_NEAR(b.max.x(), 0.3f, 1e-5f);  // axis now along x: half length + radius
  EXPECT_NEAR(b.max.z(), 1.1f, 1e-5f);
  EXPECT_TRUE(DrawList{}.bounds().empty());
}

}  // namespace
}  // namespace lgp::render
