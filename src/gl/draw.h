// Internal interface between the drawing code (draw.cpp), the vertex-array draws (arrays.cpp),
// textures (texture.cpp) and framebuffer objects (fbo.cpp). Not for the other engineers' files:
// those use context.h.
#pragma once

#include <span>

#include "gl/context.h"

// Exports `alias` as another name of the already defined GL function `target` (ARB / EXT names).
#define GLINT_GL_ALIAS(aliasName, target) \
  extern "C" __attribute__((visibility("default"), alias(#target))) decltype(target) aliasName

namespace glint::gl {

// Table 3.15: the base internal format of an internal format (GL_RGBA, GL_RGB, GL_ALPHA,
// GL_LUMINANCE, GL_LUMINANCE_ALPHA, GL_INTENSITY, GL_DEPTH_COMPONENT), 0 if not one.
GLenum baseInternalFormat(GLenum internalFormat);

FixedFunctionState buildFixedFunctionState(const GlContext& c);

// Draws `count` vertices (or indices) of GL primitive `mode` from attribute streams laid out in
// AttribSlot order, with the current state. Nothing happens when the framebuffer is incomplete.
void drawAttributes(GlContext& c, GLenum mode, std::span<const glint::VertexAttribute> attributes, uint32_t first,
                    uint32_t count, const glint::IndexInput* indices);
// Draws expanded vertices (a VertexBatch) as one primitive run of `mode`; in feedback or selection
// mode they go to feedback.h instead.
void drawBatch(GlContext& c, GLenum mode, const VertexBatch& batch);

// The glint framebuffer of framebuffer object `name`, rebuilt from its attachments (null when it
// has no attachments or is incomplete). fbo.cpp.
glint::Framebuffer* framebufferObjectTarget(GlContext& c, GLuint name);
// The image of the framebuffer object's read buffer (null if GL_NONE or incomplete).
glint::Image* framebufferObjectReadImage(GlContext& c, GLuint name);
GLenum framebufferStatus(GlContext& c, GLuint name);

// glClear's GL_ACCUM_BUFFER_BIT: the accumulation buffer (sized to `fb`) within the scissor box
// set to the clear value. accum.cpp.
void clearAccumBuffer(GlContext& c, const glint::Framebuffer& fb);

// Finishes queued rendering and copies the window framebuffer to the OSMesa buffer. osmesa.cpp.
void syncUserBuffer(GlContext& c);

// Integer-to-float conversions of Table 2.9 (colours and normals).
inline float normalizedFrom(GLbyte v) { return (2.0f * v + 1.0f) / 255.0f; }
inline float normalizedFrom(GLubyte v) { return v / 255.0f; }
inline float normalizedFrom(GLshort v) { return (2.0f * v + 1.0f) / 65535.0f; }
inline float normalizedFrom(GLushort v) { return v / 65535.0f; }
inline float normalizedFrom(GLint v) { return float((2.0 * v + 1.0) / 4294967295.0); }
inline float normalizedFrom(GLuint v) { return float(v / 4294967295.0); }
inline float normalizedFrom(GLfloat v) { return v; }
inline float normalizedFrom(GLdouble v) { return float(v); }

}  // namespace glint::gl
