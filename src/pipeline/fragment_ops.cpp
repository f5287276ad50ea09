// Per-fragment operations (see fragment_ops.h).
#include "pipeline/fragment_ops.h"

#include <algorithm>
#include <cmath>
#include <cstring>

namespace glint::pipeline {

using simd::Float;
using simd::Int;
using simd::Mask;
using simd::kLanes;
using simd::kLaneX;
using simd::kLaneY;

namespace {

// Block loads and stores. A block is 4 pixels of row by and 4 of row by + 1, in lane order
// (two 2x2 quads). Interior blocks move whole rows; blocks on the framebuffer's right or top edge
// go lane by lane. Blocks never straddle tiles, so writing back a lane's unchanged value is safe.
template <class T>
void gather(const Image& image, const PixelBlock& b, Mask lanes, T out[kLanes]) {
  if (b.interior) {
    const T* r0 = image.row<T>(b.by) + b.bx;
    const T* r1 = image.row<T>(b.by + 1) + b.bx;
    out[0] = r0[0], out[1] = r0[1], out[2] = r1[0], out[3] = r1[1];
    out[4] = r0[2], out[5] = r0[3], out[6] = r1[2], out[7] = r1[3];
    return;
  }
  for (int i = 0; i < kLanes; ++i)
    out[i] = lanes[i] ? image.row<T>(b.by + kLaneY[i])[b.bx + kLaneX[i]] : T{};
}

template <class T>
void scatter(Image& image, const PixelBlock& b, Mask lanes, const T in[kLanes]) {
  if (b.interior && simd::all(lanes)) {
    T* r0 = image.row<T>(b.by) + b.bx;
    T* r1 = image.row<T>(b.by + 1) + b.bx;
    r0[0] = in[0], r0[1] = in[1], r1[0] = in[2], r1[1] = in[3];
    r0[2] = in[4], r0[3] = in[5], r1[2] = in[6], r1[3] = in[7];
    return;
  }
  for (int i = 0; i < kLanes; ++i)
    if (lanes[i]) image.row<T>(b.by + kLaneY[i])[b.bx + kLaneX[i]] = in[i];
}

Int gatherInt32(const Image& image, const PixelBlock& b, Mask lanes) {
  if (b.interior) return simd::loadBlockRows(image.row<int32_t>(b.by) + b.bx, image.row<int32_t>(b.by + 1) + b.bx);
  alignas(32) int32_t v[kLanes];
  gather<int32_t>(image, b, lanes, v);
  return Int::load(v);
}

void scatterInt32(Image& image, const PixelBlock& b, Mask lanes, Int values) {
  if (b.interior && simd::all(lanes)) {
    simd::storeBlockRows(image.row<int32_t>(b.by) + b.bx, image.row<int32_t>(b.by + 1) + b.bx, values);
    return;
  }
  alignas(32) int32_t v[kLanes];
  values.store(v);
  scatter<int32_t>(image, b, lanes, v);
}

inline Int unorm24FromDepth(Float z) {
  z = simd::clamp(z, Float(0.0f), Float(1.0f));
  // clamp maps NaN to 0 (max then min with the NaN operand second), so the value is in range.
  // 16777215 + 0.5 rounds up to 2^24 in float: clamp so depth 1.0 stays within 24 bits.
  return simd::min(simd::toIntInRange(z * 16777215.0f + 0.5f), Int(16777215));
}

}  // namespace

Int depthToUnorm24(Float z) { return unorm24FromDepth(z); }

Mask compare(CompareFunc func, Float a, Float b) {
  switch (func) {
    case CompareFunc::Never: return Mask::none();
    case CompareFunc::Less: return simd::lessThan(a, b);
    case CompareFunc::Equal: return simd::equal(a, b);
    case CompareFunc::LessEqual: return simd::lessEqual(a, b);
    case CompareFunc::Greater: return simd::greaterThan(a, b);
    case CompareFunc::NotEqual: return simd::notEqual(a, b);
    case CompareFunc::GreaterEqual: return simd::greaterEqual(a, b);
    case CompareFunc::Always: return Mask::all();
  }
  return Mask::all();
}

Mask compare(CompareFunc func, Int a, Int b) {
  switch (func) {
    case CompareFunc::Never: return Mask::none();
    case CompareFunc::Less: return simd::lessThan(a, b);
    case CompareFunc::Equal: return simd::equal(a, b);
    case CompareFunc::LessEqual: return simd::lessEqual(a, b);
    case CompareFunc::Greater: return simd::greaterThan(a, b);
    case CompareFunc::NotEqual: return simd::notEqual(a, b);
    case CompareFunc::GreaterEqual: return simd::greaterEqual(a, b);
    case CompareFunc::Always: return Mask::all();
  }
  return Mask::all();
}

Mask alphaTest(const AlphaTestState& state, Float alpha, Mask mask) {
  if (!state.enabled) return mask;
  // The reference is clamped to [0, 1] like the fragment's alpha (section 4.1.4).
  Float a = simd::clamp(alpha, Float(0.0f), Float(1.0f));
  return mask & compare(state.func, a, Float(std::clamp(state.reference, 0.0f, 1.0f)));
}

Int applyStencilOp(StencilOp op, Int s, int reference) {
  switch (op) {
    case StencilOp::Keep: return s;
    case StencilOp::Zero: return Int(0);
    case StencilOp::Replace: return Int(reference);
    case StencilOp::Increment: return simd::min(s + Int(1), Int(255));
    case StencilOp::Decrement: return simd::max(s - Int(1), Int(0));
    case StencilOp::Invert: return (~s) & Int(255);
    case StencilOp::IncrementWrap: return (s + Int(1)) & Int(255);
    case StencilOp::DecrementWrap: return (s - Int(1)) & Int(255);
  }
  return s;
}

Mask depthStencilTest(const DrawContext& draw, bool frontFacing, const PixelBlock& block, Float z, Mask mask) {
  const DepthStencilState& ds = draw.state.depthStencil;
  Image* depthImage = draw.target->depth();
  Image* stencilImage = draw.target->stencil();
  const bool depthOn = ds.depthTest && depthImage;
  const bool stencilOn = ds.stencilTest && stencilImage;
  if (!depthOn && !stencilOn) return mask;

  // Depth comparison first (its result feeds the stencil ops), evaluated on all lanes.
  Mask depthPass = Mask::all();
  Int zUnorm, storedDepth;
  bool depth24 = depthOn && depthImage->format() == Format::Depth24;
  if (depthOn) {
    if (depth24) {
      zUnorm = depthToUnorm24(z);
      storedDepth = gatherInt32(*depthImage, block, mask);
      depthPass = compare(ds.depthFunc, zUnorm, storedDepth);
    } else {
      float stored[kLanes];
      gather<float>(*depthImage, block, mask, stored);
      depthPass = compare(ds.depthFunc, simd::clamp(z, Float(0.0f), Float(1.0f)), Float::load(stored));
    }
  }

  Mask pass = mask;
  if (stencilOn) {
    const StencilFace& face = frontFacing ? ds.front : ds.back;
    uint8_t stored8[kLanes];
    gather<uint8_t>(*stencilImage, block, mask, stored8);
    Int s;
    for (int i = 0; i < kLanes; ++i) s.set(i, stored8[i]);
    const Int valueMask(face.valueMask);
    Mask stencilPass = compare(face.func, Int(face.reference) & valueMask, s & valueMask);
    Mask failLanes = mask & ~stencilPass;
    Mask zFailLanes = mask & stencilPass & ~depthPass;
    Mask zPassLanes = mask & stencilPass & depthPass;
    Int result = s;
    result = simd::select(failLanes, applyStencilOp(face.fail, s, face.reference), result);
    result = simd::select(zFailLanes, applyStencilOp(face.depthFail, s, face.reference), result);
    result = simd::select(zPassLanes, applyStencilOp(face.depthPass, s, face.reference), result);
    const Int writeMask(face.writeMask);
    result = (s & ~writeMask) | (result & writeMask);
    for (int i = 0; i < kLanes; ++i) stored8[i] = uint8_t(result[i]);
    scatter<uint8_t>(*stencilImage, block, mask, stored8);
    pass = mask & stencilPass & depthPass;
  } else {
    pass = mask & depthPass;
  }

  if (depthOn && ds.depthWrite && simd::any(pass)) {
    if (depth24) {
      if (block.interior) {
        // Whole-block store: the lanes that did not pass keep their stored depth.
        scatterInt32(*depthImage, block, Mask::all(), simd::select(pass, zUnorm, storedDepth));
      } else {
        scatterInt32(*depthImage, block, pass, zUnorm);
      }
    } else {
      float values[kLanes];
      simd::clamp(z, Float(0.0f), Float(1.0f)).store(values);
      scatter<float>(*depthImage, block, pass, values);
    }
  }
  return pass;
}

Mask stencilTestLanes(const DrawContext& draw, bool frontFacing, const PixelBlock& block, Mask mask) {
  const DepthStencilState& ds = draw.state.depthStencil;
  Image* stencilImage = draw.target->stencil();
  if (!ds.stencilTest || !stencilImage) return mask;
  const StencilFace& face = frontFacing ? ds.front : ds.back;
  uint8_t stored8[kLanes];
  gather<uint8_t>(*stencilImage, block, mask, stored8);
  Int s;
  for (int i = 0; i < kLanes; ++i) s.set(i, stored8[i]);
  const Int valueMask(face.valueMask);
  return mask & compare(face.func, Int(face.reference) & valueMask, s & valueMask);
}

Float blendFactor(BlendFactor f, int channel, const Vec4v& src, const Vec4v& dst, const Vec4& constant) {
  switch (f) {
    case BlendFactor::Zero: return Float(0.0f);
    case BlendFactor::One: return Float(1.0f);
    case BlendFactor::SrcColor: return src[channel];
    case BlendFactor::OneMinusSrcColor: return Float(1.0f) - src[channel];
    case BlendFactor::DstColor: return dst[channel];
    case BlendFactor::OneMinusDstColor: return Float(1.0f) - dst[channel];
    case BlendFactor::SrcAlpha: return src.w;
    case BlendFactor::OneMinusSrcAlpha: return Float(1.0f) - src.w;
    case BlendFactor::DstAlpha: return dst.w;
    case BlendFactor::OneMinusDstAlpha: return Float(1.0f) - dst.w;
    case BlendFactor::ConstantColor: return Float(constant[channel]);
    case BlendFactor::OneMinusConstantColor: return Float(1.0f - constant[channel]);
    case BlendFactor::ConstantAlpha: return Float(constant.w);
    case BlendFactor::OneMinusConstantAlpha: return Float(1.0f - constant.w);
    case BlendFactor::SrcAlphaSaturate:
      // Table 4.2: (f, f, f, 1) with f = min(As, 1 - Ad).
      return channel == 3 ? Float(1.0f) : simd::min(src.w, Float(1.0f) - dst.w);
  }
  return Float(1.0f);
}

Float blendEquation(BlendEquation eq, Float s, Float sf, Float d, Float df) {
  switch (eq) {
    case BlendEquation::Add: return s * sf + d * df;
    case BlendEquation::Subtract: return s * sf - d * df;
    case BlendEquation::ReverseSubtract: return d * df - s * sf;
    case BlendEquation::Min: return simd::min(s, d);
    case BlendEquation::Max: return simd::max(s, d);
  }
  return s;
}

uint32_t applyLogicOp(LogicOp op, uint32_t s, uint32_t d) {
  switch (op) {
    case LogicOp::Clear: return 0;
    case LogicOp::And: return s & d;
    case LogicOp::AndReverse: return s & ~d;
    case LogicOp::Copy: return s;
    case LogicOp::AndInverted: return ~s & d;
    case LogicOp::Noop: return d;
    case LogicOp::Xor: return s ^ d;
    case LogicOp::Or: return s | d;
    case LogicOp::Nor: return ~(s | d);
    case LogicOp::Equiv: return ~(s ^ d);
    case LogicOp::Invert: return ~d;
    case LogicOp::OrReverse: return s | ~d;
    case LogicOp::CopyInverted: return ~s;
    case LogicOp::OrInverted: return ~s | d;
    case LogicOp::Nand: return ~(s & d);
    case LogicOp::Set: return ~0u;
  }
  return s;
}

namespace {

Vec4v blend(const BlendState& bs, const Vec4v& src, const Vec4v& dst, const Vec4& constant) {
  Vec4v out;
  for (int c = 0; c < 3; ++c) {
    Float sf = blendFactor(bs.srcRgb, c, src, dst, constant);
    Float df = blendFactor(bs.dstRgb, c, src, dst, constant);
    out[c] = blendEquation(bs.equationRgb, src[c], sf, dst[c], df);
  }
  Float sf = blendFactor(bs.srcAlpha, 3, src, dst, constant);
  Float df = blendFactor(bs.dstAlpha, 3, src, dst, constant);
  out.w = blendEquation(bs.equationAlpha, src.w, sf, dst.w, df);
  return out;
}

Float clamp01(Float f) { return simd::clamp(f, Float(0.0f), Float(1.0f)); }

Vec4v unpackRgba8(Int p) {
  const float k = 1.0f / 255.0f;
  return Vec4v(toFloat(p & Int(0xff)) * k, toFloat((p >> 8) & Int(0xff)) * k, toFloat((p >> 16) & Int(0xff)) * k,
               toFloat((p >> 24) & Int(0xff)) * k);
}

Int packRgba8(const Vec4v& c) {
  // c in [0, 1] (or at most a few ulp above 1, see writeSingleRgba8): round to nearest, ties to
  // even, as Mesa's float -> unorm8 conversions.
#if !defined(GLINT_SIMD_SCALAR) && defined(__AVX2__)
  // cvtps2dq rounds in the current mode, nearest-even, as roundToIntSmallNonNegative's addition
  // does, so the channel values are the same. Narrowing with unsigned saturation keeps 0..255 as
  // they are; the byte shuffle turns [r0-3 g0-3 b0-3 a0-3] of each 128-bit half into four pixels.
  const __m256i r = _mm256_cvtps_epi32(__m256((c.x * 255.0f).v)), g = _mm256_cvtps_epi32(__m256((c.y * 255.0f).v));
  const __m256i b = _mm256_cvtps_epi32(__m256((c.z * 255.0f).v)), a = _mm256_cvtps_epi32(__m256((c.w * 255.0f).v));
  const __m256i bytes = _mm256_packus_epi16(_mm256_packus_epi32(r, g), _mm256_packus_epi32(b, a));
  const __m256i transpose = _mm256_setr_epi8(0, 4, 8, 12, 1, 5, 9, 13, 2, 6, 10, 14, 3, 7, 11, 15, 0, 4, 8, 12, 1, 5, 9,
                                             13, 2, 6, 10, 14, 3, 7, 11, 15);
  return Int(simd::IntLanes(_mm256_shuffle_epi8(bytes, transpose)));
#else
  Int r = simd::roundToIntSmallNonNegative(c.x * 255.0f), g = simd::roundToIntSmallNonNegative(c.y * 255.0f);
  Int b = simd::roundToIntSmallNonNegative(c.z * 255.0f), a = simd::roundToIntSmallNonNegative(c.w * 255.0f);
  return r | (g << 8) | (b << 16) | (a << 24);
#endif
}

void writeRgba8(const BlendState& bs, Image& image, const PixelBlock& block, Vec4v color, Mask mask) {
  uint32_t writeBits = 0;
  for (int c = 0; c < 4; ++c)
    if (bs.colorWriteMask & (1 << c)) writeBits |= 0xffu << (8 * c);
  const bool needDst = bs.enabled || bs.logicOpEnabled || writeBits != 0xffffffffu || !block.interior ||
                       !simd::all(mask);
  const Int stored = needDst ? gatherInt32(image, block, mask) : Int(0);
  for (int c = 0; c < 4; ++c) color[c] = clamp01(color[c]);
  Int packed;
  if (bs.logicOpEnabled) {
    Int s = packRgba8(color);
    alignas(32) int32_t sv[kLanes], dv[kLanes];
    s.store(sv);
    stored.store(dv);
    for (int i = 0; i < kLanes; ++i) sv[i] = int32_t(applyLogicOp(bs.logicOp, uint32_t(sv[i]), uint32_t(dv[i])));
    packed = Int::load(sv);
  } else {
    if (bs.enabled) {
      const Vec4v dst = unpackRgba8(stored);
      Vec4 k{std::clamp(bs.constant.x, 0.0f, 1.0f), std::clamp(bs.constant.y, 0.0f, 1.0f),
             std::clamp(bs.constant.z, 0.0f, 1.0f), std::clamp(bs.constant.w, 0.0f, 1.0f)};
      color = blend(bs, color, dst, k);
      for (int c = 0; c < 4; ++c) color[c] = clamp01(color[c]);
    }
    packed = packRgba8(color);
  }
  if (writeBits != 0xffffffffu) packed = (packed & Int(int32_t(writeBits))) | (stored & Int(int32_t(~writeBits)));
  if (block.interior && needDst) {
    scatterInt32(image, block, Mask::all(), simd::select(mask, packed, stored));
  } else {
    scatterInt32(image, block, mask, packed);
  }
}

void writeRgba32f(const BlendState& bs, Image& image, const PixelBlock& block, Vec4v color, Mask mask) {
  float stored[4][kLanes];
  for (int i = 0; i < kLanes; ++i) {
    if (!mask[i]) continue;
    const float* p = image.row<float>(block.by + kLaneY[i]) + 4 * (block.bx + kLaneX[i]);
    for (int c = 0; c < 4; ++c) stored[c][i] = p[c];
  }
  Vec4v dst;
  for (int c = 0; c < 4; ++c) dst[c] = Float::load(stored[c]);
  if (bs.enabled) color = blend(bs, color, dst, bs.constant);
  float out[4][kLanes];
  for (int c = 0; c < 4; ++c) {
    Float v = (bs.colorWriteMask & (1 << c)) ? color[c] : dst[c];
    v.store(out[c]);
  }
  for (int i = 0; i < kLanes; ++i) {
    if (!mask[i]) continue;
    float* p = image.row<float>(block.by + kLaneY[i]) + 4 * (block.bx + kLaneX[i]);
    for (int c = 0; c < 4; ++c) p[c] = out[c][i];
  }
}

}  // namespace

void writeColors(const DrawContext& draw, const PixelBlock& block, const FragmentOutput& out, Mask mask) {
  const int outputs = draw.program->colorOutputCount;
  for (int i = 0; i < kMaxColorAttachments; ++i) {
    Image* image = draw.target->color(i);
    if (!image) continue;
    const BlendState& bs = i > 0 && draw.state.blendPerTarget ? draw.state.targetBlend[size_t(i - 1)] : draw.state.blend;
    // One output feeds every attachment (gl_FragColor); several map one to one.
    const Vec4v& color = outputs <= 1 ? out.color[0] : out.color[std::min(i, outputs - 1)];
    if (outputs > 1 && i >= outputs) continue;
    if (image->format() == Format::RGBA8)
      writeRgba8(bs, *image, block, color, mask);
    else if (image->format() == Format::RGBA32F)
      writeRgba32f(bs, *image, block, color, mask);
  }
}

namespace {

template <CompareFunc kFunc>
Mask compareInt(Int a, Int b) {
  if constexpr (kFunc == CompareFunc::Never) return Mask::none();
  if constexpr (kFunc == CompareFunc::Less) return simd::lessThan(a, b);
  if constexpr (kFunc == CompareFunc::Equal) return simd::equal(a, b);
  if constexpr (kFunc == CompareFunc::LessEqual) return simd::lessEqual(a, b);
  if constexpr (kFunc == CompareFunc::Greater) return simd::greaterThan(a, b);
  if constexpr (kFunc == CompareFunc::NotEqual) return simd::notEqual(a, b);
  if constexpr (kFunc == CompareFunc::GreaterEqual) return simd::greaterEqual(a, b);
  return Mask::all();
}

// Depth24 test without stencil: depthStencilTest's arithmetic with the state decided at compile time.
template <CompareFunc kFunc, bool kWrite>
void depth24Test(const DrawContext& draw, bool frontFacing, const PixelBlock* blocks, const Float* z, Mask* masks,
                 int count) {
  Image& image = *draw.target->depth();
  int32_t* base0 = image.row<int32_t>(blocks[0].by);
  int32_t* base1 = image.row<int32_t>(blocks[0].by + 1);
  for (int i = 0; i < count; ++i) {
    const PixelBlock& block = blocks[i];
    if (!block.interior) [[unlikely]] {
      masks[i] = depthStencilTest(draw, frontFacing, block, z[i], masks[i]);
      continue;
    }
    int32_t* row0 = base0 + block.bx;
    int32_t* row1 = base1 + block.bx;
    const Int zUnorm = unorm24FromDepth(z[i]);
    const Int stored = simd::loadBlockRows(row0, row1);
    const Mask pass = masks[i] & compareInt<kFunc>(zUnorm, stored);
    if constexpr (kWrite) {
      if (simd::any(pass)) simd::storeBlockRows(row0, row1, simd::select(pass, zUnorm, stored));
    }
    masks[i] = pass;
  }
}

template <bool kWrite>
DepthStencilFn depth24TestFor(CompareFunc func) {
  switch (func) {
    case CompareFunc::Never: return depth24Test<CompareFunc::Never, kWrite>;
    case CompareFunc::Less: return depth24Test<CompareFunc::Less, kWrite>;
    case CompareFunc::Equal: return depth24Test<CompareFunc::Equal, kWrite>;
    case CompareFunc::LessEqual: return depth24Test<CompareFunc::LessEqual, kWrite>;
    case CompareFunc::Greater: return depth24Test<CompareFunc::Greater, kWrite>;
    case CompareFunc::NotEqual: return depth24Test<CompareFunc::NotEqual, kWrite>;
    case CompareFunc::GreaterEqual: return depth24Test<CompareFunc::GreaterEqual, kWrite>;
    case CompareFunc::Always: return depth24Test<CompareFunc::Always, kWrite>;
  }
  return nullptr;
}

void genericDepthStencil(const DrawContext& draw, bool frontFacing, const PixelBlock* blocks, const Float* z, Mask* masks,
                         int count) {
  for (int i = 0; i < count; ++i) masks[i] = depthStencilTest(draw, frontFacing, blocks[i], z[i], masks[i]);
}

void genericColorWrite(const DrawContext& draw, const PixelBlock* blocks, const FragmentOutput* out, const Mask* masks,
                       int count) {
  for (int i = 0; i < count; ++i) writeColors(draw, blocks[i], out[i], masks[i]);
}

enum class BlendKind : uint8_t { Off, SourceAlpha, Additive };

// One RGBA8 attachment, all channels written, no logic op: writeRgba8's arithmetic for one blend
// state. x * 1 == x exactly, so ONE / ONE's shortened formula gives the same bits.
template <BlendKind kBlend>
void writeSingleRgba8(const DrawContext& draw, const PixelBlock* blocks, const FragmentOutput* out, const Mask* masks,
                      int count) {
  Image& image = *draw.target->color(0);
  int32_t* base0 = image.row<int32_t>(blocks[0].by);
  int32_t* base1 = image.row<int32_t>(blocks[0].by + 1);
  for (int i = 0; i < count; ++i) {
    const PixelBlock& block = blocks[i];
    const Mask mask = masks[i];
    if (!block.interior) [[unlikely]] {
      writeColors(draw, block, out[i], mask);
      continue;
    }
    int32_t* row0 = base0 + block.bx;
    int32_t* row1 = base1 + block.bx;
    const Vec4v& in = out[i].color[0];
    Vec4v c(clamp01(in.x), clamp01(in.y), clamp01(in.z), clamp01(in.w));
    if constexpr (kBlend == BlendKind::Off) {
      Int packed = packRgba8(c);
      if (!simd::all(mask)) packed = simd::select(mask, packed, simd::loadBlockRows(row0, row1));
      simd::storeBlockRows(row0, row1, packed);
    } else {
      const Int stored = simd::loadBlockRows(row0, row1);
      const Vec4v d = unpackRgba8(stored);
      if constexpr (kBlend == BlendKind::SourceAlpha) {
        // No clamp afterwards, unlike writeRgba8, with the same bits: s, a and d are in [0, 1]
        // (d = k / 255 within an ulp of it), so s a + d (1 - a) is at least 0 and at most
        // max(s, d) (a + (1 - a)) rounded a few times, a few ulp above 1 at worst; 255 times
        // that is below 255.001 and rounds to 255, as the clamped 1 does.
        const Float sf = c.w, df = Float(1.0f) - c.w;
        c = Vec4v(c.x * sf + d.x * df, c.y * sf + d.y * df, c.z * sf + d.z * df, c.w * sf + d.w * df);
      } else {
        c = Vec4v(c.x + d.x, c.y + d.y, c.z + d.z, c.w + d.w);
        c = Vec4v(clamp01(c.x), clamp01(c.y), clamp01(c.z), clamp01(c.w));
      }
      simd::storeBlockRows(row0, row1, simd::select(mask, packRgba8(c), stored));
    }
  }
}

bool isBlend(const BlendState& bs, BlendFactor src, BlendFactor dst) {
  return bs.srcRgb == src && bs.srcAlpha == src && bs.dstRgb == dst && bs.dstAlpha == dst &&
         bs.equationRgb == BlendEquation::Add && bs.equationAlpha == BlendEquation::Add;
}

}  // namespace

ResolvedFragmentOps resolveFragmentOps(const DrawContext& draw) {
  ResolvedFragmentOps ops;
  const DepthStencilState& ds = draw.state.depthStencil;
  const Image* depthImage = draw.target->depth();
  const bool depthOn = ds.depthTest && depthImage;
  const bool stencilOn = ds.stencilTest && draw.target->stencil();
  if (stencilOn || (depthOn && depthImage->format() != Format::Depth24))
    ops.depthStencil = genericDepthStencil;
  else if (depthOn)
    ops.depthStencil = ds.depthWrite ? depth24TestFor<true>(ds.depthFunc) : depth24TestFor<false>(ds.depthFunc);

  ops.writeColors = genericColorWrite;
  const BlendState& bs = draw.state.blend;
  const Image* color0 = draw.target->color(0);
  bool single = color0 && color0->format() == Format::RGBA8;
  for (int i = 1; i < kMaxColorAttachments; ++i) single = single && !draw.target->color(i);
  if (single && bs.colorWriteMask == 0xf && !bs.logicOpEnabled) {
    if (!bs.enabled)
      ops.writeColors = writeSingleRgba8<BlendKind::Off>;
    else if (isBlend(bs, BlendFactor::SrcAlpha, BlendFactor::OneMinusSrcAlpha))
      ops.writeColors = writeSingleRgba8<BlendKind::SourceAlpha>;
    else if (isBlend(bs, BlendFactor::One, BlendFactor::One))
      ops.writeColors = writeSingleRgba8<BlendKind::Additive>;
  }
  return ops;
}

void clearRect(Framebuffer& target, const ClearRequest& request, int x0, int y0, int x1, int y1) {
  if (x1 <= x0 || y1 <= y0) return;
  if (request.color) {
    const Vec4 c = request.colorValue;
    for (int i = 0; i < kMaxColorAttachments; ++i) {
      Image* image = target.color(i);
      if (!image) continue;
      if (image->format() == Format::RGBA8) {
        // Ties to even, as packRgba8 (std::nearbyint in the default rounding mode).
        // NaN clears to 0 (std::clamp would pass it through to an undefined conversion).
        auto q = [](float f) { return uint32_t(std::nearbyint((f > 0.0f ? std::min(f, 1.0f) : 0.0f) * 255.0f)); };
        uint32_t value = q(c.x) | q(c.y) << 8 | q(c.z) << 16 | q(c.w) << 24;
        uint32_t keep = 0;
        for (int ch = 0; ch < 4; ++ch)
          if (!(request.colorWriteMask & (1 << ch))) keep |= 0xffu << (8 * ch);
        for (int y = y0; y < y1; ++y) {
          uint32_t* row = image->row<uint32_t>(y);
          if (keep == 0)
            std::fill(row + x0, row + x1, value);
          else
            for (int x = x0; x < x1; ++x) row[x] = (row[x] & keep) | (value & ~keep);
        }
      } else if (image->format() == Format::RGBA32F) {
        for (int y = y0; y < y1; ++y) {
          float* row = image->row<float>(y);
          for (int x = x0; x < x1; ++x)
            for (int ch = 0; ch < 4; ++ch)
              if (request.colorWriteMask & (1 << ch)) row[4 * x + ch] = c[ch];
        }
      }
    }
  }
  if (request.depth && target.depth()) {
    Image& image = *target.depth();
    float d = std::clamp(request.depthValue, 0.0f, 1.0f);
    for (int y = y0; y < y1; ++y) {
      if (image.format() == Format::Depth24) {
        uint32_t v = uint32_t(double(d) * 16777215.0 + 0.5);
        uint32_t* row = image.row<uint32_t>(y);
        std::fill(row + x0, row + x1, v);
      } else {
        float* row = image.row<float>(y);
        std::fill(row + x0, row + x1, d);
      }
    }
  }
  if (request.stencil && target.stencil()) {
    Image& image = *target.stencil();
    const uint8_t wm = request.stencilWriteMask;
    for (int y = y0; y < y1; ++y) {
      uint8_t* row = image.row<uint8_t>(y);
      for (int x = x0; x < x1; ++x) row[x] = uint8_t((row[x] & ~wm) | (request.stencilValue & wm));
    }
  }
}

}  // namespace glint::pipeline
