// Signed distances, witness points and normals against closed-form values, for every pair of
// primitive types, separated, touching and penetrating. Shape A is always the first argument.
#include <gtest/gtest.h>

#include <cmath>

#include "collision_fixtures.hpp"

namespace lgp {
namespace {

using collision::DistanceResult;
using geom::Shape;
using test::PairScene;

// Polytopes (boxes, meshes, sphere/capsule cores) are exact up to rounding; cylinders are
// exact up to GJK's tolerance.
constexpr double kExact = 1e-9;
constexpr double kCurved = 1e-8;
constexpr double kCurvedNormal = 1e-5;

void expectDistance(const DistanceResult& r, double d, const Vec3& n, double tol,
                    double tolNormal) {
  EXPECT_NEAR(r.distance, d, tol);
  EXPECT_LT((r.normal - n).norm(), tolNormal)
      << "normal " << r.normal.transpose() << " expected " << n.transpose();
  EXPECT_TRUE(test::consistent(r, 10 * tol));
}

void expectPoint(const Vec3& p, const Vec3& expected, double tol) {
  EXPECT_LT((p - expected).norm(), tol) << p.transpose() << " expected " << expected.transpose();
}

Pose at(double x, double y, double z, const Quat& q = Quat::Identity()) {
  return Pose(Vec3(x, y, z), q);
}

// ---- sphere / sphere (closed form) ------------------------------------------------------------

TEST(AnalyticDistance, SphereSphere) {
  PairScene s(Shape::sphere(0.3), Shape::sphere(0.2));
  const Vec3 u(0.6, 0.8, 0.0);
  for (double gap : {0.5, 0.0, -0.1}) {
    const Vec3 c = (0.5 + gap) * u;
    const DistanceResult r = s.at(at(0, 0, 0), Pose(c, Quat::Identity()));
    expectDistance(r, gap, u, kExact, kExact);
    expectPoint(r.pointA, 0.3 * u, kExact);
    expectPoint(r.pointB, c - 0.2 * u, kExact);
  }
}

TEST(AnalyticDistance, SphereSphereConcentricHasAUnitNormal) {
  PairScene s(Shape::sphere(0.3), Shape::sphere(0.2));
  const DistanceResult r = s.at(at(1, 2, 3), at(1, 2, 3));
  EXPECT_NEAR(r.distance, -0.5, kExact);
  EXPECT_TRUE(test::consistent(r));
}

// ---- box / box --------------------------------------------------------------------------------

TEST(AnalyticDistance, BoxBoxAxisAlignedSeparatedTouchingPenetrating) {
  PairScene s(Shape::box(1, 1, 1), Shape::box(0.5, 0.5, 0.5));
  for (double x : {1.0, 0.75, 0.7}) {
    const DistanceResult r = s.at(at(0, 0, 0), at(x, 0.1, -0.05));
    const double d = x - 0.75;
    SCOPED_TRACE(x);
    expectDistance(r, d, Vec3::UnitX(), kExact, kExact);
    // Face against face: the witnesses lie on the faces, inside the overlap of the two faces.
    EXPECT_NEAR(r.pointA.x(), 0.5, kExact);
    EXPECT_NEAR(r.pointB.x(), x - 0.25, kExact);
    EXPECT_LE(std::abs(r.pointA.y() - 0.1), 0.25 + kExact);
    EXPECT_LE(std::abs(r.pointA.z() + 0.05), 0.25 + kExact);
  }
}

TEST(AnalyticDistance, BoxBoxPenetrationTakesTheSmallestOverlap) {
  PairScene s(Shape::box(1, 1, 1), Shape::box(0.5, 0.5, 0.5));
  // Overlaps: x 0.45, y 0.15, z 0.5 (contained): the depth is the y overlap.
  const DistanceResult r = s.at(at(0, 0, 0), at(0.3, 0.6, 0.0));
  expectDistance(r, -0.15, Vec3::UnitY(), kExact, kExact);
}

TEST(AnalyticDistance, BoxBoxRotatedEdgeAgainstFace) {
  PairScene s(Shape::box(1, 1, 1), Shape::box(0.5, 0.5, 0.5));
  const Quat yaw45 = test::axisAngle(M_PI / 4, Vec3::UnitZ());
  const double reach = 0.25 * std::sqrt(2.0);  // B's half extent along x
  for (double x : {1.0, 0.5 + reach, 0.8}) {
    SCOPED_TRACE(x);
    const DistanceResult r = s.at(at(0, 0, 0), at(x, 0.0, 0.1, yaw45));
    expectDistance(r, x - 0.5 - reach, Vec3::UnitX(), kExact, kExact);
    // B's edge is the line x = x - reach, y = 0.
    EXPECT_NEAR(r.pointB.x(), x - reach, kExact);
    EXPECT_NEAR(r.pointB.y(), 0.0, kExact);
  }
}

TEST(AnalyticDistance, BoxBoxRotatedVertexAgainstFace) {
  PairScene s(Shape::box(1, 1, 1), Shape::box(0.5, 0.5, 0.5));
  // B's body diagonal (1, 1, 1) points along -x: its vertex is the unique witness.
  const Quat q = Quat::FromTwoVectors(Vec3(1, 1, 1).normalized(), -Vec3::UnitX());
  const double reach = 0.25 * std::sqrt(3.0);
  for (double x : {1.0, 0.5 + reach, 0.9}) {
    SCOPED_TRACE(x);
    const DistanceResult r = s.at(at(0, 0, 0), at(x, 0.05, 0.02, q));
    expectDistance(r, x - 0.5 - reach, Vec3::UnitX(), kExact, 1e-7);
    if (x != 0.5 + reach) {  // at contact both witnesses are the vertex anyway
      expectPoint(r.pointB, Vec3(x - reach, 0.05, 0.02), kExact);
      expectPoint(r.pointA, Vec3(0.5, 0.05, 0.02), kExact);
    }
  }
}

// ---- box / cylinder ---------------------------------------------------------------------------

TEST(AnalyticDistance, BoxCylinderSide) {
  PairScene s(Shape::box(1, 1, 1), Shape::cylinder(0.2, 0.6));
  for (double x : {0.9, 0.7, 0.65}) {
    SCOPED_TRACE(x);
    const DistanceResult r = s.at(at(0, 0, 0), at(x, 0.1, 0.05));
    expectDistance(r, x - 0.7, Vec3::UnitX(), kCurved, kCurvedNormal);
    EXPECT_NEAR(r.pointB.x(), x - 0.2, kCurved);
    EXPECT_NEAR(r.pointB.y(), 0.1, 1e-4);  // the side's closest line; z is not unique
  }
}

TEST(AnalyticDistance, BoxCylinderCap) {
  PairScene s(Shape::box(1, 1, 1), Shape::cylinder(0.2, 0.6));
  for (double z : {1.1, 0.8, 0.75}) {
    SCOPED_TRACE(z);
    const DistanceResult r = s.at(at(0, 0, 0), at(0.1, -0.1, z));
    expectDistance(r, z - 0.8, Vec3::UnitZ(), kCurved, kCurvedNormal);
    EXPECT_NEAR(r.pointB.z(), z - 0.3, kCurved);
    EXPECT_LE(Vec2(r.pointB.x() - 0.1, r.pointB.y() + 0.1).norm(), 0.2 + kCurved);
  }
}

TEST(AnalyticDistance, BoxCylinderLyingOnItsSide) {
  PairScene s(Shape::box(1, 1, 1), Shape::cylinder(0.2, 0.6));
  const Quat axisX = test::axisAngle(M_PI / 2, Vec3::UnitY());
  for (double z : {0.8, 0.7, 0.65}) {
    SCOPED_TRACE(z);
    const DistanceResult r = s.at(at(0, 0, 0), at(0.1, 0.05, z, axisX));
    expectDistance(r, z - 0.7, Vec3::UnitZ(), kCurved, kCurvedNormal);
    EXPECT_NEAR(r.pointB.y(), 0.05, 1e-4);
  }
}

TEST(AnalyticDistance, BoxCylinderTiltedRim) {
  PairScene s(Shape::box(1, 1, 1), Shape::cylinder(0.2, 0.6));
  const double t = 0.4;  // tilt about y: the lowest point is a single rim point
  const Quat tilt = test::axisAngle(t, Vec3::UnitY());
  for (double gap : {0.1, 0.0, -0.04}) {
    SCOPED_TRACE(gap);
    const double lowest = 0.3 * std::cos(t) + 0.2 * std::sin(t);
    const Vec3 c(0.05, 0.1, 0.5 + lowest + gap);
    const DistanceResult r = s.at(at(0, 0, 0), Pose(c, tilt));
    expectDistance(r, gap, Vec3::UnitZ(), kCurved, kCurvedNormal);
    const Vec3 rim =
        c - 0.3 * Vec3(std::sin(t), 0, std::cos(t)) + 0.2 * Vec3(std::cos(t), 0, -std::sin(t));
    if (gap != 0.0) expectPoint(r.pointB, rim, 1e-6);
  }
}

// ---- cylinder / cylinder ----------------------------------------------------------------------

TEST(AnalyticDistance, CylinderCylinderParallel) {
  PairScene s(Shape::cylinder(0.2, 0.6), Shape::cylinder(0.2, 0.6));
  const Vec3 u(0.6, 0.8, 0.0);
  for (double gap : {0.1, 0.0, -0.05}) {
    SCOPED_TRACE(gap);
    const Vec3 c = (0.4 + gap) * u + Vec3(0, 0, 0.1);
    const DistanceResult r = s.at(at(0, 0, 0), Pose(c, Quat::Identity()));
    expectDistance(r, gap, u, kCurved, kCurvedNormal);
    // The witnesses lie on the two side lines facing each other (z is not unique).
    EXPECT_LT((r.pointA.head<2>() - 0.2 * u.head<2>()).norm(), 1e-6);
    EXPECT_LT((r.pointB.head<2>() - (c - 0.2 * u).head<2>()).norm(), 1e-6);
  }
}

TEST(AnalyticDistance, CylinderCylinderCrossedSides) {
  PairScene s(Shape::cylinder(0.2, 0.6), Shape::cylinder(0.2, 0.6));
  const Quat axisX = test::axisAngle(M_PI / 2, Vec3::UnitY());
  for (double y : {0.45, 0.4, 0.35}) {
    SCOPED_TRACE(y);
    const DistanceResult r = s.at(at(0, 0, 0), at(0.05, y, 0.0, axisX));
    expectDistance(r, y - 0.4, Vec3::UnitY(), kCurved, kCurvedNormal);
    if (y != 0.4) {
      expectPoint(r.pointA, Vec3(0, 0.2, 0), 1e-5);
      expectPoint(r.pointB, Vec3(0, y - 0.2, 0), 1e-5);
    }
  }
}

TEST(AnalyticDistance, CylinderCylinderCrossedOnTheCap) {
  PairScene s(Shape::cylinder(0.2, 0.6), Shape::cylinder(0.2, 0.6));
  const Quat axisX = test::axisAngle(M_PI / 2, Vec3::UnitY());
  for (double z : {0.6, 0.5, 0.45}) {
    SCOPED_TRACE(z);
    const DistanceResult r = s.at(at(0, 0, 0), at(0.05, 0.02, z, axisX));
    expectDistance(r, z - 0.5, Vec3::UnitZ(), kCurved, kCurvedNormal);
  }
}

// ---- spheres and capsules (closed forms) ------------------------------------------------------

TEST(AnalyticDistance, SphereCapsule) {
  PairScene s(Shape::sphere(0.2), Shape::capsule(0.1, 0.6));
  {  // beside the segment
    const DistanceResult r = s.at(at(0.5, 0, 0.1), at(0, 0, 0));
    expectDistance(r, 0.2, -Vec3::UnitX(), kExact, kExact);
    expectPoint(r.pointA, Vec3(0.3, 0, 0.1), kExact);
    expectPoint(r.pointB, Vec3(0.1, 0, 0.1), kExact);
  }
  {  // beyond the end cap
    const DistanceResult r = s.at(at(0.1, 0, 0.7), at(0, 0, 0));
    const Vec3 c(0.1, 0, 0.4);  // sphere centre minus the cap centre (0, 0, 0.3)
    expectDistance(r, c.norm() - 0.3, -c.normalized(), kExact, kExact);
  }
  {  // penetrating
    const DistanceResult r = s.at(at(0.25, 0, 0), at(0, 0, 0));
    expectDistance(r, -0.05, -Vec3::UnitX(), kExact, kExact);
  }
}

TEST(AnalyticDistance, CapsuleCapsuleCrossed) {
  PairScene s(Shape::capsule(0.1, 0.6), Shape::capsule(0.1, 0.6));
  const Quat axisX = test::axisAngle(M_PI / 2, Vec3::UnitY());
  {
    const DistanceResult r = s.at(at(0, 0, 0), at(0, 0.5, 0.1, axisX));
    expectDistance(r, 0.3, Vec3::UnitY(), kExact, kExact);
    expectPoint(r.pointA, Vec3(0, 0.1, 0.1), kExact);
  }
  {  // the axes cross: the depth is both radii, along the normal of the axes' plane
    const DistanceResult r = s.at(at(0, 0, 0), at(0, 0, 0.1, axisX));
    EXPECT_NEAR(r.distance, -0.2, kExact);
    EXPECT_NEAR(std::abs(r.normal.y()), 1.0, kExact);
    EXPECT_TRUE(test::consistent(r));
  }
}

TEST(AnalyticDistance, CapsuleBox) {
  PairScene s(Shape::box(1, 1, 1), Shape::capsule(0.1, 0.6));
  const Quat tilt = test::axisAngle(0.3, Vec3::UnitX());
  // The lowest point of the tilted capsule is below its lower cap centre.
  for (double gap : {0.2, 0.0, -0.05}) {
    SCOPED_TRACE(gap);
    const Vec3 c(0.1, 0.0, 0.5 + 0.3 * std::cos(0.3) + 0.1 + gap);
    const DistanceResult r = s.at(at(0, 0, 0), Pose(c, tilt));
    expectDistance(r, gap, Vec3::UnitZ(), kExact, kExact);
    expectPoint(r.pointB, c - 0.3 * (tilt * Vec3::UnitZ()) - Vec3(0, 0, 0.1), kExact);
  }
}

TEST(AnalyticDistance, SphereBoxRegions) {
  PairScene s(Shape::box(1, 1, 1), Shape::sphere(0.2));
  struct Case {
    Vec3 centre;
    double d;
    Vec3 n;
  };
  const double v = 0.2 * std::sqrt(3.0);
  const Case cases[] = {
      {{0.9, 0.1, 0.2}, 0.2, Vec3::UnitX()},                   // face
      {{0.8, 0.9, 0.0}, 0.3, Vec3(0.6, 0.8, 0.0)},             // edge
      {{0.7, 0.7, 0.7}, v - 0.2, Vec3(1, 1, 1).normalized()},  // vertex
      {{0.6, 0.0, 0.0}, -0.1, Vec3::UnitX()},                  // penetrating a face
      {{0.3, 0.1, 0.0}, -0.4, Vec3::UnitX()},                  // centre inside
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.centre.transpose());
    const DistanceResult r = s.at(at(0, 0, 0), Pose(c.centre, Quat::Identity()));
    expectDistance(r, c.d, c.n, kExact, kExact);
    expectPoint(r.pointB, c.centre - 0.2 * c.n, kExact);
  }
}

TEST(AnalyticDistance, SphereCylinderRegions) {
  PairScene s(Shape::cylinder(0.2, 0.6), Shape::sphere(0.1));
  struct Case {
    Vec3 centre;
    double d;
    Vec3 n;
  };
  const Case cases[] = {
      {{0.5, 0.0, 0.1}, 0.2, Vec3::UnitX()},        // side
      {{0.05, 0.05, 0.6}, 0.2, Vec3::UnitZ()},      // cap
      {{0.5, 0.0, 0.7}, 0.4, Vec3(0.6, 0.0, 0.8)},  // rim
      {{0.25, 0.0, 0.0}, -0.05, Vec3::UnitX()},     // penetrating the side
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.centre.transpose());
    const DistanceResult r = s.at(at(0, 0, 0), Pose(c.centre, Quat::Identity()));
    expectDistance(r, c.d, c.n, kCurved, kCurvedNormal);
    expectPoint(r.pointB, c.centre - 0.1 * c.n, 1e-5);
  }
}

// ---- degenerate, symmetric configurations (exact ties, coincident shapes) ---------------------

TEST(AnalyticDistance, DegenerateConfigurations) {
  struct Case {
    std::string name;
    Shape a, b;
    Pose pb;  // A sits at the origin, unrotated
    double d;
    Vec3 n;  // zero: not unique
  };
  const Quat axisX = test::axisAngle(M_PI / 2, Vec3::UnitY());
  const Vec3 none = Vec3::Zero();
  const Case cases[] = {
      {"same box, same pose", Shape::box(0.3, 0.2, 0.25), Shape::box(0.3, 0.2, 0.25), at(0, 0, 0),
       -0.2, none},
      {"same cylinder, same pose", Shape::cylinder(0.1, 0.3), Shape::cylinder(0.1, 0.3),
       at(0, 0, 0), -0.2, none},
      {"same capsule, same pose", Shape::capsule(0.1, 0.3), Shape::capsule(0.1, 0.3), at(0, 0, 0),
       -0.2, none},
      {"small box centred in a big one", Shape::box(1, 1, 1), Shape::box(0.2, 0.2, 0.2),
       at(0, 0, 0), -0.6, none},
      {"box stacked on a box", Shape::box(1, 1, 1), Shape::box(0.2, 0.2, 0.2), at(0, 0, 0.6), 0.0,
       Vec3::UnitZ()},
      {"cylinder standing on a box", Shape::box(1, 1, 1), Shape::cylinder(0.1, 0.3), at(0, 0, 0.65),
       0.0, Vec3::UnitZ()},
      {"cylinder lying on a box", Shape::box(1, 1, 1), Shape::cylinder(0.1, 0.3),
       at(0, 0, 0.6, axisX), 0.0, Vec3::UnitZ()},
      {"sphere on a box corner", Shape::box(1, 1, 1), Shape::sphere(0.1),
       Pose(Vec3::Constant(0.5) + 0.1 * Vec3(1, 1, 1).normalized(), Quat::Identity()), 0.0,
       Vec3(1, 1, 1).normalized()},
      {"cylinders cap on cap", Shape::cylinder(0.1, 0.3), Shape::cylinder(0.1, 0.3), at(0, 0, 0.3),
       0.0, Vec3::UnitZ()},
      {"cylinders cap into cap", Shape::cylinder(0.1, 0.3), Shape::cylinder(0.1, 0.3),
       at(0, 0, 0.25), -0.05, Vec3::UnitZ()},
      {"sphere level with a box edge", Shape::box(1, 1, 1), Shape::sphere(0.2), at(0.8, 0.9, 0.0),
       0.3, Vec3(0.6, 0.8, 0)},
      {"sphere centre on a cylinder rim", Shape::cylinder(0.1, 0.3), Shape::sphere(0.12),
       at(0.1, 0, 0.15), -0.12, none},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.name);
    PairScene s(c.a, c.b);
    const DistanceResult r = s.at(at(0, 0, 0), c.pb);
    EXPECT_NEAR(r.distance, c.d, kCurved);
    EXPECT_TRUE(test::consistent(r, 1e-7));
    if (c.n != none) {
      EXPECT_LT((r.normal - c.n).norm(), kCurvedNormal) << r.normal.transpose();
    }
  }
}

// ---- meshes: the convex hull of the vertices ----------------------------------------------------

TEST(AnalyticDistance, MeshBehavesLikeTheBoxItBounds) {
  PairScene mesh(Shape::fromMesh(test::boxMesh(Vec3(1, 1, 1))), Shape::box(0.5, 0.5, 0.5));
  PairScene box(Shape::box(1, 1, 1), Shape::box(0.5, 0.5, 0.5));
  Rng rng(3);
  for (double x : {1.2, 0.9, 0.7}) {
    const Pose pb(Vec3(x, 0.1, 0.2), test::randomRotation(rng));
    const Pose pa(Vec3(0, 0, 0), test::axisAngle(0.2, Vec3(1, 2, 3)));
    const DistanceResult rm = mesh.at(pa, pb), rb = box.at(pa, pb);
    EXPECT_NEAR(rm.distance, rb.distance, kExact) << x;
    EXPECT_LT((rm.normal - rb.normal).norm(), 1e-7) << x;
  }
}

// ---- continuity through contact -----------------------------------------------------------------

// Sweeps B along u through contact at generic orientations: the distance changes with slope
// normal . u and the normal turns smoothly, with no sign flip at contact.
void sweepThroughContact(const Shape& a, const Shape& b, uint64_t seed) {
  PairScene s(a, b);
  Rng rng(seed);
  const Pose pa(Vec3(0, 0, 0), test::randomRotation(rng));
  const Quat qb = test::randomRotation(rng);
  const Vec3 u = Vec3(rng.normal(), rng.normal(), rng.normal()).normalized();
  // Find the contact offset by bisection on the distance along u.
  double lo = 0.0, hi = 3.0;
  for (int i = 0; i < 100; ++i) {
    const double mid = 0.5 * (lo + hi);
    (s.at(pa, Pose(mid * u, qb)).distance > 0 ? hi : lo) = mid;
  }
  const double contact = 0.5 * (lo + hi);
  const double step = 1e-3;
  DistanceResult prev;
  for (int k = -20; k <= 20; ++k) {
    SCOPED_TRACE(k);
    const DistanceResult r = s.at(pa, Pose((contact + k * step) * u, qb));
    EXPECT_TRUE(test::consistent(r, 1e-6));
    if (k == 0) {
      EXPECT_NEAR(r.distance, 0.0, 1e-9);
    }
    EXPECT_EQ(r.distance > 1e-9, k > 0);
    if (k > -20) {
      EXPECT_GT(r.normal.dot(prev.normal), 0.9);  // no flip (penetration kinks may turn it)
      // The signed distance is convex in the translation of B (a maximum over directions n of
      // functions linear in it) with slope n . u: the change over a step lies between the
      // slopes at its ends. (Penetrating boxes switch normals at kinks.)
      const double change = r.distance - prev.distance;
      EXPECT_GE(change, step * prev.normal.dot(u) - 1e-9);
      EXPECT_LE(change, step * r.normal.dot(u) + 1e-9);
    }
    prev = r;
  }
}

TEST(ContactContinuity, BoxBox) {
  sweepThroughContact(Shape::box(0.4, 0.3, 0.2), Shape::box(0.2, 0.5, 0.3), 11);
}
TEST(ContactContinuity, BoxCylinder) {
  sweepThroughContact(Shape::box(0.4, 0.3, 0.2), Shape::cylinder(0.1, 0.4), 12);
}
TEST(ContactContinuity, CylinderCylinder) {
  sweepThroughContact(Shape::cylinder(0.15, 0.3), Shape::cylinder(0.1, 0.4), 13);
}
TEST(ContactContinuity, SphereSphere) {
  sweepThroughContact(Shape::sphere(0.2), Shape::sphere(0.1), 14);
}
TEST(ContactContinuity, CapsuleBox) {
  sweepThroughContact(Shape::capsule(0.1, 0.3), Shape::box(0.2, 0.5, 0.3), 15);
}
TEST(ContactContinuity, CapsuleCylinder) {
  sweepThroughContact(Shape::capsule(0.1, 0.3), Shape::cylinder(0.1, 0.4), 16);
}
TEST(ContactContinuity, MeshSphere) {
  sweepThroughContact(Shape::fromMesh(test::boxMesh(Vec3(0.3, 0.2, 0.4))), Shape::sphere(0.1), 17);
}

}  // namespace
}  // namespace lgp
