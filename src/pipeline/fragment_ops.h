// Per-fragment operations in GL order (GL 1.5 chapter 4.1): alpha test, stencil test, depth test,
// blending, logic op, colour masks, and the writes to the framebuffer. They work on one block of
// simd::kLanes pixels (two 2x2 quads) at a time; the rasterizer calls them for each block a
// primitive covers, from the one thread that owns the block's tile.
#pragma once

#include "glint/pipeline.h"
#include "pipeline/setup.h"

namespace glint::pipeline {

struct PixelBlock {
  int bx = 0, by = 0;     // pixel of lane 0
  bool interior = false;  // all lanes inside the framebuffer
};

// Window depth in [0, 1] to the depth buffer's representation, and back (Depth24: unorm24).
simd::Int depthToUnorm24(simd::Float z);

// Alpha test (section 4.1.4) on the first colour output's alpha.
simd::Mask alphaTest(const AlphaTestState& state, simd::Float alpha, simd::Mask mask);

// Stencil test then depth test (sections 4.1.5-4.1.6) with their buffer updates for `mask`
// lanes; returns the lanes that passed both. Missing buffers pass.
simd::Mask depthStencilTest(const DrawContext& draw, bool frontFacing, const PixelBlock& block, simd::Float z,
                            simd::Mask mask);
// The lanes of `mask` that pass the stencil test alone, changing nothing (all of them when the
// test is off). For the instrumented fragment stage, to tell stencil kills from depth kills.
simd::Mask stencilTestLanes(const DrawContext& draw, bool frontFacing, const PixelBlock& block, simd::Mask mask);

// Blending, logic op and colour masks (sections 4.1.8-4.1.10), then writes every colour
// attachment for `mask` lanes.
void writeColors(const DrawContext& draw, const PixelBlock& block, const FragmentOutput& out, simd::Mask mask);

// The per-fragment operations of one draw resolved once (per primitive) to kernels specialised
// for its state: depth tests on Depth24 without stencil by compare function and write mask, and
// single-RGBA8-target colour writes with blending off, SRC_ALPHA / ONE_MINUS_SRC_ALPHA or ONE /
// ONE. Every other state gets the generic functions above. A specialised kernel gives the same
// bits as the generic one (same arithmetic in the same order); it only skips the dispatch.
//
// The kernels work on a span: `count` blocks of one block row of one tile, in increasing x, each
// with its own lane mask, which the depth/stencil kernel narrows in place to the passing lanes.
using DepthStencilFn = void (*)(const DrawContext& draw, bool frontFacing, const PixelBlock* blocks, const simd::Float* z,
                                simd::Mask* masks, int count);
using ColorWriteFn = void (*)(const DrawContext& draw, const PixelBlock* blocks, const FragmentOutput* out,
                              const simd::Mask* masks, int count);
struct ResolvedFragmentOps {
  DepthStencilFn depthStencil = nullptr;  // null: neither test applies (every lane passes, nothing written)
  ColorWriteFn writeColors = nullptr;
};
ResolvedFragmentOps resolveFragmentOps(const DrawContext& draw);

// Clears [x0, x1) x [y0, y1) of the requested buffers, honouring write masks.
void clearRect(Framebuffer& target, const ClearRequest& request, int x0, int y0, int x1, int y1);

// Blend factor/equation evaluation, exposed for tests: one channel group (rgb or alpha).
simd::Float blendFactor(BlendFactor f, int channel, const Vec4v& src, const Vec4v& dst, const Vec4& constant);
simd::Float blendEquation(BlendEquation eq, simd::Float s, simd::Float sf, simd::Float d, simd::Float df);
simd::Int applyStencilOp(StencilOp op, simd::Int value, int reference);
simd::Mask compare(CompareFunc func, simd::Float a, simd::Float b);
simd::Mask compare(CompareFunc func, simd::Int a, simd::Int b);
uint32_t applyLogicOp(LogicOp op, uint32_t src, uint32_t dst);

}  // namespace glint::pipeline
