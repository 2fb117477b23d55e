#include "lgp/render/framebuffer.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "gl.hpp"

namespace lgp::render {

Framebuffer::Framebuffer(int width, int height)
    : width_(std::max(width, 1)), height_(std::max(height, 1)) {
  allocate();
}

Framebuffer::~Framebuffer() { release(); }

void Framebuffer::resize(int width, int height) {
  width = std::max(width, 1);
  height = std::max(height, 1);
  if (width == width_ && height == height_) return;
  release();
  width_ = width;
  height_ = height;
  allocate();
}

void Framebuffer::allocate() {
  GLint previousFbo = 0, previousTexture = 0, previousRenderbuffer = 0;
  glGetIntegerv(GL_FRAMEBUFFER_BINDING, &previousFbo);
  glGetIntegerv(GL_TEXTURE_BINDING_2D, &previousTexture);
  glGetIntegerv(GL_RENDERBUFFER_BINDING, &previousRenderbuffer);

  glGenTextures(1, &colour_);
  glBindTexture(GL_TEXTURE_2D, colour_);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, width_, height_, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
  // Linear so a viewport image scaled by ImGui stays smooth; no mipmaps (rendered each frame).
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);

  glGenRenderbuffers(1, &depth_);
  glBindRenderbuffer(GL_RENDERBUFFER, depth_);
  glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT24, width_, height_);

  glGenFramebuffers(1, &fbo_);
  glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
  glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, colour_, 0);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth_);
  const GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);

  glBindFramebuffer(GL_FRAMEBUFFER, previousFbo);
  glBindTexture(GL_TEXTURE_2D, previousTexture);
  glBindRenderbuffer(GL_RENDERBUFFER, previousRenderbuffer);
  if (status != GL_FRAMEBUFFER_COMPLETE) {
    release();
    throw std::runtime_error("Framebuffer " + std::to_string(width_) + "x" +
                             std::to_string(height_) + " incomplete (status 0x" +
                             std::to_string(status) + ")");
  }
}

void Framebuffer::release() {
  if (fbo_) glDeleteFramebuffers(1, &fbo_);
  if (colour_) glDeleteTextures(1, &colour_);
  if (depth_) glDeleteRenderbuffers(1, &depth_);
  fbo_ = colour_ = depth_ = 0;
}

void Framebuffer::bind() const {
  glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
  glViewport(0, 0, width_, height_);
}

void Framebuffer::blitTo(unsigned drawFbo) const {
  glBindFramebuffer(GL_READ_FRAMEBUFFER, fbo_);
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, drawFbo);
  glBlitFramebuffer(0, 0, width_, height_, 0, 0, width_, height_, GL_COLOR_BUFFER_BIT, GL_NEAREST);
  glBindFramebuffer(GL_FRAMEBUFFER, drawFbo);
}

unsigned Framebuffer::boundDrawFramebuffer() {
  GLint fbo = 0;
  glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &fbo);
  return static_cast<unsigned>(fbo);
}

void Framebuffer::bindHandle(unsigned fbo) { glBindFramebuffer(GL_FRAMEBUFFER, fbo); }

Image Framebuffer::read() const {
  GLint previousRead = 0, previousAlignment = 0, previousPackBuffer = 0;
  glGetIntegerv(GL_READ_FRAMEBUFFER_BINDING, &previousRead);
  glGetIntegerv(GL_PACK_ALIGNMENT, &previousAlignment);
  glGetIntegerv(GL_PIXEL_PACK_BUFFER_BINDING, &previousPackBuffer);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, fbo_);
  glReadBuffer(GL_COLOR_ATTACHMENT0);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glBindBuffer(GL_PIXEL_PACK_BUFFER, 0);

  Image img(width_, height_);
  std::vector<std::uint8_t> rows(img.rgba.size());
  glReadPixels(0, 0, width_, height_, GL_RGBA, GL_UNSIGNED_BYTE, rows.data());
  // GL returns the bottom row first; Image and PNG want the top row first.
  const std::size_t stride = static_cast<std::size_t>(width_) * 4;
  for (int y = 0; y < height_; ++y)
    std::copy_n(rows.data() + static_cast<std::size_t>(height_ - 1 - y) * stride, stride,
                img.rgba.data() + static_cast<std::size_t>(y) * stride);

  glBindBuffer(GL_PIXEL_PACK_BUFFER, previousPackBuffer);
  glPixelStorei(GL_PACK_ALIGNMENT, previousAlignment);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, previousRead);
  return img;
}

}  // namespace lgp::render
