// GLSL for the programmable pipeline: compiles a desktop GLSL (1.10 - 4.50) vertex + fragment
// shader pair into a glint::Program that draws like any C++ shader pair.
//
//   auto result = glsl::Program::compile(vertexSource, fragmentSource);
//   if (!result.ok()) print(result.log);          // glslang's log: "ERROR: 0:12: ..." per line
//   result.program->setUniform("lightPos", Vec3(1, 2, 3));
//   result.program->bindTexture("albedo", &texture, sampler);
//   call.program = &result.program->program();    // a DrawCall's program
//
// Attributes feed VertexInput::attributes[attributeLocation(name)]; gl_Vertex, gl_Normal, gl_Color,
// gl_SecondaryColor, gl_FogCoord and gl_MultiTexCoord0..7 take locations 0, 2, 3, 4, 5 and 8..15.
// Varyings are matched by name (block members as "Block.member"), as GL links GLSL. Like every
// Program, a glsl::Program and what it binds must stay unchanged until the device's next flush.
#pragma once

#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "glint/math.h"
#include "glint/pipeline.h"
#include "glint/texture.h"

namespace glint::glsl {

inline constexpr int kMaxTextureUnits = 32;

enum class ValueKind : uint8_t { Float, Int, UInt, Bool, Sampler };

struct CompileOptions {
  // glBindAttribLocation before linking: name -> attribute index. Others: layout(location), the
  // compatibility names above, then the lowest free indices in declaration order.
  std::vector<std::pair<std::string, int>> attributeLocations;
  // glBindFragDataLocation: fragment output name -> colour output index.
  std::vector<std::pair<std::string, int>> fragDataLocations;
  // glTransformFeedbackVaryings (GL 3.3 section 2.15): outputs of the last vertex-processing
  // stage to keep in varying slots whether or not the fragment shader reads them: a variable
  // ("v", "Block.member"), an array element ("a[2]"), gl_Position or gl_PointSize. The link fails
  // when one is not an output of that stage.
  std::vector<std::string> feedbackVaryings;
};

// Where a linked program keeps one CompileOptions::feedbackVaryings entry: `components` scalars
// from varying slot `slot` (or, for gl_Position / gl_PointSize, VertexOutput::position /
// pointSize), and its GL type as glGetTransformFeedbackVarying reports it.
struct FeedbackVarying {
  enum class Source : uint8_t { Varying, Position, PointSize };
  Source source = Source::Varying;
  int slot = 0;
  int components = 0;
  ValueKind kind = ValueKind::Float;
  int columns = 1, rows = 1;  // matrices: columns x rows; vectors and scalars: 1 x size
  int arraySize = 1;          // a whole array: its length (the type is the element's)
};

class Program;

struct CompileResult {
  std::unique_ptr<Program> program;  // null on failure
  std::string log;                   // errors (and warnings), each naming shader stage and line
  bool ok() const { return program != nullptr; }
};

enum class Stage : uint8_t { Vertex, Fragment, TessControl, TessEvaluation, Geometry };

// One stage's code: GLSL source, or a SPIR-V module (one entry point of that stage, SPIR-V 1.0,
// as glslangValidator -G emits it; its interface is matched by name like GLSL's, else by
// location). Neither = the stage is absent.
struct ShaderSource {
  std::string_view glsl;
  std::span<const uint32_t> spirv;
  // Further GLSL compilation units of the same stage, linked with `glsl` (GL 2.0 section 2.15.2
  // lets several shader objects of one type be attached: one defines main, the others functions
  // and globals it declares).
  std::vector<std::string_view> moreGlsl;
};

// Every stage of a program; vertex and fragment are required, tessellation control needs
// tessellation evaluation. Geometry shaders: points/lines/triangles in, points/line_strip/
// triangle_strip out, max_vertices, invocations. Tessellation: the evaluation shader's layout
// (domain, spacing, cw/ccw, point_mode) drives glint's tessellator; draw Primitive::Patches with
// DrawCall::patchVertices. A tessellation control shader runs its invocations as SIMD lanes, so
// barrier() makes every invocation's outputs visible to the others (among the first 8
// invocations of a patch; with more than 8 output vertices, among each group of 8).
struct ShaderStages {
  ShaderSource vertex, tessControl, tessEvaluation, geometry, fragment;
};

// Parses and validates one stage alone (what glCompileShader does before linking); the log is
// glslang's, with "ERROR: 0:<line>: ..." lines.
struct StageCheck {
  bool ok = false;
  std::string log;
};
StageCheck checkStage(Stage stage, std::string_view source);


// An active uniform as GL reports it (glGetActiveUniform): arrays once, by their name;
// struct members as separate leaves ("light.color", "lights[1].color").
struct ActiveUniform {
  std::string name;
  ValueKind kind = ValueKind::Float;
  int columns = 1;    // matrices: columns; else 1
  int rows = 1;       // components per column (vectors: the vector size)
  int arraySize = 1;  // elements
  TextureType samplerType = TextureType::k2D;  // samplers
  bool shadow = false;
  // Members of a uniform block: the block (an index into Program::uniformBlocks()) and the
  // member's place in the block's buffer in bytes (GL 3.1 section 2.11.4); -1 / false for
  // uniforms of the default block. Strides are 0 for non-arrays / non-matrices in a block.
  int block = -1;
  int offset = -1, arrayStride = -1, matrixStride = -1;
  bool rowMajor = false;
};

// An active uniform block (glGetActiveUniformBlockiv): "B", or "B[i]" for each element of an
// array of blocks. Its members are the activeUniforms() with this block's index.
struct ActiveUniformBlock {
  std::string name;
  int binding = -1;  // layout(binding = N) (GLSL 4.20), else -1
  int dataSize = 0;  // bytes (std140; shared and packed blocks use std140 too)
  uint32_t stages = 0;  // bit (1 << int(Stage)) per stage that reads the block
};

// An active vertex attribute (glGetActiveAttrib) and the location the program reads it from.
struct ActiveAttribute {
  std::string name;
  ValueKind kind = ValueKind::Float;
  int columns = 1, rows = 4;
  int location = 0;
};

// The layout qualifiers of a linked program's geometry and tessellation stages (what
// glGetProgramiv's GEOMETRY_* and TESS_* queries report).
struct StageLayouts {
  bool geometry = false, tessControl = false, tessEvaluation = false;  // stages present
  Primitive geometryInput = Primitive::Triangles;        // Points, Lines or Triangles
  Primitive geometryOutput = Primitive::TriangleStrip;   // Points, LineStrip or TriangleStrip
  int geometryMaxVertices = 0, geometryInvocations = 1;  // layout(max_vertices), layout(invocations)
  int tessControlOutputVertices = 0;                     // layout(vertices)
  TessLayout tess;                                       // the evaluation shader's input layout
};

class Program {
 public:
  static CompileResult compile(std::string_view vertexSource, std::string_view fragmentSource,
                               const CompileOptions& options = {});
  static CompileResult compile(const ShaderStages& stages, const CompileOptions& options = {});
  ~Program();
  Program(const Program&) = delete;
  Program& operator=(const Program&) = delete;

  // The pipeline program to put in DrawCall::program.
  const glint::Program& program() const;

  // Uniforms by GLSL name: "color", "lights[2].position", "Block.member" (named uniform blocks by
  // their block name), an array's name alone meaning element 0. Values fill consecutive scalar
  // components (matrices column-major), so an array can be set whole from a span. Returns false
  // (changing nothing) when no active uniform has that name or the value is too long. Sampler
  // uniforms take a texture unit (an int), as in GL.
  bool setUniform(std::string_view name, std::span<const float> values);
  bool setUniform(std::string_view name, std::span<const int32_t> values);
  bool setUniform(std::string_view name, float v) { return setUniform(name, std::span<const float>(&v, 1)); }
  bool setUniform(std::string_view name, int32_t v) { return setUniform(name, std::span<const int32_t>(&v, 1)); }
  bool setUniform(std::string_view name, Vec2 v) { return setUniform(name, std::span<const float>(&v.x, 2)); }
  bool setUniform(std::string_view name, Vec3 v) { return setUniform(name, std::span<const float>(&v.x, 3)); }
  bool setUniform(std::string_view name, Vec4 v) { return setUniform(name, std::span<const float>(&v.x, 4)); }
  bool setUniform(std::string_view name, const Mat4& m);
  bool hasUniform(std::string_view name) const;
  // Reads `values.size()` scalars of a uniform (as setUniform names it), converted; false when absent.
  bool getUniform(std::string_view name, std::span<float> values) const;
  bool getUniform(std::string_view name, std::span<int32_t> values) const;
  // Every active uniform of every stage (samplers included), each name once.
  std::vector<ActiveUniform> activeUniforms() const;
  std::vector<ActiveAttribute> activeAttributes() const;
  // Uniform blocks of every stage, merged by name, vertex stage's first.
  std::vector<ActiveUniformBlock> uniformBlocks() const;
  // Loads the members of uniform block `block` (an index into uniformBlocks()) from `data`, a
  // buffer laid out as the members' offsets and strides say; bytes past its end read as 0. Like
  // setUniform, only while no draw with the program is queued.
  void setUniformBlock(int block, std::span<const uint8_t> data);
  // The texture unit a sampler uniform ("tex", "texs[1]") reads; -1 when no such sampler.
  int samplerUnit(std::string_view name) const;
  // Two-sided colour (GL's VERTEX_PROGRAM_TWO_SIDE): when on, back-facing fragments read the
  // vertex shader's gl_BackColor / gl_BackSecondaryColor as gl_Color / gl_SecondaryColor. Like
  // a uniform, change it only while no draw with the program is queued.
  void setTwoSidedColor(bool on);
  bool twoSidedColor() const;
  // User clip planes in eye space, for a vertex shader that writes gl_ClipVertex (and not
  // gl_ClipDistance): clip distance i = plane i . gl_ClipVertex; planes past the span are 0.
  // Which distances clip is RasterState::clipDistanceMask's. Change only with no draw queued.
  void setClipPlanes(std::span<const Vec4> eyePlanes);
  std::span<const Vec4> clipPlanes() const;  // kMaxClipDistances planes

  // Textures: by unit (what sampler uniforms name), or straight to a sampler uniform by name.
  // A null texture unbinds; sampling an unbound unit returns (0, 0, 0, 1).
  bool bindTexture(int unit, const Texture* texture, const SamplerState& sampler);
  bool bindTexture(std::string_view samplerName, const Texture* texture, const SamplerState& sampler);

  StageLayouts stageLayouts() const;
  // CompileOptions::feedbackVaryings as linked, in the same order.
  std::span<const FeedbackVarying> feedbackVaryings() const;

  int attributeLocation(std::string_view name) const;  // -1 when not an active attribute
  int fragDataLocation(std::string_view name) const;   // -1 when not an active output
  // The optimized SPIR-V a stage was translated from, as text (for tests and debugging).
  std::string disassembly(Stage stage) const;
  // Instructions in a stage's translated form (how much work one block of 8 lanes costs).
  size_t instructionCount(Stage stage) const;

  struct Impl;

 private:
  int programBlockIndex(std::string_view name) const;
  explicit Program(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace glint::glsl
