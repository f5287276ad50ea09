// Pixel buffer objects: the two binding points and the pointer resolution every pixel entry point
// calls (see pixel_buffers.h).
#include "gl/pixel_buffers.h"

#include <algorithm>

#include "gl/pixel_transfer.h"

namespace glint::gl {

PixelBufferBindings& pixelBuffers(GlContext& c) {
  if (!c.pixelBufferPrivate) c.pixelBufferPrivate = std::make_shared<PixelBufferBindings>();
  return *static_cast<PixelBufferBindings*>(c.pixelBufferPrivate.get());
}

std::shared_ptr<BufferObject>* pixelBufferBinding(GlContext& c, GLenum target) {
  if (target == GL_PIXEL_PACK_BUFFER) return &pixelBuffers(c).pack;
  if (target == GL_PIXEL_UNPACK_BUFFER) return &pixelBuffers(c).unpack;
  return nullptr;
}

void unbindDeletedPixelBuffer(GlContext& c, const BufferObject* b) {
  if (!c.pixelBufferPrivate) return;
  PixelBufferBindings& p = pixelBuffers(c);
  if (p.pack.get() == b) p.pack.reset();
  if (p.unpack.get() == b) p.unpack.reset();
}

int queryPixelBufferState(GlContext& c, GLenum pname, double* v) {
  auto name = [](const std::shared_ptr<BufferObject>& b) { return b ? double(b->name) : 0.0; };
  if (pname == GL_PIXEL_PACK_BUFFER_BINDING) return v[0] = name(pixelBuffers(c).pack), 1;
  if (pname == GL_PIXEL_UNPACK_BUFFER_BINDING) return v[0] = name(pixelBuffers(c).unpack), 1;
  return 0;
}

bool pixelBufferBound(GlContext& c, PixelAccess access) {
  if (!c.pixelBufferPrivate) return false;
  const PixelBufferBindings& p = pixelBuffers(c);
  return access == PixelAccess::Pack ? p.pack != nullptr : p.unpack != nullptr;
}

namespace {

// Bytes of one element of `type`, the unit a buffer offset must be a multiple of
// (ARB_pixel_buffer_object: "the number of basic machine units needed to store in memory a datum
// indicated by the type parameter"); packed types count their whole group, as Mesa does.
uint64_t typeAlignment(GLenum type) {
  switch (type) {
    case GL_BITMAP: case GL_UNSIGNED_BYTE: case GL_BYTE: case GL_UNSIGNED_BYTE_3_3_2: case GL_UNSIGNED_BYTE_2_3_3_REV:
      return 1;
    case GL_UNSIGNED_SHORT: case GL_SHORT: case GL_HALF_FLOAT: case GL_UNSIGNED_SHORT_5_6_5:
    case GL_UNSIGNED_SHORT_5_6_5_REV: case GL_UNSIGNED_SHORT_4_4_4_4: case GL_UNSIGNED_SHORT_4_4_4_4_REV:
    case GL_UNSIGNED_SHORT_5_5_5_1: case GL_UNSIGNED_SHORT_1_5_5_5_REV:
      return 2;
    case GL_FLOAT_32_UNSIGNED_INT_24_8_REV: return 8;
    default: return 4;  // INT, UNSIGNED_INT, FLOAT and the 32-bit packed types
  }
}

}  // namespace

GLenum resolvePixelBytes(GlContext& c, PixelAccess access, const void* pointer, uint64_t bytes, uint64_t alignment,
                         void** out, bool mappedIsError) {
  const std::shared_ptr<BufferObject>* bound = nullptr;
  if (c.pixelBufferPrivate) bound = access == PixelAccess::Pack ? &pixelBuffers(c).pack : &pixelBuffers(c).unpack;
  if (!bound || !*bound) {
    *out = const_cast<void*>(pointer);
    return GL_NO_ERROR;
  }
  BufferObject& b = **bound;
  const uint64_t offset = reinterpret_cast<uintptr_t>(pointer);
  const uint64_t size = b.data.size();
  // The order of Mesa's checks (main/pbo.c): alignment, an empty store, the extent (none for an
  // access of no bytes, wherever it points), the mapping.
  if (alignment > 1 && offset % alignment != 0) return GL_INVALID_OPERATION;
  if (size == 0) return GL_INVALID_OPERATION;
  if (bytes != 0 && (offset > size || bytes > size - offset)) return GL_INVALID_OPERATION;
  if (b.mapped && mappedIsError) return GL_INVALID_OPERATION;
  if (access == PixelAccess::Pack) flushRendering(c);
  *out = b.data.data() + (bytes != 0 ? offset : 0);
  return GL_NO_ERROR;
}

GLenum resolvePixelImage(GlContext& c, PixelAccess access, int w, int h, int d, GLenum format, GLenum type,
                         bool image3D, const void* pointer, void** out) {
  if (!pixelBufferBound(c, access)) {
    *out = const_cast<void*>(pointer);
    return GL_NO_ERROR;
  }
  const PixelStoreModes& store = access == PixelAccess::Pack ? c.pixels.pack : c.pixels.unpack;
  // Store modes up to INT_MAX could wrap pixelImageExtent's 64-bit sums around to a small extent;
  // an upper bound in double (16 bytes a group at most) catches every extent no buffer can hold.
  if (w > 0 && h > 0 && d > 0) {
    const double rowBytes = (double(std::max(store.rowLength, w)) + store.skipPixels) * 16.0 + store.alignment;
    const double images = image3D ? double(store.skipImages) + d : 1.0;
    const double rows = (image3D ? double(std::max(store.imageHeight, h)) : double(h)) * images + store.skipRows;
    if (rows * rowBytes > 0x1p62) return GL_INVALID_OPERATION;
  }
  const size_t extent = pixelImageExtent(store, w, h, d, format, type, image3D);
  return resolvePixelBytes(c, access, pointer, extent, type == GL_BITMAP ? 1 : typeAlignment(type), out);
}

UnpackBufferSuspension::UnpackBufferSuspension(GlContext& c) : c_(c) {
  if (c.pixelBufferPrivate) saved_ = std::move(pixelBuffers(c).unpack);
}
UnpackBufferSuspension::~UnpackBufferSuspension() {
  if (saved_) pixelBuffers(c_).unpack = std::move(saved_);
}

}  // namespace glint::gl
