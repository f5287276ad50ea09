// The OSMesa C ABI (Debian's GL/osmesa.h): contexts, binding a user buffer, and copying glint's
// internal RGBA8 framebuffer into that buffer in the user's format at glFinish / glFlush and when
// the context is released or replaced (the points where Mesa's buffer shows the rendering; a
// program reading it at other times sees the previous frame with both), and the buffer's contents
// into glint's framebuffer when it is bound, so a program that draws without clearing sees what
// it put there.
// Also glFinish, glFlush and OSMesaGetProcAddress's consumer side, and the frame ends of the
// drop-in's inspection outputs (GLINT_TRACE_PIXEL, GLINT_DUMP, GLINT_STATS; debug_output.h):
// each glFinish / glFlush ends a frame, and so does releasing or destroying a context that drew.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstring>

#include "gl/context.h"
#include "gl/debug_output.h"
#include "gl/shader_state.h"

struct osmesa_context {
  // Declared first so that it outlives the Device it observes.
  std::unique_ptr<glint::gl::DebugOutput> debug;  // null unless an inspection variable is set
  glint::gl::GlContext gl;
};

namespace glint::gl {

// Defined in proc_table.cpp.
OSMESAproc lookupProc(const char* name);

namespace {

int bytesPerUserPixel(GLenum format, GLenum type) {
  int channels = (format == OSMESA_RGB || format == OSMESA_BGR) ? 3 : 4;
  if (format == OSMESA_RGB_565) return 2;
  if (type == GL_FLOAT) return channels * 4;
  if (type == GL_UNSIGNED_SHORT) return channels * 2;
  return channels;
}

// Channel order of the user's pixel as indices into RGBA.
int channelOrder(GLenum format, int* order) {
  switch (format) {
    case OSMESA_RGBA: order[0] = 0, order[1] = 1, order[2] = 2, order[3] = 3; return 4;
    case OSMESA_BGRA: order[0] = 2, order[1] = 1, order[2] = 0, order[3] = 3; return 4;
    case OSMESA_ARGB: order[0] = 3, order[1] = 0, order[2] = 1, order[3] = 2; return 4;
    case OSMESA_RGB: order[0] = 0, order[1] = 1, order[2] = 2; return 3;
    case OSMESA_BGR: order[0] = 2, order[1] = 1, order[2] = 0; return 3;
    default: return 0;
  }
}

osmesa_context* osmesaOf(GlContext& c) {
  return reinterpret_cast<osmesa_context*>(reinterpret_cast<char*>(&c) - offsetof(osmesa_context, gl));
}

uint8_t* userRow(const OsmesaBinding& b, int y) {
  int rowLength = b.rowLength > 0 ? b.rowLength : b.width;
  int row = b.yUp ? y : b.height - 1 - y;
  return static_cast<uint8_t*>(b.buffer) + size_t(row) * size_t(rowLength) * bytesPerUserPixel(b.format, b.type);
}

void copyToUser(GlContext& c) {
  const OsmesaBinding& b = c.osmesa;
  if (!b.buffer || !c.defaultFramebuffer) return;
  const glint::Image* img = c.defaultFramebuffer->color(0);
  int order[4];
  int n = channelOrder(b.format, order);
  for (int y = 0; y < b.height; ++y) {
    const uint8_t* src = img->row<uint8_t>(y);
    uint8_t* dst = userRow(b, y);
    if (b.format == OSMESA_RGB_565) {
      auto* d = reinterpret_cast<uint16_t*>(dst);
      for (int x = 0; x < b.width; ++x) {
        const uint8_t* p = src + 4 * x;
        d[x] = uint16_t(((p[0] * 31 + 127) / 255) << 11 | ((p[1] * 63 + 127) / 255) << 5 | ((p[2] * 31 + 127) / 255));
      }
    } else if (b.type == GL_FLOAT) {
      auto* d = reinterpret_cast<float*>(dst);
      for (int x = 0; x < b.width; ++x)
        for (int k = 0; k < n; ++k) d[x * n + k] = src[4 * x + order[k]] / 255.0f;
    } else if (b.type == GL_UNSIGNED_SHORT) {
      auto* d = reinterpret_cast<uint16_t*>(dst);
      for (int x = 0; x < b.width; ++x)
        for (int k = 0; k < n; ++k) d[x * n + k] = uint16_t(src[4 * x + order[k]] * 257);
    } else if (b.format == OSMESA_RGBA) {
      std::memcpy(dst, src, size_t(b.width) * 4);
    } else {
      for (int x = 0; x < b.width; ++x)
        for (int k = 0; k < n; ++k) dst[x * n + k] = src[4 * x + order[k]];
    }
  }
}

uint8_t unormFromFloat(float f) { return uint8_t(std::lround(std::clamp(f, 0.0f, 1.0f) * 255.0f)); }

void copyFromUser(GlContext& c) {
  const OsmesaBinding& b = c.osmesa;
  if (!b.buffer || !c.defaultFramebuffer) return;
  glint::Image* img = c.defaultFramebuffer->color(0);
  int order[4] = {0, 1, 2, 3};
  int n = channelOrder(b.format, order);
  for (int y = 0; y < b.height; ++y) {
    uint8_t* dst = img->row<uint8_t>(y);
    const uint8_t* src = userRow(b, y);
    for (int x = 0; x < b.width; ++x) {
      uint8_t* p = dst + 4 * x;
      p[3] = 255;
      if (b.format == OSMESA_RGB_565) {
        uint16_t v = reinterpret_cast<const uint16_t*>(src)[x];
        p[0] = uint8_t(((v >> 11) & 31) * 255 / 31);
        p[1] = uint8_t(((v >> 5) & 63) * 255 / 63);
        p[2] = uint8_t((v & 31) * 255 / 31);
      } else if (b.type == GL_FLOAT) {
        for (int k = 0; k < n; ++k) p[order[k]] = unormFromFloat(reinterpret_cast<const float*>(src)[x * n + k]);
      } else if (b.type == GL_UNSIGNED_SHORT) {
        for (int k = 0; k < n; ++k) p[order[k]] = uint8_t(reinterpret_cast<const uint16_t*>(src)[x * n + k] >> 8);
      } else {
        for (int k = 0; k < n; ++k) p[order[k]] = src[x * n + k];
      }
    }
  }
}

// Depth and stencil the way Mesa's gallium OSMesa picks them (so GL_DEPTH_BITS etc. agree).
void chooseBits(int depthBits, int stencilBits, int* depthOut, int* stencilOut) {
  *stencilOut = stencilBits > 0 ? 8 : 0;
  if (depthBits <= 0) *depthOut = 0;
  else if (stencilBits > 0 || depthBits > 16) *depthOut = depthBits > 24 ? (stencilBits > 0 ? 24 : 32) : 24;
  else *depthOut = 16;
}

OSMesaContext createContext(GLenum format, int depthBits, int stencilBits, int accumBits, OSMesaContext share) {
  switch (format) {
    case OSMESA_RGBA: case OSMESA_BGRA: case OSMESA_ARGB: case OSMESA_RGB: case OSMESA_BGR: case OSMESA_RGB_565: break;
    default: return nullptr;
  }
  auto* ctx = new osmesa_context;
  GlContext& c = ctx->gl;
  c.osmesa.format = format;
  chooseBits(depthBits, stencilBits, &c.osmesa.depthBits, &c.osmesa.stencilBits);
  c.osmesa.accumBits = accumBits > 0 ? 16 : 0;
  c.shared = share ? share->gl.shared : std::make_shared<SharedObjects>();
  c.device = std::make_unique<glint::Device>();
  ctx->debug = createDebugOutput();
  if (ctx->debug) ctx->debug->attach(c);
  return ctx;
}

// The end of a frame: glFinish / glFlush (explicit), or releasing the context.
void endFrame(GlContext& c, bool explicitEnd) {
  flushRendering(c);
  copyToUser(c);
  if (DebugOutput* debug = osmesaOf(c)->debug.get()) debug->endFrame(c, explicitEnd);
}

}  // namespace

void syncUserBuffer(GlContext& c) { endFrame(c, false); }

}  // namespace glint::gl

using namespace glint::gl;

GLINT_GL_API OSMesaContext GLAPIENTRY OSMesaCreateContext(GLenum format, OSMesaContext sharelist) {
  return createContext(format, 16, 8, 16, sharelist);
}

GLINT_GL_API OSMesaContext GLAPIENTRY OSMesaCreateContextExt(GLenum format, GLint depthBits, GLint stencilBits,
                                                             GLint accumBits, OSMesaContext sharelist) {
  return createContext(format, depthBits, stencilBits, accumBits, sharelist);
}

GLINT_GL_API OSMesaContext GLAPIENTRY OSMesaCreateContextAttribs(const int* attribList, OSMesaContext sharelist) {
  GLenum format = OSMESA_RGBA;
  int depth = 0, stencil = 0, accum = 0, major = 1, minor = 0;
  int profile = OSMESA_COMPAT_PROFILE;
  for (const int* a = attribList; a && a[0]; a += 2) {
    switch (a[0]) {
      case OSMESA_FORMAT: format = GLenum(a[1]); break;
      case OSMESA_DEPTH_BITS: depth = a[1]; break;
      case OSMESA_STENCIL_BITS: stencil = a[1]; break;
      case OSMESA_ACCUM_BITS: accum = a[1]; break;
      case OSMESA_PROFILE: profile = a[1]; break;
      case OSMESA_CONTEXT_MAJOR_VERSION: major = a[1]; break;
      case OSMESA_CONTEXT_MINOR_VERSION: minor = a[1]; break;
      default: return nullptr;
    }
  }
  // Compatibility contexts up to GL 2.1; core profiles 3.1-4.5 get the GL 2.1 shader entry
  // points plus vertex array objects (shader_*.cpp, docs/GLSL.md says what is missing).
  const int version = major * 10 + minor;
  if (profile == OSMESA_COMPAT_PROFILE ? version > 21 : (profile != OSMESA_CORE_PROFILE || version < 31 || version > 45))
    return nullptr;
  OSMesaContext ctx = createContext(format, depth, stencil, accum, sharelist);
  if (ctx && profile == OSMESA_CORE_PROFILE) markCoreProfile(ctx->gl, major, minor);
  return ctx;
}

GLINT_GL_API void GLAPIENTRY OSMesaDestroyContext(OSMesaContext ctx) {
  if (!ctx) return;
  if (currentContext() == &ctx->gl) {
    syncUserBuffer(ctx->gl);
    setCurrentContext(nullptr);
  } else {
    flushRendering(ctx->gl);
  }
  delete ctx;
}

GLINT_GL_API GLboolean GLAPIENTRY OSMesaMakeCurrent(OSMesaContext ctx, void* buffer, GLenum type, GLsizei width,
                                                    GLsizei height) {
  if (GlContext* old = currentContext(); old && (!ctx || old != &ctx->gl)) syncUserBuffer(*old);
  if (!ctx) {
    setCurrentContext(nullptr);
    return GL_TRUE;
  }
  GlContext& c = ctx->gl;
  if (!buffer || width < 1 || height < 1 || width > kMaxFramebufferSize || height > kMaxFramebufferSize)
    return GL_FALSE;
  bool typeOk = c.osmesa.format == OSMESA_RGB_565
                    ? (type == GL_UNSIGNED_SHORT_5_6_5 || type == GL_UNSIGNED_BYTE)
                    : (type == GL_UNSIGNED_BYTE || type == GL_FLOAT || type == GL_UNSIGNED_SHORT);
  if (!typeOk) return GL_FALSE;
  if (currentContext() == &c) syncUserBuffer(c);
  flushRendering(c);
  bool resized = !c.defaultFramebuffer || c.defaultFramebuffer->width() != width ||
                 c.defaultFramebuffer->height() != height;
  c.osmesa.buffer = buffer;
  c.osmesa.type = type;
  c.osmesa.width = width;
  c.osmesa.height = height;
  if (resized) {
    c.defaultFramebuffer = glint::Framebuffer::create(
        width, height, glint::Format::RGBA8, c.osmesa.depthBits > 0, c.osmesa.stencilBits > 0,
        c.osmesa.depthBits > 24 ? glint::Format::Depth32F : glint::Format::Depth24);
    c.drawSerial = 0;
    if (ctx->debug) ctx->debug->attach(c);
  }
  copyFromUser(c);
  // The viewport and scissor box start as the window's size when the context is first made
  // current (section 2.11.1).
  if (!c.everMadeCurrent) {
    c.everMadeCurrent = true;
    c.s.viewport = {0, 0, width, height, 0.0, 1.0};
    c.s.scissor.x = c.s.scissor.y = 0;
    c.s.scissor.width = width;
    c.s.scissor.height = height;
  }
  ++c.stateSerial;
  setCurrentContext(&c);
  return GL_TRUE;
}

GLINT_GL_API OSMesaContext GLAPIENTRY OSMesaGetCurrentContext(void) {
  GlContext* c = currentContext();
  return c ? reinterpret_cast<OSMesaContext>(reinterpret_cast<char*>(c) - offsetof(osmesa_context, gl)) : nullptr;
}

GLINT_GL_API void GLAPIENTRY OSMesaPixelStore(GLint pname, GLint value) {
  GlContext* c = currentContext();
  if (!c) return;
  switch (pname) {
    case OSMESA_ROW_LENGTH:
      if (value < 0) return setError(*c, GL_INVALID_VALUE);
      flushRendering(*c);
      c->osmesa.rowLength = value;
      break;
    case OSMESA_Y_UP:
      flushRendering(*c);
      c->osmesa.yUp = value != 0;
      break;
    default: setError(*c, GL_INVALID_ENUM);
  }
}

GLINT_GL_API void GLAPIENTRY OSMesaGetIntegerv(GLint pname, GLint* value) {
  GlContext* c = currentContext();
  if (!value) return;
  switch (pname) {
    case OSMESA_MAX_WIDTH: *value = kMaxFramebufferSize; return;
    case OSMESA_MAX_HEIGHT: *value = kMaxFramebufferSize; return;
    default: break;
  }
  if (!c) return;
  switch (pname) {
    case OSMESA_WIDTH: *value = c->osmesa.width; break;
    case OSMESA_HEIGHT: *value = c->osmesa.height; break;
    case OSMESA_FORMAT: *value = GLint(c->osmesa.format); break;
    case OSMESA_TYPE: *value = GLint(c->osmesa.type); break;
    case OSMESA_ROW_LENGTH: *value = c->osmesa.rowLength; break;
    case OSMESA_Y_UP: *value = c->osmesa.yUp ? 1 : 0; break;
    default: setError(*c, GL_INVALID_ENUM);
  }
}

GLINT_GL_API GLboolean GLAPIENTRY OSMesaGetDepthBuffer(OSMesaContext ctx, GLint* width, GLint* height,
                                                       GLint* bytesPerValue, void** buffer) {
  glint::Image* depth = ctx && ctx->gl.defaultFramebuffer ? ctx->gl.defaultFramebuffer->depth() : nullptr;
  if (!depth) {
    if (width) *width = 0;
    if (height) *height = 0;
    if (bytesPerValue) *bytesPerValue = 0;
    if (buffer) *buffer = nullptr;
    return GL_FALSE;
  }
  flushRendering(ctx->gl);
  if (width) *width = depth->width();
  if (height) *height = depth->height();
  if (bytesPerValue) *bytesPerValue = glint::bytesPerTexel(depth->format());
  if (buffer) *buffer = depth->data();
  return GL_TRUE;
}

GLINT_GL_API GLboolean GLAPIENTRY OSMesaGetColorBuffer(OSMesaContext ctx, GLint* width, GLint* height, GLint* format,
                                                       void** buffer) {
  if (!ctx || !ctx->gl.osmesa.buffer) {
    if (width) *width = 0;
    if (height) *height = 0;
    if (format) *format = 0;
    if (buffer) *buffer = nullptr;
    return GL_FALSE;
  }
  // No copy here: like Mesa, the buffer holds the last frame finished by glFinish / glFlush /
  // releasing the context, not what is still being drawn.
  if (width) *width = ctx->gl.osmesa.width;
  if (height) *height = ctx->gl.osmesa.height;
  if (format) *format = GLint(ctx->gl.osmesa.format);
  if (buffer) *buffer = ctx->gl.osmesa.buffer;
  return GL_TRUE;
}

GLINT_GL_API OSMESAproc GLAPIENTRY OSMesaGetProcAddress(const char* funcName) {
  return funcName ? lookupProc(funcName) : nullptr;
}

GLINT_GL_API void GLAPIENTRY OSMesaColorClamp(GLboolean enable) {
  if (GlContext* c = currentContext()) c->osmesa.clampColor = enable != GL_FALSE;
}

GLINT_GL_API void GLAPIENTRY OSMesaPostprocess(OSMesaContext osmesa, const char* filter, unsigned enable_value) {}

GLINT_GL_API void GLAPIENTRY glFinish(void) {
  immediate([](GlContext& c) {
    if (c.insideBeginEnd) return setError(c, GL_INVALID_OPERATION);
    endFrame(c, true);
  });
}

GLINT_GL_API void GLAPIENTRY glFlush(void) {
  immediate([](GlContext& c) {
    if (c.insideBeginEnd) return setError(c, GL_INVALID_OPERATION);
    endFrame(c, true);
  });
}
