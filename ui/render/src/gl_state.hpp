#pragma once
// Saves the GL state the renderer changes and puts it back on scope exit, so a caller (ImGui's
// OpenGL3 backend, the app) finds the context as it left it.

#include "gl.hpp"

namespace lgp::render::detail {

class GlStateGuard {
 public:
  GlStateGuard();
  ~GlStateGuard();
  GlStateGuard(const GlStateGuard&) = delete;
  GlStateGuard& operator=(const GlStateGuard&) = delete;

 private:
  GLint program_, vao_, arrayBuffer_, drawFbo_, readFbo_, activeTexture_, texture1_;
  GLint viewport_[4];
  GLfloat clearColour_[4];
  GLfloat clearDepth_;
  GLboolean colourMask_[4], depthMask_;
  GLint depthFunc_, cullFaceMode_, frontFace_, polygonMode_[2];
  GLint blendSrcRgb_, blendDstRgb_, blendSrcAlpha_, blendDstAlpha_, blendEqRgb_, blendEqAlpha_;
  GLfloat polygonOffsetFactor_, polygonOffsetUnits_;
  GLboolean blend_, depthTest_, cullFace_, scissorTest_, stencilTest_, framebufferSrgb_,
      polygonOffsetFill_;
};

}  // namespace lgp::render::detail
