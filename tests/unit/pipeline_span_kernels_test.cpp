// The rasterizer's span path and its state-specialised fragment kernels (raster.cpp
// rasterizeTriangleFast, fragment_ops.cpp resolveFragmentOps) against the block-at-a-time path
// with the generic per-fragment operations, which a device takes when an observer is attached:
// the same random scene drawn both ways must give the same bits in every colour and depth value.
// Covers the specialised SRC_ALPHA / ONE_MINUS_SRC_ALPHA, ONE / ONE and opaque colour writes and
// the Depth24 LESS / LEQUAL tests, on colours outside [0, 1] and at its ends.
#include <gtest/gtest.h>

#include <random>

#include "pipeline/observer.h"
#include "support/render.h"

namespace glint {
namespace {

using test::Harness;
using test::Vertex;

class NullObserver final : public pipeline::Observer {};

// Random triangles over the whole window (and past its edges), colours from [-0.25, 1.25] with a
// fifth of the channels exactly 0 or 1, so clamping and the extremes of the blend are reached.
std::vector<Vertex> randomTriangles(const Harness& h, uint32_t seed, int count) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> position(-8.0f, float(h.width) + 8.0f), depth(-1.0f, 1.0f);
  std::uniform_real_distribution<float> channel(-0.25f, 1.25f);
  std::uniform_int_distribution<int> pick(0, 9);
  auto value = [&] {
    const int p = pick(rng);
    return p == 0 ? 0.0f : p == 1 ? 1.0f : channel(rng);
  };
  std::vector<Vertex> v;
  for (int i = 0; i < 3 * count; ++i)
    v.push_back(h.at(position(rng), position(rng) * float(h.height) / float(h.width),
                     Vec4(value(), value(), value(), value()), depth(rng)));
  return v;
}

struct Outcome {
  std::vector<uint32_t> color, depth;
};

// Draws an opaque random background then `layers` of blended random triangles with `blend` and
// `depthFunc` (depth writes on), with or without an observer attached.
Outcome draw(bool observed, BlendFactor src, BlendFactor dst, bool depthTest, CompareFunc depthFunc) {
  Harness h(200, 136);
  NullObserver observer;
  if (observed) h.device->setObserver(&observer);
  test::ColorProgram program;
  h.clear(Vec4(0.1f, 0.2f, 0.3f, 0.4f));
  h.draw(Primitive::Triangles, randomTriangles(h, 7, 40), program.program);
  h.state.blend.enabled = true;
  h.state.blend.srcRgb = h.state.blend.srcAlpha = src;
  h.state.blend.dstRgb = h.state.blend.dstAlpha = dst;
  h.state.depthStencil.depthTest = depthTest;
  h.state.depthStencil.depthFunc = depthFunc;
  h.state.depthStencil.depthWrite = true;
  for (uint32_t layer = 0; layer < 6; ++layer) h.draw(Primitive::Triangles, randomTriangles(h, 100 + layer, 30), program.program);
  h.flush();
  if (observed) h.device->setObserver(nullptr);
  Outcome o;
  for (int y = 0; y < h.height; ++y)
    for (int x = 0; x < h.width; ++x) {
      o.color.push_back(h.pixel(x, y));
      o.depth.push_back(h.depth24(x, y));
    }
  return o;
}

void expectSameBits(BlendFactor src, BlendFactor dst, bool depthTest, CompareFunc depthFunc) {
  const Outcome fast = draw(false, src, dst, depthTest, depthFunc);
  const Outcome generic = draw(true, src, dst, depthTest, depthFunc);
  ASSERT_EQ(fast.color.size(), generic.color.size());
  int colorDiffs = 0, depthDiffs = 0;
  for (size_t i = 0; i < fast.color.size(); ++i) {
    colorDiffs += fast.color[i] != generic.color[i];
    depthDiffs += fast.depth[i] != generic.depth[i];
  }
  EXPECT_EQ(colorDiffs, 0);
  EXPECT_EQ(depthDiffs, 0);
  // The scene really blends: many pixels are neither the background nor an opaque write.
  int background = 0;
  for (uint32_t c : fast.color) background += c == fast.color[0] && c == test::rgba8(26, 51, 77, 102);
  EXPECT_LT(background, int(fast.color.size()) / 2);
}

TEST(SpanKernels, SourceAlphaBlendMatchesTheGenericPath) {
  expectSameBits(BlendFactor::SrcAlpha, BlendFactor::OneMinusSrcAlpha, false, CompareFunc::Less);
}

TEST(SpanKernels, AdditiveBlendMatchesTheGenericPath) {
  expectSameBits(BlendFactor::One, BlendFactor::One, false, CompareFunc::Less);
}

TEST(SpanKernels, OpaqueWriteMatchesTheGenericPath) {
  expectSameBits(BlendFactor::One, BlendFactor::Zero, false, CompareFunc::Less);
}

TEST(SpanKernels, DepthLessAndLessEqualMatchTheGenericPath) {
  expectSameBits(BlendFactor::SrcAlpha, BlendFactor::OneMinusSrcAlpha, true, CompareFunc::Less);
  expectSameBits(BlendFactor::SrcAlpha, BlendFactor::OneMinusSrcAlpha, true, CompareFunc::LessEqual);
  expectSameBits(BlendFactor::One, BlendFactor::Zero, true, CompareFunc::Less);
}

}  // namespace
}  // namespace glint
