// `lgp-workbench`: the interactive LGP workbench, or with --headless a PNG snapshot of it
// rendered on an EGL surfaceless context (docs/workbench.md).
#include <CLI/CLI.hpp>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

#include "../cli_common.hpp"
#include "lgp/core/error.hpp"
#include "lgp/core/file.hpp"
#include "lgp/core/input_file.hpp"
#include "lgp/core/memory.hpp"
#include "lgp/core/signals.hpp"
#include "lgp/planner/evaluators.hpp"
#include "lgp/scene/generator.hpp"
#include "lgp/scene/scene.hpp"
#include "lgp/search/mcts.hpp"
#include "lgp/search/worker_pool.hpp"
#include "lgp/ui/front_ends.hpp"

namespace {

struct Args {
  std::string scene;
  bool headless = false;
  std::string snapshot;
  std::string size = "1280x720";
  int rollouts = 200;
  std::string seed;
  std::string mode;  // empty: the default search mode
  bool noBoundStop = false;
  std::string select = "best";
  std::string panel = "all";
  int frames = 3;
  std::string exportDir;
  bool timings = false;
  bool run = false;
  bool play = false;
  bool fullRedraw = false;  // --full-redraw: no damage tracking (the reference it is measured to)
  bool check = false;       // --check: --bench-frames exits 1 when a pass misses its targets
  int threads = 0;          // 0: the scene's
  int benchFrames = 0;
  std::string framesDir;  // --frames DIR: the animation as numbered PNGs
  std::string video;      // --video OUT.mp4
  int fps = 30;
  std::string camera;  // --camera VIEW ("" the default)
  bool follow = false, trails = false, noCaption = false;
  std::string hold;     // --hold SECONDS ("" the default)
  int objects = 0;      // > 0: generate a problem instead of loading SCENE
  std::string time;     // headless: seconds into the best candidate's clip ("" none)
  std::string seconds;  // window: Run's wall-clock budget ("" the default)
  CLI::Option* rolloutsFlag = nullptr;
  CLI::Option* framesFlag = nullptr;
};

// The shipped default scene, from the working directory or seen from the executable
// (build*/bin/lgp-workbench), as `lgp` finds its domain.
std::string defaultScene() {
  namespace fs = std::filesystem;
  std::vector<fs::path> candidates{"assets/scenes/tower12.yaml"};
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) candidates.push_back(exe.parent_path() / "../../assets/scenes/tower12.yaml");
  for (const fs::path& c : candidates)
    if (fs::is_regular_file(c, ec)) return c.lexically_normal().string();
  throw lgp::InputError("SCENE", "no scene given and assets/scenes/tower12.yaml not found");
}

std::string defaultDomain() {
  const std::string scene = defaultScene();
  return std::filesystem::absolute(std::filesystem::path(scene).parent_path() /
                                   "../domains/tower.pddl")
      .lexically_normal()
      .string();
}

void parseSize(const std::string& text, int* w, int* h) {
  const auto x = text.find('x');
  auto number = [&text](std::size_t from, std::size_t to, int* out) {
    const auto r = std::from_chars(text.data() + from, text.data() + to, *out);
    return r.ec == std::errc() && r.ptr == text.data() + to;
  };
  if (x == std::string::npos || !number(0, x, w) || !number(x + 1, text.size(), h))
    throw lgp::InputError("--size", "WxH expected (e.g. 1280x720), got '" + text + "'");
}

lgp::search::Mode parseModeFlag(const std::string& text) {
  lgp::search::Mode m;
  if (!lgp::search::parseMode(text, &m))
    throw lgp::InputError("--mode", "guided, mcts or random expected, got '" + text + "'");
  return m;
}

std::uint64_t parseSeed(const std::string& text) {
  std::uint64_t v = 0;
  const auto r = std::from_chars(text.data(), text.data() + text.size(), v);
  if (text.empty() || r.ec != std::errc() || r.ptr != text.data() + text.size())
    throw lgp::InputError("--seed", "a non-negative integer is expected, got '" + text + "'");
  return v;
}

// --time: seconds, a finite number >= 0 written whole ("2", "0.5", "1e1"; not "2s" or "nan").
// A plain decimal number ("5", "0.25", "1e3"): no hexadecimal, no spaces, no sign but '-'.
bool decimal(const std::string& text, double* v) {
  const char* e = text.data() + text.size();
  const auto r = std::from_chars(text.data(), e, *v, std::chars_format::general);
  return !text.empty() && r.ec == std::errc() && r.ptr == e;
}

double parseTime(const std::string& text) {
  double v = 0;
  if (!decimal(text, &v) || !std::isfinite(v) || v < 0)
    throw lgp::InputError(
        "--time", "a time in seconds (a finite number >= 0) is expected, got '" + text + "'");
  return v;
}

// --seconds: a finite number of seconds > 0.
double parseSeconds(const std::string& text) {
  double v = 0;
  if (!decimal(text, &v) || !std::isfinite(v) || !(v > 0))
    throw lgp::InputError(
        "--seconds",
        "a time budget in seconds (a finite number > 0) is expected, got '" + text + "'");
  return v;
}

// The window's budgets when --rollouts is not given: iterations without practical limit, ten
// minutes of search (both editable in the Controls panel).
constexpr int kWindowIterations = 1000000000;
constexpr double kWindowSeconds = 600;

// Each flag of `names` that was given has no effect in `mode`: bad usage, named.
void rejectIn(const CLI::App& app, const std::string& why,
              std::initializer_list<const char*> names) {
  for (const char* name : names)
    if (app.count(name) > 0) throw lgp::InputError(name, why);
}

// Every flag is checked against the mode it was given in (bench, headless or window) before any
// work: out of range or without effect there is bad usage (exit 2), never silently ignored.
void checkFlags(const Args& a, const CLI::App& app) {
  if (app.count("--bench-frames") > 0) {
    if (a.benchFrames < 1)
      throw lgp::InputError("--bench-frames", "a positive number of frames is expected, got " +
                                                  std::to_string(a.benchFrames));
    rejectIn(app, "has no effect with --bench-frames (it measures frames and writes nothing)",
             {"--headless", "--snapshot",    "--rollouts", "--mode",  "--no-bound-stop", "--select",
              "--panel",    "--frame-count", "--frames",   "--video", "--fps",           "--export",
              "--run",      "--play",        "--timings",  "--time",  "--camera",        "--follow",
              "--trails",   "--no-caption",  "--hold"});
    if (app.count("--objects") > 0) {
      if (a.objects < 1 || a.objects > 1000)
        throw lgp::InputError("--objects",
                              "1..1000 objects expected, got " + std::to_string(a.objects));
      if (!a.scene.empty())
        throw lgp::InputError("--objects", "a generated problem and the scene '" + a.scene +
                                               "' given together; give one of them");
    } else if (app.count("--seed") > 0) {
      throw lgp::InputError("--seed",
                            "with --bench-frames only for --objects (a generated "
                            "problem); a loaded scene is measured as it is");
    }
    return;
  }
  rejectIn(app, "only with --bench-frames", {"--objects", "--full-redraw", "--check"});
  if (a.headless) {
    rejectIn(app, "only in the window, not with --headless", {"--run", "--play", "--seconds"});
    rejectIn(app, "has no effect with --headless (it searches on one thread, reproducibly)",
             {"--threads"});
    if (app.count("--fps") > 0 && a.framesDir.empty() && a.video.empty())
      throw lgp::InputError("--fps", "has no effect without --frames or --video");
    if (app.count("--time") > 0 && a.snapshot.empty())
      throw lgp::InputError("--time", "has no effect without --snapshot (the moment it shows)");
    if (app.count("--follow") > 0 && a.framesDir.empty() && a.video.empty())
      throw lgp::InputError("--follow", "has no effect without --frames or --video");
    if (app.count("--hold") > 0 && a.video.empty())
      throw lgp::InputError("--hold", "has no effect without --video");
    return;
  }
  rejectIn(app, "only with --headless",
           {"--snapshot", "--time", "--frames", "--video", "--fps", "--select", "--panel",
            "--timings", "--camera", "--follow", "--trails", "--no-caption", "--hold"});
  if (app.count("--frame-count") > 0 && a.frames < 1)
    throw lgp::InputError("--frame-count",
                          "the window closes after N >= 1 frames, got " + std::to_string(a.frames));
  if (a.rolloutsFlag->count() > 0 && a.rollouts < 1)
    throw lgp::InputError(
        "--rollouts", "a positive iteration budget is expected, got " + std::to_string(a.rollouts));
  lgp::checkOutputDir(a.exportDir, "--export", lgp::MissingDir::kCreate);
}

int run(const Args& a, const CLI::App& app) {
  lgp::app::rejectEmptyValues(app);
  checkFlags(a, app);
  if (!a.video.empty()) {
    lgp::checkOutputFile(a.video, "--video");  // a directory or a FIFO is named as such first
    std::string ext = std::filesystem::path(a.video).extension().string();
    for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    if (ext != ".mp4")
      throw lgp::InputError("--video", "'" + lgp::printable(a.video, 400) +
                                           "': an .mp4 file name is expected (the video is "
                                           "MP4, H.264)");
  }
  int width = 0, height = 0;
  parseSize(a.size, &width, &height);
  lgp::ui::PanelSet panels;
  // An animation without --panel is the viewport alone (a slide's video); else the whole UI.
  const std::string panel = app.count("--panel") == 0 && (!a.video.empty() || !a.framesDir.empty())
                                ? "viewport"
                                : a.panel;
  if (!lgp::ui::parsePanelSet(panel, &panels))
    throw lgp::InputError("--panel",
                          "all, viewport, tree or candidates expected, got '" + a.panel + "'");
  if (a.threads < 0 || a.threads > lgp::search::kMaxThreads)
    throw lgp::InputError("--threads", "0 (the scene's) or 1.." +
                                           std::to_string(lgp::search::kMaxThreads) + " expected");
  if (a.benchFrames > 0 && !a.seconds.empty())
    throw lgp::InputError("--seconds", "only in the window (headless runs count --rollouts)");
  const double seconds = a.seconds.empty() ? 0.0 : parseSeconds(a.seconds);

  if (a.benchFrames > 0) {
    lgp::scene::Scene s;
    std::string path = a.scene;
    if (a.objects > 0) {
      lgp::scene::GeneratorOptions g;
      g.objects = a.objects;
      g.seed = a.seed.empty() ? 0 : parseSeed(a.seed);
      g.domain = defaultDomain();
      std::string why;
      if (!g.IsValid(&why)) throw lgp::InputError("--objects", why);
      s = lgp::scene::generateTowerProblem(g);
      path = "";
    } else {
      if (path.empty()) path = defaultScene();
      s = lgp::scene::loadScene(path);
    }
    return lgp::ui::benchmarkFrames(path, s, width, height, a.benchFrames,
                                    a.threads > 0 ? a.threads : 1, !a.fullRedraw, a.check);
  }

  const std::string scenePath = a.scene.empty() ? defaultScene() : a.scene;
  if (a.headless) {
    if (a.snapshot.empty() && a.framesDir.empty() && a.video.empty())
      throw lgp::InputError("--snapshot",
                            "--headless needs --snapshot OUT.png, --frames DIR or --video OUT.mp4");
    lgp::ui::HeadlessOptions h;
    h.scenePath = scenePath;
    h.snapshot = a.snapshot;
    h.width = width;
    h.height = height;
    h.rollouts = a.rollouts;
    if (!a.seed.empty()) h.seed = parseSeed(a.seed);
    if (!a.mode.empty()) h.mode = parseModeFlag(a.mode);
    h.boundStop = !a.noBoundStop;
    h.select = a.select;
    h.panels = panels;
    h.frames = a.frames;
    h.exportDir = a.exportDir;
    h.timings = a.timings;
    h.framesDir = a.framesDir;
    h.video = a.video;
    h.fps = a.fps;
    if (!a.camera.empty()) {
      lgp::ui::CameraView view;
      std::string why;
      if (!lgp::ui::parseCameraView(a.camera, &view, &why)) throw lgp::InputError("--camera", why);
      h.camera = view;
    }
    h.follow = a.follow;
    h.trails = a.trails;
    h.caption = !a.noCaption;
    if (!a.hold.empty()) {
      double v = 0;
      if (!decimal(a.hold, &v) || !(v >= 0 && v <= 60))
        throw lgp::InputError("--hold", "seconds in 0..60 expected, got '" + a.hold + "'");
      h.holdSeconds = v;
    }
    if (!a.time.empty()) h.time = parseTime(a.time);
    return lgp::ui::runHeadless(h);
  }
  if (!lgp::ui::displayAvailable()) {
    std::cerr << "lgp-workbench: no display ($DISPLAY and $WAYLAND_DISPLAY are unset).\n"
                 "  For a picture of the workbench without a display run:\n"
                 "    lgp-workbench --headless "
              << scenePath << " --snapshot workbench.png\n";
    return 2;
  }
  lgp::scene::Scene s = lgp::scene::loadScene(scenePath);
  lgp::planner::Options po;
  po.search = lgp::planner::searchOptionsFromScene(s);
  if (!a.seed.empty()) po.search.seed = parseSeed(a.seed);
  if (!a.mode.empty()) po.search.mode = parseModeFlag(a.mode);
  po.search.boundStop = !a.noBoundStop;
  if (a.threads > 0) po.search.threads = a.threads;
  // Run searches until paused, the bound of the pieces, or a wall-clock budget (a scene's
  // iteration budget is for `lgp plan`: 100 iterations end in a fraction of a second);
  // --rollouts sets an iteration budget instead.
  po.search.rollouts = a.rolloutsFlag->count() ? a.rollouts : kWindowIterations;
  if (seconds > 0)
    po.search.seconds = seconds;
  else if (!a.rolloutsFlag->count())
    po.search.seconds = kWindowSeconds;
  std::string why;
  if (!po.IsValid(&why)) throw lgp::InputError("options", why);
  lgp::ui::WindowOptions w;
  w.width = width;
  w.height = height;
  w.exportDir = a.exportDir.empty() ? "." : a.exportDir;
  if (a.framesFlag->count()) w.frames = a.frames;
  w.exportLastFrame = !a.exportDir.empty();
  w.run = a.run;
  if (!a.rolloutsFlag->count()) w.runIterations = kWindowIterations;
  w.runSeconds = seconds > 0 ? seconds : a.rolloutsFlag->count() ? 0.0 : kWindowSeconds;
  w.play = a.play;
  return lgp::ui::runWindow(std::move(s), scenePath, po, w);
}

}  // namespace

int main(int argc, char** argv) {
  lgp::keepFreedMemory();  // level-1 solves reuse their buffers instead of faulting them in anew
  // SIGINT/SIGTERM leave no temporary file behind (a snapshot, a frame, a video being written).
  lgp::signals::installTerminationHandlers();
  CLI::App app{"lgp-workbench: the LGP planner workbench (interactive, or --headless snapshots)",
               "lgp-workbench"};
  Args a;
  app.add_option("scene", a.scene, "Scene file (default assets/scenes/tower12.yaml)");
  app.add_flag("--headless", a.headless, "No window: render on EGL and write --snapshot");
  app.add_option("--snapshot", a.snapshot, "Headless: the PNG to write (atomically)");
  app.add_option("--size", a.size, "Window / snapshot size WxH (default 1280x720)");
  a.rolloutsFlag =
      app.add_option("--rollouts", a.rollouts,
                     "Headless: iterations run before drawing (default 200); window: budget");
  app.add_option("--seconds", a.seconds,
                 "Window: Run's time budget in seconds (default 600 unless --rollouts is given)");
  app.add_option("--seed", a.seed, "Search seed (default: the scene's)");
  app.add_option("--mode", a.mode, "Search mode: guided (default), mcts or random");
  app.add_flag("--no-bound-stop", a.noBoundStop,
               "Do not stop when the plan reaches the bound of the scene's pieces");
  app.add_option("--select", a.select, "Headless: best (default), none, or a node id to select");
  app.add_option("--panel", a.panel, "Headless: all (default), viewport, tree or candidates");
  a.framesFlag = app.add_option("--frame-count", a.frames,
                                "Frames to draw: headless >= 3 (default 3); window: close after N");
  app.add_option("--frames", a.framesDir,
                 "Headless: write the selected candidate's animation as DIR/frame-NNNNN.png "
                 "(the viewport alone unless --panel)");
  app.add_option("--video", a.video,
                 "Headless: encode the selected candidate's animation into OUT.mp4 (H.264; the "
                 "viewport alone unless --panel)");
  app.add_option("--fps", a.fps, "With --frames / --video: frames per second (default 30)");
  app.add_option("--camera", a.camera,
                 "Headless: workspace, tower or scene[:front|back|left|right|top|three-quarter], "
                 "or AZ,EL,DIST,X,Y,Z (default: the workspace for --frames / --video)");
  app.add_flag("--follow", a.follow, "With --frames / --video: the camera follows the hand");
  app.add_flag("--trails", a.trails, "Headless: draw the hand's and the moved bodies' paths");
  app.add_flag("--no-caption", a.noCaption, "Headless: no caption lines over the viewport");
  app.add_option("--hold", a.hold,
                 "With --video: seconds the last frame is held (default 1, 0..60)");
  app.add_option("--export", a.exportDir,
                 "Directory for exports (Ctrl+E; headless: written after the snapshot)");
  app.add_flag("--run", a.run, "Window: start the search at once");
  app.add_flag("--play", a.play,
               "Window: play the shown candidate's motion (looping) as soon as it has one");
  app.add_flag("--timings", a.timings, "Headless: show measured times (the PNG then varies)");
  app.add_option("--threads", a.threads, "Evaluation threads (default: the scene's)");
  app.add_option("--bench-frames", a.benchFrames,
                 "Measure N frames of the full workbench headless while the search runs");
  app.add_flag("--full-redraw", a.fullRedraw,
               "With --bench-frames: draw the whole UI every frame (the reference for the damage "
               "tracking)");
  app.add_option("--objects", a.objects, "With --bench-frames: a generated problem of N objects");
  char checkHelp[160];
  std::snprintf(checkHelp, sizeof checkHelp,
                "With --bench-frames: exit 1 when a pass's median frame passes %g ms or its 95th "
                "percentile %g ms",
                lgp::ui::kFrameMedianTargetMs, lgp::ui::kFrameP95TargetMs);
  app.add_flag("--check", a.check, checkHelp);
  app.add_option("--time", a.time,
                 "Headless: draw the best candidate's motion (level 3, else level 2) at T s");
  try {
    app.parse(argc, argv);
  } catch (const CLI::Success& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << "lgp-workbench: error: " << e.what() << " (try --help)\n";
    return 2;
  }
  try {
    return run(a, app);
  } catch (const lgp::InputError& e) {
    std::cerr << "lgp-workbench: error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "lgp-workbench: error: " << e.what() << "\n";
    return 3;
  }
}
