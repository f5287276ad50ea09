// Buffer objects without binding them: GL 4.5's direct state access commands (section 6,
// ARB_direct_state_access: glCreateBuffers, glNamedBuffer*, glMapNamedBuffer*, ...), glBufferStorage
// (GL 4.4, ARB_buffer_storage) and glInvalidateBufferData / SubData (GL 4.3). Each names its
// buffer and runs the same operation as its bind-to-edit twin (buffer_objects.h).
#include <cstring>
#include <memory>

#include "gl/buffer_objects.h"
#include "gl/buffer_state.h"
#include "gl/draw.h"

namespace glint::gl {
namespace {

// The buffer a direct-state-access command names: null after INVALID_OPERATION (GL 4.5 section
// 6: a name that is not a buffer object, including one glGenBuffers returned but no bind created).
BufferObject* namedBuffer(GlContext& c, GLuint name) {
  auto it = c.shared->buffers.find(name);
  if (name == 0 || it == c.shared->buffers.end() || !it->second) return setError(c, GL_INVALID_OPERATION), nullptr;
  return it->second.get();
}

// The immediate() prologue of these commands: nothing inside glBegin/glEnd.
template <class F>
void named(F&& command) {
  immediate([&](GlContext& c) {
    if (c.insideBeginEnd) return setError(c, GL_INVALID_OPERATION);
    command(c);
  });
}

template <class R, class F>
R namedReturn(R fallback, F&& command) {
  return immediateReturn<R>(fallback, [&](GlContext& c) -> R {
    if (c.insideBeginEnd) return setError(c, GL_INVALID_OPERATION), fallback;
    return command(c);
  });
}

}  // namespace
}  // namespace glint::gl

using namespace glint::gl;

GLINT_GL_API void GLAPIENTRY glCreateBuffers(GLsizei n, GLuint* buffers) {
  named([&](GlContext& c) {
    if (n < 0) return setError(c, GL_INVALID_VALUE);
    // Unlike glGenBuffers, the objects exist at once (GL 4.5 section 6.1).
    for (GLsizei i = 0; i < n; ++i) {
      while (c.shared->buffers.count(c.shared->nextBuffer) || c.shared->nextBuffer == 0) ++c.shared->nextBuffer;
      auto b = std::make_shared<BufferObject>();
      b->name = c.shared->nextBuffer++;
      buffers[i] = b->name;
      c.shared->buffers[b->name] = std::move(b);
    }
  });
}

GLINT_GL_API void GLAPIENTRY glBufferStorage(GLenum target, GLsizeiptr size, const void* data, GLbitfield flags) {
  named([&](GlContext& c) {
    std::shared_ptr<BufferObject>* binding = bufferBinding(c, target);
    if (!binding) return setError(c, GL_INVALID_ENUM);
    bufferStorage(c, binding->get(), size, data, flags);
  });
}

GLINT_GL_API void GLAPIENTRY glNamedBufferStorage(GLuint buffer, GLsizeiptr size, const void* data, GLbitfield flags) {
  named([&](GlContext& c) {
    if (BufferObject* b = namedBuffer(c, buffer)) bufferStorage(c, b, size, data, flags);
  });
}

GLINT_GL_API void GLAPIENTRY glNamedBufferData(GLuint buffer, GLsizeiptr size, const void* data, GLenum usage) {
  named([&](GlContext& c) {
    if (BufferObject* b = namedBuffer(c, buffer)) bufferData(c, b, size, data, usage);
  });
}

GLINT_GL_API void GLAPIENTRY glNamedBufferSubData(GLuint buffer, GLintptr offset, GLsizeiptr size, const void* data) {
  named([&](GlContext& c) {
    if (BufferObject* b = namedBuffer(c, buffer)) bufferSubData(c, b, offset, size, data);
  });
}

GLINT_GL_API void GLAPIENTRY glGetNamedBufferSubData(GLuint buffer, GLintptr offset, GLsizeiptr size, void* data) {
  named([&](GlContext& c) {
    if (BufferObject* b = namedBuffer(c, buffer)) getBufferSubData(c, b, offset, size, data);
  });
}

GLINT_GL_API void GLAPIENTRY glCopyNamedBufferSubData(GLuint readBuffer, GLuint writeBuffer, GLintptr readOffset,
                                                      GLintptr writeOffset, GLsizeiptr size) {
  named([&](GlContext& c) {
    BufferObject* r = namedBuffer(c, readBuffer);
    if (!r) return;
    if (BufferObject* w = namedBuffer(c, writeBuffer)) copyBufferSubData(c, r, w, readOffset, writeOffset, size);
  });
}

GLINT_GL_API void* GLAPIENTRY glMapNamedBuffer(GLuint buffer, GLenum access) {
  return namedReturn<void*>(nullptr, [&](GlContext& c) -> void* {
    BufferObject* b = namedBuffer(c, buffer);
    return b ? mapBuffer(c, b, access) : nullptr;
  });
}

GLINT_GL_API void* GLAPIENTRY glMapNamedBufferRange(GLuint buffer, GLintptr offset, GLsizeiptr length, GLbitfield access) {
  return namedReturn<void*>(nullptr, [&](GlContext& c) -> void* {
    BufferObject* b = namedBuffer(c, buffer);
    return b ? mapBufferRange(c, b, offset, length, access) : nullptr;
  });
}

GLINT_GL_API GLboolean GLAPIENTRY glUnmapNamedBuffer(GLuint buffer) {
  return namedReturn<GLboolean>(GL_FALSE, [&](GlContext& c) -> GLboolean {
    BufferObject* b = namedBuffer(c, buffer);
    return b ? unmapBuffer(c, b) : GL_FALSE;
  });
}

GLINT_GL_API void GLAPIENTRY glFlushMappedNamedBufferRange(GLuint buffer, GLintptr offset, GLsizeiptr length) {
  named([&](GlContext& c) {
    if (BufferObject* b = namedBuffer(c, buffer)) flushMappedBufferRange(c, b, offset, length);
  });
}

GLINT_GL_API void GLAPIENTRY glGetNamedBufferParameteriv(GLuint buffer, GLenum pname, GLint* params) {
  named([&](GlContext& c) {
    BufferObject* b = namedBuffer(c, buffer);
    if (int64_t value = 0; b && bufferParameter(c, b, pname, &value)) *params = GLint(value);
  });
}

GLINT_GL_API void GLAPIENTRY glGetNamedBufferParameteri64v(GLuint buffer, GLenum pname, GLint64* params) {
  named([&](GlContext& c) {
    BufferObject* b = namedBuffer(c, buffer);
    if (int64_t value = 0; b && bufferParameter(c, b, pname, &value)) *params = value;
  });
}

GLINT_GL_API void GLAPIENTRY glGetNamedBufferPointerv(GLuint buffer, GLenum pname, void** params) {
  named([&](GlContext& c) {
    BufferObject* b = namedBuffer(c, buffer);
    if (!b) return;
    if (pname != GL_BUFFER_MAP_POINTER) return setError(c, GL_INVALID_ENUM);
    *params = b->mapPointer;
  });
}

// GL 4.3 section 6.5: a name that is not a buffer is INVALID_VALUE here.
GLINT_GL_API void GLAPIENTRY glInvalidateBufferSubData(GLuint buffer, GLintptr offset, GLsizeiptr length) {
  named([&](GlContext& c) {
    auto it = c.shared->buffers.find(buffer);
    invalidateBufferSubData(c, it == c.shared->buffers.end() ? nullptr : it->second.get(), offset, length);
  });
}

GLINT_GL_API void GLAPIENTRY glInvalidateBufferData(GLuint buffer) {
  named([&](GlContext& c) {
    auto it = c.shared->buffers.find(buffer);
    BufferObject* b = it == c.shared->buffers.end() ? nullptr : it->second.get();
    invalidateBufferSubData(c, b, 0, b ? GLsizeiptr(b->data.size()) : 0);
  });
}
