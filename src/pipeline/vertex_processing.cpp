// Vertex fetch and shading (see vertex_processing.h).
#include "pipeline/vertex_processing.h"

#include "pipeline/setup.h"

#include <algorithm>
#include <cstring>
#include <limits>
#include <type_traits>
#include <utility>

namespace glint::pipeline {

namespace {

int componentBytes(ComponentType t) {
  switch (t) {
    case ComponentType::Float32: return 4;
    case ComponentType::Float64: return 8;
    case ComponentType::Int8:
    case ComponentType::UInt8: return 1;
    case ComponentType::Int16:
    case ComponentType::UInt16: return 2;
    case ComponentType::Int32:
    case ComponentType::UInt32: return 4;
  }
  return 4;
}

// GL 1.5 Table 2.9: c/(2^b - 1) for unsigned, (2c + 1)/(2^b - 1) for signed.
template <class T>
float convertComponent(const uint8_t* p, bool normalized) {
  T v;
  std::memcpy(&v, p, sizeof v);
  if constexpr (std::is_floating_point_v<T>) {
    return float(v);
  } else {
    if (!normalized) return float(v);
    constexpr double maxU = double(std::numeric_limits<std::make_unsigned_t<T>>::max());
    if constexpr (std::is_signed_v<T>) return float((2.0 * double(v) + 1.0) / maxU);
    return float(double(v) / maxU);
  }
}

float readComponent(const VertexAttribute& a, const uint8_t* p) {
  switch (a.type) {
    case ComponentType::Float32: return convertComponent<float>(p, false);
    case ComponentType::Float64: return convertComponent<double>(p, false);
    case ComponentType::Int8: return convertComponent<int8_t>(p, a.normalized);
    case ComponentType::UInt8: return convertComponent<uint8_t>(p, a.normalized);
    case ComponentType::Int16: return convertComponent<int16_t>(p, a.normalized);
    case ComponentType::UInt16: return convertComponent<uint16_t>(p, a.normalized);
    case ComponentType::Int32: return convertComponent<int32_t>(p, a.normalized);
    case ComponentType::UInt32: return convertComponent<uint32_t>(p, a.normalized);
  }
  return 0.0f;
}

// The general path: any type, any lane partly or wholly out of bounds.
void fetchOneGeneral(const VertexAttribute& a, const uint32_t* ids, int count, Vec4v& out) {
  const int comps = std::clamp(a.components, 1, 4);
  const size_t elementBytes = size_t(componentBytes(a.type)) * size_t(comps);
  const size_t stride = a.stride > 0 ? size_t(a.stride) : elementBytes;
  const auto* base = static_cast<const uint8_t*>(a.data);
  float lanes[4][simd::kLanes];
  for (int lane = 0; lane < simd::kLanes; ++lane) {
    float v[4] = {0.0f, 0.0f, 0.0f, 1.0f};
    if (lane < count) {
      size_t offset = size_t(ids[lane]) * stride;
      // Robust access: an element not wholly inside the buffer reads as zeros.
      if (offset / stride == ids[lane] && offset + elementBytes <= a.sizeBytes) {
        const uint8_t* p = base + offset;
        if (a.type == ComponentType::Float32) {
          std::memcpy(v, p, elementBytes);
        } else {
          int bytes = componentBytes(a.type);
          for (int c = 0; c < comps; ++c) v[c] = readComponent(a, p + c * bytes);
        }
        if (a.bgra && comps == 4) std::swap(v[0], v[2]);
      } else {
        v[0] = v[1] = v[2] = v[3] = 0.0f;
      }
    }
    for (int c = 0; c < 4; ++c) lanes[c][lane] = v[c];
  }
  out.x = simd::Float::load(lanes[0]);
  out.y = simd::Float::load(lanes[1]);
  out.z = simd::Float::load(lanes[2]);
  out.w = simd::Float::load(lanes[3]);
}

// A block whose `count` elements all lie inside the buffer: the component count and type are
// fixed at compile time, so the per-lane work is kComps plain loads (no switch, no bounds test),
// and integer normalization runs on the vector. Lanes from count on read (0, 0, 0, 1), as in the
// general path. Float division by 2^b - 1 gives the same float as the general path's double
// division for 8- and 16-bit values (checked for every value by pipeline_vertex_fetch_test).
template <class T, int kComps>
void fetchBlock(const uint8_t* base, size_t stride, const uint32_t* ids, int count, bool normalized, Vec4v& out) {
  alignas(32) float lanes[kComps][simd::kLanes];
  if (count < simd::kLanes) {
    for (int c = 0; c < kComps; ++c)
      for (int lane = count; lane < simd::kLanes; ++lane) lanes[c][lane] = c == 3 ? 1.0f : 0.0f;
  }
  for (int lane = 0; lane < count; ++lane) {
    const uint8_t* p = base + size_t(ids[lane]) * stride;
    for (int c = 0; c < kComps; ++c) {
      T v;
      std::memcpy(&v, p + c * sizeof(T), sizeof(T));
      lanes[c][lane] = float(v);
    }
  }
  simd::Float r[4] = {simd::Float(0.0f), simd::Float(0.0f), simd::Float(0.0f), simd::Float(1.0f)};
  for (int c = 0; c < kComps; ++c) {
    r[c] = simd::Float::load(lanes[c]);
    if constexpr (std::is_integral_v<T>) {
      if (normalized) {
        // Lanes from count on hold 0 or 1 and must stay so.
        const simd::Float raw = r[c];
        constexpr float maxU = float(std::numeric_limits<std::make_unsigned_t<T>>::max());
        if constexpr (std::is_signed_v<T>)
          r[c] = (r[c] * simd::Float(2.0f) + simd::Float(1.0f)) / simd::Float(maxU);
        else
          r[c] = r[c] / simd::Float(maxU);
        if (count < simd::kLanes) r[c] = simd::select(simd::Mask::firstLanes(count), r[c], raw);
      }
    }
  }
  out = Vec4v(r[0], r[1], r[2], r[3]);
}

template <class T>
bool fetchBlockOfType(const uint8_t* base, size_t stride, const uint32_t* ids, int count, int comps, bool normalized,
                      Vec4v& out) {
  switch (comps) {
    case 1: fetchBlock<T, 1>(base, stride, ids, count, normalized, out); return true;
    case 2: fetchBlock<T, 2>(base, stride, ids, count, normalized, out); return true;
    case 3: fetchBlock<T, 3>(base, stride, ids, count, normalized, out); return true;
    case 4: fetchBlock<T, 4>(base, stride, ids, count, normalized, out); return true;
  }
  return false;
}

void fetchOne(const VertexAttribute& a, const uint32_t* ids, int count, Vec4v& out) {
  if (!a.data) {
    out = Vec4v(simd::Float(a.value.x), simd::Float(a.value.y), simd::Float(a.value.z), simd::Float(a.value.w));
    return;
  }
  if (count > 0 && a.components >= 1 && a.components <= 4) {
    const size_t elementBytes = size_t(componentBytes(a.type)) * size_t(a.components);
    const size_t stride = a.stride > 0 ? size_t(a.stride) : elementBytes;
    uint32_t maxId = ids[0];
    for (int lane = 1; lane < count; ++lane) maxId = std::max(maxId, ids[lane]);
    // In bounds for every active lane (and no overflow: maxId * stride fits in 64 bits).
    if (a.sizeBytes >= elementBytes && uint64_t(maxId) * stride <= a.sizeBytes - elementBytes) {
      const auto* base = static_cast<const uint8_t*>(a.data);
      bool done = false;
      switch (a.type) {
        case ComponentType::Float32: done = fetchBlockOfType<float>(base, stride, ids, count, a.components, false, out); break;
        case ComponentType::UInt8: done = fetchBlockOfType<uint8_t>(base, stride, ids, count, a.components, a.normalized, out); break;
        case ComponentType::Int8: done = fetchBlockOfType<int8_t>(base, stride, ids, count, a.components, a.normalized, out); break;
        case ComponentType::UInt16: done = fetchBlockOfType<uint16_t>(base, stride, ids, count, a.components, a.normalized, out); break;
        case ComponentType::Int16: done = fetchBlockOfType<int16_t>(base, stride, ids, count, a.components, a.normalized, out); break;
        default: break;  // 32-bit integers and doubles do not convert exactly in float: general path
      }
      if (done) {
        if (a.bgra && a.components == 4) std::swap(out.x, out.z);
        return;
      }
    }
  }
  fetchOneGeneral(a, ids, count, out);
}

}  // namespace

void fetchAttributes(std::span<const VertexAttribute> attributes, uint32_t attributeMask, const uint32_t* ids,
                     int count, VertexInput& in) {
  for (int i = 0; i < kMaxAttributes; ++i) {
    if (!(attributeMask & (1u << i))) continue;
    if (size_t(i) < attributes.size()) {
      fetchOne(attributes[size_t(i)], ids, count, in.attributes[i]);
    } else {
      in.attributes[i] = Vec4v(simd::Float(0.0f), simd::Float(0.0f), simd::Float(0.0f), simd::Float(1.0f));
    }
  }
}

uint32_t computeClipCode(const float* v, const VertexLayout& layout, const GuardBand& band,
                         const ClipPlanesInUse& planes) {
  const float x = v[0], y = v[1], z = v[2], w = v[3];
  uint32_t code = 0;
  // NaN coordinates fail every comparison below; make them fail the w plane so the clipper
  // discards them instead of letting them reach the rasterizer.
  if (!(w >= kMinW)) code |= kClipW;
  if (x < -w) code |= kClipLeft;
  if (x > w) code |= kClipRight;
  if (y < -w) code |= kClipBottom;
  if (y > w) code |= kClipTop;
  if (planes.near && z < -w) code |= kClipNear;
  if (planes.far && z > w) code |= kClipFar;
  if (!(x >= -band.x * w)) code |= kGuardLeft;
  if (!(x <= band.x * w)) code |= kGuardRight;
  if (!(y >= -band.y * w)) code |= kGuardBottom;
  if (!(y <= band.y * w)) code |= kGuardTop;
  if (!(z == z)) code |= kClipW;
  for (int i = 0; i < layout.clipDistanceCount; ++i)
    if ((planes.userMask >> i) & 1)
      if (!(v[VertexLayout::kClipDistance + i] >= 0.0f)) code |= kClipUser0 << i;
  return code;
}

namespace {

// computeClipCode on a whole block, straight from the shader's lanes (same comparisons, same
// NaN behaviour).
simd::Int blockClipCodes(const VertexOutput& v, const VertexLayout& layout, const GuardBand& band,
                         const ClipPlanesInUse& planes) {
  using simd::Float;
  using simd::Int;
  const Float x = v.position.x, y = v.position.y, z = v.position.z, w = v.position.w;
  auto bit = [](simd::Mask m, uint32_t b) { return m.bits & Int(int32_t(b)); };
  Int code = bit(~simd::greaterEqual(w, Float(kMinW)), kClipW);
  const Float negW = -w;
  code = code | bit(simd::lessThan(x, negW), kClipLeft) | bit(simd::greaterThan(x, w), kClipRight) |
         bit(simd::lessThan(y, negW), kClipBottom) | bit(simd::greaterThan(y, w), kClipTop);
  if (planes.near) code = code | bit(simd::lessThan(z, negW), kClipNear);
  if (planes.far) code = code | bit(simd::greaterThan(z, w), kClipFar);
  const Float gx = Float(band.x) * w, gy = Float(band.y) * w;
  const Float ngx = Float(-band.x) * w, ngy = Float(-band.y) * w;
  code = code | bit(~simd::greaterEqual(x, ngx), kGuardLeft) | bit(~simd::lessEqual(x, gx), kGuardRight) |
         bit(~simd::greaterEqual(y, ngy), kGuardBottom) | bit(~simd::lessEqual(y, gy), kGuardTop);
  code = code | bit(simd::isNan(z), kClipW);
  for (int i = 0; i < layout.clipDistanceCount; ++i)
    if ((planes.userMask >> i) & 1)
      code = code | bit(~simd::greaterEqual(v.clipDistance[i], Float(0.0f)), kClipUser0 << i);
  return code;
}

// The perspective division and viewport transform of a block (GL 1.5 section 2.11.1), the same
// float operations in the same order as PrimitiveSetup's scalar path. Lanes that must not be
// rasterized (w <= 0, non-finite or beyond twice the guard band) get invW = NaN.
void blockWindow(const VertexOutput& v, const Viewport& vp, int lanes, WindowVertex* dst) {
  using simd::Float;
  const Float w = v.position.w;
  const Float invW = Float(1.0f) / w;
  const Float nx = v.position.x * invW, ny = v.position.y * invW, nz = v.position.z * invW;
  const Float half(0.5f), one(1.0f);
  const Float x = Float(vp.x) + (nx + one) * half * Float(vp.width);
  const Float y = Float(vp.y) + (ny + one) * half * Float(vp.height);
  const Float z = Float(vp.nearDepth) + (nz + one) * half * Float(vp.farDepth - vp.nearDepth);
  const Float limit(2.0f * kGuardBandPixels);
  const simd::Mask valid = simd::greaterThan(w, Float(0.0f)) & simd::lessEqual(simd::abs(x), limit) &
                           simd::lessEqual(simd::abs(y), limit) &
                           simd::lessEqual(simd::abs(z), Float(std::numeric_limits<float>::max()));
  const Float marked = simd::select(valid, invW, Float(std::numeric_limits<float>::quiet_NaN()));
  alignas(32) float sx[simd::kLanes], sy[simd::kLanes], sz[simd::kLanes], sw[simd::kLanes];
  x.store(sx);
  y.store(sy);
  z.store(sz);
  marked.store(sw);
  for (int lane = 0; lane < lanes; ++lane) dst[lane] = WindowVertex{sx[lane], sy[lane], sz[lane], sw[lane]};
}

constexpr int kSoaSlots = VertexLayout::kClipDistance + kMaxClipDistances + kMaxVaryings;
using SoaBlock = float[kSoaSlots][simd::kLanes];
using TransposeFn = void (*)(const SoaBlock&, int lanes, int slots, float* dst);

// Stores lanes [0, lanes) of the slot rows as consecutive vertices of `slots` floats.
void transposeAny(const SoaBlock& soa, int lanes, int slots, float* dst) {
  for (int lane = 0; lane < lanes; ++lane, dst += slots)
    for (int k = 0; k < slots; ++k) dst[k] = soa[k][lane];
}
template <int kSlots>
void transposeFixed(const SoaBlock& soa, int lanes, int, float* dst) {
  for (int lane = 0; lane < lanes; ++lane, dst += kSlots)
    for (int k = 0; k < kSlots; ++k) dst[k] = soa[k][lane];
}

template <int... kSlots>
TransposeFn transposeTable(int slots, std::integer_sequence<int, kSlots...>) {
  TransposeFn fn = nullptr;
  ((slots == kSlots + VertexLayout::kClipDistance ? (fn = &transposeFixed<kSlots + VertexLayout::kClipDistance>) : fn), ...);
  return fn;
}

TransposeFn transposeFor(int slots) {
  // Vertices of up to 5 + 20 slots (position, point size and 20 varyings or clip distances).
  if (TransposeFn fn = transposeTable(slots, std::make_integer_sequence<int, 21>())) return fn;
  return &transposeAny;
}

}  // namespace

void shadeVertices(const VertexShadingJob& job, const uint32_t* ids, size_t count, ShadedVertices& out,
                   size_t outStart, uint8_t* edgeFlags) {
  const Program& program = *job.program;
  const VertexLayout& layout = out.layout();
  const int varyingOffset = layout.varyingOffset();
  // Output slots in AoS order: position, point size, clip distances, varyings.
  const int slotCount = layout.stride();
  VertexInput in;
  VertexOutput vout;
  alignas(32) SoaBlock soa;
  alignas(32) int32_t codes[simd::kLanes];
  const bool edgeFromAttribute = job.edgeFlagAttribute >= 0 && size_t(job.edgeFlagAttribute) < job.attributes.size();
  // An edge flag without an array is one value for the whole draw; no edge flag attribute is 1.
  const bool edgeConstant = !edgeFromAttribute || !job.attributes[size_t(job.edgeFlagAttribute)].data;
  const uint8_t edgeValue = edgeFromAttribute ? job.attributes[size_t(job.edgeFlagAttribute)].value.x != 0.0f : 1;
  // Lane-to-vertex transposes with the slot count known at compile time (fully unrolled) for the
  // common vertex sizes.
  auto transpose = transposeFor(slotCount);
  const bool withWindow = out.hasWindow() && job.viewport;
  for (size_t start = 0; start < count; start += simd::kLanes) {
    const int n = int(std::min<size_t>(simd::kLanes, count - start));
    const uint32_t* blockIds = ids + start;
    if (n == simd::kLanes) {
      in.vertexId = simd::Int::load(reinterpret_cast<const int32_t*>(blockIds));
      in.active = simd::Mask::all();
    } else {
      for (int lane = 0; lane < simd::kLanes; ++lane) in.vertexId.set(lane, int32_t(lane < n ? blockIds[lane] : 0));
      in.active = simd::Mask::firstLanes(n);
    }
    in.instanceId = job.instanceId;
    fetchAttributes(job.attributes, program.attributeMask, blockIds, n, in);
    vout.pointSize = simd::Float(1.0f);
    for (int i = 0; i < layout.clipDistanceCount; ++i) vout.clipDistance[i] = simd::Float(0.0f);
    program.vertex->run(in, vout);

    // Transpose the SoA result into AoS vertices.
    vout.position.x.store(soa[0]);
    vout.position.y.store(soa[1]);
    vout.position.z.store(soa[2]);
    vout.position.w.store(soa[3]);
    vout.pointSize.store(soa[VertexLayout::kPointSize]);
    for (int i = 0; i < layout.clipDistanceCount; ++i) vout.clipDistance[i].store(soa[VertexLayout::kClipDistance + i]);
    for (int i = 0; i < layout.varyingCount; ++i) vout.varyings[i].store(soa[varyingOffset + i]);
    blockClipCodes(vout, layout, job.guardBand, job.clipPlanes).store(codes);
    transpose(soa, n, slotCount, out.vertex(outStart + start));
    for (int lane = 0; lane < n; ++lane) out.code(outStart + start + size_t(lane)) = uint32_t(codes[lane]);
    if (withWindow) blockWindow(vout, *job.viewport, n, out.window() + outStart + start);
    if (edgeFlags) {
      if (edgeConstant) {
        std::memset(edgeFlags + start, edgeValue, size_t(n));
      } else {
        VertexInput flags;
        fetchAttributes(job.attributes, 1u << job.edgeFlagAttribute, blockIds, n, flags);
        for (int lane = 0; lane < n; ++lane)
          edgeFlags[start + size_t(lane)] = flags.attributes[job.edgeFlagAttribute].x[lane] != 0.0f;
      }
    }
  }
}

}  // namespace glint::pipeline
