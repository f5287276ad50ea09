// The SIMD layer (include/glint/simd.h): lane-wise arithmetic, comparisons as masks, select,
// conversions (toInt truncates toward zero and never hits undefined behaviour), floor/ceil/fract,
// the 64-bit edge lanes, and quad derivatives. Built into both the native and the scalar
// (GLINT_SIMD_SCALAR) unit-test binaries, so both backends are held to the same results.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "glint/simd.h"

namespace glint::simd {
namespace {

Float lanes(std::initializer_list<float> v) {
  Float f;
  int i = 0;
  for (float x : v) f.set(i++, x);
  return f;
}

TEST(Simd, BroadcastLoadStoreAndArithmetic) {
  const float in[kLanes] = {1, 2, 3, 4, 5, 6, 7, 8};
  Float a = Float::load(in), b(2.0f);
  float out[kLanes];
  (a * b + a / b - Float(1.0f)).store(out);
  for (int i = 0; i < kLanes; ++i) EXPECT_EQ(out[i], in[i] * 2 + in[i] / 2 - 1);
  EXPECT_EQ((-a)[3], -4.0f);
  Int k = Int::iota();
  for (int i = 0; i < kLanes; ++i) {
    EXPECT_EQ(k[i], i);
    EXPECT_EQ((k * Int(3) - Int(1))[i], 3 * i - 1);
    EXPECT_EQ((k << 4)[i], i << 4);
    EXPECT_EQ((Int(-64) >> 2)[i], -16);  // arithmetic shift
    EXPECT_EQ((~k & Int(0xff))[i], (~i) & 0xff);
  }
}

TEST(Simd, ComparisonsMasksAndSelect) {
  Float a = Float::iota(), b(3.0f);
  EXPECT_EQ(laneBits(lessThan(a, b)), 0b00000111u);
  EXPECT_EQ(laneBits(lessEqual(a, b)), 0b00001111u);
  EXPECT_EQ(laneBits(greaterThan(a, b)), 0b11110000u);
  EXPECT_EQ(laneBits(equal(a, b)), 0b00001000u);
  EXPECT_EQ(laneBits(notEqual(a, b)), 0b11110111u);
  Mask m = Mask::fromBits(0b10100101);
  EXPECT_EQ(laneBits(m), 0b10100101u);
  EXPECT_EQ(laneBits(~m), 0b01011010u);
  EXPECT_EQ(laneBits(Mask::firstLanes(3)), 0b111u);
  EXPECT_TRUE(any(m) && !all(m) && !none(m));
  EXPECT_TRUE(all(Mask::all()) && none(Mask::none()));
  Float s = select(m, Float(1.0f), Float(-1.0f));
  for (int i = 0; i < kLanes; ++i) EXPECT_EQ(s[i], m[i] ? 1.0f : -1.0f);
  // NaN compares false everywhere except notEqual.
  Float nan(std::numeric_limits<float>::quiet_NaN());
  EXPECT_TRUE(none(lessThan(nan, nan)) && none(equal(nan, nan)) && all(notEqual(nan, nan)) && all(isNan(nan)));
}

TEST(Simd, MinMaxClampAbs) {
  Float a = lanes({-2, -1, 0, 1, 2, 3, -0.5f, 0.5f});
  Float c = clamp(a, Float(-1.0f), Float(1.0f));
  const float expected[kLanes] = {-1, -1, 0, 1, 1, 1, -0.5f, 0.5f};
  for (int i = 0; i < kLanes; ++i) {
    EXPECT_EQ(c[i], expected[i]);
    EXPECT_EQ(abs(a)[i], std::fabs(a[i]));
    EXPECT_EQ(min(a, Float(0.0f))[i], std::min(a[i], 0.0f));
    EXPECT_EQ(max(a, Float(0.0f))[i], std::max(a[i], 0.0f));
  }
}

TEST(Simd, ConversionsTruncateAndSaturate) {
  Float a = lanes({1.7f, -1.7f, 0.5f, -0.5f, 3e9f, -3e9f, std::numeric_limits<float>::quiet_NaN(), 16777217.0f});
  Int i = toInt(a);
  EXPECT_EQ(i[0], 1);
  EXPECT_EQ(i[1], -1);
  EXPECT_EQ(i[2], 0);
  EXPECT_EQ(i[3], 0);
  EXPECT_GT(i[4], 2000000000);  // clamped, not undefined
  EXPECT_LT(i[5], -2000000000);
  EXPECT_EQ(i[6], 0);
  EXPECT_EQ(toFloat(Int(-7))[0], -7.0f);
  EXPECT_EQ(bitcastToInt(Float(1.0f))[0], 0x3f800000);
  EXPECT_EQ(bitcastToFloat(Int(0x40000000))[0], 2.0f);
}

TEST(Simd, RoundToIntTiesToEven) {
  const Int r = roundToIntSmallNonNegative(lanes({0.5f, 1.5f, 2.5f, 76.5f, 76.49f, 0.0f, 254.51f, 4194303.0f}));
  const int expected[8] = {0, 2, 2, 76, 76, 0, 255, 4194303};
  for (int i = 0; i < 8; ++i) EXPECT_EQ(r[i], expected[i]) << i;
}

TEST(Simd, FloorCeilFractMatchTheLibrary) {
  const float values[] = {-2.5f, -1.0f, -0.25f, 0.0f, 0.25f, 1.0f, 2.5f, 1e9f, -1e9f, 8388607.5f, -8388607.5f};
  for (float v : values) {
    EXPECT_EQ(floor(Float(v))[0], std::floor(v)) << v;
    EXPECT_EQ(ceil(Float(v))[0], std::ceil(v)) << v;
    EXPECT_EQ(fract(Float(v))[0], v - std::floor(v)) << v;
  }
  EXPECT_FLOAT_EQ(sqrt(Float(2.0f))[0], std::sqrt(2.0f));
  EXPECT_FLOAT_EQ(rsqrt(Float(4.0f))[0], 0.5f);
  EXPECT_FLOAT_EQ(pow(Float(2.0f), Float(10.0f))[0], 1024.0f);
  EXPECT_FLOAT_EQ(exp2(Float(3.0f))[0], 8.0f);
  EXPECT_FLOAT_EQ(log2(Float(8.0f))[0], 3.0f);
  EXPECT_FLOAT_EQ(sin(Float(0.5f))[0], std::sin(0.5f));
  EXPECT_FLOAT_EQ(cos(Float(0.5f))[0], std::cos(0.5f));
}

TEST(Simd, Int64EdgeLanes) {
  Int64 a(int64_t(1) << 40), b(-(int64_t(1) << 40) - 1);
  EXPECT_EQ((a + b)[5], -1);
  EXPECT_TRUE(none(nonNegative(a + b)));
  Int64 c;
  for (int i = 0; i < kLanes; ++i) c.set(i, i % 2 ? -(int64_t(1) << 50) : (int64_t(1) << 50));
  EXPECT_EQ(laneBits(nonNegative(c)), 0b01010101u);
}

TEST(Simd, QuadLayoutAndDerivatives) {
  // Lanes 0..3 are the left 2x2 quad, 4..7 the right one.
  EXPECT_EQ(kLaneX[5], 3);
  EXPECT_EQ(kLaneY[6], 1);
  Float v;
  for (int i = 0; i < kLanes; ++i) v.set(i, float(kLaneX[i] * 3 + kLaneY[i] * 10 + (i >= 4 ? kLaneX[i] : 0)));
  Float dx = dFdx(v), dy = dFdy(v);
  for (int i = 0; i < 4; ++i) {
    EXPECT_EQ(dx[i], 3.0f);
    EXPECT_EQ(dy[i], 10.0f);
    EXPECT_EQ(dx[4 + i], 4.0f);
    EXPECT_EQ(dy[4 + i], 10.0f);
  }
}

}  // namespace
}  // namespace glint::simd
