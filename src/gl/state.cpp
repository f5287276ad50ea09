// Server state commands of GL 1.5 chapters 2-4 that only store values: glEnable/glDisable/
// glIsEnabled (one table of capabilities, also used by glPushAttrib(GL_ENABLE_BIT)), per-fragment
// operations, rasterization state, lights and materials (stored in eye space, section 2.14.1),
// fog, clip planes, viewport, hints, glClear. Each validates per the spec and changes nothing on
// error. The state is consumed at draw time by draw.cpp.
#include <algorithm>
#include <cmath>
#include <cstring>

#include "gl/draw.h"
#include "gl/pixel_buffers.h"
#include "gl/shader_state.h"
#include "gl/state.h"
#include "gl/transform_feedback.h"

namespace glint::gl {

bool* capabilityFlag(GlContext& c, GLenum cap) {
  ServerAttribs& s = c.s;
  TextureUnitState& unit = s.texture.unit[s.texture.activeUnit];
  switch (cap) {
    case GL_ALPHA_TEST: return &s.colorBuffer.alphaTest;
    case GL_BLEND: return &s.colorBuffer.blend;
    case GL_COLOR_LOGIC_OP: return &s.colorBuffer.colorLogicOp;
    case GL_INDEX_LOGIC_OP: return &s.colorBuffer.indexLogicOp;
    case GL_DITHER: return &s.colorBuffer.dither;
    case GL_COLOR_MATERIAL: return &s.lighting.colorMaterial;
    case GL_LIGHTING: return &s.lighting.lighting;
    case GL_COLOR_SUM: return &s.fog.colorSum;
    case GL_FOG: return &s.fog.enabled;
    case GL_CULL_FACE: return &s.polygon.cullFace;
    case GL_POLYGON_SMOOTH: return &s.polygon.smooth;
    case GL_POLYGON_STIPPLE: return &s.polygon.stipple;
    case GL_POLYGON_OFFSET_FILL: return &s.polygon.offsetFill;
    case GL_POLYGON_OFFSET_LINE: return &s.polygon.offsetLine;
    case GL_POLYGON_OFFSET_POINT: return &s.polygon.offsetPoint;
    case GL_DEPTH_TEST: return &s.depth.test;
    case GL_STENCIL_TEST: return &s.stencil.test;
    case GL_STENCIL_TEST_TWO_SIDE_EXT: return &s.stencil.twoSide;
    case GL_SCISSOR_TEST: return &s.scissor.enabled;
    case GL_LINE_SMOOTH: return &s.line.smooth;
    case GL_LINE_STIPPLE: return &s.line.stipple;
    case GL_POINT_SMOOTH: return &s.point.smooth;
    case GL_POINT_SPRITE_ARB: return &s.point.sprite;
    case GL_NORMALIZE: return &s.transform.normalize;
    case GL_RESCALE_NORMAL: return &s.transform.rescaleNormal;
    case GL_MULTISAMPLE: return &s.multisample.multisample;
    case GL_SAMPLE_ALPHA_TO_COVERAGE: return &s.multisample.sampleAlphaToCoverage;
    case GL_SAMPLE_ALPHA_TO_ONE: return &s.multisample.sampleAlphaToOne;
    case GL_SAMPLE_COVERAGE: return &s.multisample.sampleCoverage;
    case GL_TEXTURE_1D: return &unit.enabled[kTex1D];
    case GL_TEXTURE_2D: return &unit.enabled[kTex2D];
    case GL_TEXTURE_3D: return &unit.enabled[kTex3D];
    case GL_TEXTURE_CUBE_MAP: return &unit.enabled[kTexCube];
    case GL_TEXTURE_RECTANGLE: return &unit.enabled[kTexRect];  // ARB_texture_rectangle (compatibility)
    case GL_TEXTURE_GEN_S: return &unit.gen[0].enabled;
    case GL_TEXTURE_GEN_T: return &unit.gen[1].enabled;
    case GL_TEXTURE_GEN_R: return &unit.gen[2].enabled;
    case GL_TEXTURE_GEN_Q: return &unit.gen[3].enabled;
    default: break;
  }
  if (cap >= GL_CLIP_PLANE0 && cap < GL_CLIP_PLANE0 + kMaxClipPlanes) return &s.transform.clipPlaneEnabled[cap - GL_CLIP_PLANE0];
  if (cap >= GL_LIGHT0 && cap < GL_LIGHT0 + kMaxLights) return &s.lighting.lights[cap - GL_LIGHT0].enabled;
  if (cap == GL_TEXTURE_CUBE_MAP_SEAMLESS) return &c.textureCore.cubeMapSeamless;  // GL 3.2 (texture_core.h)
  if (cap == GL_DEBUG_OUTPUT) return &c.debugOutput;  // GL 4.3 (debug_messages.h)
  if (cap == GL_DEBUG_OUTPUT_SYNCHRONOUS) return &c.debugOutputSynchronous;
  return shaderCapabilityFlag(c, cap);  // GL 2.0 program enables (shader_draw.cpp)
}

ClientArray* clientArray(GlContext& c, GLenum array) {
  VertexArrayState& a = c.client.arrays;
  switch (array) {
    case GL_VERTEX_ARRAY: return &a.vertex;
    case GL_NORMAL_ARRAY: return &a.normal;
    case GL_COLOR_ARRAY: return &a.color;
    case GL_SECONDARY_COLOR_ARRAY: return &a.secondaryColor;
    case GL_FOG_COORDINATE_ARRAY: return &a.fogCoord;
    case GL_INDEX_ARRAY: return &a.index;
    case GL_EDGE_FLAG_ARRAY: return &a.edgeFlag;
    case GL_TEXTURE_COORD_ARRAY: return &a.texCoord[a.clientActiveTexture];
    default: return nullptr;
  }
}

const std::vector<GLenum>& allCapabilities() {
  static const std::vector<GLenum> caps = [] {
    std::vector<GLenum> v = {
        GL_ALPHA_TEST, GL_BLEND, GL_COLOR_LOGIC_OP, GL_INDEX_LOGIC_OP, GL_DITHER, GL_COLOR_MATERIAL, GL_LIGHTING,
        GL_COLOR_SUM, GL_FOG, GL_CULL_FACE, GL_POLYGON_SMOOTH, GL_POLYGON_STIPPLE, GL_POLYGON_OFFSET_FILL,
        GL_POLYGON_OFFSET_LINE, GL_POLYGON_OFFSET_POINT, GL_DEPTH_TEST, GL_STENCIL_TEST, GL_STENCIL_TEST_TWO_SIDE_EXT,
        GL_SCISSOR_TEST, GL_LINE_SMOOTH, GL_LINE_STIPPLE, GL_POINT_SMOOTH, GL_POINT_SPRITE_ARB, GL_NORMALIZE,
        GL_RESCALE_NORMAL, GL_MULTISAMPLE, GL_SAMPLE_ALPHA_TO_COVERAGE, GL_SAMPLE_ALPHA_TO_ONE, GL_SAMPLE_COVERAGE};
    for (int i = 0; i < kMaxClipPlanes; ++i) v.push_back(GL_CLIP_PLANE0 + i);
    for (int i = 0; i < kMaxLights; ++i) v.push_back(GL_LIGHT0 + i);
    return v;
  }();
  return caps;
}

namespace {

bool validCompareFunc(GLenum f) { return f >= GL_NEVER && f <= GL_ALWAYS; }
bool validStencilOp(GLenum op) {
  switch (op) {
    case GL_KEEP: case GL_ZERO: case GL_REPLACE: case GL_INCR: case GL_DECR: case GL_INVERT: case GL_INCR_WRAP:
    case GL_DECR_WRAP: return true;
    default: return false;
  }
}
bool validFace(GLenum f) { return f == GL_FRONT || f == GL_BACK || f == GL_FRONT_AND_BACK; }
float clamp01(float v) { return std::clamp(v, 0.0f, 1.0f); }

void setCapability(GlContext& c, GLenum cap, bool on) {
  if (!beginStateChange(c)) return;
  if (setEvalEnable(c.eval, cap, on)) return;
  bool* flag = capabilityFlag(c, cap);
  if (!flag) return setError(c, GL_INVALID_ENUM);
  *flag = on;
  if (cap == GL_BLEND) c.core30.indexedBlendEnable = false;  // every draw buffer (color_indexed.cpp)
  // Section 2.14.3: from the moment COLOR_MATERIAL is enabled the selected material properties
  // track the current colour, so they take it now, not at the next glColor.
  if (cap == GL_COLOR_MATERIAL && on) setCurrentColor(c, c.s.current.color);
}

void setClientState(GlContext& c, GLenum array, bool on) {
  ClientArray* a = clientArray(c, array);
  if (!a) return setError(c, GL_INVALID_ENUM);
  a->enabled = on;
}

// Stencil state for the faces the command affects: GL2-style `face`, or the EXT_stencil_two_side
// active face when face == 0.
template <class F>
void forStencilFaces(GlContext& c, GLenum face, F&& f) {
  StencilBufferState& st = c.s.stencil;
  if (face == 0) {
    // glStencil* set both faces (GL 2), or EXT_stencil_two_side's back face when it is active.
    if (st.activeFace == GL_BACK) {
      f(st.extBack);
      return;
    }
    face = GL_FRONT_AND_BACK;
  }
  if (face != GL_BACK) f(st.face[0]);
  if (face != GL_FRONT) f(st.face[1]);
}

}  // namespace

bool validBlendFactor(GLenum f, bool isSource) {
  switch (f) {
    case GL_ZERO: case GL_ONE: case GL_SRC_ALPHA: case GL_ONE_MINUS_SRC_ALPHA: case GL_DST_ALPHA:
    case GL_ONE_MINUS_DST_ALPHA: case GL_CONSTANT_COLOR: case GL_ONE_MINUS_CONSTANT_COLOR: case GL_CONSTANT_ALPHA:
    case GL_ONE_MINUS_CONSTANT_ALPHA: case GL_SRC_COLOR: case GL_ONE_MINUS_SRC_COLOR: case GL_DST_COLOR:
    case GL_ONE_MINUS_DST_COLOR:
      return true;  // GL 1.4 allows SRC_COLOR as source and DST_COLOR as destination factors
    // Also as a destination factor: GL 1.5 allows it for sources only, but Mesa's contexts (and
    // GL 4.x) accept it for both, and programs written against Mesa rely on that.
    case GL_SRC_ALPHA_SATURATE: (void)isSource; return true;
    default: return false;
  }
}
bool validBlendEquation(GLenum e) {
  return e == GL_FUNC_ADD || e == GL_FUNC_SUBTRACT || e == GL_FUNC_REVERSE_SUBTRACT || e == GL_MIN || e == GL_MAX;
}
}  // namespace glint::gl

using namespace glint::gl;
using glint::Vec4;

// ---------------------------------------------------------------------------------------------
// Enables

GLINT_GL_API void GLAPIENTRY glEnable(GLenum cap) {
  listable([=](GlContext& c) { setCapability(c, cap, true); });
}
GLINT_GL_API void GLAPIENTRY glDisable(GLenum cap) {
  listable([=](GlContext& c) { setCapability(c, cap, false); });
}
GLINT_GL_API GLboolean GLAPIENTRY glIsEnabled(GLenum cap) {
  return immediateReturn<GLboolean>(GL_FALSE, [&](GlContext& c) -> GLboolean {
    if (c.insideBeginEnd) {
      setError(c, GL_INVALID_OPERATION);
      return GL_FALSE;
    }
    int e = evalIsEnabled(c.eval, cap);
    if (e >= 0) return e ? GL_TRUE : GL_FALSE;
    if (bool* flag = capabilityFlag(c, cap)) return *flag ? GL_TRUE : GL_FALSE;
    if (ClientArray* a = clientArray(c, cap)) return a->enabled ? GL_TRUE : GL_FALSE;
    setError(c, GL_INVALID_ENUM);
    return GL_FALSE;
  });
}
GLINT_GL_API void GLAPIENTRY glEnableClientState(GLenum array) {
  immediate([=](GlContext& c) {
    if (!beginStateChange(c)) return;
    setClientState(c, array, true);
  });
}
GLINT_GL_API void GLAPIENTRY glDisableClientState(GLenum array) {
  immediate([=](GlContext& c) {
    if (!beginStateChange(c)) return;
    setClientState(c, array, false);
  });
}

// ---------------------------------------------------------------------------------------------
// Per-fragment operations (chapter 4)

GLINT_GL_API void GLAPIENTRY glAlphaFunc(GLenum func, GLclampf ref) {
  listable([=](GlContext& c) {
    if (!beginStateChange(c)) return;
    if (!validCompareFunc(func)) return setError(c, GL_INVALID_ENUM);
    c.s.colorBuffer.alphaFunc = func;
    c.s.colorBuffer.alphaRef = clamp01(ref);
  });
}

GLINT_GL_API void GLAPIENTRY glBlendFuncSeparate(GLenum srcRgb, GLenum dstRgb, GLenum srcAlpha, GLenum dstAlpha) {
  listable([=](GlContext& c) {
    if (!beginStateChange(c)) return;
    if (!validBlendFactor(srcRgb, true) || !validBlendFactor(dstRgb, false) || !validBlendFactor(srcAlpha, true) ||
        !validBlendFactor(dstAlpha, false))
      return setError(c, GL_INVALID_ENUM);
    c.s.colorBuffer.blendSrcRgb = srcRgb;
    c.s.colorBuffer.blendDstRgb = dstRgb;
    c.s.colorBuffer.blendSrcAlpha = srcAlpha;
    c.s.colorBuffer.blendDstAlpha = dstAlpha;
    c.core30.indexedBlendFunc = false;
  });
}
GLINT_GL_ALIAS(glBlendFuncSeparateEXT, glBlendFuncSeparate);
GLINT_GL_API void GLAPIENTRY glBlendFunc(GLenum src, GLenum dst) { glBlendFuncSeparate(src, dst, src, dst); }

GLINT_GL_API void GLAPIENTRY glBlendEquation(GLenum mode) {
  listable([=](GlContext& c) {
    if (!beginStateChange(c)) return;
    if (!validBlendEquation(mode)) return setError(c, GL_INVALID_ENUM);
    c.s.colorBuffer.blendEquationRgb = c.s.colorBuffer.blendEquationAlpha = mode;
    c.core30.indexedBlendEquation = false;
  });
}
GLINT_GL_ALIAS(glBlendEquationEXT, glBlendEquation);
GLINT_GL_API void GLAPIENTRY glBlendEquationSeparate(GLenum rgb, GLenum alpha) {
  listable([=](GlContext& c) {
    if (!beginStateChange(c)) return;
    if (!validBlendEquation(rgb) || !validBlendEquation(alpha)) return setError(c, GL_INVALID_ENUM);
    c.s.colorBuffer.blendEquationRgb = rgb;
    c.s.colorBuffer.blendEquationAlpha = alpha;
    c.core30.indexedBlendEquation = false;
  });
}
GLINT_GL_ALIAS(glBlendEquationSeparateATI, glBlendEquationSeparate);
GLINT_GL_API void GLAPIENTRY glBlendColor(GLclampf r, GLclampf g, GLclampf b, GLclampf a) {
  listable([=](GlContext& c) {
    if (!beginStateChange(c)) return;
    c.s.colorBuffer.blendColor = {clamp01(r), clamp01(g), clamp01(b), clamp01(a)};
  });
}
GLINT_GL_ALIAS(glBlendColorEXT, glBlendColor);

GLINT_GL_API void GLAPIENTRY glLogicOp(GLenum op) {
  listable([=](GlContext& c) {
    if (!beginStateChange(c)) return;
    if (op < GL_CLEAR || op > GL_SET) return setError(c, GL_INVALID_ENUM);
    c.s.colorBuffer.logicOp = op;
  });
}
GLINT_GL_API void GLAPIENTRY glColorMask(GLboolean r, GLboolean g, GLboolean b, GLboolean a) {
  listable([=](GlContext& c) {
    if (!beginStateChange(c)) return;
    c.s.colorBuffer.colorMask = {r != 0, g != 0, b != 0, a != 0};
    c.core30.indexedColorMask = false;
  });
}
GLINT_GL_API void GLAPIENTRY glIndexMask(GLuint mask) {
  listable([=](GlContext& c) {
    if (!beginStateChange(c)) return;
    c.s.colorBuffer.indexMask = mask;
  });
}
GLINT_GL_API void GLAPIENTRY glDepthFunc(GLenum func) {
  listable([=](GlContext& c) {
    if (!beginStateChange(c)) return;
    if (!validCompareFunc(func)) return setError(c, GL_INVALID_ENUM);
    c.s.depth.func = func;
  });
}
GLINT_GL_API void GLAPIENTRY glDepthMask(GLboolean flag) {
  listable([=](GlContext& c) {
    if (!beginStateChange(c)) return;
    c.s.depth.writeMask = flag != GL_FALSE;
  });
}
GLINT_GL_API void GLAPIENTRY glDepthRange(GLclampd zNear, GLclampd zFar) {
  listable([=](GlContext& c) {
    if (!beginStateChange(c)) return;
    c.s.viewport.nearDepth = std::clamp(zNear, 0.0, 1.0);
    c.s.viewport.farDepth = std::clamp(zFar, 0.0, 1.0);
  });
}

GLINT_GL_API void GLAPIENTRY glStencilFuncSeparate(GLenum face, GLenum func, GLint ref, GLuint mask) {
  listable([=](GlContext& c) {
    if (!beginStateChange(c)) return;
    if ((face != 0 && !validFace(face)) || !validCompareFunc(func)) return setError(c, GL_INVALID_ENUM);
    // The reference is clamped to [0, 2^s - 1] when specified, as Mesa stores (and reports) it.
    const int stencilMax = c.osmesa.stencilBits > 0 || c.boundFramebuffer != 0 ? 255 : 0;
    forStencilFaces(c, face, [&](StencilFaceState& f) {
      f.func = func;
      f.ref = std::clamp(ref, 0, stencilMax);
      f.valueMask = mask;
    });
  });
}
GLINT_GL_API void GLAPIENTRY glStencilFunc(GLenum func, GLint ref, GLuint mask) { glStencilFuncSeparate(0, func, ref, mask); }
GLINT_GL_API void GLAPIENTRY glStencilOpSeparate(GLenum face, GLenum fail, GLenum zfail, GLenum zpass) {
  listable([=](GlContext& c) {
    if (!beginStateChange(c)) return;
    if ((face != 0 && !validFace(face)) || !validStencilOp(fail) || !validStencilOp(zfail) || !validStencilOp(zpass))
      return setError(c, GL_INVALID_ENUM);
    forStencilFaces(c, face, [&](StencilFaceState& f) {
      f.fail = fail;
      f.depthFail = zfail;
      f.depthPass = zpass;
    });
  });
}
GLINT_GL_API void GLAPIENTRY glStencilOp(GLenum fail, GLenum zfail, GLenum zpass) { glStencilOpSeparate(0, fail, zfail, zpass); }
GLINT_GL_API void GLAPIENTRY glStencilMaskSeparate(GLenum face, GLuint mask) {
  listable([=](GlContext& c) {
    if (!beginStateChange(c)) return;
    if (face != 0 && !validFace(face)) return setError(c, GL_INVALID_ENUM);
    forStencilFaces(c, face, [&](StencilFaceState& f) { f.writeMask = mask; });
  });
}
GLINT_GL_API void GLAPIENTRY glStencilMask(GLuint mask) { glStencilMaskSeparate(0, mask); }
GLINT_GL_API void GLAPIENTRY glActiveStencilFaceEXT(GLenum face) {
  listable([=](GlContext& c) {
    if (!beginStateChange(c)) return;
    if (face != GL_FRONT && face != GL_BACK) return setError(c, GL_INVALID_ENUM);
    c.s.stencil.activeFace = face;
  });
}

GLINT_GL_API void GLAPIENTRY glScissor(GLint x, GLint y, GLsizei width, GLsizei height) {
  listable([=](GlContext& c) {
    if (!beginStateChange(c)) return;
    if (width < 0 || height < 0) return setError(c, GL_INVALID_VALUE);
    c.s.scissor.x = x;
    c.s.scissor.y = y;
    c.s.scissor.width = width;
    c.s.scissor.height = height;
  });
}
GLINT_GL_API void GLAPIENTRY glViewport(GLint x, GLint y, GLsizei width, GLsizei height) {
  listable([=](GlContext& c) {
    if (!beginStateChange(c)) return;
    if (width < 0 || height < 0) return setError(c, GL_INVALID_VALUE);
    c.s.viewport.x = x;
    c.s.viewport.y = y;
    c.s.viewport.width = std::min<int>(width, kMaxViewportSize);
    c.s.viewport.height = std::min<int>(height, kMaxViewportSize);
  });
}

GLINT_GL_API void GLAPIENTRY glClearColor(GLclampf r, GLclampf g, GLclampf b, GLclampf a) {
  listable([=](GlContext& c) {
    if (!beginStateChange(c)) return;
    c.s.colorBuffer.clearColor = {clamp01(r), clamp01(g), clamp01(b), clamp01(a)};
  });
}
GLINT_GL_API void GLAPIENTRY glClearIndex(GLfloat index) {
  listable([=](GlContext& c) {
    if (!beginStateChange(c)) return;
    c.s.colorBuffer.clearIndex = index;
  });
}
GLINT_GL_API void GLAPIENTRY glClearDepth(GLclampd depth) {
  listable([=](GlContext& c) {
    if (!beginStateChange(c)) return;
    c.s.depth.clear = depth > 0.0 ? std::min(depth, 1.0) : 0.0;  // NaN: 0 (std::clamp would keep it)
  });
}
GLINT_GL_API void GLAPIENTRY glClearStencil(GLint s) {
  listable([=](GlContext& c) {
    if (!beginStateChange(c)) return;
    c.s.stencil.clear = s;
  });
}
GLINT_GL_API void GLAPIENTRY glClearAccum(GLfloat r, GLfloat g, GLfloat b, GLfloat a) {
  listable([=](GlContext& c) {
    if (!beginStateChange(c)) return;
    c.pixels.accum.clearValue = {std::clamp(r, -1.0f, 1.0f), std::clamp(g, -1.0f, 1.0f), std::clamp(b, -1.0f, 1.0f),
                                 std::clamp(a, -1.0f, 1.0f)};
  });
}

GLINT_GL_API void GLAPIENTRY glClear(GLbitfield mask) {
  listable([=](GlContext& c) {
    if (!beginStateChange(c)) return;
    if (mask & ~GLbitfield(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT | GL_ACCUM_BUFFER_BIT))
      return setError(c, GL_INVALID_VALUE);
    glint::Framebuffer* fb = drawFramebuffer(c);
    if (c.boundFramebuffer != 0 && (!fb || !fb->isComplete())) return setError(c, GL_INVALID_FRAMEBUFFER_OPERATION_EXT);
    if (!fb || c.feedback.renderMode != GL_RENDER || !conditionalRenderPasses(c)) return;
    if (rasterizerDiscard(c)) return;  // GL 3.0 section 4.2.3 (and Mesa): glClear is ignored
    const ServerAttribs& s = c.s;
    glint::ClearRequest r;
    r.color = (mask & GL_COLOR_BUFFER_BIT) && s.colorBuffer.drawBuffer != GL_NONE;
    r.colorValue = s.colorBuffer.clearColor;
    r.colorWriteMask = uint8_t((s.colorBuffer.colorMask[0] ? 1 : 0) | (s.colorBuffer.colorMask[1] ? 2 : 0) |
                               (s.colorBuffer.colorMask[2] ? 4 : 0) | (s.colorBuffer.colorMask[3] ? 8 : 0));
    r.depth = (mask & GL_DEPTH_BUFFER_BIT) && s.depth.writeMask && fb->depth();
    r.depthValue = float(s.depth.clear);
    r.stencil = (mask & GL_STENCIL_BUFFER_BIT) && fb->stencil();
    r.stencilValue = uint8_t(s.stencil.clear & 0xff);
    r.stencilWriteMask = uint8_t(s.stencil.face[0].writeMask & 0xff);
    r.scissor = {s.scissor.enabled, s.scissor.x, s.scissor.y, s.scissor.width, s.scissor.height};
    if (r.color || r.depth || r.stencil) c.device->clear(*fb, r);
    if ((mask & GL_ACCUM_BUFFER_BIT) && c.osmesa.accumBits > 0 && c.boundFramebuffer == 0) {
      clearAccumBuffer(c, *fb);  // accum.cpp: honours the scissor box
    }
  });
}

// ---------------------------------------------------------------------------------------------
// Rasterization (chapter 3)

GLINT_GL_API void GLAPIENTRY glPolygonMode(GLenum face, GLenum mode) {
  listable([=](GlContext& c) {
    if (!beginStateChange(c)) return;
    if (!validFace(face) || (mode != GL_POINT && mode != GL_LINE && mode != GL_FILL)) return setError(c, GL_INVALID_ENUM);
    if (face != GL_BACK) c.s.polygon.frontMode = mode;
    if (face != GL_FRONT) c.s.polygon.backMode = mode;
  });
}
GLINT_GL_API void GLAPIENTRY glPolygonOffset(GLfloat factor, GLfloat units) {
  listable([=](GlContext& c) {
    if (!beginStateChange(c)) return;
    c.s.polygon.offsetFactor = factor;
    c.s.polygon.offsetUnits = units;
  });
}
GLINT_GL_API void GLAPIENTRY glCullFace(GLenum mode) {
  listable([=](GlContext& c) {
    if (!beginStateChange(c)) return;
    if (!validFace(mode)) return setError(c, GL_INVALID_ENUM);
    c.s.polygon.cullFaceMode = mode;
  });
}
GLINT_GL_API void GLAPIENTRY glFrontFace(GLenum mode) {
  listable([=](GlContext& c) {
    if (!beginStateChange(c)) return;
    if (mode != GL_CW && mode != GL_CCW) return setError(c, GL_INVALID_ENUM);
    c.s.polygon.frontFace = mode;
  });
}
GLINT_GL_API void GLAPIENTRY glLineWidth(GLfloat width) {
  listable([=](GlContext& c) {
    if (!beginStateChange(c)) return;
    if (!(width > 0.0f)) return setError(c, GL_INVALID_VALUE);
    c.s.line.width = width;
  });
}
GLINT_GL_API void GLAPIENTRY glLineStipple(GLint factor, GLushort pattern) {
  listable([=](GlContext& c) {
    if (!beginStateChange(c)) return;
    c.s.line.stippleFactor = std::clamp(factor, 1, 256);
    c.s.line.stipplePattern = pattern;
  });
}
GLINT_GL_API void GLAPIENTRY glPointSize(GLfloat size) {
  listable([=](GlContext& c) {
    if (!beginStateChange(c)) return;
    if (!(size > 0.0f)) return setError(c, GL_INVALID_VALUE);
    c.s.point.size = size;
  });
}

namespace {
void pointParameter(GlContext& c, GLenum pname, const float* v) {
  if (!beginStateChange(c)) return;
  PointState& p = c.s.point;
  switch (pname) {
    case GL_POINT_SIZE_MIN:
      if (v[0] < 0.0f) return setError(c, GL_INVALID_VALUE);
      p.sizeMin = v[0];
      break;
    case GL_POINT_SIZE_MAX:
      if (v[0] < 0.0f) return setError(c, GL_INVALID_VALUE);
      p.sizeMax = v[0];
      break;
    case GL_POINT_FADE_THRESHOLD_SIZE:
      if (v[0] < 0.0f) return setError(c, GL_INVALID_VALUE);
      p.fadeThreshold = v[0];
      break;
    case GL_POINT_DISTANCE_ATTENUATION: p.distanceAttenuation = {v[0], v[1], v[2]}; break;
    case GL_POINT_SPRITE_COORD_ORIGIN:
      if (v[0] != GL_LOWER_LEFT && v[0] != GL_UPPER_LEFT) return setError(c, GL_INVALID_ENUM);
      break;
    default: return setError(c, GL_INVALID_ENUM);
  }
}
int pointParameterCount(GLenum pname) { return pname == GL_POINT_DISTANCE_ATTENUATION ? 3 : 1; }
}  // namespace

GLINT_GL_API void GLAPIENTRY glPointParameterfv(GLenum pname, const GLfloat* params) {
  if (!currentContext()) return;
  std::array<float, 3> v{};
  for (int i = 0; i < pointParameterCount(pname); ++i) v[i] = params[i];
  listable([=](GlContext& c) { pointParameter(c, pname, v.data()); });
}
GLINT_GL_API void GLAPIENTRY glPointParameterf(GLenum pname, GLfloat param) {
  if (pointParameterCount(pname) != 1) {
    immediate([](GlContext& c) { setError(c, GL_INVALID_ENUM); });
    return;
  }
  glPointParameterfv(pname, &param);
}
GLINT_GL_API void GLAPIENTRY glPointParameteriv(GLenum pname, const GLint* params) {
  if (!currentContext()) return;
  float v[3] = {};
  for (int i = 0; i < pointParameterCount(pname); ++i) v[i] = float(params[i]);
  glPointParameterfv(pname, v);
}
GLINT_GL_API void GLAPIENTRY glPointParameteri(GLenum pname, GLint param) {
  float v = float(param);
  glPointParameterf(pname, v);
}
GLINT_GL_ALIAS(glPointParameterfARB, glPointParameterf);
GLINT_GL_ALIAS(glPointParameterfvARB, glPointParameterfv);
GLINT_GL_ALIAS(glPointParameterfEXT, glPointParameterf);
GLINT_GL_ALIAS(glPointParameterfvEXT, glPointParameterfv);

GLINT_GL_API void GLAPIENTRY glPolygonStipple(const GLubyte* mask) {
  // Unpacked as a 32x32 bitmap at compile time (section 3.6.4 with the unpack store modes).
  std::array<uint32_t, 32> rows{};
  GlContext* c0 = currentContext();
  if (!c0) return;
  void* p = nullptr;
  if (GLenum e = resolvePixelImage(*c0, PixelAccess::Unpack, 32, 32, 1, GL_COLOR_INDEX, GL_BITMAP, false, mask, &p)) {
    // Recorded now, compiled or not: the pattern is read at the call (Mesa does the same).
    return setError(*c0, e);
  }
  mask = static_cast<const GLubyte*>(p);
  if (!mask) return;
  const PixelStoreModes& st = c0->pixels.unpack;
  int rowLength = st.rowLength > 0 ? st.rowLength : 32;
  int rowBytes = (rowLength + 7) / 8;
  rowBytes = (rowBytes + st.alignment - 1) / st.alignment * st.alignment;
  for (int y = 0; y < 32; ++y) {
    const GLubyte* row = mask + size_t(y + st.skipRows) * rowBytes;
    uint32_t word = 0;
    for (int x = 0; x < 32; ++x) {
      int bit = x + st.skipPixels;
      GLubyte byte = row[bit / 8];
      bool on = st.lsbFirst ? (byte >> (bit % 8)) & 1 : (byte >> (7 - bit % 8)) & 1;
      if (on) word |= 1u << (31 - x);
    }
    rows[y] = word;
  }
  listable([=](GlContext& c) {
    if (!beginStateChange(c)) return;
    c.s.polygonStipple = rows;
  });
}
GLINT_GL_API void GLAPIENTRY glGetPolygonStipple(GLubyte* mask) {
  immediate([=](GlContext& c) {
    if (c.insideBeginEnd) return setError(c, GL_INVALID_OPERATION);
    void* p = nullptr;
    if (GLenum e = resolvePixelImage(c, PixelAccess::Pack, 32, 32, 1, GL_COLOR_INDEX, GL_BITMAP, false, mask, &p))
      return setError(c, e);
    GLubyte* out = static_cast<GLubyte*>(p);
    if (!out) return;
    const PixelStoreModes& st = c.pixels.pack;
    int rowLength = st.rowLength > 0 ? st.rowLength : 32;
    int rowBytes = (rowLength + 7) / 8;
    rowBytes = (rowBytes + st.alignment - 1) / st.alignment * st.alignment;
    for (int y = 0; y < 32; ++y) {
      GLubyte* row = out + size_t(y + st.skipRows) * rowBytes;
      // The bits of partly covered bytes outside the pattern are written as 0, as Mesa does
      // (section 4.3.2 leaves them unspecified).
      for (int b = st.skipPixels / 8; b <= (st.skipPixels + 31) / 8; ++b) row[b] = 0;
      for (int x = 0; x < 32; ++x) {
        int bit = x + st.skipPixels;
        GLubyte m = GLubyte(st.lsbFirst ? 1u << (bit % 8) : 0x80u >> (bit % 8));
        if ((c.s.polygonStipple[y] >> (31 - x)) & 1) row[bit / 8] |= m;
        else row[bit / 8] &= GLubyte(~m);
      }
    }
  });
}

GLINT_GL_API void GLAPIENTRY glShadeModel(GLenum mode) {
  listable([=](GlContext& c) {
    if (!beginStateChange(c)) return;
    if (mode != GL_FLAT && mode != GL_SMOOTH) return setError(c, GL_INVALID_ENUM);
    c.s.lighting.shadeModel = mode;
  });
}

GLINT_GL_API void GLAPIENTRY glHint(GLenum target, GLenum mode) {
  listable([=](GlContext& c) {
    if (!beginStateChange(c)) return;
    if (mode != GL_FASTEST && mode != GL_NICEST && mode != GL_DONT_CARE) return setError(c, GL_INVALID_ENUM);
    HintState& h = c.s.hint;
    switch (target) {
      case GL_PERSPECTIVE_CORRECTION_HINT: h.perspectiveCorrection = mode; break;
      case GL_POINT_SMOOTH_HINT: h.pointSmooth = mode; break;
      case GL_LINE_SMOOTH_HINT: h.lineSmooth = mode; break;
      case GL_POLYGON_SMOOTH_HINT: h.polygonSmooth = mode; break;
      case GL_FOG_HINT: h.fog = mode; break;
      case GL_GENERATE_MIPMAP_HINT: h.generateMipmap = mode; break;
      case GL_TEXTURE_COMPRESSION_HINT: h.textureCompression = mode; break;
      default: return setError(c, GL_INVALID_ENUM);
    }
  });
}

GLINT_GL_API void GLAPIENTRY glSampleCoverage(GLclampf value, GLboolean invert) {
  listable([=](GlContext& c) {
    if (!beginStateChange(c)) return;
    c.s.multisample.sampleCoverageValue = clamp01(value);
    c.s.multisample.sampleCoverageInvert = invert != GL_FALSE;
  });
}
GLINT_GL_ALIAS(glSampleCoverageARB, glSampleCoverage);

namespace {
bool validColorBuffer(GlContext& c, GLenum buf, bool forRead) {
  // GL 3.0 section 4.2.1: a colour attachment beyond the implementation's count, or a window
  // buffer name while a framebuffer object is bound (and an attachment without one), is
  // INVALID_OPERATION, as in Mesa. glReadBuffer acts on the read framebuffer.
  const bool attachment = buf >= GL_COLOR_ATTACHMENT0 && buf < GL_COLOR_ATTACHMENT0 + 32;
  if ((forRead ? c.core30.readFramebuffer : c.boundFramebuffer) != 0) {
    if (buf == GL_NONE || (buf >= GL_COLOR_ATTACHMENT0 && buf < GL_COLOR_ATTACHMENT0 + kMaxColorAttachmentsExt)) return true;
    const bool windowBuffer = (buf >= GL_FRONT_LEFT && buf <= GL_FRONT_AND_BACK) || (buf >= GL_AUX0 && buf <= GL_AUX3);
    setError(c, attachment || windowBuffer ? GL_INVALID_OPERATION : GL_INVALID_ENUM);
    return false;
  }
  if (attachment) {
    setError(c, GL_INVALID_OPERATION);
    return false;
  }
  // A single-buffered, monoscopic window: only the front-left buffer exists (section 4.2.1).
  // Like Mesa, GL_BACK / GL_BACK_LEFT name that same buffer, and GL_NONE is a valid read buffer.
  switch (buf) {
    case GL_NONE: return true;
    case GL_FRONT: case GL_LEFT: case GL_FRONT_LEFT: case GL_FRONT_AND_BACK: case GL_BACK: case GL_BACK_LEFT: return true;
    case GL_AUX0: case GL_AUX1: case GL_AUX2: case GL_AUX3: case GL_BACK_RIGHT:
    case GL_FRONT_RIGHT: case GL_RIGHT:
      setError(c, GL_INVALID_OPERATION);
      return false;
    default: setError(c, GL_INVALID_ENUM); return false;
  }
}
}  // namespace

GLINT_GL_API void GLAPIENTRY glDrawBuffer(GLenum mode) {
  listable([=](GlContext& c) {
    if (!beginStateChange(c)) return;
    GLenum before = c.error;
    if (!validColorBuffer(c, mode, false)) {
      if (c.error == before) setError(c, GL_INVALID_ENUM);
      return;
    }
    if (c.boundFramebuffer != 0) {
      FramebufferObject& fbo = *c.framebuffers[c.boundFramebuffer];
      fbo.drawBuffer = mode;
      fbo.moreDrawBuffers.fill(GL_NONE);  // glDrawBuffer sets buffer 0 only (ARB_draw_buffers)
    } else {
      c.s.colorBuffer.drawBuffer = mode;
    }
  });
}
// ARB_draw_buffers (written against GL 1.5): draw buffer i receives fragment colour i; fixed
// function has one colour, which goes to every draw buffer. A framebuffer object takes up to
// kMaxDrawBuffersArb of its colour attachments, each at most once; the window has one colour
// buffer (GL_FRONT_LEFT, which GL_BACK_LEFT names too, as for glDrawBuffer). Errors as Mesa:
// INVALID_VALUE for n out of range, INVALID_ENUM for a value that names no buffer, and
// INVALID_OPERATION for a buffer the framebuffer does not have or one named twice.
GLINT_GL_API void GLAPIENTRY glDrawBuffers(GLsizei n, const GLenum* bufs) {
  std::array<GLenum, kMaxDrawBuffersArb> list{};
  const bool sizeOk = n >= 0 && n <= kMaxDrawBuffersArb;
  if (sizeOk && bufs)
    for (GLsizei i = 0; i < n; ++i) list[size_t(i)] = bufs[i];
  listable([=](GlContext& c) {
    if (!beginStateChange(c)) return;
    if (!sizeOk) return setError(c, GL_INVALID_VALUE);
    const bool fboBound = c.boundFramebuffer != 0;
    for (GLsizei i = 0; i < n; ++i) {
      const GLenum b = list[size_t(i)];
      if (b == GL_NONE) continue;
      const bool attachment = b >= GL_COLOR_ATTACHMENT0_EXT && b < GL_COLOR_ATTACHMENT0_EXT + 16;
      const bool windowBuffer = b == GL_FRONT_LEFT || b == GL_FRONT_RIGHT || b == GL_BACK_LEFT || b == GL_BACK_RIGHT ||
                                (b >= GL_AUX0 && b <= GL_AUX3);
      if (!attachment && !windowBuffer) return setError(c, GL_INVALID_ENUM);
      const bool exists = fboBound ? attachment && b < GL_COLOR_ATTACHMENT0_EXT + kMaxColorAttachmentsExt
                                   : b == GL_FRONT_LEFT || b == GL_BACK_LEFT;
      if (!exists) return setError(c, GL_INVALID_OPERATION);
      for (GLsizei j = 0; j < i; ++j) {
        const GLenum o = list[size_t(j)];
        const bool same = o == b || (!fboBound && o != GL_NONE);  // the window's two names, one buffer
        if (same) return setError(c, GL_INVALID_OPERATION);
      }
    }
    if (fboBound) {
      FramebufferObject& fbo = *c.framebuffers[c.boundFramebuffer];
      fbo.drawBuffer = n > 0 ? list[0] : GL_NONE;
      for (size_t i = 0; i < fbo.moreDrawBuffers.size(); ++i)
        fbo.moreDrawBuffers[i] = GLsizei(i + 1) < n ? list[i + 1] : GL_NONE;
    } else {
      GLenum buffer = GL_NONE;
      for (GLsizei i = 0; i < n; ++i)
        if (list[size_t(i)] != GL_NONE) buffer = list[size_t(i)];
      c.s.colorBuffer.drawBuffer = buffer;
    }
  });
}
GLINT_GL_ALIAS(glDrawBuffersARB, glDrawBuffers);
GLINT_GL_ALIAS(glDrawBuffersATI, glDrawBuffers);
GLINT_GL_API void GLAPIENTRY glReadBuffer(GLenum mode) {
  listable([=](GlContext& c) {
    if (!beginStateChange(c)) return;
    GLenum before = c.error;
    if (!validColorBuffer(c, mode, true)) {
      if (c.error == before) setError(c, GL_INVALID_ENUM);
      return;
    }
    if (c.core30.readFramebuffer != 0) c.framebuffers[c.core30.readFramebuffer]->readBuffer = mode;
    else c.s.readBuffer = mode;
  });
}

// ---------------------------------------------------------------------------------------------
// Lights and materials (section 2.14)

namespace {

int lightParamCount(GLenum pname) {
  switch (pname) {
    case GL_AMBIENT: case GL_DIFFUSE: case GL_SPECULAR: case GL_POSITION: return 4;
    case GL_SPOT_DIRECTION: return 3;
    case GL_SPOT_EXPONENT: case GL_SPOT_CUTOFF: case GL_CONSTANT_ATTENUATION: case GL_LINEAR_ATTENUATION:
    case GL_QUADRATIC_ATTENUATION: return 1;
    default: return 0;
  }
}

void light(GlContext& c, GLenum which, GLenum pname, const float* v) {
  if (!beginStateChange(c)) return;
  if (which < GL_LIGHT0 || which >= GL_LIGHT0 + kMaxLights || lightParamCount(pname) == 0)
    return setError(c, GL_INVALID_ENUM);
  Light& l = c.s.lighting.lights[which - GL_LIGHT0];
  const glint::Mat4& eyeFromObject = c.modelview.top();
  switch (pname) {
    case GL_AMBIENT: l.ambient = {v[0], v[1], v[2], v[3]}; break;
    case GL_DIFFUSE: l.diffuse = {v[0], v[1], v[2], v[3]}; break;
    case GL_SPECULAR: l.specular = {v[0], v[1], v[2], v[3]}; break;
    case GL_POSITION: l.position = eyeFromObject * Vec4{v[0], v[1], v[2], v[3]}; break;
    case GL_SPOT_DIRECTION: l.spotDirection = eyeFromObject.transformDirection(glint::Vec3{v[0], v[1], v[2]}); break;
    case GL_SPOT_EXPONENT:
      if (v[0] < 0.0f || v[0] > 128.0f) return setError(c, GL_INVALID_VALUE);
      l.spotExponent = v[0];
      break;
    case GL_SPOT_CUTOFF:
      if ((v[0] < 0.0f || v[0] > 90.0f) && v[0] != 180.0f) return setError(c, GL_INVALID_VALUE);
      l.spotCutoff = v[0];
      break;
    case GL_CONSTANT_ATTENUATION:
    case GL_LINEAR_ATTENUATION:
    case GL_QUADRATIC_ATTENUATION:
      if (v[0] < 0.0f) return setError(c, GL_INVALID_VALUE);
      (pname == GL_CONSTANT_ATTENUATION ? l.constantAttenuation
       : pname == GL_LINEAR_ATTENUATION ? l.linearAttenuation
                                        : l.quadraticAttenuation) = v[0];
      break;
  }
}

int lightModelParamCount(GLenum pname) {
  switch (pname) {
    case GL_LIGHT_MODEL_AMBIENT: return 4;
    case GL_LIGHT_MODEL_LOCAL_VIEWER: case GL_LIGHT_MODEL_TWO_SIDE: case GL_LIGHT_MODEL_COLOR_CONTROL: return 1;
    default: return 0;
  }
}

void lightModel(GlContext& c, GLenum pname, const float* v) {
  if (!beginStateChange(c)) return;
  LightingState& l = c.s.lighting;
  switch (pname) {
    case GL_LIGHT_MODEL_AMBIENT: l.modelAmbient = {v[0], v[1], v[2], v[3]}; break;
    case GL_LIGHT_MODEL_LOCAL_VIEWER: l.localViewer = v[0] != 0.0f; break;
    case GL_LIGHT_MODEL_TWO_SIDE: l.twoSide = v[0] != 0.0f; break;
    case GL_LIGHT_MODEL_COLOR_CONTROL:
      if (enumFromFloat(v[0]) != GL_SINGLE_COLOR && enumFromFloat(v[0]) != GL_SEPARATE_SPECULAR_COLOR) return setError(c, GL_INVALID_ENUM);
      l.colorControl = enumFromFloat(v[0]);
      break;
    default: setError(c, GL_INVALID_ENUM);
  }
}

int materialParamCount(GLenum pname) {
  switch (pname) {
    case GL_AMBIENT: case GL_DIFFUSE: case GL_SPECULAR: case GL_EMISSION: case GL_AMBIENT_AND_DIFFUSE: return 4;
    case GL_SHININESS: return 1;
    case GL_COLOR_INDEXES: return 3;
    default: return 0;
  }
}

void materialCmd(GlContext& c, GLenum face, GLenum pname, const float* v) {
  // Allowed between glBegin and glEnd (section 2.6.3), applying from the next vertex on.
  if (!c.insideBeginEnd && !beginStateChange(c)) return;
  ++c.stateSerial;
  if (!validFace(face) || materialParamCount(pname) == 0) return setError(c, GL_INVALID_ENUM);
  if (pname == GL_SHININESS && (v[0] < 0.0f || v[0] > 128.0f)) return setError(c, GL_INVALID_VALUE);
  if (c.insideBeginEnd) prepareMaterialChange(c, face, pname);
  for (int f = 0; f < 2; ++f) {
    if ((f == 0 && face == GL_BACK) || (f == 1 && face == GL_FRONT)) continue;
    Material& m = c.s.lighting.material[f];
    Vec4 col{v[0], v[1], v[2], v[3]};
    switch (pname) {
      case GL_AMBIENT: m.ambient = col; break;
      case GL_DIFFUSE: m.diffuse = col; break;
      case GL_SPECULAR: m.specular = col; break;
      case GL_EMISSION: m.emission = col; break;
      case GL_AMBIENT_AND_DIFFUSE: m.ambient = m.diffuse = col; break;
      case GL_SHININESS: m.shininess = v[0]; break;
      case GL_COLOR_INDEXES: m.colorIndexes = {v[0], v[1], v[2]}; break;
    }
  }
  // Drawing the vertices before the change (prepareMaterialChange) cached the old values.
  ++c.stateSerial;
}

}  // namespace

GLINT_GL_API void GLAPIENTRY glLightfv(GLenum l, GLenum pname, const GLfloat* params) {
  std::array<float, 4> v{};
  for (int i = 0; i < lightParamCount(pname); ++i) v[i] = params[i];
  listable([=](GlContext& c) { light(c, l, pname, v.data()); });
}
GLINT_GL_API void GLAPIENTRY glLightiv(GLenum l, GLenum pname, const GLint* params) {
  std::array<float, 4> v{};
  bool color = pname == GL_AMBIENT || pname == GL_DIFFUSE || pname == GL_SPECULAR;
  for (int i = 0; i < lightParamCount(pname); ++i) v[i] = color ? normalizedFrom(params[i]) : float(params[i]);
  listable([=](GlContext& c) { light(c, l, pname, v.data()); });
}
// The scalar forms pass (param, 0, 0, 0) to the vector ones, as Mesa does: a vector pname given
// to them is not an error (the spec leaves it an error; Mesa's behaviour is what programs see).
GLINT_GL_API void GLAPIENTRY glLightf(GLenum l, GLenum pname, GLfloat param) {
  const GLfloat v[4] = {param, 0.0f, 0.0f, 0.0f};
  glLightfv(l, pname, v);
}
GLINT_GL_API void GLAPIENTRY glLighti(GLenum l, GLenum pname, GLint param) { glLightf(l, pname, float(param)); }

GLINT_GL_API void GLAPIENTRY glLightModelfv(GLenum pname, const GLfloat* params) {
  std::array<float, 4> v{};
  for (int i = 0; i < lightModelParamCount(pname); ++i) v[i] = params[i];
  listable([=](GlContext& c) { lightModel(c, pname, v.data()); });
}
GLINT_GL_API void GLAPIENTRY glLightModeliv(GLenum pname, const GLint* params) {
  std::array<float, 4> v{};
  for (int i = 0; i < lightModelParamCount(pname); ++i)
    v[i] = pname == GL_LIGHT_MODEL_AMBIENT ? normalizedFrom(params[i]) : float(params[i]);
  listable([=](GlContext& c) { lightModel(c, pname, v.data()); });
}
GLINT_GL_API void GLAPIENTRY glLightModelf(GLenum pname, GLfloat param) {
  const GLfloat v[4] = {param, 0.0f, 0.0f, 0.0f};
  glLightModelfv(pname, v);
}
GLINT_GL_API void GLAPIENTRY glLightModeli(GLenum pname, GLint param) { glLightModelf(pname, float(param)); }

GLINT_GL_API void GLAPIENTRY glMaterialfv(GLenum face, GLenum pname, const GLfloat* params) {
  std::array<float, 4> v{};
  for (int i = 0; i < materialParamCount(pname); ++i) v[i] = params[i];
  listable([=](GlContext& c) { materialCmd(c, face, pname, v.data()); });
}
GLINT_GL_API void GLAPIENTRY glMaterialiv(GLenum face, GLenum pname, const GLint* params) {
  std::array<float, 4> v{};
  bool color = pname != GL_SHININESS && pname != GL_COLOR_INDEXES;
  for (int i = 0; i < materialParamCount(pname); ++i) v[i] = color ? normalizedFrom(params[i]) : float(params[i]);
  listable([=](GlContext& c) { materialCmd(c, face, pname, v.data()); });
}
GLINT_GL_API void GLAPIENTRY glMaterialf(GLenum face, GLenum pname, GLfloat param) {
  const GLfloat v[4] = {param, 0.0f, 0.0f, 0.0f};
  glMaterialfv(face, pname, v);
}
GLINT_GL_API void GLAPIENTRY glMateriali(GLenum face, GLenum pname, GLint param) { glMaterialf(face, pname, float(param)); }

GLINT_GL_API void GLAPIENTRY glColorMaterial(GLenum face, GLenum mode) {
  listable([=](GlContext& c) {
    if (!beginStateChange(c)) return;
    if (!validFace(face) || (mode != GL_EMISSION && mode != GL_AMBIENT && mode != GL_DIFFUSE && mode != GL_SPECULAR &&
                             mode != GL_AMBIENT_AND_DIFFUSE))
      return setError(c, GL_INVALID_ENUM);
    c.s.lighting.colorMaterialFace = face;
    c.s.lighting.colorMaterialMode = mode;
    if (c.s.lighting.colorMaterial) setCurrentColor(c, c.s.current.color);  // the new selection tracks now
  });
}

GLINT_GL_API void GLAPIENTRY glGetLightfv(GLenum l, GLenum pname, GLfloat* params) {
  immediate([=](GlContext& c) {
    if (c.insideBeginEnd) return setError(c, GL_INVALID_OPERATION);
    if (l < GL_LIGHT0 || l >= GL_LIGHT0 + kMaxLights || lightParamCount(pname) == 0) return setError(c, GL_INVALID_ENUM);
    const Light& g = c.s.lighting.lights[l - GL_LIGHT0];
    auto put = [&](const float* v, int n) { std::copy(v, v + n, params); };
    switch (pname) {
      case GL_AMBIENT: put(&g.ambient.x, 4); break;
      case GL_DIFFUSE: put(&g.diffuse.x, 4); break;
      case GL_SPECULAR: put(&g.specular.x, 4); break;
      case GL_POSITION: put(&g.position.x, 4); break;
      case GL_SPOT_DIRECTION: put(&g.spotDirection.x, 3); break;
      case GL_SPOT_EXPONENT: *params = g.spotExponent; break;
      case GL_SPOT_CUTOFF: *params = g.spotCutoff; break;
      case GL_CONSTANT_ATTENUATION: *params = g.constantAttenuation; break;
      case GL_LINEAR_ATTENUATION: *params = g.linearAttenuation; break;
      case GL_QUADRATIC_ATTENUATION: *params = g.quadraticAttenuation; break;
    }
  });
}
GLINT_GL_API void GLAPIENTRY glGetLightiv(GLenum l, GLenum pname, GLint* params) {
  GLfloat v[4] = {};
  GlContext* c = currentContext();
  if (!c) return;
  GLenum before = c->error;
  c->error = GL_NO_ERROR;
  glGetLightfv(l, pname, v);
  GLenum e = c->error;
  c->error = before;
  if (e != GL_NO_ERROR) return setError(*c, e);
  bool color = pname == GL_AMBIENT || pname == GL_DIFFUSE || pname == GL_SPECULAR;
  for (int i = 0; i < lightParamCount(pname); ++i) params[i] = color ? integerFromNormalized(v[i]) : GLint(std::lround(v[i]));
}

GLINT_GL_API void GLAPIENTRY glGetMaterialfv(GLenum face, GLenum pname, GLfloat* params) {
  immediate([=](GlContext& c) {
    if (c.insideBeginEnd) return setError(c, GL_INVALID_OPERATION);
    if ((face != GL_FRONT && face != GL_BACK) || materialParamCount(pname) == 0 || pname == GL_AMBIENT_AND_DIFFUSE)
      return setError(c, GL_INVALID_ENUM);
    const Material& m = c.s.lighting.material[face == GL_BACK ? 1 : 0];
    auto put = [&](const float* v, int n) { std::copy(v, v + n, params); };
    switch (pname) {
      case GL_AMBIENT: put(&m.ambient.x, 4); break;
      case GL_DIFFUSE: put(&m.diffuse.x, 4); break;
      case GL_SPECULAR: put(&m.specular.x, 4); break;
      case GL_EMISSION: put(&m.emission.x, 4); break;
      case GL_SHININESS: *params = m.shininess; break;
      case GL_COLOR_INDEXES: put(&m.colorIndexes.x, 3); break;
    }
  });
}
GLINT_GL_API void GLAPIENTRY glGetMaterialiv(GLenum face, GLenum pname, GLint* params) {
  GLfloat v[4] = {};
  GlContext* c = currentContext();
  if (!c) return;
  GLenum before = c->error;
  c->error = GL_NO_ERROR;
  glGetMaterialfv(face, pname, v);
  GLenum e = c->error;
  c->error = before;
  if (e != GL_NO_ERROR) return setError(*c, e);
  bool color = pname != GL_SHININESS && pname != GL_COLOR_INDEXES;
  for (int i = 0; i < materialParamCount(pname); ++i) params[i] = color ? integerFromNormalized(v[i]) : GLint(std::lround(v[i]));
}

// ---------------------------------------------------------------------------------------------
// Fog (section 3.10)

namespace {
void fog(GlContext& c, GLenum pname, const float* v) {
  if (!beginStateChange(c)) return;
  FogState& f = c.s.fog;
  switch (pname) {
    case GL_FOG_MODE: {
      GLenum m = enumFromFloat(v[0]);
      if (m != GL_LINEAR && m != GL_EXP && m != GL_EXP2) return setError(c, GL_INVALID_ENUM);
      f.mode = m;
      break;
    }
    case GL_FOG_DENSITY:
      if (v[0] < 0.0f) return setError(c, GL_INVALID_VALUE);
      f.density = v[0];
      break;
    case GL_FOG_START: f.start = v[0]; break;
    case GL_FOG_END: f.end = v[0]; break;
    case GL_FOG_INDEX: f.index = v[0]; break;
    case GL_FOG_COLOR: f.color = {clamp01(v[0]), clamp01(v[1]), clamp01(v[2]), clamp01(v[3])}; break;
    case GL_FOG_COORDINATE_SOURCE: {
      GLenum s = enumFromFloat(v[0]);
      if (s != GL_FOG_COORDINATE && s != GL_FRAGMENT_DEPTH) return setError(c, GL_INVALID_ENUM);
      f.coordSource = s;
      break;
    }
    default: setError(c, GL_INVALID_ENUM);
  }
}
int fogParamCount(GLenum pname) { return pname == GL_FOG_COLOR ? 4 : 1; }
}  // namespace

GLINT_GL_API void GLAPIENTRY glFogfv(GLenum pname, const GLfloat* params) {
  if (!currentContext()) return;
  std::array<float, 4> v{};
  for (int i = 0; i < fogParamCount(pname); ++i) v[i] = params[i];
  listable([=](GlContext& c) { fog(c, pname, v.data()); });
}
GLINT_GL_API void GLAPIENTRY glFogiv(GLenum pname, const GLint* params) {
  if (!currentContext()) return;
  std::array<float, 4> v{};
  for (int i = 0; i < fogParamCount(pname); ++i) v[i] = pname == GL_FOG_COLOR ? normalizedFrom(params[i]) : float(params[i]);
  listable([=](GlContext& c) { fog(c, pname, v.data()); });
}
GLINT_GL_API void GLAPIENTRY glFogf(GLenum pname, GLfloat param) {
  if (pname == GL_FOG_COLOR) return immediate([](GlContext& c) { setError(c, GL_INVALID_ENUM); });
  glFogfv(pname, &param);
}
GLINT_GL_API void GLAPIENTRY glFogi(GLenum pname, GLint param) { glFogf(pname, float(param)); }

// ---------------------------------------------------------------------------------------------
// Clip planes (section 2.12): stored in eye space, p_eye = p * inverse(modelview).

GLINT_GL_API void GLAPIENTRY glClipPlane(GLenum plane, const GLdouble* equation) {
  if (!currentContext()) return;
  Vec4 p{float(equation[0]), float(equation[1]), float(equation[2]), float(equation[3])};
  listable([=](GlContext& c) {
    if (!beginStateChange(c)) return;
    if (plane < GL_CLIP_PLANE0 || plane >= GL_CLIP_PLANE0 + kMaxClipPlanes) return setError(c, GL_INVALID_ENUM);
    c.s.transform.clipPlane[plane - GL_CLIP_PLANE0] = planeToEye(c.modelview.top(), p);
  });
}
GLINT_GL_API void GLAPIENTRY glGetClipPlane(GLenum plane, GLdouble* equation) {
  immediate([=](GlContext& c) {
    if (c.insideBeginEnd) return setError(c, GL_INVALID_OPERATION);
    if (plane < GL_CLIP_PLANE0 || plane >= GL_CLIP_PLANE0 + kMaxClipPlanes) return setError(c, GL_INVALID_ENUM);
    const Vec4& p = c.s.transform.clipPlane[plane - GL_CLIP_PLANE0];
    for (int i = 0; i < 4; ++i) equation[i] = p[i];
  });
}

namespace glint::gl {
glint::Vec4 planeToEye(const glint::Mat4& eyeFromObject, const glint::Vec4& p) {
  glint::Mat4 objectFromEye = glint::inverse(eyeFromObject);
  glint::Vec4 r;
  for (int k = 0; k < 4; ++k)
    r[k] = p.x * objectFromEye.at(0, k) + p.y * objectFromEye.at(1, k) + p.z * objectFromEye.at(2, k) +
           p.w * objectFromEye.at(3, k);
  return r;
}
GLint integerFromNormalized(float v) {
  // Section 6.1.2: [-1, 1] maps linearly to the signed integer range; truncated like Mesa so
  // queries agree with the oracle.
  // NaN (an unclamped current colour or normal can hold one) reads as 0.
  if (std::isnan(v)) return 0;
  return GLint(std::clamp(double(v), -1.0, 1.0) * 2147483647.0);
}
}  // namespace glint::gl
