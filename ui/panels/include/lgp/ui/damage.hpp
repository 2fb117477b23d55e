#pragma once
// Damage tracking for the UI's draw data: which pixels of the frame can differ from the last
// one, so that only those are cleared and drawn again. On the software rasterizer (llvmpipe) the
// full 1280x720 ImGui pass costs 10-13 ms; a frame where the search's counters tick and a path
// plays changes a third of it.
//
// The display is split into 32 x 32 pixel tiles. Each triangle of the draw data (its resolved
// vertices, clip rectangle and texture) is hashed into every tile its clipped bounds touch, in
// drawing order; a tile whose hash differs from the last frame's can show other pixels, and so
// can every tile under a triangle that samples a texture whose content changed (the viewport, a
// thumbnail just rendered). A counter that ticks damages the tiles of its digits, a tooltip the
// tiles it covers or uncovered. The damaged tiles are joined into rectangles that do not
// overlap, so a pixel is drawn in exactly one of them, by the same commands in the same order
// as a full redraw: the pixels are those of a full redraw.

#include <imgui.h>

#include <cstdint>
#include <vector>

namespace lgp::ui {

/// Pixels [x0, x1) x [y0, y1), ImGui's coordinates (top-left origin, display pixels).
struct PixelRect {
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  bool empty() const { return x1 <= x0 || y1 <= y0; }
  long long area() const { return empty() ? 0 : 1ll * (x1 - x0) * (y1 - y0); }
  bool operator==(const PixelRect&) const = default;
};

class DrawDamage {
 public:
  /// The damaged rectangles of `data` against the last frame given (disjoint, within the
  /// display). `changedTextures`: textures whose pixels changed since the last frame. The whole
  /// display after invalidate(), on the first frame and when the display size changes.
  std::vector<PixelRect> update(const ImDrawData& data,
                                const std::vector<ImTextureID>& changedTextures);
  /// The next update damages everything (the target's pixels were lost).
  void invalidate() { valid_ = false; }

 private:
  bool valid_ = false;
  int width_ = 0, height_ = 0;
  std::vector<std::uint64_t> tiles_;  // last frame's hash per tile, rows of tiles top first
};

inline constexpr int kDamageTile = 32;  // pixels per side of a tile

/// Merges `rects` (clipped to width x height) until no two overlap and there are at most
/// `maxRects` (the pair whose bounds add the fewest pixels first); when they cover more than
/// `fullFraction` of the display, the whole display.
std::vector<PixelRect> mergeRects(std::vector<PixelRect> rects, int width, int height,
                                  double fullFraction = 0.7, int maxRects = 12);

/// Draws `data` with the OpenGL3 backend into the bound framebuffer (height `fbHeight` pixels),
/// only inside `rects` (disjoint): each is cleared to `clear` first, then every command is clipped
/// to each rectangle it meets. Empty `rects`: nothing is drawn.
void renderDamaged(ImDrawData* data, const std::vector<PixelRect>& rects, const ImVec4& clear);

}  // namespace lgp::ui
