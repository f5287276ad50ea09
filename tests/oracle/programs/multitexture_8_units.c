/* multitexture_8_units.c - all eight texture units of Mesa's GL_MAX_TEXTURE_UNITS at once: each
 * unit has its own 2x2 texture, texture coordinates (glMultiTexCoord and a client array per unit
 * through glClientActiveTexture), texture matrix and environment (MODULATE, ADD, DECAL, BLEND,
 * COMBINE reading GL_TEXTURE7 by crossbar), so a missing or mis-numbered unit changes the
 * colours; the state of unit 7 reads back, and glClientActiveTexture(GL_TEXTURE8) is INVALID_ENUM.
 * (Not glActiveTexture(GL_TEXTURE8): Mesa has more image units than coordinate sets, glint as
 * many; nor glMultiTexCoord(GL_TEXTURE8), which Mesa applies to unit 8 & 7 = 0 without error.) */
#include "oracle.h"

static GLuint makeTexture(int unit)
{
    GLubyte texels[2][2][4];
    for (int y = 0; y < 2; ++y)
        for (int x = 0; x < 2; ++x) {
            int k = unit * 4 + y * 2 + x;
            texels[y][x][0] = (GLubyte)(140 + ((k * 37) % 116));
            texels[y][x][1] = (GLubyte)(140 + ((k * 53) % 116));
            texels[y][x][2] = (GLubyte)(140 + ((k * 71) % 116));
            texels[y][x][3] = (GLubyte)(120 + ((k * 29) % 136));
        }
    GLuint t;
    glGenTextures(1, &t);
    glBindTexture(GL_TEXTURE_2D, t);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 2, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    return t;
}

void draw(void)
{
    glClearColor(0.05f, 0.05f, 0.1f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    oracleReportInteger("max-texture-units", GL_MAX_TEXTURE_UNITS, 1);
    GLuint textures[8];
    const GLenum modes[8] = {GL_MODULATE, GL_MODULATE, GL_ADD, GL_MODULATE, GL_DECAL, GL_BLEND, GL_MODULATE, GL_COMBINE};
    for (int u = 0; u < 8; ++u) {
        glActiveTexture(GL_TEXTURE0 + u);
        textures[u] = makeTexture(u);
        glEnable(GL_TEXTURE_2D);
        glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, modes[u]);
        glMatrixMode(GL_TEXTURE);
        glLoadIdentity();
        glTranslatef(0.1f * u, 0.0f, 0.0f);
        glScalef(1.0f + 0.25f * u, 1.0f, 1.0f);
    }
    glMatrixMode(GL_MODELVIEW);
    /* Unit 2 adds a dim texture (keep it from saturating); unit 5 blends towards its colour. */
    glActiveTexture(GL_TEXTURE5);
    const GLfloat envColor[4] = {0.2f, 0.5f, 0.9f, 1.0f};
    glTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, envColor);
    /* Unit 7: the previous result modulated by unit 7's texture read through GL_TEXTURE7 and by
     * unit 0's through the crossbar. */
    glActiveTexture(GL_TEXTURE7);
    glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_RGB, GL_MODULATE);
    glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE0_RGB, GL_PREVIOUS);
    glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE1_RGB, GL_TEXTURE0);
    glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_ALPHA, GL_REPLACE);
    glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE0_ALPHA, GL_TEXTURE7);
    oracleReportError("setup");

    /* Left: immediate mode with glMultiTexCoord for every unit. */
    glBegin(GL_QUADS);
    const float corners[4][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
    for (int i = 0; i < 4; ++i) {
        glColor3f(1.0f, 1.0f, 1.0f);
        for (int u = 0; u < 8; ++u) glMultiTexCoord2f(GL_TEXTURE0 + u, corners[i][0], corners[i][1]);
        glVertex2f(-0.95f + 0.9f * corners[i][0], -0.9f + 1.8f * corners[i][1]);
    }
    glEnd();

    /* Right: client arrays for every unit (unit u's coordinates flipped when u is odd). */
    static GLfloat coords[8][4][2];
    for (int u = 0; u < 8; ++u)
        for (int i = 0; i < 4; ++i) {
            coords[u][i][0] = (u & 1) ? 1.0f - corners[i][0] : corners[i][0];
            coords[u][i][1] = corners[i][1];
        }
    const GLfloat positions[4][2] = {{0.05f, -0.9f}, {0.95f, -0.9f}, {0.95f, 0.9f}, {0.05f, 0.9f}};
    glEnableClientState(GL_VERTEX_ARRAY);
    glVertexPointer(2, GL_FLOAT, 0, positions);
    for (int u = 0; u < 8; ++u) {
        glClientActiveTexture(GL_TEXTURE0 + u);
        glEnableClientState(GL_TEXTURE_COORD_ARRAY);
        glTexCoordPointer(2, GL_FLOAT, 0, coords[u]);
    }
    glDrawArrays(GL_QUADS, 0, 4);
    oracleReportError("drawn");

    glActiveTexture(GL_TEXTURE7);
    oracleReportInteger("active-texture", GL_ACTIVE_TEXTURE, 1);
    oracleReportEnabled("unit7-texture-2d", GL_TEXTURE_2D);
    oracleReportInteger("unit7-binding", GL_TEXTURE_BINDING_2D, 1);
    oracleReportInteger("client-active", GL_CLIENT_ACTIVE_TEXTURE, 1);
    glClientActiveTexture(GL_TEXTURE0 + 8);
    oracleReportError("unit-8-client");
    printf("textures-distinct %d\n", textures[7] != textures[0]);
    glDisableClientState(GL_VERTEX_ARRAY);
}
