#pragma once
// What the panels share: the user's selection and view settings, the commands they ask for, the
// log, and a few read-only facts the Workbench fills in before the panels run (textures of the
// offscreen views, the selected node as the planner describes it, the last inspection). Plain
// values, main thread only; no planner internals.

#include <array>
#include <cstdint>
#include <deque>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "lgp/levels/inspect.hpp"
#include "lgp/planner/snapshot.hpp"
#include "lgp/render/camera.hpp"
#include "lgp/scene/scene.hpp"
#include "lgp/search/mcts.hpp"
#include "lgp/ui/clip.hpp"

namespace lgp::ui {

/// A request from a panel or a shortcut. The Workbench applies them after the panels ran, at one
/// point of the frame, so no panel talks to the planner directly.
struct Command {
  enum class Kind {
    kRun,  // start (or resume) the search
    kPause,
    kToggleRun,     // Space: run when not running, else pause
    kStep,          // step `count` iterations
    kReset,         // discard the tree; new options take full effect
    kApplyOptions,  // UiState::options -> planner (budgets now, structural ones at reset)
    kLoadScene,     // load UiState::scenePath, a new planner
    kGenerate,      // a random problem of UiState::generateObjects, generateSeed
    kRerunLevel1,   // re-run level 1 for the selected node (inspector)
    kSimulate,      // physics replay of the selected candidate's end configuration
    kRefine,        // levels 2 and 3 for candidate `count` (Snapshot::candidates index)
    kSaveSession,   // the session file into the export directory (Ctrl+S)
    kOpenSession,   // UiState::sessionPath: replay its search, restore its view
    kScreenshot,    // PNG of the whole window into the export directory
    kExport,        // plan JSON, tree JSON, scene file (+ screenshot) into the export directory
    kQuit,
  };
  Kind kind;
  int count = 0;
};

enum class LogLevel { kInfo, kWarning, kError };

struct LogEntry {
  double time = 0;  // seconds since the workbench started
  LogLevel level = LogLevel::kInfo;
  std::string text;
};

/// Which nodes the tree graph may show one by one (tree_graph.hpp: besides the paths to the best
/// node and the selection and what the user expanded, and as far as the panel's width allows;
/// the rest is gathered into aggregates).
enum class TreeScope {
  kToDepth,         // nodes down to the depth limit
  kAroundSelection  // the children of the selection's ancestors, its subtree to the limit below it
};

/// A node's place on screen in the last frame (for scripted clicks and tests).
struct NodeOnScreen {
  float x = 0, y = 0;  // centre, window pixels
  float radius = 0;
};

/// The selected tree node as the planner describes it (planner::Planner::inspect): its own
/// state and the evaluation that gave it its value. The Workbench asks again when the selection
/// or the node's best evaluation (TreeNode::bestEvaluation) changes.
struct SelectedNodeInfo {
  std::uint64_t generation = 0;    // UiState::generation it was asked in
  planner::NodeEvaluation answer;  // answer.node: the node
  std::vector<std::string> facts;  // logic::facts of answer.nodeState
};

/// "best evaluation through this node: 5 actions, infeasible, from the cache (a rollout of 2
/// actions beyond it)", or the reason there is none.
std::string bestEvaluationText(const planner::NodeEvaluation& e);

/// The selected node's level-1 re-run (Command::kRerunLevel1), shown by the inspector and the
/// solver panel: the final state of the node's best evaluation, solved again with its seed.
struct NodeInspection {
  int node = -1;
  planner::NodeEvaluation evaluation;  // what was re-run (Planner::inspect when it was asked)
  std::string source;                  // bestEvaluationText(evaluation)
  std::vector<std::string> facts;      // logic::facts of evaluation.finalState
  levels::Level1Inspection level1;
  // The re-run's worst violated terms (levels::level1Violations), worst first; empty when it
  // is feasible. Computed with the re-run, off the UI thread.
  std::vector<Violation> violations;
  std::string error;  // non-empty when the re-run failed (the message)
};

/// What the viewport shows when no clip plays: one explicit configuration, which the viewport's
/// caption, the inspector, the highlights of the explain rows and Simulate all refer to
/// (docs/workbench.md, "The configuration on display"). The Workbench sets it every frame
/// before the panels run.
enum class DisplaySource {
  kScene,      // the scene's initial configuration (no candidate yet)
  kCandidate,  // Snapshot::candidates[candidate]'s end configuration
  kNode,       // tree node `node`'s level-1 end configuration (its re-run: UiState::inspection)
  kIterate,    // that re-run after Newton iteration `iteration` (the solver slider)
};
struct Display {
  DisplaySource source = DisplaySource::kScene;
  int candidate = -1;  // kCandidate: the index
  int node = -1;       // kNode, kIterate: the tree node
  int iteration = -1;  // kIterate
  std::string label;   // "candidate #2", "node 17", "node 17 after iteration 4 of 9", ...
  std::string note;    // why a selected node is not shown yet ("solving node 17 ..."), or ""

  /// A node's configuration (or an iterate of it): shown even while the candidate's path clip
  /// waits paused mid-way; only playing, or the node's own physics replay, replaces it.
  bool ofNode() const {
    return source == DisplaySource::kNode || source == DisplaySource::kIterate;
  }
};

/// The Solver panel's tabs.
enum class SolverTab { kNone = -1, kLevel1, kLevel2, kLevel3, kPath, kJoints };

/// Screen rectangle of a named item in the last frame (window pixels).
struct ItemRect {
  float x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  float cx() const { return 0.5f * (x0 + x1); }
  float cy() const { return 0.5f * (y0 + y1); }
};

/// The timeline's state (issue 12): what plays, where, how. The Workbench builds the clip from
/// the selected candidate (level 3's path, else level 2's keyframes) or from a physics replay
/// and keeps `time` inside it.
/// Time constant of the camera's follow: its target closes 63 % of the way to the hand in this
/// many seconds, so a grasp's small moves do not shake the view.
inline constexpr double kFollowSeconds = 0.25;

struct Playback {
  double time = 0;  // seconds into the clip
  bool playing = false;
  float speed = 1.0f;  // 0.1 .. 4
  bool loop = true;
  bool showRobot = true;             // draw the robot in the viewport and the thumbnails
  bool trails = false;               // the hand's and the moved objects' paths
  bool follow = false;               // the camera follows the hand (kFollowSeconds)
  bool markers = true;               // witness segments of the closest pairs at the current frame
  bool physicsRequested = false;     // the panel asked for the physics replay of the candidate
  bool showPhysics = false;          // the timeline plays the physics replay instead of the path
  bool showKeyframes = false;        // ... level 2's keyframes (stepped) instead of level 3's path
  int violation = -1;                // selected row of the explain list, -1 none
  std::vector<int> highlightBodies;  // model bodies highlighted in the viewport (explain)
  std::vector<std::string> highlightLinks;  // robot links by name, highlighted the same way
};

struct UiState {
  // --- Selection -------------------------------------------------------------------------------
  int selectedNode = -1;         // tree node id, -1 none
  int hoveredNode = -1;          // under the mouse this frame
  int selectedCandidate = -1;    // index into Snapshot::candidates shown in the viewport, -1: scene
  bool candidateChosen = false;  // the user picked one; else the viewport follows the best
  int ghostCandidate = -1;       // second candidate overlaid as ghosts, -1 none; its clip plays
                                 // in sync with the shown one's (the same time)
  int selectedBody = -1;         // body picked in the viewport (Snapshot body index), -1 none
  std::vector<int> lastPath;     // node ids of the path touched by the latest iteration

  // --- Tree view -------------------------------------------------------------------------------
  TreeScope treeScope = TreeScope::kToDepth;
  int treeMaxDepth = 6;              // levels shown below the root (or below the selection)
  float treeZoom = 1.0f;             // columns: multiplier of kTreeColumnPixels (tree_view.hpp)
  float treeZoomY = 1.0f;            // rows: multiplier of kTreeRowPixels
  float treePanX = 0, treePanY = 0;  // where the root is in the canvas, pixels
  bool treeAsList = false;           // the list view instead of the graph
  bool treeFitRequested = true;      // fit the whole laid-out tree into the panel next frame
  bool treeAutoFit = true;           // keep fitting as the tree grows, until the user pans or zooms
  // The user's level of detail: nodes whose children are all shown (a click on an aggregate,
  // Expand) and nodes whose children are all hidden in one aggregate (a double-click, Collapse).
  // Cleared with the tree (a new generation); a newly selected node's ancestors leave
  // treeCollapsed, so the selection shows.
  std::set<int> treeExpanded, treeCollapsed;
  std::uint64_t treeDetailRevision = 0;       // grows with every change of the two sets
  std::uint64_t treeDetailGeneration = 0;     // the generation they belong to
  int treeRevealed = -1;                      // the selection whose ancestors were uncollapsed
  int treeAnchor = -1;                        // a node to keep in place over the next re-layout,
  float treeAnchorX = 0, treeAnchorY = 0;     // at these canvas pixels (-1: none)
  std::map<int, NodeOnScreen> nodesOnScreen;  // filled by the graph every frame
  // The aggregates drawn, by the node whose children they hold (radius: half their height).
  std::map<int, NodeOnScreen> aggregatesOnScreen;

  // --- Planner settings the controls edit --------------------------------------------------------
  search::Options options;      // what kApplyOptions sends (threads, rollouts, objective, ...)
  std::string scenePath;        // kLoadScene ("" after Generate: the problem is not saved)
  std::string problemError;     // why the last Load or Generate failed, shown beside its field
  bool browsingScene = false;   // the file browser for the scene path is open
  std::string browseDir;        // the directory it shows ("": the scene path's, else the cwd)
  bool browsingExport = false;  // the directory browser for the export directory is open
  std::string browseExportDir;
  bool browsingSession = false;  // the file browser for Open session (.json) is open
  std::string browseSessionDir;
  std::string sessionPath;    // the session file to open (kOpenSession)
  std::string sessionStatus;  // "replaying the session's 25027 iterations ..." ("" none)
  int generateObjects = 12;   // kGenerate
  int generateSeed = 0;
  bool generateCup = false;  // one object is a cup and the objective cup_height
  scene::ObjectiveType objective = scene::ObjectiveType::kTower;  // kApplyOptions; a change
                                                                  // rebuilds the planner
  bool sceneHasCup = false;  // cup_height is only offered when the scene has a cup

  // --- Inspector / solver ------------------------------------------------------------------------
  std::optional<SelectedNodeInfo> nodeInfo;  // of selectedNode (none: no selection)
  std::optional<NodeInspection> inspection;
  bool inspectionPending = false;  // a re-run is on its way (the inspector shows it)
  int solverIteration = -1;        // scrubbed iteration of the trace, -1: the last
  int jointCoordinate = 0;         // the Joints tab's robot coordinate
  // The user moved the Level 1 solver slider (or clicked its plot): the viewport shows the
  // re-run's end configuration after that iteration (NodeInspection::level1.iteratePoses) until
  // a new re-run or playback.
  bool solverScrubbed = false;
  SolverTab solverTabRequest = SolverTab::kNone;  // the solver panel opens this tab next frame
  bool inspectorOnlyViolated = false;

  // --- Viewport ----------------------------------------------------------------------------------
  Display display;  // what the viewport shows when no clip plays (set every frame)
  render::Camera camera;
  bool cameraFrameRequested = true;  // fit the camera to the scene on the next frame
  // The viewport is the whole picture (--panel viewport: slides, videos): no title bar. And
  // whether it writes its caption lines over the picture (--no-caption: none).
  bool viewportAlone = false;
  bool viewportCaption = true;
  std::string hoveredBody;                     // name under the mouse in the viewport
  std::array<float, 2> viewportMouse{-1, -1};  // mouse in viewport pixels, -1: not over it
  bool viewportClicked = false;                // a click (no drag) this frame: pick
  bool viewportDoubleClicked = false;          // centre the camera on the picked point

  // --- Timeline --------------------------------------------------------------------------------
  Playback playback;
  // What the timeline plays this frame (the Workbench sets it before the panels run: the
  // physics replay when playback.showPhysics and one exists, else the selected candidate's
  // path or keyframes; null: nothing to play).
  std::shared_ptr<const Clip> clip;
  std::shared_ptr<const Clip> ghostClip;    // the ghost candidate's (level 3, else 2), or null
  std::shared_ptr<const Clip> pathClip;     // the selected candidate's level 3 / level 2 clip
  std::shared_ptr<const Clip> physicsClip;  // its physics replay, once made (null: none yet)
  bool physicsPending = false;              // a physics replay is being simulated

  // --- Log -------------------------------------------------------------------------------------
  std::deque<LogEntry> log;  // oldest first, at most kMaxLog entries
  static constexpr size_t kMaxLog = 2000;
  char logFilter[128] = "";
  bool logShowInfo = true, logShowWarnings = true, logShowErrors = true;

  // --- Facts the Workbench provides before the panels run ---------------------------------------
  double time = 0;                            // seconds since start (fixed steps when headless)
  unsigned viewportTexture = 0;               // GL texture of the viewport's offscreen render
  int viewportWidth = 0, viewportHeight = 0;  // its size in pixels; the panel writes the size
                                              // it wants, rendered from the next frame on
  std::vector<unsigned> thumbnailTextures;    // one per candidate shown in the strip
  int thumbnailSize = 160;                    // pixels per side of a thumbnail
  double rolloutsPerSecond = 0;               // measured over the last second of snapshots
  bool exportSelfContained = true;    // Ctrl+E copies the domain and meshes beside the scene
  std::vector<std::string> exported;  // the files the last export wrote (the Exported window)
  bool showExported = false;
  bool exportedSelfContained = false;  // how the last export was written
  int exportCount = 0;                 // exports written this run (the window numbers them)
  std::string exportError;             // why the last export, screenshot or save failed ("": ok)
  std::string exportedCommand;         // the `lgp plan` line that reruns the exported scene
  // A Load, Generate or Browse pick that would discard a search of more than the root, waiting
  // for the user's yes (the Discard window); the nodes of the current search, per frame.
  std::optional<Command::Kind> discardPending;
  std::string discardTarget;  // what it would load ("" for Generate)
  int searchNodes = 0;
  double frameMs = 0;  // the UI thread's work in the last frames (median of 30), milliseconds
  // Changes with every new planner and every reset, unique across Workbench instances: the
  // panels' caches (tree layout, list order) key on it with the snapshot version.
  std::uint64_t generation = 0;
  std::string sceneLabel;  // "tower12 (assets/scenes/tower12.yaml)"
  std::string exportDir = ".";
  bool showHelp = false;
  bool showTimings = true;  // measured times; headless hides them so snapshots reproduce

  // --- Output of the panels ----------------------------------------------------------------------
  std::vector<Command> commands;
  // Where some items were drawn ("viewport.image", "tree.canvas", "solver.slider",
  // "inspector.rerun", "candidate.<i>"), for scripted input in tests.
  std::map<std::string, ItemRect> itemRects;
  void recordItem(const std::string& name);  // the last ImGui item's rectangle (help.cpp)
  void request(Command::Kind kind, int count = 0) { commands.push_back(Command{kind, count}); }
  /// A Load or Generate: at once when there is no search to lose, else after the Discard
  /// window's yes (one click must not throw away a search of 43,000 nodes).
  void requestDiscarding(Command::Kind kind) {
    if (searchNodes > 1) {
      discardPending = kind;
      discardTarget = kind == Command::Kind::kLoadScene     ? scenePath
                      : kind == Command::Kind::kOpenSession ? sessionPath
                                                            : "";
    } else {
      request(kind);
    }
  }
  void addLog(LogLevel level, std::string text);
};

}  // namespace lgp::ui
