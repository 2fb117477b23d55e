#pragma once
// The limits of the plan reader (io::readPlan, io::parsePlan: `lgp verify`, the workbench's
// Open), in one place (docs/plan-json.md, "Limits"). A document beyond a limit is an
// lgp::InputError naming the file, the limit and, where there is one, the field.

#include <cstddef>

namespace lgp::io {

// `lgp plan --json` writes about 41 MB for a 100-object plan with its level-3 path (3520
// slices, written twice: in best and in its candidate), 25 MB more per other candidate with a
// path. A document that would pass the limit is written without the other candidates' paths
// (planJson, `trajectories_dropped`), so that every plan written is one that reads back.
inline constexpr std::size_t kMaxPlanBytes = std::size_t{256} << 20;  // bytes of a plan file
// Objects and arrays inside each other: candidates[i].trajectory.slices[j].bodies[k] is 6 deep.
inline constexpr int kMaxPlanNesting = 32;
// Counts per candidate (lgp gen writes at most 1000 objects; a scene holds at most 2000 objects
// and 64 tables).
inline constexpr std::size_t kMaxPlanBodies = 2064;      // objects[] of a candidate
inline constexpr std::size_t kMaxPlanSlices = 200'000;   // trajectory.slices[] (1000 objects: 80k)
inline constexpr std::size_t kMaxPlanCandidates = 1000;  // candidates[]
inline constexpr std::size_t kMaxPlanActions = 10'000;   // actions[] of a candidate
inline constexpr std::size_t kMaxRobotCoordinates = 1000;  // slices[].robot
// Text: object names as the scene reader's (scene::kMaxNameLength, 128), actions and phase
// names at most this many bytes (an action names its schema and up to 8 objects).
inline constexpr std::size_t kMaxActionText = 2048;

}  // namespace lgp::io
