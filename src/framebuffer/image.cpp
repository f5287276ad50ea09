// Image storage: aligned, padded texel arrays (see include/glint/image.h).
#include "glint/image.h"

#include <cstdlib>
#include <cstring>
#include <new>

namespace glint {

namespace {
// Extra bytes after the last texel so a full SIMD load at the end of a row stays in the allocation.
constexpr size_t kPadding = 64;
constexpr size_t kAlignment = 64;
}  // namespace

bool isDepthFormat(Format format) { return format == Format::Depth24 || format == Format::Depth32F; }

const char* formatName(Format format) {
  switch (format) {
    case Format::RGBA8: return "RGBA8";
    case Format::RGB8: return "RGB8";
    case Format::LA8: return "LA8";
    case Format::A8: return "A8";
    case Format::L8: return "L8";
    case Format::I8: return "I8";
    case Format::RGBA32F: return "RGBA32F";
    case Format::RGBA32I: return "RGBA32I";
    case Format::Depth24: return "Depth24";
    case Format::Depth32F: return "Depth32F";
    case Format::Stencil8: return "Stencil8";
  }
  return "?";
}

void ImageStorageFree::operator()(uint8_t* p) const {
  if (owned) std::free(p);
}

Image Image::view(Format format, int width, int height, uint8_t* data) {
  Image v;
  if (width <= 0 || height <= 0 || !data) return v;
  v.format_ = format;
  v.width_ = width;
  v.height_ = height;
  v.depth_ = 1;
  v.rowBytes_ = size_t(width) * size_t(bytesPerTexel(format));
  v.storage_ = std::unique_ptr<uint8_t[], ImageStorageFree>(data, ImageStorageFree{false});
  return v;
}

Image::Image(Format format, int width, int height, int depth)
    : format_(format), width_(width), height_(height), depth_(depth) {
  if (width <= 0 || height <= 0 || depth <= 0) {
    width_ = height_ = depth_ = 0;
    return;
  }
  rowBytes_ = size_t(width) * size_t(bytesPerTexel(format));
  size_t bytes = sizeBytes() + kPadding;
  bytes = (bytes + kAlignment - 1) / kAlignment * kAlignment;
  auto* p = static_cast<uint8_t*>(std::aligned_alloc(kAlignment, bytes));
  if (!p) throw std::bad_alloc();
  std::memset(p, 0, bytes);
  storage_.reset(p);
}

Image::Image(const Image& o) : Image(o.format_, o.width_, o.height_, o.depth_) {
  if (!o.empty()) std::memcpy(data(), o.data(), sizeBytes());
}

Image& Image::operator=(const Image& o) {
  if (this != &o) *this = Image(o);
  return *this;
}

}  // namespace glint
