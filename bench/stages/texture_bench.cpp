// Stage benchmark: texture sampling throughput (samples, i.e. filtered texel lookups, per second)
// on the paths fill benchmarks hit: bilinear RGBA8 magnified, trilinear RGBA8 minified, nearest.
// Each iteration samples one 64x32-pixel screen region block by block, as a fragment shader would.
#include <benchmark/benchmark.h>

#include <cstdint>

#include "glint/texture.h"

namespace glint {
namespace {

constexpr int kRegionWidth = 64, kRegionHeight = 32;

Texture noiseTexture(int size) {
  Texture t(TextureType::k2D, Format::RGBA8, size, size, 1, 1);
  uint32_t state = 12345;
  Image& img = t.level(0);
  for (size_t i = 0; i < img.sizeBytes(); ++i) {
    state = state * 1664525u + 1013904223u;
    img.data()[i] = uint8_t(state >> 24);
  }
  t.touch();
  t.generateMipmaps();
  return t;
}

// Samples the region with texture coordinates stepping `texelsPerPixel` texels per pixel.
void sampleRegion(benchmark::State& state, const Texture& tex, const SamplerState& sampler, float texelsPerPixel) {
  const float step = texelsPerPixel / float(tex.width());
  simd::Float laneX, laneY;
  for (int l = 0; l < simd::kLanes; ++l) {
    laneX.set(l, float(simd::kLaneX[l]) + 0.5f);
    laneY.set(l, float(simd::kLaneY[l]) + 0.5f);
  }
  float offset = 0.0f;
  for (auto _ : state) {
    for (int y = 0; y < kRegionHeight; y += simd::kBlockHeight)
      for (int x = 0; x < kRegionWidth; x += simd::kBlockWidth) {
        Vec3v coords{(laneX + float(x)) * step + offset, (laneY + float(y)) * step + 0.5f * offset, simd::Float(0.0f)};
        Vec4v c = sample(tex, sampler, coords);
        benchmark::DoNotOptimize(c);
      }
    offset += 0.013f;  // move a little each pass so no two passes read exactly the same texels
  }
  state.SetItemsProcessed(int64_t(state.iterations()) * kRegionWidth * kRegionHeight);
}

SamplerState makeSampler(Filter min, Filter mag, Wrap wrap) {
  SamplerState s;
  s.minFilter = min;
  s.magFilter = mag;
  s.wrapS = s.wrapT = wrap;
  return s;
}

void BM_Bilinear2D_RGBA8_Magnified_Repeat(benchmark::State& state) {
  Texture tex = noiseTexture(256);
  sampleRegion(state, tex, makeSampler(Filter::LinearMipmapLinear, Filter::Linear, Wrap::Repeat), 0.37f);
}
BENCHMARK(BM_Bilinear2D_RGBA8_Magnified_Repeat);

void BM_Bilinear2D_RGBA8_Magnified_ClampToEdge(benchmark::State& state) {
  Texture tex = noiseTexture(256);
  sampleRegion(state, tex, makeSampler(Filter::LinearMipmapLinear, Filter::Linear, Wrap::ClampToEdge), 0.37f);
}
BENCHMARK(BM_Bilinear2D_RGBA8_Magnified_ClampToEdge);

void BM_Bilinear2D_RGBA8_NoMipmaps(benchmark::State& state) {
  Texture tex = noiseTexture(256);
  sampleRegion(state, tex, makeSampler(Filter::Linear, Filter::Linear, Wrap::Repeat), 0.37f);
}
BENCHMARK(BM_Bilinear2D_RGBA8_NoMipmaps);

void BM_Trilinear2D_RGBA8_Minified(benchmark::State& state) {
  Texture tex = noiseTexture(512);
  sampleRegion(state, tex, makeSampler(Filter::LinearMipmapLinear, Filter::Linear, Wrap::Repeat), 2.7f);
}
BENCHMARK(BM_Trilinear2D_RGBA8_Minified);

void BM_LinearMipmapNearest2D_RGBA8_Minified(benchmark::State& state) {
  Texture tex = noiseTexture(512);
  sampleRegion(state, tex, makeSampler(Filter::LinearMipmapNearest, Filter::Linear, Wrap::Repeat), 2.7f);
}
BENCHMARK(BM_LinearMipmapNearest2D_RGBA8_Minified);

void BM_Nearest2D_RGBA8(benchmark::State& state) {
  Texture tex = noiseTexture(256);
  sampleRegion(state, tex, makeSampler(Filter::Nearest, Filter::Nearest, Wrap::Repeat), 0.8f);
}
BENCHMARK(BM_Nearest2D_RGBA8);

}  // namespace
}  // namespace glint
