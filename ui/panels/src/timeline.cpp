// Timeline: plays ui.clip (the selected candidate's level-3 path or level-2 keyframes, or its
// physics replay). Buttons and the speed on one row, the scrub bar with the plan's phases as
// labelled bands and the keyframes as ticks, then where the playback is and what it plays.
#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "lgp/ui/panels.hpp"
#include "lgp/ui/text_fit.hpp"

namespace lgp::ui {
namespace {

constexpr float kBarHeight = 24.f;  // pixels

// Band colours: reaching (nothing held) and carrying, so the picks and places read as a rhythm.
constexpr ImU32 kReach = IM_COL32(58, 78, 110, 255);
constexpr ImU32 kCarry = IM_COL32(40, 112, 104, 255);
constexpr ImU32 kBandEdge = IM_COL32(20, 22, 26, 255);
constexpr ImU32 kPlayed = IM_COL32(255, 255, 255, 28);
constexpr ImU32 kCursor = IM_COL32(255, 214, 90, 255);
constexpr ImU32 kKeyTick = IM_COL32(235, 235, 235, 220);

// Where a phase's band ends on the time axis: where the next frame starts (the phase holds its
// last frame until then), the clip's end for the last frame.
double bandEnd(const Clip& clip, int lastFrame) {
  return clip.times[std::min(lastFrame + 1, clip.numFrames() - 1)];
}

// What a band says in its width: "carry cyl3" while an object is held, else "reach" and the
// action's first argument (the object it goes for); the tooltip has the whole action.
std::string shortLabel(const planner::Snapshot& s, const ClipPhase& ph) {
  if (ph.held >= 0 && ph.held < s.model->size()) return "carry " + s.model->bodies[ph.held].name;
  const std::string& a = ph.label;
  // Not an action ("physics: stands"): the label itself (it read "reach stands").
  if (a.empty() || a.front() != '(') return a;
  const std::size_t from = a.find(' ');
  if (from == std::string::npos) return a;
  const std::size_t to = a.find_first_of(" )", from + 1);
  return "reach " + a.substr(from + 1, to == std::string::npos ? std::string::npos : to - from - 1);
}

std::string heldName(const planner::Snapshot& s, int body) {
  if (body < 0 || body >= s.model->size()) return "";
  return s.model->bodies[body].name;
}

}  // namespace

std::string motionStatusText(const planner::Snapshot& s, int index) {
  if (index < 0 || index >= static_cast<int>(s.candidates.size()))
    return "No candidate shown: nothing to play.";
  const search::LevelResults& l = s.candidates[index].candidate.levels;
  using S = search::LevelStatus;
  if (!l.level1.feasible()) return "Level 1 is infeasible: levels 2 and 3 do not run for it.";
  if (l.level2.status == S::kNotRequested)
    return "Not refined (only the best level-1-feasible candidates get levels 2 and 3 by "
           "themselves; Refine asks for them).";
  if (!l.level2.solved()) return std::string("Level 2 ") + search::levelStatusName(l.level2.status);
  if (!l.level2.feasible())
    return std::string("Level 2 ") + search::levelStatusName(l.level2.status) + ": " +
           l.level2.reason;
  if (!l.level3.solved()) return std::string("Level 3 ") + search::levelStatusName(l.level3.status);
  return std::string("Level 3 ") + search::levelStatusName(l.level3.status) +
         (l.level3.reason.empty() ? "" : ": " + l.level3.reason);
}

namespace {

// The scrub bar: phases as bands, keyframes as ticks, the played part shaded, the cursor.
void scrubBar(const planner::Snapshot& s, UiState& ui, const Clip* clip) {
  Playback& p = ui.playback;
  const float width = std::max(8.f, ImGui::GetContentRegionAvail().x);
  const ImVec2 a = ImGui::GetCursorScreenPos();
  ImGui::InvisibleButton("scrub", ImVec2(width, kBarHeight));
  ui.recordItem("timeline.scrub");
  const ImVec2 b(a.x + width, a.y + kBarHeight);
  ImDrawList* dl = ImGui::GetWindowDrawList();
  dl->AddRectFilled(a, b, IM_COL32(34, 36, 42, 255));
  if (!clip) {
    dl->AddRect(a, b, kBandEdge);
    return;
  }
  const double duration = clip->duration();
  auto xOf = [&](double t) {
    return a.x + static_cast<float>(duration > 0 ? t / duration : 0.0) * width;
  };
  if (ImGui::IsItemActive() && duration > 0) {
    const float u = std::clamp((ImGui::GetIO().MousePos.x - a.x) / width, 0.f, 1.f);
    p.time = u * duration;
    p.playing = false;
  }
  int hovered = -1;
  const float mouseX = ImGui::GetIO().MousePos.x;
  for (int i = 0; i < static_cast<int>(clip->phases.size()); ++i) {
    const ClipPhase& ph = clip->phases[i];
    const float x0 = xOf(clip->times[ph.first]);
    const float x1 = std::max(x0 + 1.f, xOf(bandEnd(*clip, ph.last)));
    dl->AddRectFilled(ImVec2(x0, a.y), ImVec2(x1, b.y), ph.held >= 0 ? kCarry : kReach);
    dl->AddLine(ImVec2(x0, a.y), ImVec2(x0, b.y), kBandEdge);
    // The longest label that fits the band: "carry cyl3", "carry", "c" (the tooltip has the
    // whole action).
    const bool carry = ph.held >= 0;
    const bool action = !ph.label.empty() && ph.label.front() == '(';
    const std::string word = ph.label.substr(
        ph.label.find(": ") == std::string::npos ? 0 : ph.label.find(": ") + 2);  // "stands"
    const std::string label =
        action ? firstThatFits({shortLabel(s, ph), carry ? "carry" : "reach", carry ? "c" : "r"},
                               x1 - x0 - 6)
               : firstThatFits({ph.label, word, word.substr(0, 1)}, x1 - x0 - 6);
    if (!label.empty())
      dl->AddText(ImVec2(x0 + 4, a.y + 0.5f * (kBarHeight - ImGui::GetFontSize())),
                  IM_COL32(230, 232, 236, 255), label.c_str());
    if (ImGui::IsItemHovered() && mouseX >= x0 && mouseX < x1) hovered = i;
  }
  const float played = xOf(std::clamp(p.time, 0.0, duration));
  dl->AddRectFilled(a, ImVec2(played, b.y), kPlayed);
  for (int k : clip->keyframes) {
    if (k < 0 || k >= clip->numFrames()) continue;
    const float x = xOf(clip->times[k]);
    dl->AddTriangleFilled(ImVec2(x - 4, b.y), ImVec2(x + 4, b.y), ImVec2(x, b.y - 6), kKeyTick);
  }
  dl->AddLine(ImVec2(played, a.y - 2), ImVec2(played, b.y + 2), kCursor, 2.f);
  dl->AddRect(a, b, kBandEdge);
  if (hovered >= 0) {
    const ClipPhase& ph = clip->phases[hovered];
    ImGui::BeginTooltip();
    ImGui::Text("phase %d: %s", hovered + 1, ph.label.c_str());
    const std::string held = heldName(s, ph.held);
    if (!held.empty())
      ImGui::Text("carrying %s", held.c_str());
    else
      ImGui::TextUnformatted("reaching (nothing in the hand)");
    ImGui::Text("%.2f - %.2f s, frames %d - %d", clip->times[ph.first], bandEnd(*clip, ph.last),
                ph.first, ph.last);
    ImGui::EndTooltip();
  }
}

// The path / physics choice, once the candidate has a physics replay.
// What the timeline plays, where there is a choice: level 3's path, level 2's keyframes (a
// stepped view, once the path replaced them) and the physics replay.
void sourceChoice(const planner::Snapshot& s, UiState& ui) {
  Playback& p = ui.playback;
  const int k = ui.selectedCandidate;
  const search::Candidate* cand =
      k >= 0 && k < static_cast<int>(s.candidates.size()) ? &s.candidates[k].candidate : nullptr;
  const bool keyframes = cand && cand->motions[0] && cand->motions[0]->trajectory.numSlices() > 0;
  const bool path = cand && ((cand->motions[1] && cand->motions[1]->trajectory.numSlices() > 0) ||
                             (cand->trajectory && cand->trajectory->numSlices() > 0));
  const bool physics = ui.physicsClip && !ui.physicsClip->empty();
  if (!physics && !(keyframes && path)) return;
  enum { kPathChoice, kKeyframesChoice, kPhysicsChoice };
  const int now = p.showPhysics && physics               ? kPhysicsChoice
                  : p.showKeyframes && keyframes && path ? kKeyframesChoice
                                                         : kPathChoice;
  int choice = now;
  struct Option {
    int value;
    const char* label;
    const char* name;
    const char* tip;
  };
  std::vector<Option> options{{kPathChoice, "path", "timeline.path",
                               "the motion: level 3's path, else level 2's keyframes"}};
  if (keyframes && path)
    options.push_back({kKeyframesChoice, "keyframes", "timeline.keyframes",
                       "level 2's keyframes, each held (the solution level 3 started from)"});
  if (physics)
    options.push_back({kPhysicsChoice, "physics", "timeline.physics",
                       "the physics verifier's replay of the end configuration"});
  // Radio buttons where they fit on the line, else a combo box (a narrow window).
  const ImGuiStyle& style = ImGui::GetStyle();
  float radios = 0;
  for (const Option& o : options) radios += style.ItemSpacing.x + checkboxWidth(o.label);
  const float room =
      ImGui::GetWindowPos().x + ImGui::GetWindowContentRegionMax().x - ImGui::GetItemRectMax().x;
  ImGui::SameLine();
  if (radios + 80 <= room) {  // leaves the phase label a few words
    for (size_t i = 0; i < options.size(); ++i) {
      if (i > 0) ImGui::SameLine();
      if (ImGui::RadioButton(options[i].label, choice == options[i].value))
        choice = options[i].value;
      ui.recordItem(options[i].name);
      if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", options[i].tip);
    }
  } else {
    const char* shown = options.front().label;
    for (const Option& o : options)
      if (o.value == choice) shown = o.label;
    ImGui::SetNextItemWidth(buttonWidth("keyframes") + ImGui::GetFrameHeight());
    if (ImGui::BeginCombo("##source", shown)) {
      for (const Option& o : options)
        if (ImGui::Selectable(o.label, o.value == choice)) choice = o.value;
      ImGui::EndCombo();
    }
    ui.recordItem("timeline.source");
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("what the timeline plays");
  }
  if (choice != now) {
    p.showPhysics = choice == kPhysicsChoice;
    p.showKeyframes = choice == kKeyframesChoice;
    p.time = 0;  // each starts from its beginning
  }
}

// "Refine": levels 2 and 3 for a level-1-feasible candidate the refinement did not take (only
// the best refine.top get them by themselves).
void refineButton(const planner::Snapshot& s, UiState& ui) {
  const int k = ui.selectedCandidate;
  if (k < 0 || k >= static_cast<int>(s.candidates.size())) return;
  const search::LevelResults& l = s.candidates[k].candidate.levels;
  if (!l.level1.feasible() || l.level2.status != search::LevelStatus::kNotRequested) return;
  if (ImGui::SmallButton("Refine")) ui.request(Command::Kind::kRefine, k);
  ui.recordItem("timeline.refine");
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("run levels 2 and 3 for candidate #%d (after the refinement running now)",
                      k + 1);
  ImGui::SameLine();
}

}  // namespace

void togglePlayback(UiState& ui) {
  Playback& p = ui.playback;
  const Clip* clip = ui.clip.get();
  if (!clip || clip->empty()) {
    p.playing = false;
    return;
  }
  if (!p.playing && p.time >= clip->duration()) p.time = 0;
  p.playing = !p.playing;
}

void timelinePanel(const PanelContext& c, UiState& ui) {
  if (!ImGui::Begin("Timeline", nullptr,
                    ImGuiWindowFlags_NoCollapse | ImGuiWindowFlags_NoMove |
                        ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoBackground |
                        ImGuiWindowFlags_NoScrollbar | ImGuiWindowFlags_NoScrollWithMouse)) {
    ImGui::End();
    return;
  }
  const Clip* clip = ui.clip && !ui.clip->empty() ? ui.clip.get() : nullptr;
  Playback& p = ui.playback;
  auto seek = [&p](double t) {
    p.playing = false;
    p.time = t;
  };

  // --- Buttons ---------------------------------------------------------------------------------
  ImGui::BeginDisabled(clip == nullptr);
  if (ImGui::Button("|<") && clip) seek(jumpKeyframe(*clip, p.time, -1));
  ui.recordItem("timeline.previousKeyframe");
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("previous keyframe ([ or Page Up)");
  ImGui::SameLine(0, 2);
  if (ImGui::Button("<") && clip) seek(stepFrame(*clip, p.time, -1));
  ui.recordItem("timeline.back");
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("one frame back (Left)");
  ImGui::SameLine(0, 2);
  if (ImGui::Button(p.playing ? "Pause" : "Play", ImVec2(48, 0))) togglePlayback(ui);
  ui.recordItem("timeline.play");
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("play / pause (P)");
  ImGui::SameLine(0, 2);
  if (ImGui::Button(">") && clip) seek(stepFrame(*clip, p.time, +1));
  ui.recordItem("timeline.forward");
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("one frame forward (Right)");
  ImGui::SameLine(0, 2);
  if (ImGui::Button(">|") && clip) seek(jumpKeyframe(*clip, p.time, +1));
  ui.recordItem("timeline.nextKeyframe");
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("next keyframe (] or Page Down)");
  ImGui::EndDisabled();
  ImGui::SameLine();
  ImGui::SetNextItemWidth(84);
  ImGui::SliderFloat("##speed", &p.speed, 0.1f, 4.f, "%.1fx", ImGuiSliderFlags_Logarithmic);
  p.speed = std::clamp(p.speed, 0.1f, 4.f);
  ui.recordItem("timeline.speed");
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("playback speed (0.1x - 4x)");
  // The toggles, as many on the row as fit; the rest wrap to the text line's right.
  struct Toggle {
    const char* label;
    bool* value;
    const char* name;
    const char* tip;
  };
  const Toggle toggles[] = {
      {"loop", &p.loop, "timeline.loop", "start over at the end (L)"},
      {"robot", &p.showRobot, "timeline.robot", "draw the robot (B)"},
      {"trails", &p.trails, "timeline.trails", "paths of the hand and the moved objects (T)"},
      {"follow", &p.follow, "timeline.follow", "the camera follows the hand (F)"},
      {"pairs", &p.markers, "timeline.markers",
       "closest pairs of this frame: red below the margin, orange within 1 cm of it (M)"},
  };
  // As many as fit on the row; the rest behind "more" (a narrow panel has no room for them).
  constexpr int kToggles = static_cast<int>(std::size(toggles));
  const float spacing = ImGui::GetStyle().ItemSpacing.x;
  const float right = ImGui::GetWindowPos().x + ImGui::GetWindowContentRegionMax().x;
  const float more = buttonWidth("more") + spacing;
  float x = ImGui::GetItemRectMax().x;
  int shown = 0;
  for (float used = x; shown < kToggles; ++shown) {
    used += spacing + checkboxWidth(toggles[shown].label);
    if (used + (shown + 1 < kToggles ? more : 0) > right) break;
  }
  auto toggle = [&ui](const Toggle& t) {
    ImGui::Checkbox(t.label, t.value);
    ui.recordItem(t.name);
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", t.tip);
  };
  for (int i = 0; i < shown; ++i) {
    ImGui::SameLine();
    toggle(toggles[i]);
  }
  if (shown < kToggles) {
    ImGui::SameLine();
    if (ImGui::Button("more")) ImGui::OpenPopup("more toggles");
    ui.recordItem("timeline.more");
    if (ImGui::BeginPopup("more toggles")) {
      for (int i = shown; i < kToggles; ++i) toggle(toggles[i]);
      ImGui::EndPopup();
    }
  }

  // --- Scrub bar -------------------------------------------------------------------------------
  scrubBar(c.snapshot, ui, clip);

  // --- Where it is, what it plays
  // -----------------------------------------------------------------
  if (clip) {
    const ClipSample s = sampleClip(*clip, p.time);
    ImGui::Text("%.2f / %.2f s  frame %d / %d", std::clamp(p.time, 0.0, clip->duration()),
                clip->duration(), s.frame, clip->numFrames() - 1);
    ImGui::SameLine();
    const bool feasible = !clip->record || clip->record->feasible;
    ImGui::TextColored(feasible ? ImVec4(0.6f, 0.8f, 1.f, 1.f) : ImVec4(1.f, 0.5f, 0.45f, 1.f),
                       "%s%s", clipSourceName(clip->source), feasible ? "" : ", infeasible");
    sourceChoice(c.snapshot, ui);
    // What plays, in what is left of the line (the whole of it in the tooltip).
    ImGui::SameLine();
    if (!clip->caption.empty()) {
      ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyleColorVec4(ImGuiCol_TextDisabled));
      textElided(clip->caption);
      ImGui::PopStyleColor();
    } else if (s.phase >= 0) {
      // Numbered as the inspector numbers the candidate's actions (a phase is half of one: its
      // reach or its carry; the path may execute them in another order, bottom-up).
      const std::string& label = clip->phases[s.phase].label;
      std::string number;
      const int k = ui.selectedCandidate;
      if (k >= 0 && k < static_cast<int>(c.snapshot.candidates.size())) {
        const std::vector<std::string>& a = c.snapshot.candidates[k].candidate.actionTexts;
        const auto it = std::find(a.begin(), a.end(), label);
        if (it != a.end()) number = std::to_string(it - a.begin() + 1) + ". ";
      }
      textElided(number + label);
    }
  } else {
    refineButton(c.snapshot, ui);
    ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyleColorVec4(ImGuiCol_TextDisabled));
    textElided(motionStatusText(c.snapshot, ui.selectedCandidate));
    ImGui::PopStyleColor();
    sourceChoice(c.snapshot, ui);
  }
  ImGui::End();
}

}  // namespace lgp::ui
