// GLSL geometry and tessellation shaders against the same shaders written in C++ on glint's API,
// drawn through the same pipeline: a normal-display geometry shader (also given as SPIR-V), and
// displacement of a tessellated quad patch for each spacing mode (drawn as wireframe, so the
// generated mesh shows). Plus the stage semantics the images do not show: barrier() in a
// tessellation control shader, patch outputs, gl_PrimitiveIDIn, and link errors.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <string>

#include "glint/glint.h"
#include "glint/glsl.h"
#include "glsl/front_end.h"

namespace glint {
namespace {

using simd::Float;
constexpr int kSize = 96;

std::unique_ptr<glsl::Program> compileOrFail(const glsl::ShaderStages& stages) {
  glsl::CompileResult r = glsl::Program::compile(stages);
  EXPECT_TRUE(r.ok()) << r.log;
  return std::move(r.program);
}

struct Target {
  std::unique_ptr<Framebuffer> fb = Framebuffer::create(kSize, kSize);
  int channel(int x, int y, int c) const { return fb->color(0)->row<uint8_t>(y)[4 * x + c]; }
};

// Draws `vertices` (x, y, z, w, nx, ny, nz, 0 per vertex) with `program`.
void drawWith(Target& t, const Program& program, Primitive primitive, const std::vector<float>& vertices, int patchVertices,
              const RenderState& state) {
  Device device(2);
  ClearRequest clear;
  clear.color = true;
  clear.colorValue = Vec4(0.1f, 0.1f, 0.1f, 1.0f);
  device.clear(*t.fb, clear);
  VertexAttribute attributes[2];
  for (int i = 0; i < 2; ++i) {
    attributes[i].data = vertices.data() + 4 * i;
    attributes[i].sizeBytes = vertices.size() * sizeof(float) - 16 * size_t(i);
    attributes[i].components = 4;
    attributes[i].stride = 32;
  }
  DrawCall call;
  call.primitive = primitive;
  call.attributes = attributes;
  call.count = uint32_t(vertices.size() / 8);
  call.patchVertices = patchVertices;
  call.program = &program;
  call.state = &state;
  call.target = t.fb.get();
  ASSERT_TRUE(device.draw(call));
  device.flush();
}

struct Difference {
  int worst = 0, channels = 0, litPixels = 0;
};
Difference compare(const Target& a, const Target& b) {
  Difference d;
  for (int y = 0; y < kSize; ++y)
    for (int x = 0; x < kSize; ++x) {
      bool lit = false;
      for (int c = 0; c < 3; ++c) {
        const int diff = std::abs(a.channel(x, y, c) - b.channel(x, y, c));
        d.worst = std::max(d.worst, diff);
        d.channels += diff != 0;
        lit |= a.channel(x, y, c) != 26;
      }
      d.litPixels += lit;
    }
  return d;
}

RenderState defaultState() {
  RenderState s;
  s.viewport = Viewport{0, 0, float(kSize), float(kSize), 0, 1};
  return s;
}

// ---- geometry: normal display ---------------------------------------------------------------

constexpr const char* kNormalVs = R"(#version 330 core
layout(location = 0) in vec4 pos;
layout(location = 1) in vec4 normal;
out vec3 vNormal;
void main() { gl_Position = pos; vNormal = normal.xyz; }
)";
constexpr const char* kNormalGs = R"(#version 330 core
layout(triangles) in;
layout(line_strip, max_vertices = 6) out;
in vec3 vNormal[];
out vec3 gColor;
uniform float normalLength;
void main() {
  for (int i = 0; i < 3; ++i) {
    gColor = vec3(1.0, 0.5 * float(gl_PrimitiveIDIn), 0.0);
    gl_Position = gl_in[i].gl_Position;
    EmitVertex();
    gColor = vec3(0.0, 1.0, 0.5 * float(i));
    gl_Position = gl_in[i].gl_Position + vec4(vNormal[i] * normalLength, 0.0);
    EmitVertex();
    EndPrimitive();
  }
}
)";
constexpr const char* kColorFs = R"(#version 330 core
in vec3 gColor;
out vec4 color;
void main() { color = vec4(gColor, 1.0); }
)";

// The same three stages in C++ (varyings 0..2: the normal, then the colour).
struct CppNormalDisplay {
  std::unique_ptr<VertexShader> vs = makeVertexShader([](const VertexInput& in, VertexOutput& out) {
    out.position = in.attributes[0];
    for (int c = 0; c < 3; ++c) out.varyings[c] = in.attributes[1][c];
  });
  class Gs final : public GeometryShader {
   public:
    void run(std::span<const GeometryVertex> in, uint32_t primitiveId, GeometryEmitter& out) const override {
      for (int i = 0; i < 3; ++i) {
        GeometryVertex v{};
        v.position = in[size_t(i)].position;
        v.varyings[0] = 1.0f;
        v.varyings[1] = 0.5f * float(primitiveId);
        v.varyings[2] = 0.0f;
        out.emitVertex(v);
        for (int c = 0; c < 3; ++c) v.position[c] = in[size_t(i)].position[c] + in[size_t(i)].varyings[c] * 0.3f;
        v.varyings[0] = 0.0f;
        v.varyings[1] = 1.0f;
        v.varyings[2] = 0.5f * float(i);
        out.emitVertex(v);
        out.endPrimitive();
      }
    }
    Primitive outputType() const override { return Primitive::LineStrip; }
    int maxVertices() const override { return 6; }
  } gs;
  std::unique_ptr<FragmentShader> fs = makeFragmentShader([](const FragmentInput& in, FragmentOutput& out) {
    out.color[0] = Vec4v(in.varyings[0], in.varyings[1], in.varyings[2], Float(1.0f));
  });
  Program program;
  CppNormalDisplay() {
    program.vertex = vs.get();
    program.geometry = &gs;
    program.fragment = fs.get();
    program.attributeMask = 3;
    program.varyingCount = 3;
  }
};

std::vector<float> twoTriangles() {
  return {
      -0.8f, -0.6f, 0.0f, 1.0f, -0.3f, -0.4f, 0.0f, 0.0f,  //
      0.0f,  -0.7f, 0.0f, 1.0f, 0.2f,  -0.5f, 0.0f, 0.0f,  //
      -0.4f, 0.1f,  0.0f, 1.0f, -0.5f, 0.6f,  0.0f, 0.0f,  //
      0.1f,  0.2f,  0.0f, 1.0f, 0.0f,  0.9f,  0.0f, 0.0f,  //
      0.8f,  0.0f,  0.0f, 1.0f, 0.7f,  0.3f,  0.0f, 0.0f,  //
      0.5f,  0.7f,  0.0f, 1.0f, 0.4f,  0.5f,  0.0f, 0.0f,  //
  };
}

// Same lines (same float operations, same rasterizer): identical pixels.
TEST(GlslStages, GeometryShaderNormalDisplayMatchesCpp) {
  glsl::ShaderStages stages;
  stages.vertex.glsl = kNormalVs;
  stages.geometry.glsl = kNormalGs;
  stages.fragment.glsl = kColorFs;
  auto glslProgram = compileOrFail(stages);
  ASSERT_TRUE(glslProgram);
  ASSERT_TRUE(glslProgram->setUniform("normalLength", 0.3f));
  EXPECT_EQ(glslProgram->program().geometry->outputType(), Primitive::LineStrip);
  EXPECT_EQ(glslProgram->program().geometry->maxVertices(), 6);
  CppNormalDisplay cpp;
  Target a, b;
  const RenderState state = defaultState();
  drawWith(a, glslProgram->program(), Primitive::Triangles, twoTriangles(), 3, state);
  drawWith(b, cpp.program, Primitive::Triangles, twoTriangles(), 3, state);
  const Difference d = compare(a, b);
  EXPECT_EQ(d.worst, 0) << d.channels << " channels differ";
  EXPECT_GT(d.litPixels, 40);  // six normals of 0.3 x |n| clip units (3 to 13 pixels each)
  // The second triangle's base points are yellow-ish (gl_PrimitiveIDIn = 1): (255, 128, 0).
  bool sawPrimitiveOne = false;
  for (int y = 0; y < kSize; ++y)
    for (int x = 0; x < kSize; ++x) sawPrimitiveOne |= a.channel(x, y, 0) > 200 && std::abs(a.channel(x, y, 1) - 128) < 30;
  EXPECT_TRUE(sawPrimitiveOne);
}

// The geometry stage handed over as SPIR-V (what glslang makes of the GLSL) draws the same.
TEST(GlslStages, GeometryShaderAsSpirv) {
  const std::string_view sources[glsl::kStageCount] = {kNormalVs, kColorFs, {}, {}, kNormalGs};
  const std::vector<uint32_t> none[glsl::kStageCount];
  glsl::StagesResult spirv = glsl::compileStagesToSpirv(sources, none);
  ASSERT_TRUE(spirv.ok) << spirv.log;
  glsl::ShaderStages stages;
  stages.vertex.glsl = kNormalVs;
  stages.geometry.spirv = spirv.spirv[size_t(glsl::Stage::Geometry)];
  stages.fragment.glsl = kColorFs;
  auto fromSpirv = compileOrFail(stages);
  ASSERT_TRUE(fromSpirv);
  ASSERT_TRUE(fromSpirv->setUniform("normalLength", 0.3f));
  CppNormalDisplay cpp;
  Target a, b;
  drawWith(a, fromSpirv->program(), Primitive::Triangles, twoTriangles(), 3, defaultState());
  drawWith(b, cpp.program, Primitive::Triangles, twoTriangles(), 3, defaultState());
  EXPECT_EQ(compare(a, b).worst, 0);
}

// ---- tessellation: displacement on a quad patch ---------------------------------------------

constexpr const char* kPatchVs = R"(#version 400 core
layout(location = 0) in vec4 pos;
out vec2 vPos;
void main() { vPos = pos.xy; gl_Position = pos; }
)";
constexpr const char* kPatchTcs = R"(#version 400 core
layout(vertices = 4) out;
in vec2 vPos[];
out vec2 cPos[];
patch out float patchShade;
uniform float outerLevel;
uniform float innerLevel;
void main() {
  cPos[gl_InvocationID] = vPos[gl_InvocationID];
  if (gl_InvocationID == 0) {
    gl_TessLevelOuter[0] = outerLevel;
    gl_TessLevelOuter[1] = outerLevel + 1.0;
    gl_TessLevelOuter[2] = outerLevel;
    gl_TessLevelOuter[3] = outerLevel + 0.5;
    gl_TessLevelInner[0] = innerLevel;
    gl_TessLevelInner[1] = innerLevel + 0.7;
    patchShade = 0.75;
  }
}
)";
std::string patchTes(const char* spacing) {
  return std::string(R"(#version 400 core
layout(quads, )") + spacing + R"(, ccw) in;
in vec2 cPos[];
patch in float patchShade;
out vec3 tColor;
void main() {
  float u = gl_TessCoord.x, v = gl_TessCoord.y;
  vec2 p = mix(mix(cPos[0], cPos[1], u), mix(cPos[3], cPos[2], u), v);
  float h = sin(u * 3.14159265) * sin(v * 3.14159265);
  p.y += 0.3 * h;
  gl_Position = vec4(p, 0.0, 1.0);
  tColor = vec3(h, u, patchShade);
}
)";
}
constexpr const char* kPatchFs = R"(#version 400 core
in vec3 tColor;
out vec4 color;
void main() { color = vec4(tColor, 1.0); }
)";

struct CppDisplacement {
  std::unique_ptr<VertexShader> vs = makeVertexShader([](const VertexInput& in, VertexOutput& out) {
    out.position = in.attributes[0];
    out.varyings[0] = in.attributes[0].x;
    out.varyings[1] = in.attributes[0].y;
  });
  class Tcs final : public TessControlShader {
   public:
    Tcs(float outer, float inner) : outer_(outer), inner_(inner) {}
    void run(std::span<const GeometryVertex> in, uint32_t, TessControlOutput& out) const override {
      for (size_t i = 0; i < 4; ++i) out.vertices[i] = in[i];
      const float outer[4] = {outer_, outer_ + 1.0f, outer_, outer_ + 0.5f};
      for (int k = 0; k < 4; ++k) out.levels.outer[k] = outer[k];
      out.levels.inner[0] = inner_;
      out.levels.inner[1] = inner_ + 0.7f;
      out.patch[0] = 0.75f;
    }
    int outputVertices() const override { return 4; }

   private:
    float outer_, inner_;
  };
  class Tes final : public TessEvaluationShader {
   public:
    explicit Tes(TessSpacing spacing) { layout_.domain = TessDomain::Quads, layout_.spacing = spacing; }
    void run(const TessEvaluationInput& in, VertexOutput& out) const override {
      auto cp = [&](int i, int c) { return Float(in.controlPoints[size_t(i)].varyings[c]); };
      const Float u = in.tessCoord.x, v = in.tessCoord.y;
      Float p[2], h;
      for (int c = 0; c < 2; ++c) {
        const Float bottom = cp(0, c) + (cp(1, c) - cp(0, c)) * u, top = cp(3, c) + (cp(2, c) - cp(3, c)) * u;
        p[c] = bottom + (top - bottom) * v;
      }
      for (int lane = 0; lane < simd::kLanes; ++lane)
        h.set(lane, std::sin(u[lane] * 3.14159265f) * std::sin(v[lane] * 3.14159265f));
      p[1] = p[1] + Float(0.3f) * h;
      out.position = Vec4v(p[0], p[1], Float(0.0f), Float(1.0f));
      out.varyings[0] = h;
      out.varyings[1] = u;
      out.varyings[2] = Float(in.patch[0]);
    }
    TessLayout layout() const override { return layout_; }

   private:
    TessLayout layout_;
  };
  std::unique_ptr<FragmentShader> fs = makeFragmentShader([](const FragmentInput& in, FragmentOutput& out) {
    out.color[0] = Vec4v(in.varyings[0], in.varyings[1], in.varyings[2], Float(1.0f));
  });
  Tcs tcs;
  Tes tes;
  Program program;
  CppDisplacement(TessSpacing spacing, float outer, float inner) : tcs(outer, inner), tes(spacing) {
    program.vertex = vs.get();
    program.tessControl = &tcs;
    program.tessEvaluation = &tes;
    program.fragment = fs.get();
    program.varyingCount = 3;
  }
};

// Two quad patches side by side; wireframe, so every generated edge is drawn.
std::vector<float> twoPatches() {
  std::vector<float> v;
  auto add = [&](float x, float y) { v.insert(v.end(), {x, y, 0.0f, 1.0f, 0.0f, 0.0f, 0.0f, 0.0f}); };
  add(-0.9f, -0.8f), add(-0.05f, -0.8f), add(-0.05f, 0.5f), add(-0.9f, 0.5f);
  add(0.05f, -0.8f), add(0.9f, -0.8f), add(0.9f, 0.5f), add(0.05f, 0.5f);
  return v;
}

// Same tessellator, same float operations in the same order (the interpreter's sin is the C
// library's, per lane): identical pixels.
TEST(GlslStages, TessellationDisplacementMatchesCppForEverySpacing) {
  const std::pair<const char*, TessSpacing> modes[] = {{"equal_spacing", TessSpacing::Equal},
                                                       {"fractional_even_spacing", TessSpacing::FractionalEven},
                                                       {"fractional_odd_spacing", TessSpacing::FractionalOdd}};
  RenderState state = defaultState();
  state.raster.frontMode = state.raster.backMode = PolygonMode::Line;
  for (auto [name, spacing] : modes) {
    glsl::ShaderStages stages;
    const std::string tes = patchTes(name);
    stages.vertex.glsl = kPatchVs;
    stages.tessControl.glsl = kPatchTcs;
    stages.tessEvaluation.glsl = tes;
    stages.fragment.glsl = kPatchFs;
    auto glslProgram = compileOrFail(stages);
    ASSERT_TRUE(glslProgram);
    EXPECT_EQ(glslProgram->program().tessEvaluation->layout().spacing, spacing);
    EXPECT_EQ(glslProgram->program().tessEvaluation->layout().domain, TessDomain::Quads);
    EXPECT_EQ(glslProgram->program().tessControl->outputVertices(), 4);
    ASSERT_TRUE(glslProgram->setUniform("outerLevel", 4.3f));
    ASSERT_TRUE(glslProgram->setUniform("innerLevel", 5.6f));
    CppDisplacement cpp(spacing, 4.3f, 5.6f);
    Target a, b;
    drawWith(a, glslProgram->program(), Primitive::Patches, twoPatches(), 4, state);
    drawWith(b, cpp.program, Primitive::Patches, twoPatches(), 4, state);
    const Difference d = compare(a, b);
    EXPECT_GT(d.litPixels, 1500) << name;
    EXPECT_EQ(d.worst, 0) << name << ": " << d.channels << " channels differ";
  }
}

// A triangle patch (gl_TessCoord.xyz barycentric), fractional_even, cw, drawn filled with
// back faces culled: cw triangles facing away draw nothing; ccw ones the displaced surface.
constexpr const char* kTriangleTes = R"(#version 400 core
layout(triangles, fractional_even_spacing, WINDING) in;
in vec2 vPos[];
out vec3 tColor;
void main() {
  vec3 b = gl_TessCoord;
  vec2 p = b.x * vPos[0] + b.y * vPos[1] + b.z * vPos[2];
  float h = 27.0 * b.x * b.y * b.z;
  p += vec2(0.2 * h, -0.1 * h);
  gl_Position = vec4(p, 0.0, 1.0);
  tColor = vec3(b.x, b.y, h);
}
)";

struct CppTriangleDisplacement {
  std::unique_ptr<VertexShader> vs = makeVertexShader([](const VertexInput& in, VertexOutput& out) {
    out.position = in.attributes[0];
    out.varyings[0] = in.attributes[0].x;
    out.varyings[1] = in.attributes[0].y;
  });
  class Tes final : public TessEvaluationShader {
   public:
    explicit Tes(bool cw) {
      layout_.domain = TessDomain::Triangles;
      layout_.spacing = TessSpacing::FractionalEven;
      layout_.clockwise = cw;
    }
    void run(const TessEvaluationInput& in, VertexOutput& out) const override {
      auto cp = [&](int i, int c) { return Float(in.controlPoints[size_t(i)].varyings[c]); };
      const Vec3v b = in.tessCoord;
      Float p[2];
      for (int c = 0; c < 2; ++c) p[c] = b.x * cp(0, c) + b.y * cp(1, c) + b.z * cp(2, c);
      const Float h = Float(27.0f) * b.x * b.y * b.z;
      out.position = Vec4v(p[0] + Float(0.2f) * h, p[1] + Float(-0.1f) * h, Float(0.0f), Float(1.0f));
      out.varyings[0] = b.x;
      out.varyings[1] = b.y;
      out.varyings[2] = h;
    }
    TessLayout layout() const override { return layout_; }

   private:
    TessLayout layout_;
  };
  std::unique_ptr<FragmentShader> fs = makeFragmentShader([](const FragmentInput& in, FragmentOutput& out) {
    out.color[0] = Vec4v(in.varyings[0], in.varyings[1], in.varyings[2], Float(1.0f));
  });
  Tes tes;
  Program program;
  explicit CppTriangleDisplacement(bool cw) : tes(cw) {
    program.vertex = vs.get();
    program.tessEvaluation = &tes;
    program.fragment = fs.get();
    program.varyingCount = 3;
  }
};

TEST(GlslStages, TriangleTessellationMatchesCppAndWinds) {
  RenderState state = defaultState();
  state.raster.cull = CullMode::Back;
  std::vector<float> tri;
  auto add = [&](float x, float y) { tri.insert(tri.end(), {x, y, 0.0f, 1.0f, 0.0f, 0.0f, 0.0f, 0.0f}); };
  add(0.8f, -0.8f), add(-0.8f, 0.8f), add(-0.8f, -0.8f);  // u right, v up: ccw faces the front
  for (bool cw : {false, true}) {
    std::string tes = kTriangleTes;
    tes.replace(tes.find("WINDING"), 7, cw ? "cw" : "ccw");
    glsl::ShaderStages stages;
    stages.vertex.glsl = kPatchVs;
    stages.tessEvaluation.glsl = tes;
    stages.fragment.glsl = kPatchFs;
    auto glslProgram = compileOrFail(stages);
    ASSERT_TRUE(glslProgram);
    CppTriangleDisplacement cpp(cw);
    Target a, b;
    // Without a control shader: the draw's default levels.
    auto draw = [&](Target& t, const Program& program) {
      Device device(2);
      ClearRequest clear;
      clear.color = true;
      clear.colorValue = Vec4(0.1f, 0.1f, 0.1f, 1.0f);
      device.clear(*t.fb, clear);
      VertexAttribute attribute;
      attribute.data = tri.data();
      attribute.sizeBytes = tri.size() * sizeof(float);
      attribute.stride = 32;
      DrawCall call;
      call.primitive = Primitive::Patches;
      call.attributes = std::span<const VertexAttribute>(&attribute, 1);
      call.count = 3;
      call.patchVertices = 3;
      call.patchDefaultLevels.outer[0] = 3.3f;
      call.patchDefaultLevels.outer[1] = 5.1f;
      call.patchDefaultLevels.outer[2] = 2.0f;
      call.patchDefaultLevels.inner[0] = 6.7f;
      call.program = &program;
      call.state = &state;
      call.target = t.fb.get();
      ASSERT_TRUE(device.draw(call));
      device.flush();
    };
    draw(a, glslProgram->program());
    draw(b, cpp.program);
    const Difference d = compare(a, b);
    EXPECT_EQ(d.worst, 0) << (cw ? "cw" : "ccw") << ": " << d.channels << " channels differ";
    if (cw)
      EXPECT_EQ(d.litPixels, 0);
    else
      EXPECT_GT(d.litPixels, 1500);
  }
}

// ---- stage semantics --------------------------------------------------------------------------

// After barrier() each invocation reads its neighbour's output; patch outputs written by one
// invocation and the levels reach the control stage's output.
TEST(GlslStages, TessControlBarrierSharesOutputs) {
  glsl::ShaderStages stages;
  stages.vertex.glsl = kPatchVs;
  stages.tessControl.glsl = R"(#version 400 core
layout(vertices = 4) out;
in vec2 vPos[];
out vec2 cPos[];
out float mine[];
out float next[];
patch out float patchValue;
void main() {
  cPos[gl_InvocationID] = vPos[gl_InvocationID];
  mine[gl_InvocationID] = float(gl_InvocationID) + 1.0;
  barrier();
  next[gl_InvocationID] = mine[(gl_InvocationID + 1) % 4] * 10.0;
  if (gl_InvocationID == 2) patchValue = 7.0 + float(gl_PrimitiveID);
  gl_TessLevelOuter[0] = 2.0;
  gl_TessLevelOuter[1] = 3.0;
  gl_TessLevelOuter[2] = 4.0;
  gl_TessLevelOuter[3] = 5.0;
  gl_TessLevelInner[0] = 6.0;
  gl_TessLevelInner[1] = float(gl_PatchVerticesIn);
}
)";
  stages.tessEvaluation.glsl = R"(#version 400 core
layout(quads) in;
in vec2 cPos[];
in float mine[];
in float next[];
patch in float patchValue;
out vec3 tColor;
void main() {
  gl_Position = vec4(cPos[0] + gl_TessCoord.xy, 0.0, 1.0);
  tColor = vec3(mine[1], next[2], patchValue);
}
)";
  stages.fragment.glsl = kPatchFs;
  auto program = compileOrFail(stages);
  ASSERT_TRUE(program);
  const TessControlShader& tcs = *program->program().tessControl;
  GeometryVertex in[4] = {};
  for (int i = 0; i < 4; ++i) in[i].varyings[0] = in[i].varyings[1] = float(i);
  GeometryVertex out[4] = {};
  TessControlOutput result;
  result.vertices = out;
  tcs.run(in, 3, result);
  // TES inputs in declaration order: cPos (slots 0, 1), mine (2), next (3); patchValue patch slot 0.
  for (int i = 0; i < 4; ++i) {
    EXPECT_EQ(out[i].varyings[0], float(i));
    EXPECT_EQ(out[i].varyings[2], float(i + 1));
    EXPECT_EQ(out[i].varyings[3], float((i + 1) % 4 + 1) * 10.0f) << "invocation " << i;
  }
  EXPECT_EQ(result.patch[0], 10.0f);
  EXPECT_EQ(result.levels.outer[0], 2.0f);
  EXPECT_EQ(result.levels.outer[3], 5.0f);
  EXPECT_EQ(result.levels.inner[0], 6.0f);
  EXPECT_EQ(result.levels.inner[1], 4.0f);
}

TEST(GlslStages, TessEvaluationLayoutQualifiers) {
  glsl::ShaderStages stages;
  stages.vertex.glsl = kPatchVs;
  stages.tessEvaluation.glsl = R"(#version 400 core
layout(triangles, fractional_odd_spacing, cw, point_mode) in;
in vec2 vPos[];
void main() { gl_Position = vec4(gl_TessCoord.x * vPos[0] + gl_TessCoord.y * vPos[1] + gl_TessCoord.z * vPos[2], 0.0, 1.0); }
)";
  stages.fragment.glsl = "#version 400 core\nout vec4 c;\nvoid main() { c = vec4(1.0); }\n";
  auto program = compileOrFail(stages);
  ASSERT_TRUE(program);
  EXPECT_EQ(program->program().tessControl, nullptr);
  const TessLayout layout = program->program().tessEvaluation->layout();
  EXPECT_EQ(layout.domain, TessDomain::Triangles);
  EXPECT_EQ(layout.spacing, TessSpacing::FractionalOdd);
  EXPECT_TRUE(layout.clockwise);
  EXPECT_TRUE(layout.pointMode);
  // Without a control shader the default levels apply: uniform 3 -> 12 points.
  Target t;
  std::vector<float> tri = {0.8f, -0.8f, 0, 1, 0, 0, 0, 0, -0.8f, 0.8f, 0, 1, 0, 0, 0, 0, -0.8f, -0.8f, 0, 1, 0, 0, 0, 0};
  Device device(1);
  VertexAttribute a;
  a.data = tri.data();
  a.sizeBytes = tri.size() * sizeof(float);
  a.stride = 32;
  DrawCall call;
  call.primitive = Primitive::Patches;
  call.attributes = std::span<const VertexAttribute>(&a, 1);
  call.count = 3;
  call.patchVertices = 3;
  for (float& l : call.patchDefaultLevels.outer) l = 3.0f;
  call.patchDefaultLevels.inner[0] = 3.0f;
  const RenderState state = defaultState();
  call.program = &program->program();
  call.state = &state;
  call.target = t.fb.get();
  ASSERT_TRUE(device.draw(call));
  device.flush();
  EXPECT_EQ(device.statistics().primitivesAssembled, 12u);
  int white = 0;
  for (int y = 0; y < kSize; ++y)
    for (int x = 0; x < kSize; ++x) white += t.channel(x, y, 0) == 255;
  EXPECT_EQ(white, 12);
}

TEST(GlslStages, LinkErrorsNameTheStage) {
  glsl::ShaderStages stages;
  stages.vertex.glsl = kPatchVs;
  stages.tessControl.glsl = kPatchTcs;
  stages.fragment.glsl = kPatchFs;
  glsl::CompileResult r = glsl::Program::compile(stages);
  EXPECT_FALSE(r.ok());
  EXPECT_NE(r.log.find("tessellation evaluation"), std::string::npos) << r.log;
  // A geometry shader input whose type differs from the vertex shader's output. (An input no
  // stage writes links, its value undefined, as Mesa links it.)
  stages = {};
  stages.vertex.glsl = "#version 330 core\nlayout(location = 0) in vec4 pos;\nout vec2 vNormal;\n"
                       "void main() { vNormal = pos.xy; gl_Position = pos; }\n";
  stages.geometry.glsl = kNormalGs;
  stages.fragment.glsl = kColorFs;
  r = glsl::Program::compile(stages);
  EXPECT_FALSE(r.ok());
  EXPECT_NE(r.log.find("vNormal"), std::string::npos) << r.log;
  stages.vertex.glsl = "#version 330 core\nlayout(location = 0) in vec4 pos;\nvoid main() { gl_Position = pos; }\n";
  r = glsl::Program::compile(stages);
  EXPECT_TRUE(r.ok()) << r.log;
  // glslang's own errors name the stage and the line.
  stages.geometry.glsl = "#version 330 core\nlayout(triangles) in;\nlayout(points, max_vertices = 1) out;\nvoid main() {\n  EmitVertex(;\n}\n";
  r = glsl::Program::compile(stages);
  EXPECT_FALSE(r.ok());
  EXPECT_NE(r.log.find("geometry shader"), std::string::npos) << r.log;
  EXPECT_NE(r.log.find("0:5"), std::string::npos) << r.log;
}

}  // namespace
}  // namespace glint
