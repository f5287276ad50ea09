// Debug output (GL 4.3 chapter 20, KHR_debug; see debug_messages.h): glDebugMessageCallback,
// glDebugMessageControl, glDebugMessageInsert, glGetDebugMessageLog, glPushDebugGroup,
// glPopDebugGroup, glObjectLabel, glGetObjectLabel, glObjectPtrLabel, glGetObjectPtrLabel, and
// ARB_debug_output's names of the first four. Validation follows the spec in Mesa's order.
#include "gl/debug_messages.h"

#include <algorithm>
#include <cstring>
#include <memory>

#include "gl/buffer_state.h"
#include "gl/context.h"
#include "gl/draw.h"
#include "gl/fbo_core.h"
#include "gl/shader_state.h"
#include "gl/texture_core.h"
#include "gl/transform_feedback.h"

namespace glint::gl {
namespace {

constexpr uint8_t kAllSeverities = 0xF;

// Indices into DebugFilter::namespaces and the severity bits; -1 / 0 for a value that is none.
int sourceIndex(GLenum source) {
  return source >= GL_DEBUG_SOURCE_API && source <= GL_DEBUG_SOURCE_OTHER ? int(source - GL_DEBUG_SOURCE_API) : -1;
}
int typeIndex(GLenum type) {
  if (type >= GL_DEBUG_TYPE_ERROR && type <= GL_DEBUG_TYPE_OTHER) return int(type - GL_DEBUG_TYPE_ERROR);
  if (type >= GL_DEBUG_TYPE_MARKER && type <= GL_DEBUG_TYPE_POP_GROUP) return 6 + int(type - GL_DEBUG_TYPE_MARKER);
  return -1;
}
uint8_t severityBit(GLenum severity) {
  switch (severity) {
    case GL_DEBUG_SEVERITY_HIGH: return 1;
    case GL_DEBUG_SEVERITY_MEDIUM: return 2;
    case GL_DEBUG_SEVERITY_LOW: return 4;
    case GL_DEBUG_SEVERITY_NOTIFICATION: return 8;
    default: return 0;
  }
}

DebugFilter::Namespace& filterNamespace(DebugFilter& f, int source, int type) {
  return f.namespaces[size_t(source * DebugFilter::kTypes + type)];
}

bool enabled(DebugFilter& f, GLenum source, GLenum type, GLuint id, GLenum severity) {
  const int s = sourceIndex(source), t = typeIndex(type);
  if (s < 0 || t < 0) return false;
  DebugFilter::Namespace& ns = filterNamespace(f, s, t);
  auto it = ns.ids.find(id);
  return ((it != ns.ids.end() ? it->second : ns.defaults) & severityBit(severity)) != 0;
}

// glDebugMessageControl without ids: the severity bits of every matching namespace and of the ids
// named in it (ids whose bits become the default are forgotten).
void setBySeverity(DebugFilter& f, int source, int type, uint8_t bits, bool on) {
  for (int s = 0; s < DebugFilter::kSources; ++s) {
    if (source >= 0 && s != source) continue;
    for (int t = 0; t < DebugFilter::kTypes; ++t) {
      if (type >= 0 && t != type) continue;
      DebugFilter::Namespace& ns = filterNamespace(f, s, t);
      ns.defaults = on ? uint8_t(ns.defaults | bits) : uint8_t(ns.defaults & ~bits);
      for (auto it = ns.ids.begin(); it != ns.ids.end();) {
        it->second = on ? uint8_t(it->second | bits) : uint8_t(it->second & ~bits);
        it = it->second == ns.defaults ? ns.ids.erase(it) : std::next(it);
      }
    }
  }
}

// With ids: each id of the one namespace, for every severity.
void setById(DebugFilter& f, int source, int type, GLuint id, bool on) {
  DebugFilter::Namespace& ns = filterNamespace(f, source, type);
  const uint8_t bits = on ? kAllSeverities : 0;
  if (bits == ns.defaults) ns.ids.erase(id);
  else ns.ids[id] = bits;
}

// A message string's length as GL takes it: `length` characters, or up to the NUL when negative.
// False (after INVALID_VALUE) when it reaches `limit` (which counts the NUL).
bool messageLength(GlContext& c, const GLchar* text, GLsizei length, int limit, size_t* out) {
  const size_t n = length < 0 ? (text ? std::strlen(text) : 0) : size_t(length);
  if (n >= size_t(limit)) return setError(c, GL_INVALID_VALUE), false;
  *out = n;
  return true;
}

bool applicationSource(GLenum source) {
  return source == GL_DEBUG_SOURCE_APPLICATION || source == GL_DEBUG_SOURCE_THIRD_PARTY;
}

// Copies a label out as GL 4.3 section 20.9 says: with no buffer, `length` gets the whole label's
// length; otherwise at most bufSize - 1 characters and a NUL, `length` the characters written.
void copyLabel(const std::string& label, GLsizei bufSize, GLsizei* length, GLchar* out) {
  if (!out) {
    if (length) *length = GLsizei(label.size());
    return;
  }
  const size_t n = bufSize > 0 ? std::min(label.size(), size_t(bufSize - 1)) : 0;
  if (bufSize > 0) {
    std::memcpy(out, label.data(), n);
    out[n] = '\0';
  }
  if (length) *length = GLsizei(n);
}

// The label of object `name` in the name space `identifier` (GL 4.3 table 20.4), or null after
// the spec's error: INVALID_ENUM for an identifier that is none, INVALID_VALUE for a name that is
// not an object of that kind. Names glGen* returned but no bind created yet are not objects
// (GL 4.3 section 2.5.1; Mesa accepts some of them).
std::string* objectLabel(GlContext& c, GLenum identifier, GLuint name) {
  auto shared = [&](auto& objects) -> std::string* {
    auto it = objects.find(name);
    return it != objects.end() && it->second ? &it->second->label : nullptr;
  };
  std::string* label = nullptr;
  switch (identifier) {
    case GL_BUFFER: label = shared(c.shared->buffers); break;
    case GL_TEXTURE: {
      auto it = c.shared->textures.find(name);
      if (it != c.shared->textures.end() && it->second && it->second->target != 0) label = &it->second->label;
      break;
    }
    case GL_RENDERBUFFER: label = shared(c.shared->renderbuffers); break;
    case GL_FRAMEBUFFER: label = shared(c.framebuffers); break;
    case GL_SAMPLER: label = shared(c.textureCore.samplers); break;
    case GL_SHADER: {
      ShaderState& s = shaderState(c);
      label = shared(s.shaders);
      break;
    }
    case GL_PROGRAM: {
      ShaderState& s = shaderState(c);
      label = shared(s.programs);
      break;
    }
    case GL_VERTEX_ARRAY: {
      ShaderState& s = shaderState(c);
      auto it = s.vertexArrays.find(name);
      if (name != 0 && it != s.vertexArrays.end()) label = &it->second.label;
      break;
    }
    case GL_QUERY: {
      auto it = c.queries.find(name);
      if (name != 0 && it != c.queries.end()) label = &it->second.label;
      break;
    }
    case GL_TRANSFORM_FEEDBACK: label = shared(transformFeedbackState(c).objects); break;  // 0 is the default object
    case GL_PROGRAM_PIPELINE: break;  // glint has no program pipeline objects (GL 4.1)
    case GL_DISPLAY_LIST:
      // A compatibility-profile name space (GL 4.3 compatibility table 20.4).
      if (coreProfile(c)) return setError(c, GL_INVALID_ENUM), nullptr;
      label = shared(c.shared->lists);
      break;
    default: return setError(c, GL_INVALID_ENUM), nullptr;
  }
  if (!label) setError(c, GL_INVALID_VALUE);
  return label;
}

std::string* syncLabel(GlContext& c, const void* ptr) {
  if (c.bufferPrivate) {
    BufferState& b = bufferState(c);
    auto it = b.syncs.find(static_cast<const SyncObject*>(ptr));
    if (it != b.syncs.end()) return &it->second->label;
  }
  setError(c, GL_INVALID_VALUE);
  return nullptr;
}

void setLabel(GlContext& c, std::string* label, GLsizei length, const GLchar* text) {
  if (!text) {
    label->clear();
    return;
  }
  size_t n = 0;
  if (!messageLength(c, text, length, kMaxLabelLength, &n)) return;
  label->assign(text, n);
}

const char* errorName(GLenum code) {
  switch (code) {
    case GL_INVALID_ENUM: return "GL_INVALID_ENUM";
    case GL_INVALID_VALUE: return "GL_INVALID_VALUE";
    case GL_INVALID_OPERATION: return "GL_INVALID_OPERATION";
    case GL_STACK_OVERFLOW: return "GL_STACK_OVERFLOW";
    case GL_STACK_UNDERFLOW: return "GL_STACK_UNDERFLOW";
    case GL_OUT_OF_MEMORY: return "GL_OUT_OF_MEMORY";
    case GL_INVALID_FRAMEBUFFER_OPERATION: return "GL_INVALID_FRAMEBUFFER_OPERATION";
    default: return "GL error";
  }
}

}  // namespace

DebugFilter::DebugFilter() {
  // GL 4.3 section 20.4: every message is enabled initially except those of severity LOW.
  for (Namespace& ns : namespaces) ns.defaults = kAllSeverities & ~severityBit(GL_DEBUG_SEVERITY_LOW);
}

DebugMessageState& debugMessageState(GlContext& c) {
  if (!c.debugMessages) c.debugMessages = std::make_shared<DebugMessageState>();
  return *c.debugMessages;
}

void debugMessage(GlContext& c, GLenum source, GLenum type, GLuint id, GLenum severity, std::string_view text) {
  if (!c.debugOutput) return;
  DebugMessageState& d = debugMessageState(c);
  if (!enabled(d.groups.back().filter, source, type, id, severity)) return;
  text = text.substr(0, kMaxDebugMessageLength - 1);
  if (d.callback) {
    const std::string copy(text);  // NUL-terminated for the callback
    d.callback(source, type, id, severity, GLsizei(copy.size()), copy.c_str(), d.userParam);
    return;
  }
  // GL 4.3 section 20.6: once the log is full, new messages are discarded.
  if (d.log.size() < size_t(kMaxDebugLoggedMessages)) d.log.push_back({source, type, id, severity, std::string(text)});
}

void debugErrorMessage(GlContext& c, GLenum code) {
  std::string text = errorName(code);
  text += " error generated";
  debugMessage(c, GL_DEBUG_SOURCE_API, GL_DEBUG_TYPE_ERROR, code, GL_DEBUG_SEVERITY_HIGH, text);
}

int queryDebugState(GlContext& c, GLenum pname, double* v) {
  switch (pname) {
    case GL_MAX_DEBUG_MESSAGE_LENGTH: v[0] = kMaxDebugMessageLength; return 1;
    case GL_MAX_DEBUG_LOGGED_MESSAGES: v[0] = kMaxDebugLoggedMessages; return 1;
    case GL_MAX_DEBUG_GROUP_STACK_DEPTH: v[0] = kMaxDebugGroupStackDepth; return 1;
    case GL_MAX_LABEL_LENGTH: v[0] = kMaxLabelLength; return 1;
    case GL_CONTEXT_FLAGS: v[0] = 0; return 1;  // OSMesa has no debug, forward-compatible or robust contexts
    case GL_DEBUG_LOGGED_MESSAGES: v[0] = c.debugMessages ? double(c.debugMessages->log.size()) : 0; return 1;
    case GL_DEBUG_NEXT_LOGGED_MESSAGE_LENGTH:
      // Including the terminating NUL (GL 4.3 section 20.6).
      v[0] = c.debugMessages && !c.debugMessages->log.empty() ? double(c.debugMessages->log.front().text.size() + 1) : 0;
      return 1;
    case GL_DEBUG_GROUP_STACK_DEPTH: v[0] = c.debugMessages ? double(c.debugMessages->groups.size()) : 1; return 1;
    default: return 0;
  }
}

bool debugPointer(GlContext& c, GLenum pname, void** out) {
  if (pname != GL_DEBUG_CALLBACK_FUNCTION && pname != GL_DEBUG_CALLBACK_USER_PARAM) return false;
  const DebugMessageState* d = c.debugMessages.get();
  if (pname == GL_DEBUG_CALLBACK_FUNCTION) *out = d ? reinterpret_cast<void*>(d->callback) : nullptr;
  else *out = d ? const_cast<void*>(d->userParam) : nullptr;
  return true;
}

}  // namespace glint::gl

using namespace glint::gl;

GLINT_GL_API void GLAPIENTRY glDebugMessageCallback(GLDEBUGPROC callback, const void* userParam) {
  immediate([&](GlContext& c) {
    DebugMessageState& d = debugMessageState(c);
    d.callback = callback;
    d.userParam = userParam;
  });
}

GLINT_GL_API void GLAPIENTRY glDebugMessageControl(GLenum source, GLenum type, GLenum severity, GLsizei count,
                                                   const GLuint* ids, GLboolean enabledFlag) {
  immediate([&](GlContext& c) {
    if (count < 0) return setError(c, GL_INVALID_VALUE);
    const int s = source == GL_DONT_CARE ? -1 : sourceIndex(source);
    const int t = type == GL_DONT_CARE ? -1 : typeIndex(type);
    const uint8_t bits = severity == GL_DONT_CARE ? kAllSeverities : severityBit(severity);
    if ((source != GL_DONT_CARE && s < 0) || (type != GL_DONT_CARE && t < 0) || bits == 0)
      return setError(c, GL_INVALID_ENUM);
    // GL 4.3 section 20.4: ids name messages of one source and type, of every severity.
    if (count > 0 && (s < 0 || t < 0 || severity != GL_DONT_CARE)) return setError(c, GL_INVALID_OPERATION);
    DebugFilter& filter = debugMessageState(c).groups.back().filter;
    const bool on = enabledFlag != GL_FALSE;
    if (count == 0) return setBySeverity(filter, s, t, bits, on);
    if (!ids) return;
    for (GLsizei i = 0; i < count; ++i) setById(filter, s, t, ids[i], on);
  });
}

GLINT_GL_API void GLAPIENTRY glDebugMessageInsert(GLenum source, GLenum type, GLuint id, GLenum severity,
                                                  GLsizei length, const GLchar* buf) {
  immediate([&](GlContext& c) {
    // GL 4.3 section 20.5: only the application's sources, and no DONT_CARE.
    if (!applicationSource(source) || typeIndex(type) < 0 || severityBit(severity) == 0)
      return setError(c, GL_INVALID_ENUM);
    size_t n = 0;
    if (!messageLength(c, buf, length, kMaxDebugMessageLength, &n)) return;
    debugMessage(c, source, type, id, severity, std::string_view(buf ? buf : "", buf ? n : 0));
  });
}

GLINT_GL_API GLuint GLAPIENTRY glGetDebugMessageLog(GLuint count, GLsizei bufSize, GLenum* sources, GLenum* types,
                                                    GLuint* ids, GLenum* severities, GLsizei* lengths,
                                                    GLchar* messageLog) {
  return immediateReturn<GLuint>(0, [&](GlContext& c) -> GLuint {
    if (messageLog && bufSize < 0) return setError(c, GL_INVALID_VALUE), 0;
    if (!c.debugMessages) return 0;
    std::deque<DebugMessage>& log = c.debugMessages->log;
    // GL 4.3 section 20.6: oldest first; stop at a message whose text (and NUL) would not fit.
    GLuint fetched = 0;
    size_t room = messageLog ? size_t(bufSize) : 0;
    while (fetched < count && !log.empty()) {
      const DebugMessage& m = log.front();
      const size_t size = m.text.size() + 1;
      if (messageLog) {
        if (size > room) break;
        std::memcpy(messageLog, m.text.c_str(), size);
        messageLog += size;
        room -= size;
      }
      if (sources) sources[fetched] = m.source;
      if (types) types[fetched] = m.type;
      if (ids) ids[fetched] = m.id;
      if (severities) severities[fetched] = m.severity;
      if (lengths) lengths[fetched] = GLsizei(size);
      log.pop_front();
      ++fetched;
    }
    return fetched;
  });
}

GLINT_GL_API void GLAPIENTRY glPushDebugGroup(GLenum source, GLuint id, GLsizei length, const GLchar* message) {
  immediate([&](GlContext& c) {
    DebugMessageState& d = debugMessageState(c);
    if (d.groups.size() >= size_t(kMaxDebugGroupStackDepth)) return setError(c, GL_STACK_OVERFLOW);
    if (!applicationSource(source)) return setError(c, GL_INVALID_ENUM);
    size_t n = 0;
    if (!messageLength(c, message, length, kMaxDebugMessageLength, &n)) return;
    // GL 4.3 section 20.7: the push message goes through the enclosing group's filter; the new
    // group starts with a copy of it.
    DebugGroup group{source, id, std::string(message ? message : "", message ? n : 0), d.groups.back().filter};
    debugMessage(c, source, GL_DEBUG_TYPE_PUSH_GROUP, id, GL_DEBUG_SEVERITY_NOTIFICATION, group.message);
    d.groups.push_back(std::move(group));
  });
}

GLINT_GL_API void GLAPIENTRY glPopDebugGroup() {
  immediate([&](GlContext& c) {
    DebugMessageState& d = debugMessageState(c);
    if (d.groups.size() <= 1) return setError(c, GL_STACK_UNDERFLOW);
    DebugGroup group = std::move(d.groups.back());
    d.groups.pop_back();
    // The pop message names the group and is filtered by the state the pop restored.
    debugMessage(c, group.source, GL_DEBUG_TYPE_POP_GROUP, group.id, GL_DEBUG_SEVERITY_NOTIFICATION, group.message);
  });
}

GLINT_GL_API void GLAPIENTRY glObjectLabel(GLenum identifier, GLuint name, GLsizei length, const GLchar* label) {
  immediate([&](GlContext& c) {
    if (std::string* l = objectLabel(c, identifier, name)) setLabel(c, l, length, label);
  });
}

GLINT_GL_API void GLAPIENTRY glGetObjectLabel(GLenum identifier, GLuint name, GLsizei bufSize, GLsizei* length,
                                              GLchar* label) {
  immediate([&](GlContext& c) {
    if (bufSize < 0) return setError(c, GL_INVALID_VALUE);
    if (const std::string* l = objectLabel(c, identifier, name)) copyLabel(*l, bufSize, length, label);
  });
}

GLINT_GL_API void GLAPIENTRY glObjectPtrLabel(const void* ptr, GLsizei length, const GLchar* label) {
  immediate([&](GlContext& c) {
    if (std::string* l = syncLabel(c, ptr)) setLabel(c, l, length, label);
  });
}

GLINT_GL_API void GLAPIENTRY glGetObjectPtrLabel(const void* ptr, GLsizei bufSize, GLsizei* length, GLchar* label) {
  immediate([&](GlContext& c) {
    if (bufSize < 0) return setError(c, GL_INVALID_VALUE);
    if (const std::string* l = syncLabel(c, ptr)) copyLabel(*l, bufSize, length, label);
  });
}

// ARB_debug_output (the same commands before KHR_debug added groups and labels).
GLINT_GL_ALIAS(glDebugMessageCallbackARB, glDebugMessageCallback);
GLINT_GL_ALIAS(glDebugMessageControlARB, glDebugMessageControl);
GLINT_GL_ALIAS(glDebugMessageInsertARB, glDebugMessageInsert);
GLINT_GL_ALIAS(glGetDebugMessageLogARB, glGetDebugMessageLog);
