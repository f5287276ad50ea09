// sampleBlocks (src/texture/sample_blocks.h): at SamplePrecision::Exact every block is bit for bit
// glint::sample's; at Unorm8Weights RGBA8 bilinear filtering stays within its documented 3/255 of
// sample() (under 1/255 on average) and everything else is still exact.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>

#include "glint/texture.h"
#include "texture/sample_blocks.h"

namespace glint {
namespace {

using simd::Float;

Texture randomTexture(int w, int h, uint32_t seed, bool mipmaps) {
  Texture t{TextureType::k2D};
  for (int level = 0;; ++level) {
    Image bytes(Format::RGBA8, w, h);
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x)
        for (int c = 0; c < 4; ++c) {
          seed = seed * 1664525u + 1013904223u;
          bytes.texel(x, y)[c] = uint8_t(seed >> 24);
        }
    t.setLevel(level, 0, std::move(bytes));
    if (!mipmaps || (w == 1 && h == 1)) break;
    w = std::max(1, w / 2);
    h = std::max(1, h / 2);
  }
  return t;
}

struct Stats {
  double maxError = 0.0, sumError = 0.0;
  long channels = 0;
};

void check(const Texture& tex, const SamplerState& s, const Vec3v* coords, int count, Float bias, Stats& stats) {
  Vec4v exact[8], unorm8[8];
  sampleBlocks(tex, s, coords, bias, exact, count, SamplePrecision::Exact);
  sampleBlocks(tex, s, coords, bias, unorm8, count, SamplePrecision::Unorm8Weights);
  const bool linear = s.magFilter == Filter::Linear || s.minFilter != Filter::Nearest;
  for (int i = 0; i < count; ++i) {
    const Vec4v want = sample(tex, s, coords[i], bias);
    for (int c = 0; c < 4; ++c)
      for (int l = 0; l < simd::kLanes; ++l) {
        const float e = want[c][l], g = exact[i][c][l], u = unorm8[i][c][l];
        ASSERT_EQ(std::memcmp(&e, &g, sizeof e), 0) << "Exact block " << i << " channel " << c << " lane " << l;
        const double error = std::fabs(double(u) - double(e)) * 255.0;
        if (!linear) ASSERT_EQ(u, e) << "NEAREST is exact at Unorm8Weights";
        ASSERT_LE(error, 3.0) << "Unorm8Weights block " << i << " channel " << c << " lane " << l;
        stats.maxError = std::max(stats.maxError, error);
        stats.sumError += error;
        ++stats.channels;
      }
  }
}

TEST(TextureSampleBlocks, ExactMatchesSampleAndUnorm8WeightsStaysClose) {
  const Wrap wraps[] = {Wrap::Repeat, Wrap::MirroredRepeat, Wrap::ClampToEdge, Wrap::ClampToBorder, Wrap::Clamp};
  const Filter filters[] = {Filter::Nearest, Filter::Linear, Filter::LinearMipmapNearest, Filter::LinearMipmapLinear};
  uint32_t rng = 7;
  auto random = [&rng](float lo, float hi) {
    rng = rng * 1664525u + 1013904223u;
    return lo + (hi - lo) * float(rng >> 8) / float(1 << 24);
  };
  Stats stats;
  for (const auto& size : {std::pair{64, 32}, std::pair{37, 20}}) {
    for (bool mipmaps : {false, true}) {
      const Texture tex = randomTexture(size.first, size.second, uint32_t(size.first * 7 + mipmaps), mipmaps);
      for (Wrap w : wraps)
        for (Filter minF : filters)
          for (Filter magF : {Filter::Nearest, Filter::Linear}) {
            if (!mipmaps && minF != Filter::Nearest && minF != Filter::Linear) continue;
            SamplerState s;
            s.wrapS = w;
            s.wrapT = w == Wrap::MirroredRepeat ? Wrap::Repeat : w;
            s.minFilter = minF;
            s.magFilter = magF;
            s.borderColor = Vec4{0.25f, 0.5f, 0.75f, 1.0f};
            for (int trial = 0; trial < 6; ++trial) {
              // A span of 5 blocks, each quad with its own footprint (magnified to minified).
              Vec3v coords[5];
              for (Vec3v& c : coords)
                for (int quad = 0; quad < 2; ++quad) {
                  const float s0 = random(-2.0f, 2.0f), t0 = random(-2.0f, 2.0f);
                  const float step = random(0.0f, 4.0f) * random(0.0f, 1.0f) / float(size.first);
                  for (int i = 0; i < 4; ++i) {
                    const int l = quad * 4 + i;
                    c.x.set(l, s0 + step * float(simd::kLaneX[l] & 1));
                    c.y.set(l, t0 + step * float(simd::kLaneY[l]));
                    c.z.set(l, 0.0f);
                  }
                }
              check(tex, s, coords, 5, Float(0.0f), stats);
            }
          }
    }
  }
  EXPECT_GT(stats.channels, 10000);
  EXPECT_LT(stats.sumError / double(stats.channels), 1.0);
  EXPECT_GT(stats.maxError, 0.0);  // the two precisions really differ somewhere
}

TEST(TextureSampleBlocks, Unorm8WeightsHalfwayBetweenBlackAndWhite) {
  Texture tex{TextureType::k2D};
  Image image(Format::RGBA8, 2, 1);
  const uint8_t texels[8] = {0, 0, 0, 0, 255, 255, 255, 255};
  std::memcpy(image.texel(0, 0), texels, sizeof texels);
  tex.setLevel(0, 0, std::move(image));
  SamplerState s;
  s.minFilter = s.magFilter = Filter::Linear;
  s.wrapS = s.wrapT = Wrap::ClampToEdge;
  // s = 0.5 is halfway between the two texel centres (0.25 and 0.75): weight 64 of 128.
  const Vec3v coords{Float(0.5f), Float(0.5f), Float(0.0f)};
  Vec4v out;
  sampleBlocks(tex, s, &coords, Float(0.0f), &out, 1, SamplePrecision::Unorm8Weights);
  for (int c = 0; c < 4; ++c) EXPECT_EQ(out[c][0], 128.0f / 255.0f) << c;  // (255 * 64 + 64) >> 7
}

}  // namespace
}  // namespace glint
