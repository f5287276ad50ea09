// GLSL shaders against the same shaders written in C++, drawn through the same pipeline: per-pixel
// Phong, a procedural texture with loops and branches, discard, gl_FragDepth, flat and
// noperspective varyings, vertex built-ins. Images must agree within 1/255 per channel.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>

#include "glsl/glsl_harness.h"
#include "glsl/shaders.h"

namespace glint {
namespace {

using test::compileOrFail;
using test::Harness;
using test::Vertex;

constexpr int kSize = 64;

// Two triangles over the viewport with normals (attribute 1) bent per vertex and perspective w.
std::vector<Vertex> bentQuad() {
  auto v = [](float x, float y, float w, Vec4 n) { return Vertex{x * w, y * w, 0.25f * w, w, n.x, n.y, n.z, n.w}; };
  const Vertex a = v(-1, -1, 1.0f, Vec4(-0.5f, -0.4f, 1.0f, 0.0f)), b = v(1, -1, 2.0f, Vec4(0.6f, -0.3f, 1.0f, 0.0f));
  const Vertex c = v(1, 1, 3.0f, Vec4(0.5f, 0.7f, 0.8f, 0.0f)), d = v(-1, 1, 1.5f, Vec4(-0.4f, 0.6f, 0.9f, 0.0f));
  return {a, b, c, a, c, d};
}

struct Images {
  std::unique_ptr<Harness> glsl, cpp;
};

Images render(const Program& glslProgram, const Program& cppProgram, const std::vector<Vertex>& vertices,
              const std::function<void(Harness&)>& configure = {}) {
  Images r;
  for (auto [h, p] : {std::pair{&r.glsl, &glslProgram}, std::pair{&r.cpp, &cppProgram}}) {
    *h = std::make_unique<Harness>(kSize, kSize);
    if (configure) configure(**h);
    (*h)->clear(Vec4(0.1f, 0.2f, 0.3f, 1.0f), 1.0f);
    (*h)->draw(Primitive::Triangles, vertices, *p);
    (*h)->flush();
  }
  return r;
}

void expectSameImage(const Images& im, int* differing = nullptr) {
  int worst = 0, count = 0;
  for (int y = 0; y < kSize; ++y)
    for (int x = 0; x < kSize; ++x)
      for (int c = 0; c < 4; ++c) {
        const int d = std::abs(im.glsl->channel(x, y, c) - im.cpp->channel(x, y, c));
        worst = std::max(worst, d);
        count += d != 0;
      }
  EXPECT_LE(worst, 1) << count << " channels differ";
  if (differing) *differing = count;
}

TEST(GlslImage, PhongMatchesCpp) {
  const test::PhongUniforms u;
  auto g = compileOrFail(test::kPhongVertexGlsl, test::kPhongFragmentGlsl);
  ASSERT_TRUE(g);
  EXPECT_TRUE(g->setUniform("lightPos", u.lightPos));
  EXPECT_TRUE(g->setUniform("diffuseColor", u.diffuseColor));
  EXPECT_TRUE(g->setUniform("shininess", u.shininess));
  const test::CppProgram c = test::phongCpp(u);
  const Images im = render(g->program(), c.program, bentQuad());
  expectSameImage(im);
  // The image is lit, not flat: the specular highlight and the diffuse falloff differ.
  EXPECT_NE(im.glsl->pixel(10, 10), im.glsl->pixel(50, 50));
}

// A procedural texture: an escape-time iteration with a data-dependent break, then stripes by
// branches on the iteration count.
constexpr const char* kProceduralFs = R"(#version 330 core
in vec3 normal;
out vec4 color;
void main() {
  vec2 z = vec2(0.0);
  vec2 c = gl_FragCoord.xy / 64.0 * vec2(3.0, 2.4) - vec2(2.2, 1.2);
  int n = 0;
  for (int i = 0; i < 40; ++i) {
    if (dot(z, z) > 4.0) break;
    z = vec2(z.x * z.x - z.y * z.y, 2.0 * z.x * z.y) + c;
    n++;
  }
  vec3 rgb;
  if (n == 40) rgb = vec3(0.0);
  else if (n % 3 == 0) rgb = vec3(1.0, float(n) / 40.0, 0.2);
  else if (n % 3 == 1) rgb = vec3(0.2, 1.0, float(n) / 40.0);
  else rgb = vec3(float(n) / 40.0, 0.3, 1.0) * abs(normal.z);
  color = vec4(rgb, 1.0);
}
)";

test::CppProgram proceduralCpp() {
  test::CppProgram p = test::phongCpp({});
  p.fs = makeFragmentShader([](const FragmentInput& in, FragmentOutput& out) {
    const simd::Float* nz = in.varyings + 2;
    for (int lane = 0; lane < simd::kLanes; ++lane) {
      float zx = 0.0f, zy = 0.0f;
      const float cx = in.fragCoord.x[lane] / 64.0f * 3.0f - 2.2f, cy = in.fragCoord.y[lane] / 64.0f * 2.4f - 1.2f;
      int n = 0;
      for (int i = 0; i < 40; ++i) {
        if (zx * zx + zy * zy > 4.0f) break;
        const float nx = zx * zx - zy * zy + cx, ny = 2.0f * zx * zy + cy;
        zx = nx, zy = ny;
        n++;
      }
      float r, g, b;
      if (n == 40) r = g = b = 0.0f;
      else if (n % 3 == 0) r = 1.0f, g = float(n) / 40.0f, b = 0.2f;
      else if (n % 3 == 1) r = 0.2f, g = 1.0f, b = float(n) / 40.0f;
      else {
        const float s = std::fabs((*nz)[lane]);
        r = float(n) / 40.0f * s, g = 0.3f * s, b = 1.0f * s;
      }
      out.color[0].x.set(lane, r), out.color[0].y.set(lane, g), out.color[0].z.set(lane, b), out.color[0].w.set(lane, 1.0f);
    }
  });
  p.program.fragment = p.fs.get();
  return p;
}

TEST(GlslImage, ProceduralLoopsAndBranchesMatchCpp) {
  auto g = compileOrFail(test::kPhongVertexGlsl, kProceduralFs);
  ASSERT_TRUE(g);
  const test::CppProgram c = proceduralCpp();
  const Images im = render(g->program(), c.program, bentQuad());
  expectSameImage(im);
  EXPECT_EQ(im.glsl->pixel(40, 32), test::rgba8(0, 0, 0));  // inside the set: all 40 iterations
}

TEST(GlslImage, DiscardMatchesCpp) {
  auto g = compileOrFail(test::kPhongVertexGlsl, R"(#version 330 core
in vec3 normal;
out vec4 color;
void main() {
  vec2 p = gl_FragCoord.xy - vec2(32.0);
  if (dot(p, p) < 100.0 || mod(floor(gl_FragCoord.x / 8.0), 2.0) == 1.0 && p.y > 0.0) discard;
  color = vec4(abs(normal), 1.0);
}
)");
  ASSERT_TRUE(g);
  EXPECT_TRUE(g->program().mayDiscard);
  test::CppProgram c = test::phongCpp({});
  c.fs = makeFragmentShader([](const FragmentInput& in, FragmentOutput& out) {
    const Vec3v n(in.varyings[0], in.varyings[1], in.varyings[2]);
    const simd::Float px = in.fragCoord.x - 32.0f, py = in.fragCoord.y - 32.0f;
    const simd::Float stripe = simd::floor(in.fragCoord.x / 8.0f);
    const simd::Mask odd = simd::equal(stripe - 2.0f * simd::floor(stripe / 2.0f), simd::Float(1.0f));
    out.discard(simd::lessThan(px * px + py * py, simd::Float(100.0f)) | (odd & simd::greaterThan(py, simd::Float(0.0f))));
    out.color[0] = Vec4v(simd::abs(n.x), simd::abs(n.y), simd::abs(n.z), simd::Float(1.0f));
  });
  c.program.fragment = c.fs.get();
  c.program.mayDiscard = true;
  const Images im = render(g->program(), c.program, bentQuad());
  expectSameImage(im);
  // The clear colour (0.1, 0.2, 0.3) shows through: 25.5, 51, 76.5 round half to even.
  EXPECT_EQ(im.glsl->pixel(32, 32), test::rgba8(26, 51, 76));
}

TEST(GlslImage, FragDepthMatchesCpp) {
  auto g = compileOrFail(test::kPhongVertexGlsl, R"(#version 330 core
in vec3 normal;
out vec4 color;
void main() {
  gl_FragDepth = fract(gl_FragCoord.x / 16.0) * 0.5 + gl_FragCoord.y / 128.0;
  color = vec4(gl_FragDepth, 0.0, 0.0, 1.0);
}
)");
  ASSERT_TRUE(g);
  EXPECT_TRUE(g->program().writesDepth);
  test::CppProgram c = test::phongCpp({});
  c.fs = makeFragmentShader([](const FragmentInput& in, FragmentOutput& out) {
    out.depth = simd::fract(in.fragCoord.x / 16.0f) * 0.5f + in.fragCoord.y / 128.0f;
    out.color[0] = Vec4v(out.depth, simd::Float(0.0f), simd::Float(0.0f), simd::Float(1.0f));
  });
  c.program.fragment = c.fs.get();
  c.program.writesDepth = true;
  const Images im = render(g->program(), c.program, bentQuad(), [](Harness& h) {
    h.state.depthStencil.depthTest = true;
    h.state.depthStencil.depthFunc = CompareFunc::Always;
  });
  expectSameImage(im);
  for (int y = 0; y < kSize; y += 7)
    for (int x = 0; x < kSize; x += 5) ASSERT_EQ(im.glsl->depth24(x, y), im.cpp->depth24(x, y)) << x << "," << y;
  EXPECT_NE(im.glsl->depth24(3, 3), im.glsl->depth24(12, 3));
}

TEST(GlslImage, FlatAndNoPerspectiveVaryingsMatchCpp) {
  auto g = compileOrFail(R"(#version 330 core
layout(location = 0) in vec4 pos;
layout(location = 1) in vec4 normalIn;
flat out int id;
noperspective out float np;
out float smoothV;
flat out vec2 flatV;
void main() {
  gl_Position = pos;
  id = gl_VertexID * 7;
  np = normalIn.x;
  smoothV = normalIn.y;
  flatV = normalIn.zx;
}
)",
                         R"(#version 330 core
flat in int id;
noperspective in float np;
in float smoothV;
flat in vec2 flatV;
out vec4 color;
void main() { color = vec4(float(id) / 40.0, np + 0.5, smoothV + 0.5, flatV.x * flatV.y + 0.5); }
)");
  ASSERT_TRUE(g);
  const Program& gp = g->program();
  ASSERT_EQ(gp.varyingCount, 5);
  EXPECT_EQ(gp.interpolation[0], Interpolation::Flat);
  EXPECT_EQ(gp.interpolation[1], Interpolation::NoPerspective);
  EXPECT_EQ(gp.interpolation[2], Interpolation::Smooth);
  EXPECT_EQ(gp.interpolation[3], Interpolation::Flat);
  test::CppProgram c;
  c.vs = makeVertexShader([](const VertexInput& in, VertexOutput& out) {
    out.position = in.attributes[0];
    out.varyings[0] = simd::toFloat(in.vertexId * simd::Int(7));
    out.varyings[1] = in.attributes[1].x;
    out.varyings[2] = in.attributes[1].y;
    out.varyings[3] = in.attributes[1].z;
    out.varyings[4] = in.attributes[1].x;
  });
  c.fs = makeFragmentShader([](const FragmentInput& in, FragmentOutput& out) {
    const simd::Float* v = in.varyings;
    out.color[0] = Vec4v(v[0] / 40.0f, v[1] + 0.5f, v[2] + 0.5f, v[3] * v[4] + 0.5f);
  });
  c.program.vertex = c.vs.get();
  c.program.fragment = c.fs.get();
  c.program.attributeMask = 0b11;
  c.program.varyingCount = 5;
  c.program.interpolation[0] = c.program.interpolation[3] = c.program.interpolation[4] = Interpolation::Flat;
  c.program.interpolation[1] = Interpolation::NoPerspective;
  const Images im = render(gp, c.program, bentQuad());
  expectSameImage(im);
  // Provoking (last) vertices are 2 and 5: the two triangles' ids differ.
  EXPECT_NE(im.glsl->channel(60, 4, 0), im.glsl->channel(4, 60, 0));
}

}  // namespace
}  // namespace glint
