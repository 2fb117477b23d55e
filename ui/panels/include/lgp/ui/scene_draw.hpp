#pragma once
// Snapshot bodies -> the renderer's DrawList: one item per table and object, coloured by kind,
// the picked body highlighted, and optionally a second end configuration overlaid as ghosts.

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
  int selectedBody = -1;  // index into bodies drawn Style::Selected, -1 none
  // Bodies of a second configuration drawn as ghosts where they differ from `bodies` by more
  // than ghostTolerance (metres, or that much rotation), so unmoved bodies do not z-fight.
  const std::vector<planner::Body>* ghost = nullptr;
  double ghostTolerance = 1e-3;
};

/// The draw list of `bodies`: item ids are body indices (ghost items: bodies.size() + index).
render::DrawList sceneDrawList(const std::vector<planner::Body>& bodies,
                               const SceneDrawOptions& options, const MeshLookup& meshes);

}  // namespace lgp::ui
