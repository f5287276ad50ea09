/* core_texture_errors.c - the errors of the GL 3.x texture API in a 3.3 core context: format /
 * type / internal format combinations of glTexImage2D, glTexSubImage2D and glGetTexImage (red,
 * red-green, integer, float, packed float, depth-stencil), texture swizzle values, sampler
 * objects (names, units, pnames, values), glGenerateMipmap, glTexParameterIiv and immutable
 * storage (glTexStorage2D). Each line prints the call's glGetError; parameters read back after a
 * failing call show that it changed nothing. Draws only two cleared rectangles. */
#include "core_oracle.h"

#define ERR(label, call) \
    do {                 \
        call;            \
        printf("%-28s 0x%04x\n", label, glGetError()); \
    } while (0)

void draw(void)
{
    CoreOracle core;
    if (!coreOracleBegin(&core, 3, 3)) return;
    GLuint tex[4];
    glGenTextures(4, tex);
    glBindTexture(GL_TEXTURE_2D, tex[0]);
    GLubyte zeros[256] = {0};

    /* glTexImage2D: format/type pairs, then internal format against format. */
    ERR("r8-red-565", glTexImage2D(GL_TEXTURE_2D, 0, GL_R8, 2, 2, 0, GL_RED, GL_UNSIGNED_SHORT_5_6_5, zeros));
    ERR("rg8-rg-8888", glTexImage2D(GL_TEXTURE_2D, 0, GL_RG8, 2, 2, 0, GL_RG, GL_UNSIGNED_INT_8_8_8_8, zeros));
    ERR("rg8-rg-ubyte", glTexImage2D(GL_TEXTURE_2D, 0, GL_RG8, 2, 2, 0, GL_RG, GL_UNSIGNED_BYTE, zeros));
    ERR("r8ui-red", glTexImage2D(GL_TEXTURE_2D, 0, GL_R8UI, 2, 2, 0, GL_RED, GL_UNSIGNED_BYTE, zeros));
    ERR("r8-red-integer", glTexImage2D(GL_TEXTURE_2D, 0, GL_R8, 2, 2, 0, GL_RED_INTEGER, GL_UNSIGNED_BYTE, zeros));
    ERR("r32ui-redint-float", glTexImage2D(GL_TEXTURE_2D, 0, GL_R32UI, 2, 2, 0, GL_RED_INTEGER, GL_FLOAT, zeros));
    ERR("r32ui-redint-half", glTexImage2D(GL_TEXTURE_2D, 0, GL_R32UI, 2, 2, 0, GL_RED_INTEGER, GL_HALF_FLOAT, zeros));
    ERR("rgba16f-half", glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA16F, 2, 2, 0, GL_RGBA, GL_HALF_FLOAT, zeros));
    ERR("d24s8-ds-ubyte", glTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH24_STENCIL8, 2, 2, 0, GL_DEPTH_STENCIL, GL_UNSIGNED_BYTE, zeros));
    ERR("d24s8-rgba", glTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH24_STENCIL8, 2, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, zeros));
    ERR("d24s8-depth-float", glTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH24_STENCIL8, 2, 2, 0, GL_DEPTH_COMPONENT, GL_FLOAT, zeros));
    ERR("rgba8-ds-24_8", glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, 2, 2, 0, GL_DEPTH_STENCIL, GL_UNSIGNED_INT_24_8, zeros));
    ERR("rgba-24_8", glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, 2, 2, 0, GL_RGBA, GL_UNSIGNED_INT_24_8, zeros));
    ERR("depth32f-ds-24_8", glTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT32F, 2, 2, 0, GL_DEPTH_STENCIL, GL_UNSIGNED_INT_24_8, zeros));
    ERR("d32fs8-ds-f32_24_8", glTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH32F_STENCIL8, 2, 2, 0, GL_DEPTH_STENCIL, GL_FLOAT_32_UNSIGNED_INT_24_8_REV, zeros));
    ERR("r11g11b10-rgba", glTexImage2D(GL_TEXTURE_2D, 0, GL_R11F_G11F_B10F, 2, 2, 0, GL_RGBA, GL_UNSIGNED_INT_10F_11F_11F_REV, zeros));
    ERR("r11g11b10-rgb", glTexImage2D(GL_TEXTURE_2D, 0, GL_R11F_G11F_B10F, 2, 2, 0, GL_RGB, GL_UNSIGNED_INT_10F_11F_11F_REV, zeros));
    ERR("rgb9e5-rgb-5999", glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB9_E5, 2, 2, 0, GL_RGB, GL_UNSIGNED_INT_5_9_9_9_REV, zeros));
    ERR("rgb9e5-bgr-5999", glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB9_E5, 2, 2, 0, GL_BGR, GL_UNSIGNED_INT_5_9_9_9_REV, zeros));
    ERR("bad-internal", glTexImage2D(GL_TEXTURE_2D, 0, 0x1234, 2, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, zeros));
    ERR("rgint-2101010", glTexImage2D(GL_TEXTURE_2D, 0, GL_RG8UI, 2, 2, 0, GL_RG_INTEGER, GL_UNSIGNED_INT_2_10_10_10_REV, zeros));
    ERR("rgba8ui-rgbaint-8888", glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8UI, 2, 2, 0, GL_RGBA_INTEGER, GL_UNSIGNED_INT_8_8_8_8, zeros));
    ERR("srgb8a8-ok", glTexImage2D(GL_TEXTURE_2D, 0, GL_SRGB8_ALPHA8, 2, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, zeros));
    ERR("r16snorm-ok", glTexImage2D(GL_TEXTURE_2D, 0, GL_R16_SNORM, 2, 2, 0, GL_RED, GL_SHORT, zeros));

    /* Sub-images and readback of an integer texture. */
    ERR("r32i-ok", glTexImage2D(GL_TEXTURE_2D, 0, GL_R32I, 2, 2, 0, GL_RED_INTEGER, GL_INT, zeros));
    ERR("sub-r32i-rgba", glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, zeros));
    ERR("sub-r32i-rgbaint", glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, 1, 1, GL_RGBA_INTEGER, GL_UNSIGNED_BYTE, zeros));
    GLint readback[16];
    ERR("get-r32i-red-float", glGetTexImage(GL_TEXTURE_2D, 0, GL_RED, GL_FLOAT, readback));
    ERR("get-r32i-redint-float", glGetTexImage(GL_TEXTURE_2D, 0, GL_RED_INTEGER, GL_FLOAT, readback));
    ERR("get-r32i-rgint-int", glGetTexImage(GL_TEXTURE_2D, 0, GL_RG_INTEGER, GL_INT, readback));
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, 2, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, zeros);
    ERR("get-rgba8-rgbaint", glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA_INTEGER, GL_INT, readback));
    ERR("get-rgba8-depth", glGetTexImage(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT, GL_FLOAT, readback));
    ERR("get-rgba8-rg-half", glGetTexImage(GL_TEXTURE_2D, 0, GL_RG, GL_HALF_FLOAT, readback));

    /* Swizzle. */
    GLint swz[4] = {0};
    ERR("swizzle-r-rgba", glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_SWIZZLE_R, GL_RGBA));
    ERR("swizzle-a-one", glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_SWIZZLE_A, GL_ONE));
    const GLint badSwizzle[4] = {GL_RED, GL_GREEN, 0x1234, GL_ALPHA};
    ERR("swizzle-rgba-bad", glTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_SWIZZLE_RGBA, badSwizzle));
    glGetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_SWIZZLE_RGBA, swz);
    printf("swizzle-after 0x%04x 0x%04x 0x%04x 0x%04x\n", swz[0], swz[1], swz[2], swz[3]);
    const GLint goodSwizzle[4] = {GL_ZERO, GL_RED, GL_ONE, GL_GREEN};
    ERR("swizzle-rgba-good", glTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_SWIZZLE_RGBA, goodSwizzle));
    glGetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_SWIZZLE_RGBA, swz);
    printf("swizzle-set 0x%04x 0x%04x 0x%04x 0x%04x\n", swz[0], swz[1], swz[2], swz[3]);
    GLint g = 0;
    glGetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_SWIZZLE_G, &g);
    printf("swizzle-g 0x%04x\n", g);
    ERR("wrap-clamp-core", glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP));

    /* Integer border colour. */
    const GLint borderIn[4] = {-5, 70000, 3, 1};
    GLint borderOut[4] = {0};
    ERR("border-iiv", glTexParameterIiv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, borderIn));
    glGetTexParameterIiv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, borderOut);
    printf("border-iiv %d %d %d %d\n", borderOut[0], borderOut[1], borderOut[2], borderOut[3]);
    const GLuint borderU[4] = {4000000000u, 1, 2, 3};
    GLuint borderUOut[4] = {0};
    ERR("border-iuiv", glTexParameterIuiv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, borderU));
    glGetTexParameterIuiv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, borderUOut);
    printf("border-iuiv %u %u %u %u\n", borderUOut[0], borderUOut[1], borderUOut[2], borderUOut[3]);
    ERR("iiv-min-filter-bad", glTexParameterIiv(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, borderIn));

    /* Sampler objects. */
    GLuint s[2] = {0, 0};
    ERR("gen-samplers-neg", glGenSamplers(-1, s));
    ERR("gen-samplers", glGenSamplers(2, s));
    printf("is-sampler %d %d %d\n", glIsSampler(s[0]), glIsSampler(s[1]), glIsSampler(12345));
    ERR("bind-sampler-unit", glBindSampler(1000, s[0]));
    ERR("bind-sampler-name", glBindSampler(0, 12345));
    ERR("bind-sampler-ok", glBindSampler(3, s[1]));
    GLint binding = -1;
    glActiveTexture(GL_TEXTURE3);
    glGetIntegerv(GL_SAMPLER_BINDING, &binding);
    glActiveTexture(GL_TEXTURE0);
    printf("sampler-binding-is-s1 %d\n", binding == (GLint)s[1]);
    ERR("sp-bad-name", glSamplerParameteri(12345, GL_TEXTURE_MIN_FILTER, GL_NEAREST));
    ERR("sp-base-level", glSamplerParameteri(s[0], GL_TEXTURE_BASE_LEVEL, 0));
    ERR("sp-mag-mipmap", glSamplerParameteri(s[0], GL_TEXTURE_MAG_FILTER, GL_LINEAR_MIPMAP_LINEAR));
    ERR("sp-wrap-clamp", glSamplerParameteri(s[0], GL_TEXTURE_WRAP_S, GL_CLAMP));
    ERR("sp-wrap-mirror", glSamplerParameteri(s[0], GL_TEXTURE_WRAP_T, GL_MIRRORED_REPEAT));
    ERR("sp-compare-less", glSamplerParameteri(s[0], GL_TEXTURE_COMPARE_MODE, GL_LESS));
    ERR("sp-compare-func-bad", glSamplerParameteri(s[0], GL_TEXTURE_COMPARE_FUNC, GL_REPEAT));
    ERR("sp-border-scalar", glSamplerParameteri(s[0], GL_TEXTURE_BORDER_COLOR, 0));
    ERR("sp-swizzle", glSamplerParameteri(s[0], GL_TEXTURE_SWIZZLE_R, GL_RED));
    ERR("sp-minlod", glSamplerParameterf(s[0], GL_TEXTURE_MIN_LOD, -2.5f));
    const GLfloat borderF[4] = {0.25f, 1.5f, -1.0f, 0.5f};
    ERR("sp-border-fv", glSamplerParameterfv(s[0], GL_TEXTURE_BORDER_COLOR, borderF));
    GLint iv = 0;
    GLfloat fv[4] = {0};
    ERR("gsp-bad-name", glGetSamplerParameteriv(12345, GL_TEXTURE_WRAP_S, &iv));
    ERR("gsp-swizzle", glGetSamplerParameteriv(s[0], GL_TEXTURE_SWIZZLE_R, &iv));
    glGetSamplerParameteriv(s[0], GL_TEXTURE_WRAP_T, &iv);
    printf("sampler-wrap-t 0x%04x\n", iv);
    glGetSamplerParameteriv(s[0], GL_TEXTURE_WRAP_S, &iv);
    printf("sampler-wrap-s 0x%04x\n", iv);
    glGetSamplerParameteriv(s[0], GL_TEXTURE_MIN_FILTER, &iv);
    printf("sampler-min 0x%04x\n", iv);
    glGetSamplerParameterfv(s[0], GL_TEXTURE_MIN_LOD, fv);
    printf("sampler-minlod %g\n", fv[0]);
    glGetSamplerParameterfv(s[0], GL_TEXTURE_MAX_LOD, fv);
    printf("sampler-maxlod %g\n", fv[0]);
    glGetSamplerParameterfv(s[0], GL_TEXTURE_BORDER_COLOR, fv);
    printf("sampler-border %g %g %g %g\n", fv[0], fv[1], fv[2], fv[3]);
    glGetSamplerParameteriv(s[0], GL_TEXTURE_COMPARE_FUNC, &iv);
    printf("sampler-compare-func 0x%04x\n", iv);
    ERR("gsp-ok", (void)0);
    ERR("delete-samplers-neg", glDeleteSamplers(-1, s));
    ERR("delete-samplers", glDeleteSamplers(2, s));
    printf("is-sampler-deleted %d\n", glIsSampler(s[0]));
    glActiveTexture(GL_TEXTURE3);
    glGetIntegerv(GL_SAMPLER_BINDING, &binding);
    glActiveTexture(GL_TEXTURE0);
    printf("sampler-binding-after-delete %d\n", binding);

    /* glGenerateMipmap. */
    ERR("genmip-bad-target", glGenerateMipmap(0x1234));
    ERR("genmip-rect", glGenerateMipmap(GL_TEXTURE_RECTANGLE));
    glBindTexture(GL_TEXTURE_CUBE_MAP, tex[1]);
    glTexImage2D(GL_TEXTURE_CUBE_MAP_POSITIVE_X, 0, GL_RGBA8, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, zeros);
    ERR("genmip-cube-incomplete", glGenerateMipmap(GL_TEXTURE_CUBE_MAP));
    ERR("genmip-2d-ok", glGenerateMipmap(GL_TEXTURE_2D));

    /* Immutable storage. */
    glBindTexture(GL_TEXTURE_2D, tex[2]);
    ERR("storage-unsized", glTexStorage2D(GL_TEXTURE_2D, 1, GL_RGBA, 4, 4));
    ERR("storage-zero-levels", glTexStorage2D(GL_TEXTURE_2D, 0, GL_RGBA8, 4, 4));
    ERR("storage-too-many-levels", glTexStorage2D(GL_TEXTURE_2D, 4, GL_RGBA8, 4, 4));
    ERR("storage-zero-width", glTexStorage2D(GL_TEXTURE_2D, 1, GL_RGBA8, 0, 4));
    ERR("storage-bad-target", glTexStorage2D(GL_TEXTURE_3D, 1, GL_RGBA8, 4, 4));
    GLint immutable = -1;
    glGetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_IMMUTABLE_FORMAT, &immutable);
    printf("immutable-before %d\n", immutable);
    ERR("storage-ok", glTexStorage2D(GL_TEXTURE_2D, 3, GL_RG16F, 4, 4));
    glGetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_IMMUTABLE_FORMAT, &immutable);
    printf("immutable-after %d\n", immutable);
    GLint w = 0, fmt = 0;
    glGetTexLevelParameteriv(GL_TEXTURE_2D, 2, GL_TEXTURE_WIDTH, &w);
    glGetTexLevelParameteriv(GL_TEXTURE_2D, 2, GL_TEXTURE_INTERNAL_FORMAT, &fmt);
    printf("storage-level2 %d 0x%04x\n", w, fmt);
    ERR("storage-again", glTexStorage2D(GL_TEXTURE_2D, 1, GL_RGBA8, 4, 4));
    ERR("teximage-immutable", glTexImage2D(GL_TEXTURE_2D, 0, GL_RG16F, 4, 4, 0, GL_RG, GL_FLOAT, zeros));
    ERR("subimage-immutable-ok", glTexSubImage2D(GL_TEXTURE_2D, 1, 0, 0, 2, 2, GL_RG, GL_FLOAT, zeros));
    glBindTexture(GL_TEXTURE_2D, 0);
    ERR("storage-default-texture", glTexStorage2D(GL_TEXTURE_2D, 1, GL_RGBA8, 4, 4));

    glDeleteTextures(4, tex);
    glClearColor(0.1f, 0.2f, 0.3f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glEnable(GL_SCISSOR_TEST);
    glScissor(20, 20, 120, 30);
    glClearColor(0.9f, 0.6f, 0.1f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glScissor(20, 70, 60, 30);
    glClearColor(0.2f, 0.8f, 0.4f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glDisable(GL_SCISSOR_TEST);
    coreOracleEnd(&core);
}
