/* core_texture_mipmaps.c - glGenerateMipmap (GL 3.0) in a 3.3 core context on an R8 texture and
 * an RGBA16F texture holding values outside [0, 1]; the generated levels are read back with
 * glGetTexImage (values chosen so that every 2x2 average is exact) and drawn with textureLod,
 * one quad per level. */
#include "core_texture_oracle.h"

static const char *kFragment =
    "#version 330 core\n"
    "in vec2 uv;\n"
    "uniform sampler2D image;\n"
    "uniform float lod;\n"
    "uniform vec4 scale;\n"
    "uniform vec4 bias;\n"
    "out vec4 colour;\n"
    "void main() { colour = textureLod(image, uv, lod) * scale + bias; }\n";

void draw(void)
{
    CoreOracle core;
    if (!coreOracleBegin(&core, 3, 3)) return;
    glClearColor(0.15f, 0.15f, 0.2f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    QuadMesh q = quadMesh();
    GLuint p = glslProgram("mipmaps", kQuadVertex, kFragment, NULL);
    glUniform1i(glGetUniformLocation(p, "image"), 0);
    GLint lod = glGetUniformLocation(p, "lod"), scale = glGetUniformLocation(p, "scale"), bias = glGetUniformLocation(p, "bias");
    GLuint tex[2];
    glGenTextures(2, tex);

    /* R8, 8x8: each 2x2 block sums to a multiple of 4, and so do the blocks of the next level. */
    GLubyte r8[64];
    for (int y = 0; y < 8; ++y)
        for (int x = 0; x < 8; ++x) r8[y * 8 + x] = (GLubyte)(((x / 2 + y / 2 * 4) * 16) + ((x & 1) + (y & 1) * 2) * 4);
    glBindTexture(GL_TEXTURE_2D, tex[0]);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_R8, 8, 8, 0, GL_RED, GL_UNSIGNED_BYTE, r8);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST_MIPMAP_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glGenerateMipmap(GL_TEXTURE_2D);
    GLubyte l1[16] = {0}, l3[1] = {0};
    glGetTexImage(GL_TEXTURE_2D, 1, GL_RED, GL_UNSIGNED_BYTE, l1);
    glGetTexImage(GL_TEXTURE_2D, 3, GL_RED, GL_UNSIGNED_BYTE, l3);
    printf("r8 level1 %d %d %d %d ... %d level3 %d\n", l1[0], l1[1], l1[2], l1[3], l1[15], l3[0]);
    GLint w = 0, f = 0;
    glGetTexLevelParameteriv(GL_TEXTURE_2D, 3, GL_TEXTURE_WIDTH, &w);
    glGetTexLevelParameteriv(GL_TEXTURE_2D, 3, GL_TEXTURE_INTERNAL_FORMAT, &f);
    printf("r8 level3 width %d format 0x%04x\n", w, f);
    const GLint grey[4] = {GL_RED, GL_RED, GL_RED, GL_ONE};
    glTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_SWIZZLE_RGBA, grey);
    glUniform4f(scale, 1, 1, 1, 1);
    glUniform4f(bias, 0, 0, 0, 0);
    for (int l = 0; l < 4; ++l) {
        glUniform1f(lod, (float)l);
        drawQuad(p, -0.95f + 0.48f * l, 0.1f, -0.55f + 0.48f * l, 0.9f);
    }

    /* RGBA16F, 4x4, values in [-8, 8] that average exactly. */
    GLfloat f16[16 * 4];
    for (int i = 0; i < 16; ++i) {
        f16[4 * i] = (float)(i % 4) * 2.0f - 3.0f;
        f16[4 * i + 1] = (float)(i / 4) * 4.0f;
        f16[4 * i + 2] = -8.0f + (float)i;
        f16[4 * i + 3] = 1.0f;
    }
    glBindTexture(GL_TEXTURE_2D, tex[1]);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA16F, 4, 4, 0, GL_RGBA, GL_FLOAT, f16);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glGenerateMipmap(GL_TEXTURE_2D);
    GLfloat m1[16] = {0}, m2[4] = {0};
    glGetTexImage(GL_TEXTURE_2D, 1, GL_RGBA, GL_FLOAT, m1);
    glGetTexImage(GL_TEXTURE_2D, 2, GL_RGBA, GL_FLOAT, m2);
    printf("rgba16f level1 %g %g %g %g | %g %g %g %g\n", m1[0], m1[1], m1[2], m1[3], m1[12], m1[13], m1[14], m1[15]);
    printf("rgba16f level2 %g %g %g %g\n", m2[0], m2[1], m2[2], m2[3]);
    glUniform4f(scale, 0.06f, 0.06f, 0.06f, 1);
    glUniform4f(bias, 0.5f, 0.5f, 0.5f, 0);
    for (int l = 0; l < 3; ++l) {
        glUniform1f(lod, (float)l);
        drawQuad(p, -0.95f + 0.64f * l, -0.9f, -0.4f + 0.64f * l, -0.1f);
    }
    oracleReportError("mipmaps");
    glDeleteTextures(2, tex);
    glDeleteProgram(p);
    glDeleteVertexArrays(1, &q.vao);
    glDeleteBuffers(1, &q.vbo);
    coreOracleEnd(&core);
}
