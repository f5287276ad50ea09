/* glsl_core_packed.c - GL 3.3 packed vertex formats in a 3.3 core context: positions as
 * GL_INT_2_10_10_10_REV (unnormalized, signed), colours as GL_UNSIGNED_INT_2_10_10_10_REV
 * (normalized) and a signed normalized GL_INT_2_10_10_10_REV tint, per vertex from one buffer;
 * a second draw takes its colour from glVertexAttribP4ui. Prints the errors of packed types with
 * a size other than 4, in glVertexAttribIPointer, and a bad type in glVertexAttribP*. */
#include "core_oracle.h"

static const char *kVertex =
    "#version 330 core\n"
    "layout(location = 0) in vec4 position;\n"
    "layout(location = 1) in vec4 colour;\n"
    "layout(location = 2) in vec4 tint;\n"
    "out vec4 vColour;\n"
    "void main() {\n"
    "  vColour = vec4(colour.rgb * (0.75 + 0.25 * tint.xyz), colour.a);\n"
    "  gl_Position = vec4(position.xy / 512.0, 0.0, 1.0);\n"
    "}\n";

static const char *kFragment =
    "#version 330 core\n"
    "in vec4 vColour;\n"
    "out vec4 result;\n"
    "void main() { result = vec4(vColour.rgb, 1.0) * (0.5 + 0.5 * vColour.a); }\n";

static GLuint packSigned(int x, int y, int z, int w)
{
    return ((GLuint)x & 0x3ffu) | (((GLuint)y & 0x3ffu) << 10) | (((GLuint)z & 0x3ffu) << 20) | (((GLuint)w & 0x3u) << 30);
}

static GLuint packUnsigned(unsigned x, unsigned y, unsigned z, unsigned w)
{
    return (x & 0x3ffu) | ((y & 0x3ffu) << 10) | ((z & 0x3ffu) << 20) | ((w & 0x3u) << 30);
}

#define CHECK(label, call)                                   \
    do {                                                     \
        while (glGetError() != GL_NO_ERROR) {                \
        }                                                    \
        call;                                                \
        printf("%-28s 0x%04x\n", label, glGetError());       \
    } while (0)

void draw(void)
{
    CoreOracle core;
    if (!coreOracleBegin(&core, 3, 3)) return;
    glClearColor(0.1f, 0.1f, 0.1f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    GLuint p = glslProgram("packed", kVertex, kFragment, NULL);
    GLuint vao, vbo;
    glGenVertexArrays(1, &vao);
    glBindVertexArray(vao);
    glGenBuffers(1, &vbo);
    /* Two triangle fans of 4 vertices: x, y in [-511, 511]; per vertex 3 words. */
    GLuint data[8][3];
    const int corners[4][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
    for (int q = 0; q < 2; ++q)
        for (int k = 0; k < 4; ++k) {
            const int x = -450 + q * 480 + corners[k][0] * 380;
            const int y = -400 + corners[k][1] * 700;
            GLuint *v = data[q * 4 + k];
            v[0] = packSigned(x, y, 0, 1);
            v[1] = packUnsigned((unsigned)(1023 * corners[k][0]), 700u, (unsigned)(1023 * corners[k][1]), (unsigned)(k));
            v[2] = packSigned(-511 + 340 * k, 511 - 300 * k, k == 2 ? -512 : 200, -2 + k);
        }
    glBindBuffer(GL_ARRAY_BUFFER, vbo);
    glBufferData(GL_ARRAY_BUFFER, sizeof data, data, GL_STATIC_DRAW);
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 4, GL_INT_2_10_10_10_REV, GL_FALSE, 12, (const void *)0);
    glEnableVertexAttribArray(1);
    glVertexAttribPointer(1, 4, GL_UNSIGNED_INT_2_10_10_10_REV, GL_TRUE, 12, (const void *)4);
    glEnableVertexAttribArray(2);
    glVertexAttribPointer(2, 4, GL_INT_2_10_10_10_REV, GL_TRUE, 12, (const void *)8);
    GLint type = 0;
    glGetVertexAttribiv(1, GL_VERTEX_ATTRIB_ARRAY_TYPE, &type);
    printf("array1 type 0x%x\n", type);
    glDrawArrays(GL_TRIANGLE_FAN, 0, 4);
    /* The second fan: colour from glVertexAttribP4ui (unsigned normalized). */
    glDisableVertexAttribArray(1);
    glVertexAttribP4ui(1, GL_UNSIGNED_INT_2_10_10_10_REV, GL_TRUE, packUnsigned(1023u, 300u, 100u, 3u));
    GLfloat current[4] = {0};
    glGetVertexAttribfv(1, GL_CURRENT_VERTEX_ATTRIB, current);
    printf("current1 %.3f %.3f %.3f %.3f\n", current[0], current[1], current[2], current[3]);
    glVertexAttribP3ui(3, GL_UNSIGNED_INT_2_10_10_10_REV, GL_FALSE, packUnsigned(5u, 6u, 7u, 3u));
    glGetVertexAttribfv(3, GL_CURRENT_VERTEX_ATTRIB, current);
    printf("current3 %.3f %.3f %.3f %.3f\n", current[0], current[1], current[2], current[3]);
    glDrawArrays(GL_TRIANGLE_FAN, 4, 4);
    oracleReportError("draws");

    CHECK("packed size 3", glVertexAttribPointer(0, 3, GL_INT_2_10_10_10_REV, GL_FALSE, 0, (const void *)0));
    CHECK("packed ipointer", glVertexAttribIPointer(0, 4, GL_UNSIGNED_INT_2_10_10_10_REV, 0, (const void *)0));
    CHECK("attribP bad type", glVertexAttribP4ui(1, GL_FLOAT, GL_FALSE, 0u));
    glGetVertexAttribiv(0, GL_VERTEX_ATTRIB_ARRAY_SIZE, &type);
    printf("array0 size still %d\n", type);
    glFinish();
    glDeleteBuffers(1, &vbo);
    glDeleteVertexArrays(1, &vao);
    glDeleteProgram(p);
    coreOracleEnd(&core);
}
