// Post-vertex-shader vertices (AoS): what the vertex shader or the geometry shader produced,
// consumed by primitive assembly, the clipper and triangle setup. The vertex stage also stores
// each vertex's window coordinates once, so setup does not divide per primitive vertex.
//   [0..3] clip position, [4] point size, [5 .. 5+clipDistances) user clip distances, then varyings.
#pragma once

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <memory>
#include <vector>

#include "glint/pipeline.h"

namespace glint::pipeline {

struct VertexLayout {
  static constexpr int kPosition = 0;
  static constexpr int kPointSize = 4;
  static constexpr int kClipDistance = 5;
  int clipDistanceCount = 0;
  int varyingCount = 0;

  int varyingOffset() const { return kClipDistance + clipDistanceCount; }
  int stride() const { return varyingOffset() + varyingCount; }
};

// Clip codes: one bit per plane a vertex is outside of (GL 1.5 section 2.12).
enum ClipBit : uint32_t {
  kClipLeft = 1u << 0,  // x < -w   (view volume; used for trivial rejection)
  kClipRight = 1u << 1,
  kClipBottom = 1u << 2,
  kClipTop = 1u << 3,
  kClipNear = 1u << 4,  // z < -w
  kClipFar = 1u << 5,   // z > w
  kClipW = 1u << 6,     // w < kMinW: never reaches the divide
  kGuardLeft = 1u << 7,  // outside the guard band: must really be clipped
  kGuardRight = 1u << 8,
  kGuardBottom = 1u << 9,
  kGuardTop = 1u << 10,
  kClipUser0 = 1u << 11,  // user clip distance i < 0: bit 11 + i
};
inline constexpr uint32_t kViewVolumeBits = kClipLeft | kClipRight | kClipBottom | kClipTop | kClipNear | kClipFar;
inline constexpr uint32_t kMustClipBits = ~(kClipLeft | kClipRight | kClipBottom | kClipTop);
inline constexpr float kMinW = 1e-6f;

// Guard band extents in clip space: |x| <= guardX * w is rasterized directly.
struct GuardBand {
  float x = 1.0f, y = 1.0f;
};

struct ClipPlanesInUse {
  bool near = true, far = true;  // false with depth clamp
  uint8_t userMask = 0;
};

uint32_t computeClipCode(const float* v, const VertexLayout& layout, const GuardBand& band,
                         const ClipPlanesInUse& planes);

// A vertex after the perspective division and viewport transform (GL 1.5 section 2.11.1).
// invW = NaN marks a vertex that must not reach the rasterizer: w <= 0, or non-finite or
// far-out window coordinates (see windowValid).
struct WindowVertex {
  float x, y, z, invW;
};

inline bool windowValid(const WindowVertex& w) { return w.invW == w.invW; }

// Storage that grows without value-initialising what it adds: every element is written by
// its producer before it is read.
template <class T>
class GrowBuffer {
 public:
  void resize(size_t n) {
    if (n > capacity_) {
      size_t capacity = std::max(n, capacity_ * 2);
      auto grown = std::make_unique_for_overwrite<T[]>(capacity);
      if (size_) std::memcpy(grown.get(), data_.get(), size_ * sizeof(T));
      data_ = std::move(grown);
      capacity_ = capacity;
    }
    size_ = n;
  }
  void clear() { size_ = 0; }
  size_t size() const { return size_; }
  T* data() { return data_.get(); }
  const T* data() const { return data_.get(); }

 private:
  std::unique_ptr<T[]> data_;
  size_t size_ = 0, capacity_ = 0;
};

// A growable array of shaded vertices with their clip codes and, when the vertex stage
// computed them (hasWindow()), their window coordinates.
class ShadedVertices {
 public:
  void reset(const VertexLayout& layout, size_t reserve = 0) {
    layout_ = layout;
    stride_ = layout.stride();
    data_.clear();
    codes_.clear();
    window_.clear();
    hasWindow_ = false;
    (void)reserve;
  }
  const VertexLayout& layout() const { return layout_; }
  size_t size() const { return codes_.size(); }
  // Grows to n vertices; the new ones hold garbage until written. withWindow: keep window
  // coordinates too.
  void resize(size_t n, bool withWindow = false) {
    data_.resize(n * size_t(stride_));
    codes_.resize(n);
    hasWindow_ = withWindow;
    if (withWindow) window_.resize(n);
  }
  bool hasWindow() const { return hasWindow_; }
  float* vertex(size_t i) { return data_.data() + i * size_t(stride_); }
  const float* vertex(size_t i) const { return data_.data() + i * size_t(stride_); }
  uint32_t& code(size_t i) { return codes_.data()[i]; }
  uint32_t code(size_t i) const { return codes_.data()[i]; }
  WindowVertex* window() { return window_.data(); }
  const WindowVertex& window(size_t i) const { return window_.data()[i]; }
  size_t append() {
    const size_t slot = codes_.size();
    data_.resize(data_.size() + size_t(stride_));
    std::fill_n(vertex(slot), stride_, 0.0f);
    codes_.resize(slot + 1);
    codes_.data()[slot] = 0;
    hasWindow_ = false;
    return slot;
  }

 private:
  VertexLayout layout_;
  int stride_ = 5;
  bool hasWindow_ = false;
  GrowBuffer<float> data_;
  GrowBuffer<uint32_t> codes_;
  GrowBuffer<WindowVertex> window_;
};

}  // namespace glint::pipeline
