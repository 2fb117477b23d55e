// Headless front end: EGL surfaceless context, the same Workbench with a fixed frame time, the
// search advanced by exactly N iterations on one thread before the frames are drawn.
#include <GL/gl.h>
#include <time.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <string>
#include <thread>
#include <vector>

#include "lgp/core/error.hpp"
#include "lgp/core/file.hpp"
#include "lgp/core/timer.hpp"
#include "lgp/planner/evaluators.hpp"
#include "lgp/render/context.hpp"
#include "lgp/render/framebuffer.hpp"
#include "lgp/render/video.hpp"
#include "lgp/ui/front_ends.hpp"
#include "lgp/ui/panels.hpp"
#include "lgp/ui/workbench.hpp"

namespace lgp::ui {
namespace {

double threadCpuSeconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

int parseSelect(const std::string& text) {
  if (text == "best") return -2;
  if (text == "none") return -1;
  char* end = nullptr;
  const long v = std::strtol(text.c_str(), &end, 10);
  if (text.empty() || *end != '\0' || v < 0 || v > std::numeric_limits<int>::max())
    throw InputError(
        "--select",
        "best, none or a node id (a non-negative integer) expected, got '" + text + "'");
  return static_cast<int>(v);
}

// The selected candidate's clip from start to end at o.fps, every frame drawn with the fixed
// frame time and the playback paused at the frame's time, so a frame depends only on its time.
void writeAnimation(const HeadlessOptions& o, Workbench& wb, render::Framebuffer& target,
                    const Workbench::FrameInput& in, HeadlessResult* r) {
  // renderHeadless waited for levels 2 and 3 of the best candidates (the refinement thread), so
  // the clip, and the bytes, do not depend on how fast this machine is.
  target.bind();
  wb.frame(in);
  const std::shared_ptr<const Clip> clip = wb.ui().clip;
  if (!clip || clip->empty())
    throw InputError(!o.video.empty() ? "--video" : "--frames",
                     "the selected candidate has no level-2 or level-3 motion to animate (" +
                         motionStatusText(wb.snapshot(), wb.ui().selectedCandidate) + ")");
  const int n = static_cast<int>(std::floor(clip->duration() * o.fps + 1e-9)) + 1;
  std::unique_ptr<render::VideoWriter> video;
  if (!o.video.empty()) {
    render::VideoOptions vo;
    vo.fps = o.fps;
    video = std::make_unique<render::VideoWriter>(o.video, o.width, o.height, vo);
    r->videoCodec = video->codec();
  }
  if (!o.framesDir.empty()) std::filesystem::create_directories(o.framesDir);
  Playback& play = wb.ui().playback;
  // The follow eases by the video's frame time (the playback's would ease by the frames drawn).
  play.follow = false;
  const bool follow = o.follow && static_cast<int>(clip->hand.size()) == clip->numFrames();
  if (o.follow && !follow)
    r->notes.push_back(std::string("--follow: the ") + clipSourceName(clip->source) +
                       " has no hand to follow; the camera stays");
  Eigen::Vector3f followed =
      follow ? Eigen::Vector3f(clip->hand.front().pos.cast<float>()) : Eigen::Vector3f::Zero();
  const float ease = static_cast<float>(1.0 - std::exp(-1.0 / (o.fps * kFollowSeconds)));
  render::Image last;
  for (int k = 0; k < n; ++k) {
    play.playing = false;
    play.time = std::min(clip->duration(), static_cast<double>(k) / o.fps);
    if (follow) {
      followed += ease * (sampleClip(*clip, play.time).hand.pos.cast<float>() - followed);
      wb.ui().camera.target = followed;
    }
    // Two frames per time: the first renders the viewport at the new time, the second shows
    // it settled in every panel (the timeline's cursor, the plots).
    for (int f = 0; f < 2; ++f) {
      target.bind();
      wb.frame(in);
    }
    const render::Image img = target.read();
    if (!o.framesDir.empty()) {
      char name[32];
      std::snprintf(name, sizeof name, "frame-%05d.png", k);
      render::writePng((std::filesystem::path(o.framesDir) / name).string(), img);
    }
    if (video) video->add(img);
    if (k == n - 1) last = img;
  }
  // The finished construction held, so a slide's video does not end on the last motion.
  if (video) {
    r->holdFrames = static_cast<int>(std::lround(o.holdSeconds * o.fps));
    for (int k = 0; k < r->holdFrames; ++k) video->add(last);
    video->finish();
  }
  r->image = std::move(last);
  r->animationFrames = n;
  r->animationSource = clipSourceName(clip->source);
}

}  // namespace

HeadlessResult renderHeadless(const HeadlessOptions& o) {
  if (o.width < 64 || o.height < 64 || o.width > 8192 || o.height > 8192)
    throw InputError("--size", "WxH with each side in 64..8192 expected, got " +
                                   std::to_string(o.width) + "x" + std::to_string(o.height));
  if (o.rollouts < 0) throw InputError("--rollouts", "a non-negative integer is expected");
  if (o.frames < 3) throw InputError("--frame-count", "at least 3 frames are needed");
  const int select = parseSelect(o.select);
  if (o.time && !(std::isfinite(*o.time) && *o.time >= 0))
    throw InputError("--time", "a time in seconds (a finite number >= 0) is expected");
  checkOutputFile(o.snapshot, "--snapshot");
  const bool animate = !o.framesDir.empty() || !o.video.empty();
  if (o.fps < 1 || o.fps > 120)
    throw InputError("--fps", "frames per second in 1..120 expected, got " + std::to_string(o.fps));
  if (!(o.holdSeconds >= 0 && o.holdSeconds <= 60))
    throw InputError("--hold", "seconds in 0..60 expected");
  if ((o.camera || o.follow || o.trails || !o.caption) && o.panels != PanelSet::kAll &&
      o.panels != PanelSet::kViewport)
    throw InputError(o.camera   ? "--camera"
                     : o.follow ? "--follow"
                     : o.trails ? "--trails"
                                : "--no-caption",
                     "has no effect without the viewport (--panel all or viewport)");
  checkOutputFile(o.video, "--video");
  checkOutputDir(o.framesDir, "--frames", MissingDir::kCreate);
  checkOutputDir(o.exportDir, "--export", MissingDir::kCreate);
  scene::Scene scene = scene::loadScene(o.scenePath);

  // One thread, the seed, exactly N iterations, no time budget: the same tree every run.
  planner::Options po;
  po.search = planner::searchOptionsFromScene(scene);
  if (o.seed) po.search.seed = *o.seed;
  if (o.mode) po.search.mode = *o.mode;
  po.search.boundStop = o.boundStop;
  po.search.threads = 1;
  po.search.rollouts = std::max(1, o.rollouts);
  po.search.seconds = std::numeric_limits<double>::infinity();
  // Levels 2 and 3 after the search, not during it: while it runs, which candidates get refined
  // depends on how fast each thread is, and every refined candidate shows (its robot, its
  // badges). Afterwards the planner refines the final top candidates, the same every run.
  const planner::RefineOptions refine = po.refine;
  po.refine.levels = 1;

  render::HeadlessContext context;
  WorkbenchConfig config;
  config.headless = true;
  config.panels = o.panels;
  config.exportDir = o.exportDir.empty() ? "." : o.exportDir;
  Workbench wb(std::move(scene), o.scenePath, po, config);
  wb.ui().showTimings = o.timings;  // measured times would make the PNG differ per run
  wb.ui().viewportCaption = o.caption;
  wb.ui().playback.trails = o.trails;
  if (o.rollouts > 0) {
    wb.planner().start();
    auto done = [](const planner::Snapshot& s) {
      return s.state == planner::RunState::kFinished || s.state == planner::RunState::kFailed;
    };
    const auto s = wb.planner().waitFor(done, 1e9);
    if (s->state == planner::RunState::kFailed)
      throw std::runtime_error("the search failed: " + s->message);
    if (refine.levels > 1) {
      planner::Options later = po;
      planner::fitToScene(later.search, wb.scene());  // as the Workbench gave them the planner
      later.refine = refine;
      wb.planner().setOptions(later);
      auto refined = [&refine](const planner::Snapshot& x) {
        return x.levels == refine.levels && x.refining == 0 &&
               x.state != planner::RunState::kRunning;
      };
      const auto r = wb.planner().waitFor(refined, 1e9);
      if (r->state == planner::RunState::kFailed)
        throw std::runtime_error("the search failed: " + r->message);
    }
  }
  render::Framebuffer target(o.width, o.height);
  const Workbench::FrameInput in{o.width, o.height, {}, [&target] { return target.read(); }};
  target.bind();
  wb.frame(in);  // takes the final snapshot
  const planner::Snapshot& s = wb.snapshot();
  if (select == -2 && !s.candidates.empty()) {
    wb.ui().selectedNode = s.candidates.front().candidate.node;
  } else if (select >= 0) {
    if (select >= static_cast<int>(s.nodes.size()))
      throw InputError("--select", "node " + std::to_string(select) +
                                       " does not exist (the tree has " +
                                       std::to_string(s.nodes.size()) + " nodes)");
    wb.ui().selectedNode = select;
  }
  if (wb.ui().selectedNode >= 0) {
    wb.apply(Command{Command::Kind::kRerunLevel1});
    wb.finishInspection();
  }
  wb.ui().treeFitRequested = true;
  HeadlessResult r;
  target.bind();
  wb.frame(in);  // builds the selected candidate's clip
  // The camera: the one asked for, else for an animation the plan's workspace, fitted to the
  // viewport's aspect (the panel sized it in the frame above).
  if (const std::optional<CameraView> view = o.camera  ? o.camera
                                             : animate ? std::optional<CameraView>(CameraView{})
                                                       : std::nullopt) {
    UiState& ui = wb.ui();
    const float aspect = ui.viewportWidth > 0 && ui.viewportHeight > 0
                             ? static_cast<float>(ui.viewportWidth) / ui.viewportHeight
                             : static_cast<float>(o.width) / o.height;
    ui.camera = cameraFor(*view, wb.framingPoints(view->frame), aspect);
    ui.cameraFrameRequested = false;
  }
  if (o.time) {
    const std::shared_ptr<const Clip>& clip = wb.ui().pathClip;
    const int best = wb.ui().selectedCandidate;
    const search::LevelResults* levels =
        best >= 0 ? &wb.snapshot().candidates[best].candidate.levels : nullptr;
    const bool feasible = levels && (levels->level2.feasible() || levels->level3.feasible());
    if (best < 0)
      throw InputError("--time", "there is no candidate to animate (the search found none)");
    if (!clip || !feasible)
      throw InputError("--time", "the best candidate has no feasible motion to draw (" +
                                     motionStatusText(wb.snapshot(), best) + ")");
    double t = *o.time;
    if (t > clip->duration()) {
      char line[160];
      std::snprintf(line, sizeof line,
                    "--time %g is past the end of the clip (%.3f s): drawing its end", t,
                    clip->duration());
      r.notes.push_back(line);
      t = clip->duration();
    }
    if (clip->record && !clip->record->feasible)
      r.notes.push_back(std::string("the clip is ") + clipSourceName(clip->source) +
                        ", which is infeasible: " + motionStatusText(wb.snapshot(), best));
    wb.ui().playback.time = t;
    wb.ui().playback.playing = false;
  }
  for (int f = 2; f < o.frames; ++f) {
    target.bind();
    wb.frame(in);
  }
  r.image = target.read();
  wb.ui().exportSelfContained = o.exportSelfContained;
  if (!o.exportDir.empty()) {
    r.exported = wb.exportAll(r.image);
    r.exportedCommand = wb.ui().exportedCommand;
  }
  if (animate) writeAnimation(o, wb, target, in, &r);
  r.camera = wb.ui().camera;
  r.itemRects = wb.ui().itemRects;
  r.iterations = wb.snapshot().counters.iterations;
  r.nodes = wb.snapshot().totalNodes;
  r.best = bestScoreText(wb.snapshot());
  if (const std::shared_ptr<const Clip>& clip = wb.ui().clip) {
    r.clipSource = clipSourceName(clip->source);
    r.clipDuration = clip->duration();
    for (int k : clip->keyframes) r.keyframeTimes.push_back(clip->times[k]);
  }
  return r;
}

int runHeadless(const HeadlessOptions& o) {
  if (o.snapshot.empty() && o.framesDir.empty() && o.video.empty())
    throw InputError("--snapshot", "a PNG file to write is needed");
  const HeadlessResult r = renderHeadless(o);
  for (const std::string& n : r.notes) std::fprintf(stderr, "lgp-workbench: note: %s\n", n.c_str());
  for (const std::string& f : r.exported) std::printf("wrote %s\n", f.c_str());
  if (!r.exportedCommand.empty()) std::printf("rerun it: %s\n", r.exportedCommand.c_str());
  if (!o.framesDir.empty())
    std::printf("wrote %d frames of the %s into %s (%d fps)\n", r.animationFrames,
                r.animationSource.c_str(), o.framesDir.c_str(), o.fps);
  if (!o.video.empty())
    std::printf("wrote %s (%d frames of the %s and %d of its end held, %d fps, %s)\n",
                o.video.c_str(), r.animationFrames, r.animationSource.c_str(), r.holdFrames, o.fps,
                r.videoCodec.c_str());
  if (o.snapshot.empty()) return 0;
  render::writePng(o.snapshot, r.image);
  std::printf("wrote %s (%dx%d, %d iterations, %d nodes, best r - f %s)\n", o.snapshot.c_str(),
              o.width, o.height, r.iterations, r.nodes, r.best.c_str());
  return 0;
}

int benchmarkFrames(const std::string& scenePath, const scene::Scene& scene, int width, int height,
                    int frames, int threads, bool damageTracking, bool check) {
  std::vector<std::string> missed;
  render::HeadlessContext context;
  planner::Options po;
  po.search = planner::searchOptionsFromScene(scene);
  po.search.threads = threads;
  po.search.boundStop = false;  // keep searching: the frames are measured while it runs
  po.search.rollouts = 1000000;
  po.search.seconds = 3600;
  WorkbenchConfig config;
  config.headless = true;
  config.damageTracking = damageTracking;
  Workbench wb(scene, scenePath, po, config);
  render::Framebuffer target(width, height);
  const Workbench::FrameInput in{width, height, {}, {}};
  wb.planner().start();
  // Warm-up: shader compilation and the first candidates; then select the best so the
  // inspector, solver and candidates panels all have content.
  for (int f = 0; f < 30; ++f) {
    target.bind();
    wb.frame(in);
  }
  if (!wb.snapshot().candidates.empty()) {
    wb.ui().selectedNode = wb.snapshot().candidates.front().candidate.node;
    wb.apply(Command{Command::Kind::kRerunLevel1});
    wb.finishInspection();
  }
  // A candidate with a motion to play: the refinement runs beside the search; wait for its
  // first level-2 or 3 result (drawing frames meanwhile, as the window would).
  // A path (level 3) renders every frame, keyframes (level 2) once per keyframe: the first
  // candidate with a path, else (pathOnly false) the first with keyframes.
  auto candidateWith = [&wb](bool pathOnly) {
    const planner::Snapshot& s = wb.snapshot();
    int keyframes = -1;
    for (int i = 0; i < static_cast<int>(s.candidates.size()); ++i) {
      const search::Candidate& c = s.candidates[i].candidate;
      if (c.motions[1] || c.trajectory) return i;
      if (c.motions[0] && keyframes < 0) keyframes = i;
    }
    return pathOnly ? -1 : keyframes;
  };
  // Level 3 of a large problem takes a while beside the search: wait for the first path; then
  // only paths play (keyframes when none came).
  Stopwatch waited;
  while (candidateWith(true) < 0 && waited.seconds() < 300) {
    target.bind();
    wb.frame(in);
  }
  const bool paths = candidateWith(true) >= 0;
  auto playableCandidate = [&] { return candidateWith(paths); };
  // The same frames measured three times: while the search runs (it takes one core of the
  // machine's CPUs, which the software rasterizer shares), while it runs and a clip plays (the
  // viewport renders every frame, trails and closest pairs on), and playing after pausing it.
  enum class Pass { kRunning, kPlaying, kPaused };
  for (const Pass pass : {Pass::kRunning, Pass::kPlaying, Pass::kPaused}) {
    const bool playing = pass != Pass::kRunning;
    // Plays the first candidate with a motion; again when the ranking pushed the one playing
    // out of the top K (the search goes on).
    int playable = -1, reselected = -1;
    auto play = [&] {
      playable = playableCandidate();
      if (playable < 0) return false;
      wb.ui().selectedCandidate = playable;
      wb.ui().candidateChosen = true;
      target.bind();
      wb.frame(in);  // builds the clip
      Playback& p = wb.ui().playback;
      p.playing = p.loop = p.trails = p.markers = true;
      p.time = 0;
      ++reselected;
      return true;
    };
    if (playing) {
      for (Stopwatch wait; !play() && wait.seconds() < 300;) {
        target.bind();
        wb.frame(in);
      }
      if (playable < 0) {
        std::printf("no candidate got a level-2 or 3 motion within %.0f s: no playback pass\n",
                    waited.seconds());
        continue;
      }
    }
    if (pass == Pass::kPaused) {
      wb.planner().pause();
      wb.planner().waitFor(
          [](const planner::Snapshot& x) { return x.state != planner::RunState::kRunning; }, 60);
    }
    // Wall time per frame, and the CPU time of this thread (with LP_NUM_THREADS=0 llvmpipe
    // rasterizes on it: everything the frame costs, whatever else loads the machine).
    std::vector<double> ms, cpu;
    ms.reserve(frames);
    cpu.reserve(frames);
    FrameTimes sum;
    // Frames at the display's pace (60 Hz), as the window draws them: the search publishes
    // between them, so the frames see what a user would (a frame drawn at once after another
    // would find nothing changed and cost nothing).
    const auto paceStart = std::chrono::steady_clock::now();
    for (int f = 0; f < frames; ++f) {
      std::this_thread::sleep_until(paceStart + std::chrono::microseconds(16667) * f);
      // Only frames that play count: when the one playing left the top K, the next candidate
      // with a motion plays (waiting, with frames drawn, for the refinement to give one).
      for (Stopwatch lost;
           playing && !wb.ui().playback.playing && !play() && lost.seconds() < 300;) {
        target.bind();
        wb.frame(in);
      }
      Stopwatch clock;
      const double cpu0 = threadCpuSeconds();
      target.bind();
      wb.frame(in);
      glFinish();  // count the rasterization, not only its submission
      ms.push_back(clock.seconds() * 1e3);
      cpu.push_back((threadCpuSeconds() - cpu0) * 1e3);
      const FrameTimes& t = wb.frameTimes();
      sum.snapshot += t.snapshot;
      sum.views += t.views;
      sum.panels += t.panels;
      sum.draw += t.draw;
      sum.viewsRendered += t.viewsRendered;
      sum.vertices += t.vertices;
      sum.uiPixels += t.uiPixels;
    }
    const planner::Snapshot& s = wb.snapshot();
    std::sort(ms.begin(), ms.end());
    std::sort(cpu.begin(), cpu.end());
    const auto quantile = [](const std::vector<double>& v, double q) {
      return v[std::min(v.size() - 1, static_cast<size_t>(q * v.size()))];
    };
    const auto at = [&](double q) { return quantile(ms, q); };
    const char* what = pass == Pass::kPaused ? "paused" : "running";
    std::printf("%d frames at %dx%d, %zu objects, search %s (%d iterations, %d nodes)", frames,
                width, height, scene.objects.size(), what, s.counters.iterations, s.totalNodes);
    if (playing && wb.ui().clip)
      std::printf(", playing candidate #%d's %s (%d frames, %.1f s, trails and pairs on%s)",
                  playable + 1, clipSourceName(wb.ui().clip->source), wb.ui().clip->numFrames(),
                  wb.ui().clip->duration(),
                  reselected > 0 ? (", another candidate " + std::to_string(reselected) +
                                    " times as the ranking moved")
                                       .c_str()
                                 : "");
    std::printf("\n");
    std::printf("  frame time ms: median %.2f, p95 %.2f, max %.2f\n", at(0.5), at(0.95), ms.back());
    if (at(0.5) > kFrameMedianTargetMs || at(0.95) > kFrameP95TargetMs) {
      char line[160];
      std::snprintf(line, sizeof line, "%s%s: median %.2f ms, p95 %.2f ms", what,
                    playing ? ", playing" : "", at(0.5), at(0.95));
      missed.push_back(line);
    }
    std::printf("  UI thread CPU ms: median %.2f, p95 %.2f\n", quantile(cpu, 0.5),
                quantile(cpu, 0.95));
    std::printf(
        "  mean per frame ms: snapshot %.2f, offscreen views %.2f (%d renders), panels "
        "%.2f, ImGui draw %.2f (+ glFinish), %d ImGui vertices, %.0f %% of the UI's pixels "
        "drawn again\n",
        sum.snapshot / frames, sum.views / frames, sum.viewsRendered, sum.panels / frames,
        sum.draw / frames, sum.vertices / frames,
        100.0 * static_cast<double>(sum.uiPixels) / (static_cast<double>(frames) * width * height));
  }
  if (!check) return 0;
  if (missed.empty()) {
    std::printf("check: every pass within a median of %.0f ms and a p95 of %.0f ms\n",
                kFrameMedianTargetMs, kFrameP95TargetMs);
    return 0;
  }
  for (const std::string& m : missed)
    std::printf("check FAILED: %s (targets: median %.0f ms, p95 %.0f ms)\n", m.c_str(),
                kFrameMedianTargetMs, kFrameP95TargetMs);
  return 1;
}

}  // namespace lgp::ui
