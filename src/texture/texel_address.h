// Texel addressing of GL 1.5 section 3.8.8 on 8 lanes: a normalized coordinate and a level size
// become texel indices (NEAREST: i = wrap(floor(u)); LINEAR: i0 = wrap(floor(u - 1/2)),
// i1 = wrap(floor(u - 1/2) + 1), alpha = frac(u - 1/2)), plus which indices fall on the border
// (CLAMP_TO_BORDER, and CLAMP under LINEAR). Used by src/texture/sampler.cpp, one wrap mode per
// call for a whole block.
#pragma once

#include "glint/simd.h"
#include "glint/texture.h"

namespace glint::texel {

using simd::Float;
using simd::Int;
using simd::Mask;

// Forced inline for speed, except in the scalar fallback (see GLINT_INLINE in glint/math.h).
#if defined(GLINT_SIMD_SCALAR)
#define GLINT_TEXEL_INLINE inline
#else
#define GLINT_TEXEL_INLINE [[gnu::always_inline]] inline
#endif

// floor(x) as a float and as an integer, for |x| < 2^22: adding 1.5 * 2^23 rounds x to an
// integer held in the low mantissa bits, which then read directly as an int (no range checks
// needed, unlike simd::toInt, because callers bound their inputs first).
struct Floor {
  Float value;
  Int index;
};
GLINT_TEXEL_INLINE Floor floorSplit(Float x) {
  const Float magic(12582912.0f);
  const Float t = x + magic;
  const Float r = t - magic;
  const Mask over = simd::greaterThan(r, x);  // rounded up: step back one
  return {simd::select(over, r - 1.0f, r), simd::bitcastToInt(t) - Int(0x4B400000) + over.bits};
}
GLINT_TEXEL_INLINE Int floorToInt(Float x) { return floorSplit(x).index; }
GLINT_TEXEL_INLINE Int clampInt(Int x, Int lo, Int hi) { return simd::min(simd::max(x, lo), hi); }

// Coordinates beyond +-2^21 (and NaN, infinities) read as 0: no texture is that large, and it
// keeps every floor below in floorSplit's exact range.
inline constexpr float kMaxCoordinate = 2097152.0f;
GLINT_TEXEL_INLINE Float sanitize(Float s) {
  return simd::select(simd::lessEqual(simd::abs(s), Float(kMaxCoordinate)), s, Float(0.0f));
}

struct NearestIndex {
  Int i;        // always a valid index in [0, size)
  Mask border;  // lanes whose texel is the border colour instead
};
struct LinearIndex {
  Int i0, i1;  // always valid indices
  Float alpha;
  Mask border0, border1;
};

// x mod 2n for x in [-1, 2n], then the mirror of MIRRORED_REPEAT:
// wrap(i) = (n - 1) - mirror((i mod 2n) - n), mirror(a) = a >= 0 ? a : -(1 + a).
GLINT_TEXEL_INLINE Int mirrorIndex(Int x, Int n) {
  Int twoN = n + n;
  x = simd::select(simd::lessThan(x, Int(0)), x + twoN, x);
  x = simd::select(simd::greaterEqual(x, twoN), x - twoN, x);
  return simd::select(simd::greaterEqual(x, n), twoN - Int(1) - x, x);
}

// Why the periodic modes reduce s first: frac(s) (and s mod 2) are exact in float, so
// floor(frac(s) * n) is floor(s * n) mod n without an integer division and without the precision
// s * n loses for large s. A reduced coordinate that rounds up to the period's end can only come
// from an exact value just below it, hence the min(.., last) corrections. Callers pass sanitized
// coordinates and sizes below 2^16.
GLINT_TEXEL_INLINE NearestIndex nearestIndex(Wrap wrap, Float s, Int n, Float nf) {
  NearestIndex r;
  r.border = Mask::none();
  switch (wrap) {
    case Wrap::Repeat:
      r.i = simd::min(floorToInt((s - floorSplit(s).value) * nf), n - Int(1));
      break;
    case Wrap::MirroredRepeat: {
      Float m = s - 2.0f * floorSplit(s * 0.5f).value;
      r.i = mirrorIndex(simd::min(floorToInt(m * nf), n + n - Int(1)), n);
      break;
    }
    case Wrap::ClampToEdge:
      r.i = clampInt(floorToInt(simd::clamp(s * nf, Float(-1.0f), nf + 1.0f)), Int(0), n - Int(1));
      break;
    case Wrap::ClampToBorder: {
      Int i = floorToInt(simd::clamp(s * nf, Float(-1.0f), nf));
      r.border = simd::lessThan(i, Int(0)) | simd::greaterEqual(i, n);
      r.i = clampInt(i, Int(0), n - Int(1));
      break;
    }
    case Wrap::Clamp:
      // GL_CLAMP clamps s to [0, 1]; under NEAREST that never reaches the border.
      r.i = simd::min(floorToInt(simd::clamp(s, Float(0.0f), Float(1.0f)) * nf), n - Int(1));
      break;
  }
  return r;
}

GLINT_TEXEL_INLINE LinearIndex linearIndex(Wrap wrap, Float s, Int n, Float nf) {
  LinearIndex r;
  r.border0 = r.border1 = Mask::none();
  Float u;
  switch (wrap) {
    case Wrap::Repeat: {
      u = (s - floorSplit(s).value) * nf - 0.5f;
      Floor f = floorSplit(u);
      r.alpha = u - f.value;
      Int i0 = f.index;
      i0 = simd::select(simd::lessThan(i0, Int(0)), i0 + n, i0);
      i0 = simd::select(simd::greaterEqual(i0, n), i0 - n, i0);
      Int i1 = i0 + Int(1);
      r.i0 = i0;
      r.i1 = simd::select(simd::greaterEqual(i1, n), i1 - n, i1);
      return r;
    }
    case Wrap::MirroredRepeat: {
      u = (s - 2.0f * floorSplit(s * 0.5f).value) * nf - 0.5f;
      Floor f = floorSplit(u);
      r.alpha = u - f.value;
      r.i0 = mirrorIndex(f.index, n);
      r.i1 = mirrorIndex(f.index + Int(1), n);
      return r;
    }
    case Wrap::ClampToEdge: {
      u = simd::clamp(s * nf, Float(-1.0f), nf + 1.0f) - 0.5f;
      Floor f = floorSplit(u);
      r.alpha = u - f.value;
      r.i0 = clampInt(f.index, Int(0), n - Int(1));
      r.i1 = clampInt(f.index + Int(1), Int(0), n - Int(1));
      return r;
    }
    case Wrap::ClampToBorder:
      u = simd::clamp(s * nf, Float(-1.0f), nf + 1.0f) - 0.5f;
      break;
    case Wrap::Clamp:
      u = simd::clamp(s, Float(0.0f), Float(1.0f)) * nf - 0.5f;
      break;
  }
  // CLAMP_TO_BORDER and CLAMP: indices outside [0, n) read the border colour.
  Floor f = floorSplit(u);
  Int i0 = f.index;
  Int i1 = i0 + Int(1);
  r.alpha = u - f.value;
  r.border0 = simd::lessThan(i0, Int(0)) | simd::greaterEqual(i0, n);
  r.border1 = simd::lessThan(i1, Int(0)) | simd::greaterEqual(i1, n);
  r.i0 = clampInt(i0, Int(0), n - Int(1));
  r.i1 = clampInt(i1, Int(0), n - Int(1));
  return r;
}

GLINT_TEXEL_INLINE bool usesBorder(Wrap wrap, bool linear) {
  return wrap == Wrap::ClampToBorder || (linear && wrap == Wrap::Clamp);
}

}  // namespace glint::texel
