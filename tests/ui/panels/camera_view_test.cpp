// --camera values: what each names, and a refusal with the reason for anything else.
#include "lgp/ui/camera_view.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace lgp::ui {
namespace {

TEST(CameraView, PresetsDirectionsAndPoses) {
  CameraView v;
  std::string why;
  ASSERT_TRUE(parseCameraView("workspace", &v, &why)) << why;
  EXPECT_EQ(v.frame, CameraView::Frame::kWorkspace);
  const CameraView defaults;
  EXPECT_FLOAT_EQ(v.azimuth, defaults.azimuth);
  ASSERT_TRUE(parseCameraView("tower:front", &v, &why)) << why;
  EXPECT_EQ(v.frame, CameraView::Frame::kTower);
  EXPECT_FLOAT_EQ(v.azimuth, static_cast<float>(-M_PI / 2));
  ASSERT_TRUE(parseCameraView("top", &v, &why)) << why;  // a direction alone: the workspace
  EXPECT_EQ(v.frame, CameraView::Frame::kWorkspace);
  EXPECT_GT(v.elevation, 1.4f);
  ASSERT_TRUE(parseCameraView("scene:right", &v, &why)) << why;
  EXPECT_EQ(v.frame, CameraView::Frame::kScene);
  EXPECT_FLOAT_EQ(v.azimuth, 0.f);
  ASSERT_TRUE(parseCameraView("-45,20,2.5,0,0,0.5", &v, &why)) << why;
  EXPECT_EQ(v.frame, CameraView::Frame::kPose);
  EXPECT_FLOAT_EQ(v.azimuth, static_cast<float>(-M_PI / 4));
  EXPECT_FLOAT_EQ(v.distance, 2.5f);
  EXPECT_FLOAT_EQ(v.target.z(), 0.5f);
  // The pose is the camera, whatever the points.
  const render::Camera c = cameraFor(v, {Eigen::Vector3f(5, 5, 5)}, 1.f);
  EXPECT_FLOAT_EQ(c.distance, 2.5f);
  EXPECT_FLOAT_EQ(c.target.z(), 0.5f);
}

TEST(CameraView, BadValuesSayWhy) {
  CameraView v;
  std::string why;
  for (const char* bad :
       {"", "tower:", "tower:below", "closeup", "1,2,3", "1,2,3,4,5,6,7", "0,95,2,0,0,0",
        "0,30,0,0,0,0", "0,30,2,0,0,nan", "0,30,2,0,0,x", "0,30,-1,0,0,0", ":front"}) {
    why.clear();
    EXPECT_FALSE(parseCameraView(bad, &v, &why)) << bad;
    EXPECT_FALSE(why.empty()) << bad;
  }
}

}  // namespace
}  // namespace lgp::ui
