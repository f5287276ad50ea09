// GL 3.0 integer vertex attributes (section 2.7, 2.8): glVertexAttribIPointer, the
// glVertexAttribI* current values, glGetVertexAttribIiv / Iuiv; and glGetFragDataLocation
// (section 3.12.2). Integer arrays reach the pipeline as unnormalized values, which the GLSL
// stage converts back to its ivec / uvec inputs (exact for magnitudes below 2^24, the float
// streams' mantissa). The current integer values are kept beside the float ones so queries
// return them bit for bit.
#include <bit>
#include <cstring>

#include "gl/buffer_state.h"
#include "gl/draw.h"
#include "gl/shader_state.h"

namespace glint::gl {
namespace {

bool integerType(GLenum type) {
  switch (type) {
    case GL_BYTE: case GL_UNSIGNED_BYTE: case GL_SHORT: case GL_UNSIGNED_SHORT: case GL_INT: case GL_UNSIGNED_INT: return true;
    default: return false;
  }
}

// Sets generic attribute `index` to the integers v (GL 3.0 section 2.7: missing y, z = 0, w = 1).
template <class T>
void attribI(GLuint index, int n, const T* v) {
  // Without a context the call does nothing, and reads nothing through `v`.
  if (!currentContext()) return;
  uint32_t bits[4] = {0, 0, 0, 1};
  float f[4] = {0.0f, 0.0f, 0.0f, 1.0f};
  for (int k = 0; k < n; ++k) {
    bits[k] = uint32_t(v[k]);
    f[k] = float(v[k]);
  }
  glVertexAttrib4f(index, f[0], f[1], f[2], f[3]);
  GlContext* c = currentContext();
  if (!c || index >= GLuint(kMaxVertexAttribs) || c->insideBeginEnd) return;
  VertexDrawState& d = bufferState(*c).draw;
  std::memcpy(d.currentIntegers[index].data(), bits, sizeof bits);
  d.currentIntegerSet[index] = true;
}

template <class T>
void getAttribI(GLuint index, GLenum pname, T* params) {
  GlContext* c = currentContext();
  if (!c) return;
  if (pname != GL_CURRENT_VERTEX_ATTRIB) {
    GLint v[4] = {0, 0, 0, 0};
    glGetVertexAttribiv(index, pname, v);
    *params = T(v[0]);
    return;
  }
  if (c->insideBeginEnd) return setError(*c, GL_INVALID_OPERATION);
  if (index >= GLuint(kMaxVertexAttribs)) return setError(*c, GL_INVALID_VALUE);
  if (index == 0 && shaderState(*c).coreMajor == 0) return setError(*c, GL_INVALID_OPERATION);
  const Vec4 current = shaderState(*c).genericCurrent[index];
  const VertexDrawState& d = bufferState(*c).draw;
  // The integers glVertexAttribI* set, while no float call replaced them since.
  bool integers = d.currentIntegerSet[index];
  for (int k = 0; k < 4 && integers; ++k)
    integers = current[k] == (std::is_same_v<T, GLuint> ? float(d.currentIntegers[index][size_t(k)])
                                                        : float(int32_t(d.currentIntegers[index][size_t(k)])));
  // Float values read back as their bits (as Mesa; converting a NaN or 1e30 to int is undefined).
  for (int k = 0; k < 4; ++k) params[k] = integers ? T(d.currentIntegers[index][size_t(k)]) : std::bit_cast<T>(current[k]);
}

}  // namespace
}  // namespace glint::gl

using namespace glint::gl;

GLINT_GL_API void GLAPIENTRY glVertexAttribIPointer(GLuint index, GLint size, GLenum type, GLsizei stride, const void* pointer) {
  immediate([&](GlContext& c) {
    if (c.insideBeginEnd) return setError(c, GL_INVALID_OPERATION);
    if (index >= GLuint(kMaxVertexAttribs)) return setError(c, GL_INVALID_VALUE);
    if (GLenum e = vertexPointerSourceError(c, pointer)) return setError(c, e);
    if (size < 1 || size > 4 || stride < 0) return setError(c, GL_INVALID_VALUE);
    if (!integerType(type)) return setError(c, GL_INVALID_ENUM);
    glVertexAttribPointer(index, size, type, GL_FALSE, stride, pointer);
    shaderState(c).generic[index].integer = true;
  });
}
GLINT_GL_ALIAS(glVertexAttribIPointerEXT, glVertexAttribIPointer);

GLINT_GL_API void GLAPIENTRY glVertexAttribI1i(GLuint index, GLint x) { attribI(index, 1, &x); }
GLINT_GL_API void GLAPIENTRY glVertexAttribI2i(GLuint index, GLint x, GLint y) {
  const GLint v[] = {x, y};
  attribI(index, 2, v);
}
GLINT_GL_API void GLAPIENTRY glVertexAttribI3i(GLuint index, GLint x, GLint y, GLint z) {
  const GLint v[] = {x, y, z};
  attribI(index, 3, v);
}
GLINT_GL_API void GLAPIENTRY glVertexAttribI4i(GLuint index, GLint x, GLint y, GLint z, GLint w) {
  const GLint v[] = {x, y, z, w};
  attribI(index, 4, v);
}
GLINT_GL_API void GLAPIENTRY glVertexAttribI1ui(GLuint index, GLuint x) { attribI(index, 1, &x); }
GLINT_GL_API void GLAPIENTRY glVertexAttribI2ui(GLuint index, GLuint x, GLuint y) {
  const GLuint v[] = {x, y};
  attribI(index, 2, v);
}
GLINT_GL_API void GLAPIENTRY glVertexAttribI3ui(GLuint index, GLuint x, GLuint y, GLuint z) {
  const GLuint v[] = {x, y, z};
  attribI(index, 3, v);
}
GLINT_GL_API void GLAPIENTRY glVertexAttribI4ui(GLuint index, GLuint x, GLuint y, GLuint z, GLuint w) {
  const GLuint v[] = {x, y, z, w};
  attribI(index, 4, v);
}
GLINT_GL_API void GLAPIENTRY glVertexAttribI1iv(GLuint index, const GLint* v) { attribI(index, 1, v); }
GLINT_GL_API void GLAPIENTRY glVertexAttribI2iv(GLuint index, const GLint* v) { attribI(index, 2, v); }
GLINT_GL_API void GLAPIENTRY glVertexAttribI3iv(GLuint index, const GLint* v) { attribI(index, 3, v); }
GLINT_GL_API void GLAPIENTRY glVertexAttribI4iv(GLuint index, const GLint* v) { attribI(index, 4, v); }
GLINT_GL_API void GLAPIENTRY glVertexAttribI1uiv(GLuint index, const GLuint* v) { attribI(index, 1, v); }
GLINT_GL_API void GLAPIENTRY glVertexAttribI2uiv(GLuint index, const GLuint* v) { attribI(index, 2, v); }
GLINT_GL_API void GLAPIENTRY glVertexAttribI3uiv(GLuint index, const GLuint* v) { attribI(index, 3, v); }
GLINT_GL_API void GLAPIENTRY glVertexAttribI4uiv(GLuint index, const GLuint* v) { attribI(index, 4, v); }
GLINT_GL_API void GLAPIENTRY glVertexAttribI4bv(GLuint index, const GLbyte* v) { attribI(index, 4, v); }
GLINT_GL_API void GLAPIENTRY glVertexAttribI4sv(GLuint index, const GLshort* v) { attribI(index, 4, v); }
GLINT_GL_API void GLAPIENTRY glVertexAttribI4ubv(GLuint index, const GLubyte* v) { attribI(index, 4, v); }
GLINT_GL_API void GLAPIENTRY glVertexAttribI4usv(GLuint index, const GLushort* v) { attribI(index, 4, v); }

GLINT_GL_API void GLAPIENTRY glGetVertexAttribIiv(GLuint index, GLenum pname, GLint* params) { getAttribI(index, pname, params); }
GLINT_GL_API void GLAPIENTRY glGetVertexAttribIuiv(GLuint index, GLenum pname, GLuint* params) { getAttribI(index, pname, params); }

GLINT_GL_API GLint GLAPIENTRY glGetFragDataLocation(GLuint program, const GLchar* name) {
  return immediateReturn<GLint>(-1, [&](GlContext& c) -> GLint {
    if (c.insideBeginEnd) return setError(c, GL_INVALID_OPERATION), -1;
    ProgramObject* p = findProgram(c, program);
    if (!p) return -1;
    if (!p->linked) return setError(c, GL_INVALID_OPERATION), -1;
    if (!name || std::strncmp(name, "gl_", 3) == 0 || !p->program) return -1;
    return p->program->fragDataLocation(name);
  });
}
GLINT_GL_ALIAS(glGetFragDataLocationEXT, glGetFragDataLocation);
