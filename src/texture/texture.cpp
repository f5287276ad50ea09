// Texture storage: per-face mip chains of Images, mipmap generation by box filtering, and the
// completeness rules of GL 1.5 section 3.8.10. Consumed by the sampler (src/texture/sampler.cpp),
// filled by the GL layer (glTexImage*, GL_GENERATE_MIPMAP, gluBuild*Mipmaps through it) and by
// C++ programs directly.
#include <algorithm>
#include <cstring>

#include "glint/texture.h"

namespace glint {

namespace {

// The dimensions a texture type filters and halves in mip chains: 1D textures ignore height and
// depth, 2D and cube maps depth; array textures' layers are not a filtered dimension (GL 3.3
// section 3.8.14: every level of an array texture has all the layers).
int usedDimensions(TextureType type) {
  switch (type) {
    case TextureType::k1D:
    case TextureType::k1DArray:
    case TextureType::kBuffer: return 1;
    case TextureType::k3D: return 3;
    case TextureType::k2D:
    case TextureType::k2DArray:
    case TextureType::kRect:
    case TextureType::kCube: return 2;
  }
  return 2;
}


// floor(log2(n)) for n >= 1.
int floorLog2(int n) {
  int r = 0;
  while (n > 1) {
    n >>= 1;
    ++r;
  }
  return r;
}

int halve(int n) { return std::max(1, n / 2); }

// The size of the level below one of (w, h, d): used dimensions halve, array layers stay.
void halveLevel(TextureType type, int& w, int& h, int& d) {
  w = halve(w);
  if (type != TextureType::k1DArray) h = halve(h);
  if (type != TextureType::k2DArray) d = halve(d);
}

int largestDimension(const Image& image, TextureType type) {
  int dims = usedDimensions(type);
  int m = image.width();
  if (dims >= 2) m = std::max(m, image.height());
  if (dims >= 3) m = std::max(m, image.depth());
  return m;
}

// One level of the box filter: every destination texel averages the 2 (per halved dimension)
// source texels 2x, 2x+1 (a dimension of 1 stays 1 and reuses its only texel; an odd dimension
// drops its last texel, as floor(n/2) implies; a dimension the destination keeps, an array's
// layers, maps texel to texel). Integer formats round to nearest.
void boxFilter(const Image& src, Image& dst) {
  const Format format = src.format();
  const int bpp = bytesPerTexel(format);
  const int sx = src.width() > dst.width() ? 2 : 1, sy = src.height() > dst.height() ? 2 : 1;
  const int sz = src.depth() > dst.depth() ? 2 : 1;
  const int taps = sx * sy * sz;
  for (int z = 0; z < dst.depth(); ++z)
    for (int y = 0; y < dst.height(); ++y)
      for (int x = 0; x < dst.width(); ++x) {
        uint8_t* out = dst.texel(x, y, z);
        const uint8_t* in[8];
        int n = 0;
        for (int k = 0; k < sz; ++k)
          for (int j = 0; j < sy; ++j)
            for (int i = 0; i < sx; ++i) in[n++] = src.texel(x * sx + i, y * sy + j, z * sz + k);
        switch (format) {
          case Format::RGBA32F:
          case Format::Depth32F: {
            const int channels = bpp / 4;
            for (int c = 0; c < channels; ++c) {
              float sum = 0.0f;
              for (int t = 0; t < taps; ++t) {
                float v;
                std::memcpy(&v, in[t] + 4 * c, 4);
                sum += v;
              }
              sum /= float(taps);
              std::memcpy(out + 4 * c, &sum, 4);
            }
            break;
          }
          case Format::RGBA32I:
            // Integer textures average as signed integers, rounding toward zero (GL leaves
            // mipmap generation of integer formats to the implementation).
            for (int c = 0; c < 4; ++c) {
              int64_t sum = 0;
              for (int t = 0; t < taps; ++t) {
                int32_t v;
                std::memcpy(&v, in[t] + 4 * c, 4);
                sum += v;
              }
              const int32_t avg = int32_t(sum / taps);
              std::memcpy(out + 4 * c, &avg, 4);
            }
            break;
          case Format::Depth24: {
            uint64_t sum = 0;
            for (int t = 0; t < taps; ++t) {
              uint32_t v;
              std::memcpy(&v, in[t], 4);
              sum += v & 0xffffffu;
            }
            uint32_t avg = uint32_t((sum + uint64_t(taps / 2)) / uint64_t(taps));
            std::memcpy(out, &avg, 4);
            break;
          }
          default:
            for (int c = 0; c < bpp; ++c) {
              int sum = 0;
              for (int t = 0; t < taps; ++t) sum += in[t][c];
              out[c] = uint8_t((sum + taps / 2) / taps);
            }
            break;
        }
      }
}

}  // namespace

Texture::Texture(TextureType type, Format format, int width, int height, int depth, int levels) : type_(type) {
  const int dims = usedDimensions(type);
  if (dims < 2 && type != TextureType::k1DArray) height = 1;
  if (dims < 3 && type != TextureType::k2DArray) depth = 1;
  if (type == TextureType::kBuffer) return;
  if (type == TextureType::kRect) levels = 1;
  if (levels <= 0) {
    int m = std::max(width, dims >= 2 ? height : 1);
    if (dims >= 3) m = std::max(m, depth);
    levels = floorLog2(std::max(m, 1)) + 1;
  }
  for (int f = 0; f < faceCount(); ++f) {
    int w = width, h = height, d = depth;
    for (int l = 0; l < levels; ++l) {
      faces_[f].emplace_back(format, w, h, d);
      halveLevel(type, w, h, d);
    }
  }
  touch();
}

Format Texture::format() const { return format_; }

int Texture::width(int level) const {
  return level >= 0 && level < levelCount() ? faces_[0][level].width() : 0;
}
int Texture::height(int level) const {
  return level >= 0 && level < levelCount() ? faces_[0][level].height() : 0;
}
int Texture::depth(int level) const {
  return level >= 0 && level < levelCount() ? faces_[0][level].depth() : 0;
}
int Texture::layers(int level) const {
  if (type_ == TextureType::k1DArray) return height(level);
  if (type_ == TextureType::k2DArray) return depth(level);
  return 1;
}

void Texture::setLevel(int level, int face, Image image) {
  if (level < 0 || face < 0 || face >= faceCount()) return;
  // All faces keep the same number of levels, so levelCount() speaks for each of them.
  if (level >= levelCount())
    for (int f = 0; f < faceCount(); ++f) faces_[f].resize(size_t(level) + 1);
  faces_[face][level] = std::move(image);
  touch();
}

void Texture::generateMipmaps(int base) {
  if (base < 0 || base >= levelCount()) return;
  for (int f = 0; f < faceCount(); ++f) {
    if (faces_[f][base].empty()) continue;
    int level = base;
    while (largestDimension(faces_[f][level], type_) > 1) {
      const Image& src = faces_[f][level];
      int w = src.width(), h = src.height(), d = src.depth();
      halveLevel(type_, w, h, d);
      Image dst(src.format(), w, h, d);
      boxFilter(src, dst);
      ++level;
      if (level >= int(faces_[f].size()))
        for (int g = 0; g < faceCount(); ++g) faces_[g].resize(size_t(level) + 1);
      faces_[f][level] = std::move(dst);
    }
  }
  touch();
}

void Texture::updateChains() {
  format_ = Format::RGBA8;
  for (const Image& image : faces_[0])
    if (!image.empty()) {
      format_ = image.format();
      break;
    }
  const int count = levelCount();
  chainEnd_.assign(size_t(count), -1);
  lastLevel_.assign(size_t(count), 0);
  for (int l = 0; l < count; ++l)
    lastLevel_[l] = l + (faces_[0][l].empty() ? 0 : floorLog2(largestDimension(faces_[0][l], type_)));
  // A level is usable when every face has it with level's face-0 format and size; cube faces must
  // also be square (section 3.8.10, "cube complete").
  auto usable = [&](int l) {
    const Image& first = faces_[0][l];
    if (first.empty() || first.format() == Format::Stencil8) return false;
    if (type_ == TextureType::kCube && first.width() != first.height()) return false;
    for (int f = 1; f < faceCount(); ++f) {
      const Image& other = faces_[f][l];
      if (other.format() != first.format() || other.width() != first.width() || other.height() != first.height() ||
          other.depth() != first.depth())
        return false;
    }
    return true;
  };
  // Level l+1 continues level l's chain: same format and each used dimension max(1, floor(n/2)).
  const int dims = usedDimensions(type_);
  auto continues = [&](int l) {
    const Image& a = faces_[0][l];
    const Image& b = faces_[0][l + 1];
    if (b.format() != a.format() || b.width() != halve(a.width())) return false;
    if (dims >= 2 && b.height() != halve(a.height())) return false;
    if (dims >= 3 && b.depth() != halve(a.depth())) return false;
    // Every level of an array texture has the same layers.
    if (type_ == TextureType::k1DArray && b.height() != a.height()) return false;
    if (type_ == TextureType::k2DArray && b.depth() != a.depth()) return false;
    return true;
  };
  for (int l = count - 1; l >= 0; --l) {
    if (!usable(l)) continue;
    chainEnd_[l] = (l + 1 < count && chainEnd_[l + 1] >= 0 && continues(l)) ? chainEnd_[l + 1] : l;
  }
}

int Texture::topLevel(const SamplerState& sampler) const {
  const int base = sampler.baseLevel;
  if (type_ == TextureType::kRect) return base;
  if (base < 0 || size_t(base) >= lastLevel_.size()) return base;
  return std::min(lastLevel_[base], sampler.maxLevel);
}

bool Texture::isComplete(const SamplerState& sampler) const {
  const int base = sampler.baseLevel;
  if (base < 0 || base >= levelCount() || base > sampler.maxLevel) return false;
  if (size_t(base) >= chainEnd_.size() || chainEnd_[base] < 0) return false;
  // Rectangle textures have only level 0 and are never mipmapped (ARB_texture_rectangle).
  const bool mipmapped =
      type_ != TextureType::kRect && sampler.minFilter != Filter::Nearest && sampler.minFilter != Filter::Linear;
  if (format_ == Format::RGBA32I &&
      (sampler.magFilter != Filter::Nearest ||
       (sampler.minFilter != Filter::Nearest && sampler.minFilter != Filter::NearestMipmapNearest)))
    return false;
  // Without mipmapping only level_base is read; with it, every level base..q must be there.
  if (!mipmapped) return true;
  return chainEnd_[base] >= topLevel(sampler);
}

}  // namespace glint
