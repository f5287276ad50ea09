// The interpreter's span execution (src/glsl/execute.h): running n blocks at once, each
// instruction over all of them, must leave every block's registers and discard mask exactly as
// running that block on its own does, whatever the blocks' control flow (branches taken by some
// lanes of some blocks, loops of different trip counts, discard, switch, dynamic indexing,
// texture lookups). Shaders go through the real front end and translator.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

#include "glsl/execute.h"
#include "glsl/front_end.h"
#include "glsl/translate.h"

namespace glint {
namespace {

using simd::Float;
using simd::Int;
using simd::Mask;

constexpr const char* kVertex = "#version 330 core\nlayout(location = 0) in vec4 p;\nout vec4 v;\nvoid main() { v = p; gl_Position = p; }\n";

glsl::Executable translateFragment(const std::string& fragment) {
  glsl::FrontEndResult r = glsl::compileToSpirv(kVertex, fragment);
  EXPECT_TRUE(r.ok) << r.log;
  glsl::Executable x;
  const std::string error = glsl::translateSpirv(r.fragmentSpirv, x);
  EXPECT_EQ(error, "");
  return x;
}

// A register file of `stride` blocks for x, set up as program.cpp does (constants, uniforms,
// cleared variables), with input v (vec4) of block k, lane i, component c = a value that differs
// per block, lane and component.
std::vector<Float> registerFile(const glsl::Executable& x, uint32_t stride) {
  std::vector<Float> r(size_t(x.registerCount) * stride, Float(0.0f));
  auto at = [&](glsl::Reg g, uint32_t k) -> Float& { return r[size_t(g) * stride + k]; };
  for (uint32_t k = 0; k < stride; ++k) {
    for (auto [reg, bits] : x.constants) at(reg, k) = simd::bitcastToFloat(Int(int32_t(bits)));
    for (size_t u = 0; u < x.uniformValues.size(); ++u) at(x.uniformBase + glsl::Reg(u), k) = simd::bitcastToFloat(Int(int32_t(x.uniformValues[u])));
    for (const glsl::EdgeCopy& c : x.initCopies) at(c.dst, k) = at(c.src, k);
    for (const glsl::InterfaceVar& in : x.inputs) {
      if (in.name != "v") continue;
      for (size_t c = 0; c < in.kinds.size(); ++c) {
        Float value;
        for (int i = 0; i < simd::kLanes; ++i) value.set(i, float((k * 37 + uint32_t(i) * 11 + uint32_t(c) * 5) % 23) * 0.37f - 3.0f);
        at(in.base + glsl::Reg(c), k) = value;
      }
    }
  }
  return r;
}

bool sameBits(Float a, Float b) {
  for (int i = 0; i < simd::kLanes; ++i) {
    const float x = a[i], y = b[i];
    if (std::memcmp(&x, &y, sizeof x) != 0) return false;
  }
  return true;
}

// Runs blocks [0, n) of a fresh file together, and each block alone in a file of its own, and
// compares every register of every block and the discard masks.
void expectSpanMatchesBlocks(const std::string& fragment, uint32_t n, const glsl::SlotBinding* slots = nullptr) {
  const glsl::Executable x = translateFragment(fragment);
  ASSERT_GT(x.code.size(), 0u);
  const uint32_t stride = glsl::kMaxBlocks;
  std::vector<Float> span = registerFile(x, stride);
  Mask initial[glsl::kMaxBlocks], killed[glsl::kMaxBlocks];
  for (uint32_t k = 0; k < n; ++k) initial[k] = Mask::all();
  glsl::execute(x, span.data(), stride, n, slots, initial, killed);
  for (uint32_t k = 0; k < n; ++k) {
    // Block k alone: copy its column of the initial file into a one-block file.
    const std::vector<Float> start = registerFile(x, stride);
    std::vector<Float> one(x.registerCount);
    for (glsl::Reg g = 0; g < x.registerCount; ++g) one[g] = start[size_t(g) * stride + k];
    const Mask alone = glsl::execute(x, one.data(), slots, Mask::all());
    for (int i = 0; i < simd::kLanes; ++i) EXPECT_EQ(alone[i], killed[k][i]) << "block " << k << " lane " << i;
    for (glsl::Reg g = 0; g < x.registerCount; ++g)
      ASSERT_TRUE(sameBits(one[g], span[size_t(g) * stride + k])) << "register " << g << " of block " << k;
  }
}

TEST(GlslExecute, StraightLineSpanMatchesSingleBlocks) {
  expectSpanMatchesBlocks(R"(#version 330 core
in vec4 v;
out vec4 c;
void main() {
  vec3 n = normalize(v.xyz + vec3(0.1, 0.2, 3.5));
  vec3 l = normalize(vec3(1.0, 2.0, 3.0) - v.xyz);
  float d = max(dot(n, l), 0.0);
  c = vec4(d, pow(max(dot(reflect(-l, n), vec3(0.0, 0.0, 1.0)), 0.0), 8.0), fract(sin(v.w) * 43758.5453), 1.0);
}
)",
                          16);
}

TEST(GlslExecute, DivergentBranchesLoopsAndDiscardMatchSingleBlocks) {
  expectSpanMatchesBlocks(R"(#version 330 core
in vec4 v;
out vec4 c;
void main() {
  float s = 0.0;
  int trips = int(abs(v.x) * 2.0);
  for (int i = 0; i < 10; ++i) {
    if (i >= trips) break;
    if (mod(float(i), 3.0) == 1.0) continue;
    s += v.y * float(i);
  }
  if (v.z > 1.0) {
    s = -s;
  } else if (v.z < -1.5) {
    discard;
  }
  switch (int(v.w) & 3) {
    case 0: s += 1.0; break;
    case 1: s *= 2.0; break;
    default: s -= 0.5; break;
  }
  c = vec4(s, float(trips), v.z, 1.0);
}
)",
                          13);
}

TEST(GlslExecute, DynamicIndexingMatchesSingleBlocks) {
  expectSpanMatchesBlocks(R"(#version 330 core
in vec4 v;
out vec4 c;
void main() {
  float a[6];
  for (int i = 0; i < 6; ++i) a[i] = v.x * float(i) + v.y;
  int j = int(abs(v.z)) % 6;
  a[j] = v.w;
  c = vec4(a[int(abs(v.w)) % 6], a[j], a[(j + 1) % 6], 1.0);
}
)",
                          7);
}

TEST(GlslExecute, TextureLookupsMatchSingleBlocks) {
  Texture texture(TextureType::k2D);
  Image image(Format::RGBA8, 16, 16);
  for (int y = 0; y < 16; ++y)
    for (int x = 0; x < 16; ++x)
      for (int ch = 0; ch < 4; ++ch) image.texel(x, y)[ch] = uint8_t((x * 16 + y * 7 + ch * 50) & 255);
  texture.setLevel(0, 0, std::move(image));
  texture.generateMipmaps();
  glsl::SlotBinding slot;
  slot.texture = &texture;
  slot.sampler.minFilter = Filter::LinearMipmapLinear;
  expectSpanMatchesBlocks(R"(#version 330 core
in vec4 v;
out vec4 c;
uniform sampler2D t;
void main() {
  vec4 a = texture(t, v.xy * 0.13);
  vec4 b = v.z > 0.0 ? textureLod(t, v.yz * 0.07, 1.0) : vec4(0.5);
  c = a * 0.5 + b;
}
)",
                          11, &slot);
}

// dot(), matrix x vector and matrix x matrix become one Dot instruction per result component,
// which rounds exactly like the multiply-then-add sequence it replaces: a0*b0, then a1*b1 + s, ...
TEST(GlslExecute, DotProductsAreOneInstructionAndRoundLikeMultiplyAdd) {
  const glsl::Executable x = translateFragment(R"(#version 330 core
in vec4 v;
out vec4 c;
uniform mat3 m;
void main() {
  vec3 mv = m * v.xyz;
  c = vec4(dot(v.xyz, v.yzw), dot(v, v.wzyx), mv.y, dot(v.xy, v.zw));
}
)");
  size_t dots = 0, multiplyAdds = 0;
  for (const glsl::Instr& in : x.code) {
    dots += in.op == glsl::Op::Dot;
    multiplyAdds += in.op == glsl::Op::FFma;
  }
  EXPECT_EQ(dots, 6u);  // three dot() calls and three rows of m * v (GLSL folds nothing here)
  EXPECT_EQ(multiplyAdds, 0u);
  std::vector<Float> r = registerFile(x, 1);
  const glsl::InterfaceVar* in = nullptr;
  const glsl::InterfaceVar* out = nullptr;
  for (const glsl::InterfaceVar& var : x.inputs)
    if (var.name == "v") in = &var;
  for (const glsl::InterfaceVar& var : x.outputs)
    if (var.name == "c") out = &var;
  ASSERT_TRUE(in && out);
  glsl::execute(x, r.data(), nullptr, Mask::all());
  for (int lane = 0; lane < simd::kLanes; ++lane) {
    float v[4];
    for (int i = 0; i < 4; ++i) v[i] = r[in->base + glsl::Reg(i)][lane];
    volatile float s = v[0] * v[1];
    s = v[1] * v[2] + s;
    s = v[2] * v[3] + s;
    EXPECT_EQ(r[out->base][lane], s) << "lane " << lane;
    volatile float t = v[0] * v[3];
    t = v[1] * v[2] + t;
    t = v[2] * v[1] + t;
    t = v[3] * v[0] + t;
    EXPECT_EQ(r[out->base + 1][lane], t) << "lane " << lane;
    volatile float u = v[0] * v[2];
    u = v[1] * v[3] + u;
    EXPECT_EQ(r[out->base + 3][lane], u) << "lane " << lane;
  }
}

// normalize() of a vector is one Normalize instruction, rounding like Dot, 1 / sqrt and a
// multiply per component done one by one.
TEST(GlslExecute, NormalizeIsOneInstructionAndRoundsLikeItsSteps) {
  const glsl::Executable x = translateFragment(R"(#version 330 core
in vec4 v;
out vec4 c;
void main() { c = vec4(normalize(v.xyz), 1.0); }
)");
  size_t normalizes = 0, others = 0;
  for (const glsl::Instr& in : x.code) {
    normalizes += in.op == glsl::Op::Normalize;
    others += in.op == glsl::Op::Dot || in.op == glsl::Op::InverseSqrt || in.op == glsl::Op::FMul;
  }
  EXPECT_EQ(normalizes, 1u);
  EXPECT_EQ(others, 0u);
  std::vector<Float> r = registerFile(x, 1);
  const glsl::InterfaceVar* in = nullptr;
  const glsl::InterfaceVar* out = nullptr;
  for (const glsl::InterfaceVar& var : x.inputs)
    if (var.name == "v") in = &var;
  for (const glsl::InterfaceVar& var : x.outputs)
    if (var.name == "c") out = &var;
  ASSERT_TRUE(in && out);
  glsl::execute(x, r.data(), nullptr, Mask::all());
  for (int lane = 0; lane < simd::kLanes; ++lane) {
    float v[3];
    for (int i = 0; i < 3; ++i) v[i] = r[in->base + glsl::Reg(i)][lane];
    volatile float s = v[0] * v[0];
    s = v[1] * v[1] + s;
    s = v[2] * v[2] + s;
    volatile float root = std::sqrt(s);
    volatile float inv = 1.0f / root;
    for (int i = 0; i < 3; ++i) EXPECT_EQ(r[out->base + glsl::Reg(i)][lane], v[i] * inv) << "lane " << lane << " component " << i;
  }
}

}  // namespace
}  // namespace glint
