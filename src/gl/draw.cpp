// Drawing: turns the GL state into glint draws. Consumes GlContext (state, immediate-mode batch,
// vertex arrays); produces DrawCalls on the context's Device with the fixed-function program
// (fixed_function.h) and a RenderState derived from the per-fragment and raster state.
// Called by the immediate-mode entry points (glEnd), the vertex-array draws (arrays.cpp) and by
// every state change through submitPendingBatch. In GL_FEEDBACK / GL_SELECT render mode the
// primitives go to feedback.h instead of the pipeline.
#include "gl/buffer_state.h"
#include "gl/draw.h"
#include "gl/texture_formats.h"
#include "gl/transform_feedback.h"
#include "gl/shader_state.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace glint::gl {

namespace {

glint::CompareFunc compareFunc(GLenum f) {
  switch (f) {
    case GL_NEVER: return glint::CompareFunc::Never;
    case GL_LESS: return glint::CompareFunc::Less;
    case GL_EQUAL: return glint::CompareFunc::Equal;
    case GL_LEQUAL: return glint::CompareFunc::LessEqual;
    case GL_GREATER: return glint::CompareFunc::Greater;
    case GL_NOTEQUAL: return glint::CompareFunc::NotEqual;
    case GL_GEQUAL: return glint::CompareFunc::GreaterEqual;
    default: return glint::CompareFunc::Always;
  }
}

glint::StencilOp stencilOp(GLenum op) {
  switch (op) {
    case GL_ZERO: return glint::StencilOp::Zero;
    case GL_REPLACE: return glint::StencilOp::Replace;
    case GL_INCR: return glint::StencilOp::Increment;
    case GL_DECR: return glint::StencilOp::Decrement;
    case GL_INVERT: return glint::StencilOp::Invert;
    case GL_INCR_WRAP: return glint::StencilOp::IncrementWrap;
    case GL_DECR_WRAP: return glint::StencilOp::DecrementWrap;
    default: return glint::StencilOp::Keep;
  }
}

glint::BlendFactor blendFactor(GLenum f) {
  switch (f) {
    case GL_ZERO: return glint::BlendFactor::Zero;
    case GL_ONE: return glint::BlendFactor::One;
    case GL_SRC_COLOR: return glint::BlendFactor::SrcColor;
    case GL_ONE_MINUS_SRC_COLOR: return glint::BlendFactor::OneMinusSrcColor;
    case GL_DST_COLOR: return glint::BlendFactor::DstColor;
    case GL_ONE_MINUS_DST_COLOR: return glint::BlendFactor::OneMinusDstColor;
    case GL_SRC_ALPHA: return glint::BlendFactor::SrcAlpha;
    case GL_ONE_MINUS_SRC_ALPHA: return glint::BlendFactor::OneMinusSrcAlpha;
    case GL_DST_ALPHA: return glint::BlendFactor::DstAlpha;
    case GL_ONE_MINUS_DST_ALPHA: return glint::BlendFactor::OneMinusDstAlpha;
    case GL_CONSTANT_COLOR: return glint::BlendFactor::ConstantColor;
    case GL_ONE_MINUS_CONSTANT_COLOR: return glint::BlendFactor::OneMinusConstantColor;
    case GL_CONSTANT_ALPHA: return glint::BlendFactor::ConstantAlpha;
    case GL_ONE_MINUS_CONSTANT_ALPHA: return glint::BlendFactor::OneMinusConstantAlpha;
    case GL_SRC_ALPHA_SATURATE: return glint::BlendFactor::SrcAlphaSaturate;
    default: return glint::BlendFactor::One;
  }
}

glint::BlendEquation blendEquation(GLenum e) {
  switch (e) {
    case GL_FUNC_SUBTRACT: return glint::BlendEquation::Subtract;
    case GL_FUNC_REVERSE_SUBTRACT: return glint::BlendEquation::ReverseSubtract;
    case GL_MIN: return glint::BlendEquation::Min;
    case GL_MAX: return glint::BlendEquation::Max;
    default: return glint::BlendEquation::Add;
  }
}

glint::PolygonMode polygonMode(GLenum m) {
  return m == GL_LINE ? glint::PolygonMode::Line : m == GL_POINT ? glint::PolygonMode::Point : glint::PolygonMode::Fill;
}

StencilFace stencilFace(const StencilFaceState& f, int bits) {
  StencilFace r;
  r.func = compareFunc(f.func);
  int maxRef = (1 << bits) - 1;
  r.reference = uint8_t(std::clamp(f.ref, 0, maxRef));
  r.valueMask = uint8_t(f.valueMask & 0xff);
  r.writeMask = uint8_t(f.writeMask & 0xff);
  r.fail = stencilOp(f.fail);
  r.depthFail = stencilOp(f.depthFail);
  r.depthPass = stencilOp(f.depthPass);
  return r;
}

FfBaseFormat baseFormatOf(const TextureObject& t) {
  GLenum f = t.levels[0][t.sampler.baseLevel < kMaxTextureLevels ? t.sampler.baseLevel : 0].internalFormat;
  switch (baseInternalFormat(f)) {
    case GL_ALPHA: return FfBaseFormat::Alpha;
    case GL_LUMINANCE: return FfBaseFormat::Luminance;
    case GL_LUMINANCE_ALPHA: return FfBaseFormat::LuminanceAlpha;
    case GL_INTENSITY: return FfBaseFormat::Intensity;
    case GL_RGB: return FfBaseFormat::Rgb;
    case GL_DEPTH_COMPONENT:
    case GL_DEPTH_STENCIL:
      return t.depthTextureMode == GL_ALPHA       ? FfBaseFormat::Alpha
             : t.depthTextureMode == GL_INTENSITY ? FfBaseFormat::Intensity
                                                  : FfBaseFormat::Luminance;
    default: return FfBaseFormat::Rgba;
  }
}

FfTexEnvMode envMode(GLenum m) {
  switch (m) {
    case GL_DECAL: return FfTexEnvMode::Decal;
    case GL_BLEND: return FfTexEnvMode::Blend;
    case GL_REPLACE: return FfTexEnvMode::Replace;
    case GL_ADD: return FfTexEnvMode::Add;
    case GL_COMBINE: return FfTexEnvMode::Combine;
    default: return FfTexEnvMode::Modulate;
  }
}
FfCombineFunc combineFunc(GLenum f) {
  switch (f) {
    case GL_REPLACE: return FfCombineFunc::Replace;
    case GL_ADD: return FfCombineFunc::Add;
    case GL_ADD_SIGNED: return FfCombineFunc::AddSigned;
    case GL_INTERPOLATE: return FfCombineFunc::Interpolate;
    case GL_SUBTRACT: return FfCombineFunc::Subtract;
    case GL_DOT3_RGB: return FfCombineFunc::Dot3Rgb;
    case GL_DOT3_RGBA: return FfCombineFunc::Dot3Rgba;
    default: return FfCombineFunc::Modulate;
  }
}
FfCombineSource combineSource(GLenum s) {
  switch (s) {
    case GL_CONSTANT: return FfCombineSource::Constant;
    case GL_PRIMARY_COLOR: return FfCombineSource::PrimaryColor;
    case GL_PREVIOUS: return FfCombineSource::Previous;
    case GL_TEXTURE: return FfCombineSource::Texture;
    case GL_ZERO: return FfCombineSource::Zero;
    case GL_ONE: return FfCombineSource::One;
    default:
      if (s >= GL_TEXTURE0 && s < GL_TEXTURE0 + kMaxTextureUnits) return ffTextureUnitSource(int(s - GL_TEXTURE0));
      return FfCombineSource::Texture;
  }
}
FfCombineOperand combineOperand(GLenum o) {
  switch (o) {
    case GL_ONE_MINUS_SRC_COLOR: return FfCombineOperand::OneMinusSrcColor;
    case GL_SRC_ALPHA: return FfCombineOperand::SrcAlpha;
    case GL_ONE_MINUS_SRC_ALPHA: return FfCombineOperand::OneMinusSrcAlpha;
    default: return FfCombineOperand::SrcColor;
  }
}
FfTexGenMode texGenMode(const TexGenCoord& g) {
  if (!g.enabled) return FfTexGenMode::Off;
  switch (g.mode) {
    case GL_OBJECT_LINEAR: return FfTexGenMode::ObjectLinear;
    case GL_SPHERE_MAP: return FfTexGenMode::SphereMap;
    case GL_REFLECTION_MAP: return FfTexGenMode::ReflectionMap;
    case GL_NORMAL_MAP: return FfTexGenMode::NormalMap;
    default: return FfTexGenMode::EyeLinear;
  }
}
FfFace face(GLenum f) { return f == GL_FRONT ? FfFace::Front : f == GL_BACK ? FfFace::Back : FfFace::FrontAndBack; }
FfColorMaterialMode colorMaterialMode(GLenum m) {
  switch (m) {
    case GL_EMISSION: return FfColorMaterialMode::Emission;
    case GL_AMBIENT: return FfColorMaterialMode::Ambient;
    case GL_DIFFUSE: return FfColorMaterialMode::Diffuse;
    case GL_SPECULAR: return FfColorMaterialMode::Specular;
    default: return FfColorMaterialMode::AmbientAndDiffuse;
  }
}
FfMaterial material(const Material& m) { return {m.ambient, m.diffuse, m.specular, m.emission, m.shininess}; }

glint::Primitive primitiveOf(GLenum mode) {
  switch (mode) {
    case GL_POINTS: return glint::Primitive::Points;
    case GL_LINES: return glint::Primitive::Lines;
    case GL_LINE_LOOP: return glint::Primitive::LineLoop;
    case GL_LINE_STRIP: return glint::Primitive::LineStrip;
    case GL_TRIANGLES: return glint::Primitive::Triangles;
    case GL_TRIANGLE_STRIP: return glint::Primitive::TriangleStrip;
    case GL_TRIANGLE_FAN: return glint::Primitive::TriangleFan;
    case GL_QUADS: return glint::Primitive::Quads;
    case GL_QUAD_STRIP: return glint::Primitive::QuadStrip;
    default: return glint::Primitive::Polygon;
  }
}

// The independent primitives: several glBegin/glEnd pairs of one of these concatenate into one
// draw without changing what is drawn.
int independentVertexCount(GLenum mode) {
  switch (mode) {
    case GL_POINTS: return 1;
    case GL_LINES: return 2;
    case GL_TRIANGLES: return 3;
    case GL_QUADS: return 4;
    default: return 0;
  }
}

// One batch vertex as feedback and selection see it: clip position, front and back colour (lit
// when lighting is on, flat shading applied later), texture coordinate 0, edge flag.
struct ShadedVertex {
  FeedbackVertex front;
  Vec4 backColor;
};

// Runs the batch through the fixed-function vertex program the draw would use (so feedback
// reports the colours and texture coordinates rendering would interpolate: lighting, texgen, the
// texture matrix). Like Mesa, a texture coordinate the program does not output (texturing off on
// unit 0) is the current one.
std::vector<ShadedVertex> shadeForFeedback(GlContext& c, const VertexBatch& b) {
  const FixedFunctionState ffs = buildFixedFunctionState(c);
  const glint::Program& program = c.fixedFunction->program(ffs);
  const FfVaryingLayout layout = ffVaryingLayout(ffs);
  std::vector<ShadedVertex> v(b.count);
  auto varying4 = [](const glint::VertexOutput& out, int first, int lane) {
    return Vec4{out.varyings[first][lane], out.varyings[first + 1][lane], out.varyings[first + 2][lane],
                out.varyings[first + 3][lane]};
  };
  for (uint32_t base = 0; base < b.count; base += uint32_t(simd::kLanes)) {
    const int lanes = int(std::min<uint32_t>(uint32_t(simd::kLanes), b.count - base));
    glint::VertexInput in{};
    in.active = simd::Mask::firstLanes(lanes);
    in.vertexId = simd::Int::iota() + simd::Int(int32_t(base));
    for (int a = 0; a < kAttribCount; ++a)
      for (int l = 0; l < simd::kLanes; ++l) {
        const Vec4& value = b.attribs[a][base + uint32_t(std::min(l, lanes - 1))];
        for (int k = 0; k < 4; ++k) in.attributes[a][k].set(l, value[k]);
      }
    glint::VertexOutput out{};
    program.vertex->run(in, out);
    for (int l = 0; l < lanes; ++l) {
      ShadedVertex& sv = v[base + uint32_t(l)];
      sv.front.clip = {out.position.x[l], out.position.y[l], out.position.z[l], out.position.w[l]};
      sv.front.color = layout.frontColor >= 0 ? varying4(out, layout.frontColor, l) : b.attribs[kAttribColor][base + l];
      sv.backColor = layout.backColor >= 0 ? varying4(out, layout.backColor, l) : sv.front.color;
      sv.front.texCoord = layout.texCoord[0] >= 0 ? varying4(out, layout.texCoord[0], l) : c.s.current.texCoord[0];
      sv.front.edge = b.attribs[kAttribEdgeFlag][base + l].x != 0.0f;
    }
  }
  return v;
}

// Whether a window-space triangle is front facing (section 2.14.1's sign of the area).
bool frontFacing(const GlContext& c, std::span<const FeedbackVertex> v, const glint::Viewport& vp) {
  double area = 0.0;
  for (size_t i = 0; i < v.size(); ++i) {
    glint::Vec4 a = windowFromClip(vp, v[i].clip), b = windowFromClip(vp, v[(i + 1) % v.size()].clip);
    area += double(a.x) * b.y - double(b.x) * a.y;
  }
  return (c.s.polygon.frontFace == GL_CCW) == (area > 0.0);
}

// One triangle of a decomposed polygon: vertex indexes and which of its edges k (from vertex k to
// vertex k+1) are edges of the original polygon.
struct FeedbackTriangle {
  uint32_t v[3];
  bool boundary[3];
};

// Polygons reach feedback as triangles, split the way Mesa's draw module splits them (so token
// streams and counts agree): quads (0,1,3), (1,2,3); polygons (i+1, i+2, 0); quad strips
// (2,0,3), (0,1,3); strips with odd triangles as (i+1, i, i+2). The last index is the provoking
// vertex of the original primitive in every case.
std::vector<FeedbackTriangle> decompose(GLenum mode, uint32_t n) {
  std::vector<FeedbackTriangle> t;
  switch (mode) {
    case GL_TRIANGLES:
      for (uint32_t i = 0; i + 2 < n; i += 3) t.push_back({{i, i + 1, i + 2}, {true, true, true}});
      break;
    case GL_TRIANGLE_STRIP:
      for (uint32_t i = 0; i + 2 < n; ++i) {
        if (i % 2 == 0) t.push_back({{i, i + 1, i + 2}, {true, true, true}});
        else t.push_back({{i + 1, i, i + 2}, {true, true, true}});
      }
      break;
    case GL_TRIANGLE_FAN:
      for (uint32_t i = 1; i + 1 < n; ++i) t.push_back({{0, i, i + 1}, {true, true, true}});
      break;
    case GL_QUADS:
      for (uint32_t i = 0; i + 3 < n; i += 4) {
        t.push_back({{i, i + 1, i + 3}, {true, false, true}});
        t.push_back({{i + 1, i + 2, i + 3}, {true, true, false}});
      }
      break;
    case GL_QUAD_STRIP:
      for (uint32_t i = 0; i + 3 < n; i += 2) {
        t.push_back({{i + 2, i, i + 3}, {true, false, true}});
        t.push_back({{i, i + 1, i + 3}, {true, true, false}});
      }
      break;
    case GL_POLYGON:
      for (uint32_t i = 0; i + 2 < n; ++i) t.push_back({{i + 1, i + 2, 0}, {true, i + 3 == n, i == 0}});
      break;
    default: break;
  }
  return t;
}

void feedbackDraw(GlContext& c, GLenum mode, const VertexBatch& b) {
  glint::RenderState rs = buildRenderState(c);
  const glint::Viewport& vp = rs.viewport;
  FeedbackClip clip;
  glint::Mat4 eyeFromClip = glint::inverse(c.projection.top());
  for (int i = 0; i < kMaxClipPlanes; ++i) {
    if (!c.s.transform.clipPlaneEnabled[i]) continue;
    // A plane p in eye space is p * inverse(projection) in clip space.
    const glint::Vec4& p = c.s.transform.clipPlane[i];
    glint::Vec4 q;
    for (int k = 0; k < 4; ++k)
      q[k] = p.x * eyeFromClip.at(0, k) + p.y * eyeFromClip.at(1, k) + p.z * eyeFromClip.at(2, k) +
             p.w * eyeFromClip.at(3, k);
    clip.userPlanes[clip.userPlaneCount++] = q;
  }
  const uint32_t n = b.count;
  const std::vector<ShadedVertex> v = shadeForFeedback(c, b);
  const bool flat = c.s.lighting.shadeModel == GL_FLAT;
  // Edge flags matter only for independent triangles, quads and polygons (section 2.6.2).
  const bool useEdgeFlags = mode == GL_TRIANGLES || mode == GL_QUADS || mode == GL_POLYGON;
  bool lineReset = true;
  auto line = [&](FeedbackVertex a, FeedbackVertex e, bool reset) {
    if (flat) a.color = e.color;
    feedbackLine(c.feedback, vp, clip, a, e, reset);
  };
  switch (mode) {
    case GL_POINTS:
      for (uint32_t i = 0; i < n; ++i) feedbackPoint(c.feedback, vp, clip, v[i].front);
      return;
    case GL_LINES:
      for (uint32_t i = 0; i + 1 < n; i += 2) line(v[i].front, v[i + 1].front, true);
      return;
    case GL_LINE_STRIP:
    case GL_LINE_LOOP:
      for (uint32_t i = 0; i + 1 < n; ++i) line(v[i].front, v[i + 1].front, i == 0);
      if (mode == GL_LINE_LOOP && n > 1) line(v[n - 1].front, v[0].front, n == 2);
      return;
    default: break;
  }
  for (const FeedbackTriangle& t : decompose(mode, n)) {
    std::array<FeedbackVertex, 3> tri{v[t.v[0]].front, v[t.v[1]].front, v[t.v[2]].front};
    const bool front = frontFacing(c, tri, vp);
    const PolygonState& ps = c.s.polygon;
    if (ps.cullFace && (ps.cullFaceMode == GL_FRONT_AND_BACK || (ps.cullFaceMode == GL_FRONT) == front)) continue;
    // Section 2.14.1: two-sided lighting gives back faces the back colour.
    if (!front && c.s.lighting.lighting && c.s.lighting.twoSide)
      for (int k = 0; k < 3; ++k) tri[size_t(k)].color = v[t.v[k]].backColor;
    if (flat)
      for (int k = 0; k < 2; ++k) tri[size_t(k)].color = tri[2].color;
    bool edge[3];
    for (int k = 0; k < 3; ++k) {
      edge[k] = t.boundary[k] && (!useEdgeFlags || tri[size_t(k)].edge);
      tri[size_t(k)].edge = edge[k];
    }
    // Section 3.5.4: the polygon mode of the face decides whether feedback sees the polygon, its
    // boundary edges or its boundary vertices (in the order Mesa emits them).
    const GLenum polygonMode = front ? ps.frontMode : ps.backMode;
    if (polygonMode == GL_LINE) {
      for (int k : {2, 0, 1})
        if (edge[k]) {
          feedbackLine(c.feedback, vp, clip, tri[size_t(k)], tri[size_t((k + 1) % 3)], lineReset);
          lineReset = false;
        }
    } else if (polygonMode == GL_POINT) {
      for (int k = 0; k < 3; ++k)
        if (edge[k]) feedbackPoint(c.feedback, vp, clip, tri[size_t(k)]);
    } else {
      feedbackPolygon(c.feedback, vp, clip, tri);
    }
  }
}

}  // namespace

GLenum baseInternalFormat(GLenum internalFormat) {
  switch (internalFormat) {
    case GL_ALPHA: case GL_ALPHA4: case GL_ALPHA8: case GL_ALPHA12: case GL_ALPHA16: case GL_COMPRESSED_ALPHA:
      return GL_ALPHA;
    case 1: case GL_LUMINANCE: case GL_LUMINANCE4: case GL_LUMINANCE8: case GL_LUMINANCE12: case GL_LUMINANCE16:
    case GL_COMPRESSED_LUMINANCE:
      return GL_LUMINANCE;
    case 2: case GL_LUMINANCE_ALPHA: case GL_LUMINANCE4_ALPHA4: case GL_LUMINANCE6_ALPHA2: case GL_LUMINANCE8_ALPHA8:
    case GL_LUMINANCE12_ALPHA4: case GL_LUMINANCE12_ALPHA12: case GL_LUMINANCE16_ALPHA16:
    case GL_COMPRESSED_LUMINANCE_ALPHA:
      return GL_LUMINANCE_ALPHA;
    case GL_INTENSITY: case GL_INTENSITY4: case GL_INTENSITY8: case GL_INTENSITY12: case GL_INTENSITY16:
    case GL_COMPRESSED_INTENSITY:
      return GL_INTENSITY;
    case 3: case GL_RGB: case GL_R3_G3_B2: case GL_RGB4: case GL_RGB5: case GL_RGB8: case GL_RGB10: case GL_RGB12:
    case GL_RGB16: case GL_COMPRESSED_RGB:
      return GL_RGB;
    case 4: case GL_RGBA: case GL_RGBA2: case GL_RGBA4: case GL_RGB5_A1: case GL_RGBA8: case GL_RGB10_A2:
    case GL_RGBA12: case GL_RGBA16: case GL_COMPRESSED_RGBA:
      return GL_RGBA;
    case GL_DEPTH_COMPONENT: case GL_DEPTH_COMPONENT16: case GL_DEPTH_COMPONENT24: case GL_DEPTH_COMPONENT32:
      return GL_DEPTH_COMPONENT;
    default: {
      // GL 3.x formats (red, red-green, float, integer, sRGB, depth-stencil): src/gl/texture_formats.h.
      const CoreTexFormat* core = coreTexFormat(internalFormat);
      return core ? core->base : 0;
    }
  }
}

glint::Framebuffer* drawFramebuffer(GlContext& c) {
  if (c.boundFramebuffer != 0) return framebufferObjectTarget(c, c.boundFramebuffer);
  return c.defaultFramebuffer.get();
}
// GL 3.0 section 4.4.1: reads use the READ_FRAMEBUFFER binding.
glint::Framebuffer* readFramebuffer(GlContext& c) {
  if (c.core30.readFramebuffer != 0) return framebufferObjectTarget(c, c.core30.readFramebuffer);
  return c.defaultFramebuffer.get();
}
glint::Image* readColorImage(GlContext& c) {
  glint::Framebuffer* fb = readFramebuffer(c);
  if (!fb) return nullptr;
  if (c.core30.readFramebuffer != 0) return framebufferObjectReadImage(c, c.core30.readFramebuffer);
  if (c.s.readBuffer == GL_NONE) return nullptr;
  return fb->color(0);
}

glint::RenderState buildRenderState(const GlContext& c) {
  glint::RenderState r;
  const ServerAttribs& s = c.s;
  const glint::Framebuffer* fb = c.boundFramebuffer ? nullptr : c.defaultFramebuffer.get();
  bool hasDepth = true, hasStencil = true;
  int stencilBits = 8;
  if (fb) {
    hasDepth = fb->depth() != nullptr;
    hasStencil = fb->stencil() != nullptr;
  }
  glint::RasterState& ra = r.raster;
  ra.cull = !s.polygon.cullFace ? glint::CullMode::None
            : s.polygon.cullFaceMode == GL_FRONT ? glint::CullMode::Front
            : s.polygon.cullFaceMode == GL_BACK  ? glint::CullMode::Back
                                                 : glint::CullMode::FrontAndBack;
  ra.frontCounterClockwise = s.polygon.frontFace == GL_CCW;
  ra.frontMode = polygonMode(s.polygon.frontMode);
  ra.backMode = polygonMode(s.polygon.backMode);
  ra.offsetFill = s.polygon.offsetFill;
  ra.offsetLine = s.polygon.offsetLine;
  ra.offsetPoint = s.polygon.offsetPoint;
  ra.offsetFactor = s.polygon.offsetFactor;
  ra.offsetUnits = s.polygon.offsetUnits;
  ra.lineWidth = s.line.width;
  ra.lineSmooth = s.line.smooth;
  ra.lineStipple = s.line.stipple;
  ra.lineStippleFactor = s.line.stippleFactor;
  ra.lineStipplePattern = s.line.stipplePattern;
  ra.pointSize = s.point.size;
  ra.programPointSize = true;  // the fixed-function program computes the (attenuated) size
  ra.pointSmooth = s.point.smooth;
  ra.pointSprite = s.point.sprite;
  ra.polygonStipple = s.polygon.stipple;
  for (int i = 0; i < 32; ++i) ra.polygonStipplePattern[i] = s.polygonStipple[i];
  uint8_t clipMask = 0;
  for (int i = 0; i < kMaxClipPlanes; ++i)
    if (s.transform.clipPlaneEnabled[i]) clipMask |= uint8_t(1u << i);
  ra.clipDistanceMask = clipMask;

  r.viewport = {float(s.viewport.x), float(s.viewport.y), float(s.viewport.width), float(s.viewport.height),
                float(s.viewport.nearDepth), float(s.viewport.farDepth)};
  r.scissor = {s.scissor.enabled, s.scissor.x, s.scissor.y, s.scissor.width, s.scissor.height};
  r.alphaTest = {s.colorBuffer.alphaTest, compareFunc(s.colorBuffer.alphaFunc),
                 std::clamp(s.colorBuffer.alphaRef, 0.0f, 1.0f)};
  // Section 4.1.5 / 4.1.6: without a depth (stencil) buffer the test always passes.
  r.depthStencil.depthTest = s.depth.test && hasDepth;
  r.depthStencil.depthFunc = compareFunc(s.depth.func);
  r.depthStencil.depthWrite = s.depth.writeMask && s.depth.test && hasDepth;
  r.depthStencil.stencilTest = s.stencil.test && hasStencil;
  r.depthStencil.front = stencilFace(s.stencil.face[0], stencilBits);
  r.depthStencil.back = stencilFace(s.stencil.twoSide ? s.stencil.extBack : s.stencil.face[1], stencilBits);
  glint::BlendState& b = r.blend;
  b.enabled = s.colorBuffer.blend;
  b.srcRgb = blendFactor(s.colorBuffer.blendSrcRgb);
  b.dstRgb = blendFactor(s.colorBuffer.blendDstRgb);
  b.srcAlpha = blendFactor(s.colorBuffer.blendSrcAlpha);
  b.dstAlpha = blendFactor(s.colorBuffer.blendDstAlpha);
  b.equationRgb = blendEquation(s.colorBuffer.blendEquationRgb);
  b.equationAlpha = blendEquation(s.colorBuffer.blendEquationAlpha);
  b.constant = s.colorBuffer.blendColor;
  b.logicOpEnabled = s.colorBuffer.colorLogicOp;
  b.logicOp = glint::LogicOp(s.colorBuffer.logicOp - GL_CLEAR);
  b.colorWriteMask = uint8_t((s.colorBuffer.colorMask[0] ? 1 : 0) | (s.colorBuffer.colorMask[1] ? 2 : 0) |
                             (s.colorBuffer.colorMask[2] ? 4 : 0) | (s.colorBuffer.colorMask[3] ? 8 : 0));
  if (s.colorBuffer.drawBuffer == GL_NONE) b.colorWriteMask = 0;
  applyVertexRasterState(c, ra);  // glProvokingVertex (vertex_draws.cpp)
  // Draw buffers 1.. with their own mask or blend state (glColorMaski, glEnablei, glBlendFunci).
  const CoreFramebufferState& k = c.core30;
  r.blendPerTarget = k.indexedColorMask || k.indexedBlendEnable || k.indexedBlendFunc || k.indexedBlendEquation;
  for (int i = 1; r.blendPerTarget && i < kIndexedDrawBuffers; ++i) {
    const DrawBufferColorState d = drawBufferColorState(c, i);
    glint::BlendState& t = r.targetBlend[size_t(i - 1)];
    t = b;
    t.enabled = d.blend;
    t.srcRgb = blendFactor(d.srcRgb);
    t.dstRgb = blendFactor(d.dstRgb);
    t.srcAlpha = blendFactor(d.srcAlpha);
    t.dstAlpha = blendFactor(d.dstAlpha);
    t.equationRgb = blendEquation(d.equationRgb);
    t.equationAlpha = blendEquation(d.equationAlpha);
    t.colorWriteMask = uint8_t((d.colorMask[0] ? 1 : 0) | (d.colorMask[1] ? 2 : 0) | (d.colorMask[2] ? 4 : 0) | (d.colorMask[3] ? 8 : 0));
  }
  return r;
}

FixedFunctionState buildFixedFunctionState(const GlContext& c) {
  FixedFunctionState f;
  const ServerAttribs& s = c.s;
  f.modelview = c.modelview.top();
  f.projection = c.projection.top();
  f.normalize = s.transform.normalize;
  f.rescaleNormal = s.transform.rescaleNormal;
  FfLightingState& l = f.lighting;
  l.enabled = s.lighting.lighting;
  // Disabled lights and units without a complete texture are ignored by the fixed-function
  // program (ff_cache.cpp); their parameters are not copied (this runs on every state change).
  for (int i = 0; i < kMaxLights; ++i) {
    const Light& g = s.lighting.lights[i];
    if (!g.enabled) continue;
    l.lights[i] = {g.enabled, g.ambient, g.diffuse, g.specular, g.position, g.spotDirection, g.spotExponent,
                   g.spotCutoff, g.constantAttenuation, g.linearAttenuation, g.quadraticAttenuation};
  }
  l.modelAmbient = s.lighting.modelAmbient;
  l.localViewer = s.lighting.localViewer;
  l.twoSide = s.lighting.twoSide;
  l.separateSpecular = s.lighting.colorControl == GL_SEPARATE_SPECULAR_COLOR;
  l.front = material(s.lighting.material[0]);
  l.back = material(s.lighting.material[1]);
  l.colorMaterial = s.lighting.colorMaterial;
  l.colorMaterialFace = face(s.lighting.colorMaterialFace);
  l.colorMaterialMode = colorMaterialMode(s.lighting.colorMaterialMode);
  f.shadeModel = s.lighting.shadeModel == GL_FLAT ? FfShadeModel::Flat : FfShadeModel::Smooth;
  for (int u = 0; u < kMaxTextureUnits; ++u) {
    const TextureUnitState& tu = s.texture.unit[u];
    FfTextureUnit& fu = f.units[u];
    const TextureObject* t = effectiveTexture(c, u);
    if (!t) continue;
    const glint::SamplerState sampler = effectiveSampler(c, u, *t);
    if (!t->texture.isComplete(sampler)) continue;
    fu.target = highestPriorityTarget(tu.enabled[kTex1D], tu.enabled[kTex2D], tu.enabled[kTex3D], tu.enabled[kTexCube],
                                      tu.enabled[kTexRect]);
    fu.texture = &t->texture;
    fu.sampler = sampler;
    fu.baseFormat = baseFormatOf(*t);
    fu.lodBias = tu.env.lodBias;
    fu.envMode = envMode(tu.env.mode);
    fu.envColor = tu.env.color;
    fu.combineRgb = combineFunc(tu.env.combineRgb);
    fu.combineAlpha = combineFunc(tu.env.combineAlpha);
    for (int k = 0; k < 3; ++k) {
      fu.sourceRgb[k] = combineSource(tu.env.sourceRgb[k]);
      fu.sourceAlpha[k] = combineSource(tu.env.sourceAlpha[k]);
      fu.operandRgb[k] = combineOperand(tu.env.operandRgb[k]);
      fu.operandAlpha[k] = combineOperand(tu.env.operandAlpha[k]);
    }
    fu.rgbScale = tu.env.rgbScale;
    fu.alphaScale = tu.env.alphaScale;
    for (int k = 0; k < 4; ++k) fu.texGen[k] = {texGenMode(tu.gen[k]), tu.gen[k].objectPlane, tu.gen[k].eyePlane};
    fu.textureMatrix = c.textureMatrix[u].top();
    fu.coordReplace = tu.env.coordReplace && s.point.sprite;
  }
  f.colorSum = s.fog.colorSum;
  f.fog.enabled = s.fog.enabled;
  f.fog.mode = s.fog.mode == GL_LINEAR ? FfFogMode::Linear : s.fog.mode == GL_EXP2 ? FfFogMode::Exp2 : FfFogMode::Exp;
  f.fog.density = s.fog.density;
  f.fog.start = s.fog.start;
  f.fog.end = s.fog.end;
  f.fog.color = s.fog.color;
  f.fog.source = s.fog.coordSource == GL_FOG_COORDINATE ? FfFogSource::FogCoordinate : FfFogSource::FragmentDepth;
  for (int i = 0; i < kMaxClipPlanes; ++i) {
    if (s.transform.clipPlaneEnabled[i]) f.clipPlaneMask |= uint8_t(1u << i);
    f.clipPlanes[i] = s.transform.clipPlane[i];
  }
  f.point.size = s.point.size;
  f.point.minSize = s.point.sizeMin;
  f.point.maxSize = s.point.sizeMax;
  f.point.fadeThreshold = s.point.fadeThreshold;
  f.point.distanceAttenuation[0] = s.point.distanceAttenuation.x;
  f.point.distanceAttenuation[1] = s.point.distanceAttenuation.y;
  f.point.distanceAttenuation[2] = s.point.distanceAttenuation.z;
  return f;
}

const TextureObject* effectiveTexture(const GlContext& c, int unit) {
  const TextureUnitState& tu = c.s.texture.unit[unit];
  for (int t : {kTexCube, kTex3D, kTexRect, kTex2D, kTex1D})
    if (tu.enabled[t]) return tu.bound[t].get();
  return nullptr;
}

void flushRendering(GlContext& c) {
  if (c.batch.pending() && !c.insideBeginEnd) submitPendingBatch(c);
  if (c.device && c.device->hasPendingWork()) c.device->flush();
  c.frame.clear();
  if (c.fixedFunction) c.fixedFunction->resetFrame();
  c.drawSerial = 0;
  c.drawProgram = nullptr;
  c.drawState = nullptr;
  c.drawTarget = nullptr;
}

bool prepareDraw(GlContext& c, const glint::Program** program, const glint::RenderState** state,
                 glint::Framebuffer** target) {
  if (c.drawSerial == c.stateSerial && c.drawProgram) {
    *program = c.drawProgram;
    *state = c.drawState;
    *target = c.drawTarget;
    return *target != nullptr;
  }
  glint::Framebuffer* fb = drawFramebuffer(c);
  if (!fb || !fb->isComplete()) return false;
  FixedFunctionState ffs = buildFixedFunctionState(c);
  // Keep the textures the program samples alive until the flush.
  for (int u = 0; u < kMaxTextureUnits; ++u)
    if (ffs.units[u].texture) {
      const TextureObject* t = effectiveTexture(c, u);
      for (int k = 0; k < kTexTargetCount; ++k)
        if (c.s.texture.unit[u].bound[k].get() == t) c.frame.keepAlive.push_back(c.s.texture.unit[u].bound[k]);
    }
  const glint::Program& p = c.fixedFunction->program(ffs);
  c.frame.renderStates.push_back(buildRenderState(c));
  c.drawSerial = c.stateSerial;
  c.drawProgram = &p;
  c.drawState = &c.frame.renderStates.back();
  c.drawTarget = fb;
  *program = c.drawProgram;
  *state = c.drawState;
  *target = fb;
  return true;
}

void drawAttributes(GlContext& c, GLenum mode, std::span<const glint::VertexAttribute> attributes, uint32_t first,
                    uint32_t count, const glint::IndexInput* indices) {
  if (count == 0) return;
  // GL 3.0 section 4.4.4.4: drawing into an incomplete framebuffer object is an error.
  if (GLenum e = drawFramebufferError(c)) return setError(c, e);
  if (!conditionalRenderPasses(c)) return;  // GL 3.0 section 2.14 (queries.cpp)
  glint::IndexInput elementRules;
  if (indices) {
    // Primitive restart and glDraw*BaseVertex's offset (vertex_draws.cpp).
    elementRules = *indices;
    applyElementRules(c, elementRules);
    indices = &elementRules;
  }
  if (drawWithProgram(c, mode, attributes, first, count, indices)) return;  // glUseProgram's program
  const glint::Program* program;
  const glint::RenderState* state;
  glint::Framebuffer* target;
  if (!prepareDraw(c, &program, &state, &target)) return;
  glint::DrawCall call;
  call.primitive = primitiveOf(mode);
  call.attributes = attributes;
  call.first = first;
  call.count = count;
  call.indices = indices;
  call.edgeFlagAttribute = kAttribEdgeFlag;
  call.program = program;
  call.state = state;
  call.target = target;
  call.rasterizerDiscard = rasterizerDiscard(c);
  // glDraw*Instanced (GL 3.1) without a program: each instance is the same geometry.
  const int instances = c.bufferPrivate ? bufferState(c).draw.instances : 1;
  for (int i = 0; i < instances; ++i) c.device->draw(call);
}

namespace {

// The material property a batch carries per vertex (VertexBatch::trackedMaterialPname).
Vec4 trackedMaterialValue(const GlContext& c) {
  const Material& m = c.s.lighting.material[c.batch.trackedMaterialFace == GL_BACK ? 1 : 0];
  switch (c.batch.trackedMaterialPname) {
    case GL_AMBIENT: return m.ambient;
    case GL_SPECULAR: return m.specular;
    case GL_EMISSION: return m.emission;
    default: return m.diffuse;  // GL_DIFFUSE, GL_AMBIENT_AND_DIFFUSE
  }
}

bool colorMaterialCanCarry(GLenum pname) {
  return pname == GL_AMBIENT || pname == GL_DIFFUSE || pname == GL_SPECULAR || pname == GL_EMISSION ||
         pname == GL_AMBIENT_AND_DIFFUSE;
}

// Draws the batch so far and restarts the current glBegin with the vertices the rest of the
// primitive still needs (lit again with the state that follows). Exact at primitive boundaries
// of independent primitives; inside connected ones the carried vertices take the new state.
void splitBatch(GlContext& c) {
  VertexBatch& b = c.batch;
  const uint32_t n = b.count - b.beginStart;
  std::vector<uint32_t> carry;
  const int k = independentVertexCount(b.mode);
  if (k > 0) {
    for (uint32_t i = b.count - n % uint32_t(k); i < b.count; ++i) carry.push_back(i);
  } else if (n > 0) {
    const uint32_t last = b.count - 1, first = b.beginStart;
    switch (b.mode) {
      case GL_LINE_STRIP: carry = {last}; break;
      case GL_TRIANGLE_FAN: case GL_POLYGON: carry = n >= 2 ? std::vector<uint32_t>{first, last} : std::vector<uint32_t>{first}; break;
      case GL_QUAD_STRIP: carry = n >= 2 ? std::vector<uint32_t>{last - 1, last} : std::vector<uint32_t>{last}; break;
      case GL_TRIANGLE_STRIP:
        // An odd count of triangles so far: repeat a vertex so that the next triangle keeps its
        // place in the strip's alternating winding.
        if (n < 2) carry = {last};
        else if (n % 2 == 0) carry = {last - 1, last};
        else carry = {last - 1, last - 1, last};
        break;
      default: return;  // GL_LINE_LOOP closes on its first vertex: keep it in one draw
    }
  }
  std::array<std::vector<Vec4>, kAttribCount> kept;
  for (int a = 0; a < kAttribCount; ++a)
    for (uint32_t i : carry) kept[a].push_back(b.attribs[a][i]);
  const GLenum mode = b.mode;
  // Independent primitives: draw the complete ones; connected ones: draw everything (the
  // pipeline drops an incomplete primitive).
  const uint32_t drawn = k > 0 ? b.count - uint32_t(carry.size()) : b.count;
  for (auto& a : b.attribs) a.resize(drawn);
  b.count = drawn;
  submitPendingBatch(c);
  b.clear();
  b.mode = mode;
  for (int a = 0; a < kAttribCount; ++a) b.attribs[a] = std::move(kept[a]);
  b.count = uint32_t(carry.size());
  b.beginStart = 0;
}

}  // namespace

void prepareMaterialChange(GlContext& c, GLenum face, GLenum pname) {
  VertexBatch& b = c.batch;
  if (b.count == 0) return;
  const int k = independentVertexCount(b.mode);
  const uint32_t inBegin = b.count - b.beginStart;
  // Nothing of the current primitive lit yet: what precedes is drawn with the old material.
  if (inBegin == 0 || (k > 0 && inBegin % uint32_t(k) == 0)) {
    if (b.trackedMaterialPname == 0) {
      const GLenum mode = b.mode;
      submitPendingBatch(c);
      b.mode = mode;
      return;
    }
  }
  if (b.trackedMaterialPname == pname && b.trackedMaterialFace == face) return;
  const LightingState& l = c.s.lighting;
  if (b.trackedMaterialPname == 0 && l.lighting && !l.colorMaterial && colorMaterialCanCarry(pname)) {
    // Carry the property in the colour stream from here on (the colour is unused while lit
    // without COLOR_MATERIAL); the vertices so far carry the old value.
    b.trackedMaterialPname = pname;
    b.trackedMaterialFace = face;
    const Vec4 old = trackedMaterialValue(c);
    for (Vec4& color : b.attribs[kAttribColor]) color = old;
    return;
  }
  splitBatch(c);
}

void drawBatch(GlContext& c, GLenum mode, const VertexBatch& b) {
  if (b.count == 0) return;
  if (b.trackedMaterialPname != 0) {
    // Draw as COLOR_MATERIAL of the carried property would (section 2.14.3), then restore.
    LightingState& l = c.s.lighting;
    const LightingState saved = l;
    l.colorMaterial = true;
    l.colorMaterialFace = b.trackedMaterialFace;
    l.colorMaterialMode = b.trackedMaterialPname;
    ++c.stateSerial;
    auto copy = std::make_shared<VertexBatch>(b);
    copy->trackedMaterialPname = 0;
    c.frame.keepAlive.push_back(copy);  // the draw may read the streams until the flush
    drawBatch(c, mode, *copy);
    l = saved;
    ++c.stateSerial;
    return;
  }
  if (c.feedback.renderMode != GL_RENDER) return feedbackDraw(c, mode, b);
  std::array<glint::VertexAttribute, kAttribCount> attribs{};
  for (int i = 0; i < kAttribCount; ++i) {
    attribs[i].data = b.attribs[i].data();
    attribs[i].sizeBytes = b.attribs[i].size() * sizeof(glint::Vec4);
    attribs[i].components = 4;
    attribs[i].stride = sizeof(glint::Vec4);
  }
  drawAttributes(c, mode, attribs, 0, b.count, nullptr);
}

void submitPendingBatch(GlContext& c) {
  if (!c.batch.pending()) return;
  // Stop recursion: drawing itself may consult state but never changes it.
  VertexBatch& b = c.batch;
  drawBatch(c, b.mode, b);
  b.clear();
}

void beginPrimitive(GlContext& c, GLenum mode) {
  if (mode > GL_POLYGON && mode != GL_PATCHES) return setError(c, GL_INVALID_ENUM);
  if (c.insideBeginEnd) return setError(c, GL_INVALID_OPERATION);
  if (GLenum e = programDrawModeError(c, mode)) return setError(c, e);
  if (c.boundFramebuffer != 0) {
    glint::Framebuffer* fb = drawFramebuffer(c);
    if (!fb || !fb->isComplete()) return setError(c, GL_INVALID_FRAMEBUFFER_OPERATION_EXT);
  }
  if (c.batch.pending() && (c.batch.mode != mode || independentVertexCount(mode) == 0)) submitPendingBatch(c);
  c.batch.mode = mode;
  c.batch.beginStart = c.batch.count;
  c.insideBeginEnd = true;
  c.beginMode = mode;
}

void endPrimitive(GlContext& c) {
  if (!c.insideBeginEnd) return setError(c, GL_INVALID_OPERATION);
  c.insideBeginEnd = false;
  VertexBatch& b = c.batch;
  int k = independentVertexCount(b.mode);
  if (k > 0) {
    // Drop an incomplete trailing primitive so the next glBegin's vertices line up (2.6.1).
    uint32_t n = b.count - b.beginStart;
    uint32_t keep = b.beginStart + n - n % uint32_t(k);
    if (keep != b.count) {
      for (auto& a : b.attribs) a.resize(keep);
      b.count = keep;
    }
  } else {
    submitPendingBatch(c);
  }
  // Large batches are drawn at once so memory stays bounded.
  if (b.count >= 65536) submitPendingBatch(c);
}

void emitVertex(GlContext& c, const glint::Vec4& position) {
  VertexBatch& b = c.batch;
  const CurrentState& cur = c.s.current;
  b.attribs[kAttribPosition].push_back(position);
  b.attribs[kAttribNormal].push_back({cur.normal, 0.0f});
  b.attribs[kAttribColor].push_back(b.trackedMaterialPname ? trackedMaterialValue(c) : cur.color);
  b.attribs[kAttribSecondaryColor].push_back(cur.secondaryColor);
  b.attribs[kAttribFogCoord].push_back({cur.fogCoord, 0.0f, 0.0f, 1.0f});
  b.attribs[kAttribEdgeFlag].push_back({cur.edgeFlag ? 1.0f : 0.0f, 0.0f, 0.0f, 1.0f});
  for (int u = 0; u < kMaxTextureUnits; ++u) b.attribs[kAttribTexCoord0 + u].push_back(cur.texCoord[u]);
  ++b.count;
  if (c.shaderPrivate) recordGenericVertex(c);  // generic attributes of this vertex (shader_attribs.cpp)
}

void setCurrentColor(GlContext& c, const glint::Vec4& color) {
  c.s.current.color = color;
  // Section 2.14.3: with COLOR_MATERIAL the selected material properties track the colour.
  LightingState& l = c.s.lighting;
  if (!l.colorMaterial) return;
  for (int f = 0; f < 2; ++f) {
    if (f == 0 && l.colorMaterialFace == GL_BACK) continue;
    if (f == 1 && l.colorMaterialFace == GL_FRONT) continue;
    Material& m = l.material[f];
    switch (l.colorMaterialMode) {
      case GL_EMISSION: m.emission = color; break;
      case GL_AMBIENT: m.ambient = color; break;
      case GL_DIFFUSE: m.diffuse = color; break;
      case GL_SPECULAR: m.specular = color; break;
      default: m.ambient = m.diffuse = color; break;
    }
  }
}

}  // namespace glint::gl
