// GL 1.5 fixed-function vertex and fragment processing as built-in glint shaders.
//
// Consumes: a FixedFunctionState, filled by the GL state machine (src/gl/context.h) from GL state
// at draw time, holding values already in the form the spec's equations use (eye-space light
// positions, texgen eye planes and clip planes multiplied by the inverse modelview at
// specification time, and so on).
// Produces: a glint::Program (vertex + fragment shader and their interface) that implements
// GL 1.5 sections 2.10-2.14 (transform, texgen, lighting, clip planes, point size) and 3.8.13-3.10
// (texture environments and COMBINE, colour sum, fog).
// Called by: the GL draw path: it fills FixedFunctionState, calls FixedFunctionCache::program and
// passes the Program to glint::Device::draw, feeding vertex attributes in the FfAttribute slots.
//
// Shapes and values are separate: the program code is specialised on the state's shape (which
// lights, which texture units, which modes) and cached by it; values (matrices, colours, planes)
// are snapshotted per draw into uniform blocks, so animation never rebuilds code and repeating
// the same state costs one comparison.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>

#include "glint/math.h"
#include "glint/pipeline.h"
#include "glint/texture.h"

namespace glint::gl {

inline constexpr int kFfMaxLights = 8;         // GL_MAX_LIGHTS
inline constexpr int kFfMaxTextureUnits = 8;   // GL_MAX_TEXTURE_UNITS (texture coordinate sets too)
inline constexpr int kFfMaxClipPlanes = 8;     // GL_MAX_CLIP_PLANES (<= glint::kMaxClipDistances)

// Which glint vertex attribute (DrawCall::attributes[i]) carries which GL array / current value.
struct FfAttribute {
  static constexpr int kPosition = 0;        // glVertex: (x, y, z, w)
  static constexpr int kNormal = 1;          // glNormal: (nx, ny, nz)
  static constexpr int kColor = 2;           // glColor: primary colour, RGBA
  static constexpr int kSecondaryColor = 3;  // glSecondaryColor: RGB
  static constexpr int kFogCoord = 4;        // glFogCoord: x
  static constexpr int kEdgeFlag = 5;        // glEdgeFlag: x (0 or 1); pass as DrawCall::edgeFlagAttribute
  static constexpr int kTexCoord0 = 6;       // glMultiTexCoord(GL_TEXTURE0 + i): kTexCoord0 + i
  static constexpr int texCoord(int unit) { return kTexCoord0 + unit; }
};
static_assert(FfAttribute::kTexCoord0 + kFfMaxTextureUnits <= kMaxAttributes);

// ---------------------------------------------------------------------------------------------
// Vertex processing state

enum class FfFace : uint8_t { Front, Back, FrontAndBack };
enum class FfColorMaterialMode : uint8_t { Emission, Ambient, Diffuse, Specular, AmbientAndDiffuse };
enum class FfShadeModel : uint8_t { Smooth, Flat };

// One light (GL 1.5 Table 2.10), values as stored by glLight: position and spot direction are in
// eye space (position multiplied by the modelview, spot direction by its upper 3x3, at glLight time).
struct FfLight {
  bool enabled = false;
  Vec4 ambient{0.0f, 0.0f, 0.0f, 1.0f};
  Vec4 diffuse{0.0f, 0.0f, 0.0f, 1.0f};   // light 0: (1, 1, 1, 1)
  Vec4 specular{0.0f, 0.0f, 0.0f, 1.0f};  // light 0: (1, 1, 1, 1)
  Vec4 position{0.0f, 0.0f, 1.0f, 0.0f};
  Vec3 spotDirection{0.0f, 0.0f, -1.0f};
  float spotExponent = 0.0f;
  float spotCutoff = 180.0f;  // degrees; 180 = not a spotlight
  float constantAttenuation = 1.0f, linearAttenuation = 0.0f, quadraticAttenuation = 0.0f;
};

struct FfMaterial {
  Vec4 ambient{0.2f, 0.2f, 0.2f, 1.0f};
  Vec4 diffuse{0.8f, 0.8f, 0.8f, 1.0f};
  Vec4 specular{0.0f, 0.0f, 0.0f, 1.0f};
  Vec4 emission{0.0f, 0.0f, 0.0f, 1.0f};
  float shininess = 0.0f;
};

struct FfLightingState {
  bool enabled = false;  // GL_LIGHTING
  FfLight lights[kFfMaxLights];
  Vec4 modelAmbient{0.2f, 0.2f, 0.2f, 1.0f};  // GL_LIGHT_MODEL_AMBIENT
  bool localViewer = false;                   // GL_LIGHT_MODEL_LOCAL_VIEWER
  bool twoSide = false;                       // GL_LIGHT_MODEL_TWO_SIDE
  bool separateSpecular = false;              // GL_LIGHT_MODEL_COLOR_CONTROL == GL_SEPARATE_SPECULAR_COLOR
  FfMaterial front, back;
  bool colorMaterial = false;  // GL_COLOR_MATERIAL
  FfFace colorMaterialFace = FfFace::FrontAndBack;
  FfColorMaterialMode colorMaterialMode = FfColorMaterialMode::AmbientAndDiffuse;
};

enum class FfTexGenMode : uint8_t { Off, ObjectLinear, EyeLinear, SphereMap, ReflectionMap, NormalMap };

// Texture coordinate generation for one coordinate (s, t, r or q) of one unit (section 2.11.4).
struct FfTexGen {
  FfTexGenMode mode = FfTexGenMode::Off;  // Off: GL_TEXTURE_GEN_* disabled
  Vec4 objectPlane{0.0f, 0.0f, 0.0f, 0.0f};  // s: (1,0,0,0), t: (0,1,0,0), r, q: 0
  Vec4 eyePlane{0.0f, 0.0f, 0.0f, 0.0f};     // as stored: (p1 p2 p3 p4) * inverse(modelview at glTexGen)
};

struct FfPointState {
  float size = 1.0f;                                // GL_POINT_SIZE
  float minSize = 0.0f, maxSize = 64.0f;            // GL_POINT_SIZE_MIN / MAX (max clamped to the implementation's)
  float fadeThreshold = 1.0f;                       // GL_POINT_FADE_THRESHOLD_SIZE
  float distanceAttenuation[3] = {1.0f, 0.0f, 0.0f};  // GL_POINT_DISTANCE_ATTENUATION a, b, c
};

enum class FfFogMode : uint8_t { Linear, Exp, Exp2 };
enum class FfFogSource : uint8_t { FragmentDepth, FogCoordinate };

struct FfFogState {
  bool enabled = false;  // GL_FOG
  FfFogMode mode = FfFogMode::Exp;
  float density = 1.0f, start = 0.0f, end = 1.0f;
  Vec4 color{0.0f, 0.0f, 0.0f, 0.0f};
  FfFogSource source = FfFogSource::FragmentDepth;  // GL_FOG_COORDINATE_SOURCE
};

// ---------------------------------------------------------------------------------------------
// Fragment processing state

// The texture target a unit samples: the highest-priority enabled target (cube > 3D > rectangle >
// 2D > 1D, section 3.8.16 and ARB_texture_rectangle); see highestPriorityTarget.
enum class FfTextureTarget : uint8_t { None, k1D, k2D, k3D, Cube, Rect };
// The texture's base internal format (Table 3.15), which selects the texture environment row
// (Tables 3.24, 3.25). Depth textures use the format their GL_DEPTH_TEXTURE_MODE reads as.
enum class FfBaseFormat : uint8_t { Alpha, Luminance, LuminanceAlpha, Intensity, Rgb, Rgba };

enum class FfTexEnvMode : uint8_t { Modulate, Decal, Blend, Replace, Add, Combine };
enum class FfCombineFunc : uint8_t { Replace, Modulate, Add, AddSigned, Interpolate, Subtract, Dot3Rgb, Dot3Rgba };
// GL_SOURCEn_RGB / GL_SOURCEn_ALPHA. Texture0 + n is GL_TEXTUREn (ARB_texture_env_crossbar, GL 1.4).
// Zero / One: GL_ZERO / GL_ONE (ATI_texture_env_combine3, accepted as Mesa accepts them).
enum class FfCombineSource : uint8_t { Texture, Constant, PrimaryColor, Previous, Zero, One, Texture0 = 8 };
inline constexpr FfCombineSource ffTextureUnitSource(int unit) { return FfCombineSource(int(FfCombineSource::Texture0) + unit); }
enum class FfCombineOperand : uint8_t { SrcColor, OneMinusSrcColor, SrcAlpha, OneMinusSrcAlpha };

struct FfTextureUnit {
  FfTextureTarget target = FfTextureTarget::None;  // None: texturing disabled on this unit
  const Texture* texture = nullptr;                 // the texture bound to `target`; must live until flush
  SamplerState sampler;                             // its parameters (copied per draw)
  FfBaseFormat baseFormat = FfBaseFormat::Rgba;
  float lodBias = 0.0f;  // GL_TEXTURE_FILTER_CONTROL's GL_TEXTURE_LOD_BIAS (added to sampler.lodBias)

  FfTexEnvMode envMode = FfTexEnvMode::Modulate;
  Vec4 envColor{0.0f, 0.0f, 0.0f, 0.0f};
  FfCombineFunc combineRgb = FfCombineFunc::Modulate, combineAlpha = FfCombineFunc::Modulate;
  FfCombineSource sourceRgb[3] = {FfCombineSource::Texture, FfCombineSource::Previous, FfCombineSource::Constant};
  FfCombineSource sourceAlpha[3] = {FfCombineSource::Texture, FfCombineSource::Previous, FfCombineSource::Constant};
  FfCombineOperand operandRgb[3] = {FfCombineOperand::SrcColor, FfCombineOperand::SrcColor, FfCombineOperand::SrcAlpha};
  FfCombineOperand operandAlpha[3] = {FfCombineOperand::SrcAlpha, FfCombineOperand::SrcAlpha, FfCombineOperand::SrcAlpha};
  float rgbScale = 1.0f, alphaScale = 1.0f;  // 1, 2 or 4

  // Texture coordinate set `unit` (coordinate generation and the texture matrix belong to it).
  FfTexGen texGen[4];  // s, t, r, q
  Mat4 textureMatrix = Mat4::identity();
  bool coordReplace = false;  // GL_COORD_REPLACE with point sprites: (s, t) = the point coordinate
};

// ---------------------------------------------------------------------------------------------
// Everything fixed-function shading needs for one draw.

struct FixedFunctionState {
  Mat4 modelview = Mat4::identity();   // eyeFromObject
  Mat4 projection = Mat4::identity();  // clipFromEye
  // The inverse transpose of modelview's upper 3x3 (section 2.11.3). Computed by the cache when
  // normalMatrixFromModelview is set (the default); set it yourself and clear the flag to supply it.
  Mat4 normalMatrix = Mat4::identity();
  bool normalMatrixFromModelview = true;
  bool normalize = false;      // GL_NORMALIZE
  bool rescaleNormal = false;  // GL_RESCALE_NORMAL

  FfLightingState lighting;
  FfShadeModel shadeModel = FfShadeModel::Smooth;

  FfTextureUnit units[kFfMaxTextureUnits];

  bool colorSum = false;  // GL_COLOR_SUM (always applied while lighting is on, section 3.9)
  FfFogState fog;

  uint8_t clipPlaneMask = 0;  // bit i: GL_CLIP_PLANEi enabled; set RasterState::clipDistanceMask to the same
  Vec4 clipPlanes[kFfMaxClipPlanes] = {};  // eye space: (p1 p2 p3 p4) * inverse(modelview at glClipPlane)

  FfPointState point;  // the program always writes VertexOutput::pointSize: set RasterState::programPointSize
};

inline FfTextureTarget highestPriorityTarget(bool enabled1D, bool enabled2D, bool enabled3D, bool enabledCube,
                                            bool enabledRect = false) {
  return enabledCube ? FfTextureTarget::Cube
         : enabled3D ? FfTextureTarget::k3D
         : enabledRect ? FfTextureTarget::Rect
         : enabled2D ? FfTextureTarget::k2D
         : enabled1D ? FfTextureTarget::k1D
                     : FfTextureTarget::None;
}

// Where the vertex shader leaves each varying (scalar float index into VertexOutput::varyings), -1
// when absent. Colours are RGBA, texture coordinates (s, t, r, q) before the division by q.
struct FfVaryingLayout {
  int frontColor = -1, backColor = -1;              // back: two-sided lighting only
  int frontSecondary = -1, backSecondary = -1;      // RGB + unused A; present when colour sum applies
  int texCoord[kFfMaxTextureUnits] = {-1, -1, -1, -1, -1, -1, -1, -1};  // enabled units only
  int fogCoord = -1;                                // fog enabled: the fog coordinate c (>= 0)
  int count = 0;
};
FfVaryingLayout ffVaryingLayout(const FixedFunctionState& state);

// Builds and caches fixed-function programs; hands out per-draw snapshots.
//
//   const glint::Program& p = cache.program(state);   // per draw
//   device.draw({..., .program = &p, ...});
//   ...
//   device.flush();
//   cache.resetFrame();                                // after every flush, never before
//
// program() returns a Program (and shaders and uniforms behind it) allocated in a per-frame pool,
// so it stays alive and unchanged however the state changes afterwards, until resetFrame().
// Calling program() twice with equal state returns the same Program.
class FixedFunctionCache {
 public:
  FixedFunctionCache();
  ~FixedFunctionCache();
  FixedFunctionCache(const FixedFunctionCache&) = delete;
  FixedFunctionCache& operator=(const FixedFunctionCache&) = delete;

  const Program& program(const FixedFunctionState& state);
  // Releases every Program handed out since the last reset (their memory is reused).
  void resetFrame();

  size_t shapeCount() const;      // distinct specialised programs built so far
  size_t snapshotCount() const;   // per-draw snapshots live in this frame

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace glint::gl
