/* clear_color_rounding.c - glClearColor values exactly halfway between two 8-bit levels
 * (k + 0.5) / 255, cleared in scissored vertical stripes, read back with glReadPixels and
 * printed: the GL's float-to-fixed conversion (section 2.14.9) rounds to nearest, and on ties
 * Mesa's llvmpipe rounds to even, which glint matches.  Values off the ties are included. */
#include "oracle.h"

void draw(void)
{
    static const float kLevels[] = {0.5f, 1.5f, 2.5f, 25.5f, 38.5f, 76.5f, 127.5f, 178.5f, 229.5f, 254.5f,
                                    51.0f, 153.0f, 100.2f, 200.7f, 12.49f, 12.51f};
    const int n = (int)(sizeof kLevels / sizeof kLevels[0]);
    glEnable(GL_SCISSOR_TEST);
    for (int i = 0; i < n; ++i) {
        float v = kLevels[i] / 255.0f;
        glScissor(i * 10, 0, 10, kOracleHeight);
        glClearColor(v, 1.0f - v, i % 2 ? v : 0.5f, 1.0f - 0.5f * v);
        glClear(GL_COLOR_BUFFER_BIT);
        GLubyte p[4];
        glReadPixels(i * 10 + 5, 60, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, p);
        printf("level %.2f -> %d %d %d %d\n", kLevels[i], p[0], p[1], p[2], p[3]);
    }
    glDisable(GL_SCISSOR_TEST);
}
