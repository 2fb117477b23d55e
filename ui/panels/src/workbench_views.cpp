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

void Workbench::updateDisplay() {
  const planner::Snapshot& s = *snapshot_;
  // The Level 1 solver slider scrubbed (and nothing playing): the re-run's end configuration
  // after that Newton iteration, the robot at home (it has not moved yet at level 1).
  // Playing, or another candidate or node selected, leaves it.
  if (ui_.playback.playing || ui_.selectedCandidate != scrubCandidate_ ||
      (ui_.inspection && ui_.inspection->node != ui_.selectedNode))
    ui_.solverScrubbed = false;
  scrubCandidate_ = ui_.selectedCandidate;
  const int n = static_cast<int>(s.candidates.size());
  const int k =
      ui_.selectedCandidate >= 0 && ui_.selectedCandidate < n ? ui_.selectedCandidate : -1;
  Display d;
  if (k >= 0) {
    d.source = DisplaySource::kCandidate;
    d.candidate = k;
    d.label = "candidate #" + std::to_string(k + 1);
  } else {
    d.label = s.sceneName + ": initial configuration";
  }
  const int node = ui_.selectedNode;
  const bool nodeOfCandidate = k >= 0 && s.candidates[k].candidate.node == node;
  const NodeInspection* in = ui_.inspection ? &*ui_.inspection : nullptr;
  const bool rerun = in && in->node == node && in->error.empty() &&
                     !in->level1.iteratePoses.empty() &&
                     static_cast<int>(in->level1.iteratePoses.back().size()) == s.model->size();
  const int iterations = rerun ? static_cast<int>(in->level1.iteratePoses.size()) : 0;
  if (rerun && ui_.solverScrubbed && ui_.solverIteration >= 0 && ui_.solverIteration < iterations) {
    d.source = DisplaySource::kIterate;
    d.node = node;
    d.iteration = ui_.solverIteration;
    d.candidate = -1;
    d.label = "level-1 re-run of node " + std::to_string(node) + " after iteration " +
              std::to_string(ui_.solverIteration) + " of " + std::to_string(iterations);
  } else if (node >= 0 && node < static_cast<int>(s.nodes.size()) && !nodeOfCandidate) {
    if (rerun) {
      d.source = DisplaySource::kNode;
      d.node = node;
      d.candidate = -1;
      const levels::EndSpaceResult& r = in->level1.result;
      char line[160];
      std::snprintf(line, sizeof line, "node %d: r - f = %.4g, %d levels, height %.3f m%s", node,
                    r.score, r.depth, r.height, r.feasible ? "" : " (infeasible)");
      d.label = line;
    } else {
      // Solved on demand: the node's best evaluation is re-run once per selection (the
      // inspector's "Re-run level 1" does the same).
      const bool asked = autoInspected_ == node && autoInspectedGeneration_ == ui_.generation;
      if (!asked && !ui_.inspectionPending && ui_.nodeInfo && ui_.nodeInfo->answer.node == node &&
          ui_.nodeInfo->answer.evaluated) {
        autoInspected_ = node;
        autoInspectedGeneration_ = ui_.generation;
        startInspection();
      }
      if (ui_.nodeInfo && ui_.nodeInfo->answer.node == node && !ui_.nodeInfo->answer.evaluated)
        d.note = "node " + std::to_string(node) + " has no end configuration yet";
      else if (in && in->node == node && !in->error.empty())
        d.note = "node " + std::to_string(node) + " could not be solved";
      else
        d.note = "solving node " + std::to_string(node) + " ...";
    }
  }
  ui_.display = std::move(d);
}

const std::vector<Pose>& Workbench::shownPoses() const {
  const planner::Snapshot& s = *snapshot_;
  const Display& d = ui_.display;
  switch (d.source) {
    case DisplaySource::kCandidate:
      if (d.candidate >= 0 && d.candidate < static_cast<int>(s.candidates.size()))
        return s.candidates[d.candidate].poses;
      break;
    case DisplaySource::kNode:
    case DisplaySource::kIterate:
      if (ui_.inspection && ui_.inspection->node == d.node) {
        const auto& all = ui_.inspection->level1.iteratePoses;
        const int i =
            d.source == DisplaySource::kIterate ? d.iteration : static_cast<int>(all.size()) - 1;
        if (i >= 0 && i < static_cast<int>(all.size())) return all[i];
      }
      break;
    case DisplaySource::kScene:
      break;
  }
  return s.model->initialPoses;
}

VecX Workbench::shownRobot() const {
  const planner::Snapshot& s = *snapshot_;
  const Display& d = ui_.display;
  if (d.source == DisplaySource::kCandidate && d.candidate >= 0 &&
      d.candidate < static_cast<int>(s.candidates.size()))
    return endRobot(s.candidates[d.candidate]);
  return VecX();  // level 1 does not move the robot: home
}

std::uint64_t Workbench::displayKey() const {
  const planner::Snapshot& s = *snapshot_;
  const Display& d = ui_.display;
  if (d.source == DisplaySource::kCandidate && d.candidate >= 0 &&
      d.candidate < static_cast<int>(s.candidates.size()))
    return s.candidates[d.candidate].candidate.stateHash;
  if (d.ofNode() && ui_.inspection && ui_.inspection->node == d.node) {
    // A node's end configuration is its best evaluation's final state; each iterate another.
    const std::uint64_t h = ui_.inspection->evaluation.finalState.hash() ^ 0x5bd1e995ull;
    return d.source == DisplaySource::kIterate
               ? h * 0x9E3779B97F4A7C15ull + static_cast<std::uint64_t>(d.iteration + 1)
               : h;
  }
  return 0;
}

namespace {

// The robot's shape poses at q (home when q is empty or of another size); empty without a robot.
std::vector<Pose> robotAt(const planner::SceneModel& model, const VecX& q) {
  if (model.robot.empty()) return {};
  return planner::robotShapePoses(model, q.size() == model.robot.coordinates() ? q : VecX());
}

}  // namespace

std::vector<Eigen::Vector3f> Workbench::framingPoints(CameraView::Frame frame) {
  const planner::Snapshot& s = *snapshot_;
  const planner::SceneModel& model = *s.model;
  const MeshLookup lookup = [this](const std::string& f) { return meshId(f); };
  const int n = model.size();
  const std::vector<Pose>& end = shownPoses();
  const Clip* clip = ui_.clip && !ui_.clip->empty() && ui_.clip->source != ClipSource::kPhysics
                         ? ui_.clip.get()
                         : nullptr;
  auto listAt = [&](const std::vector<Pose>& poses) {
    render::DrawList list = sceneDrawList(model, poses, SceneDrawOptions{}, lookup);
    for (const auto& m : meshes_) list.meshes.push_back(m.get());
    return list;
  };
  const render::DrawList endList = listAt(end);
  std::vector<Eigen::Vector3f> points;
  auto body = [n](const render::DrawItem& item) { return item.id >= 0 && item.id < n; };
  if (frame == CameraView::Frame::kScene) {
    addItemCorners(endList, body, &points);
    return points;
  }
  std::vector<char> keep(n, 0);
  for (int i = 0; i < n && i < static_cast<int>(end.size()); ++i)
    keep[i] = (end[i].pos - model.initialPoses[i].pos).norm() > 1e-4 ||
              end[i].rot.angularDistance(model.initialPoses[i].rot) > 1e-4;
  if (clip)
    for (int b : clip->movedBodies)
      if (b >= 0 && b < n) keep[b] = 1;
  if (std::find(keep.begin(), keep.end(), 1) == keep.end()) {  // nothing moves: the scene
    addItemCorners(endList, body, &points);
    return points;
  }
  // What the moved bodies end on (a board or cylinder left where it was, not a table, which
  // spans the scene): its top within 2 cm below a moved body's bottom, overlapping it in x and y.
  std::vector<render::Bounds> bounds(n);
  for (const render::DrawItem& item : endList.items) {
    if (!body(item)) continue;
    render::DrawList one;
    one.items = {item};
    one.meshes = endList.meshes;
    const render::Bounds b = one.bounds();
    bounds[item.id].extend(b.min);
    bounds[item.id].extend(b.max);
  }
  std::vector<char> support(n, 0);
  for (int i = 0; i < n; ++i) {
    if (!keep[i] || bounds[i].empty()) continue;
    for (int j = 0; j < n; ++j) {
      const render::Bounds& a = bounds[i];
      const render::Bounds& u = bounds[j];
      if (keep[j] || u.empty() || model.bodies[j].kind == "table") continue;
      const bool over = a.min.x() < u.max.x() && u.min.x() < a.max.x() && a.min.y() < u.max.y() &&
                        u.min.y() < a.max.y();
      if (over && u.max.z() > a.min.z() - 0.02f && u.max.z() < a.min.z() + 0.01f) support[j] = 1;
    }
  }
  auto kept = [&](const std::vector<char>& which) {
    return [&, which](const render::DrawItem& item) { return body(item) && which[item.id]; };
  };
  addItemCorners(endList, kept(support), &points);
  if (frame == CameraView::Frame::kTower) {
    addItemCorners(endList, kept(keep), &points);
    return points;
  }
  // The workspace: the moved bodies along the clip (about 80 frames and every keyframe) and the
  // hand there (a 4 cm cube around it; the robot's arm and base may leave the picture, the
  // construction does not); without a clip, where the moved bodies start and end.
  if (clip && static_cast<int>(clip->bodies.size()) == clip->numFrames()) {
    const int count = clip->numFrames();
    const int step = std::max(1, count / 80);
    std::vector<char> sampled(count, 0);
    for (int f = 0; f < count; f += step) sampled[f] = 1;
    for (int f : clip->keyframes)
      if (f >= 0 && f < count) sampled[f] = 1;
    sampled.back() = 1;  // count >= 1: the clip is not empty
    const bool hand = static_cast<int>(clip->hand.size()) == count;
    for (int f = 0; f < count; ++f) {
      if (!sampled[f]) continue;
      addItemCorners(listAt(clip->bodies[f]), kept(keep), &points);
      if (!hand) continue;
      const Eigen::Vector3f h = clip->hand[f].pos.cast<float>();
      for (int corner = 0; corner < 8; ++corner)
        points.push_back(h + 0.04f * Eigen::Vector3f(corner & 1 ? 1.f : -1.f,
                                                     corner & 2 ? 1.f : -1.f,
                                                     corner & 4 ? 1.f : -1.f));
    }
  } else {
    addItemCorners(listAt(model.initialPoses), kept(keep), &points);
    addItemCorners(endList, kept(keep), &points);
  }
  return points;
}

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
  // A node or an iterate on display is shown unless a clip plays (a paused path clip is the
  // candidate's, not the node's); its physics replay is its own.
  const bool ofNode = ui_.display.ofNode();
  const bool clipShown = sampledBodies && (!ofNode || playback.playing ||
                                           (clip && clip->source == ClipSource::kPhysics));
  const std::vector<Pose>& poses = clipShown ? sample.bodies : shownPoses();
  std::vector<Pose> robotPoses;
  if (playback.showRobot)
    robotPoses = robotAt(model, clipShown && sample.robot.size() > 0 ? sample.robot : shownRobot());
  SceneDrawOptions options;
  options.selectedBody = ui_.selectedBody;
  options.highlight = ui_.playback.highlightBodies;  // the explain row's bodies, a fallen one
  for (const std::string& name : ui_.playback.highlightLinks)
    for (int l = 0; l < static_cast<int>(model.robot.links.size()); ++l)
      if (model.robot.links[l] == name) options.highlightLinks.push_back(l);
  options.robot = &robotPoses;
  const bool ghost = ui_.ghostCandidate >= 0 && ui_.ghostCandidate != ui_.selectedCandidate &&
                     ui_.ghostCandidate < static_cast<int>(s.candidates.size());
  // The ghost plays its own clip at the shown clip's time (its end while the shown one rests at
  // its end, or has none), so two motions compare frame by frame; without a clip its end
  // configuration.
  const Clip* ghostClip =
      ghost && ui_.ghostClip && !ui_.ghostClip->empty() ? ui_.ghostClip.get() : nullptr;
  ClipSample ghostSample;
  std::vector<Pose> ghostRobot;
  if (ghostClip) {
    ghostSample = sampleClip(*ghostClip, animating ? playback.time : ghostClip->duration());
    if (static_cast<int>(ghostSample.bodies.size()) != model.size()) ghostClip = nullptr;
  }
  if (ghostClip) {
    options.ghost = &ghostSample.bodies;
    if (playback.showRobot && ghostSample.robot.size() > 0)
      ghostRobot = robotAt(model, ghostSample.robot);
    options.ghostRobot = &ghostRobot;
  } else if (ghost) {
    options.ghost = &s.candidates[ui_.ghostCandidate].poses;
  }
  // The closest pairs of the frame shown (the record's slice of it).
  const std::vector<ClosestPair>* pairs = nullptr;
  if (clip && clip->record && playback.markers && (!ofNode || clipShown) &&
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
    if (clip && playback.trails && (!ofNode || clipShown))
      addTrails(viewportList_, model, *clip, sample);
    if (pairs) addContactMarkers(viewportList_, *pairs);
  };
  buildViewport();
  if (ui_.cameraFrameRequested && !viewportList_.items.empty()) {
    ui_.camera.frame(viewportList_);
    ui_.cameraFrameRequested = false;
  }
  // Follow: the camera's target eases towards the hand (kFollowSeconds), then stays on it.
  if (clip && playback.follow && static_cast<int>(clip->hand.size()) == clip->numFrames()) {
    const Eigen::Vector3f goal = sample.hand.pos.cast<float>();
    const Eigen::Vector3f d = goal - ui_.camera.target;
    const float dt = std::max(ImGui::GetIO().DeltaTime, 0.f);
    if (d.norm() < 1e-4f)
      ui_.camera.target = goal;
    else
      ui_.camera.target += (1.f - std::exp(-dt / static_cast<float>(kFollowSeconds))) * d;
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
  if (ghostClip) {
    std::snprintf(key, sizeof key, " g%p %d %a", static_cast<const void*>(ghostClip),
                  ghostSample.frame, ghostSample.fraction);
    viewKey += key;
  }
  // What is on display (a node, an iterate) and whether a clip's frame replaces it.
  viewKey += " d" + std::to_string(static_cast<unsigned long long>(displayKey())) +
             (clipShown ? " clip" : "");
  for (int b : options.highlight) viewKey += " h" + std::to_string(b);
  for (int l : options.highlightLinks) viewKey += " l" + std::to_string(l);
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
