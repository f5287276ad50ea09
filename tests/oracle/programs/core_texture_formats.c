/* core_texture_formats.c - GL 3.x colour formats in a 3.3 core context: R8 and RG8 textures
 * shown through texture swizzles, an RGBA32F texture holding values above 1 and below 0 sampled
 * and scaled in the shader, an R16F texture uploaded as GL_HALF_FLOAT, an sRGB8_ALPHA8 gradient
 * (decoded to linear when sampled), an RGBA16 unorm texture, and R11F_G11F_B10F / RGB9_E5
 * textures. Prints what the spec pins: glGetTexImage read-backs (halves rounded to 16 bits,
 * sRGB bytes unchanged, 16-bit unorm exact, the packed floats' rounding) and
 * glGetTexLevelParameteriv's sizes and component types. */
#include "core_texture_oracle.h"

static const char *kFragment =
    "#version 330 core\n"
    "in vec2 uv;\n"
    "uniform sampler2D image;\n"
    "uniform vec4 scale;\n"
    "uniform vec4 bias;\n"
    "out vec4 colour;\n"
    "void main() { colour = texture(image, uv) * scale + bias; }\n";

static void params(const char *label)
{
    GLint v[11];
    const GLenum pnames[11] = {GL_TEXTURE_RED_SIZE, GL_TEXTURE_GREEN_SIZE, GL_TEXTURE_BLUE_SIZE, GL_TEXTURE_ALPHA_SIZE,
                               GL_TEXTURE_DEPTH_SIZE, GL_TEXTURE_STENCIL_SIZE, GL_TEXTURE_SHARED_SIZE, GL_TEXTURE_RED_TYPE,
                               GL_TEXTURE_GREEN_TYPE, GL_TEXTURE_ALPHA_TYPE, GL_TEXTURE_DEPTH_TYPE};
    for (int i = 0; i < 11; ++i) glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, pnames[i], &v[i]);
    printf("%s sizes %d %d %d %d d%d s%d e%d types 0x%04x 0x%04x 0x%04x 0x%04x\n", label, v[0], v[1], v[2], v[3], v[4], v[5],
           v[6], v[7], v[8], v[9], v[10]);
}

static GLuint texture2D(GLenum internalFormat, int w, int h, GLenum format, GLenum type, const void *pixels, GLenum filter)
{
    GLuint t;
    glGenTextures(1, &t);
    glBindTexture(GL_TEXTURE_2D, t);
    glTexImage2D(GL_TEXTURE_2D, 0, (GLint)internalFormat, w, h, 0, format, type, pixels);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, filter);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, filter);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    return t;
}

void draw(void)
{
    CoreOracle core;
    if (!coreOracleBegin(&core, 3, 3)) return;
    glClearColor(0.2f, 0.2f, 0.25f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    GLuint p = glslProgram("formats", kQuadVertex, kFragment, NULL);
    QuadMesh q = quadMesh();
    GLint scale = glGetUniformLocation(p, "scale"), bias = glGetUniformLocation(p, "bias");
    glUniform1i(glGetUniformLocation(p, "image"), 0);

    /* R8 with swizzle (R, R, R, 1): a grey ramp. */
    GLubyte r8[16];
    for (int i = 0; i < 16; ++i) r8[i] = (GLubyte)(i * 17);
    GLuint tR8 = texture2D(GL_R8, 4, 4, GL_RED, GL_UNSIGNED_BYTE, r8, GL_NEAREST);
    GLubyte r8back[16] = {0};
    glGetTexImage(GL_TEXTURE_2D, 0, GL_RED, GL_UNSIGNED_BYTE, r8back);
    GLubyte r8rgba[4] = {0};
    glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, r8back);  /* rows: 4 RGBA texels = 16 bytes, first row */
    memcpy(r8rgba, r8back + 4, 4);
    printf("r8 rgba-readback %d %d %d %d\n", r8rgba[0], r8rgba[1], r8rgba[2], r8rgba[3]);
    params("r8");
    const GLint greyR[4] = {GL_RED, GL_RED, GL_RED, GL_ONE};
    glTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_SWIZZLE_RGBA, greyR);
    glUniform4f(scale, 1, 1, 1, 1);
    glUniform4f(bias, 0, 0, 0, 0);
    drawQuad(p, -0.95f, 0.05f, -0.35f, 0.95f);

    /* RG8 with swizzle (G, R, 0, 1). */
    GLubyte rg8[32];
    for (int i = 0; i < 16; ++i) {
        rg8[2 * i] = (GLubyte)(255 - i * 16);
        rg8[2 * i + 1] = (GLubyte)(i * 16);
    }
    GLuint tRG8 = texture2D(GL_RG8, 4, 4, GL_RG, GL_UNSIGNED_BYTE, rg8, GL_NEAREST);
    GLubyte rgBack[32] = {0};
    glGetTexImage(GL_TEXTURE_2D, 0, GL_RG, GL_UNSIGNED_BYTE, rgBack);
    printf("rg8 readback %d %d %d %d same %d\n", rgBack[0], rgBack[1], rgBack[30], rgBack[31], memcmp(rg8, rgBack, 32) == 0);
    params("rg8");
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_SWIZZLE_R, GL_GREEN);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_SWIZZLE_G, GL_RED);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_SWIZZLE_B, GL_ZERO);
    drawQuad(p, -0.3f, 0.05f, 0.3f, 0.95f);

    /* RGBA32F with values outside [0, 1], LINEAR, mapped into view by the shader. */
    GLfloat f32[4][4] = {{-2.0f, 3.0f, 0.5f, 1.0f}, {3.0f, -2.0f, 0.5f, 1.0f}, {0.5f, 0.5f, -2.0f, 1.0f}, {2.5f, 2.5f, 3.0f, 1.0f}};
    GLuint tF32 = texture2D(GL_RGBA32F, 2, 2, GL_RGBA, GL_FLOAT, f32, GL_LINEAR);
    GLfloat f32back[16] = {0};
    glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_FLOAT, f32back);
    printf("rgba32f readback %g %g %g %g\n", f32back[0], f32back[1], f32back[4], f32back[10]);
    params("rgba32f");
    glUniform4f(scale, 0.2f, 0.2f, 0.2f, 1.0f);
    glUniform4f(bias, 0.4f, 0.4f, 0.4f, 0.0f);
    drawQuadUv(p, 0.35f, 0.05f, 0.95f, 0.95f, 1.0f, 1.0f, 0.0f, 0.0f);

    /* R16F from GL_HALF_FLOAT and from GL_FLOAT (rounded to 16 bits when stored). */
    uint16_t halves[4] = {halfOf(4.0f), halfOf(-3.0f), halfOf(0.5f), halfOf(65504.0f)};
    GLuint tR16F = texture2D(GL_R16F, 2, 2, GL_RED, GL_HALF_FLOAT, halves, GL_NEAREST);
    GLfloat hBack[4] = {0};
    glGetTexImage(GL_TEXTURE_2D, 0, GL_RED, GL_FLOAT, hBack);
    printf("r16f half-upload %g %g %g %g\n", hBack[0], hBack[1], hBack[2], hBack[3]);
    const GLfloat rounding[4] = {0.1f, 1.0f / 3.0f, 1000.3f, -7e-6f};
    glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, 2, 2, GL_RED, GL_FLOAT, rounding);
    glGetTexImage(GL_TEXTURE_2D, 0, GL_RED, GL_FLOAT, hBack);
    printf("r16f float-upload %.9g %.9g %.9g %.9g\n", hBack[0], hBack[1], hBack[2], hBack[3]);
    uint16_t hRaw[4] = {0};
    glGetTexImage(GL_TEXTURE_2D, 0, GL_RED, GL_HALF_FLOAT, hRaw);
    printf("r16f half-readback 0x%04x 0x%04x 0x%04x 0x%04x\n", hRaw[0], hRaw[1], hRaw[2], hRaw[3]);
    params("r16f");
    glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, 2, 2, GL_RED, GL_HALF_FLOAT, halves);
    glUniform4f(scale, 0.1f, 0.0f, 0.0f, 0.0f);
    glUniform4f(bias, 0.4f, 0.3f, 0.6f, 1.0f);
    drawQuad(p, -0.95f, -0.95f, -0.55f, -0.05f);

    /* sRGB8_ALPHA8: stored as given, decoded to linear when sampled. */
    GLubyte srgb[8 * 4];
    for (int i = 0; i < 8; ++i) {
        srgb[4 * i] = (GLubyte)(i * 36);
        srgb[4 * i + 1] = (GLubyte)(255 - i * 36);
        srgb[4 * i + 2] = 128;
        srgb[4 * i + 3] = (GLubyte)(100 + i * 20);
    }
    GLuint tSrgb = texture2D(GL_SRGB8_ALPHA8, 8, 1, GL_RGBA, GL_UNSIGNED_BYTE, srgb, GL_NEAREST);
    GLubyte srgbBack[32] = {0};
    glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, srgbBack);
    printf("srgb8a8 readback-same %d\n", memcmp(srgb, srgbBack, 32) == 0);
    params("srgb8a8");
    glUniform4f(scale, 1, 1, 1, 0);
    glUniform4f(bias, 0, 0, 0, 1);
    drawQuad(p, -0.5f, -0.95f, -0.05f, -0.05f);

    /* RGBA16 unorm: 16-bit values read back exactly. */
    const GLushort u16[4 * 4] = {0, 65535, 1, 32768, 65534, 12345, 40000, 65535, 256, 257, 30000, 65535, 7, 60000, 500, 65535};
    GLuint tU16 = texture2D(GL_RGBA16, 2, 2, GL_RGBA, GL_UNSIGNED_SHORT, u16, GL_NEAREST);
    GLushort u16back[16] = {0};
    glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_SHORT, u16back);
    printf("rgba16 readback-same %d first %u %u %u %u\n", memcmp(u16, u16back, sizeof u16) == 0, u16back[0], u16back[1],
           u16back[2], u16back[3]);
    params("rgba16");
    glUniform4f(scale, 1, 1, 1, 0);
    glUniform4f(bias, 0, 0, 0, 1);
    drawQuad(p, 0.0f, -0.95f, 0.45f, -0.05f);

    /* Packed floats: stored at 11/11/10 bits and with a shared exponent. */
    const GLfloat packedIn[4 * 3] = {1.0f, 2.5f, 0.125f, 100.0f, 0.3f, -1.0f, 3.0f, 65000.0f, 0.001f, 0.75f, 0.5f, 0.25f};
    GLuint tR11 = texture2D(GL_R11F_G11F_B10F, 2, 2, GL_RGB, GL_FLOAT, packedIn, GL_NEAREST);
    GLfloat packedBack[12] = {0};
    glGetTexImage(GL_TEXTURE_2D, 0, GL_RGB, GL_FLOAT, packedBack);
    printf("r11g11b10f");
    for (int i = 0; i < 12; ++i) printf(" %.9g", packedBack[i]);
    printf("\n");
    params("r11g11b10f");
    glUniform4f(scale, 0.5f, 0.5f, 0.5f, 0);
    glUniform4f(bias, 0, 0, 0, 1);
    drawQuad(p, 0.5f, -0.95f, 0.7f, -0.05f);
    GLuint tE5 = texture2D(GL_RGB9_E5, 2, 2, GL_RGB, GL_FLOAT, packedIn, GL_NEAREST);
    glGetTexImage(GL_TEXTURE_2D, 0, GL_RGB, GL_FLOAT, packedBack);
    printf("rgb9e5");
    for (int i = 0; i < 12; ++i) printf(" %.9g", packedBack[i]);
    printf("\n");
    params("rgb9e5");
    drawQuad(p, 0.75f, -0.95f, 0.95f, -0.05f);

    /* Signed normalized: -1 is -128 and -127 alike. */
    const GLbyte snorm[4] = {-128, -127, 0, 127};
    GLuint tSnorm = texture2D(GL_R8_SNORM, 2, 2, GL_RED, GL_BYTE, snorm, GL_NEAREST);
    GLfloat snormBack[4] = {0};
    glGetTexImage(GL_TEXTURE_2D, 0, GL_RED, GL_FLOAT, snormBack);
    printf("r8snorm %g %g %g %g\n", snormBack[0], snormBack[1], snormBack[2], snormBack[3]);
    params("r8snorm");
    oracleReportError("formats");

    GLuint all[] = {tR8, tRG8, tF32, tR16F, tSrgb, tU16, tR11, tE5, tSnorm};
    glDeleteTextures(9, all);
    glDeleteVertexArrays(1, &q.vao);
    glDeleteBuffers(1, &q.vbo);
    glDeleteProgram(p);
    coreOracleEnd(&core);
}
