/* core_texture_float_target.c - an RGBA16F texture as a colour attachment (compatibility
 * context, EXT_framebuffer_object names): a GLSL pass writes values outside [0, 1] (GL 3.0:
 * float colour buffers are not clamped), glReadPixels(GL_FLOAT) reads them back exactly (values
 * chosen to be exact halves), and a second pass samples the float texture into the window,
 * scaled into view. Also glGenerateMipmap on the rendered float texture. */
#include "glsl_oracle.h"

static const char *kVertex =
    "#version 120\n"
    "void main() { gl_TexCoord[0] = gl_MultiTexCoord0; gl_Position = ftransform(); }\n";
static const char *kWrite =
    "#version 120\n"
    "uniform vec4 value;\n"
    "void main() { gl_FragColor = value * (1.0 + step(0.5, gl_TexCoord[0].x)); }\n";
static const char *kShow =
    "#version 130\n"
    "uniform sampler2D image;\n"
    "uniform float lod;\n"
    "void main() { gl_FragColor = textureLod(image, gl_TexCoord[0].xy, lod) * vec4(0.125, 0.125, 0.125, 0.0) + vec4(0.5, 0.5, 0.5, 1.0); }\n";

static void quad(float x0, float y0, float x1, float y1)
{
    glBegin(GL_QUADS);
    glTexCoord2f(0, 0); glVertex2f(x0, y0);
    glTexCoord2f(1, 0); glVertex2f(x1, y0);
    glTexCoord2f(1, 1); glVertex2f(x1, y1);
    glTexCoord2f(0, 1); glVertex2f(x0, y1);
    glEnd();
}

void draw(void)
{
    glClearColor(0.1f, 0.1f, 0.15f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    GLuint tex, fbo;
    glGenTextures(1, &tex);
    glBindTexture(GL_TEXTURE_2D, tex);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA16F, 16, 16, 0, GL_RGBA, GL_FLOAT, NULL);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST_MIPMAP_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glGenFramebuffersEXT(1, &fbo);
    glBindFramebufferEXT(GL_FRAMEBUFFER_EXT, fbo);
    glFramebufferTexture2DEXT(GL_FRAMEBUFFER_EXT, GL_COLOR_ATTACHMENT0_EXT, GL_TEXTURE_2D, tex, 0);
    printf("fbo-status 0x%04x\n", glCheckFramebufferStatusEXT(GL_FRAMEBUFFER_EXT));
    glViewport(0, 0, 16, 16);
    glClearColor(0.25f, 0.5f, 0.75f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);

    GLuint write = glslProgram("write", kVertex, kWrite, NULL);
    glUniform4f(glGetUniformLocation(write, "value"), 2.5f, -1.0f, 0.375f, 1000.0f);
    quad(-1.0f, -1.0f, 1.0f, 1.0f);
    GLfloat px[4 * 16] = {0};
    glReadPixels(0, 8, 16, 1, GL_RGBA, GL_FLOAT, px);
    printf("left %g %g %g %g\n", px[0], px[1], px[2], px[3]);
    printf("right %g %g %g %g\n", px[60], px[61], px[62], px[63]);
    GLubyte bytes[4] = {0};
    glReadPixels(0, 8, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, bytes);
    printf("left as bytes %d %d %d %d\n", bytes[0], bytes[1], bytes[2], bytes[3]);
    oracleReportError("render");

    glBindFramebufferEXT(GL_FRAMEBUFFER_EXT, 0);
    glViewport(0, 0, kOracleWidth, kOracleHeight);
    glGenerateMipmap(GL_TEXTURE_2D);
    GLfloat level2[4 * 16] = {0};
    glGetTexImage(GL_TEXTURE_2D, 2, GL_RGBA, GL_FLOAT, level2);
    printf("level2 texel0 %g %g %g %g texel3 %g %g %g %g\n", level2[0], level2[1], level2[2], level2[3], level2[12], level2[13],
           level2[14], level2[15]);
    GLint w = 0;
    glGetTexLevelParameteriv(GL_TEXTURE_2D, 4, GL_TEXTURE_WIDTH, &w);
    printf("level4 width %d\n", w);

    GLuint show = glslProgram("show", kVertex, kShow, NULL);
    glUniform1i(glGetUniformLocation(show, "image"), 0);
    glUniform1f(glGetUniformLocation(show, "lod"), 0.0f);
    quad(-0.9f, -0.9f, -0.1f, 0.9f);
    glUniform1f(glGetUniformLocation(show, "lod"), 3.0f);
    quad(0.1f, -0.9f, 0.9f, 0.9f);
    oracleReportError("show");
    glUseProgram(0);
    glDeleteProgram(write);
    glDeleteProgram(show);
    glDeleteFramebuffersEXT(1, &fbo);
    glDeleteTextures(1, &tex);
}
