#pragma once
// Snapshot bodies -> the renderer's DrawList: one item per table and object of the snapshot's
// model at one configuration (a pose per body), coloured by kind, the picked body highlighted,
// a set of flagged bodies in red (the explain list's, a body that fell), optionally a second
// configuration overlaid as ghosts and the robot's link shapes; and the playback's lines: trails
// of a clip and the closest pairs of its current frame.

#include <functional>
#include <string>
#include <vector>

#include "lgp/core/motion_record.hpp"
#include "lgp/planner/snapshot.hpp"
#include "lgp/render/draw_list.hpp"
#include "lgp/ui/clip.hpp"

namespace lgp::ui {

/// Linear RGBA of a body kind: "table", "block", "cylinder", "board", "cup" (grey otherwise).
Eigen::Vector4f kindColour(const std::string& kind);

/// Resolves a mesh file to a DrawItem::mesh id (-1: draw the body's primitive instead).
using MeshLookup = std::function<int(const std::string& file)>;

struct SceneDrawOptions {
  int selectedBody = -1;            // index into the model's bodies drawn Style::kSelected, -1 none
  std::vector<int> highlight;       // model bodies drawn Style::kFlagged (over the selection)
  std::vector<int> highlightLinks;  // robot links (RobotModel::links indices) drawn kFlagged
  // A second configuration (a pose per body) drawn as ghosts where it differs from `poses` by
  // more than ghostTolerance (metres, or that much rotation), so unmoved bodies do not z-fight.
  const std::vector<Pose>* ghost = nullptr;
  double ghostTolerance = 1e-3;
  // The robot's shapes at these world poses (robotShapePoses: one per RobotModel::shapes entry);
  // null or a vector of another size: no robot.
  const std::vector<Pose>* robot = nullptr;
  // The ghost's robot (its clip's frame), drawn translucent like the ghost bodies, not picked.
  const std::vector<Pose>* ghostRobot = nullptr;
};

/// Linear RGBA of the robot's links: a grey metal, bluish and darker than any body kind (the
/// table is brown, unknown kinds a neutral light grey), two shades alternating link by link so
/// the joints read.
Eigen::Vector4f robotColour(int link);

/// DrawItem::id of robot shape `shape` in a scene draw list (after the bodies and their ghosts),
/// and back: the robot shape of an item id, -1 when it is not one.
int robotItemId(const planner::SceneModel& model, int shape);
int robotShapeOfItem(const planner::SceneModel& model, int id);

/// The draw list of the model's bodies at `poses` (one per body): item ids are body indices
/// (ghost items: model.size() + index; robot shapes: robotItemId).
render::DrawList sceneDrawList(const planner::SceneModel& model, const std::vector<Pose>& poses,
                               const SceneDrawOptions& options, const MeshLookup& meshes);

/// Colour of a closest pair against its margin: red below the margin (penetrating included),
/// orange within the margin + 1 cm, green farther.
Eigen::Vector4f contactColour(double distance, double margin);

/// The trails of `clip` drawn into `list`: the hand's path (Clip::hand) and every moved body's
/// centre path (Clip::movedBodies), each whole and faint, the part travelled up to `sample`
/// bright. Nothing for an empty clip.
/// The indices of `path` a polyline needs to stay within `tolerance` (metres) of every point of
/// it: the first and the last, and the farthest one between recursively (Douglas-Peucker,
/// iterative). Trails draw these.
std::vector<int> simplifyPolyline(const std::vector<Vec3>& path, double tolerance);

void addTrails(render::DrawList& list, const planner::SceneModel& model, const Clip& clip,
               const ClipSample& sample);

/// One segment per pair between its witness points, drawn on top, coloured by contactColour,
/// with a small cross at each point (a penetrating pair's points nearly coincide).
void addContactMarkers(render::DrawList& list, const std::vector<ClosestPair>& pairs);

}  // namespace lgp::ui
