#include "lgp/ui/damage.hpp"

#include <GL/gl.h>
#include <backends/imgui_impl_opengl3.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <utility>

namespace lgp::ui {
namespace {

PixelRect unite(const PixelRect& a, const PixelRect& b) {
  if (a.empty()) return b;
  if (b.empty()) return a;
  return {std::min(a.x0, b.x0), std::min(a.y0, b.y0), std::max(a.x1, b.x1), std::max(a.y1, b.y1)};
}

bool overlap(const PixelRect& a, const PixelRect& b) {
  return a.x0 < b.x1 && b.x0 < a.x1 && a.y0 < b.y1 && b.y0 < a.y1;
}

// The pixels a triangle can touch: its vertices' bounds within its clip rectangle, rounded out
// and grown by a pixel (rasterization samples pixel centres; the backend truncates clips).
PixelRect pixelsOf(const ImDrawVert* v[3], const ImVec4& clip) {
  float x0 = std::min({v[0]->pos.x, v[1]->pos.x, v[2]->pos.x});
  float y0 = std::min({v[0]->pos.y, v[1]->pos.y, v[2]->pos.y});
  float x1 = std::max({v[0]->pos.x, v[1]->pos.x, v[2]->pos.x});
  float y1 = std::max({v[0]->pos.y, v[1]->pos.y, v[2]->pos.y});
  x0 = std::max(x0, clip.x), y0 = std::max(y0, clip.y);
  x1 = std::min(x1, clip.z), y1 = std::min(y1, clip.w);
  if (!(x1 > x0 && y1 > y0)) return {};
  return {static_cast<int>(std::floor(x0)) - 1, static_cast<int>(std::floor(y0)) - 1,
          static_cast<int>(std::ceil(x1)) + 1, static_cast<int>(std::ceil(y1)) + 1};
}

std::uint64_t mix(std::uint64_t h, std::uint64_t x) {
  h ^= x + 0x9e3779b97f4a7c15ull + (h << 6) + (h >> 2);
  h *= 0xff51afd7ed558ccdull;
  return h ^ (h >> 33);
}

template <class T>
std::uint64_t mixBytes(std::uint64_t h, const T& value) {
  static_assert(sizeof(T) % 4 == 0);
  std::uint32_t words[sizeof(T) / 4];
  std::memcpy(words, &value, sizeof(T));
  for (std::size_t i = 0; i + 1 < std::size(words); i += 2)
    h = mix(h, (std::uint64_t{words[i]} << 32) | words[i + 1]);
  if (std::size(words) % 2) h = mix(h, words[std::size(words) - 1]);
  return h;
}

}  // namespace

std::vector<PixelRect> DrawDamage::update(const ImDrawData& data,
                                          const std::vector<ImTextureID>& changedTextures) {
  const int width = std::max(0, static_cast<int>(data.DisplaySize.x * data.FramebufferScale.x));
  const int height = std::max(0, static_cast<int>(data.DisplaySize.y * data.FramebufferScale.y));
  const int cols = (width + kDamageTile - 1) / kDamageTile;
  const int rows = (height + kDamageTile - 1) / kDamageTile;
  std::vector<std::uint64_t> tiles(static_cast<size_t>(cols) * rows, 0);
  std::vector<char> dirty(tiles.size(), 0);
  // Draw data in another coordinate frame than the framebuffer's pixels, or a callback whose
  // drawing cannot be compared: all of it.
  bool hashed = data.DisplayPos.x == 0.f && data.DisplayPos.y == 0.f &&
                data.FramebufferScale.x == 1.f && data.FramebufferScale.y == 1.f && cols > 0 &&
                rows > 0;
  for (int l = 0; l < data.CmdListsCount && hashed; ++l) {
    const ImDrawList& dl = *data.CmdLists[l];
    for (const ImDrawCmd& cmd : dl.CmdBuffer) {
      if (cmd.UserCallback) {
        hashed = false;
        break;
      }
      const bool changed = std::find(changedTextures.begin(), changedTextures.end(),
                                     cmd.TextureId) != changedTextures.end();
      std::uint64_t base = mixBytes(0, cmd.ClipRect);
      base = mix(base, static_cast<std::uint64_t>(reinterpret_cast<std::uintptr_t>(cmd.TextureId)));
      for (unsigned i = 0; i + 2 < cmd.ElemCount; i += 3) {
        const ImDrawVert* v[3];
        std::uint64_t h = base;
        for (int k = 0; k < 3; ++k) {
          v[k] =
              &dl.VtxBuffer[static_cast<int>(cmd.VtxOffset + dl.IdxBuffer[cmd.IdxOffset + i + k])];
          h = mixBytes(h, *v[k]);
        }
        const PixelRect p = pixelsOf(v, cmd.ClipRect);
        if (p.empty()) continue;
        const int tx0 = std::clamp(p.x0 / kDamageTile, 0, cols - 1);
        const int tx1 = std::clamp((p.x1 - 1) / kDamageTile, 0, cols - 1);
        const int ty0 = std::clamp(p.y0 / kDamageTile, 0, rows - 1);
        const int ty1 = std::clamp((p.y1 - 1) / kDamageTile, 0, rows - 1);
        for (int ty = ty0; ty <= ty1; ++ty)
          for (int tx = tx0; tx <= tx1; ++tx) {
            const size_t t = static_cast<size_t>(ty) * cols + tx;
            tiles[t] = mix(tiles[t], h);
            if (changed) dirty[t] = 1;
          }
      }
    }
  }
  const std::vector<std::uint64_t> previous = std::move(tiles_);
  tiles_ = std::move(tiles);
  // A frame not hashed in full cannot be compared with: the next one is drawn whole too.
  const bool whole = !valid_ || !hashed || width != width_ || height != height_;
  valid_ = hashed;
  width_ = width;
  height_ = height;
  if (width == 0 || height == 0) return {};
  if (whole) return {PixelRect{0, 0, width, height}};
  auto damaged = [&](int tx, int ty) {
    const size_t t = static_cast<size_t>(ty) * cols + tx;
    return dirty[t] || tiles_[t] != previous[t];
  };
  // Runs of damaged tiles in each row, then runs of rows with the same run: disjoint rectangles.
  std::vector<PixelRect> rects;
  std::vector<PixelRect> open;  // the runs of the previous row, growing downwards
  for (int ty = 0; ty <= rows; ++ty) {
    std::vector<PixelRect> runs;
    for (int tx = 0; ty < rows && tx < cols;) {
      if (!damaged(tx, ty)) {
        ++tx;
        continue;
      }
      const int start = tx;
      while (tx < cols && damaged(tx, ty)) ++tx;
      runs.push_back({start * kDamageTile, ty * kDamageTile, std::min(tx * kDamageTile, width),
                      std::min((ty + 1) * kDamageTile, height)});
    }
    std::vector<PixelRect> next;
    for (PixelRect& r : runs) {
      auto same = std::find_if(open.begin(), open.end(),
                               [&](const PixelRect& o) { return o.x0 == r.x0 && o.x1 == r.x1; });
      if (same != open.end()) {
        same->y1 = r.y1;
        next.push_back(*same);
        open.erase(same);
      } else {
        next.push_back(r);
      }
    }
    rects.insert(rects.end(), open.begin(), open.end());  // ended above this row
    open = std::move(next);
  }
  return mergeRects(std::move(rects), width, height);
}

std::vector<PixelRect> mergeRects(std::vector<PixelRect> rects, int width, int height,
                                  double fullFraction, int maxRects) {
  for (PixelRect& r : rects) {
    r.x0 = std::clamp(r.x0, 0, width), r.x1 = std::clamp(r.x1, 0, width);
    r.y0 = std::clamp(r.y0, 0, height), r.y1 = std::clamp(r.y1, 0, height);
  }
  rects.erase(
      std::remove_if(rects.begin(), rects.end(), [](const PixelRect& r) { return r.empty(); }),
      rects.end());
  // Overlapping rectangles become their bounds, until none overlap (a union can meet a third).
  auto separate = [&rects] {
    for (bool merged = true; merged;) {
      merged = false;
      for (size_t i = 0; i < rects.size() && !merged; ++i)
        for (size_t j = i + 1; j < rects.size(); ++j)
          if (overlap(rects[i], rects[j])) {
            rects[i] = unite(rects[i], rects[j]);
            rects.erase(rects.begin() + static_cast<std::ptrdiff_t>(j));
            merged = true;
            break;
          }
    }
  };
  separate();
  while (static_cast<int>(rects.size()) > std::max(1, maxRects)) {
    size_t bi = 0, bj = 1;
    long long best = -1;
    for (size_t i = 0; i < rects.size(); ++i)
      for (size_t j = i + 1; j < rects.size(); ++j) {
        const long long added =
            unite(rects[i], rects[j]).area() - rects[i].area() - rects[j].area();
        if (best < 0 || added < best) best = added, bi = i, bj = j;
      }
    rects[bi] = unite(rects[bi], rects[bj]);
    rects.erase(rects.begin() + static_cast<std::ptrdiff_t>(bj));
    separate();
  }
  long long area = 0;
  for (const PixelRect& r : rects) area += r.area();
  if (static_cast<double>(area) > fullFraction * static_cast<double>(width) * height)
    return {PixelRect{0, 0, width, height}};
  return rects;
}

void renderDamaged(ImDrawData* data, const std::vector<PixelRect>& rects, const ImVec4& clear) {
  if (rects.empty() || data->CmdListsCount == 0) return;
  const int fbWidth = static_cast<int>(data->DisplaySize.x * data->FramebufferScale.x);
  const int fbHeight = static_cast<int>(data->DisplaySize.y * data->FramebufferScale.y);
  glEnable(GL_SCISSOR_TEST);
  glClearColor(clear.x, clear.y, clear.z, clear.w);
  for (const PixelRect& r : rects) {
    glScissor(r.x0, fbHeight - r.y1, r.x1 - r.x0, r.y1 - r.y0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  }
  glDisable(GL_SCISSOR_TEST);
  if (rects.size() == 1 && rects[0] == PixelRect{0, 0, fbWidth, fbHeight}) {
    ImGui_ImplOpenGL3_RenderDrawData(data);
    return;
  }
  // Each command once per rectangle it meets, clipped to it, in the lists' order: a pixel lies
  // in one rectangle, so it is drawn by the same commands in the same order as a full redraw.
  // The lists' command buffers are swapped for those, drawn in one pass, and given back.
  // Clips are intersected as the pixels the backend's scissor covers (it truncates the float
  // rectangle's corner and size), and given back as whole pixels, which it scissors exactly.
  std::vector<ImVector<ImDrawCmd>> kept(static_cast<size_t>(data->CmdListsCount));
  std::vector<ImDrawList*> drawn;
  for (int l = 0; l < data->CmdListsCount; ++l) {
    ImDrawList* dl = data->CmdLists[l];
    ImVector<ImDrawCmd> cmds;
    for (const ImDrawCmd& cmd : dl->CmdBuffer) {
      const ImVec4& c = cmd.ClipRect;
      if (cmd.ElemCount == 0 || !(c.z > c.x && c.w > c.y)) continue;
      const int gx = static_cast<int>(c.x), gw = static_cast<int>(c.z - c.x);
      const int gy = static_cast<int>(static_cast<float>(fbHeight) - c.w);
      const int gh = static_cast<int>(c.w - c.y);
      const PixelRect scissor{gx, fbHeight - gy - gh, gx + gw, fbHeight - gy};
      for (const PixelRect& r : rects) {
        const PixelRect s{std::max(scissor.x0, r.x0), std::max(scissor.y0, r.y0),
                          std::min(scissor.x1, r.x1), std::min(scissor.y1, r.y1)};
        if (s.empty()) continue;
        ImDrawCmd clipped = cmd;
        clipped.ClipRect = ImVec4(static_cast<float>(s.x0), static_cast<float>(s.y0),
                                  static_cast<float>(s.x1), static_cast<float>(s.y1));
        cmds.push_back(clipped);
      }
    }
    kept[static_cast<size_t>(l)].swap(dl->CmdBuffer);
    dl->CmdBuffer.swap(cmds);
    if (!dl->CmdBuffer.empty()) drawn.push_back(dl);
  }
  // Only the lists that draw something are uploaded.
  ImDrawData subset = *data;
  subset.CmdLists = drawn.data();
  subset.CmdListsCount = static_cast<int>(drawn.size());
  subset.TotalVtxCount = subset.TotalIdxCount = 0;
  for (ImDrawList* dl : drawn) {
    subset.TotalVtxCount += dl->VtxBuffer.Size;
    subset.TotalIdxCount += dl->IdxBuffer.Size;
  }
  if (subset.CmdListsCount > 0) ImGui_ImplOpenGL3_RenderDrawData(&subset);
  for (int l = 0; l < data->CmdListsCount; ++l)
    data->CmdLists[l]->CmdBuffer.swap(kept[static_cast<size_t>(l)]);
}

}  // namespace lgp::ui
