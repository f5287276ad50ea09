// State queries (GL 1.5 section 6.1): one table-driven getter, queryState, that yields the values
// of a pname with their kind; glGetBooleanv / Integerv / Floatv / Doublev convert them per section
// 6.1.2. Also glGetError, glGetString, glGetPointerv and OSMesaGetProcAddress's lookup.
#include <dlfcn.h>

#include <algorithm>
#include <cmath>
#include <cstring>

#include "gl/buffer_state.h"
#include "gl/debug_messages.h"
#include "gl/pixel_buffers.h"
#include "gl/draw.h"
#include "gl/shader_state.h"
#include "gl/state.h"

namespace glint::gl {
namespace {

// How values convert to integers: plain numbers round; normalized ones (colours, normals, depth
// range, clear depth) map [-1, 1] to the integer range (section 6.1.2).
enum class Kind { Number, Normalized };

struct Values {
  double v[16];
  int n = 0;
  Kind kind = Kind::Number;
  void put(double x) { v[n++] = x; }
  void put4(const glint::Vec4& x) { for (int i = 0; i < 4; ++i) put(x[i]); }
  void putMatrix(const glint::Mat4& m) { for (int i = 0; i < 16; ++i) put(m.data()[i]); }
};

MatrixStack& stackFor(GlContext& c, GLenum mode) {
  switch (mode) {
    case GL_PROJECTION: return c.projection;
    case GL_TEXTURE: return c.textureMatrix[c.s.texture.activeUnit];
    case GL_COLOR: return c.color;
    default: return c.modelview;
  }
}

int boundName(const std::shared_ptr<BufferObject>& b) { return b ? int(b->name) : 0; }

void arrayValues(const ClientArray& a, GLenum what, Values& r) {
  switch (what) {
    case 0: r.put(a.size); break;
    case 1: r.put(a.type); break;
    case 2: r.put(a.stride); break;
    case 3: r.put(boundName(a.buffer)); break;
  }
}

bool queryState(GlContext& c, GLenum pname, Values& r) {
  ServerAttribs& s = c.s;
  const VertexArrayState& va = c.client.arrays;
  glint::Framebuffer* fb = drawFramebuffer(c);
  int depthBits = c.boundFramebuffer ? (fb && fb->depth() ? 24 : 0) : c.osmesa.depthBits;
  int stencilBits = c.boundFramebuffer ? (fb && fb->stencil() ? 8 : 0) : c.osmesa.stencilBits;
  int unit = s.texture.activeUnit;
  const TextureUnitState& tu = s.texture.unit[unit];
  // Stencil masks are reported within the stencil bitplanes (all 1s initially = 2^s - 1), as
  // Mesa does; without stencil bits, as the signed value stored.
  auto stencilMask = [&](uint32_t m) {
    return stencilBits > 0 && stencilBits < 32 ? double(m & ((1u << stencilBits) - 1u)) : double(int32_t(m));
  };
  // Enables answer glGet too (section 6.1.1).
  if (int e = evalIsEnabled(c.eval, pname); e >= 0) return r.put(e), true;
  if (bool* flag = capabilityFlag(c, pname)) return r.put(*flag ? 1 : 0), true;
  if (ClientArray* a = clientArray(c, pname)) return r.put(a->enabled ? 1 : 0), true;
  if (pname == GL_CURRENT_RASTER_TEXTURE_COORDS) return r.put4(c.pixels.raster.texCoords[size_t(unit)]), true;
  double tmp[16];
  if (int n = getPixelStateValues(c.pixels, pname, tmp)) {
    for (int i = 0; i < n; ++i) r.put(tmp[i]);
    if (pname == GL_CURRENT_RASTER_COLOR || pname == GL_CURRENT_RASTER_SECONDARY_COLOR || pname == GL_ACCUM_CLEAR_VALUE)
      r.kind = Kind::Normalized;
    return true;
  }
  if (int n = queryCoreFramebufferState(c, pname, tmp)) {  // GL 3.0 framebuffer state (fbo.cpp)
    for (int i = 0; i < n; ++i) r.put(tmp[i]);
    return true;
  }
  if (int n = getEvalStateValues(c.eval, pname, tmp)) {
    for (int i = 0; i < n; ++i) r.put(tmp[i]);
    return true;
  }
  if (int n = getFeedbackStateValues(c.feedback, pname, tmp)) {
    for (int i = 0; i < n; ++i) r.put(tmp[i]);
    return true;
  }
  if (int n = getTextureCoreValues(c, pname, tmp)) {  // GL 3.x texture state (texture_core.cpp)
    for (int i = 0; i < n; ++i) r.put(tmp[i]);
    return true;
  }
  if (int n = getTextureTargetValues(c, pname, tmp)) {  // array, rectangle, buffer textures (texture_buffer.cpp)
    for (int i = 0; i < n; ++i) r.put(tmp[i]);
    return true;
  }
  switch (pname) {
    // Current values
    case GL_CURRENT_COLOR: r.kind = Kind::Normalized; r.put4(s.current.color); return true;
    case GL_CURRENT_SECONDARY_COLOR: r.kind = Kind::Normalized; r.put4(s.current.secondaryColor); return true;
    case GL_CURRENT_INDEX: r.put(s.current.index); return true;
    case GL_CURRENT_NORMAL: r.kind = Kind::Normalized; r.put(s.current.normal.x); r.put(s.current.normal.y); r.put(s.current.normal.z); return true;
    case GL_CURRENT_TEXTURE_COORDS: r.put4(s.current.texCoord[unit]); return true;
    case GL_CURRENT_FOG_COORDINATE: r.put(s.current.fogCoord); return true;
    case GL_EDGE_FLAG: r.put(s.current.edgeFlag); return true;
    // Transformation
    case GL_MATRIX_MODE: r.put(s.transform.matrixMode); return true;
    case GL_MODELVIEW_MATRIX: r.putMatrix(c.modelview.top()); return true;
    case GL_PROJECTION_MATRIX: r.putMatrix(c.projection.top()); return true;
    case GL_TEXTURE_MATRIX: r.putMatrix(c.textureMatrix[unit].top()); return true;
    case GL_COLOR_MATRIX: r.putMatrix(c.color.top()); return true;
    case GL_TRANSPOSE_MODELVIEW_MATRIX: r.putMatrix(glint::transpose(c.modelview.top())); return true;
    case GL_TRANSPOSE_PROJECTION_MATRIX: r.putMatrix(glint::transpose(c.projection.top())); return true;
    case GL_TRANSPOSE_TEXTURE_MATRIX: r.putMatrix(glint::transpose(c.textureMatrix[unit].top())); return true;
    case GL_TRANSPOSE_COLOR_MATRIX: r.putMatrix(glint::transpose(c.color.top())); return true;
    case GL_MODELVIEW_STACK_DEPTH: r.put(double(c.modelview.stack.size())); return true;
    case GL_PROJECTION_STACK_DEPTH: r.put(double(c.projection.stack.size())); return true;
    case GL_TEXTURE_STACK_DEPTH: r.put(double(c.textureMatrix[unit].stack.size())); return true;
    case GL_COLOR_MATRIX_STACK_DEPTH: r.put(double(c.color.stack.size())); return true;
    case GL_VIEWPORT: r.put(s.viewport.x); r.put(s.viewport.y); r.put(s.viewport.width); r.put(s.viewport.height); return true;
    case GL_DEPTH_RANGE: r.kind = Kind::Normalized; r.put(s.viewport.nearDepth); r.put(s.viewport.farDepth); return true;
    // Colouring and lighting
    case GL_SHADE_MODEL: r.put(s.lighting.shadeModel); return true;
    case GL_COLOR_MATERIAL_FACE: r.put(s.lighting.colorMaterialFace); return true;
    case GL_COLOR_MATERIAL_PARAMETER: r.put(s.lighting.colorMaterialMode); return true;
    case GL_LIGHT_MODEL_AMBIENT: r.kind = Kind::Normalized; r.put4(s.lighting.modelAmbient); return true;
    case GL_LIGHT_MODEL_LOCAL_VIEWER: r.put(s.lighting.localViewer); return true;
    case GL_LIGHT_MODEL_TWO_SIDE: r.put(s.lighting.twoSide); return true;
    case GL_LIGHT_MODEL_COLOR_CONTROL: r.put(s.lighting.colorControl); return true;
    case GL_FOG_COLOR: r.kind = Kind::Normalized; r.put4(s.fog.color); return true;
    case GL_FOG_INDEX: r.put(s.fog.index); return true;
    case GL_FOG_DENSITY: r.put(s.fog.density); return true;
    case GL_FOG_START: r.put(s.fog.start); return true;
    case GL_FOG_END: r.put(s.fog.end); return true;
    case GL_FOG_MODE: r.put(s.fog.mode); return true;
    case GL_FOG_COORDINATE_SOURCE: r.put(s.fog.coordSource); return true;
    // Rasterization
    case GL_POINT_SIZE: r.put(s.point.size); return true;
    case GL_POINT_SIZE_MIN: r.put(s.point.sizeMin); return true;
    case GL_POINT_SIZE_MAX: r.put(s.point.sizeMax); return true;
    case GL_POINT_FADE_THRESHOLD_SIZE: r.put(s.point.fadeThreshold); return true;
    case GL_POINT_DISTANCE_ATTENUATION: r.put(s.point.distanceAttenuation.x); r.put(s.point.distanceAttenuation.y); r.put(s.point.distanceAttenuation.z); return true;
    case GL_LINE_WIDTH: r.put(s.line.width); return true;
    case GL_LINE_STIPPLE_PATTERN: r.put(s.line.stipplePattern); return true;
    case GL_LINE_STIPPLE_REPEAT: r.put(s.line.stippleFactor); return true;
    case GL_CULL_FACE_MODE: r.put(s.polygon.cullFaceMode); return true;
    case GL_FRONT_FACE: r.put(s.polygon.frontFace); return true;
    case GL_POLYGON_MODE: r.put(s.polygon.frontMode); r.put(s.polygon.backMode); return true;
    case GL_POLYGON_OFFSET_FACTOR: r.put(s.polygon.offsetFactor); return true;
    case GL_POLYGON_OFFSET_UNITS: r.put(s.polygon.offsetUnits); return true;
    // Texturing
    case GL_TEXTURE_BINDING_1D: r.put(tu.bound[kTex1D]->name); return true;
    case GL_TEXTURE_BINDING_2D: r.put(tu.bound[kTex2D]->name); return true;
    case GL_TEXTURE_BINDING_3D: r.put(tu.bound[kTex3D]->name); return true;
    case GL_TEXTURE_BINDING_CUBE_MAP: r.put(tu.bound[kTexCube]->name); return true;
    case GL_ACTIVE_TEXTURE: r.put(GL_TEXTURE0 + unit); return true;
    case GL_CLIENT_ACTIVE_TEXTURE: r.put(GL_TEXTURE0 + va.clientActiveTexture); return true;
    // Pixel operations
    case GL_SCISSOR_BOX: r.put(s.scissor.x); r.put(s.scissor.y); r.put(s.scissor.width); r.put(s.scissor.height); return true;
    case GL_ALPHA_TEST_FUNC: r.put(s.colorBuffer.alphaFunc); return true;
    case GL_ALPHA_TEST_REF: r.kind = Kind::Normalized; r.put(s.colorBuffer.alphaRef); return true;
    case GL_STENCIL_FUNC: r.put(s.stencil.face[0].func); return true;
    case GL_STENCIL_VALUE_MASK: r.put(stencilMask(s.stencil.face[0].valueMask)); return true;
    case GL_STENCIL_REF: r.put(s.stencil.face[0].ref); return true;
    case GL_STENCIL_FAIL: r.put(s.stencil.face[0].fail); return true;
    case GL_STENCIL_PASS_DEPTH_FAIL: r.put(s.stencil.face[0].depthFail); return true;
    case GL_STENCIL_PASS_DEPTH_PASS: r.put(s.stencil.face[0].depthPass); return true;
    case GL_STENCIL_WRITEMASK: r.put(stencilMask(s.stencil.face[0].writeMask)); return true;
    case GL_STENCIL_BACK_FUNC: r.put(s.stencil.face[1].func); return true;
    case GL_STENCIL_BACK_VALUE_MASK: r.put(stencilMask(s.stencil.face[1].valueMask)); return true;
    case GL_STENCIL_BACK_REF: r.put(s.stencil.face[1].ref); return true;
    case GL_STENCIL_BACK_FAIL: r.put(s.stencil.face[1].fail); return true;
    case GL_STENCIL_BACK_PASS_DEPTH_FAIL: r.put(s.stencil.face[1].depthFail); return true;
    case GL_STENCIL_BACK_PASS_DEPTH_PASS: r.put(s.stencil.face[1].depthPass); return true;
    case GL_STENCIL_BACK_WRITEMASK: r.put(stencilMask(s.stencil.face[1].writeMask)); return true;
    case GL_ACTIVE_STENCIL_FACE_EXT: r.put(s.stencil.activeFace); return true;
    case GL_DEPTH_FUNC: r.put(s.depth.func); return true;
    case GL_BLEND_SRC: case GL_BLEND_SRC_RGB: r.put(s.colorBuffer.blendSrcRgb); return true;
    case GL_BLEND_DST: case GL_BLEND_DST_RGB: r.put(s.colorBuffer.blendDstRgb); return true;
    case GL_BLEND_SRC_ALPHA: r.put(s.colorBuffer.blendSrcAlpha); return true;
    case GL_BLEND_DST_ALPHA: r.put(s.colorBuffer.blendDstAlpha); return true;
    case GL_BLEND_EQUATION: r.put(s.colorBuffer.blendEquationRgb); return true;
    case GL_BLEND_EQUATION_ALPHA: r.put(s.colorBuffer.blendEquationAlpha); return true;
    case GL_BLEND_COLOR: r.kind = Kind::Normalized; r.put4(s.colorBuffer.blendColor); return true;
    case GL_LOGIC_OP_MODE: r.put(s.colorBuffer.logicOp); return true;
    // Framebuffer control
    case GL_DRAW_BUFFER:
      r.put(c.boundFramebuffer ? c.framebuffers[c.boundFramebuffer]->drawBuffer : s.colorBuffer.drawBuffer);
      return true;
    case GL_READ_BUFFER:
      r.put(c.core30.readFramebuffer ? c.framebuffers[c.core30.readFramebuffer]->readBuffer : s.readBuffer);
      return true;
    case GL_MAX_DRAW_BUFFERS_ARB: r.put(kMaxDrawBuffersArb); return true;
    case GL_DRAW_BUFFER0_ARB: r.put(c.boundFramebuffer ? c.framebuffers[c.boundFramebuffer]->drawBuffer : s.colorBuffer.drawBuffer); return true;
    case GL_DRAW_BUFFER1_ARB: case GL_DRAW_BUFFER2_ARB: case GL_DRAW_BUFFER3_ARB:
      r.put(c.boundFramebuffer ? c.framebuffers[c.boundFramebuffer]->moreDrawBuffers[pname - GL_DRAW_BUFFER1_ARB] : GLenum(GL_NONE));
      return true;
    case GL_INDEX_WRITEMASK: r.put(double(int32_t(s.colorBuffer.indexMask))); return true;
    case GL_COLOR_WRITEMASK: for (bool b : s.colorBuffer.colorMask) r.put(b); return true;
    case GL_DEPTH_WRITEMASK: r.put(s.depth.writeMask); return true;
    case GL_COLOR_CLEAR_VALUE: r.kind = Kind::Normalized; r.put4(s.colorBuffer.clearColor); return true;
    case GL_INDEX_CLEAR_VALUE: r.put(s.colorBuffer.clearIndex); return true;
    case GL_DEPTH_CLEAR_VALUE: r.kind = Kind::Normalized; r.put(s.depth.clear); return true;
    case GL_STENCIL_CLEAR_VALUE: r.put(s.stencil.clear); return true;
    // Hints
    case GL_PERSPECTIVE_CORRECTION_HINT: r.put(s.hint.perspectiveCorrection); return true;
    case GL_POINT_SMOOTH_HINT: r.put(s.hint.pointSmooth); return true;
    case GL_LINE_SMOOTH_HINT: r.put(s.hint.lineSmooth); return true;
    case GL_POLYGON_SMOOTH_HINT: r.put(s.hint.polygonSmooth); return true;
    case GL_FOG_HINT: r.put(s.hint.fog); return true;
    case GL_GENERATE_MIPMAP_HINT: r.put(s.hint.generateMipmap); return true;
    case GL_TEXTURE_COMPRESSION_HINT: r.put(s.hint.textureCompression); return true;
    // Multisample
    case GL_SAMPLE_COVERAGE_VALUE: r.put(s.multisample.sampleCoverageValue); return true;
    case GL_SAMPLE_COVERAGE_INVERT: r.put(s.multisample.sampleCoverageInvert); return true;
    case GL_SAMPLE_BUFFERS: case GL_SAMPLES: r.put(0); return true;
    // Lists and attribute stacks
    case GL_LIST_BASE: r.put(s.listBase); return true;
    case GL_LIST_INDEX: r.put(c.compilingList ? c.compilingListName : 0); return true;
    case GL_LIST_MODE: r.put(c.compilingList ? c.compilingListMode : 0); return true;
    case GL_ATTRIB_STACK_DEPTH: r.put(double(c.attribStack.size())); return true;
    case GL_CLIENT_ATTRIB_STACK_DEPTH: r.put(double(c.clientAttribStack.size())); return true;
    // Vertex arrays
    case GL_VERTEX_ARRAY_SIZE: arrayValues(va.vertex, 0, r); return true;
    case GL_VERTEX_ARRAY_TYPE: arrayValues(va.vertex, 1, r); return true;
    case GL_VERTEX_ARRAY_STRIDE: arrayValues(va.vertex, 2, r); return true;
    case GL_VERTEX_ARRAY_BUFFER_BINDING: arrayValues(va.vertex, 3, r); return true;
    case GL_NORMAL_ARRAY_TYPE: arrayValues(va.normal, 1, r); return true;
    case GL_NORMAL_ARRAY_STRIDE: arrayValues(va.normal, 2, r); return true;
    case GL_NORMAL_ARRAY_BUFFER_BINDING: arrayValues(va.normal, 3, r); return true;
    case GL_COLOR_ARRAY_SIZE: arrayValues(va.color, 0, r); return true;
    case GL_COLOR_ARRAY_TYPE: arrayValues(va.color, 1, r); return true;
    case GL_COLOR_ARRAY_STRIDE: arrayValues(va.color, 2, r); return true;
    case GL_COLOR_ARRAY_BUFFER_BINDING: arrayValues(va.color, 3, r); return true;
    case GL_SECONDARY_COLOR_ARRAY_SIZE: arrayValues(va.secondaryColor, 0, r); return true;
    case GL_SECONDARY_COLOR_ARRAY_TYPE: arrayValues(va.secondaryColor, 1, r); return true;
    case GL_SECONDARY_COLOR_ARRAY_STRIDE: arrayValues(va.secondaryColor, 2, r); return true;
    case GL_SECONDARY_COLOR_ARRAY_BUFFER_BINDING: arrayValues(va.secondaryColor, 3, r); return true;
    case GL_FOG_COORDINATE_ARRAY_TYPE: arrayValues(va.fogCoord, 1, r); return true;
    case GL_FOG_COORDINATE_ARRAY_STRIDE: arrayValues(va.fogCoord, 2, r); return true;
    case GL_FOG_COORDINATE_ARRAY_BUFFER_BINDING: arrayValues(va.fogCoord, 3, r); return true;
    case GL_INDEX_ARRAY_TYPE: arrayValues(va.index, 1, r); return true;
    case GL_INDEX_ARRAY_STRIDE: arrayValues(va.index, 2, r); return true;
    case GL_INDEX_ARRAY_BUFFER_BINDING: arrayValues(va.index, 3, r); return true;
    case GL_EDGE_FLAG_ARRAY_STRIDE: arrayValues(va.edgeFlag, 2, r); return true;
    case GL_EDGE_FLAG_ARRAY_BUFFER_BINDING: arrayValues(va.edgeFlag, 3, r); return true;
    case GL_TEXTURE_COORD_ARRAY_SIZE: arrayValues(va.texCoord[va.clientActiveTexture], 0, r); return true;
    case GL_TEXTURE_COORD_ARRAY_TYPE: arrayValues(va.texCoord[va.clientActiveTexture], 1, r); return true;
    case GL_TEXTURE_COORD_ARRAY_STRIDE: arrayValues(va.texCoord[va.clientActiveTexture], 2, r); return true;
    case GL_TEXTURE_COORD_ARRAY_BUFFER_BINDING: arrayValues(va.texCoord[va.clientActiveTexture], 3, r); return true;
    case GL_ARRAY_BUFFER_BINDING: r.put(boundName(va.arrayBuffer)); return true;
    case GL_ELEMENT_ARRAY_BUFFER_BINDING: r.put(boundName(va.elementArrayBuffer)); return true;
    // Framebuffer objects
    case GL_FRAMEBUFFER_BINDING_EXT: r.put(c.boundFramebuffer); return true;
    case GL_RENDERBUFFER_BINDING_EXT: r.put(c.boundRenderbuffer); return true;
    case GL_MAX_COLOR_ATTACHMENTS_EXT: r.put(kMaxColorAttachmentsExt); return true;
    case GL_MAX_RENDERBUFFER_SIZE_EXT: r.put(kMaxRenderbufferSize); return true;
    // Implementation limits and framebuffer depths (Tables 6.32, 6.33)
    case GL_MAX_LIGHTS: r.put(kMaxLights); return true;
    case GL_MAX_CLIP_PLANES: r.put(kMaxClipPlanes); return true;
    case GL_MAX_MODELVIEW_STACK_DEPTH: r.put(kMaxModelviewStackDepth); return true;
    case GL_MAX_PROJECTION_STACK_DEPTH: r.put(kMaxProjectionStackDepth); return true;
    case GL_MAX_TEXTURE_STACK_DEPTH: r.put(kMaxTextureStackDepth); return true;
    case GL_MAX_COLOR_MATRIX_STACK_DEPTH: r.put(kMaxColorStackDepth); return true;
    case GL_MAX_ATTRIB_STACK_DEPTH: r.put(kMaxAttribStackDepth); return true;
    case GL_MAX_CLIENT_ATTRIB_STACK_DEPTH: r.put(kMaxClientAttribStackDepth); return true;
    case GL_MAX_LIST_NESTING: r.put(kMaxListNesting); return true;
    case GL_MAX_TEXTURE_SIZE: r.put(kMaxTextureSize); return true;
    case GL_MAX_3D_TEXTURE_SIZE: r.put(1 << (kMax3DTextureLevels - 1)); return true;
    case GL_MAX_CUBE_MAP_TEXTURE_SIZE: r.put(1 << (kMaxCubeTextureLevels - 1)); return true;
    case GL_MAX_TEXTURE_UNITS: r.put(kMaxTextureUnits); return true;
    case GL_MAX_TEXTURE_LOD_BIAS: r.put(16.0); return true;
    case GL_MAX_TEXTURE_MAX_ANISOTROPY_EXT: r.put(16.0); return true;
    case GL_MAX_VIEWPORT_DIMS: r.put(kMaxViewportSize); r.put(kMaxViewportSize); return true;
    case GL_MAX_ELEMENTS_VERTICES: case GL_MAX_ELEMENTS_INDICES: r.put(3000); return true;
    case GL_SUBPIXEL_BITS: r.put(8); return true;
    case GL_ALIASED_POINT_SIZE_RANGE: case GL_SMOOTH_POINT_SIZE_RANGE: r.put(1); r.put(64); return true;
    case GL_SMOOTH_POINT_SIZE_GRANULARITY: r.put(0.125); return true;
    case GL_ALIASED_LINE_WIDTH_RANGE: case GL_SMOOTH_LINE_WIDTH_RANGE: r.put(1); r.put(64); return true;
    case GL_SMOOTH_LINE_WIDTH_GRANULARITY: r.put(0.125); return true;
    case GL_NUM_COMPRESSED_TEXTURE_FORMATS: r.put(0); return true;
    case GL_COMPRESSED_TEXTURE_FORMATS: return true;
    case GL_RED_BITS: case GL_GREEN_BITS: case GL_BLUE_BITS: r.put(8); return true;
    case GL_ALPHA_BITS: r.put(c.boundFramebuffer || c.osmesa.format == OSMESA_RGBA || c.osmesa.format == OSMESA_BGRA || c.osmesa.format == OSMESA_ARGB ? 8 : 0); return true;
    case GL_INDEX_BITS: r.put(0); return true;
    case GL_DEPTH_BITS: r.put(depthBits); return true;
    case GL_STENCIL_BITS: r.put(stencilBits); return true;
    case GL_ACCUM_RED_BITS: case GL_ACCUM_GREEN_BITS: case GL_ACCUM_BLUE_BITS: case GL_ACCUM_ALPHA_BITS:
      r.put(c.boundFramebuffer ? 0 : c.osmesa.accumBits);
      return true;
    case GL_AUX_BUFFERS: r.put(0); return true;
    case GL_RGBA_MODE: r.put(1); return true;
    case GL_INDEX_MODE: r.put(0); return true;
    case GL_DOUBLEBUFFER: r.put(0); return true;
    case GL_STEREO: r.put(0); return true;
    default: return false;
  }
}

template <class T, class Convert>
void getValues(GLenum pname, T* out, Convert convert) {
  immediate([&](GlContext& c) {
    if (c.insideBeginEnd) return setError(c, GL_INVALID_OPERATION);
    // Pending immediate-mode vertices do not change queryable state, but a draw may be needed
    // for a consistent current state after glEnd: nothing to do.
    Values r;
    if (!queryState(c, pname, r)) {
      r.n = queryShaderState(c, pname, r.v);  // GL 2.x shader state and limits (shader_draw.cpp)
      if (r.n == 0) r.n = queryBufferState(c, pname, r.v);  // GL 3.x buffer bindings (uniform_buffers.cpp)
      if (r.n == 0) r.n = queryDebugState(c, pname, r.v);   // GL 4.3 debug output (debug_messages.cpp)
      if (r.n == 0) r.n = queryPixelBufferState(c, pname, r.v);  // GL 2.1 pixel buffers (pixel_buffers.cpp)
      if (r.n == 0) return setError(c, GL_INVALID_ENUM);
    }
    for (int i = 0; i < r.n; ++i) out[i] = convert(r.v[i], r.kind);
  });
}

}  // namespace
}  // namespace glint::gl

using namespace glint::gl;

GLINT_GL_API void GLAPIENTRY glGetBooleanv(GLenum pname, GLboolean* params) {
  getValues(pname, params, [](double v, Kind) -> GLboolean { return v != 0.0 ? GL_TRUE : GL_FALSE; });
}
GLINT_GL_API void GLAPIENTRY glGetIntegerv(GLenum pname, GLint* params) {
  getValues(pname, params, [](double v, Kind k) -> GLint {
    if (k == Kind::Normalized) return integerFromNormalized(float(v));
    return GLint(std::clamp(std::llround(v), (long long)INT32_MIN, (long long)UINT32_MAX));
  });
}
// GL 3.2 section 6.1.2: the integer state at 64 bits, plus the pnames only 64 bits can hold.
GLINT_GL_API void GLAPIENTRY glGetInteger64v(GLenum pname, GLint64* params) {
  if (GLint64 wide = 0; pname == GL_MAX_SERVER_WAIT_TIMEOUT || pname == GL_TIMESTAMP) {
    immediate([&](GlContext& c) {
      if (c.insideBeginEnd) return setError(c, GL_INVALID_OPERATION);
      wide = queryInteger64State(c, pname);
      *params = wide;
    });
    return;
  }
  getValues(pname, params, [](double v, Kind k) -> GLint64 {
    if (k == Kind::Normalized) return integerFromNormalized(float(v));
    return GLint64(std::llround(std::clamp(v, -9.2e18, 9.2e18)));
  });
}
GLINT_GL_API void GLAPIENTRY glGetFloatv(GLenum pname, GLfloat* params) {
  getValues(pname, params, [](double v, Kind) -> GLfloat { return GLfloat(v); });
}
GLINT_GL_API void GLAPIENTRY glGetDoublev(GLenum pname, GLdouble* params) {
  getValues(pname, params, [](double v, Kind) -> GLdouble { return v; });
}

GLINT_GL_API GLenum GLAPIENTRY glGetError(void) {
  return immediateReturn<GLenum>(GL_NO_ERROR, [](GlContext& c) -> GLenum {
    if (c.insideBeginEnd) {
      // glGetError itself is not allowed between glBegin and glEnd (section 2.6.3).
      setError(c, GL_INVALID_OPERATION);
      return GL_NO_ERROR;
    }
    GLenum e = c.error;
    c.error = GL_NO_ERROR;
    return e;
  });
}

namespace glint::gl {
const char* extensionsString() {
  return "GL_ARB_draw_buffers GL_ARB_multitexture GL_ARB_occlusion_query GL_ARB_texture_cube_map "
         "GL_ARB_vertex_buffer_object GL_ARB_depth_texture "
         "GL_ARB_shadow GL_ARB_texture_env_add GL_ARB_texture_env_combine GL_ARB_texture_env_crossbar "
         "GL_ARB_texture_env_dot3 GL_ARB_point_parameters GL_ARB_transpose_matrix GL_ARB_window_pos "
         "GL_ARB_texture_border_clamp GL_ARB_texture_mirrored_repeat GL_EXT_blend_color GL_EXT_blend_minmax "
         "GL_EXT_blend_subtract GL_EXT_blend_func_separate GL_EXT_framebuffer_object GL_EXT_texture3D "
         "GL_EXT_texture_object GL_EXT_vertex_array GL_EXT_secondary_color GL_EXT_fog_coord "
         "GL_EXT_multi_draw_arrays GL_EXT_draw_range_elements GL_EXT_stencil_wrap GL_EXT_stencil_two_side "
         "GL_EXT_texture_lod_bias GL_EXT_texture_edge_clamp GL_EXT_rescale_normal "
         "GL_EXT_separate_specular_color GL_SGIS_generate_mipmap GL_SGIS_texture_edge_clamp "
         "GL_SGIS_texture_lod GL_ARB_shader_objects GL_ARB_vertex_shader GL_ARB_fragment_shader "
         "GL_ARB_shading_language_100 GL_ARB_tessellation_shader GL_ARB_vertex_array_object "
         "GL_ARB_explicit_attrib_location GL_ARB_texture_rectangle GL_ARB_debug_output GL_KHR_debug";
}
}  // namespace glint::gl

GLINT_GL_API const GLubyte* GLAPIENTRY glGetString(GLenum name) {
  return immediateReturn<const GLubyte*>(nullptr, [&](GlContext& c) -> const GLubyte* {
    if (c.insideBeginEnd) return setError(c, GL_INVALID_OPERATION), nullptr;
    switch (name) {
      case GL_VENDOR: return reinterpret_cast<const GLubyte*>("glint");
      case GL_RENDERER: return reinterpret_cast<const GLubyte*>("glint");
      case GL_VERSION: return reinterpret_cast<const GLubyte*>(contextVersionString(c));
      case GL_SHADING_LANGUAGE_VERSION: return reinterpret_cast<const GLubyte*>(shadingLanguageVersionString(c));
      case GL_EXTENSIONS:
        // GL 3.1 removed GL_EXTENSIONS from glGetString (glGetStringi lists them).
        if (coreProfile(c)) return setError(c, GL_INVALID_ENUM), nullptr;
        return reinterpret_cast<const GLubyte*>(extensionsString());
      default: return setError(c, GL_INVALID_ENUM), nullptr;
    }
  });
}

GLINT_GL_API void GLAPIENTRY glGetPointerv(GLenum pname, GLvoid** params) {
  immediate([&](GlContext& c) {
    if (c.insideBeginEnd) return setError(c, GL_INVALID_OPERATION);
    const VertexArrayState& a = c.client.arrays;
    switch (pname) {
      case GL_VERTEX_ARRAY_POINTER: *params = const_cast<void*>(a.vertex.pointer); break;
      case GL_NORMAL_ARRAY_POINTER: *params = const_cast<void*>(a.normal.pointer); break;
      case GL_COLOR_ARRAY_POINTER: *params = const_cast<void*>(a.color.pointer); break;
      case GL_SECONDARY_COLOR_ARRAY_POINTER: *params = const_cast<void*>(a.secondaryColor.pointer); break;
      case GL_FOG_COORDINATE_ARRAY_POINTER: *params = const_cast<void*>(a.fogCoord.pointer); break;
      case GL_INDEX_ARRAY_POINTER: *params = const_cast<void*>(a.index.pointer); break;
      case GL_EDGE_FLAG_ARRAY_POINTER: *params = const_cast<void*>(a.edgeFlag.pointer); break;
      case GL_TEXTURE_COORD_ARRAY_POINTER: *params = const_cast<void*>(a.texCoord[a.clientActiveTexture].pointer); break;
      default:
        if (debugPointer(c, pname, params)) break;
        if (void* p = getFeedbackPointer(c.feedback, pname)) {
          *params = p;
          break;
        }
        if (pname == GL_FEEDBACK_BUFFER_POINTER || pname == GL_SELECTION_BUFFER_POINTER) {
          *params = nullptr;
          break;
        }
        setError(c, GL_INVALID_ENUM);
    }
  });
}
GLINT_GL_ALIAS(glGetPointervEXT, glGetPointerv);

namespace glint::gl {
// Every GL function this library exports, found through the dynamic symbol table of the library
// itself (so the list can never miss an entry point or alias).
OSMESAproc lookupProc(const char* name) {
  if (std::strncmp(name, "gl", 2) != 0) return nullptr;
  static void* self = [] {
    Dl_info info{};
    if (!dladdr(reinterpret_cast<void*>(&glGetError), &info) || !info.dli_fname) return static_cast<void*>(nullptr);
    return dlopen(info.dli_fname, RTLD_LAZY | RTLD_NOLOAD);
  }();
  if (!self) return nullptr;
  void* sym = dlsym(self, name);
  if (!sym) return nullptr;
  // Only symbols defined by this library, not ones it imports.
  Dl_info info{}, selfInfo{};
  dladdr(sym, &info);
  dladdr(reinterpret_cast<void*>(&glGetError), &selfInfo);
  if (info.dli_fbase != selfInfo.dli_fbase) return nullptr;
  return reinterpret_cast<OSMESAproc>(sym);
}
}  // namespace glint::gl
