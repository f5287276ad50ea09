// Texture objects and images (GL 1.5 section 3.8): names, binding, glTexImage1D/2D/3D (with
// proxies and cube faces), glTexSubImage*, glCopyTexImage* / CopyTexSubImage*, glTexParameter,
// glGetTexParameter / GetTexLevelParameter / GetTexImage, GL_GENERATE_MIPMAP, glTexEnv and
// glTexGen storage, glActiveTexture. Pixel data is unpacked by pixel_transfer.h's unpackImage
// into floats, then stored in the glint::Image format of the internal format.
#include <algorithm>
#include <cmath>
#include <cstring>

#include "gl/draw.h"
#include "gl/fbo_core.h"
#include "gl/pixel_buffers.h"
#include "gl/shader_state.h"
#include "gl/state.h"
#include "gl/texture_formats.h"

namespace glint::gl {
namespace {

int targetIndex(GLenum target) {
  switch (target) {
    case GL_TEXTURE_1D: case GL_PROXY_TEXTURE_1D: return kTex1D;
    case GL_TEXTURE_2D: case GL_PROXY_TEXTURE_2D: return kTex2D;
    case GL_TEXTURE_3D: case GL_PROXY_TEXTURE_3D: return kTex3D;
    case GL_TEXTURE_CUBE_MAP: case GL_PROXY_TEXTURE_CUBE_MAP: return kTexCube;
    case GL_TEXTURE_1D_ARRAY: case GL_PROXY_TEXTURE_1D_ARRAY: return kTex1DArray;
    case GL_TEXTURE_2D_ARRAY: case GL_PROXY_TEXTURE_2D_ARRAY: return kTex2DArray;
    case GL_TEXTURE_RECTANGLE: case GL_PROXY_TEXTURE_RECTANGLE: return kTexRect;
    case GL_TEXTURE_BUFFER: return kTexBuffer;
    default:
      if (target >= GL_TEXTURE_CUBE_MAP_POSITIVE_X && target <= GL_TEXTURE_CUBE_MAP_NEGATIVE_Z) return kTexCube;
      return -1;
  }
}
int faceOf(GLenum target) {
  return target >= GL_TEXTURE_CUBE_MAP_POSITIVE_X && target <= GL_TEXTURE_CUBE_MAP_NEGATIVE_Z
             ? int(target - GL_TEXTURE_CUBE_MAP_POSITIVE_X)
             : 0;
}
bool isProxy(GLenum t) {
  return t == GL_PROXY_TEXTURE_1D || t == GL_PROXY_TEXTURE_2D || t == GL_PROXY_TEXTURE_3D || t == GL_PROXY_TEXTURE_CUBE_MAP ||
         t == GL_PROXY_TEXTURE_1D_ARRAY || t == GL_PROXY_TEXTURE_2D_ARRAY || t == GL_PROXY_TEXTURE_RECTANGLE;
}

glint::Format imageFormat(GLenum internalFormat) {
  if (const CoreTexFormat* core = coreTexFormat(internalFormat)) return core->storage;
  switch (baseInternalFormat(internalFormat)) {
    case GL_ALPHA: return glint::Format::A8;
    case GL_LUMINANCE: return glint::Format::L8;
    case GL_LUMINANCE_ALPHA: return glint::Format::LA8;
    case GL_INTENSITY: return glint::Format::I8;
    case GL_RGB: return glint::Format::RGB8;
    case GL_DEPTH_COMPONENT:
      return internalFormat == GL_DEPTH_COMPONENT32 ? glint::Format::Depth32F : glint::Format::Depth24;
    default: return glint::Format::RGBA8;
  }
}

uint8_t unorm8(float v) { return uint8_t(std::lround(std::clamp(v, 0.0f, 1.0f) * 255.0f)); }

// Stores one float texel (RGBA, or depth in x) into an image texel.
void storeTexel(uint8_t* p, glint::Format f, const glint::Vec4& v) {
  switch (f) {
    case glint::Format::RGBA8: p[0] = unorm8(v.x), p[1] = unorm8(v.y), p[2] = unorm8(v.z), p[3] = unorm8(v.w); break;
    case glint::Format::RGB8: p[0] = unorm8(v.x), p[1] = unorm8(v.y), p[2] = unorm8(v.z); break;
    case glint::Format::LA8: p[0] = unorm8(v.x), p[1] = unorm8(v.w); break;
    case glint::Format::A8: p[0] = unorm8(v.w); break;
    case glint::Format::L8: case glint::Format::I8: p[0] = unorm8(v.x); break;
    case glint::Format::RGBA32F: case glint::Format::RGBA32I: std::memcpy(p, &v, 16); break;
    case glint::Format::Depth24: {
      uint32_t d = uint32_t(std::lround(double(std::clamp(v.x, 0.0f, 1.0f)) * 16777215.0));
      std::memcpy(p, &d, 4);
      break;
    }
    case glint::Format::Depth32F: { float d = std::clamp(v.x, 0.0f, 1.0f); std::memcpy(p, &d, 4); break; }
    case glint::Format::Stencil8: p[0] = uint8_t(v.x); break;
  }
}
glint::Vec4 loadTexel(const uint8_t* p, glint::Format f) {
  auto u = [](uint8_t b) { return b / 255.0f; };
  switch (f) {
    case glint::Format::RGBA8: return {u(p[0]), u(p[1]), u(p[2]), u(p[3])};
    case glint::Format::RGB8: return {u(p[0]), u(p[1]), u(p[2]), 1.0f};
    case glint::Format::LA8: return {u(p[0]), u(p[0]), u(p[0]), u(p[1])};
    case glint::Format::A8: return {0.0f, 0.0f, 0.0f, u(p[0])};
    case glint::Format::L8: return {u(p[0]), u(p[0]), u(p[0]), 1.0f};
    case glint::Format::I8: return {u(p[0]), u(p[0]), u(p[0]), u(p[0])};
    case glint::Format::RGBA32F: case glint::Format::RGBA32I: { glint::Vec4 v; std::memcpy(&v, p, 16); return v; }
    case glint::Format::Depth24: { uint32_t d; std::memcpy(&d, p, 4); return {(d & 0xffffff) / 16777215.0f, 0, 0, 1}; }
    case glint::Format::Depth32F: { float d; std::memcpy(&d, p, 4); return {d, 0, 0, 1}; }
    case glint::Format::Stencil8: return {float(p[0]), 0, 0, 1};
  }
  return {0, 0, 0, 1};
}

bool isDepthBase(GLenum base) { return base == GL_DEPTH_COMPONENT || base == GL_DEPTH_STENCIL; }

// Stores one unpacked group into a level texel of `internalFormat`: GL 3.x formats round it to
// their precision first (integers clamp, from a signed or unsigned source type); depth-stencil
// formats keep the stencil index (the group's y) in Depth24's bits 24-31.
void storeGroup(uint8_t* p, glint::Format f, const CoreTexFormat* core, bool sourceSigned, glint::Vec4 v) {
  if (!core) return storeTexel(p, f, v);
  const glint::Vec4 stored = storedTexel(*core, v, sourceSigned);
  storeTexel(p, f, stored);
  if (core->kind == TexelKind::DepthStencil && f == glint::Format::Depth24) {
    const uint32_t stencil = uint32_t(int64_t(std::floor(v.y)) & 0xff);
    p[3] = uint8_t(stencil);
  }
}

// A level texel as glGetTexImage reads it (sRGB re-encoded; the stencil index in y).
glint::Vec4 readGroup(const uint8_t* p, glint::Format f, const CoreTexFormat* core) {
  glint::Vec4 v = loadTexel(p, f);
  if (!core) return v;
  if (core->kind == TexelKind::DepthStencil && f == glint::Format::Depth24) v.y = float(p[3]);
  else if (core->kind == TexelKind::DepthStencil) v.y = 0.0f;
  return readbackTexel(*core, v);
}

bool isSignedType(GLenum type) { return type == GL_BYTE || type == GL_SHORT || type == GL_INT; }

// How glTexImage / glTexSubImage unpack for an internal format: float and signed normalized
// formats keep values outside [0, 1] (GL 3.0 section 3.8.1; snorm clamps to [-1, 1] when stored),
// integer formats take their groups untouched.
UnpackOptions unpackOptionsFor(const CoreTexFormat* core, int dims) {
  UnpackOptions o;
  o.image3D = dims == 3;
  if (core && core->kind != TexelKind::Unorm && core->kind != TexelKind::Depth && core->kind != TexelKind::DepthStencil)
    o.clampColor = false;
  if (core && isIntegerKind(core->kind)) o.applyTransfer = false;
  o.signedMaxConversion = core && core->kind == TexelKind::Snorm;
  return o;
}

// GL 3.3 section 3.8.3: INVALID_OPERATION when an integer internal format meets a non-integer
// pixel format or the other way round, or when exactly one of them is a depth (or depth-stencil)
// format.
bool formatsAgree(GLenum internalFormat, GLenum format) {
  const CoreTexFormat* core = coreTexFormat(internalFormat);
  const bool integerInternal = core && isIntegerKind(core->kind);
  if (integerInternal != isIntegerPixelFormat(format)) return false;
  const bool depthInternal = isDepthBase(baseInternalFormat(internalFormat));
  const bool depthFormat = format == GL_DEPTH_COMPONENT || format == GL_DEPTH_STENCIL;
  return depthInternal == depthFormat;
}

// Section 3.8.1's size rules as of GL 2.0 (ARB_texture_non_power_of_two): any size of at least
// 2 * border, the image inside the border at most the maximum. The contexts report 2.1 or later,
// and Mesa accepts non-power-of-two images in every context.
bool validSize(int size, int border, int maxSize) {
  int inner = size - 2 * border;
  return size >= 0 && inner >= 0 && inner <= maxSize;
}
}  // namespace

glint::Format textureImageFormat(GLenum internalFormat) { return imageFormat(internalFormat); }

// Mipmap generation averages in the storage's precision; GL 3.x formats stored wider (half floats,
// 16-bit, packed floats, sRGB) are rounded back to their own precision, level by level.
void roundGeneratedLevels(TextureObject& t, int base) {
  for (int f = 0; f < t.texture.faceCount(); ++f) {
    const CoreTexFormat* core = coreTexFormat(t.levels[f][std::clamp(base, 0, kMaxTextureLevels - 1)].internalFormat);
    if (!core || core->storage != glint::Format::RGBA32F || core->rounding == TexelRounding::None) continue;
    for (int l = base + 1; l < t.texture.levelCount(); ++l) {
      glint::Image& img = t.texture.level(l, f);
      if (img.format() != glint::Format::RGBA32F) continue;
      for (int z = 0; z < img.depth(); ++z)
        for (int y = 0; y < img.height(); ++y)
          for (int x = 0; x < img.width(); ++x) {
            glint::Vec4 v = loadTexel(img.texel(x, y, z), img.format());
            if (core->rounding == TexelRounding::Srgb8) v = readbackTexel(*core, v);
            storeTexel(img.texel(x, y, z), img.format(), storedTexel(*core, v, false));
          }
    }
  }
}

namespace {

int maxLevelsFor(int ti) {
  return ti == kTex3D ? kMax3DTextureLevels : ti == kTexRect || ti == kTexBuffer ? 1 : kMaxTextureLevels;
}
// The dimension (1: height, 2: depth) that holds an array texture's layers, -1 for other targets.
int layerDimension(int ti) { return ti == kTex1DArray ? 1 : ti == kTex2DArray ? 2 : -1; }
int maxSizeFor(int ti) { return 1 << (maxLevelsFor(ti) - 1); }

void regenerateMipmaps(TextureObject& t, int face) {
  if (t.generateMipmap && t.sampler.baseLevel == 0) {
    t.texture.generateMipmaps(t.sampler.baseLevel);
    roundGeneratedLevels(t, t.sampler.baseLevel);
    (void)face;
    for (int f = 0; f < t.texture.faceCount(); ++f)
      for (int l = 1; l < kMaxTextureLevels && l < t.texture.levelCount(); ++l) {
        TextureLevelInfo& info = t.levels[f][l];
        info = t.levels[f][0];
        // The generated sizes (array layers stay, other dimensions halve).
        info.width = t.texture.level(l, f).width();
        info.height = t.texture.level(l, f).height();
        info.depth = t.texture.level(l, f).depth();
        info.border = 0;
      }
  }
  t.texture.touch();
}

// The common part of glTexImage1D/2D/3D: validates, unpacks and stores level `level`.
void texImage(GlContext& c, int dims, GLenum target, GLint level, GLint internalFormat, GLsizei w, GLsizei h,
              GLsizei d, GLint border, GLenum format, GLenum type, const void* pixels) {
  if (!beginStateChange(c)) return;
  int ti = targetIndex(target);
  bool targetOk = (dims == 1 && (target == GL_TEXTURE_1D || target == GL_PROXY_TEXTURE_1D)) ||
                  (dims == 3 && (target == GL_TEXTURE_3D || target == GL_PROXY_TEXTURE_3D || ti == kTex2DArray)) ||
                  (dims == 2 && (target == GL_TEXTURE_2D || target == GL_PROXY_TEXTURE_2D ||
                                 target == GL_PROXY_TEXTURE_CUBE_MAP || ti == kTex1DArray || ti == kTexRect ||
                                 (ti == kTexCube && target != GL_TEXTURE_CUBE_MAP)));
  if (!targetOk) return setError(c, GL_INVALID_ENUM);
  GLenum base = baseInternalFormat(GLenum(internalFormat));
  if (base == 0) return setError(c, GL_INVALID_VALUE);
  GLenum fe = validateFormatType(format, type);
  if (fe != GL_NO_ERROR) return setError(c, fe);
  if (format == GL_COLOR_INDEX || format == GL_STENCIL_INDEX) {
    if (format == GL_STENCIL_INDEX) return setError(c, GL_INVALID_ENUM);
  }
  if (!formatsAgree(GLenum(internalFormat), format)) return setError(c, GL_INVALID_OPERATION);
  if (isDepthBase(base) && ti == kTex3D) return setError(c, GL_INVALID_OPERATION);
  if (level < 0 || level >= maxLevelsFor(ti)) return setError(c, GL_INVALID_VALUE);
  if (border < 0 || border > 1) return setError(c, GL_INVALID_VALUE);
  // The unpack buffer is checked before the size limits, proxies included (Mesa's order).
  void* src = nullptr;
  if (GLenum e = resolvePixelImage(c, PixelAccess::Unpack, w, dims >= 2 ? h : 1, dims >= 3 ? d : 1, format, type, dims == 3,
                                   pixels, &src))
    return setError(c, e);
  pixels = src;
  // Rectangle textures have no border (ARB_texture_rectangle); array layers never have one and
  // do not shrink with the level (GL 3.0 section 3.8.1).
  if (border != 0 && ti == kTexRect) return setError(c, GL_INVALID_VALUE);
  const int layerDim = layerDimension(ti);
  int maxSize = ti == kTexRect ? kMaxTextureSize : maxSizeFor(ti) >> level;
  auto validDim = [&](int dim, int size) {
    if (dim == layerDim) return size >= 0 && size <= kMaxArrayTextureLayers;
    return validSize(size, border, std::max(1, maxSize));
  };
  if (!validDim(0, w) || (dims >= 2 && !validDim(1, h)) || (dims >= 3 && !validDim(2, d)))
    return setError(c, GL_INVALID_VALUE);
  if (ti == kTexCube && w != h) return setError(c, GL_INVALID_VALUE);
  if (dims < 2) h = 1;
  if (dims < 3) d = 1;

  TextureObject* t = boundTexture(c, target);
  if (!t) return setError(c, GL_INVALID_ENUM);
  // GL 4.2 section 8.19: an immutable texture's levels are never respecified.
  if (t->core.immutable && !isProxy(target)) return setError(c, GL_INVALID_OPERATION);
  int face = faceOf(target);
  TextureLevelInfo info{GLenum(internalFormat), w, h, d, border, false};
  if (isProxy(target)) {
    t->levels[face][level] = info;  // proxies only record what would have been allocated
    return;
  }
  // Borders are stripped: glint textures have none (border texels are not sampled). As in Mesa's
  // gallium state tracker (which strips them too), the level then reads back as the inner image:
  // GL_TEXTURE_WIDTH/HEIGHT/DEPTH without the border, GL_TEXTURE_BORDER 0, and glTexSubImage
  // offsets start at 0.
  const int yBorder = dims >= 2 && layerDim != 1 ? border : 0, zBorder = dims >= 3 && layerDim != 2 ? border : 0;
  int iw = w - 2 * border, ih = dims >= 2 ? h - 2 * yBorder : 1, id = dims >= 3 ? d - 2 * zBorder : 1;
  info.width = iw;
  info.height = ih;
  info.depth = id;
  info.border = 0;
  std::vector<glint::Vec4> texels;
  const CoreTexFormat* core = coreTexFormat(GLenum(internalFormat));
  if (pixels) {
    GLenum err = GL_NO_ERROR;
    // Section 3.8.1: SKIP_IMAGES and IMAGE_HEIGHT apply to 3D images only.
    UnpackOptions o = unpackOptionsFor(core, dims);
    if (!unpackImage(c.pixels.unpack, c.pixels.transfer, w, h, d, format, type, pixels, texels, &err, o))
      return setError(c, err);
  }
  flushRendering(c);
  glint::Format f = imageFormat(GLenum(internalFormat));
  glint::Image img(f, std::max(iw, 0), std::max(ih, 0), std::max(id, 0));
  if (!texels.empty() && iw > 0 && ih > 0 && id > 0) {
    int bpt = glint::bytesPerTexel(f);
    for (int z = 0; z < id; ++z)
      for (int y = 0; y < ih; ++y) {
        uint8_t* row = img.texel(0, y, z);
        for (int x = 0; x < iw; ++x) {
          size_t src = (size_t(z + zBorder) * h + size_t(y + yBorder)) * w + size_t(x + border);
          storeGroup(row + x * bpt, f, core, isSignedType(type), texels[src]);
        }
      }
  } else if (iw > 0 && ih > 0 && id > 0) {
    std::memset(img.data(), 0, img.sizeBytes());
  }
  t->texture.setLevel(level, face, std::move(img));
  t->levels[face][level] = info;
  if (level == t->sampler.baseLevel) regenerateMipmaps(*t, face);
  else t->texture.touch();
}

void texSubImage(GlContext& c, int dims, GLenum target, GLint level, GLint xoff, GLint yoff, GLint zoff, GLsizei w,
                 GLsizei h, GLsizei d, GLenum format, GLenum type, const void* pixels) {
  if (!beginStateChange(c)) return;
  int ti = targetIndex(target);
  bool targetOk = (dims == 1 && target == GL_TEXTURE_1D) ||
                  (dims == 3 && (target == GL_TEXTURE_3D || target == GL_TEXTURE_2D_ARRAY)) ||
                  (dims == 2 && (target == GL_TEXTURE_2D || target == GL_TEXTURE_1D_ARRAY || target == GL_TEXTURE_RECTANGLE ||
                                 (ti == kTexCube && target != GL_TEXTURE_CUBE_MAP && target != GL_PROXY_TEXTURE_CUBE_MAP)));
  if (!targetOk) return setError(c, GL_INVALID_ENUM);
  GLenum fe = validateFormatType(format, type);
  if (fe != GL_NO_ERROR) return setError(c, fe);
  if (level < 0 || level >= maxLevelsFor(ti)) return setError(c, GL_INVALID_VALUE);
  TextureObject* t = boundTexture(c, target);
  int face = faceOf(target);
  const TextureLevelInfo& info = t->levels[face][level];
  if (level >= t->texture.levelCount() || t->texture.level(level, face).empty()) return setError(c, GL_INVALID_OPERATION);
  if (dims < 2) yoff = 0, h = 1;
  if (dims < 3) zoff = 0, d = 1;
  // The unpack buffer is checked before the rectangle (Mesa's order).
  void* src = nullptr;
  if (GLenum e = resolvePixelImage(c, PixelAccess::Unpack, w, h, d, format, type, dims == 3, pixels, &src))
    return setError(c, e);
  pixels = src;
  int b = info.border;
  // 64-bit sums: an offset near INT_MAX plus the width must not wrap around into the level.
  if (w < 0 || h < 0 || d < 0 || xoff < -b || int64_t(xoff) + w > info.width - b ||
      (dims >= 2 && (yoff < -b || int64_t(yoff) + h > info.height - b)) ||
      (dims >= 3 && (zoff < -b || int64_t(zoff) + d > info.depth - b)))
    return setError(c, GL_INVALID_VALUE);
  if (!formatsAgree(info.internalFormat, format)) return setError(c, GL_INVALID_OPERATION);
  if (w == 0 || h == 0 || d == 0 || !pixels) return;
  std::vector<glint::Vec4> texels;
  GLenum err = GL_NO_ERROR;
  const CoreTexFormat* core = coreTexFormat(info.internalFormat);
  UnpackOptions o = unpackOptionsFor(core, dims);
  if (!unpackImage(c.pixels.unpack, c.pixels.transfer, w, h, d, format, type, pixels, texels, &err, o))
    return setError(c, err);
  flushRendering(c);
  glint::Image& img = t->texture.level(level, face);
  int bpt = glint::bytesPerTexel(img.format());
  for (int z = 0; z < d; ++z)
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) {
        int tx = xoff + x, ty = yoff + y, tz = zoff + z;
        if (tx < 0 || ty < 0 || tz < 0 || tx >= img.width() || ty >= img.height() || tz >= img.depth()) continue;
        storeGroup(img.texel(tx, ty, tz), img.format(), core, isSignedType(type), texels[(size_t(z) * h + y) * w + x]);
      }
  (void)bpt;
  if (level == t->sampler.baseLevel) regenerateMipmaps(*t, face);
  else t->texture.touch();
}

// A copy rectangle no texture image can take (wider or taller than the largest level plus two
// border texels) is GL_INVALID_VALUE whatever else is wrong, and is refused before the framebuffer
// is read into memory (w x h float RGBA could otherwise be gigabytes).
bool copySizeTooLarge(GLsizei w, GLsizei h) { return w > kMaxTextureSize + 2 || h > kMaxTextureSize + 2; }

// Reads a rectangle of the read framebuffer as float RGBA (or depth in x).
bool readFramebufferRect(GlContext& c, int x, int y, int w, int h, bool depth, std::vector<glint::Vec4>& out) {
  glint::Framebuffer* fb = readFramebuffer(c);
  glint::Image* src = depth ? (fb ? fb->depth() : nullptr) : readColorImage(c);
  if (!src) return false;
  flushRendering(c);
  out.assign(size_t(w) * h, glint::Vec4{0, 0, 0, 1});
  for (int j = 0; j < h; ++j)
    for (int i = 0; i < w; ++i) {
      int sx = x + i, sy = y + j;
      if (sx < 0 || sy < 0 || sx >= src->width() || sy >= src->height()) continue;
      out[size_t(j) * w + i] = loadTexel(src->texel(sx, sy), src->format());
    }
  return true;
}

}  // namespace

TextureObject* boundTexture(GlContext& c, GLenum target) {
  int ti = targetIndex(target);
  if (ti < 0) return nullptr;
  auto& obj = c.s.texture.unit[c.s.texture.activeUnit].bound[ti];
  if (isProxy(target)) {
    // Proxy state lives in one hidden object per target.
    static thread_local std::shared_ptr<TextureObject> proxies[kTexTargetCount];
    if (!proxies[ti]) {
      proxies[ti] = std::make_shared<TextureObject>();
      proxies[ti]->target = target;
    }
    return proxies[ti].get();
  }
  return obj.get();
}

}  // namespace glint::gl

using namespace glint::gl;

GLINT_GL_API void GLAPIENTRY glActiveTexture(GLenum texture) {
  listable([=](GlContext& c) {
    if (!beginStateChange(c)) return;
    if (texture < GL_TEXTURE0 || texture >= GL_TEXTURE0 + kMaxTextureUnits) return setError(c, GL_INVALID_ENUM);
    c.s.texture.activeUnit = int(texture - GL_TEXTURE0);
  });
}
GLINT_GL_ALIAS(glActiveTextureARB, glActiveTexture);

GLINT_GL_API void GLAPIENTRY glGenTextures(GLsizei n, GLuint* textures) {
  immediate([&](GlContext& c) {
    if (c.insideBeginEnd) return setError(c, GL_INVALID_OPERATION);
    if (n < 0) return setError(c, GL_INVALID_VALUE);
    for (GLsizei i = 0; i < n; ++i) {
      while (c.shared->textures.count(c.shared->nextTexture)) ++c.shared->nextTexture;
      textures[i] = c.shared->nextTexture++;
      c.shared->textures[textures[i]] = nullptr;
    }
  });
}
GLINT_GL_ALIAS(glGenTexturesEXT, glGenTextures);

GLINT_GL_API void GLAPIENTRY glBindTexture(GLenum target, GLuint texture) {
  listable([=](GlContext& c) {
    if (!beginStateChange(c)) return;
    int ti = targetIndex(target);
    if (ti < 0 || isProxy(target) || (ti == kTexCube && target != GL_TEXTURE_CUBE_MAP)) return setError(c, GL_INVALID_ENUM);
    auto& unit = c.s.texture.unit[c.s.texture.activeUnit];
    if (texture == 0) {
      unit.bound[ti] = c.defaultTextures[ti];
      return;
    }
    static constexpr glint::TextureType kTypes[kTexTargetCount] = {
        glint::TextureType::k1D,      glint::TextureType::k2D,      glint::TextureType::k3D,
        glint::TextureType::kCube,    glint::TextureType::k1DArray, glint::TextureType::k2DArray,
        glint::TextureType::kRect,    glint::TextureType::kBuffer};
    auto& obj = c.shared->textures[texture];
    if (!obj) {
      obj = std::make_shared<TextureObject>();
      obj->name = texture;
      obj->target = target;
      obj->texture = glint::Texture(kTypes[ti]);
      if (ti == kTexRect) setRectangleDefaults(*obj);
    } else if (obj->target != target) {
      return setError(c, GL_INVALID_OPERATION);
    }
    unit.bound[ti] = obj;
  });
}
GLINT_GL_ALIAS(glBindTextureEXT, glBindTexture);

GLINT_GL_API void GLAPIENTRY glDeleteTextures(GLsizei n, const GLuint* textures) {
  immediate([&](GlContext& c) {
    if (!beginStateChange(c)) return;
    if (n < 0) return setError(c, GL_INVALID_VALUE);
    flushRendering(c);
    for (GLsizei i = 0; i < n; ++i) {
      if (textures[i] == 0) continue;
      auto it = c.shared->textures.find(textures[i]);
      if (it == c.shared->textures.end()) continue;
      // Section 3.8.12: deleting a bound texture binds 0 in its place.
      for (auto& unit : c.s.texture.unit)
        for (int t = 0; t < kTexTargetCount; ++t)
          if (it->second && unit.bound[t] == it->second) unit.bound[t] = c.defaultTextures[t];
      detachFromBoundFramebuffers(c, GL_TEXTURE, textures[i]);
      c.shared->textures.erase(it);
    }
  });
}
GLINT_GL_ALIAS(glDeleteTexturesEXT, glDeleteTextures);

GLINT_GL_API GLboolean GLAPIENTRY glIsTexture(GLuint texture) {
  return immediateReturn<GLboolean>(GL_FALSE, [&](GlContext& c) -> GLboolean {
    if (c.insideBeginEnd) return setError(c, GL_INVALID_OPERATION), GL_FALSE;
    auto it = c.shared->textures.find(texture);
    return it != c.shared->textures.end() && it->second ? GL_TRUE : GL_FALSE;
  });
}
GLINT_GL_ALIAS(glIsTextureEXT, glIsTexture);

GLINT_GL_API GLboolean GLAPIENTRY glAreTexturesResident(GLsizei n, const GLuint* textures, GLboolean* residences) {
  return immediateReturn<GLboolean>(GL_FALSE, [&](GlContext& c) -> GLboolean {
    if (c.insideBeginEnd) return setError(c, GL_INVALID_OPERATION), GL_FALSE;
    if (n < 0) return setError(c, GL_INVALID_VALUE), GL_FALSE;
    for (GLsizei i = 0; i < n; ++i) {
      auto it = c.shared->textures.find(textures[i]);
      if (textures[i] == 0 || it == c.shared->textures.end() || !it->second) return setError(c, GL_INVALID_VALUE), GL_FALSE;
    }
    return GL_TRUE;  // everything is resident; residences is left untouched (section 3.8.12)
  });
}
GLINT_GL_ALIAS(glAreTexturesResidentEXT, glAreTexturesResident);

GLINT_GL_API void GLAPIENTRY glPrioritizeTextures(GLsizei n, const GLuint* textures, const GLclampf* priorities) {
  std::vector<std::pair<GLuint, float>> v;
  for (GLsizei i = 0; i < std::max(n, 0); ++i) v.push_back({textures[i], std::clamp(priorities[i], 0.0f, 1.0f)});
  listable([v, n](GlContext& c) {
    if (!beginStateChange(c)) return;
    if (n < 0) return setError(c, GL_INVALID_VALUE);
    for (auto [name, p] : v) {
      auto it = c.shared->textures.find(name);
      if (name != 0 && it != c.shared->textures.end() && it->second) it->second->priority = p;
    }
  });
}
GLINT_GL_ALIAS(glPrioritizeTexturesEXT, glPrioritizeTextures);

// ---------------------------------------------------------------------------------------------
// Images. Proxy targets are not compiled into display lists (section 5.4); the others unpack
// their pixels at compile time.

namespace {
template <class F>
void imageCommand(GLenum target, F&& f) {
  if (isProxy(target)) return immediate(f);
  listable(std::forward<F>(f));
}
// Copies the client image (or the bound unpack buffer's bytes) now so a display list holds it
// (unpacked again at execution with the same store modes, which are saved with it, and no
// unpack buffer: ARB_pixel_buffer_object reads the buffer when the list is compiled). A buffer
// access that fails records its error now and compiles the command with no image, as Mesa does.
struct ClientImage {
  std::shared_ptr<std::vector<uint8_t>> bytes;
  PixelStoreModes store;
  bool fromBuffer = false;
};
ClientImage captureImage(int w, int h, int d, GLenum format, GLenum type, const void* pixels, bool image3D = false) {
  GlContext* c = currentContext();
  ClientImage img;
  if (!c || !c->compilingList || validateFormatType(format, type) != GL_NO_ERROR) return img;
  w = std::max(w, 0), h = std::max(h, 0), d = std::max(d, 0);
  img.fromBuffer = pixelBufferBound(*c, PixelAccess::Unpack);
  void* src = nullptr;
  if (GLenum e = resolvePixelImage(*c, PixelAccess::Unpack, w, h, d, format, type, image3D, pixels, &src))
    return setError(*c, e), img;
  if (!src) return img;
  size_t n = pixelImageExtent(c->pixels.unpack, w, h, d, format, type, image3D);
  img.bytes = std::make_shared<std::vector<uint8_t>>(static_cast<const uint8_t*>(src), static_cast<const uint8_t*>(src) + n);
  img.store = c->pixels.unpack;
  return img;
}
template <class F>
void withImage(GlContext& c, const ClientImage& img, const void* pixels, F&& f) {
  if (!img.bytes && !img.fromBuffer) return f(pixels);
  UnpackBufferSuspension noBuffer(c);
  if (!img.bytes) return f(nullptr);
  PixelStoreModes saved = c.pixels.unpack;
  c.pixels.unpack = img.store;
  f(img.bytes->data());
  c.pixels.unpack = saved;
}
}  // namespace

GLINT_GL_API void GLAPIENTRY glTexImage1D(GLenum target, GLint level, GLint internalFormat, GLsizei width, GLint border,
                                          GLenum format, GLenum type, const GLvoid* pixels) {
  ClientImage img = captureImage(width, 1, 1, format, type, pixels);
  imageCommand(target, [=](GlContext& c) {
    withImage(c, img, pixels, [&](const void* p) { texImage(c, 1, target, level, internalFormat, width, 1, 1, border, format, type, p); });
  });
}
GLINT_GL_API void GLAPIENTRY glTexImage2D(GLenum target, GLint level, GLint internalFormat, GLsizei width, GLsizei height,
                                          GLint border, GLenum format, GLenum type, const GLvoid* pixels) {
  ClientImage img = captureImage(width, height, 1, format, type, pixels);
  imageCommand(target, [=](GlContext& c) {
    withImage(c, img, pixels, [&](const void* p) { texImage(c, 2, target, level, internalFormat, width, height, 1, border, format, type, p); });
  });
}
GLINT_GL_API void GLAPIENTRY glTexImage3D(GLenum target, GLint level, GLint internalFormat, GLsizei width, GLsizei height,
                                          GLsizei depth, GLint border, GLenum format, GLenum type, const GLvoid* pixels) {
  ClientImage img = captureImage(width, height, depth, format, type, pixels, true);
  imageCommand(target, [=](GlContext& c) {
    withImage(c, img, pixels, [&](const void* p) { texImage(c, 3, target, level, internalFormat, width, height, depth, border, format, type, p); });
  });
}
// EXT_texture3D declares internalformat as GLenum, so this is a function rather than an alias.
GLINT_GL_API void GLAPIENTRY glTexImage3DEXT(GLenum target, GLint level, GLenum internalFormat, GLsizei width,
                                             GLsizei height, GLsizei depth, GLint border, GLenum format, GLenum type,
                                             const GLvoid* pixels) {
  glTexImage3D(target, level, GLint(internalFormat), width, height, depth, border, format, type, pixels);
}
GLINT_GL_API void GLAPIENTRY glTexSubImage1D(GLenum target, GLint level, GLint xoffset, GLsizei width, GLenum format,
                                             GLenum type, const GLvoid* pixels) {
  ClientImage img = captureImage(width, 1, 1, format, type, pixels);
  listable([=](GlContext& c) {
    withImage(c, img, pixels, [&](const void* p) { texSubImage(c, 1, target, level, xoffset, 0, 0, width, 1, 1, format, type, p); });
  });
}
GLINT_GL_API void GLAPIENTRY glTexSubImage2D(GLenum target, GLint level, GLint xoffset, GLint yoffset, GLsizei width,
                                             GLsizei height, GLenum format, GLenum type, const GLvoid* pixels) {
  ClientImage img = captureImage(width, height, 1, format, type, pixels);
  listable([=](GlContext& c) {
    withImage(c, img, pixels, [&](const void* p) { texSubImage(c, 2, target, level, xoffset, yoffset, 0, width, height, 1, format, type, p); });
  });
}
GLINT_GL_API void GLAPIENTRY glTexSubImage3D(GLenum target, GLint level, GLint xoffset, GLint yoffset, GLint zoffset,
                                             GLsizei width, GLsizei height, GLsizei depth, GLenum format, GLenum type,
                                             const GLvoid* pixels) {
  ClientImage img = captureImage(width, height, depth, format, type, pixels, true);
  listable([=](GlContext& c) {
    withImage(c, img, pixels, [&](const void* p) { texSubImage(c, 3, target, level, xoffset, yoffset, zoffset, width, height, depth, format, type, p); });
  });
}
GLINT_GL_ALIAS(glTexSubImage3DEXT, glTexSubImage3D);

// glCopyTexImage / glCopyTexSubImage: the framebuffer rectangle goes through the same store path
// as float RGBA, with the pixel transfer operations applied once on the way (section 3.8.2: the
// pixels are taken as glCopyPixels would take them, then processed as by glTexImage).
GLINT_GL_API void GLAPIENTRY glCopyTexImage2D(GLenum target, GLint level, GLenum internalFormat, GLint x, GLint y,
                                              GLsizei width, GLsizei height, GLint border) {
  listable([=](GlContext& c) {
    if (!beginStateChange(c)) return;
    const int ti = targetIndex(target);
    if (isProxy(target) || target == GL_TEXTURE_CUBE_MAP || ti < 0 || ti == kTex1D || ti == kTex3D || ti == kTex2DArray ||
        ti == kTexBuffer)
      return setError(c, GL_INVALID_ENUM);
    bool depth = isDepthBase(baseInternalFormat(internalFormat));
    std::vector<glint::Vec4> px;
    if (width < 0 || height < 0 || copySizeTooLarge(width, height)) return setError(c, GL_INVALID_VALUE);
    if (!readFramebufferRect(c, x, y, width, height, depth, px)) return setError(c, GL_INVALID_OPERATION);
    PixelStoreModes saved = c.pixels.unpack;
    c.pixels.unpack = PixelStoreModes{};
    c.pixels.unpack.alignment = 1;
    texImage(c, 2, target, GLint(level), GLint(internalFormat), width, height, 1, border, depth ? GL_DEPTH_COMPONENT : GL_RGBA,
             GL_FLOAT, depth ? nullptr : px.data());
    if (depth) {
      std::vector<float> d(px.size());
      for (size_t i = 0; i < px.size(); ++i) d[i] = px[i].x;
      texImage(c, 2, target, GLint(level), GLint(internalFormat), width, height, 1, border, GL_DEPTH_COMPONENT, GL_FLOAT, d.data());
    }
    c.pixels.unpack = saved;
  });
}
GLINT_GL_API void GLAPIENTRY glCopyTexImage1D(GLenum target, GLint level, GLenum internalFormat, GLint x, GLint y,
                                              GLsizei width, GLint border) {
  listable([=](GlContext& c) {
    if (!beginStateChange(c)) return;
    if (target != GL_TEXTURE_1D) return setError(c, GL_INVALID_ENUM);
    std::vector<glint::Vec4> px;
    if (width < 0 || copySizeTooLarge(width, 1)) return setError(c, GL_INVALID_VALUE);
    if (!readFramebufferRect(c, x, y, width, 1, false, px)) return setError(c, GL_INVALID_OPERATION);
    PixelStoreModes saved = c.pixels.unpack;
    c.pixels.unpack = PixelStoreModes{};
    texImage(c, 1, target, level, GLint(internalFormat), width, 1, 1, border, GL_RGBA, GL_FLOAT, px.data());
    c.pixels.unpack = saved;
  });
}
namespace {
void copySub(GlContext& c, int dims, GLenum target, GLint level, GLint xo, GLint yo, GLint zo, GLint x, GLint y, GLsizei w,
             GLsizei h) {
  if (!beginStateChange(c)) return;
  TextureObject* t = boundTexture(c, target);
  if (!t || isProxy(target)) return setError(c, GL_INVALID_ENUM);
  int face = faceOf(target);
  if (level < 0 || level >= kMaxTextureLevels) return setError(c, GL_INVALID_VALUE);
  bool depth = isDepthBase(baseInternalFormat(t->levels[face][level].internalFormat));
  std::vector<glint::Vec4> px;
  if (w < 0 || h < 0 || copySizeTooLarge(w, h)) return setError(c, GL_INVALID_VALUE);
  if (!readFramebufferRect(c, x, y, w, h, depth, px)) return setError(c, GL_INVALID_OPERATION);
  PixelStoreModes saved = c.pixels.unpack;
  c.pixels.unpack = PixelStoreModes{};
  if (depth) {
    std::vector<float> d(px.size());
    for (size_t i = 0; i < px.size(); ++i) d[i] = px[i].x;
    texSubImage(c, dims, target, level, xo, yo, zo, w, h, 1, GL_DEPTH_COMPONENT, GL_FLOAT, d.data());
  } else {
    texSubImage(c, dims, target, level, xo, yo, zo, w, h, 1, GL_RGBA, GL_FLOAT, px.data());
  }
  c.pixels.unpack = saved;
}
}  // namespace
GLINT_GL_API void GLAPIENTRY glCopyTexSubImage1D(GLenum target, GLint level, GLint xoffset, GLint x, GLint y, GLsizei width) {
  listable([=](GlContext& c) { copySub(c, 1, target, level, xoffset, 0, 0, x, y, width, 1); });
}
GLINT_GL_API void GLAPIENTRY glCopyTexSubImage2D(GLenum target, GLint level, GLint xoffset, GLint yoffset, GLint x, GLint y,
                                                 GLsizei width, GLsizei height) {
  listable([=](GlContext& c) { copySub(c, 2, target, level, xoffset, yoffset, 0, x, y, width, height); });
}
GLINT_GL_API void GLAPIENTRY glCopyTexSubImage3D(GLenum target, GLint level, GLint xoffset, GLint yoffset, GLint zoffset,
                                                 GLint x, GLint y, GLsizei width, GLsizei height) {
  listable([=](GlContext& c) { copySub(c, 3, target, level, xoffset, yoffset, zoffset, x, y, width, height); });
}
GLINT_GL_ALIAS(glCopyTexSubImage3DEXT, glCopyTexSubImage3D);

GLINT_GL_API void GLAPIENTRY glGetTexImage(GLenum target, GLint level, GLenum format, GLenum type, GLvoid* pixels) {
  immediate([&](GlContext& c) {
    if (c.insideBeginEnd) return setError(c, GL_INVALID_OPERATION);
    TextureObject* t = boundTexture(c, target);
    if (!t || isProxy(target) || target == GL_TEXTURE_CUBE_MAP || target == GL_TEXTURE_BUFFER)
      return setError(c, GL_INVALID_ENUM);
    if (level < 0 || level >= maxLevelsFor(targetIndex(target))) return setError(c, GL_INVALID_VALUE);
    GLenum fe = validateFormatType(format, type);
    if (fe != GL_NO_ERROR) return setError(c, fe);
    if (format == GL_COLOR_INDEX || format == GL_STENCIL_INDEX) return setError(c, GL_INVALID_ENUM);
    int face = faceOf(target);
    if (level >= t->texture.levelCount()) return;
    const GLenum internalFormat = t->levels[face][level].internalFormat;
    const CoreTexFormat* core = coreTexFormat(internalFormat);
    // GL 3.3 section 6.1.4: the format must suit the image (integer with integer, depth with
    // depth, depth-stencil only for depth-stencil images).
    if (!t->texture.level(level, face).empty()) {
      const GLenum base = baseInternalFormat(internalFormat);
      const bool integerImage = core && isIntegerKind(core->kind);
      if (integerImage != isIntegerPixelFormat(format) || (format == GL_DEPTH_COMPONENT && !isDepthBase(base)) ||
          (format == GL_DEPTH_STENCIL && base != GL_DEPTH_STENCIL) ||
          (isDepthBase(base) && format != GL_DEPTH_COMPONENT && format != GL_DEPTH_STENCIL))
        return setError(c, GL_INVALID_OPERATION);
    }
    flushRendering(c);
    const glint::Image& img = t->texture.level(level, face);
    if (img.empty()) return;
    void* out = nullptr;
    if (GLenum e = resolvePixelImage(c, PixelAccess::Pack, img.width(), img.height(), img.depth(), format, type,
                                     target == GL_TEXTURE_3D, pixels, &out))
      return setError(c, e);
    if (!out) return;
    std::vector<glint::Vec4> px(size_t(img.width()) * img.height() * img.depth());
    size_t i = 0;
    for (int z = 0; z < img.depth(); ++z)
      for (int y = 0; y < img.height(); ++y)
        for (int x = 0; x < img.width(); ++x) px[i++] = readGroup(img.texel(x, y, z), img.format(), core);
    PackOptions o;
    o.applyTransfer = false;
    o.luminanceFromRed = true;
    o.image3D = target == GL_TEXTURE_3D || target == GL_TEXTURE_2D_ARRAY;
    o.integerSigned = core && core->kind == TexelKind::Int;
    o.clampColor = !(core && (core->kind == TexelKind::Float || core->kind == TexelKind::Snorm));
    GLenum err = GL_NO_ERROR;
    if (!packImage(c.pixels.pack, c.pixels.transfer, img.width(), img.height(), img.depth(), format, type, px.data(), out, &err, o))
      setError(c, err);
  });
}

// ---------------------------------------------------------------------------------------------
// Compressed images (GL 1.3, section 3.8.3). glint has no compressed formats
// (GL_NUM_COMPRESSED_TEXTURE_FORMATS is 0; the generic GL_COMPRESSED_* internal formats of
// glTexImage are stored uncompressed), so no internal format is acceptable and every call only
// sets an error. Which error follows Mesa's order of checks, found with
// tests/oracle/programs/errors_compressed_textures.c: glCompressedTexImage* reject the internal
// format (INVALID_ENUM) before anything else; glCompressedTexSubImage* reject the target
// (INVALID_ENUM; there are no compressed 1D formats, so 1D targets too), then a 3D sub-image
// (INVALID_OPERATION: no format is compressed in 3D), then generic compressed formats
// (INVALID_ENUM), then the mismatch with the image's uncompressed format (INVALID_OPERATION);
// glGetCompressedTexImage rejects the target (INVALID_ENUM), the level (INVALID_VALUE), a missing
// image (INVALID_VALUE; a missing cube face is silently ignored) and an uncompressed image
// (INVALID_OPERATION). These are listed in display lists like the uncompressed ones.

namespace {

bool isGenericCompressedFormat(GLenum format) {
  switch (format) {
    case GL_COMPRESSED_ALPHA: case GL_COMPRESSED_LUMINANCE: case GL_COMPRESSED_LUMINANCE_ALPHA:
    case GL_COMPRESSED_INTENSITY: case GL_COMPRESSED_RGB: case GL_COMPRESSED_RGBA:
      return true;
    default: return false;
  }
}

void compressedTexImage(GlContext& c) {
  if (c.insideBeginEnd) return setError(c, GL_INVALID_OPERATION);
  setError(c, GL_INVALID_ENUM);
}

void compressedTexSubImage(GlContext& c, int dims, GLenum target, GLenum format) {
  if (c.insideBeginEnd) return setError(c, GL_INVALID_OPERATION);
  const bool cubeFace = target >= GL_TEXTURE_CUBE_MAP_POSITIVE_X && target <= GL_TEXTURE_CUBE_MAP_NEGATIVE_Z;
  const bool targetOk = (dims == 2 && (target == GL_TEXTURE_2D || cubeFace)) || (dims == 3 && target == GL_TEXTURE_3D);
  if (!targetOk) return setError(c, GL_INVALID_ENUM);
  if (dims == 3) return setError(c, GL_INVALID_OPERATION);
  if (isGenericCompressedFormat(format)) return setError(c, GL_INVALID_ENUM);
  setError(c, GL_INVALID_OPERATION);
}

}  // namespace

GLINT_GL_API void GLAPIENTRY glCompressedTexImage1D(GLenum target, GLint level, GLenum internalformat, GLsizei width,
                                                    GLint border, GLsizei imageSize, const GLvoid* data) {
  imageCommand(target, [=](GlContext& c) { compressedTexImage(c); });
}
GLINT_GL_API void GLAPIENTRY glCompressedTexImage2D(GLenum target, GLint level, GLenum internalformat, GLsizei width,
                                                    GLsizei height, GLint border, GLsizei imageSize, const GLvoid* data) {
  imageCommand(target, [=](GlContext& c) { compressedTexImage(c); });
}
GLINT_GL_API void GLAPIENTRY glCompressedTexImage3D(GLenum target, GLint level, GLenum internalformat, GLsizei width,
                                                    GLsizei height, GLsizei depth, GLint border, GLsizei imageSize,
                                                    const GLvoid* data) {
  imageCommand(target, [=](GlContext& c) { compressedTexImage(c); });
}
GLINT_GL_API void GLAPIENTRY glCompressedTexSubImage1D(GLenum target, GLint level, GLint xoffset, GLsizei width,
                                                       GLenum format, GLsizei imageSize, const GLvoid* data) {
  listable([=](GlContext& c) { compressedTexSubImage(c, 1, target, format); });
}
GLINT_GL_API void GLAPIENTRY glCompressedTexSubImage2D(GLenum target, GLint level, GLint xoffset, GLint yoffset,
                                                       GLsizei width, GLsizei height, GLenum format, GLsizei imageSize,
                                                       const GLvoid* data) {
  listable([=](GlContext& c) { compressedTexSubImage(c, 2, target, format); });
}
GLINT_GL_API void GLAPIENTRY glCompressedTexSubImage3D(GLenum target, GLint level, GLint xoffset, GLint yoffset,
                                                       GLint zoffset, GLsizei width, GLsizei height, GLsizei depth,
                                                       GLenum format, GLsizei imageSize, const GLvoid* data) {
  listable([=](GlContext& c) { compressedTexSubImage(c, 3, target, format); });
}
GLINT_GL_API void GLAPIENTRY glGetCompressedTexImage(GLenum target, GLint level, GLvoid* img) {
  immediate([&](GlContext& c) {
    if (c.insideBeginEnd) return setError(c, GL_INVALID_OPERATION);
    TextureObject* t = boundTexture(c, target);
    if (!t || isProxy(target) || target == GL_TEXTURE_CUBE_MAP) return setError(c, GL_INVALID_ENUM);
    if (level < 0 || level >= maxLevelsFor(targetIndex(target))) return setError(c, GL_INVALID_VALUE);
    const bool cubeFace = target != GL_TEXTURE_1D && target != GL_TEXTURE_2D && target != GL_TEXTURE_3D;
    const bool present = level < t->texture.levelCount() && !t->texture.level(level, faceOf(target)).empty();
    if (!present) return cubeFace ? void() : setError(c, GL_INVALID_VALUE);
    setError(c, GL_INVALID_OPERATION);  // every glint image is uncompressed
  });
}
GLINT_GL_ALIAS(glCompressedTexImage1DARB, glCompressedTexImage1D);
GLINT_GL_ALIAS(glCompressedTexImage2DARB, glCompressedTexImage2D);
GLINT_GL_ALIAS(glCompressedTexImage3DARB, glCompressedTexImage3D);
GLINT_GL_ALIAS(glCompressedTexSubImage1DARB, glCompressedTexSubImage1D);
GLINT_GL_ALIAS(glCompressedTexSubImage2DARB, glCompressedTexSubImage2D);
GLINT_GL_ALIAS(glCompressedTexSubImage3DARB, glCompressedTexSubImage3D);
GLINT_GL_ALIAS(glGetCompressedTexImageARB, glGetCompressedTexImage);

// ---------------------------------------------------------------------------------------------
// Parameters (the enum conversions are shared with sampler objects, texture_core.h)

namespace glint::gl {

bool wrapOf(GLenum v, glint::Wrap* out) {
  switch (v) {
    case GL_REPEAT: *out = glint::Wrap::Repeat; return true;
    case GL_CLAMP: *out = glint::Wrap::Clamp; return true;
    case GL_CLAMP_TO_EDGE: *out = glint::Wrap::ClampToEdge; return true;
    case GL_CLAMP_TO_BORDER: *out = glint::Wrap::ClampToBorder; return true;
    case GL_MIRRORED_REPEAT: *out = glint::Wrap::MirroredRepeat; return true;
    default: return false;
  }
}
GLenum wrapEnum(glint::Wrap w) {
  switch (w) {
    case glint::Wrap::Repeat: return GL_REPEAT;
    case glint::Wrap::Clamp: return GL_CLAMP;
    case glint::Wrap::ClampToEdge: return GL_CLAMP_TO_EDGE;
    case glint::Wrap::ClampToBorder: return GL_CLAMP_TO_BORDER;
    default: return GL_MIRRORED_REPEAT;
  }
}
bool filterOf(GLenum v, bool min, glint::Filter* out) {
  switch (v) {
    case GL_NEAREST: *out = glint::Filter::Nearest; return true;
    case GL_LINEAR: *out = glint::Filter::Linear; return true;
    default: break;
  }
  if (!min) return false;
  switch (v) {
    case GL_NEAREST_MIPMAP_NEAREST: *out = glint::Filter::NearestMipmapNearest; return true;
    case GL_LINEAR_MIPMAP_NEAREST: *out = glint::Filter::LinearMipmapNearest; return true;
    case GL_NEAREST_MIPMAP_LINEAR: *out = glint::Filter::NearestMipmapLinear; return true;
    case GL_LINEAR_MIPMAP_LINEAR: *out = glint::Filter::LinearMipmapLinear; return true;
    default: return false;
  }
}
GLenum filterEnum(glint::Filter f) {
  static constexpr GLenum kE[] = {GL_NEAREST, GL_LINEAR, GL_NEAREST_MIPMAP_NEAREST, GL_LINEAR_MIPMAP_NEAREST,
                                  GL_NEAREST_MIPMAP_LINEAR, GL_LINEAR_MIPMAP_LINEAR};
  return kE[int(f)];
}

bool swizzleOf(GLenum v, glint::Swizzle* out) {
  switch (v) {
    case GL_RED: *out = glint::Swizzle::Red; return true;
    case GL_GREEN: *out = glint::Swizzle::Green; return true;
    case GL_BLUE: *out = glint::Swizzle::Blue; return true;
    case GL_ALPHA: *out = glint::Swizzle::Alpha; return true;
    case GL_ZERO: *out = glint::Swizzle::Zero; return true;
    case GL_ONE: *out = glint::Swizzle::One; return true;
    default: return false;
  }
}
GLenum swizzleEnum(glint::Swizzle w) {
  static constexpr GLenum kE[] = {GL_RED, GL_GREEN, GL_BLUE, GL_ALPHA, GL_ZERO, GL_ONE};
  return kE[int(w)];
}

}  // namespace glint::gl

namespace {

int texParamCount(GLenum pname) { return pname == GL_TEXTURE_BORDER_COLOR || pname == GL_TEXTURE_SWIZZLE_RGBA ? 4 : 1; }

void texParameter(GlContext& c, GLenum target, GLenum pname, const float* v, const GLint* borderWords) {
  if (!beginStateChange(c)) return;
  int ti = targetIndex(target);
  // Buffer textures have no sampling parameters (GL 3.1 section 3.8.5).
  if (ti < 0 || ti == kTexBuffer || isProxy(target) || (ti == kTexCube && target != GL_TEXTURE_CUBE_MAP))
    return setError(c, GL_INVALID_ENUM);
  TextureObject& t = *boundTexture(c, target);
  glint::SamplerState s = t.sampler;
  GLenum e = enumFromFloat(v[0]);
  switch (pname) {
    case GL_TEXTURE_WRAP_S: case GL_TEXTURE_WRAP_T: case GL_TEXTURE_WRAP_R: {
      // GL 3.2 core removed GL_CLAMP; rectangle textures do not repeat (ARB_texture_rectangle).
      glint::Wrap* w = pname == GL_TEXTURE_WRAP_S ? &s.wrapS : pname == GL_TEXTURE_WRAP_T ? &s.wrapT : &s.wrapR;
      if ((e == GL_CLAMP && shaderState(c).coreMajor != 0) || !wrapOf(e, w)) return setError(c, GL_INVALID_ENUM);
      if (ti == kTexRect && (*w == glint::Wrap::Repeat || *w == glint::Wrap::MirroredRepeat))
        return setError(c, GL_INVALID_ENUM);
      break;
    }
    case GL_TEXTURE_MIN_FILTER:
      if (!filterOf(e, true, &s.minFilter)) return setError(c, GL_INVALID_ENUM);
      // A rectangle texture has no mipmaps to filter between.
      if (ti == kTexRect && s.minFilter != glint::Filter::Nearest && s.minFilter != glint::Filter::Linear)
        return setError(c, GL_INVALID_ENUM);
      break;
    case GL_TEXTURE_MAG_FILTER: if (!filterOf(e, false, &s.magFilter)) return setError(c, GL_INVALID_ENUM); break;
    case GL_TEXTURE_BORDER_COLOR:
      if (borderWords) {
        // glTexParameterIiv / Iuiv: the words as given, read as integers by integer textures.
        std::memcpy(&s.borderColor, borderWords, sizeof s.borderColor);
        break;
      }
      s.borderColor = {std::clamp(v[0], 0.0f, 1.0f), std::clamp(v[1], 0.0f, 1.0f), std::clamp(v[2], 0.0f, 1.0f), std::clamp(v[3], 0.0f, 1.0f)};
      break;
    case GL_TEXTURE_SWIZZLE_R: case GL_TEXTURE_SWIZZLE_G: case GL_TEXTURE_SWIZZLE_B: case GL_TEXTURE_SWIZZLE_A:
      if (!swizzleOf(e, &s.swizzle[pname - GL_TEXTURE_SWIZZLE_R])) return setError(c, GL_INVALID_ENUM);
      break;
    case GL_TEXTURE_SWIZZLE_RGBA:
      for (int i = 0; i < 4; ++i)
        if (!swizzleOf(enumFromFloat(v[i]), &s.swizzle[size_t(i)])) return setError(c, GL_INVALID_ENUM);
      break;
    case GL_TEXTURE_PRIORITY: t.priority = std::clamp(v[0], 0.0f, 1.0f); break;
    case GL_TEXTURE_MIN_LOD: s.minLod = v[0]; break;
    case GL_TEXTURE_MAX_LOD: s.maxLod = v[0]; break;
    case GL_TEXTURE_BASE_LEVEL:
      if (!(v[0] >= 0.0f)) return setError(c, GL_INVALID_VALUE);
      if (ti == kTexRect && v[0] != 0.0f) return setError(c, GL_INVALID_OPERATION);
      s.baseLevel = int(std::min(v[0], 1073741824.0f));
      break;
    case GL_TEXTURE_MAX_LEVEL:
      if (!(v[0] >= 0.0f)) return setError(c, GL_INVALID_VALUE);
      s.maxLevel = int(std::min(v[0], 1073741824.0f));
      break;
    case GL_TEXTURE_LOD_BIAS: s.lodBias = v[0]; break;
    case GL_GENERATE_MIPMAP: t.generateMipmap = v[0] != 0.0f; break;
    case GL_DEPTH_TEXTURE_MODE:
      if (e != GL_LUMINANCE && e != GL_INTENSITY && e != GL_ALPHA) return setError(c, GL_INVALID_ENUM);
      t.depthTextureMode = e;
      s.depthMode = e == GL_LUMINANCE ? glint::DepthTextureMode::Luminance
                    : e == GL_INTENSITY ? glint::DepthTextureMode::Intensity : glint::DepthTextureMode::Alpha;
      break;
    case GL_TEXTURE_COMPARE_MODE:
      if (e != GL_NONE && e != GL_COMPARE_R_TO_TEXTURE) return setError(c, GL_INVALID_ENUM);
      t.compareMode = e;
      s.compareEnabled = e == GL_COMPARE_R_TO_TEXTURE;
      break;
    case GL_TEXTURE_COMPARE_FUNC:
      if (e < GL_NEVER || e > GL_ALWAYS) return setError(c, GL_INVALID_ENUM);
      t.compareFunc = e;
      s.compareFunc = glint::CompareFunc(e - GL_NEVER);
      break;
    case GL_TEXTURE_MAX_ANISOTROPY_EXT:
      if (v[0] < 1.0f) return setError(c, GL_INVALID_VALUE);
      t.maxAnisotropy = v[0];
      break;
    default: return setError(c, GL_INVALID_ENUM);
  }
  flushRendering(c);
  t.sampler = s;
  t.texture.touch();
}

}  // namespace

GLINT_GL_API void GLAPIENTRY glTexParameterfv(GLenum target, GLenum pname, const GLfloat* params) {
  if (!currentContext()) return;
  std::array<float, 4> v{};
  for (int i = 0; i < texParamCount(pname); ++i) v[i] = params[i];
  listable([=](GlContext& c) { texParameter(c, target, pname, v.data(), nullptr); });
}
GLINT_GL_API void GLAPIENTRY glTexParameteriv(GLenum target, GLenum pname, const GLint* params) {
  if (!currentContext()) return;
  std::array<float, 4> v{};
  for (int i = 0; i < texParamCount(pname); ++i)
    v[i] = pname == GL_TEXTURE_BORDER_COLOR ? normalizedFrom(params[i]) : float(params[i]);
  listable([=](GlContext& c) { texParameter(c, target, pname, v.data(), nullptr); });
}
// GL 3.0: as glTexParameteriv, except that the border colour is taken as integer words.
GLINT_GL_API void GLAPIENTRY glTexParameterIiv(GLenum target, GLenum pname, const GLint* params) {
  if (!currentContext()) return;
  std::array<float, 4> v{};
  std::array<GLint, 4> words{};
  for (int i = 0; i < texParamCount(pname); ++i) v[i] = float(words[size_t(i)] = params[i]);
  const bool border = pname == GL_TEXTURE_BORDER_COLOR;
  listable([=](GlContext& c) { texParameter(c, target, pname, v.data(), border ? words.data() : nullptr); });
}
GLINT_GL_API void GLAPIENTRY glTexParameterIuiv(GLenum target, GLenum pname, const GLuint* params) {
  if (!currentContext()) return;
  std::array<GLint, 4> words{};
  for (int i = 0; i < texParamCount(pname); ++i) words[size_t(i)] = GLint(params[i]);
  glTexParameterIiv(target, pname, words.data());
}
GLINT_GL_ALIAS(glTexParameterIivEXT, glTexParameterIiv);
GLINT_GL_ALIAS(glTexParameterIuivEXT, glTexParameterIuiv);
GLINT_GL_API void GLAPIENTRY glTexParameterf(GLenum target, GLenum pname, GLfloat param) {
  if (pname == GL_TEXTURE_BORDER_COLOR || pname == GL_TEXTURE_SWIZZLE_RGBA)
    return immediate([](GlContext& c) { setError(c, GL_INVALID_ENUM); });
  glTexParameterfv(target, pname, &param);
}
GLINT_GL_API void GLAPIENTRY glTexParameteri(GLenum target, GLenum pname, GLint param) {
  glTexParameterf(target, pname, float(param));
}

namespace {
// Returns the count written (0: error recorded); `color` marks values that convert as colours.
int getTexParameter(GlContext& c, GLenum target, GLenum pname, double* out, bool* color) {
  *color = false;
  if (c.insideBeginEnd) return setError(c, GL_INVALID_OPERATION), 0;
  int ti = targetIndex(target);
  if (ti < 0 || ti == kTexBuffer || isProxy(target) || (ti == kTexCube && target != GL_TEXTURE_CUBE_MAP))
    return setError(c, GL_INVALID_ENUM), 0;
  const TextureObject& t = *boundTexture(c, target);
  const glint::SamplerState& s = t.sampler;
  switch (pname) {
    case GL_TEXTURE_WRAP_S: out[0] = wrapEnum(s.wrapS); return 1;
    case GL_TEXTURE_WRAP_T: out[0] = wrapEnum(s.wrapT); return 1;
    case GL_TEXTURE_WRAP_R: out[0] = wrapEnum(s.wrapR); return 1;
    case GL_TEXTURE_MIN_FILTER: out[0] = filterEnum(s.minFilter); return 1;
    case GL_TEXTURE_MAG_FILTER: out[0] = filterEnum(s.magFilter); return 1;
    case GL_TEXTURE_BORDER_COLOR: *color = true; for (int i = 0; i < 4; ++i) out[i] = s.borderColor[i]; return 4;
    case GL_TEXTURE_PRIORITY: *color = true; out[0] = t.priority; return 1;
    case GL_TEXTURE_RESIDENT: out[0] = 1; return 1;
    case GL_TEXTURE_MIN_LOD: out[0] = s.minLod; return 1;
    case GL_TEXTURE_MAX_LOD: out[0] = s.maxLod; return 1;
    case GL_TEXTURE_BASE_LEVEL: out[0] = s.baseLevel; return 1;
    case GL_TEXTURE_MAX_LEVEL: out[0] = s.maxLevel; return 1;
    case GL_TEXTURE_LOD_BIAS: out[0] = s.lodBias; return 1;
    case GL_GENERATE_MIPMAP: out[0] = t.generateMipmap; return 1;
    case GL_DEPTH_TEXTURE_MODE: out[0] = t.depthTextureMode; return 1;
    case GL_TEXTURE_COMPARE_MODE: out[0] = t.compareMode; return 1;
    case GL_TEXTURE_COMPARE_FUNC: out[0] = t.compareFunc; return 1;
    case GL_TEXTURE_MAX_ANISOTROPY_EXT: out[0] = t.maxAnisotropy; return 1;
    case GL_TEXTURE_SWIZZLE_R: case GL_TEXTURE_SWIZZLE_G: case GL_TEXTURE_SWIZZLE_B: case GL_TEXTURE_SWIZZLE_A:
      out[0] = swizzleEnum(s.swizzle[pname - GL_TEXTURE_SWIZZLE_R]);
      return 1;
    case GL_TEXTURE_SWIZZLE_RGBA: for (int i = 0; i < 4; ++i) out[i] = swizzleEnum(s.swizzle[size_t(i)]); return 4;
    case GL_TEXTURE_IMMUTABLE_FORMAT: out[0] = t.core.immutable; return 1;
    case GL_TEXTURE_IMMUTABLE_LEVELS: out[0] = t.core.immutableLevels; return 1;
    default: return setError(c, GL_INVALID_ENUM), 0;
  }
}
}  // namespace

GLINT_GL_API void GLAPIENTRY glGetTexParameterfv(GLenum target, GLenum pname, GLfloat* params) {
  immediate([&](GlContext& c) {
    double v[4];
    bool color;
    int n = getTexParameter(c, target, pname, v, &color);
    for (int i = 0; i < n; ++i) params[i] = float(v[i]);
  });
}
GLINT_GL_API void GLAPIENTRY glGetTexParameteriv(GLenum target, GLenum pname, GLint* params) {
  immediate([&](GlContext& c) {
    double v[4];
    bool color;
    int n = getTexParameter(c, target, pname, v, &color);
    for (int i = 0; i < n; ++i) params[i] = color ? integerFromNormalized(float(v[i])) : GLint(std::lround(v[i]));
  });
}
// GL 3.0: the border colour as the integer words it holds (glTexParameterIiv's, or a float's bits).
GLINT_GL_API void GLAPIENTRY glGetTexParameterIiv(GLenum target, GLenum pname, GLint* params) {
  immediate([&](GlContext& c) {
    double v[4];
    bool color;
    int n = getTexParameter(c, target, pname, v, &color);
    if (n > 0 && pname == GL_TEXTURE_BORDER_COLOR) {
      std::memcpy(params, &boundTexture(c, target)->sampler.borderColor, 16);
      return;
    }
    for (int i = 0; i < n; ++i) params[i] = GLint(std::lround(v[i]));
  });
}
GLINT_GL_API void GLAPIENTRY glGetTexParameterIuiv(GLenum target, GLenum pname, GLuint* params) {
  glGetTexParameterIiv(target, pname, reinterpret_cast<GLint*>(params));
}
GLINT_GL_ALIAS(glGetTexParameterIivEXT, glGetTexParameterIiv);
GLINT_GL_ALIAS(glGetTexParameterIuivEXT, glGetTexParameterIuiv);

namespace {
// glGetTexLevelParameter of a GL 3.x format's sizes and component types (GL 3.3 Table 6.17):
// writes *params and returns 1 when pname is one of those and the level's format is in
// texture_formats.h's table, else 0.
int coreLevelParameter(const TextureLevelInfo& info, bool present, GLenum pname, GLint* params) {
  const CoreTexFormat* f = coreTexFormat(info.internalFormat);
  if (!f) return 0;
  const GLenum colorType = f->kind == TexelKind::Float ? GL_FLOAT
                           : f->kind == TexelKind::Int ? GL_INT
                           : f->kind == TexelKind::Uint ? GL_UNSIGNED_INT
                           : f->kind == TexelKind::Snorm ? GL_SIGNED_NORMALIZED
                                                         : GL_UNSIGNED_NORMALIZED;
  auto size = [&](int bits) { return present ? bits : 0; };
  auto type = [&](int bits, GLenum t) { return present && bits > 0 ? GLint(t) : GLint(GL_NONE); };
  const GLenum depthType = f->depth == 32 ? GL_FLOAT : GL_UNSIGNED_NORMALIZED;
  switch (pname) {
    case GL_TEXTURE_RED_SIZE: *params = size(f->red); return 1;
    case GL_TEXTURE_GREEN_SIZE: *params = size(f->green); return 1;
    case GL_TEXTURE_BLUE_SIZE: *params = size(f->blue); return 1;
    case GL_TEXTURE_ALPHA_SIZE: *params = size(f->alpha); return 1;
    case GL_TEXTURE_LUMINANCE_SIZE: case GL_TEXTURE_INTENSITY_SIZE: *params = 0; return 1;
    case GL_TEXTURE_DEPTH_SIZE: *params = size(f->depth); return 1;
    case GL_TEXTURE_STENCIL_SIZE: *params = size(f->stencil); return 1;
    case GL_TEXTURE_SHARED_SIZE: *params = size(f->shared); return 1;
    case GL_TEXTURE_RED_TYPE: *params = type(f->red, colorType); return 1;
    case GL_TEXTURE_GREEN_TYPE: *params = type(f->green, colorType); return 1;
    case GL_TEXTURE_BLUE_TYPE: *params = type(f->blue, colorType); return 1;
    case GL_TEXTURE_ALPHA_TYPE: *params = type(f->alpha, colorType); return 1;
    case GL_TEXTURE_LUMINANCE_TYPE: case GL_TEXTURE_INTENSITY_TYPE: *params = GL_NONE; return 1;
    case GL_TEXTURE_DEPTH_TYPE: *params = type(f->depth, depthType); return 1;
    default: return 0;
  }
}
}  // namespace

GLINT_GL_API void GLAPIENTRY glGetTexLevelParameteriv(GLenum target, GLint level, GLenum pname, GLint* params) {
  immediate([&](GlContext& c) {
    if (c.insideBeginEnd) return setError(c, GL_INVALID_OPERATION);
    int ti = targetIndex(target);
    if (ti < 0 || target == GL_TEXTURE_CUBE_MAP) return setError(c, GL_INVALID_ENUM);
    if (level < 0 || level >= maxLevelsFor(ti)) return setError(c, GL_INVALID_VALUE);
    const TextureObject& t = *boundTexture(c, target);
    TextureLevelInfo bufferInfo;
    if (ti == kTexBuffer) {
      // GL 4.3 section 8.11: a buffer texture's one level is its texels in the buffer.
      switch (pname) {
        case GL_TEXTURE_BUFFER_DATA_STORE_BINDING: *params = t.buffer.buffer ? GLint(t.buffer.buffer->name) : 0; return;
        case GL_TEXTURE_BUFFER_OFFSET: *params = GLint(t.buffer.offset); return;
        case GL_TEXTURE_BUFFER_SIZE:
          *params = GLint(t.buffer.ranged ? t.buffer.size : t.buffer.buffer ? int64_t(t.buffer.buffer->data.size()) : 0);
          return;
        default: break;
      }
      bufferInfo.internalFormat = t.buffer.internalFormat;
      if (t.buffer.buffer) {
        bufferInfo.width = int(t.texture.bufferView().texelCount());
        bufferInfo.height = bufferInfo.depth = 1;
      }
    }
    const TextureLevelInfo& info = ti == kTexBuffer ? bufferInfo : t.levels[faceOf(target)][level];
    GLenum base = baseInternalFormat(info.internalFormat);
    bool present = info.width > 0;
    auto bits = [&](bool has, int n) { return present && has ? n : 0; };
    bool rgb = base == GL_RGB || base == GL_RGBA;
    if (int n = coreLevelParameter(info, present, pname, params)) return void(n);
    switch (pname) {
      case GL_TEXTURE_WIDTH: *params = info.width; break;
      case GL_TEXTURE_HEIGHT: *params = info.height; break;
      case GL_TEXTURE_DEPTH: *params = info.depth; break;
      case GL_TEXTURE_BORDER: *params = info.border; break;
      case GL_TEXTURE_INTERNAL_FORMAT: *params = GLint(info.internalFormat); break;
      case GL_TEXTURE_RED_SIZE: case GL_TEXTURE_GREEN_SIZE: case GL_TEXTURE_BLUE_SIZE: *params = bits(rgb, 8); break;
      case GL_TEXTURE_ALPHA_SIZE: *params = bits(base == GL_RGBA || base == GL_ALPHA || base == GL_LUMINANCE_ALPHA, 8); break;
      case GL_TEXTURE_LUMINANCE_SIZE: *params = bits(base == GL_LUMINANCE || base == GL_LUMINANCE_ALPHA, 8); break;
      case GL_TEXTURE_INTENSITY_SIZE: *params = bits(base == GL_INTENSITY, 8); break;
      case GL_TEXTURE_DEPTH_SIZE: *params = bits(base == GL_DEPTH_COMPONENT, info.internalFormat == GL_DEPTH_COMPONENT32 ? 32 : 24); break;
      case GL_TEXTURE_COMPRESSED: *params = GL_FALSE; break;
      case GL_TEXTURE_COMPRESSED_IMAGE_SIZE: setError(c, GL_INVALID_OPERATION); break;
      case GL_TEXTURE_STENCIL_SIZE: case GL_TEXTURE_SHARED_SIZE: *params = 0; break;
      case GL_TEXTURE_RED_TYPE: case GL_TEXTURE_GREEN_TYPE: case GL_TEXTURE_BLUE_TYPE:
        *params = bits(rgb, 1) ? GL_UNSIGNED_NORMALIZED : GL_NONE;
        break;
      case GL_TEXTURE_ALPHA_TYPE:
        *params = bits(base == GL_RGBA || base == GL_ALPHA || base == GL_LUMINANCE_ALPHA, 1) ? GL_UNSIGNED_NORMALIZED : GL_NONE;
        break;
      case GL_TEXTURE_LUMINANCE_TYPE:
        *params = bits(base == GL_LUMINANCE || base == GL_LUMINANCE_ALPHA, 1) ? GL_UNSIGNED_NORMALIZED : GL_NONE;
        break;
      case GL_TEXTURE_INTENSITY_TYPE: *params = bits(base == GL_INTENSITY, 1) ? GL_UNSIGNED_NORMALIZED : GL_NONE; break;
      case GL_TEXTURE_DEPTH_TYPE: *params = bits(base == GL_DEPTH_COMPONENT, 1) ? GL_UNSIGNED_NORMALIZED : GL_NONE; break;
      default: setError(c, GL_INVALID_ENUM);
    }
  });
}
GLINT_GL_API void GLAPIENTRY glGetTexLevelParameterfv(GLenum target, GLint level, GLenum pname, GLfloat* params) {
  GLint v = 0;
  GlContext* c = currentContext();
  if (!c) return;
  GLenum before = c->error;
  c->error = GL_NO_ERROR;
  glGetTexLevelParameteriv(target, level, pname, &v);
  GLenum e = c->error;
  c->error = before;
  if (e != GL_NO_ERROR) return setError(*c, e);
  *params = float(v);
}

// ---------------------------------------------------------------------------------------------
// Texture environment and coordinate generation (sections 3.8.13, 2.11.4)

namespace {

void texEnv(GlContext& c, GLenum target, GLenum pname, const float* v) {
  if (!beginStateChange(c)) return;
  TexEnvState& e = c.s.texture.unit[c.s.texture.activeUnit].env;
  GLenum x = enumFromFloat(v[0]);
  if (target == GL_TEXTURE_FILTER_CONTROL) {
    if (pname != GL_TEXTURE_LOD_BIAS) return setError(c, GL_INVALID_ENUM);
    e.lodBias = v[0];
    return;
  }
  if (target == GL_POINT_SPRITE_ARB) {
    if (pname != GL_COORD_REPLACE_ARB) return setError(c, GL_INVALID_ENUM);
    e.coordReplace = v[0] != 0.0f;
    return;
  }
  if (target != GL_TEXTURE_ENV) return setError(c, GL_INVALID_ENUM);
  // GL_ZERO / GL_ONE come from ATI_texture_env_combine3, which Mesa accepts on every driver.
  auto validSource = [](GLenum s) {
    return s == GL_TEXTURE || s == GL_CONSTANT || s == GL_PRIMARY_COLOR || s == GL_PREVIOUS || s == GL_ZERO || s == GL_ONE ||
           (s >= GL_TEXTURE0 && s < GL_TEXTURE0 + kMaxTextureUnits);
  };
  switch (pname) {
    case GL_TEXTURE_ENV_MODE:
      if (x != GL_MODULATE && x != GL_DECAL && x != GL_BLEND && x != GL_REPLACE && x != GL_ADD && x != GL_COMBINE)
        return setError(c, GL_INVALID_ENUM);
      e.mode = x;
      break;
    case GL_TEXTURE_ENV_COLOR:
      e.color = {std::clamp(v[0], 0.0f, 1.0f), std::clamp(v[1], 0.0f, 1.0f), std::clamp(v[2], 0.0f, 1.0f), std::clamp(v[3], 0.0f, 1.0f)};
      break;
    case GL_COMBINE_RGB:
    case GL_COMBINE_ALPHA: {
      bool ok = x == GL_REPLACE || x == GL_MODULATE || x == GL_ADD || x == GL_ADD_SIGNED || x == GL_INTERPOLATE ||
                x == GL_SUBTRACT || (pname == GL_COMBINE_RGB && (x == GL_DOT3_RGB || x == GL_DOT3_RGBA));
      if (!ok) return setError(c, GL_INVALID_ENUM);
      (pname == GL_COMBINE_RGB ? e.combineRgb : e.combineAlpha) = x;
      break;
    }
    case GL_SOURCE0_RGB: case GL_SOURCE1_RGB: case GL_SOURCE2_RGB:
      if (!validSource(x)) return setError(c, GL_INVALID_ENUM);
      e.sourceRgb[pname - GL_SOURCE0_RGB] = x;
      break;
    case GL_SOURCE0_ALPHA: case GL_SOURCE1_ALPHA: case GL_SOURCE2_ALPHA:
      if (!validSource(x)) return setError(c, GL_INVALID_ENUM);
      e.sourceAlpha[pname - GL_SOURCE0_ALPHA] = x;
      break;
    case GL_OPERAND0_RGB: case GL_OPERAND1_RGB: case GL_OPERAND2_RGB:
      if (x != GL_SRC_COLOR && x != GL_ONE_MINUS_SRC_COLOR && x != GL_SRC_ALPHA && x != GL_ONE_MINUS_SRC_ALPHA)
        return setError(c, GL_INVALID_ENUM);
      e.operandRgb[pname - GL_OPERAND0_RGB] = x;
      break;
    case GL_OPERAND0_ALPHA: case GL_OPERAND1_ALPHA: case GL_OPERAND2_ALPHA:
      if (x != GL_SRC_ALPHA && x != GL_ONE_MINUS_SRC_ALPHA) return setError(c, GL_INVALID_ENUM);
      e.operandAlpha[pname - GL_OPERAND0_ALPHA] = x;
      break;
    case GL_RGB_SCALE:
    case GL_ALPHA_SCALE:
      if (v[0] != 1.0f && v[0] != 2.0f && v[0] != 4.0f) return setError(c, GL_INVALID_VALUE);
      (pname == GL_RGB_SCALE ? e.rgbScale : e.alphaScale) = v[0];
      break;
    default: setError(c, GL_INVALID_ENUM);
  }
}

int texEnvCount(GLenum pname) { return pname == GL_TEXTURE_ENV_COLOR ? 4 : 1; }

void texGen(GlContext& c, GLenum coord, GLenum pname, const float* v) {
  if (!beginStateChange(c)) return;
  if (coord < GL_S || coord > GL_Q) return setError(c, GL_INVALID_ENUM);
  TexGenCoord& g = c.s.texture.unit[c.s.texture.activeUnit].gen[coord - GL_S];
  switch (pname) {
    case GL_TEXTURE_GEN_MODE: {
      GLenum m = enumFromFloat(v[0]);
      bool ok = m == GL_OBJECT_LINEAR || m == GL_EYE_LINEAR || m == GL_SPHERE_MAP || m == GL_REFLECTION_MAP ||
                m == GL_NORMAL_MAP;
      // Sphere maps apply to s and t only; reflection / normal maps to s, t, r (Table 2.7).
      if (!ok || (m == GL_SPHERE_MAP && coord > GL_T) || ((m == GL_REFLECTION_MAP || m == GL_NORMAL_MAP) && coord == GL_Q))
        return setError(c, GL_INVALID_ENUM);
      g.mode = m;
      break;
    }
    case GL_OBJECT_PLANE: g.objectPlane = {v[0], v[1], v[2], v[3]}; break;
    case GL_EYE_PLANE: g.eyePlane = planeToEye(c.modelview.top(), {v[0], v[1], v[2], v[3]}); break;
    default: setError(c, GL_INVALID_ENUM);
  }
}
int texGenCount(GLenum pname) { return pname == GL_TEXTURE_GEN_MODE ? 1 : 4; }

}  // namespace

GLINT_GL_API void GLAPIENTRY glTexEnvfv(GLenum target, GLenum pname, const GLfloat* params) {
  if (!currentContext()) return;
  std::array<float, 4> v{};
  for (int i = 0; i < texEnvCount(pname); ++i) v[i] = params[i];
  listable([=](GlContext& c) { texEnv(c, target, pname, v.data()); });
}
GLINT_GL_API void GLAPIENTRY glTexEnviv(GLenum target, GLenum pname, const GLint* params) {
  if (!currentContext()) return;
  std::array<float, 4> v{};
  for (int i = 0; i < texEnvCount(pname); ++i) v[i] = pname == GL_TEXTURE_ENV_COLOR ? normalizedFrom(params[i]) : float(params[i]);
  listable([=](GlContext& c) { texEnv(c, target, pname, v.data()); });
}
GLINT_GL_API void GLAPIENTRY glTexEnvf(GLenum target, GLenum pname, GLfloat param) {
  if (pname == GL_TEXTURE_ENV_COLOR) return immediate([](GlContext& c) { setError(c, GL_INVALID_ENUM); });
  glTexEnvfv(target, pname, &param);
}
GLINT_GL_API void GLAPIENTRY glTexEnvi(GLenum target, GLenum pname, GLint param) { glTexEnvf(target, pname, float(param)); }

GLINT_GL_API void GLAPIENTRY glGetTexEnvfv(GLenum target, GLenum pname, GLfloat* params) {
  immediate([&](GlContext& c) {
    if (c.insideBeginEnd) return setError(c, GL_INVALID_OPERATION);
    const TexEnvState& e = c.s.texture.unit[c.s.texture.activeUnit].env;
    if (target == GL_TEXTURE_FILTER_CONTROL && pname == GL_TEXTURE_LOD_BIAS) return void(*params = e.lodBias);
    if (target == GL_POINT_SPRITE_ARB && pname == GL_COORD_REPLACE_ARB) return void(*params = e.coordReplace);
    if (target != GL_TEXTURE_ENV) return setError(c, GL_INVALID_ENUM);
    switch (pname) {
      case GL_TEXTURE_ENV_MODE: *params = float(e.mode); break;
      case GL_TEXTURE_ENV_COLOR: for (int i = 0; i < 4; ++i) params[i] = e.color[i]; break;
      case GL_COMBINE_RGB: *params = float(e.combineRgb); break;
      case GL_COMBINE_ALPHA: *params = float(e.combineAlpha); break;
      case GL_SOURCE0_RGB: case GL_SOURCE1_RGB: case GL_SOURCE2_RGB: *params = float(e.sourceRgb[pname - GL_SOURCE0_RGB]); break;
      case GL_SOURCE0_ALPHA: case GL_SOURCE1_ALPHA: case GL_SOURCE2_ALPHA: *params = float(e.sourceAlpha[pname - GL_SOURCE0_ALPHA]); break;
      case GL_OPERAND0_RGB: case GL_OPERAND1_RGB: case GL_OPERAND2_RGB: *params = float(e.operandRgb[pname - GL_OPERAND0_RGB]); break;
      case GL_OPERAND0_ALPHA: case GL_OPERAND1_ALPHA: case GL_OPERAND2_ALPHA: *params = float(e.operandAlpha[pname - GL_OPERAND0_ALPHA]); break;
      case GL_RGB_SCALE: *params = e.rgbScale; break;
      case GL_ALPHA_SCALE: *params = e.alphaScale; break;
      default: setError(c, GL_INVALID_ENUM);
    }
  });
}
GLINT_GL_API void GLAPIENTRY glGetTexEnviv(GLenum target, GLenum pname, GLint* params) {
  GLfloat v[4] = {};
  GlContext* c = currentContext();
  if (!c) return;
  GLenum before = c->error;
  c->error = GL_NO_ERROR;
  glGetTexEnvfv(target, pname, v);
  GLenum e = c->error;
  c->error = before;
  if (e != GL_NO_ERROR) return setError(*c, e);
  for (int i = 0; i < texEnvCount(pname); ++i)
    params[i] = pname == GL_TEXTURE_ENV_COLOR ? integerFromNormalized(v[i]) : GLint(std::lround(v[i]));
}

GLINT_GL_API void GLAPIENTRY glTexGenfv(GLenum coord, GLenum pname, const GLfloat* params) {
  if (!currentContext()) return;
  std::array<float, 4> v{};
  for (int i = 0; i < texGenCount(pname); ++i) v[i] = params[i];
  listable([=](GlContext& c) { texGen(c, coord, pname, v.data()); });
}
GLINT_GL_API void GLAPIENTRY glTexGendv(GLenum coord, GLenum pname, const GLdouble* params) {
  if (!currentContext()) return;
  float v[4] = {};
  for (int i = 0; i < texGenCount(pname); ++i) v[i] = float(params[i]);
  glTexGenfv(coord, pname, v);
}
GLINT_GL_API void GLAPIENTRY glTexGeniv(GLenum coord, GLenum pname, const GLint* params) {
  if (!currentContext()) return;
  float v[4] = {};
  for (int i = 0; i < texGenCount(pname); ++i) v[i] = float(params[i]);
  glTexGenfv(coord, pname, v);
}
// Like glLightf: the plane pnames take (param, 0, 0, 0), as in Mesa.
GLINT_GL_API void GLAPIENTRY glTexGenf(GLenum coord, GLenum pname, GLfloat param) {
  const GLfloat v[4] = {param, 0.0f, 0.0f, 0.0f};
  glTexGenfv(coord, pname, v);
}
GLINT_GL_API void GLAPIENTRY glTexGend(GLenum coord, GLenum pname, GLdouble param) { glTexGenf(coord, pname, float(param)); }
GLINT_GL_API void GLAPIENTRY glTexGeni(GLenum coord, GLenum pname, GLint param) { glTexGenf(coord, pname, float(param)); }

namespace {
// glGetTexGen{dfi}v: writes `params` only when the query succeeds (an error changes nothing).
template <class T, class Convert>
void getTexGen(GLenum coord, GLenum pname, T* params, Convert convert) {
  immediate([&](GlContext& c) {
    if (c.insideBeginEnd) return setError(c, GL_INVALID_OPERATION);
    if (coord < GL_S || coord > GL_Q) return setError(c, GL_INVALID_ENUM);
    const TexGenCoord& g = c.s.texture.unit[c.s.texture.activeUnit].gen[coord - GL_S];
    switch (pname) {
      case GL_TEXTURE_GEN_MODE: *params = convert(double(g.mode)); break;
      case GL_OBJECT_PLANE: for (int i = 0; i < 4; ++i) params[i] = convert(double(g.objectPlane[i])); break;
      case GL_EYE_PLANE: for (int i = 0; i < 4; ++i) params[i] = convert(double(g.eyePlane[i])); break;
      default: setError(c, GL_INVALID_ENUM);
    }
  });
}
}  // namespace

GLINT_GL_API void GLAPIENTRY glGetTexGendv(GLenum coord, GLenum pname, GLdouble* params) {
  getTexGen(coord, pname, params, [](double v) { return v; });
}
GLINT_GL_API void GLAPIENTRY glGetTexGenfv(GLenum coord, GLenum pname, GLfloat* params) {
  getTexGen(coord, pname, params, [](double v) { return float(v); });
}
GLINT_GL_API void GLAPIENTRY glGetTexGeniv(GLenum coord, GLenum pname, GLint* params) {
  getTexGen(coord, pname, params, [](double v) { return GLint(std::lround(v)); });
}
