#pragma once
// Where a headless picture or video looks from (`lgp-workbench --camera`): what it frames (the
// workspace of the plan, the finished tower, the whole scene) from which direction, or an
// explicit orbit pose. The framing is tight (render::Camera::fit), not a bounding sphere, so a
// slide shows the construction, not the floor around it.

#include <Eigen/Core>
#include <string>
#include <vector>

#include "lgp/render/camera.hpp"
#include "lgp/render/draw_list.hpp"

namespace lgp::ui {

struct CameraView {
  enum class Frame {
    kWorkspace,  // every body the plan moves, where it starts, along its way and where it ends,
                 // the hand along its motion, and what the moved bodies end on
    kTower,      // the bodies the plan moved and what they end on, at their end poses
    kScene,      // every body of the scene
    kPose,       // the explicit pose below, nothing fitted
  };
  Frame frame = Frame::kWorkspace;
  // Orbit direction (radians): the workbench's default three-quarter view from above unless a
  // direction was named. Azimuth 0 puts the eye on +x; elevation is above the ground plane.
  float azimuth = -0.75f, elevation = 0.6f;
  // kPose only: metres.
  float distance = 2.5f;
  Eigen::Vector3f target = Eigen::Vector3f::Zero();
};

/// Parses a --camera value: `WHAT[:DIRECTION]` with WHAT one of workspace, tower, scene and
/// DIRECTION one of three-quarter (the default), front (the eye on -y), back (+y), left (-x),
/// right (+x), top; a DIRECTION alone frames the workspace from there; or an orbit pose
/// `AZ,EL,DIST,X,Y,Z` (degrees, degrees, metres, the target in metres; DIST > 0, EL in
/// -89..89). False with the reason in `why` for anything else.
bool parseCameraView(const std::string& text, CameraView* view, std::string* why);

/// The camera that shows `points` (world, metres) from the view's direction in a viewport of
/// the given aspect, the points' projection centred and a 6 % margin left at the border; the
/// explicit pose for kPose. No points: the direction at the workbench's default distance
/// around the origin.
render::Camera cameraFor(const CameraView& view, const std::vector<Eigen::Vector3f>& points,
                         float aspect);

/// The 8 corners of every item's world bounding box, the items selected by `keep(item)`.
template <class Keep>
void addItemCorners(const render::DrawList& list, Keep keep, std::vector<Eigen::Vector3f>* out) {
  for (const render::DrawItem& item : list.items) {
    if (!keep(item)) continue;
    const render::MeshData* mesh =
        item.mesh >= 0 && item.mesh < static_cast<int>(list.meshes.size()) ? list.meshes[item.mesh]
                                                                           : nullptr;
    const render::Bounds local = render::localBounds(item, mesh);
    const Eigen::Affine3f T = item.pose();
    for (int corner = 0; corner < 8; ++corner) {
      Eigen::Vector3f p;
      for (int k = 0; k < 3; ++k) p[k] = (corner >> k & 1) ? local.max[k] : local.min[k];
      out->push_back(T * p);
    }
  }
}

}  // namespace lgp::ui
