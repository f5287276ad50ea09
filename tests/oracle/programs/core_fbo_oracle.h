/* core_fbo_oracle.h - helpers for the core-profile framebuffer programs (core_fbo_*.c,
 * core_conditional_render.c): a colour program with two fragment outputs (location 0: the
 * vertex colour, location 1: its complement), a textured-quad program, and a draw of coloured
 * triangles from a client array copied into one VAO + VBO. Shader status lines go to stdout
 * through glslProgram (glsl_oracle.h). */
#ifndef CORE_FBO_ORACLE_H
#define CORE_FBO_ORACLE_H

#include "core_oracle.h"

static const char *kCoreColorVertex =
    "#version 330 core\n"
    "layout(location = 0) in vec3 position;\n"
    "layout(location = 1) in vec4 colour;\n"
    "out vec4 vColour;\n"
    "void main() { vColour = colour; gl_Position = vec4(position, 1.0); }\n";
static const char *kCoreColorFragment =
    "#version 330 core\n"
    "in vec4 vColour;\n"
    "layout(location = 0) out vec4 first;\n"
    "layout(location = 1) out vec4 second;\n"
    "void main() { first = vColour; second = vec4(1.0 - vColour.rgb, vColour.a); }\n";

/* Macros, not variables: not every program that includes this header uses them. */
#define kCoreTextureVertex \
    "#version 330 core\n" \
    "layout(location = 0) in vec2 position;\n" \
    "uniform vec4 placement;\n" /* xy: offset, zw: scale */ \
    "out vec2 uv;\n" \
    "void main() { uv = position * 0.5 + 0.5; gl_Position = vec4(position * placement.zw + placement.xy, 0.0, 1.0); }\n"
#define kCoreTextureFragment \
    "#version 330 core\n" \
    "in vec2 uv;\n" \
    "uniform sampler2D image;\n" \
    "out vec4 result;\n" \
    "void main() { result = texture(image, uv); }\n"

typedef struct CoreDraw {
    GLuint vao, vbo;
} CoreDraw;

static inline void coreDrawInit(CoreDraw *d)
{
    glGenVertexArrays(1, &d->vao);
    glGenBuffers(1, &d->vbo);
}

/* Triangles of `count` vertices, 7 floats each: x y z r g b a. */
static inline void coreDrawColored(CoreDraw *d, const GLfloat *vertices, int count)
{
    glBindVertexArray(d->vao);
    glBindBuffer(GL_ARRAY_BUFFER, d->vbo);
    glBufferData(GL_ARRAY_BUFFER, (GLsizeiptr)count * 7 * sizeof(GLfloat), vertices, GL_STREAM_DRAW);
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 7 * sizeof(GLfloat), (const void *)0);
    glEnableVertexAttribArray(1);
    glVertexAttribPointer(1, 4, GL_FLOAT, GL_FALSE, 7 * sizeof(GLfloat), (const void *)(3 * sizeof(GLfloat)));
    glDrawArrays(GL_TRIANGLES, 0, count);
}

/* An axis-aligned rectangle [x0, x1] x [y0, y1] at depth z in one colour. */
static inline void coreDrawRect(CoreDraw *d, float x0, float y0, float x1, float y1, float z, float r, float g, float b, float a)
{
    const GLfloat v[6][7] = {{x0, y0, z, r, g, b, a}, {x1, y0, z, r, g, b, a}, {x1, y1, z, r, g, b, a},
                             {x0, y0, z, r, g, b, a}, {x1, y1, z, r, g, b, a}, {x0, y1, z, r, g, b, a}};
    coreDrawColored(d, &v[0][0], 6);
}

/* The textured unit quad [-1, 1]^2 placed at `offset` with `scale` (texture program in use). */
static inline void coreDrawTextured(CoreDraw *d, GLuint program, GLuint texture, float ox, float oy, float sx, float sy)
{
    static const GLfloat quad[6][2] = {{-1, -1}, {1, -1}, {1, 1}, {-1, -1}, {1, 1}, {-1, 1}};
    glUseProgram(program);
    glUniform4f(glGetUniformLocation(program, "placement"), ox, oy, sx, sy);
    glUniform1i(glGetUniformLocation(program, "image"), 0);
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D, texture);
    glBindVertexArray(d->vao);
    glBindBuffer(GL_ARRAY_BUFFER, d->vbo);
    glBufferData(GL_ARRAY_BUFFER, sizeof quad, quad, GL_STREAM_DRAW);
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, 0, (const void *)0);
    glDisableVertexAttribArray(1);
    glDrawArrays(GL_TRIANGLES, 0, 6);
}

/* A 2D RGBA8 texture of w x h, nearest filtering, no mipmaps. */
static inline GLuint coreColorTexture(int w, int h)
{
    GLuint t;
    glGenTextures(1, &t);
    glBindTexture(GL_TEXTURE_2D, t);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, w, h, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    return t;
}

/* Prints the RGBA8 pixel at (x, y) of the read framebuffer. */
static inline void corePrintPixel(const char *label, int x, int y)
{
    GLubyte p[4] = {0, 0, 0, 0};
    glReadPixels(x, y, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, p);
    printf("%s (%d,%d) = %d %d %d %d\n", label, x, y, p[0], p[1], p[2], p[3]);
}

#endif
