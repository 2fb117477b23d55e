// Viewport: the selected candidate's end configuration (or the scene's initial one), or the
// frame of its clip the timeline is at, rendered offscreen by the Workbench with the robot and
// shown as an image; mouse gestures drive the orbit camera.
#include <imgui.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>

#include "lgp/ui/panels.hpp"
#include "lgp/ui/text_fit.hpp"

namespace lgp::ui {

void viewportPanel(const PanelContext& c, UiState& ui) {
  ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, ImVec2(0, 0));
  const bool open = ImGui::Begin("Viewport", nullptr,
                                 ImGuiWindowFlags_NoCollapse | ImGuiWindowFlags_NoMove |
                                     ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoScrollbar |
                                     ImGuiWindowFlags_NoScrollWithMouse |
                                     // the image covers it: one full fill less for the
                                     // software rasterizer
                                     ImGuiWindowFlags_NoBackground |
                                     // the viewport alone is a picture, not a window
                                     (ui.viewportAlone ? ImGuiWindowFlags_NoTitleBar : 0));
  ImGui::PopStyleVar();
  if (!open) {
    ImGui::End();
    return;
  }
  const ImVec2 avail = ImGui::GetContentRegionAvail();
  // The Workbench renders at the size asked for here from the next frame on.
  ui.viewportWidth = std::max(1, static_cast<int>(avail.x));
  ui.viewportHeight = std::max(1, static_cast<int>(avail.y));
  const ImVec2 origin = ImGui::GetCursorScreenPos();
  if (ui.viewportTexture != 0) {
    ImGui::Image(reinterpret_cast<ImTextureID>(static_cast<std::uintptr_t>(ui.viewportTexture)),
                 avail, ImVec2(0, 1), ImVec2(1, 0));
  } else {
    ImGui::Dummy(avail);
  }
  // An invisible button over the image owns the mouse while a drag lasts (it keeps the gesture
  // even when the cursor leaves the image).
  ImGui::SetCursorScreenPos(origin);
  ImGui::InvisibleButton("view", ImVec2(std::max(1.f, avail.x), std::max(1.f, avail.y)),
                         ImGuiButtonFlags_MouseButtonLeft | ImGuiButtonFlags_MouseButtonRight |
                             ImGuiButtonFlags_MouseButtonMiddle);
  ui.recordItem("viewport.image");
  ImGuiIO& io = ImGui::GetIO();
  ui.viewportMouse = {-1, -1};
  ui.viewportClicked = ui.viewportDoubleClicked = false;
  if (ImGui::IsItemHovered() || ImGui::IsItemActive()) {
    ui.viewportMouse = {io.MousePos.x - origin.x, io.MousePos.y - origin.y};
    if (ImGui::IsMouseDragging(ImGuiMouseButton_Left))
      ui.camera.orbit(io.MouseDelta.x, io.MouseDelta.y);
    if (ImGui::IsMouseDragging(ImGuiMouseButton_Right) ||
        ImGui::IsMouseDragging(ImGuiMouseButton_Middle))
      ui.camera.pan(io.MouseDelta.x, io.MouseDelta.y, ui.viewportHeight);
    if (io.MouseWheel != 0) ui.camera.zoom(io.MouseWheel);
    // A click without a drag picks (the Workbench casts the ray against the draw list).
    if (ImGui::IsMouseReleased(ImGuiMouseButton_Left) && io.MouseDragMaxDistanceSqr[0] < 9.f)
      ui.viewportClicked = true;
    if (ImGui::IsMouseDoubleClicked(ImGuiMouseButton_Left)) ui.viewportDoubleClicked = true;
  }

  // Overlay: what is shown, and the body under the mouse.
  if (!ui.viewportCaption) {
    ImGui::End();
    return;
  }
  const planner::Snapshot& s = c.snapshot;
  ImDrawList* dl = ImGui::GetWindowDrawList();
  // Each line of the overlay elided to the picture's width.
  const float room = avail.x - 16;
  auto overlay = [dl, room](ImVec2 at, ImU32 colour, const char* text) {
    dl->AddText(at, colour, elide(text, room).c_str());
  };
  // The configuration on display (ui.display), then why a selected node is not shown yet.
  char line[256];
  const Display& d = ui.display;
  if (d.source == DisplaySource::kCandidate && d.candidate >= 0 &&
      d.candidate < static_cast<int>(s.candidates.size())) {
    const search::Level1Result& e = s.candidates[d.candidate].candidate.levels.level1;
    std::snprintf(line, sizeof line, "candidate #%d: r - f = %.4g, %d levels, height %.3f m%s",
                  d.candidate + 1, e.score, e.depth, e.height, e.feasible() ? "" : " (infeasible)");
  } else {
    std::snprintf(line, sizeof line, "%s", d.label.c_str());
  }
  const ImU32 captionColour = d.source == DisplaySource::kIterate ? IM_COL32(120, 220, 255, 255)
                                                                  : IM_COL32(235, 235, 235, 255);
  overlay(ImVec2(origin.x + 8, origin.y + 6), captionColour, line);
  float y = origin.y + 22;
  if (!d.note.empty()) {
    overlay(ImVec2(origin.x + 8, y), IM_COL32(170, 170, 170, 255), d.note.c_str());
    y += 16;
  }
  if (ui.ghostCandidate >= 0 && ui.ghostCandidate < static_cast<int>(s.candidates.size())) {
    std::snprintf(line, sizeof line, "ghost: candidate #%d", ui.ghostCandidate + 1);
    overlay(ImVec2(origin.x + 8, y), IM_COL32(140, 200, 255, 255), line);
    y += 16;
  }
  // While a clip plays or waits before its end, what the picture is (the Workbench draws the
  // clip's frame then, else the end configuration).
  const Clip* clip = ui.clip && !ui.clip->empty() ? ui.clip.get() : nullptr;
  if (clip && (ui.playback.playing || ui.playback.time < clip->duration()) &&
      (!d.ofNode() || ui.playback.playing || clip->source == ClipSource::kPhysics)) {
    const ClipSample sample = sampleClip(*clip, ui.playback.time);
    std::snprintf(line, sizeof line, "%s at %.2f s%s%s", clipSourceName(clip->source),
                  ui.playback.time, sample.phase >= 0 ? ": " : "",
                  sample.phase >= 0 ? clip->phases[sample.phase].label.c_str() : "");
    overlay(ImVec2(origin.x + 8, y), IM_COL32(255, 214, 90, 255), line);
  }
  if (!ui.hoveredBody.empty())
    overlay(ImVec2(origin.x + 8, origin.y + avail.y - 20), IM_COL32(255, 230, 120, 255),
            ui.hoveredBody.c_str());
  ImGui::End();
}

}  // namespace lgp::ui
