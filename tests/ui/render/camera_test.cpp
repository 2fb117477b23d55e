// Orbit camera math without GL: view/projection conventions, gestures and rays round trips.
#include "lgp/render/camera.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "lgp/render/draw_list.hpp"

namespace lgp::render {
namespace {

constexpr int kW = 640, kH = 480;

Eigen::Vector3f toCamera(const Camera& c, const Eigen::Vector3f& p) {
  return (c.view() * p.homogeneous()).head<3>();
}

TEST(Camera, ViewPutsTargetStraightAheadAtDistance) {
  Camera c;
  c.target = {0.3f, -0.2f, 0.5f};
  c.distance = 3.f;
  const Eigen::Vector3f p = toCamera(c, c.target);
  EXPECT_NEAR(p.x(), 0.f, 1e-5f);
  EXPECT_NEAR(p.y(), 0.f, 1e-5f);
  EXPECT_NEAR(p.z(), -3.f, 1e-5f);  // GL camera looks down -z
  EXPECT_NEAR((c.eye() - c.target).norm(), 3.f, 1e-5f);
  // World z up shows as screen up: a point above the target projects higher (smaller py).
  EXPECT_LT(c.project(c.target + Eigen::Vector3f::UnitZ() * 0.1f, kW, kH).y(),
            c.project(c.target, kW, kH).y());
}

TEST(Camera, DefaultViewIsFromAbove) {
  Camera c;
  c.reset();
  EXPECT_GT(c.eye().z(), c.target.z());
  EXPECT_GT(c.elevation, 0.3f);
}

TEST(Camera, ProjectionMapsNearAndFarPlanes) {
  Camera c;
  const Eigen::Matrix4f P = c.projection(1.5f);
  auto ndcZ = [&](float z) {
    const Eigen::Vector4f clip = P * Eigen::Vector4f(0, 0, -z, 1);
    return clip.z() / clip.w();
  };
  EXPECT_NEAR(ndcZ(c.znear), -1.f, 1e-4f);
  EXPECT_NEAR(ndcZ(c.zfar()), 1.f, 1e-3f);
  // Half the vertical field of view reaches the top edge.
  const float y = std::tan(0.5f * c.fovy);
  const Eigen::Vector4f clip = P * Eigen::Vector4f(0, y, -1, 1);
  EXPECT_NEAR(clip.y() / clip.w(), 1.f, 1e-5f);
}

TEST(Camera, RayThroughPixelProjectsBackToThatPixel) {
  Camera c;
  c.target = {0.1f, 0.2f, 0.3f};
  c.azimuth = 1.1f;
  c.elevation = 0.4f;
  for (double px : {0.5, 100.0, 320.0, 639.5})
    for (double py : {0.5, 240.0, 479.5}) {
      const Ray r = c.ray(px, py, kW, kH);
      EXPECT_NEAR(r.direction.norm(), 1.f, 1e-5f);
      EXPECT_NEAR((r.origin - c.eye()).norm(), 0.f, 1e-5f);
      for (float t : {0.5f, 2.f, 10.f}) {
        const Eigen::Vector3f q = c.project(r.at(t), kW, kH);
        EXPECT_NEAR(q.x(), px, 1e-2) << "t=" << t;
        EXPECT_NEAR(q.y(), py, 1e-2) << "t=" << t;
      }
    }
  // The centre ray passes through the target.
  const Ray centre = c.ray(kW / 2.0, kH / 2.0, kW, kH);
  EXPECT_NEAR((centre.at(c.distance) - c.target).norm(), 0.f, 1e-4f);
}

TEST(Camera, OrbitKeepsTargetAndDistance) {
  Camera c;
  const Eigen::Vector3f target = c.target;
  const float az = c.azimuth, el = c.elevation;
  c.orbit(40, 0);
  EXPECT_LT(c.azimuth, az);  // drag right: the scene turns with the mouse
  c.orbit(0, 30);
  EXPECT_GT(c.elevation, el);  // drag down: the eye rises
  EXPECT_EQ(c.target, target);
  EXPECT_NEAR((c.eye() - c.target).norm(), c.distance, 1e-5f);
  // The inverse drag comes back.
  c.orbit(-40, -30);
  EXPECT_NEAR(c.azimuth, az, 1e-5f);
  EXPECT_NEAR(c.elevation, el, 1e-5f);
}

TEST(Camera, OrbitClampsElevationShortOfThePoles) {
  Camera c;
  c.orbit(0, 1e6);
  EXPECT_LT(c.elevation, 1.5708f);
  EXPECT_TRUE(c.view().allFinite());
  c.orbit(0, -1e7);
  EXPECT_GT(c.elevation, -1.5708f);
  EXPECT_TRUE(c.view().allFinite());
}

TEST(Camera, PanMovesTheTargetPlaneWithTheCursor) {
  Camera c;
  c.distance = 2.f;
  const Eigen::Vector3f old = c.target;
  const Eigen::Vector3f before = c.project(old, kW, kH);
  c.pan(25, -12, kH);
  const Eigen::Vector3f after = c.project(old, kW, kH);
  EXPECT_NEAR(after.x() - before.x(), 25.f, 1e-2f);
  EXPECT_NEAR(after.y() - before.y(), -12.f, 1e-2f);
  EXPECT_NEAR(c.distance, 2.f, 1e-6f);
}

TEST(Camera, ZoomScalesDistanceAndInverts) {
  Camera c;
  const float d = c.distance;
  c.zoom(2);
  EXPECT_NEAR(c.distance, d * c.zoomFactorPerStep * c.zoomFactorPerStep, 1e-5f);
  EXPECT_LT(c.distance, d);
  c.zoom(-2);
  EXPECT_NEAR(c.distance, d, 1e-5f);
  c.zoom(1e4);
  EXPECT_GT(c.distance, 0.f);
}

TEST(Camera, CentreOnKeepsViewDirection) {
  Camera c;
  const Eigen::Vector3f dir = c.eye() - c.target;
  c.centreOn({1.f, 2.f, 0.5f});
  EXPECT_EQ(c.target, Eigen::Vector3f(1.f, 2.f, 0.5f));
  EXPECT_NEAR((c.eye() - c.target - dir).norm(), 0.f, 1e-5f);
}

// fit(): every point inside the margin, the tightest such view (a point touches the margin on
// the limiting axis), centred, the direction kept; for several directions and aspects.
TEST(Camera, FitIsTightCentredAndKeepsTheDirection) {
  const std::vector<Eigen::Vector3f> points = {
      {0.2f, -0.3f, 0.f}, {1.4f, 0.5f, 0.1f}, {0.9f, -0.1f, 1.3f}, {0.3f, 0.6f, 0.4f}};
  for (const float aspect : {16.f / 9.f, 1.f, 0.5f}) {
    for (const float azimuth : {-0.75f, 0.f, 2.f}) {
      for (const float elevation : {0.1f, 0.6f, 1.4f}) {
        Camera c;
        c.azimuth = azimuth;
        c.elevation = elevation;
        c.fit(points, aspect, 0.1f);
        EXPECT_FLOAT_EQ(c.azimuth, azimuth);
        EXPECT_FLOAT_EQ(c.elevation, elevation);
        const int h = 480, w = static_cast<int>(std::lround(480 * aspect));
        float lo[2] = {1e9f, 1e9f}, hi[2] = {-1e9f, -1e9f};
        for (const Eigen::Vector3f& p : points) {
          const Eigen::Vector3f q = c.project(p, w, h);
          ASSERT_GT(q.z(), -1.f);
          ASSERT_LT(q.z(), 1.f);
          // In normalized coordinates of the half-extent: within [-0.9, 0.9].
          const float nx = 2.f * q.x() / static_cast<float>(w) - 1.f;
          const float ny = 2.f * q.y() / static_cast<float>(h) - 1.f;
          EXPECT_LE(std::abs(nx), 0.9f + 1e-3f) << aspect << " " << azimuth << " " << elevation;
          EXPECT_LE(std::abs(ny), 0.9f + 1e-3f) << aspect << " " << azimuth << " " << elevation;
          lo[0] = std::min(lo[0], nx);
          hi[0] = std::max(hi[0], nx);
          lo[1] = std::min(lo[1], ny);
          hi[1] = std::max(hi[1], ny);
        }
        // Tight: the limiting axis reaches the margin; centred: symmetric on both axes.
        EXPECT_NEAR(std::max({-lo[0], hi[0], -lo[1], hi[1]}), 0.9f, 0.01f)
            << aspect << " " << azimuth << " " << elevation;
        EXPECT_NEAR(lo[0] + hi[0], 0.f, 0.02f) << aspect << " " << azimuth << " " << elevation;
        EXPECT_NEAR(lo[1] + hi[1], 0.f, 0.02f) << aspect << " " << azimuth << " " << elevation;
      }
    }
  }
  Camera unchanged;
  const Camera before = unchanged;
  unchanged.fit({}, 1.f);
  EXPECT_EQ(unchanged.target, before.target);
  EXPECT_EQ(unchanged.distance, before.distance);
}

TEST(Camera, FrameFitsTheSceneInView) {
  DrawList scene;
  DrawItem a;
  a.size = {0.4f, 0.4f, 0.4f};
  a.position = {2.f, 1.f, 0.2f};
  DrawItem b = a;
  b.primitive = Primitive::kSphere;
  b.size = {0.3f, 0, 0};
  b.position = {-1.f, -0.5f, 1.f};
  scene.items = {a, b};
  Camera c;
  c.frame(scene);
  const Bounds bounds = scene.bounds();
  EXPECT_NEAR((c.target - bounds.centre()).norm(), 0.f, 1e-5f);
  EXPECT_GT(c.eye().z(), c.target.z());
  for (int corner = 0; corner < 8; ++corner) {
    Eigen::Vector3f p;
    for (int k = 0; k < 3; ++k) p[k] = (corner >> k & 1) ? bounds.max[k] : bounds.min[k];
    const Eigen::Vector3f q = c.project(p, kW, kH);
    EXPECT_GT(q.x(), 0.f);
    EXPECT_LT(q.x(), kW);
    EXPECT_GT(q.y(), 0.f);
    EXPECT_LT(q.y(), kH);
    EXPECT_GT(q.z(), -1.f);
    EXPECT_LT(q.z(), 1.f);
  }
  // A tall viewport (aspect 0.5) still shows everything left to right.
  Camera tall;
  tall.frame(scene, 0.5f);
  EXPECT_GT(tall.distance, c.distance);
  for (int corner = 0; corner < 8; ++corner) {
    Eigen::Vector3f p;
    for (int k = 0; k < 3; ++k) p[k] = (corner >> k & 1) ? bounds.max[k] : bounds.min[k];
    const Eigen::Vector3f q = tall.project(p, 240, 480);
    EXPECT_GT(q.x(), 0.f);
    EXPECT_LT(q.x(), 240.f);
  }
  // An empty scene falls back to the default view.
  Camera d;
  d.target = {5, 5, 5};
  d.frame(DrawList{});
  EXPECT_EQ(d.target, Camera().target);
}

}  // namespace
}  // namespace lgp::render
