// Internals of the fixed-function programs (fixed_function.h): the shape key a program is
// specialised on, the per-draw uniform blocks, the vertex and fragment kernels, and the texture
// environment arithmetic (exposed for tests).
//
// ff_cache.cpp derives a key and uniforms from a FixedFunctionState; ff_vertex.cpp and
// ff_fragment.cpp build kernels from a key and run them on 8-lane blocks. Kernels decide every
// state-dependent branch from their key once per block (never per lane).
#pragma once

#include <cstdint>

#include "gl/fixed_function.h"
#include "glint/pipeline.h"

namespace glint::gl {

// ---------------------------------------------------------------------------------------------
// Shape key: exactly what changes generated code. Bytes only (no padding), zero-filled, so it is
// compared and hashed as raw memory. Fields that do not matter under the rest of the key (e.g.
// material tracking while lighting is off) are left zero so they cannot split the cache.

enum class FfLightKind : uint8_t { Off, Directional, Positional, Spot };

struct FfVertexKey {
  uint8_t lighting;
  uint8_t twoSide;
  uint8_t localViewer;
  uint8_t separateSpecular;
  uint8_t colorMaterial;      // tracking on
  uint8_t colorMaterialFace;  // FfFace
  uint8_t colorMaterialMode;  // FfColorMaterialMode
  uint8_t normalize;
  uint8_t rescaleNormal;
  uint8_t lightKind[kFfMaxLights];  // FfLightKind per GL light
  uint8_t unitEnabled[kFfMaxTextureUnits];
  uint8_t texGen[kFfMaxTextureUnits][4];  // FfTexGenMode
  uint8_t textureMatrix[kFfMaxTextureUnits];  // 0: identity, skipped
  uint8_t colorSum;  // secondary colour varyings exist
  uint8_t fog;       // fog coordinate varying exists
  uint8_t fogSource;  // FfFogSource
  uint8_t clipPlaneMask;
  uint8_t pointAttenuation;
  uint8_t flat;
};

struct FfUnitKey {
  uint8_t target;      // FfTextureTarget; None: unit disabled (also for incomplete textures)
  uint8_t shadow;      // depth comparison (sampleShadow)
  uint8_t baseFormat;  // FfBaseFormat
  uint8_t envMode;     // FfTexEnvMode
  uint8_t combineRgb, combineAlpha;  // FfCombineFunc (Combine only)
  uint8_t sourceRgb[3], sourceAlpha[3];  // FfCombineSource
  uint8_t operandRgb[3], operandAlpha[3];  // FfCombineOperand
  uint8_t coordReplace;
};

struct FfFragmentKey {
  FfUnitKey units[kFfMaxTextureUnits];
  uint8_t twoSide;   // choose front/back colours by facing
  uint8_t colorSum;
  uint8_t fog;       // 0: off, else 1 + FfFogMode
};

struct FfShapeKey {
  FfVertexKey vertex;
  FfFragmentKey fragment;
};
static_assert(sizeof(FfShapeKey) == sizeof(FfVertexKey) + sizeof(FfFragmentKey));

FfShapeKey ffShapeKey(const FixedFunctionState& state);
FfVaryingLayout ffVaryingLayout(const FfShapeKey& key);

// ---------------------------------------------------------------------------------------------
// Uniforms: values snapshotted per draw. Only 4-byte scalars (no padding) in the vertex block.

struct FfLightUniforms {
  Vec4 position;  // eye space; Directional: unit direction to the light (w = 0); else Cartesian (w = 1)
  Vec3 halfVector;  // Directional without local viewer: normalize(VP + (0, 0, 1))
  Vec3 spotDirection;  // unit
  float spotExponent, spotCosCutoff;
  float attenuation[3];
  Vec3 ambient[2], diffuse[2], specular[2];  // light colour times material, per face (untracked parts)
  Vec3 lightAmbient, lightDiffuse, lightSpecular;  // light colours alone (for colour material)
  int specularActive[2];  // per face: the specular term can be non-zero (else pow is skipped)
};

struct FfVertexUniforms {
  Mat4 clipFromObject;
  Mat4 eyeFromObject;
  Mat4 normalMatrix;  // eyeFromObject for normals (upper 3x3 used)
  float rescale;      // GL_RESCALE_NORMAL factor
  int lightCount;
  FfLightUniforms lights[kFfMaxLights];  // the enabled lights, in GL order
  Vec3 sceneColor[2];  // e_cm + a_cm * a_cs per face (untracked parts)
  Vec4 emission[2], ambient[2], diffuse[2], specular[2];
  float shininess[2];
  Vec4 modelAmbient;
  Vec4 objectPlane[kFfMaxTextureUnits][4];
  Vec4 eyePlane[kFfMaxTextureUnits][4];
  Mat4 textureMatrix[kFfMaxTextureUnits];
  Vec4 clipPlanes[kFfMaxClipPlanes];
  float pointSize, pointMin, pointMax;
  float pointAttenuation[3];
};

struct FfUnitUniforms {
  const Texture* texture;
  SamplerState sampler;
  float lodBias;
  Vec4 envColor;
  float rgbScale, alphaScale;
};

struct FfFragmentUniforms {
  FfUnitUniforms units[kFfMaxTextureUnits];
  Vec4 fogColor;
  float fogDensity;
  float fogEnd, fogInverseRange;  // linear: f = (end - c) / (end - start)
};

// ---------------------------------------------------------------------------------------------
// Kernels: the code for one shape, with its plan precomputed from the key.

class FfVertexKernel {
 public:
  explicit FfVertexKernel(const FfShapeKey& key);
  void run(const FfVertexUniforms& u, const VertexInput& in, VertexOutput& out) const;
  uint32_t attributeMask() const { return attributeMask_; }

 private:
  template <int kFaces>
  void light(const FfVertexUniforms& u, const Vec4v& eye, const Vec3v& normal, const Vec4v& color, VertexOutput& out) const;

  FfVertexKey key_;
  FfVaryingLayout layout_;
  uint32_t attributeMask_ = 0;
  int lightCount_ = 0;
  FfLightKind lightKinds_[kFfMaxLights] = {};
  // Per face: which material properties come from the vertex colour (colour material).
  bool trackEmission_[2] = {}, trackAmbient_[2] = {}, trackDiffuse_[2] = {}, trackSpecular_[2] = {};
  int unitCount_ = 0;
  int units_[kFfMaxTextureUnits] = {};
  bool needsEye_ = false, needsNormal_ = false;
};

class FfFragmentKernel {
 public:
  explicit FfFragmentKernel(const FfShapeKey& key);
  void run(const FfFragmentUniforms& u, const FragmentInput& in, FragmentOutput& out) const;
  // `count` blocks of one primitive: the plan is chosen once for all of them.
  void runBlocks(const FfFragmentUniforms& u, const FragmentInput* in, FragmentOutput* out, int count) const;

 private:
  // What runBlocks does per block, decided from the key at construction.
  enum class Plan : uint8_t { PassThrough, SingleUnit, General };
  template <FfTexEnvMode kMode>
  void runSingleUnit(const FfFragmentUniforms& u, const FragmentInput* in, FragmentOutput* out, int count) const;
  __attribute__((noinline)) void runGeneral(const FfFragmentUniforms& u, const FragmentInput& in, FragmentOutput& out) const;

  FfFragmentKey key_;
  FfVaryingLayout layout_;
  int unitCount_ = 0;
  int units_[kFfMaxTextureUnits] = {};  // enabled units in order
  uint32_t blankUnits_ = 0;  // disabled units a GL_TEXTUREn source names: they read (0, 0, 0, 1)
  bool passThrough_ = false;  // no texturing, colour sum or fog
  Plan plan_ = Plan::General;
};

class FfVertexShader final : public VertexShader {
 public:
  FfVertexShader(const FfVertexKernel* kernel, const FfVertexUniforms* uniforms) : kernel_(kernel), uniforms_(uniforms) {}
  void run(const VertexInput& in, VertexOutput& out) const override { kernel_->run(*uniforms_, in, out); }

 private:
  const FfVertexKernel* kernel_;
  const FfVertexUniforms* uniforms_;
};

class FfFragmentShader final : public FragmentShader {
 public:
  FfFragmentShader(const FfFragmentKernel* kernel, const FfFragmentUniforms* uniforms) : kernel_(kernel), uniforms_(uniforms) {}
  void run(const FragmentInput& in, FragmentOutput& out) const override { kernel_->run(*uniforms_, in, out); }
  void runBlocks(const FragmentInput* in, FragmentOutput* out, int count) const override {
    kernel_->runBlocks(*uniforms_, in, out, count);
  }

 private:
  const FfFragmentKernel* kernel_;
  const FfFragmentUniforms* uniforms_;
};

// ---------------------------------------------------------------------------------------------
// Texture environment arithmetic (section 3.8.13), on one block. Results are clamped to [0, 1].

// The non-COMBINE modes, Tables 3.24 and 3.25: cf = previous stage's colour, cs = the filtered
// texel as glint::sample returns it (Table 3.23 components), cc = GL_TEXTURE_ENV_COLOR.
Vec4v ffTexEnv(FfTexEnvMode mode, FfBaseFormat format, const Vec4v& cf, const Vec4v& cs, const Vec4& cc);

// COMBINE (Tables 3.26, 3.27). texels[n] holds unit n's texel (used by GL_TEXTUREn sources).
struct FfCombineInputs {
  const Vec4v* texture;      // this unit's texel
  const Vec4v* texels;       // all units' texels, indexed by unit
  const Vec4v* primary;      // the fragment's primary colour
  const Vec4v* previous;     // the previous unit's result (primary for unit 0)
  Vec4 constant;             // GL_TEXTURE_ENV_COLOR
};
Vec4v ffCombine(const FfUnitKey& unit, const FfCombineInputs& in, float rgbScale, float alphaScale);

// Fog factor f for fog coordinate c (section 3.10), clamped to [0, 1].
simd::Float ffFogFactor(FfFogMode mode, const FfFragmentUniforms& u, simd::Float c);

}  // namespace glint::gl
