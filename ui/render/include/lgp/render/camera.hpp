#pragma once
// An orbit camera in the style of MuJoCo's viewer and RViz: it looks at a target point from a
// distance, at an azimuth around world z and an elevation above the ground plane. Pure math, no
// GL: unit-testable and usable for picking.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <vector>

namespace lgp::render {

struct DrawList;

/// A world-frame ray; direction is unit length.
struct Ray {
  Eigen::Vector3f origin = Eigen::Vector3f::Zero();
  Eigen::Vector3f direction = Eigen::Vector3f::UnitX();
  Eigen::Vector3f at(float t) const { return origin + t * direction; }
};

class Camera {
 public:
  Eigen::Vector3f target = Eigen::Vector3f(0.f, 0.f, 0.3f);  // world frame, metres
  float distance = 2.5f;                                     // metres from target to eye, > 0
  float azimuth = -0.75f;  // radians around world z; 0 = eye on +x looking towards -x
  float elevation = 0.6f;  // radians above the xy plane; clamped to [-1.55, 1.55]
  float fovy = 0.785398f;  // vertical field of view, radians (45 degrees)
  float znear = 0.01f;     // metres; far plane follows the distance (see projection)

  // Sensitivities of the mouse gestures.
  float orbitRadiansPerPixel = 0.005f;
  float zoomFactorPerStep = 0.9f;  // distance multiplier per wheel step up

  /// Back to the default view of a scene around the origin.
  void reset();
  /// Resets to the default 3/4 view from above and moves target and distance so the scene's
  /// bounds fit a viewport of the given width/height aspect (empty scene: reset() only).
  void frame(const DrawList& scene, float aspect = 1.f);
  /// Keeps azimuth and elevation and moves target and distance so every point projects inside
  /// the viewport of the given width/height aspect, a `margin` fraction of each half-extent
  /// from its border (0.05: 5 %), and the points' projection is centred: the tight view a
  /// video or a slide wants, where frame() fits a bounding sphere. No points: unchanged.
  void fit(const std::vector<Eigen::Vector3f>& points, float aspect, float margin = 0.05f);
  /// Moves the target to point, keeping direction and distance (double-click to centre).
  void centreOn(const Eigen::Vector3f& point);

  /// Drag with the left button: dx pixels right turns the view right (azimuth decreases), dy
  /// pixels down raises the eye (elevation increases).
  void orbit(double dxPixels, double dyPixels);
  /// Drag with the middle/right button: the point under the cursor at the target's depth
  /// follows the cursor. viewportHeightPixels converts pixels to metres.
  void pan(double dxPixels, double dyPixels, int viewportHeightPixels);
  /// Wheel: positive steps move closer (distance *= zoomFactorPerStep^steps).
  void zoom(double wheelSteps);

  /// Eye position, world frame, metres.
  Eigen::Vector3f eye() const;
  /// World-to-camera transform (OpenGL convention: camera looks down -z, y up on screen).
  Eigen::Matrix4f view() const;
  /// Perspective projection to GL clip space for width/height aspect.
  Eigen::Matrix4f projection(float aspect) const;
  float zfar() const;

  /// The ray through pixel (px, py) of a width x height viewport, pixel coordinates with the
  /// origin at the top-left corner (pixel centres at +0.5), as mouse positions come.
  Ray ray(double px, double py, int width, int height) const;
  /// The inverse of ray(): pixel coordinates (top-left origin) of a world point; z of the
  /// result is the NDC depth in [-1, 1] (outside when not visible).
  Eigen::Vector3f project(const Eigen::Vector3f& world, int width, int height) const;
};

}  // namespace lgp::render
