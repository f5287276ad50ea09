// glBlitFramebuffer (GL 3.0 section 4.3.2): copies a rectangle of the read framebuffer into a
// rectangle of the draw framebuffer's draw buffers, scaled and mirrored as the two rectangles
// say, colour with NEAREST or LINEAR filtering, depth and stencil NEAREST only. Only the pixel
// ownership and scissor tests apply (no masks, blending or other fragment operations). A
// destination pixel whose source lies outside the read buffer is left unchanged (Mesa clips the
// rectangles the same way). Errors and their order follow Mesa's (blit.c). glint has no
// multisampling (fbo.cpp: renderbuffers report their sample count, store one sample), so a
// resolve blit is a copy; the multisample error rules are applied on the reported counts.
// Consumes GlContext (context.h) and the framebuffer object helpers of fbo.cpp (draw.h).
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>

#include "gl/draw.h"

using namespace glint::gl;

namespace {

// The largest sample count of the renderbuffers of framebuffer object `name` (0: window or
// single-sampled).
int framebufferSamples(GlContext& c, GLuint name) {
  if (name == 0) return 0;
  const FramebufferObject& f = *c.framebuffers[name];
  int samples = 0;
  auto add = [&](const FramebufferAttachment& a) {
    if (a.type != GL_RENDERBUFFER) return;
    auto it = c.shared->renderbuffers.find(a.name);
    if (it != c.shared->renderbuffers.end() && it->second) samples = std::max(samples, it->second->samples);
  };
  for (const FramebufferAttachment& a : f.color) add(a);
  add(f.depth);
  add(f.stencil);
  return samples;
}

glint::Vec4 readTexel(const glint::Image& img, int x, int y) {
  if (img.format() == glint::Format::RGBA32F) {
    const float* p = reinterpret_cast<const float*>(img.texel(x, y));
    return {p[0], p[1], p[2], p[3]};
  }
  const uint8_t* p = img.texel(x, y);
  return {p[0] / 255.0f, p[1] / 255.0f, p[2] / 255.0f, p[3] / 255.0f};
}

void writeTexel(glint::Image& img, int x, int y, const glint::Vec4& v) {
  if (img.format() == glint::Format::RGBA32F) {
    float* p = reinterpret_cast<float*>(img.texel(x, y));
    for (int i = 0; i < 4; ++i) p[i] = v[i];
    return;
  }
  uint8_t* p = img.texel(x, y);
  for (int i = 0; i < 4; ++i) p[i] = uint8_t(std::lround(std::clamp(v[i], 0.0f, 1.0f) * 255.0f));
}

// Bilinear filtering of the four texels around (u, v) (texel centres at half integers), clamped
// to the image's edges.
glint::Vec4 bilinear(const glint::Image& img, double u, double v) {
  const double x = u - 0.5, y = v - 0.5;
  const int x0 = int(std::floor(x)), y0 = int(std::floor(y));
  const float fx = float(x - x0), fy = float(y - y0);
  auto at = [&](int i, int j) {
    return readTexel(img, std::clamp(i, 0, img.width() - 1), std::clamp(j, 0, img.height() - 1));
  };
  const glint::Vec4 a = at(x0, y0), b = at(x0 + 1, y0), c = at(x0, y0 + 1), d = at(x0 + 1, y0 + 1);
  glint::Vec4 r;
  for (int i = 0; i < 4; ++i) {
    const float top = a[i] + (b[i] - a[i]) * fx, bottom = c[i] + (d[i] - c[i]) * fx;
    r[i] = top + (bottom - top) * fy;
  }
  return r;
}

struct BlitRect {
  int srcX0, srcY0, srcX1, srcY1, dstX0, dstY0, dstX1, dstY1;
};

// Calls visit(dx, dy, u, v) for every destination pixel inside the draw buffer (`width` x
// `height`) and the scissor box, with (u, v) the source position its centre maps to.
template <class Visit>
void forEachPixel(const GlContext& c, const BlitRect& r, int width, int height, Visit visit) {
  const ScissorBoxState& sc = c.s.scissor;
  int x0 = std::max(std::min(r.dstX0, r.dstX1), 0), x1 = std::min(std::max(r.dstX0, r.dstX1), width);
  int y0 = std::max(std::min(r.dstY0, r.dstY1), 0), y1 = std::min(std::max(r.dstY0, r.dstY1), height);
  if (sc.enabled) {
    x0 = std::max(x0, sc.x);
    y0 = std::max(y0, sc.y);
    x1 = int(std::min<int64_t>(x1, int64_t(sc.x) + sc.width));
    y1 = int(std::min<int64_t>(y1, int64_t(sc.y) + sc.height));
  }
  // In double: the rectangles may span the whole int range.
  const double sx = (double(r.srcX1) - r.srcX0) / (double(r.dstX1) - r.dstX0);
  const double sy = (double(r.srcY1) - r.srcY0) / (double(r.dstY1) - r.dstY0);
  for (int y = y0; y < y1; ++y) {
    const double v = r.srcY0 + (y + 0.5 - r.dstY0) * sy;
    for (int x = x0; x < x1; ++x) visit(x, y, r.srcX0 + (x + 0.5 - r.dstX0) * sx, v);
  }
}

bool inside(const glint::Image& img, double u, double v) {
  return u >= 0.0 && v >= 0.0 && u < img.width() && v < img.height();
}

// Copies depth or stencil texels (same format on both sides) by nearest sampling.
void blitRaw(const GlContext& c, const BlitRect& r, const glint::Image& src, glint::Image& dst, int width, int height) {
  const size_t bytes = size_t(glint::bytesPerTexel(src.format()));
  forEachPixel(c, r, width, height, [&](int x, int y, double u, double v) {
    if (!inside(src, u, v)) return;
    std::memcpy(dst.texel(x, y), src.texel(int(std::floor(u)), int(std::floor(v))), bytes);
  });
}

void touchAttachedTextures(GlContext& c, GLuint name) {
  if (name == 0) return;
  const FramebufferObject& f = *c.framebuffers[name];
  for (const FramebufferAttachment* a : {&f.color[0], &f.color[1], &f.color[2], &f.color[3], &f.color[4], &f.color[5],
                                         &f.color[6], &f.color[7], &f.depth, &f.stencil}) {
    if (a->type != GL_TEXTURE) continue;
    auto it = c.shared->textures.find(a->name);
    if (it != c.shared->textures.end() && it->second) it->second->texture.touch();
  }
}

void blitFramebuffer(GlContext& c, const BlitRect& r, GLbitfield mask, GLenum filter) {
  if (!beginStateChange(c)) return;
  if (framebufferStatus(c, c.boundFramebuffer) != GL_FRAMEBUFFER_COMPLETE ||
      framebufferStatus(c, c.core30.readFramebuffer) != GL_FRAMEBUFFER_COMPLETE)
    return setError(c, GL_INVALID_FRAMEBUFFER_OPERATION);
  if (filter != GL_NEAREST && filter != GL_LINEAR) return setError(c, GL_INVALID_ENUM);
  if (mask & ~GLbitfield(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT)) return setError(c, GL_INVALID_VALUE);
  if ((mask & (GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT)) && filter != GL_NEAREST) return setError(c, GL_INVALID_OPERATION);
  glint::Framebuffer* read = readFramebuffer(c);
  glint::Framebuffer* draw = drawFramebuffer(c);
  if (!read || !draw) return;
  glint::Image* srcColor = (mask & GL_COLOR_BUFFER_BIT) ? readColorImage(c) : nullptr;
  glint::Image* srcDepth = (mask & GL_DEPTH_BUFFER_BIT) ? read->depth() : nullptr;
  glint::Image* srcStencil = (mask & GL_STENCIL_BUFFER_BIT) ? read->stencil() : nullptr;
  glint::Image* dstDepth = srcDepth ? draw->depth() : nullptr;
  glint::Image* dstStencil = srcStencil ? draw->stencil() : nullptr;
  // A buffer missing on either side is silently skipped; present on both, formats must match.
  if (srcDepth && dstDepth && srcDepth->format() != dstDepth->format()) return setError(c, GL_INVALID_OPERATION);
  if (srcStencil && dstStencil && srcStencil->format() != dstStencil->format()) return setError(c, GL_INVALID_OPERATION);
  const int readSamples = framebufferSamples(c, c.core30.readFramebuffer);
  const int drawSamples = framebufferSamples(c, c.boundFramebuffer);
  if (drawSamples > 0 && readSamples > 0 && readSamples != drawSamples) return setError(c, GL_INVALID_OPERATION);
  if (readSamples > 0 && (r.srcX0 != r.dstX0 || r.srcY0 != r.dstY0 || r.srcX1 != r.dstX1 || r.srcY1 != r.dstY1))
    return setError(c, GL_INVALID_OPERATION);
  if (r.srcX0 == r.srcX1 || r.srcY0 == r.srcY1 || r.dstX0 == r.dstX1 || r.dstY0 == r.dstY1) return;

  flushRendering(c);
  const int width = draw->width(), height = draw->height();
  if (srcColor) {
    const glint::Image src = *srcColor;  // the source may be one of the destinations
    std::array<glint::Image*, glint::kMaxColorAttachments> targets{};
    const bool window = c.boundFramebuffer == 0;
    for (int i = 0; i < glint::kMaxColorAttachments; ++i)
      targets[size_t(i)] = window && (i > 0 || c.s.colorBuffer.drawBuffer == GL_NONE) ? nullptr : draw->color(i);
    forEachPixel(c, r, width, height, [&](int x, int y, double u, double v) {
      if (!inside(src, u, v)) return;
      const glint::Vec4 value = filter == GL_LINEAR ? bilinear(src, u, v) : readTexel(src, int(std::floor(u)), int(std::floor(v)));
      for (glint::Image* t : targets)
        if (t) writeTexel(*t, x, y, value);
    });
  }
  if (srcDepth && dstDepth) blitRaw(c, r, glint::Image(*srcDepth), *dstDepth, width, height);
  if (srcStencil && dstStencil) blitRaw(c, r, glint::Image(*srcStencil), *dstStencil, width, height);
  touchAttachedTextures(c, c.boundFramebuffer);
}

}  // namespace

GLINT_GL_API void GLAPIENTRY glBlitFramebuffer(GLint srcX0, GLint srcY0, GLint srcX1, GLint srcY1, GLint dstX0, GLint dstY0,
                                               GLint dstX1, GLint dstY1, GLbitfield mask, GLenum filter) {
  const BlitRect r{srcX0, srcY0, srcX1, srcY1, dstX0, dstY0, dstX1, dstY1};
  listable([=](GlContext& c) { blitFramebuffer(c, r, mask, filter); });
}
GLINT_GL_ALIAS(glBlitFramebufferEXT, glBlitFramebuffer);
