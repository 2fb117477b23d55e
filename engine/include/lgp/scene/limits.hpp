#pragma once
// The limits of the scene reader (loadScene, parseScene) and of the meshes it loads, in one
// place. Input beyond a limit is an lgp::InputError that names the limit, the file and, where
// there is one, the line and column of the offending field.

#include <cstddef>

namespace lgp::scene {

// The largest shipped scene (random100.yaml) is 20 KB; a generated 1000-object scene ~250 KB.
inline constexpr std::size_t kMaxSceneBytes = std::size_t{16} << 20;  // bytes of a scene file

// A URDF file a scene's robot names (urdf.hpp): a Panda's is 30 KB, a humanoid's with every
// sensor and transmission a few MB.
inline constexpr std::size_t kMaxUrdfBytes = std::size_t{16} << 20;  // bytes of a URDF file

// Maps and lists inside each other: robot.links[i].shapes[j].position is 5 deep. yaml-cpp's own
// guard (about 500 levels) stops its recursive parser first for deeper text; both are reported
// with this limit.
inline constexpr int kMaxYamlNesting = 32;

// Values (scalars, maps, lists) after aliases are expanded: a few "billion laughs" aliases
// would otherwise make a tiny file walk for hours.
inline constexpr std::size_t kMaxYamlValues = 1'000'000;

// Characters of a name (scene, table, object, obstacle, link): names become PDDL objects,
// frame names, JSON keys and labels in the UI.
inline constexpr std::size_t kMaxNameLength = 128;

// Counts. The logic problem of a scene holds its tables, its objects and one depth level per
// object plus one; 2 * kMaxObjects + kMaxTables + 1 stays far below logic::kMaxObjects (8192).
inline constexpr int kMaxObjects = 2000;    // objects of a scene (lgp gen writes at most 1000)
inline constexpr int kMaxTables = 64;       // tables of a scene
inline constexpr int kMaxObstacles = 1000;  // obstacles of a scene
inline constexpr int kMaxRobotLinks = 64;   // links of the robot (a URDF's included)

// The limits of mesh files are geom::kMaxMeshBytes and geom::kMaxMeshTriangles (shape.hpp).

}  // namespace lgp::scene
