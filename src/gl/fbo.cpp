// Framebuffer and renderbuffer objects: EXT_framebuffer_object and the GL 3.0 core API
// (ARB_framebuffer_object, GL 3.0 section 4.4; glFramebufferTexture of GL 3.2), mapped to
// glint::Framebuffer with texture levels (2D, rectangle, cube faces; one 3D slice or array layer
// through a 2D view of it) and renderbuffers as attachments.
// GL_FRAMEBUFFER / GL_DRAW_FRAMEBUFFER bind GlContext::boundFramebuffer, GL_READ_FRAMEBUFFER
// binds core30.readFramebuffer; draws use the first, reads (glReadPixels, glCopyTex*, blits) the
// second. Completeness: in a core context GL 3.0's rules (4.4.4: no dimension, draw buffer or
// read buffer conditions, as Mesa with ARB_ES2_compatibility), in a compatibility context the
// EXT rules; what glint cannot render to (formats other than RGBA8 / RGBA32F colour, Depth24 /
// Depth32F, Stencil8, layered attachments) is
// GL_FRAMEBUFFER_UNSUPPORTED. Errors and their kinds follow Mesa's (fbobject.c). Consumes
// GlContext (context.h); called by GL programs and by draw.cpp (framebufferObjectTarget).
#include <algorithm>
#include <cstring>
#include <new>

#include "gl/draw.h"
#include "gl/shader_state.h"

using namespace glint::gl;

namespace glint::gl {

bool coreProfile(const GlContext& c) {
  const ShaderState* s = shaderStateIfAny(c);
  return s && s->coreMajor != 0;
}

namespace {

bool isCubeFace(GLenum t) { return t >= GL_TEXTURE_CUBE_MAP_POSITIVE_X && t <= GL_TEXTURE_CUBE_MAP_NEGATIVE_Z; }

const TextureObject* attachedTexture(GlContext& c, const FramebufferAttachment& a) {
  auto it = c.shared->textures.find(a.name);
  return it == c.shared->textures.end() ? nullptr : it->second.get();
}

// A texture attachment glint cannot draw into: a layered attachment (there is no gl_Layer
// routing; a single 3D slice or array layer is drawn through a view of it, see attachmentImage).
bool unsupportedTextureAttachment(GlContext& c, const FramebufferAttachment& a) {
  if (a.type != GL_TEXTURE) return false;
  const TextureObject* t = attachedTexture(c, a);
  if (!t) return false;
  return a.layered || (t->target != GL_TEXTURE_1D && t->target != GL_TEXTURE_2D && t->target != GL_TEXTURE_CUBE_MAP &&
                       t->target != GL_TEXTURE_RECTANGLE && t->target != GL_TEXTURE_3D &&
                       t->target != GL_TEXTURE_1D_ARRAY && t->target != GL_TEXTURE_2D_ARRAY);
}

// One slice of a 3D texture level or one layer of an array level as a 2D image (GL 3.0 section
// 4.4.2: glFramebufferTextureLayer / glFramebufferTexture3D attach that 2D image). Null when the
// layer is beyond the level (the attachment is then incomplete, as in Mesa).
glint::Image* layerImage(GlContext& c, const FramebufferAttachment& a, GLenum target, glint::Image& level) {
  const bool rows = target == GL_TEXTURE_1D_ARRAY;
  const int layers = rows ? level.height() : level.depth();
  if (a.zoffset < 0 || a.zoffset >= layers) return nullptr;
  uint8_t* data = rows ? level.texel(0, a.zoffset) : level.texel(0, 0, a.zoffset);
  const int height = rows ? 1 : level.height();
  const std::shared_ptr<glint::Image>& v = a.layerView;
  if (!v || v->data() != data || v->width() != level.width() || v->height() != height || v->format() != level.format()) {
    // A draw still queued may hold the old view: it lives until the frame's flush.
    if (v) c.frame.keepAlive.push_back(v);
    a.layerView = std::make_shared<glint::Image>(glint::Image::view(level.format(), level.width(), height, data));
  }
  return a.layerView.get();
}

// The image of an attachment; `stencilPlane`: the stencil half of a packed depth-stencil
// renderbuffer (attached at GL_STENCIL_ATTACHMENT).
glint::Image* attachmentImage(GlContext& c, const FramebufferAttachment& a, bool stencilPlane = false) {
  if (a.type == GL_RENDERBUFFER) {
    auto it = c.shared->renderbuffers.find(a.name);
    if (it == c.shared->renderbuffers.end() || !it->second || !it->second->image) return nullptr;
    RenderbufferObject& r = *it->second;
    return stencilPlane && r.stencilImage ? r.stencilImage.get() : r.image.get();
  }
  if (a.type == GL_TEXTURE) {
    auto it = c.shared->textures.find(a.name);
    if (it == c.shared->textures.end() || !it->second) return nullptr;
    glint::Texture& t = it->second->texture;
    int face = isCubeFace(a.textureTarget) ? int(a.textureTarget - GL_TEXTURE_CUBE_MAP_POSITIVE_X) : 0;
    if (a.level >= t.levelCount() || face >= t.faceCount()) return nullptr;
    glint::Image& img = t.level(a.level, face);
    if (img.empty()) return nullptr;
    const GLenum target = it->second->target;
    if (!a.layered && (target == GL_TEXTURE_3D || target == GL_TEXTURE_1D_ARRAY || target == GL_TEXTURE_2D_ARRAY))
      return layerImage(c, a, target, img);
    return &img;
  }
  return nullptr;
}

const RenderbufferObject* attachedRenderbuffer(GlContext& c, const FramebufferAttachment& a) {
  if (a.type != GL_RENDERBUFFER) return nullptr;
  auto it = c.shared->renderbuffers.find(a.name);
  return it == c.shared->renderbuffers.end() ? nullptr : it->second.get();
}

bool colorRenderable(glint::Format f) { return f == glint::Format::RGBA8 || f == glint::Format::RGBA32F; }
bool depthFormat(glint::Format f) { return f == glint::Format::Depth24 || f == glint::Format::Depth32F; }

}  // namespace

GLenum framebufferStatus(GlContext& c, GLuint name) {
  if (name == 0) return GL_FRAMEBUFFER_COMPLETE;
  FramebufferObject& fbo = *c.framebuffers[name];
  const bool core = coreProfile(c);
  int count = 0, w = -1, h = -1, samples = -1;
  bool sizeMismatch = false, sampleMismatch = false, unsupported = false;
  enum Kind { kColor, kDepth, kStencil };
  auto check = [&](const FramebufferAttachment& a, Kind kind) -> bool {
    if (a.type == GL_NONE) return true;
    glint::Image* img = attachmentImage(c, a, kind == kStencil);
    if (!img || img->width() == 0 || img->height() == 0) return false;
    const glint::Format f = img->format();
    if (kind == kColor) {
      if (depthFormat(f) || f == glint::Format::Stencil8) return false;
      unsupported |= !colorRenderable(f);
    } else if (kind == kDepth ? !depthFormat(f) : f != glint::Format::Stencil8) {
      return false;
    }
    const RenderbufferObject* r = attachedRenderbuffer(c, a);
    unsupported |= (r && !r->renderable) || unsupportedTextureAttachment(c, a);
    const int s = r ? r->samples : 0;
    if (samples >= 0 && s != samples) sampleMismatch = true;
    samples = s;
    if (w >= 0 && (img->width() != w || img->height() != h)) sizeMismatch = true;
    w = img->width();
    h = img->height();
    ++count;
    return true;
  };
  for (auto& a : fbo.color)
    if (!check(a, kColor)) return GL_FRAMEBUFFER_INCOMPLETE_ATTACHMENT;
  if (!check(fbo.depth, kDepth) || !check(fbo.stencil, kStencil)) return GL_FRAMEBUFFER_INCOMPLETE_ATTACHMENT;
  if (count == 0) return GL_FRAMEBUFFER_INCOMPLETE_MISSING_ATTACHMENT;
  if (!core) {
    if (sizeMismatch) return GL_FRAMEBUFFER_INCOMPLETE_DIMENSIONS_EXT;
    auto missing = [&](GLenum b) { return b != GL_NONE && fbo.color[b - GL_COLOR_ATTACHMENT0].type == GL_NONE; };
    if (missing(fbo.drawBuffer)) return GL_FRAMEBUFFER_INCOMPLETE_DRAW_BUFFER;
    for (GLenum b : fbo.moreDrawBuffers)
      if (missing(b)) return GL_FRAMEBUFFER_INCOMPLETE_DRAW_BUFFER;
    if (missing(fbo.readBuffer)) return GL_FRAMEBUFFER_INCOMPLETE_READ_BUFFER;
  }
  if (sampleMismatch) return GL_FRAMEBUFFER_INCOMPLETE_MULTISAMPLE;
  // The two halves of a packed depth-stencil image cannot be paired with another buffer.
  if (fbo.depth.type != GL_NONE && fbo.stencil.type != GL_NONE &&
      (fbo.depth.type != fbo.stencil.type || fbo.depth.name != fbo.stencil.name)) {
    const RenderbufferObject* d = attachedRenderbuffer(c, fbo.depth);
    const RenderbufferObject* s = attachedRenderbuffer(c, fbo.stencil);
    if ((d && d->stencilImage) || (s && s->stencilImage)) unsupported = true;
  }
  return unsupported ? GL_FRAMEBUFFER_UNSUPPORTED : GL_FRAMEBUFFER_COMPLETE;
}

GLenum drawFramebufferError(GlContext& c) {
  return c.boundFramebuffer != 0 && framebufferStatus(c, c.boundFramebuffer) != GL_FRAMEBUFFER_COMPLETE
             ? GL_INVALID_FRAMEBUFFER_OPERATION
             : GL_NO_ERROR;
}

GLenum readFramebufferStatus(GlContext& c) { return framebufferStatus(c, c.core30.readFramebuffer); }

glint::Framebuffer* framebufferObjectTarget(GlContext& c, GLuint name) {
  auto it = c.framebuffers.find(name);
  if (it == c.framebuffers.end() || framebufferStatus(c, name) != GL_FRAMEBUFFER_COMPLETE) return nullptr;
  FramebufferObject& fbo = *it->second;
  glint::Framebuffer& fb = fbo.framebuffer;
  // Draw buffer i is glint colour target i. Fixed function writes one colour, which the pipeline
  // writes to every target (ARB_draw_buffers: the single fragment colour goes to all of them).
  static_assert(kMaxDrawBuffersArb <= glint::kMaxColorAttachments);
  std::array<glint::Image*, kMaxDrawBuffersArb> colors{};
  if (fbo.drawBuffer != GL_NONE) colors[0] = attachmentImage(c, fbo.color[fbo.drawBuffer - GL_COLOR_ATTACHMENT0]);
  for (size_t i = 0; i < fbo.moreDrawBuffers.size(); ++i)
    if (GLenum b = fbo.moreDrawBuffers[i]; b != GL_NONE) colors[i + 1] = attachmentImage(c, fbo.color[b - GL_COLOR_ATTACHMENT0]);
  glint::Image* depth = attachmentImage(c, fbo.depth);
  glint::Image* stencil = attachmentImage(c, fbo.stencil, true);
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
  return attachmentImage(c, fbo.color[fbo.readBuffer - GL_COLOR_ATTACHMENT0]);
}

int queryCoreFramebufferState(GlContext& c, GLenum pname, double* v) {
  switch (pname) {
    case GL_READ_FRAMEBUFFER_BINDING: v[0] = c.core30.readFramebuffer; return 1;
    case GL_MAX_SAMPLES: v[0] = kMaxSamples; return 1;
    case GL_CLAMP_READ_COLOR: v[0] = c.core30.clampReadColor; return 1;
    case GL_CLAMP_FRAGMENT_COLOR:
    case GL_CLAMP_VERTEX_COLOR:
      if (coreProfile(c)) return 0;
      v[0] = pname == GL_CLAMP_FRAGMENT_COLOR ? c.core30.clampFragmentColor : c.core30.clampVertexColor;
      return 1;
    default: return 0;
  }
}

}  // namespace glint::gl

namespace {

// The binding a framebuffer target names (GL_FRAMEBUFFER is the draw binding for everything
// but glBindFramebuffer, section 4.4.1); null for another enum.
GLuint* framebufferBinding(GlContext& c, GLenum target) {
  if (target == GL_FRAMEBUFFER || target == GL_DRAW_FRAMEBUFFER) return &c.boundFramebuffer;
  if (target == GL_READ_FRAMEBUFFER) return &c.core30.readFramebuffer;
  return nullptr;
}

FramebufferAttachment* attachmentPoint(FramebufferObject& f, GLenum a) {
  if (a >= GL_COLOR_ATTACHMENT0 && a < GL_COLOR_ATTACHMENT0 + kMaxColorAttachmentsExt) return &f.color[a - GL_COLOR_ATTACHMENT0];
  if (a == GL_DEPTH_ATTACHMENT) return &f.depth;
  if (a == GL_STENCIL_ATTACHMENT) return &f.stencil;
  return nullptr;
}
// An attachment attachmentPoint does not know: a colour attachment beyond the implementation's
// count is INVALID_OPERATION (as in Mesa), anything else INVALID_ENUM.
GLenum attachmentError(GLenum a) {
  return a >= GL_COLOR_ATTACHMENT0 && a < GL_COLOR_ATTACHMENT0 + 32 ? GL_INVALID_OPERATION : GL_INVALID_ENUM;
}

// Sets `attachment` (GL_DEPTH_STENCIL_ATTACHMENT: both depth and stencil) of the framebuffer
// object bound to `target`, after the checks common to texture and renderbuffer attachment.
// Returns false (error recorded) when the target, binding or attachment is wrong.
bool attachmentsOf(GlContext& c, GLenum target, GLenum attachment, std::array<FramebufferAttachment*, 2>& out) {
  GLuint* binding = framebufferBinding(c, target);
  if (!binding) return setError(c, GL_INVALID_ENUM), false;
  if (*binding == 0) return setError(c, GL_INVALID_OPERATION), false;
  FramebufferObject& f = *c.framebuffers[*binding];
  if (attachment == GL_DEPTH_STENCIL_ATTACHMENT) {
    out = {&f.depth, &f.stencil};
    return true;
  }
  FramebufferAttachment* a = attachmentPoint(f, attachment);
  if (!a) return setError(c, attachmentError(attachment)), false;
  out = {a, nullptr};
  return true;
}

void assign(std::array<FramebufferAttachment*, 2>& points, const FramebufferAttachment& value) {
  for (FramebufferAttachment* p : points)
    if (p) *p = value;
}

void genFramebuffers(GlContext& c, GLsizei n, GLuint* framebuffers) {
  if (c.insideBeginEnd) return setError(c, GL_INVALID_OPERATION);
  if (n < 0) return setError(c, GL_INVALID_VALUE);
  for (GLsizei i = 0; i < n; ++i) {
    while (c.framebuffers.count(c.nextFramebuffer)) ++c.nextFramebuffer;
    framebuffers[i] = c.nextFramebuffer++;
    c.framebuffers[framebuffers[i]] = nullptr;
  }
}

// glBindFramebuffer; `requireGenerated`: ARB_framebuffer_object in a core context, where a name
// glGenFramebuffers did not return (or one deleted since) is INVALID_OPERATION.
void bindFramebuffer(GlContext& c, GLenum target, GLuint framebuffer, bool requireGenerated) {
  if (!beginStateChange(c)) return;
  if (!framebufferBinding(c, target)) return setError(c, GL_INVALID_ENUM);
  if (framebuffer != 0) {
    auto it = c.framebuffers.find(framebuffer);
    if (it == c.framebuffers.end() && requireGenerated) return setError(c, GL_INVALID_OPERATION);
    auto& f = c.framebuffers[framebuffer];
    if (!f) {
      f = std::make_unique<FramebufferObject>();
      f->name = framebuffer;
    }
  }
  flushRendering(c);
  if (target != GL_READ_FRAMEBUFFER) c.boundFramebuffer = framebuffer;
  if (target != GL_DRAW_FRAMEBUFFER) c.core30.readFramebuffer = framebuffer;
}

void deleteFramebuffers(GlContext& c, GLsizei n, const GLuint* framebuffers) {
  if (!beginStateChange(c)) return;
  if (n < 0) return setError(c, GL_INVALID_VALUE);
  flushRendering(c);
  for (GLsizei i = 0; i < n; ++i) {
    if (framebuffers[i] == 0) continue;
    if (c.boundFramebuffer == framebuffers[i]) c.boundFramebuffer = 0;
    if (c.core30.readFramebuffer == framebuffers[i]) c.core30.readFramebuffer = 0;
    c.framebuffers.erase(framebuffers[i]);
  }
}

GLboolean isFramebuffer(GlContext& c, GLuint framebuffer) {
  auto it = c.framebuffers.find(framebuffer);
  return it != c.framebuffers.end() && it->second ? GL_TRUE : GL_FALSE;
}

GLenum checkFramebufferStatus(GlContext& c, GLenum target) {
  if (c.insideBeginEnd) return setError(c, GL_INVALID_OPERATION), 0;
  GLuint* binding = framebufferBinding(c, target);
  if (!binding) return setError(c, GL_INVALID_ENUM), 0;
  return framebufferStatus(c, *binding);
}

// GL_MAX_ARRAY_TEXTURE_LAYERS as Mesa reports it (GL 3.0 asks for at least 256): the largest
// layer glFramebufferTextureLayer accepts.
constexpr int kMaxFramebufferLayers = 2048;

// Which glFramebufferTexture* call: the dimensionality its textarget must have, a layer of a
// 3D / array texture, or any texture (layered for 3D, cube and array ones, GL 3.2).
enum class TextureCall { k1D, k2D, k3D, kLayer, kAny };

bool layeredTarget(GLenum t) {
  return t == GL_TEXTURE_3D || t == GL_TEXTURE_CUBE_MAP || t == GL_TEXTURE_1D_ARRAY || t == GL_TEXTURE_2D_ARRAY ||
         t == GL_TEXTURE_CUBE_MAP_ARRAY || t == GL_TEXTURE_2D_MULTISAMPLE_ARRAY;
}

void framebufferTexture(GlContext& c, TextureCall call, GLenum target, GLenum attachment, GLenum textarget,
                        GLuint texture, GLint level, GLint layer) {
  if (!beginStateChange(c)) return;
  std::array<FramebufferAttachment*, 2> points{};
  if (!framebufferBinding(c, target)) return setError(c, GL_INVALID_ENUM);
  // The texture first, as Mesa: an unknown name is INVALID_OPERATION before attachment checks.
  const TextureObject* t = nullptr;
  if (texture != 0) {
    auto it = c.shared->textures.find(texture);
    if (it == c.shared->textures.end() || !it->second || it->second->target == 0) return setError(c, GL_INVALID_OPERATION);
    t = it->second.get();
    const GLenum objTarget = t->target;
    switch (call) {
      case TextureCall::k1D:
        if (textarget != GL_TEXTURE_1D || objTarget != GL_TEXTURE_1D) return setError(c, GL_INVALID_OPERATION);
        break;
      case TextureCall::k2D: {
        const bool twoD = textarget == GL_TEXTURE_2D || textarget == GL_TEXTURE_RECTANGLE || isCubeFace(textarget) ||
                          textarget == GL_TEXTURE_2D_MULTISAMPLE;
        if (!twoD || !(objTarget == textarget || (objTarget == GL_TEXTURE_CUBE_MAP && isCubeFace(textarget))))
          return setError(c, GL_INVALID_OPERATION);
        break;
      }
      case TextureCall::k3D:
        if (textarget != GL_TEXTURE_3D || objTarget != GL_TEXTURE_3D) return setError(c, GL_INVALID_OPERATION);
        break;
      case TextureCall::kLayer:
        if (!layeredTarget(objTarget) || objTarget == GL_TEXTURE_CUBE_MAP) return setError(c, GL_INVALID_OPERATION);
        break;
      case TextureCall::kAny: break;
    }
  }
  if (!attachmentsOf(c, target, attachment, points)) return;
  if (texture != 0) {
    const GLenum objTarget = t->target;
    const int levels = objTarget == GL_TEXTURE_3D ? kMax3DTextureLevels : kMaxTextureLevels;
    if (level < 0 || level >= levels || (objTarget == GL_TEXTURE_RECTANGLE && level != 0)) return setError(c, GL_INVALID_VALUE);
    if ((call == TextureCall::kLayer || call == TextureCall::k3D) &&
        (layer < 0 || layer >= (objTarget == GL_TEXTURE_3D ? 1 << (kMax3DTextureLevels - 1) : kMaxFramebufferLayers)))
      return setError(c, GL_INVALID_VALUE);
  }
  flushRendering(c);
  if (texture == 0) return assign(points, {});
  FramebufferAttachment a{GL_TEXTURE, texture, call == TextureCall::k1D || call == TextureCall::k2D || call == TextureCall::k3D ? textarget : t->target,
                          level, layer, false};
  if (call == TextureCall::kAny) {
    a.zoffset = 0;
    a.layered = layeredTarget(t->target);
    if (t->target == GL_TEXTURE_CUBE_MAP) a.textureTarget = GL_TEXTURE_CUBE_MAP;
  }
  assign(points, a);
}

void framebufferRenderbuffer(GlContext& c, GLenum target, GLenum attachment, GLenum renderbufferTarget,
                             GLuint renderbuffer, bool ext) {
  if (!beginStateChange(c)) return;
  if (!framebufferBinding(c, target)) return setError(c, GL_INVALID_ENUM);
  // EXT_framebuffer_object ignored the renderbuffer target when detaching; GL 3.0 checks it.
  if (renderbufferTarget != GL_RENDERBUFFER && (!ext || renderbuffer != 0)) return setError(c, GL_INVALID_ENUM);
  std::array<FramebufferAttachment*, 2> points{};
  if (!attachmentsOf(c, target, attachment, points)) return;
  if (renderbuffer != 0) {
    auto it = c.shared->renderbuffers.find(renderbuffer);
    if (it == c.shared->renderbuffers.end() || !it->second) return setError(c, GL_INVALID_OPERATION);
  }
  flushRendering(c);
  if (renderbuffer == 0) return assign(points, {});
  assign(points, {GL_RENDERBUFFER, renderbuffer, 0, 0, 0, false});
}

// Table 6.35's per-component sizes, component type and encoding of an attachment's image.
struct ImageDescription {
  int red = 0, green = 0, blue = 0, alpha = 0, depth = 0, stencil = 0;
  GLenum componentType = GL_UNSIGNED_NORMALIZED;
};

ImageDescription describe(glint::Format f, GLenum baseFormat) {
  ImageDescription d;
  switch (f) {
    case glint::Format::RGBA8: d.red = d.green = d.blue = d.alpha = 8; break;
    case glint::Format::RGB8: d.red = d.green = d.blue = 8; break;
    case glint::Format::RGBA32F:
      d.red = d.green = d.blue = d.alpha = 32;
      d.componentType = GL_FLOAT;
      break;
    case glint::Format::Depth24: d.depth = 24; break;
    case glint::Format::Depth32F:
      d.depth = 32;
      d.componentType = GL_FLOAT;
      break;
    case glint::Format::Stencil8:
      d.stencil = 8;
      d.componentType = GL_UNSIGNED_INT;
      break;
    default: d.red = d.green = d.blue = d.alpha = 8; break;
  }
  if (baseFormat == GL_RGB) d.alpha = 0;
  return d;
}

GLenum baseRenderbufferFormat(GLenum internalFormat);

// A glGetFramebufferAttachmentParameteriv pname of GL 3.2 (Table 6.35).
bool attachmentPname(GLenum p) {
  switch (p) {
    case GL_FRAMEBUFFER_ATTACHMENT_OBJECT_TYPE: case GL_FRAMEBUFFER_ATTACHMENT_OBJECT_NAME:
    case GL_FRAMEBUFFER_ATTACHMENT_TEXTURE_LEVEL: case GL_FRAMEBUFFER_ATTACHMENT_TEXTURE_CUBE_MAP_FACE:
    case GL_FRAMEBUFFER_ATTACHMENT_TEXTURE_LAYER: case GL_FRAMEBUFFER_ATTACHMENT_LAYERED:
    case GL_FRAMEBUFFER_ATTACHMENT_RED_SIZE: case GL_FRAMEBUFFER_ATTACHMENT_GREEN_SIZE:
    case GL_FRAMEBUFFER_ATTACHMENT_BLUE_SIZE: case GL_FRAMEBUFFER_ATTACHMENT_ALPHA_SIZE:
    case GL_FRAMEBUFFER_ATTACHMENT_DEPTH_SIZE: case GL_FRAMEBUFFER_ATTACHMENT_STENCIL_SIZE:
    case GL_FRAMEBUFFER_ATTACHMENT_COMPONENT_TYPE: case GL_FRAMEBUFFER_ATTACHMENT_COLOR_ENCODING:
      return true;
    default: return false;
  }
}

void getAttachmentParameter(GlContext& c, GLenum target, GLenum attachment, GLenum pname, GLint* params, bool ext) {
  if (c.insideBeginEnd) return setError(c, GL_INVALID_OPERATION);
  GLuint* binding = framebufferBinding(c, target);
  if (!binding) return setError(c, GL_INVALID_ENUM);
  if (*binding == 0) {
    // GL 3.0: the window-system framebuffer's buffers answer as FRAMEBUFFER_DEFAULT objects.
    if (ext) return setError(c, GL_INVALID_OPERATION);
    int bits = 0;
    ImageDescription d;
    const bool rgb565 = c.osmesa.format == OSMESA_RGB_565;
    const bool alpha = c.osmesa.format == OSMESA_RGBA || c.osmesa.format == OSMESA_BGRA || c.osmesa.format == OSMESA_ARGB;
    switch (attachment) {
      case GL_FRONT_LEFT: case GL_BACK_LEFT:
        bits = 1;
        d.red = d.blue = rgb565 ? 5 : 8;
        d.green = rgb565 ? 6 : 8;
        d.alpha = alpha ? 8 : 0;
        break;
      case GL_FRONT_RIGHT: case GL_BACK_RIGHT: break;
      case GL_DEPTH: bits = d.depth = std::max(c.osmesa.depthBits, 0); break;
      case GL_STENCIL:
        bits = d.stencil = std::max(c.osmesa.stencilBits, 0);
        break;
      default: return setError(c, GL_INVALID_ENUM);
    }
    if (bits == 0) {
      if (pname == GL_FRAMEBUFFER_ATTACHMENT_OBJECT_TYPE) *params = GL_NONE;
      else if (pname == GL_FRAMEBUFFER_ATTACHMENT_OBJECT_NAME) *params = 0;
      else setError(c, GL_INVALID_OPERATION);
      return;
    }
    switch (pname) {
      case GL_FRAMEBUFFER_ATTACHMENT_OBJECT_TYPE: *params = GL_FRAMEBUFFER_DEFAULT; break;
      case GL_FRAMEBUFFER_ATTACHMENT_OBJECT_NAME: *params = 0; break;
      case GL_FRAMEBUFFER_ATTACHMENT_RED_SIZE: *params = d.red; break;
      case GL_FRAMEBUFFER_ATTACHMENT_GREEN_SIZE: *params = d.green; break;
      case GL_FRAMEBUFFER_ATTACHMENT_BLUE_SIZE: *params = d.blue; break;
      case GL_FRAMEBUFFER_ATTACHMENT_ALPHA_SIZE: *params = d.alpha; break;
      case GL_FRAMEBUFFER_ATTACHMENT_DEPTH_SIZE: *params = d.depth; break;
      case GL_FRAMEBUFFER_ATTACHMENT_STENCIL_SIZE: *params = d.stencil; break;
      case GL_FRAMEBUFFER_ATTACHMENT_COMPONENT_TYPE:
        *params = attachment == GL_STENCIL ? GL_UNSIGNED_INT : GL_UNSIGNED_NORMALIZED;
        break;
      case GL_FRAMEBUFFER_ATTACHMENT_COLOR_ENCODING: *params = GL_LINEAR; break;
      default: setError(c, GL_INVALID_ENUM);
    }
    return;
  }
  FramebufferObject& f = *c.framebuffers[*binding];
  const FramebufferAttachment* a;
  if (attachment == GL_DEPTH_STENCIL_ATTACHMENT && !ext) {
    // Both halves must be the same image (GL 3.0 section 6.1.13).
    if (f.depth.type != f.stencil.type || f.depth.name != f.stencil.name) return setError(c, GL_INVALID_OPERATION);
    if (pname == GL_FRAMEBUFFER_ATTACHMENT_COMPONENT_TYPE) return setError(c, GL_INVALID_OPERATION);
    a = &f.depth;
  } else {
    a = attachmentPoint(f, attachment);
    if (!a) return setError(c, attachmentError(attachment));
  }
  if (a->type == GL_NONE) {
    // GL 3.0: only the type and name of an empty attachment are queryable.
    if (pname == GL_FRAMEBUFFER_ATTACHMENT_OBJECT_TYPE) *params = GL_NONE;
    else if (pname == GL_FRAMEBUFFER_ATTACHMENT_OBJECT_NAME) *params = 0;
    else setError(c, ext || !attachmentPname(pname) ? GL_INVALID_ENUM : GL_INVALID_OPERATION);
    return;
  }
  const bool texture = a->type == GL_TEXTURE;
  auto imageDescription = [&]() {
    const glint::Image* img = attachmentImage(c, *a, attachment == GL_STENCIL_ATTACHMENT);
    GLenum base = 0;
    if (const RenderbufferObject* r = attachedRenderbuffer(c, *a)) base = baseRenderbufferFormat(r->internalFormat);
    else if (const TextureObject* t = attachedTexture(c, *a)) base = baseInternalFormat(t->levels[0][size_t(a->level)].internalFormat);
    ImageDescription d = img ? describe(img->format(), base) : ImageDescription{};
    // A packed depth-stencil renderbuffer has both sizes.
    if (const RenderbufferObject* r = attachedRenderbuffer(c, *a); r && r->stencilImage) {
      d.depth = r->image && r->image->format() == glint::Format::Depth32F ? 32 : 24;
      d.stencil = 8;
      if (attachment == GL_DEPTH_ATTACHMENT && d.depth == 32) d.componentType = GL_FLOAT;
      if (attachment == GL_STENCIL_ATTACHMENT) d.componentType = GL_UNSIGNED_INT;
    }
    return d;
  };
  switch (pname) {
    case GL_FRAMEBUFFER_ATTACHMENT_OBJECT_TYPE: *params = GLint(a->type); return;
    case GL_FRAMEBUFFER_ATTACHMENT_OBJECT_NAME: *params = GLint(a->name); return;
    case GL_FRAMEBUFFER_ATTACHMENT_TEXTURE_LEVEL:
      if (!texture) return setError(c, GL_INVALID_ENUM);
      *params = a->level;
      return;
    case GL_FRAMEBUFFER_ATTACHMENT_TEXTURE_CUBE_MAP_FACE:
      if (!texture) return setError(c, GL_INVALID_ENUM);
      *params = isCubeFace(a->textureTarget) ? GLint(a->textureTarget) : 0;
      return;
    case GL_FRAMEBUFFER_ATTACHMENT_TEXTURE_LAYER:
      if (!texture) return setError(c, GL_INVALID_ENUM);
      *params = a->zoffset;
      return;
    case GL_FRAMEBUFFER_ATTACHMENT_LAYERED:
      if (ext) break;
      if (!texture) return setError(c, GL_INVALID_ENUM);
      *params = a->layered ? GL_TRUE : GL_FALSE;
      return;
    default: break;
  }
  if (!ext) {
    const ImageDescription d = imageDescription();
    switch (pname) {
      case GL_FRAMEBUFFER_ATTACHMENT_RED_SIZE: *params = d.red; return;
      case GL_FRAMEBUFFER_ATTACHMENT_GREEN_SIZE: *params = d.green; return;
      case GL_FRAMEBUFFER_ATTACHMENT_BLUE_SIZE: *params = d.blue; return;
      case GL_FRAMEBUFFER_ATTACHMENT_ALPHA_SIZE: *params = d.alpha; return;
      case GL_FRAMEBUFFER_ATTACHMENT_DEPTH_SIZE: *params = d.depth; return;
      case GL_FRAMEBUFFER_ATTACHMENT_STENCIL_SIZE: *params = d.stencil; return;
      case GL_FRAMEBUFFER_ATTACHMENT_COMPONENT_TYPE: *params = GLint(d.componentType); return;
      case GL_FRAMEBUFFER_ATTACHMENT_COLOR_ENCODING: *params = GL_LINEAR; return;
      default: break;
    }
  }
  setError(c, GL_INVALID_ENUM);
}

// -- renderbuffers

}  // namespace

void glint::gl::detachFromBoundFramebuffers(GlContext& c, GLenum type, GLuint name) {
  for (GLuint bound : {c.boundFramebuffer, c.core30.readFramebuffer}) {
    auto it = bound ? c.framebuffers.find(bound) : c.framebuffers.end();
    if (it == c.framebuffers.end() || !it->second) continue;
    FramebufferObject& f = *it->second;
    for (FramebufferAttachment& a : f.color)
      if (a.type == type && a.name == name) a = {};
    for (FramebufferAttachment* a : {&f.depth, &f.stencil})
      if (a->type == type && a->name == name) *a = {};
  }
}

namespace {

void genRenderbuffers(GlContext& c, GLsizei n, GLuint* renderbuffers) {
  if (c.insideBeginEnd) return setError(c, GL_INVALID_OPERATION);
  if (n < 0) return setError(c, GL_INVALID_VALUE);
  for (GLsizei i = 0; i < n; ++i) {
    while (c.shared->renderbuffers.count(c.shared->nextRenderbuffer)) ++c.shared->nextRenderbuffer;
    renderbuffers[i] = c.shared->nextRenderbuffer++;
    c.shared->renderbuffers[renderbuffers[i]] = nullptr;
  }
}

void bindRenderbuffer(GlContext& c, GLenum target, GLuint renderbuffer, bool requireGenerated) {
  if (!beginStateChange(c)) return;
  if (target != GL_RENDERBUFFER) return setError(c, GL_INVALID_ENUM);
  if (renderbuffer != 0) {
    auto it = c.shared->renderbuffers.find(renderbuffer);
    if (it == c.shared->renderbuffers.end() && requireGenerated) return setError(c, GL_INVALID_OPERATION);
    auto& r = c.shared->renderbuffers[renderbuffer];
    if (!r) {
      r = std::make_shared<RenderbufferObject>();
      r->name = renderbuffer;
    }
  }
  c.boundRenderbuffer = renderbuffer;
}

void deleteRenderbuffers(GlContext& c, GLsizei n, const GLuint* renderbuffers) {
  if (!beginStateChange(c)) return;
  if (n < 0) return setError(c, GL_INVALID_VALUE);
  flushRendering(c);
  for (GLsizei i = 0; i < n; ++i) {
    GLuint name = renderbuffers[i];
    if (name == 0) continue;
    if (c.boundRenderbuffer == name) c.boundRenderbuffer = 0;
    detachFromBoundFramebuffers(c, GL_RENDERBUFFER, name);
    c.shared->renderbuffers.erase(name);
  }
}

// How glint stores a renderbuffer internal format (GL 3.0 Table 3.16's sized formats and the
// base ones). `renderable`: glint can draw into it. False return: not a renderbuffer format.
struct RenderbufferFormat {
  glint::Format format = glint::Format::RGBA8;
  bool packedStencil = false;  // a second Stencil8 image
  bool renderable = true;
};

bool renderbufferFormat(GLenum f, bool core, RenderbufferFormat* out) {
  switch (f) {
    case GL_RGB: case GL_RGBA: case GL_RGB8: case GL_RGBA8: case GL_RGBA4: case GL_RGB5_A1: case GL_RGB5: case GL_RGB10_A2:
    case GL_RGB4: case GL_RGB10: case GL_RGB12: case GL_RGBA12: case GL_RGB16: case GL_RGBA16: case GL_R3_G3_B2:
    case GL_RGBA2: case GL_RGB565:
      *out = {glint::Format::RGBA8, false, true};
      return true;
    case GL_RGBA32F: case GL_RGBA16F: case GL_RGB32F: case GL_RGB16F:
      *out = {glint::Format::RGBA32F, false, true};
      return true;
    case GL_DEPTH_COMPONENT: case GL_DEPTH_COMPONENT16: case GL_DEPTH_COMPONENT24:
      *out = {glint::Format::Depth24, false, true};
      return true;
    case GL_DEPTH_COMPONENT32: case GL_DEPTH_COMPONENT32F: *out = {glint::Format::Depth32F, false, true}; return true;
    case GL_DEPTH_STENCIL: case GL_DEPTH24_STENCIL8: *out = {glint::Format::Depth24, true, true}; return true;
    case GL_DEPTH32F_STENCIL8: *out = {glint::Format::Depth32F, true, true}; return true;
    case GL_STENCIL_INDEX: case GL_STENCIL_INDEX1: case GL_STENCIL_INDEX4: case GL_STENCIL_INDEX8: case GL_STENCIL_INDEX16:
      *out = {glint::Format::Stencil8, false, true};
      return true;
    // Valid GL 3.0 renderbuffer formats glint does not render to: one- and two-channel, sRGB,
    // packed float and integer colour. Storage exists; a framebuffer using them is UNSUPPORTED.
    case GL_RED: case GL_RG: case GL_R8: case GL_RG8: case GL_R16: case GL_RG16: case GL_R16F: case GL_RG16F:
    case GL_R32F: case GL_RG32F: case GL_R11F_G11F_B10F: case GL_SRGB: case GL_SRGB8: case GL_SRGB_ALPHA:
    case GL_SRGB8_ALPHA8: case GL_R8I: case GL_R8UI: case GL_R16I: case GL_R16UI: case GL_R32I: case GL_R32UI:
    case GL_RG8I: case GL_RG8UI: case GL_RG16I: case GL_RG16UI: case GL_RG32I: case GL_RG32UI: case GL_RGB8I:
    case GL_RGB8UI: case GL_RGB16I: case GL_RGB16UI: case GL_RGB32I: case GL_RGB32UI: case GL_RGBA8I: case GL_RGBA8UI:
    case GL_RGBA16I: case GL_RGBA16UI: case GL_RGBA32I: case GL_RGBA32UI: case GL_RGB10_A2UI:
      *out = {glint::Format::RGBA8, false, false};
      return true;
    // The legacy base formats are colour-renderable only in a compatibility context.
    case GL_ALPHA: case GL_ALPHA8: case GL_LUMINANCE: case GL_LUMINANCE8: case GL_LUMINANCE_ALPHA:
    case GL_LUMINANCE8_ALPHA8: case GL_INTENSITY: case GL_INTENSITY8:
      if (core) return false;
      *out = {glint::Format::RGBA8, false, false};
      return true;
    default: return false;
  }
}

GLenum baseRenderbufferFormat(GLenum internalFormat) {
  switch (internalFormat) {
    case GL_RGB: case GL_RGB8: case GL_RGB5: case GL_RGB4: case GL_RGB10: case GL_RGB12: case GL_RGB16:
    case GL_R3_G3_B2: case GL_RGB565: case GL_RGB32F: case GL_RGB16F:
      return GL_RGB;
    default: return GL_RGBA;
  }
}

// The bound renderbuffer; null when none is bound or another context of the share group deleted it.
RenderbufferObject* boundRenderbufferObject(GlContext& c) {
  if (c.boundRenderbuffer == 0) return nullptr;
  auto it = c.shared->renderbuffers.find(c.boundRenderbuffer);
  return it == c.shared->renderbuffers.end() ? nullptr : it->second.get();
}

void renderbufferStorage(GlContext& c, GLenum target, GLsizei samples, GLenum internalFormat, GLsizei width,
                         GLsizei height, bool ext) {
  if (!beginStateChange(c)) return;
  if (target != GL_RENDERBUFFER) return setError(c, GL_INVALID_ENUM);
  if (c.boundRenderbuffer == 0) return setError(c, GL_INVALID_OPERATION);
  RenderbufferFormat rf;
  if (!renderbufferFormat(internalFormat, coreProfile(c), &rf)) return setError(c, GL_INVALID_ENUM);
  if (ext && !rf.renderable) return setError(c, GL_INVALID_ENUM);
  if (width < 0 || height < 0 || width > kMaxRenderbufferSize || height > kMaxRenderbufferSize)
    return setError(c, GL_INVALID_VALUE);
  if (samples < 0 || samples > kMaxSamples) return setError(c, GL_INVALID_VALUE);
  RenderbufferObject* bound = boundRenderbufferObject(c);
  if (!bound) return setError(c, GL_INVALID_OPERATION);
  // The storage first: when it cannot be had, OUT_OF_MEMORY and the renderbuffer is unchanged.
  std::unique_ptr<glint::Image> image, stencilImage;
  try {
    image = std::make_unique<glint::Image>(rf.format, width, height);
    if (rf.packedStencil) stencilImage = std::make_unique<glint::Image>(glint::Format::Stencil8, width, height);
  } catch (const std::bad_alloc&) {
    return setError(c, GL_OUT_OF_MEMORY);
  }
  std::memset(image->data(), 0, image->sizeBytes());
  if (stencilImage) std::memset(stencilImage->data(), 0, stencilImage->sizeBytes());
  flushRendering(c);
  RenderbufferObject& r = *bound;
  r.internalFormat = internalFormat;
  r.width = width;
  r.height = height;
  // glint has no multisampling: a multisample renderbuffer is stored (and rendered) with one
  // sample at the pixel centre, reporting the count asked for (1-4 become 4, as llvmpipe).
  r.samples = samples > 0 ? kMaxSamples : 0;
  r.renderable = rf.renderable;
  r.image = std::move(image);
  r.stencilImage = std::move(stencilImage);
}

void getRenderbufferParameter(GlContext& c, GLenum target, GLenum pname, GLint* params) {
  if (c.insideBeginEnd) return setError(c, GL_INVALID_OPERATION);
  if (target != GL_RENDERBUFFER) return setError(c, GL_INVALID_ENUM);
  const RenderbufferObject* bound = boundRenderbufferObject(c);
  if (!bound) return setError(c, GL_INVALID_OPERATION);
  const RenderbufferObject& r = *bound;
  ImageDescription d;
  if (r.image) d = describe(r.image->format(), baseRenderbufferFormat(r.internalFormat));
  if (r.stencilImage) d.stencil = 8;
  switch (pname) {
    case GL_RENDERBUFFER_WIDTH: *params = r.width; break;
    case GL_RENDERBUFFER_HEIGHT: *params = r.height; break;
    case GL_RENDERBUFFER_INTERNAL_FORMAT: *params = GLint(r.internalFormat); break;
    case GL_RENDERBUFFER_SAMPLES: *params = r.samples; break;
    case GL_RENDERBUFFER_RED_SIZE: *params = d.red; break;
    case GL_RENDERBUFFER_GREEN_SIZE: *params = d.green; break;
    case GL_RENDERBUFFER_BLUE_SIZE: *params = d.blue; break;
    case GL_RENDERBUFFER_ALPHA_SIZE: *params = d.alpha; break;
    case GL_RENDERBUFFER_DEPTH_SIZE: *params = d.depth; break;
    case GL_RENDERBUFFER_STENCIL_SIZE: *params = d.stencil; break;
    default: setError(c, GL_INVALID_ENUM);
  }
}

GLboolean isRenderbuffer(GlContext& c, GLuint renderbuffer) {
  auto it = c.shared->renderbuffers.find(renderbuffer);
  return it != c.shared->renderbuffers.end() && it->second ? GL_TRUE : GL_FALSE;
}

}  // namespace

// -- EXT_framebuffer_object: user-chosen names are allowed, and its enums have the core values.

GLINT_GL_API void GLAPIENTRY glGenFramebuffersEXT(GLsizei n, GLuint* framebuffers) {
  immediate([&](GlContext& c) { genFramebuffers(c, n, framebuffers); });
}
GLINT_GL_API void GLAPIENTRY glBindFramebufferEXT(GLenum target, GLuint framebuffer) {
  immediate([&](GlContext& c) { bindFramebuffer(c, target, framebuffer, false); });
}
GLINT_GL_API void GLAPIENTRY glDeleteFramebuffersEXT(GLsizei n, const GLuint* framebuffers) {
  immediate([&](GlContext& c) { deleteFramebuffers(c, n, framebuffers); });
}
GLINT_GL_API GLboolean GLAPIENTRY glIsFramebufferEXT(GLuint framebuffer) {
  return immediateReturn<GLboolean>(GL_FALSE, [&](GlContext& c) { return isFramebuffer(c, framebuffer); });
}
GLINT_GL_API GLenum GLAPIENTRY glCheckFramebufferStatusEXT(GLenum target) {
  return immediateReturn<GLenum>(0, [&](GlContext& c) { return checkFramebufferStatus(c, target); });
}
GLINT_GL_API void GLAPIENTRY glFramebufferTexture1DEXT(GLenum target, GLenum attachment, GLenum textarget, GLuint texture, GLint level) {
  immediate([&](GlContext& c) { framebufferTexture(c, TextureCall::k1D, target, attachment, textarget, texture, level, 0); });
}
GLINT_GL_API void GLAPIENTRY glFramebufferTexture2DEXT(GLenum target, GLenum attachment, GLenum textarget, GLuint texture, GLint level) {
  immediate([&](GlContext& c) { framebufferTexture(c, TextureCall::k2D, target, attachment, textarget, texture, level, 0); });
}
GLINT_GL_API void GLAPIENTRY glFramebufferTexture3DEXT(GLenum target, GLenum attachment, GLenum textarget, GLuint texture,
                                                       GLint level, GLint zoffset) {
  immediate([&](GlContext& c) { framebufferTexture(c, TextureCall::k3D, target, attachment, textarget, texture, level, zoffset); });
}
GLINT_GL_API void GLAPIENTRY glFramebufferRenderbufferEXT(GLenum target, GLenum attachment, GLenum renderbufferTarget,
                                                          GLuint renderbuffer) {
  immediate([&](GlContext& c) { framebufferRenderbuffer(c, target, attachment, renderbufferTarget, renderbuffer, true); });
}
GLINT_GL_API void GLAPIENTRY glGetFramebufferAttachmentParameterivEXT(GLenum target, GLenum attachment, GLenum pname,
                                                                      GLint* params) {
  immediate([&](GlContext& c) { getAttachmentParameter(c, target, attachment, pname, params, true); });
}
GLINT_GL_API void GLAPIENTRY glGenRenderbuffersEXT(GLsizei n, GLuint* renderbuffers) {
  immediate([&](GlContext& c) { genRenderbuffers(c, n, renderbuffers); });
}
GLINT_GL_API void GLAPIENTRY glBindRenderbufferEXT(GLenum target, GLuint renderbuffer) {
  immediate([&](GlContext& c) { bindRenderbuffer(c, target, renderbuffer, false); });
}
GLINT_GL_API void GLAPIENTRY glDeleteRenderbuffersEXT(GLsizei n, const GLuint* renderbuffers) {
  immediate([&](GlContext& c) { deleteRenderbuffers(c, n, renderbuffers); });
}
GLINT_GL_API GLboolean GLAPIENTRY glIsRenderbufferEXT(GLuint renderbuffer) {
  return immediateReturn<GLboolean>(GL_FALSE, [&](GlContext& c) { return isRenderbuffer(c, renderbuffer); });
}
GLINT_GL_API void GLAPIENTRY glRenderbufferStorageEXT(GLenum target, GLenum internalFormat, GLsizei width, GLsizei height) {
  immediate([&](GlContext& c) { renderbufferStorage(c, target, 0, internalFormat, width, height, true); });
}
GLINT_GL_API void GLAPIENTRY glGetRenderbufferParameterivEXT(GLenum target, GLenum pname, GLint* params) {
  immediate([&](GlContext& c) { getRenderbufferParameter(c, target, pname, params); });
}

// -- GL 3.0 / ARB_framebuffer_object. In a core context names must come from glGen*.

GLINT_GL_API void GLAPIENTRY glGenFramebuffers(GLsizei n, GLuint* framebuffers) {
  immediate([&](GlContext& c) { genFramebuffers(c, n, framebuffers); });
}
GLINT_GL_API void GLAPIENTRY glBindFramebuffer(GLenum target, GLuint framebuffer) {
  immediate([&](GlContext& c) { bindFramebuffer(c, target, framebuffer, coreProfile(c)); });
}
GLINT_GL_API void GLAPIENTRY glDeleteFramebuffers(GLsizei n, const GLuint* framebuffers) {
  immediate([&](GlContext& c) { deleteFramebuffers(c, n, framebuffers); });
}
GLINT_GL_API GLboolean GLAPIENTRY glIsFramebuffer(GLuint framebuffer) {
  return immediateReturn<GLboolean>(GL_FALSE, [&](GlContext& c) { return isFramebuffer(c, framebuffer); });
}
GLINT_GL_API GLenum GLAPIENTRY glCheckFramebufferStatus(GLenum target) {
  return immediateReturn<GLenum>(0, [&](GlContext& c) { return checkFramebufferStatus(c, target); });
}
GLINT_GL_API void GLAPIENTRY glFramebufferTexture1D(GLenum target, GLenum attachment, GLenum textarget, GLuint texture, GLint level) {
  immediate([&](GlContext& c) { framebufferTexture(c, TextureCall::k1D, target, attachment, textarget, texture, level, 0); });
}
GLINT_GL_API void GLAPIENTRY glFramebufferTexture2D(GLenum target, GLenum attachment, GLenum textarget, GLuint texture, GLint level) {
  immediate([&](GlContext& c) { framebufferTexture(c, TextureCall::k2D, target, attachment, textarget, texture, level, 0); });
}
GLINT_GL_API void GLAPIENTRY glFramebufferTexture3D(GLenum target, GLenum attachment, GLenum textarget, GLuint texture,
                                                    GLint level, GLint zoffset) {
  immediate([&](GlContext& c) { framebufferTexture(c, TextureCall::k3D, target, attachment, textarget, texture, level, zoffset); });
}
GLINT_GL_API void GLAPIENTRY glFramebufferTextureLayer(GLenum target, GLenum attachment, GLuint texture, GLint level, GLint layer) {
  immediate([&](GlContext& c) { framebufferTexture(c, TextureCall::kLayer, target, attachment, 0, texture, level, layer); });
}
GLINT_GL_ALIAS(glFramebufferTextureLayerEXT, glFramebufferTextureLayer);
GLINT_GL_API void GLAPIENTRY glFramebufferTexture(GLenum target, GLenum attachment, GLuint texture, GLint level) {
  immediate([&](GlContext& c) { framebufferTexture(c, TextureCall::kAny, target, attachment, 0, texture, level, 0); });
}
GLINT_GL_API void GLAPIENTRY glFramebufferRenderbuffer(GLenum target, GLenum attachment, GLenum renderbufferTarget,
                                                       GLuint renderbuffer) {
  immediate([&](GlContext& c) { framebufferRenderbuffer(c, target, attachment, renderbufferTarget, renderbuffer, false); });
}
GLINT_GL_API void GLAPIENTRY glGetFramebufferAttachmentParameteriv(GLenum target, GLenum attachment, GLenum pname,
                                                                   GLint* params) {
  immediate([&](GlContext& c) { getAttachmentParameter(c, target, attachment, pname, params, false); });
}
GLINT_GL_API void GLAPIENTRY glGenRenderbuffers(GLsizei n, GLuint* renderbuffers) {
  immediate([&](GlContext& c) { genRenderbuffers(c, n, renderbuffers); });
}
GLINT_GL_API void GLAPIENTRY glBindRenderbuffer(GLenum target, GLuint renderbuffer) {
  immediate([&](GlContext& c) { bindRenderbuffer(c, target, renderbuffer, coreProfile(c)); });
}
GLINT_GL_API void GLAPIENTRY glDeleteRenderbuffers(GLsizei n, const GLuint* renderbuffers) {
  immediate([&](GlContext& c) { deleteRenderbuffers(c, n, renderbuffers); });
}
GLINT_GL_API GLboolean GLAPIENTRY glIsRenderbuffer(GLuint renderbuffer) {
  return immediateReturn<GLboolean>(GL_FALSE, [&](GlContext& c) { return isRenderbuffer(c, renderbuffer); });
}
GLINT_GL_API void GLAPIENTRY glRenderbufferStorage(GLenum target, GLenum internalFormat, GLsizei width, GLsizei height) {
  immediate([&](GlContext& c) { renderbufferStorage(c, target, 0, internalFormat, width, height, false); });
}
GLINT_GL_API void GLAPIENTRY glRenderbufferStorageMultisample(GLenum target, GLsizei samples, GLenum internalFormat,
                                                              GLsizei width, GLsizei height) {
  immediate([&](GlContext& c) { renderbufferStorage(c, target, samples, internalFormat, width, height, false); });
}
GLINT_GL_ALIAS(glRenderbufferStorageMultisampleEXT, glRenderbufferStorageMultisample);
GLINT_GL_API void GLAPIENTRY glGetRenderbufferParameteriv(GLenum target, GLenum pname, GLint* params) {
  immediate([&](GlContext& c) { getRenderbufferParameter(c, target, pname, params); });
}

