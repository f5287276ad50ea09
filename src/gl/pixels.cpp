// The pixel operations (GL 1.5 sections 2.13, 3.6, 3.7, 4.3): pixel store / transfer / map / zoom
// entry points, the raster position (glRasterPos, glWindowPos), glBitmap, glDrawPixels,
// glReadPixels and glCopyPixels.
//
// Bitmaps and pixel rectangles become fragments through the core pipeline: each is drawn as one
// window-aligned quad whose fragment shader fetches the group covering the fragment (zoomed per
// section 3.6.4, "Final Conversion" / "Conversion to Fragments"), so the fragments pass the same
// per-fragment operations as any primitive (scissor, alpha, stencil, depth, blending, logic op,
// masks). Fragments of glBitmap and glDrawPixels / glCopyPixels are textured and fogged like any
// others (sections 3.6.5, 3.7: "treated as a fragment" with the raster position's texture
// coordinates; fog with coordinate 0, as Mesa does): when texturing or fog is on, the
// fixed-function fragment program finishes the colour. Stencil-index rectangles are written to the stencil buffer directly
// (section 4.3.1: only the scissor and the stencil write mask apply). Memory reads and writes of
// framebuffer images flush the device first.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <memory>
#include <vector>

#include "gl/context.h"
#include "gl/draw.h"
#include "gl/feedback.h"
#include "gl/ff_program.h"
#include "gl/pixel_buffers.h"
#include "gl/pixel_transfer.h"

using namespace glint::gl;
using glint::Vec4;

namespace {

// ---------------------------------------------------------------------------------------------
// Framebuffer access (after flushRendering)

Vec4 readColor(const glint::Image& img, int x, int y) {
  if (img.format() == glint::Format::RGBA32F) {
    Vec4 v;
    std::memcpy(&v, img.texel(x, y), sizeof v);
    return v;
  }
  const uint8_t* p = img.texel(x, y);
  return {p[0] / 255.0f, p[1] / 255.0f, p[2] / 255.0f, p[3] / 255.0f};
}

float readDepth(const glint::Image& img, int x, int y) {
  if (img.format() == glint::Format::Depth32F) {
    float d;
    std::memcpy(&d, img.texel(x, y), 4);
    return d;
  }
  uint32_t v;
  std::memcpy(&v, img.texel(x, y), 4);
  return float(double(v & 0xffffffu) / 16777215.0);
}

// Reads a w x h rectangle at (x, y) of colour (RGBA), depth (x) or stencil (x); outside the
// framebuffer the values are undefined in GL, here zero.
std::vector<Vec4> readRect(const glint::Image* img, PixelKind kind, int x, int y, int w, int h) {
  std::vector<Vec4> out(size_t(w) * size_t(h), Vec4{0.0f, 0.0f, 0.0f, 1.0f});
  if (!img) return out;
  for (int j = 0; j < h; ++j) {
    const int yy = y + j;
    if (yy < 0 || yy >= img->height()) continue;
    for (int i = 0; i < w; ++i) {
      const int xx = x + i;
      if (xx < 0 || xx >= img->width()) continue;
      Vec4& o = out[size_t(j) * size_t(w) + size_t(i)];
      switch (kind) {
        case PixelKind::Color: o = readColor(*img, xx, yy); break;
        case PixelKind::Depth: o.x = readDepth(*img, xx, yy); break;
        default: o.x = float(*img->texel(xx, yy)); break;
      }
    }
  }
  return out;
}

// The window rectangle [x0, x1) x [y0, y1) of pixels whose centres lie in the zoomed group
// rectangle (section 3.6.4: corners (xr + zx n, yr + zy m) and (xr + zx (n+1), yr + zy (m+1))).
void zoomedSpan(float origin, float zoom, int n, int* lo, int* hi) {
  float a = origin + zoom * float(n), b = origin + zoom * float(n + 1);
  if (a > b) std::swap(a, b);
  *lo = int(std::ceil(a - 0.5f));
  *hi = int(std::ceil(b - 0.5f));
}

// Section 4.3.1: stencil indices go straight to the stencil buffer through the scissor and the
// front stencil write mask.
void writeStencilRect(GlContext& c, glint::Framebuffer& fb, const std::vector<Vec4>& groups, int w, int h, float xr,
                      float yr, float zx, float zy) {
  glint::Image* st = fb.stencil();
  if (!st) return;
  flushRendering(c);
  const ScissorBoxState& sc = c.s.scissor;
  const uint8_t mask = uint8_t(c.s.stencil.face[0].writeMask & 0xff);
  for (int j = 0; j < h; ++j) {
    int y0, y1;
    zoomedSpan(yr, zy, j, &y0, &y1);
    for (int i = 0; i < w; ++i) {
      int x0, x1;
      zoomedSpan(xr, zx, i, &x0, &x1);
      const uint8_t value = uint8_t(int64_t(std::floor(groups[size_t(j) * size_t(w) + size_t(i)].x)) & 0xff);
      for (int y = std::max(y0, 0); y < std::min(y1, st->height()); ++y) {
        if (sc.enabled && (y < sc.y || y >= sc.y + sc.height)) continue;
        for (int x = std::max(x0, 0); x < std::min(x1, st->width()); ++x) {
          if (sc.enabled && (x < sc.x || x >= sc.x + sc.width)) continue;
          uint8_t* p = st->texel(x, y);
          *p = uint8_t((*p & ~mask) | (value & mask));
        }
      }
    }
  }
}

// ---------------------------------------------------------------------------------------------
// Pixel rectangles as fragments

enum class RectMode : uint8_t { Color, Depth, Bitmap };

struct PixelRect {
  RectMode mode = RectMode::Color;
  int w = 0, h = 0;
  float xr = 0.0f, yr = 0.0f, zx = 1.0f, zy = 1.0f;
  std::vector<Vec4> groups;  // colour (Color), depth in x (Depth), bit in x (Bitmap)
  Vec4 color{1.0f, 1.0f, 1.0f, 1.0f};  // the raster colour (Depth, Bitmap)
  // Texturing and fog: the fixed-function fragment shader that finishes each fragment's colour
  // (null when both are off), its varyings (constant: the raster position's texture coordinates
  // and fog distance) and where the colour goes among them.
  const glint::FragmentShader* shade = nullptr;
  std::array<float, glint::kMaxVaryings> varyings{};
  int colorVarying = -1;
};

class PixelRectVertexShader final : public glint::VertexShader {
 public:
  void run(const glint::VertexInput& in, glint::VertexOutput& out) const override { out.position = in.attributes[0]; }
};

class PixelRectFragmentShader final : public glint::FragmentShader {
 public:
  explicit PixelRectFragmentShader(std::shared_ptr<const PixelRect> rect) : rect_(std::move(rect)) {}
  void run(const glint::FragmentInput& in, glint::FragmentOutput& out) const override {
    const PixelRect& r = *rect_;
    uint32_t discard = 0;
    for (int lane = 0; lane < glint::simd::kLanes; ++lane) {
      // The group whose zoomed rectangle holds this pixel centre.
      const int i = int(std::floor((in.fragCoord.x[lane] - r.xr) / r.zx));
      const int j = int(std::floor((in.fragCoord.y[lane] - r.yr) / r.zy));
      Vec4 c = r.color;
      float depth = in.fragCoord.z[lane];
      if (i < 0 || j < 0 || i >= r.w || j >= r.h) {
        discard |= 1u << lane;
      } else {
        const Vec4& g = r.groups[size_t(j) * size_t(r.w) + size_t(i)];
        switch (r.mode) {
          case RectMode::Color: c = g; break;
          case RectMode::Depth: depth = g.x; break;
          case RectMode::Bitmap:
            if (g.x == 0.0f) discard |= 1u << lane;
            break;
        }
      }
      out.color[0].x.set(lane, c.x);
      out.color[0].y.set(lane, c.y);
      out.color[0].z.set(lane, c.z);
      out.color[0].w.set(lane, c.w);
      out.depth.set(lane, depth);
    }
    if (r.shade) {
      glint::simd::Float varyings[glint::kMaxVaryings];
      for (int i = 0; i < glint::kMaxVaryings; ++i) varyings[i] = glint::simd::Float(r.varyings[size_t(i)]);
      varyings[r.colorVarying] = out.color[0].x;
      varyings[r.colorVarying + 1] = out.color[0].y;
      varyings[r.colorVarying + 2] = out.color[0].z;
      varyings[r.colorVarying + 3] = out.color[0].w;
      glint::FragmentInput shaded = in;
      shaded.varyings = varyings;
      shaded.frontFacing = true;
      glint::FragmentOutput result = out;
      r.shade->run(shaded, result);
      out.color[0] = result.color[0];
    }
    out.discard(glint::simd::Mask::fromBits(discard));
  }

 private:
  std::shared_ptr<const PixelRect> rect_;
};

struct PixelRectProgram {
  PixelRectVertexShader vertex;
  PixelRectFragmentShader fragment;
  glint::Program program;
  explicit PixelRectProgram(std::shared_ptr<const PixelRect> rect) : fragment(std::move(rect)) {
    program.vertex = &vertex;
    program.fragment = &fragment;
    program.attributeMask = 1;
    program.varyingCount = 0;
    program.mayDiscard = true;
  }
};

// Sets up PixelRect::shade when texturing or fog applies: the fixed-function program of the
// current state without lighting (the raster colour is already lit) or colour sum, fed the raster
// position's texture coordinates (after texgen and the texture matrix).
void attachTextureAndFog(GlContext& c, PixelRect& rect) {
  FixedFunctionState ffs = buildFixedFunctionState(c);
  bool textured = false;
  for (int u = 0; u < kMaxTextureUnits; ++u) textured |= ffs.units[u].texture != nullptr;
  if (!textured && !ffs.fog.enabled) return;
  ffs.lighting.enabled = false;
  ffs.lighting.twoSide = false;
  ffs.colorSum = false;
  const glint::Program& program = c.fixedFunction->program(ffs);  // lives until the flush
  const FfVaryingLayout layout = ffVaryingLayout(ffs);
  const RasterPosState& r = c.pixels.raster;
  for (int u = 0; u < kMaxTextureUnits; ++u)
    if (layout.texCoord[u] >= 0)
      for (int k = 0; k < 4; ++k) rect.varyings[size_t(layout.texCoord[u] + k)] = r.texCoords[size_t(u)][k];
  // Mesa's pixel fragments carry fog coordinate 0 (so linear fog with start >= 0 and the
  // exponential modes leave them as they are); glint matches that rather than using the raster
  // distance, which is what programs tested against Mesa expect to see.
  if (layout.fogCoord >= 0) rect.varyings[size_t(layout.fogCoord)] = 0.0f;
  rect.colorVarying = layout.frontColor;
  rect.shade = program.fragment;
}

// Queues the rectangle's fragments at raster depth `z` (window) through the current per-fragment
// state. The rectangle covers [xr, xr + zx w] x [yr, yr + zy h].
void drawPixelRect(GlContext& c, std::shared_ptr<PixelRect> rect, float z) {
  glint::Framebuffer* fb = drawFramebuffer(c);
  if (!fb || !fb->isComplete() || rect->w <= 0 || rect->h <= 0) return;
  attachTextureAndFog(c, *rect);
  const float fw = float(fb->width()), fh = float(fb->height());
  if (fw <= 0.0f || fh <= 0.0f) return;
  glint::RenderState rs = buildRenderState(c);
  // Pixel fragments are not polygons: no culling, offset, stipple, polygon mode or user clipping,
  // and window coordinates map 1:1 (the quad is given in clip space of a full-window viewport).
  rs.viewport = {0.0f, 0.0f, fw, fh, 0.0f, 1.0f};
  rs.raster.cull = glint::CullMode::None;
  rs.raster.frontMode = rs.raster.backMode = glint::PolygonMode::Fill;
  rs.raster.offsetFill = rs.raster.offsetLine = rs.raster.offsetPoint = false;
  rs.raster.polygonStipple = false;
  rs.raster.clipDistanceMask = 0;
  rs.raster.depthClamp = true;  // the raster z was clipped already; keep z exactly as given
  c.frame.renderStates.push_back(rs);
  const glint::RenderState* state = &c.frame.renderStates.back();

  auto program = std::make_shared<PixelRectProgram>(rect);
  program->program.writesDepth = rect->mode == RectMode::Depth;
  c.frame.keepAlive.push_back(program);
  c.frame.keepAlive.push_back(rect);

  const float x0 = rect->xr, x1 = rect->xr + rect->zx * float(rect->w);
  const float y0 = rect->yr, y1 = rect->yr + rect->zy * float(rect->h);
  const float zNdc = 2.0f * std::clamp(z, 0.0f, 1.0f) - 1.0f;
  auto clip = [&](float x, float y) { return Vec4{2.0f * x / fw - 1.0f, 2.0f * y / fh - 1.0f, zNdc, 1.0f}; };
  const Vec4 quad[4] = {clip(x0, y0), clip(x1, y0), clip(x0, y1), clip(x1, y1)};
  glint::VertexAttribute position;
  position.data = quad;
  position.sizeBytes = sizeof quad;
  position.components = 4;
  glint::DrawCall call;
  call.primitive = glint::Primitive::TriangleStrip;
  call.attributes = std::span<const glint::VertexAttribute>(&position, 1);
  call.count = 4;
  call.program = &program->program;
  call.state = state;
  call.target = fb;
  c.device->draw(call);
  // The cached fixed-function draw state stays valid: nothing of GL's state changed.
}

// Applies the pixel transfer operations that unpacking at call time left out (display lists
// unpack at compile time but transfer at execution, section 5.4) and the final clamp.
void transferGroups(const PixelTransferState& t, GLenum format, std::vector<Vec4>& groups) {
  switch (pixelKindOf(format)) {
    case PixelKind::Color:
      for (Vec4& g : groups) g = glint::clamp(transferColor(t, g), 0.0f, 1.0f);
      break;
    case PixelKind::ColorIndex:
      for (Vec4& g : groups) {
        const float index = float(std::ldexp(double(g.x), t.indexShift) + t.indexOffset);
        g = glint::clamp(colorIndexToRgba(t, index), 0.0f, 1.0f);
      }
      break;
    case PixelKind::Depth:
      for (Vec4& g : groups) g.x = std::clamp(transferDepth(t, g.x), 0.0f, 1.0f);
      break;
    case PixelKind::Stencil:
      for (Vec4& g : groups) g.x = transferStencilIndex(t, g.x);
      break;
    case PixelKind::DepthStencil:
      for (Vec4& g : groups) g = {std::clamp(transferDepth(t, g.x), 0.0f, 1.0f), transferStencilIndex(t, g.y), 0.0f, 1.0f};
      break;
  }
}

// glDrawPixels / glCopyPixels after unpacking and transfer: groups ready for the framebuffer.
void drawGroups(GlContext& c, PixelKind kind, std::vector<Vec4> groups, int w, int h) {
  const RasterPosState& r = c.pixels.raster;
  glint::Framebuffer* fb = drawFramebuffer(c);
  if (!fb) return;
  if (kind == PixelKind::Stencil) {
    writeStencilRect(c, *fb, groups, w, h, r.window.x, r.window.y, c.pixels.zoomX, c.pixels.zoomY);
    return;
  }
  auto rect = std::make_shared<PixelRect>();
  rect->mode = kind == PixelKind::Depth ? RectMode::Depth : RectMode::Color;
  rect->w = w;
  rect->h = h;
  rect->xr = r.window.x;
  rect->yr = r.window.y;
  rect->zx = c.pixels.zoomX;
  rect->zy = c.pixels.zoomY;
  rect->groups = std::move(groups);
  rect->color = r.color;
  if (rect->zx == 0.0f || rect->zy == 0.0f) return;
  drawPixelRect(c, std::move(rect), r.window.z);
}

// ---------------------------------------------------------------------------------------------
// Raster position (section 2.13)

// Section 2.11.4's coordinate generation for one vertex, on the CPU: the enabled coordinates of
// `current` replaced by their generated values (for the raster position of a unit that does not
// texture, which the fixed-function program leaves out).
Vec4 generatedTexCoord(const GlContext& c, const TextureUnitState& tu, const Vec4& object, const Vec4& eye,
                       Vec4 current) {
  glint::Vec3 n = (glint::transpose(glint::inverse(c.modelview.top())) * Vec4{c.s.current.normal, 0.0f}).xyz();
  if (c.s.transform.normalize) n = glint::normalize(n);
  const glint::Vec3 e = glint::normalize(eye.xyz());
  const glint::Vec3 refl = e - n * (2.0f * glint::dot(n, e));
  const float m = 2.0f * std::sqrt(refl.x * refl.x + refl.y * refl.y + (refl.z + 1.0f) * (refl.z + 1.0f));
  for (int k = 0; k < 4; ++k) {
    const TexGenCoord& g = tu.gen[size_t(k)];
    if (!g.enabled) continue;
    switch (g.mode) {
      case GL_OBJECT_LINEAR: current[k] = glint::dot(g.objectPlane, object); break;
      case GL_EYE_LINEAR: current[k] = glint::dot(g.eyePlane, eye); break;
      case GL_SPHERE_MAP: if (k < 2 && m > 0.0f) current[k] = (k == 0 ? refl.x : refl.y) / m + 0.5f; break;
      case GL_REFLECTION_MAP: if (k < 3) current[k] = k == 0 ? refl.x : k == 1 ? refl.y : refl.z; break;
      case GL_NORMAL_MAP: if (k < 3) current[k] = k == 0 ? n.x : k == 1 ? n.y : n.z; break;
      default: break;
    }
  }
  return current;
}

// Lit colour and transformed texture coordinate of the current raster position, from the
// fixed-function vertex shader run on one vertex (so lighting, texgen and the texture matrix
// apply exactly as for a glVertex).
void shadeRasterVertex(GlContext& c, const Vec4& object, RasterPosState& r) {
  r.color = c.s.current.color;
  r.secondaryColor = c.s.current.secondaryColor;
  for (int u = 0; u < kMaxTextureUnits; ++u) r.texCoords[size_t(u)] = c.textureMatrix[u].top() * c.s.current.texCoord[u];
  r.texCoord = r.texCoords[0];
  if (!c.fixedFunction) return;
  const FixedFunctionState ffs = buildFixedFunctionState(c);
  const glint::Program& program = c.fixedFunction->program(ffs);
  if (!program.vertex) return;
  const FfVaryingLayout layout = ffVaryingLayout(ffs);
  glint::VertexInput in{};
  in.vertexId = glint::simd::Int(0);
  in.active = glint::simd::Mask::firstLanes(1);
  auto set = [&](int slot, Vec4 v) {
    in.attributes[slot] = glint::Vec4v(glint::simd::Float(v.x), glint::simd::Float(v.y), glint::simd::Float(v.z),
                                       glint::simd::Float(v.w));
  };
  for (int i = 0; i < glint::kMaxAttributes; ++i) set(i, {0.0f, 0.0f, 0.0f, 1.0f});
  const CurrentState& cur = c.s.current;
  set(kAttribPosition, object);
  set(kAttribNormal, {cur.normal, 0.0f});
  set(kAttribColor, cur.color);
  set(kAttribSecondaryColor, cur.secondaryColor);
  set(kAttribFogCoord, {cur.fogCoord, 0.0f, 0.0f, 1.0f});
  set(kAttribEdgeFlag, {1.0f, 0.0f, 0.0f, 1.0f});
  for (int u = 0; u < kMaxTextureUnits; ++u) set(kAttribTexCoord0 + u, cur.texCoord[u]);
  glint::VertexOutput out{};
  program.vertex->run(in, out);
  auto read4 = [&](int at) { return Vec4{out.varyings[at][0], out.varyings[at + 1][0], out.varyings[at + 2][0], out.varyings[at + 3][0]}; };
  if (layout.frontColor >= 0) r.color = read4(layout.frontColor);
  if (layout.frontSecondary >= 0) r.secondaryColor = read4(layout.frontSecondary);
  for (int u = 0; u < kMaxTextureUnits; ++u)
    if (layout.texCoord[u] >= 0) r.texCoords[size_t(u)] = read4(layout.texCoord[u]);
  // The program has coordinates only for units that texture; on the others the raster position
  // still carries generated coordinates (section 2.13: processed as a vertex's are), as on Mesa.
  const Vec4 eye = c.modelview.top() * object;
  for (int u = 0; u < kMaxTextureUnits; ++u) {
    const TextureUnitState& tu = c.s.texture.unit[size_t(u)];
    if (layout.texCoord[u] >= 0 || !(tu.gen[0].enabled || tu.gen[1].enabled || tu.gen[2].enabled || tu.gen[3].enabled))
      continue;
    r.texCoords[size_t(u)] = c.textureMatrix[u].top() * generatedTexCoord(c, tu, object, eye, cur.texCoord[u]);
  }
  r.texCoord = r.texCoords[0];
}

void rasterPos(float x, float y, float z, float w) {
  listable([=](GlContext& c) {
    if (!beginStateChange(c)) return;
    RasterPosState& r = c.pixels.raster;
    const Vec4 object{x, y, z, w};
    const Vec4 eye = c.modelview.top() * object;
    const Vec4 clip = c.projection.top() * eye;
    // Section 2.13: the raster position is valid when the point survives clipping (view volume
    // and the enabled user planes).
    bool valid = clip.x >= -clip.w && clip.x <= clip.w && clip.y >= -clip.w && clip.y <= clip.w &&
                 clip.z >= -clip.w && clip.z <= clip.w && clip.w > 0.0f;
    for (int i = 0; i < kMaxClipPlanes && valid; ++i)
      if (c.s.transform.clipPlaneEnabled[size_t(i)] && glint::dot(c.s.transform.clipPlane[size_t(i)], eye) < 0.0f)
        valid = false;
    r.valid = valid;
    if (!valid) return;
    const glint::RenderState rs = buildRenderState(c);
    r.window = windowFromClip(rs.viewport, clip);
    r.distance = c.s.fog.coordSource == GL_FOG_COORDINATE ? c.s.current.fogCoord
                                                          : std::sqrt(eye.x * eye.x + eye.y * eye.y + eye.z * eye.z);
    r.index = c.s.current.index;
    shadeRasterVertex(c, object, r);
  });
}

// ARB_window_pos / GL 1.4 section 2.13: window coordinates given directly; z maps through the
// depth range; colour and texture coordinates are the current ones, untransformed and unlit.
void windowPos(float x, float y, float z) {
  listable([=](GlContext& c) {
    if (!beginStateChange(c)) return;
    RasterPosState& r = c.pixels.raster;
    const double n = c.s.viewport.nearDepth, f = c.s.viewport.farDepth;
    r.window = {x, y, float(n + std::clamp(double(z), 0.0, 1.0) * (f - n)), 1.0f};
    r.valid = true;
    r.distance = c.s.fog.coordSource == GL_FOG_COORDINATE ? c.s.current.fogCoord : 0.0f;
    r.color = c.s.current.color;
    r.secondaryColor = c.s.current.secondaryColor;
    r.index = c.s.current.index;
    for (int u = 0; u < kMaxTextureUnits; ++u) r.texCoords[size_t(u)] = c.s.current.texCoord[u];
    r.texCoord = r.texCoords[0];
  });
}

// ---------------------------------------------------------------------------------------------
// Pixel maps

// A pixel command's data read when it is called (compiled or not) from an unpack buffer: the
// error is recorded at once while compiling (as Mesa's display lists do; the list then holds no
// data), otherwise it is returned for the command to record in its order of checks.
GLenum unpackNowError(GlContext& c, GLenum error) {
  if (error != GL_NO_ERROR && c.compilingList) return setError(c, error), GL_NO_ERROR;
  return error;
}

template <class T>
void pixelMap(GLenum map, GLsizei mapsize, const T* values, double scale) {
  GlContext* c0 = currentContext();
  if (!c0) return;
  std::vector<float> copy;
  GLenum bufferError = GL_NO_ERROR;
  if (mapsize > 0 && mapsize <= kMaxPixelMapTable) {
    void* p = nullptr;
    const uint64_t bytes = uint64_t(mapsize) * sizeof(T);
    bufferError = unpackNowError(*c0, resolvePixelBytes(*c0, PixelAccess::Unpack, values, bytes, sizeof(T), &p, false));
    values = static_cast<const T*>(p);
  }
  if (values && bufferError == GL_NO_ERROR && mapsize > 0 && mapsize <= kMaxPixelMapTable) {
    const int index = pixelMapIndex(map);
    // Integer forms of the colour maps are normalized (section 3.6.3); index maps take them as is.
    const bool normalize = index >= kMapIToR;
    copy.resize(size_t(mapsize));
    for (GLsizei i = 0; i < mapsize; ++i) copy[size_t(i)] = float(normalize ? double(values[i]) / scale : double(values[i]));
  }
  listable([=, copy = std::move(copy)](GlContext& c) {
    if (!beginStateChange(c)) return;
    if (pixelMapIndex(map) < 0) return setError(c, GL_INVALID_ENUM);
    if (mapsize <= 0 || mapsize > kMaxPixelMapTable) return setError(c, GL_INVALID_VALUE);
    if (bufferError != GL_NO_ERROR) return setError(c, bufferError);
    if (copy.empty()) return setError(c, GL_INVALID_VALUE);
    if (GLenum e = setPixelMap(c.pixels, map, mapsize, copy.data()); e != GL_NO_ERROR) setError(c, e);
  });
}

template <class T>
void getPixelMap(GLenum map, T* values, double scale) {
  immediate([=](GlContext& c) {
    if (c.insideBeginEnd) return setError(c, GL_INVALID_OPERATION);
    const int index = pixelMapIndex(map);
    if (index < 0) return setError(c, GL_INVALID_ENUM);
    const std::vector<float>& m = c.pixels.transfer.maps[size_t(index)];
    void* p = nullptr;
    if (GLenum e = resolvePixelBytes(c, PixelAccess::Pack, values, m.size() * sizeof(T), sizeof(T), &p, false))
      return setError(c, e);
    T* out = static_cast<T*>(p);
    if (!out) return;
    const bool normalized = index >= kMapIToR;
    for (size_t i = 0; i < m.size(); ++i) {
      const double v = normalized ? double(m[i]) * scale : double(m[i]);
      out[i] = scale == 1.0 ? T(v) : T(std::llround(v));
    }
  });
}

void pixelStore(GLenum pname, double value) {
  // Client state: never compiled into display lists (section 5.4).
  immediate([=](GlContext& c) {
    if (c.insideBeginEnd) return setError(c, GL_INVALID_OPERATION);
    if (GLenum e = setPixelStore(c.pixels, pname, value); e != GL_NO_ERROR) setError(c, e);
  });
}

void pixelTransfer(GLenum pname, double value) {
  listable([=](GlContext& c) {
    if (!beginStateChange(c)) return;
    if (GLenum e = setPixelTransfer(c.pixels, pname, value); e != GL_NO_ERROR) setError(c, e);
  });
}

bool hasDepth(GlContext& c) {
  glint::Framebuffer* fb = drawFramebuffer(c);
  return fb && fb->depth();
}
bool hasStencil(GlContext& c) {
  glint::Framebuffer* fb = drawFramebuffer(c);
  return fb && fb->stencil();
}

}  // namespace

// ---------------------------------------------------------------------------------------------
// Entry points

GLINT_GL_API void GLAPIENTRY glPixelStorei(GLenum pname, GLint param) { pixelStore(pname, param); }
GLINT_GL_API void GLAPIENTRY glPixelStoref(GLenum pname, GLfloat param) { pixelStore(pname, param); }
GLINT_GL_API void GLAPIENTRY glPixelTransferi(GLenum pname, GLint param) { pixelTransfer(pname, param); }
GLINT_GL_API void GLAPIENTRY glPixelTransferf(GLenum pname, GLfloat param) { pixelTransfer(pname, param); }

GLINT_GL_API void GLAPIENTRY glPixelMapfv(GLenum map, GLsizei mapsize, const GLfloat* values) {
  pixelMap(map, mapsize, values, 1.0);
}
GLINT_GL_API void GLAPIENTRY glPixelMapuiv(GLenum map, GLsizei mapsize, const GLuint* values) {
  pixelMap(map, mapsize, values, 4294967295.0);
}
GLINT_GL_API void GLAPIENTRY glPixelMapusv(GLenum map, GLsizei mapsize, const GLushort* values) {
  pixelMap(map, mapsize, values, 65535.0);
}
GLINT_GL_API void GLAPIENTRY glGetPixelMapfv(GLenum map, GLfloat* values) { getPixelMap(map, values, 1.0); }
GLINT_GL_API void GLAPIENTRY glGetPixelMapuiv(GLenum map, GLuint* values) { getPixelMap(map, values, 4294967295.0); }
GLINT_GL_API void GLAPIENTRY glGetPixelMapusv(GLenum map, GLushort* values) { getPixelMap(map, values, 65535.0); }

GLINT_GL_API void GLAPIENTRY glPixelZoom(GLfloat xfactor, GLfloat yfactor) {
  listable([=](GlContext& c) {
    if (!beginStateChange(c)) return;
    c.pixels.zoomX = xfactor;
    c.pixels.zoomY = yfactor;
  });
}

// glRasterPos{234}{sifd}[v]
#define GLINT_RASTER_POS(sfx, T)                                                                                  \
  GLINT_GL_API void GLAPIENTRY glRasterPos2##sfx(T x, T y) { rasterPos(float(x), float(y), 0.0f, 1.0f); }        \
  GLINT_GL_API void GLAPIENTRY glRasterPos3##sfx(T x, T y, T z) { rasterPos(float(x), float(y), float(z), 1.0f); } \
  GLINT_GL_API void GLAPIENTRY glRasterPos4##sfx(T x, T y, T z, T w) {                                           \
    rasterPos(float(x), float(y), float(z), float(w));                                                           \
  }                                                                                                              \
  GLINT_GL_API void GLAPIENTRY glRasterPos2##sfx##v(const T* v) { if (!currentContext()) return; rasterPos(float(v[0]), float(v[1]), 0.0f, 1.0f); } \
  GLINT_GL_API void GLAPIENTRY glRasterPos3##sfx##v(const T* v) {                                                \
    if (!currentContext()) return; \
    rasterPos(float(v[0]), float(v[1]), float(v[2]), 1.0f);                                                      \
  }                                                                                                              \
  GLINT_GL_API void GLAPIENTRY glRasterPos4##sfx##v(const T* v) {                                                \
    if (!currentContext()) return; \
    rasterPos(float(v[0]), float(v[1]), float(v[2]), float(v[3]));                                               \
  }
GLINT_RASTER_POS(s, GLshort)
GLINT_RASTER_POS(i, GLint)
GLINT_RASTER_POS(f, GLfloat)
GLINT_RASTER_POS(d, GLdouble)
#undef GLINT_RASTER_POS

// glWindowPos{23}{sifd}[v] and the ARB / MESA names of the same commands.
#define GLINT_WINDOW_POS_NAMED(sfx, T, ext)                                                                     \
  GLINT_GL_API void GLAPIENTRY glWindowPos2##sfx##ext(T x, T y) { windowPos(float(x), float(y), 0.0f); }          \
  GLINT_GL_API void GLAPIENTRY glWindowPos3##sfx##ext(T x, T y, T z) { windowPos(float(x), float(y), float(z)); } \
  GLINT_GL_API void GLAPIENTRY glWindowPos2##sfx##v##ext(const T* v) { if (!currentContext()) return; windowPos(float(v[0]), float(v[1]), 0.0f); } \
  GLINT_GL_API void GLAPIENTRY glWindowPos3##sfx##v##ext(const T* v) {                                           \
    if (!currentContext()) return; \
    windowPos(float(v[0]), float(v[1]), float(v[2]));                                                            \
  }
#define GLINT_WINDOW_POS(sfx, T)         \
  GLINT_WINDOW_POS_NAMED(sfx, T, )       \
  GLINT_WINDOW_POS_NAMED(sfx, T, ARB)    \
  GLINT_WINDOW_POS_NAMED(sfx, T, MESA)
GLINT_WINDOW_POS(s, GLshort)
GLINT_WINDOW_POS(i, GLint)
GLINT_WINDOW_POS(f, GLfloat)
GLINT_WINDOW_POS(d, GLdouble)
#undef GLINT_WINDOW_POS_NAMED
#undef GLINT_WINDOW_POS

GLINT_GL_API void GLAPIENTRY glBitmap(GLsizei width, GLsizei height, GLfloat xorig, GLfloat yorig, GLfloat xmove,
                                      GLfloat ymove, const GLubyte* bitmap) {
  // The bitmap is unpacked now (display lists keep the bits, section 5.4).
  GlContext* c0 = currentContext();
  if (!c0) return;
  std::vector<Vec4> bits;
  GLenum bufferError = GL_NO_ERROR;
  if (width > 0 && height > 0) {
    void* p = nullptr;
    bufferError = unpackNowError(
        *c0, resolvePixelImage(*c0, PixelAccess::Unpack, width, height, 1, GL_COLOR_INDEX, GL_BITMAP, false, bitmap, &p));
    bitmap = static_cast<const GLubyte*>(p);
  }
  if (width > 0 && height > 0 && bitmap && bufferError == GL_NO_ERROR) {
    UnpackOptions raw;
    raw.applyTransfer = false;
    raw.indexToRgba = false;
    GLenum ignored;
    unpackImage(c0->pixels.unpack, c0->pixels.transfer, width, height, 1, GL_COLOR_INDEX, GL_BITMAP, bitmap, bits,
                &ignored, raw);
  }
  listable([=, bits = std::move(bits)](GlContext& c) {
    if (!beginStateChange(c)) return;
    if (width < 0 || height < 0) return setError(c, GL_INVALID_VALUE);
    RasterPosState& r = c.pixels.raster;
    if (!r.valid) return;  // section 3.7: an invalid raster position ignores glBitmap entirely
    if (c.feedback.renderMode != GL_RENDER) {
      feedbackPixelOp(c.feedback, PixelToken::Bitmap, r.window, r.color, r.texCoord);
    } else if (bufferError != GL_NO_ERROR) {
      return setError(c, bufferError);  // Mesa: checked only when drawing, and nothing moves
    } else if (!bits.empty()) {
      auto rect = std::make_shared<PixelRect>();
      rect->mode = RectMode::Bitmap;
      rect->w = width;
      rect->h = height;
      // Section 3.7: the lower left bitmap pixel is at floor(xr - xo), floor(yr - yo); no zoom.
      // A raster position meant to be an integer (glRasterPos2i under a pixel-exact glOrtho)
      // arrives as 7.9999995 after the float transforms: like Mesa (and SGI's GL before it),
      // floor with a 1e-4 allowance so text lands on the intended row.
      constexpr float kEpsilon = 1e-4f;
      rect->xr = std::floor(r.window.x - xorig + kEpsilon);
      rect->yr = std::floor(r.window.y - yorig + kEpsilon);
      rect->groups = bits;
      rect->color = r.color;
      drawPixelRect(c, std::move(rect), r.window.z);
    }
    r.window.x += xmove;
    r.window.y += ymove;
  });
}

GLINT_GL_API void GLAPIENTRY glDrawPixels(GLsizei width, GLsizei height, GLenum format, GLenum type,
                                          const GLvoid* pixels) {
  GlContext* c0 = currentContext();
  if (!c0) return;
  // Unpacked now with the current store modes; the transfer operations apply when executed.
  std::vector<Vec4> groups;
  GLenum error = validateFormatType(format, type);
  GLenum bufferError = GL_NO_ERROR;
  if (error == GL_NO_ERROR && width > 0 && height > 0) {
    void* p = nullptr;
    bufferError =
        unpackNowError(*c0, resolvePixelImage(*c0, PixelAccess::Unpack, width, height, 1, format, type, false, pixels, &p));
    pixels = p;
  }
  if (error == GL_NO_ERROR && bufferError == GL_NO_ERROR && width > 0 && height > 0 && pixels) {
    UnpackOptions raw;
    raw.applyTransfer = false;
    raw.clampColor = false;
    raw.indexToRgba = false;
    unpackImage(c0->pixels.unpack, c0->pixels.transfer, width, height, 1, format, type, pixels, groups, &error, raw);
  }
  listable([=, groups = std::move(groups)](GlContext& c) mutable {
    if (!beginStateChange(c)) return;
    if (width < 0 || height < 0) return setError(c, GL_INVALID_VALUE);
    if (error != GL_NO_ERROR) return setError(c, error);
    const PixelKind kind = pixelKindOf(format);
    if (kind == PixelKind::Depth && !hasDepth(c)) return setError(c, GL_INVALID_OPERATION);
    if (kind == PixelKind::Stencil && !hasStencil(c)) return setError(c, GL_INVALID_OPERATION);
    // GL_DEPTH_STENCIL groups (GL 3.0) are accepted but not drawn.
    if (kind == PixelKind::DepthStencil) return (!hasDepth(c) || !hasStencil(c)) ? setError(c, GL_INVALID_OPERATION) : void();
    const RasterPosState& r = c.pixels.raster;
    if (!r.valid) return;
    if (c.feedback.renderMode != GL_RENDER) {
      feedbackPixelOp(c.feedback, PixelToken::DrawPixel, r.window, r.color, r.texCoord);
      return;
    }
    if (bufferError != GL_NO_ERROR) return setError(c, bufferError);
    if (groups.empty()) return;
    std::vector<Vec4> g = groups;  // a display list may replay the command: keep its copy intact
    transferGroups(c.pixels.transfer, format, g);
    drawGroups(c, kind == PixelKind::ColorIndex ? PixelKind::Color : kind, std::move(g), width, height);
  });
}

GLINT_GL_API void GLAPIENTRY glReadPixels(GLint x, GLint y, GLsizei width, GLsizei height, GLenum format, GLenum type,
                                          GLvoid* pixels) {
  immediate([=](GlContext& c) {
    if (c.insideBeginEnd) return setError(c, GL_INVALID_OPERATION);
    if (width < 0 || height < 0) return setError(c, GL_INVALID_VALUE);
    GLenum e = validateFormatType(format, type);
    if (e == GL_NO_ERROR && format == GL_COLOR_INDEX) e = GL_INVALID_OPERATION;  // RGBA context
    if (e != GL_NO_ERROR) return setError(c, e);
    glint::Framebuffer* fb = readFramebuffer(c);
    if (c.core30.readFramebuffer != 0 && (!fb || !fb->isComplete())) return setError(c, GL_INVALID_FRAMEBUFFER_OPERATION_EXT);
    const PixelKind kind = pixelKindOf(format);
    if (kind == PixelKind::Depth && !(fb && fb->depth())) return setError(c, GL_INVALID_OPERATION);
    if (kind == PixelKind::Stencil && !(fb && fb->stencil())) return setError(c, GL_INVALID_OPERATION);
    if (kind == PixelKind::DepthStencil && !(fb && fb->depth() && fb->stencil())) return setError(c, GL_INVALID_OPERATION);
    // GL 3.0 section 4.3.2: reading colour with no read buffer (GL_NONE, or an attachment
    // point with nothing attached) is an error; compatibility contexts keep reading zeros.
    if (kind == PixelKind::Color && fb && coreProfile(c) && !readColorImage(c)) return setError(c, GL_INVALID_OPERATION);
    if (!fb || width == 0 || height == 0) return;
    void* out = nullptr;
    if (GLenum be = resolvePixelImage(c, PixelAccess::Pack, width, height, 1, format, type, false, pixels, &out))
      return setError(c, be);
    if (!out) return;
    flushRendering(c);
    const glint::Image* img = kind == PixelKind::Color ? readColorImage(c) : kind == PixelKind::Stencil ? fb->stencil() : fb->depth();
    std::vector<Vec4> groups = readRect(img, kind == PixelKind::DepthStencil ? PixelKind::Depth : kind, x, y, width, height);
    if (kind == PixelKind::DepthStencil) {
      const std::vector<Vec4> stencil = readRect(fb->stencil(), PixelKind::Stencil, x, y, width, height);
      for (size_t i = 0; i < groups.size(); ++i) groups[i].y = stencil[i].x;
    }
    // glClampColor(GL_CLAMP_READ_COLOR): TRUE clamps every buffer's colours to [0, 1], FIXED_ONLY
    // (the default) those of fixed-point buffers, FALSE none.
    PackOptions options;
    const GLenum clamp = c.core30.clampReadColor;
    options.clampColor = clamp == GL_TRUE || (clamp == GL_FIXED_ONLY && !(img && img->format() == glint::Format::RGBA32F));
    packImage(c.pixels.pack, c.pixels.transfer, width, height, 1, format, type, groups.data(), out, &e, options);
  });
}

GLINT_GL_API void GLAPIENTRY glCopyPixels(GLint x, GLint y, GLsizei width, GLsizei height, GLenum type) {
  listable([=](GlContext& c) {
    if (!beginStateChange(c)) return;
    if (width < 0 || height < 0) return setError(c, GL_INVALID_VALUE);
    PixelKind kind;
    switch (type) {
      case GL_COLOR: kind = PixelKind::Color; break;
      case GL_DEPTH: kind = PixelKind::Depth; break;
      case GL_STENCIL: kind = PixelKind::Stencil; break;
      default: return setError(c, GL_INVALID_ENUM);
    }
    glint::Framebuffer* fb = readFramebuffer(c);
    if (kind == PixelKind::Depth && !(fb && fb->depth())) return setError(c, GL_INVALID_OPERATION);
    if (kind == PixelKind::Stencil && !(fb && fb->stencil())) return setError(c, GL_INVALID_OPERATION);
    const RasterPosState& r = c.pixels.raster;
    if (!r.valid || !fb) return;
    if (c.feedback.renderMode != GL_RENDER) {
      feedbackPixelOp(c.feedback, PixelToken::CopyPixel, r.window, r.color, r.texCoord);
      return;
    }
    if (width == 0 || height == 0) return;
    // Section 4.3.3: as glReadPixels then glDrawPixels of the same rectangle, transfer once.
    flushRendering(c);
    const glint::Image* img = kind == PixelKind::Color ? readColorImage(c) : kind == PixelKind::Depth ? fb->depth() : fb->stencil();
    std::vector<Vec4> groups = readRect(img, kind, x, y, width, height);
    transferGroups(c.pixels.transfer, kind == PixelKind::Color ? GL_RGBA : kind == PixelKind::Depth ? GL_DEPTH_COMPONENT : GL_STENCIL_INDEX, groups);
    drawGroups(c, kind, std::move(groups), width, height);
  });
}
