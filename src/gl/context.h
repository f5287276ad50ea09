// The GL 1.x context: every piece of GL 1.5 state (grouped as glPushAttrib groups it), the
// per-thread current context, error recording, display-list dispatch, and the hooks the drawing
// code offers to the other GL files (fixed function, pixel operations, feedback).
//
// Consumed by every src/gl/*.cpp file. Entry points are written as
//   GLINT_GL_API void GLAPIENTRY glFoo(args) { listable([=](GlContext& c) { ...execute... }); }
// for commands that display lists compile (GL 1.5 section 5.4), or with `immediate` for those
// that always execute at once (queries, client state, object creation). Which commands are
// recordable is therefore visible at each entry point, in one word.
//
// Layout stability: fields are only ever added, never renamed (other engineers include this).
#pragma once

#include <GL/gl.h>
#include <GL/glext.h>
#include <GL/osmesa.h>

#include <array>
#include <cstdint>
#include <deque>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <unordered_map>
#include <vector>

#include "glint/framebuffer.h"
#include "glint/image.h"
#include "glint/math.h"
#include "glint/pipeline.h"
#include "glint/texture.h"
#include "gl/eval.h"
#include "gl/fbo_core.h"
#include "gl/feedback.h"
#include "gl/fixed_function.h"
#include "gl/pixel_transfer.h"
#include "gl/texture_core.h"
#include "gl/texture_targets.h"

// Every exported GL / OSMesa function is defined with this (the library builds with hidden
// visibility).
#define GLINT_GL_API extern "C" __attribute__((visibility("default")))

namespace glint::gl {

// ---------------------------------------------------------------------------------------------
// Implementation limits (reported by glGet; Mesa's values where the spec leaves a minimum).

// An enum passed through a float parameter (glTexParameterf, glLightModelf, ...). Values that are
// negative, NaN or too large cannot be enums; they map to an invalid one instead of an undefined
// conversion.
inline GLenum enumFromFloat(float f) {
  return f >= 0.0f && f < 4294967296.0f ? GLenum(f) : GLenum(0xffffffffu);
}

inline constexpr int kMaxTextureUnits = 8;  // Mesa's GL_MAX_TEXTURE_UNITS; the FF kernels take kFfMaxTextureUnits
inline constexpr int kMaxLights = 8;
inline constexpr int kMaxClipPlanes = 6;
inline constexpr int kMaxModelviewStackDepth = 32;
inline constexpr int kMaxProjectionStackDepth = 32;
inline constexpr int kMaxTextureStackDepth = 10;
inline constexpr int kMaxColorStackDepth = 10;
inline constexpr int kMaxAttribStackDepth = 16;
inline constexpr int kMaxClientAttribStackDepth = 16;
inline constexpr int kMaxListNesting = 64;  // GL_MAX_LIST_NESTING
inline constexpr int kMaxTextureLevels = 13;  // 4096 x 4096
inline constexpr int kMaxTextureSize = 1 << (kMaxTextureLevels - 1);
inline constexpr int kMax3DTextureLevels = 9;  // 256^3
inline constexpr int kMaxCubeTextureLevels = 13;
inline constexpr int kMaxViewportSize = 16384;
inline constexpr int kMaxFramebufferSize = 16384;  // OSMESA_MAX_WIDTH / HEIGHT
inline constexpr int kMaxRenderbufferSize = 8192;
// Attachment points (GL_COLOR_ATTACHMENT0..7, as Mesa) and the draw buffers rendered at once
// (ARB_draw_buffers; the core pipeline writes glint::kMaxColorAttachments targets). An attachment
// beyond the fourth is drawn to by naming it among at most four draw buffers, and read.
inline constexpr int kMaxColorAttachmentsExt = 8;
inline constexpr int kMaxDrawBuffersArb = 4;

// ---------------------------------------------------------------------------------------------
// Vertex attribute slots: the order of VertexAttribute streams in every DrawCall this GL issues
// and therefore of VertexInput::attributes[] the fixed-function vertex shader reads.

// The slots are fixed_function.h's FfAttribute ones.
enum AttribSlot : int {
  kAttribPosition = FfAttribute::kPosition,
  kAttribNormal = FfAttribute::kNormal,
  kAttribColor = FfAttribute::kColor,
  kAttribSecondaryColor = FfAttribute::kSecondaryColor,
  kAttribFogCoord = FfAttribute::kFogCoord,  // x
  kAttribEdgeFlag = FfAttribute::kEdgeFlag,  // x: 1 = boundary edge, 0 = hidden
  kAttribTexCoord0 = FfAttribute::kTexCoord0,  // kAttribTexCoord0 + unit, kMaxTextureUnits of them
  kAttribCount = kAttribTexCoord0 + kMaxTextureUnits,
};
static_assert(kMaxTextureUnits <= kFfMaxTextureUnits, "every GL texture unit needs a fixed-function unit");

// ---------------------------------------------------------------------------------------------
// Shared objects (shared between contexts created with a share list).

struct BufferObject {
  GLuint name = 0;
  std::vector<uint8_t> data;
  GLenum usage = GL_STATIC_DRAW;
  GLenum access = GL_READ_WRITE;
  bool mapped = false;
  void* mapPointer = nullptr;
  // glMapBufferRange (GL 3.0 section 2.9.3): the mapped range and its access bits (glMapBuffer
  // maps everything with the bits its access names).
  int64_t mapOffset = 0, mapLength = 0;
  GLbitfield mapAccessFlags = 0;
  // glBufferStorage (GL 4.4 section 6.2): immutable, with these flags; glBufferData sets the
  // flags of a mutable store (buffer_objects.cpp).
  bool immutable = false;
  GLbitfield storageFlags = 0;
  std::string label;  // glObjectLabel (GL 4.3 section 20.9, debug_messages.cpp)
};

// What glTexImage was told about one level (queried by glGetTexLevelParameter).
struct TextureLevelInfo {
  GLenum internalFormat = 1;  // GL's default: 1 (= LUMINANCE) for an unspecified level
  int width = 0, height = 0, depth = 0, border = 0;
  bool compressed = false;
};

struct TextureObject {
  GLuint name = 0;
  GLenum target = 0;  // 0 until first bound
  glint::Texture texture;
  glint::SamplerState sampler;
  float priority = 1.0f;
  bool generateMipmap = false;           // GL_GENERATE_MIPMAP (SGIS_generate_mipmap)
  float maxAnisotropy = 1.0f;            // stored only
  GLenum depthTextureMode = GL_LUMINANCE;  // mirrors sampler.depthMode as a GL enum
  GLenum compareMode = GL_NONE;          // GL_COMPARE_R_TO_TEXTURE or GL_NONE
  GLenum compareFunc = GL_LEQUAL;
  // Indexed [face][level].
  std::array<std::array<TextureLevelInfo, kMaxTextureLevels>, 6> levels{};
  TextureCoreParams core;  // GL 3.x parameters (texture_core.h)
  TextureBufferParams buffer;  // buffer textures' glTexBuffer state (texture_targets.h)
  std::string label;  // glObjectLabel (GL 4.3 section 20.9, debug_messages.cpp)
};

struct RenderbufferObject {
  GLuint name = 0;
  GLenum internalFormat = GL_RGBA;
  int width = 0, height = 0;
  std::unique_ptr<glint::Image> image;  // colour, depth or stencil storage
  std::unique_ptr<glint::Image> stencilImage;  // the stencil half of a packed depth-stencil format
  int samples = 0;         // glRenderbufferStorageMultisample's count (the storage has one sample)
  bool renderable = true;  // false: a valid format glint cannot render to (GL_FRAMEBUFFER_UNSUPPORTED)
  std::string label;  // glObjectLabel (GL 4.3 section 20.9, debug_messages.cpp)
};

struct FramebufferAttachment {
  GLenum type = GL_NONE;  // GL_NONE, GL_TEXTURE, GL_RENDERBUFFER_EXT
  GLuint name = 0;
  GLenum textureTarget = 0;  // GL_TEXTURE_2D, a cube face, GL_TEXTURE_1D / 3D
  int level = 0;
  int zoffset = 0;       // the 3D slice or array layer
  bool layered = false;  // glFramebufferTexture of a 3D, cube or array texture (GL 3.2)
  // The 2D view of that slice or layer that glint renders into (fbo.cpp's attachmentImage
  // refreshes it when the texture level moved); null for other attachments.
  mutable std::shared_ptr<glint::Image> layerView;
};

struct FramebufferObject {
  GLuint name = 0;
  std::array<FramebufferAttachment, kMaxColorAttachmentsExt> color{};
  FramebufferAttachment depth, stencil;
  GLenum drawBuffer = GL_COLOR_ATTACHMENT0_EXT;
  GLenum readBuffer = GL_COLOR_ATTACHMENT0_EXT;
  glint::Framebuffer framebuffer;  // rebuilt from the attachments when used
  // Draw buffers 1.. of ARB_draw_buffers (drawBuffer is buffer 0); GL_NONE unless glDrawBuffers.
  std::array<GLenum, kMaxDrawBuffersArb - 1> moreDrawBuffers{};
  std::string label;  // glObjectLabel (GL 4.3 section 20.9, debug_messages.cpp)
};

// One display list: the recorded commands in order (each a closure replaying one GL command
// against the context that calls the list).
struct DisplayList {
  std::vector<std::function<void(struct GlContext&)>> commands;
  std::string label;  // glObjectLabel (GL 4.3 section 20.9, debug_messages.cpp)
};

struct SharedObjects {
  std::unordered_map<GLuint, std::shared_ptr<TextureObject>> textures;
  std::unordered_map<GLuint, std::shared_ptr<BufferObject>> buffers;
  std::map<GLuint, std::shared_ptr<DisplayList>> lists;  // ordered: glGenLists finds free ranges
  std::unordered_map<GLuint, std::shared_ptr<RenderbufferObject>> renderbuffers;
  GLuint nextTexture = 1, nextBuffer = 1, nextRenderbuffer = 1;
};

// ---------------------------------------------------------------------------------------------
// State groups, named after the glPushAttrib bits (GL 1.5 Tables 6.5-6.33).

struct MatrixStack {
  std::vector<glint::Mat4> stack{glint::Mat4::identity()};
  int maxDepth = 2;
  glint::Mat4& top() { return stack.back(); }
  const glint::Mat4& top() const { return stack.back(); }
};

// GL_CURRENT_BIT
struct CurrentState {
  glint::Vec4 color{1.0f, 1.0f, 1.0f, 1.0f};
  glint::Vec4 secondaryColor{0.0f, 0.0f, 0.0f, 1.0f};
  float index = 1.0f;
  glint::Vec3 normal{0.0f, 0.0f, 1.0f};
  std::array<glint::Vec4, kMaxTextureUnits> texCoord{
      {{0, 0, 0, 1}, {0, 0, 0, 1}, {0, 0, 0, 1}, {0, 0, 0, 1}, {0, 0, 0, 1}, {0, 0, 0, 1}, {0, 0, 0, 1}, {0, 0, 0, 1}}};
  float fogCoord = 0.0f;
  bool edgeFlag = true;
};

// GL_POINT_BIT
struct PointState {
  float size = 1.0f;
  bool smooth = false;
  float sizeMin = 0.0f, sizeMax = 64.0f, fadeThreshold = 1.0f;
  glint::Vec3 distanceAttenuation{1.0f, 0.0f, 0.0f};
  bool sprite = false;  // ARB_point_sprite (not advertised; stored)
};

// GL_LINE_BIT
struct LineState {
  float width = 1.0f;
  bool smooth = false;
  bool stipple = false;
  int stippleFactor = 1;
  uint16_t stipplePattern = 0xffff;
};

// GL_POLYGON_BIT (+ GL_POLYGON_STIPPLE_BIT for the pattern)
struct PolygonState {
  bool cullFace = false;
  GLenum cullFaceMode = GL_BACK;
  GLenum frontFace = GL_CCW;
  GLenum frontMode = GL_FILL, backMode = GL_FILL;
  bool smooth = false;
  bool stipple = false;
  bool offsetFill = false, offsetLine = false, offsetPoint = false;
  float offsetFactor = 0.0f, offsetUnits = 0.0f;
};

struct Light {
  glint::Vec4 ambient{0.0f, 0.0f, 0.0f, 1.0f};
  glint::Vec4 diffuse{0.0f, 0.0f, 0.0f, 1.0f};   // light 0: (1,1,1,1)
  glint::Vec4 specular{0.0f, 0.0f, 0.0f, 1.0f};  // light 0: (1,1,1,1)
  glint::Vec4 position{0.0f, 0.0f, 1.0f, 0.0f};  // eye space (transformed at glLight time)
  glint::Vec3 spotDirection{0.0f, 0.0f, -1.0f};   // eye space
  float spotExponent = 0.0f, spotCutoff = 180.0f;
  float constantAttenuation = 1.0f, linearAttenuation = 0.0f, quadraticAttenuation = 0.0f;
  bool enabled = false;
};

struct Material {
  glint::Vec4 ambient{0.2f, 0.2f, 0.2f, 1.0f};
  glint::Vec4 diffuse{0.8f, 0.8f, 0.8f, 1.0f};
  glint::Vec4 specular{0.0f, 0.0f, 0.0f, 1.0f};
  glint::Vec4 emission{0.0f, 0.0f, 0.0f, 1.0f};
  float shininess = 0.0f;
  glint::Vec3 colorIndexes{0.0f, 1.0f, 1.0f};
};

// GL_LIGHTING_BIT
struct LightingState {
  bool lighting = false;
  GLenum shadeModel = GL_SMOOTH;
  std::array<Light, kMaxLights> lights{};
  std::array<Material, 2> material{};  // [0] front, [1] back
  glint::Vec4 modelAmbient{0.2f, 0.2f, 0.2f, 1.0f};
  bool localViewer = false;
  bool twoSide = false;
  GLenum colorControl = GL_SINGLE_COLOR;
  bool colorMaterial = false;
  GLenum colorMaterialFace = GL_FRONT_AND_BACK;
  GLenum colorMaterialMode = GL_AMBIENT_AND_DIFFUSE;
};

// GL_FOG_BIT
struct FogState {
  bool enabled = false;
  GLenum mode = GL_EXP;
  float density = 1.0f, start = 0.0f, end = 1.0f, index = 0.0f;
  glint::Vec4 color{0.0f, 0.0f, 0.0f, 0.0f};
  GLenum coordSource = GL_FRAGMENT_DEPTH;
  bool colorSum = false;  // GL_COLOR_SUM (enable bit; lives here for the fragment program)
};

// GL_TRANSFORM_BIT
struct TransformState {
  GLenum matrixMode = GL_MODELVIEW;
  std::array<glint::Vec4, kMaxClipPlanes> clipPlane{};  // eye space
  std::array<bool, kMaxClipPlanes> clipPlaneEnabled{};
  bool normalize = false;
  bool rescaleNormal = false;
};

// GL_VIEWPORT_BIT
struct ViewportState {
  int x = 0, y = 0, width = 0, height = 0;
  double nearDepth = 0.0, farDepth = 1.0;
};

// GL_SCISSOR_BIT
struct ScissorBoxState {
  bool enabled = false;
  int x = 0, y = 0, width = 0, height = 0;
};

// GL_COLOR_BUFFER_BIT
struct ColorBufferState {
  bool alphaTest = false;
  GLenum alphaFunc = GL_ALWAYS;
  float alphaRef = 0.0f;
  bool blend = false;
  GLenum blendSrcRgb = GL_ONE, blendDstRgb = GL_ZERO, blendSrcAlpha = GL_ONE, blendDstAlpha = GL_ZERO;
  GLenum blendEquationRgb = GL_FUNC_ADD, blendEquationAlpha = GL_FUNC_ADD;
  glint::Vec4 blendColor{0.0f, 0.0f, 0.0f, 0.0f};
  bool dither = true;
  bool indexLogicOp = false;
  bool colorLogicOp = false;
  GLenum logicOp = GL_COPY;
  std::array<bool, 4> colorMask{true, true, true, true};
  GLuint indexMask = ~0u;
  glint::Vec4 clearColor{0.0f, 0.0f, 0.0f, 0.0f};
  float clearIndex = 0.0f;
  GLenum drawBuffer = GL_FRONT;  // OSMesa contexts are single-buffered
};

// GL_DEPTH_BUFFER_BIT
struct DepthBufferState {
  bool test = false;
  GLenum func = GL_LESS;
  bool writeMask = true;
  double clear = 1.0;
};

struct StencilFaceState {
  GLenum func = GL_ALWAYS;
  int ref = 0;
  GLuint valueMask = ~0u;
  GLuint writeMask = ~0u;
  GLenum fail = GL_KEEP, depthFail = GL_KEEP, depthPass = GL_KEEP;
};

// GL_STENCIL_BUFFER_BIT
struct StencilBufferState {
  bool test = false;
  bool twoSide = false;             // EXT_stencil_two_side enable
  GLenum activeFace = GL_FRONT;     // EXT_stencil_two_side: which face gl*Stencil* set
  std::array<StencilFaceState, 2> face{};  // [0] front, [1] back (GL 2 style separate state)
  StencilFaceState extBack;                // EXT_stencil_two_side's back face (used when twoSide)
  int clear = 0;
};

// GL_HINT_BIT
struct HintState {
  GLenum perspectiveCorrection = GL_DONT_CARE, pointSmooth = GL_DONT_CARE, lineSmooth = GL_DONT_CARE,
         polygonSmooth = GL_DONT_CARE, fog = GL_DONT_CARE, generateMipmap = GL_DONT_CARE,
         textureCompression = GL_DONT_CARE;
};

// GL_MULTISAMPLE_BIT
struct MultisampleState {
  bool multisample = true;
  bool sampleAlphaToCoverage = false, sampleAlphaToOne = false, sampleCoverage = false;
  float sampleCoverageValue = 1.0f;
  bool sampleCoverageInvert = false;
};

struct TexGenCoord {
  bool enabled = false;
  GLenum mode = GL_EYE_LINEAR;
  glint::Vec4 objectPlane{0.0f, 0.0f, 0.0f, 0.0f};
  glint::Vec4 eyePlane{0.0f, 0.0f, 0.0f, 0.0f};  // eye space (times inverse modelview at glTexGen)
};

// Texture environment of one unit (GL 1.5 section 3.8.13, Table 3.21).
struct TexEnvState {
  GLenum mode = GL_MODULATE;
  glint::Vec4 color{0.0f, 0.0f, 0.0f, 0.0f};
  GLenum combineRgb = GL_MODULATE, combineAlpha = GL_MODULATE;
  std::array<GLenum, 3> sourceRgb{GL_TEXTURE, GL_PREVIOUS, GL_CONSTANT};
  std::array<GLenum, 3> sourceAlpha{GL_TEXTURE, GL_PREVIOUS, GL_CONSTANT};
  std::array<GLenum, 3> operandRgb{GL_SRC_COLOR, GL_SRC_COLOR, GL_SRC_ALPHA};
  std::array<GLenum, 3> operandAlpha{GL_SRC_ALPHA, GL_SRC_ALPHA, GL_SRC_ALPHA};
  float rgbScale = 1.0f, alphaScale = 1.0f;
  float lodBias = 0.0f;        // GL_TEXTURE_FILTER_CONTROL / GL_TEXTURE_LOD_BIAS
  bool coordReplace = false;   // GL_POINT_SPRITE / GL_COORD_REPLACE (stored)
};

// Texture binding targets, as indexes.
// 1D/2D arrays, rectangles and buffer textures (GL 3.0-3.1, texture_targets.h) follow GL 1.5's four.
enum TextureTargetIndex : int {
  kTex1D = 0, kTex2D = 1, kTex3D = 2, kTexCube = 3,
  kTex1DArray = 4, kTex2DArray = 5, kTexRect = 6, kTexBuffer = 7, kTexTargetCount = 8
};

struct TextureUnitState {
  std::array<bool, kTexTargetCount> enabled{};
  std::array<std::shared_ptr<TextureObject>, kTexTargetCount> bound{};  // never null once created
  std::array<TexGenCoord, 4> gen{};  // S, T, R, Q
  TexEnvState env;
};

// GL_TEXTURE_BIT
struct TextureState {
  int activeUnit = 0;
  std::array<TextureUnitState, kMaxTextureUnits> unit{};
};

// One client vertex array (GL 1.5 section 2.8).
struct ClientArray {
  bool enabled = false;
  int size = 4;
  GLenum type = GL_FLOAT;
  int stride = 0;            // as specified (0 = tightly packed)
  const void* pointer = nullptr;  // an offset when buffer != null
  std::shared_ptr<BufferObject> buffer;
  bool normalized = false;  // colours / normals of integer types
};

// Client vertex-array state (GL_CLIENT_VERTEX_ARRAY_BIT).
struct VertexArrayState {
  ClientArray vertex, normal, color;
  // Table 6.7: SECONDARY_COLOR_ARRAY_SIZE is initially 3.
  ClientArray secondaryColor = [] {
    ClientArray a;
    a.size = 3;
    return a;
  }();
  ClientArray fogCoord, index, edgeFlag;
  std::array<ClientArray, kMaxTextureUnits> texCoord{};
  int clientActiveTexture = 0;
  std::shared_ptr<BufferObject> arrayBuffer;
  std::shared_ptr<BufferObject> elementArrayBuffer;
};

// Everything glPushAttrib can save (one member per group; the enables of each group are kept in
// that group's struct).
struct ServerAttribs {
  CurrentState current;
  PointState point;
  LineState line;
  PolygonState polygon;
  // Row i, bit 31 = leftmost (MSB-first as packed by GL); initially all 1s (table 6.13).
  std::array<uint32_t, 32> polygonStipple = [] {
    std::array<uint32_t, 32> rows;
    rows.fill(0xffffffffu);
    return rows;
  }();
  LightingState lighting;
  FogState fog;
  TransformState transform;
  ViewportState viewport;
  ScissorBoxState scissor;
  ColorBufferState colorBuffer;
  DepthBufferState depth;
  StencilBufferState stencil;
  HintState hint;
  MultisampleState multisample;
  TextureState texture;
  GLenum readBuffer = GL_FRONT;  // GL_PIXEL_MODE_BIT (the rest of that group is in PixelState)
  GLuint listBase = 0;           // GL_LIST_BIT
};

// GL_CLIENT_VERTEX_ARRAY_BIT (GL_CLIENT_PIXEL_STORE_BIT is PixelState::pack / unpack).
struct ClientAttribs {
  VertexArrayState arrays;
};

// What glPushAttrib saved: the mask and a copy of the state (plus bound textures' parameters).
struct SavedAttribs {
  GLbitfield mask = 0;
  ServerAttribs state;
  std::vector<std::pair<std::shared_ptr<TextureObject>, glint::SamplerState>> textureParams;
  std::vector<std::pair<std::shared_ptr<TextureObject>, bool>> textureGenerateMipmap;
  std::vector<std::tuple<std::shared_ptr<TextureObject>, float, GLenum, GLenum, GLenum>> textureExtra;
  // The groups whose state lives in the pixel / evaluator structs.
  PixelTransferState transfer;
  float zoomX = 1.0f, zoomY = 1.0f;
  RasterPosState raster;
  Vec4 accumClear{0.0f, 0.0f, 0.0f, 0.0f};
  EvalState eval;
};
struct SavedClientAttribs {
  GLbitfield mask = 0;
  ClientAttribs state;
  PixelStoreModes pack, unpack;
  // GL 2.1 state tables: the pixel-buffer bindings belong to the pixel-store group too.
  std::shared_ptr<BufferObject> packBuffer, unpackBuffer;
};

// ---------------------------------------------------------------------------------------------
// Immediate-mode vertices: glBegin/glEnd vertices accumulate here; consecutive glBegin/glEnd
// pairs of the same independent primitive type with no state change in between share one draw.
struct VertexBatch {
  GLenum mode = GL_TRIANGLES;
  std::array<std::vector<glint::Vec4>, kAttribCount> attribs{};
  uint32_t count = 0;       // vertices in the batch
  uint32_t beginStart = 0;  // first vertex of the current glBegin
  // glMaterial between glBegin and glEnd (section 2.14.3: it applies from the next vertex on):
  // when nonzero, the batch's colour stream carries material property `trackedMaterialPname` of
  // face `trackedMaterialFace` per vertex, and the batch is drawn as if COLOR_MATERIAL tracked it.
  GLenum trackedMaterialPname = 0;
  GLenum trackedMaterialFace = 0;
  bool pending() const { return count > 0; }
  void clear() {
    for (auto& a : attribs) a.clear();
    count = beginStart = 0;
    trackedMaterialPname = trackedMaterialFace = 0;
  }
};

// The OSMesa side of a context: what the user's buffer looks like.
struct OsmesaBinding {
  GLenum format = OSMESA_RGBA;
  int depthBits = 0, stencilBits = 0, accumBits = 0;
  void* buffer = nullptr;
  GLenum type = GL_UNSIGNED_BYTE;
  int width = 0, height = 0;
  int rowLength = 0;  // OSMESA_ROW_LENGTH; 0 = width
  bool yUp = true;
  bool clampColor = true;  // OSMesaColorClamp
};

// Per-flush storage: whatever a queued draw references (render states, programs with their
// uniforms, vertex streams the pipeline does not copy) lives here until Device::flush.
struct FrameArena {
  std::deque<glint::RenderState> renderStates;
  std::vector<std::shared_ptr<void>> keepAlive;
  void clear() {
    renderStates.clear();
    keepAlive.clear();
  }
};

struct GlContext {
  // -- identity and the window-system side
  OsmesaBinding osmesa;
  std::shared_ptr<SharedObjects> shared;
  // -- GL 3.x sampler objects and texture state (texture_core.h)
  TextureCoreState textureCore;
  std::unique_ptr<glint::Device> device;
  std::unique_ptr<glint::Framebuffer> defaultFramebuffer;  // RGBA8 colour + depth/stencil as requested
  FrameArena frame;
  std::unique_ptr<FixedFunctionCache> fixedFunction;  // programs and uniforms, reset after each flush
  bool everMadeCurrent = false;

  // -- errors
  GLenum error = GL_NO_ERROR;

  // -- glBegin/glEnd
  bool insideBeginEnd = false;
  GLenum beginMode = 0;
  VertexBatch batch;

  // -- server state
  ServerAttribs s;
  std::vector<SavedAttribs> attribStack;

  // -- matrices (GL_TRANSFORM_BIT saves only the mode; stacks are not attribute state)
  MatrixStack modelview, projection, color;
  std::array<MatrixStack, kMaxTextureUnits> textureMatrix{};

  // -- client state
  ClientAttribs client;
  std::vector<SavedClientAttribs> clientAttribStack;
  std::shared_ptr<TextureObject> defaultTextures[kTexTargetCount];  // texture object 0 per target

  // -- display lists
  GLuint compilingListName = 0;  // nonzero while between glNewList and glEndList
  GLenum compilingListMode = 0;
  std::shared_ptr<DisplayList> compilingList;
  int listNesting = 0;  // current glCallList depth

  // -- framebuffer objects (EXT_framebuffer_object)
  std::unordered_map<GLuint, std::unique_ptr<FramebufferObject>> framebuffers;
  GLuint nextFramebuffer = 1;
  GLuint boundFramebuffer = 0;  // 0 = the OSMesa window buffer; GL 3.0's DRAW_FRAMEBUFFER binding
  GLuint boundRenderbuffer = 0;
  CoreFramebufferState core30;  // the READ_FRAMEBUFFER binding and other GL 3.x state (fbo_core.h)

  // -- pixel-path, evaluator and feedback state (types from pixel_transfer.h, eval.h, feedback.h)
  PixelState pixels;
  EvalState eval;
  FeedbackState feedback;
  // Free slots for the pixel / fixed-function code's private caches (lifetime = the context).
  std::shared_ptr<void> pixelsPrivate;
  std::shared_ptr<void> fixedFunctionPrivate;
  // Shader and program objects, generic vertex attributes (shader_state.h).
  std::shared_ptr<void> shaderPrivate;
  // GL 3.x buffer bindings (uniform, copy, transform feedback) and uniform-block state (buffer_state.h).
  std::shared_ptr<void> bufferPrivate;
  // Transform feedback objects, GL_RASTERIZER_DISCARD and the primitive queries (transform_feedback.h).
  std::shared_ptr<void> transformFeedbackPrivate;

  // -- debug output (GL 4.3 chapter 20, debug_messages.h): the two enables and, once used, the
  // log, callback, filters and groups.
  bool debugOutput = false;             // GL_DEBUG_OUTPUT (off: OSMesa contexts are not debug contexts)
  bool debugOutputSynchronous = false;  // GL_DEBUG_OUTPUT_SYNCHRONOUS (messages are always synchronous)
  std::shared_ptr<struct DebugMessageState> debugMessages;
  // GL 2.1 pixel buffer objects: the PIXEL_PACK / PIXEL_UNPACK bindings (pixel_buffers.h).
  std::shared_ptr<void> pixelBufferPrivate;

  // -- occlusion queries (GL 1.5 section 4.1.6A, queries.cpp); query objects are per context.
  struct QueryObject {
    bool begun = false;  // a query object once glBeginQuery used the name (glIsQuery)
    uint64_t samples = 0;  // the result: samples, 0/1 (ANY_SAMPLES_PASSED) or nanoseconds
    GLenum target = 0;     // the target it was first begun with (or GL_TIMESTAMP)
    std::string label;  // glObjectLabel (GL 4.3 section 20.9, debug_messages.cpp)
  };
  std::unordered_map<GLuint, QueryObject> queries;  // names reserved by glGenQueries or begun
  GLuint nextQuery = 1;                              // where glGenQueries looks for a free name
  GLuint activeQuery = 0;  // the SAMPLES_PASSED / ANY_SAMPLES_PASSED query in progress (one slot, as Mesa)
  uint64_t activeQueryStart = 0;                     // samplesPassedSoFar at its glBeginQuery
  // Device::statistics().pixelsWritten (fragments that passed every test) already reset away
  // by the per-frame statistics of GLINT_STATS (debug_output.cpp).
  uint64_t samplesPassedBeforeReset = 0;

  // Derived-state serial: bumped by every state-changing command (caches compare it).
  uint64_t stateSerial = 1;
  // The program and render state of the last draw, reused while stateSerial is unchanged (reset
  // at every flush, since they live in per-frame storage).
  uint64_t drawSerial = 0;
  const glint::Program* drawProgram = nullptr;
  const glint::RenderState* drawState = nullptr;
  glint::Framebuffer* drawTarget = nullptr;

  GlContext();
  ~GlContext();
};

// ---------------------------------------------------------------------------------------------
// Current context, errors, dispatch.

GlContext* currentContext();
void setCurrentContext(GlContext* c);

void debugErrorMessage(GlContext& c, GLenum code);  // debug_messages.h

// Records `code` unless an earlier error is still unread (GL 1.5 section 2.5). With debug output
// on, every error is also a message, the unread ones too (GL 4.3 section 20.2).
inline void setError(GlContext& c, GLenum code) {
  if (c.error == GL_NO_ERROR) c.error = code;
  if (c.debugOutput) [[unlikely]] debugErrorMessage(c, code);
}

// Submits the pending immediate-mode batch (if any) as a draw. Called before any state changes.
void submitPendingBatch(GlContext& c);

// The common prologue of a state-changing command outside glBegin/glEnd: records
// INVALID_OPERATION and returns false inside glBegin/glEnd (section 2.6.3); otherwise ends the
// pending immediate-mode batch (it was drawn with the old state) and returns true.
inline bool beginStateChange(GlContext& c) {
  if (c.insideBeginEnd) {
    setError(c, GL_INVALID_OPERATION);
    return false;
  }
  if (c.batch.pending()) submitPendingBatch(c);
  ++c.stateSerial;
  return true;
}

// A command that display lists compile: recorded while compiling (executed too in
// GL_COMPILE_AND_EXECUTE), otherwise executed. `command` must capture by value (copy arrays
// passed by pointer before calling this: GL 1.5 section 5.4, pointers are dereferenced at compile
// time).
template <class F>
void listable(F&& command) {
  GlContext* c = currentContext();
  if (!c) return;
  if (c->compilingList) {
    c->compilingList->commands.emplace_back(command);
    if (c->compilingListMode != GL_COMPILE_AND_EXECUTE) return;
  }
  command(*c);
}

// A command that always executes at once, even while compiling a display list (section 5.4's
// list of non-listable commands: queries, client state, object names, render mode, ...).
template <class F>
void immediate(F&& command) {
  GlContext* c = currentContext();
  if (!c) return;
  command(*c);
}

// Like `immediate` for commands that return a value; `fallback` without a context.
template <class R, class F>
R immediateReturn(R fallback, F&& command) {
  GlContext* c = currentContext();
  if (!c) return fallback;
  return command(*c);
}

// ---------------------------------------------------------------------------------------------
// Services of the drawing code (draw.cpp) for the other GL files.

// Executes everything queued on the device (and only then may framebuffer images or textures
// be read or changed). Cheap when nothing is queued.
void flushRendering(GlContext& c);

// The framebuffer GL draws into now: the bound FBO or the OSMesa buffer (null if none / incomplete).
glint::Framebuffer* drawFramebuffer(GlContext& c);
// The framebuffer glReadPixels / glCopyPixels / glCopyTexImage read from.
glint::Framebuffer* readFramebuffer(GlContext& c);
// The colour image glReadBuffer selects (null if none).
glint::Image* readColorImage(GlContext& c);

// The per-fragment and rasterization state as a glint RenderState (viewport, scissor, alpha,
// stencil, depth, blend, masks, polygon state), for the current draw framebuffer.
glint::RenderState buildRenderState(const GlContext& c);

// Immediate-mode vertex emission (what glVertex does), for evaluators and glRect: takes the
// current attributes plus this position. Only valid between glBegin and glEnd.
void emitVertex(GlContext& c, const glint::Vec4& position);
// glBegin / glEnd semantics without the entry points' list recording.
void beginPrimitive(GlContext& c, GLenum mode);
void endPrimitive(GlContext& c);
// glColor with COLOR_MATERIAL tracking (section 2.14.3).
void setCurrentColor(GlContext& c, const glint::Vec4& color);
// Called by glMaterial between glBegin and glEnd before the material changes: ends the part of
// the batch the old material lights (drawing it when that is exact) or starts carrying the
// property per vertex, so the new value applies from the next vertex on.
void prepareMaterialChange(GlContext& c, GLenum face, GLenum pname);

// The texture object bound to `target` on the active unit (GL_TEXTURE_2D, GL_TEXTURE_CUBE_MAP,
// a cube face or a proxy map to their object; null for an invalid target).
TextureObject* boundTexture(GlContext& c, GLenum target);
// The texture state that enables apply for `unit`: the highest enabled target's object
// (cube > 3D > 2D > 1D, section 3.8.15), or null when texturing is off for the unit.
const TextureObject* effectiveTexture(const GlContext& c, int unit);

// Eye-space transforms at the time of a call (for glLight, glClipPlane, glTexGen).
const glint::Mat4& modelviewMatrix(const GlContext& c);

}  // namespace glint::gl
