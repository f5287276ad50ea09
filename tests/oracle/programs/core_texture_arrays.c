/* core_texture_arrays.c - array textures in a 3.3 core context (GL 3.0 section 3.8,
 * EXT_texture_array): a 4-layer 8x8 RGBA8 2D array with a full mip chain from glGenerateMipmap
 * (each level keeps all layers), sampled with sampler2DArray at layer coordinates from -1.3 to
 * 4.7 (rounded and clamped to 0..3), LINEAR that never blends two layers, textureLod of level 2,
 * textureSize and texelFetch; glTexSubImage3D of one layer; a 1D array (glTexImage2D) through
 * sampler1DArray; a depth 2D array compared with sampler2DArrayShadow; glCopyTexSubImage3D
 * into a layer; rendering into layer 2 through glFramebufferTextureLayer and sampling the
 * result; and the queries and errors of the targets (GL_TEXTURE_DEPTH = layers,
 * GL_MAX_ARRAY_TEXTURE_LAYERS, bindings, GL_FRAMEBUFFER_ATTACHMENT_TEXTURE_LAYER, layers out
 * of range). */
#include "core_texture_oracle.h"

static const char *kLayers =
    "#version 330 core\n"
    "in vec2 uv;\n"
    "uniform sampler2DArray layers;\n"
    "uniform float lod;\n"
    "out vec4 colour;\n"
    "void main() {\n"
    "  float layer = floor(uv.x * 6.0) - 1.3;\n" /* -1.3, -0.3, 0.7, 1.7, 2.7, 3.7 */
    "  vec3 c = vec3(fract(uv.x * 6.0), uv.y, layer);\n"
    "  colour = lod < 0.0 ? texture(layers, c) : textureLod(layers, c, lod);\n"
    "}\n";

static const char *kFetch =
    "#version 330 core\n"
    "in vec2 uv;\n"
    "uniform sampler2DArray layers;\n"
    "out vec4 colour;\n"
    "void main() {\n"
    "  ivec3 size = textureSize(layers, 1);\n"
    "  colour = texelFetch(layers, ivec3(uv * vec2(size.xy), int(uv.x * 4.0)), 1);\n"
    "  if (size != ivec3(4, 4, 4)) colour = vec4(1.0, 0.0, 1.0, 1.0);\n"
    "}\n";

static const char *kOneD =
    "#version 330 core\n"
    "in vec2 uv;\n"
    "uniform sampler1DArray rows;\n"
    "out vec4 colour;\n"
    "void main() {\n"
    "  colour = texture(rows, vec2(uv.x, uv.y * 3.0 - 0.5));\n"
    "}\n";

static const char *kShadow =
    "#version 330 core\n"
    "in vec2 uv;\n"
    "uniform sampler2DArrayShadow depth;\n"
    "out vec4 colour;\n"
    "void main() {\n"
    "  float a = texture(depth, vec4(uv, 0.0, 0.5));\n"
    "  float b = texture(depth, vec4(uv, 1.0, 0.5));\n"
    "  colour = vec4(a, b, 0.3, 1.0);\n"
    "}\n";

static const char *kSolid =
    "#version 330 core\n"
    "in vec2 uv;\n"
    "out vec4 colour;\n"
    "void main() {\n"
    "  colour = vec4(uv.x, 0.8, uv.y, 1.0);\n"
    "}\n";

static void printLevel(GLenum target, int level, const char *label)
{
    GLint w = -1, h = -1, d = -1;
    glGetTexLevelParameteriv(target, level, GL_TEXTURE_WIDTH, &w);
    glGetTexLevelParameteriv(target, level, GL_TEXTURE_HEIGHT, &h);
    glGetTexLevelParameteriv(target, level, GL_TEXTURE_DEPTH, &d);
    printf("%s level %d: %d x %d x %d\n", label, level, w, h, d);
}

void draw(void)
{
    CoreOracle core;
    if (!coreOracleBegin(&core, 3, 3)) return;
    glClearColor(0.3f, 0.3f, 0.3f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    QuadMesh q = quadMesh();
    GLint v = 0;
    glGetIntegerv(GL_MAX_ARRAY_TEXTURE_LAYERS, &v);
    printf("max array layers >= 256: %d\n", v >= 256);

    /* 8x8x4: layer z is one colour with a darker checker. */
    static const GLubyte kColours[4][3] = {{230, 40, 40}, {40, 220, 60}, {50, 80, 240}, {240, 220, 40}};
    GLubyte texels[4 * 8 * 8 * 4];
    for (int z = 0; z < 4; ++z)
        for (int y = 0; y < 8; ++y)
            for (int x = 0; x < 8; ++x) {
                GLubyte *p = texels + 4 * ((z * 8 + y) * 8 + x);
                const int dark = (x + y) & 1;
                for (int c = 0; c < 3; ++c) p[c] = (GLubyte)(dark ? kColours[z][c] / 2 : kColours[z][c]);
                p[3] = 255;
            }
    GLuint tex[4];
    glGenTextures(4, tex);
    glBindTexture(GL_TEXTURE_2D_ARRAY, tex[0]);
    glGetIntegerv(GL_TEXTURE_BINDING_2D_ARRAY, &v);
    printf("binding is tex[0]: %d\n", v == (GLint)tex[0]);
    glTexImage3D(GL_TEXTURE_2D_ARRAY, 0, GL_RGBA8, 8, 8, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels);
    glGenerateMipmap(GL_TEXTURE_2D_ARRAY);
    for (int l = 0; l < 5; ++l) printLevel(GL_TEXTURE_2D_ARRAY, l, "2d array");
    oracleReportError("upload");

    GLuint pl = glslProgram("layers", kQuadVertex, kLayers, NULL);
    glUniform1i(glGetUniformLocation(pl, "layers"), 0);
    glUniform1f(glGetUniformLocation(pl, "lod"), -1.0f);
    glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    drawQuad(pl, -0.95f, 0.55f, 0.95f, 0.95f);
    /* LINEAR with CLAMP_TO_EDGE: the checker blurs within a layer, never into the next. */
    glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
    glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    drawQuad(pl, -0.95f, 0.25f, 0.95f, 0.5f);
    glUniform1f(glGetUniformLocation(pl, "lod"), 2.0f);
    drawQuad(pl, -0.95f, 0.0f, 0.95f, 0.2f);

    /* One layer replaced by glTexSubImage3D (level 1), read by texelFetch of level 1. */
    GLubyte white[4 * 4 * 4];
    memset(white, 255, sizeof white);
    glTexSubImage3D(GL_TEXTURE_2D_ARRAY, 1, 0, 0, 2, 4, 4, 1, GL_RGBA, GL_UNSIGNED_BYTE, white);
    GLuint pf = glslProgram("fetch", kQuadVertex, kFetch, NULL);
    glUniform1i(glGetUniformLocation(pf, "layers"), 0);
    drawQuad(pf, -0.95f, -0.45f, -0.35f, -0.05f);
    GLubyte back[4 * 4 * 4 * 4];
    glGetTexImage(GL_TEXTURE_2D_ARRAY, 1, GL_RGBA, GL_UNSIGNED_BYTE, back);
    printf("level 1 layers %u %u %u %u\n", back[0], back[64 + 1], back[128 + 2], back[192 + 1]);
    oracleReportError("sub image");

    /* A 1D array of three rows from glTexImage2D. */
    GLubyte rows[3 * 4 * 4];
    for (int y = 0; y < 3; ++y)
        for (int x = 0; x < 4; ++x) {
            GLubyte *p = rows + 4 * (y * 4 + x);
            p[0] = (GLubyte)(y == 0 ? 255 : x * 60);
            p[1] = (GLubyte)(y == 1 ? 255 : x * 60);
            p[2] = (GLubyte)(y == 2 ? 255 : 0);
            p[3] = 255;
        }
    glActiveTexture(GL_TEXTURE1);
    glBindTexture(GL_TEXTURE_1D_ARRAY, tex[1]);
    glTexImage2D(GL_TEXTURE_1D_ARRAY, 0, GL_RGBA8, 4, 3, 0, GL_RGBA, GL_UNSIGNED_BYTE, rows);
    glTexParameteri(GL_TEXTURE_1D_ARRAY, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_1D_ARRAY, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    printLevel(GL_TEXTURE_1D_ARRAY, 0, "1d array");
    GLuint p1 = glslProgram("oned", kQuadVertex, kOneD, NULL);
    glUniform1i(glGetUniformLocation(p1, "rows"), 1);
    drawQuad(p1, -0.3f, -0.45f, 0.3f, -0.05f);
    oracleReportError("1d array");

    /* A depth array: layer 0 at 0.25, layer 1 at 0.75, compared with 0.5. */
    GLfloat depth[2 * 4 * 4];
    for (int i = 0; i < 32; ++i) depth[i] = i < 16 ? 0.25f : ((i % 4) < 2 ? 0.75f : 0.1f);
    glActiveTexture(GL_TEXTURE2);
    glBindTexture(GL_TEXTURE_2D_ARRAY, tex[2]);
    glTexImage3D(GL_TEXTURE_2D_ARRAY, 0, GL_DEPTH_COMPONENT32F, 4, 4, 2, 0, GL_DEPTH_COMPONENT, GL_FLOAT, depth);
    glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_COMPARE_MODE, GL_COMPARE_REF_TO_TEXTURE);
    glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_COMPARE_FUNC, GL_LEQUAL);
    GLuint ps = glslProgram("shadow", kQuadVertex, kShadow, NULL);
    glUniform1i(glGetUniformLocation(ps, "depth"), 2);
    drawQuad(ps, 0.35f, -0.45f, 0.95f, -0.05f);
    oracleReportError("shadow array");

    /* glCopyTexSubImage3D of the framebuffer's lower-left 4x4 into layer 3 of level 1. */
    glActiveTexture(GL_TEXTURE0);
    glCopyTexSubImage3D(GL_TEXTURE_2D_ARRAY, 1, 0, 0, 3, 20, 100, 4, 4);
    oracleReportError("copy into layer");

    /* Render into layer 2 of a 16x16x3 array, then sample that layer. */
    glBindTexture(GL_TEXTURE_2D_ARRAY, tex[3]);
    glTexImage3D(GL_TEXTURE_2D_ARRAY, 0, GL_RGBA8, 16, 16, 3, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
    glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    GLuint fbo;
    glGenFramebuffers(1, &fbo);
    glBindFramebuffer(GL_FRAMEBUFFER, fbo);
    glFramebufferTextureLayer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, tex[3], 0, 2);
    printf("layer fbo status 0x%04x\n", glCheckFramebufferStatus(GL_FRAMEBUFFER));
    glGetFramebufferAttachmentParameteriv(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_FRAMEBUFFER_ATTACHMENT_TEXTURE_LAYER, &v);
    printf("attachment layer %d\n", v);
    glGetFramebufferAttachmentParameteriv(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_FRAMEBUFFER_ATTACHMENT_LAYERED, &v);
    printf("attachment layered %d\n", v);
    glViewport(0, 0, 16, 16);
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    GLuint pc = glslProgram("solid", kQuadVertex, kSolid, NULL);
    drawQuad(pc, -0.5f, -0.5f, 1.0f, 1.0f);
    glFramebufferTextureLayer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, tex[3], 0, 3);
    printf("layer 3 of 3 status 0x%04x\n", glCheckFramebufferStatus(GL_FRAMEBUFFER));
    glFramebufferTextureLayer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, tex[3], 0, -1);
    oracleReportError("negative layer");
    glFramebufferTextureLayer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, tex[3], 0, 5000);
    oracleReportError("layer beyond max");
    glFramebufferTextureLayer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, tex[1], 0, 1);
    oracleReportError("layer of a 1d array");
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glViewport(0, 0, kOracleWidth, kOracleHeight);
    glUseProgram(pl);
    glUniform1f(glGetUniformLocation(pl, "lod"), 0.0f);
    drawQuadUv(pl, -0.95f, -0.95f, 0.95f, -0.5f, 1.0f, 1.0f, 0.0f, 0.0f);
    GLubyte layer2[16 * 16 * 3 * 4];
    glGetTexImage(GL_TEXTURE_2D_ARRAY, 0, GL_RGBA, GL_UNSIGNED_BYTE, layer2);
    const GLubyte *l2 = layer2 + 2 * 16 * 16 * 4;
    printf("rendered layer 2: %u %u %u | %u %u %u | layer 1 %u\n", l2[0], l2[1], l2[2], l2[4 * (15 * 16 + 15)],
           l2[4 * (15 * 16 + 15) + 1], l2[4 * (15 * 16 + 15) + 2], layer2[16 * 16 * 4 + 4 * (15 * 16 + 15) + 1]);
    oracleReportError("render to layer");

    /* Errors. */
    glBindTexture(GL_TEXTURE_2D_ARRAY, tex[0]);
    glTexSubImage3D(GL_TEXTURE_2D_ARRAY, 0, 0, 0, 3, 4, 4, 2, GL_RGBA, GL_UNSIGNED_BYTE, white);
    oracleReportError("sub image past the last layer");
    glTexImage3D(GL_TEXTURE_2D_ARRAY, 0, GL_RGBA8, 8, 8, 5000, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
    oracleReportError("too many layers");
    glTexImage2D(GL_TEXTURE_2D_ARRAY, 0, GL_RGBA8, 8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
    oracleReportError("teximage2d 2d array");
    glTexImage3D(GL_TEXTURE_1D_ARRAY, 0, GL_RGBA8, 8, 8, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
    oracleReportError("teximage3d 1d array");
    glTexStorage3D(GL_TEXTURE_2D_ARRAY, 4, GL_RGBA8, 8, 8, 3);
    oracleReportError("storage of a named texture with images");
    GLuint st;
    glGenTextures(1, &st);
    glBindTexture(GL_TEXTURE_2D_ARRAY, st);
    glTexStorage3D(GL_TEXTURE_2D_ARRAY, 4, GL_RGBA8, 8, 8, 3);
    printLevel(GL_TEXTURE_2D_ARRAY, 3, "storage");
    glTexStorage3D(GL_TEXTURE_2D_ARRAY, 1, GL_RGBA8, 8, 8, 3);
    oracleReportError("storage twice");
    glDeleteTextures(1, &st);

    glDeleteFramebuffers(1, &fbo);
    glDeleteTextures(4, tex);
    glDeleteProgram(pl);
    glDeleteProgram(pf);
    glDeleteProgram(p1);
    glDeleteProgram(ps);
    glDeleteProgram(pc);
    glDeleteVertexArrays(1, &q.vao);
    glDeleteBuffers(1, &q.vbo);
    coreOracleEnd(&core);
}
