// The interpreter for glint's register form (see execute.h).
//
// Control flow: blocks are in structured order (bodies before merges). Each block has a pending
// lane mask; the scheduler walks the blocks in order and runs every block whose mask is not empty
// with that mask, and its terminator adds the lanes to the masks of its successors (copying phi
// values for exactly those lanes). A back edge to a loop header with lanes on it jumps back, so a
// loop runs until no lane is left in it; lanes that leave wait in the merge block. Writes are
// masked, so a lane's values stay as its own path left them, whatever other lanes run later.
#include "glsl/execute.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>
#include <vector>

namespace glint::glsl {
namespace {

using simd::Float;
using simd::Int;
using simd::Mask;

// sin / cos on all lanes at once: x = j pi/2 + r with r in [-pi/4, pi/4] (Cody-Waite: pi/2 in
// three parts whose products with j < 2^16 are exact or nearly so), then Cephes' sinf / cosf
// minimax polynomials on r, chosen and signed by the quadrant j mod 4. Absolute error below
// 1e-7 for |x| <= 8192, growing to about 4e-7 at 65536 (the reduction's third part); lanes
// beyond that (or NaN / inf) take the scalar library's value.
Float sinOrCos(Float x, bool cosine) {
  const Float j = simd::floor(x * 0.636619772f + 0.5f);
  const Float r = ((x - j * 1.5703125f) - j * 4.837512969970703125e-4f) - j * 7.54978995489188216e-8f;
  const Float r2 = r * r;
  const Float sinR = r + r * r2 * (Float(-1.6666654611e-1f) + r2 * (Float(8.3321608736e-3f) + r2 * -1.9515295891e-4f));
  const Float cosR = Float(1.0f) - r2 * 0.5f +
                     r2 * r2 * (Float(4.166664568298827e-2f) + r2 * (Float(-1.388731625493765e-3f) + r2 * 2.443315711809948e-5f));
  const Int quadrant = simd::toInt(j) + Int(cosine ? 1 : 0);
  const Mask useCos = simd::equal(quadrant & Int(1), Int(1));
  const Mask negate = simd::equal(quadrant & Int(2), Int(2));
  Float v = simd::select(useCos, cosR, sinR);
  v = simd::select(negate, -v, v);
  const Mask inRange = simd::lessEqual(simd::abs(x), Float(65536.0f));
  if (simd::all(inRange)) return v;
  const Float library = cosine ? simd::map(x, [](float s) { return std::cos(s); }) : simd::map(x, [](float s) { return std::sin(s); });
  return simd::select(inRange, v, library);
}

inline Int asInt(Float f) { return simd::bitcastToInt(f); }
inline Float asFloat(Int i) { return simd::bitcastToFloat(i); }
inline Float asFloat(Mask m) { return simd::bitcastToFloat(m.bits); }

template <class F>
inline Float map2(Float a, Float b, F f) {
  Float r;
  for (int i = 0; i < simd::kLanes; ++i) r.set(i, f(a[i], b[i]));
  return r;
}
template <class F>
inline Int mapInt2(Int a, Int b, F f) {
  Int r;
  for (int i = 0; i < simd::kLanes; ++i) r.set(i, f(a[i], b[i]));
  return r;
}
inline Mask unsignedLess(Int a, Int b) { return simd::lessThan(a ^ Int(int32_t(0x80000000)), b ^ Int(int32_t(0x80000000))); }

inline Float trunc(Float x) {
  const Float t = simd::toFloat(simd::toInt(x));
  return simd::select(simd::greaterEqual(simd::abs(x), Float(8388608.0f)), x, t);
}

Float fineDx(Float v) {
  Float r;
  for (int row = 0; row < simd::kLanes; row += 2) {
    const float d = v[row + 1] - v[row];
    r.set(row, d);
    r.set(row + 1, d);
  }
  return r;
}
Float fineDy(Float v) {
  Float r;
  for (int q = 0; q < simd::kLanes; q += 4)
    for (int c = 0; c < 2; ++c) {
      const float d = v[q + 2 + c] - v[q + c];
      r.set(q + c, d);
      r.set(q + 2 + c, d);
    }
  return r;
}

// 4x4 inverse of one lane's column-major matrix by cofactors.
void invert4(const float* m, float* out) {
  float inv[16];
  inv[0] = m[5] * m[10] * m[15] - m[5] * m[11] * m[14] - m[9] * m[6] * m[15] + m[9] * m[7] * m[14] + m[13] * m[6] * m[11] - m[13] * m[7] * m[10];
  inv[4] = -m[4] * m[10] * m[15] + m[4] * m[11] * m[14] + m[8] * m[6] * m[15] - m[8] * m[7] * m[14] - m[12] * m[6] * m[11] + m[12] * m[7] * m[10];
  inv[8] = m[4] * m[9] * m[15] - m[4] * m[11] * m[13] - m[8] * m[5] * m[15] + m[8] * m[7] * m[13] + m[12] * m[5] * m[11] - m[12] * m[7] * m[9];
  inv[12] = -m[4] * m[9] * m[14] + m[4] * m[10] * m[13] + m[8] * m[5] * m[14] - m[8] * m[6] * m[13] - m[12] * m[5] * m[10] + m[12] * m[6] * m[9];
  inv[1] = -m[1] * m[10] * m[15] + m[1] * m[11] * m[14] + m[9] * m[2] * m[15] - m[9] * m[3] * m[14] - m[13] * m[2] * m[11] + m[13] * m[3] * m[10];
  inv[5] = m[0] * m[10] * m[15] - m[0] * m[11] * m[14] - m[8] * m[2] * m[15] + m[8] * m[3] * m[14] + m[12] * m[2] * m[11] - m[12] * m[3] * m[10];
  inv[9] = -m[0] * m[9] * m[15] + m[0] * m[11] * m[13] + m[8] * m[1] * m[15] - m[8] * m[3] * m[13] - m[12] * m[1] * m[11] + m[12] * m[3] * m[9];
  inv[13] = m[0] * m[9] * m[14] - m[0] * m[10] * m[13] - m[8] * m[1] * m[14] + m[8] * m[2] * m[13] + m[12] * m[1] * m[10] - m[12] * m[2] * m[9];
  inv[2] = m[1] * m[6] * m[15] - m[1] * m[7] * m[14] - m[5] * m[2] * m[15] + m[5] * m[3] * m[14] + m[13] * m[2] * m[7] - m[13] * m[3] * m[6];
  inv[6] = -m[0] * m[6] * m[15] + m[0] * m[7] * m[14] + m[4] * m[2] * m[15] - m[4] * m[3] * m[14] - m[12] * m[2] * m[7] + m[12] * m[3] * m[6];
  inv[10] = m[0] * m[5] * m[15] - m[0] * m[7] * m[13] - m[4] * m[1] * m[15] + m[4] * m[3] * m[13] + m[12] * m[1] * m[7] - m[12] * m[3] * m[5];
  inv[14] = -m[0] * m[5] * m[14] + m[0] * m[6] * m[13] + m[4] * m[1] * m[14] - m[4] * m[2] * m[13] - m[12] * m[1] * m[6] + m[12] * m[2] * m[5];
  inv[3] = -m[1] * m[6] * m[11] + m[1] * m[7] * m[10] + m[5] * m[2] * m[11] - m[5] * m[3] * m[10] - m[9] * m[2] * m[7] + m[9] * m[3] * m[6];
  inv[7] = m[0] * m[6] * m[11] - m[0] * m[7] * m[10] - m[4] * m[2] * m[11] + m[4] * m[3] * m[10] + m[8] * m[2] * m[7] - m[8] * m[3] * m[6];
  inv[11] = -m[0] * m[5] * m[11] + m[0] * m[7] * m[9] + m[4] * m[1] * m[11] - m[4] * m[3] * m[9] - m[8] * m[1] * m[7] + m[8] * m[3] * m[5];
  inv[15] = m[0] * m[5] * m[10] - m[0] * m[6] * m[9] - m[4] * m[1] * m[10] + m[4] * m[2] * m[9] + m[8] * m[1] * m[6] - m[8] * m[2] * m[5];
  const float det = m[0] * inv[0] + m[1] * inv[4] + m[2] * inv[8] + m[3] * inv[12];
  const float s = 1.0f / det;
  for (int i = 0; i < 16; ++i) out[i] = inv[i] * s;
}

int coordinateCount(TextureType t) { return t == TextureType::k1D ? 1 : t == TextureType::k2D ? 2 : 3; }

void runTexture(const TextureOp& t, Float* r, const SlotBinding& b, Float* result) {
  Vec4v out(Float(0.0f), Float(0.0f), Float(0.0f), Float(1.0f));
  const Texture* tex = b.texture;
  const int n = coordinateCount(t.dim);
  if (t.kind == TextureKind::Size) {
    Int w(0), h(0), d(0);
    if (tex) {
      const Int lod = asInt(r[t.lod]);
      for (int i = 0; i < simd::kLanes; ++i) {
        const int level = std::clamp(b.sampler.baseLevel + lod[i], 0, std::max(tex->levelCount() - 1, 0));
        if (tex->levelCount() == 0) continue;
        w.set(i, tex->width(level));
        h.set(i, tex->height(level));
        d.set(i, tex->depth(level));
      }
    }
    out = Vec4v(asFloat(w), asFloat(h), asFloat(d), Float(0.0f));
  } else if (tex && tex->levelCount() > 0 && tex->type() == t.dim) {
    Vec3v c(Float(0.0f), Float(0.0f), Float(0.0f));
    for (int i = 0; i < n && i < t.coordCount; ++i) c[i] = r[t.coords[i]];
    if (t.kind == TextureKind::Fetch) {
      // texelFetch: the nearest texel at integer coordinates of level base + lod, through the
      // sampler with nearest filtering at the texel's centre.
      SamplerState s = b.sampler;
      s.minFilter = Filter::NearestMipmapNearest;
      s.magFilter = Filter::Nearest;
      s.wrapS = s.wrapT = s.wrapR = Wrap::ClampToEdge;
      s.lodBias = 0.0f;
      s.minLod = -1000.0f;
      s.maxLod = 1000.0f;
      const Int lod = asInt(r[t.lod]);
      for (int i = 0; i < simd::kLanes; ++i) {
        const int level = std::clamp(b.sampler.baseLevel + lod[i], 0, tex->levelCount() - 1);
        const int size[3] = {tex->width(level), tex->height(level), tex->depth(level)};
        for (int k = 0; k < n; ++k) c[k].set(i, (float(asInt(c[k])[i]) + 0.5f) / float(size[k]));
      }
      out = sampleLod(*tex, s, c, simd::toFloat(lod));
    } else {
      Float dref = t.dref != kNoReg ? r[t.dref] : Float(0.0f);
      if (t.projective) {
        const Float q = r[t.coords[std::min(n, t.coordCount - 1)]];
        const Float invQ = Float(1.0f) / q;
        for (int i = 0; i < n; ++i) c[i] = c[i] * invQ;
        dref = dref * invQ;
      }
      if (t.shadow || t.dref != kNoReg) {
        SamplerState s = b.sampler;
        s.compareEnabled = true;
        out = sampleShadow(*tex, s, c, dref);
      } else {
        switch (t.kind) {
          case TextureKind::Implicit: out = sample(*tex, b.sampler, c); break;
          case TextureKind::Bias: out = sample(*tex, b.sampler, c, r[t.lod]); break;
          case TextureKind::Lod: out = sampleLod(*tex, b.sampler, c, r[t.lod]); break;
          case TextureKind::Grad: {
            Vec3v dx(Float(0.0f), Float(0.0f), Float(0.0f)), dy = dx;
            for (int i = 0; i < 3; ++i) {
              if (t.ddx[i] != kNoReg) dx[i] = r[t.ddx[i]];
              if (t.ddy[i] != kNoReg) dy[i] = r[t.ddy[i]];
            }
            out = sampleGrad(*tex, b.sampler, c, dx, dy);
            break;
          }
          default: break;
        }
      }
    }
  }
  for (int i = 0; i < t.resultCount && i < 4; ++i) result[i] = out[i];
}

inline void write(Float* r, Reg d, Float v, Mask m, bool full) { r[d] = full ? v : simd::select(m, v, r[d]); }

void runBlock(const Executable& x, const Block& block, Float* r, const SlotBinding* slots, Mask m, StageSink* sink) {
  const bool full = simd::all(m);
  const Instr* code = x.code.data();
  for (uint32_t pc = block.begin; pc < block.end; ++pc) {
    const Instr& in = code[pc];
    Float v;
    switch (in.op) {
      case Op::Copy: v = r[in.a]; break;
      case Op::FAdd: v = r[in.a] + r[in.b]; break;
      case Op::FSub: v = r[in.a] - r[in.b]; break;
      case Op::FMul: v = r[in.a] * r[in.b]; break;
      case Op::FDiv: v = r[in.a] / r[in.b]; break;
      case Op::FNeg: v = -r[in.a]; break;
      case Op::FMod: v = r[in.a] - r[in.b] * simd::floor(r[in.a] / r[in.b]); break;
      case Op::FRem: v = map2(r[in.a], r[in.b], [](float a, float b) { return std::fmod(a, b); }); break;
      case Op::FFma: v = r[in.a] * r[in.b] + r[in.c]; break;
      case Op::FMin: v = simd::min(r[in.a], r[in.b]); break;
      case Op::FMax: v = simd::max(r[in.a], r[in.b]); break;
      case Op::FClamp: v = simd::min(simd::max(r[in.a], r[in.b]), r[in.c]); break;
      case Op::FMix: v = r[in.a] * (Float(1.0f) - r[in.c]) + r[in.b] * r[in.c]; break;
      case Op::Step: v = simd::select(simd::lessThan(r[in.b], r[in.a]), Float(0.0f), Float(1.0f)); break;
      case Op::SmoothStep: {
        const Float t = simd::clamp((r[in.c] - r[in.a]) / (r[in.b] - r[in.a]), Float(0.0f), Float(1.0f));
        v = t * t * (Float(3.0f) - Float(2.0f) * t);
        break;
      }
      case Op::FAbs: v = simd::abs(r[in.a]); break;
      case Op::FSign:
        v = simd::select(simd::greaterThan(r[in.a], Float(0.0f)), Float(1.0f),
                         simd::select(simd::lessThan(r[in.a], Float(0.0f)), Float(-1.0f), Float(0.0f)));
        break;
      case Op::Floor: v = simd::floor(r[in.a]); break;
      case Op::Ceil: v = simd::ceil(r[in.a]); break;
      case Op::Trunc: v = trunc(r[in.a]); break;
      case Op::Round: v = simd::map(r[in.a], [](float s) { return std::round(s); }); break;
      case Op::RoundEven: v = simd::map(r[in.a], [](float s) { return std::nearbyint(s); }); break;
      case Op::Fract: v = simd::fract(r[in.a]); break;
      case Op::Sqrt: v = simd::sqrt(r[in.a]); break;
      case Op::InverseSqrt: v = Float(1.0f) / simd::sqrt(r[in.a]); break;
      case Op::Exp: v = simd::exp(r[in.a]); break;
      case Op::Exp2: v = simd::exp2(r[in.a]); break;
      case Op::Log: v = simd::log2(r[in.a]) * Float(0.69314718f); break;
      case Op::Log2: v = simd::log2(r[in.a]); break;
      case Op::Pow: v = simd::pow(r[in.a], r[in.b]); break;
      case Op::Sin: v = sinOrCos(r[in.a], false); break;
      case Op::Cos: v = sinOrCos(r[in.a], true); break;
      case Op::Tan: v = simd::map(r[in.a], [](float s) { return std::tan(s); }); break;
      case Op::Asin: v = simd::map(r[in.a], [](float s) { return std::asin(s); }); break;
      case Op::Acos: v = simd::map(r[in.a], [](float s) { return std::acos(s); }); break;
      case Op::Atan: v = simd::map(r[in.a], [](float s) { return std::atan(s); }); break;
      case Op::Atan2: v = map2(r[in.a], r[in.b], [](float y, float x) { return std::atan2(y, x); }); break;
      case Op::Sinh: v = simd::map(r[in.a], [](float s) { return std::sinh(s); }); break;
      case Op::Cosh: v = simd::map(r[in.a], [](float s) { return std::cosh(s); }); break;
      case Op::Tanh: v = simd::map(r[in.a], [](float s) { return std::tanh(s); }); break;
      case Op::Asinh: v = simd::map(r[in.a], [](float s) { return std::asinh(s); }); break;
      case Op::Acosh: v = simd::map(r[in.a], [](float s) { return std::acosh(s); }); break;
      case Op::Atanh: v = simd::map(r[in.a], [](float s) { return std::atanh(s); }); break;
      case Op::IsNan: v = asFloat(simd::isNan(r[in.a])); break;
      case Op::IsInf: v = asFloat(simd::equal(simd::abs(r[in.a]), Float(INFINITY))); break;

      case Op::IAdd: v = asFloat(asInt(r[in.a]) + asInt(r[in.b])); break;
      case Op::ISub: v = asFloat(asInt(r[in.a]) - asInt(r[in.b])); break;
      case Op::IMul: v = asFloat(asInt(r[in.a]) * asInt(r[in.b])); break;
      // Division by zero is undefined in GLSL; it gives 0 here rather than a trap.
      case Op::SDiv:
        v = asFloat(mapInt2(asInt(r[in.a]), asInt(r[in.b]), [](int32_t a, int32_t b) {
          return b == 0 || (b == -1 && a == INT32_MIN) ? 0 : a / b;
        }));
        break;
      case Op::UDiv:
        v = asFloat(mapInt2(asInt(r[in.a]), asInt(r[in.b]),
                            [](int32_t a, int32_t b) { return b == 0 ? 0 : int32_t(uint32_t(a) / uint32_t(b)); }));
        break;
      case Op::SRem:
        v = asFloat(mapInt2(asInt(r[in.a]), asInt(r[in.b]), [](int32_t a, int32_t b) { return b == 0 || b == -1 ? 0 : a % b; }));
        break;
      case Op::SMod:
        v = asFloat(mapInt2(asInt(r[in.a]), asInt(r[in.b]), [](int32_t a, int32_t b) {
          if (b == 0 || b == -1) return 0;
          const int32_t m = a % b;
          return m != 0 && ((m < 0) != (b < 0)) ? m + b : m;
        }));
        break;
      case Op::UMod:
        v = asFloat(mapInt2(asInt(r[in.a]), asInt(r[in.b]),
                            [](int32_t a, int32_t b) { return b == 0 ? 0 : int32_t(uint32_t(a) % uint32_t(b)); }));
        break;
      case Op::INeg: v = asFloat(Int(0) - asInt(r[in.a])); break;
      case Op::SAbs: {
        const Int a = asInt(r[in.a]);
        v = asFloat(simd::select(simd::lessThan(a, Int(0)), Int(0) - a, a));
        break;
      }
      case Op::SSign: {
        const Int a = asInt(r[in.a]);
        v = asFloat(simd::select(simd::greaterThan(a, Int(0)), Int(1), simd::select(simd::lessThan(a, Int(0)), Int(-1), Int(0))));
        break;
      }
      case Op::SMin: v = asFloat(simd::min(asInt(r[in.a]), asInt(r[in.b]))); break;
      case Op::SMax: v = asFloat(simd::max(asInt(r[in.a]), asInt(r[in.b]))); break;
      case Op::UMin: {
        const Int a = asInt(r[in.a]), b = asInt(r[in.b]);
        v = asFloat(simd::select(unsignedLess(b, a), b, a));
        break;
      }
      case Op::UMax: {
        const Int a = asInt(r[in.a]), b = asInt(r[in.b]);
        v = asFloat(simd::select(unsignedLess(a, b), b, a));
        break;
      }
      case Op::SClamp: v = asFloat(simd::min(simd::max(asInt(r[in.a]), asInt(r[in.b])), asInt(r[in.c]))); break;
      case Op::UClamp: {
        Int a = asInt(r[in.a]);
        const Int lo = asInt(r[in.b]), hi = asInt(r[in.c]);
        a = simd::select(unsignedLess(a, lo), lo, a);
        v = asFloat(simd::select(unsignedLess(hi, a), hi, a));
        break;
      }
      case Op::And: v = asFloat(asInt(r[in.a]) & asInt(r[in.b])); break;
      case Op::Or: v = asFloat(asInt(r[in.a]) | asInt(r[in.b])); break;
      case Op::Xor: v = asFloat(asInt(r[in.a]) ^ asInt(r[in.b])); break;
      case Op::Not: v = asFloat(~asInt(r[in.a])); break;
      case Op::Shl:
        v = asFloat(mapInt2(asInt(r[in.a]), asInt(r[in.b]), [](int32_t a, int32_t s) { return int32_t(uint32_t(a) << (s & 31)); }));
        break;
      case Op::ShrA: v = asFloat(mapInt2(asInt(r[in.a]), asInt(r[in.b]), [](int32_t a, int32_t s) { return a >> (s & 31); })); break;
      case Op::ShrL:
        v = asFloat(mapInt2(asInt(r[in.a]), asInt(r[in.b]), [](int32_t a, int32_t s) { return int32_t(uint32_t(a) >> (s & 31)); }));
        break;
      case Op::BitCount:
        v = asFloat(mapInt2(asInt(r[in.a]), Int(0), [](int32_t a, int32_t) { return int32_t(std::popcount(uint32_t(a))); }));
        break;

      case Op::FEq: v = asFloat(simd::equal(r[in.a], r[in.b])); break;
      case Op::FNe: v = asFloat(simd::notEqual(r[in.a], r[in.b]) & ~simd::isNan(r[in.a]) & ~simd::isNan(r[in.b])); break;
      case Op::FUnordNe: v = asFloat(simd::notEqual(r[in.a], r[in.b])); break;
      case Op::FLt: v = asFloat(simd::lessThan(r[in.a], r[in.b])); break;
      case Op::FLe: v = asFloat(simd::lessEqual(r[in.a], r[in.b])); break;
      case Op::FGt: v = asFloat(simd::greaterThan(r[in.a], r[in.b])); break;
      case Op::FGe: v = asFloat(simd::greaterEqual(r[in.a], r[in.b])); break;
      case Op::IEq: v = asFloat(simd::equal(asInt(r[in.a]), asInt(r[in.b]))); break;
      case Op::INe: v = asFloat(simd::notEqual(asInt(r[in.a]), asInt(r[in.b]))); break;
      case Op::SLt: v = asFloat(simd::lessThan(asInt(r[in.a]), asInt(r[in.b]))); break;
      case Op::SLe: v = asFloat(simd::lessEqual(asInt(r[in.a]), asInt(r[in.b]))); break;
      case Op::SGt: v = asFloat(simd::greaterThan(asInt(r[in.a]), asInt(r[in.b]))); break;
      case Op::SGe: v = asFloat(simd::greaterEqual(asInt(r[in.a]), asInt(r[in.b]))); break;
      case Op::ULt: v = asFloat(unsignedLess(asInt(r[in.a]), asInt(r[in.b]))); break;
      case Op::ULe: v = asFloat(~unsignedLess(asInt(r[in.b]), asInt(r[in.a]))); break;
      case Op::UGt: v = asFloat(unsignedLess(asInt(r[in.b]), asInt(r[in.a]))); break;
      case Op::UGe: v = asFloat(~unsignedLess(asInt(r[in.a]), asInt(r[in.b]))); break;
      case Op::Select: v = simd::select(Mask(asInt(r[in.a])), r[in.b], r[in.c]); break;

      case Op::FToS: v = asFloat(simd::toInt(r[in.a])); break;
      case Op::FToU: {
        Int o;
        for (int i = 0; i < simd::kLanes; ++i) {
          const double d = std::clamp(double(r[in.a][i]), 0.0, 4294967295.0);
          o.set(i, int32_t(uint32_t(std::isnan(d) ? 0.0 : d)));
        }
        v = asFloat(o);
        break;
      }
      case Op::SToF: v = simd::toFloat(asInt(r[in.a])); break;
      case Op::UToF: {
        const Int a = asInt(r[in.a]);
        for (int i = 0; i < simd::kLanes; ++i) v.set(i, float(uint32_t(a[i])));
        break;
      }

      case Op::DPdx: v = simd::dFdx(r[in.a]); break;
      case Op::DPdy: v = simd::dFdy(r[in.a]); break;
      case Op::DPdxFine: v = fineDx(r[in.a]); break;
      case Op::DPdyFine: v = fineDy(r[in.a]); break;
      case Op::Fwidth: v = simd::abs(simd::dFdx(r[in.a])) + simd::abs(simd::dFdy(r[in.a])); break;
      case Op::FwidthFine: v = simd::abs(fineDx(r[in.a])) + simd::abs(fineDy(r[in.a])); break;

      case Op::Gather: {
        const Int offset = simd::max(simd::min(asInt(r[in.a]), Int(int32_t(in.c) - 1)), Int(0));
        for (int i = 0; i < simd::kLanes; ++i) v.set(i, r[in.b + uint32_t(offset[i])][i]);
        break;
      }
      case Op::Scatter: {
        const Int offset = simd::max(simd::min(asInt(r[in.a]), Int(int32_t(in.c) - 1)), Int(0));
        const Float value = r[in.dst];
        for (int i = 0; i < simd::kLanes; ++i)
          if (m[i]) r[in.b + uint32_t(offset[i])].set(i, value[i]);
        continue;
      }
      case Op::Texture: {
        const TextureOp& t = x.textureOps[in.b];
        Float result[4];
        runTexture(t, r, slots[t.slot], result);
        for (int i = 0; i < t.resultCount && i < 4; ++i) write(r, t.result[i], result[i], m, full);
        continue;
      }
      case Op::Inverse4: {
        const Reg* list = x.lists.data() + in.a;
        Float out[16];
        for (int lane = 0; lane < simd::kLanes; ++lane) {
          float src[16], dst[16];
          for (int k = 0; k < 16; ++k) src[k] = r[list[k]][lane];
          invert4(src, dst);
          for (int k = 0; k < 16; ++k) out[k].set(lane, dst[k]);
        }
        for (int k = 0; k < 16; ++k) write(r, list[16 + k], out[k], m, full);
        continue;
      }
      case Op::EmitVertex:
        if (sink) sink->emitVertex(r, m);
        continue;
      case Op::EndPrimitive:
        if (sink) sink->endPrimitive(m);
        continue;
      case Op::Barrier:
        if (sink) sink->barrier(r);
        continue;
    }
    write(r, in.dst, v, m, full);
  }
}

void takeEdge(const Executable& x, const Edge& e, Float* r, Mask lanes, std::vector<Mask>& pending) {
  const bool full = simd::all(lanes);
  for (uint32_t k = e.copyBegin; k < e.copyEnd; ++k) {
    const EdgeCopy& c = x.edgeCopies[k];
    write(r, c.dst, r[c.src], lanes, full);
  }
  pending[e.target] |= lanes;
}

}  // namespace

Mask execute(const Executable& x, Float* r, const SlotBinding* slots, Mask initial, StageSink* sink) {
  thread_local std::vector<Mask> pending;
  pending.assign(x.blocks.size(), Mask::none());
  pending[0] = initial;
  Mask killed = Mask::none();
  size_t i = 0;
  while (i < x.blocks.size()) {
    const Mask m = pending[i];
    if (simd::none(m)) {
      ++i;
      continue;
    }
    pending[i] = Mask::none();
    const Block& b = x.blocks[i];
    runBlock(x, b, r, slots, m, sink);
    size_t next = i + 1;
    auto follow = [&](const Edge& e, Mask lanes) {
      if (simd::none(lanes)) return;
      takeEdge(x, e, r, lanes, pending);
      if (e.target <= i) next = std::min<size_t>(next, e.target);
    };
    switch (b.terminator) {
      case Terminator::Branch: follow(b.edges[0], m); break;
      case Terminator::CondBranch: {
        const Mask c(asInt(r[b.condition]));
        follow(b.edges[0], m & c);
        follow(b.edges[1], m & ~c);
        break;
      }
      case Terminator::Switch: {
        const Int selector = asInt(r[b.condition]);
        Mask rest = m;
        for (size_t k = 1; k < b.edges.size(); ++k) {
          const Mask hit = rest & simd::equal(selector, Int(b.edges[k].caseValue));
          follow(b.edges[k], hit);
          rest = rest & ~hit;
        }
        follow(b.edges[0], rest);
        break;
      }
      case Terminator::Kill: killed |= m; break;
      case Terminator::Return: case Terminator::Unreachable: break;
    }
    i = next;
  }
  return killed;
}

}  // namespace glint::glsl
