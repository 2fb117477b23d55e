#pragma once
// Snapshot bodies -> the renderer's DrawList: one item per table and object of the snapshot's
// model at one configuration (a pose per body), coloured by kind, the picked body highlighted,
// a set of flagged bodies in red (the explain list's, a body that fell), and optionally a second
// configuration overlaid as ghosts.

#include <functional>
#include <string>
#include <vector>

#include "lgp/planner/snapshot.hpp"
#include "lgp/render/draw_list.hpp"

namespace lgp::ui {

/// Linear RGBA of a body kind: "table", "block", "cylinder", "board", "cup" (grey otherwise).
Eigen::Vector4f kindColour(const std::string& kind);

/// Resolves a mesh file to a DrawItem::mesh id (-1: draw the body's primitive instead).
using MeshLookup = std::function<int(const std::string& file)>;

struct SceneDrawOptions {
  int selectedBody = -1;  // index into the model's bodies drawn Style::Selected, -1 none
  std::vector<int> highlight;  // model bodies drawn Style::Flagged (over the selection)
  // A second configuration (a pose per body) drawn as ghosts where it differs from `poses` by
  // more than ghostTolerance (metres, or that much rotation), so unmoved bodies do not z-fight.
  const std::vector<Pose>* ghost = nullptr;
  double ghostTolerance = 1e-3;
};

/// The draw list of the model's bodies at `poses` (one per body): item ids are body indices
/// (ghost items: model.size() + index).
render::DrawList sceneDrawList(const planner::SceneModel& model, const std::vector<Pose>& poses,
                               const SceneDrawOptions& options, const MeshLookup& meshes);

}  // namespace lgp::ui
