// GL 3.0-3.2 buffer-object commands beyond GL 1.5's: glMapBufferRange and
// glFlushMappedBufferRange (GL 3.0 section 2.9.3, ARB_map_buffer_range), glCopyBufferSubData
// (GL 3.1 section 2.9.5, ARB_copy_buffer) and glGetBufferParameteri64v (GL 3.2). Drawing from a
// mapped buffer is not an error here, as in Mesa's release builds. Buffers live in GlContext::shared (arrays.cpp creates and binds
// them); a mapping is a pointer into the buffer's own store, so flushing a range has nothing to
// copy.
#include <algorithm>
#include <cstring>

#include "gl/buffer_state.h"
#include "gl/draw.h"
#include "gl/shader_state.h"

namespace glint::gl {

namespace {

// The binding point of a buffer target of GL 1.5 or GL 3.x; null (INVALID_ENUM) for others.
std::shared_ptr<BufferObject>* targetBinding(GlContext& c, GLenum target) {
  if (target == GL_ARRAY_BUFFER) return &c.client.arrays.arrayBuffer;
  if (target == GL_ELEMENT_ARRAY_BUFFER) return &c.client.arrays.elementArrayBuffer;
  return extraBufferBinding(c, target);
}

constexpr GLbitfield kMapBits = GL_MAP_READ_BIT | GL_MAP_WRITE_BIT | GL_MAP_INVALIDATE_RANGE_BIT |
                                GL_MAP_INVALIDATE_BUFFER_BIT | GL_MAP_FLUSH_EXPLICIT_BIT | GL_MAP_UNSYNCHRONIZED_BIT;

void* mapRange(GlContext& c, GLenum target, GLintptr offset, GLsizeiptr length, GLbitfield access) {
  if (c.insideBeginEnd) return setError(c, GL_INVALID_OPERATION), nullptr;
  std::shared_ptr<BufferObject>* binding = targetBinding(c, target);
  if (!binding) return setError(c, GL_INVALID_ENUM), nullptr;
  if (!*binding) return setError(c, GL_INVALID_OPERATION), nullptr;
  BufferObject& b = **binding;
  // GL 3.0 section 2.9.3's errors, in Mesa's order: ranges and unknown bits are INVALID_VALUE,
  // contradictory bits and a mapped buffer INVALID_OPERATION; so is an empty range (GL 4.5).
  if (offset < 0 || length < 0) return setError(c, GL_INVALID_VALUE), nullptr;
  if (length == 0) return setError(c, GL_INVALID_OPERATION), nullptr;
  if (access & ~kMapBits) return setError(c, GL_INVALID_VALUE), nullptr;
  if (!(access & (GL_MAP_READ_BIT | GL_MAP_WRITE_BIT))) return setError(c, GL_INVALID_OPERATION), nullptr;
  if ((access & GL_MAP_READ_BIT) &&
      (access & (GL_MAP_INVALIDATE_RANGE_BIT | GL_MAP_INVALIDATE_BUFFER_BIT | GL_MAP_UNSYNCHRONIZED_BIT)))
    return setError(c, GL_INVALID_OPERATION), nullptr;
  if ((access & GL_MAP_FLUSH_EXPLICIT_BIT) && !(access & GL_MAP_WRITE_BIT)) return setError(c, GL_INVALID_OPERATION), nullptr;
  if (uint64_t(offset) + uint64_t(length) > b.data.size()) return setError(c, GL_INVALID_VALUE), nullptr;
  if (b.mapped) return setError(c, GL_INVALID_OPERATION), nullptr;
  if (b.data.empty()) return setError(c, GL_OUT_OF_MEMORY), nullptr;
  // Queued draws may still read the store unless the application promised they do not.
  if (!(access & GL_MAP_UNSYNCHRONIZED_BIT)) flushRendering(c);
  b.mapped = true;
  b.mapOffset = offset;
  b.mapLength = length;
  b.mapAccessFlags = access;
  b.access = (access & GL_MAP_READ_BIT) && (access & GL_MAP_WRITE_BIT) ? GL_READ_WRITE
             : (access & GL_MAP_READ_BIT)                               ? GL_READ_ONLY
                                                                        : GL_WRITE_ONLY;
  b.mapPointer = b.data.data() + offset;
  return b.mapPointer;
}

template <class T>
void bufferParameter(GlContext& c, GLenum target, GLenum pname, T* params) {
  if (c.insideBeginEnd) return setError(c, GL_INVALID_OPERATION);
  std::shared_ptr<BufferObject>* binding = targetBinding(c, target);
  if (!binding) return setError(c, GL_INVALID_ENUM);
  if (!*binding) return setError(c, GL_INVALID_OPERATION);
  const BufferObject& b = **binding;
  switch (pname) {
    case GL_BUFFER_SIZE: *params = T(b.data.size()); break;
    case GL_BUFFER_USAGE: *params = T(b.usage); break;
    case GL_BUFFER_ACCESS: *params = T(b.access); break;
    case GL_BUFFER_MAPPED: *params = T(b.mapped ? 1 : 0); break;
    case GL_BUFFER_MAP_OFFSET: *params = T(b.mapOffset); break;
    case GL_BUFFER_MAP_LENGTH: *params = T(b.mapLength); break;
    case GL_BUFFER_ACCESS_FLAGS: *params = T(b.mapAccessFlags); break;
    default: setError(c, GL_INVALID_ENUM);
  }
}

}  // namespace

}  // namespace glint::gl

using namespace glint::gl;

GLINT_GL_API void* GLAPIENTRY glMapBufferRange(GLenum target, GLintptr offset, GLsizeiptr length, GLbitfield access) {
  return immediateReturn<void*>(nullptr, [&](GlContext& c) { return mapRange(c, target, offset, length, access); });
}

GLINT_GL_API void GLAPIENTRY glFlushMappedBufferRange(GLenum target, GLintptr offset, GLsizeiptr length) {
  immediate([&](GlContext& c) {
    if (c.insideBeginEnd) return setError(c, GL_INVALID_OPERATION);
    std::shared_ptr<BufferObject>* binding = targetBinding(c, target);
    if (!binding) return setError(c, GL_INVALID_ENUM);
    if (!*binding) return setError(c, GL_INVALID_OPERATION);
    if (offset < 0 || length < 0) return setError(c, GL_INVALID_VALUE);
    const BufferObject& b = **binding;
    if (!b.mapped || !(b.mapAccessFlags & GL_MAP_FLUSH_EXPLICIT_BIT)) return setError(c, GL_INVALID_OPERATION);
    // Section 2.9.3: the range is relative to the mapping and must lie inside it.
    if (offset + length > b.mapLength) return setError(c, GL_INVALID_VALUE);
  });
}

GLINT_GL_API void GLAPIENTRY glCopyBufferSubData(GLenum readTarget, GLenum writeTarget, GLintptr readOffset,
                                                 GLintptr writeOffset, GLsizeiptr size) {
  immediate([&](GlContext& c) {
    if (c.insideBeginEnd) return setError(c, GL_INVALID_OPERATION);
    std::shared_ptr<BufferObject>* src = targetBinding(c, readTarget);
    std::shared_ptr<BufferObject>* dst = targetBinding(c, writeTarget);
    if (!src || !dst) return setError(c, GL_INVALID_ENUM);
    if (!*src || !*dst) return setError(c, GL_INVALID_OPERATION);
    BufferObject& r = **src;
    BufferObject& w = **dst;
    // GL 3.1 section 2.9.5: negative values, ranges past either end, and overlapping ranges of
    // one buffer are INVALID_VALUE; a mapped buffer INVALID_OPERATION.
    if (r.mapped || w.mapped) return setError(c, GL_INVALID_OPERATION);
    if (readOffset < 0 || writeOffset < 0 || size < 0) return setError(c, GL_INVALID_VALUE);
    if (uint64_t(readOffset) + uint64_t(size) > r.data.size() || uint64_t(writeOffset) + uint64_t(size) > w.data.size())
      return setError(c, GL_INVALID_VALUE);
    if (&r == &w && readOffset < writeOffset + size && writeOffset < readOffset + size) return setError(c, GL_INVALID_VALUE);
    if (size == 0) return;
    flushRendering(c);
    std::memmove(w.data.data() + writeOffset, r.data.data() + readOffset, size_t(size));
  });
}

GLINT_GL_API void GLAPIENTRY glGetBufferParameteri64v(GLenum target, GLenum pname, GLint64* params) {
  immediate([&](GlContext& c) { bufferParameter(c, target, pname, params); });
}
