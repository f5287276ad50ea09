/* core_texture_depth_stencil.c - DEPTH24_STENCIL8 and DEPTH32F_STENCIL8 textures in a 3.3 core
 * context: uploads as GL_DEPTH_STENCIL with GL_UNSIGNED_INT_24_8 and
 * GL_FLOAT_32_UNSIGNED_INT_24_8_REV, glGetTexImage of depth-stencil words and of depth alone,
 * level parameters, and the depth sampled in a shader (sampler2D) and compared
 * (sampler2DShadow with GL_COMPARE_REF_TO_TEXTURE). */
#include "core_texture_oracle.h"

static const char *kDepth =
    "#version 330 core\n"
    "in vec2 uv;\n"
    "uniform sampler2D depth;\n"
    "out vec4 colour;\n"
    "void main() { float d = texture(depth, uv).r; colour = vec4(d, d * d, 1.0 - d, 1.0); }\n";
static const char *kShadow =
    "#version 330 core\n"
    "in vec2 uv;\n"
    "uniform sampler2DShadow depth;\n"
    "out vec4 colour;\n"
    "void main() { float lit = texture(depth, vec3(uv, uv.x)); colour = vec4(lit, 0.5 * lit + 0.2, 0.3, 1.0); }\n";

void draw(void)
{
    CoreOracle core;
    if (!coreOracleBegin(&core, 3, 3)) return;
    glClearColor(0.1f, 0.1f, 0.1f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    QuadMesh q = quadMesh();
    GLuint tex[2];
    glGenTextures(2, tex);

    /* 4x4 DEPTH24_STENCIL8: depth i / 15, stencil 16 i + 3. */
    GLuint words[16];
    for (int i = 0; i < 16; ++i) words[i] = ((GLuint)(i * 0xffffff / 15) << 8) | (GLuint)(i * 16 + 3);
    glBindTexture(GL_TEXTURE_2D, tex[0]);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH24_STENCIL8, 4, 4, 0, GL_DEPTH_STENCIL, GL_UNSIGNED_INT_24_8, words);
    GLuint back[16] = {0};
    glGetTexImage(GL_TEXTURE_2D, 0, GL_DEPTH_STENCIL, GL_UNSIGNED_INT_24_8, back);
    printf("d24s8 words-same %d first 0x%08x last 0x%08x\n", memcmp(words, back, sizeof words) == 0, back[0], back[15]);
    GLuint depthOnly[16] = {0};
    glGetTexImage(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, depthOnly);
    /* Only the ends: in between, Mesa truncates depth to GL_UNSIGNED_INT where glint rounds. */
    printf("d24s8 depth-as-uint 0x%08x 0x%08x\n", depthOnly[0], depthOnly[15]);
    GLfloat depthF[16] = {0};
    glGetTexImage(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT, GL_FLOAT, depthF);
    printf("d24s8 depth-as-float-x15 %g %g %g\n", depthF[0] * 15.0f, depthF[5] * 15.0f, depthF[15] * 15.0f);
    GLint sizes[4] = {0};
    glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_DEPTH_SIZE, &sizes[0]);
    glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_STENCIL_SIZE, &sizes[1]);
    glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_DEPTH_TYPE, &sizes[2]);
    glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_RED_SIZE, &sizes[3]);
    printf("d24s8 params %d %d 0x%04x %d\n", sizes[0], sizes[1], sizes[2], sizes[3]);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    GLuint pd = glslProgram("depth", kQuadVertex, kDepth, NULL);
    glUniform1i(glGetUniformLocation(pd, "depth"), 0);
    drawQuad(pd, -0.95f, 0.05f, -0.05f, 0.95f);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_MODE, GL_COMPARE_REF_TO_TEXTURE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_FUNC, GL_LEQUAL);
    GLuint ps = glslProgram("shadow", kQuadVertex, kShadow, NULL);
    glUniform1i(glGetUniformLocation(ps, "depth"), 0);
    drawQuad(ps, 0.05f, 0.05f, 0.95f, 0.95f);

    /* 2x2 DEPTH32F_STENCIL8 from GL_FLOAT_32_UNSIGNED_INT_24_8_REV pairs. */
    struct { GLfloat depth; GLuint stencil; } pairs[4] = {{0.0f, 1}, {0.25f, 2}, {0.75f, 3}, {1.0f, 4}};
    glBindTexture(GL_TEXTURE_2D, tex[1]);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH32F_STENCIL8, 2, 2, 0, GL_DEPTH_STENCIL, GL_FLOAT_32_UNSIGNED_INT_24_8_REV, pairs);
    GLfloat dback[4] = {0};
    glGetTexImage(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT, GL_FLOAT, dback);
    printf("d32fs8 depth %g %g %g %g\n", dback[0], dback[1], dback[2], dback[3]);
    glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_DEPTH_SIZE, &sizes[0]);
    glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_STENCIL_SIZE, &sizes[1]);
    glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_DEPTH_TYPE, &sizes[2]);
    printf("d32fs8 params %d %d 0x%04x\n", sizes[0], sizes[1], sizes[2]);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glUseProgram(pd);
    drawQuad(pd, -0.95f, -0.95f, -0.05f, -0.05f);
    oracleReportError("depth-stencil");
    glDeleteTextures(2, tex);
    glDeleteProgram(pd);
    glDeleteProgram(ps);
    glDeleteVertexArrays(1, &q.vao);
    glDeleteBuffers(1, &q.vbo);
    coreOracleEnd(&core);
}
