// GL 3.0-3.3 core framebuffer state that is not per framebuffer object: the separate read
// binding (boundFramebuffer in GlContext is the draw binding), glClampColor, the per draw
// buffer colour masks and blend enables of glColorMaski / glEnablei, conditional rendering and
// timer queries. One member of GlContext (context.h: `core30`); written by fbo.cpp,
// clear_buffer.cpp and queries_core.cpp, read by draw.cpp / pixels.cpp / get.cpp.
#pragma once

#include <GL/gl.h>
#include <GL/glext.h>

#include <array>
#include <cstdint>

namespace glint::gl {

struct GlContext;

inline constexpr int kMaxSamples = 4;  // GL 3.0 Table 6.47's minimum; storage is single-sampled

// Draw buffers with their own colour mask and blend state (glColorMaski, glEnablei(GL_BLEND),
// glBlendFunci, glBlendEquationi): as many as the pipeline's colour targets.
inline constexpr int kIndexedDrawBuffers = 4;

// One draw buffer's colour mask and blend state.
struct DrawBufferColorState {
  std::array<bool, 4> colorMask{true, true, true, true};
  bool blend = false;
  GLenum srcRgb = GL_ONE, dstRgb = GL_ZERO, srcAlpha = GL_ONE, dstAlpha = GL_ZERO;
  GLenum equationRgb = GL_FUNC_ADD, equationAlpha = GL_FUNC_ADD;
};

struct CoreFramebufferState {
  // Draw buffers 1.. (draw buffer 0 is ServerAttribs::colorBuffer). Each group of fields follows
  // buffer 0 until an indexed call sets it; the non-indexed call (glColorMask, glEnable(GL_BLEND),
  // glBlendFunc*, glBlendEquation*) makes the group follow again (GL 3.0 section 4.2.2).
  std::array<DrawBufferColorState, kIndexedDrawBuffers - 1> drawBuffers{};
  bool indexedColorMask = false, indexedBlendEnable = false, indexedBlendFunc = false, indexedBlendEquation = false;

  GLuint readFramebuffer = 0;  // GL_READ_FRAMEBUFFER_BINDING (0 = the OSMesa buffer)
  GLenum clampReadColor = GL_FIXED_ONLY;
  GLenum clampFragmentColor = GL_FIXED_ONLY;  // compatibility contexts only
  GLenum clampVertexColor = GL_TRUE;
  // Conditional rendering (GL 3.0 section 2.14): the query whose result decides and the mode;
  // 0 when not active.
  GLuint conditionalQuery = 0;
  GLenum conditionalMode = 0;
  // GL_TIME_ELAPSED query in progress (0 = none) and its start, steady_clock nanoseconds.
  GLuint activeTimerQuery = 0;
  uint64_t timerStart = 0;
  GLuint activeAnySamplesQuery = 0;  // GL_ANY_SAMPLES_PASSED
  uint64_t anySamplesStart = 0;
};

// The context was created with OSMESA_CORE_PROFILE (then ungenerated names are errors, the
// default framebuffer answers attachment queries, GL_EXTENSIONS is not a glGetString name).
bool coreProfile(const GlContext& c);

// Draw buffer i's colour mask and blend state as they apply now (color_indexed.cpp).
DrawBufferColorState drawBufferColorState(const GlContext& c, int i);
// glGet*i_v of GL_COLOR_WRITEMASK, GL_BLEND and the GL_BLEND_* pnames for draw buffer `index`:
// how many values (0: not one of these pnames; -1: index out of range, INVALID_VALUE).
// color_indexed.cpp; for glGetBooleani_v here and glGetIntegeri_v elsewhere.
int queryIndexedColorState(const GlContext& c, GLenum pname, GLuint index, double* values);

// glGet* values of the core framebuffer pnames (GL_READ_FRAMEBUFFER_BINDING, GL_MAX_SAMPLES,
// GL_CLAMP_READ_COLOR, ...); returns how many (0: not one of these). fbo.cpp.
int queryCoreFramebufferState(GlContext& c, GLenum pname, double* values);

// GL_INVALID_FRAMEBUFFER_OPERATION when the draw framebuffer is an incomplete framebuffer
// object (GL 3.0 section 4.4.4.4), else GL_NO_ERROR: the draw commands' first check. fbo.cpp.
GLenum drawFramebufferError(GlContext& c);

// glDeleteTextures / glDeleteRenderbuffers: attachments of object `name` (type GL_TEXTURE or
// GL_RENDERBUFFER) to the bound draw and read framebuffers become GL_NONE (GL 3.0 section
// 4.4.2.1; attachments to other framebuffers stay, as the spec says). fbo.cpp.
void detachFromBoundFramebuffers(GlContext& c, GLenum type, GLuint name);

// The read framebuffer's status (GL_FRAMEBUFFER_COMPLETE for the OSMesa buffer). fbo.cpp.
GLenum readFramebufferStatus(GlContext& c);

// Conditional rendering: false when the active conditional render's query counted no samples
// (the draw or clear is then discarded, GL 3.0 section 2.14). queries_core.cpp.
bool conditionalRenderPasses(GlContext& c);

// Nanoseconds of std::chrono::steady_clock: GL_TIMESTAMP's clock (glQueryCounter,
// glGetInteger64v(GL_TIMESTAMP)). queries_core.cpp.
uint64_t timestampNanoseconds();

}  // namespace glint::gl
