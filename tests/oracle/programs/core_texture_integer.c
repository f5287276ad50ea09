/* core_texture_integer.c - integer textures in a 3.3 core context: an RGBA8UI texture read with
 * usampler2D and texelFetch, an R32I texture with negative values through isampler2D, an R32UI
 * texture holding values above 2^31 compared exactly in the shader, an integer texture whose
 * LINEAR filter makes it incomplete (section 3.8.14: it then reads (0, 0, 0, 1); as in Mesa, the
 * 1 is a float's bits), and
 * swizzles on an integer texture (GL_ONE is the integer 1). Prints the integer read-backs of
 * glGetTexImage (including clamping to narrower types) and the level parameters. */
#include "core_texture_oracle.h"

static const char *kUnsigned =
    "#version 330 core\n"
    "in vec2 uv;\n"
    "uniform usampler2D image;\n"
    "out vec4 colour;\n"
    "void main() {\n"
    "  uvec4 v = texelFetch(image, ivec2(uv * vec2(textureSize(image, 0))), 0);\n"
    "  colour = vec4(v) / 255.0;\n"
    "}\n";

static const char *kSigned =
    "#version 330 core\n"
    "in vec2 uv;\n"
    "uniform isampler2D image;\n"
    "out vec4 colour;\n"
    "void main() {\n"
    "  ivec4 v = texelFetch(image, ivec2(uv * vec2(textureSize(image, 0))), 0);\n"
    "  colour = vec4(float(-v.r) / 1000.0, float(v.r) / 1000.0, float(v.a), 1.0);\n"
    "}\n";

static const char *kExact =
    "#version 330 core\n"
    "in vec2 uv;\n"
    "uniform usampler2D image;\n"
    "out vec4 colour;\n"
    "void main() {\n"
    "  uint v = texture(image, uv).r;\n"
    "  colour = v == 4000000000u ? vec4(0.1, 0.9, 0.2, 1.0) : v == 3u ? vec4(0.2, 0.3, 0.9, 1.0) : vec4(0.9, 0.1, 0.1, 1.0);\n"
    "}\n";

void draw(void)
{
    CoreOracle core;
    if (!coreOracleBegin(&core, 3, 3)) return;
    glClearColor(0.3f, 0.3f, 0.3f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    QuadMesh q = quadMesh();
    GLuint tex[4];
    glGenTextures(4, tex);

    /* RGBA8UI through usampler2D / texelFetch. */
    GLubyte rgba[4 * 4 * 4];
    for (int i = 0; i < 16; ++i) {
        rgba[4 * i] = (GLubyte)(i * 16);
        rgba[4 * i + 1] = (GLubyte)(255 - i * 16);
        rgba[4 * i + 2] = (GLubyte)((i % 3) * 100);
        rgba[4 * i + 3] = 255;
    }
    glBindTexture(GL_TEXTURE_2D, tex[0]);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8UI, 4, 4, 0, GL_RGBA_INTEGER, GL_UNSIGNED_BYTE, rgba);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    GLuint pu = glslProgram("usampler", kQuadVertex, kUnsigned, NULL);
    glUniform1i(glGetUniformLocation(pu, "image"), 0);
    drawQuad(pu, -0.95f, 0.05f, -0.35f, 0.95f);
    /* The same texture with a LINEAR magnification filter: incomplete, reads (0, 0, 0, 1). */
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    drawQuad(pu, -0.3f, 0.05f, 0.3f, 0.95f);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    GLuint back[64] = {0};
    glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA_INTEGER, GL_UNSIGNED_INT, back);
    printf("rgba8ui as uint %u %u %u %u | %u %u %u %u\n", back[4], back[5], back[6], back[7], back[60], back[61], back[62], back[63]);
    GLint ivals[4] = {0};
    glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_RED_SIZE, &ivals[0]);
    glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_ALPHA_SIZE, &ivals[1]);
    glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_RED_TYPE, &ivals[2]);
    glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_INTERNAL_FORMAT, &ivals[3]);
    printf("rgba8ui params %d %d 0x%04x 0x%04x\n", ivals[0], ivals[1], ivals[2], ivals[3]);
    /* Swizzle (A, B, G, ONE) on an integer texture. */
    const GLint swizzle[4] = {GL_ALPHA, GL_BLUE, GL_GREEN, GL_ONE};
    glTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_SWIZZLE_RGBA, swizzle);
    drawQuad(pu, 0.35f, 0.05f, 0.95f, 0.95f);

    /* R32I with negative values through isampler2D; alpha is the integer 1. */
    GLint r32i[16];
    for (int i = 0; i < 16; ++i) r32i[i] = (i - 8) * 120;
    glBindTexture(GL_TEXTURE_2D, tex[1]);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_R32I, 4, 4, 0, GL_RED_INTEGER, GL_INT, r32i);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    GLuint ps = glslProgram("isampler", kQuadVertex, kSigned, NULL);
    glUniform1i(glGetUniformLocation(ps, "image"), 0);
    drawQuad(ps, -0.95f, -0.95f, -0.35f, -0.05f);
    GLint iback[16] = {0};
    glGetTexImage(GL_TEXTURE_2D, 0, GL_RED_INTEGER, GL_INT, iback);
    printf("r32i %d %d %d %d\n", iback[0], iback[1], iback[8], iback[15]);
    GLbyte bback[16] = {0};
    glGetTexImage(GL_TEXTURE_2D, 0, GL_RED_INTEGER, GL_BYTE, bback);
    printf("r32i as byte %d %d %d %d\n", bback[0], bback[1], bback[8], bback[15]);
    GLushort usback[16] = {0};
    glGetTexImage(GL_TEXTURE_2D, 0, GL_RED_INTEGER, GL_UNSIGNED_SHORT, usback);
    printf("r32i as ushort %u %u %u %u\n", usback[0], usback[1], usback[8], usback[15]);

    /* R32UI above 2^31, read exactly. */
    const GLuint big[4] = {4000000000u, 3u, 4000000000u, 7u};
    glBindTexture(GL_TEXTURE_2D, tex[2]);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_R32UI, 2, 2, 0, GL_RED_INTEGER, GL_UNSIGNED_INT, big);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    GLuint pe = glslProgram("exact", kQuadVertex, kExact, NULL);
    glUniform1i(glGetUniformLocation(pe, "image"), 0);
    drawQuad(pe, -0.3f, -0.95f, 0.3f, -0.05f);
    GLuint uback[4] = {0};
    glGetTexImage(GL_TEXTURE_2D, 0, GL_RED_INTEGER, GL_UNSIGNED_INT, uback);
    printf("r32ui %u %u %u %u\n", uback[0], uback[1], uback[2], uback[3]);

    /* RG16I from signed shorts, sub-image update, read back as RGBA_INTEGER (B = 0, A = 1). */
    const GLshort rg16[8] = {-32768, 32767, -1, 1, 100, -100, 0, 5};
    glBindTexture(GL_TEXTURE_2D, tex[3]);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RG16I, 2, 2, 0, GL_RG_INTEGER, GL_SHORT, rg16);
    const GLshort patch[2] = {1234, -4321};
    glTexSubImage2D(GL_TEXTURE_2D, 0, 1, 1, 1, 1, GL_RG_INTEGER, GL_SHORT, patch);
    GLint rgback[16] = {0};
    glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA_INTEGER, GL_INT, rgback);
    printf("rg16i");
    for (int i = 0; i < 16; ++i) printf(" %d", rgback[i]);
    printf("\n");
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glUseProgram(ps);
    drawQuad(ps, 0.35f, -0.95f, 0.95f, -0.05f);
    oracleReportError("integer");

    glDeleteTextures(4, tex);
    glDeleteProgram(pu);
    glDeleteProgram(ps);
    glDeleteProgram(pe);
    glDeleteVertexArrays(1, &q.vao);
    glDeleteBuffers(1, &q.vbo);
    coreOracleEnd(&core);
}
