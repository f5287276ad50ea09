// Debug output (GL 4.3 chapter 20, KHR_debug; ARB_debug_output's four functions alias ours): the
// message log, the callback, the filters, debug groups and object labels.
//
// Consumes: messages from glDebugMessageInsert, debug-group pushes and pops, and every error
// setError records (context.h calls debugErrorMessage while GL_DEBUG_OUTPUT is enabled).
// Produces: the messages the filters let through, either to the application's callback or into
// the log glGetDebugMessageLog drains; the debug pnames of glGet (queryDebugState).
// Called by: debug_messages.cpp's entry points, context.h's setError, get.cpp's glGet and
// glGetPointerv.
#pragma once

#include <GL/gl.h>
#include <GL/glext.h>

#include <array>
#include <cstdint>
#include <deque>
#include <map>
#include <string>
#include <vector>

namespace glint::gl {

struct GlContext;

// Implementation limits (Mesa's values; GL 4.3 table 23.68 asks for 1, 1, 64 and 256 at least).
inline constexpr int kMaxDebugMessageLength = 4096;  // including the terminating NUL
inline constexpr int kMaxDebugLoggedMessages = 10;
inline constexpr int kMaxDebugGroupStackDepth = 64;
inline constexpr int kMaxLabelLength = 256;  // including the terminating NUL

struct DebugMessage {
  GLenum source, type;
  GLuint id;
  GLenum severity;
  std::string text;
};

// Which messages are enabled (GL 4.3 section 20.4). Each (source, type) pair is a namespace of
// ids; a message is enabled by the latest glDebugMessageControl that named it, by its id or by
// its severity. Kept as one bit per severity: a namespace's default for ids never named, and the
// ids named since, with their own bits (an id rule sets all four; a later severity rule changes
// that severity's bit of every id, so rules keep their order).
struct DebugFilter {
  static constexpr int kSources = 6, kTypes = 9;
  struct Namespace {
    uint8_t defaults = 0;
    std::map<GLuint, uint8_t> ids;
  };
  std::array<Namespace, kSources * kTypes> namespaces;
  DebugFilter();
};

// One level of the debug group stack (level 0 is the default group, never popped).
struct DebugGroup {
  GLenum source = GL_DEBUG_SOURCE_APPLICATION;
  GLuint id = 0;
  std::string message;
  DebugFilter filter;
};

struct DebugMessageState {
  GLDEBUGPROC callback = nullptr;
  const void* userParam = nullptr;
  std::deque<DebugMessage> log;
  std::vector<DebugGroup> groups = std::vector<DebugGroup>(1);
};

// The context's debug state, created on first use.
DebugMessageState& debugMessageState(GlContext& c);

// Sends a message through the current group's filter to the callback or the log; nothing unless
// GL_DEBUG_OUTPUT is enabled. `text` is truncated to the maximum message length.
void debugMessage(GlContext& c, GLenum source, GLenum type, GLuint id, GLenum severity, std::string_view text);

// The message of an error `code` just recorded (source API, type ERROR, severity HIGH).
void debugErrorMessage(GlContext& c, GLenum code);

// glGet of the debug pnames (GL_DEBUG_LOGGED_MESSAGES, the limits, ...): how many values, 0 when
// `pname` is not one of them.
int queryDebugState(GlContext& c, GLenum pname, double* values);

// glGetPointerv of GL_DEBUG_CALLBACK_FUNCTION / GL_DEBUG_CALLBACK_USER_PARAM: false for other pnames.
bool debugPointer(GlContext& c, GLenum pname, void** out);

}  // namespace glint::gl
