#include "lgp/ui/text_audit.hpp"

#include <imgui.h>
#include <imgui_internal.h>

#include <algorithm>
#include <cmath>

#include "lgp/ui/text_fit.hpp"

namespace lgp::ui {
namespace {

// Ink within this much of an edge counts as inside: ImGui places text on whole pixels and a
// glyph's box includes its antialiased fringe.
constexpr float kTolerance = 1.0f;

void appendUtf8(std::string& s, unsigned c) {
  if (c < 0x80) {
    s += static_cast<char>(c);
  } else if (c < 0x800) {
    s += static_cast<char>(0xC0 | (c >> 6));
    s += static_cast<char>(0x80 | (c & 0x3F));
  } else {
    s += static_cast<char>(0xE0 | (c >> 12));
    s += static_cast<char>(0x80 | ((c >> 6) & 0x3F));
    s += static_cast<char>(0x80 | (c & 0x3F));
  }
}

const ImGuiWindow* windowOf(const ImDrawList* list) {
  const ImGuiContext* g = ImGui::GetCurrentContext();
  if (!g) return nullptr;
  for (const ImGuiWindow* w : g->Windows)
    if (w->DrawList == list) return w;
  return nullptr;
}

}  // namespace

TextAudit::TextAudit(ImFontAtlas* atlas) : atlas_(atlas) {
  if (atlas->Fonts.empty()) atlas->AddFontDefault();
  if (!atlas->IsBuilt()) atlas->Build();
  for (ImFont* font : atlas->Fonts) {
    for (ImFontGlyph& g : font->Glyphs) {
      if (!g.Visible) continue;
      glyphs_.push_back(Glyph{g.U0, g.V0, g.U1, g.V1, g.X0, g.X1, g.Y0, g.Y1,
                              static_cast<unsigned>(g.Codepoint)});
      g.X0 = -kReach;
      g.X1 = kReach;
    }
  }
}

const TextAudit::Glyph* TextAudit::glyphAt(float u, float v) const {
  for (const Glyph& g : glyphs_)
    if (u >= g.u0 && u <= g.u1 && v >= g.v0 && v <= g.v1) return &g;
  return nullptr;
}

std::vector<ClippedText> TextAudit::find(const ImDrawData& data) const {
  std::vector<ClippedText> out;
  for (int l = 0; l < data.CmdListsCount; ++l) {
    const ImDrawList* list = data.CmdLists[l];
    const ImGuiWindow* window = windowOf(list);
    const char* owner = list->_OwnerName ? list->_OwnerName : "";
    for (const ImDrawCmd& cmd : list->CmdBuffer) {
      if (cmd.UserCallback || cmd.TextureId != atlas_->TexID) continue;
      const ImVec4 clip = cmd.ClipRect;
      // The run of glyphs being collected: one line of one text call.
      ClippedText run;
      bool cut = false;
      float runY = NAN, lastPen = NAN;
      auto flush = [&] {
        if (cut && !run.text.empty()) out.push_back(run);
        run = ClippedText{};
        cut = false;
      };
      // Every primitive is made of triangles (3 indices): step by triangles, and by two where
      // they form a glyph's quad.
      for (unsigned i = 0, step = 3; i + 6 <= cmd.ElemCount; i += step) {
        step = 3;
        const ImDrawIdx* idx = list->IdxBuffer.Data + cmd.IdxOffset + i;
        const unsigned base = cmd.VtxOffset + idx[0];
        // ImDrawList::PrimRectUV: a, a+1, a+2, a, a+2, a+3 (top-left, top-right, bottom-right,
        // bottom-left). Anything else (lines, circles, fills) is not a glyph.
        if (idx[1] != idx[0] + 1 || idx[2] != idx[0] + 2 || idx[3] != idx[0] ||
            idx[4] != idx[0] + 2 || idx[5] != idx[0] + 3) {
          continue;
        }
        step = 6;
        const ImDrawVert& a = list->VtxBuffer[base];
        const ImDrawVert& c = list->VtxBuffer[base + 2];
        if (c.uv.x <= a.uv.x || c.uv.y <= a.uv.y || c.pos.x <= a.pos.x || c.pos.y <= a.pos.y)
          continue;
        const Glyph* g = glyphAt(0.5f * (a.uv.x + c.uv.x), 0.5f * (a.uv.y + c.uv.y));
        if (!g) continue;
        // Texture to screen is linear along each axis, trimmed or not.
        const float kx = (c.pos.x - a.pos.x) / (c.uv.x - a.uv.x);
        const float ky = (c.pos.y - a.pos.y) / (c.uv.y - a.uv.y);
        const float pen = a.pos.x + (0.5f * (g->u0 + g->u1) - a.uv.x) * kx;
        const float scale = kx * (g->u1 - g->u0) / (2 * kReach);
        const float inkX0 = pen + g->inkX0 * scale, inkX1 = pen + g->inkX1 * scale;
        const float inkY0 = a.pos.y + (g->v0 - a.uv.y) * ky;
        const float inkY1 = a.pos.y + (g->v1 - a.uv.y) * ky;
        const float lineTop = inkY0 - g->y0 * scale;
        // Input fields scroll their own text (fieldScrollsText): what they show of a glyph,
        // its quad trimmed to the field, lies inside the field.
        const float midX = 0.5f * (std::max(a.pos.x, clip.x) + std::min(c.pos.x, clip.z));
        const float midY = 0.5f * (inkY0 + inkY1);
        bool exempt = false;
        for (const TextExemption& e : textExemptions())
          exempt |= midX >= e.x0 && midX <= e.x1 && midY >= e.y0 && midY <= e.y1;
        if (exempt) continue;
        if (!run.text.empty() && (std::abs(lineTop - runY) > 0.5f || pen < lastPen)) flush();
        if (run.text.empty()) {
          run.window = owner;
          run.x = pen;
          run.y = lineTop;
          runY = lineTop;
        }
        lastPen = pen;
        appendUtf8(run.text, g->codepoint);
        // What shows of the glyph: its (CPU-trimmed) quad inside the command's scissor.
        const float visX0 = std::max(a.pos.x, clip.x), visX1 = std::min(c.pos.x, clip.z);
        const float visY0 = std::max(a.pos.y, clip.y), visY1 = std::min(c.pos.y, clip.w);
        const bool r = inkX1 > visX1 + kTolerance, lft = inkX0 < visX0 - kTolerance;
        const bool t = inkY0<visY0 - kTolerance, b = inkY1> visY1 + kTolerance;
        if (!(r || lft || t || b)) continue;
        cut = true;
        run.right |= r;
        run.left |= lft;
        run.top |= t;
        run.bottom |= b;
        // In a window with a scrollbar in that direction the rest is a scroll away (table
        // rows under a frozen header, a strip of thumbnails, long log lines).
        // Sideways only at the window's edge: a cell or a frame cut inside it stays cut.
        if (window && window->ScrollbarX &&
            ((r && visX1 >= window->InnerClipRect.Max.x - 1) ||
             (lft && visX0 <= window->InnerClipRect.Min.x + 1)))
          run.scrollsHorizontally = true;
        if (window && window->ScrollbarY && (t || b)) run.scrollsVertically = true;
      }
      flush();
    }
  }
  return out;
}

}  // namespace lgp::ui
