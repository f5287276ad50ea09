/* tex_border_stripped.c - textures specified with a one-texel border (glTexImage1D/2D with
 * border 1), as old programs wrote them for seamless tiling.  Mesa's gallium state tracker strips
 * the border at upload and so does glint: the level reads back as the inner image (width and
 * height without the border, GL_TEXTURE_BORDER 0), glTexSubImage offsets start at 0 (an offset of
 * -1 is INVALID_VALUE), and GL_CLAMP / GL_CLAMP_TO_BORDER blend with the border colour, not the
 * border texels.  Drawn: a 2D texture under CLAMP with linear filtering, the same under
 * CLAMP_TO_BORDER, and a 1D ramp with a border. */
#include "oracle.h"

static void quad(float x0, float y0, float x1, float y1)
{
    glBegin(GL_TRIANGLES);
    glTexCoord2f(-0.3f, -0.2f); glVertex2f(x0, y0);
    glTexCoord2f(1.2f, -0.2f); glVertex2f(x1, y0);
    glTexCoord2f(1.2f, 1.3f); glVertex2f(x1, y1);
    glTexCoord2f(-0.3f, -0.2f); glVertex2f(x0, y0);
    glTexCoord2f(1.2f, 1.3f); glVertex2f(x1, y1);
    glTexCoord2f(-0.3f, 1.3f); glVertex2f(x0, y1);
    glEnd();
}

void draw(void)
{
    static GLubyte image[10 * 10 * 4];
    for (int y = 0; y < 10; ++y)
        for (int x = 0; x < 10; ++x) {
            GLubyte *p = image + (y * 10 + x) * 4;
            int border = x == 0 || y == 0 || x == 9 || y == 9;
            p[0] = border ? 255 : (GLubyte)(30 + x * 25);
            p[1] = border ? 0 : (GLubyte)(30 + y * 25);
            p[2] = border ? 255 : 120;
            p[3] = 255;
        }
    glClearColor(0.15f, 0.15f, 0.15f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0.0, 160.0, 0.0, 120.0, -1.0, 1.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();

    GLuint tex[3];
    glGenTextures(3, tex);
    glBindTexture(GL_TEXTURE_2D, tex[0]);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 10, 10, 1, GL_RGBA, GL_UNSIGNED_BYTE, image);
    oracleReportError("teximage-border");
    GLint v = -1;
    glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_WIDTH, &v);
    printf("width %d\n", v);
    glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_HEIGHT, &v);
    printf("height %d\n", v);
    glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_BORDER, &v);
    printf("border %d\n", v);
    GLubyte white[4] = {255, 255, 255, 255};
    glTexSubImage2D(GL_TEXTURE_2D, 0, -1, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, white);
    oracleReportError("subimage-offset-minus-1");
    glTexSubImage2D(GL_TEXTURE_2D, 0, 7, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, white);
    oracleReportError("subimage-offset-7");
    glTexSubImage2D(GL_TEXTURE_2D, 0, 8, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, white);
    oracleReportError("subimage-offset-8");
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP);
    GLfloat borderColor[4] = {0.1f, 0.3f, 0.9f, 1.0f};
    glTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, borderColor);
    glEnable(GL_TEXTURE_2D);
    quad(6.3f, 40.2f, 76.1f, 114.4f);

    glBindTexture(GL_TEXTURE_2D, tex[1]);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 10, 10, 1, GL_RGBA, GL_UNSIGNED_BYTE, image);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_BORDER);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_BORDER);
    glTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, borderColor);
    quad(84.2f, 40.2f, 154.3f, 114.4f);
    glDisable(GL_TEXTURE_2D);

    GLubyte ramp[18 * 4];
    for (int x = 0; x < 18; ++x) {
        ramp[x * 4 + 0] = (GLubyte)(x * 14);
        ramp[x * 4 + 1] = (GLubyte)(255 - x * 14);
        ramp[x * 4 + 2] = x == 0 || x == 17 ? 255 : 40;
        ramp[x * 4 + 3] = 255;
    }
    glBindTexture(GL_TEXTURE_1D, tex[2]);
    glTexImage1D(GL_TEXTURE_1D, 0, GL_RGBA, 18, 1, GL_RGBA, GL_UNSIGNED_BYTE, ramp);
    glGetTexLevelParameteriv(GL_TEXTURE_1D, 0, GL_TEXTURE_WIDTH, &v);
    printf("width-1d %d\n", v);
    glGetTexLevelParameteriv(GL_TEXTURE_1D, 0, GL_TEXTURE_BORDER, &v);
    printf("border-1d %d\n", v);
    glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glEnable(GL_TEXTURE_1D);
    glBegin(GL_TRIANGLE_STRIP);
    glTexCoord1f(-0.1f); glVertex2f(6.4f, 6.3f);
    glTexCoord1f(-0.1f); glVertex2f(6.4f, 32.2f);
    glTexCoord1f(1.1f); glVertex2f(154.1f, 6.3f);
    glTexCoord1f(1.1f); glVertex2f(154.1f, 32.2f);
    glEnd();
    glDisable(GL_TEXTURE_1D);
}
