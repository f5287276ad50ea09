/* accum_jitter_antialias.c - scene antialiasing with the accumulation buffer, as the classic
 * teaching programs do it: the scene (a lit torus-like ring of gluCylinders and a gluSphere
 * under a perspective) is drawn eight times with the projection jittered by sub-pixel offsets,
 * each pass accumulated with glAccum(GL_ACCUM, 1/8), then glAccum(GL_RETURN, 1.0).  Plus a
 * depth-of-field-like pass mix with GL_MULT and GL_ADD on the same buffer. */
#include "oracle.h"

static const float kJitter[8][2] = {{-0.334f, 0.123f}, {0.271f, -0.412f}, {0.054f, 0.397f}, {-0.213f, -0.187f},
                                    {0.446f, 0.211f},  {-0.452f, -0.362f}, {0.158f, -0.069f}, {-0.041f, 0.468f}};

static void scene(GLUquadric *q)
{
    static const GLfloat red[] = {0.8f, 0.2f, 0.15f, 1.0f}, blue[] = {0.2f, 0.35f, 0.85f, 1.0f};
    static const GLfloat white[] = {0.9f, 0.9f, 0.9f, 1.0f};
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(0.0f, 0.0f, -6.0f);
    glRotatef(25.0f, 1.0f, 0.0f, 0.0f);
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, blue);
    glMaterialfv(GL_FRONT, GL_SPECULAR, white);
    glMaterialf(GL_FRONT, GL_SHININESS, 40.0f);
    for (int i = 0; i < 6; ++i) {
        glPushMatrix();
        glRotatef(60.0f * (float)i + 7.0f, 0.0f, 1.0f, 0.0f);
        glTranslatef(1.3f, 0.0f, 0.0f);
        glRotatef(-30.0f, 0.0f, 1.0f, 0.0f);
        glTranslatef(0.0f, 0.0f, -0.75f);
        gluCylinder(q, 0.18, 0.18, 1.5, 14, 2);
        glPopMatrix();
    }
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, red);
    gluSphere(q, 0.8, 24, 16);
}

static void jitteredFrustum(float dx, float dy)
{
    /* Pixel offsets converted to the near plane's units, as accpersp() in the Red Book. */
    const double near = 2.0, far = 20.0, top = 0.9, right = top * (double)kOracleWidth / kOracleHeight;
    double ox = dx * 2.0 * right / kOracleWidth, oy = dy * 2.0 * top / kOracleHeight;
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-right - ox, right - ox, -top - oy, top - oy, near, far);
}

void draw(void)
{
    glClearColor(0.05f, 0.05f, 0.1f, 1.0f);
    glClearAccum(0.0f, 0.0f, 0.0f, 0.0f);
    glEnable(GL_DEPTH_TEST);
    oracleStandardLight();
    GLUquadric *q = gluNewQuadric();
    gluQuadricNormals(q, GLU_SMOOTH);
    glClear(GL_ACCUM_BUFFER_BIT);
    for (int j = 0; j < 8; ++j) {
        jitteredFrustum(kJitter[j][0], kJitter[j][1]);
        scene(q);
        glAccum(GL_ACCUM, 0.125f);
    }
    /* Dim the accumulated image a little and lift it: GL_MULT then GL_ADD. */
    glAccum(GL_MULT, 0.9f);
    glAccum(GL_ADD, 0.04f);
    glAccum(GL_RETURN, 1.0f);
    gluDeleteQuadric(q);
    oracleReportError("after-accum");
}
