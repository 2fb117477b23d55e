#pragma once
// The upper bound of the tower objectives that the pieces of a scene allow (issue #10): the
// search stops when it reaches it, and the benchmarks report depth and reward against it.
//
// Pillars (cylinders, blocks) stand on the build table or on a board, boards on pillars, the cup
// on a board or a block (assets/domains/tower.pddl). Every chain from a top piece down to the
// build table therefore alternates pillar, board, pillar, ...: the deepest structure is a single
// column of alternating pillars and boards, depth 2 min(P, B) + [P > B] with P pillars and B
// boards (one more for a cup on top), and the cup sits highest on such a column that ends on a
// board or a block. With a robot whose reach is bounded (levels::reachOf), only the pieces whose
// tops it reaches where they stand count, and the column (the cup on it) must keep its top
// within the highest point the end effector reaches: its lowest version, the shortest pillars
// and the thinnest boards, decides the depth. The geometry (footprints, stability) and the
// reach's details may still allow less: the bound is an outer one.

#include <limits>

#include "lgp/scene/scene.hpp"

namespace lgp::levels {

struct RewardBound {
  int pillars = 0;  // cylinders and blocks of the scene
  int boards = 0;
  int blocks = 0;  // of the pillars
  bool cup = false;
  int unreachable = 0;  // pieces (the cup included) outside the robot's reach, not counted
  // How high above the build table's top the end effector reaches (metres; infinite without
  // a bounded reach): the top of the column, and the cup's top, stay below it.
  double heightBudget = std::numeric_limits<double>::infinity();
  int depth = 0;        // the greatest depth of any structure (levels; the cup counts as one)
  int piecesDepth = 0;  // the same for the counted pieces without the height budget
  double height = 0.0;  // the highest the cup's bottom can sit above the build table, metres
                        // (0 without a cup or without a board or block to carry it)
  // Upper bound of r under the scene's objective: tower, depthReward x depth + supportReward x
  // (pillars + 4 boards + cup) (every piece in the construction, each board on two pillars:
  // not reachable together with the depth, but never exceeded); cup_height, heightReward x
  // height (reached by the column of the tallest pillars and thickest boards).
  double reward = 0.0;
};

/// The bound of `scene`'s pieces under its objective (the scene must be valid).
RewardBound rewardBound(const scene::Scene& scene);

}  // namespace lgp::levels
