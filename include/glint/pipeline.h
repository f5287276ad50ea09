// The programmable pipeline's public interface: what a draw call consists of (vertex input,
// shaders, render state, target) and the Device that executes draws.
//
//   vertex fetch -> vertex shader -> [tessellation control -> tessellator -> tessellation
//   evaluation] -> [geometry shader] -> primitive assembly -> clip -> divide
//   -> viewport -> cull -> setup -> bin into tiles -> rasterize -> fragment shader -> scissor
//   -> alpha -> stencil -> depth -> blend -> logic op -> masks -> framebuffer
//
// Shaders are C++ objects that run on blocks of simd::kLanes vertices or fragments at a time.
// Execution is deferred: Device::draw runs the front end (up to binning) at once, and rasterizes
// and shades at Device::flush. Everything a draw refers to (program, shaders and their uniforms,
// textures, framebuffer) must therefore stay alive and unchanged until the next flush; vertex and
// index data may change as soon as draw returns.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <span>

#include "glint/framebuffer.h"
#include "glint/math.h"
#include "glint/simd.h"
#include "glint/texture.h"

namespace glint {

inline constexpr int kMaxAttributes = 16;
inline constexpr int kMaxVaryings = 64;  // scalar float varyings
inline constexpr int kMaxColorOutputs = 4;
inline constexpr int kMaxClipDistances = 8;

// ---------------------------------------------------------------------------------------------
// Primitives (GL 1.5 section 2.6.1)

enum class Primitive : uint8_t {
  Points,
  Lines,
  LineLoop,
  LineStrip,
  Triangles,
  TriangleStrip,
  TriangleFan,
  Quads,
  QuadStrip,
  Polygon,
  Patches,  // DrawCall::patchVertices elements per patch; needs a tessellation evaluation shader
};
const char* primitiveName(Primitive p);

// ---------------------------------------------------------------------------------------------
// Vertex input

enum class ComponentType : uint8_t { Float32, Float64, Int8, UInt8, Int16, UInt16, Int32, UInt32 };

// One vertex attribute stream. With data == nullptr the attribute is the constant `value` for
// every vertex (GL's current attribute). Missing components default to (0, 0, 0, 1).
struct VertexAttribute {
  const void* data = nullptr;
  size_t sizeBytes = 0;  // readable bytes at data; reads past it return zeros (robust access)
  ComponentType type = ComponentType::Float32;
  int components = 4;      // 1..4
  bool normalized = false;  // integer types: map to [0,1] / [-1,1] (GL 1.5 Table 2.9)
  bool bgra = false;        // 4 x UInt8 stored B, G, R, A
  int stride = 0;           // bytes between vertices; 0 = tightly packed
  Vec4 value{0.0f, 0.0f, 0.0f, 1.0f};
};

enum class IndexType : uint8_t { UInt8, UInt16, UInt32 };

struct IndexInput {
  const void* data = nullptr;
  size_t sizeBytes = 0;  // indices at or past this byte count read as 0 (robust access)
  IndexType type = IndexType::UInt32;
  bool primitiveRestart = false;
  uint32_t restartIndex = 0xffffffffu;
  int32_t baseVertex = 0;
};

// What a vertex shader sees: one block of up to kLanes vertices, attributes converted to float.
struct VertexInput {
  simd::Int vertexId;
  simd::Mask active;  // lanes that hold real vertices
  int instanceId = 0;
  Vec4v attributes[kMaxAttributes];
};

struct VertexOutput {
  Vec4v position;  // clip coordinates
  simd::Float varyings[kMaxVaryings];
  simd::Float pointSize;                        // used when RasterState::programPointSize
  simd::Float clipDistance[kMaxClipDistances];  // >= 0 is inside; used for enabled user planes
};

// ---------------------------------------------------------------------------------------------
// Fragments

// What a fragment shader sees: one block of kLanes fragments from one primitive, laid out as two
// 2x2 quads (simd::kLaneX/kLaneY). Lanes outside the primitive are helpers: they compute (so
// derivatives work) but are never written.
struct FragmentInput {
  Vec4v fragCoord;  // window x, y (pixel centres), z in [0,1], w = 1/w_clip
  const simd::Float* varyings = nullptr;
  simd::Mask coverage;
  Vec2v pointCoord;  // points: position within the point, [0,1]^2
  bool frontFacing = true;
  uint32_t primitiveId = 0;
};

struct FragmentOutput {
  Vec4v color[kMaxColorOutputs];
  simd::Float depth;    // used when Program::writesDepth
  simd::Mask discarded;  // lanes the shader killed
  void discard(simd::Mask lanes) { discarded |= lanes; }
};

// ---------------------------------------------------------------------------------------------
// Shaders

class VertexShader {
 public:
  virtual ~VertexShader() = default;
  virtual void run(const VertexInput& in, VertexOutput& out) const = 0;
};

class FragmentShader {
 public:
  virtual ~FragmentShader() = default;
  virtual void run(const FragmentInput& in, FragmentOutput& out) const = 0;
  // Shades `count` blocks of one primitive (a span of a tile row) at once; the raster stage calls
  // this. The default runs them one by one; an interpreted shader (src/glsl) overrides it so each
  // of its instructions is dispatched once for the whole span instead of once per block.
  virtual void runBlocks(const FragmentInput* in, FragmentOutput* out, int count) const {
    for (int i = 0; i < count; ++i) run(in[i], out[i]);
  }
};

// One vertex as the geometry shader sees and emits it (scalar: geometry shaders work per primitive).
struct GeometryVertex {
  Vec4 position;
  float varyings[kMaxVaryings];
  float pointSize = 1.0f;
  float clipDistance[kMaxClipDistances];
};

class GeometryEmitter {
 public:
  virtual void emitVertex(const GeometryVertex& v) = 0;
  virtual void endPrimitive() = 0;

 protected:
  ~GeometryEmitter() = default;
};

class GeometryShader {
 public:
  virtual ~GeometryShader() = default;
  // `in` holds 1 (points), 2 (lines) or 3 (triangles) vertices of one assembled primitive.
  virtual void run(std::span<const GeometryVertex> in, uint32_t primitiveId, GeometryEmitter& out) const = 0;
  // Points, LineStrip or TriangleStrip.
  virtual Primitive outputType() const = 0;
  virtual int maxVertices() const = 0;
};

// ---------------------------------------------------------------------------------------------
// Tessellation (GL 4.6 section 11.2): patches -> [control shader] -> fixed-function tessellator
// -> evaluation shader -> [geometry shader] -> primitive assembly. src/pipeline/tessellator.h
// documents the patterns the tessellator generates.

inline constexpr int kMaxPatchVertices = 32;  // GL_MAX_PATCH_VERTICES
inline constexpr int kMaxPatchVaryings = 32;  // scalar per-patch outputs of the control stage
inline constexpr float kMaxTessLevel = 64.0f;  // GL_MAX_TESS_GEN_LEVEL

enum class TessDomain : uint8_t { Triangles, Quads, Isolines };
enum class TessSpacing : uint8_t { Equal, FractionalEven, FractionalOdd };

// The evaluation shader's input layout qualifiers.
struct TessLayout {
  TessDomain domain = TessDomain::Triangles;
  TessSpacing spacing = TessSpacing::Equal;
  bool clockwise = false;  // orientation of generated triangles in the (u, v) plane
  bool pointMode = false;
};

// gl_TessLevelOuter / gl_TessLevelInner. Triangles use outer[0..2] (the edges u = 0, v = 0,
// w = 0) and inner[0]; quads outer[0..3] (u = 0, v = 0, u = 1, v = 1) and inner[0] (along u),
// inner[1] (along v); isolines outer[0] (line count) and outer[1] (segments per line).
struct TessLevels {
  float outer[4] = {1.0f, 1.0f, 1.0f, 1.0f};
  float inner[2] = {1.0f, 1.0f};
};

// What the control stage produces for one patch: outputVertices() control points, per-patch
// varyings and the levels.
struct TessControlOutput {
  std::span<GeometryVertex> vertices;
  float patch[kMaxPatchVaryings] = {};
  TessLevels levels;  // preset to DrawCall::patchDefaultLevels
};

// Runs once per patch (all of GL's per-control-point invocations of one patch at once).
class TessControlShader {
 public:
  virtual ~TessControlShader() = default;
  // `in` holds the patch's DrawCall::patchVertices vertices as the vertex shader produced them.
  virtual void run(std::span<const GeometryVertex> in, uint32_t primitiveId, TessControlOutput& out) const = 0;
  virtual int outputVertices() const = 0;  // 1 .. kMaxPatchVertices
};

// One block of up to kLanes vertices the tessellator generated in one patch.
struct TessEvaluationInput {
  Vec3v tessCoord;  // (u, v, w) for triangles; (u, v, 0) for quads and isolines
  simd::Mask active;
  uint32_t primitiveId = 0;
  std::span<const GeometryVertex> controlPoints;
  const float* patch = nullptr;  // kMaxPatchVaryings per-patch values
  TessLevels levels;             // as the control stage wrote them (before clamping)
};

class TessEvaluationShader {
 public:
  virtual ~TessEvaluationShader() = default;
  virtual void run(const TessEvaluationInput& in, VertexOutput& out) const = 0;
  virtual TessLayout layout() const = 0;
};

// Shaders from lambdas (or any callable): makeVertexShader([=](const VertexInput&, VertexOutput&) {...}).
template <class F>
class LambdaVertexShader final : public VertexShader {
 public:
  explicit LambdaVertexShader(F f) : f_(std::move(f)) {}
  void run(const VertexInput& in, VertexOutput& out) const override { f_(in, out); }

 private:
  F f_;
};
template <class F>
class LambdaFragmentShader final : public FragmentShader {
 public:
  explicit LambdaFragmentShader(F f) : f_(std::move(f)) {}
  void run(const FragmentInput& in, FragmentOutput& out) const override { f_(in, out); }

 private:
  F f_;
};
template <class F>
std::unique_ptr<VertexShader> makeVertexShader(F f) {
  return std::make_unique<LambdaVertexShader<F>>(std::move(f));
}
template <class F>
std::unique_ptr<FragmentShader> makeFragmentShader(F f) {
  return std::make_unique<LambdaFragmentShader<F>>(std::move(f));
}

// Typed varyings: a struct made only of simd::Float / VecNv members, e.g.
//   struct V { Vec3v normal; Vec2v uv; };
//   varyingsOf<V>(out).normal = ...;        // in a vertex shader
//   const V& v = varyingsOf<V>(in);          // in a fragment shader
template <class V>
constexpr int varyingCountOf() {
  static_assert(sizeof(V) % sizeof(simd::Float) == 0, "varyings must be made of simd::Float lanes");
  static_assert(sizeof(V) / sizeof(simd::Float) <= kMaxVaryings, "too many varyings");
  return int(sizeof(V) / sizeof(simd::Float));
}
template <class V>
V& varyingsOf(VertexOutput& out) {
  varyingCountOf<V>();
  return *reinterpret_cast<V*>(out.varyings);
}
template <class V>
const V& varyingsOf(const FragmentInput& in) {
  varyingCountOf<V>();
  return *reinterpret_cast<const V*>(in.varyings);
}

enum class Interpolation : uint8_t { Smooth, NoPerspective, Flat };

// A linked program: the shaders plus what the pipeline must know about their interface.
struct Program {
  const VertexShader* vertex = nullptr;
  const GeometryShader* geometry = nullptr;
  const FragmentShader* fragment = nullptr;
  uint32_t attributeMask = 1;  // attributes the vertex shader reads (bit i = attribute i)
  int varyingCount = 0;
  Interpolation interpolation[kMaxVaryings] = {};
  int colorOutputCount = 1;
  bool writesDepth = false;
  bool mayDiscard = false;
  // Tessellation: with an evaluation shader a program draws Primitive::Patches only. Without a
  // control shader the patch's vertices are its control points and the levels are the draw's
  // patchDefaultLevels. varyingCount covers every stage's varyings.
  const TessControlShader* tessControl = nullptr;
  const TessEvaluationShader* tessEvaluation = nullptr;
};

// ---------------------------------------------------------------------------------------------
// Fixed-function state

enum class CullMode : uint8_t { None, Front, Back, FrontAndBack };
enum class PolygonMode : uint8_t { Fill, Line, Point };
enum class ProvokingVertex : uint8_t { Last, First };  // GL 1.5 is Last (Table 2.12)

struct RasterState {
  CullMode cull = CullMode::None;
  bool frontCounterClockwise = true;
  PolygonMode frontMode = PolygonMode::Fill, backMode = PolygonMode::Fill;
  bool offsetFill = false, offsetLine = false, offsetPoint = false;
  float offsetFactor = 0.0f, offsetUnits = 0.0f;
  float lineWidth = 1.0f;
  bool lineSmooth = false;
  bool lineStipple = false;
  int lineStippleFactor = 1;
  uint16_t lineStipplePattern = 0xffff;
  float pointSize = 1.0f;
  bool programPointSize = false;  // take VertexOutput::pointSize
  bool pointSmooth = false;
  bool pointSprite = false;  // fragments get pointCoord
  bool polygonStipple = false;
  uint32_t polygonStipplePattern[32] = {};  // row 0 = window y % 32 == 0; bit 31 of each word is x % 32 == 0
  ProvokingVertex provokingVertex = ProvokingVertex::Last;
  uint8_t clipDistanceMask = 0;  // enabled user clip distances
  bool depthClamp = false;
};

struct Viewport {
  float x = 0.0f, y = 0.0f, width = 0.0f, height = 0.0f;
  float nearDepth = 0.0f, farDepth = 1.0f;
};

struct ScissorState {
  bool enabled = false;
  int x = 0, y = 0, width = 0, height = 0;
};

struct AlphaTestState {
  bool enabled = false;
  CompareFunc func = CompareFunc::Always;
  float reference = 0.0f;
};

enum class StencilOp : uint8_t { Keep, Zero, Replace, Increment, Decrement, Invert, IncrementWrap, DecrementWrap };

struct StencilFace {
  CompareFunc func = CompareFunc::Always;
  uint8_t reference = 0;
  uint8_t valueMask = 0xff;
  uint8_t writeMask = 0xff;
  StencilOp fail = StencilOp::Keep, depthFail = StencilOp::Keep, depthPass = StencilOp::Keep;
};

struct DepthStencilState {
  bool depthTest = false;
  CompareFunc depthFunc = CompareFunc::Less;
  bool depthWrite = true;
  bool stencilTest = false;
  StencilFace front, back;
};

enum class BlendFactor : uint8_t {
  Zero,
  One,
  SrcColor,
  OneMinusSrcColor,
  DstColor,
  OneMinusDstColor,
  SrcAlpha,
  OneMinusSrcAlpha,
  DstAlpha,
  OneMinusDstAlpha,
  ConstantColor,
  OneMinusConstantColor,
  ConstantAlpha,
  OneMinusConstantAlpha,
  SrcAlphaSaturate,
};
enum class BlendEquation : uint8_t { Add, Subtract, ReverseSubtract, Min, Max };
enum class LogicOp : uint8_t {
  Clear, And, AndReverse, Copy, AndInverted, Noop, Xor, Or, Nor, Equiv, Invert, OrReverse, CopyInverted, OrInverted, Nand, Set,
};

struct BlendState {
  bool enabled = false;
  BlendFactor srcRgb = BlendFactor::One, dstRgb = BlendFactor::Zero;
  BlendFactor srcAlpha = BlendFactor::One, dstAlpha = BlendFactor::Zero;
  BlendEquation equationRgb = BlendEquation::Add, equationAlpha = BlendEquation::Add;
  Vec4 constant{0.0f, 0.0f, 0.0f, 0.0f};
  bool logicOpEnabled = false;  // RGBA8 targets only; replaces blending (GL 1.5 section 4.1.10)
  LogicOp logicOp = LogicOp::Copy;
  uint8_t colorWriteMask = 0xf;  // bit 0 = R ... bit 3 = A
};

struct RenderState {
  RasterState raster;
  Viewport viewport;
  ScissorState scissor;
  AlphaTestState alphaTest;
  DepthStencilState depthStencil;
  BlendState blend;  // colour target 0, and every target unless blendPerTarget
  // Targets 1.. with their own blend equation, factors, enable and write mask (GL 3.0
  // glColorMaski / glEnablei, GL 4.0 glBlendFunci). The logic op and constant colour are
  // `blend`'s for all targets.
  bool blendPerTarget = false;
  std::array<BlendState, kMaxColorAttachments - 1> targetBlend{};
};

// ---------------------------------------------------------------------------------------------
// Draws and the device

// Transform feedback (GL 3.3 section 2.15) and GL_PRIMITIVES_GENERATED: the primitives leaving
// vertex processing (after the tessellation and geometry stages, before clipping), strips, loops
// and fans as independent points, lines and triangles, handed over in the draw's primitive order
// (instance by instance) whatever the thread count.
struct CapturedVertex {
  const float* position;  // clip coordinates x, y, z, w as the last stage wrote them
  const float* varyings;  // Program::varyingCount values (integer varyings hold their value as a float)
  float pointSize;
};
class PrimitiveCapture {
 public:
  // 1 (points), 2 (lines) or 3 (triangles) vertices, in the order the spec records them.
  virtual void capture(std::span<const CapturedVertex> vertices) = 0;

 protected:
  ~PrimitiveCapture() = default;
};

struct DrawCall {
  Primitive primitive = Primitive::Triangles;
  std::span<const VertexAttribute> attributes;  // attribute i feeds VertexInput::attributes[i]
  uint32_t first = 0;
  uint32_t count = 0;  // vertices (or indices)
  const IndexInput* indices = nullptr;
  int instanceCount = 1;
  int firstInstanceId = 0;  // VertexInput::instanceId of the first instance (GL draws one instance at a time)
  int edgeFlagAttribute = -1;  // attribute whose x == 0 marks a boundary edge as hidden (polygon line mode)
  const Program* program = nullptr;
  const RenderState* state = nullptr;
  Framebuffer* target = nullptr;
  int patchVertices = 3;         // glPatchParameteri(GL_PATCH_VERTICES), 1 .. kMaxPatchVertices
  TessLevels patchDefaultLevels;  // GL_PATCH_DEFAULT_OUTER_LEVEL / _INNER_LEVEL
  PrimitiveCapture* capture = nullptr;  // sees every primitive before clipping (runs the front end on one thread)
  bool rasterizerDiscard = false;       // GL_RASTERIZER_DISCARD: primitives stop after capture
};

struct ClearRequest {
  bool color = false;
  Vec4 colorValue{0.0f, 0.0f, 0.0f, 0.0f};
  uint8_t colorWriteMask = 0xf;
  bool depth = false;
  float depthValue = 1.0f;
  bool stencil = false;
  uint8_t stencilValue = 0;
  uint8_t stencilWriteMask = 0xff;
  ScissorState scissor;
};

// Counters of one frame (since the last resetStatistics).
struct Statistics {
  uint64_t drawCalls = 0;
  uint64_t verticesShaded = 0;
  uint64_t primitivesAssembled = 0;
  uint64_t primitivesClipped = 0;  // primitives that needed clipping
  uint64_t primitivesCulled = 0;   // removed by face culling, zero area or trivial rejection
  uint64_t trianglesSetUp = 0;
  uint64_t binnedCommands = 0;
  uint64_t fragmentsRasterized = 0;
  uint64_t fragmentsShaded = 0;
  uint64_t pixelsWritten = 0;
  // Only with Device::setDetailedStatistics(true), else zero. Fragments killed by each test
  // (early and late together), those of them the early tests spared the shader, and wall time
  // per stage: vertex fetch and shading; assembly, clipping, setup and binning; rasterization
  // and fragment processing (the flushes).
  uint64_t fragmentsKilledStencil = 0;
  uint64_t fragmentsKilledDepth = 0;
  uint64_t fragmentsKilledEarly = 0;
  uint64_t fragmentsDiscarded = 0;
  uint64_t fragmentsKilledAlpha = 0;
  double vertexSeconds = 0.0;
  double primitiveSeconds = 0.0;
  double rasterSeconds = 0.0;
};

namespace pipeline {
class Observer;
}

class Device {
 public:
  // threadCount 0: GLINT_THREADS from the environment, else one thread per core.
  explicit Device(int threadCount = 0);
  ~Device();
  Device(const Device&) = delete;
  Device& operator=(const Device&) = delete;

  int threadCount() const;

  // Queues a draw; returns false (drawing nothing) when the call is invalid (null program, state or
  // target, incomplete framebuffer).
  bool draw(const DrawCall& call);
  void clear(Framebuffer& target, const ClearRequest& request);
  // Executes all queued work; afterwards the framebuffers hold the results.
  void flush();
  // Whether queued work draws into, or reads from, anything (for callers that must flush before
  // changing a texture or reading a framebuffer).
  bool hasPendingWork() const;

  const Statistics& statistics() const;
  void resetStatistics();
  // Counts kills per test and times the stages (see Statistics); off by default because the
  // counting runs an instrumented copy of the fragment stage.
  void setDetailedStatistics(bool on);
  // Debug hooks (src/pipeline/observer.h, used by src/inspect); null detaches. Flushes first.
  void setObserver(pipeline::Observer* observer);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace glint
