// Pixel storage and pixel transfer (GL 1.5 spec sections 3.6.1-3.6.5 and 4.3.2): the state set by
// glPixelStore, glPixelTransfer, glPixelMap and glPixelZoom, and the two conversions every pixel
// path shares:
//   unpackImage: client memory (format x type, unpack store modes) -> float groups after the
//                pixel transfer operations (glDrawPixels, glTexImage*, glBitmap, glPolygonStipple);
//   packImage:   float groups -> client memory (pack store modes) (glReadPixels, glGetTexImage).
// Also the per-context state of the pixel operations (raster position, accumulation buffer) as one
// struct, PixelState, that GlContext embeds. Consumed by pixels.cpp, accum.cpp and the texture
// upload entry points of gl-state.
#pragma once

#include <GL/gl.h>
#include <GL/glext.h>

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "glint/image.h"
#include "glint/math.h"

namespace glint::gl {

// glPixelStore: one set for unpacking (client -> GL) and one for packing (GL -> client).
struct PixelStoreModes {
  bool swapBytes = false;
  bool lsbFirst = false;
  int rowLength = 0;
  int imageHeight = 0;
  int skipRows = 0;
  int skipPixels = 0;
  int skipImages = 0;
  int alignment = 4;
};

// The ten pixel maps of Table 3.3, indexed by (GL_PIXEL_MAP_I_TO_I + i).
inline constexpr int kPixelMapCount = 10;
inline constexpr int kMaxPixelMapTable = 256;  // GL_MAX_PIXEL_MAP_TABLE
enum PixelMapIndex : int {
  kMapIToI = 0, kMapSToS, kMapIToR, kMapIToG, kMapIToB, kMapIToA, kMapRToR, kMapGToG, kMapBToB, kMapAToA,
};
// Maps GL_PIXEL_MAP_* to its index, or -1.
int pixelMapIndex(GLenum map);

struct PixelTransferState {
  bool mapColor = false;    // GL_MAP_COLOR
  bool mapStencil = false;  // GL_MAP_STENCIL
  int indexShift = 0;
  int indexOffset = 0;
  Vec4 scale{1.0f, 1.0f, 1.0f, 1.0f};  // GL_RED_SCALE ... GL_ALPHA_SCALE
  Vec4 bias{0.0f, 0.0f, 0.0f, 0.0f};
  float depthScale = 1.0f;
  float depthBias = 0.0f;
  // Each map starts with one entry of value 0 (Table 6.20). Index maps hold index values; colour
  // maps hold [0,1] floats.
  std::array<std::vector<float>, kPixelMapCount> maps = [] {
    std::array<std::vector<float>, kPixelMapCount> m;
    for (auto& v : m) v.assign(1, 0.0f);
    return m;
  }();

  // Whether any colour transfer operation differs from identity (fast paths skip them).
  bool colorIsIdentity() const;
};

// The current raster position (section 2.13): window coordinates, validity, distance and the
// associated data, all captured when glRasterPos / glWindowPos is called.
struct RasterPosState {
  Vec4 window{0.0f, 0.0f, 0.0f, 1.0f};  // x, y, z in [0,1], w = clip w
  bool valid = true;
  float distance = 0.0f;  // eye-space distance, for fog
  Vec4 color{1.0f, 1.0f, 1.0f, 1.0f};
  Vec4 secondaryColor{0.0f, 0.0f, 0.0f, 1.0f};
  float index = 1.0f;
  Vec4 texCoord{0.0f, 0.0f, 0.0f, 1.0f};  // unit 0 (all units share it unless set per unit)
  std::array<Vec4, 8> texCoords = [] {
    std::array<Vec4, 8> t;
    t.fill(Vec4{0.0f, 0.0f, 0.0f, 1.0f});
    return t;
  }();
};

// The accumulation buffer (section 4.2.4): float RGBA, sized to the drawable on first use.
struct AccumState {
  Vec4 clearValue{0.0f, 0.0f, 0.0f, 0.0f};
  Image buffer;  // RGBA32F, empty until first cleared or accumulated into
};

// Everything the pixel operations keep per context; GlContext embeds one of these.
struct PixelState {
  PixelStoreModes pack;
  PixelStoreModes unpack;
  PixelTransferState transfer;
  float zoomX = 1.0f, zoomY = 1.0f;  // glPixelZoom
  RasterPosState raster;
  AccumState accum;
};

// ---------------------------------------------------------------------------------------------
// Formats and types

// What a pixel format carries.
enum class PixelKind : uint8_t { Color, ColorIndex, Depth, Stencil, DepthStencil };
PixelKind pixelKindOf(GLenum format);
// Number of components per group for `format` (0 for an unknown format).
int formatComponentCount(GLenum format);
bool isPackedType(GLenum type);
// Section 3.6.4's errors for a format/type pair: GL_INVALID_ENUM for an unknown format or type,
// or BITMAP with a format other than COLOR_INDEX / STENCIL_INDEX; GL_INVALID_OPERATION for a
// packed type with a format it does not fit (Table 3.8). GL_NO_ERROR when the pair is valid.
GLenum validateFormatType(GLenum format, GLenum type);
// Bytes from `data` to one past the last byte an image of w x h x d groups touches with these
// store modes (for bounds checks against buffer objects).
size_t pixelImageExtent(const PixelStoreModes& store, int w, int h, int d, GLenum format, GLenum type,
                        bool image3D = false);

// ---------------------------------------------------------------------------------------------
// Unpack and pack

struct UnpackOptions {
  bool applyTransfer = true;  // scale/bias, shift/offset, maps
  bool clampColor = true;     // final conversion clamps colour to [0,1] (textures clamp too)
  bool indexToRgba = true;    // COLOR_INDEX: look up through I_TO_R/G/B/A (RGBA mode)
  bool image3D = false;       // SKIP_IMAGES / IMAGE_HEIGHT apply only to 3D images
  // Signed integer types convert as max(c / (2^(b-1) - 1), -1) (GL 4.2 equation 2.2, what Mesa
  // uses for signed normalized textures) instead of GL 1.5's (2c + 1) / (2^b - 1).
  bool signedMaxConversion = false;
};

// Reads w x h x d groups of `format`/`type` from `data` per `store` and converts them to floats
// after the pixel transfer operations of section 3.6.5:
//   colour formats -> RGBA (missing R,G,B = 0, A = 1; luminance copied to R, G, B);
//   COLOR_INDEX    -> RGBA through the index maps (indexToRgba), else the index in x;
//   DEPTH_COMPONENT-> depth in x (scaled, biased, clamped to [0,1]);
//   STENCIL_INDEX  -> stencil index in x (shifted, offset, mapped);
//   DEPTH_STENCIL  -> depth in x, stencil index in y;
//   *_INTEGER      -> each component's value as a 32-bit integer pattern in the float (signed
//                     types sign-extended, unsigned ones zero-extended; missing G, B = 0, A = 1),
//                     no transfer, no clamping (GL 3.3 section 3.7.4).
// out[(z * h + y) * w + x], row y = 0 first (bottom-up, as GL reads client memory). Returns false
// and sets *error on an invalid format/type pair (nothing written).
bool unpackImage(const PixelStoreModes& store, const PixelTransferState& transfer, int w, int h, int d,
                 GLenum format, GLenum type, const void* data, std::vector<Vec4>& out, GLenum* error,
                 const UnpackOptions& options = {});

struct PackOptions {
  bool applyTransfer = true;     // glReadPixels applies transfer; glGetTexImage does not
  bool luminanceFromRed = false;  // glGetTexImage: L = R (section 6.1.4); ReadPixels: L = R+G+B
  bool image3D = false;
  bool integerSigned = false;  // *_INTEGER formats: the groups' 32-bit patterns are signed integers
  // Colours clamped to [0, 1] after the transfer (GL 3.0 4.3.2: CLAMP_READ_COLOR, TRUE or
  // FIXED_ONLY with a fixed-point buffer); the integer conversions clamp to their range anyway.
  bool clampColor = true;
};

// Writes w x h x d groups from `in` (layout as unpackImage's output: RGBA, or depth / stencil in x)
// to `data` per `store` as `format`/`type` (section 4.3.2). Returns false and sets *error on an
// invalid pair, or GL_INVALID_OPERATION for COLOR_INDEX (an RGBA context has no indices to read).
bool packImage(const PixelStoreModes& store, const PixelTransferState& transfer, int w, int h, int d,
               GLenum format, GLenum type, const Vec4* in, void* data, GLenum* error,
               const PackOptions& options = {});

// Section 3.6.5 on one colour group (RGBA scale/bias then MAP_COLOR), used by glCopyPixels and
// by the pack path. Does not clamp.
Vec4 transferColor(const PixelTransferState& transfer, Vec4 c);
float transferDepth(const PixelTransferState& transfer, float d);
// Index shift/offset then (mapStencil / always for colour index) the map lookup.
float transferStencilIndex(const PixelTransferState& transfer, float index);
Vec4 colorIndexToRgba(const PixelTransferState& transfer, float index);

// ---------------------------------------------------------------------------------------------
// State setters and queries (GL error semantics: return the error, change nothing on error)

GLenum setPixelStore(PixelState& state, GLenum pname, double value);
GLenum setPixelTransfer(PixelState& state, GLenum pname, double value);
// values: mapsize floats (index maps hold indices, colour maps [0,1] values, as glPixelMapfv).
GLenum setPixelMap(PixelState& state, GLenum map, int mapsize, const float* values);
// glGet for the pixel state's pnames (store, transfer, zoom, map sizes, raster position,
// accumulation clear value, GL_MAX_PIXEL_MAP_TABLE). Writes up to 4 values; returns the count,
// or 0 when pname is not one of the pixel state's.
int getPixelStateValues(const PixelState& state, GLenum pname, double* out);

}  // namespace glint::gl

// NEEDS from gl-state (the embedding, glGet, glEnable and feedback hooks are in place):
//  - 3D images (glTexImage3D / glTexSubImage3D / glGetTexImage of a 3D texture) must set
//    UnpackOptions::image3D / PackOptions::image3D and pass image3D to pixelImageExtent, or
//    SKIP_IMAGES and IMAGE_HEIGHT are ignored;
//  - glGetTexImage: PackOptions{.applyTransfer = false, .luminanceFromRed = true} (section 6.1.4).
