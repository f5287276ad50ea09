// Textures and samplers: 1D, 2D, 3D, cube-map, 1D/2D array and rectangle textures with mip chains,
// buffer textures (views of a buffer's bytes), and the sampling functions shaders call (GL 1.5
// spec section 3.8, GL 3.3 sections 3.8.1-3.8.5 for arrays, rectangles and buffer textures). Sampling works on one 8-lane block of
// fragments at a time (two 2x2 quads, see simd.h), so the level of detail comes from the
// derivatives inside each quad.
#pragma once

#include <array>
#include <bit>
#include <cstdint>
#include <vector>

#include "glint/image.h"
#include "glint/math.h"
#include "glint/simd.h"

namespace glint {

// k1DArray stores its layers as the rows of each level (height = layers), k2DArray as the slices
// (depth = layers); mip levels halve width (and height) only. kRect has one level and takes
// unnormalized coordinates. kBuffer has no levels: its texels are a BufferTextureView.
enum class TextureType : uint8_t { k1D, k2D, k3D, kCube, k1DArray, k2DArray, kRect, kBuffer };

constexpr bool isArrayTexture(TextureType t) { return t == TextureType::k1DArray || t == TextureType::k2DArray; }

// A buffer texture's texel format (GL 3.1 Table 3.15, ARB_texture_buffer_object_rgb32): 1, 2, 3 or
// 4 components of one type.
enum class BufferComponent : uint8_t { Unorm8, Unorm16, Half, Float, Int8, Int16, Int32, UInt8, UInt16, UInt32 };
struct BufferTexelFormat {
  BufferComponent component = BufferComponent::Unorm8;
  uint8_t components = 4;
  int bytesPerTexel() const;
  bool isInteger() const { return component >= BufferComponent::Int8; }
};
// What a buffer texture reads: `size` bytes at `data` (the buffer object's own store, so later
// changes to it are seen), at most maxTexels texels (GL_MAX_TEXTURE_BUFFER_SIZE).
struct BufferTextureView {
  const uint8_t* data = nullptr;
  size_t size = 0;
  BufferTexelFormat format;
  size_t maxTexels = size_t(1) << 27;
  size_t texelCount() const;
};

// Cube faces in GL order: +X, -X, +Y, -Y, +Z, -Z (GL_TEXTURE_CUBE_MAP_POSITIVE_X + i).
inline constexpr int kCubeFaces = 6;

enum class Wrap : uint8_t {
  Repeat,
  MirroredRepeat,
  ClampToEdge,
  ClampToBorder,
  Clamp,  // GL_CLAMP: coordinates clamped to [0, 1]; LINEAR then blends with the border colour
};

enum class Filter : uint8_t {
  Nearest,
  Linear,
  NearestMipmapNearest,
  LinearMipmapNearest,
  NearestMipmapLinear,
  LinearMipmapLinear,
};

enum class CompareFunc : uint8_t { Never, Less, Equal, LessEqual, Greater, NotEqual, GreaterEqual, Always };

// How a depth texture reads as a colour (GL_DEPTH_TEXTURE_MODE).
enum class DepthTextureMode : uint8_t { Luminance, Intensity, Alpha };

// GL 3.3 texture swizzle (section 3.8.14, ARB_texture_swizzle): where each result channel comes
// from. Applied after the base-format rules, so GL_RED of an R8 texture is its red and GL_ALPHA
// of it is 1.
enum class Swizzle : uint8_t { Red, Green, Blue, Alpha, Zero, One };

struct SamplerState {
  Wrap wrapS = Wrap::Repeat, wrapT = Wrap::Repeat, wrapR = Wrap::Repeat;
  Filter minFilter = Filter::NearestMipmapLinear;
  Filter magFilter = Filter::Linear;
  float lodBias = 0.0f;
  float minLod = -1000.0f, maxLod = 1000.0f;
  int baseLevel = 0, maxLevel = 1000;
  Vec4 borderColor{0.0f, 0.0f, 0.0f, 0.0f};
  bool compareEnabled = false;  // GL_COMPARE_R_TO_TEXTURE
  CompareFunc compareFunc = CompareFunc::LessEqual;
  DepthTextureMode depthMode = DepthTextureMode::Luminance;
  std::array<Swizzle, 4> swizzle{Swizzle::Red, Swizzle::Green, Swizzle::Blue, Swizzle::Alpha};

  // One 32-bit compare: sampling checks it once per call, on the RGBA8 fast path too.
  bool swizzled() const {
    constexpr std::array<Swizzle, 4> kIdentity{Swizzle::Red, Swizzle::Green, Swizzle::Blue, Swizzle::Alpha};
    return std::bit_cast<uint32_t>(swizzle) != std::bit_cast<uint32_t>(kIdentity);
  }
};

// A texture: per face (6 for cube maps, else 1) a chain of level images. Levels may be set one by
// one, with any sizes, as GL allows; sampling uses levels [baseLevel, maxLevel] and requires them to
// form a consistent chain (isComplete).
class Texture {
 public:
  Texture() = default;
  explicit Texture(TextureType type) : type_(type) {}
  // Allocates levels 0..levels-1 (levels = 0: the full chain down to 1x1) of `format`.
  Texture(TextureType type, Format format, int width, int height = 1, int depth = 1, int levels = 1);

  TextureType type() const { return type_; }
  int faceCount() const { return type_ == TextureType::kCube ? kCubeFaces : 1; }
  // Layers of an array texture's level (1 for other types).
  int layers(int level = 0) const;
  // Buffer textures: the bytes they read (set by the owner, e.g. at glTexBuffer and before draws).
  const BufferTextureView& bufferView() const { return buffer_; }
  void setBufferView(const BufferTextureView& view) {
    buffer_ = view;
    ++version_;
  }
  int levelCount() const { return int(faces_[0].size()); }
  // The format of the first level present (all levels of a complete texture share it).
  Format format() const;
  int width(int level = 0) const;
  int height(int level = 0) const;
  int depth(int level = 0) const;

  Image& level(int level, int face = 0) { return faces_[face][level]; }
  const Image& level(int level, int face = 0) const { return faces_[face][level]; }
  // Replaces (or creates) one level; grows the chain as needed.
  void setLevel(int level, int face, Image image);
  // Fills levels base+1.. down to 1x1 from level `base` by box filtering (GL_GENERATE_MIPMAP,
  // gluBuild2DMipmaps' effect), for every face.
  void generateMipmaps(int base = 0);
  // GL 1.5 section 3.8.10: the levels the sampler reads exist, have one format, and halve in size.
  // GL 3.3 section 3.8.14 adds: an integer texture (RGBA32I) is complete only when both filters
  // are NEAREST (minification NEAREST_MIPMAP_NEAREST too).
  bool isComplete(const SamplerState& sampler) const;
  // The last level sampling may read, q = min(p, maxLevel) of section 3.8.8 (p: the level at
  // which the base level's chain reaches 1x1x1). Meaningful for complete textures.
  int topLevel(const SamplerState& sampler) const;
  // Bumped on every change, so caches (and deferred rendering) can tell the texture changed.
  // Whoever changes a level through level() calls touch() afterwards (setLevel and
  // generateMipmaps do it themselves): completeness is derived here, not on every sample.
  uint64_t version() const { return version_; }
  void touch() {
    ++version_;
    updateChains();
  }

 private:
  // Recomputes chainEnd_, lastLevel_ and format_ from the levels.
  void updateChains();

  TextureType type_ = TextureType::k2D;
  std::array<std::vector<Image>, kCubeFaces> faces_;
  // chainEnd_[b]: the last level L >= b such that levels b..L exist in every face, share level
  // b's format and halve in size (cube faces square and equal); -1 when level b itself is unusable.
  std::vector<int> chainEnd_;
  // lastLevel_[b]: p of section 3.8.8 for level_base b, the level where b's chain reaches 1x1x1.
  std::vector<int> lastLevel_;
  Format format_ = Format::RGBA8;  // format(), derived with chainEnd_
  BufferTextureView buffer_;
  uint64_t version_ = 0;
};

// Sampling a block of 8 lanes. Coordinates are normalized (s, t, r); for cube maps (s, t, r) is the
// direction vector. The implicit variants compute the LOD from the derivatives of the coordinates
// within each 2x2 quad (section 3.8.8, scale factor rho). Results are RGBA in [0,1] for unorm
// formats, with the GL 1.5 rules for missing channels (L -> (L,L,L,1), A -> (0,0,0,A), ...).
// An incomplete texture samples as (0, 0, 0, 1) (float bits, for RGBA32I too). RGBA32I
// texels land bit for bit in the float lanes (the caller reinterprets them as integers), and the
// sampler's swizzle applies to every result.
Vec4v sample(const Texture& texture, const SamplerState& sampler, const Vec3v& coords,
             simd::Float lodBias = simd::Float(0.0f));
Vec4v sampleLod(const Texture& texture, const SamplerState& sampler, const Vec3v& coords, simd::Float lod);
Vec4v sampleGrad(const Texture& texture, const SamplerState& sampler, const Vec3v& coords, const Vec3v& ddx,
                 const Vec3v& ddy);
// Depth comparison (shadow maps): the coordinate's r (or the given reference) compared against the
// depth texel(s) per compareFunc, filtered (PCF for LINEAR); result in [0, 1] in every channel
// per depthMode. 2D textures only.
Vec4v sampleShadow(const Texture& texture, const SamplerState& sampler, const Vec3v& coords, simd::Float reference);

// texelFetch of a buffer texture (GL 3.1 section 3.8.1): texel `index` per lane; an index outside
// [0, texelCount) reads (0, 0, 0, 0). Normalized and float formats give floats; integer formats
// give their (sign- or zero-extended) 32-bit integers bit for bit in the float lanes. Missing
// components read 0, alpha 1 (integer 1 for integer formats).
Vec4v fetchBuffer(const BufferTextureView& view, simd::Int index);

// Cube-map face selection (GL 1.5 Table 3.19): major axis of the direction, face index in GL order
// and the face-local (s, t) in [0, 1]. Exposed for tests and for techniques that render cube faces.
struct CubeFaceCoords {
  simd::Int face;
  simd::Float s, t;
};
CubeFaceCoords selectCubeFace(const Vec3v& direction);

}  // namespace glint
