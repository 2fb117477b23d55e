#pragma once
// The geometric reading of a final symbolic state (paper 4.1, "state symbols define kinematics"):
// which body rests on which, and which objects the plan placed (movable). Level 1 builds the
// effective end space from it; the logic layer derives it from (supports X Y) and (movable Y).
//
// Bodies are numbered tables first (scene order), then objects (scene order).

#include <string>
#include <vector>

#include "lgp/scene/scene.hpp"

namespace lgp::levels {

struct Structure {
  int numTables = 0;
  // Per body, the bodies it rests on. For a placed object the first one is its kinematic parent
  // (its transXYPhi joint lives on that supporter's top face); tables rest on nothing.
  std::vector<std::vector<int>> supporters;
  // Per body: placed by the plan (the symbol `movable`): its end pose is free on its support.
  std::vector<char> placed;

  int numBodies() const { return static_cast<int>(supporters.size()); }
  bool isTable(int body) const { return body < numTables; }
  int objectIndex(int body) const { return body - numTables; }  // index into Scene::objects
  /// Bodies resting directly on `body`.
  std::vector<int> supported(int body) const;
  /// Bodies above `body` (resting on it directly or through others), without itself.
  std::vector<int> above(int body) const;
};

/// Body index of a named table or object, -1 if none.
int bodyIndex(const scene::Scene& scene, const std::string& name);
/// Name of a body.
const std::string& bodyName(const scene::Scene& scene, int body);

/// The initial structure of a scene: every object on its `on`, nothing placed.
Structure initialStructure(const scene::Scene& scene);

/// Checks a structure against its scene: sizes, indices in range, placed objects have
/// supporters, no cycles, tables are not placed. Throws std::invalid_argument saying what is
/// wrong (a programmer error: the logic layer produces structures).
void validateStructure(const scene::Scene& scene, const Structure& s);

/// Depth of every body in the construction on the build site: the build table 0, an object
/// 1 + the largest depth of its supporters when all of them are in the construction, else -1
/// (not part of it, e.g. still on the large table).
std::vector<int> constructionDepths(const scene::Scene& scene, const Structure& s);

/// Bodies in an order where every body comes after its supporters.
std::vector<int> supportOrder(const Structure& s);

}  // namespace lgp::levels
