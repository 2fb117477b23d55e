// Window front end: a GLFW window with the ImGui GLFW backend. While the search runs (or right
// after a command) the loop polls at the display rate; otherwise it blocks in glfwWaitEvents.
#include <GL/gl.h>
#include <GLFW/glfw3.h>
#include <backends/imgui_impl_glfw.h>
#include <imgui.h>

#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <string>

#include "lgp/ui/front_ends.hpp"
#include "lgp/ui/input_queue.hpp"
#include "lgp/ui/panels.hpp"
#include "lgp/ui/workbench.hpp"

namespace lgp::ui {
namespace {

void glfwError(int code, const char* text) {
  std::fprintf(stderr, "glfw error %d: %s\n", code, text);
}

render::Image grabWindow(int w, int h) {
  render::Image img(w, h);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadBuffer(GL_BACK);
  glReadPixels(0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE, img.rgba.data());
  // GL rows come bottom first; images are top row first.
  const std::size_t row = static_cast<std::size_t>(w) * 4;
  for (int y = 0; y < h / 2; ++y)
    std::swap_ranges(img.rgba.begin() + y * row, img.rgba.begin() + (y + 1) * row,
                     img.rgba.begin() + (h - 1 - y) * row);
  return img;
}

// Key and button events wait in a queue (input_queue.hpp) and reach ImGui at most one change
// per key or button per frame; the rest (scroll, characters, focus, the cursor entering) go
// to the GLFW backend at once, as its own callbacks would.
struct WindowInput {
  InputQueue queue;
  bool buttons[ImGuiMouseButton_COUNT] = {};  // as the queued events have left them
  float pointerX = -1e9f, pointerY = -1e9f;   // io.MousePos in the last frame
};

WindowInput& inputOf(GLFWwindow* w) {
  return *static_cast<WindowInput*>(glfwGetWindowUserPointer(w));
}

void installInputCallbacks(GLFWwindow* win, WindowInput& input) {
  glfwSetWindowUserPointer(win, &input);
  glfwSetKeyCallback(win, [](GLFWwindow* w, int key, int, int action, int mods) {
    if (action == GLFW_REPEAT) return;  // ImGui repeats held keys itself
    inputOf(w).queue.push({QueuedInput::Kind::kKey, key, action == GLFW_PRESS, mods});
  });
  glfwSetMouseButtonCallback(win, [](GLFWwindow* w, int button, int action, int mods) {
    if (button < 0 || button >= ImGuiMouseButton_COUNT) return;
    double x = 0, y = 0;
    glfwGetCursorPos(w, &x, &y);
    inputOf(w).queue.push({QueuedInput::Kind::kMouseButton, button, action == GLFW_PRESS, mods,
                           static_cast<float>(x), static_cast<float>(y)});
  });
  glfwSetScrollCallback(win, ImGui_ImplGlfw_ScrollCallback);
  glfwSetCharCallback(win, ImGui_ImplGlfw_CharCallback);
  glfwSetCursorEnterCallback(win, ImGui_ImplGlfw_CursorEnterCallback);
  glfwSetWindowFocusCallback(win, [](GLFWwindow* w, int focused) {
    ImGui_ImplGlfw_WindowFocusCallback(w, focused);
    // Releases that happen elsewhere never come: let go of what is held.
    if (!focused) {
      WindowInput& in = inputOf(w);
      for (int b = 0; b < ImGuiMouseButton_COUNT; ++b)
        if (in.buttons[b]) in.queue.push({QueuedInput::Kind::kMouseButton, b, false});
    }
  });
}

void removeInputCallbacks(GLFWwindow* win) {
  glfwSetKeyCallback(win, nullptr);
  glfwSetMouseButtonCallback(win, nullptr);
  glfwSetScrollCallback(win, nullptr);
  glfwSetCharCallback(win, nullptr);
  glfwSetCursorEnterCallback(win, nullptr);
  glfwSetWindowFocusCallback(win, nullptr);
  glfwSetWindowUserPointer(win, nullptr);
}

// The platform's part of a frame: this frame's queued events, then the backend's new frame
// (display size, time, cursor), then the buttons as the events left them, at the position of
// the last button event when there was one (where the click happened, not where the cursor is
// by now). A button event away from the last frame's pointer waits: this frame moves the
// pointer to it, the next one takes it (input_queue.hpp).
void newFrame(GLFWwindow* win, WindowInput& input) {
  bool moved = false;
  float moveX = 0, moveY = 0;
  const std::vector<QueuedInput> events =
      input.queue.takeFrame(input.pointerX, input.pointerY, &moved, &moveX, &moveY);
  const QueuedInput* click = nullptr;
  for (const QueuedInput& e : events) {
    if (e.kind == QueuedInput::Kind::kKey) {
      ImGui_ImplGlfw_KeyCallback(win, e.code, 0, e.down ? GLFW_PRESS : GLFW_RELEASE, e.mods);
    } else {
      input.buttons[e.code] = e.down;
      click = &e;
    }
  }
  ImGui_ImplGlfw_NewFrame();
  ImGuiIO& io = ImGui::GetIO();
  for (int b = 0; b < ImGuiMouseButton_COUNT; ++b) io.MouseDown[b] = input.buttons[b];
  if (click)
    io.MousePos = ImVec2(click->x, click->y);
  else if (moved)
    io.MousePos = ImVec2(moveX, moveY);
  input.pointerX = io.MousePos.x;
  input.pointerY = io.MousePos.y;
}

}  // namespace

bool displayAvailable() {
  const char* x = std::getenv("DISPLAY");
  const char* wl = std::getenv("WAYLAND_DISPLAY");
  return (x && *x) || (wl && *wl);
}

int runWindow(scene::Scene scene, const std::string& scenePath, const planner::Options& options,
              const WindowOptions& window) {
  glfwSetErrorCallback(glfwError);
  if (!glfwInit()) throw std::runtime_error("GLFW could not be initialized (no display?)");
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
  GLFWwindow* win =
      glfwCreateWindow(window.width, window.height, "LGP Workbench", nullptr, nullptr);
  if (!win) {
    glfwTerminate();
    throw std::runtime_error("no OpenGL 3.3 core window could be opened");
  }
  glfwMakeContextCurrent(win);
  glfwSwapInterval(1);
  int frames = 0;
  char playback[160] = "";  // where the playback was when the window closed (tests read it)
  int iterations = 0;       // the search's, when it closed (tests read it)
  {
    WorkbenchConfig config;
    config.exportDir = window.exportDir;
    config.runIterations = window.runIterations;
    config.runSeconds = window.runSeconds;
    Workbench wb(std::move(scene), scenePath, options, config);
    WindowInput input;
    ImGui_ImplGlfw_InitForOpenGL(win, false);
    installInputCallbacks(win, input);
    if (window.run) wb.apply(Command{Command::Kind::kRun});
    bool playStarted = false;
    double activeUntil = 0;  // keep polling this long after a frame that issued commands
    while (!glfwWindowShouldClose(win) && !wb.quitRequested() &&
           (window.frames <= 0 || frames < window.frames)) {
      // Draw the first frames at once; then poll while something moves, else sleep on events.
      // A run limited to N frames (tests) has no user to send events: it always polls.
      if (frames < 3 || window.frames > 0 || wb.busy() || !input.queue.empty() ||
          glfwGetTime() < activeUntil)
        glfwWaitEventsTimeout(1.0 / 60);
      else
        glfwWaitEvents();
      int w = 0, h = 0;
      glfwGetFramebufferSize(win, &w, &h);
      if (w <= 0 || h <= 0) continue;  // minimized
      const std::size_t logBefore = wb.ui().log.size();
      const std::uint64_t versionBefore = wb.snapshot().version;
      // A frame-limited run with an export directory exports its last frame (Ctrl+E), which
      // tests the window's own read-back path.
      if (window.frames > 0 && window.exportLastFrame && frames == window.frames - 1)
        wb.apply(Command{Command::Kind::kExport});
      Workbench::FrameInput in{w, h, [win, &input] { newFrame(win, input); },
                               [w, h] { return grabWindow(w, h); }};
      wb.frame(in);
      glfwSwapBuffers(win);
      ++frames;
      // --play: as soon as the shown candidate has a motion (levels 2 and 3 run beside the
      // search), play it from the start, looping.
      if (window.play && !playStarted && wb.ui().clip) {
        wb.ui().playback.loop = true;
        togglePlayback(wb.ui());
        playStarted = true;
      }
      // A command (its log line, a new snapshot) or ImGui wanting another frame for an
      // animation keeps the loop awake for a second: the planner answers asynchronously.
      if (wb.commandedLastFrame() || wb.ui().log.size() != logBefore ||
          wb.snapshot().version != versionBefore || ImGui::GetIO().MouseDown[0] ||
          ImGui::GetIO().MouseDown[1] || ImGui::GetIO().MouseDown[2])
        activeUntil = glfwGetTime() + 1.0;
    }
    if (wb.snapshot().state == planner::RunState::kRunning)
      std::fprintf(stderr, "lgp-workbench: stopping the search\n");
    if (const std::shared_ptr<const Clip>& clip = wb.ui().clip)
      std::snprintf(playback, sizeof playback, ", playback at %.2f s of %.2f s (%s)",
                    wb.ui().playback.time, clip->duration(), clipSourceName(clip->source));
    iterations = wb.snapshot().counters.iterations;
    removeInputCallbacks(win);
    ImGui_ImplGlfw_Shutdown();
  }  // the Workbench (and its planner thread) ends here, with the context still current
  glfwDestroyWindow(win);
  glfwTerminate();
  std::printf("lgp-workbench: closed after %d frames, %d iterations%s\n", frames, iterations,
              playback);
  return 0;
}

}  // namespace lgp::ui
