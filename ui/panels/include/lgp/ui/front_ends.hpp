#pragma once
// The two ways to run the workbench: in a GLFW window (interactive), or headless on an EGL
// surfaceless context, where the search is advanced deterministically before the frames are
// drawn and the last frame is written as a PNG.

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "lgp/planner/planner.hpp"
#include "lgp/render/image.hpp"
#include "lgp/scene/scene.hpp"
#include "lgp/search/mcts.hpp"
#include "lgp/ui/camera_view.hpp"
#include "lgp/ui/layout.hpp"
#include "lgp/ui/ui_state.hpp"

namespace lgp::ui {

struct HeadlessOptions {
  std::string scenePath;              // the scene file (loadScene)
  std::string snapshot;               // PNG to write (atomically)
  int width = 1280, height = 720;     // pixels
  int rollouts = 200;                 // iterations advanced before drawing, >= 0 (one thread)
  std::optional<std::uint64_t> seed;  // else the scene's planner seed
  std::optional<search::Mode> mode;   // else the default (guided)
  bool boundStop = true;              // stop when the plan reaches the bound of the pieces
  std::string select = "best";        // "best", "none" or a node id: selected and re-run on level 1
  PanelSet panels = PanelSet::kAll;
  int frames = 3;                   // frames drawn (>= 3: ImGui settles focus on frame 1)
  std::string exportDir;            // non-empty: also write the Ctrl+E exports there
  bool exportSelfContained = true;  // ... with the domain and meshes copied beside the scene
  bool timings = false;             // show measured times (then the PNG varies between runs)
  // Draw the best candidate's clip (level 3's path, else level 2's keyframes) at this time,
  // seconds from its start (finite, >= 0; past its end: its end, with a note). Needs a feasible
  // level 2 or 3: without one it is an InputError naming why.
  std::optional<double> time;
  // The selected candidate's animation (its clip: level 3's path, else level 2's keyframes),
  // from its start to its end at `fps` frames per second, as numbered PNGs into `framesDir`
  // (frame-00000.png, ...) and / or an MP4 file `video` (render::VideoWriter).
  std::string framesDir;
  std::string video;
  int fps = 30;  // 1..120
  // Where the viewport looks from (parseCameraView). Unset: the workbench's camera (the scene
  // framed) for a snapshot, the plan's workspace for --frames / --video.
  std::optional<CameraView> camera;
  bool follow = false;     // the animation's camera follows the hand (kFollowSeconds)
  bool trails = false;     // the hand's and the moved bodies' paths drawn
  bool caption = true;     // the viewport's caption lines over the picture
  double holdSeconds = 1;  // the video shows its last frame this long more (0..60)
};

/// What a headless run drew.
struct HeadlessResult {
  render::Image image;                // the last frame, top row first
  std::vector<std::string> exported;  // files written by HeadlessOptions::exportDir
  std::string exportedCommand;        // the `lgp plan` line that reruns the exported scene
  int iterations = 0, nodes = 0;
  std::string best;  // r - f of the best candidate, "-" when none
  // The selected candidate's clip when the frames were drawn (duration < 0: none): its source,
  // duration and the times of its keyframes, seconds.
  std::string clipSource;
  double clipDuration = -1;
  std::vector<double> keyframeTimes;
  std::vector<std::string> notes;  // said on stderr by runHeadless ("--time 40 is past the end")
  int animationFrames = 0;         // frames of the clip written to framesDir / video
  int holdFrames = 0;              // the video's copies of the last frame after them
  std::string animationSource;     // clipSourceName of what was animated
  std::string videoCodec;          // the encoder used for `video`
  render::Camera camera;           // the viewport's camera in the last frame
  std::map<std::string, ItemRect> itemRects;  // UiState::itemRects of the last frame
};

/// Renders headless without writing the snapshot (the PNG is image): for tests. Throws as
/// runHeadless; `snapshot` is only checked when not empty. After the search's budget it waits
/// for the planner's levels 2 and 3 of the top candidates (run after the search, not during it,
/// so that the same candidates are refined every run and the same flags give the same bytes).
HeadlessResult renderHeadless(const HeadlessOptions& options);

/// Runs headless and writes the snapshot. Returns the process exit code (0). Throws
/// lgp::InputError for bad input (scene, flags, output directory) before anything is written,
/// std::runtime_error when no EGL context can be made.
int runHeadless(const HeadlessOptions& options);

/// The frame-time targets of `--bench-frames --check` (issue 23): in every pass, milliseconds.
inline constexpr double kFrameMedianTargetMs = 16.0;
inline constexpr double kFrameP95TargetMs = 25.0;

/// Frame-time benchmark: the full workbench at width x height on EGL while the search runs
/// (`threads` evaluation threads, budget large enough not to finish), `frames` frames after a
/// warm-up. Prints the frame times (median, 95th percentile, max) and returns 0; with `check`,
/// 1 when a pass misses kFrameMedianTargetMs or kFrameP95TargetMs (saying which).
int benchmarkFrames(const std::string& scenePath, const scene::Scene& scene, int width, int height,
                    int frames, int threads, bool damageTracking = true, bool check = false);

struct WindowOptions {
  int width = 1280, height = 720;
  std::string exportDir = ".";
  int frames = 0;                // > 0: close after this many frames (the xvfb test)
  bool exportLastFrame = false;  // with frames: export (Ctrl+E) on the last frame
  bool run = false;              // start the search at once
  bool play = false;             // play the shown candidate's motion (looping) once it has one
  int runIterations = 0;         // > 0: WorkbenchConfig::runIterations / runSeconds
  double runSeconds = 0;
};

/// True when a display server is reachable ($DISPLAY or $WAYLAND_DISPLAY set).
bool displayAvailable();

/// The interactive workbench in a GLFW window until it is closed or Ctrl+Q. Returns the exit
/// code. Throws std::runtime_error when no window can be opened.
int runWindow(scene::Scene scene, const std::string& scenePath, const planner::Options& options,
              const WindowOptions& window);

}  // namespace lgp::ui
