/* texenv_combine_zero_one.c - GL_ZERO and GL_ONE as GL_COMBINE sources (ATI_texture_env_combine3,
 * which Mesa accepts on every driver): constant 0 / 1 arguments with every operand (so
 * ONE_MINUS_SRC_COLOR of GL_ZERO is 1), in RGB and alpha, through INTERPOLATE, MODULATE, ADD and
 * REPLACE, blended so the alpha results show; the queries return the sources set. */
#include "oracle.h"

static void quad(float x0, float y0)
{
    glBegin(GL_QUADS);
    /* Affine colours: the result does not depend on the quad's split diagonal. */
    glColor4f(0.9f, 0.3f, 0.2f, 1.0f); glTexCoord2f(0.0f, 0.0f); glVertex2f(x0, y0);
    glColor4f(0.3f, 0.9f, 0.3f, 0.4f); glTexCoord2f(1.0f, 0.0f); glVertex2f(x0 + 1.15f, y0);
    glColor4f(0.2f, 0.6f, 0.9f, 0.4f); glTexCoord2f(1.0f, 1.0f); glVertex2f(x0 + 1.15f, y0 + 1.6f);
    glColor4f(0.8f, 0.0f, 0.8f, 1.0f); glTexCoord2f(0.0f, 1.0f); glVertex2f(x0, y0 + 1.6f);
    glEnd();
}

static void sources(GLenum rgb0, GLenum rgb1, GLenum rgb2, GLenum alpha0, GLenum alpha1, GLenum alpha2)
{
    glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE0_RGB, rgb0);
    glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE1_RGB, rgb1);
    glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE2_RGB, rgb2);
    glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE0_ALPHA, alpha0);
    glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE1_ALPHA, alpha1);
    glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE2_ALPHA, alpha2);
}

static void operands(GLenum rgb0, GLenum rgb1, GLenum rgb2, GLenum alpha0, GLenum alpha1, GLenum alpha2)
{
    glTexEnvi(GL_TEXTURE_ENV, GL_OPERAND0_RGB, rgb0);
    glTexEnvi(GL_TEXTURE_ENV, GL_OPERAND1_RGB, rgb1);
    glTexEnvi(GL_TEXTURE_ENV, GL_OPERAND2_RGB, rgb2);
    glTexEnvi(GL_TEXTURE_ENV, GL_OPERAND0_ALPHA, alpha0);
    glTexEnvi(GL_TEXTURE_ENV, GL_OPERAND1_ALPHA, alpha1);
    glTexEnvi(GL_TEXTURE_ENV, GL_OPERAND2_ALPHA, alpha2);
}

void draw(void)
{
    glClearColor(0.1f, 0.1f, 0.3f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0.0, 4.0, 0.0, 3.5, -1.0, 1.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    static GLubyte texels[16][16][4];
    for (int y = 0; y < 16; ++y)
        for (int x = 0; x < 16; ++x) {
            texels[y][x][0] = (GLubyte)(x * 16);
            texels[y][x][1] = (GLubyte)(y * 16);
            texels[y][x][2] = (GLubyte)(((x >> 2) + (y >> 2)) & 1 ? 230 : 30);
            texels[y][x][3] = (GLubyte)(((x >> 2) + (y >> 2)) & 1 ? 255 : 60);
        }
    GLuint texture;
    glGenTextures(1, &texture);
    glBindTexture(GL_TEXTURE_2D, texture);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 16, 16, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glEnable(GL_TEXTURE_2D);
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_COMBINE);

    /* Texture interpolated with white by the primary colour; alpha: texture alpha * 1. */
    glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_RGB, GL_INTERPOLATE);
    glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_ALPHA, GL_MODULATE);
    sources(GL_TEXTURE, GL_ONE, GL_PRIMARY_COLOR, GL_TEXTURE, GL_ONE, GL_ZERO);
    operands(GL_SRC_COLOR, GL_SRC_COLOR, GL_SRC_COLOR, GL_SRC_ALPHA, GL_SRC_ALPHA, GL_SRC_ALPHA);
    oracleReportError("interpolate-one");
    quad(0.1f, 1.8f);

    /* Primary colour times (1 - 0) = the primary colour; alpha 1 - 0 = opaque. */
    glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_RGB, GL_MODULATE);
    glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_ALPHA, GL_REPLACE);
    sources(GL_PRIMARY_COLOR, GL_ZERO, GL_ZERO, GL_ZERO, GL_ZERO, GL_ZERO);
    operands(GL_SRC_COLOR, GL_ONE_MINUS_SRC_COLOR, GL_SRC_COLOR, GL_ONE_MINUS_SRC_ALPHA, GL_SRC_ALPHA, GL_SRC_ALPHA);
    oracleReportError("modulate-one-minus-zero");
    quad(1.4f, 1.8f);

    /* Texture + 0 with alpha (1 - texture alpha) * 1 from ONE with ONE_MINUS_SRC_ALPHA of texture. */
    glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_RGB, GL_ADD);
    glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_ALPHA, GL_MODULATE);
    sources(GL_TEXTURE, GL_ZERO, GL_ZERO, GL_TEXTURE, GL_ONE, GL_ZERO);
    operands(GL_SRC_COLOR, GL_SRC_COLOR, GL_SRC_COLOR, GL_ONE_MINUS_SRC_ALPHA, GL_SRC_ALPHA, GL_SRC_ALPHA);
    oracleReportError("add-zero");
    quad(2.7f, 1.8f);

    /* REPLACE by one in RGB, by the primary alpha in alpha: white with the vertex alphas. */
    glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_RGB, GL_REPLACE);
    glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_ALPHA, GL_REPLACE);
    sources(GL_ONE, GL_ZERO, GL_ZERO, GL_PRIMARY_COLOR, GL_ZERO, GL_ZERO);
    operands(GL_SRC_COLOR, GL_SRC_COLOR, GL_SRC_COLOR, GL_SRC_ALPHA, GL_SRC_ALPHA, GL_SRC_ALPHA);
    oracleReportError("replace-one");
    quad(0.1f, 0.1f);

    /* Interpolate 0 and the texture by (1 - primary): a darkened texture; alpha by ONE's alpha. */
    glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_RGB, GL_INTERPOLATE);
    glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_ALPHA, GL_REPLACE);
    sources(GL_ZERO, GL_TEXTURE, GL_PRIMARY_COLOR, GL_ONE, GL_ZERO, GL_ZERO);
    operands(GL_SRC_COLOR, GL_SRC_COLOR, GL_ONE_MINUS_SRC_COLOR, GL_SRC_ALPHA, GL_SRC_ALPHA, GL_SRC_ALPHA);
    oracleReportError("interpolate-zero");
    quad(1.4f, 0.1f);

    /* ONE_MINUS_SRC_ALPHA of zero as a colour operand is white: 1 - texture; alpha 0 + primary. */
    glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_RGB, GL_SUBTRACT);
    glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_ALPHA, GL_ADD);
    sources(GL_ZERO, GL_TEXTURE, GL_ZERO, GL_ZERO, GL_PRIMARY_COLOR, GL_ZERO);
    operands(GL_ONE_MINUS_SRC_ALPHA, GL_SRC_COLOR, GL_SRC_COLOR, GL_SRC_ALPHA, GL_SRC_ALPHA, GL_SRC_ALPHA);
    oracleReportError("subtract-from-one-minus-zero-alpha");
    quad(2.7f, 0.1f);

    GLint source = 0;
    glGetTexEnviv(GL_TEXTURE_ENV, GL_SOURCE0_RGB, &source);
    printf("source0-rgb 0x%04X\n", source);
    glGetTexEnviv(GL_TEXTURE_ENV, GL_SOURCE0_ALPHA, &source);
    printf("source0-alpha 0x%04X\n", source);
    glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE0_RGB, GL_SRC_COLOR);
    oracleReportError("source-operand-enum");
    glDisable(GL_TEXTURE_2D);
    glDeleteTextures(1, &texture);
}
