// Tile rasterizer and fragment pipeline (see raster.h).
#include "pipeline/raster.h"

#include <algorithm>
#include <bit>
#include <cmath>

#include "core/check.h"
#include "pipeline/fragment_ops.h"
#include "pipeline/observer.h"

namespace glint::pipeline {

using simd::Float;
using simd::Int;
using simd::Int64;
using simd::Mask;
using simd::kBlockHeight;
using simd::kBlockWidth;
using simd::kLanes;
using simd::kLaneX;
using simd::kLaneY;

namespace {

const Float& laneXf() {
  static const Float v = [] {
    Float f;
    for (int i = 0; i < kLanes; ++i) f.set(i, float(kLaneX[i]));
    return f;
  }();
  return v;
}
const Float& laneYf() {
  static const Float v = [] {
    Float f;
    for (int i = 0; i < kLanes; ++i) f.set(i, float(kLaneY[i]));
    return f;
  }();
  return v;
}
const Int& laneXi() {
  static const Int v = [] {
    Int f;
    for (int i = 0; i < kLanes; ++i) f.set(i, kLaneX[i]);
    return f;
  }();
  return v;
}
const Int& laneYi() {
  static const Int v = [] {
    Int f;
    for (int i = 0; i < kLanes; ++i) f.set(i, kLaneY[i]);
    return f;
  }();
  return v;
}

inline Float evalPlane(const Plane& p, Float fx, Float fy) { return p.c0 + p.dx * fx + p.dy * fy; }

// Everything the fragment stage needs for one primitive within one tile.
struct FragmentStage {
  const RasterPrimitive& prim;
  const DrawContext& draw;
  const TileRect& rect;  // tile intersected with the primitive's bounds, inclusive-exclusive
  RasterCounters& counters;
  bool early;
  bool instrumented;  // DrawContext::instrumented: observer or detailed statistics

  // Runs the fragment pipeline on one block. coverageAlpha (smooth primitives) multiplies alpha.
  void shade(int bx, int by, Mask mask, const Float* coverageAlpha) {
    if (instrumented) [[unlikely]]
      shadeBlock<true>(bx, by, mask, coverageAlpha);
    else
      shadeBlock<false>(bx, by, mask, coverageAlpha);
  }

  // kObserve: also count kills per test and report the block to the draw's observer.
  template <bool kObserve>
  void shadeBlock(int bx, int by, Mask mask, const Float* coverageAlpha) {
    // Lanes outside the rectangle this tile may write (framebuffer, scissor, tile).
    Int px = Int(bx) + laneXi(), py = Int(by) + laneYi();
    if (bx < rect.x0 || by < rect.y0 || bx + kBlockWidth > rect.x1 || by + kBlockHeight > rect.y1) {
      mask &= simd::greaterEqual(px, Int(rect.x0)) & simd::lessThan(px, Int(rect.x1)) &
              simd::greaterEqual(py, Int(rect.y0)) & simd::lessThan(py, Int(rect.y1));
    }
    if (draw.state.raster.polygonStipple && prim.kind == PrimitiveKind::Triangle) {
      uint32_t bits = 0;
      for (int i = 0; i < kLanes; ++i) {
        uint32_t row = draw.state.raster.polygonStipplePattern[(by + kLaneY[i]) & 31];
        bits |= ((row >> (31 - ((bx + kLaneX[i]) & 31))) & 1u) << i;
      }
      mask &= Mask::fromBits(bits);
    }
    if (simd::none(mask)) return;
    counters.fragmentsRasterized += std::popcount(simd::laneBits(mask));

    PixelBlock block;
    block.bx = bx;
    block.by = by;
    block.interior = bx + kBlockWidth <= draw.framebufferWidth && by + kBlockHeight <= draw.framebufferHeight;
    [[maybe_unused]] FragmentBlock record;

    const Float fx = Float(float(bx - prim.refX)) + laneXf();
    const Float fy = Float(float(by - prim.refY)) + laneYf();
    Float z = evalPlane(prim.z, fx, fy);
    if (!draw.state.raster.depthClamp) z = simd::clamp(z, Float(0.0f), Float(1.0f));
    if constexpr (kObserve) {
      record.primitive = &prim;
      record.bx = bx;
      record.by = by;
      record.early = early;
      record.rasterized = simd::laneBits(mask);
      record.z = z;
    }

    if (early) {
      if constexpr (kObserve) {
        const Mask tested = mask, stencilPass = beginDepthStencil(record, block, z, mask);
        mask = depthStencilTest(draw, prim.frontFacing, block, z, mask);
        endDepthStencil(record, tested, stencilPass, mask, true);
        if (simd::none(mask)) return finish(record);
      } else {
        mask = depthStencilTest(draw, prim.frontFacing, block, z, mask);
        if (simd::none(mask)) return;
      }
    }

    const Program& program = *draw.program;
    FragmentInput in;
    alignas(32) Float varyings[kMaxVaryings];
    const Float invW = evalPlane(prim.invW, fx, fy);
    const Float w = draw.anyPerspective ? Float(1.0f) / invW : Float(1.0f);
    const Interpolation* interp = program.interpolation;
    for (int i = 0; i < draw.varyingCount; ++i) {
      Float v = evalPlane(prim.varyings[i], fx, fy);
      varyings[i] = interp[i] == Interpolation::Smooth ? v * w : v;
    }
    in.varyings = varyings;
    in.fragCoord = Vec4v(toFloat(px) + 0.5f, toFloat(py) + 0.5f, z, invW);
    in.coverage = mask;
    in.frontFacing = prim.frontFacing;
    in.primitiveId = prim.primitiveId;
    if (prim.kind == PrimitiveKind::Point) {
      // gl_PointCoord: (0, 0) at the upper left of the point (GL 2.0 section 3.3.1 default).
      float inv = 1.0f / prim.pointSize;
      float left = prim.pointX - 0.5f * prim.pointSize;
      float top = prim.pointY + 0.5f * prim.pointSize;
      in.pointCoord = Vec2v((in.fragCoord.x - left) * inv, (Float(top) - in.fragCoord.y) * inv);
    } else {
      in.pointCoord = Vec2v(Float(0.0f), Float(0.0f));
    }

    FragmentOutput out;
    out.discarded = Mask::none();
    out.depth = z;
    for (int i = 0; i < program.colorOutputCount; ++i) out.color[i] = Vec4v(Float(0.0f));
    program.fragment->run(in, out);
    counters.fragmentsShaded += std::popcount(simd::laneBits(mask));
    if constexpr (kObserve) {
      record.shaded = simd::laneBits(mask);
      record.discarded = simd::laneBits(mask & out.discarded);
      record.input = &in;
      record.output = &out;
      counters.discarded += std::popcount(record.discarded);
    }
    mask &= ~out.discarded;
    if (coverageAlpha) out.color[0].w = out.color[0].w * *coverageAlpha;
    if constexpr (kObserve) {
      const Mask beforeAlpha = mask;
      mask = alphaTest(draw.state.alphaTest, out.color[0].w, mask);
      record.killedAlpha = simd::laneBits(beforeAlpha & ~mask);
      counters.killedAlpha += std::popcount(record.killedAlpha);
      if (simd::none(mask)) return finish(record);
    } else {
      mask = alphaTest(draw.state.alphaTest, out.color[0].w, mask);
      if (simd::none(mask)) return;
    }
    if (!early) {
      Float depth = program.writesDepth ? simd::clamp(out.depth, Float(0.0f), Float(1.0f)) : z;
      if constexpr (kObserve) {
        const Mask tested = mask, stencilPass = beginDepthStencil(record, block, depth, mask);
        mask = depthStencilTest(draw, prim.frontFacing, block, depth, mask);
        endDepthStencil(record, tested, stencilPass, mask, false);
        if (simd::none(mask)) return finish(record);
      } else {
        mask = depthStencilTest(draw, prim.frontFacing, block, depth, mask);
        if (simd::none(mask)) return;
      }
    }
    if constexpr (kObserve) {
      record.written = simd::laneBits(mask);
      if (draw.observer) draw.observer->fragmentBlock(FragmentBlock::kBeforeWrite, record);
    }
    writeColors(draw, block, out, mask);
    counters.pixelsWritten += std::popcount(simd::laneBits(mask));
    if constexpr (kObserve) finish(record);
  }

  // Instrumented stage: reports the block before the depth/stencil test changes the buffers and
  // returns the lanes that pass the stencil test alone (to tell its kills from the depth test's).
  Mask beginDepthStencil(FragmentBlock& record, const PixelBlock& block, Float depth, Mask mask) {
    record.tested = simd::laneBits(mask);
    record.testedDepth = depth;
    if (draw.observer) draw.observer->fragmentBlock(FragmentBlock::kBeforeDepthStencil, record);
    return stencilTestLanes(draw, prim.frontFacing, block, mask);
  }
  void endDepthStencil(FragmentBlock& record, Mask tested, Mask stencilPass, Mask passed, bool earlyTest) {
    const uint32_t stencilKilled = simd::laneBits(tested & ~stencilPass);
    const uint32_t depthKilled = simd::laneBits(tested & stencilPass & ~passed);
    (earlyTest ? record.killedStencilEarly : record.killedStencilLate) = stencilKilled;
    (earlyTest ? record.killedDepthEarly : record.killedDepthLate) = depthKilled;
    counters.killedStencil += std::popcount(stencilKilled);
    counters.killedDepth += std::popcount(depthKilled);
    if (earlyTest) counters.killedEarly += std::popcount(stencilKilled | depthKilled);
  }

  void finish(FragmentBlock& record) {
    if (draw.observer) draw.observer->fragmentBlock(FragmentBlock::kDone, record);
  }

};

TileRect clampToPrimitive(const RasterPrimitive& prim, const TileRect& tile) {
  return TileRect{std::max(tile.x0, prim.minX), std::max(tile.y0, prim.minY), std::min(tile.x1, prim.maxX + 1),
                  std::min(tile.y1, prim.maxY + 1)};
}

void rasterizeTriangle(FragmentStage& stage) {
  const RasterPrimitive& prim = stage.prim;
  const TileRect& r = stage.rect;
  const int bx0 = r.x0 & ~(kBlockWidth - 1), by0 = r.y0 & ~(kBlockHeight - 1);
  Int64 laneOffset[3];
  int64_t minOffset[3], maxOffset[3];
  for (int e = 0; e < 3; ++e) {
    for (int i = 0; i < kLanes; ++i)
      laneOffset[e].set(i, prim.edgeStepX[e] * kLaneX[i] + prim.edgeStepY[e] * kLaneY[i]);
    const int64_t sx = prim.edgeStepX[e] * (kBlockWidth - 1), sy = prim.edgeStepY[e] * (kBlockHeight - 1);
    minOffset[e] = std::min<int64_t>(0, sx) + std::min<int64_t>(0, sy);
    maxOffset[e] = std::max<int64_t>(0, sx) + std::max<int64_t>(0, sy);
  }
  for (int by = by0; by < r.y1; by += kBlockHeight) {
    int64_t rowBase[3];
    for (int e = 0; e < 3; ++e) rowBase[e] = prim.edgeC[e] + prim.edgeStepX[e] * bx0 + prim.edgeStepY[e] * by;
    for (int bx = bx0; bx < r.x1; bx += kBlockWidth) {
      bool outside = false, full = true;
      for (int e = 0; e < 3; ++e) {
        const int64_t base = rowBase[e] + prim.edgeStepX[e] * (bx - bx0);
        if (base + maxOffset[e] < 0) {
          outside = true;
          break;
        }
        if (base + minOffset[e] < 0) full = false;
      }
      if (outside) continue;
      Mask mask = Mask::all();
      if (!full) {
        for (int e = 0; e < 3; ++e) {
          const int64_t base = rowBase[e] + prim.edgeStepX[e] * (bx - bx0);
          mask &= simd::nonNegative(Int64(base) + laneOffset[e]);
        }
        if (simd::none(mask)) continue;
      }
      stage.shade(bx, by, mask, nullptr);
    }
  }
}

// The uninstrumented triangle path: the fragment pipeline of FragmentStage::shadeBlock<false>,
// run a span at a time (the covered blocks of one block row of the tile) so each stage is one
// loop per span: depth/stencil and colour writes resolved once per primitive
// (resolveFragmentOps), then the shader on each block. Plane evaluation is split
// into a per-column part (c0 + dx * fx, once per primitive and tile) and a per-row part
// (dy * fy); the sum is formed in evalPlane's order, so every value is bit-identical to it.
constexpr int kMaxTileColumns = kTileSize / kBlockWidth;

// Lanes where base + offset >= 0, for a block's edge value `base` (int64) and its lanes' offsets
// from it when every |offset| < kNarrowEdgeLimit: clamping -base to +-kNarrowEdgeLimit changes no
// comparison's outcome, so the test runs on int32 lanes. Edge steps reach 2^32 for triangles
// across the guard band; those keep the int64 lanes.
constexpr int64_t kNarrowEdgeLimit = int64_t(1) << 30;
inline Mask edgeCovers(int64_t base, Int offset) {
  const int64_t threshold = std::clamp<int64_t>(-base, -kNarrowEdgeLimit, kNarrowEdgeLimit);
  return simd::greaterEqual(offset, Int(int32_t(threshold)));
}

// varyings[v] = col[v] + row[v] for v < n (times w when kPerspective), with the count a
// compile-time constant for the common shapes so the loop unrolls into one load, add and store
// per varying (the fixed-function colour alone: 4; colour and one texture unit: 8).
template <bool kPerspective, int kCount>
inline void interpolateFixed(Float* varyings, const Float* col, const Float* row, Float w) {
  for (int v = 0; v < kCount; ++v) varyings[v] = kPerspective ? (col[v] + row[v]) * w : col[v] + row[v];
}
template <bool kPerspective>
inline void interpolate(Float* varyings, const Float* col, const Float* row, Float w, int count) {
  switch (count) {
    case 4: return interpolateFixed<kPerspective, 4>(varyings, col, row, w);
    case 8: return interpolateFixed<kPerspective, 8>(varyings, col, row, w);
    case 12: return interpolateFixed<kPerspective, 12>(varyings, col, row, w);
    default:
      for (int v = 0; v < count; ++v) varyings[v] = kPerspective ? (col[v] + row[v]) * w : col[v] + row[v];
  }
}

// rowTerms[p] = dy[p] * fy for the planes of a block row; unrolled for the common plane counts
// (z and 1/w beside 4, 8 or 12 varyings), as interpolate.
template <int kCount>
inline void rowTermsFixed(Float* rowTerms, const float* dy, Float fy) {
  for (int p = 0; p < kCount; ++p) rowTerms[p] = Float(dy[p]) * fy;
}
inline void computeRowTerms(Float* rowTerms, const float* dy, Float fy, int count) {
  switch (count) {
    case 6: return rowTermsFixed<6>(rowTerms, dy, fy);
    case 10: return rowTermsFixed<10>(rowTerms, dy, fy);
    case 14: return rowTermsFixed<14>(rowTerms, dy, fy);
    default:
      for (int p = 0; p < count; ++p) rowTerms[p] = Float(dy[p]) * fy;
  }
}

int laneCount(const Mask* masks, int count) {
  int n = 0;
  for (int i = 0; i < count; ++i) n += std::popcount(simd::laneBits(masks[i]));
  return n;
}

// The span path's per-column state for one primitive in one tile (about 80 KB of stack).
struct SpanScratch {
  Float columnTerms[kMaxTileColumns][2 + kMaxVaryings];
  Float varyings[kMaxTileColumns][kMaxVaryings];
  FragmentInput inputs[kMaxTileColumns];
  FragmentOutput outputs[kMaxTileColumns];
};

void rasterizeTriangleFast(const RasterPrimitive& prim, const TileRect& r, RasterCounters& counters) {
  SpanScratch scratch;
  const DrawContext& draw = *prim.draw;
  const Program& program = *draw.program;
  const ResolvedFragmentOps ops = resolveFragmentOps(draw);
  const bool early = draw.earlyFragmentTests;
  const bool alphaTestOn = draw.state.alphaTest.enabled;
  const bool clampDepth = !draw.state.raster.depthClamp;
  // 1/w constant at exactly 1 (every vertex has w = 1: orthographic and 2D drawing) makes the
  // perspective division w = 1 / 1 = 1 and every v * w = v exactly, so it is skipped.
  const bool unitW = prim.invW.dx == 0.0f && prim.invW.dy == 0.0f && prim.invW.c0 == 1.0f;
  const bool perspective = draw.anyPerspective && !unitW;
  const int varyingCount = draw.varyingCount;
  const int planeCount = 2 + varyingCount;  // z, 1/w, varyings
  const int colorOutputs = program.colorOutputCount;
  uint64_t smoothBits = 0;
  for (int i = 0; i < varyingCount; ++i)
    if (program.interpolation[i] == Interpolation::Smooth) smoothBits |= uint64_t(1) << i;
  const bool allSmooth = perspective && smoothBits == (varyingCount == 64 ? ~uint64_t(0) : (uint64_t(1) << varyingCount) - 1);

  const int bx0 = r.x0 & ~(kBlockWidth - 1), by0 = r.y0 & ~(kBlockHeight - 1);
  const int columnCount = (r.x1 - bx0 + kBlockWidth - 1) / kBlockWidth;
  GLINT_CHECK(columnCount <= kMaxTileColumns);
  const Plane* planes[2 + kMaxVaryings];
  planes[0] = &prim.z;
  planes[1] = &prim.invW;
  for (int i = 0; i < varyingCount; ++i) planes[2 + i] = &prim.varyings[i];
  float planeDy[2 + kMaxVaryings];
  for (int p = 0; p < planeCount; ++p) planeDy[p] = planes[p]->dy;

  Mask columnInside[kMaxTileColumns];
  Float columnFragX[kMaxTileColumns];  // gl_FragCoord.x of the column's lanes
  for (int c = 0; c < columnCount; ++c) {
    const int bx = bx0 + c * kBlockWidth;
    columnFragX[c] = Float(float(bx) + 0.5f) + laneXf();
    const Float fx = Float(float(bx - prim.refX)) + laneXf();
    for (int p = 0; p < planeCount; ++p) scratch.columnTerms[c][p] = planes[p]->c0 + planes[p]->dx * fx;
    const Int px = Int(bx) + laneXi();
    columnInside[c] = simd::greaterEqual(px, Int(r.x0)) & simd::lessThan(px, Int(r.x1));
  }
  for (int c = 0; c < columnCount; ++c) {
    FragmentInput& in = scratch.inputs[c];
    in.varyings = scratch.varyings[c];
    in.frontFacing = prim.frontFacing;
    in.primitiveId = prim.primitiveId;
    in.pointCoord = Vec2v(Float(0.0f), Float(0.0f));
  }

  Int64 laneOffset[3];
  Int narrowOffset[3];
  bool narrow = true;
  int64_t minOffset[3], maxOffset[3], blockStepX[3];
  for (int e = 0; e < 3; ++e) {
    for (int i = 0; i < kLanes; ++i) {
      const int64_t offset = prim.edgeStepX[e] * kLaneX[i] + prim.edgeStepY[e] * kLaneY[i];
      laneOffset[e].set(i, offset);
      narrow = narrow && offset < kNarrowEdgeLimit && offset > -kNarrowEdgeLimit;
      narrowOffset[e].set(i, int32_t(offset));
    }
    const int64_t sx = prim.edgeStepX[e] * (kBlockWidth - 1), sy = prim.edgeStepY[e] * (kBlockHeight - 1);
    minOffset[e] = std::min<int64_t>(0, sx) + std::min<int64_t>(0, sy);
    maxOffset[e] = std::max<int64_t>(0, sx) + std::max<int64_t>(0, sy);
    blockStepX[e] = prim.edgeStepX[e] * kBlockWidth;
  }

  Float rowTerms[2 + kMaxVaryings];
  PixelBlock blocks[kMaxTileColumns];
  Mask masks[kMaxTileColumns];
  Float z[kMaxTileColumns];
  int columns[kMaxTileColumns];

  for (int by = by0; by < r.y1; by += kBlockHeight) {
    // Coverage of the row's blocks.
    const Int py = Int(by) + laneYi();
    const Mask rowInside = simd::greaterEqual(py, Int(r.y0)) & simd::lessThan(py, Int(r.y1));
    const bool interiorRow = by + kBlockHeight <= draw.framebufferHeight;
    int64_t base[3];
    for (int e = 0; e < 3; ++e) base[e] = prim.edgeC[e] + prim.edgeStepX[e] * bx0 + prim.edgeStepY[e] * by;
    // Columns [fullBegin, fullEnd) hold the blocks wholly inside all three edges (trivially
    // accepted: no edge test per block). Edge e at the least-covered lane of column c's block is
    // inner + c * blockStepX[e], linear in c, so its non-negative columns are a half line.
    int fullBegin = 0, fullEnd = columnCount;
    for (int e = 0; e < 3; ++e) {
      const int64_t inner = base[e] + minOffset[e], step = blockStepX[e];
      if (step > 0) {
        if (inner < 0) fullBegin = int(std::max<int64_t>(fullBegin, std::min<int64_t>((-inner + step - 1) / step, columnCount)));
      } else if (inner < 0) {
        fullEnd = 0;
      } else if (step < 0) {
        fullEnd = int(std::min<int64_t>(fullEnd, inner / -step + 1));
      }
    }
    int count = 0, lanes = 0;
    for (int c = 0; c < columnCount; ++c, base[0] += blockStepX[0], base[1] += blockStepX[1], base[2] += blockStepX[2]) {
      const bool full = c >= fullBegin && c < fullEnd;
      if (!full && (base[0] + maxOffset[0] < 0 || base[1] + maxOffset[1] < 0 || base[2] + maxOffset[2] < 0)) {
        // Wholly outside an edge. Edge values change by blockStepX per column, so an edge that
        // does not grow to the right stays failed for the rest of the row, and one that grows
        // first reaches its block's corner ceil(deficit / step) columns on: jump there (the
        // columns passed over all fail this same test).
        int skip = 1;
        bool restFail = false;
        for (int e = 0; e < 3; ++e) {
          const int64_t deficit = -(base[e] + maxOffset[e]);
          if (deficit <= 0) continue;
          if (blockStepX[e] <= 0) {
            restFail = true;
            break;
          }
          skip = int(std::max<int64_t>(skip, std::min<int64_t>((deficit + blockStepX[e] - 1) / blockStepX[e], columnCount)));
        }
        if (restFail) break;
        c += skip - 1;
        for (int e = 0; e < 3; ++e) base[e] += blockStepX[e] * (skip - 1);
        continue;
      }
      Mask mask = columnInside[c] & rowInside;
      if (!full && (base[0] + minOffset[0] < 0 || base[1] + minOffset[1] < 0 || base[2] + minOffset[2] < 0)) {
        if (narrow) [[likely]] {
          mask &= edgeCovers(base[0], narrowOffset[0]) & edgeCovers(base[1], narrowOffset[1]) &
                  edgeCovers(base[2], narrowOffset[2]);
        } else {
          for (int e = 0; e < 3; ++e) mask &= simd::nonNegative(Int64(base[e]) + laneOffset[e]);
        }
        if (simd::none(mask)) continue;
      }
      const int bx = bx0 + c * kBlockWidth;
      PixelBlock& block = blocks[count];
      block.bx = bx;
      block.by = by;
      block.interior = interiorRow && bx + kBlockWidth <= draw.framebufferWidth;
      masks[count] = mask;
      columns[count] = c;
      lanes += std::popcount(simd::laneBits(mask));
      ++count;
    }
    if (count == 0) continue;
    counters.fragmentsRasterized += lanes;

    const Float fy = Float(float(by - prim.refY)) + laneYf();
    computeRowTerms(rowTerms, planeDy, fy, planeCount);
    for (int i = 0; i < count; ++i) {
      const Float zi = scratch.columnTerms[columns[i]][0] + rowTerms[0];
      z[i] = clampDepth ? simd::clamp(zi, Float(0.0f), Float(1.0f)) : zi;
    }
    if (early && ops.depthStencil) {
      ops.depthStencil(draw, prim.frontFacing, blocks, z, masks, count);
      int kept = 0;
      while (kept < count && simd::any(masks[kept])) ++kept;
      for (int i = kept; i < count; ++i) {
        if (simd::none(masks[i])) continue;
        blocks[kept] = blocks[i], masks[kept] = masks[i], columns[kept] = columns[i], z[kept] = z[i];
        ++kept;
      }
      count = kept;
      if (count == 0) continue;
      lanes = laneCount(masks, count);
    }

    // Interpolation and shading.
    const Float fragY = Float(float(by) + 0.5f) + laneYf();
    for (int i = 0; i < count; ++i) {
      const Float* col = scratch.columnTerms[columns[i]];
      const Float invW = col[1] + rowTerms[1];
      const Float w = perspective ? Float(1.0f) / invW : Float(1.0f);
      Float* varyings = scratch.varyings[i];
      if (!perspective) {
        interpolate<false>(varyings, col + 2, rowTerms + 2, w, varyingCount);
      } else if (allSmooth) {
        interpolate<true>(varyings, col + 2, rowTerms + 2, w, varyingCount);
      } else {
        for (int v = 0; v < varyingCount; ++v) {
          const Float value = col[2 + v] + rowTerms[2 + v];
          varyings[v] = (smoothBits >> v) & 1 ? value * w : value;
        }
      }
      FragmentInput& in = scratch.inputs[i];
      in.fragCoord = Vec4v(columnFragX[columns[i]], fragY, z[i], invW);
      in.coverage = masks[i];
      FragmentOutput& out = scratch.outputs[i];
      out.discarded = Mask::none();
      out.depth = z[i];
      for (int k = 0; k < colorOutputs; ++k) out.color[k] = Vec4v(Float(0.0f));
    }
    const FragmentShader& shader = *program.fragment;
    shader.runBlocks(scratch.inputs, scratch.outputs, count);
    counters.fragmentsShaded += lanes;

    // Discard, alpha test, late depth/stencil, colour writes.
    const FragmentOutput* outputs = scratch.outputs;
    if (program.mayDiscard || alphaTestOn || (!early && ops.depthStencil)) {
      lanes = -1;
      // Late tests need the outputs beside their blocks: test in place, without compaction.
      for (int i = 0; i < count; ++i) {
        masks[i] &= ~outputs[i].discarded;
        if (alphaTestOn) masks[i] = alphaTest(draw.state.alphaTest, outputs[i].color[0].w, masks[i]);
      }
      if (!early && ops.depthStencil) {
        for (int i = 0; i < count; ++i)
          z[i] = program.writesDepth ? simd::clamp(outputs[i].depth, Float(0.0f), Float(1.0f)) : z[i];
        ops.depthStencil(draw, prim.frontFacing, blocks, z, masks, count);
      }
    }
    ops.writeColors(draw, blocks, outputs, masks, count);
    counters.pixelsWritten += lanes >= 0 ? lanes : laneCount(masks, count);
  }
}

void rasterizeLine(FragmentStage& stage) {
  const RasterPrimitive& prim = stage.prim;
  const TileRect& r = stage.rect;
  const int bx0 = r.x0 & ~(kBlockWidth - 1), by0 = r.y0 & ~(kBlockHeight - 1);
  const float sign = prim.pointSize;
  for (int by = by0; by < r.y1; by += kBlockHeight) {
    for (int bx = bx0; bx < r.x1; bx += kBlockWidth) {
      const Float cx = Float(float(bx) + 0.5f) + laneXf();
      const Float cy = Float(float(by) + 0.5f) + laneYf();
      const Float m = prim.xMajor ? cx : cy;
      const Float n = prim.xMajor ? cy : cx;
      const Float s = m * sign;
      const Float centre = Float(prim.minorOrigin) + Float(prim.minorSlope) * m;
      Mask mask;
      Float coverage;
      if (!prim.smooth) {
        mask = simd::greaterEqual(s, Float(prim.majorStart)) & simd::lessThan(s, Float(prim.majorEnd)) &
               simd::greaterEqual(n, centre - prim.halfWidth) & simd::lessThan(n, centre + prim.halfWidth);
      } else {
        // Antialiased: coverage falls off over one pixel at the sides and ends of the rectangle.
        const Float slopeScale = Float(1.0f / std::sqrt(1.0f + prim.minorSlope * prim.minorSlope));
        const Float dist = simd::abs(n - centre) * slopeScale;
        Float side = simd::clamp(Float(prim.halfWidth + 0.5f) - dist, Float(0.0f), Float(1.0f));
        Float ends = simd::clamp(simd::min(s - Float(prim.majorStart), Float(prim.majorEnd) - s) + 0.5f,
                                 Float(0.0f), Float(1.0f));
        coverage = side * ends;
        mask = simd::greaterThan(coverage, Float(0.0f));
      }
      if (prim.stipple && simd::any(mask)) {
        uint32_t bits = 0;
        for (int i = 0; i < kLanes; ++i) {
          float count = std::floor(s[i] - prim.stippleOrigin + 0.5f);
          int index = int(std::floor(count / float(prim.stippleFactor))) & 15;
          bits |= uint32_t((prim.stipplePattern >> index) & 1u) << i;
        }
        mask &= Mask::fromBits(bits);
      }
      if (simd::none(mask)) continue;
      stage.shade(bx, by, mask, prim.smooth ? &coverage : nullptr);
    }
  }
}

void rasterizePoint(FragmentStage& stage) {
  const RasterPrimitive& prim = stage.prim;
  const TileRect& r = stage.rect;
  const int bx0 = r.x0 & ~(kBlockWidth - 1), by0 = r.y0 & ~(kBlockHeight - 1);
  const float half = prim.pointSize * 0.5f;
  for (int by = by0; by < r.y1; by += kBlockHeight) {
    for (int bx = bx0; bx < r.x1; bx += kBlockWidth) {
      const Float cx = Float(float(bx) + 0.5f) + laneXf();
      const Float cy = Float(float(by) + 0.5f) + laneYf();
      Mask mask;
      Float coverage;
      if (!prim.smooth) {
        mask = simd::greaterEqual(cx, Float(prim.pointX - half)) & simd::lessThan(cx, Float(prim.pointX + half)) &
               simd::greaterEqual(cy, Float(prim.pointY - half)) & simd::lessThan(cy, Float(prim.pointY + half));
      } else {
        const Float dx = cx - prim.pointX, dy = cy - prim.pointY;
        const Float dist = simd::sqrt(dx * dx + dy * dy);
        coverage = simd::clamp(Float(half + 0.5f) - dist, Float(0.0f), Float(1.0f));
        mask = simd::greaterThan(coverage, Float(0.0f));
      }
      if (simd::none(mask)) continue;
      stage.shade(bx, by, mask, prim.smooth ? &coverage : nullptr);
    }
  }
}

}  // namespace

void rasterizePrimitive(const RasterPrimitive& prim, const TileRect& tile, RasterCounters& counters) {
  const TileRect rect = clampToPrimitive(prim, tile);
  if (rect.x0 >= rect.x1 || rect.y0 >= rect.y1) return;
  FragmentStage stage{prim, *prim.draw, rect, counters, prim.draw->earlyFragmentTests, prim.draw->instrumented};
  switch (prim.kind) {
    case PrimitiveKind::Triangle:
      if (!stage.instrumented && !prim.draw->state.raster.polygonStipple)
        rasterizeTriangleFast(prim, rect, counters);
      else
        rasterizeTriangle(stage);
      break;
    case PrimitiveKind::Line: rasterizeLine(stage); break;
    case PrimitiveKind::Point: rasterizePoint(stage); break;
  }
}

}  // namespace glint::pipeline
