// Operations on one buffer object (see buffer_objects.h): data, immutable storage, sub-data,
// mappings, copies, parameters. A buffer's store is a std::vector that only glBufferData
// reallocates, so a mapping (a pointer into it) stays valid until unmapped, and for immutable
// storage (glBufferStorage: no glBufferData) a persistent mapping stays valid for good.
#include "gl/buffer_objects.h"

#include <cstring>
#include <new>

#include "gl/draw.h"

namespace glint::gl {
namespace {

constexpr GLbitfield kMapBits = GL_MAP_READ_BIT | GL_MAP_WRITE_BIT | GL_MAP_INVALIDATE_RANGE_BIT |
                                GL_MAP_INVALIDATE_BUFFER_BIT | GL_MAP_FLUSH_EXPLICIT_BIT | GL_MAP_UNSYNCHRONIZED_BIT |
                                GL_MAP_PERSISTENT_BIT | GL_MAP_COHERENT_BIT;
constexpr GLbitfield kStorageBits = GL_MAP_READ_BIT | GL_MAP_WRITE_BIT | GL_MAP_PERSISTENT_BIT | GL_MAP_COHERENT_BIT |
                                    GL_DYNAMIC_STORAGE_BIT | GL_CLIENT_STORAGE_BIT;

// The storage flags of a store glBufferData made (GL 4.4 table 6.3): never mapped persistently.
constexpr GLbitfield kMutableStorage = GL_MAP_READ_BIT | GL_MAP_WRITE_BIT | GL_DYNAMIC_STORAGE_BIT;

// glint's limit on one buffer object: larger stores are refused as out of memory up front (with
// overcommit a huge allocation may "succeed" and fail only when touched).
constexpr GLsizeiptr kMaxBufferBytes = GLsizeiptr(1) << 31;

// A mapping the buffer's other commands must respect: any but a persistent one (GL 4.4 section
// 6.2: commands may use a buffer while it is mapped persistently).
bool mappedExclusively(const BufferObject& b) { return b.mapped && !(b.mapAccessFlags & GL_MAP_PERSISTENT_BIT); }

void clearMapping(BufferObject& b) {
  b.mapped = false;
  b.mapPointer = nullptr;
  b.mapOffset = b.mapLength = 0;
  b.mapAccessFlags = 0;
}

// Replaces the store with `size` bytes of `data` (zeros without data); false after OUT_OF_MEMORY.
bool allocate(GlContext& c, BufferObject& b, GLsizeiptr size, const void* data) {
  if (size > kMaxBufferBytes) return setError(c, GL_OUT_OF_MEMORY), false;
  flushRendering(c);
  try {
    b.data.assign(size_t(size), 0);
  } catch (const std::bad_alloc&) {
    return setError(c, GL_OUT_OF_MEMORY), false;
  }
  if (data && size > 0) std::memcpy(b.data.data(), data, size_t(size));  // size 0: no store to copy into
  clearMapping(b);
  return true;
}

}  // namespace

void bufferData(GlContext& c, BufferObject* b, GLsizeiptr size, const void* data, GLenum usage) {
  if (size < 0) return setError(c, GL_INVALID_VALUE);
  switch (usage) {
    case GL_STREAM_DRAW: case GL_STREAM_READ: case GL_STREAM_COPY: case GL_STATIC_DRAW: case GL_STATIC_READ:
    case GL_STATIC_COPY: case GL_DYNAMIC_DRAW: case GL_DYNAMIC_READ: case GL_DYNAMIC_COPY: break;
    default: return setError(c, GL_INVALID_ENUM);
  }
  if (!b || b->immutable) return setError(c, GL_INVALID_OPERATION);
  if (!allocate(c, *b, size, data)) return;
  b->usage = usage;
  b->storageFlags = kMutableStorage;
}

void bufferStorage(GlContext& c, BufferObject* b, GLsizeiptr size, const void* data, GLbitfield flags) {
  if (!b) return setError(c, GL_INVALID_OPERATION);
  // GL 4.4 section 6.2's errors in Mesa's order.
  if (size <= 0 || (flags & ~kStorageBits)) return setError(c, GL_INVALID_VALUE);
  if ((flags & GL_MAP_PERSISTENT_BIT) && !(flags & (GL_MAP_READ_BIT | GL_MAP_WRITE_BIT))) return setError(c, GL_INVALID_VALUE);
  if ((flags & GL_MAP_COHERENT_BIT) && !(flags & GL_MAP_PERSISTENT_BIT)) return setError(c, GL_INVALID_VALUE);
  if (b->immutable) return setError(c, GL_INVALID_OPERATION);
  if (!allocate(c, *b, size, data)) return;
  b->immutable = true;
  b->storageFlags = flags;
  b->usage = GL_DYNAMIC_DRAW;  // GL 4.4 table 6.3: BUFFER_USAGE of immutable storage
}

void bufferSubData(GlContext& c, BufferObject* b, GLintptr offset, GLsizeiptr size, const void* data) {
  if (!b) return setError(c, GL_INVALID_OPERATION);
  if (!validRange(offset, size, b->data.size())) return setError(c, GL_INVALID_VALUE);
  // Writing into the mapped range is INVALID_OPERATION; Mesa lets writes beside a
  // glMapBufferRange range through.
  if (mappedExclusively(*b) && offset < b->mapOffset + b->mapLength && b->mapOffset < offset + size)
    return setError(c, GL_INVALID_OPERATION);
  if (b->immutable && !(b->storageFlags & GL_DYNAMIC_STORAGE_BIT)) return setError(c, GL_INVALID_OPERATION);
  flushRendering(c);
  if (size && data) std::memcpy(b->data.data() + offset, data, size_t(size));
}

void getBufferSubData(GlContext& c, BufferObject* b, GLintptr offset, GLsizeiptr size, void* data) {
  if (!b) return setError(c, GL_INVALID_OPERATION);
  if (!validRange(offset, size, b->data.size())) return setError(c, GL_INVALID_VALUE);
  if (mappedExclusively(*b)) return setError(c, GL_INVALID_OPERATION);
  flushRendering(c);
  if (size && data) std::memcpy(data, b->data.data() + offset, size_t(size));
}

void* mapBuffer(GlContext& c, BufferObject* b, GLenum access) {
  GLbitfield bits = 0;
  switch (access) {
    case GL_READ_ONLY: bits = GL_MAP_READ_BIT; break;
    case GL_WRITE_ONLY: bits = GL_MAP_WRITE_BIT; break;
    case GL_READ_WRITE: bits = GL_MAP_READ_BIT | GL_MAP_WRITE_BIT; break;
    default: return setError(c, GL_INVALID_ENUM), nullptr;
  }
  if (!b || b->mapped) return setError(c, GL_INVALID_OPERATION), nullptr;
  if (b->immutable && (bits & ~b->storageFlags)) return setError(c, GL_INVALID_OPERATION), nullptr;
  flushRendering(c);
  b->mapped = true;
  b->access = access;
  b->mapPointer = b->data.data();
  b->mapOffset = 0;
  b->mapLength = int64_t(b->data.size());
  b->mapAccessFlags = bits;
  return b->mapPointer;
}

void* mapBufferRange(GlContext& c, BufferObject* b, GLintptr offset, GLsizeiptr length, GLbitfield access) {
  if (!b) return setError(c, GL_INVALID_OPERATION), nullptr;
  // GL 3.0 section 2.9.3's errors (and GL 4.4's for storage flags), in Mesa's order: ranges and
  // unknown bits are INVALID_VALUE, contradictory bits and a mapped buffer INVALID_OPERATION; so
  // is an empty range (GL 4.5).
  if (offset < 0 || length < 0) return setError(c, GL_INVALID_VALUE), nullptr;
  if (length == 0) return setError(c, GL_INVALID_OPERATION), nullptr;
  if (access & ~kMapBits) return setError(c, GL_INVALID_VALUE), nullptr;
  if (!(access & (GL_MAP_READ_BIT | GL_MAP_WRITE_BIT))) return setError(c, GL_INVALID_OPERATION), nullptr;
  if ((access & GL_MAP_READ_BIT) &&
      (access & (GL_MAP_INVALIDATE_RANGE_BIT | GL_MAP_INVALIDATE_BUFFER_BIT | GL_MAP_UNSYNCHRONIZED_BIT)))
    return setError(c, GL_INVALID_OPERATION), nullptr;
  if ((access & GL_MAP_FLUSH_EXPLICIT_BIT) && !(access & GL_MAP_WRITE_BIT)) return setError(c, GL_INVALID_OPERATION), nullptr;
  constexpr GLbitfield kStorageChecked = GL_MAP_READ_BIT | GL_MAP_WRITE_BIT | GL_MAP_PERSISTENT_BIT | GL_MAP_COHERENT_BIT;
  if (access & kStorageChecked & ~b->storageFlags) return setError(c, GL_INVALID_OPERATION), nullptr;
  if (!validRange(offset, length, b->data.size())) return setError(c, GL_INVALID_VALUE), nullptr;
  if (b->mapped) return setError(c, GL_INVALID_OPERATION), nullptr;
  if (b->data.empty()) return setError(c, GL_OUT_OF_MEMORY), nullptr;
  // Queued draws may still read the store unless the application promised they do not.
  if (!(access & GL_MAP_UNSYNCHRONIZED_BIT)) flushRendering(c);
  b->mapped = true;
  b->mapOffset = offset;
  b->mapLength = length;
  b->mapAccessFlags = access;
  b->access = (access & GL_MAP_READ_BIT) && (access & GL_MAP_WRITE_BIT) ? GL_READ_WRITE
              : (access & GL_MAP_READ_BIT)                               ? GL_READ_ONLY
                                                                         : GL_WRITE_ONLY;
  b->mapPointer = b->data.data() + offset;
  return b->mapPointer;
}

GLboolean unmapBuffer(GlContext& c, BufferObject* b) {
  if (!b || !b->mapped) return setError(c, GL_INVALID_OPERATION), GL_FALSE;
  clearMapping(*b);
  return GL_TRUE;
}

void flushMappedBufferRange(GlContext& c, BufferObject* b, GLintptr offset, GLsizeiptr length) {
  if (!b) return setError(c, GL_INVALID_OPERATION);
  if (offset < 0 || length < 0) return setError(c, GL_INVALID_VALUE);
  if (!b->mapped || !(b->mapAccessFlags & GL_MAP_FLUSH_EXPLICIT_BIT)) return setError(c, GL_INVALID_OPERATION);
  // Section 2.9.3: the range is relative to the mapping and must lie inside it.
  if (!validRange(offset, length, size_t(b->mapLength))) return setError(c, GL_INVALID_VALUE);
}

void copyBufferSubData(GlContext& c, BufferObject* r, BufferObject* w, GLintptr readOffset, GLintptr writeOffset,
                       GLsizeiptr size) {
  if (!r || !w) return setError(c, GL_INVALID_OPERATION);
  // GL 3.1 section 2.9.5: a mapped buffer is INVALID_OPERATION; negative values, ranges past
  // either end, and overlapping ranges of one buffer INVALID_VALUE.
  if (mappedExclusively(*r) || mappedExclusively(*w)) return setError(c, GL_INVALID_OPERATION);
  if (!validRange(readOffset, size, r->data.size()) || !validRange(writeOffset, size, w->data.size()))
    return setError(c, GL_INVALID_VALUE);
  if (r == w && readOffset < writeOffset + size && writeOffset < readOffset + size) return setError(c, GL_INVALID_VALUE);
  if (size == 0) return;
  flushRendering(c);
  std::memmove(w->data.data() + writeOffset, r->data.data() + readOffset, size_t(size));
}

bool bufferParameter(GlContext& c, const BufferObject* b, GLenum pname, int64_t* value) {
  if (!b) return setError(c, GL_INVALID_OPERATION), false;
  switch (pname) {
    case GL_BUFFER_SIZE: *value = int64_t(b->data.size()); return true;
    case GL_BUFFER_USAGE: *value = b->usage; return true;
    case GL_BUFFER_ACCESS: *value = b->access; return true;
    case GL_BUFFER_MAPPED: *value = b->mapped ? 1 : 0; return true;
    case GL_BUFFER_MAP_OFFSET: *value = b->mapOffset; return true;
    case GL_BUFFER_MAP_LENGTH: *value = b->mapLength; return true;
    case GL_BUFFER_ACCESS_FLAGS: *value = b->mapAccessFlags; return true;
    case GL_BUFFER_IMMUTABLE_STORAGE: *value = b->immutable ? 1 : 0; return true;
    case GL_BUFFER_STORAGE_FLAGS: *value = b->storageFlags; return true;
    default: return setError(c, GL_INVALID_ENUM), false;
  }
}

void invalidateBufferSubData(GlContext& c, BufferObject* b, GLintptr offset, GLsizeiptr length) {
  if (!b) return setError(c, GL_INVALID_VALUE);  // GL 4.3 section 6.5: a name that is no buffer
  if (!validRange(offset, length, b->data.size())) return setError(c, GL_INVALID_VALUE);
  if (mappedExclusively(*b)) return setError(c, GL_INVALID_OPERATION);
}

}  // namespace glint::gl
