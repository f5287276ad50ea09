/* state_get_default.c - every GL 1.5 state-table entry in the initial state, read through
 * glGetIntegerv/Floatv/Doublev/Booleanv (and the per-object queries, see state_dump.h), plus the
 * implementation limits and framebuffer depths of the oracle's RGBA/24/8/16 context.  stdout is
 * compared line by line with Mesa's; the picture is a quad drawn with the default state (white). */
#include "state_dump.h"

void draw(void)
{
    stateTable("limit", kLimitPnames, sizeof kLimitPnames / sizeof kLimitPnames[0]);
    stateAll("default", NULL);
    stateTexture("default", GL_TEXTURE_1D, "tex1d", GL_TEXTURE_1D, 1, 1);
    stateTexture("default", GL_TEXTURE_2D, "tex2d", GL_TEXTURE_2D, 1, 1);
    stateTexture("default", GL_TEXTURE_3D, "tex3d", GL_TEXTURE_3D, 1, 1);
    stateTexture("default", GL_TEXTURE_CUBE_MAP, "cube", GL_TEXTURE_CUBE_MAP_POSITIVE_X, 1, 1);

    glClearColor(0.1f, 0.2f, 0.3f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glBegin(GL_TRIANGLES);
    glVertex2f(-0.8f, -0.7f);
    glVertex2f(0.7f, -0.6f);
    glVertex2f(0.1f, 0.8f);
    glEnd();
}
