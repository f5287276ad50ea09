// Per-fragment colour operations (GL 1.5 sections 4.1.2-4.1.10, 4.2.2-4.2.3): blending with every
// factor and equation (separate RGB and alpha), RGBA8 rounding and clamping, unclamped RGBA32F,
// the sixteen logic ops, colour write masks, the alpha test, the scissor test, and clears with
// write masks and scissor. Expected values are computed here in double from the spec's tables.
#include <gtest/gtest.h>

#include <cmath>

#include "support/render.h"

namespace glint {
namespace {

using test::Harness;
using test::Vertex;

constexpr BlendFactor kFactors[] = {
    BlendFactor::Zero,           BlendFactor::One,
    BlendFactor::SrcColor,       BlendFactor::OneMinusSrcColor,
    BlendFactor::DstColor,       BlendFactor::OneMinusDstColor,
    BlendFactor::SrcAlpha,       BlendFactor::OneMinusSrcAlpha,
    BlendFactor::DstAlpha,       BlendFactor::OneMinusDstAlpha,
    BlendFactor::ConstantColor,  BlendFactor::OneMinusConstantColor,
    BlendFactor::ConstantAlpha,  BlendFactor::OneMinusConstantAlpha,
    BlendFactor::SrcAlphaSaturate,
};
constexpr BlendEquation kEquations[] = {BlendEquation::Add, BlendEquation::Subtract, BlendEquation::ReverseSubtract,
                                        BlendEquation::Min, BlendEquation::Max};

// Tables 4.1 and 4.2.
double factor(BlendFactor f, int c, const double s[4], const double d[4], const double k[4]) {
  switch (f) {
    case BlendFactor::Zero: return 0;
    case BlendFactor::One: return 1;
    case BlendFactor::SrcColor: return s[c];
    case BlendFactor::OneMinusSrcColor: return 1 - s[c];
    case BlendFactor::DstColor: return d[c];
    case BlendFactor::OneMinusDstColor: return 1 - d[c];
    case BlendFactor::SrcAlpha: return s[3];
    case BlendFactor::OneMinusSrcAlpha: return 1 - s[3];
    case BlendFactor::DstAlpha: return d[3];
    case BlendFactor::OneMinusDstAlpha: return 1 - d[3];
    case BlendFactor::ConstantColor: return k[c];
    case BlendFactor::OneMinusConstantColor: return 1 - k[c];
    case BlendFactor::ConstantAlpha: return k[3];
    case BlendFactor::OneMinusConstantAlpha: return 1 - k[3];
    case BlendFactor::SrcAlphaSaturate: return c == 3 ? 1.0 : std::min(s[3], 1 - d[3]);
  }
  return 0;
}

double equation(BlendEquation e, double s, double sf, double d, double df) {
  switch (e) {
    case BlendEquation::Add: return s * sf + d * df;
    case BlendEquation::Subtract: return s * sf - d * df;
    case BlendEquation::ReverseSubtract: return d * df - s * sf;
    case BlendEquation::Min: return std::min(s, d);
    case BlendEquation::Max: return std::max(s, d);
  }
  return 0;
}

// Draws a quad of colour src over a target cleared to dst and returns pixel (0, 0).
struct BlendRig {
  Harness h{4, 2};
  test::ConstantProgram program;
  std::vector<Vertex> quad = test::fullscreenQuad(Vec4(1.0f));
  explicit BlendRig(Format format = Format::RGBA8) : h(4, 2, format) {}
  void run(const Vec4& dst, const Vec4& src) {
    h.clear(dst);
    program.color = src;
    ASSERT_TRUE(h.draw(Primitive::Triangles, quad, program.program));
    h.flush();
  }
};

TEST(Blend, EveryFactorPairAndEquationOnRgba8) {
  // Colours that are exact in unorm8 (multiples of 1/255 whose bytes we know).
  const double d[4] = {102 / 255.0, 153 / 255.0, 51 / 255.0, 204 / 255.0};  // 0.4 0.6 0.2 0.8
  const double s[4] = {204 / 255.0, 51 / 255.0, 153 / 255.0, 102 / 255.0};  // 0.8 0.2 0.6 0.4
  const double k[4] = {0.2, 0.4, 0.6, 0.5};
  BlendRig rig;
  rig.h.state.blend.enabled = true;
  rig.h.state.blend.constant = Vec4(0.2f, 0.4f, 0.6f, 0.5f);
  int checked = 0;
  for (BlendEquation eqRgb : kEquations)
    for (BlendFactor sf : kFactors)
      for (BlendFactor df : kFactors) {
        BlendState& bs = rig.h.state.blend;
        bs.srcRgb = sf;
        bs.dstRgb = df;
        // Separate alpha: other factors and the next equation, so mixing them up shows.
        bs.srcAlpha = df;
        bs.dstAlpha = sf;
        bs.equationRgb = eqRgb;
        bs.equationAlpha = kEquations[(int(eqRgb) + 1) % 5];
        rig.run(Vec4(float(d[0]), float(d[1]), float(d[2]), float(d[3])),
                Vec4(float(s[0]), float(s[1]), float(s[2]), float(s[3])));
        for (int c = 0; c < 4; ++c) {
          const double value = c < 3 ? equation(eqRgb, s[c], factor(sf, c, s, d, k), d[c], factor(df, c, s, d, k))
                                     : equation(bs.equationAlpha, s[3], factor(df, 3, s, d, k), d[3],
                                                factor(sf, 3, s, d, k));
          const double scaled = std::clamp(value, 0.0, 1.0) * 255.0;
          const int got = rig.h.channel(0, 0, c);
          // Exactly the rounded value, unless the exact result is within float error of a tie.
          const double frac = scaled - std::floor(scaled);
          if (std::fabs(frac - 0.5) < 1e-3)
            EXPECT_TRUE(got == int(std::floor(scaled)) || got == int(std::ceil(scaled)));
          else
            EXPECT_EQ(got, int(std::lround(scaled)))
                << "eq " << int(eqRgb) << " src " << int(sf) << " dst " << int(df) << " channel " << c;
          ++checked;
        }
      }
  EXPECT_EQ(checked, 5 * 15 * 15 * 4);
}

TEST(Blend, DisabledBlendingWritesTheSourceAndFactorsAreIgnored) {
  BlendRig rig;
  rig.h.state.blend.srcRgb = BlendFactor::Zero;  // ignored: blending is off
  rig.run(Vec4(0.4f), Vec4(0.8f, 0.2f, 0.6f, 0.4f));
  EXPECT_EQ(rig.h.pixel(1, 1), test::rgba8(204, 51, 153, 102));
}

// Draws a full-screen quad whose colour is `colourAt(floor(x))` into a cleared 256 x 1 target.
template <typename ColourAt>
void drawColumns(Harness& h, ColourAt colourAt) {
  h.clear();
  auto vs = makeVertexShader([](const VertexInput& in, VertexOutput& out) { out.position = in.attributes[0]; });
  auto fs = makeFragmentShader([colourAt](const FragmentInput& in, FragmentOutput& out) {
    out.color[0] = colourAt(simd::floor(in.fragCoord.x));
  });
  Program p;
  p.vertex = vs.get();
  p.fragment = fs.get();
  auto quad = test::fullscreenQuad(Vec4(1.0f));
  ASSERT_TRUE(h.draw(Primitive::Triangles, quad, p));
  h.flush();
}

TEST(Blend, Rgba8RoundsToNearestAndClamps) {
  Harness h(256, 1);
  drawColumns(h, [](simd::Float k) {
    return Vec4v((k + 0.49f) / 255.0f, (k + 0.51f) / 255.0f, k / 255.0f - 1.0f, k / 255.0f + 1.0f);
  });
  for (int x = 0; x < 256; ++x) {
    EXPECT_EQ(h.channel(x, 0, 0), x);
    EXPECT_EQ(h.channel(x, 0, 1), std::min(x + 1, 255));
    EXPECT_EQ(h.channel(x, 0, 2), 0);
    EXPECT_EQ(h.channel(x, 0, 3), 255);
  }
}

TEST(Blend, Rgba32fIsUnclamped) {
  BlendRig rig(Format::RGBA32F);
  BlendState& bs = rig.h.state.blend;
  bs.enabled = true;
  bs.srcRgb = bs.dstRgb = BlendFactor::One;
  bs.srcAlpha = BlendFactor::SrcAlpha;
  bs.dstAlpha = BlendFactor::Zero;
  rig.run(Vec4(1.5f, 0.25f, -2.0f, 3.0f), Vec4(2.0f, -1.0f, 0.5f, 4.0f));
  const Vec4 got = rig.h.pixelF(2, 1);
  EXPECT_EQ(got.x, 3.5f);
  EXPECT_EQ(got.y, -0.75f);
  EXPECT_EQ(got.z, -1.5f);
  EXPECT_EQ(got.w, 16.0f);
  bs.equationRgb = BlendEquation::ReverseSubtract;
  bs.srcRgb = BlendFactor::DstColor;
  bs.dstRgb = BlendFactor::SrcColor;
  rig.run(Vec4(3.0f, 2.0f, 1.0f, 1.0f), Vec4(2.0f, 4.0f, -1.0f, 1.0f));
  // d * s - s * d = 0 for every channel.
  const Vec4 zero = rig.h.pixelF(0, 0);
  EXPECT_EQ(zero.x, 0.0f);
  EXPECT_EQ(zero.y, 0.0f);
  EXPECT_EQ(zero.z, 0.0f);
  // Without blending values outside [0, 1] are stored as is.
  bs.enabled = false;
  rig.run(Vec4(0.0f), Vec4(-7.0f, 1e6f, 0.125f, 2.0f));
  const Vec4 raw = rig.h.pixelF(3, 1);
  EXPECT_EQ(raw.x, -7.0f);
  EXPECT_EQ(raw.y, 1e6f);
}

TEST(LogicOp, AllSixteenOperations) {
  const uint32_t s = test::rgba8(0xcc, 0xaa, 0xf0, 0x0f), d = test::rgba8(0xaa, 0xcc, 0x0f, 0x3c);
  // Table 4.5.
  const uint32_t expected[16] = {0,      s & d,   s & ~d,   s,  ~s & d, d,  s ^ d,  s | d,
                                 ~(s | d), ~(s ^ d), ~d,  s | ~d, ~s, ~s | d, ~(s & d), 0xffffffffu};
  BlendRig rig;
  rig.h.state.blend.logicOpEnabled = true;
  rig.h.state.blend.enabled = true;  // logic op replaces blending (section 4.1.10)
  rig.h.state.blend.srcRgb = BlendFactor::Zero;
  for (int op = 0; op < 16; ++op) {
    rig.h.state.blend.logicOp = LogicOp(op);
    auto unorm = [](uint32_t v, int c) { return float((v >> (8 * c)) & 0xff) / 255.0f; };
    rig.run(Vec4(unorm(d, 0), unorm(d, 1), unorm(d, 2), unorm(d, 3)), Vec4(unorm(s, 0), unorm(s, 1), unorm(s, 2), unorm(s, 3)));
    EXPECT_EQ(rig.h.pixel(0, 0), expected[op]) << "logic op " << op;
  }
}

TEST(ColorMask, EveryCombinationOfChannels) {
  BlendRig rig;
  for (uint8_t mask = 0; mask < 16; ++mask) {
    rig.h.state.blend.colorWriteMask = mask;
    rig.run(Vec4(0.0f), Vec4(1.0f));
    for (int c = 0; c < 4; ++c) EXPECT_EQ(rig.h.channel(0, 0, c), (mask >> c) & 1 ? 255 : 0) << int(mask);
  }
  // RGBA32F honours the mask too, and so does blending.
  BlendRig f(Format::RGBA32F);
  f.h.state.blend.colorWriteMask = 0b1010;
  f.run(Vec4(0.5f), Vec4(2.0f));
  const Vec4 v = f.h.pixelF(0, 0);
  EXPECT_EQ(v.x, 0.5f);
  EXPECT_EQ(v.y, 2.0f);
  EXPECT_EQ(v.z, 0.5f);
  EXPECT_EQ(v.w, 2.0f);
}

TEST(AlphaTest, AllEightFunctions) {
  struct Case {
    CompareFunc func;
    bool less, equal, greater;  // pass when the fragment's alpha is less / equal / greater than ref
  };
  const Case cases[] = {
      {CompareFunc::Never, false, false, false},     {CompareFunc::Less, true, false, false},
      {CompareFunc::Equal, false, true, false},      {CompareFunc::LessEqual, true, true, false},
      {CompareFunc::Greater, false, false, true},    {CompareFunc::NotEqual, true, false, true},
      {CompareFunc::GreaterEqual, false, true, true}, {CompareFunc::Always, true, true, true},
  };
  BlendRig rig;
  rig.h.state.alphaTest.enabled = true;
  rig.h.state.alphaTest.reference = 0.5f;
  for (const Case& c : cases)
    for (float alpha : {0.25f, 0.5f, 0.75f}) {
      rig.h.state.alphaTest.func = c.func;
      rig.run(Vec4(0.0f), Vec4(1.0f, 1.0f, 1.0f, alpha));
      const bool pass = alpha < 0.5f ? c.less : alpha == 0.5f ? c.equal : c.greater;
      EXPECT_EQ(rig.h.pixel(0, 0) != 0, pass) << int(c.func) << " alpha " << alpha;
    }
  // The reference is clamped to [0, 1]: alpha 1 passes GreaterEqual against 7.
  rig.h.state.alphaTest.func = CompareFunc::GreaterEqual;
  rig.h.state.alphaTest.reference = 7.0f;
  rig.run(Vec4(0.0f), Vec4(1.0f));
  EXPECT_NE(rig.h.pixel(0, 0), 0u);
}

TEST(Scissor, OnlyTheRectangleIsWritten) {
  Harness h(16, 16);
  h.clear();
  test::ConstantProgram program;
  h.state.scissor = ScissorState{true, 3, 2, 4, 5};
  auto quad = test::fullscreenQuad(Vec4(1.0f));
  ASSERT_TRUE(h.draw(Primitive::Triangles, quad, program.program));
  // Partly outside the window: clipped to it.
  RenderState edge = h.state;
  edge.scissor = ScissorState{true, 14, -3, 10, 5};
  ASSERT_TRUE(h.draw(Primitive::Triangles, quad, program.program, nullptr, 0, &edge));
  h.flush();
  for (int y = 0; y < 16; ++y)
    for (int x = 0; x < 16; ++x) {
      const bool in = (x >= 3 && x < 7 && y >= 2 && y < 7) || (x >= 14 && y < 2);
      EXPECT_EQ(h.pixel(x, y) != 0, in) << x << "," << y;
    }
  // An empty scissor rectangle draws nothing.
  h.clear();
  RenderState empty = h.state;
  empty.scissor = ScissorState{true, 5, 5, 0, 4};
  ASSERT_TRUE(h.draw(Primitive::Triangles, quad, program.program, nullptr, 0, &empty));
  h.flush();
  EXPECT_EQ(h.countPixels(0), 256);
}

TEST(Blend, Rgba8TiesRoundToEvenAsMesa) {
  // Mesa's float -> unorm8 conversions round half to even (measured: glColor (k + 0.5) / 255
  // stores 0 2 2 4 4 ...); so do glint's fragment writes and clears.
  Harness h(256, 1);
  drawColumns(h, [](simd::Float k) {
    return Vec4v((k + 0.5f) / 255.0f, simd::Float(0.3f), simd::Float(0.7f), simd::Float(0.5f));
  });
  int ties = 0;
  for (int x = 0; x < 255; ++x) {
    const float scaled = (float(x) + 0.5f) / 255.0f * 255.0f;
    if (scaled == float(x) + 0.5f) ++ties;
    EXPECT_EQ(h.channel(x, 0, 0), int(std::nearbyint(scaled))) << x;
    EXPECT_EQ(h.channel(x, 0, 1), 76);   // 0.3 * 255 = 76.5 in float
    EXPECT_EQ(h.channel(x, 0, 2), 178);  // 0.7 * 255 = 178.5
    EXPECT_EQ(h.channel(x, 0, 3), 128);  // 127.5
  }
  EXPECT_GT(ties, 200);  // the ties are real, so half up would fail
  ClearRequest r;
  r.color = true;
  r.colorValue = Vec4(0.3f, 0.7f, 0.5f, 0.1f);
  h.device->clear(*h.fb, r);
  h.flush();
  EXPECT_EQ(h.pixel(3, 0), test::rgba8(76, 178, 128, 26));
}

TEST(Clear, WriteMasksAndScissor) {
  Harness h(16, 16);
  h.clear(Vec4(0.2f, 0.4f, 0.6f, 0.8f), 0.25f, 0x0f);
  ClearRequest r;
  r.color = true;
  r.colorValue = Vec4(1.0f, 1.0f, 1.0f, 1.0f);
  r.colorWriteMask = 0b0101;  // red and blue
  r.depth = true;
  r.depthValue = 0.75f;
  r.stencil = true;
  r.stencilValue = 0xf0;
  r.stencilWriteMask = 0x3c;
  r.scissor = ScissorState{true, 4, 4, 8, 6};
  h.device->clear(*h.fb, r);
  h.flush();
  for (int y = 0; y < 16; ++y)
    for (int x = 0; x < 16; ++x) {
      const bool in = x >= 4 && x < 12 && y >= 4 && y < 10;
      EXPECT_EQ(h.pixel(x, y), in ? test::rgba8(255, 102, 255, 204) : test::rgba8(51, 102, 153, 204)) << x << "," << y;
      // 0.75 (2^24 - 1) = 12582911.25; float arithmetic may round the tie-free value up by one.
      EXPECT_NEAR(double(h.depth24(x, y)), in ? 12582911.0 : 4194304.0, 1.0) << x << "," << y;
      EXPECT_EQ(h.stencil(x, y), in ? ((0x0f & ~0x3c) | (0xf0 & 0x3c)) : 0x0f) << x << "," << y;
    }
  // Clears are ordered with draws: draw, clear part, draw again.
  test::ConstantProgram program(Vec4(0.0f, 1.0f, 0.0f, 1.0f));
  auto quad = test::fullscreenQuad(Vec4(1.0f));
  ASSERT_TRUE(h.draw(Primitive::Triangles, quad, program.program));
  ClearRequest c;
  c.color = true;
  c.colorValue = Vec4(1.0f, 0.0f, 0.0f, 1.0f);
  c.scissor = ScissorState{true, 0, 0, 8, 16};
  h.device->clear(*h.fb, c);
  h.flush();
  EXPECT_EQ(h.pixel(2, 2), test::rgba8(255, 0, 0));
  EXPECT_EQ(h.pixel(12, 2), test::rgba8(0, 255, 0));
}

}  // namespace
}  // namespace glint
