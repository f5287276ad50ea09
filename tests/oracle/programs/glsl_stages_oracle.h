/* glsl_stages_oracle.h - helpers for the geometry / tessellation oracle programs
 * (glsl_geometry_*.c, glsl_tess_*.c): compile and link a program of up to five stages through
 * the GL 3.2 / 4.0 entry points. Prints "<label> compile=<0|1> link=<0|1>" like glslProgram;
 * logs go to stderr only (glslang's and Mesa's wording differ). */
#ifndef GLSL_STAGES_ORACLE_H
#define GLSL_STAGES_ORACLE_H

#include "glsl_oracle.h"

/* Any of the sources may be NULL (stage absent). Position is bound to generic attribute 0. */
static inline GLuint glslStages(const char *label, const char *vs, const char *tcs, const char *tes, const char *gs,
                                const char *fs)
{
    const GLenum types[5] = {GL_VERTEX_SHADER, GL_TESS_CONTROL_SHADER, GL_TESS_EVALUATION_SHADER, GL_GEOMETRY_SHADER,
                             GL_FRAGMENT_SHADER};
    const char *sources[5] = {vs, tcs, tes, gs, fs};
    GLint allOk = 1, linked = 0;
    GLuint p = glCreateProgram();
    for (int i = 0; i < 5; ++i) {
        if (!sources[i]) continue;
        GLint ok = 0;
        GLuint s = glslCompile(types[i], sources[i], &ok);
        allOk = allOk && ok;
        glAttachShader(p, s);
        glDeleteShader(s);
    }
    glBindAttribLocation(p, 0, "position");
    glLinkProgram(p);
    glGetProgramiv(p, GL_LINK_STATUS, &linked);
    if (!linked) {
        char log[4096];
        glGetProgramInfoLog(p, sizeof log, NULL, log);
        fprintf(stderr, "%s link log: %s\n", label, log);
    }
    printf("%s compile=%d link=%d\n", label, allOk, linked);
    if (linked) glUseProgram(p);
    return p;
}

/* A perspective view of the unit square region: clipFromObject into `out` (column-major). */
static inline void glslStagesView(GLfloat out[16], float tiltDegrees, float spinDegrees)
{
    glMatrixMode(GL_MODELVIEW);
    glPushMatrix();
    glLoadIdentity();
    gluPerspective(45.0, (double)kOracleWidth / kOracleHeight, 0.5, 20.0);
    glTranslatef(0.0f, 0.0f, -3.2f);
    glRotatef(-tiltDegrees, 1.0f, 0.0f, 0.0f);
    glRotatef(spinDegrees, 0.0f, 0.0f, 1.0f);
    glGetFloatv(GL_MODELVIEW_MATRIX, out);
    glPopMatrix();
}

#endif
