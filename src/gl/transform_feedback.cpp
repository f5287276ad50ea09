// Transform feedback (GL 3.3 core section 2.15; ARB_transform_feedback2 and _3, GL 4.0 section
// 2.14): glTransformFeedbackVaryings / glGetTransformFeedbackVarying, the transform feedback
// objects (glGen/Bind/Delete/IsTransformFeedback), glBegin/End/Pause/ResumeTransformFeedback,
// glDrawTransformFeedback(Instanced, Stream) and GL_RASTERIZER_DISCARD. Each draw with a program
// hands its primitives to FeedbackCapture (DrawCall::capture, called by the core pipeline's
// front end in primitive order, before clipping), which writes the linked varyings into the
// bound buffers at draw time and counts the primitives for the two queries. Errors and their
// order follow Mesa's transformfeedback.c. Consumes GlContext, ShaderState (the current program
// and its linked varyings) and BufferState::feedback (the bound object's indexed bindings).
#include "gl/transform_feedback.h"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "gl/draw.h"
#include "gl/shader_state.h"

namespace glint::gl {
namespace {

bool skipComponents(const std::string& name, int* count) {
  if (name.size() != 18 || name.compare(0, 17, "gl_SkipComponents") != 0 || name[17] < '1' || name[17] > '4') return false;
  if (count) *count = name[17] - '0';
  return true;
}
bool nextBuffer(const std::string& name) { return name == "gl_NextBuffer"; }
bool specialName(const std::string& name) { return nextBuffer(name) || skipComponents(name, nullptr); }

int verticesPer(GLenum mode) { return mode == GL_POINTS ? 1 : mode == GL_LINES ? 2 : 3; }

// The buffers a program's linked varyings write: per buffer, its entries in order (a varying
// of glsl::Program::feedbackVaryings, or components skipped) and the bytes per vertex.
struct BufferLayout {
  struct Entry {
    int varying = -1;  // index into feedbackVaryings(); -1: skip `skip` components
    int skip = 0;
  };
  std::vector<Entry> entries;
  int stride = 0;
};

std::vector<BufferLayout> bufferLayouts(const ProgramObject& p) {
  std::vector<BufferLayout> buffers(1);
  if (!p.program) return {};
  const auto linked = p.program->feedbackVaryings();
  const bool separate = p.linkedFeedbackMode == GL_SEPARATE_ATTRIBS;
  int varying = 0;
  for (const std::string& name : p.linkedFeedbackVaryings) {
    int skip = 0;
    if (nextBuffer(name)) {
      buffers.emplace_back();
      continue;
    }
    if (separate && varying > 0) buffers.emplace_back();
    BufferLayout& b = buffers.back();
    if (skipComponents(name, &skip)) {
      b.entries.push_back({-1, skip});
      b.stride += 4 * skip;
      continue;
    }
    if (size_t(varying) >= linked.size()) break;
    b.entries.push_back({varying, 0});
    b.stride += 4 * linked[size_t(varying)].components;
    ++varying;
  }
  if (p.linkedFeedbackVaryings.empty()) return {};
  return buffers;
}

// What one draw captures into: per used buffer its bytes, its room, and its layout.
class FeedbackCapture final : public PrimitiveCapture {
 public:
  struct Target {
    uint8_t* base = nullptr;   // the binding's first byte
    int64_t capacity = 0;      // bytes from base the binding covers
    int64_t* written = nullptr;
    BufferLayout layout;
  };
  TransformFeedbackState* state = nullptr;
  FeedbackObject* object = nullptr;  // null: only counting PRIMITIVES_GENERATED
  std::span<const glsl::FeedbackVarying> varyings;
  std::vector<Target> targets;

  void capture(std::span<const CapturedVertex> vertices) override {
    ++state->generated;
    if (!object) return;
    const int64_t n = int64_t(vertices.size());
    // Section 2.15.2: a primitive that does not fit in every buffer is not recorded in any.
    for (const Target& t : targets)
      if (!t.base || *t.written + n * t.layout.stride > t.capacity) return;
    for (Target& t : targets) {
      for (const CapturedVertex& v : vertices) {
        uint8_t* out = t.base + *t.written;
        for (const BufferLayout::Entry& e : t.layout.entries) {
          if (e.varying < 0) {
            out += 4 * e.skip;  // skipped components keep their bytes
            continue;
          }
          const glsl::FeedbackVarying& f = varyings[size_t(e.varying)];
          const float* src = f.source == glsl::FeedbackVarying::Source::Position    ? v.position
                             : f.source == glsl::FeedbackVarying::Source::PointSize ? &v.pointSize
                                                                                     : v.varyings + f.slot;
          for (int k = 0; k < f.components; ++k, out += 4) {
            // Integer varyings travel as their value in a float (glsl/program.cpp's links).
            // float(INT_MAX) rounds up past the int range: clamp before converting.
            if (f.kind == glsl::ValueKind::Int) {
              const double d = std::isnan(src[k]) ? 0.0 : std::clamp(double(src[k]), -2147483648.0, 2147483647.0);
              const int32_t i = int32_t(d);
              std::memcpy(out, &i, 4);
            } else if (f.kind == glsl::ValueKind::UInt || f.kind == glsl::ValueKind::Bool) {
              const double d = std::isnan(src[k]) ? 0.0 : std::clamp(double(src[k]), 0.0, 4294967295.0);
              const uint32_t u = uint32_t(d);
              std::memcpy(out, &u, 4);
            } else {
              std::memcpy(out, &src[k], 4);
            }
          }
        }
        *t.written += t.layout.stride;
      }
    }
    ++state->written;
    ++object->primitivesWritten;
  }
};

FeedbackObject& boundObject(TransformFeedbackState& t) { return *t.bound; }

// The bound object's binding `i` (BufferState holds the bound object's bindings).
const IndexedBufferBinding& binding(GlContext& c, int i) { return bufferState(c).feedback[size_t(i)]; }

// The primitives that reach transform feedback when drawing `mode` with `p`.
GLenum capturedMode(const ProgramObject* p, GLenum mode) {
  auto ofPrimitive = [](Primitive t) {
    return t == Primitive::Points ? GL_POINTS : t == Primitive::LineStrip || t == Primitive::Lines ? GL_LINES : GL_TRIANGLES;
  };
  if (p && p->layouts.geometry) return GLenum(ofPrimitive(p->layouts.geometryOutput));
  if (p && p->layouts.tessEvaluation)
    return p->layouts.tess.pointMode ? GL_POINTS : p->layouts.tess.domain == TessDomain::Isolines ? GL_LINES : GL_TRIANGLES;
  switch (mode) {
    case GL_POINTS: return GL_POINTS;
    case GL_LINES: case GL_LINE_LOOP: case GL_LINE_STRIP: case GL_LINES_ADJACENCY: case GL_LINE_STRIP_ADJACENCY: return GL_LINES;
    default: return GL_TRIANGLES;
  }
}

// glBindTransformFeedback: the bindings move between BufferState and the objects.
void bindObject(GlContext& c, TransformFeedbackState& t, const std::shared_ptr<FeedbackObject>& next) {
  BufferState& b = bufferState(c);
  t.bound->bindings = b.feedback;
  b.feedback = next->bindings;
  t.bound = next;
  next->everBound = true;
}

std::shared_ptr<FeedbackObject> objectNamed(TransformFeedbackState& t, GLuint name) {
  auto it = t.objects.find(name);
  return it == t.objects.end() ? nullptr : it->second;
}

void beginTransformFeedback(GlContext& c, GLenum mode) {
  if (c.insideBeginEnd) return setError(c, GL_INVALID_OPERATION);
  if (mode != GL_POINTS && mode != GL_LINES && mode != GL_TRIANGLES) return setError(c, GL_INVALID_ENUM);
  TransformFeedbackState& t = transformFeedbackState(c);
  FeedbackObject& obj = boundObject(t);
  if (obj.active) return setError(c, GL_INVALID_OPERATION);
  ShaderState* s = shaderStateIfAny(c);
  const std::shared_ptr<ProgramObject> p = s ? s->current : nullptr;
  if (!p || !p->program) return setError(c, GL_INVALID_OPERATION);  // no program in use
  const std::vector<BufferLayout> layouts = bufferLayouts(*p);
  if (layouts.empty()) return setError(c, GL_INVALID_OPERATION);  // nothing to record
  for (size_t i = 0; i < layouts.size(); ++i)
    if (i >= size_t(kMaxTransformFeedbackBuffers) || !binding(c, int(i)).buffer) return setError(c, GL_INVALID_OPERATION);
  if (c.batch.pending()) submitPendingBatch(c);
  obj.active = true;
  obj.paused = false;
  obj.primitiveMode = mode;
  obj.program = p;
  obj.written = {};
  obj.primitivesWritten = 0;
}

}  // namespace

TransformFeedbackState& transformFeedbackState(GlContext& c) {
  if (!c.transformFeedbackPrivate) {
    auto t = std::make_shared<TransformFeedbackState>();
    t->bound = std::make_shared<FeedbackObject>();
    t->bound->everBound = true;
    t->objects[0] = t->bound;
    c.transformFeedbackPrivate = t;
  }
  return *static_cast<TransformFeedbackState*>(c.transformFeedbackPrivate.get());
}

namespace {
const TransformFeedbackState* stateIfAny(const GlContext& c) {
  return static_cast<const TransformFeedbackState*>(c.transformFeedbackPrivate.get());
}
}  // namespace

bool transformFeedbackRecording(const GlContext& c) {
  const TransformFeedbackState* t = stateIfAny(c);
  return t && t->bound->active && !t->bound->paused;
}
bool transformFeedbackActive(const GlContext& c) {
  const TransformFeedbackState* t = stateIfAny(c);
  return t && t->bound->active;
}
bool rasterizerDiscard(const GlContext& c) {
  const TransformFeedbackState* t = stateIfAny(c);
  return t && t->rasterizerDiscard;
}

GLenum transformFeedbackDrawError(GlContext& c, GLenum mode) {
  if (!transformFeedbackRecording(c)) return GL_NO_ERROR;
  const ShaderState* s = shaderStateIfAny(c);
  const ProgramObject* p = s && s->current ? s->current.get() : nullptr;
  // Section 2.15.2 (Table 2.12): the primitives drawn must be those glBeginTransformFeedback named.
  return capturedMode(p, mode) == stateIfAny(c)->bound->primitiveMode ? GL_NO_ERROR : GL_INVALID_OPERATION;
}

PrimitiveCapture* transformFeedbackCapture(GlContext& c) {
  if (!c.transformFeedbackPrivate) return nullptr;
  TransformFeedbackState& t = transformFeedbackState(c);
  const bool recording = transformFeedbackRecording(c);
  if (!recording && t.generatedQuery == 0) return nullptr;
  if (!t.captureStorage) t.captureStorage = std::make_shared<FeedbackCapture>();
  auto& capture = *static_cast<FeedbackCapture*>(t.captureStorage.get());
  capture.state = &t;
  capture.object = nullptr;
  capture.targets.clear();
  if (recording && t.bound->program && t.bound->program->program) {
    FeedbackObject& obj = *t.bound;
    capture.object = &obj;
    capture.varyings = obj.program->program->feedbackVaryings();
    std::vector<BufferLayout> layouts = bufferLayouts(*obj.program);
    for (size_t i = 0; i < layouts.size() && i < size_t(kMaxTransformFeedbackBuffers); ++i) {
      FeedbackCapture::Target target;
      const IndexedBufferBinding& b = binding(c, int(i));
      target.written = &obj.written[i];
      target.layout = std::move(layouts[i]);
      if (b.buffer) {
        // A ranged binding ends at offset + size or the buffer's end, whichever comes first.
        const int64_t size = int64_t(b.buffer->data.size());
        if (b.offset >= 0 && b.offset < size) {
          target.base = b.buffer->data.data() + b.offset;
          target.capacity = b.ranged ? std::min(size - b.offset, b.size) : size - b.offset;
        }
      }
      capture.targets.push_back(std::move(target));
    }
  }
  return &capture;
}

bool transformFeedbackUsesProgram(const GlContext& c, const ProgramObject& p) {
  const TransformFeedbackState* t = stateIfAny(c);
  if (!t) return false;
  for (const auto& [name, obj] : t->objects)
    if (obj->active && obj->program.get() == &p) return true;
  return false;
}

std::vector<std::string> feedbackVaryingsToLink(const ProgramObject& p) {
  std::vector<std::string> names;
  for (const std::string& n : p.feedbackVaryings)
    if (!specialName(n)) names.push_back(n);
  return names;
}

std::string checkLinkedFeedback(const ProgramObject& p, const glsl::Program& linked) {
  const auto varyings = linked.feedbackVaryings();
  // GL 3.3 section 2.15: a name given twice, or more components than the limits allow.
  for (size_t i = 0; i < p.feedbackVaryings.size(); ++i)
    for (size_t j = i + 1; j < p.feedbackVaryings.size(); ++j)
      if (!specialName(p.feedbackVaryings[i]) && p.feedbackVaryings[i] == p.feedbackVaryings[j])
        return "error: transform feedback varying '" + p.feedbackVaryings[i] + "' is named twice\n";
  int components = 0;
  size_t v = 0;
  for (const std::string& n : p.feedbackVaryings) {
    int skip = 0;
    if (nextBuffer(n)) continue;
    if (skipComponents(n, &skip)) {
      components += skip;
      continue;
    }
    if (v >= varyings.size()) break;
    const int k = varyings[v++].components;
    if (p.feedbackMode == GL_SEPARATE_ATTRIBS && k > kMaxTransformFeedbackComponents)
      return "error: transform feedback varying '" + n + "' has too many components\n";
    components += k;
  }
  if (p.feedbackMode == GL_INTERLEAVED_ATTRIBS && components > kMaxTransformFeedbackComponents)
    return "error: too many transform feedback components\n";
  return {};
}

bool feedbackProgramQuery(GlContext& c, const ProgramObject& p, GLenum pname, GLint* params) {
  (void)c;
  switch (pname) {
    case GL_TRANSFORM_FEEDBACK_VARYINGS: *params = GLint(p.linkedFeedbackVaryings.size()); return true;
    case GL_TRANSFORM_FEEDBACK_VARYING_MAX_LENGTH: {
      size_t n = 0;
      for (const std::string& s : p.linkedFeedbackVaryings) n = std::max(n, s.size() + 1);
      *params = GLint(n);
      return true;
    }
    case GL_TRANSFORM_FEEDBACK_BUFFER_MODE: *params = GLint(p.feedbackMode); return true;
    default: return false;
  }
}

GLuint* feedbackQuerySlot(GlContext& c, GLenum target) {
  if (target == GL_PRIMITIVES_GENERATED) return &transformFeedbackState(c).generatedQuery;
  if (target == GL_TRANSFORM_FEEDBACK_PRIMITIVES_WRITTEN) return &transformFeedbackState(c).writtenQuery;
  return nullptr;
}
uint64_t feedbackQueryCount(GlContext& c, GLenum target) {
  TransformFeedbackState& t = transformFeedbackState(c);
  return target == GL_PRIMITIVES_GENERATED ? t.generated : t.written;
}

int queryTransformFeedbackState(GlContext& c, GLenum pname, double* v) {
  switch (pname) {
    case GL_TRANSFORM_FEEDBACK_BINDING: v[0] = transformFeedbackState(c).bound->name; return 1;
    case GL_TRANSFORM_FEEDBACK_ACTIVE: v[0] = transformFeedbackState(c).bound->active; return 1;
    case GL_TRANSFORM_FEEDBACK_PAUSED: v[0] = transformFeedbackState(c).bound->paused; return 1;
    case GL_RASTERIZER_DISCARD: v[0] = rasterizerDiscard(c); return 1;
    default: return 0;
  }
}

bool* rasterizerDiscardFlag(GlContext& c) { return &transformFeedbackState(c).rasterizerDiscard; }

}  // namespace glint::gl

using namespace glint::gl;

GLINT_GL_API void GLAPIENTRY glTransformFeedbackVaryings(GLuint program, GLsizei count, const GLchar* const* varyings,
                                                         GLenum bufferMode) {
  immediate([&](GlContext& c) {
    if (c.insideBeginEnd) return setError(c, GL_INVALID_OPERATION);
    // ARB_transform_feedback2: not while the bound object is active, even paused.
    if (transformFeedbackActive(c)) return setError(c, GL_INVALID_OPERATION);
    if (bufferMode != GL_INTERLEAVED_ATTRIBS && bufferMode != GL_SEPARATE_ATTRIBS) return setError(c, GL_INVALID_ENUM);
    if (count < 0 || (bufferMode == GL_SEPARATE_ATTRIBS && count > kMaxTransformFeedbackBuffers))
      return setError(c, GL_INVALID_VALUE);
    ProgramObject* p = findProgram(c, program);
    if (!p) return;
    if (count > 0 && !varyings) return setError(c, GL_INVALID_VALUE);
    std::vector<std::string> names;
    for (GLsizei i = 0; i < count; ++i) names.emplace_back(varyings[i] ? varyings[i] : "");
    // ARB_transform_feedback3: gl_NextBuffer may not ask for more buffers than there are, and
    // neither it nor gl_SkipComponents* fits separate attributes.
    if (bufferMode == GL_INTERLEAVED_ATTRIBS) {
      const auto buffers = 1 + std::count_if(names.begin(), names.end(), [](const std::string& n) { return nextBuffer(n); });
      if (buffers > kMaxTransformFeedbackBuffers) return setError(c, GL_INVALID_OPERATION);
    } else if (std::any_of(names.begin(), names.end(), [](const std::string& n) { return specialName(n); })) {
      return setError(c, GL_INVALID_OPERATION);
    }
    p->feedbackVaryings = std::move(names);
    p->feedbackMode = bufferMode;
  });
}
GLINT_GL_ALIAS(glTransformFeedbackVaryingsEXT, glTransformFeedbackVaryings);

GLINT_GL_API void GLAPIENTRY glGetTransformFeedbackVarying(GLuint program, GLuint index, GLsizei bufSize, GLsizei* length,
                                                           GLsizei* size, GLenum* type, GLchar* name) {
  immediate([&](GlContext& c) {
    if (c.insideBeginEnd) return setError(c, GL_INVALID_OPERATION);
    ProgramObject* p = findProgram(c, program);
    if (!p) return;
    if (index >= p->linkedFeedbackVaryings.size()) return setError(c, GL_INVALID_VALUE);
    if (bufSize < 0) return setError(c, GL_INVALID_VALUE);
    const std::string& n = p->linkedFeedbackVaryings[index];
    GLsizei reportedSize = 0;
    GLenum reportedType = GL_NONE;
    int skip = 0;
    if (skipComponents(n, &skip)) {
      reportedSize = skip;  // ARB_transform_feedback3: NONE, of the skipped count
    } else if (!nextBuffer(n) && p->program) {
      size_t v = 0;
      for (GLuint i = 0; i < index; ++i)
        if (!specialName(p->linkedFeedbackVaryings[i])) ++v;
      const auto linked = p->program->feedbackVaryings();
      if (v < linked.size()) {
        const glint::glsl::FeedbackVarying& f = linked[v];
        glint::glsl::ActiveUniform u;
        u.kind = f.kind;
        u.columns = f.columns;
        u.rows = f.rows;
        reportedType = uniformGlType(u);
        reportedSize = f.arraySize;
      }
    }
    if (size) *size = reportedSize;
    if (type) *type = reportedType;
    copyString(n, bufSize, length, name);
  });
}
GLINT_GL_ALIAS(glGetTransformFeedbackVaryingEXT, glGetTransformFeedbackVarying);

GLINT_GL_API void GLAPIENTRY glBeginTransformFeedback(GLenum primitiveMode) {
  immediate([&](GlContext& c) { beginTransformFeedback(c, primitiveMode); });
}
GLINT_GL_ALIAS(glBeginTransformFeedbackEXT, glBeginTransformFeedback);

GLINT_GL_API void GLAPIENTRY glEndTransformFeedback(void) {
  immediate([&](GlContext& c) {
    if (c.insideBeginEnd) return setError(c, GL_INVALID_OPERATION);
    TransformFeedbackState& t = transformFeedbackState(c);
    FeedbackObject& obj = boundObject(t);
    if (!obj.active) return setError(c, GL_INVALID_OPERATION);
    if (c.batch.pending()) submitPendingBatch(c);
    obj.active = obj.paused = false;
    obj.endedOnce = true;
    obj.drawVertices = obj.primitivesWritten * uint64_t(verticesPer(obj.primitiveMode));
    obj.program.reset();
  });
}
GLINT_GL_ALIAS(glEndTransformFeedbackEXT, glEndTransformFeedback);

GLINT_GL_API void GLAPIENTRY glPauseTransformFeedback(void) {
  immediate([&](GlContext& c) {
    if (c.insideBeginEnd) return setError(c, GL_INVALID_OPERATION);
    if (!transformFeedbackRecording(c)) return setError(c, GL_INVALID_OPERATION);
    if (c.batch.pending()) submitPendingBatch(c);
    transformFeedbackState(c).bound->paused = true;
  });
}

GLINT_GL_API void GLAPIENTRY glResumeTransformFeedback(void) {
  immediate([&](GlContext& c) {
    if (c.insideBeginEnd) return setError(c, GL_INVALID_OPERATION);
    TransformFeedbackState& t = transformFeedbackState(c);
    FeedbackObject& obj = boundObject(t);
    if (!obj.active || !obj.paused) return setError(c, GL_INVALID_OPERATION);
    // ARB_transform_feedback2: the program of glBeginTransformFeedback must be the one in use.
    const ShaderState* s = shaderStateIfAny(c);
    if (!s || s->current != obj.program) return setError(c, GL_INVALID_OPERATION);
    if (c.batch.pending()) submitPendingBatch(c);
    obj.paused = false;
  });
}

GLINT_GL_API void GLAPIENTRY glGenTransformFeedbacks(GLsizei n, GLuint* ids) {
  immediate([&](GlContext& c) {
    if (c.insideBeginEnd) return setError(c, GL_INVALID_OPERATION);
    if (n < 0) return setError(c, GL_INVALID_VALUE);
    if (n > 0 && !ids) return;
    TransformFeedbackState& t = transformFeedbackState(c);
    for (GLsizei i = 0; i < n; ++i) {
      while (t.nextName == 0 || t.objects.count(t.nextName)) ++t.nextName;
      auto obj = std::make_shared<FeedbackObject>();
      obj->name = t.nextName++;
      t.objects[obj->name] = obj;
      ids[i] = obj->name;
    }
  });
}

GLINT_GL_API void GLAPIENTRY glDeleteTransformFeedbacks(GLsizei n, const GLuint* ids) {
  immediate([&](GlContext& c) {
    if (c.insideBeginEnd) return setError(c, GL_INVALID_OPERATION);
    if (n < 0) return setError(c, GL_INVALID_VALUE);
    if (n > 0 && !ids) return;
    TransformFeedbackState& t = transformFeedbackState(c);
    for (GLsizei i = 0; i < n; ++i) {
      if (ids[i] == 0) continue;
      std::shared_ptr<FeedbackObject> obj = objectNamed(t, ids[i]);
      if (!obj) continue;
      // ARB_transform_feedback2: an active object cannot be deleted (Mesa stops at it).
      if (obj->active) return setError(c, GL_INVALID_OPERATION);
      if (t.bound == obj) bindObject(c, t, t.objects[0]);
      t.objects.erase(ids[i]);
    }
  });
}

GLINT_GL_API GLboolean GLAPIENTRY glIsTransformFeedback(GLuint id) {
  return immediateReturn<GLboolean>(GL_FALSE, [&](GlContext& c) -> GLboolean {
    if (c.insideBeginEnd) return setError(c, GL_INVALID_OPERATION), GLboolean(GL_FALSE);
    if (id == 0) return GL_FALSE;
    const std::shared_ptr<FeedbackObject> obj = objectNamed(transformFeedbackState(c), id);
    return obj && obj->everBound ? GL_TRUE : GL_FALSE;
  });
}

GLINT_GL_API void GLAPIENTRY glBindTransformFeedback(GLenum target, GLuint id) {
  immediate([&](GlContext& c) {
    if (c.insideBeginEnd) return setError(c, GL_INVALID_OPERATION);
    if (target != GL_TRANSFORM_FEEDBACK) return setError(c, GL_INVALID_ENUM);
    // ARB_transform_feedback2: not while recording; only names glGenTransformFeedbacks returned.
    if (transformFeedbackRecording(c)) return setError(c, GL_INVALID_OPERATION);
    TransformFeedbackState& t = transformFeedbackState(c);
    std::shared_ptr<FeedbackObject> obj = objectNamed(t, id);
    if (!obj) return setError(c, GL_INVALID_OPERATION);
    if (c.batch.pending()) submitPendingBatch(c);
    bindObject(c, t, obj);
  });
}

namespace {
// glDrawTransformFeedback*: the vertex count of the object's last capture, or 0 after the error.
bool feedbackDrawCount(GlContext& c, GLenum mode, GLuint id, GLuint stream, GLsizei instances, GLsizei* count) {
  if (c.insideBeginEnd) return setError(c, GL_INVALID_OPERATION), false;
  if (mode > GL_TRIANGLE_STRIP_ADJACENCY && mode != GL_PATCHES) return setError(c, GL_INVALID_ENUM), false;
  if (mode > GL_POLYGON && mode < GL_LINES_ADJACENCY && mode != GL_PATCHES) return setError(c, GL_INVALID_ENUM), false;
  const std::shared_ptr<FeedbackObject> obj = objectNamed(transformFeedbackState(c), id);
  if (!obj) return setError(c, GL_INVALID_VALUE), false;
  if (!obj->endedOnce) return setError(c, GL_INVALID_OPERATION), false;
  if (stream >= GLuint(kMaxVertexStreams)) return setError(c, GL_INVALID_VALUE), false;
  // A negative instance count is glDrawArraysInstanced's INVALID_VALUE; none draws nothing (as Mesa).
  (void)instances;
  // Only stream 0 is captured (the other streams of a geometry shader are not supported).
  *count = stream == 0 ? GLsizei(std::min<uint64_t>(obj->drawVertices, 0x7fffffff)) : 0;
  return true;
}
}  // namespace

GLINT_GL_API void GLAPIENTRY glDrawTransformFeedbackStreamInstanced(GLenum mode, GLuint id, GLuint stream, GLsizei instanceCount) {
  GlContext* c = currentContext();
  if (!c) return;
  GLsizei count = 0;
  if (!feedbackDrawCount(*c, mode, id, stream, instanceCount, &count)) return;
  glDrawArraysInstanced(mode, 0, count, instanceCount);
}
GLINT_GL_API void GLAPIENTRY glDrawTransformFeedback(GLenum mode, GLuint id) {
  glDrawTransformFeedbackStreamInstanced(mode, id, 0, 1);
}
GLINT_GL_API void GLAPIENTRY glDrawTransformFeedbackStream(GLenum mode, GLuint id, GLuint stream) {
  glDrawTransformFeedbackStreamInstanced(mode, id, stream, 1);
}
GLINT_GL_API void GLAPIENTRY glDrawTransformFeedbackInstanced(GLenum mode, GLuint id, GLsizei instanceCount) {
  glDrawTransformFeedbackStreamInstanced(mode, id, 0, instanceCount);
}
