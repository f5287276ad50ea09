// Operations on one buffer object, shared by the commands that edit the buffer bound to a target
// (glBufferData, glMapBufferRange, ...: arrays.cpp, buffer_maps.cpp) and their direct-state-access
// twins that name it (glNamedBufferData, glMapNamedBufferRange, ...: GL 4.5, buffer_dsa.cpp).
// Each records the spec's error and changes nothing when the arguments are wrong; `b` may be null
// (no buffer bound or named: INVALID_OPERATION where the spec checks it, after the argument checks
// that come first in Mesa's order).
#pragma once

#include <GL/gl.h>
#include <GL/glext.h>

#include "gl/context.h"

namespace glint::gl {

// The binding point of a buffer target (glBindBuffer's); null for a target that is none.
// arrays.cpp.
std::shared_ptr<BufferObject>* bufferBinding(GlContext& c, GLenum target);

void bufferData(GlContext& c, BufferObject* b, GLsizeiptr size, const void* data, GLenum usage);
// glBufferStorage (GL 4.4 section 6.2): immutable storage with the given flags.
void bufferStorage(GlContext& c, BufferObject* b, GLsizeiptr size, const void* data, GLbitfield flags);
void bufferSubData(GlContext& c, BufferObject* b, GLintptr offset, GLsizeiptr size, const void* data);
void getBufferSubData(GlContext& c, BufferObject* b, GLintptr offset, GLsizeiptr size, void* data);
void* mapBuffer(GlContext& c, BufferObject* b, GLenum access);
void* mapBufferRange(GlContext& c, BufferObject* b, GLintptr offset, GLsizeiptr length, GLbitfield access);
GLboolean unmapBuffer(GlContext& c, BufferObject* b);
void flushMappedBufferRange(GlContext& c, BufferObject* b, GLintptr offset, GLsizeiptr length);
void copyBufferSubData(GlContext& c, BufferObject* read, BufferObject* write, GLintptr readOffset, GLintptr writeOffset,
                       GLsizeiptr size);
// glGetBufferParameter{iv,i64v}: one value of `pname`; false after the error (INVALID_ENUM for
// other pnames).
bool bufferParameter(GlContext& c, const BufferObject* b, GLenum pname, int64_t* value);
// glInvalidateBufferSubData (GL 4.3 section 6.5): the range's contents become undefined; glint
// keeps them, so only the errors remain.
void invalidateBufferSubData(GlContext& c, BufferObject* b, GLintptr offset, GLsizeiptr length);

// Whether [offset, offset + size) is a valid range of a store of `storeSize` bytes (no overflow).
inline bool validRange(int64_t offset, int64_t size, size_t storeSize) {
  return offset >= 0 && size >= 0 && uint64_t(offset) <= storeSize && uint64_t(size) <= storeSize - uint64_t(offset);
}

}  // namespace glint::gl
