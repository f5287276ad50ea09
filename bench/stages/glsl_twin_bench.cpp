// GLSL vs C++ for the glsl-* bench scenes: the full-screen fragment shaders of
// bench/scenes/glsl_shaders.h (Phong, value noise, texture-heavy) compiled from GLSL and run by
// glint's interpreter, and the same shaders written by hand as C++ shaders against glint's pipeline
// API (the C++ twins below). Both render a full-screen quad through the same device with one worker
// thread (timed in real time: the device's worker thread does the work); the Mpix/s ratio of a
// pair is what the interpreter costs for that shader (issue 8: a GLSL shader is to stay within 3x
// of its C++ twin). Run: build/bin/glint_stage_bench --benchmark_filter=Twin. The noise twin calls
// simd::sin, glint's per-lane libm sine, where the interpreter has its own 8-lane polynomial; that
// is why GLSL wins there.
#include <benchmark/benchmark.h>

#include <array>
#include <cstdint>
#include <memory>
#include <vector>

#include "../scenes/glsl_shaders.h"
#include "glint/glsl.h"
#include "support/render.h"

namespace glint {
namespace {

using simd::Float;

constexpr int kWidth = 640, kHeight = 360;

// Attribute 0 is the position, attribute 1 (test::Vertex's colour slot) carries uv.
constexpr const char* kTwinVertex = R"(#version 110
attribute vec4 pos;
attribute vec4 tc;
varying vec2 uv;
void main() { uv = tc.xy; gl_Position = pos; }
)";

std::vector<test::Vertex> fullscreen() {
  auto v = [](float x, float y, float s, float t) { return test::Vertex{x, y, 0.0f, 1.0f, s, t, 0.0f, 1.0f}; };
  const test::Vertex a = v(-1, -1, 0, 0), b = v(1, -1, 1, 0), c = v(1, 1, 1, 1), d = v(-1, 1, 0, 1);
  return {a, b, c, a, c, d};
}

struct Uv {
  Float u, v;
};

// The C++ twins keep their shaders and the Program that points at them together.
struct CppTwin {
  std::unique_ptr<VertexShader> vs;
  std::unique_ptr<FragmentShader> fs;
  Program program;
};

template <class F>
CppTwin makeTwin(F fragment) {
  CppTwin t;
  t.vs = makeVertexShader([](const VertexInput& in, VertexOutput& out) {
    out.position = in.attributes[0];
    Uv& uv = varyingsOf<Uv>(out);
    uv.u = in.attributes[1].x;
    uv.v = in.attributes[1].y;
  });
  t.fs = makeFragmentShader(std::move(fragment));
  t.program.vertex = t.vs.get();
  t.program.fragment = t.fs.get();
  t.program.attributeMask = 0b11;
  t.program.varyingCount = varyingCountOf<Uv>();
  return t;
}

Vec3v normalize3(Vec3v v) {
  const Float inv = Float(1.0f) / simd::sqrt(v.x * v.x + v.y * v.y + v.z * v.z);
  return Vec3v(v.x * inv, v.y * inv, v.z * inv);
}
Float dot3(Vec3v a, Vec3v b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
Float mix(Float a, Float b, Float t) { return a * (Float(1.0f) - t) + b * t; }

constexpr float kLightPos[6] = {-0.6f, 0.7f, 1.2f, 0.8f, -0.3f, 0.9f};
constexpr float kLightColor[6] = {1.0f, 0.9f, 0.8f, 0.4f, 0.5f, 0.9f};
constexpr float kShininess = 24.0f;
constexpr float kTime = 0.35f;

CppTwin phongTwin() {
  return makeTwin([](const FragmentInput& in, FragmentOutput& out) {
    const Uv& uv = varyingsOf<Uv>(in);
    const Float cx = simd::fract(uv.u * 8.0f) - 0.5f, cy = simd::fract(uv.v * 4.5f) - 0.5f;
    const Float r2 = cx * cx + cy * cy;
    const Float bump = simd::select(simd::lessThan(Float(0.2f), r2), Float(0.0f), Float(1.6f));
    const Vec3v n = normalize3(Vec3v(cx * bump, cy * bump, Float(0.6f)));
    const Vec3v p(uv.u * 2.0f - 1.0f, uv.v * 2.0f - 1.0f, Float(0.0f));
    Vec3v color(Float(0.05f), Float(0.05f), Float(0.08f));
    for (int i = 0; i < 2; ++i) {
      const float* lp = kLightPos + 3 * i;
      const float* lc = kLightColor + 3 * i;
      const Vec3v l = normalize3(Vec3v(Float(lp[0]) - p.x, Float(lp[1]) - p.y, Float(lp[2]) - p.z));
      const Float nl = dot3(n, l);
      const Float d = simd::max(nl, Float(0.0f));
      // reflect(-l, n).z = -l.z + 2 dot(n, l) n.z; v = (0, 0, 1).
      const Float s = simd::pow(simd::max(nl * 2.0f * n.z - l.z, Float(0.0f)), Float(kShininess));
      color.x = color.x + lc[0] * (0.7f * d + 0.6f * s);
      color.y = color.y + lc[1] * (0.45f * d + 0.6f * s);
      color.z = color.z + lc[2] * (0.3f * d + 0.6f * s);
    }
    out.color[0] = Vec4v(color.x, color.y, color.z, Float(1.0f));
  });
}

Float hash(Float x, Float y, Float z) { return simd::fract(simd::sin(x * 127.1f + y * 311.7f + z * 74.7f) * 43758.5453f); }

Float noise(Float px, Float py, Float pz) {
  const Float ix = simd::floor(px), iy = simd::floor(py), iz = simd::floor(pz);
  Float fx = px - ix, fy = py - iy, fz = pz - iz;
  fx = fx * fx * (Float(3.0f) - 2.0f * fx);
  fy = fy * fy * (Float(3.0f) - 2.0f * fy);
  fz = fz * fz * (Float(3.0f) - 2.0f * fz);
  auto h = [&](float dx, float dy, float dz) { return hash(ix + dx, iy + dy, iz + dz); };
  const Float a = mix(mix(h(0, 0, 0), h(1, 0, 0), fx), mix(h(0, 1, 0), h(1, 1, 0), fx), fy);
  const Float b = mix(mix(h(0, 0, 1), h(1, 0, 1), fx), mix(h(0, 1, 1), h(1, 1, 1), fx), fy);
  return mix(a, b, fz);
}

CppTwin noiseTwin() {
  return makeTwin([](const FragmentInput& in, FragmentOutput& out) {
    const Uv& uv = varyingsOf<Uv>(in);
    Float px = uv.u * 6.0f, py = uv.v * 3.4f, pz(kTime);
    Float sum(0.0f);
    float amplitude = 0.5f;
    for (int o = 0; o < 4; ++o) {
      sum = sum + amplitude * noise(px, py, pz);
      px = px * 2.03f, py = py * 2.03f, pz = pz * 2.03f;
      amplitude *= 0.5f;
    }
    const Float marble = 0.5f + 0.5f * simd::sin(uv.u * 20.0f + sum * 8.0f);
    out.color[0] = Vec4v(mix(Float(0.15f), Float(0.95f), marble), mix(Float(0.1f), Float(0.9f), marble),
                         mix(Float(0.25f), Float(0.8f), marble), Float(1.0f));
  });
}

struct Textures {
  Texture albedo, detail;
  SamplerState sampler;
};

Texture checker(int size, int checks, uint32_t seed) {
  Image image(Format::RGBA8, size, size);
  const int cell = size / checks;
  for (int y = 0; y < size; ++y)
    for (int x = 0; x < size; ++x) {
      seed = seed * 1664525u + 1013904223u;
      const int noise = int(seed >> 24) % 48;
      const bool dark = (x / cell + y / cell) % 2 == 0;
      uint8_t* t = image.texel(x, y);
      t[0] = uint8_t(dark ? 40 + noise : 200 + noise / 2);
      t[1] = uint8_t(dark ? 60 + noise : 170 + noise / 2);
      t[2] = uint8_t(dark ? 110 + noise : 90 + noise / 2);
      t[3] = 255;
    }
  Texture texture(TextureType::k2D);
  texture.setLevel(0, 0, std::move(image));
  texture.generateMipmaps();
  return texture;
}

const Textures& textures() {
  static const Textures t = [] {
    Textures r{checker(512, 16, 5), checker(256, 8, 9), SamplerState{}};
    r.sampler.minFilter = Filter::LinearMipmapLinear;
    r.sampler.magFilter = Filter::Linear;
    return r;
  }();
  return t;
}

CppTwin textureTwin() {
  return makeTwin([](const FragmentInput& in, FragmentOutput& out) {
    const Textures& t = textures();
    const Uv& uv = varyingsOf<Uv>(in);
    const Float zero(0.0f);
    const Vec4v offset = sample(t.detail, t.sampler, Vec3v(uv.u * 3.0f, uv.v * 3.0f, zero));
    const Float bu = uv.u * 2.0f + (offset.x - 0.5f) * 0.05f, bv = uv.v * 2.0f + (offset.y - 0.5f) * 0.05f;
    Vec4v sum(zero, zero, zero, zero);
    for (int i = 0; i < 6; ++i) {
      const Vec4v s = sample(t.albedo, t.sampler, Vec3v(bu + float(i) * 0.0021f, bv + float(i) * 0.0013f, zero));
      for (int c = 0; c < 4; ++c) sum[c] = sum[c] + s[c];
    }
    const Vec4v d = sample(t.detail, t.sampler, Vec3v(uv.u * 7.0f + sum.x * 0.01f, uv.v * 7.0f + sum.y * 0.01f, zero));
    Vec4v color;
    for (int c = 0; c < 4; ++c) color[c] = sum[c] / 6.0f * (0.6f + 0.8f * d[c]);
    out.color[0] = color;
  });
}

void drawLoop(benchmark::State& state, const Program& program) {
  test::Harness h(kWidth, kHeight, Format::RGBA8, Format::Depth24, 1);
  const std::vector<test::Vertex> quad = fullscreen();
  for (auto _ : state) {
    h.draw(Primitive::Triangles, quad, program);
    h.flush();
  }
  state.counters["Mpix/s"] = benchmark::Counter(double(state.iterations()) * kWidth * kHeight * 1e-6, benchmark::Counter::kIsRate);
}

void runGlsl(benchmark::State& state, const char* fragment) {
  glsl::CompileOptions options;
  options.attributeLocations = {{"pos", 0}, {"tc", 1}};
  glsl::CompileResult r = glsl::Program::compile(kTwinVertex, fragment, options);
  if (!r.ok()) {
    state.SkipWithError(r.log.c_str());
    return;
  }
  glsl::Program& p = *r.program;
  p.setUniform("lightPos", std::span<const float>(kLightPos));
  p.setUniform("lightColor", std::span<const float>(kLightColor));
  p.setUniform("shininess", kShininess);
  p.setUniform("time", kTime);
  p.bindTexture(0, &textures().albedo, textures().sampler);
  p.bindTexture(1, &textures().detail, textures().sampler);
  p.setUniform("albedo", int32_t(0));
  p.setUniform("detail", int32_t(1));
  state.counters["instructions"] = double(p.instructionCount(glsl::Stage::Fragment));
  drawLoop(state, p.program());
}

void BM_TwinPhongCpp(benchmark::State& state) { drawLoop(state, phongTwin().program); }
void BM_TwinPhongGlsl(benchmark::State& state) { runGlsl(state, bench::kPhongFragment); }
void BM_TwinNoiseCpp(benchmark::State& state) { drawLoop(state, noiseTwin().program); }
void BM_TwinNoiseGlsl(benchmark::State& state) { runGlsl(state, bench::kNoiseFragment); }
void BM_TwinTextureCpp(benchmark::State& state) { drawLoop(state, textureTwin().program); }
void BM_TwinTextureGlsl(benchmark::State& state) { runGlsl(state, bench::kTextureFragment); }
BENCHMARK(BM_TwinPhongCpp)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_TwinPhongGlsl)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_TwinNoiseCpp)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_TwinNoiseGlsl)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_TwinTextureCpp)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_TwinTextureGlsl)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
}  // namespace glint
