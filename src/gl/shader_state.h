// OpenGL 2.1 shader and program objects in the drop-in: the state behind glCreateShader ...
// glUseProgram, glUniform*, glVertexAttrib* (GL 2.1 sections 2.7, 2.15, 2.20), kept in
// GlContext::shaderPrivate. Shared by shader_objects.cpp (objects, compile, link, queries),
// shader_uniforms.cpp (glUniform*, built-in uniforms), shader_attribs.cpp (generic attributes)
// and shader_draw.cpp (drawing with a program). draw.cpp and arrays.cpp call the two hooks at
// the end of this file.
#pragma once

#include <array>
#include <functional>
#include <memory>
#include <span>
#include <string>
#include <unordered_map>
#include <vector>

#include "gl/context.h"
#include "glint/glsl.h"

namespace glint::gl {

inline constexpr int kMaxVertexAttribs = 16;          // GL_MAX_VERTEX_ATTRIBS
inline constexpr int kMaxTextureImageUnits = kMaxTextureUnits;  // GL_MAX_TEXTURE_IMAGE_UNITS
inline constexpr int kMaxTextureCoords = 8;           // GL_MAX_TEXTURE_COORDS (gl_TexCoord[], gl_TextureMatrix[])

struct ShaderObject {
  GLuint name = 0;
  GLenum type = GL_VERTEX_SHADER;
  std::string source;
  bool compiled = false;
  bool deletePending = false;
  int attachCount = 0;
  std::string log;
  std::string label;  // glObjectLabel (GL 4.3 section 20.9, debug_messages.cpp)
};

// Where a program attribute (at a glint attribute location) takes its values from.
struct AttributeSource {
  int location = 0;    // glint attribute location the program reads
  int ffSlot = -1;     // a conventional attribute (AttribSlot) for gl_Vertex, gl_Normal, ...
  int generic = -1;    // else a generic attribute index
  Vec4 constant{0.0f, 0.0f, 0.0f, 1.0f};  // neither (gl_MultiTexCoord4..7): this value
};

// One uniform location: an element of an active uniform.
struct UniformLocation {
  std::string name;  // as glsl::Program::setUniform names it ("v", "arr[2]", "s.f")
  glsl::ActiveUniform info;
  int element = 0;
};

struct ProgramObject {
  GLuint name = 0;
  std::vector<GLuint> attached;
  std::vector<std::pair<std::string, int>> boundAttributes;  // glBindAttribLocation
  std::vector<std::pair<std::string, int>> boundFragData;    // glBindFragDataLocation
  bool linked = false, validated = false, deletePending = false;
  std::string log;
  std::string label;  // glObjectLabel (GL 4.3 section 20.9, debug_messages.cpp)
  std::shared_ptr<glsl::Program> program;  // the last successful link
  std::vector<glsl::ActiveUniform> uniforms;  // glGetActiveUniform order
  std::vector<glsl::ActiveAttribute> attributes;  // glGetActiveAttrib order (generic index in location)
  std::vector<UniformLocation> locations;
  std::vector<AttributeSource> sources;
  // Built-in state uniforms the program reads (gl_ModelViewMatrix, gl_LightSource[1].diffuse, ...)
  // with the values last written into the program.
  struct BuiltinUniform {
    std::string name;
    std::function<void(const GlContext&, float*)> compute;  // writes `floats` values
    int floats = 0;
    std::vector<float> value;
  };
  std::vector<BuiltinUniform> builtins;
  bool writesPointSize = false;
  glsl::StageLayouts layouts;  // of the last successful link (geometry and tessellation layouts)
  // What each texture unit was last bound to in the program (rebinding waits for queued draws).
  std::array<const Texture*, kMaxTextureUnits> unitTexture{};
  std::array<SamplerState, kMaxTextureUnits> unitSampler{};
  bool inFlight = false;  // drawn since the device last flushed: flush before changing it
  // glTransformFeedbackVaryings (transform_feedback.cpp): for the next link, and as the last
  // successful link used them.
  std::vector<std::string> feedbackVaryings, linkedFeedbackVaryings;
  GLenum feedbackMode = GL_INTERLEAVED_ATTRIBS, linkedFeedbackMode = GL_INTERLEAVED_ATTRIBS;
};

struct GenericArray {
  bool enabled = false;
  int size = 4;
  GLenum type = GL_FLOAT;
  bool normalized = false;
  int stride = 0;
  const void* pointer = nullptr;
  std::shared_ptr<BufferObject> buffer;
  GLuint divisor = 0;    // glVertexAttribDivisor (GL 3.3): a new element every `divisor` instances
  bool integer = false;  // glVertexAttribIPointer (GL 3.0): integers reach the shader unconverted
};

// A vertex array object (GL 3.0 section 2.10): the generic arrays and the element buffer.
struct VertexArrayObject {
  std::array<GenericArray, kMaxVertexAttribs> generic{};
  std::shared_ptr<BufferObject> elementArrayBuffer;
  std::string label;  // glObjectLabel (GL 4.3 section 20.9, debug_messages.cpp)
};

struct ShaderState {
  // OSMesaCreateContextAttribs with OSMESA_CORE_PROFILE: the version asked for (0: compatibility).
  int coreMajor = 0, coreMinor = 0;
  std::string versionString;
  std::unordered_map<GLuint, VertexArrayObject> vertexArrays;  // name 0 holds the default's state while another is bound
  GLuint boundVertexArray = 0;
  GLuint nextVertexArray = 1;
  // Shaders and programs share one name space (GL 2.1 section 2.15.1).
  std::unordered_map<GLuint, std::shared_ptr<ShaderObject>> shaders;
  std::unordered_map<GLuint, std::shared_ptr<ProgramObject>> programs;
  GLuint nextName = 1;
  std::shared_ptr<ProgramObject> current;  // glUseProgram (kept while current even if deleted)
  std::array<Vec4, kMaxVertexAttribs> genericCurrent{};  // glVertexAttrib
  std::array<GenericArray, kMaxVertexAttribs> generic{};
  bool vertexProgramPointSize = false;  // GL_VERTEX_PROGRAM_POINT_SIZE
  bool vertexProgramTwoSide = false;    // GL_VERTEX_PROGRAM_TWO_SIDE (gl_BackColor on back faces)
  bool arrayDraw = false;  // inside a vertex-array draw (arrays.cpp): generic arrays apply
  // Per-vertex generic attributes of the immediate-mode batch (index = batch vertex), recorded
  // while a program is current.
  std::array<std::vector<Vec4>, kMaxVertexAttribs> batchGeneric{};
  // A display list's vertex-array draw being replayed: its generic arrays (ListGenericArrays).
  const struct GenericBatch* listGeneric = nullptr;
  // Render state of the last program draw, valid while the frame token lives.
  uint64_t renderStateSerial = 0;
  const RenderState* renderState = nullptr;
  std::weak_ptr<void> frameToken;
  // glPatchParameteri / glPatchParameterfv (GL 4.0 section 2.6.1, ARB_tessellation_shader).
  int patchVertices = 3;
  TessLevels patchDefaultLevels;
  ShaderState() {
    for (Vec4& v : genericCurrent) v = Vec4(0.0f, 0.0f, 0.0f, 1.0f);
  }
};

// The context's shader state (created on first use).
ShaderState& shaderState(GlContext& c);
// Null when no shader entry point was ever called.
inline ShaderState* shaderStateIfAny(const GlContext& c) { return static_cast<ShaderState*>(c.shaderPrivate.get()); }

// shader_objects.cpp: the program named `name`, or null after recording GL 2.1 section 2.15's
// error (INVALID_OPERATION for a shader's name, INVALID_VALUE for an unknown one).
ProgramObject* findProgram(GlContext& c, GLuint name);
// The GL type enum of an active uniform, and its reported name (arrays with "[0]").
GLenum uniformGlType(const glsl::ActiveUniform& u);
std::string reportedName(const glsl::ActiveUniform& u);
// Copies `s` into a GL string out-parameter (at most bufSize - 1 characters and a NUL).
void copyString(const std::string& s, GLsizei bufSize, GLsizei* length, GLchar* out);

// Before a change to `p`'s uniforms or executable: waits for queued draws that read it.
void settleProgram(GlContext& c, ProgramObject& p);

// Writes the built-in uniforms (shading language 1.20 section 7.5) of `p` from the current GL
// state. shader_uniforms.cpp; called per draw.
void updateBuiltinUniforms(GlContext& c, ProgramObject& p);
// The built-in state uniform `name` ("gl_ModelViewMatrix", "gl_LightSource[1].diffuse",
// "gl_TextureMatrix[2]"): how to compute it; false for a name this drop-in does not feed.
bool builtinUniform(const std::string& name, ProgramObject::BuiltinUniform* out);

// glVertexAttribPointer / glVertexAttribIPointer (GL 3.1 core section 2.8, as Mesa): a core
// context needs a vertex array object bound, and with one bound a non-null pointer needs an
// array buffer: INVALID_OPERATION, else GL_NO_ERROR. shader_attribs.cpp.
GLenum vertexPointerSourceError(GlContext& c, const void* pointer);

// osmesa.cpp: the context was created as a core profile of GL major.minor.
void markCoreProfile(GlContext& c, int major, int minor);
// get.cpp's glGetString(GL_VERSION) / (GL_SHADING_LANGUAGE_VERSION).
const char* contextVersionString(GlContext& c);
const char* shadingLanguageVersionString(GlContext& c);
// get.cpp: the space-separated extension names (glGetString(GL_EXTENSIONS) of a compatibility context).
const char* extensionsString();

// state.cpp's glEnable / glDisable / glIsEnabled fallback: the flag of a GL 2.0 program enable,
// null for other caps.
bool* shaderCapabilityFlag(GlContext& c, GLenum cap);

// get.cpp's glGet* fallback: the values of a GL 2.x shader pname (GL_CURRENT_PROGRAM, the
// GL_MAX_* shader limits) into `values`; returns how many (0: not one of these).
int queryShaderState(GlContext& c, GLenum pname, double* values);
int queryVertexArrayState(GlContext& c, GLenum pname, double* values);  // shader_vertex_arrays.cpp
int queryStageState(GlContext& c, GLenum pname, double* values);  // shader_stages.cpp: patches, geometry/tessellation limits

// ---- hooks for the drawing code -------------------------------------------------------------

// arrays.cpp's draw commands (shader_stages.cpp): GL_INVALID_OPERATION when the current
// program cannot draw `mode` (GL 4.6 sections 10.1, 11.2, 11.3.1: PATCHES needs a tessellation
// evaluation shader, which draws nothing else; a geometry shader's input type must match the
// primitives that reach it), else GL_NO_ERROR.
GLenum programDrawModeError(GlContext& c, GLenum mode);

// draw.cpp's drawAttributes: when a program is in use, draws with it (the streams come in
// AttribSlot order; generic attributes are added here) and returns true.
bool drawWithProgram(GlContext& c, GLenum mode, std::span<const VertexAttribute> attributes, uint32_t first,
                     uint32_t count, const IndexInput* indices);
// shader_attribs.cpp: element i of a generic array as a vec4 (normalized as the array says).
Vec4 readGenericElement(const GenericArray& a, uint32_t i);
// draw.cpp's emitVertex: records the current generic attributes for the vertex just added to
// the immediate-mode batch.
void recordGenericVertex(GlContext& c);
// arrays.cpp: whether generic arrays provide the vertices (with a program in use) when the
// conventional vertex array is off: generic array 0 (GL 2.1 section 2.8), any in a core profile; ProgramArrayDraw marks a vertex-array draw, to which the
// generic arrays apply.
bool genericArrayZeroEnabled(const GlContext& c);
// Generic arrays dereferenced when a vertex-array draw is compiled into a display list (GL 2.1
// section 5.4: arrays are read at compile time): per generic index one value per element, empty
// for a disabled array.
struct GenericBatch {
  std::array<std::vector<Vec4>, kMaxVertexAttribs> values{};
};
// arrays.cpp, compiling glDrawArrays / glDrawElements: null when no generic array is enabled.
std::shared_ptr<const GenericBatch> captureGenericArrays(const GlContext& c, const std::vector<uint32_t>& elements);
// While alive (replaying that draw), program draws read the batch's generic values.
class ListGenericArrays {
 public:
  ListGenericArrays(GlContext& c, const GenericBatch* batch);
  ~ListGenericArrays();
  ListGenericArrays(const ListGenericArrays&) = delete;
  ListGenericArrays& operator=(const ListGenericArrays&) = delete;

 private:
  ShaderState* s_;
  const GenericBatch* saved_ = nullptr;
};
class ProgramArrayDraw {
 public:
  explicit ProgramArrayDraw(GlContext& c);
  ~ProgramArrayDraw();
  ProgramArrayDraw(const ProgramArrayDraw&) = delete;
  ProgramArrayDraw& operator=(const ProgramArrayDraw&) = delete;

 private:
  ShaderState* s_;
};

}  // namespace glint::gl
