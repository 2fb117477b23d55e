// The workbench's offscreen views: the viewport (selected candidate or its clip's frame, the
// robot, ghost overlay, trails, closest pairs, picking) and the candidate thumbnails. Each is
// re-rendered only when what it shows changed, so an idle or merely searching workbench costs
// ImGui's frame and nothing more.
#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "lgp/core/pose.hpp"
#include "lgp/geom/shape.hpp"
#include "lgp/render/pick.hpp"
#include "lgp/ui/scene_draw.hpp"
#include "lgp/ui/workbench.hpp"

namespace lgp::ui {
namespace {

std::string cameraKey(const render::Camera& c) {
  char b[160];
  std::snprintf(b, sizeof b, "%a %a %a %a %a %a", c.target.x(), c.target.y(), c.target.z(),
                c.distance, c.azimuth, c.elevation);
  return b;
}

// The bodies a candidate moved (plus the build table), so its thumbnail frames the tower and not
// the whole scene with its large table.
render::DrawList movedOnly(const render::DrawList& all, const std::vector<Pose>& poses,
                           const std::vector<Pose>& initial) {
  render::DrawList out;
  for (const render::DrawItem& it : all.items) {
    const int i = it.id;
    if (i < 0 || i >= static_cast<int>(poses.size())) continue;
    const bool moved =
        i < static_cast<int>(initial.size()) && (poses[i].pos - initial[i].pos).norm() > 1e-4;
    if (moved) out.items.push_back(it);
  }
  return out;
}

}  // namespace

int Workbench::meshId(const std::string& file) {
  auto it = meshIds_.find(file);
  if (it != meshIds_.end()) return it->second;
  int id = -1;
  try {
    const std::shared_ptr<const geom::TriangleMesh> m = geom::loadMesh(file);
    auto data = std::make_unique<render::MeshData>();
    data->vertices.reserve(m->vertices.size());
    for (const Vec3& v : m->vertices) data->vertices.push_back(v.cast<float>());
    data->triangles = m->triangles;
    id = renderer_->addMesh(*data);
    meshes_.push_back(std::move(data));
  } catch (const std::exception& e) {
    // Draw the body's primitive instead and say why once.
    ui_.addLog(LogLevel::kWarning, std::string("mesh not drawn: ") + e.what());
  }
  meshIds_[file] = id;
  return id;
}

const std::vector<Pose>& Workbench::shownPoses() const {
  const planner::Snapshot& s = *snapshot_;
  if (ui_.selectedCandidate >= 0 && ui_.selectedCandidate < static_cast<int>(s.candidates.size()))
    return s.candidates[ui_.selectedCandidate].poses;
  return s.model->initialPoses;
}

VecX Workbench::shownRobot() const {
  const planner::Snapshot& s = *snapshot_;
  if (ui_.selectedCandidate >= 0 && ui_.selectedCandidate < static_cast<int>(s.candidates.size()))
    return endRobot(s.candidates[ui_.selectedCandidate]);
  return VecX();
}

namespace {

// The robot's shape poses at q (home when q is empty or of another size); empty without a robot.
std::vector<Pose> robotAt(const planner::SceneModel& model, const VecX& q) {
  if (model.robot.empty()) return {};
  return planner::robotShapePoses(model, q.size() == model.robot.coordinates() ? q : VecX());
}

}  // namespace

void Workbench::renderViews() {
  const planner::Snapshot& s = *snapshot_;
  const MeshLookup lookup = [this](const std::string& f) { return meshId(f); };
  auto withMeshes = [this](render::DrawList& list) {
    list.meshes.clear();
    for (const auto& m : meshes_) list.meshes.push_back(m.get());
  };

  // --- Viewport ----------------------------------------------------------------------------------
  // A clip that plays, or waits before its end, shows its sample; at its end (where a selection
  // puts it) and without one, the candidate's end configuration with the robot at its last
  // keyframe (the initial configuration and home before any candidate).
  const planner::SceneModel& model = *s.model;
  const Playback& playback = ui_.playback;
  const Clip* clip = ui_.clip && !ui_.clip->empty() ? ui_.clip.get() : nullptr;
  const bool animating = clip && (playback.playing || playback.time < clip->duration());
  ClipSample sample;
  if (clip) sample = sampleClip(*clip, animating ? playback.time : clip->duration());
  const bool sampledBodies = animating && static_cast<int>(sample.bodies.size()) == model.size();
  // The Level 1 solver slider scrubbed (and nothing playing): the re-run's end configuration
  // after that Newton iteration, the robot at home (it has not moved yet at level 1).
  // Playing, or another candidate or node selected, leaves it.
  if (playback.playing || ui_.selectedCandidate != scrubCandidate_ ||
      (ui_.inspection && ui_.inspection->node != ui_.selectedNode))
    ui_.solverScrubbed = false;
  scrubCandidate_ = ui_.selectedCandidate;
  const std::vector<Pose>* iterate = nullptr;
  if (ui_.solverScrubbed && ui_.inspection && ui_.solverIteration >= 0) {
    const auto& all = ui_.inspection->level1.iteratePoses;
    if (ui_.solverIteration < static_cast<int>(all.size()) &&
        static_cast<int>(all[ui_.solverIteration].size()) == model.size())
      iterate = &all[ui_.solverIteration];
  }
  const std::vector<Pose>& poses =
      iterate ? *iterate : (sampledBodies ? sample.bodies : shownPoses());
  std::vector<Pose> robotPoses;
  if (playback.showRobot)
    robotPoses = robotAt(model, iterate                                ? VecX()
                                : animating && sample.robot.size() > 0 ? sample.robot
                                                                       : shownRobot());
  SceneDrawOptions options;
  options.selectedBody = ui_.selectedBody;
  options.highlight = ui_.playback.highlightBodies;  // the explain row's bodies, a fallen one
  options.robot = &robotPoses;
  const bool ghost = ui_.ghostCandidate >= 0 && ui_.ghostCandidate != ui_.selectedCandidate &&
                     ui_.ghostCandidate < static_cast<int>(s.candidates.size());
  if (ghost) options.ghost = &s.candidates[ui_.ghostCandidate].poses;
  // The closest pairs of the frame shown (the record's slice of it).
  const std::vector<ClosestPair>* pairs = nullptr;
  if (clip && clip->record && playback.markers &&
      sample.frame < static_cast<int>(clip->slice.size())) {
    const int slice = clip->slice[sample.frame];
    if (slice >= 0 && slice < static_cast<int>(clip->record->closest.size()))
      pairs = &clip->record->closest[slice];
  }
  // What moves from frame to frame while the clip plays: the robot and what it holds (a physics
  // replay: every body that moves in it). The renderer keeps what does not move (its shadow
  // map, the ground) from one frame to the next.
  std::vector<int> movingBodies;
  const bool moving = animating && playback.playing;
  if (moving) {
    if (clip->source == ClipSource::kPhysics)
      movingBodies = clip->movedBodies;
    else if (sample.phase >= 0 && clip->phases[sample.phase].held >= 0)
      movingBodies.push_back(clip->phases[sample.phase].held);
  }
  auto buildViewport = [&] {
    viewportList_ = sceneDrawList(model, poses, options, lookup);
    withMeshes(viewportList_);
    if (moving)
      for (render::DrawItem& it : viewportList_.items)
        it.moving =
            robotShapeOfItem(model, it.id) >= 0 ||
            std::find(movingBodies.begin(), movingBodies.end(), it.id) != movingBodies.end();
    if (clip && playback.trails) addTrails(viewportList_, model, *clip, sample);
    if (pairs) addContactMarkers(viewportList_, *pairs);
  };
  buildViewport();
  if (ui_.cameraFrameRequested && !viewportList_.items.empty()) {
    ui_.camera.frame(viewportList_);
    ui_.cameraFrameRequested = false;
  }
  // Follow: the camera's target eases towards the hand (a time constant of a quarter second,
  // so a grasp's small moves do not shake the view), then stays on it.
  if (clip && playback.follow && static_cast<int>(clip->hand.size()) == clip->numFrames()) {
    const Eigen::Vector3f goal = sample.hand.pos.cast<float>();
    const Eigen::Vector3f d = goal - ui_.camera.target;
    const float dt = std::max(ImGui::GetIO().DeltaTime, 0.f);
    if (d.norm() < 1e-4f)
      ui_.camera.target = goal;
    else
      ui_.camera.target += (1.f - std::exp(-dt / 0.25f)) * d;
  }
  // Picking uses last frame's mouse position and click, in viewport pixels.
  const int w = ui_.viewportWidth > 0 ? ui_.viewportWidth : viewport_->width();
  const int h = ui_.viewportHeight > 0 ? ui_.viewportHeight : viewport_->height();
  ui_.hoveredBody.clear();
  if (ui_.viewportMouse[0] >= 0) {
    const render::Ray ray = ui_.camera.ray(ui_.viewportMouse[0], ui_.viewportMouse[1], w, h);
    const std::optional<render::Hit> hit = render::pick(viewportList_, ray);
    const int n = model.size();
    const int robotShape = hit && hit->id >= 0 ? robotShapeOfItem(model, hit->id) : -1;
    if (robotShape >= 0) {
      ui_.hoveredBody = model.robot.links[model.robot.shapes[robotShape].link] + " (robot)";
      if (ui_.viewportClicked) ui_.selectedBody = -1;
      if (ui_.viewportDoubleClicked) ui_.camera.centreOn(hit->point);
    } else if (hit && hit->id >= 0) {
      const int body = hit->id < n ? hit->id : hit->id - n;
      if (body < n)
        ui_.hoveredBody = model.bodies[body].name + " (" + model.bodies[body].kind + ")" +
                          (hit->id >= n ? ", ghost" : "");
      if (ui_.viewportClicked) ui_.selectedBody = body;
      if (ui_.viewportDoubleClicked) ui_.camera.centreOn(hit->point);
    } else if (ui_.viewportClicked) {
      ui_.selectedBody = -1;
    }
    if (ui_.viewportClicked || ui_.viewportDoubleClicked) {
      options.selectedBody = ui_.selectedBody;
      buildViewport();
    }
  }
  ui_.viewportClicked = ui_.viewportDoubleClicked = false;
  auto hashOf = [&s](int k) -> unsigned long long {
    return k >= 0 && k < static_cast<int>(s.candidates.size()) ? s.candidates[k].candidate.stateHash
                                                               : 0ull;
  };
  // What is drawn: candidates, selection, size, the records that place the robot, the frame
  // shown (its index and the fraction towards the next: a paused or stepped clip renders once),
  // the playback's toggles, the flagged bodies, and the camera.
  char key[320];
  std::snprintf(key, sizeof key, "%llu %llu %d %d %d %d %d | %p %p %p %p %d %d %a | %d%d%d ",
                hashOf(ui_.selectedCandidate), ghost ? hashOf(ui_.ghostCandidate) : 0ull,
                ui_.selectedCandidate, ghost ? ui_.ghostCandidate : -1, ui_.selectedBody, w, h,
                clipSource_.path, clipSource_.keyframes, clipSource_.trajectory,
                static_cast<const void*>(clip), animating ? 1 : 0, sample.frame, sample.fraction,
                playback.showRobot ? 1 : 0, playback.trails ? 1 : 0, pairs ? 1 : 0);
  std::string viewKey = std::string(key) + cameraKey(ui_.camera);
  if (iterate) viewKey += " iteration " + std::to_string(ui_.solverIteration);
  for (int b : options.highlight) viewKey += " h" + std::to_string(b);
  if (viewKey != viewportKey_) {
    viewport_->resize(w, h);
    renderer_->render(viewportList_, ui_.camera, *viewport_);
    ++times_.viewsRendered;
    renderedTextures_.push_back(viewport_->colourTexture());
    viewportKey_ = viewKey;
  }
  ui_.viewportTexture = viewport_->colourTexture();

  // --- Thumbnails ------------------------------------------------------------------------------
  const int side = ui_.thumbnailSize;
  const std::size_t count = s.candidates.size();
  ui_.thumbnailTextures.assign(count, 0);
  std::map<ThumbnailKey, std::unique_ptr<render::Framebuffer>> kept;
  for (std::size_t i = 0; i < count; ++i) {
    const planner::CandidateView& c = s.candidates[i];
    const ThumbnailKey key{c.candidate.stateHash,        side,
                           c.candidate.motions[1].get(), c.candidate.motions[0].get(),
                           c.candidate.trajectory.get(), playback.showRobot};
    auto it = thumbnails_.find(key);
    std::unique_ptr<render::Framebuffer> fb;
    if (it != thumbnails_.end()) {
      fb = std::move(it->second);
    } else {
      std::vector<Pose> robot;
      if (playback.showRobot) robot = robotAt(model, endRobot(c));
      SceneDrawOptions thumb;
      thumb.robot = &robot;
      render::DrawList list = sceneDrawList(model, c.poses, thumb, lookup);
      withMeshes(list);
      list.grid = false;
      render::DrawList framed = movedOnly(list, c.poses, model.initialPoses);
      if (framed.items.empty()) framed = list;
      render::Camera cam;
      cam.frame(framed);
      cam.distance *= 0.8f;  // frame() leaves room for a whole scene; a tower may fill more
      // At least the build site around a short tower (a piece or two would be a close-up of
      // one cylinder): a sphere of kSiteRadius in view, so thumbnails compare at one scale.
      constexpr float kSiteRadius = 0.3f;
      cam.distance = std::max(cam.distance, 1.15f * kSiteRadius / std::sin(0.5f * cam.fovy));
      fb = std::make_unique<render::Framebuffer>(side, side);
      renderer_->render(list, cam, *fb);
      ++times_.viewsRendered;
      renderedTextures_.push_back(fb->colourTexture());
    }
    ui_.thumbnailTextures[i] = fb->colourTexture();
    kept[key] = std::move(fb);
  }
  thumbnails_ = std::move(kept);  // the ones that left the top K are released
}

}  // namespace lgp::ui
