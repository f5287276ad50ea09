// Buffer textures and the GL 3.0-3.1 texture targets' limits (GL 3.1 section 3.8.5,
// ARB_texture_buffer_object, GL 4.3 glTexBufferRange): glTexBuffer / glTexBufferARB /
// glTexBufferEXT, glTexBufferRange, the GL_TEXTURE_BUFFER buffer binding point and the glGet
// values of the new targets (bindings, GL_MAX_ARRAY_TEXTURE_LAYERS, GL_MAX_RECTANGLE_TEXTURE_SIZE,
// GL_MAX_TEXTURE_BUFFER_SIZE, GL_TEXTURE_BUFFER_DATA_STORE_BINDING). A buffer texture's core
// texture is a view of the buffer object's own bytes (refreshBufferView), so glBufferSubData after
// glTexBuffer is seen by the next draw; get.cpp routes its pnames here.
#include <algorithm>

#include "gl/buffer_state.h"
#include "gl/draw.h"

namespace glint::gl {

bool bufferTexelFormatOf(GLenum internalFormat, glint::BufferTexelFormat* out) {
  using C = glint::BufferComponent;
  C component;
  int n;
  switch (internalFormat) {
    case GL_R8: component = C::Unorm8, n = 1; break;
    case GL_R16: component = C::Unorm16, n = 1; break;
    case GL_R16F: component = C::Half, n = 1; break;
    case GL_R32F: component = C::Float, n = 1; break;
    case GL_R8I: component = C::Int8, n = 1; break;
    case GL_R16I: component = C::Int16, n = 1; break;
    case GL_R32I: component = C::Int32, n = 1; break;
    case GL_R8UI: component = C::UInt8, n = 1; break;
    case GL_R16UI: component = C::UInt16, n = 1; break;
    case GL_R32UI: component = C::UInt32, n = 1; break;
    case GL_RG8: component = C::Unorm8, n = 2; break;
    case GL_RG16: component = C::Unorm16, n = 2; break;
    case GL_RG16F: component = C::Half, n = 2; break;
    case GL_RG32F: component = C::Float, n = 2; break;
    case GL_RG8I: component = C::Int8, n = 2; break;
    case GL_RG16I: component = C::Int16, n = 2; break;
    case GL_RG32I: component = C::Int32, n = 2; break;
    case GL_RG8UI: component = C::UInt8, n = 2; break;
    case GL_RG16UI: component = C::UInt16, n = 2; break;
    case GL_RG32UI: component = C::UInt32, n = 2; break;
    case GL_RGB32F: component = C::Float, n = 3; break;
    case GL_RGB32I: component = C::Int32, n = 3; break;
    case GL_RGB32UI: component = C::UInt32, n = 3; break;
    case GL_RGBA8: component = C::Unorm8, n = 4; break;
    case GL_RGBA16: component = C::Unorm16, n = 4; break;
    case GL_RGBA16F: component = C::Half, n = 4; break;
    case GL_RGBA32F: component = C::Float, n = 4; break;
    case GL_RGBA8I: component = C::Int8, n = 4; break;
    case GL_RGBA16I: component = C::Int16, n = 4; break;
    case GL_RGBA32I: component = C::Int32, n = 4; break;
    case GL_RGBA8UI: component = C::UInt8, n = 4; break;
    case GL_RGBA16UI: component = C::UInt16, n = 4; break;
    case GL_RGBA32UI: component = C::UInt32, n = 4; break;
    default: return false;
  }
  out->component = component;
  out->components = uint8_t(n);
  return true;
}

void refreshBufferView(TextureObject& t) {
  glint::BufferTextureView view;
  bufferTexelFormatOf(t.buffer.internalFormat, &view.format);
  view.maxTexels = size_t(kMaxTextureBufferSize);
  if (const BufferObject* b = t.buffer.buffer.get()) {
    const int64_t size = int64_t(b->data.size());
    // GL 4.3 section 8.9: a range reaching past a buffer that shrank reads only what exists.
    const int64_t offset = std::clamp<int64_t>(t.buffer.offset, 0, size);
    const int64_t length = t.buffer.ranged ? std::clamp<int64_t>(t.buffer.size, 0, size - offset) : size - offset;
    view.data = b->data.data() + offset;
    view.size = size_t(length);
  }
  const glint::BufferTextureView& old = t.texture.bufferView();
  if (old.data != view.data || old.size != view.size || old.format.component != view.format.component ||
      old.format.components != view.format.components)
    t.texture.setBufferView(view);
}

void setRectangleDefaults(TextureObject& t) {
  t.sampler.wrapS = t.sampler.wrapT = t.sampler.wrapR = glint::Wrap::ClampToEdge;
  t.sampler.minFilter = glint::Filter::Linear;
}

std::shared_ptr<BufferObject>* textureBufferBinding(GlContext& c) { return &bufferState(c).textureBuffer; }

int getTextureTargetValues(GlContext& c, GLenum pname, double* out) {
  const TextureUnitState& tu = c.s.texture.unit[c.s.texture.activeUnit];
  switch (pname) {
    case GL_TEXTURE_BINDING_1D_ARRAY: out[0] = tu.bound[kTex1DArray]->name; return 1;
    case GL_TEXTURE_BINDING_2D_ARRAY: out[0] = tu.bound[kTex2DArray]->name; return 1;
    case GL_TEXTURE_BINDING_RECTANGLE: out[0] = tu.bound[kTexRect]->name; return 1;
    case GL_TEXTURE_BINDING_BUFFER: out[0] = tu.bound[kTexBuffer]->name; return 1;
    case GL_MAX_ARRAY_TEXTURE_LAYERS: out[0] = kMaxArrayTextureLayers; return 1;
    case GL_MAX_RECTANGLE_TEXTURE_SIZE: out[0] = kMaxTextureSize; return 1;
    case GL_MAX_TEXTURE_BUFFER_SIZE: out[0] = kMaxTextureBufferSize; return 1;
    case GL_TEXTURE_BUFFER_OFFSET_ALIGNMENT: out[0] = kTextureBufferOffsetAlignment; return 1;
    case GL_TEXTURE_BUFFER: {
      const BufferObject* b = c.bufferPrivate ? bufferState(c).textureBuffer.get() : nullptr;
      out[0] = b ? b->name : 0;
      return 1;
    }
    case GL_TEXTURE_BUFFER_DATA_STORE_BINDING: {
      const BufferObject* b = tu.bound[kTexBuffer]->buffer.buffer.get();
      out[0] = b ? b->name : 0;
      return 1;
    }
    default: return 0;
  }
}

namespace {

// The common part of glTexBuffer and glTexBufferRange (GL 4.3 section 8.9).
void texBuffer(GlContext& c, GLenum target, GLenum internalFormat, GLuint buffer, int64_t offset, int64_t size,
               bool ranged) {
  if (!beginStateChange(c)) return;
  if (target != GL_TEXTURE_BUFFER) return setError(c, GL_INVALID_ENUM);
  glint::BufferTexelFormat format;
  if (!bufferTexelFormatOf(internalFormat, &format)) return setError(c, GL_INVALID_ENUM);
  std::shared_ptr<BufferObject> object;
  if (buffer != 0) {
    auto it = c.shared->buffers.find(buffer);
    if (it == c.shared->buffers.end() || !it->second) return setError(c, GL_INVALID_OPERATION);
    object = it->second;
    if (ranged) {
      // Compared without offset + size, which could overflow for hostile values.
      const int64_t bytes = int64_t(object->data.size());
      if (offset < 0 || size <= 0 || offset > bytes || size > bytes - offset)
        return setError(c, GL_INVALID_VALUE);
      if (offset % kTextureBufferOffsetAlignment != 0) return setError(c, GL_INVALID_VALUE);
    }
  }
  flushRendering(c);
  TextureObject& t = *c.s.texture.unit[c.s.texture.activeUnit].bound[kTexBuffer];
  t.buffer.buffer = std::move(object);
  t.buffer.internalFormat = internalFormat;
  t.buffer.ranged = ranged && buffer != 0;
  t.buffer.offset = t.buffer.ranged ? offset : 0;
  t.buffer.size = t.buffer.ranged ? size : 0;
  refreshBufferView(t);
}

}  // namespace

}  // namespace glint::gl

using namespace glint::gl;

GLINT_GL_API void GLAPIENTRY glTexBuffer(GLenum target, GLenum internalformat, GLuint buffer) {
  immediate([&](GlContext& c) { texBuffer(c, target, internalformat, buffer, 0, 0, false); });
}
GLINT_GL_ALIAS(glTexBufferARB, glTexBuffer);
GLINT_GL_ALIAS(glTexBufferEXT, glTexBuffer);

GLINT_GL_API void GLAPIENTRY glTexBufferRange(GLenum target, GLenum internalformat, GLuint buffer, GLintptr offset,
                                              GLsizeiptr size) {
  immediate([&](GlContext& c) { texBuffer(c, target, internalformat, buffer, offset, size, true); });
}
