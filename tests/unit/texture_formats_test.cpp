// GL 3.x texture formats: the RGBA32I core format (integer texels sampled bit for bit, complete
// only under NEAREST filtering, integer mipmaps), texture swizzle on every sampling entry point,
// and the GL layer's format table and codecs (half floats, packed floats, RGB9_E5, sRGB, 16-bit
// unorm, integer clamping) of src/gl/texture_formats.h.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "gl/pixel_transfer.h"
#include "gl/texture_formats.h"
#include "glint/texture.h"
#include "texture/sample_blocks.h"
#include "unit/texture_test_util.h"

namespace glint {
namespace {

using testing::broadcast;
using testing::lane;

uint32_t bitsOf(float f) {
  uint32_t b;
  std::memcpy(&b, &f, 4);
  return b;
}
float floatOf(uint32_t b) {
  float f;
  std::memcpy(&f, &b, 4);
  return f;
}

// A 2x2 RGBA32I image: texel i holds the words words[i][0..3].
Image integerImage(const uint32_t (&words)[4][4]) {
  Image image(Format::RGBA32I, 2, 2);
  for (int i = 0; i < 4; ++i) std::memcpy(image.texel(i % 2, i / 2), words[i], 16);
  return image;
}

SamplerState nearest() {
  SamplerState s;
  s.minFilter = Filter::Nearest;
  s.magFilter = Filter::Nearest;
  return s;
}

TEST(IntegerTextures, CompleteOnlyWithNearestFilters) {
  // GL 3.3 section 3.8.14: LINEAR (or a LINEAR mipmap filter) makes an integer texture incomplete.
  Texture t(TextureType::k2D, Format::RGBA32I, 4, 4, 1, 0);
  SamplerState s = nearest();
  EXPECT_TRUE(t.isComplete(s));
  s.minFilter = Filter::NearestMipmapNearest;
  EXPECT_TRUE(t.isComplete(s));
  s.minFilter = Filter::NearestMipmapLinear;
  EXPECT_FALSE(t.isComplete(s));
  s = nearest();
  s.magFilter = Filter::Linear;
  EXPECT_FALSE(t.isComplete(s));
  s = nearest();
  s.minFilter = Filter::Linear;
  EXPECT_FALSE(t.isComplete(s));
  // The same filters leave float textures complete.
  Texture f(TextureType::k2D, Format::RGBA32F, 4, 4, 1, 0);
  s.magFilter = Filter::Linear;
  EXPECT_TRUE(f.isComplete(s));
}

TEST(IntegerTextures, SampleWordsBitForBit) {
  // Words that are NaN, infinity and denormal patterns as floats must come back unchanged.
  const uint32_t words[4][4] = {{0xffffffffu, 0x7f800001u, 1u, 0x80000000u},
                                {0x00000005u, 0xfffffffbu, 0x7f800000u, 2u},
                                {0x00000001u, 0x00000002u, 0x00000003u, 0x00000004u},
                                {4000000000u, 0x7fc00000u, 0xff800000u, 9u}};
  Texture t(TextureType::k2D);
  t.setLevel(0, 0, integerImage(words));
  const SamplerState s = nearest();
  const float centres[4][2] = {{0.25f, 0.25f}, {0.75f, 0.25f}, {0.25f, 0.75f}, {0.75f, 0.75f}};
  for (int i = 0; i < 4; ++i) {
    const Vec4 v = lane(sample(t, s, broadcast(centres[i][0], centres[i][1])), 3);
    for (int c = 0; c < 4; ++c) EXPECT_EQ(bitsOf(v[c]), words[i][c]) << "texel " << i << " channel " << c;
  }
}

TEST(IntegerTextures, BorderWordsAreIntegers) {
  const uint32_t words[4][4] = {{1, 2, 3, 4}, {1, 2, 3, 4}, {1, 2, 3, 4}, {1, 2, 3, 4}};
  Texture t(TextureType::k2D);
  t.setLevel(0, 0, integerImage(words));
  SamplerState s = nearest();
  s.wrapS = s.wrapT = Wrap::ClampToBorder;
  // glTexParameterIiv's words sit in the border colour's bits.
  s.borderColor = {floatOf(0xfffffff6u), floatOf(70000u), floatOf(0u), floatOf(1u)};
  const Vec4 v = lane(sample(t, s, broadcast(-0.5f, 0.5f)), 0);
  EXPECT_EQ(bitsOf(v.x), 0xfffffff6u);
  EXPECT_EQ(bitsOf(v.y), 70000u);
  EXPECT_EQ(bitsOf(v.w), 1u);
}

TEST(IntegerTextures, MipmapsAverageAsSignedIntegers) {
  const uint32_t words[4][4] = {{10, uint32_t(-10), 1, 7}, {20, uint32_t(-20), 2, 7}, {30, uint32_t(-30), 2, 7},
                                {40, uint32_t(-40), 2, 7}};
  Texture t(TextureType::k2D);
  t.setLevel(0, 0, integerImage(words));
  t.generateMipmaps(0);
  ASSERT_EQ(t.levelCount(), 2);
  int32_t avg[4];
  std::memcpy(avg, t.level(1).texel(0, 0), 16);
  EXPECT_EQ(avg[0], 25);
  EXPECT_EQ(avg[1], -25);
  EXPECT_EQ(avg[2], 1);  // 7 / 4 rounds toward zero
  EXPECT_EQ(avg[3], 7);
}

// An RGBA8 texture whose every texel is (r, g, b, a) / 255.
Texture solidRgba8(uint8_t r, uint8_t g, uint8_t b, uint8_t a) {
  Texture t(TextureType::k2D, Format::RGBA8, 4, 4, 1, 1);
  for (int y = 0; y < 4; ++y)
    for (int x = 0; x < 4; ++x) {
      uint8_t* p = t.level(0).texel(x, y);
      p[0] = r, p[1] = g, p[2] = b, p[3] = a;
    }
  t.touch();
  return t;
}

TEST(TextureSwizzle, AppliesToEverySamplingEntryPoint) {
  Texture t = solidRgba8(51, 102, 153, 204);
  SamplerState s = testing::filterOnly(Filter::Linear);
  s.swizzle = {Swizzle::Blue, Swizzle::Zero, Swizzle::One, Swizzle::Red};
  ASSERT_TRUE(s.swizzled());
  const Vec4 expected{0.6f, 0.0f, 1.0f, 0.2f};
  auto check = [&](const Vec4v& v, const char* what) {
    const Vec4 l = lane(v, 5);
    for (int c = 0; c < 4; ++c) EXPECT_NEAR(l[c], expected[c], 1e-6f) << what << " channel " << c;
  };
  check(sample(t, s, broadcast(0.3f, 0.6f)), "sample");
  check(sampleLod(t, s, broadcast(0.3f, 0.6f), simd::Float(0.0f)), "sampleLod");
  Vec3v zero = broadcast(0.0f);
  check(sampleGrad(t, s, broadcast(0.3f, 0.6f), zero, zero), "sampleGrad");
  Vec3v coords[2] = {broadcast(0.3f, 0.6f), broadcast(0.7f, 0.1f)};
  Vec4v out[2];
  for (SamplePrecision p : {SamplePrecision::Exact, SamplePrecision::Unorm8Weights}) {
    sampleBlocks(t, s, coords, simd::Float(0.0f), out, 2, p);
    check(out[0], "sampleBlocks");
    check(out[1], "sampleBlocks");
  }
}

TEST(TextureSwizzle, IdentityLeavesResultsAndIncompleteTexturesSwizzle) {
  Texture t = solidRgba8(51, 102, 153, 204);
  const SamplerState plain = testing::filterOnly(Filter::Nearest);
  EXPECT_FALSE(plain.swizzled());
  const Vec4 v = lane(sample(t, plain, broadcast(0.5f, 0.5f)), 0);
  EXPECT_FLOAT_EQ(v.x, 0.2f);
  EXPECT_FLOAT_EQ(v.w, 0.8f);
  // An incomplete texture's (0, 0, 0, 1) goes through the swizzle too.
  Texture empty(TextureType::k2D);
  SamplerState s = plain;
  s.swizzle = {Swizzle::Alpha, Swizzle::One, Swizzle::Red, Swizzle::Zero};
  const Vec4 e = lane(sample(empty, s, broadcast(0.5f, 0.5f)), 0);
  EXPECT_EQ(e.x, 1.0f);
  EXPECT_EQ(e.y, 1.0f);
  EXPECT_EQ(e.z, 0.0f);
  EXPECT_EQ(e.w, 0.0f);
}

TEST(TextureSwizzle, OneIsTheInteger1ForIntegerTextures) {
  const uint32_t words[4][4] = {{7, 8, 9, 10}, {7, 8, 9, 10}, {7, 8, 9, 10}, {7, 8, 9, 10}};
  Texture t(TextureType::k2D);
  t.setLevel(0, 0, integerImage(words));
  SamplerState s = nearest();
  s.swizzle = {Swizzle::Alpha, Swizzle::One, Swizzle::Zero, Swizzle::Red};
  const Vec4 v = lane(sample(t, s, broadcast(0.5f, 0.5f)), 2);
  EXPECT_EQ(bitsOf(v.x), 10u);
  EXPECT_EQ(bitsOf(v.y), 1u);
  EXPECT_EQ(bitsOf(v.z), 0u);
  EXPECT_EQ(bitsOf(v.w), 7u);
}

}  // namespace
}  // namespace glint

namespace glint::gl {
namespace {

TEST(TextureFormatTable, StorageAndSizes) {
  const CoreTexFormat* r8 = coreTexFormat(GL_R8);
  ASSERT_NE(r8, nullptr);
  EXPECT_EQ(r8->storage, glint::Format::RGBA8);  // the RGBA8 fast path samples it
  EXPECT_EQ(r8->base, GLenum(GL_RED));
  EXPECT_EQ(coreTexFormat(GL_RGBA16F)->storage, glint::Format::RGBA32F);
  EXPECT_EQ(coreTexFormat(GL_RGBA32UI)->storage, glint::Format::RGBA32I);
  EXPECT_EQ(coreTexFormat(GL_RGB9_E5)->shared, 5);
  EXPECT_EQ(coreTexFormat(GL_DEPTH24_STENCIL8)->stencil, 8);
  EXPECT_EQ(coreTexFormat(GL_RGBA8), nullptr);  // GL 1.x formats stay with texture.cpp
  EXPECT_TRUE(isIntegerPixelFormat(GL_RG_INTEGER));
  EXPECT_FALSE(isIntegerPixelFormat(GL_RG));
}

TEST(TextureFormatCodecs, HalfFloatsRoundToNearestEven) {
  EXPECT_EQ(halfFromFloat(1.0f), 0x3c00);
  EXPECT_EQ(halfFromFloat(-2.0f), 0xc000);
  EXPECT_EQ(halfFromFloat(65504.0f), 0x7bff);
  EXPECT_EQ(halfFromFloat(65520.0f), 0x7c00);  // rounds past the largest half
  EXPECT_EQ(halfFromFloat(0.1f), 0x2e66);
  EXPECT_EQ(halfFromFloat(std::ldexp(1.0f, -24)), 0x0001);  // smallest subnormal
  EXPECT_EQ(halfFromFloat(1.0f + std::ldexp(1.0f, -11)), 0x3c00);  // tie to even
  EXPECT_EQ(halfFromFloat(1.0f + 3.0f * std::ldexp(1.0f, -11)), 0x3c02);
  for (uint32_t h = 0; h < 0x7c00; h += 7) EXPECT_EQ(halfFromFloat(halfToFloat(uint16_t(h))), h);
  EXPECT_TRUE(std::isnan(halfToFloat(0x7e00)));
}

TEST(TextureFormatCodecs, PackedFloatsTruncateAndSharedExponentRounds) {
  // R11F_G11F_B10F: 6- and 5-bit mantissas, truncated (Mesa), negatives to 0, overflow clamps.
  const glint::Vec4 v = decodeR11G11B10F(encodeR11G11B10F({0.3f, 65000.0f, 0.001f, 1.0f}));
  EXPECT_EQ(v.x, 0.296875f);
  EXPECT_EQ(v.y, 64512.0f);
  EXPECT_EQ(v.z, 0.0009765625f);
  EXPECT_EQ(decodeR11G11B10F(encodeR11G11B10F({-1.0f, 1e9f, 1e9f, 1.0f})).x, 0.0f);
  EXPECT_EQ(decodeR11G11B10F(encodeR11G11B10F({-1.0f, 1e9f, 1e9f, 1.0f})).y, 65024.0f);
  EXPECT_EQ(decodeR11G11B10F(encodeR11G11B10F({-1.0f, 1e9f, 1e9f, 1.0f})).z, 64512.0f);
  // RGB9_E5: one exponent for the largest component; the others lose their low bits.
  const glint::Vec4 e = decodeRgb9E5(encodeRgb9E5({100.0f, 0.3f, 3.0f, 1.0f}));
  EXPECT_EQ(e.x, 100.0f);
  EXPECT_EQ(e.y, 0.25f);
  EXPECT_EQ(e.z, 3.0f);
  EXPECT_EQ(decodeRgb9E5(encodeRgb9E5({65000.0f, 0.75f, 0.001f, 1.0f})).x, 65024.0f);
}

TEST(TextureFormatCodecs, SrgbRoundTripsEveryByte) {
  for (int b = 0; b < 256; ++b) {
    const float linear = linearFromSrgb(float(b) / 255.0f);
    EXPECT_EQ(int(std::lround(srgbFromLinear(linear) * 255.0f)), b);
  }
  EXPECT_NEAR(linearFromSrgb(0.5f), 0.2140411f, 1e-6f);
}

TEST(TextureFormatStore, RoundsToTheFormatsPrecision) {
  // R16: 16-bit unorm, missing channels (0, 0, 1).
  glint::Vec4 r16 = storedTexel(*coreTexFormat(GL_R16), {0.3f, 0.7f, 0.9f, 0.1f}, false);
  EXPECT_FLOAT_EQ(r16.x, float(std::nearbyint(double(0.3f) * 65535.0) / 65535.0));  // 19661 / 65535
  EXPECT_EQ(r16.y, 0.0f);
  EXPECT_EQ(r16.w, 1.0f);
  // RG16F: halves, unclamped.
  glint::Vec4 h = storedTexel(*coreTexFormat(GL_RG16F), {0.1f, -1000.3f, 5.0f, 0.5f}, false);
  EXPECT_FLOAT_EQ(h.x, halfToFloat(0x2e66));
  EXPECT_EQ(h.y, -1000.5f);
  EXPECT_EQ(h.z, 0.0f);
  // sRGB: the 8-bit code, decoded; alpha linear.
  glint::Vec4 s = storedTexel(*coreTexFormat(GL_SRGB8_ALPHA8), {0.5f, 0.0f, 1.0f, 0.5f}, false);
  EXPECT_FLOAT_EQ(s.x, linearFromSrgb(128.0f / 255.0f));
  EXPECT_FLOAT_EQ(s.w, 128.0f / 255.0f);
  EXPECT_FLOAT_EQ(readbackTexel(*coreTexFormat(GL_SRGB8_ALPHA8), s).x, 128.0f / 255.0f);
  // Integers clamp to the format's range from signed or unsigned sources.
  auto words = [](uint32_t a) {
    float f;
    std::memcpy(&f, &a, 4);
    return glint::Vec4{f, f, f, f};
  };
  uint32_t out;
  glint::Vec4 i8 = storedTexel(*coreTexFormat(GL_R8I), words(uint32_t(-300)), true);
  std::memcpy(&out, &i8.x, 4);
  EXPECT_EQ(int32_t(out), -128);
  std::memcpy(&out, &i8.w, 4);
  EXPECT_EQ(out, 1u);  // alpha: the integer 1
  glint::Vec4 u8 = storedTexel(*coreTexFormat(GL_R8UI), words(uint32_t(-300)), true);
  std::memcpy(&out, &u8.x, 4);
  EXPECT_EQ(out, 0u);
  glint::Vec4 u32 = storedTexel(*coreTexFormat(GL_R32UI), words(4000000000u), false);
  std::memcpy(&out, &u32.x, 4);
  EXPECT_EQ(out, 4000000000u);
}

TEST(PixelTransferGl3, HalfFloatAndIntegerGroups) {
  PixelStoreModes store;
  store.alignment = 1;
  PixelTransferState transfer;
  std::vector<glint::Vec4> out;
  GLenum error = GL_NO_ERROR;
  const uint16_t halves[2] = {0x3c00, 0xc400};  // 1, -4
  UnpackOptions unclamped;
  unclamped.clampColor = false;
  ASSERT_TRUE(unpackImage(store, transfer, 1, 1, 1, GL_RG, GL_HALF_FLOAT, halves, out, &error, unclamped));
  EXPECT_EQ(out[0].x, 1.0f);
  EXPECT_EQ(out[0].y, -4.0f);
  EXPECT_EQ(out[0].w, 1.0f);
  const int16_t ints[2] = {-7, 300};
  ASSERT_TRUE(unpackImage(store, transfer, 1, 1, 1, GL_RG_INTEGER, GL_SHORT, ints, out, &error, unclamped));
  uint32_t bits[4];
  std::memcpy(bits, &out[0], 16);
  EXPECT_EQ(int32_t(bits[0]), -7);
  EXPECT_EQ(bits[1], 300u);
  EXPECT_EQ(bits[3], 1u);
  // Packing integer groups clamps to the type.
  uint8_t packed[2] = {0, 0};
  PackOptions pack;
  pack.integerSigned = true;
  ASSERT_TRUE(packImage(store, transfer, 1, 1, 1, GL_RG_INTEGER, GL_UNSIGNED_BYTE, out.data(), packed, &error, pack));
  EXPECT_EQ(packed[0], 0);
  EXPECT_EQ(packed[1], 255);
  EXPECT_EQ(validateFormatType(GL_RED_INTEGER, GL_FLOAT), GLenum(GL_INVALID_ENUM));
  EXPECT_EQ(validateFormatType(GL_DEPTH_STENCIL, GL_UNSIGNED_BYTE), GLenum(GL_INVALID_ENUM));
  EXPECT_EQ(validateFormatType(GL_RGBA, GL_UNSIGNED_INT_24_8), GLenum(GL_INVALID_OPERATION));
  EXPECT_EQ(validateFormatType(GL_RG, GL_UNSIGNED_SHORT_5_6_5), GLenum(GL_INVALID_OPERATION));
}

}  // namespace
}  // namespace glint::gl
