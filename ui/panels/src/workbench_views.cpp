// The workbench's offscreen views: the viewport (selected candidate, ghost overlay, picking)
// and the candidate thumbnails. Each is re-rendered only when what it shows changed, so an idle
// or merely searching workbench costs ImGui's frame and nothing more.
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

void Workbench::renderViews() {
  const planner::Snapshot& s = *snapshot_;
  const MeshLookup lookup = [this](const std::string& f) { return meshId(f); };
  auto withMeshes = [this](render::DrawList& list) {
    list.meshes.clear();
    for (const auto& m : meshes_) list.meshes.push_back(m.get());
  };

  // --- Viewport ----------------------------------------------------------------------------------
  const planner::SceneModel& model = *s.model;
  const std::vector<Pose>& poses = shownPoses();
  SceneDrawOptions options;
  options.selectedBody = ui_.selectedBody;
  options.highlight = ui_.playback.highlightBodies;  // the explain row's bodies, a fallen one
  const bool ghost = ui_.ghostCandidate >= 0 && ui_.ghostCandidate != ui_.selectedCandidate &&
                     ui_.ghostCandidate < static_cast<int>(s.candidates.size());
  if (ghost) options.ghost = &s.candidates[ui_.ghostCandidate].poses;
  viewportList_ = sceneDrawList(model, poses, options, lookup);
  withMeshes(viewportList_);
  if (ui_.cameraFrameRequested && !viewportList_.items.empty()) {
    ui_.camera.frame(viewportList_);
    ui_.cameraFrameRequested = false;
  }
  // Picking uses last frame's mouse position and click, in viewport pixels.
  const int w = ui_.viewportWidth > 0 ? ui_.viewportWidth : viewport_->width();
  const int h = ui_.viewportHeight > 0 ? ui_.viewportHeight : viewport_->height();
  ui_.hoveredBody.clear();
  if (ui_.viewportMouse[0] >= 0) {
    const render::Ray ray = ui_.camera.ray(ui_.viewportMouse[0], ui_.viewportMouse[1], w, h);
    const std::optional<render::Hit> hit = render::pick(viewportList_, ray);
    const int n = model.size();
    if (hit && hit->id >= 0) {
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
      viewportList_ = sceneDrawList(model, poses, options, lookup);
      withMeshes(viewportList_);
    }
  }
  ui_.viewportClicked = ui_.viewportDoubleClicked = false;
  auto hashOf = [&s](int k) -> unsigned long long {
    return k >= 0 && k < static_cast<int>(s.candidates.size()) ? s.candidates[k].candidate.stateHash
                                                               : 0ull;
  };
  char key[160];
  std::snprintf(key, sizeof key, "%llu %llu %d %d %d %d %d", hashOf(ui_.selectedCandidate),
                ghost ? hashOf(ui_.ghostCandidate) : 0ull, ui_.selectedCandidate,
                ghost ? ui_.ghostCandidate : -1, ui_.selectedBody, w, h);
  std::string viewKey = std::string(key) + cameraKey(ui_.camera);
  for (int b : options.highlight) viewKey += " h" + std::to_string(b);
  if (viewKey != viewportKey_) {
    viewport_->resize(w, h);
    renderer_->render(viewportList_, ui_.camera, *viewport_);
    ++times_.viewsRendered;
    viewportKey_ = viewKey;
  }
  ui_.viewportTexture = viewport_->colourTexture();

  // --- Thumbnails ------------------------------------------------------------------------------
  const int side = ui_.thumbnailSize;
  const std::size_t count = s.candidates.size();
  ui_.thumbnailTextures.assign(count, 0);
  std::map<std::pair<std::uint64_t, int>, std::unique_ptr<render::Framebuffer>> kept;
  for (std::size_t i = 0; i < count; ++i) {
    const planner::CandidateView& c = s.candidates[i];
    const std::pair<std::uint64_t, int> key{c.candidate.stateHash, side};
    auto it = thumbnails_.find(key);
    std::unique_ptr<render::Framebuffer> fb;
    if (it != thumbnails_.end()) {
      fb = std::move(it->second);
    } else {
      render::DrawList list = sceneDrawList(model, c.poses, SceneDrawOptions{}, lookup);
      withMeshes(list);
      list.grid = false;
      render::DrawList framed = movedOnly(list, c.poses, model.initialPoses);
      if (framed.items.empty()) framed = list;
      render::Camera cam;
      cam.frame(framed);
      cam.distance *= 0.8f;  // frame() leaves room for a whole scene; a tower may fill more
      fb = std::make_unique<render::Framebuffer>(side, side);
      renderer_->render(list, cam, *fb);
      ++times_.viewsRendered;
    }
    ui_.thumbnailTextures[i] = fb->colourTexture();
    kept[key] = std::move(fb);
  }
  thumbnails_ = std::move(kept);  // the ones that left the top K are released
}

}  // namespace lgp::ui
