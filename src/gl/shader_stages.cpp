// Geometry and tessellation stages in the drop-in (GL 3.2 geometry shaders, GL 4.0 /
// ARB_tessellation_shader): glPatchParameteri / glPatchParameterfv, the check of a draw's
// primitive mode against the current program's stages, and the GL_PATCH_* state and
// GL_MAX_GEOMETRY_* / GL_MAX_TESS_* limits for glGet*. arrays.cpp and draw.cpp call
// programDrawModeError; shader_draw.cpp passes the patch state on in each DrawCall and asks
// queryStageState for the pnames it does not know.
#include "gl/draw.h"
#include "gl/shader_state.h"
#include "gl/transform_feedback.h"

namespace glint::gl {
namespace {

// What the shading compiler (glslang's default resources) and the pipeline accept: varyings are
// kMaxVaryings scalars between any two stages, per-patch outputs kMaxPatchVaryings scalars.
constexpr int kMaxGeometryOutputVertices = 256;
constexpr int kMaxGeometryTotalOutputComponents = 1024;
constexpr int kMaxGeometryShaderInvocations = 32;
constexpr int kMaxStageUniformComponents = 4096;  // as GL_MAX_VERTEX_UNIFORM_COMPONENTS

// The context version (0: compatibility) that names geometry (3.2) / tessellation (4.0) state.
int contextVersion(GlContext& c) {
  const ShaderState& s = shaderState(c);
  return s.coreMajor * 10 + s.coreMinor;
}
bool hasGeometry(GlContext& c) { return contextVersion(c) == 0 || contextVersion(c) >= 32; }
bool hasTessellation(GlContext& c) { return contextVersion(c) == 0 || contextVersion(c) >= 40; }

// The primitive class (points, lines, triangles) of a draw mode.
Primitive primitiveClass(GLenum mode) {
  switch (mode) {
    case GL_POINTS: return Primitive::Points;
    case GL_LINES: case GL_LINE_LOOP: case GL_LINE_STRIP: return Primitive::Lines;
    case GL_TRIANGLES: case GL_TRIANGLE_STRIP: case GL_TRIANGLE_FAN: return Primitive::Triangles;
    default: return Primitive::Polygon;  // quads and polygons: no geometry shader input takes them
  }
}

}  // namespace

GLenum programDrawModeError(GlContext& c, GLenum mode) {
  // An incomplete draw framebuffer object comes first, as in Mesa (fbo.cpp).
  if (GLenum e = drawFramebufferError(c)) return e;
  const ShaderState* s = shaderStateIfAny(c);
  const ProgramObject* p = s && s->current && s->current->program ? s->current.get() : nullptr;
  const bool tessellation = p && p->layouts.tessEvaluation;
  // GL 4.6 section 10.1.15: PATCHES needs a tessellation evaluation shader; section 11.2: with
  // one, nothing else can be drawn.
  if ((mode == GL_PATCHES) != tessellation) return GL_INVALID_OPERATION;
  if (!p || !p->layouts.geometry) return transformFeedbackDrawError(c, mode);
  // Section 11.3.1: the geometry shader's input type must match the primitives that reach it
  // (the tessellator's output with tessellation).
  Primitive arriving = primitiveClass(mode);
  if (tessellation) {
    const TessLayout& t = p->layouts.tess;
    arriving = t.pointMode ? Primitive::Points : t.domain == TessDomain::Isolines ? Primitive::Lines : Primitive::Triangles;
  }
  if (arriving != p->layouts.geometryInput) return GL_INVALID_OPERATION;
  return transformFeedbackDrawError(c, mode);
}

int queryStageState(GlContext& c, GLenum pname, double* v) {
  const bool geometry = hasGeometry(c), tess = hasTessellation(c);
  const ShaderState& s = shaderState(c);
  switch (pname) {
    case GL_MAX_GEOMETRY_OUTPUT_VERTICES: if (!geometry) return 0; v[0] = kMaxGeometryOutputVertices; return 1;
    case GL_MAX_GEOMETRY_TOTAL_OUTPUT_COMPONENTS: if (!geometry) return 0; v[0] = kMaxGeometryTotalOutputComponents; return 1;
    case GL_MAX_GEOMETRY_INPUT_COMPONENTS: case GL_MAX_GEOMETRY_OUTPUT_COMPONENTS: case GL_MAX_VERTEX_OUTPUT_COMPONENTS:
    case GL_MAX_FRAGMENT_INPUT_COMPONENTS:
      if (!geometry) return 0;
      v[0] = kMaxVaryings;
      return 1;
    case GL_MAX_GEOMETRY_UNIFORM_COMPONENTS: if (!geometry) return 0; v[0] = kMaxStageUniformComponents; return 1;
    case GL_MAX_GEOMETRY_TEXTURE_IMAGE_UNITS: if (!geometry) return 0; v[0] = kMaxTextureImageUnits; return 1;
    case GL_MAX_GEOMETRY_SHADER_INVOCATIONS: if (!tess) return 0; v[0] = kMaxGeometryShaderInvocations; return 1;
    case GL_PATCH_VERTICES: if (!tess) return 0; v[0] = s.patchVertices; return 1;
    case GL_PATCH_DEFAULT_OUTER_LEVEL:
      if (!tess) return 0;
      for (int i = 0; i < 4; ++i) v[i] = s.patchDefaultLevels.outer[i];
      return 4;
    case GL_PATCH_DEFAULT_INNER_LEVEL:
      if (!tess) return 0;
      for (int i = 0; i < 2; ++i) v[i] = s.patchDefaultLevels.inner[i];
      return 2;
    case GL_MAX_PATCH_VERTICES: if (!tess) return 0; v[0] = kMaxPatchVertices; return 1;
    case GL_MAX_TESS_GEN_LEVEL: if (!tess) return 0; v[0] = kMaxTessLevel; return 1;
    case GL_MAX_TESS_CONTROL_INPUT_COMPONENTS: case GL_MAX_TESS_CONTROL_OUTPUT_COMPONENTS:
    case GL_MAX_TESS_EVALUATION_INPUT_COMPONENTS: case GL_MAX_TESS_EVALUATION_OUTPUT_COMPONENTS:
      if (!tess) return 0;
      v[0] = kMaxVaryings;
      return 1;
    case GL_MAX_TESS_PATCH_COMPONENTS: if (!tess) return 0; v[0] = kMaxPatchVaryings; return 1;
    case GL_MAX_TESS_CONTROL_TOTAL_OUTPUT_COMPONENTS:
      if (!tess) return 0;
      v[0] = kMaxPatchVertices * kMaxVaryings + kMaxPatchVaryings;
      return 1;
    case GL_MAX_TESS_CONTROL_UNIFORM_COMPONENTS: case GL_MAX_TESS_EVALUATION_UNIFORM_COMPONENTS:
      if (!tess) return 0;
      v[0] = kMaxStageUniformComponents;
      return 1;
    case GL_MAX_TESS_CONTROL_TEXTURE_IMAGE_UNITS: case GL_MAX_TESS_EVALUATION_TEXTURE_IMAGE_UNITS:
      if (!tess) return 0;
      v[0] = kMaxTextureImageUnits;
      return 1;
    default: return 0;
  }
}

}  // namespace glint::gl

using namespace glint::gl;

// GL 4.0 section 2.6.1: only GL_PATCH_VERTICES, in 1 .. GL_MAX_PATCH_VERTICES.
GLINT_GL_API void GLAPIENTRY glPatchParameteri(GLenum pname, GLint value) {
  immediate([&](GlContext& c) {
    if (c.insideBeginEnd) return setError(c, GL_INVALID_OPERATION);
    if (pname != GL_PATCH_VERTICES) return setError(c, GL_INVALID_ENUM);
    if (value <= 0 || value > glint::kMaxPatchVertices) return setError(c, GL_INVALID_VALUE);
    if (c.batch.pending()) submitPendingBatch(c);
    shaderState(c).patchVertices = value;
  });
}

// The levels a patch gets when no tessellation control shader writes them.
GLINT_GL_API void GLAPIENTRY glPatchParameterfv(GLenum pname, const GLfloat* values) {
  immediate([&](GlContext& c) {
    if (c.insideBeginEnd) return setError(c, GL_INVALID_OPERATION);
    if (pname != GL_PATCH_DEFAULT_OUTER_LEVEL && pname != GL_PATCH_DEFAULT_INNER_LEVEL) return setError(c, GL_INVALID_ENUM);
    if (!values) return;
    if (c.batch.pending()) submitPendingBatch(c);
    glint::TessLevels& levels = shaderState(c).patchDefaultLevels;
    if (pname == GL_PATCH_DEFAULT_OUTER_LEVEL)
      for (int i = 0; i < 4; ++i) levels.outer[i] = values[i];
    else
      for (int i = 0; i < 2; ++i) levels.inner[i] = values[i];
  });
}
