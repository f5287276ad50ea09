/* glsl_two_sided.c - two-sided colour in a GLSL 1.10 vertex shader: gl_FrontColor /
 * gl_BackColor and gl_FrontSecondaryColor / gl_BackSecondaryColor, chosen per fragment by facing
 * when GL_VERTEX_PROGRAM_TWO_SIDE is enabled (front colours everywhere when it is off), under
 * glFrontFace(GL_CCW) and (GL_CW); an open GLU cylinder tilted so its lit inside shows the back
 * colour (the two-sided lighting VTK-style renderers do in their shaders). */
#include "glsl_oracle.h"

static const char *kVertex =
    "#version 110\n"
    "void main() {\n"
    "  vec3 n = normalize(gl_NormalMatrix * gl_Normal);\n"
    "  vec3 eye = (gl_ModelViewMatrix * gl_Vertex).xyz;\n"
    "  vec3 l = normalize(gl_LightSource[0].position.xyz - eye);\n"
    "  float front = max(dot(n, l), 0.0);\n"
    "  float back = max(dot(-n, l), 0.0);\n"
    "  gl_FrontColor = vec4(gl_Color.rgb * (0.25 + 0.75 * front), 1.0);\n"
    "  gl_BackColor = vec4(vec3(0.25, 0.45, 0.9) * (0.25 + 0.75 * back), 1.0);\n"
    "  gl_FrontSecondaryColor = vec4(0.0, 0.1, 0.0, 0.0);\n"
    "  gl_BackSecondaryColor = vec4(0.3, 0.0, 0.0, 0.0);\n"
    "  gl_Position = ftransform();\n"
    "}\n";

static const char *kFragment =
    "#version 110\n"
    "void main() { gl_FragColor = vec4(gl_Color.rgb + gl_SecondaryColor.rgb, 1.0); }\n";

/* A triangle pair at (x, y); ccw != 0 winds it counter-clockwise on screen. */
static void panel(float x, float y, int ccw)
{
    float x0 = x, x1 = x + 0.62f, y0 = y, y1 = y + 0.55f;
    glColor3f(0.95f, 0.7f, 0.2f);
    glNormal3f(0.0f, 0.0f, ccw ? 1.0f : -1.0f);
    glBegin(GL_TRIANGLES);
    if (ccw) {
        glVertex2f(x0, y0); glVertex2f(x1, y0); glVertex2f(x1, y1);
        glVertex2f(x0, y0); glVertex2f(x1, y1); glVertex2f(x0, y1);
    } else {
        glVertex2f(x0, y0); glVertex2f(x1, y1); glVertex2f(x1, y0);
        glVertex2f(x0, y0); glVertex2f(x0, y1); glVertex2f(x1, y1);
    }
    glEnd();
}

void draw(void)
{
    GLuint p = glslProgram("two-sided", kVertex, kFragment, NULL);
    if (!p) return;
    glClearColor(0.08f, 0.08f, 0.1f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    GLfloat light[] = {0.0f, 0.0f, 5.0f, 1.0f};
    glLightfv(GL_LIGHT0, GL_POSITION, light);

    /* Left half: panels in an orthographic view; rows: two-side on (CCW front), on (CW
     * front), off. Columns: counter-clockwise, clockwise. */
    glViewport(0, 0, 80, 120);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-1.0, 1.0, -1.0, 1.0, -1.0, 1.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glEnable(GL_VERTEX_PROGRAM_TWO_SIDE);
    printf("two-side enabled %d\n", glIsEnabled(GL_VERTEX_PROGRAM_TWO_SIDE));
    panel(-0.93f, 0.35f, 1);
    panel(0.05f, 0.35f, 0);
    glFrontFace(GL_CW);
    panel(-0.93f, -0.3f, 1);
    panel(0.05f, -0.3f, 0);
    glFrontFace(GL_CCW);
    glDisable(GL_VERTEX_PROGRAM_TWO_SIDE);
    panel(-0.93f, -0.95f, 1);
    panel(0.05f, -0.95f, 0);

    /* Right half: an open cylinder, two-sided, depth-tested. */
    glEnable(GL_VERTEX_PROGRAM_TWO_SIDE);
    glEnable(GL_DEPTH_TEST);
    glViewport(80, 0, 80, 120);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(40.0, 80.0 / 120.0, 1.0, 20.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(0.0f, 0.0f, -6.0f);
    glRotatef(-55.0f, 1.0f, 0.0f, 0.0f);
    glRotatef(20.0f, 0.0f, 1.0f, 0.0f);
    glTranslatef(0.0f, 0.0f, -1.0f);
    glColor3f(0.9f, 0.85f, 0.3f);
    GLUquadric *q = gluNewQuadric();
    gluCylinder(q, 0.8, 0.8, 2.0, 40, 8);
    gluDeleteQuadric(q);
}
