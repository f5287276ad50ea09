// GL 3.0-3.3 buffer state of the drop-in beyond GL 1.5's two bindings: the uniform-buffer,
// copy and transform-feedback binding points with their indexed bindings (GL 3.1 section
// 2.11.4, GL 3.0 section 2.15), each program's uniform-block bindings and the block data last
// loaded into it. Kept in GlContext::bufferPrivate. Written by uniform_buffers.cpp; read by
// arrays.cpp (buffer targets, deletion), shader_draw.cpp (blocks at draw time), get.cpp and
// shader_objects.cpp (queries).
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <span>
#include <unordered_map>
#include <vector>

#include "gl/context.h"
#include "glint/glsl.h"

namespace glint::gl {

struct ProgramObject;
struct GenericArray;

// Mesa's (llvmpipe) limits, as GL 3.3 core reports them.
inline constexpr int kMaxUniformBufferBindings = 90;     // GL_MAX_UNIFORM_BUFFER_BINDINGS
inline constexpr int kMaxUniformBlockSize = 65536;       // GL_MAX_UNIFORM_BLOCK_SIZE
inline constexpr int kUniformBufferOffsetAlignment = 16; // GL_UNIFORM_BUFFER_OFFSET_ALIGNMENT
inline constexpr int kMaxStageUniformBlocks = 15;        // GL_MAX_{VERTEX,GEOMETRY,FRAGMENT}_UNIFORM_BLOCKS
inline constexpr int kMaxCombinedUniformBlocks = 90;     // GL_MAX_COMBINED_UNIFORM_BLOCKS
inline constexpr int kMaxTransformFeedbackBuffers = 4;   // GL_MAX_TRANSFORM_FEEDBACK_SEPARATE_ATTRIBS
inline constexpr int64_t kMaxServerWaitTimeout = 0x7fffffff7fffffffLL;  // GL_MAX_SERVER_WAIT_TIMEOUT (Mesa's)

// One indexed binding (glBindBufferBase: size 0 = the whole buffer, however large it grows).
struct IndexedBufferBinding {
  std::shared_ptr<BufferObject> buffer;
  int64_t offset = 0, size = 0;
  bool ranged = false;  // glBindBufferRange (GL_UNIFORM_BUFFER_SIZE reports `size`; Base reports 0)
};

// A linked program's uniform blocks, their binding points (glUniformBlockBinding) and what was
// last loaded into each block's uniforms (reloaded when the bound range's bytes differ).
struct ProgramBlocks {
  std::weak_ptr<glsl::Program> program;  // the link these belong to
  std::vector<glsl::ActiveUniformBlock> blocks;
  std::vector<GLuint> bindings;
  std::vector<std::vector<uint8_t>> loaded;
  std::vector<bool> everLoaded;
};

// GL 3.1 / 4.3 primitive restart, GL 3.2 provoking vertex, and the instancing / base vertex of
// the draw command being executed (set by vertex_draws.cpp's entry points around the draw).
struct VertexDrawState {
  bool primitiveRestart = false;            // GL_PRIMITIVE_RESTART
  bool primitiveRestartFixedIndex = false;  // GL_PRIMITIVE_RESTART_FIXED_INDEX
  GLuint restartIndex = 0;                  // glPrimitiveRestartIndex
  GLenum provokingVertex = GL_LAST_VERTEX_CONVENTION;
  int instances = 1;
  int32_t baseVertex = 0;
  // glVertexAttribI* values as given (vertex_integer.cpp), for glGetVertexAttribIiv / Iuiv.
  std::array<std::array<uint32_t, 4>, 16> currentIntegers{};
  std::array<bool, 16> currentIntegerSet{};
};

// A fence sync object (GL 3.2 section 5.2): signalled once the commands before it completed.
struct SyncObject {
  bool signaled = false;
  std::string label;  // glObjectLabel (GL 4.3 section 20.9, debug_messages.cpp)
};

struct BufferState {
  VertexDrawState draw;
  std::unordered_map<const SyncObject*, std::unique_ptr<SyncObject>> syncs;  // by the GLsync handed out
  // Generic binding points (glBindBuffer targets of GL 3.0 / 3.1).
  std::shared_ptr<BufferObject> uniformBuffer, copyReadBuffer, copyWriteBuffer, transformFeedbackBuffer;
  std::shared_ptr<BufferObject> textureBuffer;  // GL_TEXTURE_BUFFER (texture_buffer.cpp)
  std::array<IndexedBufferBinding, kMaxUniformBufferBindings> uniform{};
  std::array<IndexedBufferBinding, kMaxTransformFeedbackBuffers> feedback{};
  std::unordered_map<GLuint, ProgramBlocks> programs;  // by program name
  std::vector<uint8_t> scratch;                          // a block's bytes at draw time
};

BufferState& bufferState(GlContext& c);

// arrays.cpp's bufferBinding for the targets beyond ARRAY / ELEMENT_ARRAY (null: not one).
std::shared_ptr<BufferObject>* extraBufferBinding(GlContext& c, GLenum target);
// glDeleteBuffers: bindings to `b` revert to 0 (GL 3.1 section 2.9).
void unbindDeletedBuffer(GlContext& c, const BufferObject* b);
// shader_draw.cpp, before a draw with `p`: loads each uniform block from its bound range.
void updateUniformBlocks(GlContext& c, ProgramObject& p);
// get.cpp's fallback: values of the buffer-binding pnames and uniform-block limits (0: not one).
int queryBufferState(GlContext& c, GLenum pname, double* values);
// vertex_draws.cpp: draw.cpp's element-draw rules (restart, base vertex) applied to `in`.
void applyElementRules(const GlContext& c, glint::IndexInput& in);
// draw.cpp's buildRenderState: the provoking vertex convention.
void applyVertexRasterState(const GlContext& c, glint::RasterState& raster);
// shader_draw.cpp: issues `call` for every instance of the current draw command; attributes with
// a divisor (non-null `instanced` entries, by location) read one element per `divisor` instances.
void drawInstances(GlContext& c, glint::DrawCall& call, std::span<glint::VertexAttribute> streams,
                   const std::array<const GenericArray*, glint::kMaxAttributes>& instanced);
// glEnable / glIsEnabled: GL_PRIMITIVE_RESTART, GL_PRIMITIVE_RESTART_FIXED_INDEX (null: other caps).
bool* vertexCapabilityFlag(GlContext& c, GLenum cap);
// vertex_packed.cpp: GL 3.3's packed vertex types (GL_INT_2_10_10_10_REV,
// GL_UNSIGNED_INT_2_10_10_10_REV), one 32-bit word as x, y, z, w (GL 3.3 section 2.8.1).
bool packedVertexType(GLenum type);
// The four components of `word`; signed normalized values as max(c / (2^(b-1) - 1), -1) when
// `clampRule` (GL 4.2+, and what Mesa's vertex fetch does), else (2c + 1) / (2^b - 1).
Vec4 unpackVertex2101010(uint32_t word, bool isSigned, bool normalized, bool clampRule);
// shader_draw.cpp: a packed generic array as a float stream (converted for the draw and kept in
// the frame); client-memory arrays (no extent known) read as the constant (0, 0, 0, 1).
glint::VertexAttribute packedVertexStream(GlContext& c, const GenericArray& a, uint32_t elementEnd);
// glGetInteger64v's 64-bit-only pnames: GL_MAX_SERVER_WAIT_TIMEOUT, GL_TIMESTAMP (nanoseconds
// of std::chrono::steady_clock, the clock timer queries use).
int64_t queryInteger64State(GlContext& c, GLenum pname);
// shader_objects.cpp's glGetProgramiv fallback: GL_ACTIVE_UNIFORM_BLOCKS and
// GL_ACTIVE_UNIFORM_BLOCK_MAX_NAME_LENGTH; false for other pnames.
bool uniformBlockProgramQuery(GlContext& c, ProgramObject& p, GLenum pname, GLint* params);

}  // namespace glint::gl
