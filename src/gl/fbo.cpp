// EXT_framebuffer_object: framebuffer and renderbuffer objects mapped to glint::Framebuffer,
// with texture levels (2D, cube faces) and renderbuffers as attachments. Completeness follows
// the extension's rules for what glint can render to (RGBA8 / RGBA32F colour, Depth24 / Depth32F
// depth, Stencil8).
#include "gl/draw.h"

using namespace glint::gl;

namespace glint::gl {
namespace {

glint::Image* attachmentImage(GlContext& c, const FramebufferAttachment& a) {
  if (a.type == GL_RENDERBUFFER_EXT) {
    auto it = c.shared->renderbuffers.find(a.name);
    if (it == c.shared->renderbuffers.end() || !it->second || !it->second->image) return nullptr;
    return it->second->image.get();
  }
  if (a.type == GL_TEXTURE) {
    auto it = c.shared->textures.find(a.name);
    if (it == c.shared->textures.end() || !it->second) return nullptr;
    glint::Texture& t = it->second->texture;
    int face = a.textureTarget >= GL_TEXTURE_CUBE_MAP_POSITIVE_X && a.textureTarget <= GL_TEXTURE_CUBE_MAP_NEGATIVE_Z
                   ? int(a.textureTarget - GL_TEXTURE_CUBE_MAP_POSITIVE_X)
                   : 0;
    if (a.level >= t.levelCount()) return nullptr;
    glint::Image& img = t.level(a.level, face);
    return img.empty() ? nullptr : &img;
  }
  return nullptr;
}

bool colorRenderable(glint::Format f) { return f == glint::Format::RGBA8 || f == glint::Format::RGBA32F; }

}  // namespace

GLenum framebufferStatus(GlContext& c, GLuint name) {
  if (name == 0) return GL_FRAMEBUFFER_COMPLETE_EXT;
  FramebufferObject& fbo = *c.framebuffers[name];
  int count = 0, w = -1, h = -1;
  bool sizeMismatch = false;
  auto check = [&](const FramebufferAttachment& a, int kind) -> GLenum {
    if (a.type == GL_NONE) return GL_FRAMEBUFFER_COMPLETE_EXT;
    glint::Image* img = attachmentImage(c, a);
    if (!img) return GL_FRAMEBUFFER_INCOMPLETE_ATTACHMENT_EXT;
    bool ok = kind == 0 ? colorRenderable(img->format())
              : kind == 1 ? (img->format() == glint::Format::Depth24 || img->format() == glint::Format::Depth32F)
                          : img->format() == glint::Format::Stencil8;
    if (!ok) return kind == 0 ? GL_FRAMEBUFFER_UNSUPPORTED_EXT : GL_FRAMEBUFFER_INCOMPLETE_ATTACHMENT_EXT;
    if (w >= 0 && (img->width() != w || img->height() != h)) sizeMismatch = true;
    w = img->width();
    h = img->height();
    ++count;
    return GL_FRAMEBUFFER_COMPLETE_EXT;
  };
  for (auto& a : fbo.color)
    if (GLenum e = check(a, 0); e != GL_FRAMEBUFFER_COMPLETE_EXT) return e;
  if (GLenum e = check(fbo.depth, 1); e != GL_FRAMEBUFFER_COMPLETE_EXT) return e;
  if (GLenum e = check(fbo.stencil, 2); e != GL_FRAMEBUFFER_COMPLETE_EXT) return e;
  if (count == 0) return GL_FRAMEBUFFER_INCOMPLETE_MISSING_ATTACHMENT_EXT;
  if (sizeMismatch) return GL_FRAMEBUFFER_INCOMPLETE_DIMENSIONS_EXT;
  if (fbo.drawBuffer != GL_NONE && fbo.color[fbo.drawBuffer - GL_COLOR_ATTACHMENT0_EXT].type == GL_NONE)
    return GL_FRAMEBUFFER_INCOMPLETE_DRAW_BUFFER_EXT;
  for (GLenum b : fbo.moreDrawBuffers)
    if (b != GL_NONE && fbo.color[b - GL_COLOR_ATTACHMENT0_EXT].type == GL_NONE) return GL_FRAMEBUFFER_INCOMPLETE_DRAW_BUFFER_EXT;
  if (fbo.readBuffer != GL_NONE && fbo.color[fbo.readBuffer - GL_COLOR_ATTACHMENT0_EXT].type == GL_NONE)
    return GL_FRAMEBUFFER_INCOMPLETE_READ_BUFFER_EXT;
  return GL_FRAMEBUFFER_COMPLETE_EXT;
}

glint::Framebuffer* framebufferObjectTarget(GlContext& c, GLuint name) {
  auto it = c.framebuffers.find(name);
  if (it == c.framebuffers.end() || framebufferStatus(c, name) != GL_FRAMEBUFFER_COMPLETE_EXT) return nullptr;
  FramebufferObject& fbo = *it->second;
  glint::Framebuffer& fb = fbo.framebuffer;
  // Draw buffer i is glint colour target i. Fixed function writes one colour, which the pipeline
  // writes to every target (ARB_draw_buffers: the single fragment colour goes to all of them).
  static_assert(kMaxDrawBuffersArb <= glint::kMaxColorAttachments);
  std::array<glint::Image*, kMaxDrawBuffersArb> colors{};
  if (fbo.drawBuffer != GL_NONE) colors[0] = attachmentImage(c, fbo.color[fbo.drawBuffer - GL_COLOR_ATTACHMENT0_EXT]);
  for (size_t i = 0; i < fbo.moreDrawBuffers.size(); ++i)
    if (GLenum b = fbo.moreDrawBuffers[i]; b != GL_NONE) colors[i + 1] = attachmentImage(c, fbo.color[b - GL_COLOR_ATTACHMENT0_EXT]);
  glint::Image* depth = attachmentImage(c, fbo.depth);
  glint::Image* stencil = attachmentImage(c, fbo.stencil);
  // Queued draws refer to this Framebuffer until the flush: execute them before re-pointing it.
  bool changed = fb.depth() != depth || fb.stencil() != stencil;
  for (int i = 0; i < kMaxDrawBuffersArb; ++i) changed |= fb.color(i) != colors[size_t(i)];
  if (!changed) return &fb;
  flushRendering(c);
  for (int i = 0; i < kMaxDrawBuffersArb; ++i) fb.setColor(i, colors[size_t(i)]);
  fb.setDepth(depth);
  fb.setStencil(stencil);
  return &fb;
}

glint::Image* framebufferObjectReadImage(GlContext& c, GLuint name) {
  // The read buffer names an attachment, not a draw buffer: the target's colour i is draw
  // buffer i, so read the attachment itself.
  if (!framebufferObjectTarget(c, name)) return nullptr;
  const FramebufferObject& fbo = *c.framebuffers[name];
  if (fbo.readBuffer == GL_NONE) return nullptr;
  return attachmentImage(c, fbo.color[fbo.readBuffer - GL_COLOR_ATTACHMENT0_EXT]);
}

}  // namespace glint::gl

namespace {
FramebufferAttachment* attachmentPoint(FramebufferObject& f, GLenum a) {
  if (a >= GL_COLOR_ATTACHMENT0_EXT && a < GL_COLOR_ATTACHMENT0_EXT + kMaxColorAttachmentsExt) return &f.color[a - GL_COLOR_ATTACHMENT0_EXT];
  if (a == GL_DEPTH_ATTACHMENT_EXT) return &f.depth;
  if (a == GL_STENCIL_ATTACHMENT_EXT) return &f.stencil;
  return nullptr;
}
// An attachment attachmentPoint does not know: a colour attachment beyond the implementation's
// count is INVALID_OPERATION (as in Mesa), anything else INVALID_ENUM.
GLenum attachmentError(GLenum a) {
  return a >= GL_COLOR_ATTACHMENT0_EXT && a < GL_COLOR_ATTACHMENT0_EXT + 32 ? GL_INVALID_OPERATION : GL_INVALID_ENUM;
}
}  // namespace

GLINT_GL_API void GLAPIENTRY glGenFramebuffersEXT(GLsizei n, GLuint* framebuffers) {
  immediate([&](GlContext& c) {
    if (c.insideBeginEnd) return setError(c, GL_INVALID_OPERATION);
    if (n < 0) return setError(c, GL_INVALID_VALUE);
    for (GLsizei i = 0; i < n; ++i) {
      while (c.framebuffers.count(c.nextFramebuffer)) ++c.nextFramebuffer;
      framebuffers[i] = c.nextFramebuffer++;
      c.framebuffers[framebuffers[i]] = nullptr;
    }
  });
}
GLINT_GL_API void GLAPIENTRY glBindFramebufferEXT(GLenum target, GLuint framebuffer) {
  immediate([&](GlContext& c) {
    if (!beginStateChange(c)) return;
    if (target != GL_FRAMEBUFFER_EXT) return setError(c, GL_INVALID_ENUM);
    if (framebuffer != 0) {
      auto& f = c.framebuffers[framebuffer];
      if (!f) {
        f = std::make_unique<FramebufferObject>();
        f->name = framebuffer;
      }
    }
    flushRendering(c);
    c.boundFramebuffer = framebuffer;
  });
}
GLINT_GL_API void GLAPIENTRY glDeleteFramebuffersEXT(GLsizei n, const GLuint* framebuffers) {
  immediate([&](GlContext& c) {
    if (!beginStateChange(c)) return;
    if (n < 0) return setError(c, GL_INVALID_VALUE);
    flushRendering(c);
    for (GLsizei i = 0; i < n; ++i) {
      if (framebuffers[i] == 0) continue;
      if (c.boundFramebuffer == framebuffers[i]) c.boundFramebuffer = 0;
      c.framebuffers.erase(framebuffers[i]);
    }
  });
}
GLINT_GL_API GLboolean GLAPIENTRY glIsFramebufferEXT(GLuint framebuffer) {
  return immediateReturn<GLboolean>(GL_FALSE, [&](GlContext& c) -> GLboolean {
    auto it = c.framebuffers.find(framebuffer);
    return it != c.framebuffers.end() && it->second ? GL_TRUE : GL_FALSE;
  });
}
GLINT_GL_API GLenum GLAPIENTRY glCheckFramebufferStatusEXT(GLenum target) {
  return immediateReturn<GLenum>(0, [&](GlContext& c) -> GLenum {
    if (c.insideBeginEnd) return setError(c, GL_INVALID_OPERATION), 0;
    if (target != GL_FRAMEBUFFER_EXT) return setError(c, GL_INVALID_ENUM), 0;
    return framebufferStatus(c, c.boundFramebuffer);
  });
}

namespace {
void framebufferTexture(GlContext& c, GLenum target, GLenum attachment, GLenum textarget, GLuint texture, GLint level,
                        GLint zoffset) {
  if (!beginStateChange(c)) return;
  if (target != GL_FRAMEBUFFER_EXT) return setError(c, GL_INVALID_ENUM);
  if (c.boundFramebuffer == 0) return setError(c, GL_INVALID_OPERATION);
  FramebufferAttachment* a = attachmentPoint(*c.framebuffers[c.boundFramebuffer], attachment);
  if (!a) return setError(c, attachmentError(attachment));
  flushRendering(c);
  if (texture == 0) {
    *a = {};
    return;
  }
  auto it = c.shared->textures.find(texture);
  if (it == c.shared->textures.end() || !it->second) return setError(c, GL_INVALID_OPERATION);
  GLenum objTarget = it->second->target;
  bool cubeFace = textarget >= GL_TEXTURE_CUBE_MAP_POSITIVE_X && textarget <= GL_TEXTURE_CUBE_MAP_NEGATIVE_Z;
  if (!(objTarget == textarget || (objTarget == GL_TEXTURE_CUBE_MAP && cubeFace))) return setError(c, GL_INVALID_OPERATION);
  if (level < 0 || level >= kMaxTextureLevels) return setError(c, GL_INVALID_VALUE);
  *a = {GL_TEXTURE, texture, textarget, level, zoffset};
}
}  // namespace

GLINT_GL_API void GLAPIENTRY glFramebufferTexture1DEXT(GLenum target, GLenum attachment, GLenum textarget, GLuint texture, GLint level) {
  immediate([&](GlContext& c) { framebufferTexture(c, target, attachment, textarget, texture, level, 0); });
}
GLINT_GL_API void GLAPIENTRY glFramebufferTexture2DEXT(GLenum target, GLenum attachment, GLenum textarget, GLuint texture, GLint level) {
  immediate([&](GlContext& c) { framebufferTexture(c, target, attachment, textarget, texture, level, 0); });
}
GLINT_GL_API void GLAPIENTRY glFramebufferTexture3DEXT(GLenum target, GLenum attachment, GLenum textarget, GLuint texture,
                                                       GLint level, GLint zoffset) {
  immediate([&](GlContext& c) { framebufferTexture(c, target, attachment, textarget, texture, level, zoffset); });
}
GLINT_GL_API void GLAPIENTRY glFramebufferRenderbufferEXT(GLenum target, GLenum attachment, GLenum renderbufferTarget,
                                                          GLuint renderbuffer) {
  immediate([&](GlContext& c) {
    if (!beginStateChange(c)) return;
    if (target != GL_FRAMEBUFFER_EXT || (renderbufferTarget != GL_RENDERBUFFER_EXT && renderbuffer != 0))
      return setError(c, GL_INVALID_ENUM);
    if (c.boundFramebuffer == 0) return setError(c, GL_INVALID_OPERATION);
    FramebufferAttachment* a = attachmentPoint(*c.framebuffers[c.boundFramebuffer], attachment);
    if (!a) return setError(c, attachmentError(attachment));
    flushRendering(c);
    if (renderbuffer == 0) {
      *a = {};
      return;
    }
    auto it = c.shared->renderbuffers.find(renderbuffer);
    if (it == c.shared->renderbuffers.end() || !it->second) return setError(c, GL_INVALID_OPERATION);
    *a = {GL_RENDERBUFFER_EXT, renderbuffer, 0, 0, 0};
  });
}
GLINT_GL_API void GLAPIENTRY glGetFramebufferAttachmentParameterivEXT(GLenum target, GLenum attachment, GLenum pname,
                                                                      GLint* params) {
  immediate([&](GlContext& c) {
    if (c.insideBeginEnd) return setError(c, GL_INVALID_OPERATION);
    if (target != GL_FRAMEBUFFER_EXT) return setError(c, GL_INVALID_ENUM);
    if (c.boundFramebuffer == 0) return setError(c, GL_INVALID_OPERATION);
    FramebufferAttachment* a = attachmentPoint(*c.framebuffers[c.boundFramebuffer], attachment);
    if (!a) return setError(c, attachmentError(attachment));
    switch (pname) {
      case GL_FRAMEBUFFER_ATTACHMENT_OBJECT_TYPE_EXT: *params = GLint(a->type); break;
      case GL_FRAMEBUFFER_ATTACHMENT_OBJECT_NAME_EXT: *params = GLint(a->name); break;
      case GL_FRAMEBUFFER_ATTACHMENT_TEXTURE_LEVEL_EXT:
        if (a->type != GL_TEXTURE) return setError(c, GL_INVALID_ENUM);
        *params = a->level;
        break;
      case GL_FRAMEBUFFER_ATTACHMENT_TEXTURE_CUBE_MAP_FACE_EXT:
        if (a->type != GL_TEXTURE) return setError(c, GL_INVALID_ENUM);
        *params = a->textureTarget >= GL_TEXTURE_CUBE_MAP_POSITIVE_X ? GLint(a->textureTarget) : 0;
        break;
      case GL_FRAMEBUFFER_ATTACHMENT_TEXTURE_3D_ZOFFSET_EXT:
        if (a->type != GL_TEXTURE) return setError(c, GL_INVALID_ENUM);
        *params = a->zoffset;
        break;
      default: setError(c, GL_INVALID_ENUM);
    }
  });
}

GLINT_GL_API void GLAPIENTRY glGenRenderbuffersEXT(GLsizei n, GLuint* renderbuffers) {
  immediate([&](GlContext& c) {
    if (c.insideBeginEnd) return setError(c, GL_INVALID_OPERATION);
    if (n < 0) return setError(c, GL_INVALID_VALUE);
    for (GLsizei i = 0; i < n; ++i) {
      while (c.shared->renderbuffers.count(c.shared->nextRenderbuffer)) ++c.shared->nextRenderbuffer;
      renderbuffers[i] = c.shared->nextRenderbuffer++;
      c.shared->renderbuffers[renderbuffers[i]] = nullptr;
    }
  });
}
GLINT_GL_API void GLAPIENTRY glBindRenderbufferEXT(GLenum target, GLuint renderbuffer) {
  immediate([&](GlContext& c) {
    if (!beginStateChange(c)) return;
    if (target != GL_RENDERBUFFER_EXT) return setError(c, GL_INVALID_ENUM);
    if (renderbuffer != 0) {
      auto& r = c.shared->renderbuffers[renderbuffer];
      if (!r) {
        r = std::make_shared<RenderbufferObject>();
        r->name = renderbuffer;
      }
    }
    c.boundRenderbuffer = renderbuffer;
  });
}
GLINT_GL_API void GLAPIENTRY glDeleteRenderbuffersEXT(GLsizei n, const GLuint* renderbuffers) {
  immediate([&](GlContext& c) {
    if (!beginStateChange(c)) return;
    if (n < 0) return setError(c, GL_INVALID_VALUE);
    flushRendering(c);
    for (GLsizei i = 0; i < n; ++i) {
      GLuint name = renderbuffers[i];
      if (name == 0) continue;
      if (c.boundRenderbuffer == name) c.boundRenderbuffer = 0;
      // Detached from the bound framebuffer (EXT_framebuffer_object).
      if (c.boundFramebuffer) {
        FramebufferObject& f = *c.framebuffers[c.boundFramebuffer];
        for (FramebufferAttachment* a : {&f.color[0], &f.color[1], &f.color[2], &f.color[3], &f.depth, &f.stencil})
          if (a->type == GL_RENDERBUFFER_EXT && a->name == name) *a = {};
      }
      c.shared->renderbuffers.erase(name);
    }
  });
}
GLINT_GL_API GLboolean GLAPIENTRY glIsRenderbufferEXT(GLuint renderbuffer) {
  return immediateReturn<GLboolean>(GL_FALSE, [&](GlContext& c) -> GLboolean {
    auto it = c.shared->renderbuffers.find(renderbuffer);
    return it != c.shared->renderbuffers.end() && it->second ? GL_TRUE : GL_FALSE;
  });
}
GLINT_GL_API void GLAPIENTRY glRenderbufferStorageEXT(GLenum target, GLenum internalFormat, GLsizei width, GLsizei height) {
  immediate([&](GlContext& c) {
    if (!beginStateChange(c)) return;
    if (target != GL_RENDERBUFFER_EXT) return setError(c, GL_INVALID_ENUM);
    if (c.boundRenderbuffer == 0) return setError(c, GL_INVALID_OPERATION);
    if (width < 0 || height < 0 || width > kMaxRenderbufferSize || height > kMaxRenderbufferSize)
      return setError(c, GL_INVALID_VALUE);
    glint::Format f;
    switch (internalFormat) {
      case GL_RGB: case GL_RGBA: case GL_RGB8: case GL_RGBA8: case GL_RGBA4: case GL_RGB5_A1: case GL_RGB5: case GL_RGB10_A2:
        f = glint::Format::RGBA8;
        break;
      case GL_DEPTH_COMPONENT: case GL_DEPTH_COMPONENT16: case GL_DEPTH_COMPONENT24: f = glint::Format::Depth24; break;
      case GL_DEPTH_COMPONENT32: f = glint::Format::Depth32F; break;
      case GL_STENCIL_INDEX: case GL_STENCIL_INDEX1_EXT: case GL_STENCIL_INDEX4_EXT: case GL_STENCIL_INDEX8_EXT:
      case GL_STENCIL_INDEX16_EXT:
        f = glint::Format::Stencil8;
        break;
      default: return setError(c, GL_INVALID_ENUM);
    }
    flushRendering(c);
    RenderbufferObject& r = *c.shared->renderbuffers[c.boundRenderbuffer];
    r.internalFormat = internalFormat;
    r.width = width;
    r.height = height;
    r.image = std::make_unique<glint::Image>(f, width, height);
    std::memset(r.image->data(), 0, r.image->sizeBytes());
  });
}
GLINT_GL_API void GLAPIENTRY glGetRenderbufferParameterivEXT(GLenum target, GLenum pname, GLint* params) {
  immediate([&](GlContext& c) {
    if (c.insideBeginEnd) return setError(c, GL_INVALID_OPERATION);
    if (target != GL_RENDERBUFFER_EXT) return setError(c, GL_INVALID_ENUM);
    if (c.boundRenderbuffer == 0) return setError(c, GL_INVALID_OPERATION);
    RenderbufferObject& r = *c.shared->renderbuffers[c.boundRenderbuffer];
    switch (pname) {
      case GL_RENDERBUFFER_WIDTH_EXT: *params = r.width; break;
      case GL_RENDERBUFFER_HEIGHT_EXT: *params = r.height; break;
      case GL_RENDERBUFFER_INTERNAL_FORMAT_EXT: *params = GLint(r.internalFormat); break;
      default: setError(c, GL_INVALID_ENUM);
    }
  });
}
GLINT_GL_API void GLAPIENTRY glGenerateMipmapEXT(GLenum target) {
  immediate([&](GlContext& c) {
    if (!beginStateChange(c)) return;
    if (target != GL_TEXTURE_1D && target != GL_TEXTURE_2D && target != GL_TEXTURE_3D && target != GL_TEXTURE_CUBE_MAP)
      return setError(c, GL_INVALID_ENUM);
    flushRendering(c);
    TextureObject* t = boundTexture(c, target);
    if (t->texture.levelCount() == 0) return;
    t->texture.generateMipmaps(t->sampler.baseLevel);
    for (int f = 0; f < t->texture.faceCount(); ++f)
      for (int l = 0; l < t->texture.levelCount() && l < kMaxTextureLevels; ++l) {
        const glint::Image& img = t->texture.level(l, f);
        t->levels[f][l] = {t->levels[f][t->sampler.baseLevel].internalFormat, img.width(), img.height(), img.depth(), 0, false};
      }
    t->texture.touch();
  });
}
