// Pixel buffer objects (GL 2.1 section 2.9 "Pixel Buffer Objects", ARB_pixel_buffer_object,
// GL 3.3 core section 2.9.7): the PIXEL_PACK_BUFFER / PIXEL_UNPACK_BUFFER binding points and the
// one function every pixel entry point calls before it reads or writes its data pointer. With a
// buffer bound to the direction's target the pointer is an offset into that buffer's store;
// resolvePixelImage / resolvePixelBytes turn it into a pointer into the store, or the
// INVALID_OPERATION of section 2.9.7 (past the end, misaligned for the type, buffer mapped).
// Kept in GlContext::pixelBufferPrivate. Called by pixels.cpp, state.cpp (stipple), texture.cpp;
// the bindings are reached through uniform_buffers.cpp's extraBufferBinding (glBindBuffer and
// every buffer command), get.cpp (queries) and attrib.cpp (GL_CLIENT_PIXEL_STORE_BIT).
#pragma once

#include <cstdint>
#include <memory>

#include "gl/context.h"

namespace glint::gl {

struct PixelBufferBindings {
  std::shared_ptr<BufferObject> pack, unpack;
};

PixelBufferBindings& pixelBuffers(GlContext& c);
// The binding point of GL_PIXEL_PACK_BUFFER / GL_PIXEL_UNPACK_BUFFER; null for other targets.
std::shared_ptr<BufferObject>* pixelBufferBinding(GlContext& c, GLenum target);
// glDeleteBuffers: a deleted buffer bound to either target reverts to 0 (GL 2.1 section 2.9).
void unbindDeletedPixelBuffer(GlContext& c, const BufferObject* b);
// glGet: GL_PIXEL_PACK_BUFFER_BINDING / GL_PIXEL_UNPACK_BUFFER_BINDING (0: not one of these).
int queryPixelBufferState(GlContext& c, GLenum pname, double* values);

enum class PixelAccess : uint8_t { Unpack, Pack };

// The pointer a pixel command reads (Unpack) or writes (Pack). Without a buffer bound to the
// direction's target, `pointer` itself (client memory, possibly null). With one: the buffer's
// store at offset `pointer`, after the checks of ARB_pixel_buffer_object in Mesa's order:
// INVALID_OPERATION when the offset is not a multiple of `alignment`, the store is empty, the
// `bytes` from the offset pass the store's end (never when `bytes` is 0: then *out is the store's
// start), or the buffer is mapped and `mappedIsError` (Mesa's glPixelMap / glGetPixelMap accept
// a mapped buffer). Returns the error (GL_NO_ERROR on success; *out untouched on error). Pack
// access flushes queued rendering first, since draws may still read the buffer as vertex data.
GLenum resolvePixelBytes(GlContext& c, PixelAccess access, const void* pointer, uint64_t bytes, uint64_t alignment,
                         void** out, bool mappedIsError = true);
// The same for an image of w x h x d groups of format/type laid out by the direction's pixel
// store modes (pixelImageExtent); the alignment is the size of one element of `type` (a whole
// packed group for packed types; none for GL_BITMAP). format/type must be a valid pair.
GLenum resolvePixelImage(GlContext& c, PixelAccess access, int w, int h, int d, GLenum format, GLenum type,
                         bool image3D, const void* pointer, void** out);
// Whether a buffer is bound to the direction's target.
bool pixelBufferBound(GlContext& c, PixelAccess access);

// Display-list replay: the command's data were copied out of the buffer (or client memory) when
// it was compiled, so while it executes the unpack binding is set aside (ARB_pixel_buffer_object,
// "Display lists"; Mesa replays with its default packing and no buffer).
class UnpackBufferSuspension {
 public:
  explicit UnpackBufferSuspension(GlContext& c);
  ~UnpackBufferSuspension();
  UnpackBufferSuspension(const UnpackBufferSuspension&) = delete;
  UnpackBufferSuspension& operator=(const UnpackBufferSuspension&) = delete;

 private:
  GlContext& c_;
  std::shared_ptr<BufferObject> saved_;
};

}  // namespace glint::gl
