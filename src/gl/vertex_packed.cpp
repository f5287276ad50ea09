// GL 3.3's packed vertex formats (section 2.8.1, ARB_vertex_type_2_10_10_10_rev):
// GL_INT_2_10_10_10_REV / GL_UNSIGNED_INT_2_10_10_10_REV arrays in glVertexAttribPointer
// (converted to a float stream per draw, since the core's vertex fetch has no packed type) and
// the glVertexAttribP{1,2,3,4}ui[v] current values.
#include <algorithm>
#include <cstring>
#include <vector>

#include "gl/buffer_state.h"
#include "gl/draw.h"
#include "gl/shader_state.h"

namespace glint::gl {

bool packedVertexType(GLenum type) { return type == GL_INT_2_10_10_10_REV || type == GL_UNSIGNED_INT_2_10_10_10_REV; }

Vec4 unpackVertex2101010(uint32_t word, bool isSigned, bool normalized, bool clampRule) {
  const int bits[4] = {10, 10, 10, 2};
  float out[4];
  int shift = 0;
  for (int k = 0; k < 4; ++k) {
    const uint32_t raw = (word >> shift) & ((1u << bits[k]) - 1u);
    shift += bits[k];
    if (!isSigned) {
      out[k] = normalized ? float(raw) / float((1u << bits[k]) - 1u) : float(raw);
      continue;
    }
    const int32_t value = int32_t(raw << (32 - bits[k])) >> (32 - bits[k]);  // sign-extend
    if (!normalized) out[k] = float(value);
    else if (clampRule) out[k] = std::max(float(value) / float((1 << (bits[k] - 1)) - 1), -1.0f);
    else out[k] = (2.0f * float(value) + 1.0f) / float((1u << bits[k]) - 1u);
  }
  return Vec4(out[0], out[1], out[2], out[3]);
}

glint::VertexAttribute packedVertexStream(GlContext& c, const GenericArray& a, uint32_t elementEnd) {
  glint::VertexAttribute va;
  if (!a.buffer) return va;
  const size_t offset = reinterpret_cast<uintptr_t>(a.pointer);
  const size_t stride = a.stride ? size_t(a.stride) : 4;
  const size_t bytes = a.buffer->data.size();
  // The elements in the buffer, and of those only the ones the draw names.
  const size_t count = std::min<size_t>(offset <= bytes && bytes - offset >= 4 ? (bytes - offset - 4) / stride + 1 : 0, elementEnd);
  auto values = std::make_shared<std::vector<Vec4>>(count);
  for (size_t i = 0; i < count; ++i) (*values)[i] = readGenericElement(a, uint32_t(i));
  c.frame.keepAlive.push_back(values);
  va.data = values->data();
  va.sizeBytes = count * sizeof(Vec4);
  va.components = 4;
  va.stride = sizeof(Vec4);
  return va;
}

namespace {

void attribP(GLuint index, GLenum type, GLboolean normalized, const GLuint* value, int components) {
  GlContext* c = currentContext();
  if (!c) return;
  if (!packedVertexType(type)) return setError(*c, GL_INVALID_ENUM);
  // glVertexAttribP* follow the GL version's signed-normalization rule (GL 4.2 changed it).
  const ShaderState* s = shaderStateIfAny(*c);
  const bool clampRule = s && s->coreMajor * 10 + s->coreMinor >= 42;
  Vec4 v = unpackVertex2101010(*value, type == GL_INT_2_10_10_10_REV, normalized != GL_FALSE, clampRule);
  if (components < 4) v.w = 1.0f;
  if (components < 3) v.z = 0.0f;
  if (components < 2) v.y = 0.0f;
  glVertexAttrib4f(index, v.x, v.y, v.z, v.w);
}

}  // namespace
}  // namespace glint::gl

using namespace glint::gl;

GLINT_GL_API void GLAPIENTRY glVertexAttribP1ui(GLuint index, GLenum type, GLboolean normalized, GLuint value) {
  attribP(index, type, normalized, &value, 1);
}
GLINT_GL_API void GLAPIENTRY glVertexAttribP2ui(GLuint index, GLenum type, GLboolean normalized, GLuint value) {
  attribP(index, type, normalized, &value, 2);
}
GLINT_GL_API void GLAPIENTRY glVertexAttribP3ui(GLuint index, GLenum type, GLboolean normalized, GLuint value) {
  attribP(index, type, normalized, &value, 3);
}
GLINT_GL_API void GLAPIENTRY glVertexAttribP4ui(GLuint index, GLenum type, GLboolean normalized, GLuint value) {
  attribP(index, type, normalized, &value, 4);
}
GLINT_GL_API void GLAPIENTRY glVertexAttribP1uiv(GLuint index, GLenum type, GLboolean normalized, const GLuint* value) {
  attribP(index, type, normalized, value, 1);
}
GLINT_GL_API void GLAPIENTRY glVertexAttribP2uiv(GLuint index, GLenum type, GLboolean normalized, const GLuint* value) {
  attribP(index, type, normalized, value, 2);
}
GLINT_GL_API void GLAPIENTRY glVertexAttribP3uiv(GLuint index, GLenum type, GLboolean normalized, const GLuint* value) {
  attribP(index, type, normalized, value, 3);
}
GLINT_GL_API void GLAPIENTRY glVertexAttribP4uiv(GLuint index, GLenum type, GLboolean normalized, const GLuint* value) {
  attribP(index, type, normalized, value, 4);
}
