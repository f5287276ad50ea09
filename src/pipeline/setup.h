// Primitive setup: from clip-space vertices to what the rasterizer consumes. Performs the
// perspective division and viewport transform (GL 1.5 section 2.11.1), face determination and
// culling (3.5.1), polygon modes and polygon offset (3.5.4-3.5.5), snaps triangle vertices to
// fixed point with kSubpixelBits and builds the edge functions with the top-left fill rule,
// and the planes that interpolate depth, 1/w and every varying. Called by the device's front end
// per assembled (and clipped) primitive; the result lives in the frame arena until the flush.
#pragma once

#include <cstdint>

#include "core/arena.h"
#include "glint/pipeline.h"
#include "pipeline/clipper.h"
#include "pipeline/vertex.h"

namespace glint::pipeline {

class Observer;

inline constexpr int kSubpixelBits = 8;
inline constexpr int kSubpixelScale = 1 << kSubpixelBits;
// Window coordinates handed to the rasterizer stay within +-kGuardBandPixels, so fixed-point
// coordinates fit in 8 + 15 bits and edge products in int64 with room to spare.
inline constexpr float kGuardBandPixels = 16384.0f;

// What every primitive of one draw shares; snapshotted into the arena at draw time.
struct DrawContext {
  const Program* program = nullptr;
  RenderState state;
  Framebuffer* target = nullptr;
  int varyingCount = 0;
  bool anyPerspective = false;    // some varying is Smooth: needs 1/w per fragment
  bool earlyFragmentTests = false;  // depth/stencil may run before shading
  int framebufferWidth = 0, framebufferHeight = 0;
  // The rectangle fragments may land in (scissor intersected with the framebuffer), inclusive.
  int clipMinX = 0, clipMinY = 0, clipMaxX = -1, clipMaxY = -1;
  float depthResolution = 1.0f / 16777215.0f;  // r of the polygon offset (section 3.5.5)
  // Debugging (observer.h): hooks to call, and whether the rasterizer runs the instrumented
  // fragment stage (an observer, or detailed statistics).
  Observer* observer = nullptr;
  bool instrumented = false;
  uint32_t drawIndex = 0;  // draws since the observer was attached
};

// value(px, py) = c0 + dx * (px - refX) + dy * (py - refY) at pixel centres.
struct Plane {
  float c0, dx, dy;
};

enum class PrimitiveKind : uint8_t { Triangle, Line, Point };

struct RasterPrimitive {
  PrimitiveKind kind;
  bool frontFacing;
  bool smooth;  // antialiased line/point: coverage goes into alpha
  uint32_t primitiveId;
  const DrawContext* draw;
  int minX, minY, maxX, maxY;  // inclusive pixel bounds, within the draw's clip rectangle
  int refX, refY;              // plane origin

  // Triangles use the edges, lines and points the fields after them: the two share storage
  // (a smaller primitive is less memory traffic between front end and back end).
  union {
    // Triangles: edge i is covered where stepX[i] * px + stepY[i] * py + c[i] >= 0.
    struct {
      int64_t edgeC[3], edgeStepX[3], edgeStepY[3];
    };
    struct {
      // Lines: the pixel centre (px+0.5, py+0.5) is covered when its major-axis coordinate m lies
      // in [majorStart, majorEnd) and its minor coordinate n in
      // [minorAt(m) - halfWidth, minorAt(m) + halfWidth).
      bool xMajor;
      float majorStart, majorEnd;
      float minorOrigin, minorSlope;  // minorAt(m) = minorOrigin + minorSlope * m
      float halfWidth;
      int stippleFactor;
      uint16_t stipplePattern;
      bool stipple;
      float stippleOrigin;  // major coordinate where stipple counting starts, minus any carried count

      // Points: centre and size in window coordinates (lines: pointSize is the major axis' sign).
      float pointX, pointY, pointSize;
    };
  };

  Plane z;
  Plane invW;
  Plane* varyings;  // draw->varyingCount planes (for triangles, right after the primitive)
};

// Builds raster primitives and hands them to a sink (the binner).
class PrimitiveSetup {
 public:
  using Sink = void (*)(void* user, const RasterPrimitive* prim);

  void begin(const DrawContext* draw, Arena* arena, const VertexLayout& layout, Sink sink, void* user);

  // A polygon (triangle, or a clipped triangle with up to kMaxClippedVertices vertices), with the
  // provoking vertex for flat varyings.
  void polygon(const ClippedPolygon& poly, const float* provoking, uint32_t primitiveId);
  // The same with the vertices' window coordinates already computed (all windowValid), as the
  // vertex stage stores them.
  void polygon(const ClippedPolygon& poly, const WindowVertex* window, const float* provoking, uint32_t primitiveId);
  // An unclipped triangle with its vertices' window coordinates (all windowValid); edges: bit i
  // set = edge i is a boundary edge (for polygon line/point mode).
  void unclippedTriangle(const float* const v[3], const WindowVertex window[3], uint8_t edges, const float* provoking,
                         uint32_t primitiveId);
  // Returns the number of pixels the line advances along its major axis (for line stipple
  // continuing across the segments of a strip).
  float line(const float* a, const float* b, const float* provoking, uint32_t primitiveId, float stippleCarry,
             bool fromPolygon, bool frontFacing, float depthOffset);
  void point(const float* v, uint32_t primitiveId, bool fromPolygon, bool frontFacing, float depthOffset);

  uint64_t trianglesSetUp = 0;
  uint64_t culled = 0;

 private:
  bool toWindow(const float* v, WindowVertex* out) const;
  void triangle(const float* const v[3], const WindowVertex w[3], const float* provoking, uint32_t primitiveId,
                bool frontFacing, float depthOffset);
  float polygonOffset(const WindowVertex w[], int count) const;

  const DrawContext* draw_ = nullptr;
  Arena* arena_ = nullptr;
  VertexLayout layout_;
  Sink sink_ = nullptr;
  void* user_ = nullptr;
};

}  // namespace glint::pipeline
