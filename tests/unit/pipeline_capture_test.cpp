// DrawCall::capture and DrawCall::rasterizerDiscard (the core's transform feedback hook): every
// primitive after vertex processing, strips split into independent primitives, in primitive
// order for any thread count, the geometry shader's output when there is one, primitives outside
// the clip volume included; discard stops them before rasterization.
#include <gtest/gtest.h>

#include <span>
#include <vector>

#include "glint/glint.h"

namespace glint {
namespace {

using simd::Float;

// Records each captured vertex as (x, y, varying 0) and the vertex count of each primitive.
class Recorder final : public PrimitiveCapture {
 public:
  void capture(std::span<const CapturedVertex> vertices) override {
    sizes.push_back(int(vertices.size()));
    for (const CapturedVertex& v : vertices) values.insert(values.end(), {v.position[0], v.position[1], v.varyings[0]});
  }
  std::vector<int> sizes;
  std::vector<float> values;
};

// Emits each input point as a line from the point to the point + (0.5, 0) (one strip of 2).
class PointToLineShader final : public GeometryShader {
 public:
  void run(std::span<const GeometryVertex> in, uint32_t, GeometryEmitter& out) const override {
    GeometryVertex v = in[0];
    out.emitVertex(v);
    v.position.x += 0.5f;
    v.varyings[0] += 100.0f;
    out.emitVertex(v);
    out.endPrimitive();
  }
  Primitive outputType() const override { return Primitive::LineStrip; }
  int maxVertices() const override { return 2; }
};

int countLit(const Framebuffer& fb) {
  const Image& img = *fb.color(0);
  int n = 0;
  for (int y = 0; y < img.height(); ++y)
    for (int x = 0; x < img.width(); ++x)
      if (img.row<uint8_t>(y)[4 * x] > 128) ++n;
  return n;
}

struct CaptureFixture : ::testing::Test {
  static constexpr int kSize = 32;
  std::unique_ptr<Framebuffer> fb = Framebuffer::create(kSize, kSize);
  // Position from attribute 0 (x, y); varying 0 = the vertex id.
  std::unique_ptr<VertexShader> vs = makeVertexShader([](const VertexInput& in, VertexOutput& out) {
    out.position = Vec4v(in.attributes[0].x, in.attributes[0].y, Float(0.0f), Float(1.0f));
    out.varyings[0] = simd::toFloat(in.vertexId);
  });
  std::unique_ptr<FragmentShader> fs = makeFragmentShader([](const FragmentInput&, FragmentOutput& out) {
    out.color[0] = Vec4v(Float(1.0f), Float(1.0f), Float(1.0f), Float(1.0f));
  });
  std::vector<float> positions;
  VertexAttribute attribute;
  RenderState state;
  Program program;

  CaptureFixture() {
    state.viewport = Viewport{0, 0, float(kSize), float(kSize), 0, 1};
    program.vertex = vs.get();
    program.fragment = fs.get();
    program.varyingCount = 1;
    program.interpolation[0] = Interpolation::Flat;
  }

  bool draw(Device& device, Primitive primitive, uint32_t count, PrimitiveCapture* capture, bool discard = false) {
    ClearRequest clear;
    clear.color = true;
    device.clear(*fb, clear);
    attribute.data = positions.data();
    attribute.sizeBytes = positions.size() * sizeof(float);
    attribute.components = 2;
    DrawCall call;
    call.primitive = primitive;
    call.attributes = std::span<const VertexAttribute>(&attribute, 1);
    call.count = count;
    call.program = &program;
    call.state = &state;
    call.target = fb.get();
    call.capture = capture;
    call.rasterizerDiscard = discard;
    const bool ok = device.draw(call);
    device.flush();
    return ok;
  }
};

TEST_F(CaptureFixture, TriangleStripBecomesIndependentTrianglesKeepingTheirWinding) {
  positions = {-0.5f, -0.5f, 0.5f, -0.5f, -0.5f, 0.5f, 0.5f, 0.5f, 0.9f, 0.9f};
  Device device(1);
  Recorder r;
  ASSERT_TRUE(draw(device, Primitive::TriangleStrip, 5, &r));
  EXPECT_EQ(r.sizes, (std::vector<int>{3, 3, 3}));
  // Vertex ids per triangle: (0 1 2), (2 1 3) for the odd one, (2 3 4).
  std::vector<float> ids;
  for (size_t i = 2; i < r.values.size(); i += 3) ids.push_back(r.values[i]);
  EXPECT_EQ(ids, (std::vector<float>{0, 1, 2, 2, 1, 3, 2, 3, 4}));
  EXPECT_GT(countLit(*fb), 0);
}

TEST_F(CaptureFixture, LineLoopClosesWithTheLastToFirstLine) {
  positions = {-0.5f, -0.5f, 0.5f, -0.5f, 0.0f, 0.5f};
  Device device(1);
  Recorder r;
  ASSERT_TRUE(draw(device, Primitive::LineLoop, 3, &r));
  EXPECT_EQ(r.sizes, (std::vector<int>{2, 2, 2}));
  std::vector<float> ids;
  for (size_t i = 2; i < r.values.size(); i += 3) ids.push_back(r.values[i]);
  EXPECT_EQ(ids, (std::vector<float>{0, 1, 1, 2, 2, 0}));
}

TEST_F(CaptureFixture, PrimitivesOutsideTheClipVolumeAreCapturedUnclipped) {
  // One triangle wholly outside, one crossing the right edge.
  positions = {3.0f, 3.0f, 4.0f, 3.0f, 3.0f, 4.0f, 0.0f, 0.0f, 2.0f, 0.0f, 0.0f, 0.5f};
  Device device(1);
  Recorder r;
  ASSERT_TRUE(draw(device, Primitive::Triangles, 6, &r));
  ASSERT_EQ(r.sizes.size(), 2u);
  EXPECT_FLOAT_EQ(r.values[0], 3.0f);
  EXPECT_FLOAT_EQ(r.values[3 * 4 + 0], 2.0f);  // the crossing triangle's second vertex, before clipping
}

TEST_F(CaptureFixture, DiscardCapturesButDrawsNothing) {
  positions = {-0.5f, -0.5f, 0.5f, -0.5f, -0.5f, 0.5f};
  Device device(1);
  Recorder r;
  ASSERT_TRUE(draw(device, Primitive::Triangles, 3, &r, true));
  EXPECT_EQ(r.sizes.size(), 1u);
  EXPECT_EQ(countLit(*fb), 0);
  // Discard without a capture: still nothing drawn.
  ASSERT_TRUE(draw(device, Primitive::Triangles, 3, nullptr, true));
  EXPECT_EQ(countLit(*fb), 0);
  ASSERT_TRUE(draw(device, Primitive::Triangles, 3, nullptr, false));
  EXPECT_GT(countLit(*fb), 0);
}

TEST_F(CaptureFixture, GeometryShaderOutputIsWhatIsCaptured) {
  positions = {-0.5f, 0.0f, 0.0f, 0.25f};
  PointToLineShader gs;
  program.geometry = &gs;
  Device device(1);
  Recorder r;
  ASSERT_TRUE(draw(device, Primitive::Points, 2, &r));
  EXPECT_EQ(r.sizes, (std::vector<int>{2, 2}));
  EXPECT_EQ(r.values, (std::vector<float>{-0.5f, 0.0f, 0.0f, 0.0f, 0.0f, 100.0f, 0.0f, 0.25f, 1.0f, 0.5f, 0.25f, 101.0f}));
}

TEST_F(CaptureFixture, LargeDrawsCaptureInPrimitiveOrderOnAnyThreadCount) {
  // Enough triangles that an uncaptured draw would be split across the workers.
  const uint32_t triangles = 8000;
  for (uint32_t i = 0; i < triangles; ++i) {
    const float x = -1.0f + 2.0f * float(i % 100) / 100.0f, y = -1.0f + 2.0f * float(i / 100) / 80.0f;
    positions.insert(positions.end(), {x, y, x + 0.02f, y, x, y + 0.02f});
  }
  Device one(1), four(4);
  Recorder a, b;
  ASSERT_TRUE(draw(one, Primitive::Triangles, 3 * triangles, &a));
  const int litOne = countLit(*fb);
  ASSERT_TRUE(draw(four, Primitive::Triangles, 3 * triangles, &b));
  EXPECT_EQ(countLit(*fb), litOne);
  ASSERT_EQ(a.sizes.size(), size_t(triangles));
  EXPECT_EQ(a.values, b.values);
  for (uint32_t i = 0; i < 3 * triangles; ++i) ASSERT_EQ(b.values[3 * i + 2], float(i));
}

TEST_F(CaptureFixture, ScissorOutsideTheFramebufferStillCaptures) {
  positions = {-0.5f, -0.5f, 0.5f, -0.5f, -0.5f, 0.5f};
  state.scissor = ScissorState{true, 100, 100, 4, 4};
  Device device(1);
  Recorder r;
  ASSERT_TRUE(draw(device, Primitive::Triangles, 3, &r));
  EXPECT_EQ(r.sizes.size(), 1u);
  EXPECT_EQ(countLit(*fb), 0);
}

}  // namespace
}  // namespace glint
