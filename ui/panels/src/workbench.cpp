// The per-frame loop of the workbench (see workbench.hpp): snapshot, views, panels, commands.
#include "lgp/ui/workbench.hpp"

#include <GL/gl.h>
#include <GLFW/glfw3.h>
#include <backends/imgui_impl_opengl3.h>
#include <imgui.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <stdexcept>
#include <utility>

#include "lgp/core/timer.hpp"
#include "lgp/ui/damage.hpp"
#include "lgp/ui/panels.hpp"
#include "lgp/ui/text_fit.hpp"
#include "lgp/ui/tree_graph.hpp"

namespace lgp::ui {

std::vector<InputEvent> clickAt(float x, float y) {
  InputEvent move{InputEvent::Kind::kMouseMove, x, y};
  InputEvent down{InputEvent::Kind::kMouseDown, x, y};
  InputEvent up{InputEvent::Kind::kMouseUp, x, y};
  return {move, down, up};
}

Workbench::Workbench(scene::Scene scene, std::string scenePath, const planner::Options& options,
                     WorkbenchConfig config)
    : config_(std::move(config)), options_(options) {
  // The search, its workers and the refinement run below the frames' priority: on a machine
  // with few cores (the 2-core reference machine) the window stays smooth and the search gets
  // what the frames leave (docs/workbench.md, "Threads and the frame loop").
  options_.search.nice = std::max(options_.search.nice, config_.backgroundNice);
  applyRunBudget(options_.search);
  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGuiIO& io = ImGui::GetIO();
  io.IniFilename = nullptr;  // the layout is computed, never restored from a file
  io.LogFilename = nullptr;
  ImGui::StyleColorsDark();
  ImGui::GetStyle().WindowRounding = 0;
  if (config_.textAudit) textAudit_ = std::make_unique<TextAudit>(io.Fonts);
  if (!ImGui_ImplOpenGL3_Init("#version 330")) {
    ImGui::DestroyContext();
    throw std::runtime_error("ImGui OpenGL3 backend: initialization failed");
  }
  render::RendererOptions ro;
  ro.shadowMapSize = config_.shadowMapSize;
  renderer_ = std::make_unique<render::Renderer>(ro);
  viewport_ = std::make_unique<render::Framebuffer>(640, 400);
  damage_ = std::make_unique<DrawDamage>();
  ui_.options = options_.search;
  ui_.exportDir = config_.exportDir;
  ui_.viewportAlone = config_.panels == PanelSet::kViewport;
  replacePlanner(std::move(scene), std::move(scenePath));
}

Workbench::~Workbench() {
  planner_.reset();  // stops the search thread cleanly
  for (std::future<void>& f : retiring_) f.wait();
  if (inspection_.valid()) inspection_.wait();
  if (physics_.valid()) physics_.wait();
  thumbnails_.clear();
  viewport_.reset();
  canvas_.reset();
  renderer_.reset();
  ImGui_ImplOpenGL3_Shutdown();
  ImGui::DestroyContext();
}

void Workbench::applyRunBudget(search::Options& o) const {
  if (config_.runIterations > 0) o.rollouts = config_.runIterations;
  if (config_.runSeconds > 0) o.seconds = config_.runSeconds;
}

bool Workbench::busy() const {
  return snapshot_->state == planner::RunState::kRunning || ui_.inspectionPending ||
         ui_.physicsPending || !input_.empty() || !keysUp_.empty() || ui_.playback.playing ||
         snapshot_->refining > 0;
}

void Workbench::queueInput(const std::vector<InputEvent>& events) {
  input_.insert(input_.end(), events.begin(), events.end());
}

void Workbench::takeSnapshot() {
  std::shared_ptr<const planner::Snapshot> s = planner_->snapshot();
  if (s->version == lastVersion_ && snapshot_) return;
  const std::shared_ptr<const planner::Snapshot> previous = snapshot_;
  snapshot_ = std::move(s);
  lastVersion_ = snapshot_->version;
  const planner::Snapshot& now = *snapshot_;
  candidateLevels_ = candidateStatusesByNode(now);  // candidates x depth, not nodes

  // The path of the latest iteration: to the leaf its backup ended at (Counters::lastLeaf;
  // one path, however many iterations ran since the previous snapshot). Without it (a
  // snapshot of another kind of search): when the tree grew, the path to the newest node;
  // otherwise the nodes whose visits changed since the previous snapshot.
  const int leaf = now.counters.lastLeaf;
  if (leaf >= 0 && leaf < static_cast<int>(now.nodes.size())) {
    if (!previous || previous->counters.iterations != now.counters.iterations)
      ui_.lastPath = pathTo(now, leaf);
  } else if (previous && previous->nodes.size() < now.nodes.size()) {
    ui_.lastPath = pathTo(now, static_cast<int>(now.nodes.size()) - 1);
  } else if (previous && previous->nodes.size() == now.nodes.size()) {
    std::vector<int> touched;
    for (std::size_t i = 0; i < now.nodes.size(); ++i)
      if (now.nodes[i].visits != previous->nodes[i].visits) touched.push_back(static_cast<int>(i));
    if (!touched.empty()) ui_.lastPath = std::move(touched);
  } else {
    ui_.lastPath.clear();
  }

  if (now.state != lastState_) {
    const bool failed = now.state == planner::RunState::kFailed;
    std::string line = std::string("search ") + planner::runStateName(now.state);
    if (!now.message.empty()) line += ": " + now.message;
    ui_.addLog(failed ? LogLevel::kError : LogLevel::kInfo, line);
    lastState_ = now.state;
  }
  // Follow the best candidate until the user picks one; a picked one (and the ghost) is followed
  // by its final state when the ranking shifts (its clip keeps playing), its index kept when it
  // left the top K; keep indices inside the snapshot.
  const int n = static_cast<int>(now.candidates.size());
  auto follow = [&](int& index) {
    if (!previous || index < 0 || index >= static_cast<int>(previous->candidates.size())) return;
    const std::uint64_t hash = previous->candidates[index].candidate.stateHash;
    for (int i = 0; i < n; ++i)
      if (now.candidates[i].candidate.stateHash == hash) index = i;
  };
  if (ui_.candidateChosen) follow(ui_.selectedCandidate);
  follow(ui_.ghostCandidate);
  if (!ui_.candidateChosen) ui_.selectedCandidate = n > 0 ? 0 : -1;
  if (ui_.selectedCandidate >= n) ui_.selectedCandidate = n - 1;
  if (ui_.ghostCandidate >= n) ui_.ghostCandidate = -1;
  if (ui_.selectedNode >= static_cast<int>(now.nodes.size())) ui_.selectedNode = -1;

  // Rollouts per second over windows of at least half a second of UI time.
  if (ui_.time - rateTime_ >= 0.5 || now.counters.iterations < rateIterations_) {
    const double dt = ui_.time - rateTime_;
    ui_.rolloutsPerSecond = dt > 0 && now.counters.iterations >= rateIterations_
                                ? (now.counters.iterations - rateIterations_) / dt
                                : 0;
    rateTime_ = ui_.time;
    rateIterations_ = now.counters.iterations;
  }
  if (now.state != planner::RunState::kRunning && now.counters.seconds > 0)
    ui_.rolloutsPerSecond = now.counters.iterations / now.counters.seconds;
}

void Workbench::applyInput() {
  ImGuiIO& io = ImGui::GetIO();
  for (int k : keysUp_) io.KeysDown[k] = false;
  keysUp_.clear();
  io.KeyCtrl = io.KeyShift = false;
  // Apply events until one changes a button or key: ImGui needs a frame to see each change.
  while (!input_.empty()) {
    const InputEvent e = input_.front();
    input_.pop_front();
    bool change = false;
    switch (e.kind) {
      case InputEvent::Kind::kMouseMove:
        io.MousePos = ImVec2(e.x, e.y);
        break;
      case InputEvent::Kind::kMouseDown:
        io.MousePos = ImVec2(e.x, e.y);
        if (e.button >= 0 && e.button < IM_ARRAYSIZE(io.MouseDown)) io.MouseDown[e.button] = true;
        change = true;
        break;
      case InputEvent::Kind::kMouseUp:
        io.MousePos = ImVec2(e.x, e.y);
        if (e.button >= 0 && e.button < IM_ARRAYSIZE(io.MouseDown)) io.MouseDown[e.button] = false;
        change = true;
        break;
      case InputEvent::Kind::kWheel:
        io.MouseWheel += e.wheel;
        change = true;
        break;
      case InputEvent::Kind::kKey:
        if (e.key < 0 || e.key >= IM_ARRAYSIZE(io.KeysDown)) break;  // not a key ImGui knows
        io.KeysDown[e.key] = true;
        io.KeyCtrl = e.ctrl;
        io.KeyShift = e.shift;
        keysUp_.push_back(e.key);
        change = true;
        break;
    }
    if (change) break;
  }
}

void Workbench::handleShortcuts() {
  const ImGuiIO& io = ImGui::GetIO();
  if (ImGui::IsKeyPressed(GLFW_KEY_F1, false)) ui_.showHelp = !ui_.showHelp;
  if (io.WantTextInput) return;  // typing into a field is not a shortcut
  if (io.KeyCtrl) {
    if (ImGui::IsKeyPressed(GLFW_KEY_P, false)) ui_.request(Command::Kind::kScreenshot);
    if (ImGui::IsKeyPressed(GLFW_KEY_E, false)) ui_.request(Command::Kind::kExport);
    if (ImGui::IsKeyPressed(GLFW_KEY_S, false)) ui_.request(Command::Kind::kSaveSession);
    if (ImGui::IsKeyPressed(GLFW_KEY_O, false)) {
      ui_.browsingSession = true;
      if (ui_.browseSessionDir.empty()) ui_.browseSessionDir = ui_.exportDir;
    }
    if (ImGui::IsKeyPressed(GLFW_KEY_Q, false)) ui_.request(Command::Kind::kQuit);
    return;
  }
  if (ImGui::IsKeyPressed(GLFW_KEY_SPACE, false)) ui_.request(Command::Kind::kToggleRun);
  if (ImGui::IsKeyPressed(GLFW_KEY_S, false))
    ui_.request(Command::Kind::kStep, io.KeyShift ? 10 : 1);
  if (ImGui::IsKeyPressed(GLFW_KEY_R, false)) ui_.request(Command::Kind::kReset);
  // Home: the camera back to the default view that fits the shown scene (MuJoCo, RViz: reset).
  if (ImGui::IsKeyPressed(GLFW_KEY_HOME, false)) ui_.cameraFrameRequested = true;

  // Playback (the timeline's buttons): letters that the search's keys leave free, arrows and
  // brackets (or Page Up / Page Down, for keyboards without brackets) for frames and keyframes.
  Playback& p = ui_.playback;
  if (ImGui::IsKeyPressed(GLFW_KEY_P, false)) togglePlayback(ui_);
  if (ImGui::IsKeyPressed(GLFW_KEY_L, false)) p.loop = !p.loop;
  if (ImGui::IsKeyPressed(GLFW_KEY_T, false)) p.trails = !p.trails;
  if (ImGui::IsKeyPressed(GLFW_KEY_F, false)) p.follow = !p.follow;
  if (ImGui::IsKeyPressed(GLFW_KEY_B, false)) p.showRobot = !p.showRobot;
  if (ImGui::IsKeyPressed(GLFW_KEY_M, false)) p.markers = !p.markers;
  if (ui_.clip && !ui_.clip->empty()) {
    const Clip& clip = *ui_.clip;
    auto seek = [&p](double t) {
      p.playing = false;
      p.time = t;
    };
    // Arrows repeat while held (a slow scrub); keyframe jumps do not.
    if (ImGui::IsKeyPressed(GLFW_KEY_LEFT, true)) seek(stepFrame(clip, p.time, -1));
    if (ImGui::IsKeyPressed(GLFW_KEY_RIGHT, true)) seek(stepFrame(clip, p.time, +1));
    if (ImGui::IsKeyPressed(GLFW_KEY_LEFT_BRACKET, false) ||
        ImGui::IsKeyPressed(GLFW_KEY_PAGE_UP, false))
      seek(jumpKeyframe(clip, p.time, -1));
    if (ImGui::IsKeyPressed(GLFW_KEY_RIGHT_BRACKET, false) ||
        ImGui::IsKeyPressed(GLFW_KEY_PAGE_DOWN, false))
      seek(jumpKeyframe(clip, p.time, +1));
  }
}

void Workbench::drawPanels(int width, int height) {
  const auto rects =
      computeLayout(config_.panels, static_cast<float>(width), static_cast<float>(height));
  const PanelContext context{*snapshot_, candidateLevels_};
  using Panel = void (*)(const PanelContext&, UiState&);
  const std::pair<PanelId, Panel> panels[] = {
      {PanelId::kControls, controlsPanel},     {PanelId::kInspector, inspectorPanel},
      {PanelId::kViewport, viewportPanel},     {PanelId::kTimeline, timelinePanel},
      {PanelId::kCandidates, candidatesPanel}, {PanelId::kTree, treePanel},
      {PanelId::kSolver, solverPanel},         {PanelId::kLog, logPanel},
  };
  ui_.searchNodes = snapshot_->totalNodes;  // what a Load or Generate would discard
  for (const auto& [id, draw] : panels) {
    const Rect& r = rects[static_cast<int>(id)];
    if (r.empty()) continue;
    ImGui::SetNextWindowPos(ImVec2(r.x, r.y), ImGuiCond_Always);
    ImGui::SetNextWindowSize(ImVec2(r.w, r.h), ImGuiCond_Always);
    draw(context, ui_);
  }
  helpWindow(ui_);
  exportWindow(ui_);
  browserWindows(ui_);
}

namespace {

// The panels draw no background (ImGuiWindowFlags_NoBackground): the clear paints it, which
// the software rasterizer does far faster than a textured, blended fill per window.
ImVec4 clearColour() {
  const ImVec4 bg = ImGui::GetStyle().Colors[ImGuiCol_WindowBg];
  return ImVec4(bg.x * bg.w, bg.y * bg.w, bg.z * bg.w, 1.f);
}

}  // namespace

render::Image Workbench::redrawnInFull() {
  ImDrawData* data = ImGui::GetDrawData();
  if (!canvas_ || !data || !data->Valid)
    throw std::logic_error("Workbench::redrawnInFull: no frame drawn yet");
  const unsigned previous = render::Framebuffer::boundDrawFramebuffer();
  render::Framebuffer scratch(canvas_->width(), canvas_->height());
  scratch.bind();
  renderDamaged(data, {PixelRect{0, 0, canvas_->width(), canvas_->height()}}, clearColour());
  render::Image out = scratch.read();
  render::Framebuffer::bindHandle(previous);
  return out;
}

void Workbench::frame(const FrameInput& in) {
  ImGuiIO& io = ImGui::GetIO();
  const unsigned target = render::Framebuffer::boundDrawFramebuffer();
  Stopwatch whole;
  Stopwatch clock;
  times_ = FrameTimes{};
  takeSnapshot();
  advanceReplay();
  updateClip();
  pollInspection(config_.headless);
  updateNodeInfo();
  updateDisplay();
  pollPhysics(config_.headless);
  followSelection();
  times_.snapshot = clock.seconds() * 1e3;
  clock.reset();
  renderViews();
  times_.views = clock.seconds() * 1e3;
  clock.reset();

  ImGui_ImplOpenGL3_NewFrame();
  if (in.platformNewFrame) {
    in.platformNewFrame();
  } else {
    io.DisplaySize = ImVec2(static_cast<float>(in.width), static_cast<float>(in.height));
    io.DisplayFramebufferScale = ImVec2(1, 1);
    io.DeltaTime = static_cast<float>(config_.frameSeconds);
    applyInput();
  }
  ui_.time += io.DeltaTime;
  textExemptions().clear();
  ImGui::NewFrame();
  handleShortcuts();
  drawPanels(in.width, in.height);
  ImGui::Render();
  times_.panels = clock.seconds() * 1e3;
  times_.vertices = ImGui::GetDrawData()->TotalVtxCount;
  clock.reset();
  if (textAudit_) clippedText_ = textAudit_->find(*ImGui::GetDrawData());
  const ImVec4 clear = clearColour();
  if (!textAudit_) {
    if (!canvas_ || canvas_->width() != in.width || canvas_->height() != in.height) {
      if (canvas_)
        canvas_->resize(in.width, in.height);
      else
        canvas_ = std::make_unique<render::Framebuffer>(in.width, in.height);
      damage_->invalidate();
    }
    if (!config_.damageTracking) damage_->invalidate();
    std::vector<ImTextureID> changed;
    for (unsigned t : renderedTextures_)
      changed.push_back(reinterpret_cast<ImTextureID>(static_cast<std::uintptr_t>(t)));
    renderedTextures_.clear();
    const std::vector<PixelRect> rects = damage_->update(*ImGui::GetDrawData(), changed);
    for (const PixelRect& r : rects) times_.uiPixels += r.area();
    canvas_->bind();
    renderDamaged(ImGui::GetDrawData(), rects, clear);
    canvas_->blitTo(target);
  }
  glViewport(0, 0, in.width, in.height);
  // The work of the frame (not the wait for the next one): its median over 30 frames is shown.
  recentFrameMs_.push_back(whole.seconds() * 1e3);
  if (recentFrameMs_.size() > 30) recentFrameMs_.pop_front();
  std::vector<double> sorted(recentFrameMs_.begin(), recentFrameMs_.end());
  std::nth_element(sorted.begin(), sorted.begin() + sorted.size() / 2, sorted.end());
  ui_.frameMs = sorted[sorted.size() / 2];
  times_.draw = clock.seconds() * 1e3;

  std::vector<Command> commands;
  commands.swap(ui_.commands);
  commanded_ = !commands.empty();
  for (const Command& c : commands) apply(c);
  advancePlayback(io.DeltaTime);
  if ((screenshotRequested_ || exportRequested_) && in.grab) {
    // The frame just drawn is the screenshot; files are written after the draw so the picture
    // does not show the log line about itself.
    try {
      const render::Image shot = in.grab();
      std::vector<std::string> files;
      if (exportRequested_) {
        files = exportAll(shot);
      } else {
        ensureExportDir();
        // Its own numbered name: never the export's screenshot, never an earlier one.
        std::string path;
        for (int k = 1;; ++k) {
          char suffix[32];
          std::snprintf(suffix, sizeof suffix, "-shot-%03d.png", k);
          path = exportStem() + suffix;
          std::error_code ec;
          if (!std::filesystem::exists(path, ec) || k >= 100000) break;
        }
        render::writePng(path, shot);
        files.push_back(path);
      }
      for (const std::string& f : files) ui_.addLog(LogLevel::kInfo, "wrote " + f);
      if (exportRequested_ && !ui_.exportedCommand.empty())
        ui_.addLog(LogLevel::kInfo, "rerun it: " + ui_.exportedCommand);
      if (exportRequested_) {
        ui_.exported = files;
        ui_.exportedSelfContained = ui_.exportSelfContained;
        ui_.showExported = true;
        ++ui_.exportCount;
      }
      ui_.exportError.clear();
    } catch (const std::exception& e) {
      // In the log and beside the export directory's field, whole (wrapped there).
      ui_.exportError =
          std::string(exportRequested_ ? "Export" : "Screenshot") + " failed: " + e.what();
      ui_.addLog(LogLevel::kError, ui_.exportError);
    }
  }
  screenshotRequested_ = exportRequested_ = false;
}

}  // namespace lgp::ui
