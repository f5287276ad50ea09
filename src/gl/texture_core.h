// GL 3.x texture state beyond GL 1.5's: sampler objects (GL 3.3 section 3.8.2), the bindings of
// samplers to texture units, the seamless cube map enable (GL 3.2), and the per-texture parameters
// GL 3.x adds (integer border colour words, immutable storage). GlContext holds one
// TextureCoreState, TextureObject one TextureCoreParams. Implemented in src/gl/texture_core.cpp
// (glGenSamplers ... glTexParameterIiv, glGenerateMipmap, glTexStorage*); read by the draw code
// (draw.cpp's fixed-function units, shader_draw.cpp's sampler bindings) through effectiveSampler.
#pragma once

#include <GL/gl.h>
#include <GL/glext.h>

#include <array>
#include <memory>
#include <unordered_map>

#include "glint/texture.h"

namespace glint::gl {

struct GlContext;
struct TextureObject;

// A sampler object: the sampling parameters it holds (wrap, filters, LOD range and bias, border
// colour, comparison); base/max level and swizzle stay the texture's.
struct SamplerObject {
  GLuint name = 0;
  glint::SamplerState state;
  GLenum compareMode = GL_NONE;
  GLenum compareFunc = GL_LEQUAL;
  float maxAnisotropy = 1.0f;
  std::string label;  // glObjectLabel (GL 4.3 section 20.9, debug_messages.cpp)
};

struct TextureCoreParams {
  bool immutable = false;  // glTexStorage* (GL_TEXTURE_IMMUTABLE_FORMAT)
  int immutableLevels = 0;
};

inline constexpr int kMaxSamplerUnits = 32;  // GL_MAX_COMBINED_TEXTURE_IMAGE_UNITS a program may name

struct TextureCoreState {
  std::unordered_map<GLuint, std::shared_ptr<SamplerObject>> samplers;  // name -> object (null: generated, unused)
  GLuint nextSampler = 1;
  std::array<std::shared_ptr<SamplerObject>, kMaxSamplerUnits> bound;
  bool cubeMapSeamless = false;  // accepted and queried; sampling stays per face (see docs/GL_STATUS.md)
};

// The sampling state texture `t` is read with on `unit`: the texture's own, with a bound sampler
// object's parameters in place of its sampling parameters (GL 3.3 section 3.8.2). For integer
// textures the border colour words are kept as integers.
glint::SamplerState effectiveSampler(const GlContext& c, int unit, const TextureObject& t);
// GL enums of wrap modes, filters and swizzles (texture.cpp); the *Of functions return false for a
// value the parameter does not take (min: minification filters allowed).
bool wrapOf(GLenum v, glint::Wrap* out);
GLenum wrapEnum(glint::Wrap w);
bool filterOf(GLenum v, bool min, glint::Filter* out);
GLenum filterEnum(glint::Filter f);
bool swizzleOf(GLenum v, glint::Swizzle* out);
GLenum swizzleEnum(glint::Swizzle w);

// glGet of the GL 3.x texture state (GL_SAMPLER_BINDING of the active unit):
// the count written, 0 when pname is not one of these.
int getTextureCoreValues(const GlContext& c, GLenum pname, double* out);
// The glint::Format a GL internal format is stored in (texture.cpp).
glint::Format textureImageFormat(GLenum internalFormat);
// After mipmap generation: rounds the generated levels above `base` to the internal format's
// precision (texture.cpp).
void roundGeneratedLevels(TextureObject& t, int base);

}  // namespace glint::gl
