// The bound of the tower objectives that a scene's pieces allow (levels/bound.hpp): the
// alternating column, the cup's highest seat, the rewards of both objectives.
#include "lgp/levels/bound.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <utility>
#include <vector>

#include "lgp/scene/generator.hpp"

namespace lgp::levels {
namespace {

scene::Object piece(scene::ObjectKind kind, double height) {
  scene::Object o;
  o.kind = kind;
  o.size = kind == scene::ObjectKind::kCylinder || kind == scene::ObjectKind::kCup
               ? Vec3(0.05, height, 0)
               : Vec3(0.1, 0.1, height);
  return o;
}

scene::Scene generated(int objects, uint64_t seed,
                       double reach = scene::GeneratorOptions::kDefaultReach) {
  scene::GeneratorOptions g;
  g.objects = objects;
  g.seed = seed;
  g.reach = reach;
  g.domain = std::string(LGP_SOURCE_DIR) + "/assets/domains/tower.pddl";
  return scene::generateTowerProblem(g);
}

TEST(RewardBound, AlternatingColumnOfThePieces) {
  using K = scene::ObjectKind;
  scene::Scene s;
  // 3 pillars (a cylinder of 0.2, blocks of 0.15 and 0.12), boards of 0.02 and 0.03, a cup
  s.objects = {piece(K::kCylinder, 0.2), piece(K::kBlock, 0.15), piece(K::kBlock, 0.12),
               piece(K::kBoard, 0.02),   piece(K::kBoard, 0.03), piece(K::kCup, 0.1)};
  s.objective.type = scene::ObjectiveType::kCupHeight;
  RewardBound b = rewardBound(s);
  EXPECT_EQ(b.pillars, 3);
  EXPECT_EQ(b.boards, 2);
  EXPECT_EQ(b.blocks, 2);
  // pillar, board, pillar, board, block: 2 min(3, 2) + 1 = 5 levels, the cup on the block: 6
  EXPECT_EQ(b.depth, 6);
  // the cup on cyl 0.2 + board 0.03 + block 0.15 + board 0.02 + block 0.12 = 0.52 m
  EXPECT_NEAR(b.height, 0.52, 1e-12);
  EXPECT_NEAR(b.reward, 50 * 0.52, 1e-9);
  // without blocks the cup needs a board on top: cylinders 0.2 and boards 0.02, 0.03
  s.objects = {piece(K::kCylinder, 0.2), piece(K::kCylinder, 0.2), piece(K::kCylinder, 0.2),
               piece(K::kBoard, 0.02),   piece(K::kBoard, 0.03),   piece(K::kCup, 0.1)};
  b = rewardBound(s);
  EXPECT_NEAR(b.height, 0.45, 1e-12);  // 2 x (0.2) + 0.02 + 0.03
  EXPECT_EQ(b.depth, 5);               // c b c b cup (c b c b c leaves the cup no seat)
  // tower objective: 10 x depth + 0.2 (pillars + 4 boards + cup)
  s.objective.type = scene::ObjectiveType::kTower;
  b = rewardBound(s);
  EXPECT_NEAR(b.reward, 10 * 5 + 0.2 * (3 + 8 + 1), 1e-9);
  // more boards than pillars: the column ends on a board, 2 P
  s.objects = {piece(K::kCylinder, 0.2), piece(K::kBoard, 0.02), piece(K::kBoard, 0.02),
               piece(K::kBoard, 0.02)};
  EXPECT_EQ(rewardBound(s).depth, 2);
  EXPECT_EQ(rewardBound(s).height, 0.0);  // no cup
}

// The generated problems of the issue: 60 % cylinders, the rest boards: 2 B + 1 levels, as far
// as the carriage's 2.5 m rise lets the column grow (at 50 objects 34 levels, 3.74 m of the 3.88
// m that level 1's reach bound allows above the build table; 41 with a 10 m rise).
TEST(RewardBound, GeneratedProblems) {
  for (const auto& [n, depth] : {std::pair{8, 7}, {12, 11}, {20, 17}, {30, 25}, {50, 34}}) {
    EXPECT_EQ(rewardBound(generated(n, 100)).depth, depth) << n << " objects";
  }
  const RewardBound tall = rewardBound(generated(50, 100, 10.0));
  EXPECT_EQ(tall.depth, 41);
  EXPECT_EQ(tall.unreachable, 0);
  const RewardBound b = rewardBound(generated(50, 100));
  EXPECT_NEAR(b.heightBudget, 3.88, 1e-9);
  EXPECT_LT(b.reward, tall.reward);
}

// The reach decides what counts: the column's top under the highest point the end effector
// reaches, and only the pieces it can take where they stand.
TEST(RewardBound, CountsOnlyWhatTheRobotReaches) {
  scene::Scene s = generated(20, 100, 0.0);
  // No rise: the gripper's point reaches 1.38 m above the build table (carriage 1 m above it,
  // the arm pointing up from its joint 0.05 m below: 0.6 m of links less the hand's 0.17 m).
  RewardBound b = rewardBound(s);
  EXPECT_NEAR(b.heightBudget, 1.38, 1e-9);
  const RewardBound free = rewardBound(generated(20, 100, 10.0));
  EXPECT_LT(b.depth, free.depth);
  // The lowest column of b.depth levels fits, one more does not.
  std::vector<double> pillars, boards;
  for (const scene::Object& o : s.objects)
    (o.kind == scene::ObjectKind::kBoard ? boards : pillars).push_back(o.height());
  std::sort(pillars.begin(), pillars.end());
  std::sort(boards.begin(), boards.end());
  auto lowest = [&](int len) {
    double h = 0;
    for (int i = 0; i < (len + 1) / 2; ++i) h += pillars[i];
    for (int i = 0; i < len / 2; ++i) h += boards[i];
    return h;
  };
  EXPECT_LE(lowest(b.depth), b.heightBudget);
  EXPECT_GT(lowest(b.depth + 1), b.heightBudget);
  // A piece beyond the carriage's range in x is not counted.
  scene::Scene far = generated(12, 100);
  const int pillarsBefore = rewardBound(far).pillars;
  for (scene::Object& o : far.objects)
    if (o.kind == scene::ObjectKind::kCylinder) {
      o.pose.pos.x() -= 10.0;
      break;
    }
  const RewardBound f = rewardBound(far);
  EXPECT_EQ(f.unreachable, 1);
  EXPECT_EQ(f.pillars, pillarsBefore - 1);
}

}  // namespace
}  // namespace lgp::levels
