// Vertex arrays and buffer objects (GL 1.5 sections 2.8, 2.9): the gl*Pointer calls, client
// active texture, glInterleavedArrays, glArrayElement, glDrawArrays / DrawElements /
// DrawRangeElements / MultiDraw*, and glGenBuffers ... glMapBuffer with their ARB names.
// Array draws feed the arrays to the pipeline directly (no copy); inside a display list they are
// dereferenced at compile time into expanded vertices (section 5.4).
#include <algorithm>
#include <cstring>

#include "gl/buffer_objects.h"
#include "gl/buffer_state.h"
#include "gl/draw.h"
#include "gl/fbo_core.h"
#include "gl/shader_state.h"
#include "gl/state.h"

namespace glint::gl {
namespace {

int typeSize(GLenum type) {
  switch (type) {
    case GL_BYTE: case GL_UNSIGNED_BYTE: return 1;
    case GL_SHORT: case GL_UNSIGNED_SHORT: return 2;
    case GL_INT: case GL_UNSIGNED_INT: case GL_FLOAT: return 4;
    case GL_DOUBLE: return 8;
    default: return 0;
  }
}

glint::ComponentType componentType(GLenum type) {
  switch (type) {
    case GL_BYTE: return glint::ComponentType::Int8;
    case GL_UNSIGNED_BYTE: return glint::ComponentType::UInt8;
    case GL_SHORT: return glint::ComponentType::Int16;
    case GL_UNSIGNED_SHORT: return glint::ComponentType::UInt16;
    case GL_INT: return glint::ComponentType::Int32;
    case GL_UNSIGNED_INT: return glint::ComponentType::UInt32;
    case GL_DOUBLE: return glint::ComponentType::Float64;
    default: return glint::ComponentType::Float32;
  }
}

int effectiveStride(const ClientArray& a) { return a.stride ? a.stride : a.size * typeSize(a.type); }

const uint8_t* arrayBase(const ClientArray& a) {
  if (a.buffer) return a.buffer->data.data() + reinterpret_cast<uintptr_t>(a.pointer);
  return static_cast<const uint8_t*>(a.pointer);
}

// Element i of an array as floats (normalized per the array's flag), missing components from
// `fallback`.
glint::Vec4 readElement(const ClientArray& a, uint32_t i, glint::Vec4 fallback) {
  const uint8_t* p = arrayBase(a);
  if (a.buffer) {
    size_t offset = reinterpret_cast<uintptr_t>(a.pointer) + size_t(i) * effectiveStride(a);
    if (offset + size_t(a.size) * typeSize(a.type) > a.buffer->data.size()) return fallback;
  }
  if (!p) return fallback;
  p += size_t(i) * effectiveStride(a);
  glint::Vec4 v = fallback;
  for (int k = 0; k < a.size; ++k) {
    float f = 0.0f;
    switch (a.type) {
      case GL_BYTE: { GLbyte x; std::memcpy(&x, p + k, 1); f = a.normalized ? normalizedFrom(x) : float(x); break; }
      case GL_UNSIGNED_BYTE: f = a.normalized ? normalizedFrom(GLubyte(p[k])) : float(p[k]); break;
      case GL_SHORT: { GLshort x; std::memcpy(&x, p + 2 * k, 2); f = a.normalized ? normalizedFrom(x) : float(x); break; }
      case GL_UNSIGNED_SHORT: { GLushort x; std::memcpy(&x, p + 2 * k, 2); f = a.normalized ? normalizedFrom(x) : float(x); break; }
      case GL_INT: { GLint x; std::memcpy(&x, p + 4 * k, 4); f = a.normalized ? normalizedFrom(x) : float(x); break; }
      case GL_UNSIGNED_INT: { GLuint x; std::memcpy(&x, p + 4 * k, 4); f = a.normalized ? normalizedFrom(x) : float(x); break; }
      case GL_FLOAT: std::memcpy(&f, p + 4 * k, 4); break;
      case GL_DOUBLE: { double x; std::memcpy(&x, p + 8 * k, 8); f = float(x); break; }
    }
    v[k] = f;
  }
  return v;
}

struct ArrayRef {
  const ClientArray* array;
  int slot;
  glint::Vec4 current;
};

// The enabled arrays with their attribute slots and the current values that disabled ones use.
std::vector<ArrayRef> arrayRefs(const GlContext& c) {
  const VertexArrayState& a = c.client.arrays;
  const CurrentState& cur = c.s.current;
  std::vector<ArrayRef> r = {
      {&a.vertex, kAttribPosition, {0, 0, 0, 1}},
      {&a.normal, kAttribNormal, {cur.normal, 0.0f}},
      {&a.color, kAttribColor, cur.color},
      {&a.secondaryColor, kAttribSecondaryColor, cur.secondaryColor},
      {&a.fogCoord, kAttribFogCoord, {cur.fogCoord, 0, 0, 1}},
      {&a.edgeFlag, kAttribEdgeFlag, {cur.edgeFlag ? 1.0f : 0.0f, 0, 0, 1}},
  };
  for (int u = 0; u < kMaxTextureUnits; ++u) r.push_back({&a.texCoord[u], kAttribTexCoord0 + u, cur.texCoord[u]});
  return r;
}

// Dereferences the arrays for the given element indices into expanded vertices.
void expandArrays(const GlContext& c, const std::vector<uint32_t>& elements, VertexBatch& out) {
  auto refs = arrayRefs(c);
  for (uint32_t e : elements) {
    for (const ArrayRef& r : refs) {
      glint::Vec4 v = r.array->enabled ? readElement(*r.array, e, r.current) : r.current;
      if (r.slot == kAttribEdgeFlag) v = {v.x != 0.0f ? 1.0f : 0.0f, 0, 0, 1};
      out.attribs[r.slot].push_back(v);
    }
    ++out.count;
  }
}

// Index i of `indices`; 0 past `indexBytes` (robust buffer access: indices past the end of the
// element array buffer read as zero).
uint32_t readIndex(GLenum type, const void* indices, size_t i, size_t indexBytes) {
  size_t size = type == GL_UNSIGNED_BYTE ? 1 : type == GL_UNSIGNED_SHORT ? 2 : 4;
  if (i >= indexBytes / size) return 0;
  switch (type) {
    case GL_UNSIGNED_BYTE: return static_cast<const GLubyte*>(indices)[i];
    case GL_UNSIGNED_SHORT: return static_cast<const GLushort*>(indices)[i];
    default: return static_cast<const GLuint*>(indices)[i];
  }
}

// GL_PATCHES (GL 4.0) too: whether the current program may draw it is programDrawModeError's.
bool validMode(GLenum mode) { return mode <= GL_POLYGON || mode == GL_PATCHES; }

// Large enough for any element of a 32-bit index at any int stride, small enough not to overflow.
constexpr size_t kUnboundedClientBytes = size_t(1) << 62;

// The most vertices one glDrawArrays / glDrawElements may name. A larger count is refused with
// GL_OUT_OF_MEMORY (section 2.5: the command is ignored) rather than allocating its expanded
// vertices (display lists, feedback) or streaming billions of them.
constexpr uint32_t kMaxDrawVertices = uint32_t(1) << 24;

// Draws elements [first, first+count) or the given indices from the current arrays; indices
// readable in [indices, indices + indexBytes), zero beyond.
void drawArraysNow(GlContext& c, GLenum mode, uint32_t first, uint32_t count, GLenum indexType,
                   const void* indices, size_t indexBytes = kUnboundedClientBytes) {
  if ((!c.client.arrays.vertex.enabled && !genericArrayZeroEnabled(c)) || count == 0) return;
  if (count > kMaxDrawVertices) return setError(c, GL_OUT_OF_MEMORY);
  if (c.compilingList || c.feedback.renderMode != GL_RENDER) {
    // The vertices are expanded now. Primitive restart and the base vertex (GL 3.1, 3.2) apply
    // as in a direct draw: each restart index ends a primitive, so the elements fall into runs.
    glint::IndexInput rules;
    rules.type = indexType == GL_UNSIGNED_BYTE    ? glint::IndexType::UInt8
                 : indexType == GL_UNSIGNED_SHORT ? glint::IndexType::UInt16
                                                  : glint::IndexType::UInt32;
    if (indices) applyElementRules(c, rules);
    std::vector<std::vector<uint32_t>> runs(1);
    for (uint32_t i = 0; i < count; ++i) {
      if (!indices) {
        runs.back().push_back(first + i);
        continue;
      }
      const uint32_t index = readIndex(indexType, indices, i, indexBytes);
      if (rules.primitiveRestart && index == rules.restartIndex) {
        if (!runs.back().empty()) runs.emplace_back();
        continue;
      }
      runs.back().push_back(uint32_t(int64_t(index) + rules.baseVertex));
    }
    struct Run {
      std::shared_ptr<VertexBatch> batch;
      std::shared_ptr<const GenericBatch> generic;  // programs' arrays
    };
    std::vector<Run> expanded;
    for (const std::vector<uint32_t>& elements : runs) {
      if (elements.empty()) continue;
      auto batch = std::make_shared<VertexBatch>();
      expandArrays(c, elements, *batch);
      expanded.push_back({batch, captureGenericArrays(c, elements)});
    }
    auto draw = [expanded = std::move(expanded), mode](GlContext& cc) {
      if (!beginStateChange(cc)) return;
      for (const Run& run : expanded) {
        const ListGenericArrays replay(cc, run.generic.get());
        drawBatch(cc, mode, *run.batch);
      }
    };
    if (c.compilingList) {
      c.compilingList->commands.emplace_back(draw);
      if (c.compilingListMode != GL_COMPILE_AND_EXECUTE) return;
    }
    draw(c);
    return;
  }
  if (!beginStateChange(c)) return;
  const ProgramArrayDraw programArrays(c);  // generic attribute arrays apply to this draw
  std::array<glint::VertexAttribute, kAttribCount> attribs{};
  for (const ArrayRef& r : arrayRefs(c)) {
    glint::VertexAttribute& va = attribs[r.slot];
    va.value = r.current;
    if (!r.array->enabled) continue;
    const ClientArray& a = *r.array;
    va.data = arrayBase(a);
    va.type = componentType(a.type);
    va.components = a.size;
    va.normalized = a.normalized;
    va.stride = effectiveStride(a);
    if (a.buffer) {
      size_t offset = reinterpret_cast<uintptr_t>(a.pointer);
      va.sizeBytes = offset < a.buffer->data.size() ? a.buffer->data.size() - offset : 0;
    } else {
      // Client memory has no known extent; the draw reads exactly the elements its indices name
      // (as GL specifies), so the pipeline's robust-access bound is left open rather than found
      // by a pass over every index.
      va.sizeBytes = kUnboundedClientBytes;
    }
    if (r.slot == kAttribNormal && va.components > 3) va.components = 3;
  }
  if (!indices) {
    drawAttributes(c, mode, attribs, first, count, nullptr);
    return;
  }
  glint::IndexInput in;
  in.data = indices;
  in.type = indexType == GL_UNSIGNED_BYTE    ? glint::IndexType::UInt8
            : indexType == GL_UNSIGNED_SHORT ? glint::IndexType::UInt16
                                             : glint::IndexType::UInt32;
  in.sizeBytes = std::min(indexBytes, size_t(count) * (indexType == GL_UNSIGNED_BYTE ? 1 : indexType == GL_UNSIGNED_SHORT ? 2 : 4));
  drawAttributes(c, mode, attribs, 0, count, &in);
}

// Resolves glDrawElements' index pointer (an offset into the element array buffer when bound) and
// how many bytes of indices may be read there: the rest of the buffer object (indices past its
// end read as zero, as with robust buffer access), unbounded for client memory. A mapped buffer
// is INVALID_OPERATION (*ok false).
const void* elementPointer(GlContext& c, const void* indices, size_t* readableBytes, bool* ok) {
  *ok = true;
  *readableBytes = kUnboundedClientBytes;
  if (auto& eb = c.client.arrays.elementArrayBuffer) {
    if (eb->mapped) {
      *ok = false;
      return nullptr;
    }
    size_t offset = reinterpret_cast<uintptr_t>(indices);
    if (offset >= eb->data.size()) {
      static constexpr GLuint kNoIndices = 0;  // any non-null pointer: nothing is read from it
      *readableBytes = 0;
      return &kNoIndices;
    }
    *readableBytes = eb->data.size() - offset;
    return eb->data.data() + offset;
  }
  return indices;
}

void drawElements(GlContext& c, GLenum mode, GLsizei count, GLenum type, const void* indices) {
  if (c.insideBeginEnd) return setError(c, GL_INVALID_OPERATION);
  if (!validMode(mode)) return setError(c, GL_INVALID_ENUM);
  if (count < 0) return setError(c, GL_INVALID_VALUE);
  if (GLenum e = programDrawModeError(c, mode)) return setError(c, e);  // before the type, as Mesa
  if (type != GL_UNSIGNED_BYTE && type != GL_UNSIGNED_SHORT && type != GL_UNSIGNED_INT) return setError(c, GL_INVALID_ENUM);
  if (count == 0) return;
  bool ok;
  size_t readableBytes = 0;
  const void* p = elementPointer(c, indices, &readableBytes, &ok);
  if (!ok) return setError(c, GL_INVALID_OPERATION);
  if (!p) return;
  drawArraysNow(c, mode, 0, uint32_t(count), type, p, readableBytes);
}

void setPointer(GlContext& c, ClientArray& a, int size, GLenum type, GLsizei stride, const void* pointer,
                bool normalized) {
  a.size = size;
  a.type = type;
  a.stride = stride;
  a.pointer = pointer;
  a.normalized = normalized;
  a.buffer = c.client.arrays.arrayBuffer;
}

template <class F>
void pointerCommand(F&& f) {
  immediate([&](GlContext& c) {
    if (c.insideBeginEnd) return setError(c, GL_INVALID_OPERATION);
    if (c.batch.pending()) submitPendingBatch(c);
    f(c);
  });
}

}  // namespace

std::shared_ptr<BufferObject>* bufferBinding(GlContext& c, GLenum target) {
  if (target == GL_ARRAY_BUFFER) return &c.client.arrays.arrayBuffer;
  if (target == GL_ELEMENT_ARRAY_BUFFER) return &c.client.arrays.elementArrayBuffer;
  return extraBufferBinding(c, target);
}

// Sets the current attributes from element i of the enabled arrays and, with the vertex array
// enabled, emits the vertex (glArrayElement, section 2.8).
void arrayElement(GlContext& c, GLint i) {
  const VertexArrayState& a = c.client.arrays;
  CurrentState& cur = c.s.current;
  if (a.normal.enabled) cur.normal = readElement(a.normal, uint32_t(i), {cur.normal, 0.0f}).xyz();
  if (a.color.enabled) setCurrentColor(c, readElement(a.color, uint32_t(i), {0, 0, 0, 1}));
  if (a.secondaryColor.enabled) cur.secondaryColor = readElement(a.secondaryColor, uint32_t(i), {0, 0, 0, 1});
  if (a.fogCoord.enabled) cur.fogCoord = readElement(a.fogCoord, uint32_t(i), {0, 0, 0, 1}).x;
  if (a.edgeFlag.enabled) cur.edgeFlag = readElement(a.edgeFlag, uint32_t(i), {1, 0, 0, 1}).x != 0.0f;
  for (int u = 0; u < kMaxTextureUnits; ++u)
    if (a.texCoord[u].enabled) cur.texCoord[u] = readElement(a.texCoord[u], uint32_t(i), {0, 0, 0, 1});
  if (a.vertex.enabled && c.insideBeginEnd) emitVertex(c, readElement(a.vertex, uint32_t(i), {0, 0, 0, 1}));
}

}  // namespace glint::gl

using namespace glint::gl;

// ---------------------------------------------------------------------------------------------
// Array specification (client state: never compiled into lists)

GLINT_GL_API void GLAPIENTRY glVertexPointer(GLint size, GLenum type, GLsizei stride, const GLvoid* ptr) {
  pointerCommand([&](GlContext& c) {
    if (size < 2 || size > 4 || stride < 0) return setError(c, GL_INVALID_VALUE);
    if (type != GL_SHORT && type != GL_INT && type != GL_FLOAT && type != GL_DOUBLE) return setError(c, GL_INVALID_ENUM);
    setPointer(c, c.client.arrays.vertex, size, type, stride, ptr, false);
  });
}
GLINT_GL_API void GLAPIENTRY glNormalPointer(GLenum type, GLsizei stride, const GLvoid* ptr) {
  pointerCommand([&](GlContext& c) {
    if (stride < 0) return setError(c, GL_INVALID_VALUE);
    if (type != GL_BYTE && type != GL_SHORT && type != GL_INT && type != GL_FLOAT && type != GL_DOUBLE)
      return setError(c, GL_INVALID_ENUM);
    setPointer(c, c.client.arrays.normal, 3, type, stride, ptr, true);
  });
}
GLINT_GL_API void GLAPIENTRY glColorPointer(GLint size, GLenum type, GLsizei stride, const GLvoid* ptr) {
  pointerCommand([&](GlContext& c) {
    if (size < 3 || size > 4 || stride < 0) return setError(c, GL_INVALID_VALUE);
    if (typeSize(type) == 0) return setError(c, GL_INVALID_ENUM);
    setPointer(c, c.client.arrays.color, size, type, stride, ptr, true);
  });
}
GLINT_GL_API void GLAPIENTRY glSecondaryColorPointer(GLint size, GLenum type, GLsizei stride, const GLvoid* ptr) {
  pointerCommand([&](GlContext& c) {
    if (size != 3 || stride < 0) return setError(c, GL_INVALID_VALUE);
    if (typeSize(type) == 0) return setError(c, GL_INVALID_ENUM);
    setPointer(c, c.client.arrays.secondaryColor, size, type, stride, ptr, true);
  });
}
GLINT_GL_ALIAS(glSecondaryColorPointerEXT, glSecondaryColorPointer);
GLINT_GL_API void GLAPIENTRY glFogCoordPointer(GLenum type, GLsizei stride, const GLvoid* ptr) {
  pointerCommand([&](GlContext& c) {
    if (stride < 0) return setError(c, GL_INVALID_VALUE);
    if (type != GL_FLOAT && type != GL_DOUBLE) return setError(c, GL_INVALID_ENUM);
    setPointer(c, c.client.arrays.fogCoord, 1, type, stride, ptr, false);
  });
}
GLINT_GL_ALIAS(glFogCoordPointerEXT, glFogCoordPointer);
GLINT_GL_API void GLAPIENTRY glIndexPointer(GLenum type, GLsizei stride, const GLvoid* ptr) {
  pointerCommand([&](GlContext& c) {
    if (stride < 0) return setError(c, GL_INVALID_VALUE);
    if (type != GL_UNSIGNED_BYTE && type != GL_SHORT && type != GL_INT && type != GL_FLOAT && type != GL_DOUBLE)
      return setError(c, GL_INVALID_ENUM);
    setPointer(c, c.client.arrays.index, 1, type, stride, ptr, false);
  });
}
GLINT_GL_API void GLAPIENTRY glTexCoordPointer(GLint size, GLenum type, GLsizei stride, const GLvoid* ptr) {
  pointerCommand([&](GlContext& c) {
    if (size < 1 || size > 4 || stride < 0) return setError(c, GL_INVALID_VALUE);
    if (type != GL_SHORT && type != GL_INT && type != GL_FLOAT && type != GL_DOUBLE) return setError(c, GL_INVALID_ENUM);
    setPointer(c, c.client.arrays.texCoord[c.client.arrays.clientActiveTexture], size, type, stride, ptr, false);
  });
}
GLINT_GL_API void GLAPIENTRY glEdgeFlagPointer(GLsizei stride, const GLvoid* ptr) {
  pointerCommand([&](GlContext& c) {
    if (stride < 0) return setError(c, GL_INVALID_VALUE);
    setPointer(c, c.client.arrays.edgeFlag, 1, GL_UNSIGNED_BYTE, stride, ptr, false);
  });
}
GLINT_GL_API void GLAPIENTRY glClientActiveTexture(GLenum texture) {
  immediate([&](GlContext& c) {
    if (texture < GL_TEXTURE0 || texture >= GL_TEXTURE0 + kMaxTextureUnits) return setError(c, GL_INVALID_ENUM);
    c.client.arrays.clientActiveTexture = int(texture - GL_TEXTURE0);
  });
}
GLINT_GL_ALIAS(glClientActiveTextureARB, glClientActiveTexture);

GLINT_GL_API void GLAPIENTRY glInterleavedArrays(GLenum format, GLsizei stride, const GLvoid* pointer) {
  pointerCommand([&](GlContext& c) {
    // Table 2.5: flags for texture coords / colour / normal, sizes, colour type and offsets.
    struct Layout { int tc, cs, vs; GLenum ct; bool n; int pc, pn, pv, s; };
    const int f = int(sizeof(GLfloat));
    const int cub = 4 * int(sizeof(GLubyte));
    Layout L{};
    switch (format) {
      case GL_V2F: L = {0, 0, 2, 0, false, 0, 0, 0, 2 * f}; break;
      case GL_V3F: L = {0, 0, 3, 0, false, 0, 0, 0, 3 * f}; break;
      case GL_C4UB_V2F: L = {0, 4, 2, GL_UNSIGNED_BYTE, false, 0, 0, cub, cub + 2 * f}; break;
      case GL_C4UB_V3F: L = {0, 4, 3, GL_UNSIGNED_BYTE, false, 0, 0, cub, cub + 3 * f}; break;
      case GL_C3F_V3F: L = {0, 3, 3, GL_FLOAT, false, 0, 0, 3 * f, 6 * f}; break;
      case GL_N3F_V3F: L = {0, 0, 3, 0, true, 0, 0, 3 * f, 6 * f}; break;
      case GL_C4F_N3F_V3F: L = {0, 4, 3, GL_FLOAT, true, 0, 4 * f, 7 * f, 10 * f}; break;
      case GL_T2F_V3F: L = {2, 0, 3, 0, false, 0, 0, 2 * f, 5 * f}; break;
      case GL_T4F_V4F: L = {4, 0, 4, 0, false, 0, 0, 4 * f, 8 * f}; break;
      case GL_T2F_C4UB_V3F: L = {2, 4, 3, GL_UNSIGNED_BYTE, false, 2 * f, 0, cub + 2 * f, cub + 5 * f}; break;
      case GL_T2F_C3F_V3F: L = {2, 3, 3, GL_FLOAT, false, 2 * f, 0, 5 * f, 8 * f}; break;
      case GL_T2F_N3F_V3F: L = {2, 0, 3, 0, true, 0, 2 * f, 5 * f, 8 * f}; break;
      case GL_T2F_C4F_N3F_V3F: L = {2, 4, 3, GL_FLOAT, true, 2 * f, 6 * f, 9 * f, 12 * f}; break;
      case GL_T4F_C4F_N3F_V4F: L = {4, 4, 4, GL_FLOAT, true, 4 * f, 8 * f, 11 * f, 15 * f}; break;
      default: return setError(c, GL_INVALID_ENUM);
    }
    if (stride < 0) return setError(c, GL_INVALID_VALUE);
    int s = stride == 0 ? L.s : stride;
    const auto* p = static_cast<const uint8_t*>(pointer);
    VertexArrayState& a = c.client.arrays;
    a.edgeFlag.enabled = a.index.enabled = a.secondaryColor.enabled = a.fogCoord.enabled = false;
    ClientArray& tc = a.texCoord[a.clientActiveTexture];
    tc.enabled = L.tc != 0;
    if (L.tc) setPointer(c, tc, L.tc, GL_FLOAT, s, p, false);
    a.color.enabled = L.cs != 0;
    if (L.cs) setPointer(c, a.color, L.cs, L.ct, s, p + L.pc, true);
    a.normal.enabled = L.n;
    if (L.n) setPointer(c, a.normal, 3, GL_FLOAT, s, p + L.pn, true);
    a.vertex.enabled = true;
    setPointer(c, a.vertex, L.vs, GL_FLOAT, s, p + L.pv, false);
  });
}

// ---------------------------------------------------------------------------------------------
// Drawing from arrays

GLINT_GL_API void GLAPIENTRY glArrayElement(GLint i) {
  GlContext* c0 = currentContext();
  if (!c0) return;
  if (c0->compilingList) {
    // Dereferenced now: record the element's values (section 5.4).
    auto batch = std::make_shared<VertexBatch>();
    expandArrays(*c0, {uint32_t(i)}, *batch);
    const VertexArrayState a = c0->client.arrays;
    listable([batch, a](GlContext& c) {
      CurrentState& cur = c.s.current;
      if (a.normal.enabled) cur.normal = batch->attribs[kAttribNormal][0].xyz();
      if (a.color.enabled) setCurrentColor(c, batch->attribs[kAttribColor][0]);
      if (a.secondaryColor.enabled) cur.secondaryColor = batch->attribs[kAttribSecondaryColor][0];
      if (a.fogCoord.enabled) cur.fogCoord = batch->attribs[kAttribFogCoord][0].x;
      if (a.edgeFlag.enabled) cur.edgeFlag = batch->attribs[kAttribEdgeFlag][0].x != 0.0f;
      for (int u = 0; u < kMaxTextureUnits; ++u)
        if (a.texCoord[u].enabled) cur.texCoord[u] = batch->attribs[kAttribTexCoord0 + u][0];
      if (a.vertex.enabled && c.insideBeginEnd) emitVertex(c, batch->attribs[kAttribPosition][0]);
    });
    return;
  }
  arrayElement(*c0, i);
}
GLINT_GL_ALIAS(glArrayElementEXT, glArrayElement);

GLINT_GL_API void GLAPIENTRY glDrawArrays(GLenum mode, GLint first, GLsizei count) {
  immediate([&](GlContext& c) {
    if (c.insideBeginEnd) return setError(c, GL_INVALID_OPERATION);
    if (!validMode(mode)) return setError(c, GL_INVALID_ENUM);
    if (count < 0 || first < 0) return setError(c, GL_INVALID_VALUE);
    if (GLenum e = programDrawModeError(c, mode)) return setError(c, e);
    drawArraysNow(c, mode, uint32_t(first), uint32_t(count), 0, nullptr);
  });
}
GLINT_GL_ALIAS(glDrawArraysEXT, glDrawArrays);
GLINT_GL_API void GLAPIENTRY glDrawElements(GLenum mode, GLsizei count, GLenum type, const GLvoid* indices) {
  immediate([&](GlContext& c) { drawElements(c, mode, count, type, indices); });
}
GLINT_GL_API void GLAPIENTRY glDrawRangeElements(GLenum mode, GLuint start, GLuint end, GLsizei count, GLenum type,
                                                 const GLvoid* indices) {
  immediate([&](GlContext& c) {
    if (end < start) return setError(c, GL_INVALID_VALUE);
    drawElements(c, mode, count, type, indices);
  });
}
GLINT_GL_ALIAS(glDrawRangeElementsEXT, glDrawRangeElements);
GLINT_GL_API void GLAPIENTRY glMultiDrawArrays(GLenum mode, const GLint* first, const GLsizei* count, GLsizei n) {
  immediate([&](GlContext& c) {
    if (n < 0) return setError(c, GL_INVALID_VALUE);
    // Every count is checked before anything is drawn (as Mesa).
    for (GLsizei i = 0; i < n; ++i)
      if (count[i] < 0) return setError(c, GL_INVALID_VALUE);
    for (GLsizei i = 0; i < n; ++i) glDrawArrays(mode, first[i], count[i]);
  });
}
GLINT_GL_ALIAS(glMultiDrawArraysEXT, glMultiDrawArrays);
GLINT_GL_API void GLAPIENTRY glMultiDrawElements(GLenum mode, const GLsizei* count, GLenum type,
                                                 const void* const* indices, GLsizei n) {
  immediate([&](GlContext& c) {
    if (n < 0) return setError(c, GL_INVALID_VALUE);
    for (GLsizei i = 0; i < n; ++i)
      if (count[i] < 0) return setError(c, GL_INVALID_VALUE);
    for (GLsizei i = 0; i < n; ++i) drawElements(c, mode, count[i], type, indices[i]);
  });
}
GLINT_GL_ALIAS(glMultiDrawElementsEXT, glMultiDrawElements);

// ---------------------------------------------------------------------------------------------
// Buffer objects (section 2.9)

GLINT_GL_API void GLAPIENTRY glGenBuffers(GLsizei n, GLuint* buffers) {
  immediate([&](GlContext& c) {
    if (c.insideBeginEnd) return setError(c, GL_INVALID_OPERATION);
    if (n < 0) return setError(c, GL_INVALID_VALUE);
    for (GLsizei i = 0; i < n; ++i) {
      while (c.shared->buffers.count(c.shared->nextBuffer)) ++c.shared->nextBuffer;
      buffers[i] = c.shared->nextBuffer++;
      c.shared->buffers[buffers[i]] = nullptr;  // reserved name, object created at first bind
    }
  });
}
GLINT_GL_API void GLAPIENTRY glBindBuffer(GLenum target, GLuint buffer) {
  immediate([&](GlContext& c) {
    if (c.insideBeginEnd) return setError(c, GL_INVALID_OPERATION);
    auto* binding = bufferBinding(c, target);
    if (!binding) return setError(c, GL_INVALID_ENUM);
    if (c.batch.pending()) submitPendingBatch(c);
    if (buffer == 0) {
      binding->reset();
      return;
    }
    // GL 3.1 core: only names glGenBuffers returned (compatibility contexts may pick their own).
    if (coreProfile(c) && !c.shared->buffers.count(buffer)) return setError(c, GL_INVALID_OPERATION);
    auto& obj = c.shared->buffers[buffer];
    if (!obj) {
      obj = std::make_shared<BufferObject>();
      obj->name = buffer;
    }
    *binding = obj;
  });
}
GLINT_GL_API void GLAPIENTRY glDeleteBuffers(GLsizei n, const GLuint* buffers) {
  immediate([&](GlContext& c) {
    if (c.insideBeginEnd) return setError(c, GL_INVALID_OPERATION);
    if (n < 0) return setError(c, GL_INVALID_VALUE);
    flushRendering(c);
    VertexArrayState& a = c.client.arrays;
    for (GLsizei i = 0; i < n; ++i) {
      if (buffers[i] == 0) continue;
      auto it = c.shared->buffers.find(buffers[i]);
      if (it == c.shared->buffers.end()) continue;
      // Section 2.9: bindings to a deleted buffer revert to 0.
      auto unbind = [&](std::shared_ptr<BufferObject>& b) {
        if (b && b == it->second) b.reset();
      };
      unbind(a.arrayBuffer);
      unbind(a.elementArrayBuffer);
      for (ClientArray* arr : {&a.vertex, &a.normal, &a.color, &a.secondaryColor, &a.fogCoord, &a.index, &a.edgeFlag})
        unbind(arr->buffer);
      for (auto& t : a.texCoord) unbind(t.buffer);
      unbindDeletedBuffer(c, it->second.get());
      c.shared->buffers.erase(it);
    }
  });
}
GLINT_GL_API GLboolean GLAPIENTRY glIsBuffer(GLuint buffer) {
  return immediateReturn<GLboolean>(GL_FALSE, [&](GlContext& c) -> GLboolean {
    auto it = c.shared->buffers.find(buffer);
    return it != c.shared->buffers.end() && it->second ? GL_TRUE : GL_FALSE;
  });
}
GLINT_GL_API void GLAPIENTRY glBufferData(GLenum target, GLsizeiptr size, const GLvoid* data, GLenum usage) {
  immediate([&](GlContext& c) {
    if (c.insideBeginEnd) return setError(c, GL_INVALID_OPERATION);
    auto* binding = bufferBinding(c, target);
    if (!binding) return setError(c, GL_INVALID_ENUM);
    bufferData(c, binding->get(), size, data, usage);
  });
}
GLINT_GL_API void GLAPIENTRY glBufferSubData(GLenum target, GLintptr offset, GLsizeiptr size, const GLvoid* data) {
  immediate([&](GlContext& c) {
    if (c.insideBeginEnd) return setError(c, GL_INVALID_OPERATION);
    auto* binding = bufferBinding(c, target);
    if (!binding) return setError(c, GL_INVALID_ENUM);
    bufferSubData(c, binding->get(), offset, size, data);
  });
}
GLINT_GL_API void GLAPIENTRY glGetBufferSubData(GLenum target, GLintptr offset, GLsizeiptr size, GLvoid* data) {
  immediate([&](GlContext& c) {
    if (c.insideBeginEnd) return setError(c, GL_INVALID_OPERATION);
    auto* binding = bufferBinding(c, target);
    if (!binding) return setError(c, GL_INVALID_ENUM);
    getBufferSubData(c, binding->get(), offset, size, data);
  });
}
GLINT_GL_API GLvoid* GLAPIENTRY glMapBuffer(GLenum target, GLenum access) {
  return immediateReturn<GLvoid*>(nullptr, [&](GlContext& c) -> GLvoid* {
    if (c.insideBeginEnd) return setError(c, GL_INVALID_OPERATION), nullptr;
    auto* binding = bufferBinding(c, target);
    if (!binding) return setError(c, GL_INVALID_ENUM), nullptr;
    return mapBuffer(c, binding->get(), access);
  });
}
GLINT_GL_API GLboolean GLAPIENTRY glUnmapBuffer(GLenum target) {
  return immediateReturn<GLboolean>(GL_FALSE, [&](GlContext& c) -> GLboolean {
    if (c.insideBeginEnd) return setError(c, GL_INVALID_OPERATION), GL_FALSE;
    auto* binding = bufferBinding(c, target);
    if (!binding) return setError(c, GL_INVALID_ENUM), GL_FALSE;
    return unmapBuffer(c, binding->get());
  });
}
GLINT_GL_API void GLAPIENTRY glGetBufferParameteriv(GLenum target, GLenum pname, GLint* params) {
  immediate([&](GlContext& c) {
    if (c.insideBeginEnd) return setError(c, GL_INVALID_OPERATION);
    auto* binding = bufferBinding(c, target);
    if (!binding) return setError(c, GL_INVALID_ENUM);
    if (int64_t value = 0; bufferParameter(c, binding->get(), pname, &value)) *params = GLint(value);
  });
}
GLINT_GL_API void GLAPIENTRY glGetBufferPointerv(GLenum target, GLenum pname, GLvoid** params) {
  immediate([&](GlContext& c) {
    if (c.insideBeginEnd) return setError(c, GL_INVALID_OPERATION);
    auto* binding = bufferBinding(c, target);
    if (!binding || pname != GL_BUFFER_MAP_POINTER) return setError(c, GL_INVALID_ENUM);
    if (!*binding) return setError(c, GL_INVALID_OPERATION);
    *params = (*binding)->mapPointer;
  });
}
GLINT_GL_ALIAS(glGenBuffersARB, glGenBuffers);
GLINT_GL_ALIAS(glBindBufferARB, glBindBuffer);
GLINT_GL_ALIAS(glDeleteBuffersARB, glDeleteBuffers);
GLINT_GL_ALIAS(glIsBufferARB, glIsBuffer);
GLINT_GL_ALIAS(glBufferDataARB, glBufferData);
GLINT_GL_ALIAS(glBufferSubDataARB, glBufferSubData);
GLINT_GL_ALIAS(glGetBufferSubDataARB, glGetBufferSubData);
GLINT_GL_ALIAS(glMapBufferARB, glMapBuffer);
GLINT_GL_ALIAS(glUnmapBufferARB, glUnmapBuffer);
GLINT_GL_ALIAS(glGetBufferParameterivARB, glGetBufferParameteriv);
GLINT_GL_ALIAS(glGetBufferPointervARB, glGetBufferPointerv);
