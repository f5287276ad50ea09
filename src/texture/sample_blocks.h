// Sampling several blocks with one texture and sampler at once (a span of a tile row, handed to
// a fragment shader by FragmentShader::runBlocks). At SamplePrecision::Exact it gives exactly
// glint::sample's result for each block; the texture-dependent decisions (completeness, the RGBA8
// path, the level and its sizes when no LOD is needed) are made once for the span, not per block.
// Implemented in src/texture/sampler.cpp; called by the fixed-function fragment kernel
// (src/gl/ff_fragment.cpp).
#pragma once

#include <cstdint>

#include "glint/texture.h"

namespace glint {

enum class SamplePrecision : uint8_t {
  // Exactly sample()'s arithmetic.
  Exact,
  // 2D RGBA8 LINEAR filtering (the RGBA8 path) with 7-bit weights and the lerps on the bytes in
  // integer arithmetic, about the precision of llvmpipe's unorm8 filtering: each channel within
  // 3/255 of Exact (under 1/255 on average), at about half the instructions. Every other request
  // (NEAREST, other formats and targets, border-reading wraps) is filtered Exactly.
  // For the fixed-function pipeline, whose result goes to an 8-bit framebuffer anyway.
  Unorm8Weights,
};

// out[i] = sample(texture, sampler, coords[i], lodBias) for i in [0, count), at `precision`.
void sampleBlocks(const Texture& texture, const SamplerState& sampler, const Vec3v* coords, simd::Float lodBias,
                  Vec4v* out, int count, SamplePrecision precision = SamplePrecision::Exact);

}  // namespace glint
