/* glsl_discard_depth.c - discard and gl_FragDepth: a quad that discards outside a grid of
 * disks, and two interpenetrating quads whose depth comes from the fragment shader
 * (gl_FragDepth = a slope across x and a sine bump) against a plain depth-tested quad, so
 * the visible one changes along a curve only the shader's depth explains. */
#include "glsl_oracle.h"

static const char *kVertex =
    "#version 110\n"
    "varying vec2 uv;\n"
    "void main() { uv = gl_MultiTexCoord0.st; gl_FrontColor = gl_Color; gl_Position = ftransform(); }\n";

static const char *kDisks =
    "#version 110\n"
    "varying vec2 uv;\n"
    "void main() {\n"
    "  vec2 f = fract(uv * 4.0) - 0.5;\n"
    "  if (dot(f, f) > 0.16) discard;\n"
    "  gl_FragColor = gl_Color;\n"
    "}\n";

static const char *kDepth =
    "#version 110\n"
    "varying vec2 uv;\n"
    "void main() {\n"
    "  gl_FragDepth = 0.3 + 0.4 * uv.x + 0.1 * sin(uv.y * 6.2831853);\n"
    "  gl_FragColor = gl_Color;\n"
    "}\n";

static void quad(float x0, float y0, float x1, float y1, float z)
{
    glBegin(GL_TRIANGLE_STRIP);
    glTexCoord2f(0.0f, 0.0f); glVertex3f(x0, y0, z);
    glTexCoord2f(1.0f, 0.0f); glVertex3f(x1, y0, z);
    glTexCoord2f(0.0f, 1.0f); glVertex3f(x0, y1, z);
    glTexCoord2f(1.0f, 1.0f); glVertex3f(x1, y1, z);
    glEnd();
}

void draw(void)
{
    glClearColor(0.1f, 0.1f, 0.15f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-1.0, 1.0, -1.0, 1.0, -1.0, 1.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glEnable(GL_DEPTH_TEST);
    /* Left: disks (discard), over a background quad drawn after them at depth 0.5 (z = 0). */
    glslProgram("disks", kVertex, kDisks, NULL);
    glColor3f(0.95f, 0.6f, 0.2f);
    quad(-0.95f, -0.9f, -0.05f, 0.9f, -0.5f);
    glUseProgram(0);
    glColor3f(0.2f, 0.4f, 0.7f);
    quad(-0.9f, -0.6f, -0.1f, 0.6f, 0.0f);
    /* Right: a flat quad at window depth 0.5 (z = 0), then the shader-depth quad. */
    glColor3f(0.3f, 0.8f, 0.3f);
    quad(0.05f, -0.9f, 0.95f, 0.9f, 0.0f);
    glslProgram("depth", kVertex, kDepth, NULL);
    glColor3f(0.9f, 0.2f, 0.5f);
    quad(0.05f, -0.9f, 0.95f, 0.9f, 0.9f);
    glUseProgram(0);
    oracleReportError("after-draw");
}
