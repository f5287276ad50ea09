// Uniform blocks in glsl::Program (include/glint/glsl.h, src/glsl/translate.cpp): the std140
// layout GL 3.1 section 2.11.4 defines (offsets, array and matrix strides, row_major), shared
// blocks laid out as std140 too, arrays of blocks as one block per element, and
// setUniformBlock loading members from buffer bytes laid out that way.
#include <gtest/gtest.h>

#include <cstring>
#include <vector>

#include "glsl/glsl_harness.h"

namespace glint {
namespace {

using test::compileOrFail;

const glsl::ActiveUniform* find(const std::vector<glsl::ActiveUniform>& list, const std::string& name) {
  for (const glsl::ActiveUniform& u : list)
    if (u.name == name) return &u;
  return nullptr;
}

constexpr const char* kFragment = "#version 330 core\nout vec4 o;\nvoid main() { o = vec4(1.0); }\n";

TEST(GlslUniformBlocks, Std140OffsetsStridesAndRowMajor) {
  auto p = compileOrFail(
      "#version 330 core\n"
      "struct S { vec2 p; float q; };\n"
      "layout(std140) uniform B { float f; vec3 v; mat3 m; vec2 a[3]; S s; layout(row_major) mat2x3 r; int i; };\n"
      "void main() { gl_Position = vec4(f + v + m[1] + vec3(a[2], s.q) + r[1] + float(i), 1.0) + vec4(s.p, 0.0, 0.0); }\n",
      kFragment);
  ASSERT_TRUE(p);
  const std::vector<glsl::ActiveUniformBlock> blocks = p->uniformBlocks();
  ASSERT_EQ(blocks.size(), 1u);
  EXPECT_EQ(blocks[0].name, "B");
  const std::vector<glsl::ActiveUniform> u = p->activeUniforms();
  struct Want {
    const char* name;
    int offset, arrayStride, matrixStride;
    bool rowMajor;
  };
  // f 0; v 16 (vec3 aligns to 16); m 32 (3 columns of 16); a 80 (stride 16); s.p 128, s.q 136;
  // r 144 (3 rows of 16, row-major); i 192; size 208 (rounded up to 16).
  const Want wants[] = {{"f", 0, 0, 0, false},     {"v", 16, 0, 0, false},   {"m", 32, 0, 16, false}, {"a", 80, 16, 0, false},
                        {"s.p", 128, 0, 0, false}, {"s.q", 136, 0, 0, false}, {"r", 144, 0, 16, true}, {"i", 192, 0, 0, false}};
  for (const Want& w : wants) {
    const glsl::ActiveUniform* a = find(u, w.name);
    ASSERT_NE(a, nullptr) << w.name;
    EXPECT_EQ(a->block, 0) << w.name;
    EXPECT_EQ(a->offset, w.offset) << w.name;
    EXPECT_EQ(a->arrayStride, w.arrayStride) << w.name;
    EXPECT_EQ(a->matrixStride, w.matrixStride) << w.name;
    EXPECT_EQ(a->rowMajor, w.rowMajor) << w.name;
  }
  EXPECT_EQ(blocks[0].dataSize, 208);
}

TEST(GlslUniformBlocks, SharedBlocksUseStd140AndDefaultUniformsStayOutside) {
  auto p = compileOrFail(
      "#version 330 core\n"
      "uniform Shared { float x; vec4 y; };\n"
      "uniform float loose;\n"
      "void main() { gl_Position = y * x * loose; }\n",
      kFragment);
  ASSERT_TRUE(p);
  const std::vector<glsl::ActiveUniform> u = p->activeUniforms();
  ASSERT_NE(find(u, "y"), nullptr);
  EXPECT_EQ(find(u, "y")->offset, 16);
  ASSERT_NE(find(u, "loose"), nullptr);
  EXPECT_EQ(find(u, "loose")->block, -1);
  EXPECT_EQ(find(u, "loose")->offset, -1);
}

TEST(GlslUniformBlocks, ArraysOfBlocksAreOneBlockPerElement) {
  auto p = compileOrFail(
      "#version 330 core\n"
      "uniform P { vec4 c; } ps[3];\n"
      "void main() { gl_Position = ps[0].c + ps[1].c + ps[2].c; }\n",
      kFragment);
  ASSERT_TRUE(p);
  const std::vector<glsl::ActiveUniformBlock> blocks = p->uniformBlocks();
  ASSERT_EQ(blocks.size(), 3u);
  EXPECT_EQ(blocks[0].name, "P[0]");
  EXPECT_EQ(blocks[2].name, "P[2]");
  EXPECT_EQ(blocks[1].dataSize, 16);
  EXPECT_NE(blocks[1].stages & (1u << int(glsl::Stage::Vertex)), 0u);
}

TEST(GlslUniformBlocks, SetUniformBlockReadsTheLayoutFromBytes) {
  // The fragment colour is the block's row-major matrix times (1, 0) plus a float array element:
  // a wrong majorness or stride gives another colour.
  auto p = compileOrFail("#version 330 core\nlayout(location = 0) in vec4 position;\nvoid main() { gl_Position = position; }\n",
                         "#version 330 core\n"
                         "layout(std140) uniform C { float k[2]; layout(row_major) mat2 m; };\n"
                         "out vec4 o;\n"
                         "void main() { o = vec4(m * vec2(1.0, 0.0), k[1], 1.0); }\n");
  ASSERT_TRUE(p);
  // k[0] at 0, k[1] at 16; m at 32: row 0 = (0.25, 0.5) at 32, row 1 = (0.75, 1.0) at 48.
  std::vector<float> bytes(16, 0.0f);
  bytes[4] = 0.125f;
  bytes[8] = 0.25f;
  bytes[9] = 0.5f;
  bytes[12] = 0.75f;
  bytes[13] = 1.0f;
  std::vector<uint8_t> data(bytes.size() * 4);
  std::memcpy(data.data(), bytes.data(), data.size());
  p->setUniformBlock(0, data);
  auto h = test::drawFullscreen(p->program(), 4, 4);
  const Vec4 got = h->pixelF(2, 2);
  // m * (1, 0) is m's first column: (row0.x, row1.x) = (0.25, 0.75).
  EXPECT_EQ(got.x, 0.25f);
  EXPECT_EQ(got.y, 0.75f);
  EXPECT_EQ(got.z, 0.125f);
  float k1 = -1.0f;
  EXPECT_TRUE(p->getUniform("k", std::span<float>(&k1, 1)));
  EXPECT_EQ(k1, 0.0f);  // element 0
}

}  // namespace
}  // namespace glint
