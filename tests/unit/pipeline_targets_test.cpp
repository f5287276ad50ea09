// Render targets: several colour attachments written by one program (MRT), one output broadcast
// to every attachment, mixed RGBA8 / RGBA32F attachments, rendering into an Image that is then
// read back and drawn over again (render to texture), float precision of RGBA32F targets, and
// per-target blend state and write masks (RenderState::blendPerTarget).
#include <gtest/gtest.h>

#include "support/render.h"

namespace glint {
namespace {

using test::Harness;
using test::Vertex;

struct MrtProgram {
  std::unique_ptr<VertexShader> vs = makeVertexShader([](const VertexInput& in, VertexOutput& out) {
    out.position = in.attributes[0];
  });
  std::unique_ptr<FragmentShader> fs = makeFragmentShader([](const FragmentInput& in, FragmentOutput& out) {
    using simd::Float;
    out.color[0] = Vec4v(Float(1.0f), Float(0.0f), Float(0.0f), Float(1.0f));
    out.color[1] = Vec4v(Float(0.0f), Float(1.0f), Float(0.0f), Float(1.0f));
    out.color[2] = Vec4v(in.fragCoord.x, in.fragCoord.y, Float(-1.0f), Float(2.0f));
  });
  Program program;
  explicit MrtProgram(int outputs) {
    program.vertex = vs.get();
    program.fragment = fs.get();
    program.colorOutputCount = outputs;
  }
};

TEST(Targets, MultipleRenderTargetsGetTheirOwnOutputs) {
  Device device(1);
  Framebuffer fb;
  Image a(Format::RGBA8, 16, 8), b(Format::RGBA8, 16, 8), c(Format::RGBA32F, 16, 8);
  fb.setColor(0, &a);
  fb.setColor(1, &b);
  fb.setColor(2, &c);
  ASSERT_TRUE(fb.isComplete());
  MrtProgram mrt(3);
  RenderState state;
  state.viewport = Viewport{0, 0, 16, 8, 0, 1};
  auto quad = test::fullscreenQuad(Vec4(1.0f));
  auto attributes = test::vertexAttributes(quad);
  DrawCall call;
  call.attributes = attributes;
  call.count = 6;
  call.program = &mrt.program;
  call.state = &state;
  call.target = &fb;
  ASSERT_TRUE(device.draw(call));
  device.flush();
  EXPECT_EQ(a.row<uint32_t>(3)[5], test::rgba8(255, 0, 0));
  EXPECT_EQ(b.row<uint32_t>(3)[5], test::rgba8(0, 255, 0));
  const float* p = c.row<float>(3) + 4 * 5;
  EXPECT_EQ(p[0], 5.5f);
  EXPECT_EQ(p[1], 3.5f);
  EXPECT_EQ(p[2], -1.0f);  // float targets are not clamped
  EXPECT_EQ(p[3], 2.0f);
}

TEST(Targets, OneOutputFeedsEveryAttachment) {
  Device device(1);
  Framebuffer fb;
  Image a(Format::RGBA8, 8, 8), b(Format::RGBA32F, 8, 8);
  fb.setColor(0, &a);
  fb.setColor(1, &b);
  MrtProgram one(1);
  RenderState state;
  state.viewport = Viewport{0, 0, 8, 8, 0, 1};
  auto quad = test::fullscreenQuad(Vec4(1.0f));
  auto attributes = test::vertexAttributes(quad);
  DrawCall call;
  call.attributes = attributes;
  call.count = 6;
  call.program = &one.program;
  call.state = &state;
  call.target = &fb;
  ASSERT_TRUE(device.draw(call));
  device.flush();
  EXPECT_EQ(a.row<uint32_t>(1)[1], test::rgba8(255, 0, 0));
  EXPECT_EQ(b.row<float>(1)[4], 1.0f);
  EXPECT_EQ(b.row<float>(1)[5], 0.0f);
}

TEST(Targets, IncompleteFramebufferIsRejected) {
  Device device(1);
  Framebuffer fb;
  Image wrong(Format::RGB8, 8, 8);
  fb.setColor(0, &wrong);
  test::ConstantProgram program;
  RenderState state;
  auto quad = test::fullscreenQuad(Vec4(1.0f));
  auto attributes = test::vertexAttributes(quad);
  DrawCall call;
  call.attributes = attributes;
  call.count = 6;
  call.program = &program.program;
  call.state = &state;
  call.target = &fb;
  EXPECT_FALSE(device.draw(call));
  call.target = nullptr;
  EXPECT_FALSE(device.draw(call));
  Framebuffer empty;
  call.target = &empty;
  EXPECT_FALSE(device.draw(call));
}

// An Image rendered into (as a texture level would be), read back after the flush, then attached
// to a second framebuffer and drawn over with blending: the first pass's pixels are the input.
TEST(Targets, RenderToAnImageThenReuseIt) {
  Device device(2);
  Image image(Format::RGBA8, 32, 32);
  Framebuffer first;
  first.setColor(0, &image);
  test::ColorProgram program;
  RenderState state;
  state.viewport = Viewport{0, 0, 32, 32, 0, 1};
  auto left = test::windowRect(Harness(32, 32), 0, 0, 16, 32, Vec4(0.0f, 0.0f, 1.0f, 1.0f));
  auto attributes = test::vertexAttributes(left);
  DrawCall call;
  call.attributes = attributes;
  call.count = uint32_t(left.size());
  call.program = &program.program;
  call.state = &state;
  call.target = &first;
  ASSERT_TRUE(device.draw(call));
  EXPECT_TRUE(device.hasPendingWork());
  device.flush();
  EXPECT_FALSE(device.hasPendingWork());
  EXPECT_EQ(image.row<uint32_t>(10)[3], test::rgba8(0, 0, 255));
  EXPECT_EQ(image.row<uint32_t>(10)[20], 0u);

  Framebuffer second;
  second.setColor(0, &image);
  RenderState add = state;
  add.blend.enabled = true;
  add.blend.dstRgb = add.blend.dstAlpha = BlendFactor::One;
  auto full = test::fullscreenQuad(Vec4(1.0f, 0.0f, 0.0f, 0.0f));
  auto fullAttributes = test::vertexAttributes(full);
  call.attributes = fullAttributes;
  call.count = 6;
  call.state = &add;
  call.target = &second;
  ASSERT_TRUE(device.draw(call));
  device.flush();
  EXPECT_EQ(image.row<uint32_t>(10)[3], test::rgba8(255, 0, 255));
  EXPECT_EQ(image.row<uint32_t>(10)[20], test::rgba8(255, 0, 0, 0));
}

// Switching targets between draws flushes the first target's work in order.
TEST(Targets, DrawsToDifferentTargetsInterleave) {
  Device device(1);
  auto fa = Framebuffer::create(8, 8), fb = Framebuffer::create(8, 8);
  test::ConstantProgram red(Vec4(1, 0, 0, 1)), green(Vec4(0, 1, 0, 1));
  RenderState state;
  state.viewport = Viewport{0, 0, 8, 8, 0, 1};
  auto quad = test::fullscreenQuad(Vec4(1.0f));
  auto attributes = test::vertexAttributes(quad);
  DrawCall call;
  call.attributes = attributes;
  call.count = 6;
  call.state = &state;
  call.program = &red.program;
  call.target = fa.get();
  ASSERT_TRUE(device.draw(call));
  call.program = &green.program;
  call.target = fb.get();
  ASSERT_TRUE(device.draw(call));
  device.flush();
  EXPECT_EQ(fa->color(0)->row<uint32_t>(0)[0], test::rgba8(255, 0, 0));
  EXPECT_EQ(fb->color(0)->row<uint32_t>(0)[0], test::rgba8(0, 255, 0));
}

TEST(Targets, Rgba32fKeepsFloatPrecision) {
  Harness h(8, 8, Format::RGBA32F);
  h.clear(Vec4(0.0f));
  test::ColorProgram program(Interpolation::Flat);
  auto quad = test::fullscreenQuad(Vec4(1e-8f, 12345.678f, -0.001f, 1.0f / 3.0f));
  ASSERT_TRUE(h.draw(Primitive::Triangles, quad, program.program));
  h.flush();
  const Vec4 v = h.pixelF(4, 4);
  EXPECT_EQ(v.x, 1e-8f);
  EXPECT_EQ(v.y, 12345.678f);
  EXPECT_EQ(v.z, -0.001f);
  EXPECT_EQ(v.w, 1.0f / 3.0f);
}


// RenderState::blendPerTarget: target 0 keeps `blend`, targets 1.. their own enable, factors,
// equation and write mask (GL 3.0 glColorMaski / glEnablei, GL 4.0 glBlendFunci); without it
// `blend` applies to every target.
TEST(Targets, PerTargetBlendAndWriteMask) {
  for (bool perTarget : {false, true}) {
    Device device(1);
    Framebuffer fb;
    Image a(Format::RGBA8, 8, 8), b(Format::RGBA8, 8, 8), c(Format::RGBA32F, 8, 8);
    for (int y = 0; y < 8; ++y)
      for (int x = 0; x < 8; ++x) {
        a.row<uint32_t>(y)[x] = test::rgba8(0, 0, 128, 255);
        b.row<uint32_t>(y)[x] = test::rgba8(128, 64, 128, 255);
      }
    for (int y = 0; y < 8; ++y)
      for (int x = 0; x < 8; ++x)
        for (int k = 0; k < 4; ++k) c.row<float>(y)[4 * x + k] = k == 2 ? 0.5f : 1.0f;
    fb.setColor(0, &a);
    fb.setColor(1, &b);
    fb.setColor(2, &c);
    test::ConstantProgram red(Vec4(1, 0, 0, 1));
    RenderState state;
    state.viewport = Viewport{0, 0, 8, 8, 0, 1};
    state.blend.colorWriteMask = 0x1 | 0x8;  // target 0: red and alpha only
    state.blendPerTarget = perTarget;
    state.targetBlend[0].enabled = true;  // target 1: destination minus source
    state.targetBlend[0].dstRgb = state.targetBlend[0].dstAlpha = BlendFactor::One;
    state.targetBlend[0].equationRgb = state.targetBlend[0].equationAlpha = BlendEquation::ReverseSubtract;
    state.targetBlend[1].colorWriteMask = 0x2;  // target 2: green only
    auto quad = test::fullscreenQuad(Vec4(1.0f));
    auto attributes = test::vertexAttributes(quad);
    DrawCall call;
    call.attributes = attributes;
    call.count = 6;
    call.program = &red.program;
    call.state = &state;
    call.target = &fb;
    ASSERT_TRUE(device.draw(call));
    device.flush();
    EXPECT_EQ(a.row<uint32_t>(4)[4], test::rgba8(255, 0, 128, 255));
    const float* p = c.row<float>(4) + 4 * 4;
    if (perTarget) {
      EXPECT_EQ(b.row<uint32_t>(4)[4], test::rgba8(0, 64, 128, 0));  // (0.5,0.25,0.5,1) - (1,0,0,1), clamped
      EXPECT_EQ(p[0], 1.0f);
      EXPECT_EQ(p[1], 0.0f);  // the written green
      EXPECT_EQ(p[2], 0.5f);
    } else {
      EXPECT_EQ(b.row<uint32_t>(4)[4], test::rgba8(255, 64, 128, 255));  // target 0's mask, no blending
      EXPECT_EQ(p[0], 1.0f);
      EXPECT_EQ(p[1], 1.0f);  // green masked off
      EXPECT_EQ(p[2], 0.5f);
    }
  }
}

}  // namespace
}  // namespace glint
