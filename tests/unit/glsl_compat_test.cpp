// What the GL drop-in relies on from glsl::Program (include/glint/glsl.h): one-stage checks with
// glslang's line numbers (glCompileShader), ftransform() (rewritten before glslang), the
// compatibility varyings linked by their GLSL 1.20 names (gl_FrontColor -> gl_Color,
// gl_TexCoord[] of different sizes), and the active-uniform / attribute tables
// (glGetActiveUniform, glGetUniformfv).
#include <gtest/gtest.h>

#include <cmath>

#include "glsl/glsl_harness.h"

namespace glint {
namespace {

using test::compileOrFail;

void expectPixel(const test::Harness& h, int x, int y, Vec4 want) {
  const Vec4 got = h.pixelF(x, y);
  for (int i = 0; i < 4; ++i) EXPECT_EQ(got[i], want[i]) << "pixel (" << x << ", " << y << ") channel " << i;
}

TEST(GlslCompat, StageCheckNamesTheLineOfTheError) {
  const glsl::StageCheck bad = glsl::checkStage(glsl::Stage::Fragment, "#version 110\nuniform float k;\nvoid main() {\n  gl_FragColor = vec4(nope * k);\n}\n");
  EXPECT_FALSE(bad.ok);
  EXPECT_NE(bad.log.find("0:4"), std::string::npos) << bad.log;
  const glsl::StageCheck good = glsl::checkStage(glsl::Stage::Vertex, "#version 110\nvoid main() { gl_Position = ftransform(); }\n");
  EXPECT_TRUE(good.ok) << good.log;
}

TEST(GlslCompat, FtransformIsTheModelViewProjectionTransform) {
  // ftransform() in code, but not in the comment (which would not compile if rewritten there).
  auto p = compileOrFail("#version 110\n// ftransform() here is only a comment\nvoid main() { gl_Position = ftransform(); }\n",
                         "#version 110\nvoid main() { gl_FragColor = vec4(0.0, 1.0, 0.0, 1.0); }\n");
  ASSERT_TRUE(p);
  Mat4 m = Mat4::identity();
  m.m[0][0] = m.m[1][1] = 0.5f;
  EXPECT_TRUE(p->setUniform("gl_ModelViewProjectionMatrix", m));
  auto h = test::drawFullscreen(p->program(), 16, 16);
  expectPixel(*h, 8, 8, Vec4(0.0f, 1.0f, 0.0f, 1.0f));
  expectPixel(*h, 1, 1, Vec4(0.0f));
}

TEST(GlslCompat, FrontColorReachesGlColorAndTexCoordsOfDifferentSizesLink) {
  auto p = compileOrFail(
      "#version 110\nuniform vec4 c;\nvoid main() { gl_Position = gl_Vertex; gl_FrontColor = c;\n"
      "  gl_TexCoord[0] = vec4(0.25); gl_TexCoord[2] = vec4(0.5); }\n",
      "#version 110\nvoid main() { gl_FragColor = vec4(gl_Color.rg, gl_TexCoord[0].x, gl_SecondaryColor.a + gl_FogFragCoord); }\n");
  ASSERT_TRUE(p);
  EXPECT_TRUE(p->setUniform("c", Vec4(0.75f, 0.5f, 0.0f, 1.0f)));
  auto h = test::drawFullscreen(p->program());
  // gl_SecondaryColor and gl_FogFragCoord are not written: they read 0.
  expectPixel(*h, 3, 3, Vec4(0.75f, 0.5f, 0.25f, 0.0f));
}

TEST(GlslCompat, ActiveUniformsReportShapesAndValuesReadBack) {
  auto p = compileOrFail("#version 120\nuniform mat3 m;\nuniform float w[3];\nuniform mat2x3 r;\n"
                         "void main() { gl_Position = vec4(m * vec3(w[2]), 1.0) + vec4(r[1], 0.0); }\n",
                         "#version 120\nuniform sampler2D t[2];\nuniform ivec2 n;\n"
                         "void main() { gl_FragColor = texture2D(t[1], vec2(n)) + gl_ModelViewMatrix[0]; }\n");
  ASSERT_TRUE(p);
  const std::vector<glsl::ActiveUniform> u = p->activeUniforms();
  auto find = [&](const std::string& name) -> const glsl::ActiveUniform* {
    for (const glsl::ActiveUniform& a : u)
      if (a.name == name) return &a;
    return nullptr;
  };
  ASSERT_TRUE(find("m") && find("w") && find("r") && find("t") && find("n") && find("gl_ModelViewMatrix"));
  EXPECT_EQ(find("m")->columns, 3);
  EXPECT_EQ(find("m")->rows, 3);
  EXPECT_EQ(find("w")->arraySize, 3);
  EXPECT_EQ(find("r")->columns, 2);
  EXPECT_EQ(find("r")->rows, 3);
  EXPECT_EQ(find("t")->kind, glsl::ValueKind::Sampler);
  EXPECT_EQ(find("t")->arraySize, 2);
  EXPECT_EQ(find("n")->kind, glsl::ValueKind::Int);
  EXPECT_EQ(find("n")->rows, 2);
  const float weights[3] = {1.0f, 2.0f, 3.0f};
  EXPECT_TRUE(p->setUniform("w", std::span<const float>(weights)));
  float back = 0.0f;
  EXPECT_TRUE(p->getUniform("w[2]", std::span<float>(&back, 1)));
  EXPECT_EQ(back, 3.0f);
  const int32_t unit = 3;
  EXPECT_TRUE(p->setUniform("t[1]", std::span<const int32_t>(&unit, 1)));
  EXPECT_EQ(p->samplerUnit("t[1]"), 3);
  EXPECT_EQ(p->samplerUnit("t[0]"), 0);
  EXPECT_EQ(p->samplerUnit("missing"), -1);
}

TEST(GlslCompat, ActiveAttributesCarryTheirLocations) {
  glsl::CompileOptions options;
  options.attributeLocations = {{"tangent", 6}};
  auto p = compileOrFail("#version 110\nattribute vec3 tangent;\nattribute vec2 extra;\n"
                         "void main() { gl_Position = gl_Vertex + vec4(tangent, 0.0) + gl_Normal.xyzz + vec4(extra, 0.0, 0.0); }\n",
                         "#version 110\nvoid main() { gl_FragColor = vec4(1.0); }\n", options);
  ASSERT_TRUE(p);
  int found = 0;
  for (const glsl::ActiveAttribute& a : p->activeAttributes()) {
    if (a.name == "tangent") {
      EXPECT_EQ(a.location, 6);
      EXPECT_EQ(a.rows, 3);
      ++found;
    }
    if (a.name == "gl_Normal") {
      EXPECT_EQ(a.location, 2);
      ++found;
    }
    if (a.name == "gl_Vertex") {
      EXPECT_EQ(a.location, 0);
      ++found;
    }
    if (a.name == "extra") {
      EXPECT_EQ(a.location, 1);
      EXPECT_EQ(a.rows, 2);
      ++found;
    }
  }
  EXPECT_EQ(found, 4);
}

}  // namespace
}  // namespace glint
