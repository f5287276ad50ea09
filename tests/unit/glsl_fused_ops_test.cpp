// The interpreter's fused operations and fast paths (src/glsl/translate.cpp's fuseProducts,
// src/glsl/execute.cpp): a product fused into its one reader rounds exactly like the two
// instructions it replaces, a product with more readers is left alone, Sin / Cos keep their
// accuracy and hand out-of-range lanes to the library, Floor / Fract are IEEE floor, and a
// Gather's one-register path is taken only when every lane of every block of the span agrees.
// Also the program-shaping passes: loops with a constant trip count are unrolled by the front
// end (long ones stay loops), and temporaries share registers without changing any result.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <set>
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
  EXPECT_EQ(glsl::translateSpirv(r.fragmentSpirv, x), "");
  return x;
}

size_t countOps(const glsl::Executable& x, glsl::Op op) {
  size_t n = 0;
  for (const glsl::Instr& in : x.code) n += in.op == op;
  return n;
}

const glsl::InterfaceVar* findVar(const std::vector<glsl::InterfaceVar>& vars, const std::string& name) {
  for (const glsl::InterfaceVar& v : vars)
    if (v.name == name) return &v;
  return nullptr;
}

// A one-block register file for x with constants, uniforms and input v (lane i, component c).
std::vector<Float> oneBlockFile(const glsl::Executable& x) {
  std::vector<Float> r(x.registerCount, Float(0.0f));
  for (auto [reg, bits] : x.constants) r[reg] = simd::bitcastToFloat(Int(int32_t(bits)));
  for (size_t u = 0; u < x.uniformValues.size(); ++u) r[x.uniformBase + glsl::Reg(u)] = simd::bitcastToFloat(Int(int32_t(x.uniformValues[u])));
  for (const glsl::EdgeCopy& c : x.initCopies) r[c.dst] = r[c.src];
  if (const glsl::InterfaceVar* in = findVar(x.inputs, "v"))
    for (size_t c = 0; c < in->kinds.size(); ++c) {
      Float value;
      for (int i = 0; i < simd::kLanes; ++i) value.set(i, float(int(i * 7 + int(c) * 3) % 11) * 0.731f - 2.9f + float(c) * 0.137f);
      r[in->base + glsl::Reg(c)] = value;
    }
  return r;
}

bool sameBits(float a, float b) { return std::memcmp(&a, &b, sizeof a) == 0; }

TEST(GlslFusedOps, ProductsFuseIntoTheirOneReaderAndRoundLikeThePair) {
  // `precise` keeps glslang from contracting the sums into GLSL.std.450 Fma itself.
  const glsl::Executable x = translateFragment(R"(#version 400 core
in vec4 v;
out vec4 c;
void main() {
  precise float a = v.x * v.y + v.z;
  precise float b = v.y * v.z - v.w;
  precise float d = v.w - v.x * v.z;
  c = vec4(a, b, d, fract(v.x * v.w * 17.31));
}
)");
  EXPECT_EQ(countOps(x, glsl::Op::FFma), 1u);
  EXPECT_EQ(countOps(x, glsl::Op::FMulSub), 1u);
  EXPECT_EQ(countOps(x, glsl::Op::FSubMul), 1u);
  EXPECT_EQ(countOps(x, glsl::Op::FractMul), 1u);
  EXPECT_EQ(countOps(x, glsl::Op::FMul), 1u);  // v.x * v.w, read by the second product
  std::vector<Float> r = oneBlockFile(x);
  const glsl::InterfaceVar* in = findVar(x.inputs, "v");
  const glsl::InterfaceVar* out = findVar(x.outputs, "c");
  ASSERT_TRUE(in && out);
  glsl::execute(x, r.data(), nullptr, Mask::all());
  for (int lane = 0; lane < simd::kLanes; ++lane) {
    float v[4];
    for (int i = 0; i < 4; ++i) v[i] = r[in->base + glsl::Reg(i)][lane];
    volatile float p0 = v[0] * v[1], p1 = v[1] * v[2], p2 = v[0] * v[2], p3 = v[0] * v[3];
    volatile float p4 = p3 * 17.31f;
    const float expected[4] = {p0 + v[2], p1 - v[3], v[3] - p2, p4 - std::floor(p4)};
    for (int i = 0; i < 4; ++i)
      EXPECT_TRUE(sameBits(r[out->base + glsl::Reg(i)][lane], expected[i]))
          << "lane " << lane << " component " << i << ": " << r[out->base + glsl::Reg(i)][lane] << " vs " << expected[i];
  }
}

// a b + c d: the first product folds into the sum (FFma), the second into that FFma (a Dot of
// two components), rounding like the three instructions.
TEST(GlslFusedOps, SumOfTwoProductsIsATwoComponentDot) {
  const glsl::Executable x = translateFragment(R"(#version 400 core
in vec4 v;
out vec4 c;
void main() {
  precise float s = v.x * v.y + v.z * v.w;
  c = vec4(s, 0.0, 0.0, 1.0);
}
)");
  EXPECT_EQ(countOps(x, glsl::Op::Dot), 1u);
  EXPECT_EQ(countOps(x, glsl::Op::FMul) + countOps(x, glsl::Op::FFma) + countOps(x, glsl::Op::FAdd), 0u);
  std::vector<Float> r = oneBlockFile(x);
  const glsl::InterfaceVar* in = findVar(x.inputs, "v");
  const glsl::InterfaceVar* out = findVar(x.outputs, "c");
  ASSERT_TRUE(in && out);
  glsl::execute(x, r.data(), nullptr, Mask::all());
  for (int lane = 0; lane < simd::kLanes; ++lane) {
    float v[4];
    for (int i = 0; i < 4; ++i) v[i] = r[in->base + glsl::Reg(i)][lane];
    volatile float p = v[0] * v[1], q = v[2] * v[3];
    EXPECT_TRUE(sameBits(r[out->base][lane], p + q)) << "lane " << lane;
  }
}

TEST(GlslFusedOps, ProductReadTwiceStaysAMultiply) {
  const glsl::Executable x = translateFragment(R"(#version 400 core
in vec4 v;
out vec4 c;
void main() {
  precise float p = v.x * v.y;
  precise float a = p + v.z;
  precise float b = p - v.w;
  c = vec4(a, b, 0.0, 1.0);
}
)");
  EXPECT_EQ(countOps(x, glsl::Op::FMul), 1u);
  EXPECT_EQ(countOps(x, glsl::Op::FFma) + countOps(x, glsl::Op::FMulSub) + countOps(x, glsl::Op::FSubMul), 0u);
  std::vector<Float> r = oneBlockFile(x);
  const glsl::InterfaceVar* in = findVar(x.inputs, "v");
  const glsl::InterfaceVar* out = findVar(x.outputs, "c");
  ASSERT_TRUE(in && out);
  glsl::execute(x, r.data(), nullptr, Mask::all());
  for (int lane = 0; lane < simd::kLanes; ++lane) {
    float v[4];
    for (int i = 0; i < 4; ++i) v[i] = r[in->base + glsl::Reg(i)][lane];
    volatile float p = v[0] * v[1];
    EXPECT_TRUE(sameBits(r[out->base][lane], p + v[2])) << "lane " << lane;
    EXPECT_TRUE(sameBits(r[out->base + 1][lane], p - v[3])) << "lane " << lane;
  }
}

// A hand-built program: dst = op(a) for register 1 from register 0, one block, no CFG.
std::vector<Float> runUnary(glsl::Op op, const std::vector<Float>& inputs) {
  glsl::Executable x;
  x.registerCount = 2;
  x.code.push_back(glsl::Instr{op, 1, 0, glsl::kNoReg, glsl::kNoReg});
  x.blocks.push_back(glsl::Block{0, 1, glsl::Terminator::Return, glsl::kNoReg, {}});
  std::vector<Float> results;
  for (Float v : inputs) {
    Float r[2] = {v, Float(0.0f)};
    glsl::execute(x, r, nullptr, Mask::all());
    results.push_back(r[1]);
  }
  return results;
}

TEST(GlslFusedOps, SinAndCosStayAccurateAndOutOfRangeLanesTakeTheLibrary) {
  std::vector<Float> inputs;
  std::vector<float> values;
  for (int i = 0; i < 4000; ++i) values.push_back((float(i) - 2000.0f) * 4.0961f);  // |x| <= 8192
  // Beside in-range lanes: beyond the fast range, NaN and infinity go to the library.
  values.insert(values.end(), {70000.5f, -1.0e6f, 3.0e9f, std::numeric_limits<float>::quiet_NaN(), INFINITY, 0.5f, -0.0f, 65536.0f});
  for (size_t i = 0; i < values.size(); i += simd::kLanes) {
    Float v(0.0f);
    for (int lane = 0; lane < simd::kLanes && i + size_t(lane) < values.size(); ++lane) v.set(lane, values[i + size_t(lane)]);
    inputs.push_back(v);
  }
  for (glsl::Op op : {glsl::Op::Sin, glsl::Op::Cos}) {
    const std::vector<Float> out = runUnary(op, inputs);
    for (size_t i = 0; i < values.size(); ++i) {
      const float x = values[i], got = out[i / simd::kLanes][int(i % simd::kLanes)];
      const float want = op == glsl::Op::Sin ? std::sin(x) : std::cos(x);
      if (std::isnan(x) || std::isinf(x)) {
        EXPECT_TRUE(std::isnan(got)) << x;
      } else if (std::fabs(x) > 65536.0f) {
        EXPECT_TRUE(sameBits(got, want)) << "library lane " << x << ": " << got << " vs " << want;
      } else {
        EXPECT_NEAR(got, want, std::fabs(x) <= 8192.0f ? 2e-7 : 1e-6) << "x = " << x;
      }
    }
  }
}

TEST(GlslFusedOps, FloorAndFractAreIeeeFloor) {
  const float values[8] = {-0.0f, -1.5f, 2.75f, -8388609.0f, 16777217.0f, -INFINITY, -0.25f, 1e-30f};
  Float v;
  for (int i = 0; i < 8; ++i) v.set(i, values[i]);
  const Float floors = runUnary(glsl::Op::Floor, {v})[0];
  const Float fracts = runUnary(glsl::Op::Fract, {v})[0];
  for (int i = 0; i < 8; ++i) {
    EXPECT_TRUE(sameBits(floors[i], std::floor(values[i]))) << values[i] << " -> " << floors[i];
    if (!std::isinf(values[i])) {
      EXPECT_TRUE(sameBits(fracts[i], values[i] - std::floor(values[i]))) << values[i] << " -> " << fracts[i];
    }
  }
  EXPECT_TRUE(std::signbit(floors[0]));  // floor(-0) = -0
  EXPECT_EQ(fracts[6], 0.75f);
  const Float nan = runUnary(glsl::Op::Floor, {Float(std::numeric_limits<float>::quiet_NaN())})[0];
  EXPECT_TRUE(std::isnan(nan[0]));
}

// Gather over a span: register 0 holds the index, registers [2, 6) the region; dst = register 1.
// The one-register path must see every lane of every block: an index that differs in one lane
// of one late block must still be read lane by lane.
TEST(GlslFusedOps, GatherReadsOneRegisterOnlyWhenEveryBlockAgrees) {
  glsl::Executable x;
  x.registerCount = 6;
  x.code.push_back(glsl::Instr{glsl::Op::Gather, 1, 0, 2, 4});
  x.blocks.push_back(glsl::Block{0, 1, glsl::Terminator::Return, glsl::kNoReg, {}});
  const uint32_t stride = glsl::kMaxBlocks, n = glsl::kMaxBlocks;
  for (int odd = 0; odd < 2; ++odd) {
    std::vector<Float> r(size_t(x.registerCount) * stride, Float(0.0f));
    for (uint32_t k = 0; k < n; ++k) {
      Int index(2);
      if (odd && k == 13) index.set(5, 0);
      r[0 * stride + k] = simd::bitcastToFloat(index);
      for (uint32_t e = 0; e < 4; ++e) r[(2 + e) * stride + k] = Float(float(e * 100 + k));
    }
    Mask initial[glsl::kMaxBlocks], killed[glsl::kMaxBlocks];
    for (uint32_t k = 0; k < n; ++k) initial[k] = Mask::all();
    glsl::execute(x, r.data(), stride, n, nullptr, initial, killed);
    for (uint32_t k = 0; k < n; ++k)
      for (int lane = 0; lane < simd::kLanes; ++lane) {
        const int element = odd && k == 13 && lane == 5 ? 0 : 2;
        EXPECT_EQ(r[1 * stride + k][lane], float(uint32_t(element) * 100 + k)) << "odd " << odd << " block " << k << " lane " << lane;
      }
  }
}

float inputLane(int lane, int c) { return float(int(lane * 7 + c * 3) % 11) * 0.731f - 2.9f + float(c) * 0.137f; }

TEST(GlslFusedOps, ConstantTripLoopsUnrollAndLongLoopsStayLoops) {
  const glsl::Executable x = translateFragment(R"(#version 400 core
in vec4 v;
out vec4 c;
void main() {
  precise float s = 0.0;
  for (int i = 0; i < 3; ++i) s = s * v.x + v[i];
  c = vec4(s, 0.0, 0.0, 1.0);
}
)");
  EXPECT_EQ(x.blocks.size(), 1u);  // no loop left: one straight-line block
  EXPECT_EQ(countOps(x, glsl::Op::Gather), 0u);
  std::vector<Float> r = oneBlockFile(x);
  const glsl::InterfaceVar* out = findVar(x.outputs, "c");
  ASSERT_TRUE(out);
  glsl::execute(x, r.data(), nullptr, Mask::all());
  for (int lane = 0; lane < simd::kLanes; ++lane) {
    volatile float s = 0.0f;
    for (int i = 0; i < 3; ++i) {
      volatile float p = s * inputLane(lane, 0);
      s = p + inputLane(lane, i);
    }
    EXPECT_TRUE(sameBits(r[out->base][lane], s)) << "lane " << lane;
  }

  const glsl::Executable rolled = translateFragment(R"(#version 400 core
in vec4 v;
out vec4 c;
void main() {
  precise float s = 0.0;
  for (int i = 0; i < 5000; ++i) s = s * 0.5 + v.x;
  c = vec4(s, 0.0, 0.0, 1.0);
}
)");
  EXPECT_GT(rolled.blocks.size(), 1u);
  EXPECT_LT(rolled.code.size(), 100u);
  std::vector<Float> q = oneBlockFile(rolled);
  const glsl::InterfaceVar* rolledOut = findVar(rolled.outputs, "c");
  ASSERT_TRUE(rolledOut);
  glsl::execute(rolled, q.data(), nullptr, Mask::all());
  for (int lane = 0; lane < simd::kLanes; ++lane) {
    volatile float s = 0.0f;
    for (int i = 0; i < 5000; ++i) {
      volatile float p = s * 0.5f;
      s = p + inputLane(lane, 0);
    }
    EXPECT_TRUE(sameBits(q[rolledOut->base][lane], s)) << "lane " << lane;
  }
}

// Temporaries of a loop body and of both sides of a branch share registers; lanes leave the
// loop after different trip counts, so the masked writes into reused registers are exercised.
TEST(GlslFusedOps, TemporariesShareRegistersAndResultsStayExact) {
  const glsl::Executable x = translateFragment(R"(#version 400 core
in vec4 v;
out vec4 c;
void main() {
  precise vec4 acc = vec4(0.0);
  int n = int(v.w + 3.0);
  for (int i = 0; i < n; ++i) {
    precise vec4 t = v * float(i) + v.yzwx;
    precise vec4 u = t * t - v;
    acc += u * 0.25;
  }
  if (v.x > 0.0) acc = acc * v.y - v.z;
  else acc = acc + v * v;
  c = acc;
}
)");
  std::set<glsl::Reg> written;
  size_t writes = 0;
  for (const glsl::Instr& in : x.code)
    if (in.op != glsl::Op::Dot && in.op != glsl::Op::Normalize && in.dst != glsl::kNoReg) {
      written.insert(in.dst);
      ++writes;
    }
  EXPECT_LT(written.size(), writes) << "temporaries did not share registers";  // one register per value without the pass
  std::vector<Float> r = oneBlockFile(x);
  const glsl::InterfaceVar* out = findVar(x.outputs, "c");
  ASSERT_TRUE(out);
  glsl::execute(x, r.data(), nullptr, Mask::all());
  for (int lane = 0; lane < simd::kLanes; ++lane) {
    float v[4];
    for (int i = 0; i < 4; ++i) v[i] = inputLane(lane, i);
    volatile float acc[4] = {0.0f, 0.0f, 0.0f, 0.0f};
    const int n = int(v[3] + 3.0f);
    for (int i = 0; i < n; ++i)
      for (int e = 0; e < 4; ++e) {
        volatile float p = v[e] * float(i);
        volatile float t = p + v[(e + 1) % 4];
        volatile float tt = t * t;
        volatile float u = tt - v[e];
        volatile float q = u * 0.25f;
        acc[e] = acc[e] + q;
      }
    for (int e = 0; e < 4; ++e) {
      volatile float p = v[0] > 0.0f ? acc[e] * v[1] : v[e] * v[e];
      const float expected = v[0] > 0.0f ? p - v[2] : acc[e] + p;
      EXPECT_TRUE(sameBits(r[out->base + glsl::Reg(e)][lane], expected))
          << "lane " << lane << " component " << e << ": " << r[out->base + glsl::Reg(e)][lane] << " vs " << expected;
    }
  }
}

}  // namespace
}  // namespace glint
