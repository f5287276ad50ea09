// The interpreter for glint's register form (see execute.h).
//
// Control flow: blocks are in structured order (bodies before merges). Each block has a pending
// lane mask; the scheduler walks the blocks in order and runs every block whose mask is not empty
// with that mask, and its terminator adds the lanes to the masks of its successors (copying phi
// values for exactly those lanes). A back edge to a loop header with lanes on it jumps back, so a
// loop runs until no lane is left in it; lanes that leave wait in the merge block. Writes are
// masked, so a lane's values stay as its own path left them, whatever other lanes run later.
//
// Several 8-lane blocks (a span of fragments) can run at once: every instruction loops over the
// blocks, so the switch dispatch, operand decoding and loop overhead are paid once per span, and
// a CFG block's masks are the n blocks' masks. When every lane of every block is active (uniform
// control flow, the common case) writes store directly, without the mask select.
#include "glsl/execute.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>
#include <vector>

#include "texture/sample_blocks.h"

namespace glint::glsl {
namespace {

using simd::Float;
using simd::Int;
using simd::Mask;

// floor(x) as IEEE 754 defines it (exact for every float; NaN stays NaN, -0 stays -0): one
// vroundps on AVX, the scalar library's floor elsewhere, so both builds agree bit for bit.
inline Float floorExact(Float x) {
#if !defined(GLINT_SIMD_SCALAR) && defined(__AVX__)
  return Float(simd::FloatLanes(__builtin_ia32_roundps256(x.v, 0x9)));  // toward -inf, no exceptions
#else
  return simd::map(x, [](float s) { return std::floor(s); });
#endif
}

// The scalar library's sin / cos for the lanes of `x` outside `inRange`, `fast` for the others.
[[gnu::noinline]] Float sinOrCosLibrary(Float x, Float fast, Mask inRange, bool cosine) {
  const Float library = cosine ? simd::map(x, [](float s) { return std::cos(s); }) : simd::map(x, [](float s) { return std::sin(s); });
  return simd::select(inRange, fast, library);
}

// sin / cos on all lanes at once: x = j pi/2 + r with r in [-pi/4, pi/4] (Cody-Waite: pi/2 in
// three parts whose products with j < 2^16 are exact or nearly so), then Cephes' sinf / cosf
// minimax polynomials on r, chosen and signed by the quadrant j mod 4. Absolute error below
// 1e-7 for |x| <= 8192, growing to about 4e-7 at 65536 (the reduction's third part); lanes
// beyond that (or NaN / inf) take the scalar library's value. Inlined into the Sin / Cos loops
// (a call per block spilled the vector registers); out-of-range lanes are zeroed first, so j
// converts to int without the general conversion's clamps.
[[gnu::always_inline]] inline Float sinOrCos(Float x, bool cosine) {
  const Mask inRange = simd::lessEqual(simd::abs(x), Float(65536.0f));
  const Float xr = simd::select(inRange, x, Float(0.0f));
  const Float j = floorExact(xr * 0.636619772f + 0.5f);
  const Float r = ((xr - j * 1.5703125f) - j * 4.837512969970703125e-4f) - j * 7.54978995489188216e-8f;
  const Float r2 = r * r;
  const Float sinR = r + r * r2 * (Float(-1.6666654611e-1f) + r2 * (Float(8.3321608736e-3f) + r2 * -1.9515295891e-4f));
  const Float cosR = Float(1.0f) - r2 * 0.5f +
                     r2 * r2 * (Float(4.166664568298827e-2f) + r2 * (Float(-1.388731625493765e-3f) + r2 * 2.443315711809948e-5f));
  const Int quadrant = simd::toIntInRange(j) + Int(cosine ? 1 : 0);
  const Mask useCos = simd::equal(quadrant & Int(1), Int(1));
  const Mask negate = simd::equal(quadrant & Int(2), Int(2));
  Float v = simd::select(useCos, cosR, sinR);
  v = simd::select(negate, -v, v);
  if (simd::all(inRange)) [[likely]] return v;
  return sinOrCosLibrary(x, v, inRange, cosine);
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

// Coordinates a lookup takes before projection / reference: an array texture's layer included.
int coordinateCount(TextureType t) {
  switch (t) {
    case TextureType::k1D:
    case TextureType::kBuffer: return 1;
    case TextureType::k2D:
    case TextureType::k1DArray:
    case TextureType::kRect: return 2;
    default: return 3;
  }
}

// Register g of block k in a file laid out [register][block] with `stride` blocks per register.
struct BlockRegs {
  Float* file;
  uint32_t stride, block;
  Float& operator[](Reg g) const { return file[size_t(g) * stride + block]; }
};

void runTexture(const TextureOp& t, const BlockRegs& r, const SlotBinding& b, Float* result) {
  Vec4v out(Float(0.0f), Float(0.0f), Float(0.0f), Float(1.0f));
  const Texture* tex = b.texture;
  const int n = coordinateCount(t.dim);
  if (t.dim == TextureType::kBuffer) {
    // Buffer textures (GL 3.1 section 3.8.1): texelFetch by index and textureSize in texels.
    if (tex && tex->type() == TextureType::kBuffer) {
      if (t.kind == TextureKind::Size)
        out.x = asFloat(Int(int32_t(tex->bufferView().texelCount())));
      else if (t.kind == TextureKind::Fetch && t.coordCount > 0)
        out = fetchBuffer(tex->bufferView(), asInt(r[t.coords[0]]));
    }
    for (int i = 0; i < t.resultCount && i < 4; ++i) result[i] = out[i];
    return;
  }
  if (t.kind == TextureKind::Size) {
    Int w(0), h(0), d(0);
    if (tex) {
      const Int lod = asInt(r[t.lod]);
      for (int i = 0; i < simd::kLanes; ++i) {
        // The shader's lod is any int: add in 64 bits (no signed overflow).
        const int level = int(std::clamp<int64_t>(int64_t(b.sampler.baseLevel) + lod[i], 0, std::max(tex->levelCount() - 1, 0)));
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
      // texelFetch: the texel at integer coordinates of level base + lod, read NEAREST at the
      // texel's centre from that level alone (one sampling per distinct level in the block).
      // Completeness is the texture's with its own sampler state (an incomplete texture, e.g. an
      // integer one with LINEAR filtering, reads (0, 0, 0, 1)).
      const Int lod = asInt(r[t.lod]);
      int level[simd::kLanes];
      for (int i = 0; i < simd::kLanes; ++i) {
        level[i] = int(std::clamp<int64_t>(int64_t(b.sampler.baseLevel) + lod[i], 0, tex->levelCount() - 1));
        const int size[3] = {tex->width(level[i]), tex->height(level[i]), tex->depth(level[i])};
        // Texel centres: normalized, except rectangle coordinates (texels already) and array
        // layers (integers the sampler rounds; out-of-range layers clamp as for texture()).
        for (int k = 0; k < n; ++k) {
          const float texel = float(asInt(c[k])[i]);
          const bool layer = (t.dim == TextureType::k1DArray && k == 1) || (t.dim == TextureType::k2DArray && k == 2);
          c[k].set(i, layer ? texel : t.dim == TextureType::kRect ? texel + 0.5f : (texel + 0.5f) / float(size[k]));
        }
      }
      if (!tex->isComplete(b.sampler)) {
        out = sample(*tex, b.sampler, c);
      } else {
        SamplerState s = b.sampler;
        s.minFilter = s.magFilter = Filter::Nearest;
        s.wrapS = s.wrapT = s.wrapR = Wrap::ClampToEdge;
        const uint32_t all = (1u << simd::kLanes) - 1u;
        uint32_t pending = all;
        while (pending) {
          const int first = std::countr_zero(pending);
          s.baseLevel = level[first];
          uint32_t lanes = 0;
          for (int i = first; i < simd::kLanes; ++i)
            if ((pending >> i & 1u) && level[i] == level[first]) lanes |= 1u << i;
          const Vec4v v = sample(*tex, s, c);
          if (lanes == all) {
            out = v;
          } else {
            for (int i = 0; i < simd::kLanes; ++i)
              if (lanes >> i & 1u)
                for (int k = 0; k < 4; ++k) out[k].set(i, v[k][i]);
          }
          pending &= ~lanes;
        }
      }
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

// Runs the instructions of `block` for blocks [0, n) of the register file, whose lane masks are
// m[0..n). Full: every lane of every block is active, so writes need no mask.
// One: a single block in a one-block file (the vertex, geometry and tessellation stages), so
// the block loops and register strides fold away at compile time.
template <bool Full, bool One>
void runBlock(const Executable& x, const Block& block, Float* r, uint32_t fileStride, uint32_t blocks, const SlotBinding* slots,
              const Mask* m, StageSink* sink) {
  const uint32_t stride = One ? 1u : fileStride, n = One ? 1u : blocks;
  const Instr* code = x.code.data();
  for (uint32_t pc = block.begin; pc < block.end; ++pc) {
    const Instr& in = code[pc];
    const size_t ia = size_t(in.a) * stride, ib = size_t(in.b) * stride, ic = size_t(in.c) * stride;
    auto A = [&](uint32_t k) -> const Float& { return r[ia + k]; };
    auto B = [&](uint32_t k) -> const Float& { return r[ib + k]; };
    auto C = [&](uint32_t k) -> const Float& { return r[ic + k]; };
    // dst = f(k) for every block k; each block's value depends on that block's registers only,
    // so dst may be a source.
    // always_inline: GCC otherwise leaves some of the ~130 instantiations out of line in this
    // large function, and a call per instruction costs what the span saved.
    auto each = [&](auto f) [[gnu::always_inline]] {
      Float* d = r + size_t(in.dst) * stride;
      for (uint32_t k = 0; k < n; ++k) {
        const Float v = f(k);
        d[k] = Full ? v : simd::select(m[k], v, d[k]);
      }
    };
    switch (in.op) {
      case Op::Copy: each([&](uint32_t k) { return A(k); }); break;
      case Op::FAdd: each([&](uint32_t k) { return A(k) + B(k); }); break;
      case Op::FSub: each([&](uint32_t k) { return A(k) - B(k); }); break;
      case Op::FMul: each([&](uint32_t k) { return A(k) * B(k); }); break;
      case Op::FDiv: each([&](uint32_t k) { return A(k) / B(k); }); break;
      case Op::FNeg: each([&](uint32_t k) { return -A(k); }); break;
      case Op::FMod: each([&](uint32_t k) { return A(k) - B(k) * floorExact(A(k) / B(k)); }); break;
      case Op::FRem: each([&](uint32_t k) { return map2(A(k), B(k), [](float a, float b) { return std::fmod(a, b); }); }); break;
      case Op::FFma: each([&](uint32_t k) { return A(k) * B(k) + C(k); }); break;
      case Op::FMulSub: each([&](uint32_t k) { return A(k) * B(k) - C(k); }); break;
      case Op::FSubMul: each([&](uint32_t k) { return C(k) - A(k) * B(k); }); break;
      case Op::FractMul:
        each([&](uint32_t k) {
          const Float p = A(k) * B(k);
          return p - floorExact(p);
        });
        break;
      case Op::FMin: each([&](uint32_t k) { return simd::min(A(k), B(k)); }); break;
      case Op::FMax: each([&](uint32_t k) { return simd::max(A(k), B(k)); }); break;
      case Op::FClamp: each([&](uint32_t k) { return simd::min(simd::max(A(k), B(k)), C(k)); }); break;
      case Op::FMix: each([&](uint32_t k) { return A(k) * (Float(1.0f) - C(k)) + B(k) * C(k); }); break;
      case Op::Step: each([&](uint32_t k) { return simd::select(simd::lessThan(B(k), A(k)), Float(0.0f), Float(1.0f)); }); break;
      case Op::SmoothStep:
        each([&](uint32_t k) {
          const Float t = simd::clamp((C(k) - A(k)) / (B(k) - A(k)), Float(0.0f), Float(1.0f));
          return t * t * (Float(3.0f) - Float(2.0f) * t);
        });
        break;
      case Op::FAbs: each([&](uint32_t k) { return simd::abs(A(k)); }); break;
      case Op::FSign:
        each([&](uint32_t k) { return simd::select(simd::greaterThan(A(k), Float(0.0f)), Float(1.0f),
                         simd::select(simd::lessThan(A(k), Float(0.0f)), Float(-1.0f), Float(0.0f))); });
        break;
      case Op::Floor: each([&](uint32_t k) { return floorExact(A(k)); }); break;
      case Op::Ceil: each([&](uint32_t k) { return simd::ceil(A(k)); }); break;
      case Op::Trunc: each([&](uint32_t k) { return trunc(A(k)); }); break;
      case Op::Round: each([&](uint32_t k) { return simd::map(A(k), [](float s) { return std::round(s); }); }); break;
      case Op::RoundEven: each([&](uint32_t k) { return simd::map(A(k), [](float s) { return std::nearbyint(s); }); }); break;
      case Op::Fract: each([&](uint32_t k) { return A(k) - floorExact(A(k)); }); break;
      case Op::Sqrt: each([&](uint32_t k) { return simd::sqrt(A(k)); }); break;
      case Op::InverseSqrt: each([&](uint32_t k) { return Float(1.0f) / simd::sqrt(A(k)); }); break;
      case Op::Exp: each([&](uint32_t k) { return simd::exp(A(k)); }); break;
      case Op::Exp2: each([&](uint32_t k) { return simd::exp2(A(k)); }); break;
      case Op::Log: each([&](uint32_t k) { return simd::log2(A(k)) * Float(0.69314718f); }); break;
      case Op::Log2: each([&](uint32_t k) { return simd::log2(A(k)); }); break;
      case Op::Pow: each([&](uint32_t k) { return simd::pow(A(k), B(k)); }); break;
      case Op::Sin: each([&](uint32_t k) { return sinOrCos(A(k), false); }); break;
      case Op::Cos: each([&](uint32_t k) { return sinOrCos(A(k), true); }); break;
      case Op::Tan: each([&](uint32_t k) { return simd::map(A(k), [](float s) { return std::tan(s); }); }); break;
      case Op::Asin: each([&](uint32_t k) { return simd::map(A(k), [](float s) { return std::asin(s); }); }); break;
      case Op::Acos: each([&](uint32_t k) { return simd::map(A(k), [](float s) { return std::acos(s); }); }); break;
      case Op::Atan: each([&](uint32_t k) { return simd::map(A(k), [](float s) { return std::atan(s); }); }); break;
      case Op::Atan2: each([&](uint32_t k) { return map2(A(k), B(k), [](float y, float x) { return std::atan2(y, x); }); }); break;
      case Op::Sinh: each([&](uint32_t k) { return simd::map(A(k), [](float s) { return std::sinh(s); }); }); break;
      case Op::Cosh: each([&](uint32_t k) { return simd::map(A(k), [](float s) { return std::cosh(s); }); }); break;
      case Op::Tanh: each([&](uint32_t k) { return simd::map(A(k), [](float s) { return std::tanh(s); }); }); break;
      case Op::Asinh: each([&](uint32_t k) { return simd::map(A(k), [](float s) { return std::asinh(s); }); }); break;
      case Op::Acosh: each([&](uint32_t k) { return simd::map(A(k), [](float s) { return std::acosh(s); }); }); break;
      case Op::Atanh: each([&](uint32_t k) { return simd::map(A(k), [](float s) { return std::atanh(s); }); }); break;
      case Op::IsNan: each([&](uint32_t k) { return asFloat(simd::isNan(A(k))); }); break;
      case Op::IsInf: each([&](uint32_t k) { return asFloat(simd::equal(simd::abs(A(k)), Float(INFINITY))); }); break;

      case Op::IAdd: each([&](uint32_t k) { return asFloat(asInt(A(k)) + asInt(B(k))); }); break;
      case Op::ISub: each([&](uint32_t k) { return asFloat(asInt(A(k)) - asInt(B(k))); }); break;
      case Op::IMul: each([&](uint32_t k) { return asFloat(asInt(A(k)) * asInt(B(k))); }); break;
      // Division by zero is undefined in GLSL; it gives 0 here rather than a trap.
      case Op::SDiv:
        each([&](uint32_t k) { return asFloat(mapInt2(asInt(A(k)), asInt(B(k)), [](int32_t a, int32_t b) {
          return b == 0 || (b == -1 && a == INT32_MIN) ? 0 : a / b;
        })); });
        break;
      case Op::UDiv:
        each([&](uint32_t k) { return asFloat(mapInt2(asInt(A(k)), asInt(B(k)),
                            [](int32_t a, int32_t b) { return b == 0 ? 0 : int32_t(uint32_t(a) / uint32_t(b)); })); });
        break;
      case Op::SRem:
        each([&](uint32_t k) { return asFloat(mapInt2(asInt(A(k)), asInt(B(k)), [](int32_t a, int32_t b) { return b == 0 || b == -1 ? 0 : a % b; })); });
        break;
      case Op::SMod:
        each([&](uint32_t k) { return asFloat(mapInt2(asInt(A(k)), asInt(B(k)), [](int32_t a, int32_t b) {
          if (b == 0 || b == -1) return 0;
          const int32_t m = a % b;
          return m != 0 && ((m < 0) != (b < 0)) ? m + b : m;
        })); });
        break;
      case Op::UMod:
        each([&](uint32_t k) { return asFloat(mapInt2(asInt(A(k)), asInt(B(k)),
                            [](int32_t a, int32_t b) { return b == 0 ? 0 : int32_t(uint32_t(a) % uint32_t(b)); })); });
        break;
      case Op::INeg: each([&](uint32_t k) { return asFloat(Int(0) - asInt(A(k))); }); break;
      case Op::SAbs:
        each([&](uint32_t k) {
          const Int a = asInt(A(k));
          return asFloat(simd::select(simd::lessThan(a, Int(0)), Int(0) - a, a));
        });
        break;
      case Op::SSign:
        each([&](uint32_t k) {
          const Int a = asInt(A(k));
          return asFloat(simd::select(simd::greaterThan(a, Int(0)), Int(1), simd::select(simd::lessThan(a, Int(0)), Int(-1), Int(0))));
        });
        break;
      case Op::SMin: each([&](uint32_t k) { return asFloat(simd::min(asInt(A(k)), asInt(B(k)))); }); break;
      case Op::SMax: each([&](uint32_t k) { return asFloat(simd::max(asInt(A(k)), asInt(B(k)))); }); break;
      case Op::UMin:
        each([&](uint32_t k) {
          const Int a = asInt(A(k)), b = asInt(B(k));
          return asFloat(simd::select(unsignedLess(b, a), b, a));
        });
        break;
      case Op::UMax:
        each([&](uint32_t k) {
          const Int a = asInt(A(k)), b = asInt(B(k));
          return asFloat(simd::select(unsignedLess(a, b), b, a));
        });
        break;
      case Op::SClamp: each([&](uint32_t k) { return asFloat(simd::min(simd::max(asInt(A(k)), asInt(B(k))), asInt(C(k)))); }); break;
      case Op::UClamp:
        each([&](uint32_t k) {
          Int a = asInt(A(k));
          const Int lo = asInt(B(k)), hi = asInt(C(k));
          a = simd::select(unsignedLess(a, lo), lo, a);
          return asFloat(simd::select(unsignedLess(hi, a), hi, a));
        });
        break;
      case Op::And: each([&](uint32_t k) { return asFloat(asInt(A(k)) & asInt(B(k))); }); break;
      case Op::Or: each([&](uint32_t k) { return asFloat(asInt(A(k)) | asInt(B(k))); }); break;
      case Op::Xor: each([&](uint32_t k) { return asFloat(asInt(A(k)) ^ asInt(B(k))); }); break;
      case Op::Not: each([&](uint32_t k) { return asFloat(~asInt(A(k))); }); break;
      case Op::Shl:
        each([&](uint32_t k) { return asFloat(mapInt2(asInt(A(k)), asInt(B(k)), [](int32_t a, int32_t s) { return int32_t(uint32_t(a) << (s & 31)); })); });
        break;
      case Op::ShrA: each([&](uint32_t k) { return asFloat(mapInt2(asInt(A(k)), asInt(B(k)), [](int32_t a, int32_t s) { return a >> (s & 31); })); }); break;
      case Op::ShrL:
        each([&](uint32_t k) { return asFloat(mapInt2(asInt(A(k)), asInt(B(k)), [](int32_t a, int32_t s) { return int32_t(uint32_t(a) >> (s & 31)); })); });
        break;
      case Op::BitCount:
        each([&](uint32_t k) { return asFloat(mapInt2(asInt(A(k)), Int(0), [](int32_t a, int32_t) { return int32_t(std::popcount(uint32_t(a))); })); });
        break;

      case Op::FEq: each([&](uint32_t k) { return asFloat(simd::equal(A(k), B(k))); }); break;
      case Op::FNe: each([&](uint32_t k) { return asFloat(simd::notEqual(A(k), B(k)) & ~simd::isNan(A(k)) & ~simd::isNan(B(k))); }); break;
      case Op::FUnordNe: each([&](uint32_t k) { return asFloat(simd::notEqual(A(k), B(k))); }); break;
      case Op::FLt: each([&](uint32_t k) { return asFloat(simd::lessThan(A(k), B(k))); }); break;
      case Op::FLe: each([&](uint32_t k) { return asFloat(simd::lessEqual(A(k), B(k))); }); break;
      case Op::FGt: each([&](uint32_t k) { return asFloat(simd::greaterThan(A(k), B(k))); }); break;
      case Op::FGe: each([&](uint32_t k) { return asFloat(simd::greaterEqual(A(k), B(k))); }); break;
      case Op::IEq: each([&](uint32_t k) { return asFloat(simd::equal(asInt(A(k)), asInt(B(k)))); }); break;
      case Op::INe: each([&](uint32_t k) { return asFloat(simd::notEqual(asInt(A(k)), asInt(B(k)))); }); break;
      case Op::SLt: each([&](uint32_t k) { return asFloat(simd::lessThan(asInt(A(k)), asInt(B(k)))); }); break;
      case Op::SLe: each([&](uint32_t k) { return asFloat(simd::lessEqual(asInt(A(k)), asInt(B(k)))); }); break;
      case Op::SGt: each([&](uint32_t k) { return asFloat(simd::greaterThan(asInt(A(k)), asInt(B(k)))); }); break;
      case Op::SGe: each([&](uint32_t k) { return asFloat(simd::greaterEqual(asInt(A(k)), asInt(B(k)))); }); break;
      case Op::ULt: each([&](uint32_t k) { return asFloat(unsignedLess(asInt(A(k)), asInt(B(k)))); }); break;
      case Op::ULe: each([&](uint32_t k) { return asFloat(~unsignedLess(asInt(B(k)), asInt(A(k)))); }); break;
      case Op::UGt: each([&](uint32_t k) { return asFloat(unsignedLess(asInt(B(k)), asInt(A(k)))); }); break;
      case Op::UGe: each([&](uint32_t k) { return asFloat(~unsignedLess(asInt(A(k)), asInt(B(k)))); }); break;
      case Op::Select: each([&](uint32_t k) { return simd::select(Mask(asInt(A(k))), B(k), C(k)); }); break;

      case Op::FToS: each([&](uint32_t k) { return asFloat(simd::toInt(A(k))); }); break;
      case Op::FToU:
        each([&](uint32_t k) {
          Int o;
          for (int i = 0; i < simd::kLanes; ++i) {
            const double d = std::clamp(double(A(k)[i]), 0.0, 4294967295.0);
            o.set(i, int32_t(uint32_t(std::isnan(d) ? 0.0 : d)));
          }
          return asFloat(o);
        });
        break;
      case Op::SToF: each([&](uint32_t k) { return simd::toFloat(asInt(A(k))); }); break;
      case Op::UToF:
        each([&](uint32_t k) {
          const Int a = asInt(A(k));
          Float v;
          for (int i = 0; i < simd::kLanes; ++i) v.set(i, float(uint32_t(a[i])));
          return v;
        });
        break;

      case Op::DPdx: each([&](uint32_t k) { return simd::dFdx(A(k)); }); break;
      case Op::DPdy: each([&](uint32_t k) { return simd::dFdy(A(k)); }); break;
      case Op::DPdxFine: each([&](uint32_t k) { return fineDx(A(k)); }); break;
      case Op::DPdyFine: each([&](uint32_t k) { return fineDy(A(k)); }); break;
      case Op::Fwidth: each([&](uint32_t k) { return simd::abs(simd::dFdx(A(k))) + simd::abs(simd::dFdy(A(k))); }); break;
      case Op::FwidthFine: each([&](uint32_t k) { return simd::abs(fineDx(A(k))) + simd::abs(fineDy(A(k))); }); break;

      case Op::Gather: {
        const Float* index = r + size_t(in.a) * stride;
        const int32_t last = int32_t(in.c) - 1;
        // An index the same in every lane of every block (a uniform array indexed by a loop
        // counter, the usual case) copies one register: one test per block, no lane loop.
        const Int first(asInt(index[0])[0]);
        bool uniform = true;
        for (uint32_t k = 0; k < n; ++k) uniform = uniform && simd::all(simd::equal(asInt(index[k]), first));
        if (uniform) {
          const Float* src = r + size_t(in.b + uint32_t(std::clamp(first[0], 0, last))) * stride;
          each([&](uint32_t k) { return src[k]; });
          break;
        }
        each([&](uint32_t k) {
          const Int offset = simd::max(simd::min(asInt(index[k]), Int(last)), Int(0));
          Float v;
          for (int i = 0; i < simd::kLanes; ++i) v.set(i, r[size_t(in.b + uint32_t(offset[i])) * stride + k][i]);
          return v;
        });
        break;
      }
      case Op::Scatter:
        for (uint32_t k = 0; k < n; ++k) {
          const Int offset = simd::max(simd::min(asInt(A(k)), Int(int32_t(in.c) - 1)), Int(0));
          const Float value = r[size_t(in.dst) * stride + k];
          for (int i = 0; i < simd::kLanes; ++i)
            if (Full || m[k][i]) r[size_t(in.b + uint32_t(offset[i])) * stride + k].set(i, value[i]);
        }
        break;
      case Op::Texture: {
        const TextureOp& t = x.textureOps[in.b];
        const SlotBinding& slot = slots[t.slot];
        if (Full && n > 1 && t.kind == TextureKind::Implicit && !t.shadow && !t.projective && t.dref == kNoReg && slot.texture &&
            slot.texture->levelCount() > 0 && slot.texture->type() == t.dim) {
          // A plain texture() over a whole span: one sampleBlocks call, which makes the
          // texture's decisions (completeness, format path, level sizes) once for all blocks and
          // returns exactly what sample() returns for each (SamplePrecision::Exact).
          Vec3v coords[kMaxBlocks];
          Vec4v texels[kMaxBlocks];
          const int dims = std::min(coordinateCount(t.dim), t.coordCount);
          for (uint32_t k = 0; k < n; ++k) {
            coords[k] = Vec3v(Float(0.0f), Float(0.0f), Float(0.0f));
            for (int i = 0; i < dims; ++i) coords[k][i] = r[size_t(t.coords[i]) * stride + k];
          }
          sampleBlocks(*slot.texture, slot.sampler, coords, Float(0.0f), texels, int(n), SamplePrecision::Exact);
          for (int i = 0; i < t.resultCount && i < 4; ++i)
            for (uint32_t k = 0; k < n; ++k) r[size_t(t.result[i]) * stride + k] = texels[k][i];
          break;
        }
        for (uint32_t k = 0; k < n; ++k) {
          // A block with no active lane keeps its registers; skip its (costly) lookups.
          if (!Full && simd::none(m[k])) continue;
          const BlockRegs regs{r, stride, k};
          Float result[4];
          runTexture(t, regs, slots[t.slot], result);
          for (int i = 0; i < t.resultCount && i < 4; ++i)
            regs[t.result[i]] = Full ? result[i] : simd::select(m[k], result[i], regs[t.result[i]]);
        }
        break;
      }
      case Op::Inverse4: {
        const Reg* list = x.lists.data() + in.a;
        for (uint32_t k = 0; k < n; ++k) {
          const BlockRegs regs{r, stride, k};
          Float out[16];
          for (int lane = 0; lane < simd::kLanes; ++lane) {
            float src[16], dst[16];
            for (int e = 0; e < 16; ++e) src[e] = regs[list[e]][lane];
            invert4(src, dst);
            for (int e = 0; e < 16; ++e) out[e].set(lane, dst[e]);
          }
          for (int e = 0; e < 16; ++e) regs[list[16 + e]] = Full ? out[e] : simd::select(m[k], out[e], regs[list[16 + e]]);
        }
        break;
      }
      case Op::Dot: {
        // The operand rows are decoded once per instruction, not once per block, and the usual
        // lengths (2, 3, 4) are unrolled: the general loop reloads the list on every block.
        const Reg* list = x.lists.data() + in.a;
        const uint32_t count = in.b;
        const Float* p[8];
        if (count <= 4)
          for (uint32_t e = 0; e < 2 * count; ++e) p[e] = r + size_t(list[e]) * stride;
        switch (count) {
          case 2: each([&](uint32_t k) { return p[1][k] * p[3][k] + p[0][k] * p[2][k]; }); break;
          case 3: each([&](uint32_t k) { return p[2][k] * p[5][k] + (p[1][k] * p[4][k] + p[0][k] * p[3][k]); }); break;
          case 4:
            each([&](uint32_t k) { return p[3][k] * p[7][k] + (p[2][k] * p[6][k] + (p[1][k] * p[5][k] + p[0][k] * p[4][k])); });
            break;
          default:
            each([&](uint32_t k) {
              Float v = r[size_t(list[0]) * stride + k] * r[size_t(list[count]) * stride + k];
              for (uint32_t e = 1; e < count; ++e) v = r[size_t(list[e]) * stride + k] * r[size_t(list[count + e]) * stride + k] + v;
              return v;
            });
            break;
        }
        break;
      }
      case Op::Normalize: {
        const Reg* list = x.lists.data() + in.a;
        const uint32_t count = in.b;
        if (count == 3) {
          // normalize(vec3), the common case, with the rows decoded once (as Dot above).
          const Float *p0 = r + size_t(list[0]) * stride, *p1 = r + size_t(list[1]) * stride, *p2 = r + size_t(list[2]) * stride;
          Float *d0 = r + size_t(list[3]) * stride, *d1 = r + size_t(list[4]) * stride, *d2 = r + size_t(list[5]) * stride;
          for (uint32_t k = 0; k < n; ++k) {
            const Float a0 = p0[k], a1 = p1[k], a2 = p2[k];
            const Float inv = Float(1.0f) / simd::sqrt(a2 * a2 + (a1 * a1 + a0 * a0));
            const Float o0 = a0 * inv, o1 = a1 * inv, o2 = a2 * inv;
            d0[k] = Full ? o0 : simd::select(m[k], o0, d0[k]);
            d1[k] = Full ? o1 : simd::select(m[k], o1, d1[k]);
            d2[k] = Full ? o2 : simd::select(m[k], o2, d2[k]);
          }
          break;
        }
        for (uint32_t k = 0; k < n; ++k) {
          const BlockRegs regs{r, stride, k};
          Float s = regs[list[0]] * regs[list[0]];
          for (uint32_t e = 1; e < count; ++e) s = regs[list[e]] * regs[list[e]] + s;
          const Float inv = Float(1.0f) / simd::sqrt(s);
          // All sources are read before any result is written: a result may reuse a source.
          Float out[4];
          for (uint32_t e = 0; e < count; ++e) out[e] = regs[list[e]] * inv;
          for (uint32_t e = 0; e < count; ++e) {
            Float& d = regs[list[count + e]];
            d = Full ? out[e] : simd::select(m[k], out[e], d);
          }
        }
        break;
      }
      // The geometry and tessellation control stages run one block (n == 1).
      case Op::EmitVertex:
        if (sink) sink->emitVertex(r, m[0]);
        break;
      case Op::EndPrimitive:
        if (sink) sink->endPrimitive(m[0]);
        break;
      case Op::Barrier:
        if (sink) sink->barrier(r);
        break;
    }
  }
}

// d[k] = s[k] for the n blocks of a register: an inline copy (a phi copy is 16 blocks at most;
// the library memmove GCC would turn the loop into costs more than the copy).
[[gnu::optimize("no-tree-loop-distribute-patterns")]] inline void copyBlocks(Float* d, const Float* s, uint32_t n) {
  for (uint32_t k = 0; k < n; ++k) d[k] = s[k];
}

}  // namespace

// What is pending at a CFG block: nothing, every lane of every block (uniform control flow, no
// masks stored), or the per-block masks in `pending`.
enum class Pending : uint8_t { None, Full, Partial };

void execute(const Executable& x, Float* r, uint32_t stride, uint32_t n, const SlotBinding* slots, const Mask* initial,
             Mask* killed, StageSink* sink) {
  // pending[i * n + k]: the lanes of block k waiting to run CFG block i (when state[i] is Partial).
  // Straight-line code (one CFG block: most vertex shaders, simple fragment shaders) with every
  // lane active needs no scheduling.
  if (x.blocks.size() == 1 && std::all_of(initial, initial + n, [](Mask lanes) { return simd::all(lanes); })) {
    const Block& b = x.blocks[0];
    if (n == 1 && stride == 1) runBlock<true, true>(x, b, r, stride, n, slots, initial, sink);
    else runBlock<true, false>(x, b, r, stride, n, slots, initial, sink);
    for (uint32_t k = 0; k < n; ++k) killed[k] = b.terminator == Terminator::Kill ? initial[k] : Mask::none();
    return;
  }
  // One thread_local (each costs a __tls_get_addr call in the shared library).
  struct Scratch {
    std::vector<Mask> pending;
    std::vector<Pending> state;
  };
  thread_local Scratch scratch;
  std::vector<Mask>& pending = scratch.pending;
  std::vector<Pending>& state = scratch.state;
  pending.resize(x.blocks.size() * n);
  state.assign(x.blocks.size(), Pending::None);
  bool initialFull = true;
  for (uint32_t k = 0; k < n; ++k) {
    pending[k] = initial[k];
    killed[k] = Mask::none();
    initialFull = initialFull && simd::all(initial[k]);
  }
  state[0] = initialFull ? Pending::Full : Pending::Partial;
  Mask m[kMaxBlocks], lanes[kMaxBlocks];
  size_t i = 0;
  while (i < x.blocks.size()) {
    const Pending here = state[i];
    state[i] = Pending::None;
    if (here == Pending::None) {
      ++i;
      continue;
    }
    bool full = here == Pending::Full;
    if (full) {
      std::fill_n(m, n, Mask::all());
    } else {
      const Mask* p = pending.data() + i * n;
      bool any = false;
      full = true;
      for (uint32_t k = 0; k < n; ++k) {
        m[k] = p[k];
        any = any || simd::any(m[k]);
        full = full && simd::all(m[k]);
      }
      if (!any) {
        ++i;
        continue;
      }
    }
    const Block& b = x.blocks[i];
    const bool one = n == 1 && stride == 1;
    if (full) one ? runBlock<true, true>(x, b, r, stride, n, slots, m, sink) : runBlock<true, false>(x, b, r, stride, n, slots, m, sink);
    else one ? runBlock<false, true>(x, b, r, stride, n, slots, m, sink) : runBlock<false, false>(x, b, r, stride, n, slots, m, sink);
    size_t next = i + 1;
    // Sends lanes[0..n) along e (all lanes of all blocks when `all`): phi copies for exactly
    // those lanes, then into the target's pending lanes.
    auto follow = [&](const Edge& e, bool all) {
      if (!all) {
        bool taken = false;
        all = true;
        for (uint32_t k = 0; k < n; ++k) {
          taken = taken || simd::any(lanes[k]);
          all = all && simd::all(lanes[k]);
        }
        if (!taken) return;
      }
      for (uint32_t c = e.copyBegin; c < e.copyEnd; ++c) {
        const EdgeCopy& copy = x.edgeCopies[c];
        Float* d = r + size_t(copy.dst) * stride;
        const Float* s = r + size_t(copy.src) * stride;
        if (all) copyBlocks(d, s, n);
        else for (uint32_t k = 0; k < n; ++k) d[k] = simd::select(lanes[k], s[k], d[k]);
      }
      Pending& target = state[e.target];
      Mask* t = pending.data() + size_t(e.target) * n;
      if (all || target == Pending::Full) {
        target = Pending::Full;
      } else if (target == Pending::None) {
        std::copy_n(lanes, n, t);
        target = Pending::Partial;
      } else {
        for (uint32_t k = 0; k < n; ++k) t[k] |= lanes[k];
      }
      if (e.target <= i) next = std::min<size_t>(next, e.target);
    };
    switch (b.terminator) {
      case Terminator::Branch:
        std::copy_n(m, n, lanes);
        follow(b.edges[0], full);
        break;
      case Terminator::CondBranch: {
        const Float* c = r + size_t(b.condition) * stride;
        // A condition the same in every running lane sends all of them one way. The lanes are
        // reduced across blocks first, so the span pays two lane tests, not two per block.
        Mask taken = Mask::none(), stay = Mask::none();
        for (uint32_t k = 0; k < n; ++k) {
          const Mask ck(asInt(c[k]));
          lanes[k] = m[k] & ck;
          taken |= lanes[k];
          stay |= m[k] & ~ck;
        }
        const bool allTrue = simd::none(stay), allFalse = simd::none(taken);
        if (!allFalse) follow(b.edges[0], full && allTrue);
        if (!allTrue) {
          for (uint32_t k = 0; k < n; ++k) lanes[k] = m[k] & ~Mask(asInt(c[k]));
          follow(b.edges[1], full && allFalse);
        }
        break;
      }
      case Terminator::Switch: {
        const Float* selector = r + size_t(b.condition) * stride;
        for (size_t e = 1; e < b.edges.size(); ++e) {
          for (uint32_t k = 0; k < n; ++k) {
            lanes[k] = m[k] & simd::equal(asInt(selector[k]), Int(b.edges[e].caseValue));
            m[k] = m[k] & ~lanes[k];
          }
          follow(b.edges[e], false);
        }
        std::copy_n(m, n, lanes);
        follow(b.edges[0], false);
        break;
      }
      case Terminator::Kill:
        for (uint32_t k = 0; k < n; ++k) killed[k] |= m[k];
        break;
      case Terminator::Return: case Terminator::Unreachable: break;
    }
    i = next;
  }
}

Mask execute(const Executable& x, Float* r, const SlotBinding* slots, Mask initial, StageSink* sink) {
  Mask killed;
  execute(x, r, 1, 1, slots, &initial, &killed, sink);
  return killed;
}

}  // namespace glint::glsl
