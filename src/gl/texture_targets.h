// GL 3.0-3.1 texture targets beyond GL 1.5's: 1D and 2D array textures (GL 3.0, EXT_texture_array),
// rectangle textures (GL 3.1, ARB_texture_rectangle) and buffer textures (GL 3.1,
// ARB_texture_buffer_object, GL 4.3 glTexBufferRange). TextureObject holds one
// TextureBufferParams; the rules here are shared by texture.cpp (glTexImage*, glTexParameter,
// level queries), texture_core.cpp (glTexStorage*), texture_buffer.cpp (glTexBuffer*,
// GL_TEXTURE_BUFFER queries), fbo.cpp (layered attachments) and shader_draw.cpp (sampler binding).
#pragma once

#include <GL/gl.h>
#include <GL/glext.h>

#include <cstdint>
#include <memory>

#include "glint/texture.h"

namespace glint::gl {

struct GlContext;
struct BufferObject;
struct TextureObject;

// Mesa's (llvmpipe) limits; the rectangle limit follows glint's GL_MAX_TEXTURE_SIZE.
inline constexpr int kMaxArrayTextureLayers = 2048;        // GL_MAX_ARRAY_TEXTURE_LAYERS
inline constexpr int kMaxTextureBufferSize = 134217728;    // GL_MAX_TEXTURE_BUFFER_SIZE (texels)
inline constexpr int kTextureBufferOffsetAlignment = 16;   // GL_TEXTURE_BUFFER_OFFSET_ALIGNMENT

// glTexBuffer / glTexBufferRange state of a buffer texture (GL 3.1 section 3.8.5).
struct TextureBufferParams {
  std::shared_ptr<BufferObject> buffer;  // GL_TEXTURE_BUFFER_DATA_STORE_BINDING (null: none)
  GLenum internalFormat = GL_R8;         // GL_TEXTURE_INTERNAL_FORMAT of a buffer texture
  int64_t offset = 0, size = 0;          // glTexBufferRange; size 0 with ranged false: the whole buffer
  bool ranged = false;
};

// The texel format of a texture-buffer internal format (GL 3.1 Table 3.15 and the RGB32 formats
// of ARB_texture_buffer_object_rgb32); false for a format buffer textures do not take.
bool bufferTexelFormatOf(GLenum internalFormat, glint::BufferTexelFormat* out);
// A new rectangle texture's sampling state: CLAMP_TO_EDGE wraps and LINEAR minification
// (ARB_texture_rectangle's initial values, not GL 1.5's REPEAT and NEAREST_MIPMAP_LINEAR).
void setRectangleDefaults(TextureObject& t);
// Points buffer texture `t`'s core texture at its buffer's current bytes (or at nothing). Called
// at glTexBuffer and before every draw, since glBufferData may move the store.
void refreshBufferView(TextureObject& t);
// glGet of the GL_TEXTURE_BUFFER binding point and the limits above: the count written, 0 when
// pname is not one of these (texture_buffer.cpp).
int getTextureTargetValues(GlContext& c, GLenum pname, double* out);
// GL_TEXTURE_BUFFER's glBindBuffer binding point (texture_buffer.cpp); arrays.cpp routes
// glBindBuffer and the buffer calls here through extraBufferBinding.
std::shared_ptr<BufferObject>* textureBufferBinding(GlContext& c);

}  // namespace glint::gl
