#pragma once
// A headless OpenGL context: EGL surfaceless (Mesa llvmpipe on machines without a GPU or a
// display). For tests, screenshots and offscreen rendering; an interactive app uses its own GLFW
// window context instead and constructs a Renderer there.

#include <string>

namespace lgp::render {

/// Owns an EGL display + desktop GL 3.3 core context, current on the constructing thread.
/// Rendering goes to a Framebuffer (there is no default framebuffer: the context is surfaceless).
class HeadlessContext {
 public:
  /// Creates the context and makes it current. Throws std::runtime_error saying which EGL step
  /// failed (no surfaceless/device platform, no GL 3.3 core config, ...).
  HeadlessContext();
  ~HeadlessContext();
  HeadlessContext(const HeadlessContext&) = delete;
  HeadlessContext& operator=(const HeadlessContext&) = delete;

  /// True when a context can be created here; otherwise false and *why (if given) says why.
  /// Creates and destroys a throwaway context (~30 ms); tests call it once to decide to skip.
  static bool available(std::string* why = nullptr);

  /// Makes this context current on the calling thread again (e.g. after another was used).
  void makeCurrent();

  /// GL_RENDERER / GL_VERSION strings, for logs.
  std::string description() const;

 private:
  void* display_ = nullptr;  // EGLDisplay
  void* context_ = nullptr;  // EGLContext
};

}  // namespace lgp::render
