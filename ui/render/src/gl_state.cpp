#include "gl_state.hpp"

namespace lgp::render::detail {
namespace {

void setEnabled(GLenum cap, GLboolean on) {
  if (on)
    glEnable(cap);
  else
    glDisable(cap);
}

}  // namespace

GlStateGuard::GlStateGuard() {
  glGetIntegerv(GL_CURRENT_PROGRAM, &program_);
  glGetIntegerv(GL_VERTEX_ARRAY_BINDING, &vao_);
  glGetIntegerv(GL_ARRAY_BUFFER_BINDING, &arrayBuffer_);
  glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &drawFbo_);
  glGetIntegerv(GL_READ_FRAMEBUFFER_BINDING, &readFbo_);
  glGetIntegerv(GL_ACTIVE_TEXTURE, &activeTexture_);
  glActiveTexture(GL_TEXTURE1);
  glGetIntegerv(GL_TEXTURE_BINDING_2D, &texture1_);
  glActiveTexture(static_cast<GLenum>(activeTexture_));
  glGetIntegerv(GL_VIEWPORT, viewport_);
  glGetFloatv(GL_COLOR_CLEAR_VALUE, clearColour_);
  glGetFloatv(GL_DEPTH_CLEAR_VALUE, &clearDepth_);
  glGetBooleanv(GL_COLOR_WRITEMASK, colourMask_);
  glGetBooleanv(GL_DEPTH_WRITEMASK, &depthMask_);
  glGetIntegerv(GL_DEPTH_FUNC, &depthFunc_);
  glGetIntegerv(GL_CULL_FACE_MODE, &cullFaceMode_);
  glGetIntegerv(GL_FRONT_FACE, &frontFace_);
  glGetIntegerv(GL_POLYGON_MODE, polygonMode_);
  glGetIntegerv(GL_BLEND_SRC_RGB, &blendSrcRgb_);
  glGetIntegerv(GL_BLEND_DST_RGB, &blendDstRgb_);
  glGetIntegerv(GL_BLEND_SRC_ALPHA, &blendSrcAlpha_);
  glGetIntegerv(GL_BLEND_DST_ALPHA, &blendDstAlpha_);
  glGetIntegerv(GL_BLEND_EQUATION_RGB, &blendEqRgb_);
  glGetIntegerv(GL_BLEND_EQUATION_ALPHA, &blendEqAlpha_);
  glGetFloatv(GL_POLYGON_OFFSET_FACTOR, &polygonOffsetFactor_);
  glGetFloatv(GL_POLYGON_OFFSET_UNITS, &polygonOffsetUnits_);
  blend_ = glIsEnabled(GL_BLEND);
  depthTest_ = glIsEnabled(GL_DEPTH_TEST);
  cullFace_ = glIsEnabled(GL_CULL_FACE);
  scissorTest_ = glIsEnabled(GL_SCISSOR_TEST);
  stencilTest_ = glIsEnabled(GL_STENCIL_TEST);
  framebufferSrgb_ = glIsEnabled(GL_FRAMEBUFFER_SRGB);
  polygonOffsetFill_ = glIsEnabled(GL_POLYGON_OFFSET_FILL);
}

GlStateGuard::~GlStateGuard() {
  glUseProgram(static_cast<GLuint>(program_));
  glBindVertexArray(static_cast<GLuint>(vao_));
  glBindBuffer(GL_ARRAY_BUFFER, static_cast<GLuint>(arrayBuffer_));
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, static_cast<GLuint>(drawFbo_));
  glBindFramebuffer(GL_READ_FRAMEBUFFER, static_cast<GLuint>(readFbo_));
  glActiveTexture(GL_TEXTURE1);
  glBindTexture(GL_TEXTURE_2D, static_cast<GLuint>(texture1_));
  glActiveTexture(static_cast<GLenum>(activeTexture_));
  glViewport(viewport_[0], viewport_[1], viewport_[2], viewport_[3]);
  glClearColor(clearColour_[0], clearColour_[1], clearColour_[2], clearColour_[3]);
  glClearDepth(clearDepth_);
  glColorMask(colourMask_[0], colourMask_[1], colourMask_[2], colourMask_[3]);
  glDepthMask(depthMask_);
  glDepthFunc(static_cast<GLenum>(depthFunc_));
  glCullFace(static_cast<GLenum>(cullFaceMode_));
  glFrontFace(static_cast<GLenum>(frontFace_));
  // Core profile only accepts GL_FRONT_AND_BACK; both faces share the first value.
  glPolygonMode(GL_FRONT_AND_BACK, static_cast<GLenum>(polygonMode_[0]));
  glBlendFuncSeparate(static_cast<GLenum>(blendSrcRgb_), static_cast<GLenum>(blendDstRgb_),
                      static_cast<GLenum>(blendSrcAlpha_), static_cast<GLenum>(blendDstAlpha_));
  glBlendEquationSeparate(static_cast<GLenum>(blendEqRgb_), static_cast<GLenum>(blendEqAlpha_));
  glPolygonOffset(polygonOffsetFactor_, polygonOffsetUnits_);
  setEnabled(GL_BLEND, blend_);
  setEnabled(GL_DEPTH_TEST, depthTest_);
  setEnabled(GL_CULL_FACE, cullFace_);
  setEnabled(GL_SCISSOR_TEST, scissorTest_);
  setEnabled(GL_STENCIL_TEST, stencilTest_);
  setEnabled(GL_FRAMEBUFFER_SRGB, framebufferSrgb_);
  setEnabled(GL_POLYGON_OFFSET_FILL, polygonOffsetFill_);
}

}  // namespace lgp::render::detail
