#pragma once
// Finds text that a frame cuts off: the characters of a label, a number or a line whose ink a
// clip rectangle (a window, a table cell, a button's frame, a canvas) hides in part or whole.
//
// ImGui 1.86 skips the glyphs that lie beyond a clip rectangle, so the draw data alone cannot
// tell a line that ends at the edge from one that goes on. TextAudit therefore widens every
// glyph of the font atlas to +-kReach pixels around its pen position (the advances, and so every
// layout, stay as they are): every glyph is then emitted, and its quad, trimmed by ImGui's
// CPU clip or not, still maps texture to screen linearly, which gives back the pen position and
// the ink's extent. A glyph whose ink is not inside its quad and its command's clip rectangle
// is cut. The widened glyphs draw as smears: a frame audited is not a picture to look at
// (WorkbenchConfig::textAudit skips drawing the UI).

#include <string>
#include <vector>

struct ImDrawData;
struct ImFontAtlas;

namespace lgp::ui {

/// One line of text (a run of glyphs on one baseline in one draw command) with cut characters.
struct ClippedText {
  std::string window;  // the ImGui window that drew it ("Controls", "Search tree/list_1A2B", ...)
  std::string text;    // the characters drawn on that line, the cut ones included
  float x = 0, y = 0;  // the first character's pen position, pixels (top-left origin)
  // Where the ink is cut: by the right, left, top or bottom edge of what clips it.
  bool right = false, left = false, top = false, bottom = false;
  // The window shows a scrollbar in that direction and the cut is at its edge: the user can
  // scroll to the rest.
  bool scrollsHorizontally = false, scrollsVertically = false;
};

class TextAudit {
 public:
  /// Widens the glyphs of every font in `atlas` (built here if it is not) and keeps their real
  /// ink extents. Call once, after the fonts are added and before the first frame; the atlas
  /// must outlive this object.
  explicit TextAudit(ImFontAtlas* atlas);

  /// The cut lines of `data`, the current ImGui context's last rendered frame (call after
  /// ImGui::Render and before the next NewFrame: the windows' scroll ranges are read from it).
  std::vector<ClippedText> find(const ImDrawData& data) const;

  /// Half the width every glyph is widened to, pixels at scale 1: wider than any display.
  static constexpr float kReach = 16384.f;

 private:
  struct Glyph {
    float u0, v0, u1, v1;  // the (widened) glyph's texture rectangle
    float inkX0, inkX1;    // the real ink's extent from the pen position, font pixels
    float y0, y1;          // ink top and bottom from the line's top, font pixels
    unsigned codepoint;
  };
  const Glyph* glyphAt(float u, float v) const;

  std::vector<Glyph> glyphs_;
  const ImFontAtlas* atlas_;  // its TexID is set by the renderer backend after the build
};

}  // namespace lgp::ui
