#include "lgp/render/pick.hpp"

#include <cmath>
#include <limits>

namespace lgp::render {
namespace {

constexpr float kNoHit = std::numeric_limits<float>::infinity();

// Keeps the nearest non-negative candidate distance.
void consider(float t, float& best) {
  if (t >= 0.f && t < best) best = t;
}

// Roots of a t^2 + b t + c = 0 (a > 0); false when there are none.
bool quadratic(float a, float b, float c, float& t0, float& t1) {
  const float disc = b * b - 4.f * a * c;
  if (a <= 0.f || disc < 0.f) return false;
  const float s = std::sqrt(disc);
  t0 = (-b - s) / (2.f * a);
  t1 = (-b + s) / (2.f * a);
  return true;
}

// Slab test against the box [lo, hi]; origin inside gives the exit distance.
float rayBox(const Eigen::Vector3f& o, const Eigen::Vector3f& d, const Eigen::Vector3f& lo,
             const Eigen::Vector3f& hi) {
  float tNear = -kNoHit, tFar = kNoHit;
  for (int i = 0; i < 3; ++i) {
    if (std::abs(d[i]) < 1e-12f) {
      if (o[i] < lo[i] || o[i] > hi[i]) return kNoHit;
      continue;
    }
    float t0 = (lo[i] - o[i]) / d[i], t1 = (hi[i] - o[i]) / d[i];
    if (t0 > t1) std::swap(t0, t1);
    tNear = std::max(tNear, t0);
    tFar = std::min(tFar, t1);
  }
  if (tNear > tFar || tFar < 0.f) return kNoHit;
  return tNear >= 0.f ? tNear : tFar;
}

float raySphere(const Eigen::Vector3f& o, const Eigen::Vector3f& d, const Eigen::Vector3f& c,
                float r) {
  const Eigen::Vector3f oc = o - c;
  float t0, t1, best = kNoHit;
  if (quadratic(d.squaredNorm(), 2.f * oc.dot(d), oc.squaredNorm() - r * r, t0, t1)) {
    consider(t0, best);
    consider(t1, best);
  }
  return best;
}

// The side of the z-axis cylinder of radius r for |z| <= halfLength (no caps).
float rayTube(const Eigen::Vector3f& o, const Eigen::Vector3f& d, float r, float halfLength) {
  float t0, t1, best = kNoHit;
  const float a = d.x() * d.x() + d.y() * d.y();
  if (a < 1e-12f) return kNoHit;  // parallel to the axis: only caps can be hit
  if (!quadratic(a, 2.f * (o.x() * d.x() + o.y() * d.y()), o.x() * o.x() + o.y() * o.y() - r * r,
                 t0, t1))
    return kNoHit;
  for (float t : {t0, t1})
    if (std::abs(o.z() + t * d.z()) <= halfLength) consider(t, best);
  return best;
}

// Disc of radius r in the plane z = zc, normal along z.
float rayDisc(const Eigen::Vector3f& o, const Eigen::Vector3f& d, float r, float zc) {
  if (std::abs(d.z()) < 1e-12f) return kNoHit;
  const float t = (zc - o.z()) / d.z();
  const Eigen::Vector3f p = o + t * d;
  return (t >= 0.f && p.x() * p.x() + p.y() * p.y() <= r * r) ? t : kNoHit;
}

// Moller-Trumbore, both faces (a picked mesh may be open).
float rayTriangle(const Eigen::Vector3f& o, const Eigen::Vector3f& d, const Eigen::Vector3f& a,
                  const Eigen::Vector3f& b, const Eigen::Vector3f& c) {
  const Eigen::Vector3f e1 = b - a, e2 = c - a;
  const Eigen::Vector3f p = d.cross(e2);
  const float det = e1.dot(p);
  if (std::abs(det) < 1e-12f) return kNoHit;
  const float inv = 1.f / det;
  const Eigen::Vector3f s = o - a;
  const float u = s.dot(p) * inv;
  if (u < 0.f || u > 1.f) return kNoHit;
  const Eigen::Vector3f q = s.cross(e1);
  const float v = d.dot(q) * inv;
  if (v < 0.f || u + v > 1.f) return kNoHit;
  const float t = e2.dot(q) * inv;
  return t >= 0.f ? t : kNoHit;
}

}  // namespace

std::optional<float> intersect(const DrawItem& item, const Ray& ray, const MeshData* mesh) {
  // Work in the item's frame: rotation preserves lengths, so t is the world distance.
  const Eigen::Matrix3f Rt = item.rotation.normalized().toRotationMatrix().transpose();
  const Eigen::Vector3f o = Rt * (ray.origin - item.position);
  const Eigen::Vector3f d = Rt * ray.direction.normalized();
  const Eigen::Vector3f& s = item.size;
  float best = kNoHit;
  switch (item.primitive) {
    case Primitive::kBox:
      best = rayBox(o, d, -0.5f * s, 0.5f * s);
      break;
    case Primitive::kSphere:
      best = raySphere(o, d, Eigen::Vector3f::Zero(), s.x());
      break;
    case Primitive::kCylinder:
      consider(rayTube(o, d, s.x(), 0.5f * s.y()), best);
      consider(rayDisc(o, d, s.x(), 0.5f * s.y()), best);
      consider(rayDisc(o, d, s.x(), -0.5f * s.y()), best);
      break;
    case Primitive::kCapsule:
      consider(rayTube(o, d, s.x(), 0.5f * s.y()), best);
      consider(raySphere(o, d, Eigen::Vector3f(0.f, 0.f, 0.5f * s.y()), s.x()), best);
      consider(raySphere(o, d, Eigen::Vector3f(0.f, 0.f, -0.5f * s.y()), s.x()), best);
      break;
    case Primitive::kMesh:
      if (mesh && !mesh->triangles.empty()) {
        const Bounds box = localBounds(item, mesh);
        if (rayBox(o, d, box.min, box.max) == kNoHit) break;  // cheap reject before the triangles
        const int n = static_cast<int>(mesh->vertices.size());
        for (const Eigen::Vector3i& tri : mesh->triangles) {
          if ((tri.array() < 0).any() || (tri.array() >= n).any()) continue;
          consider(rayTriangle(o, d, mesh->vertices[tri[0]].cwiseProduct(s),
                               mesh->vertices[tri[1]].cwiseProduct(s),
                               mesh->vertices[tri[2]].cwiseProduct(s)),
                   best);
        }
      } else {
        best = rayBox(o, d, -0.5f * s, 0.5f * s);
      }
      break;
  }
  if (best == kNoHit) return std::nullopt;
  return best;
}

std::optional<Hit> pick(const DrawList& scene, const Ray& ray) {
  std::optional<Hit> nearest;
  const Eigen::Vector3f dir = ray.direction.normalized();
  for (int i = 0; i < static_cast<int>(scene.items.size()); ++i) {
    const DrawItem& item = scene.items[i];
    const MeshData* mesh = nullptr;
    if (item.primitive == Primitive::kMesh && item.mesh >= 0 &&
        item.mesh < static_cast<int>(scene.meshes.size()))
      mesh = scene.meshes[item.mesh];
    const std::optional<float> t = intersect(item, ray, mesh);
    if (t && (!nearest || *t < nearest->distance)) {
      nearest = Hit{item.id, i, *t, ray.origin + *t * dir};
    }
  }
  return nearest;
}

}  // namespace lgp::render
