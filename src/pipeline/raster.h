// Rasterization of one primitive inside one tile: finds the covered pixels block by block
// (simd::kLanes pixels, two 2x2 quads), interpolates depth, 1/w and varyings, runs the fragment
// shader and the per-fragment operations. Called by the device's back end, one thread per tile.
#pragma once

#include <cstdint>

#include "pipeline/setup.h"

namespace glint::pipeline {

inline constexpr int kTileSize = 64;

struct TileRect {
  int x0, y0, x1, y1;  // [x0, x1) x [y0, y1)
};

// One per back-end thread, each on its own cache lines (threads update theirs per span).
struct alignas(64) RasterCounters {
  uint64_t fragmentsRasterized = 0;
  uint64_t fragmentsShaded = 0;
  uint64_t pixelsWritten = 0;
  // Counted by the instrumented fragment stage only (DrawContext::instrumented).
  uint64_t killedStencil = 0, killedDepth = 0, killedEarly = 0, discarded = 0, killedAlpha = 0;

  RasterCounters& operator+=(const RasterCounters& o) {
    fragmentsRasterized += o.fragmentsRasterized;
    fragmentsShaded += o.fragmentsShaded;
    pixelsWritten += o.pixelsWritten;
    killedStencil += o.killedStencil;
    killedDepth += o.killedDepth;
    killedEarly += o.killedEarly;
    discarded += o.discarded;
    killedAlpha += o.killedAlpha;
    return *this;
  }
};

void rasterizePrimitive(const RasterPrimitive& prim, const TileRect& tile, RasterCounters& counters);

}  // namespace glint::pipeline
