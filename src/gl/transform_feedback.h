// Transform feedback in the drop-in (GL 3.3 core section 2.15, ARB_transform_feedback2 / 3 of
// GL 4.0): transform feedback objects, glBegin/End/Pause/ResumeTransformFeedback, the capture of
// each draw's primitives into the bound buffers (through DrawCall::capture), GL_RASTERIZER_DISCARD
// and the GL_PRIMITIVES_GENERATED / GL_TRANSFORM_FEEDBACK_PRIMITIVES_WRITTEN query counts. Kept
// in GlContext::feedbackPrivate. transform_feedback.cpp implements it; the hooks below are
// called by shader_draw.cpp (each draw), shader_stages.cpp (draw mode rules), shader_objects.cpp
// (link, use, program queries), uniform_buffers.cpp (indexed bindings), queries.cpp, state.cpp
// (glClear) and get.cpp.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <unordered_map>
#include <vector>

#include "gl/buffer_state.h"
#include "gl/context.h"

namespace glint::gl {

struct ProgramObject;

inline constexpr int kMaxTransformFeedbackComponents = 64;  // GL_MAX_TRANSFORM_FEEDBACK_{INTERLEAVED,SEPARATE}_COMPONENTS
inline constexpr int kMaxVertexStreams = 4;                  // GL_MAX_VERTEX_STREAMS (Mesa's); only stream 0 captures

// A transform feedback object (ARB_transform_feedback2): its indexed buffer bindings (held in
// BufferState::feedback while it is bound), whether it is active / paused, and what it captured.
struct FeedbackObject {
  GLuint name = 0;
  bool everBound = false;  // glIsTransformFeedback: only after a glBindTransformFeedback
  bool active = false, paused = false;
  bool endedOnce = false;  // glDrawTransformFeedback needs one glEndTransformFeedback
  GLenum primitiveMode = GL_POINTS;
  std::array<IndexedBufferBinding, kMaxTransformFeedbackBuffers> bindings{};  // while not bound
  std::shared_ptr<ProgramObject> program;  // the program of glBeginTransformFeedback
  std::array<int64_t, kMaxTransformFeedbackBuffers> written{};  // bytes written past each binding's start
  uint64_t primitivesWritten = 0;  // since glBeginTransformFeedback
  uint64_t drawVertices = 0;       // glDrawTransformFeedback's count: vertices of the last capture
  std::string label;  // glObjectLabel (GL 4.3 section 20.9, debug_messages.cpp)
};

struct TransformFeedbackState {
  std::unordered_map<GLuint, std::shared_ptr<FeedbackObject>> objects;  // by name; 0 is the default
  std::shared_ptr<FeedbackObject> bound;
  GLuint nextName = 1;
  bool rasterizerDiscard = false;  // GL_RASTERIZER_DISCARD
  // The two queries (queries.cpp keeps the objects): the active one of each target and the
  // primitive counts since the context was created.
  GLuint generatedQuery = 0, writtenQuery = 0;
  uint64_t generated = 0, written = 0;
  std::shared_ptr<void> captureStorage;  // the FeedbackCapture reused by every draw
};

TransformFeedbackState& transformFeedbackState(GlContext& c);

// Whether the bound object is active and not paused (the state most rules test).
bool transformFeedbackRecording(const GlContext& c);
// shader_stages.cpp's programDrawModeError: GL_INVALID_OPERATION when recording and `mode`
// (after the geometry or tessellation stage) does not give glBeginTransformFeedback's primitives.
GLenum transformFeedbackDrawError(GlContext& c, GLenum mode);
// shader_draw.cpp: the capture (or null) and rasterizer discard of the next draw; the capture
// stays valid until the next call.
glint::PrimitiveCapture* transformFeedbackCapture(GlContext& c);
bool rasterizerDiscard(const GlContext& c);
// shader_draw.cpp's glEnable / glIsEnabled fallback: GL_RASTERIZER_DISCARD's flag.
bool* rasterizerDiscardFlag(GlContext& c);
// shader_objects.cpp: glLinkProgram of a program an active object uses is INVALID_OPERATION;
// glUseProgram while recording too.
bool transformFeedbackUsesProgram(const GlContext& c, const ProgramObject& p);
// shader_objects.cpp's linkProgram: the names to hand to glsl::CompileOptions::feedbackVaryings
// (gl_NextBuffer and gl_SkipComponents* removed), and the link-time checks of the varyings as a
// whole (the separate / interleaved component limits); an empty string when they pass.
std::vector<std::string> feedbackVaryingsToLink(const ProgramObject& p);
std::string checkLinkedFeedback(const ProgramObject& p, const glsl::Program& linked);
// shader_objects.cpp's glGetProgramiv: GL_TRANSFORM_FEEDBACK_VARYINGS, _VARYING_MAX_LENGTH and
// _BUFFER_MODE (false: another pname).
bool feedbackProgramQuery(GlContext& c, const ProgramObject& p, GLenum pname, GLint* params);
// uniform_buffers.cpp's glBindBufferBase / Range of TRANSFORM_FEEDBACK_BUFFER: INVALID_OPERATION while active.
bool transformFeedbackActive(const GlContext& c);
// queries.cpp: the active-query slot of GL_PRIMITIVES_GENERATED / _PRIMITIVES_WRITTEN (null:
// another target) and the count so far of that target.
GLuint* feedbackQuerySlot(GlContext& c, GLenum target);
uint64_t feedbackQueryCount(GlContext& c, GLenum target);
// get.cpp's fallback: GL_TRANSFORM_FEEDBACK_BINDING, _ACTIVE, _PAUSED, GL_RASTERIZER_DISCARD,
// GL_MAX_VERTEX_STREAMS (0: not one of these).
int queryTransformFeedbackState(GlContext& c, GLenum pname, double* values);

}  // namespace glint::gl
