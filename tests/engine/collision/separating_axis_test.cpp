// An independent check of every signed distance, separated or penetrating, for convex shapes:
// the signed distance is the maximum over unit directions u of the gap between the shapes'
// projections on u (the separating axis theorem; in penetration the gap is minus the
// overlap). So the gap along the returned normal must equal the distance, and no direction
// may show a larger gap. Only the shapes' support functions are needed, written out here.
#include <gtest/gtest.h>

#include "collision_fixtures.hpp"

namespace lgp {
namespace {

using geom::Shape;

std::vector<std::pair<std::string, Shape>> shapes() {
  return {{"box", Shape::box(0.3, 0.2, 0.25)},
          {"cylinder", Shape::cylinder(0.1, 0.3)},
          {"sphere", Shape::sphere(0.12)},
          {"capsule", Shape::capsule(0.08, 0.25)},
          {"mesh", Shape::fromMesh(test::boxMesh(Vec3(0.25, 0.3, 0.15)))}};
}

class SeparatingAxis : public ::testing::TestWithParam<std::tuple<int, int>> {};

TEST_P(SeparatingAxis, DistanceIsTheLargestProjectionGap) {
  const auto table = shapes();
  const auto [ia, ib] = GetParam();
  const Shape& a = table[ia].second;
  const Shape& b = table[ib].second;
  const bool curved = a.type == geom::ShapeType::kCylinder || b.type == geom::ShapeType::kCylinder;
  const double tol = curved ? 1e-8 : 1e-10;
  test::PairScene s(a, b);
  Rng rng(1000 + 10 * ia + ib);
  int penetrating = 0;
  for (int trial = 0; trial < 40; ++trial) {
    const Pose pa(Vec3(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1)),
                  test::randomRotation(rng));
    const Vec3 u = Vec3(rng.normal(), rng.normal(), rng.normal()).normalized();
    const Pose pb(pa.pos + rng.uniform(0.0, 0.5) * u, test::randomRotation(rng));
    const collision::DistanceResult r = s.at(pa, pb);
    SCOPED_TRACE("trial " + std::to_string(trial) + " d " + std::to_string(r.distance));
    penetrating += r.distance < 0;
    EXPECT_TRUE(test::consistent(r, 1e-7));
    EXPECT_NEAR(test::projectionGap(a, pa, b, pb, r.normal), r.distance, tol);
    // The witnesses lie on the supporting planes orthogonal to the normal.
    EXPECT_NEAR(r.normal.dot(r.pointA), r.normal.dot(test::worldSupport(a, pa, r.normal)), tol);
    EXPECT_NEAR(r.normal.dot(r.pointB), r.normal.dot(test::worldSupport(b, pb, -r.normal)), tol);
    double best = -1e300;
    for (int k = 0; k < 300; ++k) {
      const Vec3 m = Vec3(rng.normal(), rng.normal(), rng.normal()).normalized();
      best = std::max(best, test::projectionGap(a, pa, b, pb, m));
    }
    for (double eps : {1e-1, 1e-2, 1e-3, 1e-4, 1e-5}) {
      for (int k = 0; k < 20; ++k) {
        const Vec3 m =
            (r.normal + eps * Vec3(rng.normal(), rng.normal(), rng.normal())).normalized();
        best = std::max(best, test::projectionGap(a, pa, b, pb, m));
      }
    }
    EXPECT_LE(best, r.distance + tol);
  }
  EXPECT_GT(penetrating, 5);  // both regimes are covered
  EXPECT_LT(penetrating, 35);
}

INSTANTIATE_TEST_SUITE_P(AllShapePairs, SeparatingAxis,
                         ::testing::Combine(::testing::Range(0, 5), ::testing::Range(0, 5)),
                         [](const ::testing::TestParamInfo<std::tuple<int, int>>& info) {
                           const auto table = shapes();
                           return table[std::get<0>(info.param)].first + "_" +
                                  table[std::get<1>(info.param)].first;
                         });

}  // namespace
}  // namespace lgp
