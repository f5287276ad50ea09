// Buffer textures (GL 3.1 section 3.8.1, ARB_texture_buffer_object): texelFetch of texels stored
// in a buffer object's bytes in one of the formats of Table 3.15. Read by the GLSL executor
// (src/glsl/execute.cpp) for samplerBuffer / isamplerBuffer / usamplerBuffer lookups; the view
// is set by the GL layer (src/gl/texture_buffer.cpp) at glTexBuffer and before each draw.
#include <algorithm>
#include <bit>
#include <cstring>

#include "glint/texture.h"

namespace glint {

namespace {

int componentBytes(BufferComponent c) {
  switch (c) {
    case BufferComponent::Unorm8:
    case BufferComponent::Int8:
    case BufferComponent::UInt8: return 1;
    case BufferComponent::Unorm16:
    case BufferComponent::Half:
    case BufferComponent::Int16:
    case BufferComponent::UInt16: return 2;
    case BufferComponent::Float:
    case BufferComponent::Int32:
    case BufferComponent::UInt32: return 4;
  }
  return 4;
}

// IEEE half to float, subnormals, infinities and NaN included.
float halfToFloat(uint16_t h) {
  const uint32_t sign = uint32_t(h >> 15) << 31;
  const int exponent = (h >> 10) & 0x1f;
  uint32_t mantissa = h & 0x3ffu;
  uint32_t bits;
  if (exponent == 31) {
    bits = sign | 0x7f800000u | (mantissa << 13);
  } else if (exponent != 0) {
    bits = sign | (uint32_t(exponent + 112) << 23) | (mantissa << 13);
  } else if (mantissa == 0) {
    bits = sign;
  } else {
    int e = 113;
    while (!(mantissa & 0x400u)) {
      mantissa <<= 1;
      --e;
    }
    bits = sign | (uint32_t(e) << 23) | ((mantissa & 0x3ffu) << 13);
  }
  return std::bit_cast<float>(bits);
}

// One component at p, as the float lane holds it (integers bit for bit).
float component(const uint8_t* p, BufferComponent c) {
  switch (c) {
    case BufferComponent::Unorm8: return float(p[0]) / 255.0f;
    case BufferComponent::Unorm16: {
      uint16_t v;
      std::memcpy(&v, p, 2);
      return float(v) / 65535.0f;
    }
    case BufferComponent::Half: {
      uint16_t v;
      std::memcpy(&v, p, 2);
      return halfToFloat(v);
    }
    case BufferComponent::Float: {
      float v;
      std::memcpy(&v, p, 4);
      return v;
    }
    case BufferComponent::Int8: return std::bit_cast<float>(int32_t(int8_t(p[0])));
    case BufferComponent::UInt8: return std::bit_cast<float>(uint32_t(p[0]));
    case BufferComponent::Int16: {
      int16_t v;
      std::memcpy(&v, p, 2);
      return std::bit_cast<float>(int32_t(v));
    }
    case BufferComponent::UInt16: {
      uint16_t v;
      std::memcpy(&v, p, 2);
      return std::bit_cast<float>(uint32_t(v));
    }
    case BufferComponent::Int32:
    case BufferComponent::UInt32: {
      float v;
      std::memcpy(&v, p, 4);
      return v;
    }
  }
  return 0.0f;
}

}  // namespace

int BufferTexelFormat::bytesPerTexel() const { return componentBytes(component) * components; }

size_t BufferTextureView::texelCount() const {
  const int bytes = format.bytesPerTexel();
  if (!data || bytes <= 0) return 0;
  return std::min(size / size_t(bytes), maxTexels);
}

Vec4v fetchBuffer(const BufferTextureView& view, simd::Int index) {
  const size_t count = view.texelCount();
  const int bytes = view.format.bytesPerTexel(), size = componentBytes(view.format.component);
  const float one = view.format.isInteger() ? std::bit_cast<float>(1) : 1.0f;
  alignas(32) float out[4][simd::kLanes];
  for (int lane = 0; lane < simd::kLanes; ++lane) {
    const int32_t i = index[lane];
    if (i < 0 || size_t(i) >= count) {
      for (int c = 0; c < 4; ++c) out[c][lane] = 0.0f;
      continue;
    }
    const uint8_t* p = view.data + size_t(i) * size_t(bytes);
    for (int c = 0; c < 4; ++c)
      out[c][lane] = c < view.format.components ? component(p + c * size, view.format.component) : c == 3 ? one : 0.0f;
  }
  return {simd::Float::load(out[0]), simd::Float::load(out[1]), simd::Float::load(out[2]), simd::Float::load(out[3])};
}

}  // namespace glint
