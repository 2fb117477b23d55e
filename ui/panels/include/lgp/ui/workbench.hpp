#pragma once
// The workbench: owns the planner (background search thread), the renderer and its offscreen
// views, the UI state, and runs one frame at a time on the main thread:
//
//   latest snapshot -> derived state (the candidates' level statuses by node, touched path, log,
//   the selected node as the planner describes it, the selected candidate's clip) -> offscreen
//   renders (viewport, candidate thumbnails; only when their inputs changed)
//   -> ImGui panels -> ImGui draw data into the bound framebuffer -> the panels' commands to the
//   planner -> the playback's time advanced.
//
// The same class runs in a GLFW window (window.cpp) and headless on an EGL context
// (headless.cpp); headless frames use a fixed frame time and scripted input (InputEvent), and
// level-1 re-runs complete before the next frame, so a snapshot is reproducible.

#include <deque>
#include <functional>
#include <future>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <tuple>
#include <unordered_map>
#include <vector>

#include "lgp/io/session_json.hpp"
#include "lgp/physics/report.hpp"
#include "lgp/planner/planner.hpp"
#include "lgp/render/draw_list.hpp"
#include "lgp/render/framebuffer.hpp"
#include "lgp/render/image.hpp"
#include "lgp/render/renderer.hpp"
#include "lgp/scene/scene.hpp"
#include "lgp/ui/camera_view.hpp"
#include "lgp/ui/layout.hpp"
#include "lgp/ui/level_badges.hpp"
#include "lgp/ui/text_audit.hpp"
#include "lgp/ui/ui_state.hpp"

namespace lgp::ui {

class DrawDamage;

struct WorkbenchConfig {
  PanelSet panels = PanelSet::kAll;
  bool headless = false;           // fixed frame time, scripted input, blocking re-runs
  double frameSeconds = 1.0 / 60;  // io.DeltaTime when headless, seconds
  std::string exportDir = ".";     // Ctrl+E / Ctrl+P output directory
  int shadowMapSize = 1024;        // renderer shadow map texels per side
  int backgroundNice = 10;         // niceness of the planner's threads (search::Options::nice)
  bool damageTracking = true;      // redraw only the UI pixels that changed (damage.hpp)
  // Look for cut text every frame (text_audit.hpp: clippedText()). The widened glyphs would
  // smear the picture, so the UI is then not drawn into the target at all.
  bool textAudit = false;
  // > 0: the budgets of every scene loaded or generated here, instead of the scene's planner
  // section (the window's Run searches until paused or the time budget is spent).
  int runIterations = 0;
  double runSeconds = 0;
};

/// Scripted input for headless runs and tests, in window pixels (top-left origin).
struct InputEvent {
  enum class Kind { kMouseMove, kMouseDown, kMouseUp, kWheel, kKey };
  Kind kind = Kind::kMouseMove;
  float x = 0, y = 0;                // kMouseMove
  int button = 0;                    // kMouseDown / kMouseUp: 0 left, 1 right, 2 middle
  float wheel = 0;                   // kWheel: steps, positive away from the user
  int key = 0;                       // kKey: a GLFW key code, pressed for one frame
  bool ctrl = false, shift = false;  // kKey modifiers
};
/// A click at (x, y): move, press, release (three frames).
std::vector<InputEvent> clickAt(float x, float y);

/// Where the last frame's CPU time went, milliseconds (the benchmark prints them).
struct FrameTimes {
  double snapshot = 0;     // taking the snapshot, node states, inspection poll
  double views = 0;        // offscreen viewport and thumbnails (when re-rendered)
  double panels = 0;       // ImGui NewFrame .. Render (panel code)
  double draw = 0;         // clearing and ImGui's draw data into the target
  int viewsRendered = 0;   // offscreen renders this frame
  int vertices = 0;        // ImGui vertices drawn this frame
  long long uiPixels = 0;  // UI pixels cleared and drawn again (damage.hpp; all of them: w x h)
};

/// The `lgp plan` line that reruns an exported scene (the scene holds rollouts, seed, threads,
/// max depth and seconds; mode, exploration, top K and the bound stop become flags where they
/// differ from the defaults).
std::string reproduceCommand(const search::Options& options, const std::string& scenePath);

class Workbench {
 public:
  /// Needs a current GL 3.3 core context for its whole life. Creates the ImGui context and its
  /// OpenGL3 backend and a planner for `scene` (idle). `scenePath` labels the scene ("" for a
  /// generated one). Throws lgp::InputError for a bad domain, std::runtime_error for GL.
  Workbench(scene::Scene scene, std::string scenePath, const planner::Options& options,
            WorkbenchConfig config);
  /// Stops the search (pending evaluations finish) and releases the GL objects.
  ~Workbench();
  Workbench(const Workbench&) = delete;
  Workbench& operator=(const Workbench&) = delete;

  struct FrameInput {
    int width = 1280, height = 720;  // framebuffer pixels the UI is drawn into (bound by caller)
    std::function<void()> platformNewFrame;  // window: ImGui_ImplGlfw_NewFrame; headless: empty
    std::function<render::Image()> grab;     // reads the finished frame (screenshots)
  };
  /// One frame into the currently bound framebuffer.
  void frame(const FrameInput& in);

  /// Queued scripted input (headless): applied in order, one mouse-button or key change per frame.
  void queueInput(const std::vector<InputEvent>& events);
  bool inputPending() const { return !input_.empty(); }

  const FrameTimes& frameTimes() const { return times_; }
  /// With WorkbenchConfig::textAudit: the lines of the last frame whose text was cut off.
  const std::vector<ClippedText>& clippedText() const { return clippedText_; }
  /// The last frame's UI drawn again in full into a scratch target, read back: what the target
  /// must show whatever was damaged (tests compare the two). Needs a frame drawn first.
  render::Image redrawnInFull();
  planner::Planner& planner() { return *planner_; }
  const planner::Snapshot& snapshot() const { return *snapshot_; }
  UiState& ui() { return ui_; }
  const scene::Scene& scene() const { return scene_; }
  bool quitRequested() const { return quit_; }
  /// The last frame applied commands: the planner answers asynchronously, keep drawing.
  bool commandedLastFrame() const { return commanded_; }
  /// True while something may change on screen without input (search running, re-run pending).
  bool busy() const;

  /// Commands as the panels issue them, applied at once (for main's flags and tests).
  void apply(const Command& c);
  /// Writes the exports (Ctrl+E) into exportDir: plan JSON, tree JSON, scene file and, when
  /// `shot` is not empty, the screenshot. Returns the files written. Throws lgp::InputError.
  std::vector<std::string> exportAll(const render::Image& shot);
  /// File name stem of the exports: exportDir/<scene name>.
  std::string exportStem() const;
  /// The scene with the planner options in effect, as the scene file the export writes.
  scene::Scene sceneWithOptions() const;
  /// World points (corners of bounding boxes) of what `frame` shows for the configuration on
  /// display (ui().display) and the selected candidate's clip: the camera fits them
  /// (cameraFor). kWorkspace: the bodies the plan moves at sampled frames of the clip and the
  /// hand there (without a clip: the moved bodies where they start and end); kTower: the moved
  /// bodies where they end; both with what those end on (not a table). kScene, and a plan that
  /// moves nothing: every body. Needs a frame drawn first.
  std::vector<Eigen::Vector3f> framingPoints(CameraView::Frame frame);
  /// Writes the session file (io::Session: the scene with the options, the iterations run, the
  /// candidates refined, the view, and the plan and tree documents) to `path`, atomically; the
  /// search pauses for a whole snapshot when it runs, as the export does. Returns the path.
  /// Throws lgp::InputError when it cannot be written.
  std::string saveSession(const std::string& path);
  /// exportDir/<scene>-session.json.
  std::string sessionFileName() const;
  /// Reads a session file and starts its replay: its scene loaded, the search run again for
  /// its iterations, its candidates refined, then its view restored and the result compared
  /// with the one recorded (the log says whether they match). Throws lgp::InputError for a bad
  /// file (the current search is kept).
  void openSession(const std::string& path);
  bool sessionReplaying() const { return replay_.has_value(); }
  /// Waits until the replay is done, drawing nothing (headless and tests).
  void finishSession();
  /// Waits for a pending level-1 re-run (headless and tests).
  void finishInspection();
  /// Waits for a pending physics replay (Command::kSimulate) and shows it (headless and tests).
  void finishPhysics();

 private:
  void replacePlanner(scene::Scene scene, std::string scenePath);
  void takeSnapshot();
  void pollInspection(bool wait);
  void startInspection();
  void applyRunBudget(search::Options& o) const;  // WorkbenchConfig::runIterations / runSeconds
  // ui_.nodeInfo asked of the planner again when the selection or its best evaluation changed.
  void updateNodeInfo();
  void startPhysics();  // workbench_physics.cpp
  // The session replay's next step once the snapshot allows it (workbench_session.cpp).
  void advanceReplay();
  std::shared_ptr<const planner::Snapshot> wholeSnapshot();  // pauses a running search for one
  // The snapshot's stop, counters and candidates as the plan document's search::Report.
  static search::Report reportOf(const planner::Snapshot& s);
  // The export directory, made when it is missing and its parent exists; throws InputError.
  void ensureExportDir() const;
  void pollPhysics(bool wait);
  void followSelection();  // a new selection drops the physics clip and the explain row
  void renderViews();
  // ui_.pathClip rebuilt when the selected candidate or its records change, ui_.clip chosen,
  // the playback time kept inside it.
  void updateClip();
  // playback.time forward by dt * speed while playing; loops or stops at the clip's end.
  void advancePlayback(double dt);
  void handleShortcuts();
  void drawPanels(int width, int height);
  void applyInput();
  int meshId(const std::string& file);
  // ui_.display from the selection: a selected node that is not the shown candidate's is shown
  // once its level-1 re-run is in (asked for here when it was never run).
  void updateDisplay();
  const std::vector<Pose>& shownPoses() const;  // of ui_.display
  VecX shownRobot() const;  // the candidate's end robot (endRobot); empty (home) otherwise
  // The final state of what ui_.display shows (0: the scene): a physics replay or an explain
  // row belongs to it.
  std::uint64_t displayKey() const;

  WorkbenchConfig config_;
  scene::Scene scene_;
  std::string scenePath_;
  planner::Options options_;
  std::unique_ptr<planner::Planner> planner_;
  // Levels 2 and 3 of the candidates through each node (candidateStatusesByNode), rebuilt with
  // every new snapshot; the panels look badges up in it.
  std::unordered_map<int, LevelStatuses> candidateLevels_;
  std::vector<std::future<void>> retiring_;  // old planners being destroyed off the UI thread
  std::shared_ptr<const planner::Snapshot> snapshot_;
  planner::RunState lastState_ = planner::RunState::kIdle;
  std::uint64_t lastVersion_ = ~0ull;

  std::unique_ptr<render::Renderer> renderer_;
  std::unique_ptr<render::Framebuffer> viewport_;
  // The UI is drawn into canvas_, where last frame's pixels stay, then copied to the target:
  // only what changed is drawn again (damage_), and textures rendered this frame (viewport,
  // thumbnails: renderedTextures_) count as changed wherever they are shown.
  std::unique_ptr<render::Framebuffer> canvas_;
  std::unique_ptr<DrawDamage> damage_;
  std::unique_ptr<TextAudit> textAudit_;
  std::vector<ClippedText> clippedText_;
  std::vector<unsigned> renderedTextures_;
  std::deque<double> recentFrameMs_;  // UiState::frameMs
  std::string viewportKey_;
  render::DrawList viewportList_;
  // Thumbnails by final state, size and what places the robot (its records, whether it is
  // drawn): a candidate entering the top K renders once, the others keep theirs when the ranking
  // shifts, and render again when a level-2 or 3 result arrives.
  using ThumbnailKey = std::tuple<std::uint64_t, int, const void*, const void*, const void*, bool>;
  std::map<ThumbnailKey, std::unique_ptr<render::Framebuffer>> thumbnails_;
  // What ui_.pathClip was built from: rebuilt only when this changes (pointers of the records,
  // not their contents: a snapshot shares them until the refinement replaces them).
  struct ClipSourceKey {
    int candidate = -2;
    std::uint64_t stateHash = 0;
    const void* path = nullptr;
    const void* keyframes = nullptr;
    const void* trajectory = nullptr;
    bool keyframesFirst = false;  // Playback::showKeyframes
    bool operator==(const ClipSourceKey&) const = default;
  };
  ClipSourceKey clipSource_;
  ClipSourceKey ghostSource_;               // what ui_.ghostClip was built from
  std::shared_ptr<const Clip> playedClip_;  // ui_.clip of the previous frame
  std::uint64_t playedHash_ = 0;            // the final state of its candidate
  std::map<std::string, int> meshIds_;
  std::vector<std::unique_ptr<render::MeshData>> meshes_;

  UiState ui_;
  int scrubCandidate_ = -1;  // the candidate shown when the solver slider was last looked at
  std::future<NodeInspection> inspection_;
  std::future<physics::Report> physics_;  // the simulation of physicsFor_'s end configuration
  struct PhysicsTarget {
    int candidate = -1;      // Snapshot::candidates index when it was asked for (-1: a node)
    std::uint64_t hash = 0;  // displayKey() then (the configuration it belongs to)
    std::string label;       // Display::label then
    VecX robot;              // its last keyframe configuration (empty: home)
  } physicsFor_;
  // A session being replayed: searching its iterations, then refining, then its view.
  struct Replay {
    io::Session session;
    std::string path;
    bool refining = false;  // the search is done; waiting for levels 2 and 3
  };
  std::optional<Replay> replay_;
  int autoInspected_ = -1;  // the node updateDisplay last asked a re-run for, in that generation
  std::uint64_t autoInspectedGeneration_ = 0;
  std::uint64_t selectionKey_ = 0;  // selected candidate's hash and node, to see them change
  std::deque<InputEvent> input_;
  std::vector<int> keysUp_;  // scripted keys to release next frame
  bool screenshotRequested_ = false, exportRequested_ = false;
  bool quit_ = false;
  bool commanded_ = false;
  FrameTimes times_;
  double rateTime_ = 0;
  int rateIterations_ = 0;
};

}  // namespace lgp::ui
