#pragma once
// Reading the `lgp plan` document back (docs/plan-json.md): what `lgp verify` needs of it, the
// end configurations of `best` and `candidates`, as plain bodies. The JSON library stays inside
// engine/src/io.

#include <optional>
#include <string>
#include <vector>

#include "lgp/core/trajectory.hpp"
#include "lgp/planner/snapshot.hpp"
#include "lgp/search/evaluation.hpp"

namespace lgp::io {

/// One candidate of a plan document.
struct PlanCandidate {
  std::vector<std::string> actions;    // PDDL text (empty when the document has none)
  std::vector<planner::Body> objects;  // tables first, then objects, as written; world frame
  // The result of each level as written (version 2: "levels"; version 1: level 1 from the flat
  // fields). A level the document does not mention is "not requested"; the end poses of level
  // 1 are not repeated here (they are `objects`).
  search::LevelResults levels;
  std::optional<Trajectory> trajectory;  // "trajectory", when written (version 2)
};

struct PlanDocument {
  std::string path;                   // the file it was read from, for messages
  int version = 0;                    // "version": 1 or 2 (io::kPlanFormatVersion)
  std::string text;                   // the document as read, to write it again with a verification
  std::string sceneName;              // "scene_name", "" when absent
  std::optional<PlanCandidate> best;  // null when "best" is null
  std::vector<PlanCandidate> candidates;  // "candidates" (may be absent: empty)
};

/// Reads a plan document of version 1 or 2 (docs/plan-json.md: version 2 nests the levels and
/// may carry a trajectory; version 1, written before, had flat level-1 fields and is still read,
/// so that older plans can be verified). Required: "format": "lgp-plan", "version" (1 or 2),
/// "best" (an object or null) and in
/// every candidate "objects", each with "name", "kind", "shape" ({"type": "box", "size": [3
/// numbers]} or {"type": "cylinder", "radius", "height"}, optional "mesh"), "position" (3
/// numbers) and "quaternion" (4 numbers, not all 0). "mass" (kg, > 0) is optional for objects:
/// documents written before it existed get the kind's default density times the shape's volume;
/// tables are fixed whatever it says. Optional, checked where present: "levels" (each level an
/// object with a known "status" and numbers where numbers belong) and "trajectory" (consistent
/// by Trajectory::IsValid with as many bodies as "objects"). Throws lgp::InputError naming the
/// file, the line and column of a syntax error, and the field (e.g. "best.objects[3].position")
/// with what was expected.
PlanDocument readPlan(const std::string& path);
/// The same for text that is (or will be) the file `path`.
PlanDocument parsePlan(const std::string& text, const std::string& path);

}  // namespace lgp::io
