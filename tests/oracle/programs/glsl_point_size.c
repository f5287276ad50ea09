/* glsl_point_size.c - point sizes with programs (GL 2.1 section 2.15.4): with
 * GL_VERTEX_PROGRAM_POINT_SIZE enabled the vertex shader's gl_PointSize (3..13, from a generic
 * attribute set per vertex between glBegin and glEnd) sizes each point; disabled, glPointSize
 * (5) does; glIsEnabled reports the enable. Colours from gl_Color. The disabled row's shader
 * writes the same size as glPointSize: Mesa's softpipe keeps using gl_PointSize with the enable
 * off (llvmpipe and glint do not), and the program must draw alike on both Mesa drivers. */
#include "glsl_oracle.h"

static const char *kVertex =
    "#version 120\n"
    "attribute float size;\n"
    "void main() { gl_FrontColor = gl_Color; gl_PointSize = size; gl_Position = ftransform(); }\n";
static const char *kFragment = "#version 120\nvoid main() { gl_FragColor = gl_Color; }\n";

static void bindSize(GLuint p) { glBindAttribLocation(p, 1, "size"); }

void draw(void)
{
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0.0, kOracleWidth, 0.0, kOracleHeight, -1.0, 1.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glslProgram("points", kVertex, kFragment, bindSize);
    glPointSize(5.0f);
    glEnable(GL_VERTEX_PROGRAM_POINT_SIZE);
    oracleReportEnabled("program-point-size", GL_VERTEX_PROGRAM_POINT_SIZE);
    glBegin(GL_POINTS);
    for (int i = 0; i < 6; ++i) {
        glColor3f(1.0f, 0.3f + 0.1f * i, 0.2f);
        glVertexAttrib1f(1, 3.0f + 2.0f * i);
        glVertex2f(20.5f + 24.0f * i, 80.5f);
    }
    glEnd();
    glDisable(GL_VERTEX_PROGRAM_POINT_SIZE);
    oracleReportEnabled("program-point-size", GL_VERTEX_PROGRAM_POINT_SIZE);
    glBegin(GL_POINTS);
    for (int i = 0; i < 6; ++i) {
        glColor3f(0.2f, 0.5f + 0.08f * i, 1.0f);
        glVertexAttrib1f(1, 5.0f);
        glVertex2f(20.5f + 24.0f * i, 35.5f);
    }
    glEnd();
    glUseProgram(0);
    oracleReportError("after-draw");
}
