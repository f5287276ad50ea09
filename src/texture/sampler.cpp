// Texture sampling on 8-lane blocks (GL 1.5 sections 3.8.6-3.8.9, GL_ARB_shadow): cube face
// selection, level of detail from quad derivatives, the min/mag switch, mip level selection,
// wrap modes, NEAREST/LINEAR filtering of 1D/2D/3D levels, depth comparison, and the base-format
// rules for the colour a texel gives. Called from fragment shaders (GL fixed-function texturing,
// techniques) through the functions declared in include/glint/texture.h.
//
// Speed: everything that depends on the texture (format, dimensionality, filter, wrap, compare)
// is decided once per call for the whole block; the texel loop is a template per format, and a
// block whose lanes all read one level of one face takes the one-level path (for RGBA8 and RGB8
// with a single base pointer). Only the texel loads themselves are per lane. 2D RGBA8 textures
// whose wraps never read the border take the RGBA8 path (sampleRgba8Implicit): LOD, min/mag
// switch and levels once per quad in scalar code, then whole-texel gathers; it computes exactly
// what the general path computes (tests/unit/texture_rgba8_path_test.cpp checks bit equality).
#include <algorithm>
#include <bit>
#include <cstring>

#include "glint/texture.h"
#include "texture/sample_blocks.h"
#include "texture/texel_address.h"

namespace glint {

namespace {

using simd::Float;
using simd::Int;
using simd::Mask;
using texel::floorToInt;
constexpr int kLanes = simd::kLanes;

template <int N>
struct Texels {
  Float c[N];
};

// Stored channels per format; filtering works on these, the base-format rules expand them after.
template <Format F>
struct FormatInfo;
template <> struct FormatInfo<Format::RGBA8> { static constexpr int kChannels = 4, kBytes = 4; };
template <> struct FormatInfo<Format::RGB8> { static constexpr int kChannels = 3, kBytes = 3; };
template <> struct FormatInfo<Format::LA8> { static constexpr int kChannels = 2, kBytes = 2; };
template <> struct FormatInfo<Format::A8> { static constexpr int kChannels = 1, kBytes = 1; };
template <> struct FormatInfo<Format::L8> { static constexpr int kChannels = 1, kBytes = 1; };
template <> struct FormatInfo<Format::I8> { static constexpr int kChannels = 1, kBytes = 1; };
template <> struct FormatInfo<Format::RGBA32F> { static constexpr int kChannels = 4, kBytes = 16; };
template <> struct FormatInfo<Format::RGBA32I> { static constexpr int kChannels = 4, kBytes = 16; };
template <> struct FormatInfo<Format::Depth24> { static constexpr int kChannels = 1, kBytes = 4; };
template <> struct FormatInfo<Format::Depth32F> { static constexpr int kChannels = 1, kBytes = 4; };

constexpr bool isDepth(Format f) { return f == Format::Depth24 || f == Format::Depth32F; }
// Formats whose texels are 32-bit words copied as they are (RGBA32I's integers ride in the float
// lanes bit for bit: completeness keeps them NEAREST, so no arithmetic touches them).
constexpr bool isFloat(Format f) { return f == Format::RGBA32F || f == Format::Depth32F || f == Format::RGBA32I; }
constexpr bool isFourWords(Format f) { return f == Format::RGBA32F || f == Format::RGBA32I; }

bool isMipmapFilter(Filter f) { return f != Filter::Nearest && f != Filter::Linear; }

// The level each lane reads: its storage and size. Rows are tightly packed (image.h), so texel
// (i, j, k) sits at offset i + w * (j + h * k).
struct LaneLevels {
  const uint8_t* base[kLanes];
  Int w, h;
  Float wf, hf, df;
  Int d;
};

template <Format F>
Texels<FormatInfo<F>::kChannels> decodeUnorm(const int32_t* raw) {
  Int packed = Int::load(raw);
  Texels<FormatInfo<F>::kChannels> t;
  if constexpr (F == Format::Depth24) {
    t.c[0] = simd::toFloat(packed & Int(0xffffff)) * (1.0f / 16777215.0f);
  } else {
    for (int c = 0; c < FormatInfo<F>::kChannels; ++c)
      t.c[c] = simd::toFloat((packed >> (8 * c)) & Int(0xff)) * (1.0f / 255.0f);
  }
  return t;
}

template <Format F, bool Uniform>
Texels<FormatInfo<F>::kChannels> fetch(const LaneLevels& levels, Int offset) {
  constexpr int kBytes = FormatInfo<F>::kBytes;
  constexpr int kN = FormatInfo<F>::kChannels;
  alignas(32) int32_t off[kLanes];
  offset.store(off);
  if constexpr (isFloat(F)) {
    alignas(32) float v[kN][kLanes];
    for (int lane = 0; lane < kLanes; ++lane) {
      const uint8_t* p = (Uniform ? levels.base[0] : levels.base[lane]) + size_t(off[lane]) * kBytes;
      float texel[kN];
      std::memcpy(texel, p, sizeof texel);
      for (int c = 0; c < kN; ++c) v[c][lane] = texel[c];
    }
    Texels<kN> t;
    for (int c = 0; c < kN; ++c) t.c[c] = Float::load(v[c]);
    return t;
  } else {
    // Every unorm texel is read as one 32-bit word; image storage is padded past the last texel,
    // so the bytes beyond a 1-3 byte texel are always addressable (and masked off in decoding).
    alignas(32) int32_t raw[kLanes];
    for (int lane = 0; lane < kLanes; ++lane)
      std::memcpy(&raw[lane], (Uniform ? levels.base[0] : levels.base[lane]) + size_t(off[lane]) * kBytes, 4);
    return decodeUnorm<F>(raw);
  }
}

// The border colour in a format's stored channels (GL 1.5 section 3.8.5: it is converted like a
// texel of the internal format, so L and I take R and A takes A; unorm formats clamp it to [0,1]).
template <Format F>
Texels<FormatInfo<F>::kChannels> borderTexels(Vec4 color) {
  if constexpr (!isFloat(F)) color = clamp(color, 0.0f, 1.0f);
  Texels<FormatInfo<F>::kChannels> t;
  if constexpr (F == Format::RGBA8 || isFourWords(F)) {
    for (int c = 0; c < 4; ++c) t.c[c] = color[c];
  } else if constexpr (F == Format::RGB8) {
    for (int c = 0; c < 3; ++c) t.c[c] = color[c];
  } else if constexpr (F == Format::LA8) {
    t.c[0] = color.x;
    t.c[1] = color.w;
  } else if constexpr (F == Format::A8) {
    t.c[0] = color.w;
  } else {
    t.c[0] = color.x;
  }
  return t;
}

// GL 1.5 Table 3.23's colours per base format; depth textures (and compare results) per
// DEPTH_TEXTURE_MODE.
template <Format F>
Vec4v expand(const Texels<FormatInfo<F>::kChannels>& t, DepthTextureMode depthMode) {
  const Float zero(0.0f), one(1.0f);
  if constexpr (F == Format::RGBA8 || isFourWords(F)) return {t.c[0], t.c[1], t.c[2], t.c[3]};
  if constexpr (F == Format::RGB8) return {t.c[0], t.c[1], t.c[2], one};
  if constexpr (F == Format::LA8) return {t.c[0], t.c[0], t.c[0], t.c[1]};
  if constexpr (F == Format::A8) return {zero, zero, zero, t.c[0]};
  if constexpr (F == Format::L8) return {t.c[0], t.c[0], t.c[0], one};
  if constexpr (F == Format::I8) return Vec4v(t.c[0]);
  if constexpr (isDepth(F)) {
    switch (depthMode) {
      case DepthTextureMode::Luminance: return {t.c[0], t.c[0], t.c[0], one};
      case DepthTextureMode::Intensity: return Vec4v(t.c[0]);
      case DepthTextureMode::Alpha: return {zero, zero, zero, t.c[0]};
    }
  }
  return {zero, zero, zero, one};
}

// GL_ARB_shadow: 1 where "r OP D_t" holds, else 0.
Float compareDepth(CompareFunc func, Float r, Float d) {
  Mask m;
  switch (func) {
    case CompareFunc::Never: return Float(0.0f);
    case CompareFunc::Always: return Float(1.0f);
    case CompareFunc::Less: m = simd::lessThan(r, d); break;
    case CompareFunc::LessEqual: m = simd::lessEqual(r, d); break;
    case CompareFunc::Equal: m = simd::equal(r, d); break;
    case CompareFunc::NotEqual: m = simd::notEqual(r, d); break;
    case CompareFunc::Greater: m = simd::greaterThan(r, d); break;
    case CompareFunc::GreaterEqual: m = simd::greaterEqual(r, d); break;
    default: return Float(0.0f);
  }
  return simd::select(m, Float(1.0f), Float(0.0f));
}

// Where a filter's taps come from: texel loads, border substitution and, for shadow lookups, the
// per-texel comparison (so LINEAR averages the four compared results, as Mesa does).
template <Format F, bool Uniform, bool Compare>
struct TexelSource {
  static constexpr int kN = FormatInfo<F>::kChannels;
  const LaneLevels* levels;
  Texels<kN> border;
  Float reference;
  CompareFunc func;

  void finish(Texels<kN>& t, Mask borderMask, bool anyBorder) const {
    if (anyBorder)
      for (int c = 0; c < kN; ++c) t.c[c] = simd::select(borderMask, border.c[c], t.c[c]);
    if constexpr (Compare) t.c[0] = compareDepth(func, reference, t.c[0]);
  }
  Texels<kN> tap(Int offset, Mask borderMask, bool anyBorder) const {
    Texels<kN> t = fetch<F, Uniform>(*levels, offset);
    finish(t, borderMask, anyBorder);
    return t;
  }
};

template <int N>
Texels<N> lerp(const Texels<N>& a, const Texels<N>& b, Float t) {
  Texels<N> r;
  for (int c = 0; c < N; ++c) r.c[c] = a.c[c] + (b.c[c] - a.c[c]) * t;
  return r;
}

struct Wraps {
  Wrap s, t, r;
};

// NEAREST (section 3.8.8, eq. 3.21-3.23): the one texel containing (u, v, w).
template <class Source, int Dims>
Texels<Source::kN> filterNearest(const Source& src, const Wraps& wraps, Float s, Float t, Float r) {
  const LaneLevels& L = *src.levels;
  texel::NearestIndex i = texel::nearestIndex(wraps.s, s, L.w, L.wf);
  Int offset = i.i;
  Mask border = i.border;
  bool anyBorder = texel::usesBorder(wraps.s, false);
  if constexpr (Dims >= 2) {
    texel::NearestIndex j = texel::nearestIndex(wraps.t, t, L.h, L.hf);
    Int row = j.i;
    if constexpr (Dims >= 3) {
      texel::NearestIndex k = texel::nearestIndex(wraps.r, r, L.d, L.df);
      row = row + k.i * L.h;
      border |= k.border;
      anyBorder |= texel::usesBorder(wraps.r, false);
    }
    offset = offset + row * L.w;
    border |= j.border;
    anyBorder |= texel::usesBorder(wraps.t, false);
  }
  return src.tap(offset, border, anyBorder);
}

// LINEAR (section 3.8.8, eq. 3.24-3.26): the 2, 4 or 8 texels around (u - 1/2, v - 1/2, w - 1/2)
// weighted by the fractions alpha, beta, gamma.
template <class Source, int Dims>
Texels<Source::kN> filterLinear(const Source& src, const Wraps& wraps, Float s, Float t, Float r) {
  const LaneLevels& L = *src.levels;
  texel::LinearIndex i = texel::linearIndex(wraps.s, s, L.w, L.wf);
  const bool borderS = texel::usesBorder(wraps.s, true);
  if constexpr (Dims == 1) {
    return lerp(src.tap(i.i0, i.border0, borderS), src.tap(i.i1, i.border1, borderS), i.alpha);
  } else {
    texel::LinearIndex j = texel::linearIndex(wraps.t, t, L.h, L.hf);
    const bool borderST = borderS || texel::usesBorder(wraps.t, true);
    auto plane = [&](Int sliceRow, Mask sliceBorder, bool anyBorder) {
      Int row0 = (sliceRow + j.i0) * L.w, row1 = (sliceRow + j.i1) * L.w;
      Mask b0 = sliceBorder | j.border0, b1 = sliceBorder | j.border1;
      Texels<Source::kN> t00 = src.tap(row0 + i.i0, b0 | i.border0, anyBorder);
      Texels<Source::kN> t10 = src.tap(row0 + i.i1, b0 | i.border1, anyBorder);
      Texels<Source::kN> t01 = src.tap(row1 + i.i0, b1 | i.border0, anyBorder);
      Texels<Source::kN> t11 = src.tap(row1 + i.i1, b1 | i.border1, anyBorder);
      return lerp(lerp(t00, t10, i.alpha), lerp(t01, t11, i.alpha), j.alpha);
    };
    if constexpr (Dims == 2) {
      return plane(Int(0), Mask::none(), borderST);
    } else {
      texel::LinearIndex k = texel::linearIndex(wraps.r, r, L.d, L.df);
      const bool any = borderST || texel::usesBorder(wraps.r, true);
      return lerp(plane(k.i0 * L.h, k.border0, any), plane(k.i1 * L.h, k.border1, any), k.alpha);
    }
  }
}

// One sampling request, resolved from the texture and sampler once per call.
struct Request {
  const Texture* texture;
  const SamplerState* sampler;
  Wraps wraps;
  int dims;  // 1, 2 or 3 (cube faces are 2D)
  Float s, t, r;  // face-local (s, t) for cube maps
  Int face;
  int singleFace;  // the face every lane reads, or -1 when they differ
  bool compare;
  bool rgba8;  // a 2D (or cube face) RGBA8 texture without depth comparison: see sampleRgba8
  Float reference;
  // Array textures: the layer each lane reads, as a byte offset into the level (layerTexels
  // texels per layer times the layer).
  bool arrayed;
  Int layer;
};

// Array textures (GL 3.3 section 3.8.10): each lane reads layer clamp(floor(r + 1/2), 0, d - 1)
// of the level, whose texels start at layer * (texels per layer); the lane pointers step there.
void addLayerOffsets(const Request& q, const Image& level, LaneLevels& L) {
  const bool slices = q.texture->type() == TextureType::k2DArray;
  const size_t perLayer =
      size_t(level.width()) * (slices ? size_t(level.height()) : 1u) * size_t(bytesPerTexel(level.format()));
  // The level's own layer count (every level of a complete array texture has the same).
  const int layers = slices ? level.depth() : level.height();
  const Int layer = texel::clampInt(q.layer, Int(0), Int(std::max(layers - 1, 0)));
  for (int lane = 0; lane < kLanes; ++lane) L.base[lane] += size_t(layer[lane]) * perLayer;
}

template <Format F, bool Uniform, bool Compare>
Vec4v filterAs(const Request& q, const LaneLevels& levels, bool linear) {
  TexelSource<F, Uniform, Compare> src{&levels, borderTexels<F>(q.sampler->borderColor), q.reference,
                                       q.sampler->compareFunc};
  if constexpr (Compare) {
    // The border "depth" is compared like any texel.
    src.border.c[0] = simd::clamp(src.border.c[0], Float(0.0f), Float(1.0f));
  }
  Texels<FormatInfo<F>::kChannels> t;
  switch (q.dims * 2 + (linear ? 1 : 0)) {
    case 2: t = filterNearest<decltype(src), 1>(src, q.wraps, q.s, q.t, q.r); break;
    case 3: t = filterLinear<decltype(src), 1>(src, q.wraps, q.s, q.t, q.r); break;
    case 4: t = filterNearest<decltype(src), 2>(src, q.wraps, q.s, q.t, q.r); break;
    case 5: t = filterLinear<decltype(src), 2>(src, q.wraps, q.s, q.t, q.r); break;
    case 6: t = filterNearest<decltype(src), 3>(src, q.wraps, q.s, q.t, q.r); break;
    default: t = filterLinear<decltype(src), 3>(src, q.wraps, q.s, q.t, q.r); break;
  }
  return expand<F>(t, q.sampler->depthMode);
}

template <Format F>
Vec4v filterFormat(const Request& q, const LaneLevels& levels, bool uniform, bool linear) {
  // The single-base-pointer loop is instantiated for the formats fill rates hinge on; the rest
  // read the per-lane pointers (filled in here), which halves the code this file generates.
  if constexpr (F == Format::RGBA8 || F == Format::RGB8) {
    if (uniform) return filterAs<F, true, false>(q, levels, linear);
    return filterAs<F, false, false>(q, levels, linear);
  } else {
    LaneLevels perLane;
    const LaneLevels* L = &levels;
    if (uniform) {
      perLane = levels;
      for (int lane = 1; lane < kLanes; ++lane) perLane.base[lane] = levels.base[0];
      L = &perLane;
    }
    if constexpr (isDepth(F)) {
      if (q.compare) return filterAs<F, false, true>(q, *L, linear);
    }
    return filterAs<F, false, false>(q, *L, linear);
  }
}

Vec4v filterLevels(const Request& q, const LaneLevels& L, bool uniform, bool linear) {
  switch (q.texture->format()) {
    case Format::RGBA8: return filterFormat<Format::RGBA8>(q, L, uniform, linear);
    case Format::RGB8: return filterFormat<Format::RGB8>(q, L, uniform, linear);
    case Format::LA8: return filterFormat<Format::LA8>(q, L, uniform, linear);
    case Format::A8: return filterFormat<Format::A8>(q, L, uniform, linear);
    case Format::L8: return filterFormat<Format::L8>(q, L, uniform, linear);
    case Format::I8: return filterFormat<Format::I8>(q, L, uniform, linear);
    case Format::RGBA32F: return filterFormat<Format::RGBA32F>(q, L, uniform, linear);
    case Format::RGBA32I: return filterFormat<Format::RGBA32I>(q, L, uniform, linear);
    case Format::Depth24: return filterFormat<Format::Depth24>(q, L, uniform, linear);
    case Format::Depth32F: return filterFormat<Format::Depth32F>(q, L, uniform, linear);
    case Format::Stencil8: break;
  }
  return {Float(0.0f), Float(0.0f), Float(0.0f), Float(1.0f)};
}

// ---- The RGBA8 2D path ----
// Most texturing reads 2D RGBA8 levels without border texels (REPEAT, MIRRORED_REPEAT,
// CLAMP_TO_EDGE, and GL_CLAMP under NEAREST). That path gathers whole 32-bit texels, one lane per
// pixel, and filters the four channels with weights shared across them; its arithmetic is the
// general path's operation for operation (decode to [0, 1], then the same lerps), so both give
// bit-identical colours. Each quad of the block may read its own level (the LOD is per quad).
struct Rgba8Level {
  const int32_t* base[2];  // quad 0 (lanes 0-3), quad 1 (lanes 4-7)
  Int w, h;
  Float wf, hf;
  bool pow2W, pow2H;  // both quads' widths (heights) are powers of two
};

// texel::linearIndex, with REPEAT over a power-of-two size wrapping i0 and i1 by an AND with
// n - 1 (the same indices as its compare-and-select wrap, which holds for any size).
GLINT_TEXEL_INLINE texel::LinearIndex rgba8LinearIndex(Wrap wrap, bool pow2, Float s, Int n, Float nf) {
  if (wrap != Wrap::Repeat || !pow2) return texel::linearIndex(wrap, s, n, nf);
  texel::LinearIndex r;
  const Float u = (s - texel::floorSplit(s).value) * nf - 0.5f;
  const texel::Floor f = texel::floorSplit(u);
  const Int mask = n - Int(1);
  r.alpha = u - f.value;
  r.i0 = f.index & mask;
  r.i1 = (f.index + Int(1)) & mask;
  r.border0 = r.border1 = Mask::none();
  return r;
}

struct Rgba8Texels {
  Float c[4];
};

GLINT_TEXEL_INLINE Rgba8Texels decodeRgba8(Int packed) {
  Rgba8Texels t;
  for (int c = 0; c < 4; ++c) t.c[c] = simd::toFloat((packed >> (8 * c)) & Int(0xff)) * (1.0f / 255.0f);
  return t;
}

GLINT_TEXEL_INLINE Rgba8Texels fetchRgba8(const Rgba8Level& L, Int offset) {
  return decodeRgba8(simd::gather(L.base[0], L.base[1], offset));
}

GLINT_TEXEL_INLINE Vec4v rgba8Nearest(const Rgba8Level& L, const Wraps& wraps, Float s, Float t) {
  const texel::NearestIndex i = texel::nearestIndex(wraps.s, s, L.w, L.wf);
  const texel::NearestIndex j = texel::nearestIndex(wraps.t, t, L.h, L.hf);
  const Rgba8Texels c = fetchRgba8(L, i.i + j.i * L.w);
  return {c.c[0], c.c[1], c.c[2], c.c[3]};
}

GLINT_TEXEL_INLINE Vec4v rgba8Linear(const Rgba8Level& L, const Wraps& wraps, Float s, Float t) {
  const texel::LinearIndex i = rgba8LinearIndex(wraps.s, L.pow2W, s, L.w, L.wf);
  const texel::LinearIndex j = rgba8LinearIndex(wraps.t, L.pow2H, t, L.h, L.hf);
  const Int row0 = j.i0 * L.w, row1 = j.i1 * L.w;
  const Int p00 = simd::gather(L.base[0], L.base[1], row0 + i.i0);
  const Int p10 = simd::gather(L.base[0], L.base[1], row0 + i.i1);
  const Int p01 = simd::gather(L.base[0], L.base[1], row1 + i.i0);
  const Int p11 = simd::gather(L.base[0], L.base[1], row1 + i.i1);
  Float out[4];
  for (int c = 0; c < 4; ++c) {
    auto channel = [c](Int p) { return simd::toFloat((p >> (8 * c)) & Int(0xff)) * (1.0f / 255.0f); };
    const Float t00 = channel(p00), t10 = channel(p10), t01 = channel(p01), t11 = channel(p11);
    const Float a = t00 + (t10 - t00) * i.alpha;
    const Float b = t01 + (t11 - t01) * i.alpha;
    out[c] = a + (b - a) * j.alpha;
  }
  return {out[0], out[1], out[2], out[3]};
}

// rgba8Linear at llvmpipe's precision, for sampleBlocks' SamplePrecision::Unorm8Weights: the
// same texel indices, weights rounded to 7 bits (0..128) and the lerps done on the bytes in
// integer arithmetic, red/blue and green/alpha two to a 32-bit lane (each 16-bit field holds at
// most 255 * 128 + 64, so nothing carries between fields or reaches the sign bit), each lerp
// rounded to 8 bits. Each channel is within 3/255 of rgba8Linear's (weight rounding at most
// 1/256 of a texel difference per direction, plus the two roundings), under 1/255 on average.
GLINT_TEXEL_INLINE Vec4v rgba8LinearUnorm8(const Rgba8Level& L, const Wraps& wraps, Float s, Float t) {
  const texel::LinearIndex i = rgba8LinearIndex(wraps.s, L.pow2W, s, L.w, L.wf);
  const texel::LinearIndex j = rgba8LinearIndex(wraps.t, L.pow2H, t, L.h, L.hf);
  const Int row0 = j.i0 * L.w, row1 = j.i1 * L.w;
  const Int p00 = simd::gather(L.base[0], L.base[1], row0 + i.i0);
  const Int p10 = simd::gather(L.base[0], L.base[1], row0 + i.i1);
  const Int p01 = simd::gather(L.base[0], L.base[1], row1 + i.i0);
  const Int p11 = simd::gather(L.base[0], L.base[1], row1 + i.i1);
  const Int wx1 = simd::toIntInRange(i.alpha * 128.0f + 0.5f), wx0 = Int(128) - wx1;
  const Int wy1 = simd::toIntInRange(j.alpha * 128.0f + 0.5f), wy0 = Int(128) - wy1;
  const Int fields(0x00ff00ff), half(0x00400040);
  auto lerp = [&](Int a, Int b, Int w0, Int w1) { return ((a * w0 + b * w1 + half) >> 7) & fields; };
  const Int rb = lerp(lerp(p00 & fields, p10 & fields, wx0, wx1), lerp(p01 & fields, p11 & fields, wx0, wx1), wy0, wy1);
  const Int ga = lerp(lerp((p00 >> 8) & fields, (p10 >> 8) & fields, wx0, wx1),
                      lerp((p01 >> 8) & fields, (p11 >> 8) & fields, wx0, wx1), wy0, wy1);
  const float k = 1.0f / 255.0f;
  return {simd::toFloat(rb & Int(0xff)) * k, simd::toFloat(ga & Int(0xff)) * k, simd::toFloat(rb >> 16) * k,
          simd::toFloat(ga >> 16) * k};
}

// Whether a request may take the RGBA8 2D path with this filter.
bool takesRgba8Path(const Request& q, bool linear) {
  return q.rgba8 && !texel::usesBorder(q.wraps.s, linear) && !texel::usesBorder(q.wraps.t, linear);
}

// The RGBA8 path for levels l0 (quad 0) and l1 (quad 1) of one face, at sanitized (s, t).
template <bool kUnorm8 = false>
Vec4v sampleRgba8(const Texture& tex, const Wraps& wraps, Float s, Float t, int face, int l0, int l1, bool linear) {
  const Image& a = tex.level(l0, face);
  const Image& b = tex.level(l1, face);
  Rgba8Level L;
  L.base[0] = reinterpret_cast<const int32_t*>(a.data());
  L.base[1] = reinterpret_cast<const int32_t*>(b.data());
  if (l0 == l1) {
    L.w = a.width();
    L.h = a.height();
  } else {
    const Mask firstQuad = Mask::firstLanes(kLanes / 2);
    L.w = simd::select(firstQuad, Int(a.width()), Int(b.width()));
    L.h = simd::select(firstQuad, Int(a.height()), Int(b.height()));
  }
  L.wf = simd::toFloat(L.w);
  L.hf = simd::toFloat(L.h);
  L.pow2W = std::has_single_bit(unsigned(a.width())) && std::has_single_bit(unsigned(b.width()));
  L.pow2H = std::has_single_bit(unsigned(a.height())) && std::has_single_bit(unsigned(b.height()));
  if (!linear) return rgba8Nearest(L, wraps, s, t);
  if constexpr (kUnorm8) return rgba8LinearUnorm8(L, wraps, s, t);
  return rgba8Linear(L, wraps, s, t);
}
Vec4v sampleRgba8(const Request& q, int face, int l0, int l1, bool linear) {
  return sampleRgba8(*q.texture, q.wraps, q.s, q.t, face, l0, l1, linear);
}

void setSizes(LaneLevels& L) {
  L.wf = simd::toFloat(L.w);
  L.hf = simd::toFloat(L.h);
  L.df = simd::toFloat(L.d);
}

// Samples one level for the whole block with NEAREST or LINEAR (faces per lane for cube maps).
Vec4v sampleLevel(const Request& q, int level, bool linear) {
  if (q.singleFace >= 0 && takesRgba8Path(q, linear)) return sampleRgba8(q, q.singleFace, level, level, linear);
  const Texture& tex = *q.texture;
  LaneLevels L;
  const Image& first = tex.level(level, q.singleFace >= 0 ? q.singleFace : 0);
  L.w = first.width();
  L.h = first.height();
  L.d = first.depth();
  setSizes(L);
  if (q.arrayed) {
    for (int lane = 0; lane < kLanes; ++lane) L.base[lane] = first.data();
    addLayerOffsets(q, first, L);
    return filterLevels(q, L, false, linear);
  }
  if (q.singleFace >= 0) {
    L.base[0] = first.data();
    return filterLevels(q, L, true, linear);
  }
  // Cube faces of one level all have the same size (cube completeness).
  for (int lane = 0; lane < kLanes; ++lane) L.base[lane] = tex.level(level, q.face[lane]).data();
  return filterLevels(q, L, false, linear);
}

// Samples level `level` (per lane) with NEAREST or LINEAR.
Vec4v sampleLevels(const Request& q, Int level, bool linear) {
  alignas(32) int32_t lv[kLanes];
  level.store(lv);
  bool same = true;
  for (int lane = 1; lane < kLanes; ++lane) same &= lv[lane] == lv[0];
  if (same) return sampleLevel(q, lv[0], linear);
  if (q.singleFace >= 0 && takesRgba8Path(q, linear) && lv[1] == lv[0] && lv[2] == lv[0] && lv[3] == lv[0] &&
      lv[5] == lv[4] && lv[6] == lv[4] && lv[7] == lv[4])
    return sampleRgba8(q, q.singleFace, lv[0], lv[4], linear);
  const Texture& tex = *q.texture;
  LaneLevels L;
  for (int lane = 0; lane < kLanes; ++lane) {
    const Image& img = tex.level(lv[lane], q.singleFace >= 0 ? q.singleFace : q.face[lane]);
    L.base[lane] = img.data();
    L.w.set(lane, img.width());
    L.h.set(lane, img.height());
    L.d.set(lane, img.depth());
    if (q.arrayed) {
      // One lane's layer offset in its own level.
      LaneLevels one;
      for (int k = 0; k < kLanes; ++k) one.base[k] = img.data();
      addLayerOffsets(q, img, one);
      L.base[lane] = one.base[lane];
    }
  }
  setSizes(L);
  return filterLevels(q, L, false, linear);
}

Vec4v select(Mask m, const Vec4v& a, const Vec4v& b) {
  return {simd::select(m, a.x, b.x), simd::select(m, a.y, b.y), simd::select(m, a.z, b.z), simd::select(m, a.w, b.w)};
}

// Lanes outside `active` take the level of the first active lane, so a block whose active lanes
// agree stays on the uniform path.
Int unifyInactive(Int level, Mask active) {
  uint32_t bits = simd::laneBits(active);
  if (bits == 0) return level;
  return simd::select(active, level, Int(level[std::countr_zero(bits)]));
}

// Minification (section 3.8.8, "Mipmapping"): lambda > c in the `active` lanes.
Vec4v sampleMinified(const Request& q, Float lambda, Mask active) {
  const SamplerState& S = *q.sampler;
  const int base = S.baseLevel;
  const int top = q.texture->topLevel(S);
  // lambda beyond the chain's length selects q anyway; bounding it (NaN included) keeps the
  // integer math safe.
  Float lam = simd::select(simd::greaterThan(lambda, Float(0.0f)), simd::min(lambda, Float(64.0f)), Float(0.0f));
  switch (S.minFilter) {
    case Filter::Nearest:
    case Filter::Linear: return sampleLevel(q, base, S.minFilter == Filter::Linear);
    case Filter::NearestMipmapNearest:
    case Filter::LinearMipmapNearest: {
      // d = level_base for lambda <= 1/2, else ceil(level_base + lambda + 1/2) - 1, at most q.
      Int k = simd::max(Int(0) - floorToInt(-(lam + 0.5f)) - Int(1), Int(0));
      Int d = unifyInactive(simd::min(Int(base) + k, Int(top)), active);
      return sampleLevels(q, d, S.minFilter == Filter::LinearMipmapNearest);
    }
    case Filter::NearestMipmapLinear:
    case Filter::LinearMipmapLinear: {
      // d1 = q when level_base + lambda >= q, else level_base + floor(lambda); d2 = d1 + 1 capped
      // at q; the result blends the two by frac(lambda).
      const bool linear = S.minFilter == Filter::LinearMipmapLinear;
      Int floorLam = floorToInt(lam);
      Int d1 = Int(base) + floorLam;
      Mask atTop = simd::greaterEqual(d1, Int(top));
      Float f = simd::select(atTop, Float(0.0f), lam - simd::toFloat(floorLam));
      d1 = unifyInactive(simd::min(d1, Int(top)), active);
      Int d2 = simd::min(d1 + Int(1), Int(top));
      Vec4v a = sampleLevels(q, d1, linear);
      if (simd::none(simd::greaterThan(f, Float(0.0f)) & active)) return a;
      Vec4v b = sampleLevels(q, d2, linear);
      return a + (b - a) * f;
    }
  }
  return sampleLevel(q, base, false);
}

// Whether lambda matters at all: without mipmapping and with one filter for both cases it does not.
bool needsLambda(const SamplerState& S) { return isMipmapFilter(S.minFilter) || S.minFilter != S.magFilter; }

Vec4v sampleWithLambda(const Request& q, Float lambda) {
  const SamplerState& S = *q.sampler;
  if (!needsLambda(S)) return sampleLevel(q, S.baseLevel, S.magFilter == Filter::Linear);
  // Section 3.8.9: c = 0.5 when magnifying with LINEAR and minifying with NEAREST_MIPMAP_NEAREST
  // or NEAREST_MIPMAP_LINEAR (so a minified texture never looks sharper than a magnified one).
  const float c = S.magFilter == Filter::Linear &&
                          (S.minFilter == Filter::NearestMipmapNearest || S.minFilter == Filter::NearestMipmapLinear)
                      ? 0.5f
                      : 0.0f;
  const Mask mag = simd::lessEqual(lambda, Float(c));
  const uint32_t magBits = simd::laneBits(mag);
  Vec4v magnified;
  if (magBits != 0) {
    magnified = sampleLevel(q, S.baseLevel, S.magFilter == Filter::Linear);
    if (magBits == (1u << kLanes) - 1) return magnified;
  }
  Vec4v minified = sampleMinified(q, lambda, ~mag);
  return magBits == 0 ? minified : select(mag, magnified, minified);
}

Vec4v incompleteColor() { return {Float(0.0f), Float(0.0f), Float(0.0f), Float(1.0f)}; }

// Face-local coordinates of direction (or direction derivative) v on `face` per lane, as Table 3.19
// gives them: sc, tc and the major-axis component, sign-corrected so it is |ma| on the lane's own
// face. Linear in v, so it maps derivatives too.
struct FaceProjection {
  Float sc, tc, ma;
};
FaceProjection projectOntoFace(Int face, const Vec3v& v) {
  const Mask isX = simd::lessThan(face, Int(2));
  const Mask isY = simd::equal(face, Int(2)) | simd::equal(face, Int(3));
  const Float sign = simd::select(simd::equal(face & Int(1), Int(1)), Float(-1.0f), Float(1.0f));
  FaceProjection p;
  // +-X: sc = -+rz, tc = -ry;  +-Y: sc = rx, tc = +-rz;  +-Z: sc = +-rx, tc = -ry.
  p.sc = simd::select(isX, -sign * v.z, simd::select(isY, v.x, sign * v.x));
  p.tc = simd::select(isY, sign * v.z, -v.y);
  p.ma = sign * simd::select(isX, v.x, simd::select(isY, v.y, v.z));
  return p;
}

Int majorAxisFace(const Vec3v& d) {
  const Float ax = simd::abs(d.x), ay = simd::abs(d.y), az = simd::abs(d.z);
  // Ties go to x over y over z, with rx >= 0, ry >= 0 and rz > 0 choosing the positive face (Mesa).
  const Mask xMajor = simd::greaterEqual(ax, ay) & simd::greaterEqual(ax, az);
  const Mask yMajor = ~xMajor & simd::greaterEqual(ay, az);
  const Int xFace = simd::select(simd::greaterEqual(d.x, Float(0.0f)), Int(0), Int(1));
  const Int yFace = simd::select(simd::greaterEqual(d.y, Float(0.0f)), Int(2), Int(3));
  const Int zFace = simd::select(simd::greaterThan(d.z, Float(0.0f)), Int(4), Int(5));
  return simd::select(xMajor, xFace, simd::select(yMajor, yFace, zFace));
}

// s = (sc / |ma| + 1) / 2; the zero vector (no major axis) maps to the face centre.
Float faceCoordinate(Float c, Float ma) {
  const Mask ok = simd::greaterThan(ma, Float(0.0f));
  return simd::select(ok, (c / simd::select(ok, ma, Float(1.0f)) + 1.0f) * 0.5f, Float(0.5f));
}

int dimensionsOf(TextureType type) {
  switch (type) {
    case TextureType::k1D:
    case TextureType::k1DArray:
    case TextureType::kBuffer: return 1;
    case TextureType::k3D: return 3;
    default: return 2;
  }
}

// Forced inline: sampleBlocks builds one per block, and a call there costs about as much as the
// request itself.
GLINT_TEXEL_INLINE Request makeRequest(const Texture& tex, const SamplerState& S, const Vec3v& coords) {
  Request q;
  q.texture = &tex;
  q.sampler = &S;
  q.dims = dimensionsOf(tex.type());
  q.face = Int(0);
  q.singleFace = 0;
  q.compare = false;
  q.reference = Float(0.0f);
  q.arrayed = false;
  q.layer = Int(0);
  if (tex.type() == TextureType::kCube) {
    CubeFaceCoords fc = selectCubeFace(coords);
    q.s = texel::sanitize(fc.s);
    q.t = texel::sanitize(fc.t);
    q.r = Float(0.0f);
    q.face = fc.face;
    alignas(32) int32_t faces[kLanes];
    fc.face.store(faces);
    for (int lane = 1; lane < kLanes; ++lane)
      if (faces[lane] != faces[0]) q.singleFace = -1;
    if (q.singleFace >= 0) q.singleFace = faces[0];
    // Within a face, cube maps clamp to the edge (there is no neighbouring face to filter across).
    q.wraps = {Wrap::ClampToEdge, Wrap::ClampToEdge, Wrap::ClampToEdge};
  } else {
    q.s = texel::sanitize(coords.x);
    q.t = texel::sanitize(coords.y);
    q.r = texel::sanitize(coords.z);
    q.wraps = {S.wrapS, S.wrapT, S.wrapR};
  }
  if (isArrayTexture(tex.type())) {
    // The layer coordinate (t of 1D arrays, r of 2D arrays) is not filtered: it picks one layer.
    Float& layer = tex.type() == TextureType::k1DArray ? q.t : q.r;
    q.arrayed = true;
    q.layer = texel::floorToInt(layer + 0.5f);
    layer = Float(0.0f);
  } else if (tex.type() == TextureType::kRect) {
    // Rectangle textures take texel coordinates (ARB_texture_rectangle); in normalized terms the
    // wraps and filters of the 2D path then apply unchanged (CLAMP clamps to [0, w] and so on).
    const Image& level = tex.level(0);
    q.s = q.s * (1.0f / float(level.width()));
    q.t = q.t * (1.0f / float(level.height()));
  }
  q.rgba8 = tex.format() == Format::RGBA8 && q.dims == 2 && !q.arrayed;
  if (S.compareEnabled && isDepthFormat(tex.format()) && q.dims <= 2 && tex.type() != TextureType::kCube &&
      !q.arrayed) {
    q.compare = true;
    // Fixed-function shadow lookups compare the r coordinate, clamped to [0, 1] like the depth.
    q.reference = simd::clamp(coords.z, Float(0.0f), Float(1.0f));
  }
  return q;
}

// rho^2 of section 3.8.8 (eq. 3.17-3.20) from the derivatives of the (face-local) coordinates,
// scaled to texels of level_base.
Float rhoSquared(const Texture& tex, const SamplerState& S, int dims, const Vec3v& ddx, const Vec3v& ddy) {
  const Image& base = tex.level(S.baseLevel, 0);
  const float w = float(base.width()), h = float(base.height()), d = float(base.depth());
  Float x = ddx.x * w, y = ddy.x * w;
  Float rx = x * x, ry = y * y;
  if (dims >= 2) {
    Float tx = ddx.y * h, ty = ddy.y * h;
    rx += tx * tx;
    ry += ty * ty;
  }
  if (dims >= 3) {
    Float zx = ddx.z * d, zy = ddy.z * d;
    rx += zx * zx;
    ry += zy * zy;
  }
  return simd::max(rx, ry);
}

// lambda = clamp(lambda_base + bias, TEXTURE_MIN_LOD, TEXTURE_MAX_LOD).
Float finishLambda(const SamplerState& S, Float lambdaBase, Float bias) {
  return simd::clamp(lambdaBase + S.lodBias + bias, Float(S.minLod), Float(S.maxLod));
}

// log2(rho) = log2(rho^2) / 2, once per quad (the quad shares its derivatives).
Float quadLambdaBase(Float rho2) {
  Float r;
  for (int quad = 0; quad < kLanes; quad += 4) {
    const float l = 0.5f * std::log2(rho2[quad]);
    for (int i = 0; i < 4; ++i) r.set(quad + i, l);
  }
  return r;
}

// The implicit derivatives of a cube-map block in face-local (s, t).
void cubeDerivatives(const Vec3v& coords, Vec3v* ddx, Vec3v* ddy) {
  // Each quad's derivatives are taken on one face, chosen by the quad's mean direction, so that a
  // quad straddling an edge still sees continuous coordinates.
  Vec3v mean;
  for (int axis = 0; axis < 3; ++axis)
    for (int quad = 0; quad < kLanes; quad += 4) {
      float m = 0.25f * (coords[axis][quad] + coords[axis][quad + 1] + coords[axis][quad + 2] + coords[axis][quad + 3]);
      for (int i = 0; i < 4; ++i) mean[axis].set(quad + i, m);
    }
  FaceProjection p = projectOntoFace(majorAxisFace(mean), coords);
  Float s = faceCoordinate(p.sc, p.ma), t = faceCoordinate(p.tc, p.ma);
  *ddx = {simd::dFdx(s), simd::dFdx(t), Float(0.0f)};
  *ddy = {simd::dFdy(s), simd::dFdy(t), Float(0.0f)};
}

// lambda_base of the common non-cube case straight from the lanes: coarse derivatives of each
// quad (top row for x, left column for y, as simd::dFdx/dFdy take them), scaled to level_base's
// texels, one log2 per quad.
Float quadLambdaBaseDirect(const Texture& tex, const SamplerState& S, int dims, const Request& q) {
  const Image& base = tex.level(S.baseLevel, 0);
  const float scale[3] = {float(base.width()), float(base.height()), float(base.depth())};
  const Float* coord[3] = {&q.s, &q.t, &q.r};
  Float r;
  for (int quad = 0; quad < kLanes; quad += 4) {
    float rx = 0.0f, ry = 0.0f;
    for (int axis = 0; axis < dims; ++axis) {
      const Float& c = *coord[axis];
      const float dx = (c[quad + 1] - c[quad]) * scale[axis], dy = (c[quad + 2] - c[quad]) * scale[axis];
      rx += dx * dx;
      ry += dy * dy;
    }
    const float l = 0.5f * std::log2(std::max(rx, ry));
    for (int i = 0; i < 4; ++i) r.set(quad + i, l);
  }
  return r;
}

Vec4v sampleImplicit(const Texture& tex, const Request& q, const Vec3v& coords, Float bias) {
  const SamplerState& S = *q.sampler;
  Float lambda(0.0f);
  if (needsLambda(S)) {
    Float lambdaBase;
    if (tex.type() == TextureType::kCube) {
      Vec3v ddx, ddy;
      cubeDerivatives(coords, &ddx, &ddy);
      lambdaBase = quadLambdaBase(rhoSquared(tex, S, q.dims, ddx, ddy));
    } else {
      lambdaBase = quadLambdaBaseDirect(tex, S, q.dims, q);
    }
    lambda = finishLambda(S, lambdaBase, bias);
  }
  return sampleWithLambda(q, lambda);
}

// ---- Implicit LOD for RGBA8 2D textures, one quad at a time ----
// The general path computes lambda, the min/mag switch and the levels per lane although they are
// constant over each quad (the LOD is per quad). For 2D RGBA8 textures whose wraps never read the
// border, and a bias constant over each quad, this path makes those choices once per quad in
// scalar code, with the same operations in the same order as the per-lane code (so the colours
// are bit-identical), and samples through sampleRgba8.
bool rgba8Wrap(Wrap w) { return w == Wrap::Repeat || w == Wrap::MirroredRepeat || w == Wrap::ClampToEdge; }

bool takesRgba8Implicit(const Texture& tex, const SamplerState& S, Float bias) {
  if (tex.format() != Format::RGBA8 || tex.type() != TextureType::k2D || !rgba8Wrap(S.wrapS) || !rgba8Wrap(S.wrapT))
    return false;
  return simd::all(simd::equal(bias, simd::select(Mask::firstLanes(kLanes / 2), Float(bias[0]), Float(bias[4]))));
}

// What one quad reads: levels level0 and level1 blended by frac (0: level0 only), with LINEAR or
// NEAREST. Mirrors sampleWithLambda and sampleMinified for one lambda.
struct QuadLevels {
  int level0, level1;
  float frac;
  bool linear;
};

GLINT_TEXEL_INLINE QuadLevels chooseQuadLevels(const SamplerState& S, int top, float lambda) {
  const int base = S.baseLevel;
  const QuadLevels magnified{base, base, 0.0f, S.magFilter == Filter::Linear};
  if (!needsLambda(S)) return magnified;
  const float c = S.magFilter == Filter::Linear &&
                          (S.minFilter == Filter::NearestMipmapNearest || S.minFilter == Filter::NearestMipmapLinear)
                      ? 0.5f
                      : 0.0f;
  if (lambda <= c) return magnified;
  const float lam = lambda > 0.0f ? (64.0f < lambda ? 64.0f : lambda) : 0.0f;
  switch (S.minFilter) {
    case Filter::Nearest:
    case Filter::Linear: return {base, base, 0.0f, S.minFilter == Filter::Linear};
    case Filter::NearestMipmapNearest:
    case Filter::LinearMipmapNearest: {
      const int k = std::max(-int(std::floor(-(lam + 0.5f))) - 1, 0);
      const int d = std::min(base + k, top);
      return {d, d, 0.0f, S.minFilter == Filter::LinearMipmapNearest};
    }
    case Filter::NearestMipmapLinear:
    case Filter::LinearMipmapLinear: {
      const int floorLam = int(std::floor(lam));
      int d1 = base + floorLam;
      const float f = d1 >= top ? 0.0f : lam - float(floorLam);
      d1 = std::min(d1, top);
      return {d1, std::min(d1 + 1, top), f, S.minFilter == Filter::LinearMipmapLinear};
    }
  }
  return magnified;
}

// Both quads of the block, each with its own levels, under one filter.
template <bool kUnorm8>
GLINT_TEXEL_INLINE Vec4v sampleRgba8Quads(const Texture& tex, const Wraps& wraps, Float s, Float t, const QuadLevels& q0,
                       const QuadLevels& q1, bool linear) {
  Vec4v a = sampleRgba8<kUnorm8>(tex, wraps, s, t, 0, q0.level0, q1.level0, linear);
  if (!(q0.frac > 0.0f) && !(q1.frac > 0.0f)) return a;
  Vec4v b = sampleRgba8<kUnorm8>(tex, wraps, s, t, 0, q0.level1, q1.level1, linear);
  const Float f = simd::select(Mask::firstLanes(kLanes / 2), Float(q0.frac), Float(q1.frac));
  return a + (b - a) * f;
}

template <bool kUnorm8 = false>
GLINT_TEXEL_INLINE Vec4v sampleRgba8Implicit(const Texture& tex, const SamplerState& S, const Vec3v& coords, Float bias) {
  const Float s = texel::sanitize(coords.x), t = texel::sanitize(coords.y);
  const Wraps wraps{S.wrapS, S.wrapT, S.wrapR};
  QuadLevels quads[2];
  if (needsLambda(S)) {
    const Image& base = tex.level(S.baseLevel, 0);
    const float w = float(base.width()), h = float(base.height());
    const int top = tex.topLevel(S);
    for (int quad = 0; quad < 2; ++quad) {
      const int l = quad * 4;
      // quadLambdaBaseDirect and finishLambda for this quad.
      const float sx = (s[l + 1] - s[l]) * w, sy = (s[l + 2] - s[l]) * w;
      const float tx = (t[l + 1] - t[l]) * h, ty = (t[l + 2] - t[l]) * h;
      const float rx = 0.0f + sx * sx + tx * tx, ry = 0.0f + sy * sy + ty * ty;
      const float lambdaBase = 0.5f * std::log2(std::max(rx, ry));
      const float x = lambdaBase + S.lodBias + bias[l];
      float lambda = x > S.minLod ? x : S.minLod;
      lambda = lambda < S.maxLod ? lambda : S.maxLod;
      quads[quad] = chooseQuadLevels(S, top, lambda);
    }
  } else {
    quads[0] = quads[1] = chooseQuadLevels(S, S.baseLevel, 0.0f);
  }
  if (quads[0].linear == quads[1].linear) return sampleRgba8Quads<kUnorm8>(tex, wraps, s, t, quads[0], quads[1], quads[0].linear);
  // The quads disagree on the filter (one magnified, one minified): each samples with its own.
  const Vec4v a = sampleRgba8Quads<kUnorm8>(tex, wraps, s, t, quads[0], quads[0], quads[0].linear);
  const Vec4v b = sampleRgba8Quads<kUnorm8>(tex, wraps, s, t, quads[1], quads[1], quads[1].linear);
  return select(Mask::firstLanes(kLanes / 2), a, b);
}

}  // namespace

CubeFaceCoords selectCubeFace(const Vec3v& direction) {
  CubeFaceCoords r;
  r.face = majorAxisFace(direction);
  FaceProjection p = projectOntoFace(r.face, direction);
  r.s = faceCoordinate(p.sc, p.ma);
  r.t = faceCoordinate(p.tc, p.ma);
  return r;
}

namespace {

Vec4v sampleBody(const Texture& texture, const SamplerState& sampler, const Vec3v& coords, simd::Float lodBias) {
  if (!texture.isComplete(sampler)) return incompleteColor();
  if (takesRgba8Implicit(texture, sampler, lodBias)) return sampleRgba8Implicit(texture, sampler, coords, lodBias);
  Request q = makeRequest(texture, sampler, coords);
  return sampleImplicit(texture, q, coords, lodBias);
}

template <bool kUnorm8>
void sampleRgba8Blocks(const Texture& texture, const SamplerState& sampler, const Vec3v* coords, Float lodBias, Vec4v* out,
                       int count) {
  if (needsLambda(sampler)) {
    for (int i = 0; i < count; ++i) out[i] = sampleRgba8Implicit<kUnorm8>(texture, sampler, coords[i], lodBias);
    return;
  }
  // No LOD: sampleRgba8Implicit reads the base level with the magnification filter in both
  // quads (chooseQuadLevels' `magnified`), so the level is set up once for the span.
  const Image& image = texture.level(sampler.baseLevel, 0);
  Rgba8Level L;
  L.base[0] = L.base[1] = reinterpret_cast<const int32_t*>(image.data());
  L.w = image.width();
  L.h = image.height();
  L.wf = simd::toFloat(L.w);
  L.hf = simd::toFloat(L.h);
  L.pow2W = std::has_single_bit(unsigned(image.width()));
  L.pow2H = std::has_single_bit(unsigned(image.height()));
  const Wraps wraps{sampler.wrapS, sampler.wrapT, sampler.wrapR};
  if (sampler.magFilter != Filter::Linear) {
    for (int i = 0; i < count; ++i)
      out[i] = rgba8Nearest(L, wraps, texel::sanitize(coords[i].x), texel::sanitize(coords[i].y));
  } else if constexpr (kUnorm8) {
    for (int i = 0; i < count; ++i)
      out[i] = rgba8LinearUnorm8(L, wraps, texel::sanitize(coords[i].x), texel::sanitize(coords[i].y));
  } else {
    for (int i = 0; i < count; ++i)
      out[i] = rgba8Linear(L, wraps, texel::sanitize(coords[i].x), texel::sanitize(coords[i].y));
  }
}

void sampleBlocksBody(const Texture& texture, const SamplerState& sampler, const Vec3v* coords, simd::Float lodBias,
                      Vec4v* out, int count, SamplePrecision precision) {
  if (!texture.isComplete(sampler)) {
    for (int i = 0; i < count; ++i) out[i] = incompleteColor();
    return;
  }
  if (!takesRgba8Implicit(texture, sampler, lodBias)) {
    for (int i = 0; i < count; ++i) {
      Request q = makeRequest(texture, sampler, coords[i]);
      out[i] = sampleImplicit(texture, q, coords[i], lodBias);
    }
    return;
  }
  if (precision == SamplePrecision::Unorm8Weights)
    sampleRgba8Blocks<true>(texture, sampler, coords, lodBias, out, count);
  else
    sampleRgba8Blocks<false>(texture, sampler, coords, lodBias, out, count);
}

Vec4v sampleLodBody(const Texture& texture, const SamplerState& sampler, const Vec3v& coords, simd::Float lod) {
  if (!texture.isComplete(sampler)) return incompleteColor();
  Request q = makeRequest(texture, sampler, coords);
  return sampleWithLambda(q, finishLambda(sampler, lod, Float(0.0f)));
}

Vec4v sampleGradBody(const Texture& texture, const SamplerState& sampler, const Vec3v& coords, const Vec3v& ddx,
                     const Vec3v& ddy) {
  if (!texture.isComplete(sampler)) return incompleteColor();
  Request q = makeRequest(texture, sampler, coords);
  Vec3v dx = ddx, dy = ddy;
  if (texture.type() == TextureType::kCube) {
    // d/dx of (sc / ma + 1) / 2 = (dsc * ma - sc * dma) / (2 ma^2), on each lane's own face.
    FaceProjection p = projectOntoFace(q.face, coords);
    FaceProjection px = projectOntoFace(q.face, ddx), py = projectOntoFace(q.face, ddy);
    Float inv = simd::select(simd::greaterThan(p.ma, Float(0.0f)), Float(0.5f) / (p.ma * p.ma), Float(0.0f));
    dx = {(px.sc * p.ma - p.sc * px.ma) * inv, (px.tc * p.ma - p.tc * px.ma) * inv, Float(0.0f)};
    dy = {(py.sc * p.ma - p.sc * py.ma) * inv, (py.tc * p.ma - p.tc * py.ma) * inv, Float(0.0f)};
  }
  if (texture.type() == TextureType::kRect) {
    // Derivatives of texel coordinates, in the normalized terms makeRequest uses.
    const float iw = 1.0f / float(texture.width(0)), ih = 1.0f / float(texture.height(0));
    dx = {dx.x * iw, dx.y * ih, Float(0.0f)};
    dy = {dy.x * iw, dy.y * ih, Float(0.0f)};
  }
  Float lambda(0.0f);
  if (needsLambda(sampler)) {
    Float rho2 = rhoSquared(texture, sampler, q.dims, dx, dy);
    lambda = finishLambda(sampler, 0.5f * simd::log2(rho2), Float(0.0f));
  }
  return sampleWithLambda(q, lambda);
}

Vec4v sampleShadowBody(const Texture& texture, const SamplerState& sampler, const Vec3v& coords, simd::Float reference) {
  if (!texture.isComplete(sampler)) return incompleteColor();
  Request q = makeRequest(texture, sampler, coords);
  if (isDepthFormat(texture.format()) && q.dims <= 2 && texture.type() != TextureType::kCube) {
    q.compare = true;
    q.reference = simd::clamp(reference, Float(0.0f), Float(1.0f));
  }
  return sampleImplicit(texture, q, coords, Float(0.0f));
}

// The swizzle, applied to every public sampling result (the incomplete colour too). An
// incomplete integer texture reads the float (0, 0, 0, 1), as in Mesa.

Vec4v applySwizzle(const Texture& texture, const SamplerState& sampler, const Vec4v& c) {
  const Float one = texture.format() == Format::RGBA32I ? simd::bitcastToFloat(Int(1)) : Float(1.0f);
  Vec4v r;
  for (int i = 0; i < 4; ++i) {
    const Swizzle w = sampler.swizzle[size_t(i)];
    r[i] = w == Swizzle::Zero ? Float(0.0f) : w == Swizzle::One ? one : c[int(w)];
  }
  return r;
}

Vec4v finish(const Texture& texture, const SamplerState& sampler, const Vec4v& c) {
  if (!sampler.swizzled()) return c;
  return applySwizzle(texture, sampler, c);
}

}  // namespace

// Each body returns the incomplete colour itself, so the wrappers only add the swizzle.
Vec4v sample(const Texture& texture, const SamplerState& sampler, const Vec3v& coords, simd::Float lodBias) {
  return finish(texture, sampler, sampleBody(texture, sampler, coords, lodBias));
}

void sampleBlocks(const Texture& texture, const SamplerState& sampler, const Vec3v* coords, simd::Float lodBias,
                  Vec4v* out, int count, SamplePrecision precision) {
  sampleBlocksBody(texture, sampler, coords, lodBias, out, count, precision);
  if (sampler.swizzled())
    for (int i = 0; i < count; ++i) out[i] = applySwizzle(texture, sampler, out[i]);
}

Vec4v sampleLod(const Texture& texture, const SamplerState& sampler, const Vec3v& coords, simd::Float lod) {
  return finish(texture, sampler, sampleLodBody(texture, sampler, coords, lod));
}

Vec4v sampleGrad(const Texture& texture, const SamplerState& sampler, const Vec3v& coords, const Vec3v& ddx,
                 const Vec3v& ddy) {
  return finish(texture, sampler, sampleGradBody(texture, sampler, coords, ddx, ddy));
}

Vec4v sampleShadow(const Texture& texture, const SamplerState& sampler, const Vec3v& coords, simd::Float reference) {
  return finish(texture, sampler, sampleShadowBody(texture, sampler, coords, reference));
}

}  // namespace glint
