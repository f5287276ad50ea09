// libFuzzer target: random sequences of OpenGL 1.x calls with random, often hostile, arguments.
// Consumes arbitrary bytes as a little program: the first bytes choose the context (depth and
// stencil bits, drawable size), then each op byte picks a GL call and the following bytes its
// arguments (small values, valid enums, hostile values such as NaN, inf, 1e30, -1, INT_MAX, or raw
// bits). The GL implementation must set errors and carry on, never crash, hang or write outside
// the drawable; afterwards the context must still work (glGetError, glFinish, glReadPixels).
//
// The library is loaded with dlopen: GLINT_FUZZ_GL_LIB names it when set (e.g. build/lib/
// libOSMesa.so.8, or Mesa's own for checking the harness), else the instrumented copy of glint_gl
// that fuzz/CMakeLists.txt builds (GLINT_FUZZ_GL_LIBRARY). Entry points are found with dlsym, so
// calls the library lacks are skipped rather than failing the build.
//
// Client memory stays valid by construction: GL reads client arrays, pixels and index lists
// through raw pointers, where a too-large count is the caller's bug, not the library's. Counts
// and sizes are therefore either small enough for the harness's buffers or invalid (negative),
// which the library must reject.
#define GL_GLEXT_PROTOTYPES
#include <GL/gl.h>
#include <GL/glext.h>
#include <GL/osmesa.h>
#include <dlfcn.h>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <vector>

#ifndef GLINT_FUZZ_GL_LIBRARY
#define GLINT_FUZZ_GL_LIBRARY ""
#endif

#include "gl_fuzz_common.h"

namespace {

using glint::fuzz::Reader;

#define GLINT_FUZZ_GL_FUNCTIONS(X)                                                                              \
  X(OSMesaCreateContextExt) X(OSMesaMakeCurrent) X(OSMesaDestroyContext) X(glGetError) X(glFinish) X(glFlush)   \
  X(glClear) X(glClearColor) X(glClearDepth) X(glClearStencil) X(glBegin) X(glEnd) X(glVertex2f) X(glVertex3f)  \
  X(glVertex4f) X(glColor4f) X(glColor3ub) X(glNormal3f) X(glTexCoord2f) X(glTexCoord4f) X(glEdgeFlag)          \
  X(glEnable) X(glDisable) X(glIsEnabled) X(glViewport) X(glScissor) X(glDepthRange) X(glLineWidth)             \
  X(glPointSize) X(glLineStipple) X(glPolygonStipple) X(glPolygonMode) X(glPolygonOffset) X(glCullFace)         \
  X(glFrontFace) X(glShadeModel) X(glMatrixMode) X(glLoadIdentity) X(glLoadMatrixf) X(glMultMatrixf)            \
  X(glPushMatrix) X(glPopMatrix) X(glOrtho) X(glFrustum) X(glRotatef) X(glTranslatef) X(glScalef)              \
  X(glPushAttrib) X(glPopAttrib) X(glBlendFunc) X(glBlendEquation) X(glBlendColor) X(glDepthFunc)               \
  X(glDepthMask) X(glColorMask) X(glStencilFunc) X(glStencilOp) X(glStencilMask) X(glAlphaFunc) X(glLogicOp)    \
  X(glHint) X(glLightfv) X(glLightModelfv) X(glMaterialfv) X(glColorMaterial) X(glFogf) X(glFogfv)              \
  X(glTexGeni) X(glTexGenfv) X(glClipPlane) X(glGenTextures) X(glDeleteTextures) X(glBindTexture)              \
  X(glTexImage1D) X(glTexImage2D) X(glTexSubImage2D) X(glCopyTexImage2D) X(glCopyTexSubImage2D)               \
  X(glTexParameteri) X(glTexParameterf) X(glTexEnvi) X(glTexEnvfv) X(glPixelStorei) X(glReadPixels)            \
  X(glDrawPixels) X(glCopyPixels) X(glRasterPos4f) X(glBitmap) X(glPixelZoom) X(glVertexPointer)               \
  X(glColorPointer) X(glNormalPointer) X(glTexCoordPointer) X(glInterleavedArrays) X(glEnableClientState)       \
  X(glDisableClientState) X(glDrawArrays) X(glDrawElements) X(glDrawRangeElements) X(glArrayElement)           \
  X(glNewList) X(glEndList) X(glCallList) X(glCallLists) X(glGenLists) X(glDeleteLists) X(glListBase)          \
  X(glGetIntegerv) X(glGetFloatv) X(glGetString) X(glMap1f)              X(glMap2f) X(glMapGrid1f)         \
  X(glMapGrid2f) X(glEvalCoord1f) X(glEvalCoord2f) X(glEvalMesh1) X(glEvalMesh2) X(glRectf) X(glAccum)          \
  X(glActiveTexture) X(glClientActiveTexture) X(glMultiTexCoord2f) X(glSelectBuffer) X(glRenderMode) X(glInitNames) X(glPushName)            \
  X(glPopName) X(glLoadName) X(glFeedbackBuffer) X(glEdgeFlagPointer) X(glIndexPointer)                    \
  X(glSecondaryColorPointer) X(glFogCoordPointer)

struct Gl {
#define GLINT_FUZZ_DECLARE(name) decltype(&::name) name = nullptr;
  GLINT_FUZZ_GL_FUNCTIONS(GLINT_FUZZ_DECLARE)
#undef GLINT_FUZZ_DECLARE
};

Gl gl;

// Calls a GL entry point when the library has it; the arguments (and the input bytes they read)
// are evaluated either way, so an input means the same on a library that lacks the call.
#define CALL(name, ...) glint::fuzz::call(gl.name __VA_OPT__(, ) __VA_ARGS__)

using glint::fuzz::kArrayVertices;
using glint::fuzz::kMaxSide;
constexpr int kMaxOps = 512;

// Enums the calls below take, so random picks hit valid values often.
constexpr GLenum kEnums[] = {
    GL_POINTS, GL_LINES, GL_LINE_LOOP, GL_LINE_STRIP, GL_TRIANGLES, GL_TRIANGLE_STRIP, GL_TRIANGLE_FAN, GL_QUADS,
    GL_QUAD_STRIP, GL_POLYGON, GL_TEXTURE_1D, GL_TEXTURE_2D, GL_TEXTURE_3D, GL_TEXTURE_CUBE_MAP,
    GL_TEXTURE_CUBE_MAP_POSITIVE_X, GL_TEXTURE_CUBE_MAP_NEGATIVE_Z, GL_PROXY_TEXTURE_2D, GL_DEPTH_TEST, GL_BLEND,
    GL_LIGHTING, GL_LIGHT0, GL_LIGHT7, GL_CULL_FACE, GL_SCISSOR_TEST, GL_STENCIL_TEST, GL_ALPHA_TEST, GL_FOG,
    GL_NORMALIZE, GL_RESCALE_NORMAL, GL_COLOR_MATERIAL, GL_LINE_STIPPLE, GL_POLYGON_STIPPLE, GL_POLYGON_OFFSET_FILL,
    GL_POLYGON_OFFSET_LINE, GL_POLYGON_OFFSET_POINT, GL_TEXTURE_GEN_S, GL_TEXTURE_GEN_T, GL_TEXTURE_GEN_R,
    GL_TEXTURE_GEN_Q, GL_CLIP_PLANE0, GL_CLIP_PLANE5, GL_POINT_SMOOTH, GL_LINE_SMOOTH, GL_POLYGON_SMOOTH, GL_DITHER,
    GL_COLOR_LOGIC_OP, GL_AUTO_NORMAL, GL_MAP1_VERTEX_3, GL_MAP1_VERTEX_4, GL_MAP1_COLOR_4, GL_MAP1_TEXTURE_COORD_2,
    GL_MAP2_VERTEX_3, GL_MAP2_NORMAL, GL_NEVER, GL_LESS, GL_EQUAL, GL_LEQUAL, GL_GREATER, GL_NOTEQUAL, GL_GEQUAL,
    GL_ALWAYS, GL_ZERO, GL_ONE, GL_SRC_COLOR, GL_ONE_MINUS_SRC_COLOR, GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA,
    GL_DST_ALPHA, GL_DST_COLOR, GL_SRC_ALPHA_SATURATE, GL_CONSTANT_COLOR, GL_FUNC_ADD, GL_FUNC_SUBTRACT, GL_MIN,
    GL_MAX, GL_FRONT, GL_BACK, GL_FRONT_AND_BACK, GL_CW, GL_CCW, GL_FLAT, GL_SMOOTH, GL_POINT, GL_LINE, GL_FILL,
    GL_MODELVIEW, GL_PROJECTION, GL_TEXTURE, GL_RGBA, GL_RGB, GL_BGRA, GL_LUMINANCE, GL_ALPHA, GL_INTENSITY,
    GL_LUMINANCE_ALPHA, GL_DEPTH_COMPONENT, GL_STENCIL_INDEX, GL_COLOR_INDEX, GL_RGBA8, GL_RGB5_A1, GL_UNSIGNED_BYTE,
    GL_BYTE, GL_UNSIGNED_SHORT, GL_SHORT, GL_UNSIGNED_INT, GL_INT, GL_FLOAT, GL_DOUBLE, GL_BITMAP,
    GL_UNSIGNED_SHORT_5_6_5, GL_UNSIGNED_INT_8_8_8_8_REV, GL_TEXTURE_MIN_FILTER, GL_TEXTURE_MAG_FILTER,
    GL_TEXTURE_WRAP_S, GL_TEXTURE_WRAP_T, GL_TEXTURE_BASE_LEVEL, GL_TEXTURE_MAX_LEVEL, GL_TEXTURE_MIN_LOD,
    GL_TEXTURE_LOD_BIAS, GL_GENERATE_MIPMAP, GL_TEXTURE_COMPARE_MODE, GL_NEAREST, GL_LINEAR,
    GL_NEAREST_MIPMAP_NEAREST, GL_LINEAR_MIPMAP_LINEAR, GL_REPEAT, GL_CLAMP, GL_CLAMP_TO_EDGE, GL_MIRRORED_REPEAT,
    GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_TEXTURE_ENV_COLOR, GL_MODULATE, GL_DECAL, GL_REPLACE, GL_ADD, GL_COMBINE,
    GL_COMBINE_RGB, GL_SOURCE0_RGB, GL_OPERAND0_RGB, GL_RGB_SCALE, GL_POSITION, GL_AMBIENT, GL_DIFFUSE, GL_SPECULAR,
    GL_SPOT_CUTOFF, GL_SPOT_EXPONENT, GL_SPOT_DIRECTION, GL_CONSTANT_ATTENUATION, GL_QUADRATIC_ATTENUATION,
    GL_SHININESS, GL_EMISSION, GL_AMBIENT_AND_DIFFUSE, GL_LIGHT_MODEL_AMBIENT, GL_LIGHT_MODEL_TWO_SIDE,
    GL_LIGHT_MODEL_LOCAL_VIEWER, GL_FOG_MODE, GL_EXP, GL_EXP2, GL_FOG_DENSITY, GL_FOG_START, GL_FOG_END,
    GL_FOG_COLOR, GL_KEEP, GL_INCR, GL_DECR, GL_INVERT, GL_INCR_WRAP, GL_VERTEX_ARRAY, GL_COLOR_ARRAY,
    GL_NORMAL_ARRAY, GL_TEXTURE_COORD_ARRAY, GL_EDGE_FLAG_ARRAY, GL_COMPILE, GL_COMPILE_AND_EXECUTE, GL_S, GL_T,
    GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR, GL_EYE_LINEAR, GL_SPHERE_MAP, GL_REFLECTION_MAP, GL_OBJECT_PLANE,
    GL_MAX_TEXTURE_SIZE, GL_VIEWPORT, GL_MODELVIEW_MATRIX, GL_PROJECTION_MATRIX, GL_CURRENT_COLOR,
    GL_MAX_LIGHTS, GL_MAX_MODELVIEW_STACK_DEPTH, GL_MAX_VIEWPORT_DIMS, GL_SCISSOR_BOX, GL_LINE_WIDTH_RANGE,
    GL_UNPACK_ALIGNMENT, GL_PACK_ALIGNMENT, GL_UNPACK_ROW_LENGTH, GL_VENDOR, GL_RENDERER, GL_VERSION,
    GL_EXTENSIONS, GL_C3F_V3F, GL_T2F_C4UB_V3F, GL_T4F_C4F_N3F_V4F, GL_V2F, GL_V3F, GL_N3F_V3F, GL_ACCUM,
    GL_LOAD, GL_RETURN, GL_MULT, GL_TEXTURE0, GL_TEXTURE1, GL_TEXTURE7, GL_ARRAY_BUFFER, GL_ELEMENT_ARRAY_BUFFER,
    GL_STATIC_DRAW, GL_RENDER, GL_SELECT, GL_FEEDBACK, GL_3D_COLOR_TEXTURE, GL_COLOR, GL_DEPTH, GL_NICEST,
    GL_PERSPECTIVE_CORRECTION_HINT, GL_COLOR_BUFFER_BIT, GL_DEPTH_BUFFER_BIT, GL_STENCIL_BUFFER_BIT,
    GL_ACCUM_BUFFER_BIT, GL_ALL_ATTRIB_BITS, GL_FRONT_LEFT, GL_AUX0, GL_NONE,
};

// Client memory every call may read or write; sized for the worst case the Reader allows.
struct ClientMemory {
  // Arrays: up to kArrayVertices vertices at a stride of at most 255 bytes, from an offset < 256.
  std::vector<std::uint8_t> arrays = std::vector<std::uint8_t>(256 + std::size_t(kArrayVertices) * 256 + 64);
  // Pixels: kMaxSide^2 texels of up to 4 doubles-worth (32 bytes) plus row alignment padding.
  std::vector<std::uint8_t> pixels = std::vector<std::uint8_t>(std::size_t(kMaxSide) * (kMaxSide * 32 + 8) + 64);
  std::vector<std::uint8_t> indices = std::vector<std::uint8_t>(std::size_t(kArrayVertices) * 4);
  std::vector<GLuint> names = std::vector<GLuint>(kMaxSide);
  std::vector<GLfloat> floats = std::vector<GLfloat>(1024);
  std::vector<GLuint> select = std::vector<GLuint>(256);
  std::vector<GLfloat> feedback = std::vector<GLfloat>(1024);
};

void fill(ClientMemory& memory) {
  for (std::size_t i = 0; i < memory.arrays.size(); i += 4) {
    float f = (float(i % 251) - 125.0f) / 25.0f;
    if (i % 97 == 0) f = std::numeric_limits<float>::quiet_NaN();
    if (i % 89 == 0) f = 1e30f;
    std::memcpy(&memory.arrays[i], &f, 4);
  }
  for (std::size_t i = 0; i < memory.pixels.size(); ++i) memory.pixels[i] = std::uint8_t(i * 31 + 7);
  // Indices are below kArrayVertices however they are read: u8, u16 or u32 little-endian.
  for (std::size_t i = 0; i < memory.indices.size(); i += 4) {
    memory.indices[i] = std::uint8_t(i * 13);
    memory.indices[i + 1] = std::uint8_t(i & 1);
    memory.indices[i + 2] = 0;
    memory.indices[i + 3] = 0;
  }
  // Argument vectors: mostly ordinary values, with NaN, infinities and huge values at offsets the
  // ops can pick.
  constexpr float kSpecial[] = {std::numeric_limits<float>::quiet_NaN(), std::numeric_limits<float>::infinity(),
                                -std::numeric_limits<float>::infinity(), 1e30f, -1e30f, 0.0f, 1e-30f, 128.0f};
  for (std::size_t i = 0; i < memory.floats.size(); ++i)
    memory.floats[i] = i % 61 < 8 && i >= 256 ? kSpecial[i % 61] : float(int(i % 37) - 18) / 4.0f;
}

const void* arrayPointer(Reader& in, ClientMemory& memory) { return memory.arrays.data() + in.byte(); }

void runOp(Reader& in, ClientMemory& m) {
  float* f = m.floats.data() + in.byte() % 512;  // 512 floats of argument vectors
  switch (in.byte() % 96) {
    case 0: CALL(glClear, GLbitfield(in.anyInt())); break;
    case 1: CALL(glClearColor, in.anyFloat(), in.anyFloat(), in.anyFloat(), in.anyFloat()); break;
    case 2: CALL(glBegin, in.enumeration()); break;
    case 3: CALL(glEnd); break;
    case 4:
    case 5:
    case 6: CALL(glVertex3f, in.anyFloat(), in.anyFloat(), in.anyFloat()); break;
    case 7: CALL(glVertex4f, in.anyFloat(), in.anyFloat(), in.anyFloat(), in.anyFloat()); break;
    case 8: CALL(glVertex2f, in.anyFloat(), in.anyFloat()); break;
    case 9: CALL(glColor4f, in.anyFloat(), in.anyFloat(), in.anyFloat(), in.anyFloat()); break;
    case 10: CALL(glNormal3f, in.anyFloat(), in.anyFloat(), in.anyFloat()); break;
    case 11: CALL(glTexCoord2f, in.anyFloat(), in.anyFloat()); break;
    case 12: CALL(glTexCoord4f, in.anyFloat(), in.anyFloat(), in.anyFloat(), in.anyFloat()); break;
    case 13: CALL(glEnable, in.enumeration()); break;
    case 14: CALL(glDisable, in.enumeration()); break;
    case 15: CALL(glViewport, in.anyInt(), in.anyInt(), in.size(), in.size()); break;
    case 16: CALL(glScissor, in.anyInt(), in.anyInt(), in.size(), in.size()); break;
    case 17: CALL(glDepthRange, in.anyFloat(), in.anyFloat()); break;
    case 18: CALL(glLineWidth, in.anyFloat()); break;
    case 19: CALL(glPointSize, in.anyFloat()); break;
    case 20: CALL(glLineStipple, in.anyInt(), GLushort(in.u32())); break;
    case 21: CALL(glPolygonStipple, m.pixels.data() + in.byte()); break;
    case 22: CALL(glPolygonMode, in.enumeration(), in.enumeration()); break;
    case 23: CALL(glPolygonOffset, in.anyFloat(), in.anyFloat()); break;
    case 24: CALL(glCullFace, in.enumeration()); break;
    case 25: CALL(glFrontFace, in.enumeration()); break;
    case 26: CALL(glShadeModel, in.enumeration()); break;
    case 27: CALL(glMatrixMode, in.enumeration()); break;
    case 28: CALL(glLoadIdentity); break;
    case 29: CALL(glLoadMatrixf, f); break;
    case 30: CALL(glMultMatrixf, f); break;
    case 31: CALL(glPushMatrix); break;
    case 32: CALL(glPopMatrix); break;
    case 33: CALL(glOrtho, in.anyFloat(), in.anyFloat(), in.anyFloat(), in.anyFloat(), in.anyFloat(), in.anyFloat()); break;
    case 34: CALL(glFrustum, in.anyFloat(), in.anyFloat(), in.anyFloat(), in.anyFloat(), in.anyFloat(), in.anyFloat()); break;
    case 35: CALL(glRotatef, in.anyFloat(), in.anyFloat(), in.anyFloat(), in.anyFloat()); break;
    case 36: CALL(glTranslatef, in.anyFloat(), in.anyFloat(), in.anyFloat()); break;
    case 37: CALL(glScalef, in.anyFloat(), in.anyFloat(), in.anyFloat()); break;
    case 38: CALL(glPushAttrib, GLbitfield(in.anyInt())); break;
    case 39: CALL(glPopAttrib); break;
    case 40: CALL(glBlendFunc, in.enumeration(), in.enumeration()); break;
    case 41: CALL(glBlendEquation, in.enumeration()); break;
    case 42: CALL(glDepthFunc, in.enumeration()); break;
    case 43: CALL(glColorMask, in.byte() & 1, in.byte() & 1, in.byte() & 1, in.byte() & 1); break;
    case 44: CALL(glStencilFunc, in.enumeration(), in.anyInt(), GLuint(in.anyInt())); break;
    case 45: CALL(glStencilOp, in.enumeration(), in.enumeration(), in.enumeration()); break;
    case 46: CALL(glAlphaFunc, in.enumeration(), in.anyFloat()); break;
    case 47: CALL(glLogicOp, in.enumeration()); break;
    case 48: CALL(glLightfv, in.enumeration(), in.enumeration(), f); break;
    case 49: CALL(glLightModelfv, in.enumeration(), f); break;
    case 50: CALL(glMaterialfv, in.enumeration(), in.enumeration(), f); break;
    case 51: CALL(glColorMaterial, in.enumeration(), in.enumeration()); break;
    case 52: CALL(glFogfv, in.enumeration(), f); break;
    case 53: CALL(glTexGeni, in.enumeration(), in.enumeration(), GLint(in.enumeration())); break;
    case 54: CALL(glTexGenfv, in.enumeration(), in.enumeration(), f); break;
    case 55: {
      double plane[4] = {in.anyFloat(), in.anyFloat(), in.anyFloat(), in.anyFloat()};
      CALL(glClipPlane, in.enumeration(), plane);
      break;
    }
    case 56: {
      GLsizei n = in.side();
      CALL(glGenTextures, n, m.names.data());
      break;
    }
    case 57: {
      for (GLuint& name : m.names) name = in.byte() % 8;
      CALL(glDeleteTextures, in.side(), m.names.data());
      break;
    }
    case 58: CALL(glBindTexture, in.enumeration(), GLuint(in.byte() % 8)); break;
    case 59:
    case 60: {
      GLenum target = in.enumeration();
      GLint level = in.anyInt(), internal = in.anyInt();
      GLsizei w = in.side(), h = in.side();
      GLint border = in.byte() % 4 == 0 ? in.anyInt() : 0;
      GLenum format = in.enumeration(), type = in.enumeration();
      const void* pixels = in.byte() % 8 == 0 ? nullptr : m.pixels.data();
      CALL(glTexImage2D, target, level, internal, w, h, border, format, type, pixels);
      break;
    }
    case 61: {
      GLenum target = in.enumeration();
      GLint level = in.anyInt(), internal = in.anyInt();
      GLsizei w = in.side();
      GLenum format = in.enumeration(), type = in.enumeration();
      CALL(glTexImage1D, target, level, internal, w, 0, format, type, m.pixels.data());
      break;
    }
    case 62: {
      GLenum target = in.enumeration();
      GLint level = in.anyInt(), x = in.anyInt(), y = in.anyInt();
      GLsizei w = in.side(), h = in.side();
      GLenum format = in.enumeration(), type = in.enumeration();
      CALL(glTexSubImage2D, target, level, x, y, w, h, format, type, m.pixels.data());
      break;
    }
    case 63: {
      GLenum target = in.enumeration();
      GLint level = in.anyInt(), internal = in.anyInt(), x = in.anyInt(), y = in.anyInt();
      GLsizei w = in.size(), h = in.size();
      CALL(glCopyTexImage2D, target, level, internal, x, y, w, h, 0);
      break;
    }
    case 64: {
      GLenum target = in.enumeration();
      GLint level = in.anyInt(), xo = in.anyInt(), yo = in.anyInt(), x = in.anyInt(), y = in.anyInt();
      GLsizei w = in.size(), h = in.size();
      CALL(glCopyTexSubImage2D, target, level, xo, yo, x, y, w, h);
      break;
    }
    case 65: CALL(glTexParameteri, in.enumeration(), in.enumeration(), in.anyInt()); break;
    case 66: CALL(glTexParameterf, in.enumeration(), in.enumeration(), in.anyFloat()); break;
    case 67: CALL(glTexEnvi, in.enumeration(), in.enumeration(), in.anyInt()); break;
    case 68: CALL(glTexEnvfv, in.enumeration(), in.enumeration(), f); break;
    case 69: {
      // Only the alignments: a row length or skip would make GL read past the client buffer,
      // which is the caller's bug. Invalid alignments (3, 0, -1) must be rejected.
      GLenum pname = in.byte() & 1 ? GL_UNPACK_ALIGNMENT : GL_PACK_ALIGNMENT;
      CALL(glPixelStorei, pname, in.byte() % 10 - 1);
      break;
    }
    case 70: {
      GLint x = in.anyInt(), y = in.anyInt();
      GLsizei w = in.side(), h = in.side();
      GLenum format = in.enumeration(), type = in.enumeration();
      CALL(glReadPixels, x, y, w, h, format, type, m.pixels.data());
      break;
    }
    case 71: {
      GLsizei w = in.side(), h = in.side();
      GLenum format = in.enumeration(), type = in.enumeration();
      CALL(glDrawPixels, w, h, format, type, m.pixels.data());
      break;
    }
    case 72: CALL(glCopyPixels, in.anyInt(), in.anyInt(), in.size(), in.size(), in.enumeration()); break;
    case 73: CALL(glRasterPos4f, in.anyFloat(), in.anyFloat(), in.anyFloat(), in.anyFloat()); break;
    case 74: {
      GLsizei w = in.side(), h = in.side();
      CALL(glBitmap, w, h, in.anyFloat(), in.anyFloat(), in.anyFloat(), in.anyFloat(), m.pixels.data());
      break;
    }
    case 75: CALL(glPixelZoom, in.anyFloat(), in.anyFloat()); break;
    case 76: {
      GLint size = in.byte() % 6;
      GLenum type = in.enumeration();
      GLsizei stride = GLsizei(in.byte()) - (in.byte() == 0 ? 8 : 0);
      CALL(glVertexPointer, size, type, stride, arrayPointer(in, m));
      break;
    }
    case 77: {
      GLint size = in.byte() % 6;
      GLenum type = in.enumeration();
      GLsizei stride = in.byte();
      CALL(glColorPointer, size, type, stride, arrayPointer(in, m));
      break;
    }
    case 78: {
      GLenum type = in.enumeration();
      GLsizei stride = in.byte();
      CALL(glNormalPointer, type, stride, arrayPointer(in, m));
      break;
    }
    case 79: {
      GLint size = in.byte() % 6;
      GLenum type = in.enumeration();
      GLsizei stride = in.byte();
      CALL(glTexCoordPointer, size, type, stride, arrayPointer(in, m));
      break;
    }
    case 80: {
      GLenum format = in.enumeration();
      GLsizei stride = in.byte();
      CALL(glInterleavedArrays, format, stride, arrayPointer(in, m));
      break;
    }
    case 81: CALL(glEnableClientState, in.enumeration()); break;
    case 82: CALL(glDisableClientState, in.enumeration()); break;
    case 83:
    case 84: {
      GLenum mode = in.enumeration();
      GLint first = in.arrayCount();
      GLsizei count = in.arrayCount();
      CALL(glDrawArrays, mode, first, count);
      break;
    }
    case 85: {
      GLenum mode = in.enumeration();
      GLsizei count = in.arrayCount();
      GLenum type = in.enumeration();
      CALL(glDrawElements, mode, count, type, m.indices.data() + 4 * (in.byte() % 16));
      break;
    }
    case 86: {
      GLenum mode = in.enumeration();
      GLuint start = GLuint(in.anyInt()), end = GLuint(in.anyInt());
      GLsizei count = in.arrayCount();
      GLenum type = in.enumeration();
      CALL(glDrawRangeElements, mode, start, end, count, type, m.indices.data());
      break;
    }
    case 87: CALL(glArrayElement, in.arrayCount() & 0x1ff); break;
    case 88: CALL(glNewList, GLuint(in.anyInt()), in.enumeration()); break;
    case 89: CALL(glEndList); break;
    case 90: CALL(glCallList, GLuint(in.anyInt())); break;
    case 91: {
      GLsizei n = in.side();
      GLenum type = in.enumeration();
      CALL(glCallLists, n, type, m.indices.data());
      break;
    }
    case 92: {
      GLuint list = GLuint(in.anyInt());
      CALL(glDeleteLists, list, in.size());
      if (gl.glGenLists) (void)gl.glGenLists(in.size());
      CALL(glListBase, GLuint(in.anyInt()));
      break;
    }
    case 93: {
      // Results land in client memory large enough for any query (16 values at most).
      GLenum pname = in.enumeration();
      CALL(glGetIntegerv, pname, reinterpret_cast<GLint*>(m.feedback.data()));
      CALL(glGetFloatv, in.enumeration(), m.feedback.data());
      if (gl.glGetString) (void)gl.glGetString(in.enumeration());
      if (gl.glIsEnabled) (void)gl.glIsEnabled(in.enumeration());
      break;
    }
    case 94: {
      // Evaluators: order and stride small enough that the control points stay inside floats.
      GLenum target = in.enumeration();
      GLint stride = in.byte() % 20 - 2, order = in.byte() % 12 - 1;
      CALL(glMap1f, target, in.anyFloat(), in.anyFloat(), stride, order, m.floats.data());
      GLint ustride = in.byte() % 20 - 2, uorder = in.byte() % 8 - 1, vstride = in.byte() % 40 - 2,
            vorder = in.byte() % 8 - 1;
      CALL(glMap2f, in.enumeration(), in.anyFloat(), in.anyFloat(), ustride, uorder, in.anyFloat(), in.anyFloat(),
           vstride, vorder, m.floats.data());
      GLint n = in.byte() % 40 - 4;
      CALL(glMapGrid1f, n, in.anyFloat(), in.anyFloat());
      CALL(glMapGrid2f, n, in.anyFloat(), in.anyFloat(), n, in.anyFloat(), in.anyFloat());
      CALL(glEvalCoord1f, in.anyFloat());
      CALL(glEvalCoord2f, in.anyFloat(), in.anyFloat());
      GLint i1 = in.byte() % 48 - 4, i2 = in.byte() % 48 - 4;
      CALL(glEvalMesh1, in.enumeration(), i1, i2);
      CALL(glEvalMesh2, in.enumeration(), i1, i2, i2, i1);
      break;
    }
    default: {
      switch (in.byte() % 12) {
        case 0: CALL(glRectf, in.anyFloat(), in.anyFloat(), in.anyFloat(), in.anyFloat()); break;
        case 1: CALL(glAccum, in.enumeration(), in.anyFloat()); break;
        case 2: CALL(glActiveTexture, in.enumeration()); break;
        case 3: CALL(glClientActiveTexture, in.enumeration()); break;
        case 4: CALL(glMultiTexCoord2f, in.enumeration(), in.anyFloat(), in.anyFloat()); break;
        case 5: CALL(glSelectBuffer, GLsizei(m.select.size()) - in.byte() % 2 * 300, m.select.data()); break;
        case 6: CALL(glFeedbackBuffer, GLsizei(m.feedback.size()) - in.byte() % 2 * 2000, in.enumeration(), m.feedback.data()); break;
        case 7:
          if (gl.glRenderMode) (void)gl.glRenderMode(in.enumeration());
          CALL(glInitNames);
          break;
        case 8:
          CALL(glPushName, GLuint(in.anyInt()));
          CALL(glLoadName, GLuint(in.anyInt()));
          CALL(glPopName);
          break;
        case 9: CALL(glBlendColor, in.anyFloat(), in.anyFloat(), in.anyFloat(), in.anyFloat()); break;
        case 10: CALL(glHint, in.enumeration(), in.enumeration()); break;
        case 11: {
          CALL(glClearDepth, in.anyFloat());
          CALL(glClearStencil, in.anyInt());
          CALL(glStencilMask, GLuint(in.anyInt()));
          CALL(glDepthMask, in.byte() & 1);
          CALL(glEdgeFlag, in.byte() & 1);
          CALL(glColor3ub, in.byte(), in.byte(), in.byte());
          break;
        }
      }
      break;
    }
  }
  if (gl.glGetError) (void)gl.glGetError();
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  void* library = glint::fuzz::openLibraryForFuzzing(GLINT_FUZZ_GL_LIBRARY, "gl_fuzzer");
#define GLINT_FUZZ_LOAD(name) gl.name = reinterpret_cast<decltype(gl.name)>(dlsym(library, #name));
  GLINT_FUZZ_GL_FUNCTIONS(GLINT_FUZZ_LOAD)
#undef GLINT_FUZZ_LOAD
  glint::fuzz::requireOsmesa(gl.OSMesaCreateContextExt && gl.OSMesaMakeCurrent && gl.OSMesaDestroyContext && gl.glGetError,
                             "gl_fuzzer");
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  Reader in(data, size, kEnums);
  std::uint8_t config = in.byte();
  GLint depthBits = glint::fuzz::depthBitsOf(config);
  GLint stencilBits = glint::fuzz::stencilBitsOf(config);
  GLint accumBits = config & 8 ? 16 : 0;
  int width = 1 + in.byte() % kMaxSide, height = 1 + in.byte() % kMaxSide;
  OSMesaContext context = gl.OSMesaCreateContextExt(OSMESA_RGBA, depthBits, stencilBits, accumBits, nullptr);
  if (context == nullptr) return 0;
  // Exactly the drawable: AddressSanitizer reports any write past it.
  std::vector<std::uint8_t> drawable(std::size_t(width) * height * 4);
  if (!gl.OSMesaMakeCurrent(context, drawable.data(), GL_UNSIGNED_BYTE, width, height)) std::abort();
  ClientMemory memory;
  fill(memory);
  // Every client array points at valid memory from the start, so enabling an array whose pointer
  // the program never set is not a harness bug (in GL it would read through a null pointer).
  const void* arrays = memory.arrays.data();
  CALL(glVertexPointer, 4, GL_FLOAT, 0, arrays);
  CALL(glColorPointer, 4, GL_FLOAT, 0, arrays);
  CALL(glNormalPointer, GL_FLOAT, 0, arrays);
  CALL(glEdgeFlagPointer, 0, arrays);
  CALL(glIndexPointer, GL_FLOAT, 0, arrays);
  CALL(glSecondaryColorPointer, 3, GL_FLOAT, 0, arrays);
  CALL(glFogCoordPointer, GL_FLOAT, 0, arrays);
  for (int unit = 7; unit >= 0; --unit) {
    CALL(glClientActiveTexture, GLenum(GL_TEXTURE0 + unit));
    CALL(glTexCoordPointer, 4, GL_FLOAT, 0, arrays);
  }
  (void)gl.glGetError();
  for (int op = 0; op < kMaxOps && !in.done(); ++op) runOp(in, memory);

  // The context must still be usable: leave any display list and Begin/End, then draw and read.
  CALL(glEndList);
  CALL(glEnd);
  if (gl.glRenderMode) (void)gl.glRenderMode(GL_RENDER);
  while (gl.glGetError() != GL_NO_ERROR) {
  }
  CALL(glFinish);
  std::vector<std::uint8_t> pixels(std::size_t(width) * height * 4);
  CALL(glPixelStorei, GL_PACK_ALIGNMENT, 1);
  CALL(glReadPixels, 0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, pixels.data());
  gl.OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
  gl.OSMesaDestroyContext(context);
  return 0;
}
