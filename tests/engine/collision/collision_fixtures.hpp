#pragma once
// Small hand-built scenes shared by the collision tests.

#include <gtest/gtest.h>

#include <memory>

#include "lgp/collision/collision.hpp"
#include "lgp/core/rng.hpp"

namespace lgp::test {

/// Two shapes, each on its own free-floating frame ("a", "b"), posed through q =
/// [pa (3), qa (w, x, y, z), pb (3), qb (w, x, y, z)]. Not movable: Data points at the Model.
class PairScene {
 public:
  PairScene(const geom::Shape& a, const geom::Shape& b) {
    for (const char* name : {"a", "b"}) {
      kin::Frame f;
      f.name = name;
      f.joint.type = kin::JointType::kFree;
      f.shapes.push_back({name[0] == 'a' ? a : b, Pose()});
      kin_.addFrame(f);
    }
    kd_ = kin::Data(kin_);
    cm_ = collision::Model(kin_);
    cd_ = collision::Data(cm_);
  }
  PairScene(const PairScene&) = delete;
  PairScene& operator=(const PairScene&) = delete;

  static VecX configuration(const Pose& pa, const Pose& pb) {
    VecX q(14);
    q << pa.pos, quatToWxyz(pa.rot), pb.pos, quatToWxyz(pb.rot);
    return q;
  }

  collision::DistanceResult at(const VecX& q) {
    kin::forward(kin_, kd_, q);
    collision::update(cm_, cd_, kin_, kd_);
    collision::DistanceResult r;
    collision::signedDistance(cm_, cd_, 0, 1, &r);
    return r;
  }
  collision::DistanceResult at(const Pose& pa, const Pose& pb) { return at(configuration(pa, pb)); }

  /// Jacobian (dense, 1 x 14) at the configuration of the last `at`.
  MatX jacobian(const collision::DistanceResult& r) {
    kin::Jacobian J;
    collision::distanceJacobian(cm_, cd_, kin_, kd_, 0, 1, r, &J);
    return J.dense(kin_.nq());
  }

 private:
  kin::Model kin_;
  kin::Data kd_;
  collision::Model cm_;
  collision::Data cd_;
};

inline Quat axisAngle(double angle, const Vec3& axis) {
  return Quat(Eigen::AngleAxisd(angle, axis.normalized()));
}

inline Quat randomRotation(Rng& rng) {
  Quat q(rng.normal(), rng.normal(), rng.normal(), rng.normal());
  return q.normalized();
}

/// A closed triangle mesh of an axis-aligned box centred on the origin (full extents s).
inline std::shared_ptr<const geom::TriangleMesh> boxMesh(const Vec3& s) {
  auto m = std::make_shared<geom::TriangleMesh>();
  for (int i = 0; i < 8; ++i)
    m->vertices.emplace_back((i & 1 ? 0.5 : -0.5) * s.x(), (i & 2 ? 0.5 : -0.5) * s.y(),
                             (i & 4 ? 0.5 : -0.5) * s.z());
  const int f[12][3] = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6}, {0, 1, 4}, {1, 5, 4},
                        {2, 6, 3}, {3, 6, 7}, {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};
  for (const auto& t : f) m->triangles.emplace_back(t[0], t[1], t[2]);
  m->source = "boxMesh";
  return m;
}

/// The point of a shape (posed in the world) farthest along direction u: an independent
/// support function for checking distances (meshes: over their vertices, the convex hull).
inline Vec3 worldSupport(const geom::Shape& s, const Pose& pose, const Vec3& u) {
  const Vec3 l = pose.rot.conjugate() * u;  // direction in the shape frame
  const auto sgn = [](double x) { return x >= 0 ? 1.0 : -1.0; };
  Vec3 p = Vec3::Zero();
  switch (s.type) {
    case geom::ShapeType::kBox:
      p = 0.5 * Vec3(sgn(l.x()) * s.size.x(), sgn(l.y()) * s.size.y(), sgn(l.z()) * s.size.z());
      break;
    case geom::ShapeType::kCylinder: {
      const double rxy = l.head<2>().norm();
      if (rxy > 0) p.head<2>() = s.size[0] / rxy * l.head<2>();
      p.z() = 0.5 * s.size[1] * sgn(l.z());
      break;
    }
    case geom::ShapeType::kSphere:
      p = s.size[0] * l.normalized();
      break;
    case geom::ShapeType::kCapsule:
      p = s.size[0] * l.normalized() + Vec3(0, 0, 0.5 * s.size[1] * sgn(l.z()));
      break;
    case geom::ShapeType::kMesh: {
      double best = -1e300;
      for (const Vec3& v : s.mesh->vertices)
        if (v.dot(l) > best) best = v.dot(l), p = v;
      break;
    }
  }
  return pose * p;
}

/// The gap between the projections of A and B on unit direction u (min over B minus max over
/// A). For convex shapes the signed distance is the maximum of this over all u (separating
/// axes), attained at the normal.
inline double projectionGap(const geom::Shape& a, const Pose& pa, const geom::Shape& b,
                            const Pose& pb, const Vec3& u) {
  return u.dot(worldSupport(b, pb, -u)) - u.dot(worldSupport(a, pa, u));
}

/// Checks that the result is self-consistent: unit normal, pointB - pointA = distance * normal.
inline ::testing::AssertionResult consistent(const collision::DistanceResult& r,
                                             double tol = 1e-7) {
  if (std::abs(r.normal.norm() - 1.0) > 1e-9)
    return ::testing::AssertionFailure() << "normal not unit: " << r.normal.transpose();
  const double e = (r.pointB - r.pointA - r.distance * r.normal).norm();
  if (e > tol)
    return ::testing::AssertionFailure()
           << "pointB - pointA != distance * normal (error " << e << "): d=" << r.distance
           << " pA=" << r.pointA.transpose() << " pB=" << r.pointB.transpose()
           << " n=" << r.normal.transpose();
  return ::testing::AssertionSuccess();
}

}  // namespace lgp::test
