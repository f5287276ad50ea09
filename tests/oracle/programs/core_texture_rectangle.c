/* core_texture_rectangle.c - rectangle textures in a 3.3 core context (GL 3.1,
 * ARB_texture_rectangle): a 5x3 RGBA8 texture sampled with texel coordinates (sampler2DRect)
 * under NEAREST and LINEAR, CLAMP_TO_EDGE and CLAMP_TO_BORDER beyond the edges, texelFetch,
 * textureSize, textureProj, a DEPTH_COMPONENT rectangle read with sampler2DRectShadow, and the
 * errors the target has: REPEAT / MIRRORED_REPEAT wraps and mipmap filters are INVALID_ENUM, a
 * base level other than 0 INVALID_OPERATION, level 1 and a border INVALID_VALUE; plus the initial
 * wraps and filters, GL_TEXTURE_BINDING_RECTANGLE and glTexSubImage2D. */
#include "core_texture_oracle.h"

static const char *kSample =
    "#version 330 core\n"
    "in vec2 uv;\n"
    "uniform sampler2DRect image;\n"
    "out vec4 colour;\n"
    "void main() {\n"
    "  colour = texture(image, uv);\n"
    "}\n";

static const char *kFetch =
    "#version 330 core\n"
    "in vec2 uv;\n"
    "uniform sampler2DRect image;\n"
    "out vec4 colour;\n"
    "void main() {\n"
    "  ivec2 size = textureSize(image);\n"
    "  vec4 t = texelFetch(image, ivec2(uv * vec2(size)));\n"
    "  vec4 p = textureProj(image, vec3(uv * vec2(size) * 2.0, 2.0));\n"
    "  colour = uv.y < 0.5 ? t : p;\n"
    "  if (size != ivec2(5, 3)) colour = vec4(1.0, 0.0, 1.0, 1.0);\n"
    "}\n";

static const char *kShadow =
    "#version 330 core\n"
    "in vec2 uv;\n"
    "uniform sampler2DRectShadow depth;\n"
    "out vec4 colour;\n"
    "void main() {\n"
    "  float lit = texture(depth, vec3(uv * vec2(4.0, 4.0), 0.5));\n"
    "  colour = vec4(lit, 0.2, 1.0 - lit, 1.0);\n"
    "}\n";

static void printState(const char *label)
{
    GLint s = 0, t = 0, minf = 0, magf = 0;
    glGetTexParameteriv(GL_TEXTURE_RECTANGLE, GL_TEXTURE_WRAP_S, &s);
    glGetTexParameteriv(GL_TEXTURE_RECTANGLE, GL_TEXTURE_WRAP_T, &t);
    glGetTexParameteriv(GL_TEXTURE_RECTANGLE, GL_TEXTURE_MIN_FILTER, &minf);
    glGetTexParameteriv(GL_TEXTURE_RECTANGLE, GL_TEXTURE_MAG_FILTER, &magf);
    printf("%s wrap 0x%04x 0x%04x filters 0x%04x 0x%04x\n", label, s, t, minf, magf);
}

void draw(void)
{
    CoreOracle core;
    if (!coreOracleBegin(&core, 3, 3)) return;
    glClearColor(0.3f, 0.3f, 0.3f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    QuadMesh q = quadMesh();
    GLint v = 0;
    glGetIntegerv(GL_MAX_RECTANGLE_TEXTURE_SIZE, &v);
    printf("max rectangle size >= 1024: %d\n", v >= 1024);
    GLuint tex[2];
    glGenTextures(2, tex);
    glBindTexture(GL_TEXTURE_RECTANGLE, tex[0]);
    glGetIntegerv(GL_TEXTURE_BINDING_RECTANGLE, &v);
    printf("binding is tex[0]: %d\n", v == (GLint)tex[0]);
    printState("initial");
    GLubyte texels[5 * 3 * 4];
    for (int y = 0; y < 3; ++y)
        for (int x = 0; x < 5; ++x) {
            GLubyte *p = texels + 4 * (y * 5 + x);
            p[0] = (GLubyte)(x * 60);
            p[1] = (GLubyte)(y * 120);
            p[2] = (GLubyte)((x + y) % 2 ? 255 : 40);
            p[3] = 255;
        }
    glTexImage2D(GL_TEXTURE_RECTANGLE, 0, GL_RGBA8, 5, 3, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels);
    const GLubyte patch[4] = {255, 255, 255, 255};
    glTexSubImage2D(GL_TEXTURE_RECTANGLE, 0, 4, 2, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, patch);
    GLint w = 0, h = 0;
    glGetTexLevelParameteriv(GL_TEXTURE_RECTANGLE, 0, GL_TEXTURE_WIDTH, &w);
    glGetTexLevelParameteriv(GL_TEXTURE_RECTANGLE, 0, GL_TEXTURE_HEIGHT, &h);
    printf("level 0 %dx%d\n", w, h);
    oracleReportError("upload");

    GLuint ps = glslProgram("sample", kQuadVertex, kSample, NULL);
    glUniform1i(glGetUniformLocation(ps, "image"), 0);
    glTexParameteri(GL_TEXTURE_RECTANGLE, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_RECTANGLE, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    /* Texel coordinates -1 .. 6 across: beyond the edges CLAMP_TO_EDGE repeats the edge texels. */
    drawQuadUv(ps, -0.95f, 0.35f, -0.35f, 0.95f, 7.0f, 3.0f, -1.0f, 0.0f);
    glTexParameteri(GL_TEXTURE_RECTANGLE, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_RECTANGLE, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    drawQuadUv(ps, -0.3f, 0.35f, 0.3f, 0.95f, 5.0f, 3.0f, 0.0f, 0.0f);
    const GLfloat border[4] = {0.1f, 0.9f, 0.6f, 1.0f};
    glTexParameterfv(GL_TEXTURE_RECTANGLE, GL_TEXTURE_BORDER_COLOR, border);
    glTexParameteri(GL_TEXTURE_RECTANGLE, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_BORDER);
    glTexParameteri(GL_TEXTURE_RECTANGLE, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    drawQuadUv(ps, 0.35f, 0.35f, 0.95f, 0.95f, 9.0f, 3.0f, -2.0f, 0.0f);
    glTexParameteri(GL_TEXTURE_RECTANGLE, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);

    GLuint pf = glslProgram("fetch", kQuadVertex, kFetch, NULL);
    glUniform1i(glGetUniformLocation(pf, "image"), 0);
    drawQuad(pf, -0.95f, -0.3f, -0.35f, 0.3f);
    oracleReportError("draws");

    /* A depth rectangle compared with sampler2DRectShadow. */
    GLfloat depth[16];
    for (int i = 0; i < 16; ++i) depth[i] = (i % 4) < 2 ? 0.25f : 0.75f;
    glBindTexture(GL_TEXTURE_RECTANGLE, tex[1]);
    glTexImage2D(GL_TEXTURE_RECTANGLE, 0, GL_DEPTH_COMPONENT24, 4, 4, 0, GL_DEPTH_COMPONENT, GL_FLOAT, depth);
    glTexParameteri(GL_TEXTURE_RECTANGLE, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_RECTANGLE, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_RECTANGLE, GL_TEXTURE_COMPARE_MODE, GL_COMPARE_REF_TO_TEXTURE);
    glTexParameteri(GL_TEXTURE_RECTANGLE, GL_TEXTURE_COMPARE_FUNC, GL_LEQUAL);
    GLuint pd = glslProgram("shadow", kQuadVertex, kShadow, NULL);
    glUniform1i(glGetUniformLocation(pd, "depth"), 0);
    drawQuad(pd, -0.3f, -0.3f, 0.3f, 0.3f);
    oracleReportError("shadow");

    /* Errors: none changes the state. */
    glBindTexture(GL_TEXTURE_RECTANGLE, tex[0]);
    glTexParameteri(GL_TEXTURE_RECTANGLE, GL_TEXTURE_WRAP_S, GL_REPEAT);
    oracleReportError("wrap repeat");
    glTexParameteri(GL_TEXTURE_RECTANGLE, GL_TEXTURE_WRAP_T, GL_MIRRORED_REPEAT);
    oracleReportError("wrap mirrored");
    glTexParameteri(GL_TEXTURE_RECTANGLE, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
    oracleReportError("min mipmap");
    glTexParameteri(GL_TEXTURE_RECTANGLE, GL_TEXTURE_MIN_FILTER, GL_NEAREST_MIPMAP_NEAREST);
    oracleReportError("min mipmap nearest");
    glTexParameteri(GL_TEXTURE_RECTANGLE, GL_TEXTURE_BASE_LEVEL, 1);
    oracleReportError("base level 1");
    glTexImage2D(GL_TEXTURE_RECTANGLE, 1, GL_RGBA8, 2, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels);
    oracleReportError("level 1");
    glGenerateMipmap(GL_TEXTURE_RECTANGLE);
    oracleReportError("generate mipmap");
    glGetTexLevelParameteriv(GL_TEXTURE_RECTANGLE, 1, GL_TEXTURE_WIDTH, &w);
    oracleReportError("level parameter 1");
    printState("after errors");
    glTexParameteri(GL_TEXTURE_RECTANGLE, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_BORDER);
    oracleReportError("wrap border");
    printState("border");
    GLint immutable = -1;
    glTexStorage2D(GL_TEXTURE_RECTANGLE, 2, GL_RGBA8, 4, 4);
    oracleReportError("storage 2 levels");
    glBindTexture(GL_TEXTURE_RECTANGLE, tex[1]);
    glTexStorage2D(GL_TEXTURE_RECTANGLE, 1, GL_RGBA8, 4, 4);
    oracleReportError("storage after teximage");

    glDeleteTextures(2, tex);
    glGenTextures(1, tex);
    glBindTexture(GL_TEXTURE_RECTANGLE, tex[0]);
    glTexStorage2D(GL_TEXTURE_RECTANGLE, 1, GL_RGBA8, 6, 2);
    glGetTexParameteriv(GL_TEXTURE_RECTANGLE, GL_TEXTURE_IMMUTABLE_FORMAT, &immutable);
    glGetTexLevelParameteriv(GL_TEXTURE_RECTANGLE, 0, GL_TEXTURE_WIDTH, &w);
    printf("storage immutable %d width %d\n", immutable, w);
    oracleReportError("storage");
    glDeleteTextures(1, tex);
    glDeleteProgram(ps);
    glDeleteProgram(pf);
    glDeleteProgram(pd);
    glDeleteVertexArrays(1, &q.vao);
    glDeleteBuffers(1, &q.vbo);
    coreOracleEnd(&core);
}
