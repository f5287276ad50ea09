// The RGBA8 2D sampling path (src/texture/sampler.cpp, sampleRgba8Implicit and sampleRgba8) against
// the general per-lane path: an RGBA8 texture and an RGBA32F texture holding each byte's decoded
// value b * (1 / 255) filter through the same operations, so every lane must agree bit for bit,
// for every wrap mode, every min/mag filter pair, power-of-two and other sizes, mip chains, LOD
// bias, base/max level and blocks whose two quads pick different levels or filters.
#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>

#include "glint/texture.h"
#include "unit/texture_test_util.h"

namespace glint {
namespace {

using simd::Float;

struct TexturePair {
  Texture rgba8{TextureType::k2D};
  Texture rgba32f{TextureType::k2D};
};

// Random bytes in every level of a full chain of w x h, and the same texels as floats.
TexturePair makePair(int w, int h, uint32_t seed) {
  TexturePair p;
  for (int level = 0;; ++level) {
    Image bytes(Format::RGBA8, w, h);
    Image floats(Format::RGBA32F, w, h);
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) {
        float f[4];
        for (int c = 0; c < 4; ++c) {
          seed = seed * 1664525u + 1013904223u;
          const uint8_t b = uint8_t(seed >> 24);
          bytes.texel(x, y)[c] = b;
          f[c] = float(b) * (1.0f / 255.0f);
        }
        std::memcpy(floats.texel(x, y), f, sizeof f);
      }
    p.rgba8.setLevel(level, 0, std::move(bytes));
    p.rgba32f.setLevel(level, 0, std::move(floats));
    if (w == 1 && h == 1) break;
    w = std::max(1, w / 2);
    h = std::max(1, h / 2);
  }
  return p;
}

void expectSameLanes(const Vec4v& got, const Vec4v& want, const char* what) {
  for (int c = 0; c < 4; ++c)
    for (int l = 0; l < simd::kLanes; ++l) {
      const float g = got[c][l], e = want[c][l];
      ASSERT_EQ(std::memcmp(&g, &e, sizeof g), 0) << what << " channel " << c << " lane " << l << ": " << g << " vs " << e;
    }
}

TEST(TextureRgba8Path, BitIdenticalToTheGeneralPath) {
  const Wrap wraps[] = {Wrap::Repeat, Wrap::MirroredRepeat, Wrap::ClampToEdge, Wrap::ClampToBorder, Wrap::Clamp};
  const Filter filters[] = {Filter::Nearest,           Filter::Linear,
                            Filter::NearestMipmapNearest, Filter::LinearMipmapNearest,
                            Filter::NearestMipmapLinear,  Filter::LinearMipmapLinear};
  const int sizes[][2] = {{64, 32}, {37, 20}, {16, 1}};
  uint32_t rng = 99;
  auto random = [&rng](float lo, float hi) {
    rng = rng * 1664525u + 1013904223u;
    return lo + (hi - lo) * float(rng >> 8) / float(1 << 24);
  };
  int blocks = 0;
  for (const auto& size : sizes) {
    TexturePair pair = makePair(size[0], size[1], uint32_t(size[0] * 131 + size[1]));
    for (Wrap ws : wraps)
      for (Wrap wt : {Wrap::Repeat, Wrap::ClampToEdge, ws})
        for (Filter minF : filters)
          for (Filter magF : {Filter::Nearest, Filter::Linear}) {
            SamplerState s;
            s.wrapS = ws;
            s.wrapT = wt;
            s.minFilter = minF;
            s.magFilter = magF;
            s.borderColor = Vec4{0.25f, 0.5f, 0.75f, 1.0f};
            s.lodBias = random(-0.5f, 0.5f);
            if (minF == Filter::LinearMipmapLinear) {
              s.baseLevel = 1;
              s.maxLevel = 3;
            }
            for (int trial = 0; trial < 24; ++trial) {
              // Each quad steps by its own number of texels per pixel (and its own direction), so
              // the quads of a block reach different levels, magnify while the other minifies, etc.
              Vec3v c;
              for (int quad = 0; quad < 2; ++quad) {
                const float s0 = random(-3.0f, 3.0f), t0 = random(-3.0f, 3.0f);
                const float step = random(0.0f, 6.0f) * random(0.0f, 1.0f) / float(size[0]);
                const float dir = random(-1.0f, 1.0f);
                for (int i = 0; i < 4; ++i) {
                  const int l = quad * 4 + i;
                  c.x.set(l, s0 + step * float(simd::kLaneX[l] & 1) + dir * step * float(simd::kLaneY[l]));
                  c.y.set(l, t0 + step * float(simd::kLaneY[l]) * 0.7f);
                  c.z.set(l, 0.0f);
                }
              }
              const Float bias = trial % 3 == 0 ? Float(random(-1.0f, 1.0f)) : Float(0.0f);
              expectSameLanes(sample(pair.rgba8, s, c, bias), sample(pair.rgba32f, s, c, bias), "sample");
              // Explicit LODs, one per quad: the general path with the per-quad RGBA8 level pairs.
              Float lod(random(-1.0f, 5.0f));
              for (int l = 4; l < simd::kLanes; ++l) lod.set(l, lod[0] + float(trial % 4) * 0.6f);
              expectSameLanes(sampleLod(pair.rgba8, s, c, lod), sampleLod(pair.rgba32f, s, c, lod), "sampleLod");
              ++blocks;
            }
          }
  }
  EXPECT_GT(blocks, 1000);
}

}  // namespace
}  // namespace glint
