/* core_sampler_objects.c - GL 3.3 sampler objects in a core context: one mipmapped checker
 * texture bound to two units, each unit with its own sampler object (unit 0: NEAREST and
 * REPEAT, unit 1: LINEAR_MIPMAP_LINEAR and MIRRORED_REPEAT), both read by one shader at
 * coordinates beyond [0, 1]; then the unit-1 sampler is changed to CLAMP_TO_BORDER with a
 * border colour, and finally unbound, so the texture's own parameters (LINEAR, CLAMP_TO_EDGE)
 * apply again. Prints the sampler state read back and the texture's parameters, untouched by
 * the samplers. */
#include "core_texture_oracle.h"

static const char *kFragment =
    "#version 330 core\n"
    "in vec2 uv;\n"
    "uniform sampler2D a;\n"
    "uniform sampler2D b;\n"
    "uniform float pick;\n"
    "out vec4 colour;\n"
    "void main() { colour = mix(texture(a, uv), texture(b, uv), pick); }\n";

void draw(void)
{
    CoreOracle core;
    if (!coreOracleBegin(&core, 3, 3)) return;
    glClearColor(0.2f, 0.2f, 0.2f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    QuadMesh q = quadMesh();
    GLubyte checker[8 * 8 * 4];
    for (int y = 0; y < 8; ++y)
        for (int x = 0; x < 8; ++x) {
            GLubyte *t = checker + 4 * (y * 8 + x);
            const int on = ((x / 2) ^ (y / 2)) & 1;
            t[0] = on ? 230 : 30;
            t[1] = (GLubyte)(x * 32);
            t[2] = on ? 40 : 200;
            t[3] = 255;
        }
    GLuint tex;
    glGenTextures(1, &tex);
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D, tex);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, 8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, checker);
    glGenerateMipmap(GL_TEXTURE_2D);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    glActiveTexture(GL_TEXTURE1);
    glBindTexture(GL_TEXTURE_2D, tex);

    GLuint s[2];
    glGenSamplers(2, s);
    glSamplerParameteri(s[0], GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glSamplerParameteri(s[0], GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glSamplerParameteri(s[0], GL_TEXTURE_WRAP_S, GL_REPEAT);
    glSamplerParameteri(s[0], GL_TEXTURE_WRAP_T, GL_REPEAT);
    glSamplerParameteri(s[1], GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
    glSamplerParameteri(s[1], GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glSamplerParameteri(s[1], GL_TEXTURE_WRAP_S, GL_MIRRORED_REPEAT);
    glSamplerParameteri(s[1], GL_TEXTURE_WRAP_T, GL_MIRRORED_REPEAT);
    glBindSampler(0, s[0]);
    glBindSampler(1, s[1]);

    GLuint p = glslProgram("samplers", kQuadVertex, kFragment, NULL);
    glUniform1i(glGetUniformLocation(p, "a"), 0);
    glUniform1i(glGetUniformLocation(p, "b"), 1);
    GLint pick = glGetUniformLocation(p, "pick");
    glUniform1f(pick, 0.0f);
    drawQuadUv(p, -0.95f, 0.05f, -0.05f, 0.95f, 3.0f, 3.0f, -1.0f, -1.0f);
    glUniform1f(pick, 1.0f);
    drawQuadUv(p, 0.05f, 0.05f, 0.95f, 0.95f, 6.0f, 6.0f, -2.0f, -2.0f);

    glSamplerParameteri(s[1], GL_TEXTURE_WRAP_S, GL_CLAMP_TO_BORDER);
    glSamplerParameteri(s[1], GL_TEXTURE_WRAP_T, GL_CLAMP_TO_BORDER);
    const GLfloat border[4] = {0.9f, 0.8f, 0.1f, 1.0f};
    glSamplerParameterfv(s[1], GL_TEXTURE_BORDER_COLOR, border);
    glSamplerParameteri(s[1], GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    drawQuadUv(p, -0.95f, -0.95f, -0.05f, -0.05f, 2.0f, 2.0f, -0.5f, -0.5f);
    glBindSampler(1, 0);
    drawQuadUv(p, 0.05f, -0.95f, 0.95f, -0.05f, 2.0f, 2.0f, -0.5f, -0.5f);

    GLint v[4] = {0};
    glGetSamplerParameteriv(s[1], GL_TEXTURE_WRAP_S, &v[0]);
    glGetSamplerParameteriv(s[1], GL_TEXTURE_MIN_FILTER, &v[1]);
    glGetSamplerParameteriv(s[0], GL_TEXTURE_WRAP_T, &v[2]);
    glGetSamplerParameteriv(s[0], GL_TEXTURE_MAG_FILTER, &v[3]);
    printf("samplers 0x%04x 0x%04x 0x%04x 0x%04x\n", v[0], v[1], v[2], v[3]);
    glActiveTexture(GL_TEXTURE0);
    glGetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, &v[0]);
    glGetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, &v[1]);
    printf("texture 0x%04x 0x%04x\n", v[0], v[1]);
    GLint bound = -1;
    glGetIntegerv(GL_SAMPLER_BINDING, &bound);
    printf("unit0-binding-is-s0 %d\n", bound == (GLint)s[0]);
    GLint borderI[4] = {0};
    glGetSamplerParameteriv(s[1], GL_TEXTURE_BORDER_COLOR, borderI);
    printf("border-as-int-nonzero %d %d\n", borderI[0] > 0, borderI[3] > 0);
    oracleReportError("samplers");
    glDeleteSamplers(2, s);
    glDeleteTextures(1, &tex);
    glDeleteProgram(p);
    glDeleteVertexArrays(1, &q.vao);
    glDeleteBuffers(1, &q.vbo);
    coreOracleEnd(&core);
}
