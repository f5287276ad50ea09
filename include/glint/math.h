// Vectors and matrices with GL conventions (column vectors, column-major storage, right-handed
// eye space looking down -z). One template serves both scalars (T = float) at the API and SIMD
// lanes (T = simd::Float) inside shaders, so a shader reads like the textbook formula.
#pragma once

#include <cmath>
#include <type_traits>

#include "glint/simd.h"

namespace glint {

// Scalar counterparts of the simd:: functions, so templates call sqrt/min/max/clamp unqualified.
namespace scalar {
inline float min(float a, float b) { return a < b ? a : b; }
inline float max(float a, float b) { return a > b ? a : b; }
inline float clamp(float x, float lo, float hi) { return min(max(x, lo), hi); }
inline float sqrt(float x) { return std::sqrt(x); }
inline float abs(float x) { return std::fabs(x); }
inline float pow(float x, float y) { return std::pow(x, y); }
inline float floor(float x) { return std::floor(x); }
}  // namespace scalar
using scalar::abs;
using scalar::clamp;
using scalar::floor;
using scalar::max;
using scalar::min;
using scalar::pow;
using scalar::sqrt;
using simd::abs;
using simd::clamp;
using simd::floor;
using simd::max;
using simd::min;
using simd::pow;
using simd::sqrt;

template <class T>
struct TVec2 {
  T x, y;
  TVec2() = default;
  constexpr TVec2(T x_, T y_) : x(x_), y(y_) {}
  explicit constexpr TVec2(T s) : x(s), y(s) {}
  T& operator[](int i) { return (&x)[i]; }
  const T& operator[](int i) const { return (&x)[i]; }
};

template <class T>
struct TVec3 {
  T x, y, z;
  TVec3() = default;
  constexpr TVec3(T x_, T y_, T z_) : x(x_), y(y_), z(z_) {}
  explicit constexpr TVec3(T s) : x(s), y(s), z(s) {}
  T& operator[](int i) { return (&x)[i]; }
  const T& operator[](int i) const { return (&x)[i]; }
};

template <class T>
struct TVec4 {
  T x, y, z, w;
  TVec4() = default;
  constexpr TVec4(T x_, T y_, T z_, T w_) : x(x_), y(y_), z(z_), w(w_) {}
  constexpr TVec4(TVec3<T> v, T w_) : x(v.x), y(v.y), z(v.z), w(w_) {}
  explicit constexpr TVec4(T s) : x(s), y(s), z(s), w(s) {}
  T& operator[](int i) { return (&x)[i]; }
  const T& operator[](int i) const { return (&x)[i]; }
  TVec3<T> xyz() const { return {x, y, z}; }
};

// Component-wise arithmetic for all three sizes, spelled out per component and force-inlined:
// loops over operator[] made GCC keep TVec<simd::Float> aggregates in memory and move the lanes
// through the stack; written this way every component stays in a register. The scalar fallback
// (GLINT_SIMD_SCALAR) is built to be tested, not to be fast: forced inlining of its lane loops made
// GCC spend ten times as long on each file (133 s instead of 12 s for src/texture/sampler.cpp).
#if defined(GLINT_SIMD_SCALAR)
#define GLINT_INLINE inline
#else
#define GLINT_INLINE inline __attribute__((always_inline))
#endif
#define GLINT_EACH2(E) E(x), E(y)
#define GLINT_EACH3(E) E(x), E(y), E(z)
#define GLINT_EACH4(E) E(x), E(y), E(z), E(w)
#define GLINT_SUM2(E) E(x) + E(y)
#define GLINT_SUM3(E) E(x) + E(y) + E(z)
#define GLINT_SUM4(E) E(x) + E(y) + E(z) + E(w)
#define GLINT_ADD(c) a.c + b.c
#define GLINT_SUB(c) a.c - b.c
#define GLINT_MUL(c) a.c * b.c
#define GLINT_DIV(c) a.c / b.c
#define GLINT_MULS(c) a.c * s
#define GLINT_DIVS(c) a.c / s
#define GLINT_NEG(c) -a.c
#define GLINT_MIN(c) min(a.c, b.c)
#define GLINT_MAX(c) max(a.c, b.c)
#define GLINT_CLAMP(c) clamp(a.c, lo, hi)
#define GLINT_VEC_OPS(V, EACH, SUM)                                                                              \
  template <class T> GLINT_INLINE V<T> operator+(V<T> a, V<T> b) { return {EACH(GLINT_ADD)}; }                   \
  template <class T> GLINT_INLINE V<T> operator-(V<T> a, V<T> b) { return {EACH(GLINT_SUB)}; }                   \
  template <class T> GLINT_INLINE V<T> operator*(V<T> a, V<T> b) { return {EACH(GLINT_MUL)}; }                   \
  template <class T> GLINT_INLINE V<T> operator/(V<T> a, V<T> b) { return {EACH(GLINT_DIV)}; }                   \
  template <class T> GLINT_INLINE V<T> operator*(V<T> a, std::type_identity_t<T> s) { return {EACH(GLINT_MULS)}; } \
  template <class T> GLINT_INLINE V<T> operator*(std::type_identity_t<T> s, V<T> a) { return {EACH(GLINT_MULS)}; } \
  template <class T> GLINT_INLINE V<T> operator/(V<T> a, std::type_identity_t<T> s) { return {EACH(GLINT_DIVS)}; } \
  template <class T> GLINT_INLINE V<T> operator-(V<T> a) { return {EACH(GLINT_NEG)}; }                           \
  template <class T> GLINT_INLINE V<T>& operator+=(V<T>& a, V<T> b) { return a = a + b; }                        \
  template <class T> GLINT_INLINE V<T>& operator-=(V<T>& a, V<T> b) { return a = a - b; }                        \
  template <class T> GLINT_INLINE V<T>& operator*=(V<T>& a, V<T> b) { return a = a * b; }                        \
  template <class T> GLINT_INLINE V<T>& operator*=(V<T>& a, std::type_identity_t<T> s) { return a = a * s; }     \
  template <class T> GLINT_INLINE T dot(V<T> a, V<T> b) { return SUM(GLINT_MUL); }                              \
  template <class T> GLINT_INLINE V<T> min(V<T> a, V<T> b) { return {EACH(GLINT_MIN)}; }                         \
  template <class T> GLINT_INLINE V<T> max(V<T> a, V<T> b) { return {EACH(GLINT_MAX)}; }                         \
  template <class T> GLINT_INLINE V<T> clamp(V<T> a, std::type_identity_t<T> lo, std::type_identity_t<T> hi) {   \
    return {EACH(GLINT_CLAMP)};                                                                                   \
  }                                                                                                               \
  template <class T> GLINT_INLINE V<T> mix(V<T> a, V<T> b, std::type_identity_t<T> t) { return a + (b - a) * t; }
GLINT_VEC_OPS(TVec2, GLINT_EACH2, GLINT_SUM2)
GLINT_VEC_OPS(TVec3, GLINT_EACH3, GLINT_SUM3)
GLINT_VEC_OPS(TVec4, GLINT_EACH4, GLINT_SUM4)
#undef GLINT_VEC_OPS
#undef GLINT_EACH2
#undef GLINT_EACH3
#undef GLINT_EACH4
#undef GLINT_SUM2
#undef GLINT_SUM3
#undef GLINT_SUM4
#undef GLINT_ADD
#undef GLINT_SUB
#undef GLINT_MUL
#undef GLINT_DIV
#undef GLINT_MULS
#undef GLINT_DIVS
#undef GLINT_NEG
#undef GLINT_MIN
#undef GLINT_MAX
#undef GLINT_CLAMP

template <class V>
auto length(V v) {
  return sqrt(dot(v, v));
}
template <class V>
V normalize(V v) {
  auto inverseLength = decltype(length(v))(1.0f) / length(v);
  return v * inverseLength;
}
template <class T>
TVec3<T> cross(TVec3<T> a, TVec3<T> b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
// GLSL reflect: I - 2 dot(N, I) N, for unit N.
template <class T>
TVec3<T> reflect(TVec3<T> i, TVec3<T> n) {
  return i - n * (T(2.0f) * dot(n, i));
}

using Vec2 = TVec2<float>;
using Vec3 = TVec3<float>;
using Vec4 = TVec4<float>;
using Vec2v = TVec2<simd::Float>;
using Vec3v = TVec3<simd::Float>;
using Vec4v = TVec4<simd::Float>;

// 4x4 matrix, column-major like GL: m[column][row]; element (row r, column c) is m[c][r].
struct Mat4 {
  float m[4][4];

  static constexpr Mat4 identity() {
    Mat4 r{};
    for (int i = 0; i < 4; ++i) r.m[i][i] = 1.0f;
    return r;
  }
  // From 16 floats in GL order (column-major), as glLoadMatrixf takes them.
  static Mat4 fromColumnMajor(const float* p) {
    Mat4 r;
    for (int c = 0; c < 4; ++c)
      for (int k = 0; k < 4; ++k) r.m[c][k] = p[c * 4 + k];
    return r;
  }
  float& at(int row, int col) { return m[col][row]; }
  float at(int row, int col) const { return m[col][row]; }
  const float* data() const { return &m[0][0]; }

  friend Mat4 operator*(const Mat4& a, const Mat4& b) {
    Mat4 r;
    for (int c = 0; c < 4; ++c)
      for (int k = 0; k < 4; ++k) {
        float s = 0.0f;
        for (int j = 0; j < 4; ++j) s += a.m[j][k] * b.m[c][j];
        r.m[c][k] = s;
      }
    return r;
  }
  template <class T>
  GLINT_INLINE TVec4<T> operator*(const TVec4<T>& v) const {
    return {row(0, v), row(1, v), row(2, v), row(3, v)};
  }
  // The upper-left 3x3 applied to a direction.
  template <class T>
  GLINT_INLINE TVec3<T> transformDirection(const TVec3<T>& v) const {
    return {row3(0, v), row3(1, v), row3(2, v)};
  }
  // Row k of the matrix times v (the same sum in the same order for every caller).
  template <class T>
  GLINT_INLINE T row(int k, const TVec4<T>& v) const {
    return T(m[0][k]) * v.x + T(m[1][k]) * v.y + T(m[2][k]) * v.z + T(m[3][k]) * v.w;
  }
  template <class T>
  GLINT_INLINE T row3(int k, const TVec3<T>& v) const {
    return T(m[0][k]) * v.x + T(m[1][k]) * v.y + T(m[2][k]) * v.z;
  }
  bool operator==(const Mat4& o) const {
    for (int c = 0; c < 4; ++c)
      for (int k = 0; k < 4; ++k)
        if (m[c][k] != o.m[c][k]) return false;
    return true;
  }
};

Mat4 transpose(const Mat4& a);
// General inverse by cofactors; returns false (and leaves *out unchanged) when singular.
bool invert(const Mat4& a, Mat4* out);
Mat4 inverse(const Mat4& a);  // identity when singular
float determinant(const Mat4& a);

// The classic GL matrix constructors (GL 1.5 spec section 2.11.2), with identical semantics.
Mat4 translate(Vec3 t);
Mat4 scale(Vec3 s);
Mat4 rotate(float angleDegrees, Vec3 axis);
Mat4 frustum(float left, float right, float bottom, float top, float zNear, float zFar);
Mat4 ortho(float left, float right, float bottom, float top, float zNear, float zFar);
Mat4 perspective(float fovyDegrees, float aspect, float zNear, float zFar);
Mat4 lookAt(Vec3 eye, Vec3 center, Vec3 up);
// The normal matrix: inverse transpose of the upper-left 3x3 (returned in a Mat4).
Mat4 normalMatrix(const Mat4& eyeFromObject);

}  // namespace glint
