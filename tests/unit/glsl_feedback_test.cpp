// GLSL programs' transform feedback interface (glsl::CompileOptions::feedbackVaryings,
// Program::feedbackVaryings): the last vertex-processing stage's outputs kept in varying slots,
// read by the fragment shader or not, with their GL types; link errors for names the stage does
// not output; and the values a draw hands to DrawCall::capture through those slots, for a vertex
// shader and for a tessellation evaluation shader.
#include <gtest/gtest.h>

#include <span>
#include <vector>

#include "glint/glint.h"
#include "glint/glsl.h"

namespace glint {
namespace {

constexpr const char* kVertex = R"(#version 330 core
layout(location = 0) in vec2 position;
out vec3 vColour;
flat out int vId;
out mat2 vM;
out float vArr[3];
void main() {
  vColour = vec3(position, 0.5);
  vId = gl_VertexID * 2 - 3;
  vM = mat2(1.0, 2.0, 3.0, 4.0) * position.x;
  vArr = float[3](10.0, 20.0, 30.0 + position.y);
  gl_Position = vec4(position, 0.0, 1.0);
}
)";
constexpr const char* kFragment = "#version 330 core\nin vec3 vColour;\nout vec4 c;\nvoid main() { c = vec4(vColour, 1.0); }\n";

glsl::CompileResult compileWith(std::vector<std::string> names) {
  glsl::CompileOptions options;
  options.feedbackVaryings = std::move(names);
  return glsl::Program::compile(kVertex, kFragment, options);
}

// Keeps every captured vertex's varyings and position.
class Recorder final : public PrimitiveCapture {
 public:
  explicit Recorder(int varyings) : varyings_(varyings) {}
  void capture(std::span<const CapturedVertex> vertices) override {
    for (const CapturedVertex& v : vertices) {
      records.emplace_back(v.varyings, v.varyings + varyings_);
      positions.push_back(Vec4(v.position[0], v.position[1], v.position[2], v.position[3]));
    }
  }
  std::vector<std::vector<float>> records;
  std::vector<Vec4> positions;

 private:
  int varyings_;
};

TEST(GlslFeedback, NamesResolveToSlotsAndTypes) {
  glsl::CompileResult r = compileWith({"vId", "vColour", "vM", "vArr", "vArr[2]", "gl_Position"});
  ASSERT_TRUE(r.ok()) << r.log;
  const auto f = r.program->feedbackVaryings();
  ASSERT_EQ(f.size(), 6u);
  EXPECT_EQ(f[0].kind, glsl::ValueKind::Int);
  EXPECT_EQ(f[0].components, 1);
  EXPECT_EQ(f[1].kind, glsl::ValueKind::Float);
  EXPECT_EQ(f[1].components, 3);
  EXPECT_EQ(f[1].rows, 3);
  EXPECT_EQ(f[2].columns, 2);
  EXPECT_EQ(f[2].rows, 2);
  EXPECT_EQ(f[2].components, 4);
  EXPECT_EQ(f[3].arraySize, 3);
  EXPECT_EQ(f[3].components, 3);
  EXPECT_EQ(f[4].arraySize, 1);
  EXPECT_EQ(f[4].components, 1);
  EXPECT_EQ(f[4].slot, f[3].slot + 2);  // the element is the whole array's third slot
  EXPECT_EQ(f[5].source, glsl::FeedbackVarying::Source::Position);
  // Every varying slot is inside the program's count.
  for (const glsl::FeedbackVarying& v : f) {
    if (v.source == glsl::FeedbackVarying::Source::Varying) {
      EXPECT_LE(v.slot + v.components, r.program->program().varyingCount);
    }
  }
}

TEST(GlslFeedback, NamesTheStageDoesNotOutputFailTheLink) {
  for (const char* bad : {"nothing", "vArr[3]", "vColour[0]", "vArr[x]", "position", "vArr[]"}) {
    glsl::CompileResult r = compileWith({"vColour", bad});
    EXPECT_FALSE(r.ok()) << bad;
    EXPECT_NE(r.log.find("transform feedback"), std::string::npos) << r.log;
  }
}

TEST(GlslFeedback, CapturedValuesComeFromTheSlots) {
  glsl::CompileResult r = compileWith({"vId", "vM", "vArr[2]"});
  ASSERT_TRUE(r.ok()) << r.log;
  const auto f = r.program->feedbackVaryings();
  const float positions[6] = {-0.5f, -0.5f, 0.5f, -0.5f, 0.0f, 0.5f};
  VertexAttribute a;
  a.data = positions;
  a.sizeBytes = sizeof positions;
  a.components = 2;
  auto fb = Framebuffer::create(16, 16);
  RenderState state;
  state.viewport = Viewport{0, 0, 16, 16, 0, 1};
  Recorder recorder(r.program->program().varyingCount);
  DrawCall call;
  call.primitive = Primitive::Triangles;
  call.attributes = std::span<const VertexAttribute>(&a, 1);
  call.count = 3;
  call.program = &r.program->program();
  call.state = &state;
  call.target = fb.get();
  call.capture = &recorder;
  Device device(2);
  ASSERT_TRUE(device.draw(call));
  device.flush();
  ASSERT_EQ(recorder.records.size(), 3u);
  for (int v = 0; v < 3; ++v) {
    const std::vector<float>& rec = recorder.records[size_t(v)];
    const float x = positions[2 * v], y = positions[2 * v + 1];
    EXPECT_EQ(rec[size_t(f[0].slot)], float(v * 2 - 3));
    for (int k = 0; k < 4; ++k) EXPECT_FLOAT_EQ(rec[size_t(f[1].slot + k)], float(k + 1) * x);
    EXPECT_FLOAT_EQ(rec[size_t(f[2].slot)], 30.0f + y);
  }
}

TEST(GlslFeedback, TessellationEvaluationOutputsAreCaptured) {
  glsl::ShaderStages stages;
  stages.vertex.glsl = "#version 400 core\nlayout(location = 0) in vec2 p;\nout vec2 vPos;\n"
                       "void main() { vPos = p; gl_Position = vec4(p, 0.0, 1.0); }\n";
  stages.tessEvaluation.glsl = R"(#version 400 core
layout(triangles, equal_spacing, ccw, point_mode) in;
in vec2 vPos[];
out float tWeight;
void main() {
  tWeight = gl_TessCoord.x * 4.0;
  gl_Position = vec4(gl_TessCoord.x * vPos[0] + gl_TessCoord.y * vPos[1] + gl_TessCoord.z * vPos[2], 0.0, 1.0);
}
)";
  stages.fragment.glsl = "#version 400 core\nout vec4 c;\nvoid main() { c = vec4(1.0); }\n";
  glsl::CompileOptions options;
  options.feedbackVaryings = {"tWeight", "gl_Position"};
  glsl::CompileResult r = glsl::Program::compile(stages, options);
  ASSERT_TRUE(r.ok()) << r.log;
  const auto f = r.program->feedbackVaryings();
  ASSERT_EQ(f.size(), 2u);
  const float tri[6] = {0.8f, -0.8f, -0.8f, 0.8f, -0.8f, -0.8f};
  VertexAttribute a;
  a.data = tri;
  a.sizeBytes = sizeof tri;
  a.components = 2;
  auto fb = Framebuffer::create(16, 16);
  RenderState state;
  state.viewport = Viewport{0, 0, 16, 16, 0, 1};
  Recorder recorder(r.program->program().varyingCount);
  DrawCall call;
  call.primitive = Primitive::Patches;
  call.attributes = std::span<const VertexAttribute>(&a, 1);
  call.count = 3;
  call.patchVertices = 3;
  call.program = &r.program->program();
  call.state = &state;
  call.target = fb.get();
  call.capture = &recorder;
  Device device(1);
  ASSERT_TRUE(device.draw(call));
  device.flush();
  // Default levels 1: the three corners, as points; tWeight = 4 u, and the position follows it.
  ASSERT_EQ(recorder.records.size(), 3u);
  float sum = 0.0f;
  for (size_t i = 0; i < 3; ++i) {
    const float w = recorder.records[i][size_t(f[0].slot)];
    sum += w;
    if (w == 4.0f) {
      EXPECT_FLOAT_EQ(recorder.positions[i].x, 0.8f);
      EXPECT_FLOAT_EQ(recorder.positions[i].y, -0.8f);
    }
  }
  EXPECT_FLOAT_EQ(sum, 4.0f);
}

}  // namespace
}  // namespace glint
