#pragma once
// An offscreen render target: RGBA8 colour texture + depth renderbuffer. The texture is what an
// ImGui viewport panel shows with ImGui::Image; read() gives the pixels for PNGs and tests.

#include "lgp/render/image.hpp"

namespace lgp::render {

/// Needs a current GL 3.3 context for its whole life (construction, use and destruction).
class Framebuffer {
 public:
  /// Allocates a width x height target (>= 1 each). Throws std::runtime_error when the FBO is
  /// incomplete.
  Framebuffer(int width, int height);
  ~Framebuffer();
  Framebuffer(const Framebuffer&) = delete;
  Framebuffer& operator=(const Framebuffer&) = delete;

  /// Reallocates when the size changes (no-op otherwise); contents are undefined afterwards.
  void resize(int width, int height);
  int width() const { return width_; }
  int height() const { return height_; }

  /// Binds as GL_FRAMEBUFFER and sets the viewport to the full size.
  void bind() const;
  /// The colour attachment (GL_TEXTURE_2D, RGBA8, linear filtering). As an ImGui image pass
  /// uv0 = (0, 1), uv1 = (1, 0): GL's rows are bottom first.
  unsigned colourTexture() const { return colour_; }

  /// Copies the colour pixels into framebuffer `drawFbo` (0: the window's), same size, no
  /// scaling; leaves `drawFbo` bound as GL_FRAMEBUFFER.
  void blitTo(unsigned drawFbo) const;
  /// The framebuffer bound for drawing now (0: the window's), and binding one by its handle.
  static unsigned boundDrawFramebuffer();
  static void bindHandle(unsigned fbo);

  /// Reads the colour pixels back, top row first. Restores the previously bound read buffer.
  Image read() const;

 private:
  void allocate();
  void release();

  int width_ = 0, height_ = 0;
  unsigned fbo_ = 0, colour_ = 0, depth_ = 0;
};

}  // namespace lgp::render
