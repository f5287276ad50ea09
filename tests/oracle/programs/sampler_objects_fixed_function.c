/* sampler_objects_fixed_function.c - GL 3.3 sampler objects and texture swizzle under fixed-
 * function texturing (compatibility context): one checker texture (LINEAR, CLAMP_TO_EDGE) drawn
 * on two units' quads, unit 1 with a sampler object bound (NEAREST, REPEAT) that overrides the
 * texture's own state; then an R8 texture shown through a (R, R, R, 1) swizzle with GL_MODULATE,
 * and an RG8 texture with GL_REPLACE. */
#include "oracle.h"

static void quad(float x0, float y0, float x1, float y1, float t0, float t1)
{
    glBegin(GL_QUADS);
    glTexCoord2f(t0, t0); glVertex2f(x0, y0);
    glTexCoord2f(t1, t0); glVertex2f(x1, y0);
    glTexCoord2f(t1, t1); glVertex2f(x1, y1);
    glTexCoord2f(t0, t1); glVertex2f(x0, y1);
    glEnd();
}

void draw(void)
{
    glClearColor(0.25f, 0.25f, 0.3f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    GLubyte checker[4 * 4 * 4];
    for (int i = 0; i < 16; ++i) {
        const int on = ((i % 4) ^ (i / 4)) & 1;
        checker[4 * i] = on ? 240 : 20;
        checker[4 * i + 1] = (GLubyte)(i * 16);
        checker[4 * i + 2] = on ? 30 : 220;
        checker[4 * i + 3] = 255;
    }
    GLuint tex[3];
    glGenTextures(3, tex);
    glBindTexture(GL_TEXTURE_2D, tex[0]);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, checker);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    glEnable(GL_TEXTURE_2D);
    quad(-0.95f, 0.05f, -0.05f, 0.95f, -1.0f, 2.0f);

    GLuint s;
    glGenSamplers(1, &s);
    glSamplerParameteri(s, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glSamplerParameteri(s, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glSamplerParameteri(s, GL_TEXTURE_WRAP_S, GL_REPEAT);
    glSamplerParameteri(s, GL_TEXTURE_WRAP_T, GL_MIRRORED_REPEAT);
    glBindSampler(0, s);
    quad(0.05f, 0.05f, 0.95f, 0.95f, -1.0f, 2.0f);
    glBindSampler(0, 0);
    GLint wrap = 0;
    glGetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, &wrap);
    printf("texture-wrap-unchanged %d\n", wrap == GL_CLAMP_TO_EDGE);

    GLubyte ramp[4] = {0, 85, 170, 255};
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glBindTexture(GL_TEXTURE_2D, tex[1]);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_R8, 2, 2, 0, GL_RED, GL_UNSIGNED_BYTE, ramp);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    const GLint grey[4] = {GL_RED, GL_RED, GL_RED, GL_ONE};
    glTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_SWIZZLE_RGBA, grey);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    glColor3f(1.0f, 0.8f, 0.6f);
    quad(-0.95f, -0.95f, -0.05f, -0.05f, 0.0f, 1.0f);

    GLubyte rg[8] = {255, 0, 0, 255, 128, 128, 60, 200};
    glBindTexture(GL_TEXTURE_2D, tex[2]);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RG8, 2, 2, 0, GL_RG, GL_UNSIGNED_BYTE, rg);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    quad(0.05f, -0.95f, 0.95f, -0.05f, 0.0f, 1.0f);
    glDisable(GL_TEXTURE_2D);
    oracleReportError("fixed-function");
    glDeleteSamplers(1, &s);
    glDeleteTextures(3, tex);
}
