// Array, rectangle and buffer textures in the core sampler (GL 3.3 sections 3.8.1 and 3.8.10,
// ARB_texture_rectangle): layer selection by the rounded, clamped layer coordinate, no filtering
// across layers, per-layer mip chains and their generation, 2D-array depth comparison,
// rectangle textures' texel coordinates and clamps, and buffer-texture fetches in several
// formats, out of range, and through a view of changing bytes.
#include <gtest/gtest.h>

#include <bit>
#include <cstring>
#include <vector>

#include "glint/texture.h"
#include "unit/texture_test_util.h"

namespace glint {
namespace {

using simd::Float;
using simd::Int;
using testing::broadcast;
using testing::filterOnly;
using testing::floatImage;
using testing::lane;

// A 2D array of `layers` RGBA32F layers, texel (x, y) of layer z = (x, y, z * 10, 1).
Texture arrayTexture(int w, int h, int layers, int levels = 1) {
  Texture t(TextureType::k2DArray, Format::RGBA32F, w, h, layers, levels);
  for (int l = 0; l < levels; ++l)
    t.setLevel(l, 0, floatImage(t.width(l), t.height(l), layers, [&](int x, int y, int z) {
                 return Vec4{float(x), float(y), float(z * 10 + l * 100), 1.0f};
               }));
  return t;
}

TEST(TextureTargets, ArrayLevelsKeepTheirLayers) {
  Texture t(TextureType::k2DArray, Format::RGBA8, 8, 4, 5, 0);
  ASSERT_EQ(t.levelCount(), 4);  // 8x4, 4x2, 2x1, 1x1: layers do not count for the chain length
  for (int l = 0; l < t.levelCount(); ++l) {
    EXPECT_EQ(t.depth(l), 5);
    EXPECT_EQ(t.layers(l), 5);
  }
  EXPECT_EQ(t.width(3), 1);
  EXPECT_EQ(t.height(3), 1);
  Texture one(TextureType::k1DArray, Format::RGBA8, 8, 3, 1, 0);
  ASSERT_EQ(one.levelCount(), 4);
  EXPECT_EQ(one.height(3), 3);
  EXPECT_EQ(one.layers(2), 3);
}

TEST(TextureTargets, ArrayCompletenessNeedsEqualLayers) {
  SamplerState s;  // NEAREST_MIPMAP_LINEAR
  Texture t(TextureType::k2DArray, Format::RGBA8, 4, 4, 3, 0);
  EXPECT_TRUE(t.isComplete(s));
  t.setLevel(1, 0, Image(Format::RGBA8, 2, 2, 2));  // level 1 with two layers instead of three
  EXPECT_FALSE(t.isComplete(s));
  EXPECT_TRUE(t.isComplete(filterOnly(Filter::Linear)));
}

TEST(TextureTargets, LayerIsRoundedAndClamped) {
  Texture t = arrayTexture(4, 4, 3);
  const SamplerState s = filterOnly(Filter::Nearest);
  // layer = clamp(floor(r + 1/2), 0, 2)
  const float r[8] = {-5.0f, -0.4f, 0.49f, 0.5f, 1.49f, 1.5f, 2.6f, 100.0f};
  const float expected[8] = {0, 0, 0, 1, 1, 2, 2, 2};
  Vec3v c = broadcast(0.6f, 0.1f);
  for (int i = 0; i < 8; ++i) c.z.set(i, r[i]);
  const Vec4v v = sample(t, s, c);
  for (int i = 0; i < 8; ++i) {
    EXPECT_EQ(lane(v, i).z, expected[i] * 10.0f) << "r = " << r[i];
    EXPECT_EQ(lane(v, i).x, 2.0f);
    EXPECT_EQ(lane(v, i).y, 0.0f);
  }
}

TEST(TextureTargets, LinearNeverBlendsLayers) {
  Texture t = arrayTexture(2, 2, 2);
  SamplerState s = filterOnly(Filter::Linear);
  s.wrapS = s.wrapT = s.wrapR = Wrap::ClampToEdge;
  // (s, t) = (0.5, 0.5) blends the four texels of one layer; r = 0.4 reads layer 0 alone.
  const Vec4v v = sample(t, s, broadcast(0.5f, 0.5f, 0.4f));
  EXPECT_FLOAT_EQ(lane(v, 0).x, 0.5f);
  EXPECT_FLOAT_EQ(lane(v, 0).y, 0.5f);
  EXPECT_EQ(lane(v, 0).z, 0.0f);
  const Vec4v w = sample(t, s, broadcast(0.5f, 0.5f, 0.6f));
  EXPECT_EQ(lane(w, 0).z, 10.0f);
}

TEST(TextureTargets, ArrayLevelsSelectedPerLod) {
  Texture t = arrayTexture(8, 8, 2, 4);
  SamplerState s;
  s.minFilter = Filter::NearestMipmapNearest;
  s.magFilter = Filter::Nearest;
  const Vec4v v = sampleLod(t, s, broadcast(0.3f, 0.3f, 1.0f), Float(2.0f));
  EXPECT_EQ(lane(v, 3).z, 210.0f);  // level 2, layer 1
  EXPECT_EQ(lane(v, 3).x, 0.0f);    // 0.3 * 2 texels of level 2
}

TEST(TextureTargets, OneDimensionalArrayTakesLayerFromT) {
  Texture t(TextureType::k1DArray, Format::RGBA32F, 4, 3, 1, 1);
  t.setLevel(0, 0, floatImage(4, 3, 1, [](int x, int y, int) { return Vec4{float(x), float(y), 0.0f, 1.0f}; }));
  SamplerState s = filterOnly(Filter::Linear);
  s.wrapS = Wrap::ClampToEdge;
  const Vec4v v = sample(t, s, broadcast(0.5f, 1.7f));  // texel coordinate 2 -> halfway between 1 and 2
  EXPECT_FLOAT_EQ(lane(v, 0).x, 1.5f);
  EXPECT_EQ(lane(v, 0).y, 2.0f);
}

TEST(TextureTargets, GeneratedArrayMipmapsFilterEachLayer) {
  Texture t(TextureType::k2DArray, Format::RGBA8, 2, 2, 2, 1);
  Image& base = t.level(0);
  for (int z = 0; z < 2; ++z)
    for (int y = 0; y < 2; ++y)
      for (int x = 0; x < 2; ++x) {
        uint8_t* p = base.texel(x, y, z);
        p[0] = uint8_t(z == 0 ? 40 : 200);
        p[1] = uint8_t(x * 100);
        p[2] = p[3] = 255;
      }
  t.touch();
  t.generateMipmaps(0);
  ASSERT_EQ(t.levelCount(), 2);
  ASSERT_EQ(t.depth(1), 2);
  EXPECT_EQ(t.level(1).texel(0, 0, 0)[0], 40);
  EXPECT_EQ(t.level(1).texel(0, 0, 1)[0], 200);
  EXPECT_EQ(t.level(1).texel(0, 0, 1)[1], 50);
}

TEST(TextureTargets, ShadowArrayComparesTheChosenLayer) {
  Texture t(TextureType::k2DArray, Format::Depth32F, 2, 2, 2, 1);
  for (int z = 0; z < 2; ++z)
    for (int y = 0; y < 2; ++y)
      for (int x = 0; x < 2; ++x) {
        const float d = z == 0 ? 0.25f : 0.75f;
        std::memcpy(t.level(0).texel(x, y, z), &d, 4);
      }
  t.touch();
  SamplerState s = filterOnly(Filter::Nearest);
  s.compareEnabled = true;
  s.compareFunc = CompareFunc::LessEqual;
  // reference 0.5 <= 0.25 fails on layer 0, <= 0.75 passes on layer 1.
  EXPECT_EQ(lane(sampleShadow(t, s, broadcast(0.5f, 0.5f, 0.0f), Float(0.5f)), 0).x, 0.0f);
  EXPECT_EQ(lane(sampleShadow(t, s, broadcast(0.5f, 0.5f, 1.0f), Float(0.5f)), 0).x, 1.0f);
}

Texture rectTexture() {
  Texture t(TextureType::kRect, Format::RGBA32F, 4, 2, 1, 1);
  t.setLevel(0, 0, floatImage(4, 2, 1, [](int x, int y, int) { return Vec4{float(x), float(y), 0.0f, 1.0f}; }));
  return t;
}

TEST(TextureTargets, RectangleTakesTexelCoordinates) {
  Texture t = rectTexture();
  SamplerState s = filterOnly(Filter::Nearest);
  s.wrapS = s.wrapT = Wrap::ClampToEdge;
  Vec3v c = broadcast(0.0f, 0.0f);
  const float x[8] = {0.5f, 1.2f, 2.9f, 3.5f, 7.0f, -2.0f, 3.99f, 0.0f};
  for (int i = 0; i < 8; ++i) {
    c.x.set(i, x[i]);
    c.y.set(i, 1.5f);
  }
  const Vec4v v = sample(t, s, c);
  const float expected[8] = {0, 1, 2, 3, 3, 0, 3, 0};
  for (int i = 0; i < 8; ++i) {
    EXPECT_EQ(lane(v, i).x, expected[i]) << x[i];
    EXPECT_EQ(lane(v, i).y, 1.0f);
  }
}

TEST(TextureTargets, RectangleLinearAndBorder) {
  Texture t = rectTexture();
  SamplerState s = filterOnly(Filter::Linear);
  s.wrapS = s.wrapT = Wrap::ClampToEdge;
  EXPECT_FLOAT_EQ(lane(sample(t, s, broadcast(2.0f, 1.0f)), 0).x, 1.5f);
  EXPECT_FLOAT_EQ(lane(sample(t, s, broadcast(2.0f, 1.0f)), 0).y, 0.5f);
  s.wrapS = Wrap::ClampToBorder;
  s.borderColor = {9.0f, 9.0f, 9.0f, 9.0f};
  s.minFilter = s.magFilter = Filter::Nearest;
  EXPECT_EQ(lane(sample(t, s, broadcast(4.5f, 1.0f)), 0).x, 9.0f);
  EXPECT_EQ(lane(sample(t, s, broadcast(3.5f, 1.0f)), 0).x, 3.0f);
}

TEST(TextureTargets, RectangleIgnoresMipmapFilters) {
  Texture t = rectTexture();
  SamplerState s;  // NEAREST_MIPMAP_LINEAR minification: a rectangle still reads level 0
  EXPECT_TRUE(t.isComplete(s));
  EXPECT_EQ(t.topLevel(s), 0);
}

TEST(TextureTargets, BufferFetchFormats) {
  const uint8_t bytes[8] = {0, 255, 51, 102, 1, 2, 3, 4};
  BufferTextureView v;
  v.data = bytes;
  v.size = sizeof bytes;
  v.format = {BufferComponent::Unorm8, 2};
  Int index(0);
  index.set(1, 1);
  index.set(2, 4);  // out of range: 4 texels of 2 bytes
  index.set(3, -1);
  const Vec4v r = fetchBuffer(v, index);
  EXPECT_EQ(lane(r, 0).x, 0.0f);
  EXPECT_EQ(lane(r, 0).y, 1.0f);
  EXPECT_EQ(lane(r, 0).z, 0.0f);
  EXPECT_EQ(lane(r, 0).w, 1.0f);
  EXPECT_FLOAT_EQ(lane(r, 1).x, 0.2f);
  EXPECT_FLOAT_EQ(lane(r, 1).y, 0.4f);
  for (int i : {2, 3}) {
    const Vec4 o = lane(r, i);
    EXPECT_EQ(o.x, 0.0f);
    EXPECT_EQ(o.w, 0.0f);
  }
  v.format = {BufferComponent::Int16, 1};
  const int16_t words[2] = {-3, 7};
  v.data = reinterpret_cast<const uint8_t*>(words);
  v.size = sizeof words;
  const Vec4v s = fetchBuffer(v, Int(0));
  EXPECT_EQ(std::bit_cast<int32_t>(lane(s, 0).x), -3);
  EXPECT_EQ(std::bit_cast<int32_t>(lane(s, 0).w), 1);
  v.format = {BufferComponent::Half, 1};
  const uint16_t halves[2] = {0x3c00, 0xc100};  // 1.0, -2.5
  v.data = reinterpret_cast<const uint8_t*>(halves);
  EXPECT_EQ(lane(fetchBuffer(v, Int(1)), 0).x, -2.5f);
}

TEST(TextureTargets, BufferViewSeesLaterChanges) {
  std::vector<uint8_t> store(16, 0);
  Texture t(TextureType::kBuffer);
  BufferTextureView v;
  v.data = store.data();
  v.size = store.size();
  v.format = {BufferComponent::Float, 4};
  t.setBufferView(v);
  const float value = 0.75f;
  std::memcpy(store.data() + 8, &value, 4);
  EXPECT_EQ(lane(fetchBuffer(t.bufferView(), Int(0)), 0).z, 0.75f);
  t.setBufferView({v.data, 8, v.format});  // a smaller view: texel 0 is out of range
  EXPECT_EQ(lane(fetchBuffer(t.bufferView(), Int(0)), 0).z, 0.0f);
}

}  // namespace
}  // namespace glint
