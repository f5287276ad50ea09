// glint's SIMD layer: fixed-width lanes of float and int32 that every inner loop of the pipeline
// and every shader is written against, once. Two backends share one interface:
//  - native: GCC/Clang vector extensions; the compiler maps them to AVX2/FMA or SSE as the build's
//    ISA flags allow (see glint_isa in CMakeLists.txt), with no intrinsics anywhere in glint;
//  - scalar (GLINT_SIMD_SCALAR): plain arrays and loops, the reference the tests also run.
// Lanes are laid out as two 2x2 fragment quads side by side (see kQuadLane below), so derivatives
// are differences between lanes of the same quad.
#pragma once

#include <cmath>
#include <cstdint>
#include <cstring>
#if !defined(GLINT_SIMD_SCALAR) && defined(__AVX2__)
#include <immintrin.h>
#endif

namespace glint::simd {

inline constexpr int kLanes = 8;  // the broadcast initialisers below spell out 8 lanes

#if defined(GLINT_SIMD_SCALAR)
struct FloatLanes {
  float a[kLanes];
};
struct IntLanes {
  int32_t a[kLanes];
};
#define GLINT_LANEWISE(expr) \
  for (int i = 0; i < kLanes; ++i) expr
#else
typedef float FloatLanes __attribute__((vector_size(kLanes * 4)));
typedef int32_t IntLanes __attribute__((vector_size(kLanes * 4)));
#endif

struct Mask;

// Eight float lanes.
struct Float {
  FloatLanes v;

  Float() = default;
  Float(float s) {  // NOLINT: broadcasting a scalar is the common case in shader code.
#if defined(GLINT_SIMD_SCALAR)
    GLINT_LANEWISE(v.a[i] = s);
#else
    v = FloatLanes{s, s, s, s, s, s, s, s};  // one broadcast instruction
#endif
  }
  explicit Float(FloatLanes lanes) : v(lanes) {}

  static Float load(const float* p) {
    Float r;
    std::memcpy(&r.v, p, sizeof r.v);
    return r;
  }
  void store(float* p) const { std::memcpy(p, &v, sizeof v); }
  static Float iota() {
    Float r;
    for (int i = 0; i < kLanes; ++i) r.set(i, float(i));
    return r;
  }

#if defined(GLINT_SIMD_SCALAR)
  float operator[](int i) const { return v.a[i]; }
  void set(int i, float s) { v.a[i] = s; }
#else
  float operator[](int i) const { return v[i]; }
  void set(int i, float s) { v[i] = s; }
#endif

  Float& operator+=(Float o) { return *this = *this + o; }
  Float& operator-=(Float o) { return *this = *this - o; }
  Float& operator*=(Float o) { return *this = *this * o; }
  Float& operator/=(Float o) { return *this = *this / o; }

#if defined(GLINT_SIMD_SCALAR)
#define GLINT_FLOAT_OP(op)                                  \
  friend Float operator op(Float x, Float y) {             \
    Float r;                                                \
    GLINT_LANEWISE(r.v.a[i] = x.v.a[i] op y.v.a[i]);        \
    return r;                                               \
  }
  GLINT_FLOAT_OP(+) GLINT_FLOAT_OP(-) GLINT_FLOAT_OP(*) GLINT_FLOAT_OP(/)
#undef GLINT_FLOAT_OP
  friend Float operator-(Float x) {
    Float r;
    GLINT_LANEWISE(r.v.a[i] = -x.v.a[i]);
    return r;
  }
#else
  friend Float operator+(Float x, Float y) { return Float(x.v + y.v); }
  friend Float operator-(Float x, Float y) { return Float(x.v - y.v); }
  friend Float operator*(Float x, Float y) { return Float(x.v * y.v); }
  friend Float operator/(Float x, Float y) { return Float(x.v / y.v); }
  friend Float operator-(Float x) { return Float(-x.v); }
#endif
};

// Eight int32 lanes.
struct Int {
  IntLanes v;

  Int() = default;
  Int(int32_t s) {  // NOLINT: broadcast.
#if defined(GLINT_SIMD_SCALAR)
    GLINT_LANEWISE(v.a[i] = s);
#else
    v = IntLanes{s, s, s, s, s, s, s, s};
#endif
  }
  explicit Int(IntLanes lanes) : v(lanes) {}

  static Int load(const int32_t* p) {
    Int r;
    std::memcpy(&r.v, p, sizeof r.v);
    return r;
  }
  void store(int32_t* p) const { std::memcpy(p, &v, sizeof v); }
  static Int iota() {
    Int r;
    for (int i = 0; i < kLanes; ++i) r.set(i, i);
    return r;
  }

#if defined(GLINT_SIMD_SCALAR)
  int32_t operator[](int i) const { return v.a[i]; }
  void set(int i, int32_t s) { v.a[i] = s; }
#define GLINT_INT_OP(op)                             \
  friend Int operator op(Int x, Int y) {             \
    Int r;                                           \
    GLINT_LANEWISE(r.v.a[i] = x.v.a[i] op y.v.a[i]); \
    return r;                                        \
  }
  GLINT_INT_OP(+) GLINT_INT_OP(-) GLINT_INT_OP(*) GLINT_INT_OP(&) GLINT_INT_OP(|) GLINT_INT_OP(^)
#undef GLINT_INT_OP
  friend Int operator<<(Int x, int s) {
    Int r;
    GLINT_LANEWISE(r.v.a[i] = int32_t(uint32_t(x.v.a[i]) << s));
    return r;
  }
  friend Int operator>>(Int x, int s) {
    Int r;
    GLINT_LANEWISE(r.v.a[i] = x.v.a[i] >> s);
    return r;
  }
  friend Int operator~(Int x) {
    Int r;
    GLINT_LANEWISE(r.v.a[i] = ~x.v.a[i]);
    return r;
  }
#else
  int32_t operator[](int i) const { return v[i]; }
  void set(int i, int32_t s) { v[i] = s; }
  friend Int operator+(Int x, Int y) { return Int(x.v + y.v); }
  friend Int operator-(Int x, Int y) { return Int(x.v - y.v); }
  friend Int operator*(Int x, Int y) { return Int(x.v * y.v); }
  friend Int operator&(Int x, Int y) { return Int(x.v & y.v); }
  friend Int operator|(Int x, Int y) { return Int(x.v | y.v); }
  friend Int operator^(Int x, Int y) { return Int(x.v ^ y.v); }
  friend Int operator<<(Int x, int s) { return Int(x.v << s); }
  friend Int operator>>(Int x, int s) { return Int(x.v >> s); }
  friend Int operator~(Int x) { return Int(~x.v); }
#endif
};

// A per-lane boolean: all ones (true) or all zeros (false) in each lane.
struct Mask {
  Int bits;

  Mask() = default;
  explicit Mask(Int b) : bits(b) {}
  static Mask all() { return Mask(Int(-1)); }
  static Mask none() { return Mask(Int(0)); }
  // Lanes [0, count) set.
  static Mask firstLanes(int count) {
    Mask m;
    for (int i = 0; i < kLanes; ++i) m.bits.set(i, i < count ? -1 : 0);
    return m;
  }
  static Mask fromBits(uint32_t laneBits) {
    // Lane i keeps bit i (0 or 2^i); (x | -x) >> 31 turns any non-zero x into all ones.
    Int pow2;
    for (int i = 0; i < kLanes; ++i) pow2.set(i, 1 << i);
    Int x = Int(int32_t(laneBits)) & pow2;
    return Mask((x | (Int(0) - x)) >> 31);
  }
  bool operator[](int i) const { return bits[i] != 0; }

  friend Mask operator&(Mask a, Mask b) { return Mask(a.bits & b.bits); }
  friend Mask operator|(Mask a, Mask b) { return Mask(a.bits | b.bits); }
  friend Mask operator^(Mask a, Mask b) { return Mask(a.bits ^ b.bits); }
  friend Mask operator~(Mask a) { return Mask(~a.bits); }
  Mask& operator&=(Mask o) { return *this = *this & o; }
  Mask& operator|=(Mask o) { return *this = *this | o; }
};

// One bit per lane, lane 0 in bit 0.
inline uint32_t laneBits(Mask m) {
#if !defined(GLINT_SIMD_SCALAR) && defined(__AVX__)
  // The sign bit of every lane: one instruction (masks are all ones or all zeros per lane).
  typedef float F8 __attribute__((vector_size(32)));
  return uint32_t(__builtin_ia32_movmskps256(F8(m.bits.v)));
#else
  uint32_t r = 0;
  for (int i = 0; i < kLanes; ++i) r |= uint32_t(m.bits[i] != 0) << i;
  return r;
#endif
}
inline bool any(Mask m) { return laneBits(m) != 0; }
inline bool all(Mask m) { return laneBits(m) == (1u << kLanes) - 1; }
inline bool none(Mask m) { return laneBits(m) == 0; }

#if defined(GLINT_SIMD_SCALAR)
#define GLINT_COMPARE(name, T, op)                                   \
  inline Mask name(T x, T y) {                                       \
    Mask m;                                                          \
    GLINT_LANEWISE(m.bits.v.a[i] = x.v.a[i] op y.v.a[i] ? -1 : 0);   \
    return m;                                                        \
  }
#else
#define GLINT_COMPARE(name, T, op) \
  inline Mask name(T x, T y) { return Mask(Int(IntLanes(x.v op y.v))); }
#endif
GLINT_COMPARE(lessThan, Float, <)
GLINT_COMPARE(lessEqual, Float, <=)
GLINT_COMPARE(greaterThan, Float, >)
GLINT_COMPARE(greaterEqual, Float, >=)
GLINT_COMPARE(equal, Float, ==)
GLINT_COMPARE(notEqual, Float, !=)
GLINT_COMPARE(lessThan, Int, <)
GLINT_COMPARE(lessEqual, Int, <=)
GLINT_COMPARE(greaterThan, Int, >)
GLINT_COMPARE(greaterEqual, Int, >=)
GLINT_COMPARE(equal, Int, ==)
GLINT_COMPARE(notEqual, Int, !=)
#undef GLINT_COMPARE

inline Mask isNan(Float x) { return notEqual(x, x); }

// select(m, a, b): a where m is set, b elsewhere.
inline Float select(Mask m, Float a, Float b) {
#if defined(GLINT_SIMD_SCALAR)
  Float r;
  GLINT_LANEWISE(r.v.a[i] = m.bits.v.a[i] ? a.v.a[i] : b.v.a[i]);
  return r;
#else
  return Float(m.bits.v ? a.v : b.v);
#endif
}
inline Int select(Mask m, Int a, Int b) {
#if defined(GLINT_SIMD_SCALAR)
  Int r;
  GLINT_LANEWISE(r.v.a[i] = m.bits.v.a[i] ? a.v.a[i] : b.v.a[i]);
  return r;
#else
  return Int(m.bits.v ? a.v : b.v);
#endif
}
inline Mask select(Mask m, Mask a, Mask b) { return Mask(select(m, a.bits, b.bits)); }

inline Float min(Float a, Float b) { return select(lessThan(b, a), b, a); }
inline Float max(Float a, Float b) { return select(greaterThan(b, a), b, a); }
inline Int min(Int a, Int b) { return select(lessThan(b, a), b, a); }
inline Int max(Int a, Int b) { return select(greaterThan(b, a), b, a); }
// clamp maps NaN to lo, so clamped values are always safe to convert.
inline Float clamp(Float x, Float lo, Float hi) {
  Float r = select(greaterThan(x, lo), x, lo);
  return select(lessThan(r, hi), r, hi);
}
inline Float abs(Float x) { return select(lessThan(x, Float(0.0f)), -x, x); }
inline Float fma(Float a, Float b, Float c) { return a * b + c; }

// Conversions. toIntInRange is for values the caller knows are finite and within int32 range
// (e.g. clamped colours): one conversion instruction, truncating toward zero.
inline Int toIntInRange(Float x) {
#if defined(GLINT_SIMD_SCALAR)
  Int r;
  GLINT_LANEWISE(r.v.a[i] = int32_t(x.v.a[i]));
  return r;
#else
  return Int(__builtin_convertvector(x.v, IntLanes));
#endif
}
// toInt truncates toward zero (C semantics) for any input: NaN becomes 0 and out-of-range lanes
// are clamped first, so no lane ever hits undefined behaviour.
inline Int toInt(Float x) {
  x = select(isNan(x), Float(0.0f), x);
  return toIntInRange(clamp(x, Float(-2147483520.0f), Float(2147483520.0f)));
}
inline Float toFloat(Int x) {
#if defined(GLINT_SIMD_SCALAR)
  Float r;
  GLINT_LANEWISE(r.v.a[i] = float(x.v.a[i]));
  return r;
#else
  return Float(__builtin_convertvector(x.v, FloatLanes));
#endif
}
inline Int bitcastToInt(Float x) {
  Int r;
  std::memcpy(&r.v, &x.v, sizeof r.v);
  return r;
}
// Rounds to the nearest integer, ties to even (as the FPU's default mode and llvmpipe's unorm
// conversions do: 76.5 -> 76, 77.5 -> 78), for 0 <= x < 2^22 (e.g. a clamped colour times 255):
// adding 1.5 * 2^23 leaves round(x) in the low mantissa bits of the sum.
inline Int roundToIntSmallNonNegative(Float x) {
  return bitcastToInt(x + Float(12582912.0f)) - Int(0x4B400000);
}
inline Float bitcastToFloat(Int x) {
  Float r;
  std::memcpy(&r.v, &x.v, sizeof r.v);
  return r;
}

// Lane-wise math through the scalar library: exact, and only on the paths that need it.
template <class F>
inline Float map(Float x, F f) {
  Float r;
  for (int i = 0; i < kLanes; ++i) r.set(i, f(x[i]));
  return r;
}
inline Float floor(Float x) {
  Float t = toFloat(toInt(x));
  Float r = select(greaterThan(t, x), t - 1.0f, t);
  // Beyond 2^23 every float is already an integer.
  return select(greaterEqual(abs(x), Float(8388608.0f)), x, r);
}
inline Float ceil(Float x) { return -floor(-x); }
inline Float fract(Float x) { return x - floor(x); }
inline Float sqrt(Float x) {
#if !defined(GLINT_SIMD_SCALAR) && defined(__AVX__)
  static_assert(kLanes == 8, "the AVX path assumes 8 lanes");
  return Float(FloatLanes(__builtin_ia32_sqrtps256(x.v)));
#else
  return map(x, [](float s) { return std::sqrt(s); });
#endif
}
inline Float rsqrt(Float x) { return Float(1.0f) / sqrt(x); }

// exp2 and log2 by range reduction and short polynomials: relative error below 3e-6 (exp2) and
// absolute error below 1e-6 (log2), computed identically on every backend.
inline Float exp2(Float x) {
  x = clamp(x, Float(-126.0f), Float(126.0f));
  const Float xi = floor(x + 0.5f);
  const Float f = x - xi;  // [-0.5, 0.5]
  // 2^f = e^(f ln 2), Taylor series to degree 6.
  const Float t = f * 0.69314718f;
  Float p = Float(1.0f / 720.0f);
  p = p * t + (1.0f / 120.0f);
  p = p * t + (1.0f / 24.0f);
  p = p * t + (1.0f / 6.0f);
  p = p * t + 0.5f;
  p = p * t + 1.0f;
  p = p * t + 1.0f;
  const Float scale = bitcastToFloat((toInt(xi) + Int(127)) << 23);
  return p * scale;
}
inline Float log2(Float x) {
  // x = m 2^e with m in [sqrt(1/2), sqrt(2)); log2(m) = 2 atanh(s) / ln 2, s = (m - 1) / (m + 1).
  const Int bits = bitcastToInt(x);
  Int e = ((bits >> 23) & Int(0xff)) - Int(127);
  Float m = bitcastToFloat((bits & Int(0x7fffff)) | Int(0x3f800000));
  const Mask big = greaterThan(m, Float(1.41421356f));
  m = select(big, m * 0.5f, m);
  e = select(big, e + Int(1), e);
  const Float s = (m - 1.0f) / (m + 1.0f);
  const Float s2 = s * s;
  Float p = Float(1.0f / 9.0f);
  p = p * s2 + (1.0f / 7.0f);
  p = p * s2 + (1.0f / 5.0f);
  p = p * s2 + (1.0f / 3.0f);
  p = p * s2 + 1.0f;
  Float r = toFloat(e) + s * p * 2.88539008f;  // 2 / ln 2
  // log2(0) = -inf, log2(negative or NaN) = NaN, log2(inf) = inf, as the scalar library does.
  r = select(equal(x, Float(0.0f)), Float(-INFINITY), r);
  r = select(lessThan(x, Float(0.0f)) | isNan(x), Float(NAN), r);
  r = select(equal(x, Float(INFINITY)), Float(INFINITY), r);
  return r;
}
inline Float exp(Float x) { return exp2(x * 1.44269504f); }
// x^y for x >= 0 (the only case lighting and blending need): 0^y = 0 for y > 0, x^0 = 1.
inline Float pow(Float x, Float y) {
  Float r = exp2(y * log2(max(x, Float(1e-30f))));
  r = select(lessEqual(x, Float(0.0f)), Float(0.0f), r);
  return select(equal(y, Float(0.0f)), Float(1.0f), r);
}
inline Float sin(Float x) { return map(x, [](float s) { return std::sin(s); }); }
inline Float cos(Float x) { return map(x, [](float s) { return std::cos(s); }); }

// Eight int64 lanes: only what exact edge functions need (add, and the sign test).
struct Int64 {
#if defined(GLINT_SIMD_SCALAR)
  struct Lanes {
    int64_t a[kLanes];
  } v;
#else
  typedef int64_t Lanes __attribute__((vector_size(kLanes * 8)));
  Lanes v;
#endif
  Int64() = default;
  Int64(int64_t s) {  // NOLINT: broadcast.
    for (int i = 0; i < kLanes; ++i) set(i, s);
  }
#if defined(GLINT_SIMD_SCALAR)
  int64_t operator[](int i) const { return v.a[i]; }
  void set(int i, int64_t s) { v.a[i] = s; }
  friend Int64 operator+(Int64 x, Int64 y) {
    Int64 r;
    for (int i = 0; i < kLanes; ++i) r.v.a[i] = x.v.a[i] + y.v.a[i];
    return r;
  }
#else
  int64_t operator[](int i) const { return v[i]; }
  void set(int i, int64_t s) { v[i] = s; }
  friend Int64 operator+(Int64 x, Int64 y) {
    Int64 r;
    r.v = x.v + y.v;
    return r;
  }
#endif
};

// Lanes where x >= 0.
inline Mask nonNegative(Int64 x) {
#if defined(GLINT_SIMD_SCALAR)
  Mask m;
  for (int i = 0; i < kLanes; ++i) m.bits.set(i, x.v.a[i] >= 0 ? -1 : 0);
  return m;
#else
  auto wide = x.v >= 0;  // int64 lanes of 0 / -1
  return Mask(Int(__builtin_convertvector(wide, IntLanes)));
#endif
}

// Lane order of one 8-lane block: two 2x2 quads side by side, 4 pixels wide and 2 tall.
//   lane:  0 1 | 4 5      x offset of lane i: kLaneX[i], y offset kLaneY[i]
//          2 3 | 6 7
inline constexpr int kBlockWidth = 4;
inline constexpr int kBlockHeight = 2;
inline constexpr int kLaneX[kLanes] = {0, 1, 0, 1, 2, 3, 2, 3};
inline constexpr int kLaneY[kLanes] = {0, 0, 1, 1, 0, 0, 1, 1};

// A block's 8 values of 32 bits from two rows of 4 (row0 = y, row1 = y + 1) into lane order, and
// back: the framebuffer side of every per-fragment operation.
inline Int loadBlockRows(const void* row0, const void* row1) {
#if defined(GLINT_SIMD_SCALAR)
  int32_t a[4], b[4];
  std::memcpy(a, row0, 16);
  std::memcpy(b, row1, 16);
  Int r;
  for (int i = 0; i < kLanes; ++i) r.set(i, kLaneY[i] ? b[kLaneX[i]] : a[kLaneX[i]]);
  return r;
#else
  typedef int32_t Half __attribute__((vector_size(16)));
  Half a, b;
  std::memcpy(&a, row0, 16);
  std::memcpy(&b, row1, 16);
  return Int(IntLanes(__builtin_shufflevector(a, b, 0, 1, 4, 5, 2, 3, 6, 7)));
#endif
}
inline void storeBlockRows(void* row0, void* row1, Int v) {
#if defined(GLINT_SIMD_SCALAR)
  int32_t a[4], b[4];
  for (int i = 0; i < kLanes; ++i) (kLaneY[i] ? b : a)[kLaneX[i]] = v[i];
  std::memcpy(row0, a, 16);
  std::memcpy(row1, b, 16);
#else
  auto a = __builtin_shufflevector(v.v, v.v, 0, 1, 4, 5);
  auto b = __builtin_shufflevector(v.v, v.v, 2, 3, 6, 7);
  std::memcpy(row0, &a, 16);
  std::memcpy(row1, &b, 16);
#endif
}

// Eight 32-bit loads: lane i reads (lo or hi)[index[i]], lanes 0-3 (the block's first quad) from
// lo and lanes 4-7 from hi, so the two quads of a block may read different arrays (texture mip
// levels). Every index must be valid for its array. With AVX2 this is vpgatherdd, measured
// faster than eight scalar loads for texture sampling (bench/stages/texture_bench.cpp).
inline Int gather(const int32_t* lo, const int32_t* hi, Int index) {
#if !defined(GLINT_SIMD_SCALAR) && defined(__AVX2__)
  // The <immintrin.h> intrinsics, not the compiler builtins: GCC and clang spell those differently.
  if (lo == hi) return Int(IntLanes(_mm256_i32gather_epi32(lo, __m256i(index.v), 4)));
  typedef int32_t Half __attribute__((vector_size(16)));
  const Half a = Half(_mm_i32gather_epi32(lo, __m128i(__builtin_shufflevector(index.v, index.v, 0, 1, 2, 3)), 4));
  const Half b = Half(_mm_i32gather_epi32(hi, __m128i(__builtin_shufflevector(index.v, index.v, 4, 5, 6, 7)), 4));
  return Int(IntLanes(__builtin_shufflevector(a, b, 0, 1, 2, 3, 4, 5, 6, 7)));
#else
  Int r;
  for (int i = 0; i < kLanes; ++i) {
    int32_t x;
    std::memcpy(&x, (i < kLanes / 2 ? lo : hi) + index[i], 4);
    r.set(i, x);
  }
  return r;
#endif
}

// Screen-space derivatives within each 2x2 quad (GL "coarse" derivatives: one value per quad, the
// difference along the quad's top row for x and its left column for y).
inline Float dFdx(Float v) {
  Float r;
  for (int q = 0; q < kLanes; q += 4) {
    float d = v[q + 1] - v[q];
    for (int i = 0; i < 4; ++i) r.set(q + i, d);
  }
  return r;
}
inline Float dFdy(Float v) {
  Float r;
  for (int q = 0; q < kLanes; q += 4) {
    float d = v[q + 2] - v[q];
    for (int i = 0; i < 4; ++i) r.set(q + i, d);
  }
  return r;
}

#undef GLINT_LANEWISE

}  // namespace glint::simd
