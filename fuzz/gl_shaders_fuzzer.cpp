// libFuzzer target: random sequences of the drop-in's programmable and GL 2.0-3.3 API with
// random, often hostile, arguments: buffer objects (data, sub-data, mapping, copies, indexed
// bindings), vertex array objects and generic attributes (float and integer, divisors), GLSL
// shaders and programs (a catalogue of valid sources for every stage, mutated at random),
// uniforms (hostile values: NaN, INT_MAX, zero divisors, out-of-range array indices),
// framebuffer and renderbuffer objects, blits and buffer clears, textures of the GL 3 formats,
// samplers, queries, fences, instanced / base-vertex / restart draws, and the pixel calls through
// pixel pack / unpack buffers (pixelBufferOps). gl_fuzzer.cpp covers
// the GL 1.x calls. The first bytes choose the context: compatibility, or a core profile 3.3 or
// 4.5 (OSMesaCreateContextAttribs). Calls the library lacks are skipped (found with dlsym).
//
// The bar is the issue's: the library sets errors and carries on, never crashes, hangs or reads or
// writes out of bounds (ASan), never hits undefined behaviour (UBSan) - also inside the GLSL
// executor running shaders on hostile uniforms - and the context still works afterwards.
//
// Client memory stays valid by construction, as in gl_fuzzer.cpp: every client pointer the
// harness passes points into a buffer large enough for any count it generates. Where GL reads a
// pointer as a buffer offset (a buffer object is bound), the harness passes small or hostile
// offsets, which the library must check against the buffer's size.
#define GL_GLEXT_PROTOTYPES
#include <GL/gl.h>
#include <GL/glext.h>
#include <GL/osmesa.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <string>
#include <string_view>
#include <vector>

#include "gl_fuzz_common.h"

#ifndef GLINT_FUZZ_GL_LIBRARY
#define GLINT_FUZZ_GL_LIBRARY ""
#endif

namespace {

using glint::fuzz::kArrayVertices;
using glint::fuzz::kMaxSide;
using glint::fuzz::Reader;

#define GLINT_FUZZ_GL_FUNCTIONS(X)                                                                                 \
  X(OSMesaCreateContextExt) X(OSMesaCreateContextAttribs) X(OSMesaMakeCurrent) X(OSMesaDestroyContext)            \
  X(glGetError) X(glFinish) X(glFlush) X(glClear) X(glClearColor) X(glViewport) X(glScissor) X(glEnable)          \
  X(glDisable) X(glGetIntegerv) X(glGetFloatv) X(glGetString) X(glGetStringi) X(glReadPixels) X(glPixelStorei)    \
  X(glDrawArrays) X(glDrawElements) X(glDrawRangeElements) X(glMultiDrawArrays) X(glBlendFuncSeparate)            \
  X(glBlendEquationSeparate) X(glStencilFuncSeparate) X(glStencilOpSeparate) X(glDepthFunc) X(glDepthMask)        \
  X(glCullFace) X(glPolygonMode) X(glPointSize) X(glLineWidth) X(glGenBuffers) X(glDeleteBuffers)                 \
  X(glBindBuffer) X(glBufferData) X(glBufferSubData) X(glGetBufferSubData) X(glMapBuffer) X(glUnmapBuffer)        \
  X(glMapBufferRange) X(glFlushMappedBufferRange) X(glCopyBufferSubData) X(glBindBufferBase) X(glBindBufferRange) \
  X(glGetBufferParameteriv) X(glGenVertexArrays) X(glBindVertexArray) X(glDeleteVertexArrays)                     \
  X(glVertexAttribPointer) X(glVertexAttribIPointer) X(glEnableVertexAttribArray) X(glDisableVertexAttribArray)   \
  X(glVertexAttrib4fv) X(glVertexAttribI4i) X(glVertexAttribDivisor) X(glGetVertexAttribiv)                       \
  X(glGetVertexAttribPointerv) X(glBindAttribLocation) X(glGetAttribLocation) X(glCreateShader) X(glShaderSource) \
  X(glCompileShader) X(glDeleteShader) X(glAttachShader) X(glDetachShader) X(glCreateProgram) X(glDeleteProgram)  \
  X(glLinkProgram) X(glUseProgram) X(glValidateProgram) X(glGetShaderiv) X(glGetProgramiv) X(glGetShaderInfoLog)  \
  X(glGetProgramInfoLog) X(glGetActiveUniform) X(glGetActiveAttrib) X(glGetUniformLocation) X(glUniform1fv)       \
  X(glUniform2fv) X(glUniform3fv) X(glUniform4fv) X(glUniform1iv) X(glUniform2iv) X(glUniform4iv) X(glUniform1i)  \
  X(glUniform1f) X(glUniform1uiv) X(glUniform4uiv) X(glUniformMatrix3fv) X(glUniformMatrix4fv)                    \
  X(glUniformMatrix2x3fv) X(glGetUniformfv) X(glGetUniformiv) X(glGetUniformBlockIndex) X(glUniformBlockBinding)  \
  X(glGetActiveUniformBlockiv) X(glBindFragDataLocation) X(glGetFragDataLocation) X(glPatchParameteri)            \
  X(glGenTextures) X(glBindTexture) X(glDeleteTextures) X(glActiveTexture) X(glTexImage2D) X(glTexImage3D)        \
  X(glTexSubImage2D) X(glTexParameteri) X(glTexParameterfv) X(glGenerateMipmap) X(glTexBuffer)                    \
  X(glTexBufferRange) X(glTexSubImage3D) X(glTexStorage3D) X(glCopyTexSubImage3D) X(glGetTexLevelParameteriv)     \
  X(glFramebufferTexture3D)                                                                                       \
  X(glTexStorage2D) X(glGenSamplers) X(glDeleteSamplers) X(glBindSampler) X(glSamplerParameteri)                  \
  X(glSamplerParameterf) X(glGenFramebuffers) X(glBindFramebuffer) X(glDeleteFramebuffers)                        \
  X(glFramebufferTexture2D) X(glFramebufferTextureLayer) X(glFramebufferRenderbuffer) X(glGenRenderbuffers)       \
  X(glBindRenderbuffer) X(glDeleteRenderbuffers) X(glRenderbufferStorage) X(glRenderbufferStorageMultisample)     \
  X(glCheckFramebufferStatus) X(glBlitFramebuffer) X(glDrawBuffers) X(glReadBuffer) X(glDrawBuffer)              \
  X(glClearBufferfv) X(glClearBufferiv) X(glClearBufferuiv) X(glClearBufferfi) X(glColorMaski) X(glEnablei)       \
  X(glDisablei) X(glGenFramebuffersEXT) X(glBindFramebufferEXT) X(glFramebufferTexture2DEXT)                      \
  X(glFramebufferRenderbufferEXT) X(glGenRenderbuffersEXT) X(glBindRenderbufferEXT) X(glRenderbufferStorageEXT)   \
  X(glCheckFramebufferStatusEXT) X(glGenerateMipmapEXT) X(glDrawArraysInstanced) X(glDrawElementsInstanced)       \
  X(glDrawElementsBaseVertex) X(glDrawElementsInstancedBaseVertex) X(glPrimitiveRestartIndex)                     \
  X(glProvokingVertex) X(glGenQueries) X(glDeleteQueries) X(glBeginQuery) X(glEndQuery) X(glGetQueryObjectuiv)    \
  X(glBeginConditionalRender) X(glEndConditionalRender) X(glQueryCounter) X(glFenceSync) X(glClientWaitSync)      \
  X(glWaitSync) X(glDeleteSync) X(glGetSynciv) X(glIsSync) X(glGetInteger64v) X(glGetIntegeri_v)                  \
  X(glGetBooleani_v) X(glClampColor) X(glTransformFeedbackVaryings) X(glGetTransformFeedbackVarying)            \
  X(glBeginTransformFeedback) X(glEndTransformFeedback) X(glPauseTransformFeedback) X(glResumeTransformFeedback)  \
  X(glGenTransformFeedbacks) X(glDeleteTransformFeedbacks) X(glBindTransformFeedback) X(glIsTransformFeedback)    \
  X(glDrawTransformFeedback) X(glDrawTransformFeedbackInstanced) X(glDrawTransformFeedbackStream)                \
  X(glTexImage1D) X(glTexSubImage1D) X(glGetTexImage)                                                              \
  X(glDrawPixels) X(glBitmap) X(glPolygonStipple) X(glGetPolygonStipple) X(glPixelMapfv) X(glPixelMapuiv)       \
  X(glPixelMapusv) X(glGetPixelMapfv) X(glGetPixelMapuiv) X(glGetPixelMapusv) X(glCompressedTexImage2D)          \
  X(glGetCompressedTexImage) X(glWindowPos2i) X(glBufferStorage) X(glCreateBuffers) X(glNamedBufferData)       \
  X(glNamedBufferStorage) X(glNamedBufferSubData) X(glGetNamedBufferSubData) X(glCopyNamedBufferSubData)         \
  X(glMapNamedBufferRange) X(glUnmapNamedBuffer) X(glGetNamedBufferParameteriv) X(glInvalidateBufferSubData)     \
  X(glDebugMessageCallback) X(glDebugMessageControl) X(glDebugMessageInsert) X(glGetDebugMessageLog)              \
  X(glPushDebugGroup) X(glPopDebugGroup) X(glObjectLabel) X(glGetObjectLabel) X(glObjectPtrLabel)                \
  X(glProgramUniform4fv) X(glProgramUniformMatrix4fv) X(glProgramUniform1i)

struct Gl {
#define GLINT_FUZZ_DECLARE(name) decltype(&::name) name = nullptr;
  GLINT_FUZZ_GL_FUNCTIONS(GLINT_FUZZ_DECLARE)
#undef GLINT_FUZZ_DECLARE
};

Gl gl;

// Calls a GL entry point when the library has it; the arguments (and the input bytes they read)
// are evaluated either way, so an input means the same on a library that lacks the call.
#define CALL(name, ...) glint::fuzz::call(gl.name __VA_OPT__(, ) __VA_ARGS__)

constexpr int kMaxOps = 384;
constexpr int kAttributes = 16;
constexpr std::size_t kMaxClientBytes = 4096;  // buffer data and sub-data read at most this much

constexpr GLenum kEnums[] = {
    // Buffer targets and usages, access.
    GL_ARRAY_BUFFER, GL_ELEMENT_ARRAY_BUFFER, GL_UNIFORM_BUFFER, GL_COPY_READ_BUFFER, GL_COPY_WRITE_BUFFER,
    GL_PIXEL_PACK_BUFFER, GL_PIXEL_UNPACK_BUFFER, GL_TEXTURE_BUFFER, GL_TRANSFORM_FEEDBACK_BUFFER, GL_STATIC_DRAW,
    GL_DYNAMIC_DRAW, GL_STREAM_READ, GL_READ_ONLY, GL_WRITE_ONLY, GL_READ_WRITE, GL_BUFFER_SIZE, GL_BUFFER_MAPPED,
    GL_BUFFER_USAGE, GL_BUFFER_IMMUTABLE_STORAGE, GL_BUFFER_STORAGE_FLAGS,
    // Debug output: sources, types, severities, object identifiers.
    GL_DONT_CARE, GL_DEBUG_SOURCE_API, GL_DEBUG_SOURCE_APPLICATION, GL_DEBUG_SOURCE_THIRD_PARTY, GL_DEBUG_TYPE_ERROR,
    GL_DEBUG_TYPE_OTHER, GL_DEBUG_TYPE_MARKER, GL_DEBUG_TYPE_PUSH_GROUP, GL_DEBUG_SEVERITY_HIGH, GL_DEBUG_SEVERITY_LOW,
    GL_DEBUG_SEVERITY_NOTIFICATION, GL_BUFFER, GL_SHADER, GL_PROGRAM, GL_VERTEX_ARRAY, GL_QUERY, GL_SAMPLER,
    GL_TRANSFORM_FEEDBACK, GL_FRAMEBUFFER, GL_RENDERBUFFER, GL_DISPLAY_LIST, GL_PROGRAM_PIPELINE,
    // Types.
    GL_BYTE, GL_UNSIGNED_BYTE, GL_SHORT, GL_UNSIGNED_SHORT, GL_INT, GL_UNSIGNED_INT, GL_FLOAT, GL_DOUBLE,
    GL_HALF_FLOAT, GL_INT_2_10_10_10_REV, GL_UNSIGNED_INT_2_10_10_10_REV, GL_UNSIGNED_INT_24_8,
    GL_FLOAT_32_UNSIGNED_INT_24_8_REV, GL_UNSIGNED_INT_10F_11F_11F_REV, GL_UNSIGNED_INT_5_9_9_9_REV,
    // Primitive modes.
    GL_POINTS, GL_LINES, GL_LINE_LOOP, GL_LINE_STRIP, GL_TRIANGLES, GL_TRIANGLE_STRIP, GL_TRIANGLE_FAN, GL_QUADS,
    GL_POLYGON, GL_PATCHES, GL_LINES_ADJACENCY, GL_TRIANGLES_ADJACENCY,
    // Shader types and queries.
    GL_VERTEX_SHADER, GL_FRAGMENT_SHADER, GL_GEOMETRY_SHADER, GL_TESS_CONTROL_SHADER, GL_TESS_EVALUATION_SHADER,
    GL_COMPILE_STATUS, GL_LINK_STATUS, GL_INFO_LOG_LENGTH, GL_SHADER_SOURCE_LENGTH, GL_ACTIVE_UNIFORMS,
    GL_ACTIVE_ATTRIBUTES, GL_ACTIVE_UNIFORM_BLOCKS, GL_ATTACHED_SHADERS, GL_VALIDATE_STATUS,
    GL_GEOMETRY_VERTICES_OUT, GL_UNIFORM_BLOCK_DATA_SIZE, GL_UNIFORM_BLOCK_ACTIVE_UNIFORMS,
    GL_UNIFORM_BLOCK_ACTIVE_UNIFORM_INDICES, GL_UNIFORM_BLOCK_BINDING, GL_PATCH_VERTICES,
    GL_PATCH_DEFAULT_OUTER_LEVEL, GL_DELETE_STATUS,
    // Textures, formats.
    GL_TEXTURE_2D, GL_TEXTURE_3D, GL_TEXTURE_2D_ARRAY, GL_TEXTURE_CUBE_MAP, GL_TEXTURE_CUBE_MAP_POSITIVE_X,
    GL_TEXTURE_RECTANGLE, GL_TEXTURE_1D_ARRAY, GL_TEXTURE_BUFFER, GL_RGBA, GL_RGB, GL_RED, GL_RG, GL_BGRA,
    GL_RED_INTEGER, GL_RGBA_INTEGER, GL_RG_INTEGER, GL_DEPTH_COMPONENT, GL_DEPTH_STENCIL, GL_STENCIL_INDEX,
    GL_RGBA8, GL_R8, GL_RG8, GL_R16, GL_RGBA16, GL_R16F, GL_RG16F, GL_RGBA16F, GL_R32F, GL_RG32F, GL_RGB32F,
    GL_RGBA32F, GL_R11F_G11F_B10F, GL_RGB9_E5, GL_SRGB8, GL_SRGB8_ALPHA8, GL_R8UI, GL_R8I, GL_RGBA8UI, GL_R32I,
    GL_R32UI, GL_RGBA32I, GL_RGBA32UI, GL_RG16I, GL_DEPTH_COMPONENT16, GL_DEPTH_COMPONENT24, GL_DEPTH_COMPONENT32F,
    GL_DEPTH24_STENCIL8, GL_DEPTH32F_STENCIL8, GL_STENCIL_INDEX8, GL_R8_SNORM, GL_RGBA8_SNORM,
    GL_TEXTURE_MIN_FILTER, GL_TEXTURE_MAG_FILTER, GL_TEXTURE_WRAP_S, GL_TEXTURE_WRAP_R, GL_TEXTURE_BASE_LEVEL,
    GL_TEXTURE_MAX_LEVEL, GL_TEXTURE_MIN_LOD, GL_TEXTURE_MAX_LOD, GL_TEXTURE_LOD_BIAS, GL_TEXTURE_COMPARE_MODE,
    GL_TEXTURE_COMPARE_FUNC, GL_COMPARE_REF_TO_TEXTURE, GL_TEXTURE_SWIZZLE_R, GL_TEXTURE_SWIZZLE_A,
    GL_TEXTURE_SWIZZLE_RGBA, GL_TEXTURE_BORDER_COLOR, GL_NEAREST, GL_LINEAR, GL_LINEAR_MIPMAP_LINEAR,
    GL_NEAREST_MIPMAP_NEAREST, GL_REPEAT, GL_CLAMP_TO_EDGE, GL_CLAMP_TO_BORDER, GL_MIRRORED_REPEAT, GL_ZERO, GL_ONE,
    GL_TEXTURE0, GL_TEXTURE1, GL_TEXTURE7, GL_TEXTURE15, GL_TEXTURE_CUBE_MAP_SEAMLESS,
    // Framebuffers.
    GL_FRAMEBUFFER, GL_READ_FRAMEBUFFER, GL_DRAW_FRAMEBUFFER, GL_RENDERBUFFER, GL_COLOR_ATTACHMENT0,
    GL_COLOR_ATTACHMENT1, GL_COLOR_ATTACHMENT3, GL_COLOR_ATTACHMENT7, GL_DEPTH_ATTACHMENT, GL_STENCIL_ATTACHMENT,
    GL_DEPTH_STENCIL_ATTACHMENT, GL_COLOR, GL_DEPTH, GL_STENCIL, GL_BACK, GL_FRONT, GL_FRONT_LEFT, GL_BACK_LEFT,
    GL_NONE, GL_COLOR_BUFFER_BIT, GL_DEPTH_BUFFER_BIT, GL_STENCIL_BUFFER_BIT,
    // Capabilities, state.
    GL_BLEND, GL_DEPTH_TEST, GL_STENCIL_TEST, GL_CULL_FACE, GL_SCISSOR_TEST, GL_PRIMITIVE_RESTART,
    GL_PRIMITIVE_RESTART_FIXED_INDEX, GL_RASTERIZER_DISCARD, GL_PROGRAM_POINT_SIZE, GL_VERTEX_PROGRAM_TWO_SIDE,
    GL_CLIP_DISTANCE0, GL_DEPTH_CLAMP, GL_POLYGON_OFFSET_FILL, GL_SAMPLE_ALPHA_TO_COVERAGE, GL_MULTISAMPLE,
    GL_FUNC_ADD, GL_FUNC_SUBTRACT, GL_MIN, GL_MAX, GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_CONSTANT_COLOR,
    GL_LESS, GL_ALWAYS, GL_NEVER, GL_KEEP, GL_INCR_WRAP, GL_INVERT, GL_FRONT_AND_BACK, GL_LINE, GL_FILL,
    GL_FIRST_VERTEX_CONVENTION, GL_LAST_VERTEX_CONVENTION, GL_CLAMP_READ_COLOR, GL_CLAMP_FRAGMENT_COLOR,
    GL_CLAMP_VERTEX_COLOR, GL_FIXED_ONLY, GL_TRUE, GL_FALSE,
    // Queries, sync.
    GL_SAMPLES_PASSED, GL_ANY_SAMPLES_PASSED, GL_TIME_ELAPSED, GL_TIMESTAMP, GL_PRIMITIVES_GENERATED,
    GL_TRANSFORM_FEEDBACK_PRIMITIVES_WRITTEN, GL_QUERY_RESULT, GL_QUERY_RESULT_AVAILABLE, GL_QUERY_WAIT,
    GL_QUERY_NO_WAIT, GL_QUERY_BY_REGION_WAIT, GL_SYNC_GPU_COMMANDS_COMPLETE, GL_SYNC_STATUS, GL_OBJECT_TYPE,
    GL_SYNC_CONDITION, GL_SYNC_FLAGS, GL_SYNC_FLUSH_COMMANDS_BIT,
    // Transform feedback.
    GL_TRANSFORM_FEEDBACK, GL_INTERLEAVED_ATTRIBS, GL_SEPARATE_ATTRIBS, GL_TRANSFORM_FEEDBACK_BINDING,
    GL_TRANSFORM_FEEDBACK_ACTIVE, GL_TRANSFORM_FEEDBACK_PAUSED, GL_TRANSFORM_FEEDBACK_BUFFER_START,
    GL_TRANSFORM_FEEDBACK_BUFFER_SIZE, GL_TRANSFORM_FEEDBACK_VARYINGS, GL_TRANSFORM_FEEDBACK_BUFFER_MODE,
    GL_TRANSFORM_FEEDBACK_VARYING_MAX_LENGTH,
    // glGet pnames.
    GL_MAX_VERTEX_ATTRIBS, GL_MAX_UNIFORM_BUFFER_BINDINGS, GL_UNIFORM_BUFFER_BINDING, GL_UNIFORM_BUFFER_START,
    GL_UNIFORM_BUFFER_SIZE, GL_UNIFORM_BUFFER_OFFSET_ALIGNMENT, GL_MAX_DRAW_BUFFERS, GL_MAX_COLOR_ATTACHMENTS,
    GL_MAX_SAMPLES, GL_MAX_RENDERBUFFER_SIZE, GL_DRAW_FRAMEBUFFER_BINDING, GL_READ_FRAMEBUFFER_BINDING,
    GL_VERTEX_ARRAY_BINDING, GL_CURRENT_PROGRAM, GL_NUM_EXTENSIONS, GL_MAJOR_VERSION, GL_EXTENSIONS, GL_VERSION,
    GL_SHADING_LANGUAGE_VERSION, GL_MAX_TEXTURE_SIZE, GL_MAX_3D_TEXTURE_SIZE, GL_MAX_ARRAY_TEXTURE_LAYERS,
    GL_MAX_TEXTURE_BUFFER_SIZE, GL_MAX_SERVER_WAIT_TIMEOUT, GL_COLOR_WRITEMASK, GL_DRAW_BUFFER0, GL_VIEWPORT,
    GL_MAX_GEOMETRY_OUTPUT_VERTICES, GL_MAX_TESS_GEN_LEVEL, GL_MAX_PATCH_VERTICES, GL_PROVOKING_VERTEX,
    GL_PRIMITIVE_RESTART_INDEX, GL_VERTEX_ATTRIB_ARRAY_ENABLED, GL_VERTEX_ATTRIB_ARRAY_DIVISOR,
    GL_VERTEX_ATTRIB_ARRAY_INTEGER, GL_VERTEX_ATTRIB_ARRAY_BUFFER_BINDING, GL_CURRENT_VERTEX_ATTRIB,
    GL_RENDERBUFFER_WIDTH, GL_RENDERBUFFER_INTERNAL_FORMAT, GL_FRAMEBUFFER_ATTACHMENT_OBJECT_TYPE,
    // Array, rectangle and buffer textures: proxies, level parameters, bindings.
    GL_PROXY_TEXTURE_2D_ARRAY, GL_PROXY_TEXTURE_1D_ARRAY, GL_PROXY_TEXTURE_RECTANGLE, GL_TEXTURE_WIDTH,
    GL_TEXTURE_DEPTH, GL_TEXTURE_INTERNAL_FORMAT, GL_TEXTURE_BUFFER_DATA_STORE_BINDING, GL_TEXTURE_BUFFER_OFFSET,
    GL_TEXTURE_BUFFER_SIZE, GL_TEXTURE_BINDING_BUFFER, GL_TEXTURE_BINDING_2D_ARRAY, GL_TEXTURE_BINDING_RECTANGLE,
    GL_MAX_RECTANGLE_TEXTURE_SIZE, GL_RGB32I, GL_RGBA16UI, GL_FRAMEBUFFER_ATTACHMENT_TEXTURE_LAYER,
};

// Valid GLSL for every stage; mutate() damages copies of them. The hostile parts are in the
// uniforms: zero divisors, shift counts >= 32, out-of-range array indices, NaN and huge values
// through log/pow/int conversions, unbounded loop and emit counts, tessellation levels of NaN or
// 1e30. The varyings line up along the combinations kPrograms lists.
const char* const kSources[] = {
    // 0: compatibility vertex shader
    "#version 110\nuniform vec4 tint; uniform mat4 extra; attribute vec4 extraAttr; varying vec4 c; varying vec2 uv;\n"
    "void main() { c = gl_Color * tint + extraAttr; uv = gl_MultiTexCoord0.xy;\n"
    "  gl_Position = gl_ModelViewProjectionMatrix * extra * gl_Vertex; gl_PointSize = tint.x * 10.0; }\n",
    // 1: compatibility fragment shader
    "#version 110\nuniform sampler2D tex; uniform samplerCube cube; varying vec4 c; varying vec2 uv;\n"
    "void main() { vec4 t = texture2D(tex, uv) + textureCube(cube, c.xyz); if (t.a < 0.1) discard;\n"
    "  gl_FragColor = c * t; gl_FragDepth = t.r; }\n",
    // 2: core vertex shader: integer attributes, a uniform block, instancing, dynamic indices
    "#version 330 core\nlayout(location = 0) in vec4 pos; layout(location = 1) in ivec2 ids; layout(location = 2) in vec3 nrm;\n"
    "layout(std140) uniform Scene { mat4 mvp; vec4 colours[4]; int pick; } scene;\n"
    "uniform int index; uniform float arr[8]; flat out int id; out vec3 n; out float f;\n"
    "void main() { id = ids.x + gl_InstanceID + gl_VertexID; n = nrm * arr[index];\n"
    "  f = arr[clamp(index, 0, 7)] / float(ids.y); gl_Position = scene.mvp * pos + scene.colours[scene.pick]; }\n",
    // 3: core fragment shader: integer, array, shadow, buffer and 3D samplers, two outputs
    "#version 330 core\nflat in int id; in vec3 n; in float f;\n"
    "uniform usampler2D itex; uniform sampler2DArray arr; uniform sampler2DShadow sh; uniform samplerBuffer buf;\n"
    "uniform isampler3D vol; layout(location = 0) out vec4 o0; layout(location = 1) out vec4 o1;\n"
    "void main() { uvec4 u = texelFetch(itex, ivec2(id, id * 3), id & 3); vec4 a = texture(arr, vec3(n.xy, f));\n"
    "  float s = texture(sh, vec3(n.xy, f)); vec4 b = texelFetch(buf, id); ivec4 v = texelFetch(vol, ivec3(id), 0);\n"
    "  o0 = vec4(u) + a * s + b; o1 = dFdx(a) + fwidth(b) + vec4(v); }\n",
    // 4: core vertex shader: integer arithmetic on uniforms
    "#version 330 core\nlayout(location = 0) in vec4 pos; uniform int d; uniform int k; uniform float v[4]; out vec4 c;\n"
    "void main() { int x = 7 / d; int y = 7 % d; int s = x << k; int t = x >> k; uint u = uint(k) / uint(d);\n"
    "  c = vec4(float(s), float(t), float(u), v[k]) + vec4(float(y)); gl_Position = pos * float(k + 1) / pos.w; }\n",
    // 5: core vertex shader: a loop of uniform length
    "#version 330 core\nlayout(location = 0) in vec4 pos; uniform int n; out vec4 c;\n"
    "void main() { vec4 acc = vec4(0.0); for (int i = 0; i < n; ++i) { if (i > 100000) break; if ((i & 1) == 0) continue;\n"
    "  acc += sin(pos * float(i)); } c = acc; gl_Position = pos; }\n",
    // 6: core fragment shader: hostile floating point and conversions
    "#version 330 core\nin vec4 c; uniform int d; out vec4 o;\n"
    "void main() { int q = int(c.x) / d; float l = log(c.y) + pow(c.z, c.w) + sqrt(-c.x) + inversesqrt(c.w)\n"
    "  + atan(c.x, c.y) + exp(c.z * 1e10); uint u = uint(c.y * 1e20);\n"
    "  o = vec4(float(q), l, mod(c.x, 0.0), float(int(c.w * 1e30))) + vec4(float(u)); }\n",
    // 7: geometry shader with a uniform emit count
    "#version 150 core\nlayout(triangles) in; layout(line_strip, max_vertices = 4) out; in vec4 c[]; out vec4 gc;\n"
    "uniform int count; void main() { for (int i = 0; i < count; ++i) { gl_Position = gl_in[i % 3].gl_Position;\n"
    "  gc = c[i % 3]; EmitVertex(); if (i % 2 == 1) EndPrimitive(); } }\n",
    // 8: tessellation control shader with uniform levels
    "#version 400 core\nlayout(vertices = 3) out; in vec4 c[]; out vec4 tc[]; uniform float level;\n"
    "void main() { tc[gl_InvocationID] = c[gl_InvocationID]; gl_out[gl_InvocationID].gl_Position = gl_in[gl_InvocationID].gl_Position;\n"
    "  gl_TessLevelOuter[0] = level; gl_TessLevelOuter[1] = level * 2.0; gl_TessLevelOuter[2] = level - 1.0;\n"
    "  gl_TessLevelInner[0] = level; }\n",
    // 9: tessellation evaluation shader
    "#version 400 core\nlayout(triangles, fractional_odd_spacing, ccw) in; in vec4 tc[]; out vec4 c;\n"
    "void main() { c = tc[0] * gl_TessCoord.x + tc[1] * gl_TessCoord.y + tc[2] * gl_TessCoord.z;\n"
    "  gl_Position = gl_in[0].gl_Position * gl_TessCoord.x + gl_in[1].gl_Position * gl_TessCoord.y\n"
    "    + gl_in[2].gl_Position * gl_TessCoord.z; }\n",
    // 10: fragment shader after the geometry shader
    "#version 330 core\nin vec4 gc; out vec4 o; void main() { o = gc; }\n",
};
constexpr int kSourceCount = int(sizeof(kSources) / sizeof(kSources[0]));

struct ProgramRecipe {
  int stages[5];  // indices into kSources (each compiled as kStageOf says); -1 ends
};
constexpr GLenum kStageOf[kSourceCount] = {GL_VERTEX_SHADER, GL_FRAGMENT_SHADER, GL_VERTEX_SHADER, GL_FRAGMENT_SHADER,
                                           GL_VERTEX_SHADER, GL_VERTEX_SHADER, GL_FRAGMENT_SHADER, GL_GEOMETRY_SHADER,
                                           GL_TESS_CONTROL_SHADER, GL_TESS_EVALUATION_SHADER, GL_FRAGMENT_SHADER};
constexpr ProgramRecipe kPrograms[] = {
    {{0, 1, -1}}, {{2, 3, -1}}, {{4, 6, -1}}, {{5, 6, -1}}, {{4, 7, 10, -1}}, {{5, 8, 9, 6, -1}}, {{4, 8, 9, 7, 10}},
};

// Names for glTransformFeedbackVaryings: outputs of the sources above (of some stage), the
// built-ins and ARB_transform_feedback3's markers, and names no program has.
const char* const kFeedbackNames[] = {"c", "uv", "gl_Position", "gl_PointSize", "id", "n", "f", "gc", "tc",
                                      "gl_NextBuffer", "gl_SkipComponents3", "gl_SkipComponents1", "c[1]", "uv[0]",
                                      "x[2]", "", "[", "f[", "gl_SkipComponents9", "n[4294967296]"};
constexpr int kFeedbackNameCount = int(sizeof(kFeedbackNames) / sizeof(kFeedbackNames[0]));

// Client memory every call may read or write; sized for the worst case the harness generates.
struct ClientMemory {
  // Arrays: up to kArrayVertices (plus a base vertex < 256) vertices at a stride of at most 255
  // bytes, from an offset < 256, of at most 4 doubles.
  std::vector<std::uint8_t> arrays = std::vector<std::uint8_t>(256 + std::size_t(kArrayVertices + 256) * 256 + 64);
  // Images: kMaxSide^2 texels x 8 layers x 16 bytes plus row padding.
  std::vector<std::uint8_t> pixels = std::vector<std::uint8_t>(std::size_t(kMaxSide) * (kMaxSide * 16 + 8) * 8 + 64);
  std::vector<std::uint8_t> indices = std::vector<std::uint8_t>(std::size_t(kArrayVertices) * 4);
  std::vector<GLfloat> floats = std::vector<GLfloat>(1024);
  std::vector<GLint> ints = std::vector<GLint>(1024);
  std::vector<GLint64> int64s = std::vector<GLint64>(512);
  std::vector<char> text = std::vector<char>(4096);
  std::array<GLuint, 16> names{};  // names the harness generated, picked by small indices
  std::array<GLsync, 4> syncs{};   // fences, possibly deleted already (the library must check)
  std::string mutated;             // a damaged shader source
};

void fill(ClientMemory& m) {
  for (std::size_t i = 0; i < m.arrays.size(); i += 4) {
    float f = (float(i % 251) - 125.0f) / 25.0f;
    if (i % 97 == 0) f = std::numeric_limits<float>::quiet_NaN();
    if (i % 89 == 0) f = 1e30f;
    std::memcpy(&m.arrays[i], &f, 4);
  }
  for (std::size_t i = 0; i < m.pixels.size(); ++i) m.pixels[i] = std::uint8_t(i * 31 + 7);
  for (std::size_t i = 0; i < m.indices.size(); i += 4) {  // < kArrayVertices / 2 whatever the type
    m.indices[i] = std::uint8_t(i * 13);
    m.indices[i + 1] = std::uint8_t(i & 1);
    m.indices[i + 2] = 0;
    m.indices[i + 3] = 0;
  }
  constexpr float kSpecial[] = {std::numeric_limits<float>::quiet_NaN(), std::numeric_limits<float>::infinity(),
                                -std::numeric_limits<float>::infinity(), 1e30f, -1e30f, 0.0f, 1e-30f, 128.0f};
  for (std::size_t i = 0; i < m.floats.size(); ++i)
    m.floats[i] = i % 61 < 8 && i >= 256 ? kSpecial[i % 61] : float(int(i % 37) - 18) / 4.0f;
  constexpr GLint kSpecialInts[] = {0, -1, 31, 32, 33, std::numeric_limits<GLint>::min(),
                                    std::numeric_limits<GLint>::max(), 1 << 30};
  for (std::size_t i = 0; i < m.ints.size(); ++i) m.ints[i] = i % 5 == 0 ? kSpecialInts[(i / 5) % 8] : GLint(i % 9) - 1;
}

GLint integer(GLenum pname) {
  GLint v[4] = {};
  CALL(glGetIntegerv, pname, v);
  return v[0];
}

// A name: one the harness generated (most of the time), 0, or an arbitrary small number.
GLuint pickName(Reader& in, const ClientMemory& m) {
  const std::uint8_t s = in.byte();
  if (s < 200) return m.names[s % m.names.size()];
  if (s < 220) return 0;
  return GLuint(s - 215);
}

// Keeps a generated name in the slot the next byte picks (the byte is read even when there is no
// name, so that an input means the same on a library that lacks the call).
void remember(ClientMemory& m, Reader& in, GLuint name) {
  const std::size_t slot = in.byte() % m.names.size();
  if (name) m.names[slot] = name;
}

// An offset into a bound buffer object: small, or hostile (past any buffer, negative, huge).
GLintptr bufferOffset(Reader& in) {
  const std::uint8_t s = in.byte();
  if (s < 200) return GLintptr(s) * 4;
  constexpr GLintptr kHostile[] = {-1, -4096, 1 << 20, GLintptr(1) << 40, std::numeric_limits<GLintptr>::max(),
                                   std::numeric_limits<GLintptr>::min(), 4097, 3};
  return kHostile[s % 8];
}

// A size for data the harness provides (<= kMaxClientBytes), or one no buffer can satisfy.
GLsizeiptr clientSize(Reader& in) {
  const std::uint8_t s = in.byte();
  if (s < 230) return GLsizeiptr(in.byte() | (in.byte() << 8)) % GLsizeiptr(kMaxClientBytes + 1);
  constexpr GLsizeiptr kHostile[] = {-1, -(GLsizeiptr(1) << 40), GLsizeiptr(1) << 40,
                                     std::numeric_limits<GLsizeiptr>::max(), std::numeric_limits<GLsizeiptr>::min()};
  return kHostile[s % 5];
}

// Generic attribute arrays the program did not point at client memory are pointed there before
// every draw (a draw reading an array through a null or stale client pointer is the caller's bug,
// not the library's). Returns whether any enabled array reads client memory.
bool validateClientArrays(ClientMemory& m) {
  if (!gl.glGetVertexAttribiv || !gl.glGetVertexAttribPointerv || !gl.glVertexAttribPointer) return true;
  bool anyClient = false;
  const GLint arrayBuffer = integer(GL_ARRAY_BUFFER_BINDING);
  for (GLuint i = 0; i < kAttributes; ++i) {
    GLint enabled = 0, buffer = 0;
    gl.glGetVertexAttribiv(i, GL_VERTEX_ATTRIB_ARRAY_ENABLED, &enabled);
    gl.glGetVertexAttribiv(i, GL_VERTEX_ATTRIB_ARRAY_BUFFER_BINDING, &buffer);
    void* pointer = nullptr;
    gl.glGetVertexAttribPointerv(i, GL_VERTEX_ATTRIB_ARRAY_POINTER, &pointer);
    const auto* p = static_cast<const std::uint8_t*>(pointer);
    const bool inClient = p >= m.arrays.data() && p < m.arrays.data() + 256;
    if (enabled && buffer == 0 && !inClient) {
      CALL(glBindBuffer, GL_ARRAY_BUFFER, 0);
      gl.glVertexAttribPointer(i, 4, GL_FLOAT, GL_FALSE, 0, m.arrays.data());
      CALL(glBindBuffer, GL_ARRAY_BUFFER, GLuint(arrayBuffer));
    }
    anyClient |= enabled && buffer == 0;
  }
  (void)gl.glGetError();
  return anyClient;
}

// The index pointer of an element draw: client indices when no element buffer is bound, else
// an offset into it (small or hostile).
const void* indexPointer(Reader& in, ClientMemory& m) {
  if (integer(GL_ELEMENT_ARRAY_BUFFER_BINDING) == 0) return m.indices.data() + 4 * (in.byte() % 16);
  return reinterpret_cast<const void*>(bufferOffset(in));
}

// An image pointer: client pixels when no unpack buffer is bound, else an offset.
const void* unpackPointer(Reader& in, ClientMemory& m, GLenum binding) {
  if (integer(binding) == 0) return in.byte() % 8 == 0 ? nullptr : m.pixels.data();
  return reinterpret_cast<const void*>(bufferOffset(in));
}

void shaderOps(Reader& in, ClientMemory& m, int op) {
  switch (op) {
    case 0: {  // a whole program from a recipe, linked and used
      const ProgramRecipe& r = kPrograms[in.byte() % (sizeof(kPrograms) / sizeof(kPrograms[0]))];
      if (!gl.glCreateProgram || !gl.glCreateShader) return;
      const GLuint program = gl.glCreateProgram();
      for (int s : r.stages) {
        if (s < 0) break;
        const GLuint shader = gl.glCreateShader(kStageOf[s]);
        CALL(glShaderSource, shader, 1, &kSources[s], nullptr);
        CALL(glCompileShader, shader);
        CALL(glAttachShader, program, shader);
        CALL(glDeleteShader, shader);
      }
      if (in.byte() % 4 == 0) CALL(glBindAttribLocation, program, GLuint(in.byte() % 20), "pos");
      if (in.byte() % 4 == 0) CALL(glBindFragDataLocation, program, GLuint(in.byte() % 10), "o1");
      if (in.byte() % 2 == 0) {  // transform feedback varyings, mostly ones the program has
        const char* names[16];  // the hostile count below reads at most 15
        const int count = in.byte() % 9;
        for (int i = 0; i < 16; ++i) names[i] = i < count ? kFeedbackNames[in.byte() % kFeedbackNameCount] : kFeedbackNames[0];
        const GLenum mode = in.byte() % 2 ? GL_INTERLEAVED_ATTRIBS : GL_SEPARATE_ATTRIBS;
        CALL(glTransformFeedbackVaryings, program, in.byte() % 8 == 0 ? in.anyInt() % 16 : count, names, mode);
      }
      CALL(glLinkProgram, program);
      CALL(glUseProgram, program);
      remember(m, in, program);
      break;
    }
    case 1: {  // one shader, maybe damaged, of any (or a wrong) type
      const int s = in.byte() % kSourceCount;
      GLenum type = in.byte() % 4 == 0 ? in.enumeration() : kStageOf[s];
      if (!gl.glCreateShader) return;
      const GLuint shader = gl.glCreateShader(type);
      m.mutated = kSources[s];
      for (int n = in.byte() % 5; n > 0 && !m.mutated.empty(); --n) {
        const std::size_t at = (in.byte() | (in.byte() << 8)) % m.mutated.size();
        switch (in.byte() % 4) {
          case 0: m.mutated[at] = char(in.byte()); break;
          case 1: m.mutated.resize(at); break;
          case 2: m.mutated.insert(at, std::string_view(kSources[in.byte() % kSourceCount]).substr(0, in.byte())); break;
          default: m.mutated.erase(at, in.byte()); break;
        }
      }
      const char* strings[2] = {m.mutated.c_str(), kSources[in.byte() % kSourceCount]};
      GLint lengths[2] = {in.byte() % 3 == 0 ? -1 : GLint(m.mutated.size()), -1};
      const GLsizei count = in.byte() % 4 == 0 ? GLsizei(in.byte() % 4) - 1 : 1;  // -1, 0, 1, 2
      CALL(glShaderSource, shader, count, strings, in.byte() % 2 ? lengths : nullptr);
      CALL(glCompileShader, shader);
      GLuint program = pickName(in, m);
      CALL(glAttachShader, program, shader);
      if (in.byte() % 2) CALL(glLinkProgram, program);
      CALL(glDeleteShader, shader);
      remember(m, in, shader);
      break;
    }
    case 2: {
      GLuint program = pickName(in, m);
      switch (in.byte() % 6) {
        case 0: CALL(glUseProgram, program); break;
        case 1: CALL(glLinkProgram, program); break;
        case 2: CALL(glValidateProgram, program); break;
        case 3: CALL(glDeleteProgram, program); break;
        case 4: CALL(glDetachShader, program, pickName(in, m)); break;
        default: CALL(glPatchParameteri, in.enumeration(), in.anyInt()); break;
      }
      break;
    }
    case 3: {  // queries into client memory of any length the harness allows
      GLuint object = pickName(in, m);
      const GLsizei bufSize = in.byte() % 4 == 0 ? GLsizei(in.byte() % 3) - 1 : GLsizei(in.byte() % 2 ? 4096 : 7);
      GLsizei length = 0;
      GLint size = 0;
      GLenum type = 0;
      switch (in.byte() % 9) {
        case 0: CALL(glGetShaderiv, object, in.enumeration(), m.ints.data()); break;
        case 1: CALL(glGetProgramiv, object, in.enumeration(), m.ints.data()); break;
        case 2: CALL(glGetShaderInfoLog, object, bufSize, &length, m.text.data()); break;
        case 3: CALL(glGetProgramInfoLog, object, bufSize, &length, m.text.data()); break;
        case 4: CALL(glGetActiveUniform, object, GLuint(in.anyInt()), bufSize, &length, &size, &type, m.text.data()); break;
        case 5: CALL(glGetActiveAttrib, object, GLuint(in.anyInt()), bufSize, &length, &size, &type, m.text.data()); break;
        case 6: CALL(glGetUniformfv, object, in.anyInt(), m.floats.data() + 512); break;
        case 7: CALL(glGetUniformiv, object, in.anyInt(), m.ints.data()); break;
        default: CALL(glGetActiveUniformBlockiv, object, GLuint(in.anyInt()), in.enumeration(), m.ints.data()); break;
      }
      if (gl.glGetUniformLocation) (void)gl.glGetUniformLocation(object, in.byte() % 2 ? "arr[3]" : "scene.mvp");
      if (gl.glGetAttribLocation) (void)gl.glGetAttribLocation(object, "pos");
      if (gl.glGetUniformBlockIndex) (void)gl.glGetUniformBlockIndex(object, "Scene");
      if (gl.glGetFragDataLocation) (void)gl.glGetFragDataLocation(object, "o1");
      CALL(glUniformBlockBinding, object, GLuint(in.anyInt()), GLuint(in.anyInt()));
      break;
    }
    default: {  // uniforms of the current program: small locations (mostly real ones) or any
      const GLint location = in.byte() % 4 == 0 ? in.anyInt() : GLint(in.byte() % 24) - 1;
      const GLsizei count = GLsizei(in.byte() % 33) - 1;  // at most 31 mat4s from 512 floats
      const GLfloat* f = m.floats.data() + in.byte() % 512;
      const GLint* i = m.ints.data() + in.byte() % 512;
      const GLboolean transpose = in.byte() % 8 == 0;
      switch (in.byte() % 14) {
        case 0: CALL(glUniform1fv, location, count, f); break;
        case 1: CALL(glUniform2fv, location, count, f); break;
        case 2: CALL(glUniform3fv, location, count, f); break;
        case 3: CALL(glUniform4fv, location, count, f); break;
        case 4: CALL(glUniform1iv, location, count, i); break;
        case 5: CALL(glUniform2iv, location, count, i); break;
        case 6: CALL(glUniform4iv, location, count, i); break;
        case 7: CALL(glUniform1uiv, location, count, reinterpret_cast<const GLuint*>(i)); break;
        case 8: CALL(glUniform4uiv, location, count, reinterpret_cast<const GLuint*>(i)); break;
        case 9: CALL(glUniformMatrix3fv, location, count, transpose, f); break;
        case 10: CALL(glUniformMatrix4fv, location, count, transpose, f); break;
        case 11: CALL(glUniformMatrix2x3fv, location, count, transpose, f); break;
        case 12: CALL(glUniform1i, location, in.anyInt()); break;
        default: CALL(glUniform1f, location, in.anyFloat()); break;
      }
      break;
    }
  }
}

void bufferOps(Reader& in, ClientMemory& m, int op) {
  const GLenum target = in.enumeration();
  switch (op) {
    case 0: {
      GLuint name = 0;
      CALL(glGenBuffers, 1, &name);
      CALL(glBindBuffer, target, name);
      remember(m, in, name);
      break;
    }
    case 1: CALL(glBindBuffer, target, pickName(in, m)); break;
    case 2: {
      const GLsizeiptr size = clientSize(in);
      // Large stores come without data (the harness has only kMaxClientBytes to give).
      const std::uint8_t s = in.byte();
      if (s < 16) {
        CALL(glBufferData, target, GLsizeiptr(1) << (10 + s % 11), nullptr, in.enumeration());  // 1 KB .. 1 MB
      } else {
        CALL(glBufferData, target, size, s % 8 == 0 ? nullptr : m.arrays.data(), in.enumeration());
      }
      break;
    }
    case 3: CALL(glBufferSubData, target, bufferOffset(in), clientSize(in), m.arrays.data()); break;
    case 4: CALL(glGetBufferSubData, target, bufferOffset(in), clientSize(in), m.pixels.data()); break;
    case 5: {  // map, write through the mapping as far as the library says it reaches, unmap
      void* p = nullptr;
      GLsizeiptr length = 0;
      if (in.byte() % 2) {
        if (gl.glMapBuffer) p = gl.glMapBuffer(target, in.enumeration());
        GLint size = 0;
        CALL(glGetBufferParameteriv, target, GL_BUFFER_SIZE, &size);
        length = size;
      } else {
        const GLintptr offset = bufferOffset(in);
        length = clientSize(in);
        const GLbitfield access = GLbitfield(in.byte()) | (in.byte() % 8 == 0 ? GLbitfield(in.u32()) : 0);
        if (gl.glMapBufferRange) p = gl.glMapBufferRange(target, offset, length, access);
        if (p) CALL(glFlushMappedBufferRange, target, bufferOffset(in), clientSize(in));
      }
      if (p && length > 0) {
        auto* bytes = static_cast<std::uint8_t*>(p);
        const std::size_t n = std::size_t(length);
        std::memset(bytes, in.byte(), std::min(n, kMaxClientBytes));
        bytes[n - 1] = in.byte();
      }
      if (in.byte() % 8 && gl.glUnmapBuffer) (void)gl.glUnmapBuffer(target);
      break;
    }
    case 6:
      CALL(glCopyBufferSubData, target, in.enumeration(), bufferOffset(in), bufferOffset(in), clientSize(in));
      break;
    case 9: {  // immutable storage (GL 4.4), any flags
      const std::uint8_t s = in.byte();
      const GLbitfield flags = GLbitfield(in.byte()) | (GLbitfield(in.byte()) << 8) | (s % 16 == 0 ? GLbitfield(in.u32()) : 0);
      if (s % 2) CALL(glBufferStorage, target, clientSize(in), s % 4 == 1 ? nullptr : m.arrays.data(), flags);
      else CALL(glNamedBufferStorage, pickName(in, m), clientSize(in), s % 4 == 0 ? nullptr : m.arrays.data(), flags);
      break;
    }
    case 10: {  // direct state access (GL 4.5) on any name
      const GLuint name = pickName(in, m);
      switch (in.byte() % 8) {
        case 0: {
          GLuint created = 0;
          CALL(glCreateBuffers, 1, &created);
          remember(m, in, created);
          break;
        }
        case 1: CALL(glNamedBufferData, name, clientSize(in), in.byte() % 2 ? nullptr : m.arrays.data(), in.enumeration()); break;
        case 2: CALL(glNamedBufferSubData, name, bufferOffset(in), clientSize(in), m.arrays.data()); break;
        case 3: CALL(glGetNamedBufferSubData, name, bufferOffset(in), clientSize(in), m.pixels.data()); break;
        case 4: CALL(glCopyNamedBufferSubData, name, pickName(in, m), bufferOffset(in), bufferOffset(in), clientSize(in)); break;
        case 5: {  // map, write through the mapping as far as it reaches, unmap
          const GLsizeiptr length = clientSize(in);
          void* p = gl.glMapNamedBufferRange ? gl.glMapNamedBufferRange(name, bufferOffset(in), length, GLbitfield(in.byte()) | GLbitfield(in.byte()) << 8) : nullptr;
          if (p && length > 0) std::memset(p, in.byte(), std::min(std::size_t(length), kMaxClientBytes));
          if (in.byte() % 4 && gl.glUnmapNamedBuffer) (void)gl.glUnmapNamedBuffer(name);
          break;
        }
        case 6: CALL(glGetNamedBufferParameteriv, name, in.enumeration(), m.ints.data()); break;
        default: CALL(glInvalidateBufferSubData, name, bufferOffset(in), clientSize(in)); break;
      }
      break;
    }
    case 11: {  // debug output (GL 4.3): messages, filters, groups, labels; lengths within the harness's text
      const GLsizei length = GLsizei(in.byte() % 8 == 0 ? -1 : in.anyInt() % GLint(m.text.size()));
      const char* text = m.text.data();
      m.text.back() = '\0';
      switch (in.byte() % 10) {
        case 0: CALL(glEnable, in.byte() % 2 ? GL_DEBUG_OUTPUT : GL_DEBUG_OUTPUT_SYNCHRONOUS); break;
        case 1: CALL(glDebugMessageInsert, in.enumeration(), in.enumeration(), in.u32(), in.enumeration(), length, text); break;
        case 2: {
          const GLsizei count = GLsizei(in.anyInt() % GLint(m.ints.size()));
          CALL(glDebugMessageControl, in.enumeration(), in.enumeration(), in.enumeration(), count,
               reinterpret_cast<const GLuint*>(m.ints.data()), GLboolean(in.byte() % 2));
          break;
        }
        case 3: {
          const GLsizei bufSize = GLsizei(in.anyInt() % GLint(m.text.size() + 1));
          CALL(glGetDebugMessageLog, GLuint(in.byte() % 32), bufSize, reinterpret_cast<GLenum*>(m.ints.data()),
               reinterpret_cast<GLenum*>(m.ints.data() + 32), reinterpret_cast<GLuint*>(m.ints.data() + 64),
               reinterpret_cast<GLenum*>(m.ints.data() + 96), m.ints.data() + 128, in.byte() % 4 ? m.text.data() : nullptr);
          break;
        }
        case 4: CALL(glPushDebugGroup, in.enumeration(), in.u32(), length, text); break;
        case 5: CALL(glPopDebugGroup); break;
        case 6: CALL(glObjectLabel, in.enumeration(), pickName(in, m), length, in.byte() % 4 ? text : nullptr); break;
        case 7: {
          GLsizei written = 0;
          CALL(glGetObjectLabel, in.enumeration(), pickName(in, m), GLsizei(in.anyInt() % GLint(m.text.size() + 1)),
               &written, in.byte() % 4 ? m.text.data() : nullptr);
          break;
        }
        case 8: CALL(glObjectPtrLabel, m.syncs[in.byte() % m.syncs.size()], length, text); break;
        default: {  // uniforms of a program that need not be current (GL 4.1)
          const GLsizei count = GLsizei(in.anyInt() % 64);
          if (in.byte() % 2) CALL(glProgramUniform4fv, pickName(in, m), in.anyInt() % 64, count, m.floats.data());
          else if (in.byte() % 2) CALL(glProgramUniformMatrix4fv, pickName(in, m), in.anyInt() % 64, count, GLboolean(in.byte() % 2), m.floats.data());
          else CALL(glProgramUniform1i, pickName(in, m), in.anyInt() % 64, in.anyInt());
        }
      }
      break;
    }
    case 7:
      if (in.byte() % 2)
        CALL(glBindBufferBase, target, GLuint(in.anyInt()), pickName(in, m));
      else
        CALL(glBindBufferRange, target, GLuint(in.anyInt()), pickName(in, m), bufferOffset(in), clientSize(in));
      break;
    default: {
      GLuint name = pickName(in, m);
      CALL(glDeleteBuffers, 1, &name);
      break;
    }
  }
}

void attributeOps(Reader& in, ClientMemory& m, int op) {
  const GLuint index = in.byte() % 4 == 0 ? GLuint(in.anyInt()) : GLuint(in.byte() % (kAttributes + 1));
  switch (op) {
    case 0: {
      GLuint vao = 0;
      CALL(glGenVertexArrays, 1, &vao);
      CALL(glBindVertexArray, vao);
      remember(m, in, vao);
      break;
    }
    case 1: CALL(glBindVertexArray, pickName(in, m)); break;
    case 2:
    case 3: {
      const GLint size = GLint(in.byte() % 6);
      const GLenum type = in.enumeration();
      const GLsizei stride = in.byte() % 16 == 0 ? -GLsizei(in.byte()) : GLsizei(in.byte());
      const bool client = integer(GL_ARRAY_BUFFER_BINDING) == 0;
      const void* pointer = client ? static_cast<const void*>(m.arrays.data() + in.byte())
                                   : reinterpret_cast<const void*>(bufferOffset(in));
      if (op == 2)
        CALL(glVertexAttribPointer, index, size, type, in.byte() % 2, stride, pointer);
      else
        CALL(glVertexAttribIPointer, index, size, type, stride, pointer);
      break;
    }
    case 4: CALL(glEnableVertexAttribArray, index); break;
    case 5: CALL(glDisableVertexAttribArray, index); break;
    case 6: CALL(glVertexAttribDivisor, index, GLuint(in.byte() % 4 == 0 ? in.anyInt() : in.byte() % 4)); break;
    default:
      if (in.byte() % 2)
        CALL(glVertexAttrib4fv, index, m.floats.data() + in.byte() % 512);
      else
        CALL(glVertexAttribI4i, index, in.anyInt(), in.anyInt(), in.anyInt(), in.anyInt());
      break;
  }
}

void drawOps(Reader& in, ClientMemory& m, int op) {
  const bool clientArrays = validateClientArrays(m);
  // Indices from a buffer object are arbitrary bytes: fine for arrays in buffer objects (the
  // library must bound its reads), the caller's bug for client arrays.
  const bool elementDraw = op >= 1 && op != 2 && op != 7;
  if (elementDraw && clientArrays && integer(GL_ELEMENT_ARRAY_BUFFER_BINDING) != 0) return;
  const GLenum mode = in.byte() % 2 ? GLenum(in.byte() % 15) : in.enumeration();  // GL_POINTS .. GL_PATCHES
  const GLsizei count = in.arrayCount();
  const GLsizei instances = in.byte() % 8 == 0 ? GLsizei(in.anyInt() % 65) : GLsizei(in.byte() % 5);
  const GLint baseVertex = clientArrays ? GLint(in.byte()) : in.anyInt();  // client arrays: 256 spare vertices
  const GLenum type = in.byte() % 4 ? GLenum(GL_UNSIGNED_BYTE + 2 * (in.byte() % 3)) : in.enumeration();
  switch (op) {
    case 0: CALL(glDrawArrays, mode, in.arrayCount(), count); break;
    case 1: CALL(glDrawElements, mode, count, type, indexPointer(in, m)); break;
    case 2: CALL(glDrawArraysInstanced, mode, in.arrayCount(), count, instances); break;
    case 3: CALL(glDrawElementsInstanced, mode, count, type, indexPointer(in, m), instances); break;
    case 4: CALL(glDrawElementsBaseVertex, mode, count, type, indexPointer(in, m), baseVertex); break;
    case 5:
      CALL(glDrawElementsInstancedBaseVertex, mode, count, type, indexPointer(in, m), instances, baseVertex);
      break;
    case 6: {
      const GLuint start = GLuint(in.anyInt()), end = GLuint(in.anyInt());
      CALL(glDrawRangeElements, mode, start, end, count, type, indexPointer(in, m));
      break;
    }
    default: {
      GLint firsts[4] = {in.arrayCount(), in.arrayCount(), 0, 3};
      GLsizei counts[4] = {count, in.arrayCount(), 3, in.arrayCount()};
      CALL(glMultiDrawArrays, mode, firsts, counts, GLsizei(in.byte() % 6) - 1);
      break;
    }
  }
}

// Pixel commands through a bound pixel pack / unpack buffer at small or hostile offsets, with
// random pixel store modes set for this call only: every other pixel call keeps the default
// modes, so the client images the harness passes elsewhere stay large enough.
void pixelBufferOps(Reader& in, ClientMemory& m) {
  const bool pack = in.byte() % 2;
  const GLenum binding = pack ? GL_PIXEL_PACK_BUFFER_BINDING : GL_PIXEL_UNPACK_BUFFER_BINDING;
  if (integer(binding) == 0) CALL(glBindBuffer, pack ? GL_PIXEL_PACK_BUFFER : GL_PIXEL_UNPACK_BUFFER, pickName(in, m));
  if (integer(binding) == 0) return;
  constexpr GLenum kPackModes[] = {GL_PACK_ROW_LENGTH, GL_PACK_SKIP_ROWS, GL_PACK_SKIP_PIXELS, GL_PACK_ALIGNMENT,
                                   GL_PACK_IMAGE_HEIGHT, GL_PACK_SKIP_IMAGES, GL_PACK_LSB_FIRST, GL_PACK_SWAP_BYTES};
  constexpr GLenum kUnpackModes[] = {GL_UNPACK_ROW_LENGTH, GL_UNPACK_SKIP_ROWS, GL_UNPACK_SKIP_PIXELS,
                                     GL_UNPACK_ALIGNMENT, GL_UNPACK_IMAGE_HEIGHT, GL_UNPACK_SKIP_IMAGES,
                                     GL_UNPACK_LSB_FIRST, GL_UNPACK_SWAP_BYTES};
  const GLenum* modes = pack ? kPackModes : kUnpackModes;
  for (int i = 0, n = in.byte() % 4; i < n; ++i)
    CALL(glPixelStorei, modes[in.byte() % 8], in.byte() % 8 == 0 ? in.anyInt() : GLint(in.byte() % 70));
  void* offset = reinterpret_cast<void*>(bufferOffset(in));
  const GLsizei w = in.side(), h = in.side(), d = GLsizei(in.byte() % 6) - 1;
  const GLenum target = in.enumeration(), format = in.enumeration(), type = in.enumeration();
  const GLint level = in.byte() % 3;
  const GLenum map = GLenum(GL_PIXEL_MAP_I_TO_I + in.byte() % 11);
  const GLsizei mapSize = in.byte() % 8 == 0 ? in.anyInt() : GLsizei(in.byte() % 70);
  if (pack) {
    switch (in.byte() % 6) {
      case 0: CALL(glReadPixels, GLint(in.byte() % 70), GLint(in.byte() % 70), w, h, format, type, offset); break;
      case 1: CALL(glGetTexImage, target, level, format, type, offset); break;
      case 2: CALL(glGetPolygonStipple, static_cast<GLubyte*>(offset)); break;
      case 3: CALL(glGetPixelMapfv, map, static_cast<GLfloat*>(offset)); break;
      case 4:
        if (in.byte() % 2)
          CALL(glGetPixelMapuiv, map, static_cast<GLuint*>(offset));
        else
          CALL(glGetPixelMapusv, map, static_cast<GLushort*>(offset));
        break;
      default: CALL(glGetCompressedTexImage, target, level, offset); break;
    }
  } else {
    switch (in.byte() % 10) {
      case 0: CALL(glTexImage1D, target, level, GLint(in.enumeration()), w, 0, format, type, offset); break;
      case 1: CALL(glTexImage2D, target, level, GLint(in.enumeration()), w, h, 0, format, type, offset); break;
      case 2: CALL(glTexImage3D, target, level, GLint(in.enumeration()), w, h, d, 0, format, type, offset); break;
      case 3: CALL(glTexSubImage1D, target, level, in.anyInt(), w, format, type, offset); break;
      case 4: CALL(glTexSubImage3D, target, level, 0, 0, 0, w, h, d, format, type, offset); break;
      case 5:
        CALL(glWindowPos2i, GLint(in.byte() % 70) - 3, GLint(in.byte() % 70) - 3);
        CALL(glDrawPixels, w, h, format, type, offset);
        break;
      case 6: CALL(glBitmap, w, h, in.anyFloat(), in.anyFloat(), in.anyFloat(), in.anyFloat(), static_cast<GLubyte*>(offset)); break;
      case 7: CALL(glPolygonStipple, static_cast<GLubyte*>(offset)); break;
      case 8:
        switch (in.byte() % 3) {
          case 0: CALL(glPixelMapfv, map, mapSize, static_cast<GLfloat*>(offset)); break;
          case 1: CALL(glPixelMapuiv, map, mapSize, static_cast<GLuint*>(offset)); break;
          default: CALL(glPixelMapusv, map, mapSize, static_cast<GLushort*>(offset)); break;
        }
        break;
      default: CALL(glCompressedTexImage2D, target, level, in.enumeration(), w, h, 0, GLsizei(in.byte()) * 16, offset); break;
    }
  }
  for (const GLenum mode : pack ? kPackModes : kUnpackModes)
    CALL(glPixelStorei, mode, mode == GL_PACK_ALIGNMENT || mode == GL_UNPACK_ALIGNMENT ? 4 : 0);
}

void textureOps(Reader& in, ClientMemory& m, int op) {
  const GLenum target = in.enumeration();
  switch (op) {
    case 0: {
      GLuint name = 0;
      CALL(glGenTextures, 1, &name);
      CALL(glBindTexture, target, name);
      remember(m, in, name);
      break;
    }
    case 1: {
      const GLint level = in.byte() % 8 == 0 ? in.anyInt() : in.byte() % 4;
      const GLint internal = GLint(in.enumeration());
      const GLsizei w = in.side(), h = in.side();
      const GLenum format = in.enumeration(), type = in.enumeration();
      CALL(glTexImage2D, target, level, internal, w, h, 0, format, type,
           unpackPointer(in, m, GL_PIXEL_UNPACK_BUFFER_BINDING));
      break;
    }
    case 2: {
      const GLint internal = GLint(in.enumeration());
      const GLsizei w = in.side(), h = in.side(), d = GLsizei(in.byte() % 10) - 1;
      const GLenum format = in.enumeration(), type = in.enumeration();
      CALL(glTexImage3D, target, in.byte() % 3, internal, w, h, d, 0, format, type,
           unpackPointer(in, m, GL_PIXEL_UNPACK_BUFFER_BINDING));
      break;
    }
    case 3: {
      const GLint x = in.anyInt(), y = in.anyInt();
      const GLsizei w = in.side(), h = in.side();
      const GLenum format = in.enumeration(), type = in.enumeration();
      CALL(glTexSubImage2D, target, in.byte() % 3, x, y, w, h, format, type,
           unpackPointer(in, m, GL_PIXEL_UNPACK_BUFFER_BINDING));
      break;
    }
    case 4:
      if (in.byte() % 2)
        CALL(glTexParameteri, target, in.enumeration(), in.byte() % 2 ? GLint(in.enumeration()) : in.anyInt());
      else
        CALL(glTexParameterfv, target, in.enumeration(), m.floats.data() + in.byte() % 512);
      break;
    case 5:
      CALL(glGenerateMipmap, target);
      CALL(glGenerateMipmapEXT, in.enumeration());
      break;
    case 6:
      // Buffer textures, array / rectangle uploads, layer copies and level queries (the GL 3.x
      // targets: texture_buffer.cpp, texture.cpp).
      switch (in.byte() % 7) {
        case 0: CALL(glTexBuffer, target, in.enumeration(), pickName(in, m)); break;
        case 1: CALL(glTexBufferRange, target, in.enumeration(), pickName(in, m), in.anyInt(), in.anyInt()); break;
        case 2: {
          const GLint x = in.anyInt(), y = in.anyInt(), z = in.byte() % 8 == 0 ? in.anyInt() : in.byte() % 5;
          const GLsizei w = in.side(), h = in.side(), d = GLsizei(in.byte() % 6) - 1;
          const GLenum format = in.enumeration(), type = in.enumeration();
          CALL(glTexSubImage3D, target, in.byte() % 3, x, y, z, w, h, d, format, type,
               unpackPointer(in, m, GL_PIXEL_UNPACK_BUFFER_BINDING));
          break;
        }
        case 3:
          CALL(glTexStorage3D, target, GLsizei(in.byte() % 9) - 1, in.enumeration(), in.side(), in.side(),
               GLsizei(in.byte() % 9) - 1);
          break;
        case 4:
          CALL(glCopyTexSubImage3D, target, in.byte() % 3, in.anyInt() % 64, in.anyInt() % 64,
               in.byte() % 8 == 0 ? in.anyInt() : in.byte() % 5, in.anyInt() % 200, in.anyInt() % 200, in.side(), in.side());
          break;
        case 5: {
          GLint v[4] = {};
          CALL(glGetTexLevelParameteriv, target, in.byte() % 8 == 0 ? in.anyInt() : in.byte() % 3, in.enumeration(), v);
          break;
        }
        default:
          CALL(glFramebufferTexture3D, in.enumeration(), in.enumeration(), target, pickName(in, m), in.byte() % 3,
               in.byte() % 8 == 0 ? in.anyInt() : in.byte() % 5);
          break;
      }
      break;
    case 7: CALL(glTexStorage2D, target, GLsizei(in.byte() % 9) - 1, in.enumeration(), in.side(), in.side()); break;
    case 8: CALL(glActiveTexture, in.byte() % 2 ? GLenum(GL_TEXTURE0 + in.byte() % 18) : in.enumeration()); break;
    case 9: {
      GLuint name = 0;
      switch (in.byte() % 4) {
        case 0:
          CALL(glGenSamplers, 1, &name);
          remember(m, in, name);
          break;
        case 1: CALL(glBindSampler, GLuint(in.byte() % 18), pickName(in, m)); break;
        case 2: CALL(glSamplerParameteri, pickName(in, m), in.enumeration(), GLint(in.enumeration())); break;
        default: CALL(glSamplerParameterf, pickName(in, m), in.enumeration(), in.anyFloat()); break;
      }
      break;
    }
    case 11: pixelBufferOps(in, m); break;
    default: {
      GLuint name = pickName(in, m);
      if (in.byte() % 2)
        CALL(glDeleteTextures, 1, &name);
      else
        CALL(glDeleteSamplers, 1, &name);
      break;
    }
  }
}

void framebufferOps(Reader& in, ClientMemory& m, int op) {
  const GLenum target = in.enumeration();
  const bool ext = in.byte() % 4 == 0;
  switch (op) {
    case 0: {
      GLuint name = 0;
      if (ext) {
        CALL(glGenFramebuffersEXT, 1, &name);
        CALL(glBindFramebufferEXT, target, name);
      } else {
        CALL(glGenFramebuffers, 1, &name);
        CALL(glBindFramebuffer, target, name);
      }
      remember(m, in, name);
      break;
    }
    case 1: CALL(glBindFramebuffer, target, pickName(in, m)); break;
    case 2: {
      const GLenum attachment = in.enumeration(), texTarget = in.enumeration();
      const GLuint texture = pickName(in, m);
      const GLint level = in.byte() % 8 == 0 ? in.anyInt() : in.byte() % 3;
      if (in.byte() % 3 == 0)
        CALL(glFramebufferTextureLayer, target, attachment, texture, level, in.byte() % 8 == 0 ? in.anyInt() : in.byte() % 4);
      else if (ext)
        CALL(glFramebufferTexture2DEXT, target, attachment, texTarget, texture, level);
      else
        CALL(glFramebufferTexture2D, target, attachment, texTarget, texture, level);
      break;
    }
    case 3: {
      GLuint name = 0;
      if (in.byte() % 2) {
        if (ext) {
          CALL(glGenRenderbuffersEXT, 1, &name);
          CALL(glBindRenderbufferEXT, GL_RENDERBUFFER, name);
        } else {
          CALL(glGenRenderbuffers, 1, &name);
          CALL(glBindRenderbuffer, GL_RENDERBUFFER, name);
        }
        remember(m, in, name);
      }
      const GLenum format = in.enumeration();
      const GLsizei w = in.byte() % 8 == 0 ? in.size() : in.side(), h = in.side();
      if (in.byte() % 3 == 0)
        CALL(glRenderbufferStorageMultisample, GL_RENDERBUFFER, in.byte() % 8 == 0 ? in.anyInt() : in.byte() % 9,
             format, w, h);
      else if (ext)
        CALL(glRenderbufferStorageEXT, GL_RENDERBUFFER, format, w, h);
      else
        CALL(glRenderbufferStorage, GL_RENDERBUFFER, format, w, h);
      break;
    }
    case 4:
      if (ext)
        CALL(glFramebufferRenderbufferEXT, target, in.enumeration(), GL_RENDERBUFFER, pickName(in, m));
      else
        CALL(glFramebufferRenderbuffer, target, in.enumeration(), in.enumeration(), pickName(in, m));
      if (gl.glCheckFramebufferStatus) (void)gl.glCheckFramebufferStatus(in.enumeration());
      if (gl.glCheckFramebufferStatusEXT) (void)gl.glCheckFramebufferStatusEXT(in.enumeration());
      break;
    case 5: {  // coordinates anywhere, including INT_MIN..INT_MAX (the library must clip, not loop)
      GLint c[8];
      for (GLint& v : c) v = in.byte() % 3 == 0 ? in.anyInt() : GLint(in.byte() % (kMaxSide + 8)) - 4;
      CALL(glBlitFramebuffer, c[0], c[1], c[2], c[3], c[4], c[5], c[6], c[7], GLbitfield(in.anyInt()), in.enumeration());
      break;
    }
    case 6: {
      GLenum buffers[16];
      for (GLenum& b : buffers) b = in.enumeration();
      switch (in.byte() % 3) {
        case 0: CALL(glDrawBuffers, GLsizei(in.byte() % 18) - 1, buffers); break;
        case 1: CALL(glReadBuffer, buffers[0]); break;
        default: CALL(glDrawBuffer, buffers[0]); break;
      }
      break;
    }
    case 7: {
      const GLenum buffer = in.enumeration();
      const GLint drawBuffer = in.byte() % 4 == 0 ? in.anyInt() : in.byte() % 9;
      switch (in.byte() % 4) {
        case 0: CALL(glClearBufferfv, buffer, drawBuffer, m.floats.data() + in.byte() % 512); break;
        case 1: CALL(glClearBufferiv, buffer, drawBuffer, m.ints.data() + in.byte() % 512); break;
        case 2:
          CALL(glClearBufferuiv, buffer, drawBuffer, reinterpret_cast<const GLuint*>(m.ints.data() + in.byte() % 512));
          break;
        default: CALL(glClearBufferfi, buffer, drawBuffer, in.anyFloat(), in.anyInt()); break;
      }
      break;
    }
    case 8: {
      const GLuint index = in.byte() % 4 == 0 ? GLuint(in.anyInt()) : GLuint(in.byte() % 9);
      switch (in.byte() % 3) {
        case 0: CALL(glColorMaski, index, in.byte() & 1, in.byte() & 1, in.byte() & 1, in.byte() & 1); break;
        case 1: CALL(glEnablei, in.enumeration(), index); break;
        default: CALL(glDisablei, in.enumeration(), index); break;
      }
      break;
    }
    default: {
      GLuint name = pickName(in, m);
      if (in.byte() % 2)
        CALL(glDeleteFramebuffers, 1, &name);
      else
        CALL(glDeleteRenderbuffers, 1, &name);
      break;
    }
  }
}

void stateOps(Reader& in, ClientMemory& m, int op) {
  switch (op) {
    case 0: {
      GLuint name = 0;
      switch (in.byte() % 5) {
        case 0:
          CALL(glGenQueries, 1, &name);
          remember(m, in, name);
          break;
        case 1: CALL(glBeginQuery, in.enumeration(), pickName(in, m)); break;
        case 2: CALL(glEndQuery, in.enumeration()); break;
        case 3: CALL(glGetQueryObjectuiv, pickName(in, m), in.enumeration(), reinterpret_cast<GLuint*>(m.ints.data())); break;
        default: CALL(glQueryCounter, pickName(in, m), in.enumeration()); break;
      }
      break;
    }
    case 1:
      if (in.byte() % 2)
        CALL(glBeginConditionalRender, pickName(in, m), in.enumeration());
      else
        CALL(glEndConditionalRender);
      break;
    case 2: {  // fences: possibly deleted, or not fences at all (the library must check)
      GLsync& slot = m.syncs[in.byte() % m.syncs.size()];
      switch (in.byte() % 5) {
        case 0:
          if (gl.glFenceSync) slot = gl.glFenceSync(in.byte() % 4 ? GL_SYNC_GPU_COMMANDS_COMPLETE : in.enumeration(),
                                                    in.byte() % 4 ? 0 : GLbitfield(in.anyInt()));
          break;
        case 1:
          // At most a millisecond: a fence that never signals must not hang the harness.
          if (gl.glClientWaitSync) (void)gl.glClientWaitSync(slot, GLbitfield(in.byte() % 4), GLuint64(in.byte()) * 4000);
          break;
        case 2: CALL(glWaitSync, slot, GLbitfield(in.byte() % 2), in.byte() % 2 ? GL_TIMEOUT_IGNORED : 0); break;
        case 3: {
          GLsizei length = 0;
          CALL(glGetSynciv, slot, in.enumeration(), GLsizei(in.byte() % 6) - 1, &length, m.ints.data());
          if (gl.glIsSync) (void)gl.glIsSync(slot);
          break;
        }
        default: CALL(glDeleteSync, slot); break;
      }
      break;
    }
    case 3: {
      const GLenum pname = in.enumeration();
      const GLuint index = in.byte() % 4 == 0 ? GLuint(in.anyInt()) : GLuint(in.byte() % 9);
      switch (in.byte() % 6) {
        case 0: CALL(glGetIntegerv, pname, m.ints.data()); break;
        case 1: CALL(glGetFloatv, pname, m.floats.data() + 512); break;
        case 2: CALL(glGetInteger64v, pname, m.int64s.data()); break;
        case 3: CALL(glGetIntegeri_v, pname, index, m.ints.data()); break;
        case 4: CALL(glGetBooleani_v, pname, index, reinterpret_cast<GLboolean*>(m.text.data())); break;
        default:
          if (gl.glGetString) (void)gl.glGetString(pname);
          if (gl.glGetStringi) (void)gl.glGetStringi(pname, index);
          break;
      }
      break;
    }
    case 4: {
      const GLenum cap = in.enumeration();
      if (in.byte() % 2)
        CALL(glEnable, cap);
      else
        CALL(glDisable, cap);
      break;
    }
    case 5:
      switch (in.byte() % 9) {
        case 0: CALL(glPrimitiveRestartIndex, GLuint(in.anyInt())); break;
        case 1: CALL(glProvokingVertex, in.enumeration()); break;
        case 2: CALL(glClampColor, in.enumeration(), in.enumeration()); break;
        case 3: CALL(glBlendFuncSeparate, in.enumeration(), in.enumeration(), in.enumeration(), in.enumeration()); break;
        case 4: CALL(glBlendEquationSeparate, in.enumeration(), in.enumeration()); break;
        case 5: CALL(glStencilFuncSeparate, in.enumeration(), in.enumeration(), in.anyInt(), GLuint(in.anyInt())); break;
        case 6: CALL(glStencilOpSeparate, in.enumeration(), in.enumeration(), in.enumeration(), in.enumeration()); break;
        case 7: CALL(glPointSize, in.anyFloat()); break;
        default: CALL(glViewport, in.anyInt(), in.anyInt(), in.size(), in.size()); break;
      }
      break;
    case 6: CALL(glClear, GLbitfield(in.anyInt())); break;
    case 7: {  // transform feedback: objects, begin / pause / resume / end, draws of the capture
      const GLenum modes[] = {GL_POINTS, GL_LINES, GL_TRIANGLES, in.enumeration()};
      switch (in.byte() % 11) {
        case 0: {
          GLuint name = 0;
          CALL(glGenTransformFeedbacks, in.byte() % 8 == 0 ? -1 : 1, &name);
          remember(m, in, name);
          break;
        }
        case 1: CALL(glBindTransformFeedback, in.byte() % 8 == 0 ? in.enumeration() : GL_TRANSFORM_FEEDBACK, pickName(in, m)); break;
        case 2: {
          const GLuint name = pickName(in, m);
          CALL(glDeleteTransformFeedbacks, in.byte() % 8 == 0 ? -1 : 1, &name);
          break;
        }
        case 3: if (gl.glIsTransformFeedback) (void)gl.glIsTransformFeedback(pickName(in, m)); break;
        case 4: CALL(glBeginTransformFeedback, modes[in.byte() % 4]); break;
        case 5: CALL(glEndTransformFeedback); break;
        case 6: CALL(glPauseTransformFeedback); break;
        case 7: CALL(glResumeTransformFeedback); break;
        case 8: {
          GLsizei length = 0, size = 0;
          GLenum type = 0;
          CALL(glGetTransformFeedbackVarying, pickName(in, m), GLuint(in.byte() % 4 == 0 ? in.anyInt() : in.byte() % 8),
               GLsizei(in.byte()) - 8, &length, &size, &type, m.text.data());
          break;
        }
        case 9:
          validateClientArrays(m);
          CALL(glDrawTransformFeedbackInstanced, modes[in.byte() % 4], pickName(in, m), in.byte() % 4 == 0 ? in.anyInt() : 1 + in.byte() % 3);
          break;
        default:
          validateClientArrays(m);
          if (in.byte() % 2)
            CALL(glDrawTransformFeedback, modes[in.byte() % 4], pickName(in, m));
          else
            CALL(glDrawTransformFeedbackStream, modes[in.byte() % 4], pickName(in, m), GLuint(in.byte() % 6));
          break;
      }
      break;
    }
    default: {
      // glReadPixels into client memory, or at an offset into a bound pack buffer.
      const GLint x = in.anyInt(), y = in.anyInt();
      const GLsizei w = in.side(), h = in.side();
      const GLenum format = in.enumeration(), type = in.enumeration();
      void* pixels = integer(GL_PIXEL_PACK_BUFFER_BINDING) == 0 ? static_cast<void*>(m.pixels.data())
                                                                 : reinterpret_cast<void*>(bufferOffset(in));
      CALL(glReadPixels, x, y, w, h, format, type, pixels);
      break;
    }
  }
}

// GLINT_FUZZ_TRACE=1 prints each op's category and the error it left (to read what an input does).
const bool kTrace = std::getenv("GLINT_FUZZ_TRACE") != nullptr;

void runOp(Reader& in, ClientMemory& m) {
  const std::uint8_t op = in.byte();
  switch (op % 7) {
    case 0: shaderOps(in, m, in.byte() % 5); break;
    case 1: bufferOps(in, m, in.byte() % 12); break;
    case 2: attributeOps(in, m, in.byte() % 8); break;
    case 3: drawOps(in, m, in.byte() % 8); break;
    case 4: textureOps(in, m, in.byte() % 12); break;
    case 5: framebufferOps(in, m, in.byte() % 10); break;
    default: stateOps(in, m, in.byte() % 9); break;
  }
  const GLenum error = gl.glGetError();
  if (kTrace) std::fprintf(stderr, "op %d: error 0x%04x\n", op % 7, error);
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  void* library = glint::fuzz::openLibraryForFuzzing(GLINT_FUZZ_GL_LIBRARY, "gl_shaders_fuzzer");
#define GLINT_FUZZ_LOAD(name) gl.name = reinterpret_cast<decltype(gl.name)>(dlsym(library, #name));
  GLINT_FUZZ_GL_FUNCTIONS(GLINT_FUZZ_LOAD)
#undef GLINT_FUZZ_LOAD
  glint::fuzz::requireOsmesa(gl.OSMesaCreateContextExt && gl.OSMesaMakeCurrent && gl.OSMesaDestroyContext && gl.glGetError,
                             "gl_shaders_fuzzer");
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  Reader in(data, size, kEnums);
  const std::uint8_t config = in.byte();
  const GLint depthBits = glint::fuzz::depthBitsOf(config);
  const GLint stencilBits = glint::fuzz::stencilBitsOf(config);
  const int profile = (config >> 3) & 3;  // 0, 1: compatibility; 2: core 3.3; 3: core 4.5
  const int width = 1 + in.byte() % kMaxSide, height = 1 + in.byte() % kMaxSide;
  OSMesaContext context = nullptr;
  if (profile >= 2 && gl.OSMesaCreateContextAttribs) {
    const int attribs[] = {OSMESA_FORMAT, OSMESA_RGBA, OSMESA_DEPTH_BITS, depthBits, OSMESA_STENCIL_BITS, stencilBits,
                           OSMESA_PROFILE, OSMESA_CORE_PROFILE, OSMESA_CONTEXT_MAJOR_VERSION, profile == 2 ? 3 : 4,
                           OSMESA_CONTEXT_MINOR_VERSION, profile == 2 ? 3 : 5, 0};
    context = gl.OSMesaCreateContextAttribs(attribs, nullptr);
  } else {
    context = gl.OSMesaCreateContextExt(OSMESA_RGBA, depthBits, stencilBits, 0, nullptr);
  }
  if (context == nullptr) return 0;
  std::vector<std::uint8_t> drawable(std::size_t(width) * height * 4);  // exactly: ASan sees overruns
  if (!gl.OSMesaMakeCurrent(context, drawable.data(), GL_UNSIGNED_BYTE, width, height)) std::abort();
  ClientMemory memory;
  fill(memory);
  if (profile >= 2) {  // a core context draws nothing without a vertex array object
    GLuint vao = 0;
    CALL(glGenVertexArrays, 1, &vao);
    CALL(glBindVertexArray, vao);
  }
  (void)gl.glGetError();
  for (int op = 0; op < kMaxOps && !in.done(); ++op) runOp(in, memory);

  // The context must still be usable: unbind what would redirect the read, then draw and read.
  while (gl.glGetError() != GL_NO_ERROR) {
  }
  CALL(glEndConditionalRender);
  CALL(glEndTransformFeedback);
  CALL(glDisable, GL_RASTERIZER_DISCARD);
  CALL(glUseProgram, 0);
  CALL(glBindFramebuffer, GL_FRAMEBUFFER, 0);
  CALL(glBindFramebufferEXT, GL_FRAMEBUFFER, 0);
  CALL(glBindBuffer, GL_PIXEL_PACK_BUFFER, 0);
  CALL(glClear, GL_COLOR_BUFFER_BIT);
  CALL(glFinish);
  std::vector<std::uint8_t> pixels(std::size_t(width) * height * 4);
  CALL(glPixelStorei, GL_PACK_ALIGNMENT, 1);
  CALL(glReadPixels, 0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, pixels.data());
  gl.OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
  gl.OSMesaDestroyContext(context);
  return 0;
}
