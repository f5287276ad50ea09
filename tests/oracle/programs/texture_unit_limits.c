/* texture_unit_limits.c - texture units at and beyond the eight coordinate sets: glMultiTexCoord
 * with GL_TEXTURE8 + i raises no error and sets unit i (as Mesa: the unit is the low three bits;
 * ARB_multitexture lists no error for it), glClientActiveTexture(GL_TEXTURE8) is INVALID_ENUM,
 * and all eight units texture a strip with their own coordinates.  (glActiveTexture of
 * GL_TEXTURE8 and above is left out: Mesa accepts it up to its 192 image units, glint has 8 and
 * answers INVALID_ENUM; see the README's GL features.) */
#include "oracle.h"

void draw(void)
{
    glClearColor(0.1f, 0.1f, 0.1f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glGetError();
    glMultiTexCoord2f(GL_TEXTURE9, 0.5f, 0.25f);
    oracleReportError("multitexcoord-texture9");
    glActiveTexture(GL_TEXTURE1);
    GLfloat t[4];
    glGetFloatv(GL_CURRENT_TEXTURE_COORDS, t);
    printf("unit1-coords x1000 %d %d\n", (int)(t[0] * 1000.0f), (int)(t[1] * 1000.0f));
    glActiveTexture(GL_TEXTURE0);
    glClientActiveTexture(GL_TEXTURE8);
    oracleReportError("client-active-texture8");
    glActiveTexture(GL_TEXTURE7);
    oracleReportError("active-texture7");
    GLint unit = -1;
    glGetIntegerv(GL_ACTIVE_TEXTURE, &unit);
    printf("active %d\n", unit - GL_TEXTURE0);

    /* Eight units, each a 2x1 texture of its own colour pair, added together across strips. */
    GLuint tex[8];
    glGenTextures(8, tex);
    for (int u = 0; u < 8; ++u) {
        GLubyte texels[8] = {(GLubyte)(u & 1 ? 60 : 0), (GLubyte)(u & 2 ? 60 : 0), (GLubyte)(u & 4 ? 60 : 0), 255,
                             (GLubyte)(u * 8), 20, (GLubyte)(60 - u * 6), 255};
        glActiveTexture(GL_TEXTURE0 + u);
        glBindTexture(GL_TEXTURE_2D, tex[u]);
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 2, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
        glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, u == 0 ? GL_REPLACE : GL_ADD);
        glEnable(GL_TEXTURE_2D);
    }
    glBegin(GL_TRIANGLE_STRIP);
    for (int k = 0; k <= 8; ++k) {
        float x = -0.9f + 0.2f * (float)k + 0.013f;
        for (int u = 0; u < 8; ++u)
            glMultiTexCoord2f(GL_TEXTURE8 + u, (float)k * 0.11f + 0.07f * (float)u + 0.02f, 0.5f);
        glVertex2f(x, -0.7f);
        glVertex2f(x, 0.75f);
    }
    glEnd();
    for (int u = 0; u < 8; ++u) {
        glActiveTexture(GL_TEXTURE0 + u);
        glDisable(GL_TEXTURE_2D);
    }
    glActiveTexture(GL_TEXTURE0);
}
