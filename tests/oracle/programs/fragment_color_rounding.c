/* fragment_color_rounding.c - fragment colours exactly halfway between two 8-bit levels,
 * (k + 0.5) / 255 for every k, drawn as flat points (glColor, no lighting, no blending) and by
 * a quad of constant colour, read back with glReadPixels and printed. The float-to-fixed
 * conversion of the framebuffer write (section 2.14.9) rounds to nearest; on ties Mesa's
 * llvmpipe rounds to even, which glint matches (the same rule as clear_color_rounding). */
#include "oracle.h"

void draw(void)
{
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, kOracleWidth, 0, kOracleHeight, -1, 1);
    glBegin(GL_POINTS);
    for (int k = 0; k < 255; ++k) {
        glColor4f((k + 0.5f) / 255.0f, (k + 0.25f) / 255.0f, (k + 0.75f) / 255.0f, k / 255.0f);
        glVertex2f((k % 150) + 0.5f, (k / 150) + 0.5f);
    }
    glEnd();
    glColor4f(0.3f, 0.7f, 0.1f, 0.9f); /* 76.5, 178.5, 25.5, 229.5 */
    glRecti(10, 20, 150, 110);
    glFinish();
    GLubyte row[2][150 * 4];
    glReadPixels(0, 0, 150, 2, GL_RGBA, GL_UNSIGNED_BYTE, row);
    for (int k = 0; k < 255; ++k) {
        const GLubyte *p = &row[k / 150][(k % 150) * 4];
        printf("%s%d,%d,%d,%d", k % 15 ? " " : (k ? "\npoints " : "points "), p[0], p[1], p[2], p[3]);
    }
    GLubyte q[4];
    glReadPixels(80, 60, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, q);
    printf("\nquad %d %d %d %d\n", q[0], q[1], q[2], q[3]);
}
