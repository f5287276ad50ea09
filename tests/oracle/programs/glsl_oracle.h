/* glsl_oracle.h - helpers for the GLSL oracle programs (glsl_*.c): compile and link a
 * vertex + fragment shader pair through the GL 2.0 entry points.
 *
 * Both libraries print the same lines: "<label> compile=<0|1> link=<0|1>". Logs go to stderr
 * (their wording differs between glslang and Mesa's compiler), never to stdout.
 */
#ifndef GLSL_ORACLE_H
#define GLSL_ORACLE_H

#include "oracle.h"

static inline GLuint glslCompile(GLenum type, const char *source, GLint *ok)
{
    GLuint s = glCreateShader(type);
    glShaderSource(s, 1, &source, NULL);
    glCompileShader(s);
    glGetShaderiv(s, GL_COMPILE_STATUS, ok);
    if (!*ok) {
        char log[4096];
        glGetShaderInfoLog(s, sizeof log, NULL, log);
        fprintf(stderr, "compile log: %s\n", log);
    }
    return s;
}

/* Compiles and links; `bind` (may be NULL) runs between attaching and linking (for
 * glBindAttribLocation). Prints the status line; returns the program (in use when linked). */
static inline GLuint glslProgram(const char *label, const char *vs, const char *fs, void (*bind)(GLuint))
{
    GLint vsOk = 1, fsOk = 1, linked = 0;
    GLuint p = glCreateProgram();
    if (vs) {
        GLuint s = glslCompile(GL_VERTEX_SHADER, vs, &vsOk);
        glAttachShader(p, s);
        glDeleteShader(s);
    }
    if (fs) {
        GLuint s = glslCompile(GL_FRAGMENT_SHADER, fs, &fsOk);
        glAttachShader(p, s);
        glDeleteShader(s);
    }
    if (bind) bind(p);
    glLinkProgram(p);
    glGetProgramiv(p, GL_LINK_STATUS, &linked);
    if (!linked) {
        char log[4096];
        glGetProgramInfoLog(p, sizeof log, NULL, log);
        fprintf(stderr, "link log: %s\n", log);
    }
    printf("%s compile=%d link=%d\n", label, vsOk && fsOk, linked);
    if (linked) glUseProgram(p);
    return p;
}

#endif
