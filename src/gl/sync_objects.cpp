// GL 3.2 sync objects (section 5.2, ARB_sync): glFenceSync, glIsSync, glDeleteSync,
// glClientWaitSync, glWaitSync, glGetSynciv. A fence is signalled when the work queued before it
// has executed: at once when nothing is queued, else when the device next runs out of queued
// work (a wait flushes the queue; glint's device executes a flush synchronously, so a wait never
// times out once it flushed).
#include <algorithm>

#include "gl/buffer_state.h"
#include "gl/draw.h"

namespace glint::gl {
namespace {

SyncObject* findSync(GlContext& c, GLsync sync) {
  if (!c.bufferPrivate) return nullptr;
  BufferState& b = bufferState(c);
  auto it = b.syncs.find(reinterpret_cast<const SyncObject*>(sync));
  return it == b.syncs.end() ? nullptr : it->second.get();
}

bool queuedWork(const GlContext& c) { return c.batch.pending() || (c.device && c.device->hasPendingWork()); }

// Whether `s` is signalled now (without waiting): an unsignalled fence becomes signalled when the
// queue it waited behind has drained.
bool poll(GlContext& c, SyncObject& s) {
  if (!s.signaled && !queuedWork(c)) s.signaled = true;
  return s.signaled;
}

}  // namespace
}  // namespace glint::gl

using namespace glint::gl;

GLINT_GL_API GLsync GLAPIENTRY glFenceSync(GLenum condition, GLbitfield flags) {
  return immediateReturn<GLsync>(nullptr, [&](GlContext& c) -> GLsync {
    if (c.insideBeginEnd) return setError(c, GL_INVALID_OPERATION), nullptr;
    if (condition != GL_SYNC_GPU_COMMANDS_COMPLETE) return setError(c, GL_INVALID_ENUM), nullptr;
    if (flags != 0) return setError(c, GL_INVALID_VALUE), nullptr;
    auto s = std::make_unique<SyncObject>();
    s->signaled = !queuedWork(c);
    const SyncObject* key = s.get();
    bufferState(c).syncs.emplace(key, std::move(s));
    return reinterpret_cast<GLsync>(const_cast<SyncObject*>(key));
  });
}

GLINT_GL_API GLboolean GLAPIENTRY glIsSync(GLsync sync) {
  return immediateReturn<GLboolean>(GL_FALSE, [&](GlContext& c) -> GLboolean {
    if (c.insideBeginEnd) return setError(c, GL_INVALID_OPERATION), GL_FALSE;
    return findSync(c, sync) ? GL_TRUE : GL_FALSE;
  });
}

GLINT_GL_API void GLAPIENTRY glDeleteSync(GLsync sync) {
  immediate([&](GlContext& c) {
    if (c.insideBeginEnd) return setError(c, GL_INVALID_OPERATION);
    if (!sync) return;  // section 5.2: zero is silently ignored
    if (!findSync(c, sync)) return setError(c, GL_INVALID_VALUE);
    bufferState(c).syncs.erase(reinterpret_cast<const SyncObject*>(sync));
  });
}

GLINT_GL_API GLenum GLAPIENTRY glClientWaitSync(GLsync sync, GLbitfield flags, GLuint64 timeout) {
  return immediateReturn<GLenum>(GL_WAIT_FAILED, [&](GlContext& c) -> GLenum {
    if (c.insideBeginEnd) return setError(c, GL_INVALID_OPERATION), GL_WAIT_FAILED;
    SyncObject* s = findSync(c, sync);
    if (!s) return setError(c, GL_INVALID_VALUE), GL_WAIT_FAILED;
    if (flags & ~GLbitfield(GL_SYNC_FLUSH_COMMANDS_BIT)) return setError(c, GL_INVALID_VALUE), GL_WAIT_FAILED;
    if (poll(c, *s)) return GL_ALREADY_SIGNALED;
    // A zero timeout only tests (section 5.2.1); any other wait runs the queue to completion.
    if (timeout == 0) return GL_TIMEOUT_EXPIRED;
    flushRendering(c);
    s->signaled = true;
    return GL_CONDITION_SATISFIED;
  });
}

GLINT_GL_API void GLAPIENTRY glWaitSync(GLsync sync, GLbitfield flags, GLuint64 timeout) {
  immediate([&](GlContext& c) {
    if (c.insideBeginEnd) return setError(c, GL_INVALID_OPERATION);
    if (!findSync(c, sync)) return setError(c, GL_INVALID_VALUE);
    if (flags != 0 || timeout != GL_TIMEOUT_IGNORED) return setError(c, GL_INVALID_VALUE);
    // The server waits in order anyway: commands after this one run after those before the fence.
  });
}

GLINT_GL_API void GLAPIENTRY glGetSynciv(GLsync sync, GLenum pname, GLsizei bufSize, GLsizei* length, GLint* values) {
  immediate([&](GlContext& c) {
    if (c.insideBeginEnd) return setError(c, GL_INVALID_OPERATION);
    SyncObject* s = findSync(c, sync);
    if (!s) return setError(c, GL_INVALID_VALUE);
    GLint v = 0;
    switch (pname) {
      case GL_OBJECT_TYPE: v = GL_SYNC_FENCE; break;
      case GL_SYNC_CONDITION: v = GL_SYNC_GPU_COMMANDS_COMPLETE; break;
      case GL_SYNC_FLAGS: v = 0; break;
      case GL_SYNC_STATUS: v = poll(c, *s) ? GL_SIGNALED : GL_UNSIGNALED; break;
      default: return setError(c, GL_INVALID_ENUM);
    }
    if (bufSize < 0) return setError(c, GL_INVALID_VALUE);
    if (bufSize >= 1 && values) values[0] = v;
    if (length) *length = bufSize >= 1 ? 1 : 0;
  });
}
