// Per draw buffer colour state (GL 3.0 section 4.2.2 glColorMaski, glEnablei / glDisablei /
// glIsEnabledi of GL_BLEND, glGetBooleani_v; GL 4.0 glBlendFunci, glBlendFuncSeparatei,
// glBlendEquationi, glBlendEquationSeparatei and their ARB_draw_buffers_blend names) and
// glClampColor (GL 3.0 section 4.3.2 / 2.14.6 / 3.9.1). Draw buffer 0's state is
// ServerAttribs::colorBuffer; buffers 1.. live in GlContext::core30 and follow buffer 0 until an
// indexed call sets them (fbo_core.h). buildRenderState (draw.cpp) turns them into the
// pipeline's per-target blend states. Errors as Mesa's: an index beyond the draw buffers is
// INVALID_VALUE, a capability other than GL_BLEND INVALID_ENUM. Consumes GlContext (context.h).
#include "gl/draw.h"
#include "gl/state.h"

using namespace glint::gl;

static_assert(kIndexedDrawBuffers == kMaxDrawBuffersArb && kIndexedDrawBuffers == glint::kMaxColorAttachments);

namespace glint::gl {

DrawBufferColorState drawBufferColorState(const GlContext& c, int i) {
  const ColorBufferState& s = c.s.colorBuffer;
  DrawBufferColorState d{s.colorMask, s.blend, s.blendSrcRgb, s.blendDstRgb, s.blendSrcAlpha, s.blendDstAlpha,
                         s.blendEquationRgb, s.blendEquationAlpha};
  if (i == 0) return d;
  const CoreFramebufferState& k = c.core30;
  const DrawBufferColorState& o = k.drawBuffers[size_t(i - 1)];
  if (k.indexedColorMask) d.colorMask = o.colorMask;
  if (k.indexedBlendEnable) d.blend = o.blend;
  if (k.indexedBlendFunc) {
    d.srcRgb = o.srcRgb;
    d.dstRgb = o.dstRgb;
    d.srcAlpha = o.srcAlpha;
    d.dstAlpha = o.dstAlpha;
  }
  if (k.indexedBlendEquation) {
    d.equationRgb = o.equationRgb;
    d.equationAlpha = o.equationAlpha;
  }
  return d;
}

int queryIndexedColorState(const GlContext& c, GLenum pname, GLuint index, double* v) {
  switch (pname) {
    case GL_COLOR_WRITEMASK: case GL_BLEND: case GL_BLEND_SRC_RGB: case GL_BLEND_DST_RGB: case GL_BLEND_SRC_ALPHA:
    case GL_BLEND_DST_ALPHA: case GL_BLEND_EQUATION_RGB: case GL_BLEND_EQUATION_ALPHA:
      break;
    default: return 0;
  }
  if (index >= GLuint(kIndexedDrawBuffers)) return -1;
  const DrawBufferColorState d = drawBufferColorState(c, int(index));
  switch (pname) {
    case GL_COLOR_WRITEMASK:
      for (int i = 0; i < 4; ++i) v[i] = d.colorMask[size_t(i)] ? 1 : 0;
      return 4;
    case GL_BLEND: v[0] = d.blend ? 1 : 0; return 1;
    case GL_BLEND_SRC_RGB: v[0] = d.srcRgb; return 1;
    case GL_BLEND_DST_RGB: v[0] = d.dstRgb; return 1;
    case GL_BLEND_SRC_ALPHA: v[0] = d.srcAlpha; return 1;
    case GL_BLEND_DST_ALPHA: v[0] = d.dstAlpha; return 1;
    case GL_BLEND_EQUATION_RGB: v[0] = d.equationRgb; return 1;
    default: v[0] = d.equationAlpha; return 1;
  }
}

}  // namespace glint::gl

namespace {

// The first indexed call of a group gives every buffer its current (buffer 0) values.
void beginIndexed(GlContext& c, bool& indexed) {
  if (indexed) return;
  for (int i = 1; i < kIndexedDrawBuffers; ++i) {
    DrawBufferColorState& o = c.core30.drawBuffers[size_t(i - 1)];
    const DrawBufferColorState now = drawBufferColorState(c, i);
    if (&indexed == &c.core30.indexedColorMask) o.colorMask = now.colorMask;
    if (&indexed == &c.core30.indexedBlendEnable) o.blend = now.blend;
    if (&indexed == &c.core30.indexedBlendFunc) {
      o.srcRgb = now.srcRgb;
      o.dstRgb = now.dstRgb;
      o.srcAlpha = now.srcAlpha;
      o.dstAlpha = now.dstAlpha;
    }
    if (&indexed == &c.core30.indexedBlendEquation) {
      o.equationRgb = now.equationRgb;
      o.equationAlpha = now.equationAlpha;
    }
  }
  indexed = true;
}

// Runs `set` on draw buffer `buf`'s state in group `indexed`, after the common checks; buffer 0
// writes go to ServerAttribs::colorBuffer through `set0`.
template <class Set, class Set0>
void setIndexed(GlContext& c, GLuint buf, bool& indexed, Set set, Set0 set0) {
  beginIndexed(c, indexed);
  if (buf == 0) set0(c.s.colorBuffer);
  else set(c.core30.drawBuffers[buf - 1]);
}

void enableIndexed(GlContext& c, GLenum cap, GLuint index, bool on) {
  if (!beginStateChange(c)) return;
  if (cap != GL_BLEND) return setError(c, GL_INVALID_ENUM);
  if (index >= GLuint(kIndexedDrawBuffers)) return setError(c, GL_INVALID_VALUE);
  setIndexed(
      c, index, c.core30.indexedBlendEnable, [&](DrawBufferColorState& d) { d.blend = on; },
      [&](ColorBufferState& s) { s.blend = on; });
}

void blendFuncIndexed(GlContext& c, GLuint buf, GLenum srcRgb, GLenum dstRgb, GLenum srcAlpha, GLenum dstAlpha) {
  if (!beginStateChange(c)) return;
  if (buf >= GLuint(kIndexedDrawBuffers)) return setError(c, GL_INVALID_VALUE);
  if (!validBlendFactor(srcRgb, true) || !validBlendFactor(dstRgb, false) || !validBlendFactor(srcAlpha, true) ||
      !validBlendFactor(dstAlpha, false))
    return setError(c, GL_INVALID_ENUM);
  setIndexed(
      c, buf, c.core30.indexedBlendFunc,
      [&](DrawBufferColorState& d) {
        d.srcRgb = srcRgb;
        d.dstRgb = dstRgb;
        d.srcAlpha = srcAlpha;
        d.dstAlpha = dstAlpha;
      },
      [&](ColorBufferState& s) {
        s.blendSrcRgb = srcRgb;
        s.blendDstRgb = dstRgb;
        s.blendSrcAlpha = srcAlpha;
        s.blendDstAlpha = dstAlpha;
      });
}

void blendEquationIndexed(GlContext& c, GLuint buf, GLenum rgb, GLenum alpha) {
  if (!beginStateChange(c)) return;
  if (buf >= GLuint(kIndexedDrawBuffers)) return setError(c, GL_INVALID_VALUE);
  if (!validBlendEquation(rgb) || !validBlendEquation(alpha)) return setError(c, GL_INVALID_ENUM);
  setIndexed(
      c, buf, c.core30.indexedBlendEquation,
      [&](DrawBufferColorState& d) {
        d.equationRgb = rgb;
        d.equationAlpha = alpha;
      },
      [&](ColorBufferState& s) {
        s.blendEquationRgb = rgb;
        s.blendEquationAlpha = alpha;
      });
}

}  // namespace

GLINT_GL_API void GLAPIENTRY glColorMaski(GLuint buf, GLboolean r, GLboolean g, GLboolean b, GLboolean a) {
  listable([=](GlContext& c) {
    if (!beginStateChange(c)) return;
    if (buf >= GLuint(kIndexedDrawBuffers)) return setError(c, GL_INVALID_VALUE);
    const std::array<bool, 4> mask{r != 0, g != 0, b != 0, a != 0};
    setIndexed(
        c, buf, c.core30.indexedColorMask, [&](DrawBufferColorState& d) { d.colorMask = mask; },
        [&](ColorBufferState& s) { s.colorMask = mask; });
  });
}
GLINT_GL_ALIAS(glColorMaskIndexedEXT, glColorMaski);

GLINT_GL_API void GLAPIENTRY glEnablei(GLenum cap, GLuint index) {
  listable([=](GlContext& c) { enableIndexed(c, cap, index, true); });
}
GLINT_GL_ALIAS(glEnableIndexedEXT, glEnablei);
GLINT_GL_API void GLAPIENTRY glDisablei(GLenum cap, GLuint index) {
  listable([=](GlContext& c) { enableIndexed(c, cap, index, false); });
}
GLINT_GL_ALIAS(glDisableIndexedEXT, glDisablei);
GLINT_GL_API GLboolean GLAPIENTRY glIsEnabledi(GLenum cap, GLuint index) {
  return immediateReturn<GLboolean>(GL_FALSE, [&](GlContext& c) -> GLboolean {
    if (c.insideBeginEnd) return setError(c, GL_INVALID_OPERATION), GL_FALSE;
    if (cap != GL_BLEND) return setError(c, GL_INVALID_ENUM), GL_FALSE;
    if (index >= GLuint(kIndexedDrawBuffers)) return setError(c, GL_INVALID_VALUE), GL_FALSE;
    return drawBufferColorState(c, int(index)).blend ? GL_TRUE : GL_FALSE;
  });
}
GLINT_GL_ALIAS(glIsEnabledIndexedEXT, glIsEnabledi);

GLINT_GL_API void GLAPIENTRY glGetBooleani_v(GLenum target, GLuint index, GLboolean* data) {
  immediate([&](GlContext& c) {
    if (c.insideBeginEnd) return setError(c, GL_INVALID_OPERATION);
    double v[4];
    const int n = queryIndexedColorState(c, target, index, v);
    if (n == 0) return setError(c, GL_INVALID_ENUM);
    if (n < 0) return setError(c, GL_INVALID_VALUE);
    for (int i = 0; i < n; ++i) data[i] = v[i] != 0 ? GL_TRUE : GL_FALSE;
  });
}
GLINT_GL_ALIAS(glGetBooleanIndexedvEXT, glGetBooleani_v);

GLINT_GL_API void GLAPIENTRY glBlendFunci(GLuint buf, GLenum src, GLenum dst) {
  listable([=](GlContext& c) { blendFuncIndexed(c, buf, src, dst, src, dst); });
}
GLINT_GL_ALIAS(glBlendFunciARB, glBlendFunci);
GLINT_GL_API void GLAPIENTRY glBlendFuncSeparatei(GLuint buf, GLenum srcRgb, GLenum dstRgb, GLenum srcAlpha, GLenum dstAlpha) {
  listable([=](GlContext& c) { blendFuncIndexed(c, buf, srcRgb, dstRgb, srcAlpha, dstAlpha); });
}
GLINT_GL_ALIAS(glBlendFuncSeparateiARB, glBlendFuncSeparatei);
GLINT_GL_API void GLAPIENTRY glBlendEquationi(GLuint buf, GLenum mode) {
  listable([=](GlContext& c) { blendEquationIndexed(c, buf, mode, mode); });
}
GLINT_GL_ALIAS(glBlendEquationiARB, glBlendEquationi);
GLINT_GL_API void GLAPIENTRY glBlendEquationSeparatei(GLuint buf, GLenum rgb, GLenum alpha) {
  listable([=](GlContext& c) { blendEquationIndexed(c, buf, rgb, alpha); });
}
GLINT_GL_ALIAS(glBlendEquationSeparateiARB, glBlendEquationSeparatei);

// GL 3.0: CLAMP_READ_COLOR decides whether glReadPixels clamps colours (FIXED_ONLY: only those
// of fixed-point buffers, which are in [0, 1] already); the vertex and fragment colour clamps
// exist only in a compatibility context (GL 3.2 core removed them).
GLINT_GL_API void GLAPIENTRY glClampColor(GLenum target, GLenum clamp) {
  immediate([=](GlContext& c) {
    if (!beginStateChange(c)) return;
    GLenum* slot = target == GL_CLAMP_READ_COLOR ? &c.core30.clampReadColor
                   : coreProfile(c)              ? nullptr
                   : target == GL_CLAMP_VERTEX_COLOR   ? &c.core30.clampVertexColor
                   : target == GL_CLAMP_FRAGMENT_COLOR ? &c.core30.clampFragmentColor
                                                       : nullptr;
    if (!slot) return setError(c, GL_INVALID_ENUM);
    if (clamp != GL_TRUE && clamp != GL_FALSE && clamp != GL_FIXED_ONLY) return setError(c, GL_INVALID_ENUM);
    *slot = clamp;
  });
}
GLINT_GL_ALIAS(glClampColorARB, glClampColor);
