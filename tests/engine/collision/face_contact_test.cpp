// Face contact: a shape resting flat on another's face, exactly touching, one ulp either side,
// and +-1e-12 ... +-1e-4 m from it. The signed distance must be the gap (continuous through
// contact) and the normal the face normal; the Jacobian must be that of the gap. The reported
// case (issue #14): a table top (box 0.95 x 1.09 x 0.05) with a cylinder standing on it gave
// -0.465 m.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "collision_fixtures.hpp"
#include "lgp/geom/shape.hpp"
#include "support/finite_difference.hpp"

namespace lgp {
namespace {

using geom::Shape;

// A lower shape whose top face is at z = top, and an upper shape whose bottom face is at
// z = bottomOffset below its centre, both axis-aligned (up to a turn about z).
struct FaceCase {
  std::string name;
  Shape lower;
  Vec3 lowerCentre;
  Shape upper;
  double upperHalfHeight = 0.0;  // metres: upper centre minus its bottom face
  double top = 0.0;              // z of the lower shape's top face, metres
  std::vector<Vec2> offsets;     // upper centre (x, y) positions over the face, metres
};

std::vector<FaceCase> faceCases() {
  const Shape table = Shape::box(0.95, 1.09, 0.05);
  const Vec3 tableCentre(0, 0, 0.575);
  // Offsets reach to within a few mm of the face's edges (the upper shape stays on the face).
  const std::vector<Vec2> onTable = {{-0.3372, -0.1458}, {0, 0},       {0.3, 0.4},
                                     {-0.42, 0.49},      {0.41, -0.3}, {0.1234, -0.4876}};
  const std::vector<Vec2> onDisc = {{0, 0}, {0.1, 0}, {-0.07, 0.12}, {0.05, -0.16}};
  return {
      {"cylinder_on_box", table, tableCentre, Shape::cylinder(0.05, 0.2), 0.1, 0.6, onTable},
      {"box_on_box", table, tableCentre, Shape::box(0.08, 0.1, 0.3), 0.15, 0.6, onTable},
      {"cylinder_on_cylinder", Shape::cylinder(0.25, 0.1), Vec3(0.2, -0.1, 0.05),
       Shape::cylinder(0.04, 0.12), 0.06, 0.1, onDisc},
      {"box_on_cylinder", Shape::cylinder(0.25, 0.1), Vec3(0.2, -0.1, 0.05),
       Shape::box(0.06, 0.05, 0.1), 0.05, 0.1, onDisc},
      {"mesh_on_box", table, tableCentre, Shape::fromMesh(test::boxMesh(Vec3(0.07, 0.09, 0.2))),
       0.1, 0.6, onTable},
      {"cylinder_on_mesh", Shape::fromMesh(test::boxMesh(Vec3(0.95, 1.09, 0.05))), tableCentre,
       Shape::cylinder(0.05, 0.2), 0.1, 0.6, onTable},
  };
}

const double kGaps[] = {0.0, 1e-12, -1e-12, 1e-9, -1e-9, 1e-6, -1e-6, 1e-4, -1e-4};

double tolerance(double gap) { return 1e-6 + 1e-3 * std::abs(gap); }

// The normal must be the face normal to within this (radians): curved shapes get ~1e-6.
constexpr double kNormalTolerance = 1e-5;

// Upper pose for a case, offset and gap; `turn` rotates the upper shape about z.
Pose upperPose(const FaceCase& c, const Vec2& xy, double gap, double turn) {
  return Pose(
      Vec3(c.lowerCentre.x() + xy.x(), c.lowerCentre.y() + xy.y(), c.top + c.upperHalfHeight + gap),
      test::axisAngle(turn, Vec3::UnitZ()));
}

// Both orders (upper as B: normal +z; upper as A: normal -z), the upper shape turned by 0 and
// 90 degrees about z, and the whole scene turned by 90 degrees about z (the face edges then
// run along the other axes).
TEST(FaceContact, DistanceIsTheGapAndNormalTheFaceNormal) {
  const Quat sceneTurn = test::axisAngle(M_PI / 2, Vec3::UnitZ());
  for (const FaceCase& c : faceCases()) {
    test::PairScene lowerFirst(c.lower, c.upper);
    test::PairScene upperFirst(c.upper, c.lower);
    for (const Vec2& xy : c.offsets) {
      for (double turn : {0.0, M_PI / 2}) {
        for (bool turnScene : {false, true}) {
          for (double gap : kGaps) {
            Pose lower(c.lowerCentre, Quat::Identity());
            Pose upper = upperPose(c, xy, gap, turn);
            if (turnScene) {
              lower = Pose(sceneTurn * lower.pos, sceneTurn * lower.rot);
              upper = Pose(sceneTurn * upper.pos, sceneTurn * upper.rot);
            }
            const std::string where = c.name + " at (" + std::to_string(xy.x()) + ", " +
                                      std::to_string(xy.y()) + "), turn " + std::to_string(turn) +
                                      (turnScene ? ", scene turned" : "") + ", gap " +
                                      std::to_string(gap * 1e6) + " um";
            SCOPED_TRACE(where);
            const collision::DistanceResult r = lowerFirst.at(lower, upper);
            EXPECT_NEAR(r.distance, gap, tolerance(gap));
            EXPECT_LT((r.normal - Vec3::UnitZ()).norm(), kNormalTolerance)
                << "normal " << r.normal.transpose();
            EXPECT_TRUE(test::consistent(r));
            const collision::DistanceResult s = upperFirst.at(upper, lower);
            EXPECT_NEAR(s.distance, gap, tolerance(gap));
            EXPECT_LT((s.normal + Vec3::UnitZ()).norm(), kNormalTolerance)
                << "normal " << s.normal.transpose();
            EXPECT_TRUE(test::consistent(s));
          }
        }
      }
    }
  }
}

// The reported table case itself, and its continuity in the height of the cylinder over a
// range of micrometres either side of contact (the distance is the height minus 0.6).
TEST(FaceContact, CylinderOnTableIsContinuousThroughContact) {
  test::PairScene scene(Shape::box(0.95, 1.09, 0.05), Shape::cylinder(0.05, 0.2));
  const Pose table(Vec3(0, 0, 0.575), Quat::Identity());
  for (int i = -20; i <= 20; ++i) {
    const double gap = i * 0.25e-6;
    const collision::DistanceResult r =
        scene.at(table, Pose(Vec3(-0.3372, -0.1458, 0.7 + gap), Quat::Identity()));
    EXPECT_NEAR(r.distance, gap, 1e-8) << "gap " << gap;
    EXPECT_LT((r.normal - Vec3::UnitZ()).norm(), kNormalTolerance)
        << "gap " << gap << ": normal " << r.normal.transpose();
  }
}

// Exact contact and one unit in the last place either side (penetration at rounding level) over
// a grid of 25 x 25 offsets across the table, the upper shape turned 0 and 0.7 rad: the far-face
// answers came at 2-7% of such offsets.
TEST(FaceContact, RoundingLevelContactOverAGridOfOffsets) {
  const Shape table = Shape::box(0.95, 1.09, 0.05);
  const Shape uppers[] = {Shape::cylinder(0.05, 0.2), Shape::cylinder(0.3, 0.2),
                          Shape::box(0.08, 0.1, 0.2),
                          Shape::fromMesh(test::boxMesh(Vec3(0.07, 0.09, 0.2)))};
  for (const Shape& upper : uppers) {
    test::PairScene scene(table, upper);
    for (double z : {0.7, std::nextafter(0.7, 1.0), std::nextafter(0.7, 0.0)}) {
      int wrong = 0;
      for (int i = 0; i <= 24; ++i) {
        for (int j = 0; j <= 24; ++j) {
          for (double turn : {0.0, 0.7}) {
            const Vec3 centre(-0.36 + 0.03 * i, -0.42 + 0.035 * j, z);
            const collision::DistanceResult r =
                scene.at(Pose(Vec3(0, 0, 0.575), Quat::Identity()),
                         Pose(centre, test::axisAngle(turn, Vec3::UnitZ())));
            const bool ok = std::abs(r.distance) <= 1e-9 &&
                            (r.normal - Vec3::UnitZ()).norm() < kNormalTolerance;
            if (!ok && ++wrong <= 3)
              ADD_FAILURE() << geom::shapeTypeName(upper.type) << " at " << centre.transpose()
                            << ", turn " << turn << ": distance " << r.distance << ", normal "
                            << r.normal.transpose();
          }
        }
      }
      EXPECT_EQ(wrong, 0) << geom::shapeTypeName(upper.type) << " at height " << z;
    }
  }
}

// The distance is smooth in the translations, through contact too: its Jacobian w.r.t. both
// shapes' positions is (0, 0, -1, 0, 0, 1) by finite differences (the distance is the gap).
// Rotations about x or y are a kink at face contact (an edge dips), so they are not compared.
TEST(FaceContact, JacobianOfTranslationsMatchesFiniteDifferences) {
  for (const FaceCase& c : faceCases()) {
    test::PairScene scene(c.lower, c.upper);
    for (const Vec2& xy : c.offsets) {
      for (double gap : {0.0, 1e-4, -1e-4, 1e-3, -1e-3}) {
        SCOPED_TRACE(c.name + " gap " + std::to_string(gap));
        const VecX q0 = test::PairScene::configuration(Pose(c.lowerCentre, Quat::Identity()),
                                                       upperPose(c, xy, gap, 0.3));
        const collision::DistanceResult r = scene.at(q0);
        const MatX J = scene.jacobian(r);
        const int translation[] = {0, 1, 2, 7, 8, 9};
        MatX analytic(1, 6), expected(1, 6);
        expected << 0, 0, -1, 0, 0, 1;
        for (int k = 0; k < 6; ++k) analytic(0, k) = J(0, translation[k]);
        VecX x0(6);
        for (int k = 0; k < 6; ++k) x0[k] = q0[translation[k]];
        const MatX numeric = test::numericJacobian(
            [&](const VecX& x) {
              VecX q = q0;
              for (int k = 0; k < 6; ++k) q[translation[k]] = x[k];
              return VecX::Constant(1, scene.at(q).distance);
            },
            x0, 1e-6);
        EXPECT_TRUE(test::jacobianNear(numeric, expected, 1e-4));
        EXPECT_TRUE(test::jacobianNear(analytic, expected, 1e-5));
      }
    }
  }
}

// The cup's mesh (assets/meshes/cup.obj: a hull of 130 vertices, its bottom a ring of coplanar
// ones) resting on a board, tilted by about 1e-9 rad: poses from a level-3 path of tower12 in
// the workbench's tests. There FCL's expandPolytope, on a visible patch that rounding made
// inconsistent, freed an edge that a face it kept still named, and the next EPA step read it
// (ThreadSanitizer reported the heap-use-after-free). In the release build these poses break
// the polytope the same way (a face names an edge whose two faces are others); epa() now checks
// the polytope after each expansion and ends the query there, and the fallback answers:
// touching, normal +z. (Whether the polytope breaks depends on rounding: other builds may take
// another path on these poses.)
TEST(FaceContact, CupMeshOnABoardWhereFclsEpaBreaksItsPolytope) {
  test::PairScene s(Shape::box(0.4, 0.3, 0.02),
                    Shape::fromMesh(geom::loadMesh(LGP_SOURCE_DIR "/assets/meshes/cup.obj")));
  const Pose board(Vec3(0.45, 0.35, 0.61), Quat::Identity());
  const Pose cups[] = {
      Pose(Vec3(0.4500000023947211, 0.35000000044599161, 0.66999996380047699),
           Quat(1.0000000000000002, 1.0033078816653594e-09, -6.7411159521483559e-10,
                -3.2072207086300542e-11)),
      Pose(Vec3(0.45000000265179962, 0.35000000052901747, 0.66999996378413607),
           Quat(1, 9.8341249081434003e-10, -6.0929305141484117e-10, -3.1175775069142153e-11)),
      Pose(Vec3(0.45000000250929351, 0.35000000100581219, 0.66999996361240644),
           Quat(1, 8.7329958998583712e-10, -6.6183769311147556e-10, -3.4128917140302528e-11)),
  };
  for (Pose cup : cups) {
    cup.rot.normalize();
    const collision::DistanceResult r = s.at(board, cup);
    const double gap = cup.pos.z() - 0.67;  // the cup's bottom is 0.05 m below its centre
    EXPECT_NEAR(r.distance, gap, 1e-6);
    EXPECT_NEAR(r.normal.z(), 1.0, 1e-4);
    EXPECT_TRUE(r.pointA.allFinite() && r.pointB.allFinite());
  }
}

}  // namespace
}  // namespace lgp
