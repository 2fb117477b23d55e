#pragma once
// Draws a DrawList with OpenGL 3.3 core: lit primitives and meshes, a shadow map from the key
// light, a fading ground grid, translucent ghosts and a highlight for selected items. One code
// path for window and offscreen targets.

#include <memory>
#include <string>

#include "lgp/render/camera.hpp"
#include "lgp/render/draw_list.hpp"
#include "lgp/render/framebuffer.hpp"

namespace lgp::render {

struct RendererOptions {
  int shadowMapSize = 1024;  // texels per side of the shadow map; >= 16 (2048: ~2.5x the pass)
  /// Four shadow-map lookups per pixel instead of one (softer edges, slower on llvmpipe).
  bool softShadows = false;
  /// While items move: restore and redraw only the shadow-map texels the moving casters covered
  /// and cover (false: the whole map each frame; the same pixels, for comparison).
  bool partialShadowCopy = true;
};

/// Per-frame numbers for an overlay or a log.
struct RenderStats {
  int drawCalls = 0;
  int solidItems = 0;
  int ghostItems = 0;
  int skippedItems = 0;          // items with an unknown mesh id
  bool shadowMapReused = false;  // no caster or the light changed: the shadow pass was skipped
  // Moving items (DrawItem::moving) present and the shadow map of the others was kept: only
  // the moving casters were drawn into it (on a copy of the kept one).
  bool staticShadowReused = false;
  // Moving items present (an offscreen target): the picture of the other items and the ground
  // was taken as drawn before (with the kept shadows), and this many pixels of it drawn again
  // where the moving items' shadows can fall.
  bool stillReused = false;
  int stillRedrawnPixels = 0;
};

class Renderer {
 public:
  /// Needs a current GL 3.3+ core context (HeadlessContext or the app's GLFW window), which must
  /// stay current for every call and outlive the Renderer. Compiles the embedded shaders and
  /// builds the primitive meshes; throws std::runtime_error with the GL info log on failure.
  explicit Renderer(const RendererOptions& options = {});
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  /// Uploads a mesh; returns its id for DrawItem::mesh (0, 1, 2, ... in call order). Throws
  /// std::invalid_argument when a triangle index is out of range.
  int addMesh(const MeshData& mesh);

  /// Draws into the currently bound draw framebuffer (0 for a window), viewport (0,0,w,h).
  /// Clears colour and depth first. Leaves VAO 0, program 0 and the blend/depth/cull state as
  /// it found them, so ImGui can draw after it in the same frame.
  void render(const DrawList& scene, const Camera& camera, int width, int height);
  /// Binds target, draws into it, then restores the previously bound framebuffer and viewport.
  void render(const DrawList& scene, const Camera& camera, Framebuffer& target);

  const RenderStats& lastStats() const { return stats_; }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  RenderStats stats_;
};

}  // namespace lgp::render
