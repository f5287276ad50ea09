// GL 3.0-3.2 buffer-object commands beyond GL 1.5's: glMapBufferRange and
// glFlushMappedBufferRange (GL 3.0 section 2.9.3, ARB_map_buffer_range), glCopyBufferSubData
// (GL 3.1 section 2.9.5, ARB_copy_buffer) and glGetBufferParameteri64v (GL 3.2). Drawing from a
// mapped buffer is not an error here, as in Mesa's release builds. Buffers live in GlContext::shared (arrays.cpp creates and binds
// them); a mapping is a pointer into the buffer's own store, so flushing a range has nothing to
// copy.
#include "gl/buffer_objects.h"
#include "gl/buffer_state.h"
#include "gl/draw.h"
#include "gl/shader_state.h"

using namespace glint::gl;

GLINT_GL_API void* GLAPIENTRY glMapBufferRange(GLenum target, GLintptr offset, GLsizeiptr length, GLbitfield access) {
  return immediateReturn<void*>(nullptr, [&](GlContext& c) -> void* {
    if (c.insideBeginEnd) return setError(c, GL_INVALID_OPERATION), nullptr;
    std::shared_ptr<BufferObject>* binding = bufferBinding(c, target);
    if (!binding) return setError(c, GL_INVALID_ENUM), nullptr;
    return mapBufferRange(c, binding->get(), offset, length, access);
  });
}

GLINT_GL_API void GLAPIENTRY glFlushMappedBufferRange(GLenum target, GLintptr offset, GLsizeiptr length) {
  immediate([&](GlContext& c) {
    if (c.insideBeginEnd) return setError(c, GL_INVALID_OPERATION);
    std::shared_ptr<BufferObject>* binding = bufferBinding(c, target);
    if (!binding) return setError(c, GL_INVALID_ENUM);
    flushMappedBufferRange(c, binding->get(), offset, length);
  });
}

GLINT_GL_API void GLAPIENTRY glCopyBufferSubData(GLenum readTarget, GLenum writeTarget, GLintptr readOffset,
                                                 GLintptr writeOffset, GLsizeiptr size) {
  immediate([&](GlContext& c) {
    if (c.insideBeginEnd) return setError(c, GL_INVALID_OPERATION);
    std::shared_ptr<BufferObject>* src = bufferBinding(c, readTarget);
    std::shared_ptr<BufferObject>* dst = bufferBinding(c, writeTarget);
    if (!src || !dst) return setError(c, GL_INVALID_ENUM);
    copyBufferSubData(c, src->get(), dst->get(), readOffset, writeOffset, size);
  });
}

GLINT_GL_API void GLAPIENTRY glGetBufferParameteri64v(GLenum target, GLenum pname, GLint64* params) {
  immediate([&](GlContext& c) {
    if (c.insideBeginEnd) return setError(c, GL_INVALID_OPERATION);
    std::shared_ptr<BufferObject>* binding = bufferBinding(c, target);
    if (!binding) return setError(c, GL_INVALID_ENUM);
    if (int64_t value = 0; bufferParameter(c, binding->get(), pname, &value)) *params = value;
  });
}
