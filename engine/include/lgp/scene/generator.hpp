#pragma once
// Random tower problems like the paper's experiment (Section 5, Figure 1): N objects start on a
// large table and are to be assembled on a small one, the build site.

#include <cstdint>
#include <string>

#include "lgp/scene/scene.hpp"

namespace lgp::scene {

struct GeneratorOptions {
  int objects = 10;               // number of objects, the cup included; 1..1000
  uint64_t seed = 0;              // the one random generator's seed: same seed, same scene
  double cylinderFraction = 0.6;  // share of cylinders (radius 0.05, height 0.2)
  double blockFraction = 0.0;     // share of blocks (0.05-0.1 x 0.05-0.1 x 0.1-0.2 m)
                                  // the rest are boards (0.1-0.4 x 0.1-0.7 x 0.02 m)
  bool cup = false;               // one of the objects is a cup (radius 0.04, height 0.1) and the
                                  // objective is cup_height instead of tower
  std::string cupMesh;            // optional mesh file of the cup (stored as given)
  std::string domain;             // Scene::domain (stored as given; must not be empty)
  std::string name;               // Scene::name; empty: "random<objects>_seed<seed>"
  // How far the carriage may rise above its start (1 m above the table tops), metres, in
  // [0, 10]: a gantry's vertical travel. It bounds the tower (level 1's reach bound; the bound of
  // the pieces counts only the column that fits under it, levels::rewardBound).
  double reach = kDefaultReach;
  static constexpr double kDefaultReach = 2.5;

  bool IsValid(std::string* why) const;
};

/// A random tower problem. Kinds: round(fraction * number of non-cup objects) cylinders and
/// blocks, the rest boards, in a shuffled order. Sizes are drawn uniformly and rounded to 1 mm;
/// every object stands upright, boards lie flat, all axis-aligned. The objects are shelf-packed
/// in rows with at least 1 cm between footprints and seeded jitter, on a large table sized to fit
/// them (top at z = 0.6 m); the build site is a 0.6 x 0.6 m table beside it. The robot is
/// paperRobot() over both tables, its carriage 1 m above them, able to descend 0.8 m and to rise
/// by `reach` whatever the pieces (the default 2.5 m: the gripper's point then gets at most 2.68
/// m above the tables with the arm hanging down, and level 1's outer reach bound allows 3.88 m,
/// the arm pointing up); the planner seed is the generator's seed. Uses
/// lgp::Rng only: the same options give the same scene, and writeScene the same bytes. Options must
/// be valid.
Scene generateTowerProblem(const GeneratorOptions& options);

}  // namespace lgp::scene
