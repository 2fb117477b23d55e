// The random tower problem generator: the paper's mix, valid scenes, same seed same bytes.
#include "lgp/scene/generator.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <optional>

#include "lgp/scene/overlap.hpp"
#include "scene_test_util.hpp"

namespace lgp::scene {
namespace {

using test::shippedScene;
using test::sourcePath;

GeneratorOptions options(int objects, uint64_t seed) {
  GeneratorOptions o;
  o.objects = objects;
  o.seed = seed;
  o.domain = sourcePath("tests/data/domains/tower.pddl");
  return o;
}

size_t count(const Scene& s, ObjectKind k) { return s.objectsOfKind(k).size(); }

TEST(Generator, SameSeedSameBytesDifferentSeedsDiffer) {
  const std::string a = writeScene(generateTowerProblem(options(30, 7)));
  EXPECT_EQ(writeScene(generateTowerProblem(options(30, 7))), a);
  EXPECT_NE(writeScene(generateTowerProblem(options(30, 8))), a);
  GeneratorOptions blocks = options(30, 7);
  blocks.blockFraction = 0.2;
  EXPECT_EQ(writeScene(generateTowerProblem(blocks)), writeScene(generateTowerProblem(blocks)));
}

// assets/scenes/random100.yaml is `lgp gen --objects 100 --seed 1`: the generator still makes
// exactly those bytes.
TEST(Generator, ShippedRandom100IsReproduced) {
  GeneratorOptions o = options(100, 1);
  o.domain = sourcePath("assets/domains/tower.pddl");
  const std::string path = shippedScene("random100");
  EXPECT_EQ(writeScene(generateTowerProblem(o), path), readFile(path));
}

TEST(Generator, KindsFollowTheFractions) {
  Scene s = generateTowerProblem(options(10, 1));
  EXPECT_EQ(count(s, ObjectKind::kCylinder), 6u);  // the paper's 60 %
  EXPECT_EQ(count(s, ObjectKind::kBoard), 4u);
  EXPECT_EQ(count(s, ObjectKind::kBlock), 0u);
  EXPECT_EQ(s.objective.type, ObjectiveType::kTower);
  GeneratorOptions o = options(10, 1);
  o.cylinderFraction = 0.5;
  o.blockFraction = 0.3;
  s = generateTowerProblem(o);
  EXPECT_EQ(count(s, ObjectKind::kCylinder), 5u);
  EXPECT_EQ(count(s, ObjectKind::kBlock), 3u);
  EXPECT_EQ(count(s, ObjectKind::kBoard), 2u);
  o.cup = true;  // the cup is one of the ten
  s = generateTowerProblem(o);
  EXPECT_EQ(s.objects.size(), 10u);
  EXPECT_EQ(count(s, ObjectKind::kCup), 1u);
  EXPECT_EQ(count(s, ObjectKind::kCylinder), 5u);  // round(0.5 * 9)
  EXPECT_EQ(s.objective.type, ObjectiveType::kCupHeight);
  EXPECT_EQ(s.objective.cup, "cup");
  o = options(1, 1);
  o.cup = true;
  EXPECT_EQ(generateTowerProblem(o).objects[0].kind, ObjectKind::kCup);
  o.cylinderFraction = 0.5;
  o.blockFraction = 0.5;  // both shares round up: 3 + 3 of 5 is capped at 5
  o.cup = false;
  o.objects = 5;
  s = generateTowerProblem(o);
  EXPECT_EQ(count(s, ObjectKind::kCylinder) + count(s, ObjectKind::kBlock), 5u);
}

TEST(Generator, SizesAreThePapersRanges) {
  GeneratorOptions o = options(300, 3);
  o.cylinderFraction = 0.4;
  o.blockFraction = 0.3;
  const Scene s = generateTowerProblem(o);
  for (const Object& x : s.objects) {
    switch (x.kind) {
      case ObjectKind::kCylinder:
        EXPECT_EQ(x.size, Vec3(0.05, 0.2, 0));
        break;
      case ObjectKind::kBoard:
        EXPECT_GE(x.size.x(), 0.1);
        EXPECT_LE(x.size.x(), 0.4);
        EXPECT_GE(x.size.y(), 0.1);
        EXPECT_LE(x.size.y(), 0.7);
        EXPECT_EQ(x.size.z(), 0.02);
        break;
      case ObjectKind::kBlock:
        EXPECT_GE(x.size.x(), 0.05);
        EXPECT_LE(x.size.x(), 0.1);
        EXPECT_GE(x.size.y(), 0.05);
        EXPECT_LE(x.size.y(), 0.1);
        EXPECT_GE(x.size.z(), 0.1);
        EXPECT_LE(x.size.z(), 0.2);
        break;
      case ObjectKind::kCup:
        break;
    }
    EXPECT_EQ(x.pose.rot.coeffs(), Quat::Identity().coeffs());  // boards lie flat, axis-aligned
    EXPECT_EQ(x.on, "table");
    EXPECT_EQ(std::round(x.size.x() * 1000) / 1000, x.size.x());  // millimetres
  }
}

// validateScene checks supports (bottom on the top face, centre over it) and that no two
// footprints on the table intersect: the packing must satisfy it for any size and seed.
TEST(Generator, ScenesAreValidForAnySizeAndSeed) {
  for (int n : {1, 2, 3, 10, 29, 100, 1000})
    for (uint64_t seed : {0ull, 1ull, 42ull}) {
      GeneratorOptions o = options(n, seed);
      o.blockFraction = seed == 42 ? 0.3 : 0.0;
      o.cup = seed == 1;
      const Scene s = generateTowerProblem(o);
      EXPECT_EQ(static_cast<int>(s.objects.size()), n);
      EXPECT_NO_THROW(validateScene(s)) << n << " objects, seed " << seed;
      EXPECT_EQ(s.buildSite().name, "build_table");
      EXPECT_EQ(s.robotCoordinates(), 15);
      // The carriage's range covers both tables.
      const RobotLink& base = s.robot[0];
      for (const Table& t : s.tables)
        for (double sx : {-0.5, 0.5})
          for (double sy : {-0.5, 0.5}) {
            const Vec3 corner = t.pose.pos + Vec3(sx * t.size.x(), sy * t.size.y(), 0);
            const Vec3 offset = corner - base.origin.pos;
            EXPECT_GE(offset.x(), base.lower[0]);
            EXPECT_LE(offset.x(), base.upper[0]);
            EXPECT_GE(offset.y(), base.lower[1]);
            EXPECT_LE(offset.y(), base.upper[1]);
          }
      // The build site stands beside the big table, not inside it.
      const Table& big = s.tables[0];
      const Table& site = s.buildSite();
      EXPECT_GT(site.pose.pos.x() - site.size.x() / 2, big.pose.pos.x() + big.size.x() / 2);
    }
}

// The arm hanging down reaches below the top of a 0.2 m piece: a carriage that started over the
// big table had its gripper inside the piece under it (`lgp gen --objects 1 --seed 60`, and 7 of
// 300 scenes of 1-60 objects), so every path of levels 2 and 3 began inside it. It starts over
// the gap between the tables.
TEST(Generator, TheRobotStartsClearOfEveryPiece) {
  for (int n : {1, 2, 3, 40})
    for (uint64_t seed = 0; seed < (n < 40 ? 100u : 5u); ++seed) {
      GeneratorOptions o = options(n, seed);
      o.blockFraction = seed % 2 ? 0.4 : 0.0;  // blocks up to 0.2 m tall too
      const Scene s = generateTowerProblem(o);
      const std::optional<RobotOverlap> overlap = robotOverlapAtStart(s);
      EXPECT_FALSE(overlap) << n << " objects, seed " << seed << ": '"
                            << s.robot[static_cast<size_t>(overlap->link)].name << "' in '"
                            << overlap->other << "' by " << overlap->depth;
    }
}

TEST(Generator, TableGrowsWithTheObjectsAndStaysCompact) {
  const Scene small = generateTowerProblem(options(10, 5));
  const Scene large = generateTowerProblem(options(100, 5));
  const Vec3 a = small.tables[0].size, b = large.tables[0].size;
  EXPECT_LT(a.x() * a.y(), b.x() * b.y());
  // Footprints (+ clearance) fill a good part of the table; it is roughly square.
  double area = 0;
  for (const Object& o : large.objects)
    area += o.isRound() ? 4 * o.radius() * o.radius() : o.size.x() * o.size.y();
  EXPECT_GT(area / (b.x() * b.y()), 0.35);
  EXPECT_LT(std::max(b.x(), b.y()) / std::min(b.x(), b.y()), 1.5);
}

TEST(Generator, OptionsAreValidated) {
  std::string why;
  EXPECT_TRUE(options(10, 0).IsValid(&why));
  GeneratorOptions o = options(0, 0);
  EXPECT_FALSE(o.IsValid(&why));
  EXPECT_EQ(why, "the number of objects must be in 1..1000");
  o = options(1001, 0);
  EXPECT_FALSE(o.IsValid(&why));
  o = options(10, 0);
  o.cylinderFraction = -0.1;
  EXPECT_FALSE(o.IsValid(&why));
  o.cylinderFraction = 0.7;
  o.blockFraction = 0.4;
  EXPECT_FALSE(o.IsValid(&why));
  EXPECT_EQ(why, "the cylinder and block fractions must sum to at most 1 (the rest are boards)");
  o.blockFraction = 0.3;
  EXPECT_TRUE(o.IsValid(&why));
  o.domain.clear();
  EXPECT_FALSE(o.IsValid(&why));
}

}  // namespace
}  // namespace lgp::scene
