/* glsl_interpolation.c - GLSL 1.30 interpolation qualifiers on a perspective-tilted quad:
 * smooth (perspective-correct), noperspective (screen-linear) and flat (the provoking, last,
 * vertex's value) versions of the same per-vertex colour side by side, from generic vertex
 * attributes (glBindAttribLocation 0 and 1, client-memory glVertexAttribPointer arrays,
 * glDrawArrays) with a uniform mat4 (glUniformMatrix4fv) as the whole transform. */
#include "glsl_oracle.h"

static const char *kVertex =
    "#version 130\n"
    "in vec4 position;\n"
    "in vec3 colour;\n"
    "uniform mat4 clipFromObject;\n"
    "uniform float column;\n"
    "smooth out vec3 smoothColour;\n"
    "noperspective out vec3 linearColour;\n"
    "flat out vec3 flatColour;\n"
    "void main() {\n"
    "  smoothColour = colour; linearColour = colour; flatColour = colour;\n"
    "  gl_Position = clipFromObject * (position + vec4(column, 0.0, 0.0, 0.0));\n"
    "}\n";

static const char *kFragment =
    "#version 130\n"
    "smooth in vec3 smoothColour;\n"
    "noperspective in vec3 linearColour;\n"
    "flat in vec3 flatColour;\n"
    "uniform int which;\n"
    "out vec4 fragColour;\n"
    "void main() {\n"
    "  vec3 c = which == 0 ? smoothColour : which == 1 ? linearColour : flatColour;\n"
    "  fragColour = vec4(c, 1.0);\n"
    "}\n";

static void bindAttributes(GLuint p)
{
    glBindAttribLocation(p, 0, "position");
    glBindAttribLocation(p, 1, "colour");
}

/* clipFromObject = perspective(50 deg, aspect, 1, 20) * translate(0, 0, -4) * rotateX(-60). */
static void transform(GLfloat out[16])
{
    glMatrixMode(GL_MODELVIEW);
    glPushMatrix();
    glLoadIdentity();
    gluPerspective(50.0, (double)kOracleWidth / kOracleHeight, 1.0, 20.0);
    glTranslatef(0.0f, 0.0f, -4.0f);
    glRotatef(-60.0f, 1.0f, 0.0f, 0.0f);
    glGetFloatv(GL_MODELVIEW_MATRIX, out);
    glPopMatrix();
}

void draw(void)
{
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    /* A tall strip (two triangles), colours not affine across the quad on purpose: the flat
     * column then shows the last vertex of each triangle. */
    const GLfloat positions[6][4] = {{-0.45f, -1.6f, 0, 1}, {0.45f, -1.6f, 0, 1}, {0.45f, 1.6f, 0, 1},
                                     {-0.45f, -1.6f, 0, 1}, {0.45f, 1.6f, 0, 1},  {-0.45f, 1.6f, 0, 1}};
    const GLfloat colours[6][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 0}, {0, 0, 1}, {1, 1, 0}};
    GLuint p = glslProgram("interpolation", kVertex, kFragment, bindAttributes);
    GLfloat m[16];
    transform(m);
    glUniformMatrix4fv(glGetUniformLocation(p, "clipFromObject"), 1, GL_FALSE, m);
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 4, GL_FLOAT, GL_FALSE, 0, positions);
    glEnableVertexAttribArray(1);
    glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, 0, colours);
    for (int i = 0; i < 3; ++i) {
        glUniform1i(glGetUniformLocation(p, "which"), i);
        glUniform1f(glGetUniformLocation(p, "column"), -1.0f + 1.0f * i);
        glDrawArrays(GL_TRIANGLES, 0, 6);
    }
    glDisableVertexAttribArray(0);
    glDisableVertexAttribArray(1);
    glUseProgram(0);
    oracleReportError("after-draw");
}
