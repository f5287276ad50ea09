/* core_texture_oracle.h - helpers for the GL 3.x texture programs (core_texture_*.c): one
 * vertex array holding a unit quad (position and texture coordinate) and a call that draws it
 * over a window-space rectangle through a program whose vertex shader takes `rect` (x0, y0, x1,
 * y1 in normalized device coordinates) and `uvScale` / `uvOffset`. Also a 16-bit float encoder
 * for GL_HALF_FLOAT uploads. */
#ifndef CORE_TEXTURE_ORACLE_H
#define CORE_TEXTURE_ORACLE_H

#include "core_oracle.h"

#include <stdint.h>

static const char *kQuadVertex =
    "#version 330 core\n"
    "layout(location = 0) in vec2 corner;\n"
    "uniform vec4 rect;\n"
    "uniform vec4 uvTransform;\n"
    "out vec2 uv;\n"
    "void main() {\n"
    "  uv = corner * uvTransform.xy + uvTransform.zw;\n"
    "  gl_Position = vec4(mix(rect.xy, rect.zw, corner), 0.0, 1.0);\n"
    "}\n";

typedef struct QuadMesh {
    GLuint vao, vbo;
} QuadMesh;

static inline QuadMesh quadMesh(void)
{
    static const GLfloat corners[8] = {0, 0, 1, 0, 0, 1, 1, 1};
    QuadMesh q;
    glGenVertexArrays(1, &q.vao);
    glBindVertexArray(q.vao);
    glGenBuffers(1, &q.vbo);
    glBindBuffer(GL_ARRAY_BUFFER, q.vbo);
    glBufferData(GL_ARRAY_BUFFER, sizeof corners, corners, GL_STATIC_DRAW);
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, 0, (const void *)0);
    return q;
}

/* Draws the quad over [x0, x1] x [y0, y1] (NDC) with texture coordinates corner * (su, sv) + (ou, ov). */
static inline void drawQuadUv(GLuint program, float x0, float y0, float x1, float y1, float su, float sv, float ou, float ov)
{
    glUniform4f(glGetUniformLocation(program, "rect"), x0, y0, x1, y1);
    glUniform4f(glGetUniformLocation(program, "uvTransform"), su, sv, ou, ov);
    glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
}

static inline void drawQuad(GLuint program, float x0, float y0, float x1, float y1)
{
    drawQuadUv(program, x0, y0, x1, y1, 1.0f, 1.0f, 0.0f, 0.0f);
}

/* IEEE half from float for values exactly representable as halves (what these programs upload). */
static inline uint16_t halfOf(float f)
{
    union { float f; uint32_t u; } v = {f};
    const uint32_t sign = (v.u >> 16) & 0x8000u;
    const int exponent = (int)((v.u >> 23) & 0xff) - 127 + 15;
    if ((v.u & 0x7fffffffu) == 0) return (uint16_t)sign;
    if (exponent <= 0) return (uint16_t)(sign | ((v.u & 0x7fffffu) | 0x800000u) >> (14 - exponent));
    return (uint16_t)(sign | (uint32_t)exponent << 10 | (v.u & 0x7fffffu) >> 13);
}

#endif
