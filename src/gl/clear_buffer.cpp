// glClearBufferiv / uiv / fv / fi (GL 3.0 section 4.2.3): clears one draw buffer of the draw
// framebuffer to a given colour, or its depth and / or stencil buffer to given values, with the
// scissor box and that buffer's colour mask (depth and stencil write masks) applied, as glClear
// would but without touching the clear-value state. Each colour clear goes to the device as a
// ClearRequest on a one-target Framebuffer kept alive until the flush. glint has no integer
// colour formats, so the iv / uiv forms convert their values to float for the (normalized or
// float) buffer, which the spec leaves undefined. Errors as Mesa's (clear.c): a buffer the form
// does not take is INVALID_ENUM, a draw buffer index out of range INVALID_VALUE, an incomplete
// draw framebuffer INVALID_FRAMEBUFFER_OPERATION. Consumes GlContext (context.h) and its Device.
#include <algorithm>

#include "gl/draw.h"

using namespace glint::gl;

namespace {

enum class ClearForm { kInt, kUint, kFloat, kDepthStencil };

void clearBuffer(GlContext& c, ClearForm form, GLenum buffer, GLint drawBuffer, const glint::Vec4& color, float depth,
                 GLint stencil) {
  if (!beginStateChange(c)) return;
  const bool colorBuffer = buffer == GL_COLOR && form != ClearForm::kDepthStencil;
  const bool depthBuffer = buffer == GL_DEPTH && form == ClearForm::kFloat;
  const bool stencilBuffer = buffer == GL_STENCIL && form == ClearForm::kInt;
  const bool depthStencil = buffer == GL_DEPTH_STENCIL && form == ClearForm::kDepthStencil;
  if (!colorBuffer && !depthBuffer && !stencilBuffer && !depthStencil) return setError(c, GL_INVALID_ENUM);
  if (colorBuffer ? drawBuffer < 0 || drawBuffer >= kMaxDrawBuffersArb : drawBuffer != 0) return setError(c, GL_INVALID_VALUE);
  glint::Framebuffer* fb = drawFramebuffer(c);
  if (c.boundFramebuffer != 0 && (!fb || !fb->isComplete())) return setError(c, GL_INVALID_FRAMEBUFFER_OPERATION);
  if (!fb || c.feedback.renderMode != GL_RENDER || !conditionalRenderPasses(c)) return;
  const ServerAttribs& s = c.s;
  glint::ClearRequest r;
  r.scissor = {s.scissor.enabled, s.scissor.x, s.scissor.y, s.scissor.width, s.scissor.height};
  if (colorBuffer) {
    const bool window = c.boundFramebuffer == 0;
    glint::Image* image = window ? (drawBuffer == 0 && s.colorBuffer.drawBuffer != GL_NONE ? fb->color(0) : nullptr)
                                 : fb->color(drawBuffer);
    if (!image) return;  // GL_NONE: nothing to clear
    r.color = true;
    r.colorValue = color;
    const DrawBufferColorState d = drawBufferColorState(c, drawBuffer);
    r.colorWriteMask = uint8_t((d.colorMask[0] ? 1 : 0) | (d.colorMask[1] ? 2 : 0) | (d.colorMask[2] ? 4 : 0) | (d.colorMask[3] ? 8 : 0));
    auto target = std::make_shared<glint::Framebuffer>();
    target->setColor(0, image);
    c.frame.keepAlive.push_back(target);  // the queued clear refers to it until the flush
    c.device->clear(*target, r);
    return;
  }
  r.depth = (depthBuffer || depthStencil) && s.depth.writeMask && fb->depth();
  r.depthValue = depth > 0.0f ? std::min(depth, 1.0f) : 0.0f;  // NaN clears to 0 (std::clamp would pass it on)
  r.stencil = (stencilBuffer || depthStencil) && fb->stencil();
  r.stencilValue = uint8_t(stencil & 0xff);
  r.stencilWriteMask = uint8_t(s.stencil.face[0].writeMask & 0xff);
  if (r.depth || r.stencil) c.device->clear(*fb, r);
}

}  // namespace

GLINT_GL_API void GLAPIENTRY glClearBufferiv(GLenum buffer, GLint drawbuffer, const GLint* value) {
  // Read the values now: stencil takes one, colour four (a display list keeps its copy).
  glint::Vec4 color{};
  GLint stencil = 0;
  if (value && buffer == GL_COLOR) color = {float(value[0]), float(value[1]), float(value[2]), float(value[3])};
  if (value && buffer == GL_STENCIL) stencil = value[0];
  listable([=](GlContext& c) { clearBuffer(c, ClearForm::kInt, buffer, drawbuffer, color, 0.0f, stencil); });
}
GLINT_GL_API void GLAPIENTRY glClearBufferuiv(GLenum buffer, GLint drawbuffer, const GLuint* value) {
  glint::Vec4 color{};
  if (value && buffer == GL_COLOR) color = {float(value[0]), float(value[1]), float(value[2]), float(value[3])};
  listable([=](GlContext& c) { clearBuffer(c, ClearForm::kUint, buffer, drawbuffer, color, 0.0f, 0); });
}
GLINT_GL_API void GLAPIENTRY glClearBufferfv(GLenum buffer, GLint drawbuffer, const GLfloat* value) {
  glint::Vec4 color{};
  float depth = 0.0f;
  if (value && buffer == GL_COLOR) color = {value[0], value[1], value[2], value[3]};
  if (value && buffer == GL_DEPTH) depth = value[0];
  listable([=](GlContext& c) { clearBuffer(c, ClearForm::kFloat, buffer, drawbuffer, color, depth, 0); });
}
GLINT_GL_API void GLAPIENTRY glClearBufferfi(GLenum buffer, GLint drawbuffer, GLfloat depth, GLint stencil) {
  listable([=](GlContext& c) { clearBuffer(c, ClearForm::kDepthStencil, buffer, drawbuffer, {}, depth, stencil); });
}
