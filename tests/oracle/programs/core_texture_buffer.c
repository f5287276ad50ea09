/* core_texture_buffer.c - buffer textures in a 3.3 core context (GL 3.1 section 3.8.5,
 * ARB_texture_buffer_object): RGBA8 texels read with samplerBuffer / texelFetch, an R32F buffer
 * updated with glBufferSubData after glTexBuffer (the texture reads the buffer's bytes, not a
 * copy), RG16I through isamplerBuffer, R32UI through usamplerBuffer, an out-of-range fetch
 * (reads 0), textureSize, glTexBufferRange, and the queries and errors: bindings,
 * GL_TEXTURE_BUFFER_DATA_STORE_BINDING, level parameters, GL_MAX_TEXTURE_BUFFER_SIZE, a bad
 * target / format / buffer name / range, glTexParameter on a buffer texture. */
#include "core_texture_oracle.h"

static const char *kColors =
    "#version 330 core\n"
    "in vec2 uv;\n"
    "uniform samplerBuffer texels;\n"
    "out vec4 colour;\n"
    "void main() {\n"
    "  int n = textureSize(texels);\n"
    "  colour = texelFetch(texels, int(uv.x * float(n + 2)));\n" /* the last two columns are out of range */
    "}\n";

static const char *kFloats =
    "#version 330 core\n"
    "in vec2 uv;\n"
    "uniform samplerBuffer values;\n"
    "out vec4 colour;\n"
    "void main() {\n"
    "  float v = texelFetch(values, int(uv.x * 8.0)).r;\n"
    "  vec4 g = texelFetch(values, 0);\n"
    "  colour = vec4(v, 1.0 - v, g.g + g.b, g.a);\n"
    "}\n";

static const char *kSigned =
    "#version 330 core\n"
    "in vec2 uv;\n"
    "uniform isamplerBuffer values;\n"
    "uniform usamplerBuffer words;\n"
    "out vec4 colour;\n"
    "void main() {\n"
    "  ivec4 v = texelFetch(values, int(uv.x * 4.0));\n"
    "  uint w = texelFetch(words, int(uv.y * 2.0)).r;\n"
    "  colour = vec4(float(v.r + 1000) / 2000.0, float(v.g + 1000) / 2000.0, float(v.a),\n"
    "                w == 4000000000u ? 1.0 : w == 7u ? 0.5 : 0.0);\n"
    "}\n";

static void printLevel(const char *label)
{
    GLint w = -1, h = -1, f = -1, r = -1, binding = -1;
    glGetTexLevelParameteriv(GL_TEXTURE_BUFFER, 0, GL_TEXTURE_WIDTH, &w);
    glGetTexLevelParameteriv(GL_TEXTURE_BUFFER, 0, GL_TEXTURE_HEIGHT, &h);
    glGetTexLevelParameteriv(GL_TEXTURE_BUFFER, 0, GL_TEXTURE_INTERNAL_FORMAT, &f);
    glGetTexLevelParameteriv(GL_TEXTURE_BUFFER, 0, GL_TEXTURE_RED_SIZE, &r);
    glGetIntegerv(GL_TEXTURE_BUFFER_DATA_STORE_BINDING, &binding);
    printf("%s width %d height %d format 0x%04x red %d store %d\n", label, w, h, f, r, binding);
    oracleReportError(label);
}

void draw(void)
{
    CoreOracle core;
    if (!coreOracleBegin(&core, 3, 3)) return;
    glClearColor(0.3f, 0.3f, 0.3f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    QuadMesh q = quadMesh();
    GLint v = 0;
    glGetIntegerv(GL_MAX_TEXTURE_BUFFER_SIZE, &v);
    printf("max texture buffer size >= 65536: %d\n", v >= 65536);
    GLuint tex[4], buf[4];
    glGenTextures(4, tex);
    glGenBuffers(4, buf);

    /* RGBA8: 6 texels; the quad's last two columns fetch texels 6 and 7, out of range. */
    const GLubyte colours[6 * 4] = {255, 0, 0, 255, 0, 255, 0, 255, 0, 0, 255, 255,
                                    255, 255, 0, 255, 0, 255, 255, 255, 255, 0, 255, 128};
    glBindBuffer(GL_TEXTURE_BUFFER, buf[0]);
    glBufferData(GL_TEXTURE_BUFFER, sizeof colours, colours, GL_STATIC_DRAW);
    glGetIntegerv(GL_TEXTURE_BUFFER, &v);
    printf("texture buffer binding is buf[0]: %d\n", v == (GLint)buf[0]);
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_BUFFER, tex[0]);
    printLevel("before glTexBuffer");
    glTexBuffer(GL_TEXTURE_BUFFER, GL_RGBA8, buf[0]);
    glGetIntegerv(GL_TEXTURE_BINDING_BUFFER, &v);
    printf("binding is tex[0]: %d\n", v == (GLint)tex[0]);
    printLevel("rgba8");
    GLuint pc = glslProgram("colours", kQuadVertex, kColors, NULL);
    glUniform1i(glGetUniformLocation(pc, "texels"), 0);
    drawQuad(pc, -0.95f, 0.05f, -0.05f, 0.95f);

    /* R32F, changed through the buffer after glTexBuffer. */
    GLfloat floats[8] = {0.0f, 0.125f, 0.25f, 0.375f, 0.5f, 0.625f, 0.75f, 0.875f};
    glBindBuffer(GL_TEXTURE_BUFFER, buf[1]);
    glBufferData(GL_TEXTURE_BUFFER, sizeof floats, floats, GL_DYNAMIC_DRAW);
    glActiveTexture(GL_TEXTURE1);
    glBindTexture(GL_TEXTURE_BUFFER, tex[1]);
    glTexBuffer(GL_TEXTURE_BUFFER, GL_R32F, buf[1]);
    printLevel("r32f");
    GLuint pf = glslProgram("floats", kQuadVertex, kFloats, NULL);
    glUniform1i(glGetUniformLocation(pf, "values"), 1);
    drawQuad(pf, 0.05f, 0.55f, 0.95f, 0.95f);
    const GLfloat patch[3] = {1.0f, 0.9f, 0.05f};
    glBufferSubData(GL_TEXTURE_BUFFER, 4 * sizeof(GLfloat), sizeof patch, patch);
    drawQuad(pf, 0.05f, 0.05f, 0.95f, 0.5f);

    /* RG16I and R32UI, the latter through glTexBufferRange of the second 16 bytes. */
    const GLshort shorts[8] = {-1000, 1000, 0, 0, 500, -500, 1000, -1000};
    glBindBuffer(GL_TEXTURE_BUFFER, buf[2]);
    glBufferData(GL_TEXTURE_BUFFER, sizeof shorts, shorts, GL_STATIC_DRAW);
    glActiveTexture(GL_TEXTURE2);
    glBindTexture(GL_TEXTURE_BUFFER, tex[2]);
    glTexBuffer(GL_TEXTURE_BUFFER, GL_RG16I, buf[2]);
    const GLuint words[8] = {1, 2, 3, 4, 4000000000u, 7u, 9, 9};
    glBindBuffer(GL_TEXTURE_BUFFER, buf[3]);
    glBufferData(GL_TEXTURE_BUFFER, sizeof words, words, GL_STATIC_DRAW);
    glActiveTexture(GL_TEXTURE3);
    glBindTexture(GL_TEXTURE_BUFFER, tex[3]);
    glTexBufferRange(GL_TEXTURE_BUFFER, GL_R32UI, buf[3], 16, 8);
    printLevel("r32ui range");
    GLint offset = -1, size = -1;
    glGetTexLevelParameteriv(GL_TEXTURE_BUFFER, 0, GL_TEXTURE_BUFFER_OFFSET, &offset);
    glGetTexLevelParameteriv(GL_TEXTURE_BUFFER, 0, GL_TEXTURE_BUFFER_SIZE, &size);
    printf("range offset %d size %d\n", offset, size);
    GLuint ps = glslProgram("integers", kQuadVertex, kSigned, NULL);
    glUniform1i(glGetUniformLocation(ps, "values"), 2);
    glUniform1i(glGetUniformLocation(ps, "words"), 3);
    drawQuad(ps, -0.95f, -0.95f, -0.05f, -0.05f);
    oracleReportError("draws");

    /* Errors: each changes nothing. */
    glTexBuffer(GL_TEXTURE_2D, GL_RGBA8, buf[0]);
    oracleReportError("texbuffer target");
    glTexBuffer(GL_TEXTURE_BUFFER, GL_RGB8, buf[0]);
    oracleReportError("texbuffer rgb8");
    glTexBuffer(GL_TEXTURE_BUFFER, GL_DEPTH_COMPONENT24, buf[0]);
    oracleReportError("texbuffer depth");
    glTexBuffer(GL_TEXTURE_BUFFER, GL_RGBA8, 12345);
    oracleReportError("texbuffer bad name");
    glTexBufferRange(GL_TEXTURE_BUFFER, GL_R32UI, buf[3], 4, 8);
    oracleReportError("range misaligned");
    glTexBufferRange(GL_TEXTURE_BUFFER, GL_R32UI, buf[3], 16, 64);
    oracleReportError("range too long");
    glTexBufferRange(GL_TEXTURE_BUFFER, GL_R32UI, buf[3], 0, 0);
    oracleReportError("range empty");
    glTexBufferRange(GL_TEXTURE_BUFFER, GL_R32UI, buf[3], -16, 8);
    oracleReportError("range negative");
    printLevel("after errors");
    glTexParameteri(GL_TEXTURE_BUFFER, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    oracleReportError("texparameter buffer");
    glGetTexParameteriv(GL_TEXTURE_BUFFER, GL_TEXTURE_MIN_FILTER, &v);
    oracleReportError("gettexparameter buffer");
    glBindTexture(GL_TEXTURE_2D, tex[3]);
    oracleReportError("rebind as 2d");
    glGetTexLevelParameteriv(GL_TEXTURE_BUFFER, 1, GL_TEXTURE_WIDTH, &v);
    oracleReportError("level 1");

    /* Detach: the texture reads nothing. */
    glTexBuffer(GL_TEXTURE_BUFFER, GL_R32UI, 0);
    printLevel("detached");

    glDeleteTextures(4, tex);
    glDeleteBuffers(4, buf);
    glDeleteProgram(pc);
    glDeleteProgram(pf);
    glDeleteProgram(ps);
    glDeleteVertexArrays(1, &q.vao);
    glDeleteBuffers(1, &q.vbo);
    coreOracleEnd(&core);
}
