/* glsl_clip_planes.c - user clipping of programs' output:
 *  - left: GLSL 1.10 writing gl_ClipVertex (eye space) against two glClipPlane planes given
 *    under different modelview matrices, on a lit GLU sphere; then a third plane is enabled
 *    for a second draw (the planes are picked up per draw);
 *  - right: GLSL 1.30 writing gl_ClipDistance[0] and [1] (enabled with GL_CLIP_PLANE0 / 1, the
 *    same enables as GL_CLIP_DISTANCE0 / 1), one cut depending on a uniform, one fixed (clip
 *    distances interpolate linearly between vertices), on a smoothly coloured triangle pair. */
#include "glsl_oracle.h"

static const char *kClipVertex =
    "#version 110\n"
    "void main() {\n"
    "  vec4 eye = gl_ModelViewMatrix * gl_Vertex;\n"
    "  vec3 n = normalize(gl_NormalMatrix * gl_Normal);\n"
    "  float d = max(dot(n, normalize(vec3(0.4, 0.6, 1.0))), 0.0);\n"
    "  gl_FrontColor = vec4(gl_Color.rgb * (0.2 + 0.8 * d), 1.0);\n"
    "  gl_ClipVertex = eye;\n"
    "  gl_Position = gl_ProjectionMatrix * eye;\n"
    "}\n";

static const char *kClipDistance =
    "#version 130\n"
    "uniform float phase;\n"
    "void main() {\n"
    "  vec4 p = gl_Vertex;\n"
    "  gl_FrontColor = gl_Color;\n"
    "  gl_ClipDistance[0] = p.y - 0.25 * sin(p.x * 7.0 + phase);\n"
    "  gl_ClipDistance[1] = 0.55 - p.x - 0.3 * p.y;\n"
    "  gl_Position = ftransform();\n"
    "}\n";

static const char *kFragment =
    "#version 110\n"
    "void main() { gl_FragColor = gl_Color; }\n";

void draw(void)
{
    glClearColor(0.1f, 0.1f, 0.12f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);

    GLuint a = glslProgram("clip vertex", kClipVertex, kFragment, NULL);
    glViewport(0, 0, 80, 120);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(40.0, 80.0 / 120.0, 1.0, 20.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(0.0f, 0.0f, -6.0f);
    GLdouble cutX[] = {1.0, 0.0, 0.0, 0.35};
    glClipPlane(GL_CLIP_PLANE0, cutX);
    glPushMatrix();
    glRotatef(30.0f, 0.0f, 0.0f, 1.0f);
    GLdouble cutY[] = {0.0, -1.0, 0.0, 0.6};
    glClipPlane(GL_CLIP_PLANE1, cutY);
    glPopMatrix();
    glEnable(GL_CLIP_PLANE0);
    glEnable(GL_CLIP_PLANE1);
    glColor3f(0.9f, 0.5f, 0.2f);
    glPushMatrix();
    glTranslatef(0.0f, 0.55f, 0.0f);
    GLUquadric *q = gluNewQuadric();
    gluSphere(q, 0.8, 36, 24);
    glPopMatrix();
    GLdouble cutZ[] = {-0.5, 1.0, 0.0, 1.6};
    glClipPlane(GL_CLIP_PLANE2, cutZ);
    glEnable(GL_CLIP_PLANE2);
    glColor3f(0.3f, 0.8f, 0.4f);
    glTranslatef(0.0f, -1.15f, 0.0f);
    gluSphere(q, 0.7, 36, 24);
    gluDeleteQuadric(q);
    glDisable(GL_CLIP_PLANE0);
    glDisable(GL_CLIP_PLANE1);
    glDisable(GL_CLIP_PLANE2);
    glDeleteProgram(a);

    GLuint b = glslProgram("clip distance", kClipDistance, kFragment, NULL);
    glUniform1f(glGetUniformLocation(b, "phase"), 0.4f);
    glViewport(80, 0, 80, 120);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-1.0, 1.0, -1.0, 1.0, -1.0, 1.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glEnable(GL_CLIP_PLANE0);
    glEnable(GL_CLIP_PLANE1);
    glBegin(GL_TRIANGLES);
    glColor3f(0.9f, 0.2f, 0.3f); glVertex2f(-0.93f, -0.91f);
    glColor3f(0.2f, 0.9f, 0.3f); glVertex2f(0.94f, -0.9f);
    glColor3f(0.2f, 0.3f, 0.9f); glVertex2f(0.92f, 0.93f);
    glColor3f(0.9f, 0.2f, 0.3f); glVertex2f(-0.93f, -0.91f);
    glColor3f(0.2f, 0.3f, 0.9f); glVertex2f(0.92f, 0.93f);
    glColor3f(0.9f, 0.9f, 0.3f); glVertex2f(-0.91f, 0.92f);
    glEnd();
    glDisable(GL_CLIP_PLANE0);
    glDisable(GL_CLIP_PLANE1);
}
