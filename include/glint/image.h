// Images: the storage behind texture levels, framebuffer attachments and renderbuffers.
// An Image is a 1-3 dimensional array of texels of one Format, rows bottom-up as GL numbers them
// (row 0 is window y = 0). Storage is 64-byte aligned and padded so SIMD loads may run past the
// last texel of a row without leaving the allocation.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>

namespace glint {

enum class Format : uint8_t {
  RGBA8,     // 4 x unorm8, R at the lowest address
  RGB8,      // 3 x unorm8
  LA8,       // luminance, alpha: 2 x unorm8
  A8,        // alpha: unorm8
  L8,        // luminance: unorm8
  I8,        // intensity: unorm8 (r = g = b = a = I)
  RGBA32F,   // 4 x float32
  // 4 x 32-bit integers, signed or unsigned as their reader takes them (GL integer textures).
  // Sampling copies them bit for bit into the float lanes and never filters them.
  RGBA32I,
  Depth24,   // uint32 holding a 24-bit unorm depth in bits 0..23
  Depth32F,  // float32 depth
  Stencil8,  // uint8
};

constexpr int bytesPerTexel(Format format) {
  switch (format) {
    case Format::RGBA8: return 4;
    case Format::RGB8: return 3;
    case Format::LA8: return 2;
    case Format::A8:
    case Format::L8:
    case Format::I8:
    case Format::Stencil8: return 1;
    case Format::RGBA32F:
    case Format::RGBA32I: return 16;
    case Format::Depth24:
    case Format::Depth32F: return 4;
  }
  return 4;
}
bool isDepthFormat(Format format);
const char* formatName(Format format);

// Frees an Image's aligned storage; a view's (owned = false) belongs to someone else.
struct ImageStorageFree {
  bool owned = true;
  void operator()(uint8_t* p) const;
};

class Image {
 public:
  Image() = default;
  Image(Format format, int width, int height = 1, int depth = 1);
  Image(const Image&);
  Image& operator=(const Image&);
  Image(Image&&) noexcept = default;
  Image& operator=(Image&&) noexcept = default;
  // A 2D image over `width` x `height` texels of `format` at `data`, which stays owned elsewhere
  // and must outlive the view: one layer of an array texture or one slice of a 3D texture used as
  // a render target. Copies of a view own their texels.
  static Image view(Format format, int width, int height, uint8_t* data);

  Format format() const { return format_; }
  int width() const { return width_; }
  int height() const { return height_; }
  int depth() const { return depth_; }
  bool empty() const { return width_ == 0; }
  size_t rowBytes() const { return rowBytes_; }
  size_t sliceBytes() const { return rowBytes_ * size_t(height_); }
  size_t sizeBytes() const { return sliceBytes() * size_t(depth_); }

  uint8_t* data() { return storage_.get(); }
  const uint8_t* data() const { return storage_.get(); }
  uint8_t* texel(int x, int y, int z = 0) {
    return data() + size_t(z) * sliceBytes() + size_t(y) * rowBytes_ + size_t(x) * bytesPerTexel(format_);
  }
  const uint8_t* texel(int x, int y, int z = 0) const {
    return data() + size_t(z) * sliceBytes() + size_t(y) * rowBytes_ + size_t(x) * bytesPerTexel(format_);
  }
  template <class T>
  T* row(int y, int z = 0) {
    return reinterpret_cast<T*>(texel(0, y, z));
  }
  template <class T>
  const T* row(int y, int z = 0) const {
    return reinterpret_cast<const T*>(texel(0, y, z));
  }

 private:
  Format format_ = Format::RGBA8;
  int width_ = 0, height_ = 0, depth_ = 0;
  size_t rowBytes_ = 0;
  std::unique_ptr<uint8_t[], ImageStorageFree> storage_;
};

}  // namespace glint
