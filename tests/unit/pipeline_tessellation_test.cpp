// The tessellation stages in the pipeline (C++ shaders): patches through the control shader, the
// tessellator and the evaluation shader, then the geometry shader or rasterization. Properties:
// neighbouring patches are watertight (every pixel hit exactly once under additive blending),
// winding follows cw/ccw, levels <= 0 cull, point mode, clamping at 64, per-patch outputs and
// control points reach the evaluation shader, and invalid draws are refused.
#include <gtest/gtest.h>

#include <span>

#include "glint/glint.h"

namespace glint {
namespace {

using simd::Float;

// Control shader: passes control points through and sets every level from its members.
class LevelsControl final : public TessControlShader {
 public:
  LevelsControl(int outputs, float outer, float inner) : outputs_(outputs), outer_{outer, outer, outer, outer}, inner_{inner, inner} {}
  LevelsControl(int outputs, const float (&outer)[4], const float (&inner)[2]) : outputs_(outputs) {
    for (int i = 0; i < 4; ++i) outer_[i] = outer[i];
    inner_[0] = inner[0];
    inner_[1] = inner[1];
  }
  void run(std::span<const GeometryVertex> in, uint32_t primitiveId, TessControlOutput& out) const override {
    for (size_t i = 0; i < out.vertices.size(); ++i) out.vertices[i] = in[i % in.size()];
    for (int i = 0; i < 4; ++i) out.levels.outer[i] = outer_[i];
    for (int i = 0; i < 2; ++i) out.levels.inner[i] = inner_[i];
    out.patch[0] = float(primitiveId + 1) * 0.25f;  // patch colour (red)
  }
  int outputVertices() const override { return outputs_; }

 private:
  int outputs_;
  float outer_[4], inner_[2];
};

// Evaluation shader: barycentric (triangles) or bilinear (quads, isolines) interpolation of the
// control points' positions; varying 0 = the patch value.
class InterpolatingEvaluation final : public TessEvaluationShader {
 public:
  explicit InterpolatingEvaluation(TessLayout layout) : layout_(layout) {}
  void run(const TessEvaluationInput& in, VertexOutput& out) const override {
    auto cp = [&](int i, int c) { return Float(in.controlPoints[size_t(i)].position[c]); };
    for (int c = 0; c < 4; ++c) {
      if (layout_.domain == TessDomain::Triangles) {
        out.position[c] = in.tessCoord.x * cp(0, c) + in.tessCoord.y * cp(1, c) + in.tessCoord.z * cp(2, c);
      } else {
        const Float u = in.tessCoord.x, v = in.tessCoord.y;
        const Float bottom = cp(0, c) + (cp(1, c) - cp(0, c)) * u;
        const Float top = cp(3, c) + (cp(2, c) - cp(3, c)) * u;
        out.position[c] = bottom + (top - bottom) * v;
      }
    }
    out.varyings[0] = Float(in.patch[0]);
  }
  TessLayout layout() const override { return layout_; }

 private:
  TessLayout layout_;
};

TessLayout layoutOf(TessDomain domain, TessSpacing spacing = TessSpacing::Equal, bool cw = false, bool points = false) {
  TessLayout l;
  l.domain = domain;
  l.spacing = spacing;
  l.clockwise = cw;
  l.pointMode = points;
  return l;
}

struct TessellationFixture : ::testing::Test {
  static constexpr int kSize = 64;
  std::unique_ptr<Framebuffer> fb = Framebuffer::create(kSize, kSize);
  Device device{2};
  std::unique_ptr<VertexShader> vs = makeVertexShader([](const VertexInput& in, VertexOutput& out) {
    out.position = Vec4v(in.attributes[0].x, in.attributes[0].y, Float(0.0f), Float(1.0f));
  });
  // Adds 1/4 red per hit (with additive blending) or writes the patch value.
  std::unique_ptr<FragmentShader> fs = makeFragmentShader([](const FragmentInput& in, FragmentOutput& out) {
    out.color[0] = Vec4v(in.varyings[0], Float(0.0f), Float(0.0f), Float(1.0f));
  });
  VertexAttribute attribute;
  RenderState state;
  Program program;

  TessellationFixture() {
    attribute.components = 2;
    state.viewport = Viewport{0, 0, float(kSize), float(kSize), 0, 1};
    program.vertex = vs.get();
    program.fragment = fs.get();
    program.varyingCount = 1;
  }

  bool draw(std::span<const float> positions, int patchVertices, Primitive primitive = Primitive::Patches) {
    ClearRequest clear;
    clear.color = true;
    device.clear(*fb, clear);
    attribute.data = positions.data();
    attribute.sizeBytes = positions.size_bytes();
    DrawCall call;
    call.primitive = primitive;
    call.attributes = std::span<const VertexAttribute>(&attribute, 1);
    call.count = uint32_t(positions.size() / 2);
    call.patchVertices = patchVertices;
    call.program = &program;
    call.state = &state;
    call.target = fb.get();
    device.resetStatistics();
    const bool ok = device.draw(call);
    device.flush();
    return ok;
  }

  uint8_t red(int x, int y) const { return fb->color(0)->row<uint8_t>(y)[4 * x]; }
  int countRed() const {
    int n = 0;
    for (int y = 0; y < kSize; ++y)
      for (int x = 0; x < kSize; ++x) n += red(x, y) > 0;
    return n;
  }
};

// Two triangle patches making a square larger than the window; they share the diagonal, which
// patch A cuts with outer[0] and patch B, traversing it the other way, with outer[2].
TEST_F(TessellationFixture, NeighbouringPatchesAreWatertight) {
  const float square[] = {
      -1.5f, -1.5f, -1.5f, 1.5f, 1.5f, -1.5f,  // A: u, v, w corners; the diagonal is v-w (u = 0)
      -1.5f, 1.5f, 1.5f, -1.5f, 1.5f, 1.5f,    // B: u = A's v, v = A's w; the diagonal is u-v (w = 0)
  };
  state.blend.enabled = true;
  state.blend.srcRgb = state.blend.dstRgb = BlendFactor::One;
  for (TessSpacing spacing : {TessSpacing::Equal, TessSpacing::FractionalEven, TessSpacing::FractionalOdd}) {
    // A cuts the diagonal with outer[0], B (traversing it the other way) with outer[2].
    class SharedEdgeControl final : public TessControlShader {
     public:
      void run(std::span<const GeometryVertex> in, uint32_t primitiveId, TessControlOutput& out) const override {
        for (size_t i = 0; i < 3; ++i) out.vertices[i] = in[i];
        const float a[4] = {5.3f, 2.2f, 7.7f, 0}, b[4] = {3.1f, 1.4f, 5.3f, 0};
        for (int i = 0; i < 4; ++i) out.levels.outer[i] = primitiveId == 0 ? a[i] : b[i];
        out.levels.inner[0] = primitiveId == 0 ? 6.5f : 2.9f;
        out.patch[0] = 0.25f;
      }
      int outputVertices() const override { return 3; }
    } control;
    InterpolatingEvaluation evaluation(layoutOf(TessDomain::Triangles, spacing));
    program.tessControl = &control;
    program.tessEvaluation = &evaluation;
    ASSERT_TRUE(draw(square, 3));
    EXPECT_GT(device.statistics().primitivesAssembled, 20u);
    int wrong = 0;
    for (int y = 0; y < kSize; ++y)
      for (int x = 0; x < kSize; ++x) wrong += red(x, y) != 64;
    EXPECT_EQ(wrong, 0) << "spacing " << int(spacing) << ": pixels hit other than once";
  }
}

// (u, v) maps to the window with u to the right and v up, so ccw triangles face the front.
TEST_F(TessellationFixture, WindingFollowsTheLayout) {
  const float triangle[] = {0.8f, -0.8f, -0.8f, 0.8f, -0.8f, -0.8f};
  state.raster.cull = CullMode::Back;
  LevelsControl control(3, 4.0f, 4.0f);
  program.tessControl = &control;
  InterpolatingEvaluation ccw(layoutOf(TessDomain::Triangles, TessSpacing::Equal, false));
  program.tessEvaluation = &ccw;
  ASSERT_TRUE(draw(triangle, 3));
  EXPECT_GT(countRed(), 500);
  EXPECT_EQ(device.statistics().primitivesCulled, 0u);
  InterpolatingEvaluation cw(layoutOf(TessDomain::Triangles, TessSpacing::Equal, true));
  program.tessEvaluation = &cw;
  ASSERT_TRUE(draw(triangle, 3));
  EXPECT_EQ(countRed(), 0);
  EXPECT_EQ(device.statistics().primitivesCulled, 24u);  // uniform 4: 24 triangles, all back-facing
}

TEST_F(TessellationFixture, LevelsAtOrBelowZeroCullThePatch) {
  const float quad[] = {-0.8f, -0.8f, 0.8f, -0.8f, 0.8f, 0.8f, -0.8f, 0.8f};
  InterpolatingEvaluation evaluation(layoutOf(TessDomain::Quads));
  program.tessEvaluation = &evaluation;
  const float zeroOuter[4] = {3, 3, 0, 3}, inner[2] = {3, 3};
  LevelsControl culling(4, zeroOuter, inner);
  program.tessControl = &culling;
  ASSERT_TRUE(draw(quad, 4));
  EXPECT_EQ(countRed(), 0);
  EXPECT_EQ(device.statistics().primitivesAssembled, 0u);
  const float negative[4] = {3, -1, 3, 3};
  LevelsControl negativeOuter(4, negative, inner);
  program.tessControl = &negativeOuter;
  ASSERT_TRUE(draw(quad, 4));
  EXPECT_EQ(countRed(), 0);
  LevelsControl drawing(4, 3.0f, 3.0f);
  program.tessControl = &drawing;
  ASSERT_TRUE(draw(quad, 4));
  EXPECT_EQ(device.statistics().primitivesAssembled, 18u);  // 2 x 3 x 3
  EXPECT_GT(countRed(), 1000);
}

TEST_F(TessellationFixture, LevelsClampToSixtyFour) {
  const float quad[] = {-0.8f, -0.8f, 0.8f, -0.8f, 0.8f, 0.8f, -0.8f, 0.8f};
  InterpolatingEvaluation evaluation(layoutOf(TessDomain::Quads));
  program.tessEvaluation = &evaluation;
  LevelsControl control(4, 1000.0f, 1000.0f);
  program.tessControl = &control;
  ASSERT_TRUE(draw(quad, 4));
  EXPECT_EQ(device.statistics().primitivesAssembled, 2u * 64u * 64u);
  EXPECT_EQ(device.statistics().verticesShaded, 4u);  // the vertex shader still runs per patch vertex
}

TEST_F(TessellationFixture, PointModeDrawsEachGeneratedVertexOnce) {
  const float triangle[] = {0.8f, -0.8f, -0.8f, 0.8f, -0.8f, -0.8f};
  LevelsControl control(3, 3.0f, 3.0f);
  program.tessControl = &control;
  InterpolatingEvaluation evaluation(layoutOf(TessDomain::Triangles, TessSpacing::Equal, false, true));
  program.tessEvaluation = &evaluation;
  ASSERT_TRUE(draw(triangle, 3));
  EXPECT_EQ(device.statistics().primitivesAssembled, 12u);
  EXPECT_EQ(countRed(), 12);  // 1-pixel points at 12 distinct places
}

TEST_F(TessellationFixture, WithoutAControlShaderTheDefaultLevelsApply) {
  const float line[] = {-0.8f, -0.5f, 0.8f, -0.5f, 0.8f, 0.5f, -0.8f, 0.5f};
  InterpolatingEvaluation evaluation(layoutOf(TessDomain::Isolines));
  program.tessEvaluation = &evaluation;
  program.tessControl = nullptr;
  ClearRequest clear;
  clear.color = true;
  device.clear(*fb, clear);
  attribute.data = line;
  attribute.sizeBytes = sizeof line;
  DrawCall call;
  call.primitive = Primitive::Patches;
  call.attributes = std::span<const VertexAttribute>(&attribute, 1);
  call.count = 4;
  call.patchVertices = 4;
  call.patchDefaultLevels.outer[0] = 4;  // 4 lines
  call.patchDefaultLevels.outer[1] = 2;  // of 2 segments
  call.program = &program;
  call.state = &state;
  call.target = fb.get();
  device.resetStatistics();
  ASSERT_TRUE(device.draw(call));
  device.flush();
  EXPECT_EQ(device.statistics().primitivesAssembled, 8u);
  // Lines at v = 0, 1/4, 1/2, 3/4 -> window rows 16, 24, 32, 40 (y = -0.5 + v); no patch output: colour 0.
  EXPECT_EQ(countRed(), 0);
}

TEST_F(TessellationFixture, PerPatchOutputsReachTheEvaluationShader) {
  // Two quad patches side by side; the control shader gives patch i the red (i + 1) / 4.
  const float quads[] = {-0.9f, -0.5f, -0.1f, -0.5f, -0.1f, 0.5f, -0.9f, 0.5f,
                         0.1f,  -0.5f, 0.9f,  -0.5f, 0.9f,  0.5f, 0.1f,  0.5f};
  LevelsControl control(4, 2.0f, 2.0f);
  program.tessControl = &control;
  InterpolatingEvaluation evaluation(layoutOf(TessDomain::Quads, TessSpacing::FractionalOdd));
  program.tessEvaluation = &evaluation;
  ASSERT_TRUE(draw(quads, 4));
  EXPECT_EQ(red(16, 32), 64);
  EXPECT_EQ(red(48, 32), 128);
  EXPECT_EQ(red(32, 32), 0);
}

TEST_F(TessellationFixture, TessellatedTrianglesFeedTheGeometryShader) {
  class Counting final : public GeometryShader {
   public:
    void run(std::span<const GeometryVertex> in, uint32_t, GeometryEmitter& out) const override {
      ++calls;
      inputSize = int(in.size());
      for (const GeometryVertex& v : in) out.emitVertex(v);
    }
    Primitive outputType() const override { return Primitive::TriangleStrip; }
    int maxVertices() const override { return 3; }
    mutable int calls = 0, inputSize = 0;
  } gs;
  const float triangle[] = {0.8f, -0.8f, -0.8f, 0.8f, -0.8f, -0.8f};
  LevelsControl control(3, 2.0f, 2.0f);
  program.tessControl = &control;
  InterpolatingEvaluation evaluation(layoutOf(TessDomain::Triangles));
  program.tessEvaluation = &evaluation;
  program.geometry = &gs;
  ASSERT_TRUE(draw(triangle, 3));
  EXPECT_EQ(gs.calls, 6);
  EXPECT_EQ(gs.inputSize, 3);
  EXPECT_GT(countRed(), 500);
}

TEST_F(TessellationFixture, InvalidDrawsAreRefused) {
  const float triangle[] = {0.8f, -0.8f, -0.8f, 0.8f, -0.8f, -0.8f};
  // Patches without an evaluation shader.
  EXPECT_FALSE(draw(triangle, 3));
  InterpolatingEvaluation evaluation(layoutOf(TessDomain::Triangles));
  program.tessEvaluation = &evaluation;
  // An evaluation shader with another primitive type; patch sizes outside 1..32.
  EXPECT_FALSE(draw(triangle, 3, Primitive::Triangles));
  EXPECT_FALSE(draw(triangle, 0));
  EXPECT_FALSE(draw(triangle, 33));
  // Incomplete patches are ignored: 3 vertices, patches of 2 -> one patch.
  LevelsControl control(3, 1.0f, 1.0f);
  program.tessControl = &control;
  ASSERT_TRUE(draw(triangle, 2));
  EXPECT_EQ(device.statistics().primitivesAssembled, 1u);
}

}  // namespace
}  // namespace glint
