// Controls: the problem (load a scene file, generate a random one), the search (run / pause /
// step / reset), its options, and live counters.
#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>

#include "lgp/search/worker_pool.hpp"
#include "lgp/ui/file_browser.hpp"
#include "lgp/ui/panels.hpp"
#include "lgp/ui/text_fit.hpp"

namespace lgp::ui {

std::string bestScoreText(const planner::Snapshot& s) {
  if (s.candidates.empty()) return "-";
  const search::Level1Result& e = s.candidates.front().candidate.levels.level1;
  char b[64];
  std::snprintf(b, sizeof b, "%.4g%s", e.score, e.feasible() ? "" : " (infeasible)");
  return b;
}

namespace {

void problemSection(UiState& ui) {
  textWrapped("Scene: " + ui.sceneLabel, ImGui::GetFontSize());
  static char path[512];
  // The buffer mirrors UiState::scenePath; ImGui edits it in place.
  std::snprintf(path, sizeof path, "%s", ui.scenePath.c_str());
  ImGui::SetNextItemWidth(-120);
  // Empty after Generate: the problem exists only here until Export writes it.
  if (ImGui::InputTextWithHint("##scene", "generated, not saved (Export writes it)", path,
                               sizeof path))
    ui.scenePath = path;
  fieldScrollsText(ui.scenePath);
  ui.recordItem("controls.scenePath");
  ImGui::SameLine();
  if (ImGui::Button("Load")) ui.requestDiscarding(Command::Kind::kLoadScene);
  ui.recordItem("controls.load");
  ImGui::SameLine();
  if (ImGui::Button("Browse")) {
    ui.browsingScene = true;
    const std::filesystem::path p(ui.scenePath);
    ui.browseDir = ui.scenePath.empty() ? "" : p.parent_path().string();
  }
  ui.recordItem("controls.browse");
  // Why the last Load or Generate failed, beside the fields (the log has it too).
  if (!ui.problemError.empty()) {
    textWrappedColoured(ImVec4(1, 0.45f, 0.45f, 1), ui.problemError);
    ui.recordItem("controls.problemError");
  }

  ImGui::SetNextItemWidth(90);
  ImGui::InputInt("objects", &ui.generateObjects);
  ui.generateObjects = std::clamp(ui.generateObjects, 1, 1000);
  sameLineIfFits(labelledWidth(90, "seed##gen"));
  ImGui::SetNextItemWidth(90);
  ImGui::InputInt("seed##gen", &ui.generateSeed);
  ui.generateSeed = std::max(0, ui.generateSeed);
  ImGui::Checkbox("with a cup", &ui.generateCup);
  sameLineIfFits(buttonWidth("Generate"));
  if (ImGui::Button("Generate")) ui.requestDiscarding(Command::Kind::kGenerate);
  if (ImGui::Button("Export")) ui.request(Command::Kind::kExport);
  ui.recordItem("controls.export");
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip(
        "Ctrl+E: the scene with the options in effect, the plan and tree JSON and a\n"
        "screenshot into %s",
        ui.exportDir.c_str());
  sameLineIfFits(checkboxWidth("self-contained"));
  ImGui::Checkbox("self-contained", &ui.exportSelfContained);
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip(
        "Copy the domain and the meshes beside the exported scene, which then names the\n"
        "copies: the directory can be moved or sent as a whole. Off: the scene names the\n"
        "originals by paths relative to the export directory.");
  static char dir[512];
  std::snprintf(dir, sizeof dir, "%s", ui.exportDir.c_str());
  ImGui::AlignTextToFramePadding();
  ImGui::TextDisabled("to");
  ImGui::SameLine();
  ImGui::SetNextItemWidth(-62);
  if (ImGui::InputText("##exportDir", dir, sizeof dir)) ui.exportDir = dir;
  fieldScrollsText("The directory exports and screenshots go to: " + ui.exportDir);
  ImGui::SameLine();
  if (ImGui::Button("Browse##export")) ui.browsingExport = true;
  if (!ui.exportError.empty()) {
    textWrappedColoured(ImVec4(1, 0.45f, 0.45f, 1), ui.exportError);
    ui.recordItem("controls.exportError");
  }
  // Sessions: the search and the view, to open again (the search replayed: the same tree).
  if (ImGui::Button("Save session")) ui.request(Command::Kind::kSaveSession);
  ui.recordItem("controls.saveSession");
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip(
        "Ctrl+S: the scene, the iterations run, the candidates refined, the view, and the\n"
        "plan and tree, as one JSON file in %s (lgp verify reads its plan)",
        ui.exportDir.c_str());
  sameLineIfFits(buttonWidth("Open session"));
  if (ImGui::Button("Open session")) {
    ui.browsingSession = true;
    if (ui.browseSessionDir.empty()) ui.browseSessionDir = ui.exportDir;
  }
  ui.recordItem("controls.openSession");
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("Ctrl+O: runs a saved session's search again and restores its view");
  if (!ui.sessionStatus.empty()) textWrappedColoured(ImVec4(0.6f, 0.8f, 1.f, 1), ui.sessionStatus);
}

void searchSection(const planner::Snapshot& s, UiState& ui) {
  const bool running = s.state == planner::RunState::kRunning;
  if (ImGui::Button(running ? "Pause" : "Run", ImVec2(60, 0)))
    ui.request(running ? Command::Kind::kPause : Command::Kind::kRun);
  sameLineIfFits(buttonWidth("Step 1"));
  if (ImGui::Button("Step 1")) ui.request(Command::Kind::kStep, 1);
  sameLineIfFits(buttonWidth("Step 10"));
  if (ImGui::Button("Step 10")) ui.request(Command::Kind::kStep, 10);
  sameLineIfFits(buttonWidth("Reset"));
  if (ImGui::Button("Reset")) ui.request(Command::Kind::kReset);
  const ImVec4 colour = s.state == planner::RunState::kFailed ? ImVec4(1, 0.4f, 0.4f, 1)
                        : running                             ? ImVec4(0.5f, 1, 0.5f, 1)
                                                              : ImVec4(0.85f, 0.85f, 0.85f, 1);
  // The state, then why (a message that starts with the state's name says both).
  const std::string state = planner::runStateName(s.state);
  const bool says = s.message.compare(0, state.size(), state) == 0;
  textWrappedColoured(
      colour, says || s.message.empty() ? (says ? s.message : state) : state + " " + s.message,
      ImGui::GetFontSize());
}

// An input `preferred` pixels wide (at least `least`) with its label after it, narrower where the
// panel is.
void itemWidthBeside(const char* label, float preferred = 120, float least = 70) {
  const float room = ImGui::GetContentRegionAvail().x - labelledWidth(0, label);
  ImGui::SetNextItemWidth(std::clamp(room, least, preferred));
}

void optionsSection(UiState& ui) {
  search::Options& o = ui.options;
  // The combo's order: guided (the default), mcts, random.
  constexpr search::Mode kModes[] = {search::Mode::kGuided, search::Mode::kMcts,
                                     search::Mode::kRandom};
  int mode = static_cast<int>(std::find(std::begin(kModes), std::end(kModes), o.mode) -
                              std::begin(kModes));
  itemWidthBeside("mode");
  if (ImGui::Combo("mode", &mode, "guided\0mcts\0random\0")) o.mode = kModes[mode];
  itemWidthBeside("threads");
  ImGui::SliderInt("threads", &o.threads, 1,
                   std::clamp(2 * search::hardwareThreads(), 2, search::kMaxThreads));
  // Run stops at whichever budget is spent first (or at the bound of the pieces).
  itemWidthBeside("time budget, s");
  ImGui::InputDouble("time budget, s", &o.seconds, 10, 60, "%.0f");
  if (!std::isfinite(o.seconds)) o.seconds = 3600;
  o.seconds = std::clamp(o.seconds, 1.0, 1e7);
  itemWidthBeside("iteration budget");
  ImGui::InputInt("iteration budget", &o.rollouts, 10, 100);
  o.rollouts = std::max(1, o.rollouts);
  itemWidthBeside("top K");
  ImGui::InputInt("top K", &o.topK);
  o.topK = std::clamp(o.topK, 1, 100);
  itemWidthBeside("exploration");
  float c = static_cast<float>(o.exploration);
  if (ImGui::SliderFloat("exploration", &c, 0.f, 4.f, "%.3f")) o.exploration = c;
  int objective = ui.objective == scene::ObjectiveType::kTower ? 0 : 1;
  itemWidthBeside("objective");
  if (ui.sceneHasCup) {
    if (ImGui::Combo("objective", &objective, "tower\0cup_height\0"))
      ui.objective =
          objective == 0 ? scene::ObjectiveType::kTower : scene::ObjectiveType::kCupHeight;
  } else {
    ImGui::TextDisabled("objective: tower (no cup)");
  }
  int seed = static_cast<int>(std::min<std::uint64_t>(o.seed, 1u << 30));
  itemWidthBeside("search seed");
  if (ImGui::InputInt("search seed", &seed)) o.seed = static_cast<std::uint64_t>(std::max(0, seed));
  if (ImGui::Button("Apply options")) ui.request(Command::Kind::kApplyOptions);
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip(
        "Budgets, threads and exploration apply now; mode, seed and objective "
        "at the next reset (the objective rebuilds the planner)");
}

void countersSection(const planner::Snapshot& s, const UiState& ui) {
  const search::Counters& c = s.counters;
  // The names as wide as the longest, the values in what is left, wrapped at spaces.
  if (!ImGui::BeginTable("counters", 2, ImGuiTableFlags_SizingFixedFit)) return;
  ImGui::TableSetupColumn("name", ImGuiTableColumnFlags_WidthFixed);
  ImGui::TableSetupColumn("value", ImGuiTableColumnFlags_WidthStretch);
  auto row = [](const char* name, const char* fmt, auto... v) {
    ImGui::TableNextRow();
    ImGui::TableSetColumnIndex(0);
    ImGui::TextUnformatted(name);
    ImGui::TableSetColumnIndex(1);
    char text[256];
    std::snprintf(text, sizeof text, fmt, v...);
    textWrapped(text);
  };
  // Budgets beyond reach (the window's default) are not shown as a fraction.
  if (s.state == planner::RunState::kIdle && c.iterations == 0)
    row("iterations", "0, not started");
  else if (s.options.rollouts >= 100000000)
    row("iterations", "%d", c.iterations);
  else
    row("iterations", "%d / %d", c.iterations, s.options.rollouts);
  if (ui.showTimings && std::isfinite(s.options.seconds))
    row("search time", "%.1f / %.0f s", c.seconds, s.options.seconds);
  if (ui.showTimings) row("rollouts/s", "%.0f", ui.rolloutsPerSecond);
  row("nodes", "%d", s.totalNodes);
  row("cache hits", "%lld (%d states)", static_cast<long long>(c.cacheHits), c.cacheEntries);
  const search::LevelCounters& l1 = c.levels[0];
  row("level-1 solves", "%d (%d feasible)", l1.evaluations, l1.feasible);
  if (ui.showTimings) row("median solve", "%.3g ms", l1.medianSeconds * 1e3);
  row("best r - f", "%s", bestScoreText(s).c_str());
  if (s.levels >= 2) {
    // Levels 2 and 3 (the multi-bound search): what was refined, and the queue in rank order.
    row("refined", "%d (%d refuted, %d repaired)", c.refinements, c.refuted, c.repaired);
    std::string running, queued;
    for (size_t i = 0; i < s.candidates.size(); ++i) {
      const search::LevelResults& l = s.candidates[i].candidate.levels;
      char id[24];  // snprintf, not "#" + to_string: GCC 12's -Wrestrict false positive
      std::snprintf(id, sizeof id, "#%zu", i + 1);
      using S = search::LevelStatus;
      if (l.level2.status == S::kRunning || l.level3.status == S::kRunning)
        running += std::string(running.empty() ? "" : " ") + id +
                   (l.level2.status == S::kRunning ? " (level 2)" : " (level 3)");
      else if (l.level2.status == S::kPending)
        queued += std::string(queued.empty() ? "" : " ") + id;
    }
    if (!running.empty() || !queued.empty())
      row("refining", "%s%s%s", running.empty() ? "-" : running.c_str(),
          queued.empty() ? "" : "; queued ", queued.c_str());
  }
  row("threads", "%d", s.options.threads);
  if (ui.showTimings)
    row("frame", "%.1f ms, %.0f fps", ui.frameMs, static_cast<double>(ImGui::GetIO().Framerate));
  ImGui::EndTable();
}

// The yes or no before a Load or Generate replaces a search (UiState::requestDiscarding).
void discardWindow(UiState& ui) {
  if (!ui.discardPending) return;
  const ImVec2 display = ImGui::GetIO().DisplaySize;
  ImGui::SetNextWindowPos(ImVec2(display.x / 2, display.y / 2), ImGuiCond_Appearing,
                          ImVec2(0.5f, 0.5f));
  ImGui::SetNextWindowSize(ImVec2(std::min(520.f, display.x - 40), 0), ImGuiCond_Appearing);
  bool open = true;
  if (ImGui::Begin("Discard the search?", &open,
                   ImGuiWindowFlags_NoCollapse | ImGuiWindowFlags_NoSavedSettings)) {
    const bool load = *ui.discardPending == Command::Kind::kLoadScene ||
                      *ui.discardPending == Command::Kind::kOpenSession;
    textWrappedf(
        "%s replaces the current search (%d nodes), its candidates and paths. Export or Save "
        "session first to keep them.",
        load ? ("Loading " + ui.discardTarget).c_str() : "Generating a problem", ui.searchNodes);
    if (ImGui::Button(load ? "Discard and load" : "Discard and generate")) {
      ui.request(*ui.discardPending);
      ui.discardPending.reset();
    }
    ui.recordItem("discard.yes");
    ImGui::SameLine();
    if (ImGui::Button("Cancel")) ui.discardPending.reset();
    ui.recordItem("discard.cancel");
  }
  ImGui::End();
  if (!open) ui.discardPending.reset();
}

}  // namespace

void browserWindows(UiState& ui) {
  std::string picked;
  if (fileBrowser("Open a scene", &ui.browsingScene, ui.browseDir, {".yaml", ".yml"}, &picked)) {
    ui.scenePath = picked;
    ui.requestDiscarding(Command::Kind::kLoadScene);
  }
  discardWindow(ui);
  if (fileBrowser("Export directory", &ui.browsingExport, ui.browseExportDir, {}, &picked))
    ui.exportDir = picked;
  if (fileBrowser("Open a session", &ui.browsingSession, ui.browseSessionDir, {".json"}, &picked)) {
    ui.sessionPath = picked;
    ui.requestDiscarding(Command::Kind::kOpenSession);
  }
}

void exportWindow(UiState& ui) {
  if (!ui.showExported) return;
  const ImVec2 display = ImGui::GetIO().DisplaySize;
  ImGui::SetNextWindowPos(ImVec2(display.x * 0.5f, display.y * 0.5f), ImGuiCond_Appearing,
                          ImVec2(0.5f, 0.5f));
  ImGui::SetNextWindowSize(ImVec2(std::min(620.f, display.x - 20.f), 0), ImGuiCond_Always);
  if (ImGui::Begin("Exported", &ui.showExported,
                   ImGuiWindowFlags_NoCollapse | ImGuiWindowFlags_NoResize)) {
    textWrappedf("Export %d: %zu files written:", ui.exportCount, ui.exported.size());
    for (const std::string& f : ui.exported) ImGui::BulletText("%s", f.c_str());
    textWrappedf(
        ui.exportedSelfContained
            ? "Self-contained: the scene names the copies of its domain and meshes beside it; "
              "move or send the directory as a whole. lgp plan runs the scene as the "
              "workbench did."
            : "The scene names its domain and meshes by paths relative to the export directory: "
              "moved elsewhere it no longer finds them (tick self-contained to copy them).");
    if (!ui.exportedCommand.empty()) {
      textWrappedf("To rerun it: %s", ui.exportedCommand.c_str());
      if (ImGui::Button("Copy command")) ImGui::SetClipboardText(ui.exportedCommand.c_str());
      ui.recordItem("exported.copy");
      ImGui::SameLine();
    }
    if (ImGui::Button("OK")) ui.showExported = false;
    ui.recordItem("exported.ok");
  }
  ImGui::End();
}

void controlsPanel(const PanelContext& c, UiState& ui) {
  if (!ImGui::Begin("Controls", nullptr,
                    ImGuiWindowFlags_NoCollapse | ImGuiWindowFlags_NoMove |
                        ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoBackground)) {
    ImGui::End();
    return;
  }
  problemSection(ui);
  ImGui::Separator();
  searchSection(c.snapshot, ui);
  ImGui::Separator();
  countersSection(c.snapshot, ui);
  if (ImGui::CollapsingHeader("Search options", ImGuiTreeNodeFlags_DefaultOpen)) optionsSection(ui);
  ImGui::End();
}

}  // namespace lgp::ui
