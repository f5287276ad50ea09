// GL 3.x texture entry points (see texture_core.h): sampler objects, glTexParameterI* /
// glGetTexParameterI*, glGenerateMipmap, and effectiveSampler for the draw code.
#include <algorithm>
#include <cmath>
#include <cstring>

#include "gl/draw.h"
#include "gl/state.h"
#include "gl/shader_state.h"
#include "gl/texture_core.h"
#include "gl/texture_formats.h"

namespace glint::gl {

glint::SamplerState effectiveSampler(const GlContext& c, int unit, const TextureObject& t) {
  glint::SamplerState s = t.sampler;
  if (unit >= 0 && unit < kMaxSamplerUnits) {
    if (const SamplerObject* so = c.textureCore.bound[size_t(unit)].get()) {
      const glint::SamplerState& o = so->state;
      s.wrapS = o.wrapS;
      s.wrapT = o.wrapT;
      s.wrapR = o.wrapR;
      s.minFilter = o.minFilter;
      s.magFilter = o.magFilter;
      s.lodBias = o.lodBias;
      s.minLod = o.minLod;
      s.maxLod = o.maxLod;
      s.borderColor = o.borderColor;
      s.compareEnabled = o.compareEnabled;
      s.compareFunc = o.compareFunc;
    }
  }
  return s;
}


int getTextureCoreValues(const GlContext& c, GLenum pname, double* out) {
  switch (pname) {
    case GL_SAMPLER_BINDING: {
      const SamplerObject* so = c.textureCore.bound[size_t(c.s.texture.activeUnit)].get();
      out[0] = so ? so->name : 0;
      return 1;
    }
    default: return 0;
  }
}

namespace {

SamplerObject* samplerObject(GlContext& c, GLuint name) {
  auto it = c.textureCore.samplers.find(name);
  return name != 0 && it != c.textureCore.samplers.end() ? it->second.get() : nullptr;
}

int samplerParamCount(GLenum pname) { return pname == GL_TEXTURE_BORDER_COLOR ? 4 : 1; }

// glSamplerParameter*: `v` the values as floats, `words` the integer border words of the I
// variants (else null). GL 3.3 section 3.8.2: the sampler pnames of glTexParameter, with its
// errors; a name that is no sampler object is INVALID_OPERATION.
void samplerParameter(GlContext& c, GLuint sampler, GLenum pname, const float* v, const GLint* words) {
  if (!beginStateChange(c)) return;
  SamplerObject* so = samplerObject(c, sampler);
  if (!so) return setError(c, GL_INVALID_OPERATION);
  glint::SamplerState s = so->state;
  const GLenum e = enumFromFloat(v[0]);
  switch (pname) {
    case GL_TEXTURE_WRAP_S: case GL_TEXTURE_WRAP_T: case GL_TEXTURE_WRAP_R: {
      glint::Wrap* w = pname == GL_TEXTURE_WRAP_S ? &s.wrapS : pname == GL_TEXTURE_WRAP_T ? &s.wrapT : &s.wrapR;
      if ((e == GL_CLAMP && shaderState(c).coreMajor != 0) || !wrapOf(e, w)) return setError(c, GL_INVALID_ENUM);
      break;
    }
    case GL_TEXTURE_MIN_FILTER: if (!filterOf(e, true, &s.minFilter)) return setError(c, GL_INVALID_ENUM); break;
    case GL_TEXTURE_MAG_FILTER: if (!filterOf(e, false, &s.magFilter)) return setError(c, GL_INVALID_ENUM); break;
    case GL_TEXTURE_MIN_LOD: s.minLod = v[0]; break;
    case GL_TEXTURE_MAX_LOD: s.maxLod = v[0]; break;
    case GL_TEXTURE_LOD_BIAS: s.lodBias = v[0]; break;
    case GL_TEXTURE_BORDER_COLOR:
      if (words) std::memcpy(&s.borderColor, words, sizeof s.borderColor);
      else s.borderColor = {v[0], v[1], v[2], v[3]};
      break;
    case GL_TEXTURE_COMPARE_MODE:
      if (e != GL_NONE && e != GL_COMPARE_REF_TO_TEXTURE) return setError(c, GL_INVALID_ENUM);
      so->compareMode = e;
      s.compareEnabled = e == GL_COMPARE_REF_TO_TEXTURE;
      break;
    case GL_TEXTURE_COMPARE_FUNC:
      if (e < GL_NEVER || e > GL_ALWAYS) return setError(c, GL_INVALID_ENUM);
      so->compareFunc = e;
      s.compareFunc = glint::CompareFunc(e - GL_NEVER);
      break;
    case GL_TEXTURE_MAX_ANISOTROPY_EXT:
      if (!(v[0] >= 1.0f)) return setError(c, GL_INVALID_VALUE);
      so->maxAnisotropy = v[0];
      break;
    default: return setError(c, GL_INVALID_ENUM);
  }
  flushRendering(c);
  so->state = s;
}

// glGetSamplerParameter*: the count written to out (0: error recorded); *color marks the border
// colour (converted as a colour by the integer query).
int getSamplerParameter(GlContext& c, GLuint sampler, GLenum pname, double* out, bool* color) {
  *color = false;
  if (c.insideBeginEnd) return setError(c, GL_INVALID_OPERATION), 0;
  SamplerObject* so = samplerObject(c, sampler);
  if (!so) return setError(c, GL_INVALID_OPERATION), 0;
  const glint::SamplerState& s = so->state;
  switch (pname) {
    case GL_TEXTURE_WRAP_S: out[0] = wrapEnum(s.wrapS); return 1;
    case GL_TEXTURE_WRAP_T: out[0] = wrapEnum(s.wrapT); return 1;
    case GL_TEXTURE_WRAP_R: out[0] = wrapEnum(s.wrapR); return 1;
    case GL_TEXTURE_MIN_FILTER: out[0] = filterEnum(s.minFilter); return 1;
    case GL_TEXTURE_MAG_FILTER: out[0] = filterEnum(s.magFilter); return 1;
    case GL_TEXTURE_MIN_LOD: out[0] = s.minLod; return 1;
    case GL_TEXTURE_MAX_LOD: out[0] = s.maxLod; return 1;
    case GL_TEXTURE_LOD_BIAS: out[0] = s.lodBias; return 1;
    case GL_TEXTURE_BORDER_COLOR: *color = true; for (int i = 0; i < 4; ++i) out[i] = s.borderColor[i]; return 4;
    case GL_TEXTURE_COMPARE_MODE: out[0] = so->compareMode; return 1;
    case GL_TEXTURE_COMPARE_FUNC: out[0] = so->compareFunc; return 1;
    case GL_TEXTURE_MAX_ANISOTROPY_EXT: out[0] = so->maxAnisotropy; return 1;
    default: return setError(c, GL_INVALID_ENUM), 0;
  }
}

}  // namespace

}  // namespace glint::gl

using namespace glint::gl;

// GL 3.3 sampler objects. As in Mesa, glGenSamplers creates the objects (glIsSampler is true
// before any bind). They live in the context, not in the share group.
GLINT_GL_API void GLAPIENTRY glGenSamplers(GLsizei n, GLuint* samplers) {
  immediate([&](GlContext& c) {
    if (c.insideBeginEnd) return setError(c, GL_INVALID_OPERATION);
    if (n < 0) return setError(c, GL_INVALID_VALUE);
    TextureCoreState& t = c.textureCore;
    for (GLsizei i = 0; i < n; ++i) {
      while (t.samplers.count(t.nextSampler) || t.nextSampler == 0) ++t.nextSampler;
      auto so = std::make_shared<SamplerObject>();
      so->name = t.nextSampler++;
      samplers[i] = so->name;
      t.samplers[so->name] = std::move(so);
    }
  });
}

GLINT_GL_API void GLAPIENTRY glDeleteSamplers(GLsizei count, const GLuint* samplers) {
  immediate([&](GlContext& c) {
    if (!beginStateChange(c)) return;
    if (count < 0) return setError(c, GL_INVALID_VALUE);
    flushRendering(c);
    TextureCoreState& t = c.textureCore;
    for (GLsizei i = 0; i < count; ++i) {
      auto it = t.samplers.find(samplers[i]);
      if (samplers[i] == 0 || it == t.samplers.end()) continue;
      // Deleting a bound sampler unbinds it from every unit (section 3.8.2).
      for (auto& b : t.bound)
        if (b == it->second) b.reset();
      t.samplers.erase(it);
    }
  });
}

GLINT_GL_API GLboolean GLAPIENTRY glIsSampler(GLuint sampler) {
  return immediateReturn<GLboolean>(GL_FALSE, [&](GlContext& c) -> GLboolean {
    if (c.insideBeginEnd) return setError(c, GL_INVALID_OPERATION), GL_FALSE;
    return samplerObject(c, sampler) ? GL_TRUE : GL_FALSE;
  });
}

GLINT_GL_API void GLAPIENTRY glBindSampler(GLuint unit, GLuint sampler) {
  immediate([&](GlContext& c) {
    if (!beginStateChange(c)) return;
    if (unit >= GLuint(kMaxTextureImageUnits)) return setError(c, GL_INVALID_VALUE);
    SamplerObject* so = samplerObject(c, sampler);
    if (sampler != 0 && !so) return setError(c, GL_INVALID_OPERATION);
    flushRendering(c);
    c.textureCore.bound[unit] = sampler ? c.textureCore.samplers[sampler] : nullptr;
  });
}

GLINT_GL_API void GLAPIENTRY glSamplerParameterfv(GLuint sampler, GLenum pname, const GLfloat* params) {
  if (!currentContext()) return;
  std::array<float, 4> v{};
  for (int i = 0; i < samplerParamCount(pname); ++i) v[size_t(i)] = params[i];
  immediate([&](GlContext& c) { samplerParameter(c, sampler, pname, v.data(), nullptr); });
}
GLINT_GL_API void GLAPIENTRY glSamplerParameteriv(GLuint sampler, GLenum pname, const GLint* params) {
  if (!currentContext()) return;
  std::array<float, 4> v{};
  for (int i = 0; i < samplerParamCount(pname); ++i)
    v[size_t(i)] = pname == GL_TEXTURE_BORDER_COLOR ? normalizedFrom(params[i]) : float(params[i]);
  immediate([&](GlContext& c) { samplerParameter(c, sampler, pname, v.data(), nullptr); });
}
GLINT_GL_API void GLAPIENTRY glSamplerParameterf(GLuint sampler, GLenum pname, GLfloat param) {
  if (pname == GL_TEXTURE_BORDER_COLOR) return immediate([](GlContext& c) { setError(c, GL_INVALID_ENUM); });
  glSamplerParameterfv(sampler, pname, &param);
}
GLINT_GL_API void GLAPIENTRY glSamplerParameteri(GLuint sampler, GLenum pname, GLint param) {
  if (pname == GL_TEXTURE_BORDER_COLOR) return immediate([](GlContext& c) { setError(c, GL_INVALID_ENUM); });
  glSamplerParameteriv(sampler, pname, &param);
}
GLINT_GL_API void GLAPIENTRY glSamplerParameterIiv(GLuint sampler, GLenum pname, const GLint* params) {
  if (!currentContext()) return;
  std::array<float, 4> v{};
  std::array<GLint, 4> words{};
  for (int i = 0; i < samplerParamCount(pname); ++i) v[size_t(i)] = float(words[size_t(i)] = params[i]);
  immediate([&](GlContext& c) {
    samplerParameter(c, sampler, pname, v.data(), pname == GL_TEXTURE_BORDER_COLOR ? words.data() : nullptr);
  });
}
GLINT_GL_API void GLAPIENTRY glSamplerParameterIuiv(GLuint sampler, GLenum pname, const GLuint* params) {
  if (!currentContext()) return;
  std::array<GLint, 4> words{};
  for (int i = 0; i < samplerParamCount(pname); ++i) words[size_t(i)] = GLint(params[i]);
  glSamplerParameterIiv(sampler, pname, words.data());
}

GLINT_GL_API void GLAPIENTRY glGetSamplerParameterfv(GLuint sampler, GLenum pname, GLfloat* params) {
  immediate([&](GlContext& c) {
    double v[4];
    bool color;
    const int n = getSamplerParameter(c, sampler, pname, v, &color);
    for (int i = 0; i < n; ++i) params[i] = float(v[i]);
  });
}
GLINT_GL_API void GLAPIENTRY glGetSamplerParameteriv(GLuint sampler, GLenum pname, GLint* params) {
  immediate([&](GlContext& c) {
    double v[4];
    bool color;
    const int n = getSamplerParameter(c, sampler, pname, v, &color);
    for (int i = 0; i < n; ++i) params[i] = color ? integerFromNormalized(float(v[i])) : GLint(std::lround(v[i]));
  });
}
GLINT_GL_API void GLAPIENTRY glGetSamplerParameterIiv(GLuint sampler, GLenum pname, GLint* params) {
  immediate([&](GlContext& c) {
    double v[4];
    bool color;
    const int n = getSamplerParameter(c, sampler, pname, v, &color);
    if (n > 0 && color) return void(std::memcpy(params, &samplerObject(c, sampler)->state.borderColor, 16));
    for (int i = 0; i < n; ++i) params[i] = GLint(std::lround(v[i]));
  });
}
GLINT_GL_API void GLAPIENTRY glGetSamplerParameterIuiv(GLuint sampler, GLenum pname, GLuint* params) {
  glGetSamplerParameterIiv(sampler, pname, reinterpret_cast<GLint*>(params));
}

// GL 3.0 section 3.8.11: fills levels base+1 .. q from level_base, for every face, in the
// internal format's precision. INVALID_OPERATION for a cube map that is not cube complete.
GLINT_GL_API void GLAPIENTRY glGenerateMipmap(GLenum target) {
  immediate([&](GlContext& c) {
    if (!beginStateChange(c)) return;
    // Arrays filter each layer (GL 3.0); rectangle and buffer textures have no mipmaps.
    if (target != GL_TEXTURE_1D && target != GL_TEXTURE_2D && target != GL_TEXTURE_3D && target != GL_TEXTURE_CUBE_MAP &&
        target != GL_TEXTURE_1D_ARRAY && target != GL_TEXTURE_2D_ARRAY)
      return setError(c, GL_INVALID_ENUM);
    TextureObject* t = boundTexture(c, target);
    const int base = t->sampler.baseLevel;
    // GL 4.5 section 8.14.4 (and Mesa): no base level image is INVALID_OPERATION.
    if (base >= t->texture.levelCount() || base >= kMaxTextureLevels || t->texture.level(base, 0).empty())
      return setError(c, GL_INVALID_OPERATION);
    if (target == GL_TEXTURE_CUBE_MAP) {
      const glint::Image& first = t->texture.level(base, 0);
      for (int f = 1; f < 6; ++f) {
        const glint::Image& other = t->texture.level(base, f);
        if (other.width() != first.width() || other.height() != first.height() || other.format() != first.format() ||
            t->levels[f][base].internalFormat != t->levels[0][base].internalFormat)
          return setError(c, GL_INVALID_OPERATION);
      }
    }
    flushRendering(c);
    t->texture.generateMipmaps(base);
    roundGeneratedLevels(*t, base);
    for (int f = 0; f < t->texture.faceCount(); ++f)
      for (int l = base + 1; l < t->texture.levelCount() && l < kMaxTextureLevels; ++l) {
        const glint::Image& img = t->texture.level(l, f);
        t->levels[f][l] = {t->levels[f][base].internalFormat, img.width(), img.height(), img.depth(), 0, false};
      }
    t->texture.touch();
  });
}
// EXT_framebuffer_object's glGenerateMipmapEXT is the same command.
GLINT_GL_ALIAS(glGenerateMipmapEXT, glGenerateMipmap);

// GL 4.2 immutable storage (ARB_texture_storage): every level of a sized internal format at once,
// zero-filled, after which glTexImage* of the texture is INVALID_OPERATION.
namespace {

// Sized internal formats only (ARB_texture_storage: unsized ones are INVALID_ENUM).
bool isSizedInternalFormat(GLenum f) {
  switch (f) {
    case 1: case 2: case 3: case 4: case GL_RED: case GL_RG: case GL_RGB: case GL_RGBA: case GL_ALPHA: case GL_LUMINANCE:
    case GL_LUMINANCE_ALPHA: case GL_INTENSITY: case GL_DEPTH_COMPONENT: case GL_DEPTH_STENCIL: case GL_SRGB:
    case GL_SRGB_ALPHA: case GL_COMPRESSED_RGB: case GL_COMPRESSED_RGBA: case GL_COMPRESSED_ALPHA:
    case GL_COMPRESSED_LUMINANCE: case GL_COMPRESSED_LUMINANCE_ALPHA: case GL_COMPRESSED_INTENSITY:
      return false;
    default: return baseInternalFormat(f) != 0;
  }
}

void texStorage(GlContext& c, int dims, GLenum target, GLsizei levels, GLenum internalFormat, GLsizei w, GLsizei h,
                GLsizei d) {
  if (!beginStateChange(c)) return;
  const bool targetOk = (dims == 1 && target == GL_TEXTURE_1D) ||
                        (dims == 2 && (target == GL_TEXTURE_2D || target == GL_TEXTURE_CUBE_MAP ||
                                       target == GL_TEXTURE_1D_ARRAY || target == GL_TEXTURE_RECTANGLE)) ||
                        (dims == 3 && (target == GL_TEXTURE_3D || target == GL_TEXTURE_2D_ARRAY));
  if (!targetOk) return setError(c, GL_INVALID_ENUM);
  if (!isSizedInternalFormat(internalFormat)) return setError(c, GL_INVALID_ENUM);
  if (levels < 1 || w < 1 || h < 1 || d < 1) return setError(c, GL_INVALID_VALUE);
  if (target == GL_TEXTURE_CUBE_MAP && w != h) return setError(c, GL_INVALID_VALUE);
  const GLenum base = baseInternalFormat(internalFormat);
  if ((base == GL_DEPTH_COMPONENT || base == GL_DEPTH_STENCIL) && target == GL_TEXTURE_3D)
    return setError(c, GL_INVALID_OPERATION);
  // Array layers (height of 1D arrays, depth of 2D arrays) neither shrink nor count for the chain.
  const bool layersInH = target == GL_TEXTURE_1D_ARRAY, layersInD = target == GL_TEXTURE_2D_ARRAY;
  if ((layersInH && h > kMaxArrayTextureLayers) || (layersInD && d > kMaxArrayTextureLayers))
    return setError(c, GL_INVALID_VALUE);
  int largest = std::max(w, dims >= 2 && !layersInH ? h : 1);
  if (dims == 3 && !layersInD) largest = std::max(largest, d);
  const int maxSize = target == GL_TEXTURE_3D ? 1 << (kMax3DTextureLevels - 1) : kMaxTextureSize;
  if (largest > maxSize) return setError(c, GL_INVALID_VALUE);
  int fullChain = 1;
  while ((largest >> fullChain) > 0) ++fullChain;
  if (target == GL_TEXTURE_RECTANGLE) fullChain = 1;
  if (levels > fullChain) return setError(c, GL_INVALID_OPERATION);
  TextureObject* t = boundTexture(c, target);
  if (t->name == 0 || t->core.immutable) return setError(c, GL_INVALID_OPERATION);
  flushRendering(c);
  const CoreTexFormat* core = coreTexFormat(internalFormat);
  const glint::Format format = core ? core->storage : textureImageFormat(internalFormat);
  for (int f = 0; f < t->texture.faceCount(); ++f)
    for (int l = 0; l < levels; ++l) {
      const int lw = std::max(1, w >> l);
      const int lh = layersInH ? h : dims >= 2 ? std::max(1, h >> l) : 1;
      const int ld = layersInD ? d : dims == 3 ? std::max(1, d >> l) : 1;
      glint::Image img(format, lw, lh, ld);
      std::memset(img.data(), 0, img.sizeBytes());
      if (core && core->storage == glint::Format::RGBA8) {
        // Zero in the missing channels' places: (0, 0, 0, 1) as R8 / RG8 texels read.
        for (size_t i = 3; i < img.sizeBytes(); i += 4) img.data()[i] = 255;
      }
      t->texture.setLevel(l, f, std::move(img));
      t->levels[size_t(f)][size_t(l)] = {internalFormat, lw, lh, ld, 0, false};
    }
  t->core.immutable = true;
  t->core.immutableLevels = levels;
  t->texture.touch();
}

}  // namespace

GLINT_GL_API void GLAPIENTRY glTexStorage1D(GLenum target, GLsizei levels, GLenum internalformat, GLsizei width) {
  immediate([&](GlContext& c) { texStorage(c, 1, target, levels, internalformat, width, 1, 1); });
}
GLINT_GL_API void GLAPIENTRY glTexStorage2D(GLenum target, GLsizei levels, GLenum internalformat, GLsizei width,
                                            GLsizei height) {
  immediate([&](GlContext& c) { texStorage(c, 2, target, levels, internalformat, width, height, 1); });
}
GLINT_GL_API void GLAPIENTRY glTexStorage3D(GLenum target, GLsizei levels, GLenum internalformat, GLsizei width,
                                            GLsizei height, GLsizei depth) {
  immediate([&](GlContext& c) { texStorage(c, 3, target, levels, internalformat, width, height, depth); });
}
