// Primitive setup (see setup.h).
#include "pipeline/setup.h"

#include <algorithm>
#include <cmath>

#include "pipeline/observer.h"

namespace glint::pipeline {

namespace {
constexpr float kMaxPointSize = 255.0f;
constexpr float kMaxLineWidth = 255.0f;

bool finite(float f) { return std::isfinite(f); }
}  // namespace

void PrimitiveSetup::begin(const DrawContext* draw, Arena* arena, const VertexLayout& layout, Sink sink, void* user) {
  draw_ = draw;
  arena_ = arena;
  layout_ = layout;
  sink_ = sink;
  user_ = user;
}

bool PrimitiveSetup::toWindow(const float* v, WindowVertex* out) const {
  const Viewport& vp = draw_->state.viewport;
  const float w = v[3];
  if (!(w > 0.0f)) return false;
  const float invW = 1.0f / w;
  const float nx = v[0] * invW, ny = v[1] * invW, nz = v[2] * invW;
  out->x = vp.x + (nx + 1.0f) * 0.5f * vp.width;
  out->y = vp.y + (ny + 1.0f) * 0.5f * vp.height;
  out->z = vp.nearDepth + (nz + 1.0f) * 0.5f * (vp.farDepth - vp.nearDepth);
  out->invW = invW;
  // Vertices beyond the guard band have been clipped; anything else here is non-finite input.
  return finite(out->x) && finite(out->y) && finite(out->z) && std::fabs(out->x) <= 2.0f * kGuardBandPixels &&
         std::fabs(out->y) <= 2.0f * kGuardBandPixels;
}

float PrimitiveSetup::polygonOffset(const WindowVertex w[], int count) const {
  // Section 3.5.5: o = m * factor + r * units, m the maximum depth slope of the polygon.
  const RasterState& rs = draw_->state.raster;
  float m = 0.0f;
  if (rs.offsetFactor != 0.0f && count >= 3) {
    double x1 = w[1].x - w[0].x, y1 = w[1].y - w[0].y, z1 = w[1].z - w[0].z;
    double x2 = w[2].x - w[0].x, y2 = w[2].y - w[0].y, z2 = w[2].z - w[0].z;
    double det = x1 * y2 - x2 * y1;
    if (det != 0.0) {
      double dzdx = (z1 * y2 - z2 * y1) / det;
      double dzdy = (z2 * x1 - z1 * x2) / det;
      m = float(std::max(std::fabs(dzdx), std::fabs(dzdy)));
    }
  }
  return m * rs.offsetFactor + draw_->depthResolution * rs.offsetUnits;
}

void PrimitiveSetup::polygon(const ClippedPolygon& poly, const float* provoking, uint32_t primitiveId) {
  const int n = poly.count;
  if (n < 3) return;
  WindowVertex w[kMaxClippedVertices];
  for (int i = 0; i < n; ++i)
    if (!toWindow(poly.v[i], &w[i])) return;
  polygon(poly, w, provoking, primitiveId);
}

void PrimitiveSetup::unclippedTriangle(const float* const v[3], const WindowVertex w[3], uint8_t edges,
                                       const float* provoking, uint32_t primitiveId) {
  // polygon()'s facing and culling for three vertices, without building the polygon (the same
  // sums in the same order).
  double area = 0.0;
  area += double(w[0].x) * w[1].y - double(w[1].x) * w[0].y;
  area += double(w[1].x) * w[2].y - double(w[2].x) * w[1].y;
  area += double(w[2].x) * w[0].y - double(w[0].x) * w[2].y;
  const RasterState& rs = draw_->state.raster;
  const bool front = (area > 0.0) == rs.frontCounterClockwise;
  const PolygonMode mode = front ? rs.frontMode : rs.backMode;
  if (mode != PolygonMode::Fill || draw_->observer) [[unlikely]] {
    ClippedPolygon poly;
    poly.count = 3;
    for (int i = 0; i < 3; ++i) {
      poly.v[i] = v[i];
      poly.edgeVisible[i] = (edges >> i) & 1;
    }
    polygon(poly, w, provoking, primitiveId);
    return;
  }
  if (rs.cull == CullMode::FrontAndBack || (rs.cull == CullMode::Front && front) ||
      (rs.cull == CullMode::Back && !front) || area == 0.0) {
    ++culled;
    return;
  }
  triangle(v, w, provoking, primitiveId, front, rs.offsetFill ? polygonOffset(w, 3) : 0.0f);
}

void PrimitiveSetup::polygon(const ClippedPolygon& poly, const WindowVertex* w, const float* provoking,
                             uint32_t primitiveId) {
  const int n = poly.count;

  // Facing from the signed area of the whole polygon (section 3.5.1), in window coordinates.
  double area = 0.0;
  for (int i = 0; i < n; ++i) {
    const WindowVertex& a = w[i];
    const WindowVertex& b = w[(i + 1) % n];
    area += double(a.x) * b.y - double(b.x) * a.y;
  }
  const RasterState& rs = draw_->state.raster;
  const bool ccw = area > 0.0;
  const bool front = ccw == rs.frontCounterClockwise;
  if (rs.cull == CullMode::FrontAndBack || (rs.cull == CullMode::Front && front) ||
      (rs.cull == CullMode::Back && !front)) {
    ++culled;
    if (draw_->observer) [[unlikely]]
      draw_->observer->primitiveRemoved(removedPrimitive(RemovedPrimitive::kCulledFace, *draw_, primitiveId, poly.v, n));
    return;
  }
  const PolygonMode mode = front ? rs.frontMode : rs.backMode;
  if (mode == PolygonMode::Fill) {
    if (area == 0.0) {
      ++culled;
      if (draw_->observer) [[unlikely]]
        draw_->observer->primitiveRemoved(removedPrimitive(RemovedPrimitive::kZeroArea, *draw_, primitiveId, poly.v, n));
      return;
    }
    float offset = rs.offsetFill ? polygonOffset(w, n) : 0.0f;
    for (int i = 1; i + 1 < n; ++i) {
      const float* v[3] = {poly.v[0], poly.v[i], poly.v[i + 1]};
      const WindowVertex wv[3] = {w[0], w[i], w[i + 1]};
      triangle(v, wv, provoking, primitiveId, front, offset);
    }
  } else if (mode == PolygonMode::Line) {
    float offset = rs.offsetLine ? polygonOffset(w, n) : 0.0f;
    for (int i = 0; i < n; ++i)
      if (poly.edgeVisible[i]) line(poly.v[i], poly.v[(i + 1) % n], provoking, primitiveId, 0.0f, true, front, offset);
  } else {
    float offset = rs.offsetPoint ? polygonOffset(w, n) : 0.0f;
    for (int i = 0; i < n; ++i)
      if (poly.edgeVisible[i]) point(poly.v[i], primitiveId, true, front, offset);
  }
}

namespace {
int64_t snap(float f) { return int64_t(std::floor(double(f) * kSubpixelScale + 0.5)); }
// floor(a / kSubpixelScale): C++20 shifts signed values arithmetically.
int floorSubpixel(int64_t a) { return int(a >> kSubpixelBits); }
}  // namespace

void PrimitiveSetup::triangle(const float* const vin[3], const WindowVertex win[3], const float* provoking,
                              uint32_t primitiveId, bool frontFacing, float depthOffset) {
  int64_t X[3], Y[3];
  for (int i = 0; i < 3; ++i) {
    X[i] = snap(win[i].x);
    Y[i] = snap(win[i].y);
  }
  if (draw_->observer) [[unlikely]] {
    SetUpTriangle t{draw_, primitiveId, frontFacing, {}};
    for (int i = 0; i < 3; ++i) t.window[i][0] = win[i].x, t.window[i][1] = win[i].y, t.window[i][2] = win[i].z;
    draw_->observer->triangleSetUp(t);
  }
  int64_t area = (X[1] - X[0]) * (Y[2] - Y[0]) - (X[2] - X[0]) * (Y[1] - Y[0]);
  if (area == 0) {
    ++culled;
    if (draw_->observer) [[unlikely]]
      draw_->observer->primitiveRemoved(removedPrimitive(RemovedPrimitive::kZeroArea, *draw_, primitiveId, vin, 3));
    return;
  }
  // Orient counter-clockwise so that "inside" is E >= 0 for every edge.
  int o[3] = {0, 1, 2};
  if (area < 0) {
    std::swap(o[1], o[2]);
    area = -area;
  }
  const DrawContext& d = *draw_;
  // Bounding box of pixel centres that can be covered, clipped to the draw's rectangle.
  int64_t minXf = std::min({X[0], X[1], X[2]}), maxXf = std::max({X[0], X[1], X[2]});
  int64_t minYf = std::min({Y[0], Y[1], Y[2]}), maxYf = std::max({Y[0], Y[1], Y[2]});
  int minX = std::max(d.clipMinX, floorSubpixel(minXf - kSubpixelScale / 2));
  int maxX = std::min(d.clipMaxX, floorSubpixel(maxXf - kSubpixelScale / 2));
  int minY = std::max(d.clipMinY, floorSubpixel(minYf - kSubpixelScale / 2));
  int maxY = std::min(d.clipMaxY, floorSubpixel(maxYf - kSubpixelScale / 2));
  if (minX > maxX || minY > maxY) {
    ++culled;
    return;
  }

  // The primitive and its varying planes in one allocation, so they share cache lines.
  const int nv = d.varyingCount;
  auto* prim = static_cast<RasterPrimitive*>(
      arena_->allocate(sizeof(RasterPrimitive) + sizeof(Plane) * size_t(nv), alignof(RasterPrimitive) < 16 ? 16 : alignof(RasterPrimitive)));
  prim->kind = PrimitiveKind::Triangle;
  prim->frontFacing = frontFacing;
  prim->smooth = false;
  prim->primitiveId = primitiveId;
  prim->draw = draw_;
  prim->minX = minX;
  prim->maxX = maxX;
  prim->minY = minY;
  prim->maxY = maxY;
  prim->refX = minX;
  prim->refY = minY;

  for (int e = 0; e < 3; ++e) {
    const int a = o[e], b = o[(e + 1) % 3];
    // E(x, y) = A x + B y + C, positive to the left of a -> b (inside, for CCW in y-up window space).
    const int64_t A = Y[a] - Y[b];
    const int64_t B = X[b] - X[a];
    const int64_t C = -(A * X[a] + B * Y[a]);
    // Fill rule: an edge owns the samples exactly on it when it is a left edge (A > 0) or a
    // horizontal edge with the interior above it (B > 0: a bottom edge in GL's y-up window space).
    // This is D3D's top-left rule in a y-down framebuffer, as Mesa's rasterizers apply it to GL
    // windows, so edge pixels match the oracle. Of two triangles sharing an edge exactly one owns it.
    const int64_t bias = (A > 0 || (A == 0 && B > 0)) ? 0 : -1;
    prim->edgeStepX[e] = A * kSubpixelScale;
    prim->edgeStepY[e] = B * kSubpixelScale;
    prim->edgeC[e] = C + bias + (A + B) * (kSubpixelScale / 2);
  }

  // Planes from the snapped positions, relative to vertex 0 of the oriented triangle.
  const int i0 = o[0], i1 = o[1], i2 = o[2];
  const double x0 = double(X[i0]) / kSubpixelScale, y0 = double(Y[i0]) / kSubpixelScale;
  const double x1 = double(X[i1]) / kSubpixelScale - x0, y1 = double(Y[i1]) / kSubpixelScale - y0;
  const double x2 = double(X[i2]) / kSubpixelScale - x0, y2 = double(Y[i2]) / kSubpixelScale - y0;
  const double det = x1 * y2 - x2 * y1;
  const double ox = minX + 0.5 - x0, oy = minY + 0.5 - y0;
  auto plane = [&](double a0, double a1, double a2) {
    double d1 = a1 - a0, d2 = a2 - a0;
    double dx = (d1 * y2 - d2 * y1) / det;
    double dy = (d2 * x1 - d1 * x2) / det;
    return Plane{float(a0 + dx * ox + dy * oy), float(dx), float(dy)};
  };
  prim->z = plane(double(win[i0].z) + depthOffset, double(win[i1].z) + depthOffset, double(win[i2].z) + depthOffset);
  prim->invW = plane(win[i0].invW, win[i1].invW, win[i2].invW);

  prim->varyings = nv ? reinterpret_cast<Plane*>(prim + 1) : nullptr;
  const int vo = layout_.varyingOffset();
  const float* va = vin[i0] + vo;
  const float* vb = vin[i1] + vo;
  const float* vc = vin[i2] + vo;
  const float* vp = provoking + vo;
  const Interpolation* interp = d.program->interpolation;
  for (int i = 0; i < nv; ++i) {
    switch (interp[i]) {
      case Interpolation::Smooth:
        prim->varyings[i] = plane(double(va[i]) * win[i0].invW, double(vb[i]) * win[i1].invW,
                                  double(vc[i]) * win[i2].invW);
        break;
      case Interpolation::NoPerspective: prim->varyings[i] = plane(va[i], vb[i], vc[i]); break;
      case Interpolation::Flat: prim->varyings[i] = Plane{vp[i], 0.0f, 0.0f}; break;
    }
  }
  ++trianglesSetUp;
  sink_(user_, prim);
}

float PrimitiveSetup::line(const float* a, const float* b, const float* provoking, uint32_t primitiveId,
                           float stippleCarry, bool fromPolygon, bool frontFacing, float depthOffset) {
  WindowVertex w0, w1;
  if (!toWindow(a, &w0) || !toWindow(b, &w1)) return 0.0f;
  const DrawContext& d = *draw_;
  const RasterState& rs = d.state.raster;
  const float dx = w1.x - w0.x, dy = w1.y - w0.y;
  const float len2 = dx * dx + dy * dy;
  if (len2 == 0.0f) return 0.0f;

  auto* prim = arena_->allocate<RasterPrimitive>();
  prim->kind = PrimitiveKind::Line;
  prim->frontFacing = fromPolygon ? frontFacing : true;
  prim->smooth = rs.lineSmooth;
  prim->primitiveId = primitiveId;
  prim->draw = draw_;

  // std::clamp passes NaN through; a NaN width is the narrowest line (int(NaN) bounds are UB).
  float width = std::isnan(rs.lineWidth) ? 1.0f : std::clamp(rs.lineWidth, 1.0f, kMaxLineWidth);
  if (!prim->smooth) width = std::max(1.0f, std::round(width));
  prim->halfWidth = width * 0.5f;
  prim->xMajor = std::fabs(dx) >= std::fabs(dy);
  // Signed major coordinate s = sign * m runs from the first vertex to the second, so the
  // half-open interval [start, end) keeps the first endpoint's pixel and drops the last's (the
  // diamond-exit rule for endpoints at pixel centres, section 3.4.1).
  float m0 = prim->xMajor ? w0.x : w0.y, m1 = prim->xMajor ? w1.x : w1.y;
  float n0 = prim->xMajor ? w0.y : w0.x, n1 = prim->xMajor ? w1.y : w1.x;
  float sign = m1 >= m0 ? 1.0f : -1.0f;
  // Diamond exit: an endpoint inside the diamond |dx| + |dy| < 1/2 of its pixel's centre acts as
  // if it were at that centre (the segment exits the first vertex's diamond, so that pixel is
  // drawn, and does not exit the last one's). Elsewhere the half-open interval of centres agrees.
  auto diamondMajor = [&](float m, float n) {
    const float cm = std::floor(m) + 0.5f, cn = std::floor(n) + 0.5f;
    return !prim->smooth && std::fabs(m - cm) + std::fabs(n - cn) < 0.5f ? cm : m;
  };
  prim->majorStart = sign * diamondMajor(m0, n0);
  prim->majorEnd = sign * diamondMajor(m1, n1);
  prim->minorSlope = (n1 - n0) / (m1 - m0);
  prim->minorOrigin = n0 - prim->minorSlope * m0;
  // pointSize carries the sign of the major axis for the rasterizer.
  prim->pointSize = sign;
  prim->stipple = rs.lineStipple;
  prim->stippleFactor = std::clamp(rs.lineStippleFactor, 1, 256);
  prim->stipplePattern = rs.lineStipplePattern;
  // The first covered pixel centre along the major axis (signed): ceil(start - 0.5) + 0.5.
  float firstCentre = std::ceil(prim->majorStart - 0.5f) + 0.5f;
  prim->stippleOrigin = firstCentre - stippleCarry;
  const float columns = std::ceil(prim->majorEnd - 0.5f) - std::ceil(prim->majorStart - 0.5f);

  // Bounds: the segment's box grown by the width (plus one pixel for smooth coverage).
  float grow = prim->halfWidth + (prim->smooth ? 1.0f : 0.5f);
  float bx0 = std::min(w0.x, w1.x), bx1 = std::max(w0.x, w1.x);
  float by0 = std::min(w0.y, w1.y), by1 = std::max(w0.y, w1.y);
  if (prim->xMajor) {
    by0 -= grow;
    by1 += grow;
    bx0 -= prim->smooth ? grow : 0.5f;
    bx1 += prim->smooth ? grow : 0.5f;
  } else {
    bx0 -= grow;
    bx1 += grow;
    by0 -= prim->smooth ? grow : 0.5f;
    by1 += prim->smooth ? grow : 0.5f;
  }
  prim->minX = std::max(d.clipMinX, int(std::floor(bx0)));
  prim->maxX = std::min(d.clipMaxX, int(std::floor(bx1)));
  prim->minY = std::max(d.clipMinY, int(std::floor(by0)));
  prim->maxY = std::min(d.clipMaxY, int(std::floor(by1)));
  if (prim->minX > prim->maxX || prim->minY > prim->maxY) return columns;
  prim->refX = prim->minX;
  prim->refY = prim->minY;

  // Attributes interpolate by t, the projection of the pixel centre onto the segment (3.4.1).
  const double ox = prim->refX + 0.5 - w0.x, oy = prim->refY + 0.5 - w0.y;
  auto plane = [&](double a0, double a1) {
    double da = a1 - a0;
    double pdx = da * dx / len2, pdy = da * dy / len2;
    return Plane{float(a0 + pdx * ox + pdy * oy), float(pdx), float(pdy)};
  };
  prim->z = plane(double(w0.z) + depthOffset, double(w1.z) + depthOffset);
  prim->invW = plane(w0.invW, w1.invW);
  const int nv = d.varyingCount;
  prim->varyings = nv ? arena_->allocate<Plane>(size_t(nv)) : nullptr;
  const int vo = layout_.varyingOffset();
  const Interpolation* interp = d.program->interpolation;
  for (int i = 0; i < nv; ++i) {
    const float va = a[vo + i], vb = b[vo + i];
    switch (interp[i]) {
      case Interpolation::Smooth: prim->varyings[i] = plane(double(va) * w0.invW, double(vb) * w1.invW); break;
      case Interpolation::NoPerspective: prim->varyings[i] = plane(va, vb); break;
      case Interpolation::Flat: prim->varyings[i] = Plane{provoking[vo + i], 0.0f, 0.0f}; break;
    }
  }
  sink_(user_, prim);
  return columns;
}

void PrimitiveSetup::point(const float* v, uint32_t primitiveId, bool fromPolygon, bool frontFacing,
                           float depthOffset) {
  WindowVertex w;
  if (!toWindow(v, &w)) return;
  const DrawContext& d = *draw_;
  const RasterState& rs = d.state.raster;
  float size = rs.programPointSize ? v[VertexLayout::kPointSize] : rs.pointSize;
  if (!finite(size)) return;
  size = std::clamp(size, 1.0f, kMaxPointSize);

  auto* prim = arena_->allocate<RasterPrimitive>();
  prim->kind = PrimitiveKind::Point;
  prim->frontFacing = fromPolygon ? frontFacing : true;
  prim->smooth = rs.pointSmooth;
  prim->primitiveId = primitiveId;
  prim->draw = draw_;
  prim->stipple = false;
  if (prim->smooth) {
    prim->pointX = w.x;
    prim->pointY = w.y;
  } else {
    // Section 3.3: the size rounds to an integer; odd sizes centre on the pixel containing the
    // vertex, even sizes on the nearest pixel corner.
    size = std::max(1.0f, std::round(size));
    if (int(size) % 2 == 1) {
      prim->pointX = std::floor(w.x) + 0.5f;
      prim->pointY = std::floor(w.y) + 0.5f;
    } else {
      prim->pointX = std::floor(w.x + 0.5f);
      prim->pointY = std::floor(w.y + 0.5f);
    }
  }
  prim->pointSize = size;
  const float r = size * 0.5f + (prim->smooth ? 1.0f : 0.0f);
  prim->minX = std::max(d.clipMinX, int(std::floor(prim->pointX - r)));
  prim->maxX = std::min(d.clipMaxX, int(std::floor(prim->pointX + r)));
  prim->minY = std::max(d.clipMinY, int(std::floor(prim->pointY - r)));
  prim->maxY = std::min(d.clipMaxY, int(std::floor(prim->pointY + r)));
  if (prim->minX > prim->maxX || prim->minY > prim->maxY) return;
  prim->refX = prim->minX;
  prim->refY = prim->minY;
  prim->z = Plane{w.z + depthOffset, 0.0f, 0.0f};
  prim->invW = Plane{w.invW, 0.0f, 0.0f};
  const int nv = d.varyingCount;
  prim->varyings = nv ? arena_->allocate<Plane>(size_t(nv)) : nullptr;
  const int vo = layout_.varyingOffset();
  const Interpolation* interp = d.program->interpolation;
  for (int i = 0; i < nv; ++i) {
    // Smooth varyings are stored as value/w like every other primitive's.
    float value = v[vo + i];
    prim->varyings[i] = Plane{interp[i] == Interpolation::Smooth ? value * w.invW : value, 0.0f, 0.0f};
  }
  sink_(user_, prim);
}

}  // namespace glint::pipeline
