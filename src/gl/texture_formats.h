// The GL 3.0-3.3 texture internal formats (GL 3.3 core spec Tables 3.12-3.13): red and red-green,
// 16-bit and signed normalized, half and single float, packed floats, sRGB, integer and
// depth-stencil formats, each with the glint::Format that stores it, how a texel is rounded to
// the format's precision on the way in, and what glGetTexLevelParameter reports. Also the small
// float codecs (half, 11/10-bit unsigned floats, RGB9_E5, sRGB) the pixel paths share.
// Consumed by src/gl/texture.cpp (glTexImage*, glGetTexImage, level queries) and
// src/gl/pixel_transfer.cpp (GL_HALF_FLOAT and the packed float types).
//
// Storage: 8-bit red / red-green formats live in RGBA8 (as (r, 0, 0, 1) and (r, g, 0, 1), so they
// sample through the RGBA8 fast path); 16-bit unorm, snorm, float, packed float and sRGB formats
// live in RGBA32F, rounded to their own precision when stored (sRGB as its decoded linear value,
// section 3.8.15, re-encoded when read back); integer formats in RGBA32I; DEPTH24_STENCIL8 in
// Depth24 with the stencil index in bits 24-31; DEPTH32F_STENCIL8 in Depth32F (its stencil is
// not kept).
#pragma once

#include <GL/gl.h>
#include <GL/glext.h>

#include <cstdint>

#include "glint/image.h"
#include "glint/math.h"

namespace glint::gl {

enum class TexelKind : uint8_t { Unorm, Snorm, Float, Int, Uint, Depth, DepthStencil };
enum class TexelRounding : uint8_t { None, Unorm8, Unorm16, Snorm8, Snorm16, Half, R11G11B10F, Rgb9E5, Srgb8 };

struct CoreTexFormat {
  GLenum internalFormat;
  GLenum base;  // GL_RED, GL_RG, GL_RGB, GL_RGBA, GL_DEPTH_COMPONENT or GL_DEPTH_STENCIL
  glint::Format storage;
  TexelKind kind;
  TexelRounding rounding;
  uint8_t red, green, blue, alpha, depth, stencil, shared;  // bits, as glGetTexLevelParameter reports
};

// The GL 3.x internal formats glint stores itself; nullptr for the GL 1.x formats (GL_RGBA8,
// GL_LUMINANCE, ...), which texture.cpp's older table keeps. RGB16 and RGBA16 are here: they are
// stored at 16 bits now.
const CoreTexFormat* coreTexFormat(GLenum internalFormat);

bool isIntegerKind(TexelKind kind);
// Whether a pixel format is one of the *_INTEGER formats of GL 3.0 (Table 3.3).
bool isIntegerPixelFormat(GLenum format);

// The texel to store for a group unpacked as floats (missing channels per the base format:
// G = B = 0, A = 1), rounded to the format's precision. Integer kinds take `v` as the group's
// integer values (signed when sourceSigned) and return their clamped 32-bit patterns.
glint::Vec4 storedTexel(const CoreTexFormat& f, glint::Vec4 v, bool sourceSigned);
// The stored texel as glGetTexImage reads it: sRGB re-encoded, everything else as stored
// (integers as 32-bit patterns).
glint::Vec4 readbackTexel(const CoreTexFormat& f, glint::Vec4 v);

float halfToFloat(uint16_t h);
uint16_t halfFromFloat(float f);  // round to nearest even; overflow to infinity
// The B10G11R11 and E5B9G9R9 words of GL_UNSIGNED_INT_10F_11F_11F_REV / 5_9_9_9_REV.
glint::Vec4 decodeR11G11B10F(uint32_t word);
uint32_t encodeR11G11B10F(glint::Vec4 v);
glint::Vec4 decodeRgb9E5(uint32_t word);
uint32_t encodeRgb9E5(glint::Vec4 v);
float linearFromSrgb(float s);
float srgbFromLinear(float l);

}  // namespace glint::gl
