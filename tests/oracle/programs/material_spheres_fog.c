/* material_spheres_fog.c - the classic grid of material spheres (rows: no ambient / ambient /
 * coloured ambient; columns: diffuse only, specular with low and high shininess, emission), each
 * a gluSphere lit by one positional light and a directional fill light with a global ambient,
 * seen in perspective through linear fog that deepens with distance (rows are placed at
 * increasing depth). */
#include "oracle.h"

void draw(void)
{
    static const GLfloat noMat[] = {0.0f, 0.0f, 0.0f, 1.0f};
    static const GLfloat ambient[] = {0.7f, 0.7f, 0.7f, 1.0f};
    static const GLfloat ambientColor[] = {0.8f, 0.8f, 0.2f, 1.0f};
    static const GLfloat diffuse[] = {0.1f, 0.5f, 0.8f, 1.0f};
    static const GLfloat specular[] = {1.0f, 1.0f, 1.0f, 1.0f};
    static const GLfloat emission[] = {0.3f, 0.2f, 0.2f, 0.0f};
    static const GLfloat lightPos[] = {1.0f, 3.0f, 2.0f, 1.0f};
    static const GLfloat fillDir[] = {-1.0f, -0.5f, 0.5f, 0.0f};
    static const GLfloat fillColor[] = {0.25f, 0.2f, 0.3f, 1.0f};
    static const GLfloat modelAmbient[] = {0.3f, 0.3f, 0.3f, 1.0f};
    static const GLfloat fogColor[] = {0.55f, 0.6f, 0.65f, 1.0f};

    glClearColor(fogColor[0], fogColor[1], fogColor[2], 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(40.0, (double)kOracleWidth / kOracleHeight, 1.0, 30.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    gluLookAt(0.0, 1.5, 9.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0);

    glLightfv(GL_LIGHT0, GL_POSITION, lightPos);
    glLightfv(GL_LIGHT0, GL_DIFFUSE, specular);
    glLightfv(GL_LIGHT0, GL_SPECULAR, specular);
    glLightfv(GL_LIGHT1, GL_POSITION, fillDir);
    glLightfv(GL_LIGHT1, GL_DIFFUSE, fillColor);
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, modelAmbient);
    glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, GL_FALSE);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_LIGHT1);

    glEnable(GL_FOG);
    glFogi(GL_FOG_MODE, GL_LINEAR);
    glFogf(GL_FOG_START, 6.0f);
    glFogf(GL_FOG_END, 16.0f);
    glFogfv(GL_FOG_COLOR, fogColor);
    glHint(GL_FOG_HINT, GL_NICEST);

    GLUquadric *q = gluNewQuadric();
    for (int row = 0; row < 3; ++row)
        for (int col = 0; col < 4; ++col) {
            glPushMatrix();
            glTranslatef(-3.3f + 2.2f * (float)col, 1.6f - 1.5f * (float)row, -2.5f * (float)row);
            glMaterialfv(GL_FRONT, GL_AMBIENT, row == 0 ? noMat : row == 1 ? ambient : ambientColor);
            glMaterialfv(GL_FRONT, GL_DIFFUSE, diffuse);
            glMaterialfv(GL_FRONT, GL_SPECULAR, col == 1 || col == 2 ? specular : noMat);
            glMaterialf(GL_FRONT, GL_SHININESS, col == 1 ? 5.0f : col == 2 ? 100.0f : 0.0f);
            glMaterialfv(GL_FRONT, GL_EMISSION, col == 3 ? emission : noMat);
            gluSphere(q, 0.8, 28, 20);
            glPopMatrix();
        }
    gluDeleteQuadric(q);
}
