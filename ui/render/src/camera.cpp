#include "lgp/render/camera.hpp"

#include <algorithm>
#include <cmath>

#include "lgp/render/draw_list.hpp"

namespace lgp::render {
namespace {

// Just short of straight up/down: the look-at basis with world z up degenerates at +-pi/2.
constexpr float kMaxElevation = 1.55f;

}  // namespace

void Camera::reset() {
  Camera fresh;
  target = fresh.target;
  distance = fresh.distance;
  azimuth = fresh.azimuth;
  elevation = fresh.elevation;
}

void Camera::frame(const DrawList& scene, float aspect) {
  reset();
  const Bounds b = scene.bounds();
  if (b.empty()) return;
  target = b.centre();
  // Fit the bounding sphere in the narrower field of view (vertical for landscape viewports,
  // horizontal for portrait ones), with a margin so nothing touches the border.
  const float radius = std::max(0.5f * b.extent().norm(), 0.05f);
  const float halfFovX = std::atan(std::tan(0.5f * fovy) * std::max(aspect, 1e-3f));
  const float halfFov = std::min(0.5f * fovy, halfFovX);
  distance = 1.15f * radius / std::sin(halfFov);
}

void Camera::fit(const std::vector<Eigen::Vector3f>& points, float aspect, float margin) {
  if (points.empty()) return;
  const Eigen::Matrix4f V = view();
  const Eigen::Vector3f right = V.block<1, 3>(0, 0).transpose();
  const Eigen::Vector3f up = V.block<1, 3>(1, 0).transpose();
  const Eigen::Vector3f back = V.block<1, 3>(2, 0).transpose();  // from the target to the eye
  const float m = std::clamp(margin, 0.f, 0.9f);
  const float tanY = std::tan(0.5f * fovy) * (1.f - m);
  const float tanX = std::tan(0.5f * fovy) * std::max(aspect, 1e-3f) * (1.f - m);
  Eigen::Vector3f centre = Eigen::Vector3f::Zero();
  for (const Eigen::Vector3f& p : points) centre += p;
  target = centre / static_cast<float>(points.size());
  // A point p (relative to the target) is at depth distance - p.back and lateral offsets p.right,
  // p.up: inside the frustum when |p.right| <= tanX * depth and |p.up| <= tanY * depth. The
  // smallest distance with every point inside, then the target moved so the projection's extreme
  // angles are symmetric; 16 rounds settle both (each moves the other only slightly).
  // The smallest distance from the current target with every point inside.
  auto fittingDistance = [&] {
    float need = znear;
    for (const Eigen::Vector3f& q : points) {
      const Eigen::Vector3f p = q - target;
      const float along = p.dot(back);
      need = std::max({need, std::abs(p.dot(right)) / tanX + along,
                       std::abs(p.dot(up)) / tanY + along, along + 2.f * znear});
    }
    return need;
  };
  for (int round = 0; round < 16; ++round) {
    distance = fittingDistance();
    float lo[2] = {1e30f, 1e30f}, hi[2] = {-1e30f, -1e30f};
    for (const Eigen::Vector3f& q : points) {
      const Eigen::Vector3f p = q - target;
      const float depth = distance - p.dot(back);
      const float sx = p.dot(right) / depth, sy = p.dot(up) / depth;
      lo[0] = std::min(lo[0], sx);
      hi[0] = std::max(hi[0], sx);
      lo[1] = std::min(lo[1], sy);
      hi[1] = std::max(hi[1], sy);
    }
    // Shift the target sideways by the centre of the projected extent, at the target's depth.
    target += distance * (0.5f * (lo[0] + hi[0]) * right + 0.5f * (lo[1] + hi[1]) * up);
  }
  distance = fittingDistance();
}

void Camera::centreOn(const Eigen::Vector3f& point) { target = point; }

void Camera::orbit(double dxPixels, double dyPixels) {
  azimuth -= static_cast<float>(dxPixels) * orbitRadiansPerPixel;
  // Keep the angle small so float precision does not wander after long sessions.
  azimuth = std::remainder(azimuth, 2.f * static_cast<float>(M_PI));
  elevation += static_cast<float>(dyPixels) * orbitRadiansPerPixel;
  elevation = std::clamp(elevation, -kMaxElevation, kMaxElevation);
}

void Camera::pan(double dxPixels, double dyPixels, int viewportHeightPixels) {
  if (viewportHeightPixels <= 0) return;
  // Metres per pixel in the plane through the target facing the camera.
  const float metresPerPixel =
      2.f * distance * std::tan(0.5f * fovy) / static_cast<float>(viewportHeightPixels);
  const Eigen::Matrix4f V = view();
  const Eigen::Vector3f right = V.block<1, 3>(0, 0).transpose();
  const Eigen::Vector3f up = V.block<1, 3>(1, 0).transpose();
  target +=
      metresPerPixel * (-static_cast<float>(dxPixels) * right + static_cast<float>(dyPixels) * up);
}

void Camera::zoom(double wheelSteps) {
  distance *= std::pow(zoomFactorPerStep, static_cast<float>(wheelSteps));
  distance = std::clamp(distance, 1e-3f, 1e4f);
}

Eigen::Vector3f Camera::eye() const {
  const float ce = std::cos(elevation);
  return target + distance * Eigen::Vector3f(ce * std::cos(azimuth), ce * std::sin(azimuth),
                                             std::sin(elevation));
}

Eigen::Matrix4f Camera::view() const {
  const Eigen::Vector3f e = eye();
  const Eigen::Vector3f forward = (target - e).normalized();
  const Eigen::Vector3f right = forward.cross(Eigen::Vector3f::UnitZ()).normalized();
  const Eigen::Vector3f up = right.cross(forward);
  Eigen::Matrix4f V = Eigen::Matrix4f::Identity();
  V.block<1, 3>(0, 0) = right.transpose();
  V.block<1, 3>(1, 0) = up.transpose();
  V.block<1, 3>(2, 0) = -forward.transpose();
  V(0, 3) = -right.dot(e);
  V(1, 3) = -up.dot(e);
  V(2, 3) = forward.dot(e);
  return V;
}

float Camera::zfar() const { return std::max(50.f, 20.f * distance); }

Eigen::Matrix4f Camera::projection(float aspect) const {
  const float f = 1.f / std::tan(0.5f * fovy);
  const float n = znear, fa = zfar();
  Eigen::Matrix4f P = Eigen::Matrix4f::Zero();
  P(0, 0) = f / std::max(aspect, 1e-6f);
  P(1, 1) = f;
  P(2, 2) = (fa + n) / (n - fa);
  P(2, 3) = 2.f * fa * n / (n - fa);
  P(3, 2) = -1.f;
  return P;
}

Ray Camera::ray(double px, double py, int width, int height) const {
  const float aspect = static_cast<float>(width) / static_cast<float>(std::max(height, 1));
  const float t = std::tan(0.5f * fovy);
  const float ndcX = static_cast<float>(2.0 * px / std::max(width, 1) - 1.0);
  const float ndcY = static_cast<float>(1.0 - 2.0 * py / std::max(height, 1));
  const Eigen::Vector3f dirCamera(ndcX * t * aspect, ndcY * t, -1.f);
  // Camera-to-world rotation is the transpose of the view's rotation block.
  const Eigen::Matrix3f R = view().block<3, 3>(0, 0).transpose();
  Ray r;
  r.origin = eye();
  r.direction = (R * dirCamera).normalized();
  return r;
}

Eigen::Vector3f Camera::project(const Eigen::Vector3f& world, int width, int height) const {
  const float aspect = static_cast<float>(width) / static_cast<float>(std::max(height, 1));
  const Eigen::Vector4f clip = projection(aspect) * view() * world.homogeneous();
  if (clip.w() <= 0.f) return Eigen::Vector3f(-1.f, -1.f, 2.f);  // behind the eye
  const Eigen::Vector3f ndc = clip.head<3>() / clip.w();
  return Eigen::Vector3f((ndc.x() + 1.f) * 0.5f * width, (1.f - ndc.y()) * 0.5f * height, ndc.z());
}

}  // namespace lgp::render
