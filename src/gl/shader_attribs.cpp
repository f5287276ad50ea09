// Generic vertex attributes (GL 2.1 sections 2.7, 2.8, 6.1.14): glVertexAttrib* (current
// values; index 0 between glBegin and glEnd emits a vertex like glVertex), glVertexAttribPointer,
// glEnable/DisableVertexAttribArray and glGetVertexAttrib*. shader_draw.cpp reads this state.
#include <algorithm>
#include <cstring>
#include <memory>

#include "gl/buffer_state.h"
#include "gl/draw.h"
#include "gl/fbo_core.h"
#include "gl/shader_state.h"

namespace glint::gl {
namespace {

void vertexAttrib(GlContext& c, GLuint index, Vec4 v) {
  if (index >= GLuint(kMaxVertexAttribs)) return setError(c, GL_INVALID_VALUE);
  if (index == 0 && c.insideBeginEnd) return emitVertex(c, v);
  ShaderState& s = shaderState(c);
  if (!c.insideBeginEnd && c.batch.pending()) submitPendingBatch(c);
  s.genericCurrent[index] = v;
  ++c.stateSerial;
}

template <class T>
Vec4 fromArray(const T* v, int n, bool normalize) {
  Vec4 r(0.0f, 0.0f, 0.0f, 1.0f);
  for (int k = 0; k < n; ++k) r[k] = normalize ? normalizedFrom(v[k]) : float(v[k]);
  return r;
}

bool validType(GLenum type) {
  switch (type) {
    case GL_BYTE: case GL_UNSIGNED_BYTE: case GL_SHORT: case GL_UNSIGNED_SHORT: case GL_INT: case GL_UNSIGNED_INT:
    case GL_FLOAT: case GL_DOUBLE: return true;
    default: return false;
  }
}

template <class T>
void getVertexAttrib(GlContext& c, GLuint index, GLenum pname, T* params) {
  if (c.insideBeginEnd) return setError(c, GL_INVALID_OPERATION);
  if (index >= GLuint(kMaxVertexAttribs)) return setError(c, GL_INVALID_VALUE);
  ShaderState& s = shaderState(c);
  const GenericArray& a = s.generic[index];
  switch (pname) {
    case GL_VERTEX_ATTRIB_ARRAY_ENABLED: *params = T(a.enabled); break;
    case GL_VERTEX_ATTRIB_ARRAY_SIZE: *params = T(a.size); break;
    case GL_VERTEX_ATTRIB_ARRAY_STRIDE: *params = T(a.stride); break;
    case GL_VERTEX_ATTRIB_ARRAY_TYPE: *params = T(a.type); break;
    case GL_VERTEX_ATTRIB_ARRAY_NORMALIZED: *params = T(a.normalized); break;
    case GL_VERTEX_ATTRIB_ARRAY_BUFFER_BINDING: *params = T(a.buffer ? a.buffer->name : 0); break;
    case GL_VERTEX_ATTRIB_ARRAY_DIVISOR: *params = T(a.divisor); break;
    case GL_VERTEX_ATTRIB_ARRAY_INTEGER: *params = T(a.integer); break;
    case GL_CURRENT_VERTEX_ATTRIB:
      // Generic attribute 0 has no current value of its own (GL 2.1 section 6.1.14).
      if (index == 0) return setError(c, GL_INVALID_OPERATION);
      for (int k = 0; k < 4; ++k) params[k] = T(s.genericCurrent[index][k]);
      break;
    default: setError(c, GL_INVALID_ENUM);
  }
}

}  // namespace

void recordGenericVertex(GlContext& c) {
  ShaderState* s = shaderStateIfAny(c);
  if (!s || !s->current) return;
  const size_t index = c.batch.count - 1;
  for (int g = 1; g < kMaxVertexAttribs; ++g) {
    std::vector<Vec4>& v = s->batchGeneric[size_t(g)];
    v.resize(index, s->genericCurrent[size_t(g)]);  // vertices recorded before (or after a clear)
    v.push_back(s->genericCurrent[size_t(g)]);
  }
}

bool genericArrayZeroEnabled(const GlContext& c) {
  const ShaderState* s = shaderStateIfAny(c);
  if (!s || !s->current) return false;
  // GL 3.1 core (appendix E.2.2) drops the "array 0 provides the vertices" rule: a draw makes
  // its vertices even with no array enabled (the shader reads gl_VertexID, uniforms, blocks).
  if (s->coreMajor == 0) return s->generic[0].enabled;
  return true;
}

namespace {
size_t genericTypeBytes(GLenum type) {
  switch (type) {
    case GL_BYTE: case GL_UNSIGNED_BYTE: return 1;
    case GL_SHORT: case GL_UNSIGNED_SHORT: return 2;
    case GL_DOUBLE: return 8;
    default: return 4;
  }
}
}  // namespace

// Element i of a generic array as a vec4 (missing components 0, 0, 1; GL 2.1 section 2.8),
// integer types normalized when the array says so (section 2.1.2); (0, 0, 0, 1) past the end of
// its buffer.
Vec4 readGenericElement(const GenericArray& a, uint32_t i) {
  const size_t bytes = packedVertexType(a.type) ? 4 : size_t(a.size) * genericTypeBytes(a.type);
  const size_t stride = a.stride ? size_t(a.stride) : bytes;
  const uint8_t* p = nullptr;
  if (a.buffer) {
    // The offset is the application's: compute it without wrapping around.
    size_t offset = 0;
    const size_t size = a.buffer->data.size();
    if (__builtin_mul_overflow(size_t(i), stride, &offset) ||
        __builtin_add_overflow(offset, size_t(reinterpret_cast<uintptr_t>(a.pointer)), &offset) || offset > size ||
        bytes > size - offset)
      return Vec4(0.0f, 0.0f, 0.0f, 1.0f);
    p = a.buffer->data.data() + offset;
  } else {
    if (!a.pointer) return Vec4(0.0f, 0.0f, 0.0f, 1.0f);
    p = static_cast<const uint8_t*>(a.pointer) + size_t(i) * stride;
  }
  if (packedVertexType(a.type)) {
    uint32_t word;
    std::memcpy(&word, p, 4);
    return unpackVertex2101010(word, a.type == GL_INT_2_10_10_10_REV, a.normalized, true);
  }
  float v[4] = {0.0f, 0.0f, 0.0f, 1.0f};
  for (int k = 0; k < a.size && k < 4; ++k) {
    const uint8_t* e = p + size_t(k) * genericTypeBytes(a.type);
    auto get = [&](auto t, float scale) {
      decltype(t) x;
      std::memcpy(&x, e, sizeof x);
      return a.normalized && scale > 0.0f ? std::max(float(x) / scale, -1.0f) : float(x);
    };
    switch (a.type) {
      case GL_BYTE: v[k] = get(int8_t(), 127.0f); break;
      case GL_UNSIGNED_BYTE: v[k] = get(uint8_t(), 255.0f); break;
      case GL_SHORT: v[k] = get(int16_t(), 32767.0f); break;
      case GL_UNSIGNED_SHORT: v[k] = get(uint16_t(), 65535.0f); break;
      case GL_INT: v[k] = get(int32_t(), 2147483647.0f); break;
      case GL_UNSIGNED_INT: v[k] = get(uint32_t(), 4294967295.0f); break;
      case GL_DOUBLE: v[k] = get(double(), 0.0f); break;
      default: v[k] = get(float(), 0.0f); break;
    }
  }
  return Vec4(v[0], v[1], v[2], v[3]);
}

namespace {
}  // namespace

std::shared_ptr<const GenericBatch> captureGenericArrays(const GlContext& c, const std::vector<uint32_t>& elements) {
  const ShaderState* s = shaderStateIfAny(c);
  if (!s) return nullptr;
  std::shared_ptr<GenericBatch> b;
  for (int g = 0; g < kMaxVertexAttribs; ++g) {
    const GenericArray& a = s->generic[size_t(g)];
    if (!a.enabled) continue;
    if (!b) b = std::make_shared<GenericBatch>();
    std::vector<Vec4>& out = b->values[size_t(g)];
    out.reserve(elements.size());
    for (uint32_t e : elements) out.push_back(readGenericElement(a, e));
  }
  return b;
}

ListGenericArrays::ListGenericArrays(GlContext& c, const GenericBatch* batch) : s_(batch ? &shaderState(c) : nullptr) {
  if (!s_) return;
  saved_ = s_->listGeneric;
  s_->listGeneric = batch;
}
ListGenericArrays::~ListGenericArrays() {
  if (s_) s_->listGeneric = saved_;
}

ProgramArrayDraw::ProgramArrayDraw(GlContext& c) : s_(shaderStateIfAny(c)) {
  if (s_) s_->arrayDraw = true;
}
ProgramArrayDraw::~ProgramArrayDraw() {
  if (s_) s_->arrayDraw = false;
}

}  // namespace glint::gl

using namespace glint::gl;
using glint::Vec4;

#define GLINT_ATTRIB_N(suffix, T, n, ...)                                           \
  GLINT_GL_API void GLAPIENTRY glVertexAttrib##suffix(GLuint index, __VA_ARGS__) {  \
    listable([=](GlContext& c) { vertexAttrib(c, index, GLINT_ATTRIB_VALUE_##n); }); \
  }
#define GLINT_ATTRIB_VALUE_1 Vec4(float(x), 0.0f, 0.0f, 1.0f)
#define GLINT_ATTRIB_VALUE_2 Vec4(float(x), float(y), 0.0f, 1.0f)
#define GLINT_ATTRIB_VALUE_3 Vec4(float(x), float(y), float(z), 1.0f)
#define GLINT_ATTRIB_VALUE_4 Vec4(float(x), float(y), float(z), float(w))
GLINT_ATTRIB_N(1s, GLshort, 1, GLshort x)
GLINT_ATTRIB_N(1f, GLfloat, 1, GLfloat x)
GLINT_ATTRIB_N(1d, GLdouble, 1, GLdouble x)
GLINT_ATTRIB_N(2s, GLshort, 2, GLshort x, GLshort y)
GLINT_ATTRIB_N(2f, GLfloat, 2, GLfloat x, GLfloat y)
GLINT_ATTRIB_N(2d, GLdouble, 2, GLdouble x, GLdouble y)
GLINT_ATTRIB_N(3s, GLshort, 3, GLshort x, GLshort y, GLshort z)
GLINT_ATTRIB_N(3f, GLfloat, 3, GLfloat x, GLfloat y, GLfloat z)
GLINT_ATTRIB_N(3d, GLdouble, 3, GLdouble x, GLdouble y, GLdouble z)
GLINT_ATTRIB_N(4s, GLshort, 4, GLshort x, GLshort y, GLshort z, GLshort w)
GLINT_ATTRIB_N(4f, GLfloat, 4, GLfloat x, GLfloat y, GLfloat z, GLfloat w)
GLINT_ATTRIB_N(4d, GLdouble, 4, GLdouble x, GLdouble y, GLdouble z, GLdouble w)

GLINT_GL_API void GLAPIENTRY glVertexAttrib4Nub(GLuint index, GLubyte x, GLubyte y, GLubyte z, GLubyte w) {
  listable([=](GlContext& c) {
    vertexAttrib(c, index, Vec4(normalizedFrom(x), normalizedFrom(y), normalizedFrom(z), normalizedFrom(w)));
  });
}

// Vector forms: n components of T, normalized (the 4N* forms, Table 2.9) or converted.
#define GLINT_ATTRIB_V(suffix, T, n, normalize)                                 \
  GLINT_GL_API void GLAPIENTRY glVertexAttrib##suffix(GLuint index, const T* v) { \
    if (!currentContext()) return; /* no context: v is never read */            \
    const Vec4 value = fromArray(v, n, normalize);                              \
    listable([=](GlContext& c) { vertexAttrib(c, index, value); });             \
  }
GLINT_ATTRIB_V(1sv, GLshort, 1, false)
GLINT_ATTRIB_V(1fv, GLfloat, 1, false)
GLINT_ATTRIB_V(1dv, GLdouble, 1, false)
GLINT_ATTRIB_V(2sv, GLshort, 2, false)
GLINT_ATTRIB_V(2fv, GLfloat, 2, false)
GLINT_ATTRIB_V(2dv, GLdouble, 2, false)
GLINT_ATTRIB_V(3sv, GLshort, 3, false)
GLINT_ATTRIB_V(3fv, GLfloat, 3, false)
GLINT_ATTRIB_V(3dv, GLdouble, 3, false)
GLINT_ATTRIB_V(4sv, GLshort, 4, false)
GLINT_ATTRIB_V(4fv, GLfloat, 4, false)
GLINT_ATTRIB_V(4dv, GLdouble, 4, false)
GLINT_ATTRIB_V(4bv, GLbyte, 4, false)
GLINT_ATTRIB_V(4iv, GLint, 4, false)
GLINT_ATTRIB_V(4ubv, GLubyte, 4, false)
GLINT_ATTRIB_V(4usv, GLushort, 4, false)
GLINT_ATTRIB_V(4uiv, GLuint, 4, false)
GLINT_ATTRIB_V(4Nbv, GLbyte, 4, true)
GLINT_ATTRIB_V(4Nsv, GLshort, 4, true)
GLINT_ATTRIB_V(4Niv, GLint, 4, true)
GLINT_ATTRIB_V(4Nubv, GLubyte, 4, true)
GLINT_ATTRIB_V(4Nusv, GLushort, 4, true)
GLINT_ATTRIB_V(4Nuiv, GLuint, 4, true)

namespace glint::gl {
GLenum vertexPointerSourceError(GlContext& c, const void* pointer) {
  const ShaderState& s = shaderState(c);
  if (s.boundVertexArray == 0 && coreProfile(c)) return GL_INVALID_OPERATION;
  if (s.boundVertexArray != 0 && pointer && !c.client.arrays.arrayBuffer) return GL_INVALID_OPERATION;
  return GL_NO_ERROR;
}
}  // namespace glint::gl

GLINT_GL_API void GLAPIENTRY glVertexAttribPointer(GLuint index, GLint size, GLenum type, GLboolean normalized, GLsizei stride,
                                                   const GLvoid* pointer) {
  immediate([&](GlContext& c) {
    if (c.insideBeginEnd) return setError(c, GL_INVALID_OPERATION);
    if (index >= GLuint(kMaxVertexAttribs)) return setError(c, GL_INVALID_VALUE);
    if (GLenum e = vertexPointerSourceError(c, pointer)) return setError(c, e);
    if (size < 1 || size > 4 || stride < 0) return setError(c, GL_INVALID_VALUE);
    if (!validType(type) && !packedVertexType(type)) return setError(c, GL_INVALID_ENUM);
    // GL 3.3 section 2.8: the packed 2_10_10_10 types hold exactly four components.
    if (packedVertexType(type) && size != 4) return setError(c, GL_INVALID_OPERATION);
    GenericArray& a = shaderState(c).generic[index];
    a.size = size;
    a.type = type;
    a.normalized = normalized != GL_FALSE;
    a.stride = stride;
    a.pointer = pointer;
    a.buffer = c.client.arrays.arrayBuffer;
    a.integer = false;
    ++c.stateSerial;
  });
}

GLINT_GL_API void GLAPIENTRY glEnableVertexAttribArray(GLuint index) {
  immediate([&](GlContext& c) {
    if (c.insideBeginEnd) return setError(c, GL_INVALID_OPERATION);
    if (index >= GLuint(kMaxVertexAttribs)) return setError(c, GL_INVALID_VALUE);
    shaderState(c).generic[index].enabled = true;
    ++c.stateSerial;
  });
}

GLINT_GL_API void GLAPIENTRY glDisableVertexAttribArray(GLuint index) {
  immediate([&](GlContext& c) {
    if (c.insideBeginEnd) return setError(c, GL_INVALID_OPERATION);
    if (index >= GLuint(kMaxVertexAttribs)) return setError(c, GL_INVALID_VALUE);
    shaderState(c).generic[index].enabled = false;
    ++c.stateSerial;
  });
}

GLINT_GL_API void GLAPIENTRY glGetVertexAttribdv(GLuint index, GLenum pname, GLdouble* params) {
  immediate([&](GlContext& c) { getVertexAttrib(c, index, pname, params); });
}
GLINT_GL_API void GLAPIENTRY glGetVertexAttribfv(GLuint index, GLenum pname, GLfloat* params) {
  immediate([&](GlContext& c) { getVertexAttrib(c, index, pname, params); });
}
GLINT_GL_API void GLAPIENTRY glGetVertexAttribiv(GLuint index, GLenum pname, GLint* params) {
  immediate([&](GlContext& c) { getVertexAttrib(c, index, pname, params); });
}
GLINT_GL_API void GLAPIENTRY glGetVertexAttribPointerv(GLuint index, GLenum pname, GLvoid** pointer) {
  immediate([&](GlContext& c) {
    if (c.insideBeginEnd) return setError(c, GL_INVALID_OPERATION);
    if (index >= GLuint(kMaxVertexAttribs)) return setError(c, GL_INVALID_VALUE);
    if (pname != GL_VERTEX_ATTRIB_ARRAY_POINTER) return setError(c, GL_INVALID_ENUM);
    *pointer = const_cast<GLvoid*>(shaderState(c).generic[index].pointer);
  });
}

// ARB_vertex_program / ARB_vertex_shader names of the same commands.
GLINT_GL_ALIAS(glVertexAttrib1sARB, glVertexAttrib1s);
GLINT_GL_ALIAS(glVertexAttrib1fARB, glVertexAttrib1f);
GLINT_GL_ALIAS(glVertexAttrib1dARB, glVertexAttrib1d);
GLINT_GL_ALIAS(glVertexAttrib2sARB, glVertexAttrib2s);
GLINT_GL_ALIAS(glVertexAttrib2fARB, glVertexAttrib2f);
GLINT_GL_ALIAS(glVertexAttrib2dARB, glVertexAttrib2d);
GLINT_GL_ALIAS(glVertexAttrib3sARB, glVertexAttrib3s);
GLINT_GL_ALIAS(glVertexAttrib3fARB, glVertexAttrib3f);
GLINT_GL_ALIAS(glVertexAttrib3dARB, glVertexAttrib3d);
GLINT_GL_ALIAS(glVertexAttrib4sARB, glVertexAttrib4s);
GLINT_GL_ALIAS(glVertexAttrib4fARB, glVertexAttrib4f);
GLINT_GL_ALIAS(glVertexAttrib4dARB, glVertexAttrib4d);
GLINT_GL_ALIAS(glVertexAttrib4NubARB, glVertexAttrib4Nub);
GLINT_GL_ALIAS(glVertexAttrib1svARB, glVertexAttrib1sv);
GLINT_GL_ALIAS(glVertexAttrib1fvARB, glVertexAttrib1fv);
GLINT_GL_ALIAS(glVertexAttrib1dvARB, glVertexAttrib1dv);
GLINT_GL_ALIAS(glVertexAttrib2svARB, glVertexAttrib2sv);
GLINT_GL_ALIAS(glVertexAttrib2fvARB, glVertexAttrib2fv);
GLINT_GL_ALIAS(glVertexAttrib2dvARB, glVertexAttrib2dv);
GLINT_GL_ALIAS(glVertexAttrib3svARB, glVertexAttrib3sv);
GLINT_GL_ALIAS(glVertexAttrib3fvARB, glVertexAttrib3fv);
GLINT_GL_ALIAS(glVertexAttrib3dvARB, glVertexAttrib3dv);
GLINT_GL_ALIAS(glVertexAttrib4svARB, glVertexAttrib4sv);
GLINT_GL_ALIAS(glVertexAttrib4fvARB, glVertexAttrib4fv);
GLINT_GL_ALIAS(glVertexAttrib4dvARB, glVertexAttrib4dv);
GLINT_GL_ALIAS(glVertexAttrib4bvARB, glVertexAttrib4bv);
GLINT_GL_ALIAS(glVertexAttrib4ivARB, glVertexAttrib4iv);
GLINT_GL_ALIAS(glVertexAttrib4ubvARB, glVertexAttrib4ubv);
GLINT_GL_ALIAS(glVertexAttrib4usvARB, glVertexAttrib4usv);
GLINT_GL_ALIAS(glVertexAttrib4uivARB, glVertexAttrib4uiv);
GLINT_GL_ALIAS(glVertexAttrib4NbvARB, glVertexAttrib4Nbv);
GLINT_GL_ALIAS(glVertexAttrib4NsvARB, glVertexAttrib4Nsv);
GLINT_GL_ALIAS(glVertexAttrib4NivARB, glVertexAttrib4Niv);
GLINT_GL_ALIAS(glVertexAttrib4NubvARB, glVertexAttrib4Nubv);
GLINT_GL_ALIAS(glVertexAttrib4NusvARB, glVertexAttrib4Nusv);
GLINT_GL_ALIAS(glVertexAttrib4NuivARB, glVertexAttrib4Nuiv);
GLINT_GL_ALIAS(glVertexAttribPointerARB, glVertexAttribPointer);
GLINT_GL_ALIAS(glEnableVertexAttribArrayARB, glEnableVertexAttribArray);
GLINT_GL_ALIAS(glDisableVertexAttribArrayARB, glDisableVertexAttribArray);
GLINT_GL_ALIAS(glGetVertexAttribdvARB, glGetVertexAttribdv);
GLINT_GL_ALIAS(glGetVertexAttribfvARB, glGetVertexAttribfv);
GLINT_GL_ALIAS(glGetVertexAttribivARB, glGetVertexAttribiv);
GLINT_GL_ALIAS(glGetVertexAttribPointervARB, glGetVertexAttribPointerv);
