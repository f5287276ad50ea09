// The GL 3.x texture internal formats and the float codecs (see texture_formats.h).
#include "gl/texture_formats.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>

namespace glint::gl {

namespace {

using glint::Format;

constexpr CoreTexFormat kFormats[] = {
    // internal format, base, storage, kind, rounding, R G B A depth stencil shared
    {GL_RED, GL_RED, Format::RGBA8, TexelKind::Unorm, TexelRounding::Unorm8, 8, 0, 0, 0, 0, 0, 0},
    {GL_R8, GL_RED, Format::RGBA8, TexelKind::Unorm, TexelRounding::Unorm8, 8, 0, 0, 0, 0, 0, 0},
    {GL_RG, GL_RG, Format::RGBA8, TexelKind::Unorm, TexelRounding::Unorm8, 8, 8, 0, 0, 0, 0, 0},
    {GL_RG8, GL_RG, Format::RGBA8, TexelKind::Unorm, TexelRounding::Unorm8, 8, 8, 0, 0, 0, 0, 0},
    {GL_R16, GL_RED, Format::RGBA32F, TexelKind::Unorm, TexelRounding::Unorm16, 16, 0, 0, 0, 0, 0, 0},
    {GL_RG16, GL_RG, Format::RGBA32F, TexelKind::Unorm, TexelRounding::Unorm16, 16, 16, 0, 0, 0, 0, 0},
    {GL_RGB16, GL_RGB, Format::RGBA32F, TexelKind::Unorm, TexelRounding::Unorm16, 16, 16, 16, 0, 0, 0, 0},
    {GL_RGBA16, GL_RGBA, Format::RGBA32F, TexelKind::Unorm, TexelRounding::Unorm16, 16, 16, 16, 16, 0, 0, 0},
    {GL_R8_SNORM, GL_RED, Format::RGBA32F, TexelKind::Snorm, TexelRounding::Snorm8, 8, 0, 0, 0, 0, 0, 0},
    {GL_RG8_SNORM, GL_RG, Format::RGBA32F, TexelKind::Snorm, TexelRounding::Snorm8, 8, 8, 0, 0, 0, 0, 0},
    {GL_RGB8_SNORM, GL_RGB, Format::RGBA32F, TexelKind::Snorm, TexelRounding::Snorm8, 8, 8, 8, 0, 0, 0, 0},
    {GL_RGBA8_SNORM, GL_RGBA, Format::RGBA32F, TexelKind::Snorm, TexelRounding::Snorm8, 8, 8, 8, 8, 0, 0, 0},
    {GL_R16_SNORM, GL_RED, Format::RGBA32F, TexelKind::Snorm, TexelRounding::Snorm16, 16, 0, 0, 0, 0, 0, 0},
    {GL_RG16_SNORM, GL_RG, Format::RGBA32F, TexelKind::Snorm, TexelRounding::Snorm16, 16, 16, 0, 0, 0, 0, 0},
    {GL_RGB16_SNORM, GL_RGB, Format::RGBA32F, TexelKind::Snorm, TexelRounding::Snorm16, 16, 16, 16, 0, 0, 0, 0},
    {GL_RGBA16_SNORM, GL_RGBA, Format::RGBA32F, TexelKind::Snorm, TexelRounding::Snorm16, 16, 16, 16, 16, 0, 0, 0},
    {GL_R16F, GL_RED, Format::RGBA32F, TexelKind::Float, TexelRounding::Half, 16, 0, 0, 0, 0, 0, 0},
    {GL_RG16F, GL_RG, Format::RGBA32F, TexelKind::Float, TexelRounding::Half, 16, 16, 0, 0, 0, 0, 0},
    {GL_RGB16F, GL_RGB, Format::RGBA32F, TexelKind::Float, TexelRounding::Half, 16, 16, 16, 0, 0, 0, 0},
    {GL_RGBA16F, GL_RGBA, Format::RGBA32F, TexelKind::Float, TexelRounding::Half, 16, 16, 16, 16, 0, 0, 0},
    {GL_R32F, GL_RED, Format::RGBA32F, TexelKind::Float, TexelRounding::None, 32, 0, 0, 0, 0, 0, 0},
    {GL_RG32F, GL_RG, Format::RGBA32F, TexelKind::Float, TexelRounding::None, 32, 32, 0, 0, 0, 0, 0},
    {GL_RGB32F, GL_RGB, Format::RGBA32F, TexelKind::Float, TexelRounding::None, 32, 32, 32, 0, 0, 0, 0},
    {GL_RGBA32F, GL_RGBA, Format::RGBA32F, TexelKind::Float, TexelRounding::None, 32, 32, 32, 32, 0, 0, 0},
    {GL_R11F_G11F_B10F, GL_RGB, Format::RGBA32F, TexelKind::Float, TexelRounding::R11G11B10F, 11, 11, 10, 0, 0, 0, 0},
    {GL_RGB9_E5, GL_RGB, Format::RGBA32F, TexelKind::Float, TexelRounding::Rgb9E5, 9, 9, 9, 0, 0, 0, 5},
    {GL_SRGB, GL_RGB, Format::RGBA32F, TexelKind::Unorm, TexelRounding::Srgb8, 8, 8, 8, 0, 0, 0, 0},
    {GL_SRGB8, GL_RGB, Format::RGBA32F, TexelKind::Unorm, TexelRounding::Srgb8, 8, 8, 8, 0, 0, 0, 0},
    {GL_SRGB_ALPHA, GL_RGBA, Format::RGBA32F, TexelKind::Unorm, TexelRounding::Srgb8, 8, 8, 8, 8, 0, 0, 0},
    {GL_SRGB8_ALPHA8, GL_RGBA, Format::RGBA32F, TexelKind::Unorm, TexelRounding::Srgb8, 8, 8, 8, 8, 0, 0, 0},
#define GLINT_INT_FORMATS(bits, suffixI, suffixU)                                                                  \
  {GL_R##bits##suffixI, GL_RED, Format::RGBA32I, TexelKind::Int, TexelRounding::None, bits, 0, 0, 0, 0, 0, 0},      \
      {GL_RG##bits##suffixI, GL_RG, Format::RGBA32I, TexelKind::Int, TexelRounding::None, bits, bits, 0, 0, 0, 0, 0}, \
      {GL_RGB##bits##suffixI, GL_RGB, Format::RGBA32I, TexelKind::Int, TexelRounding::None, bits, bits, bits, 0, 0, 0, 0}, \
      {GL_RGBA##bits##suffixI, GL_RGBA, Format::RGBA32I, TexelKind::Int, TexelRounding::None, bits, bits, bits, bits, 0, 0, 0}, \
      {GL_R##bits##suffixU, GL_RED, Format::RGBA32I, TexelKind::Uint, TexelRounding::None, bits, 0, 0, 0, 0, 0, 0},  \
      {GL_RG##bits##suffixU, GL_RG, Format::RGBA32I, TexelKind::Uint, TexelRounding::None, bits, bits, 0, 0, 0, 0, 0}, \
      {GL_RGB##bits##suffixU, GL_RGB, Format::RGBA32I, TexelKind::Uint, TexelRounding::None, bits, bits, bits, 0, 0, 0, 0}, \
      {GL_RGBA##bits##suffixU, GL_RGBA, Format::RGBA32I, TexelKind::Uint, TexelRounding::None, bits, bits, bits, bits, 0, 0, 0},
    GLINT_INT_FORMATS(8, I, UI) GLINT_INT_FORMATS(16, I, UI) GLINT_INT_FORMATS(32, I, UI)
#undef GLINT_INT_FORMATS
    {GL_DEPTH_COMPONENT32F, GL_DEPTH_COMPONENT, Format::Depth32F, TexelKind::Depth, TexelRounding::None, 0, 0, 0, 0, 32, 0, 0},
    {GL_DEPTH_STENCIL, GL_DEPTH_STENCIL, Format::Depth24, TexelKind::DepthStencil, TexelRounding::None, 0, 0, 0, 0, 24, 8, 0},
    {GL_DEPTH24_STENCIL8, GL_DEPTH_STENCIL, Format::Depth24, TexelKind::DepthStencil, TexelRounding::None, 0, 0, 0, 0, 24, 8, 0},
    {GL_DEPTH32F_STENCIL8, GL_DEPTH_STENCIL, Format::Depth32F, TexelKind::DepthStencil, TexelRounding::None, 0, 0, 0, 0, 32, 8, 0},
};

float clamp01(float v) { return std::clamp(v, 0.0f, 1.0f); }  // NaN -> NaN; callers round after
float roundUnorm(float v, float maxValue) { return float(std::nearbyint(double(clamp01(v)) * maxValue) / maxValue); }
float roundSnorm(float v, float maxValue) {
  return float(std::nearbyint(double(std::clamp(v, -1.0f, 1.0f)) * maxValue) / maxValue);
}

// An unsigned float with a 5-bit exponent (bias 15) and `mantissaBits` mantissa bits. The
// mantissa is truncated, as Mesa's packing does (EXT_packed_float leaves the rounding open);
// negative values and -0 become 0, NaN stays NaN, overflow clamps to the largest value.
float roundUnsignedFloat(float v, int mantissaBits) {
  if (std::isnan(v)) return v;
  if (!(v > 0.0f)) return 0.0f;
  const double scale = double(1 << mantissaBits);
  const double maxValue = std::ldexp(1.0 + (scale - 1.0) / scale, 15);
  if (double(v) >= maxValue) return float(maxValue);
  int e = std::ilogb(v);
  if (e < -14) return float(std::ldexp(std::floor(std::ldexp(double(v), 14 + mantissaBits)), -14 - mantissaBits));
  double m = std::floor((std::ldexp(double(v), -e) - 1.0) * scale);
  return float(std::ldexp(1.0 + m / scale, e));
}

uint32_t unsignedFloatBits(float v, int mantissaBits) {
  if (std::isnan(v)) return (31u << mantissaBits) | 1u;
  const float r = roundUnsignedFloat(v, mantissaBits);
  if (r == 0.0f) return 0;
  const int e = std::ilogb(r);
  if (e < -14) return uint32_t(std::ldexp(double(r), 14 + mantissaBits));
  const uint32_t m = uint32_t((std::ldexp(double(r), -e) - 1.0) * double(1 << mantissaBits));
  return (uint32_t(e + 15) << mantissaBits) | m;
}

float unsignedFloatValue(uint32_t bits, int mantissaBits) {
  const uint32_t e = bits >> mantissaBits, m = bits & ((1u << mantissaBits) - 1u);
  const double scale = double(1 << mantissaBits);
  if (e == 0) return float(std::ldexp(double(m) / scale, -14));
  if (e == 31) return m ? NAN : INFINITY;
  return float(std::ldexp(1.0 + double(m) / scale, int(e) - 15));
}

// EXT_texture_shared_exponent's encoding (N = 9 mantissa bits, B = 15, E_max = 31).
struct SharedExponent {
  uint32_t mantissa[3];
  int exponent;
};
SharedExponent sharedExponent(glint::Vec4 v) {
  const double maxValue = 511.0 / 512.0 * 65536.0;
  double c[3];
  for (int i = 0; i < 3; ++i) c[i] = std::isnan(v[i]) ? 0.0 : std::clamp(double(v[i]), 0.0, maxValue);
  const double maxc = std::max({c[0], c[1], c[2]});
  int e = std::max(-16, maxc > 0.0 ? int(std::floor(std::log2(maxc))) : -16) + 1 + 15;
  if (std::floor(maxc / std::ldexp(1.0, e - 24) + 0.5) >= 512.0) ++e;
  SharedExponent r;
  r.exponent = e;
  for (int i = 0; i < 3; ++i) r.mantissa[i] = uint32_t(std::floor(c[i] / std::ldexp(1.0, e - 24) + 0.5));
  return r;
}

}  // namespace

const CoreTexFormat* coreTexFormat(GLenum internalFormat) {
  for (const CoreTexFormat& f : kFormats)
    if (f.internalFormat == internalFormat) return &f;
  return nullptr;
}

bool isIntegerKind(TexelKind kind) { return kind == TexelKind::Int || kind == TexelKind::Uint; }

bool isIntegerPixelFormat(GLenum format) {
  switch (format) {
    case GL_RED_INTEGER: case GL_GREEN_INTEGER: case GL_BLUE_INTEGER: case GL_ALPHA_INTEGER: case GL_RG_INTEGER:
    case GL_RGB_INTEGER: case GL_BGR_INTEGER: case GL_RGBA_INTEGER: case GL_BGRA_INTEGER:
      return true;
    default: return false;
  }
}

glint::Vec4 storedTexel(const CoreTexFormat& f, glint::Vec4 v, bool sourceSigned) {
  const int channels = f.base == GL_RED ? 1 : f.base == GL_RG ? 2 : f.base == GL_RGB ? 3 : 4;
  if (isIntegerKind(f.kind)) {
    const int bits = f.red;
    const int64_t lo = f.kind == TexelKind::Int ? -(int64_t(1) << (bits - 1)) : 0;
    const int64_t hi = f.kind == TexelKind::Int ? (int64_t(1) << (bits - 1)) - 1 : (int64_t(1) << bits) - 1;
    glint::Vec4 r;
    for (int i = 0; i < 4; ++i) {
      int64_t value = i == 3 ? 1 : 0;
      if (i < channels) {
        uint32_t raw;
        std::memcpy(&raw, &v[i], 4);
        value = sourceSigned ? int64_t(int32_t(raw)) : int64_t(raw);
      }
      const uint32_t out = uint32_t(std::clamp(value, lo, hi));
      std::memcpy(&r[i], &out, 4);
    }
    return r;
  }
  for (int i = channels; i < 3; ++i) v[i] = 0.0f;
  if (channels < 4) v.w = 1.0f;
  switch (f.rounding) {
    case TexelRounding::None: break;
    case TexelRounding::Unorm8: for (int i = 0; i < 4; ++i) v[i] = roundUnorm(v[i], 255.0); break;
    case TexelRounding::Unorm16: for (int i = 0; i < 4; ++i) v[i] = roundUnorm(v[i], 65535.0); break;
    case TexelRounding::Snorm8: for (int i = 0; i < channels; ++i) v[i] = roundSnorm(v[i], 127.0); break;
    case TexelRounding::Snorm16: for (int i = 0; i < channels; ++i) v[i] = roundSnorm(v[i], 32767.0); break;
    case TexelRounding::Half: for (int i = 0; i < channels; ++i) v[i] = halfToFloat(halfFromFloat(v[i])); break;
    case TexelRounding::R11G11B10F: v = decodeR11G11B10F(encodeR11G11B10F(v)); break;
    case TexelRounding::Rgb9E5: v = decodeRgb9E5(encodeRgb9E5(v)); break;
    case TexelRounding::Srgb8:
      for (int i = 0; i < 3; ++i) v[i] = linearFromSrgb(roundUnorm(v[i], 255.0));
      v.w = roundUnorm(v.w, 255.0);
      break;
  }
  return v;
}

glint::Vec4 readbackTexel(const CoreTexFormat& f, glint::Vec4 v) {
  if (f.rounding == TexelRounding::Srgb8)
    for (int i = 0; i < 3; ++i) v[i] = srgbFromLinear(v[i]);
  return v;
}

float halfToFloat(uint16_t h) {
  const uint32_t sign = uint32_t(h >> 15) << 31, e = (h >> 10) & 0x1f, m = h & 0x3ff;
  float magnitude;
  if (e == 0) magnitude = std::ldexp(float(m), -24);
  else if (e == 31) magnitude = m ? NAN : INFINITY;
  else magnitude = std::ldexp(float(m | 0x400), int(e) - 25);
  uint32_t bits = std::bit_cast<uint32_t>(magnitude) | sign;
  return std::bit_cast<float>(bits);
}

uint16_t halfFromFloat(float f) {
  const uint32_t bits = std::bit_cast<uint32_t>(f);
  const uint16_t sign = uint16_t((bits >> 16) & 0x8000);
  const float a = std::fabs(f);
  if (std::isnan(f)) return uint16_t(sign | 0x7e00);
  if (a >= 65520.0f) return uint16_t(sign | 0x7c00);  // rounds past the largest half, 65504
  if (a < std::ldexp(1.0f, -14)) {
    // Subnormal halves are multiples of 2^-24; nearbyint rounds ties to even.
    return uint16_t(sign | uint16_t(std::nearbyint(std::ldexp(a, 24))));
  }
  int e = std::ilogb(a);
  uint32_t m = uint32_t(std::nearbyint(std::ldexp(a, 10 - e))) - 0x400;  // 0..0x400
  if (m == 0x400) m = 0, ++e;
  return uint16_t(sign | uint16_t((e + 15) << 10) | uint16_t(m));
}

glint::Vec4 decodeR11G11B10F(uint32_t w) {
  return {unsignedFloatValue(w & 0x7ff, 6), unsignedFloatValue((w >> 11) & 0x7ff, 6), unsignedFloatValue(w >> 22, 5), 1.0f};
}
uint32_t encodeR11G11B10F(glint::Vec4 v) {
  return unsignedFloatBits(v.x, 6) | (unsignedFloatBits(v.y, 6) << 11) | (unsignedFloatBits(v.z, 5) << 22);
}

glint::Vec4 decodeRgb9E5(uint32_t w) {
  const double scale = std::ldexp(1.0, int(w >> 27) - 24);
  return {float((w & 0x1ff) * scale), float(((w >> 9) & 0x1ff) * scale), float(((w >> 18) & 0x1ff) * scale), 1.0f};
}
uint32_t encodeRgb9E5(glint::Vec4 v) {
  const SharedExponent s = sharedExponent(v);
  return s.mantissa[0] | (s.mantissa[1] << 9) | (s.mantissa[2] << 18) | (uint32_t(s.exponent) << 27);
}

// Section 3.8.15, equation 3.29.
float linearFromSrgb(float s) {
  return s <= 0.04045f ? s / 12.92f : float(std::pow((double(s) + 0.055) / 1.055, 2.4));
}
float srgbFromLinear(float l) {
  if (!(l > 0.0f)) return 0.0f;
  if (l >= 1.0f) return 1.0f;
  return l < 0.0031308f ? 12.92f * l : float(1.055 * std::pow(double(l), 1.0 / 2.4) - 0.055);
}

}  // namespace glint::gl
