// Indexed buffer bindings and uniform blocks (GL 3.1 section 2.11.4, GL 3.0 section 2.15):
// glBindBufferBase / glBindBufferRange (UNIFORM_BUFFER, TRANSFORM_FEEDBACK_BUFFER),
// glGetIntegeri_v / glGetInteger64i_v, the uniform-block queries (glGetUniformBlockIndex,
// glGetActiveUniformBlockiv / Name, glGetUniformIndices, glGetActiveUniformsiv,
// glGetActiveUniformName) and glUniformBlockBinding. At draw time (shader_draw.cpp calls
// updateUniformBlocks) each block of the program reads the bytes of the range bound to its
// binding point; the block's uniforms are reloaded only when those bytes changed.
#include <algorithm>
#include <cstring>

#include "gl/buffer_state.h"
#include "gl/draw.h"
#include "gl/fbo_core.h"
#include "gl/pixel_buffers.h"
#include "gl/shader_state.h"
#include "gl/transform_feedback.h"

namespace glint::gl {

BufferState& bufferState(GlContext& c) {
  if (!c.bufferPrivate) c.bufferPrivate = std::make_shared<BufferState>();
  return *static_cast<BufferState*>(c.bufferPrivate.get());
}

std::shared_ptr<BufferObject>* extraBufferBinding(GlContext& c, GLenum target) {
  BufferState& b = bufferState(c);
  switch (target) {
    case GL_UNIFORM_BUFFER: return &b.uniformBuffer;
    case GL_COPY_READ_BUFFER: return &b.copyReadBuffer;
    case GL_COPY_WRITE_BUFFER: return &b.copyWriteBuffer;
    case GL_TRANSFORM_FEEDBACK_BUFFER: return &b.transformFeedbackBuffer;
    case GL_TEXTURE_BUFFER: return &b.textureBuffer;
    default: return pixelBufferBinding(c, target);  // GL 2.1 PIXEL_PACK / PIXEL_UNPACK
  }
}

void unbindDeletedBuffer(GlContext& c, const BufferObject* buffer) {
  unbindDeletedPixelBuffer(c, buffer);
  if (!c.bufferPrivate) return;
  BufferState& b = bufferState(c);
  for (std::shared_ptr<BufferObject>* p :
       {&b.uniformBuffer, &b.copyReadBuffer, &b.copyWriteBuffer, &b.transformFeedbackBuffer, &b.textureBuffer})
    if (p->get() == buffer) p->reset();
  for (IndexedBufferBinding& i : b.uniform)
    if (i.buffer.get() == buffer) i = IndexedBufferBinding{};
  for (IndexedBufferBinding& i : b.feedback)
    if (i.buffer.get() == buffer) i = IndexedBufferBinding{};
}

namespace {

// The blocks of `p`'s current link (bindings start at layout(binding) or 0, section 2.11.4).
ProgramBlocks& programBlocks(GlContext& c, ProgramObject& p) {
  ProgramBlocks& pb = bufferState(c).programs[p.name];
  if (pb.program.lock() != p.program || !p.program) {
    pb = ProgramBlocks{};
    pb.program = p.program;
    if (p.program) pb.blocks = p.program->uniformBlocks();
    for (const glsl::ActiveUniformBlock& b : pb.blocks) pb.bindings.push_back(b.binding >= 0 ? GLuint(b.binding) : 0u);
    pb.loaded.resize(pb.blocks.size());
    pb.everLoaded.assign(pb.blocks.size(), false);
  }
  return pb;
}

// "B[2]" -> "B": elements of an array of blocks share their members.
std::string_view blockBaseName(std::string_view name) {
  const size_t bracket = name.find('[');
  return bracket == std::string_view::npos ? name : name.substr(0, bracket);
}

bool memberOf(const ProgramBlocks& pb, const glsl::ActiveUniform& u, size_t block) {
  if (u.block < 0 || size_t(u.block) >= pb.blocks.size()) return false;
  return size_t(u.block) == block || blockBaseName(pb.blocks[size_t(u.block)].name) == blockBaseName(pb.blocks[block].name);
}

// The linked program `name` for the uniform-block queries: null after recording the error.
ProgramObject* linkedProgram(GlContext& c, GLuint name) {
  ProgramObject* p = findProgram(c, name);
  if (p && !p->linked) {
    setError(c, GL_INVALID_OPERATION);
    return nullptr;
  }
  return p;
}

// Binds `buffer` (0: none) to indexed binding `index` of `target`, and to the generic point.
void bindIndexed(GlContext& c, GLenum target, GLuint index, GLuint buffer, GLintptr offset, GLsizeiptr size, bool ranged) {
  if (c.insideBeginEnd) return setError(c, GL_INVALID_OPERATION);
  if (target != GL_UNIFORM_BUFFER && target != GL_TRANSFORM_FEEDBACK_BUFFER) return setError(c, GL_INVALID_ENUM);
  std::shared_ptr<BufferObject> obj;
  if (buffer != 0) {
    auto it = c.shared->buffers.find(buffer);
    // GL 3.1 core (appendix E): names not from glGenBuffers are not buffer objects.
    if (it == c.shared->buffers.end() && coreProfile(c)) return setError(c, GL_INVALID_OPERATION);
    obj = it != c.shared->buffers.end() ? it->second : nullptr;
    if (!obj) {
      obj = std::make_shared<BufferObject>();
      obj->name = buffer;
      c.shared->buffers[buffer] = obj;
    }
  }
  BufferState& b = bufferState(c);
  const bool uniform = target == GL_UNIFORM_BUFFER;
  const GLuint count = uniform ? kMaxUniformBufferBindings : kMaxTransformFeedbackBuffers;
  // GL 3.3 section 2.15.2: feedback bindings stay as they are while transform feedback is active.
  if (!uniform && transformFeedbackActive(c)) return setError(c, GL_INVALID_OPERATION);
  if (index >= count) return setError(c, GL_INVALID_VALUE);
  if (ranged) {
    // Section 2.9: a buffer's range needs a positive size; uniform ranges start at multiples of
    // UNIFORM_BUFFER_OFFSET_ALIGNMENT, feedback ranges at multiples of 4 (Mesa tests only those
    // low bits, so a negative aligned offset passes, and it tests them for buffer 0 too).
    if (buffer != 0 && size <= 0) return setError(c, GL_INVALID_VALUE);
    if (uniform && (offset & (kUniformBufferOffsetAlignment - 1)) != 0) return setError(c, GL_INVALID_VALUE);
    if (!uniform && ((offset & 3) != 0 || (size & 3) != 0)) return setError(c, GL_INVALID_VALUE);
  }
  if (c.batch.pending()) submitPendingBatch(c);
  IndexedBufferBinding& slot = uniform ? b.uniform[index] : b.feedback[index];
  slot.buffer = obj;
  slot.offset = ranged && obj ? offset : 0;
  slot.size = ranged && obj ? size : 0;
  slot.ranged = ranged && obj;
  (uniform ? b.uniformBuffer : b.transformFeedbackBuffer) = obj;
}

// glGetIntegeri_v / glGetInteger64i_v: false (after recording the error) when not answerable.
bool indexedValue(GlContext& c, GLenum pname, GLuint index, int64_t* out) {
  if (c.insideBeginEnd) return setError(c, GL_INVALID_OPERATION), false;
  BufferState& b = bufferState(c);
  const IndexedBufferBinding* slot = nullptr;
  int what = 0;
  switch (pname) {
    case GL_UNIFORM_BUFFER_BINDING: case GL_UNIFORM_BUFFER_START: case GL_UNIFORM_BUFFER_SIZE:
      if (index >= GLuint(kMaxUniformBufferBindings)) return setError(c, GL_INVALID_VALUE), false;
      slot = &b.uniform[index];
      what = pname == GL_UNIFORM_BUFFER_BINDING ? 0 : pname == GL_UNIFORM_BUFFER_START ? 1 : 2;
      break;
    case GL_TRANSFORM_FEEDBACK_BUFFER_BINDING: case GL_TRANSFORM_FEEDBACK_BUFFER_START: case GL_TRANSFORM_FEEDBACK_BUFFER_SIZE:
      if (index >= GLuint(kMaxTransformFeedbackBuffers)) return setError(c, GL_INVALID_VALUE), false;
      slot = &b.feedback[index];
      what = pname == GL_TRANSFORM_FEEDBACK_BUFFER_BINDING ? 0 : pname == GL_TRANSFORM_FEEDBACK_BUFFER_START ? 1 : 2;
      break;
    default: return setError(c, GL_INVALID_ENUM), false;
  }
  *out = what == 0 ? (slot->buffer ? int64_t(slot->buffer->name) : 0) : what == 1 ? slot->offset : slot->size;
  return true;
}

// glGetIntegeri_v / glGetInteger64i_v of the draw buffers' colour mask and blend state
// (color_indexed.cpp): how many values were written, -1 after INVALID_VALUE, 0 for other pnames.
template <class T>
int indexedColorValues(GlContext& c, GLenum pname, GLuint index, T* data) {
  if (c.insideBeginEnd) return setError(c, GL_INVALID_OPERATION), -1;
  double values[4];
  const int n = queryIndexedColorState(c, pname, index, values);
  if (n < 0) return setError(c, GL_INVALID_VALUE), -1;
  for (int i = 0; i < n; ++i) data[i] = T(values[i]);
  return n;
}

}  // namespace

void updateUniformBlocks(GlContext& c, ProgramObject& p) {
  if (!p.program) return;
  ProgramBlocks& pb = programBlocks(c, p);
  BufferState& b = bufferState(c);
  for (size_t i = 0; i < pb.blocks.size(); ++i) {
    const size_t dataSize = size_t(pb.blocks[i].dataSize);
    b.scratch.assign(dataSize, 0);
    const GLuint binding = pb.bindings[i];
    if (binding < GLuint(kMaxUniformBufferBindings) && b.uniform[binding].buffer) {
      // Section 2.11.4: the block reads its bytes from the bound range (a Base binding: the
      // whole buffer); what lies past the buffer's end reads as 0 here.
      const IndexedBufferBinding& slot = b.uniform[binding];
      const std::vector<uint8_t>& data = slot.buffer->data;
      const size_t start = size_t(slot.offset);
      size_t end = slot.ranged ? start + size_t(slot.size) : data.size();
      end = std::min(end, data.size());
      if (start < end) std::memcpy(b.scratch.data(), data.data() + start, std::min(dataSize, end - start));
    }
    if (pb.everLoaded[i] && pb.loaded[i] == b.scratch) continue;
    settleProgram(c, p);
    p.program->setUniformBlock(int(i), b.scratch);
    pb.loaded[i] = b.scratch;
    pb.everLoaded[i] = true;
  }
}

int queryBufferState(GlContext& c, GLenum pname, double* v) {
  auto name = [](const std::shared_ptr<BufferObject>& b) { return b ? double(b->name) : 0.0; };
  switch (pname) {
    case GL_UNIFORM_BUFFER_BINDING: v[0] = name(bufferState(c).uniformBuffer); return 1;
    case GL_COPY_READ_BUFFER: v[0] = name(bufferState(c).copyReadBuffer); return 1;
    case GL_COPY_WRITE_BUFFER: v[0] = name(bufferState(c).copyWriteBuffer); return 1;
    case GL_TRANSFORM_FEEDBACK_BUFFER_BINDING: v[0] = name(bufferState(c).transformFeedbackBuffer); return 1;
    case GL_PRIMITIVE_RESTART: v[0] = bufferState(c).draw.primitiveRestart; return 1;
    case GL_PRIMITIVE_RESTART_FIXED_INDEX: v[0] = bufferState(c).draw.primitiveRestartFixedIndex; return 1;
    case GL_PRIMITIVE_RESTART_INDEX: v[0] = bufferState(c).draw.restartIndex; return 1;
    case GL_PROVOKING_VERTEX: v[0] = bufferState(c).draw.provokingVertex; return 1;
    case GL_QUADS_FOLLOW_PROVOKING_VERTEX_CONVENTION: v[0] = 1; return 1;
    case GL_MAX_UNIFORM_BUFFER_BINDINGS: v[0] = kMaxUniformBufferBindings; return 1;
    case GL_MAX_UNIFORM_BLOCK_SIZE: v[0] = kMaxUniformBlockSize; return 1;
    case GL_UNIFORM_BUFFER_OFFSET_ALIGNMENT: v[0] = kUniformBufferOffsetAlignment; return 1;
    case GL_MAX_VERTEX_UNIFORM_BLOCKS: case GL_MAX_FRAGMENT_UNIFORM_BLOCKS: case GL_MAX_GEOMETRY_UNIFORM_BLOCKS:
      v[0] = kMaxStageUniformBlocks;
      return 1;
    case GL_MAX_COMBINED_UNIFORM_BLOCKS: v[0] = kMaxCombinedUniformBlocks; return 1;
    case GL_MAX_COMBINED_VERTEX_UNIFORM_COMPONENTS: case GL_MAX_COMBINED_FRAGMENT_UNIFORM_COMPONENTS:
    case GL_MAX_COMBINED_GEOMETRY_UNIFORM_COMPONENTS:
      v[0] = 262144;
      return 1;
    case GL_MAX_TRANSFORM_FEEDBACK_SEPARATE_ATTRIBS: case GL_MAX_TRANSFORM_FEEDBACK_BUFFERS:
      v[0] = kMaxTransformFeedbackBuffers;
      return 1;
    case GL_MAX_TRANSFORM_FEEDBACK_INTERLEAVED_COMPONENTS: case GL_MAX_TRANSFORM_FEEDBACK_SEPARATE_COMPONENTS:
      v[0] = 64;
      return 1;
    default: return 0;
  }
}

int64_t queryInteger64State(GlContext& c, GLenum pname) {
  if (pname == GL_TIMESTAMP) {
    flushRendering(c);  // GL 3.3 section 6.1.9: the time after all previous commands completed
    return int64_t(timestampNanoseconds());  // the clock of the timer queries (queries.cpp)
  }
  return kMaxServerWaitTimeout;
}

bool uniformBlockProgramQuery(GlContext& c, ProgramObject& p, GLenum pname, GLint* params) {
  if (pname != GL_ACTIVE_UNIFORM_BLOCKS && pname != GL_ACTIVE_UNIFORM_BLOCK_MAX_NAME_LENGTH) return false;
  if (!p.linked) {
    *params = 0;
    return true;
  }
  const ProgramBlocks& pb = programBlocks(c, p);
  if (pname == GL_ACTIVE_UNIFORM_BLOCKS) {
    *params = GLint(pb.blocks.size());
  } else {
    size_t n = 0;
    for (const glsl::ActiveUniformBlock& b : pb.blocks) n = std::max(n, b.name.size() + 1);
    *params = GLint(n);
  }
  return true;
}

}  // namespace glint::gl

using namespace glint::gl;
namespace glsl = glint::glsl;

GLINT_GL_API void GLAPIENTRY glBindBufferBase(GLenum target, GLuint index, GLuint buffer) {
  immediate([&](GlContext& c) { bindIndexed(c, target, index, buffer, 0, 0, false); });
}
GLINT_GL_API void GLAPIENTRY glBindBufferRange(GLenum target, GLuint index, GLuint buffer, GLintptr offset, GLsizeiptr size) {
  immediate([&](GlContext& c) { bindIndexed(c, target, index, buffer, offset, size, true); });
}
GLINT_GL_ALIAS(glBindBufferBaseEXT, glBindBufferBase);
GLINT_GL_ALIAS(glBindBufferRangeEXT, glBindBufferRange);

GLINT_GL_API void GLAPIENTRY glGetIntegeri_v(GLenum pname, GLuint index, GLint* data) {
  immediate([&](GlContext& c) {
    int64_t v = 0;
    if (int n = indexedColorValues(c, pname, index, data)) return void(n);
    if (indexedValue(c, pname, index, &v)) *data = GLint(std::clamp<int64_t>(v, INT32_MIN, INT32_MAX));
  });
}
GLINT_GL_API void GLAPIENTRY glGetInteger64i_v(GLenum pname, GLuint index, GLint64* data) {
  immediate([&](GlContext& c) {
    int64_t v = 0;
    if (int n = indexedColorValues(c, pname, index, data)) return void(n);
    if (indexedValue(c, pname, index, &v)) *data = v;
  });
}
GLINT_GL_ALIAS(glGetIntegerIndexedvEXT, glGetIntegeri_v);

GLINT_GL_API GLuint GLAPIENTRY glGetUniformBlockIndex(GLuint program, const GLchar* name) {
  return immediateReturn<GLuint>(GL_INVALID_INDEX, [&](GlContext& c) -> GLuint {
    if (c.insideBeginEnd) return setError(c, GL_INVALID_OPERATION), GL_INVALID_INDEX;
    ProgramObject* p = linkedProgram(c, program);
    if (!p || !name) return GL_INVALID_INDEX;
    const ProgramBlocks& pb = programBlocks(c, *p);
    const std::string wanted(name);
    for (size_t i = 0; i < pb.blocks.size(); ++i)
      if (pb.blocks[i].name == wanted || pb.blocks[i].name == wanted + "[0]") return GLuint(i);
    return GL_INVALID_INDEX;
  });
}

GLINT_GL_API void GLAPIENTRY glGetActiveUniformBlockiv(GLuint program, GLuint index, GLenum pname, GLint* params) {
  immediate([&](GlContext& c) {
    if (c.insideBeginEnd) return setError(c, GL_INVALID_OPERATION);
    ProgramObject* p = findProgram(c, program);
    if (!p) return;
    const ProgramBlocks& pb = programBlocks(c, *p);
    if (!p->linked || index >= pb.blocks.size()) return setError(c, GL_INVALID_VALUE);
    const glsl::ActiveUniformBlock& b = pb.blocks[index];
    auto stage = [&](glsl::Stage s) { return GLint((b.stages >> int(s)) & 1u); };
    switch (pname) {
      case GL_UNIFORM_BLOCK_BINDING: *params = GLint(pb.bindings[index]); break;
      case GL_UNIFORM_BLOCK_DATA_SIZE: *params = b.dataSize; break;
      case GL_UNIFORM_BLOCK_NAME_LENGTH: *params = GLint(b.name.size() + 1); break;
      case GL_UNIFORM_BLOCK_ACTIVE_UNIFORMS: {
        GLint n = 0;
        for (const glsl::ActiveUniform& u : p->uniforms) n += memberOf(pb, u, index);
        *params = n;
        break;
      }
      case GL_UNIFORM_BLOCK_ACTIVE_UNIFORM_INDICES: {
        GLint n = 0;
        for (size_t i = 0; i < p->uniforms.size(); ++i)
          if (memberOf(pb, p->uniforms[i], index)) params[n++] = GLint(i);
        break;
      }
      case GL_UNIFORM_BLOCK_REFERENCED_BY_VERTEX_SHADER: *params = stage(glsl::Stage::Vertex); break;
      case GL_UNIFORM_BLOCK_REFERENCED_BY_FRAGMENT_SHADER: *params = stage(glsl::Stage::Fragment); break;
      case GL_UNIFORM_BLOCK_REFERENCED_BY_GEOMETRY_SHADER: *params = stage(glsl::Stage::Geometry); break;
      case GL_UNIFORM_BLOCK_REFERENCED_BY_TESS_CONTROL_SHADER: *params = stage(glsl::Stage::TessControl); break;
      case GL_UNIFORM_BLOCK_REFERENCED_BY_TESS_EVALUATION_SHADER: *params = stage(glsl::Stage::TessEvaluation); break;
      default: setError(c, GL_INVALID_ENUM);
    }
  });
}

GLINT_GL_API void GLAPIENTRY glGetActiveUniformBlockName(GLuint program, GLuint index, GLsizei bufSize, GLsizei* length,
                                                         GLchar* name) {
  immediate([&](GlContext& c) {
    if (c.insideBeginEnd) return setError(c, GL_INVALID_OPERATION);
    ProgramObject* p = findProgram(c, program);
    if (!p) return;
    if (bufSize < 0) return setError(c, GL_INVALID_VALUE);
    const ProgramBlocks& pb = programBlocks(c, *p);
    if (!p->linked || index >= pb.blocks.size()) return setError(c, GL_INVALID_VALUE);
    copyString(pb.blocks[index].name, bufSize, length, name);
  });
}

GLINT_GL_API void GLAPIENTRY glUniformBlockBinding(GLuint program, GLuint index, GLuint binding) {
  immediate([&](GlContext& c) {
    if (c.insideBeginEnd) return setError(c, GL_INVALID_OPERATION);
    ProgramObject* p = findProgram(c, program);
    if (!p) return;
    ProgramBlocks& pb = programBlocks(c, *p);
    if (!p->linked || index >= pb.blocks.size() || binding >= GLuint(kMaxUniformBufferBindings))
      return setError(c, GL_INVALID_VALUE);
    if (c.batch.pending()) submitPendingBatch(c);
    pb.bindings[index] = binding;
  });
}

GLINT_GL_API void GLAPIENTRY glGetUniformIndices(GLuint program, GLsizei count, const GLchar* const* names, GLuint* indices) {
  immediate([&](GlContext& c) {
    if (c.insideBeginEnd) return setError(c, GL_INVALID_OPERATION);
    ProgramObject* p = findProgram(c, program);
    if (!p) return;
    if (count < 0) return setError(c, GL_INVALID_VALUE);
    for (GLsizei k = 0; k < count; ++k) {
      indices[k] = GL_INVALID_INDEX;
      if (!p->linked || !names[k]) continue;
      // "a", "a[0]" or "a[i]" name array a (section 2.11.4, as glGetUniformLocation's names).
      std::string_view want(names[k]);
      std::string_view base = want;
      int element = 0;
      if (!want.empty() && want.back() == ']') {
        const size_t open = want.rfind('[');
        if (open != std::string_view::npos) {
          base = want.substr(0, open);
          element = std::atoi(std::string(want.substr(open + 1)).c_str());
        }
      }
      for (size_t i = 0; i < p->uniforms.size(); ++i) {
        const glsl::ActiveUniform& u = p->uniforms[i];
        if (u.name == want || (u.name == base && u.arraySize > 1 && element >= 0 && element < u.arraySize)) {
          indices[k] = GLuint(i);
          break;
        }
      }
    }
  });
}

GLINT_GL_API void GLAPIENTRY glGetActiveUniformsiv(GLuint program, GLsizei count, const GLuint* indices, GLenum pname,
                                                   GLint* params) {
  immediate([&](GlContext& c) {
    if (c.insideBeginEnd) return setError(c, GL_INVALID_OPERATION);
    ProgramObject* p = findProgram(c, program);
    if (!p) return;
    if (count < 0) return setError(c, GL_INVALID_VALUE);
    const size_t active = p->linked ? p->uniforms.size() : 0;
    for (GLsizei k = 0; k < count; ++k)
      if (indices[k] >= active) return setError(c, GL_INVALID_VALUE);
    switch (pname) {
      case GL_UNIFORM_TYPE: case GL_UNIFORM_SIZE: case GL_UNIFORM_NAME_LENGTH: case GL_UNIFORM_BLOCK_INDEX:
      case GL_UNIFORM_OFFSET: case GL_UNIFORM_ARRAY_STRIDE: case GL_UNIFORM_MATRIX_STRIDE: case GL_UNIFORM_IS_ROW_MAJOR:
        break;
      default: return setError(c, GL_INVALID_ENUM);
    }
    for (GLsizei k = 0; k < count; ++k) {
      const glsl::ActiveUniform& u = p->uniforms[indices[k]];
      switch (pname) {
        case GL_UNIFORM_TYPE: params[k] = GLint(uniformGlType(u)); break;
        case GL_UNIFORM_SIZE: params[k] = u.arraySize; break;
        case GL_UNIFORM_NAME_LENGTH: params[k] = GLint(reportedName(u).size() + 1); break;
        case GL_UNIFORM_BLOCK_INDEX: params[k] = u.block; break;
        case GL_UNIFORM_OFFSET: params[k] = u.offset; break;
        case GL_UNIFORM_ARRAY_STRIDE: params[k] = u.arrayStride; break;
        case GL_UNIFORM_MATRIX_STRIDE: params[k] = u.matrixStride; break;
        case GL_UNIFORM_IS_ROW_MAJOR: params[k] = u.rowMajor ? 1 : 0; break;
      }
    }
  });
}

GLINT_GL_API void GLAPIENTRY glGetActiveUniformName(GLuint program, GLuint index, GLsizei bufSize, GLsizei* length,
                                                    GLchar* name) {
  immediate([&](GlContext& c) {
    if (c.insideBeginEnd) return setError(c, GL_INVALID_OPERATION);
    ProgramObject* p = findProgram(c, program);
    if (!p) return;
    if (bufSize < 0) return setError(c, GL_INVALID_VALUE);
    if (!p->linked || index >= p->uniforms.size()) return setError(c, GL_INVALID_VALUE);
    copyString(reportedName(p->uniforms[index]), bufSize, length, name);
  });
}
