// Pixel storage, unpacking, packing and the pixel transfer operations (GL 1.5 spec sections 3.6
// and 4.3.2; see pixel_transfer.h for who calls what).
#include "gl/pixel_transfer.h"

#include <algorithm>
#include <cmath>
#include <cstring>

namespace glint::gl {

namespace {

// Where the elements of a group go: 0..3 = R, G, B, A; kLum = luminance (copied to R, G, B,
// "Conversion to RGB" in section 3.6.4); kSingle = index or depth value.
constexpr int kLum = 4;
constexpr int kSingle = 5;

struct FormatInfo {
  int count = 0;
  int dest[4] = {};
};

FormatInfo formatInfo(GLenum format) {
  switch (format) {
    case GL_COLOR_INDEX:
    case GL_STENCIL_INDEX:
    case GL_DEPTH_COMPONENT: return {1, {kSingle}};
    case GL_RED: return {1, {0}};
    case GL_GREEN: return {1, {1}};
    case GL_BLUE: return {1, {2}};
    case GL_ALPHA: return {1, {3}};
    case GL_LUMINANCE: return {1, {kLum}};
    case GL_LUMINANCE_ALPHA: return {2, {kLum, 3}};
    case GL_RGB: return {3, {0, 1, 2}};
    case GL_BGR: return {3, {2, 1, 0}};
    case GL_RGBA: return {4, {0, 1, 2, 3}};
    case GL_BGRA: return {4, {2, 1, 0, 3}};
    default: return {};
  }
}

// A type: the byte size of one element (for packed types, of the whole packed group), and for
// packed types the bit field of each component (component 0 = the format's first element).
struct TypeInfo {
  bool valid = false;
  int size = 0;
  bool packed = false;
  bool isSigned = false;
  bool isFloat = false;
  bool bitmap = false;
  int packedCount = 0;
  int shift[4] = {};
  int bits[4] = {};
};

// Packed types are named by their field widths from the most significant bit; _REV reverses the
// component order, so component 0 sits in the least significant bits (Table 3.8 / Figure 3.x).
TypeInfo packedInfo(int size, bool reversed, std::initializer_list<int> namedWidths) {
  TypeInfo t;
  t.valid = true;
  t.size = size;
  t.packed = true;
  t.packedCount = int(namedWidths.size());
  int widths[4];
  int n = 0;
  for (int w : namedWidths) widths[n++] = w;
  if (reversed) {
    int shift = 0;
    for (int i = 0; i < n; ++i) {
      t.bits[i] = widths[n - 1 - i];
      t.shift[i] = shift;
      shift += t.bits[i];
    }
  } else {
    int shift = size * 8;
    for (int i = 0; i < n; ++i) {
      t.bits[i] = widths[i];
      shift -= widths[i];
      t.shift[i] = shift;
    }
  }
  return t;
}

TypeInfo typeInfo(GLenum type) {
  TypeInfo t;
  t.valid = true;
  switch (type) {
    case GL_UNSIGNED_BYTE: t.size = 1; return t;
    case GL_BYTE: t.size = 1; t.isSigned = true; return t;
    case GL_UNSIGNED_SHORT: t.size = 2; return t;
    case GL_SHORT: t.size = 2; t.isSigned = true; return t;
    case GL_UNSIGNED_INT: t.size = 4; return t;
    case GL_INT: t.size = 4; t.isSigned = true; return t;
    case GL_FLOAT: t.size = 4; t.isFloat = true; return t;
    case GL_BITMAP: t.size = 1; t.bitmap = true; return t;
    case GL_UNSIGNED_BYTE_3_3_2: return packedInfo(1, false, {3, 3, 2});
    case GL_UNSIGNED_BYTE_2_3_3_REV: return packedInfo(1, true, {2, 3, 3});
    case GL_UNSIGNED_SHORT_5_6_5: return packedInfo(2, false, {5, 6, 5});
    case GL_UNSIGNED_SHORT_5_6_5_REV: return packedInfo(2, true, {5, 6, 5});
    case GL_UNSIGNED_SHORT_4_4_4_4: return packedInfo(2, false, {4, 4, 4, 4});
    case GL_UNSIGNED_SHORT_4_4_4_4_REV: return packedInfo(2, true, {4, 4, 4, 4});
    case GL_UNSIGNED_SHORT_5_5_5_1: return packedInfo(2, false, {5, 5, 5, 1});
    case GL_UNSIGNED_SHORT_1_5_5_5_REV: return packedInfo(2, true, {1, 5, 5, 5});
    case GL_UNSIGNED_INT_8_8_8_8: return packedInfo(4, false, {8, 8, 8, 8});
    case GL_UNSIGNED_INT_8_8_8_8_REV: return packedInfo(4, true, {8, 8, 8, 8});
    case GL_UNSIGNED_INT_10_10_10_2: return packedInfo(4, false, {10, 10, 10, 2});
    case GL_UNSIGNED_INT_2_10_10_10_REV: return packedInfo(4, true, {2, 10, 10, 10});
    default: return {};
  }
}

// Byte offsets of groups in client memory (section 3.6.4, "Unpacking"; 4.3.2 for packing).
struct Layout {
  const TypeInfo* type;
  int groupElements;  // n (1 for packed types)
  size_t rowStride;   // bytes (bitmaps: bytes per row)
  size_t imageStride;
  size_t start;        // bytes to the first group (bitmaps: to the first row)
  int firstBit;        // bitmaps: bit offset of the first group within a row

  size_t groupOffset(int x, int y, int z) const {
    return start + size_t(z) * imageStride + size_t(y) * rowStride + size_t(x) * groupElements * type->size;
  }
};

Layout computeLayout(const PixelStoreModes& s, const TypeInfo& type, int components, int w, int h, bool image3D) {
  Layout l{};
  l.type = &type;
  l.groupElements = type.packed ? 1 : components;
  const size_t rowGroups = size_t(s.rowLength > 0 ? s.rowLength : w);
  const size_t rows = size_t(image3D && s.imageHeight > 0 ? s.imageHeight : h);
  const size_t a = size_t(s.alignment);
  const size_t skipImages = image3D ? size_t(s.skipImages) : 0;
  if (type.bitmap) {
    // Each row starts on an `a`-byte boundary; SKIP_PIXELS counts bits.
    l.rowStride = a * ((rowGroups + 8 * a - 1) / (8 * a));
    l.imageStride = l.rowStride * rows;
    l.start = size_t(s.skipRows) * l.rowStride + skipImages * l.imageStride + size_t(s.skipPixels) / 8;
    l.firstBit = s.skipPixels % 8;
    return l;
  }
  const size_t es = size_t(type.size);
  const size_t n = size_t(l.groupElements);
  // k = n l when s >= a, else (a / s) ceil(s n l / a) elements.
  const size_t k = es >= a ? n * rowGroups : (a / es) * ((es * n * rowGroups + a - 1) / a);
  l.rowStride = k * es;
  l.imageStride = l.rowStride * rows;
  l.start = size_t(s.skipPixels) * n * es + size_t(s.skipRows) * l.rowStride + skipImages * l.imageStride;
  l.firstBit = 0;
  return l;
}

uint32_t loadElement(const uint8_t* p, int size, bool swap) {
  uint8_t b[4];
  std::memcpy(b, p, size_t(size));
  if (swap) std::reverse(b, b + size);
  switch (size) {
    case 1: return b[0];
    case 2: { uint16_t v; std::memcpy(&v, b, 2); return v; }
    default: { uint32_t v; std::memcpy(&v, b, 4); return v; }
  }
}

void storeElement(uint8_t* p, int size, bool swap, uint32_t value) {
  uint8_t b[4];
  switch (size) {
    case 1: b[0] = uint8_t(value); break;
    case 2: { uint16_t v = uint16_t(value); std::memcpy(b, &v, 2); break; }
    default: std::memcpy(b, &value, 4); break;
  }
  if (swap) std::reverse(b, b + size);
  std::memcpy(p, b, size_t(size));
}

// Table 2.9: unsigned c -> c / (2^b - 1); signed c -> (2c + 1) / (2^b - 1).
float normalizedFromElement(const TypeInfo& t, uint32_t raw) {
  if (t.isFloat) {
    float f;
    std::memcpy(&f, &raw, 4);
    return f;
  }
  const int bits = t.size * 8;
  const double maxValue = bits == 32 ? 4294967295.0 : double((1u << bits) - 1u);
  if (t.isSigned) {
    int32_t v = bits == 8 ? int32_t(int8_t(raw)) : bits == 16 ? int32_t(int16_t(raw)) : int32_t(raw);
    return float((2.0 * v + 1.0) / maxValue);
  }
  return float(double(raw) / maxValue);
}

// Index formats read elements as integers (floats as they are).
float indexFromElement(const TypeInfo& t, uint32_t raw) {
  if (t.isFloat) {
    float f;
    std::memcpy(&f, &raw, 4);
    return f;
  }
  if (t.isSigned) {
    const int bits = t.size * 8;
    return float(bits == 8 ? int32_t(int8_t(raw)) : bits == 16 ? int32_t(int16_t(raw)) : int32_t(raw));
  }
  return float(raw);
}

double roundHalfUp(double x) { return std::floor(x + 0.5); }

// Table 4.7: f in [0,1] -> unsigned round((2^b - 1) f), signed round(((2^b - 1) f - 1) / 2).
uint32_t elementFromNormalized(const TypeInfo& t, float f) {
  if (t.isFloat) {
    uint32_t raw;
    std::memcpy(&raw, &f, 4);
    return raw;
  }
  const int bits = t.size * 8;
  const double maxValue = bits == 32 ? 4294967295.0 : double((1u << bits) - 1u);
  if (t.isSigned) {
    double v = roundHalfUp((maxValue * double(f) - 1.0) / 2.0);
    v = std::clamp(v, -(maxValue + 1.0) / 2.0, (maxValue - 1.0) / 2.0);
    return uint32_t(int32_t(int64_t(v)));
  }
  return uint32_t(std::clamp(roundHalfUp(maxValue * double(f)), 0.0, maxValue));
}

uint32_t elementFromIndex(const TypeInfo& t, float index) {
  if (t.isFloat) {
    uint32_t raw;
    std::memcpy(&raw, &index, 4);
    return raw;
  }
  // Integer types take the index's integer part, masked to the type's width (section 4.3.2).
  const int64_t i = int64_t(std::floor(index));
  return uint32_t(uint64_t(i) & (t.size == 4 ? 0xffffffffull : ((1ull << (t.size * 8)) - 1)));
}

float lookup(const std::vector<float>& map, float c) {
  // MAP_COLOR: clamp to [0,1], then entry round(c * (size - 1)) (section 3.6.5).
  const float clamped = std::clamp(c, 0.0f, 1.0f);
  const int i = int(roundHalfUp(double(clamped) * double(map.size() - 1)));
  return map[size_t(i)];
}

float lookupIndex(const std::vector<float>& map, float index) {
  // Index maps are powers of two in size: the index is masked by size - 1.
  const int64_t i = int64_t(std::floor(index)) & int64_t(map.size() - 1);
  return map[size_t(i)];
}

float shiftIndex(const PixelTransferState& t, float index) {
  return float(std::ldexp(double(index), t.indexShift) + double(t.indexOffset));
}

bool isPowerOfTwo(int n) { return n > 0 && (n & (n - 1)) == 0; }

}  // namespace

int pixelMapIndex(GLenum map) {
  if (map < GL_PIXEL_MAP_I_TO_I || map > GL_PIXEL_MAP_A_TO_A) return -1;
  return int(map - GL_PIXEL_MAP_I_TO_I);
}

bool PixelTransferState::colorIsIdentity() const {
  return !mapColor && scale.x == 1.0f && scale.y == 1.0f && scale.z == 1.0f && scale.w == 1.0f && bias.x == 0.0f &&
         bias.y == 0.0f && bias.z == 0.0f && bias.w == 0.0f;
}

PixelKind pixelKindOf(GLenum format) {
  switch (format) {
    case GL_COLOR_INDEX: return PixelKind::ColorIndex;
    case GL_DEPTH_COMPONENT: return PixelKind::Depth;
    case GL_STENCIL_INDEX: return PixelKind::Stencil;
    default: return PixelKind::Color;
  }
}

int formatComponentCount(GLenum format) { return formatInfo(format).count; }

bool isPackedType(GLenum type) { return typeInfo(type).packed; }

GLenum validateFormatType(GLenum format, GLenum type) {
  const FormatInfo f = formatInfo(format);
  const TypeInfo t = typeInfo(type);
  if (f.count == 0 || !t.valid) return GL_INVALID_ENUM;
  if (t.bitmap && format != GL_COLOR_INDEX && format != GL_STENCIL_INDEX) return GL_INVALID_ENUM;
  if (t.packed) {
    // Table 3.8: three-component packed types pair with RGB, four-component ones with RGBA/BGRA.
    if (t.packedCount == 3 && format != GL_RGB) return GL_INVALID_OPERATION;
    if (t.packedCount == 4 && format != GL_RGBA && format != GL_BGRA) return GL_INVALID_OPERATION;
  }
  return GL_NO_ERROR;
}

size_t pixelImageExtent(const PixelStoreModes& store, int w, int h, int d, GLenum format, GLenum type, bool image3D) {
  const TypeInfo t = typeInfo(type);
  const FormatInfo f = formatInfo(format);
  if (!t.valid || f.count == 0 || w <= 0 || h <= 0 || d <= 0) return 0;
  const Layout l = computeLayout(store, t, f.count, w, h, image3D);
  if (t.bitmap) {
    const size_t lastBit = size_t(l.firstBit) + size_t(w) - 1;
    return l.start + size_t(d - 1) * l.imageStride + size_t(h - 1) * l.rowStride + lastBit / 8 + 1;
  }
  return l.groupOffset(w - 1, h - 1, d - 1) + size_t(l.groupElements * t.size);
}

Vec4 transferColor(const PixelTransferState& t, Vec4 c) {
  c = c * t.scale + t.bias;
  if (t.mapColor) {
    c.x = lookup(t.maps[kMapRToR], c.x);
    c.y = lookup(t.maps[kMapGToG], c.y);
    c.z = lookup(t.maps[kMapBToB], c.z);
    c.w = lookup(t.maps[kMapAToA], c.w);
  }
  return c;
}

float transferDepth(const PixelTransferState& t, float d) { return d * t.depthScale + t.depthBias; }

float transferStencilIndex(const PixelTransferState& t, float index) {
  index = shiftIndex(t, index);
  if (t.mapStencil) index = lookupIndex(t.maps[kMapSToS], index);
  return index;
}

Vec4 colorIndexToRgba(const PixelTransferState& t, float index) {
  return {lookupIndex(t.maps[kMapIToR], index), lookupIndex(t.maps[kMapIToG], index),
          lookupIndex(t.maps[kMapIToB], index), lookupIndex(t.maps[kMapIToA], index)};
}

bool unpackImage(const PixelStoreModes& store, const PixelTransferState& transfer, int w, int h, int d, GLenum format,
                 GLenum type, const void* data, std::vector<Vec4>& out, GLenum* error, const UnpackOptions& options) {
  const GLenum err = validateFormatType(format, type);
  if (err != GL_NO_ERROR) {
    if (error) *error = err;
    return false;
  }
  w = std::max(w, 0);
  h = std::max(h, 0);
  d = std::max(d, 0);
  out.assign(size_t(w) * size_t(h) * size_t(d), Vec4{0.0f, 0.0f, 0.0f, 1.0f});
  if (out.empty() || data == nullptr) return true;

  const FormatInfo f = formatInfo(format);
  const TypeInfo t = typeInfo(type);
  const PixelKind kind = pixelKindOf(format);
  const Layout l = computeLayout(store, t, f.count, w, h, options.image3D);
  const uint8_t* base = static_cast<const uint8_t*>(data);

  size_t o = 0;
  for (int z = 0; z < d; ++z)
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x, ++o) {
        float elements[4] = {};
        if (t.bitmap) {
          const size_t bit = size_t(l.firstBit) + size_t(x);
          const uint8_t byte = base[l.start + size_t(z) * l.imageStride + size_t(y) * l.rowStride + bit / 8];
          const int shift = store.lsbFirst ? int(bit % 8) : 7 - int(bit % 8);
          elements[0] = float((byte >> shift) & 1);
        } else {
          const uint8_t* p = base + l.groupOffset(x, y, z);
          if (t.packed) {
            const uint32_t raw = loadElement(p, t.size, store.swapBytes);
            for (int i = 0; i < t.packedCount; ++i) {
              const uint32_t mask = (1u << t.bits[i]) - 1u;
              elements[i] = float((raw >> t.shift[i]) & mask) / float(mask);
            }
          } else {
            for (int i = 0; i < f.count; ++i) {
              const uint32_t raw = loadElement(p + i * t.size, t.size, store.swapBytes);
              elements[i] = kind == PixelKind::Color || kind == PixelKind::Depth ? normalizedFromElement(t, raw)
                                                                                : indexFromElement(t, raw);
            }
          }
        }

        Vec4& g = out[o];
        switch (kind) {
          case PixelKind::Color: {
            g = Vec4{0.0f, 0.0f, 0.0f, 1.0f};
            for (int i = 0; i < f.count; ++i) {
              if (f.dest[i] == kLum) {
                g.x = g.y = g.z = elements[i];
              } else {
                g[f.dest[i]] = elements[i];
              }
            }
            if (options.applyTransfer) g = transferColor(transfer, g);
            if (options.clampColor) g = clamp(g, 0.0f, 1.0f);
            break;
          }
          case PixelKind::ColorIndex: {
            float index = elements[0];
            if (options.applyTransfer) index = shiftIndex(transfer, index);
            if (options.indexToRgba) {
              g = colorIndexToRgba(transfer, index);
              if (options.clampColor) g = clamp(g, 0.0f, 1.0f);
            } else {
              g = Vec4{index, 0.0f, 0.0f, 1.0f};
            }
            break;
          }
          case PixelKind::Depth: {
            float depth = elements[0];
            if (options.applyTransfer) depth = transferDepth(transfer, depth);
            g = Vec4{std::clamp(depth, 0.0f, 1.0f), 0.0f, 0.0f, 1.0f};
            break;
          }
          case PixelKind::Stencil: {
            float index = elements[0];
            if (options.applyTransfer) index = transferStencilIndex(transfer, index);
            g = Vec4{index, 0.0f, 0.0f, 1.0f};
            break;
          }
        }
      }
  return true;
}

bool packImage(const PixelStoreModes& store, const PixelTransferState& transfer, int w, int h, int d, GLenum format,
               GLenum type, const Vec4* in, void* data, GLenum* error, const PackOptions& options) {
  GLenum err = validateFormatType(format, type);
  if (err == GL_NO_ERROR && format == GL_COLOR_INDEX) err = GL_INVALID_OPERATION;
  if (err != GL_NO_ERROR) {
    if (error) *error = err;
    return false;
  }
  if (w <= 0 || h <= 0 || d <= 0 || data == nullptr) return true;

  const FormatInfo f = formatInfo(format);
  const TypeInfo t = typeInfo(type);
  const PixelKind kind = pixelKindOf(format);
  const Layout l = computeLayout(store, t, f.count, w, h, options.image3D);
  uint8_t* base = static_cast<uint8_t*>(data);

  size_t o = 0;
  for (int z = 0; z < d; ++z)
    for (int y = 0; y < h; ++y) {
      if (t.bitmap) {
        // Bits not covered by a group keep their contents (only the written bits change).
        uint8_t* row = base + l.start + size_t(z) * l.imageStride + size_t(y) * l.rowStride;
        for (int x = 0; x < w; ++x, ++o) {
          float index = in[o].x;
          if (options.applyTransfer) index = transferStencilIndex(transfer, index);
          const size_t bit = size_t(l.firstBit) + size_t(x);
          const int shift = store.lsbFirst ? int(bit % 8) : 7 - int(bit % 8);
          const uint8_t mask = uint8_t(1u << shift);
          if (int64_t(std::floor(index)) & 1)
            row[bit / 8] |= mask;
          else
            row[bit / 8] &= uint8_t(~mask);
        }
        continue;
      }
      for (int x = 0; x < w; ++x, ++o) {
        uint8_t* p = base + l.groupOffset(x, y, z);
        float elements[4] = {};
        switch (kind) {
          case PixelKind::Color: {
            Vec4 c = in[o];
            if (options.applyTransfer) c = transferColor(transfer, c);
            if (options.clampColor) c = clamp(c, 0.0f, 1.0f);
            for (int i = 0; i < f.count; ++i) {
              if (f.dest[i] == kLum) {
                // Section 4.3.2: L = R + G + B, clamped; glGetTexImage takes L from R (6.1.4).
                elements[i] = options.luminanceFromRed ? c.x : std::min(c.x + c.y + c.z, 1.0f);
              } else {
                elements[i] = c[f.dest[i]];
              }
            }
            break;
          }
          case PixelKind::Depth: {
            float depth = in[o].x;
            if (options.applyTransfer) depth = transferDepth(transfer, depth);
            elements[0] = std::clamp(depth, 0.0f, 1.0f);
            break;
          }
          case PixelKind::Stencil: {
            float index = in[o].x;
            if (options.applyTransfer) index = transferStencilIndex(transfer, index);
            elements[0] = index;
            break;
          }
          case PixelKind::ColorIndex: break;
        }
        if (t.packed) {
          uint32_t raw = 0;
          for (int i = 0; i < t.packedCount; ++i) {
            const uint32_t mask = (1u << t.bits[i]) - 1u;
            const uint32_t c = uint32_t(roundHalfUp(double(elements[i]) * double(mask)));
            raw |= (std::min(c, mask) & mask) << t.shift[i];
          }
          storeElement(p, t.size, store.swapBytes, raw);
        } else {
          for (int i = 0; i < f.count; ++i) {
            const uint32_t raw =
                kind == PixelKind::Stencil ? elementFromIndex(t, elements[i]) : elementFromNormalized(t, elements[i]);
            storeElement(p + i * t.size, t.size, store.swapBytes, raw);
          }
        }
      }
    }
  return true;
}

// ---------------------------------------------------------------------------------------------
// State

GLenum setPixelStore(PixelState& state, GLenum pname, double value) {
  const bool packing = pname >= GL_PACK_SWAP_BYTES && pname <= GL_PACK_ALIGNMENT;
  const bool packing3D = pname == GL_PACK_SKIP_IMAGES || pname == GL_PACK_IMAGE_HEIGHT;
  PixelStoreModes& m = packing || packing3D ? state.pack : state.unpack;
  const int i = int(std::lround(value));
  auto nonNegative = [&](int& field) {
    if (i < 0) return GLenum(GL_INVALID_VALUE);
    field = i;
    return GLenum(GL_NO_ERROR);
  };
  switch (pname) {
    case GL_PACK_SWAP_BYTES:
    case GL_UNPACK_SWAP_BYTES: m.swapBytes = value != 0.0; return GL_NO_ERROR;
    case GL_PACK_LSB_FIRST:
    case GL_UNPACK_LSB_FIRST: m.lsbFirst = value != 0.0; return GL_NO_ERROR;
    case GL_PACK_ROW_LENGTH:
    case GL_UNPACK_ROW_LENGTH: return nonNegative(m.rowLength);
    case GL_PACK_IMAGE_HEIGHT:
    case GL_UNPACK_IMAGE_HEIGHT: return nonNegative(m.imageHeight);
    case GL_PACK_SKIP_ROWS:
    case GL_UNPACK_SKIP_ROWS: return nonNegative(m.skipRows);
    case GL_PACK_SKIP_PIXELS:
    case GL_UNPACK_SKIP_PIXELS: return nonNegative(m.skipPixels);
    case GL_PACK_SKIP_IMAGES:
    case GL_UNPACK_SKIP_IMAGES: return nonNegative(m.skipImages);
    case GL_PACK_ALIGNMENT:
    case GL_UNPACK_ALIGNMENT:
      if (i != 1 && i != 2 && i != 4 && i != 8) return GL_INVALID_VALUE;
      m.alignment = i;
      return GL_NO_ERROR;
    default: return GL_INVALID_ENUM;
  }
}

GLenum setPixelTransfer(PixelState& state, GLenum pname, double value) {
  PixelTransferState& t = state.transfer;
  const float f = float(value);
  switch (pname) {
    case GL_MAP_COLOR: t.mapColor = value != 0.0; return GL_NO_ERROR;
    case GL_MAP_STENCIL: t.mapStencil = value != 0.0; return GL_NO_ERROR;
    case GL_INDEX_SHIFT: t.indexShift = int(std::lround(value)); return GL_NO_ERROR;
    case GL_INDEX_OFFSET: t.indexOffset = int(std::lround(value)); return GL_NO_ERROR;
    case GL_RED_SCALE: t.scale.x = f; return GL_NO_ERROR;
    case GL_GREEN_SCALE: t.scale.y = f; return GL_NO_ERROR;
    case GL_BLUE_SCALE: t.scale.z = f; return GL_NO_ERROR;
    case GL_ALPHA_SCALE: t.scale.w = f; return GL_NO_ERROR;
    case GL_RED_BIAS: t.bias.x = f; return GL_NO_ERROR;
    case GL_GREEN_BIAS: t.bias.y = f; return GL_NO_ERROR;
    case GL_BLUE_BIAS: t.bias.z = f; return GL_NO_ERROR;
    case GL_ALPHA_BIAS: t.bias.w = f; return GL_NO_ERROR;
    case GL_DEPTH_SCALE: t.depthScale = f; return GL_NO_ERROR;
    case GL_DEPTH_BIAS: t.depthBias = f; return GL_NO_ERROR;
    default: return GL_INVALID_ENUM;
  }
}

GLenum setPixelMap(PixelState& state, GLenum map, int mapsize, const float* values) {
  const int index = pixelMapIndex(map);
  if (index < 0) return GL_INVALID_ENUM;
  if (mapsize < 1 || mapsize > kMaxPixelMapTable) return GL_INVALID_VALUE;
  // Section 3.6.3: I_TO_* and S_TO_S maps must be powers of two in size.
  if (index <= kMapIToA && !isPowerOfTwo(mapsize)) return GL_INVALID_VALUE;
  std::vector<float>& m = state.transfer.maps[size_t(index)];
  m.assign(values, values + mapsize);
  if (index >= kMapIToR)
    for (float& v : m) v = std::clamp(v, 0.0f, 1.0f);
  return GL_NO_ERROR;
}

int getPixelStateValues(const PixelState& state, GLenum pname, double* out) {
  auto store = [&](const PixelStoreModes& m, GLenum p) -> int {
    switch (p) {
      case GL_UNPACK_SWAP_BYTES: out[0] = m.swapBytes; return 1;
      case GL_UNPACK_LSB_FIRST: out[0] = m.lsbFirst; return 1;
      case GL_UNPACK_ROW_LENGTH: out[0] = m.rowLength; return 1;
      case GL_UNPACK_IMAGE_HEIGHT: out[0] = m.imageHeight; return 1;
      case GL_UNPACK_SKIP_ROWS: out[0] = m.skipRows; return 1;
      case GL_UNPACK_SKIP_PIXELS: out[0] = m.skipPixels; return 1;
      case GL_UNPACK_SKIP_IMAGES: out[0] = m.skipImages; return 1;
      case GL_UNPACK_ALIGNMENT: out[0] = m.alignment; return 1;
      default: return 0;
    }
  };
  // Map the pack pnames onto the unpack ones (both blocks are in the same order in gl.h).
  switch (pname) {
    case GL_PACK_SWAP_BYTES: return store(state.pack, GL_UNPACK_SWAP_BYTES);
    case GL_PACK_LSB_FIRST: return store(state.pack, GL_UNPACK_LSB_FIRST);
    case GL_PACK_ROW_LENGTH: return store(state.pack, GL_UNPACK_ROW_LENGTH);
    case GL_PACK_IMAGE_HEIGHT: return store(state.pack, GL_UNPACK_IMAGE_HEIGHT);
    case GL_PACK_SKIP_ROWS: return store(state.pack, GL_UNPACK_SKIP_ROWS);
    case GL_PACK_SKIP_PIXELS: return store(state.pack, GL_UNPACK_SKIP_PIXELS);
    case GL_PACK_SKIP_IMAGES: return store(state.pack, GL_UNPACK_SKIP_IMAGES);
    case GL_PACK_ALIGNMENT: return store(state.pack, GL_UNPACK_ALIGNMENT);
    default: break;
  }
  if (int n = store(state.unpack, pname)) return n;

  const PixelTransferState& t = state.transfer;
  const RasterPosState& r = state.raster;
  auto vec4 = [&](Vec4 v) {
    for (int i = 0; i < 4; ++i) out[i] = v[i];
    return 4;
  };
  switch (pname) {
    case GL_MAP_COLOR: out[0] = t.mapColor; return 1;
    case GL_MAP_STENCIL: out[0] = t.mapStencil; return 1;
    case GL_INDEX_SHIFT: out[0] = t.indexShift; return 1;
    case GL_INDEX_OFFSET: out[0] = t.indexOffset; return 1;
    case GL_RED_SCALE: out[0] = t.scale.x; return 1;
    case GL_GREEN_SCALE: out[0] = t.scale.y; return 1;
    case GL_BLUE_SCALE: out[0] = t.scale.z; return 1;
    case GL_ALPHA_SCALE: out[0] = t.scale.w; return 1;
    case GL_RED_BIAS: out[0] = t.bias.x; return 1;
    case GL_GREEN_BIAS: out[0] = t.bias.y; return 1;
    case GL_BLUE_BIAS: out[0] = t.bias.z; return 1;
    case GL_ALPHA_BIAS: out[0] = t.bias.w; return 1;
    case GL_DEPTH_SCALE: out[0] = t.depthScale; return 1;
    case GL_DEPTH_BIAS: out[0] = t.depthBias; return 1;
    case GL_ZOOM_X: out[0] = state.zoomX; return 1;
    case GL_ZOOM_Y: out[0] = state.zoomY; return 1;
    case GL_MAX_PIXEL_MAP_TABLE: out[0] = kMaxPixelMapTable; return 1;
    case GL_CURRENT_RASTER_POSITION: return vec4(r.window);
    case GL_CURRENT_RASTER_POSITION_VALID: out[0] = r.valid; return 1;
    case GL_CURRENT_RASTER_DISTANCE: out[0] = r.distance; return 1;
    case GL_CURRENT_RASTER_COLOR: return vec4(r.color);
    case GL_CURRENT_RASTER_SECONDARY_COLOR: return vec4(r.secondaryColor);
    case GL_CURRENT_RASTER_INDEX: out[0] = r.index; return 1;
    case GL_CURRENT_RASTER_TEXTURE_COORDS: return vec4(r.texCoord);
    case GL_ACCUM_CLEAR_VALUE: return vec4(state.accum.clearValue);
    default: break;
  }
  if (pname >= GL_PIXEL_MAP_I_TO_I_SIZE && pname <= GL_PIXEL_MAP_A_TO_A_SIZE) {
    out[0] = double(t.maps[size_t(pname - GL_PIXEL_MAP_I_TO_I_SIZE)].size());
    return 1;
  }
  return 0;
}

}  // namespace glint::gl
