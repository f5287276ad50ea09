// GL 3.1-3.3 draw commands and the vertex-stream state they use: instanced draws
// (glDrawArraysInstanced, glDrawElementsInstanced, glVertexAttribDivisor; GL 3.3 section
// 2.8.2), base vertex (glDraw*BaseVertex, GL 3.2 section 2.8.2), primitive restart
// (glPrimitiveRestartIndex, GL_PRIMITIVE_RESTART, GL 4.3's GL_PRIMITIVE_RESTART_FIXED_INDEX) and
// glProvokingVertex (GL 3.2 section 2.19). The entry points run arrays.cpp's glDrawArrays /
// glDrawElements inside a DrawScope that sets the instance count and base vertex; draw.cpp and
// shader_draw.cpp apply them through the hooks of buffer_state.h.
#include <algorithm>

#include "gl/buffer_state.h"
#include "gl/draw.h"
#include "gl/shader_state.h"

namespace glint::gl {

void applyElementRules(const GlContext& c, glint::IndexInput& in) {
  if (!c.bufferPrivate) return;
  const VertexDrawState& d = static_cast<const BufferState*>(c.bufferPrivate.get())->draw;
  in.baseVertex = d.baseVertex;
  // GL 4.3 section 10.3.5: the fixed index (all ones of the index type) takes precedence.
  if (d.primitiveRestartFixedIndex) {
    in.primitiveRestart = true;
    in.restartIndex = in.type == glint::IndexType::UInt8 ? 0xffu : in.type == glint::IndexType::UInt16 ? 0xffffu : 0xffffffffu;
  } else if (d.primitiveRestart) {
    in.primitiveRestart = true;
    in.restartIndex = d.restartIndex;
  }
}

void applyVertexRasterState(const GlContext& c, glint::RasterState& raster) {
  if (!c.bufferPrivate) return;
  const VertexDrawState& d = static_cast<const BufferState*>(c.bufferPrivate.get())->draw;
  raster.provokingVertex = d.provokingVertex == GL_FIRST_VERTEX_CONVENTION ? glint::ProvokingVertex::First
                                                                           : glint::ProvokingVertex::Last;
}

void drawInstances(GlContext& c, glint::DrawCall& call, std::span<glint::VertexAttribute> streams,
                   const std::array<const GenericArray*, glint::kMaxAttributes>& instanced) {
  const int instances = c.bufferPrivate ? bufferState(c).draw.instances : 1;
  if (instances <= 0) return;
  const bool perInstance = std::any_of(instanced.begin(), instanced.end(), [](const GenericArray* a) { return a != nullptr; });
  if (!perInstance) {
    call.instanceCount = instances;
    c.device->draw(call);
    return;
  }
  // GL 3.3 section 2.8.2: an array with divisor d gives instance i element floor(i / d), the
  // same for every vertex: one draw per instance with those attributes constant.
  for (int i = 0; i < instances; ++i) {
    for (size_t loc = 0; loc < instanced.size() && loc < streams.size(); ++loc) {
      const GenericArray* a = instanced[loc];
      if (!a) continue;
      glint::VertexAttribute constant;
      constant.value = readGenericElement(*a, uint32_t(i) / a->divisor);
      streams[loc] = constant;
    }
    call.instanceCount = 1;
    call.firstInstanceId = i;
    c.device->draw(call);
  }
}

bool* vertexCapabilityFlag(GlContext& c, GLenum cap) {
  if (cap == GL_PRIMITIVE_RESTART) return &bufferState(c).draw.primitiveRestart;
  if (cap == GL_PRIMITIVE_RESTART_FIXED_INDEX) return &bufferState(c).draw.primitiveRestartFixedIndex;
  return nullptr;
}

namespace {

// The instance count and base vertex of one draw command, for the draws it runs.
class DrawScope {
 public:
  DrawScope(GlContext& c, int instances, int32_t baseVertex) : d_(bufferState(c).draw) {
    d_.instances = instances;
    d_.baseVertex = baseVertex;
  }
  ~DrawScope() {
    d_.instances = 1;
    d_.baseVertex = 0;
  }
  DrawScope(const DrawScope&) = delete;
  DrawScope& operator=(const DrawScope&) = delete;

 private:
  VertexDrawState& d_;
};

bool validDrawMode(GLenum mode) { return mode <= GL_POLYGON || mode == GL_PATCHES || (mode >= GL_LINES_ADJACENCY && mode <= GL_TRIANGLE_STRIP_ADJACENCY); }

}  // namespace

}  // namespace glint::gl

using namespace glint::gl;

GLINT_GL_API void GLAPIENTRY glDrawArraysInstanced(GLenum mode, GLint first, GLsizei count, GLsizei instanceCount) {
  immediate([&](GlContext& c) {
    // Not compiled into display lists: an error while compiling, as in Mesa.
    if (c.compilingList) return setError(c, GL_INVALID_OPERATION);
    if (instanceCount < 0) {
      if (c.insideBeginEnd) return setError(c, GL_INVALID_OPERATION);
      if (!validDrawMode(mode)) return setError(c, GL_INVALID_ENUM);
      return setError(c, GL_INVALID_VALUE);
    }
    const DrawScope scope(c, instanceCount, 0);
    glDrawArrays(mode, first, count);
  });
}
GLINT_GL_ALIAS(glDrawArraysInstancedARB, glDrawArraysInstanced);
GLINT_GL_ALIAS(glDrawArraysInstancedEXT, glDrawArraysInstanced);

GLINT_GL_API void GLAPIENTRY glDrawElementsInstancedBaseVertex(GLenum mode, GLsizei count, GLenum type, const void* indices,
                                                               GLsizei instanceCount, GLint baseVertex) {
  immediate([&](GlContext& c) {
    // Not compiled into display lists: an error while compiling, as in Mesa.
    if (c.compilingList) return setError(c, GL_INVALID_OPERATION);
    if (instanceCount < 0) {
      if (c.insideBeginEnd) return setError(c, GL_INVALID_OPERATION);
      if (!validDrawMode(mode)) return setError(c, GL_INVALID_ENUM);
      return setError(c, GL_INVALID_VALUE);
    }
    const DrawScope scope(c, instanceCount, baseVertex);
    glDrawElements(mode, count, type, indices);
  });
}
GLINT_GL_API void GLAPIENTRY glDrawElementsInstanced(GLenum mode, GLsizei count, GLenum type, const void* indices,
                                                     GLsizei instanceCount) {
  glDrawElementsInstancedBaseVertex(mode, count, type, indices, instanceCount, 0);
}
GLINT_GL_ALIAS(glDrawElementsInstancedARB, glDrawElementsInstanced);
GLINT_GL_ALIAS(glDrawElementsInstancedEXT, glDrawElementsInstanced);

GLINT_GL_API void GLAPIENTRY glDrawElementsBaseVertex(GLenum mode, GLsizei count, GLenum type, const void* indices, GLint baseVertex) {
  immediate([&](GlContext& c) {
    const DrawScope scope(c, 1, baseVertex);
    glDrawElements(mode, count, type, indices);
  });
}
GLINT_GL_API void GLAPIENTRY glDrawRangeElementsBaseVertex(GLenum mode, GLuint start, GLuint end, GLsizei count, GLenum type,
                                                           const void* indices, GLint baseVertex) {
  immediate([&](GlContext& c) {
    const DrawScope scope(c, 1, baseVertex);
    glDrawRangeElements(mode, start, end, count, type, indices);
  });
}
GLINT_GL_API void GLAPIENTRY glMultiDrawElementsBaseVertex(GLenum mode, const GLsizei* count, GLenum type,
                                                           const void* const* indices, GLsizei drawCount,
                                                           const GLint* baseVertex) {
  immediate([&](GlContext& c) {
    if (c.insideBeginEnd) return setError(c, GL_INVALID_OPERATION);
    if (drawCount < 0) return setError(c, GL_INVALID_VALUE);
    // Every count is checked before anything is drawn (as Mesa).
    for (GLsizei i = 0; i < drawCount; ++i)
      if (count[i] < 0) return setError(c, GL_INVALID_VALUE);
    for (GLsizei i = 0; i < drawCount; ++i) {
      const DrawScope scope(c, 1, baseVertex[i]);
      glDrawElements(mode, count[i], type, indices[i]);
    }
  });
}

GLINT_GL_API void GLAPIENTRY glVertexAttribDivisor(GLuint index, GLuint divisor) {
  immediate([&](GlContext& c) {
    if (c.insideBeginEnd) return setError(c, GL_INVALID_OPERATION);
    ShaderState& s = shaderState(c);
    if (index >= GLuint(kMaxVertexAttribs)) return setError(c, GL_INVALID_VALUE);
    if (c.batch.pending()) submitPendingBatch(c);
    s.generic[index].divisor = divisor;
    ++c.stateSerial;
  });
}
GLINT_GL_ALIAS(glVertexAttribDivisorARB, glVertexAttribDivisor);

GLINT_GL_API void GLAPIENTRY glPrimitiveRestartIndex(GLuint index) {
  immediate([&](GlContext& c) {
    if (c.insideBeginEnd) return setError(c, GL_INVALID_OPERATION);
    if (c.batch.pending()) submitPendingBatch(c);
    bufferState(c).draw.restartIndex = index;
    ++c.stateSerial;
  });
}
GLINT_GL_ALIAS(glPrimitiveRestartIndexNV, glPrimitiveRestartIndex);

GLINT_GL_API void GLAPIENTRY glProvokingVertex(GLenum mode) {
  immediate([&](GlContext& c) {
    if (mode != GL_FIRST_VERTEX_CONVENTION && mode != GL_LAST_VERTEX_CONVENTION) return setError(c, GL_INVALID_ENUM);
    if (!beginStateChange(c)) return;
    bufferState(c).draw.provokingVertex = mode;
  });
}
GLINT_GL_ALIAS(glProvokingVertexEXT, glProvokingVertex);
