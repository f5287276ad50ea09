/* glsl_compile_errors.c - shaders that must fail: an undeclared identifier on line 4, a type
 * mismatch on line 6, a syntax error (the semicolon missing at the end of line 3 is reported
 * at line 4, where the parser stops) and a call of an undefined function on line 5;
 * prints the compile status and whether the info log names the right line ("0:<line>", the
 * form both glslang and Mesa's compiler use). Then a program linked from a failed shader
 * (link status 0, non-empty log), glUseProgram of it (INVALID_OPERATION), and a good shader
 * whose compile status is 1; last, a fragment-only program (fixed-function vertex stage) draws a
 * rectangle. */
#include "glsl_oracle.h"

static void check(const char *label, GLenum type, const char *source, int line)
{
    GLint ok = -1, length = -1;
    GLuint s = glCreateShader(type);
    glShaderSource(s, 1, &source, NULL);
    glCompileShader(s);
    glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
    glGetShaderiv(s, GL_INFO_LOG_LENGTH, &length);
    char log[4096] = "", want[32];
    glGetShaderInfoLog(s, sizeof log, NULL, log);
    snprintf(want, sizeof want, "0:%d", line);
    fprintf(stderr, "%s log: %s\n", label, log);
    printf("%s compile=%d log-nonempty=%d names-line-%d=%d\n", label, ok, length > 1, line, strstr(log, want) != NULL);
    glDeleteShader(s);
}

void draw(void)
{
    glClearColor(0.3f, 0.2f, 0.1f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    check("undeclared", GL_FRAGMENT_SHADER,
          "#version 110\n"
          "uniform float k;\n"
          "void main() {\n"
          "  gl_FragColor = vec4(undeclaredThing * k);\n"
          "}\n", 4);
    check("type-mismatch", GL_VERTEX_SHADER,
          "#version 120\n"
          "attribute vec4 p;\n"
          "void main() {\n"
          "  gl_Position = p;\n"
          "  float x = 1.0;\n"
          "  vec3 wrong = x * mat2(1.0);\n"
          "}\n", 6);
    check("syntax", GL_FRAGMENT_SHADER,
          "#version 110\n"
          "void main() {\n"
          "  gl_FragColor = vec4(1.0)\n"
          "  gl_FragColor.r = 0.5;\n"
          "}\n", 4);
    check("undefined-function", GL_VERTEX_SHADER,
          "#version 110\n"
          "\n"
          "void main() {\n"
          "  gl_Position = gl_Vertex;\n"
          "  gl_FrontColor = missingFunction(gl_Color);\n"
          "}\n", 5);
    check("good", GL_FRAGMENT_SHADER, "#version 110\nvoid main() { gl_FragColor = vec4(0.2, 0.4, 0.6, 1.0); }\n", 1);

    const char *bad = "#version 110\nvoid main() { gl_FragColor = nope; }\n";
    GLint ok = -1, linked = -1, length = -1;
    GLuint s = glslCompile(GL_FRAGMENT_SHADER, bad, &ok);
    GLuint p = glCreateProgram();
    glAttachShader(p, s);
    glLinkProgram(p);
    glGetProgramiv(p, GL_LINK_STATUS, &linked);
    glGetProgramiv(p, GL_INFO_LOG_LENGTH, &length);
    printf("link-bad compile=%d link=%d log-nonempty=%d\n", ok, linked, length > 1);
    oracleReportError("after-link");
    glUseProgram(p);
    oracleReportError("use-unlinked");
    glDeleteProgram(p);
    glDeleteShader(s);
    oracleReportError("after-delete");
    /* Something visible: a good program's colour over the middle. */
    glslProgram("good-program", NULL, "#version 110\nvoid main() { gl_FragColor = vec4(0.2, 0.5, 0.8, 1.0); }\n", NULL);
    glRectf(-0.6f, -0.6f, 0.6f, 0.6f);
    glUseProgram(0);
    oracleReportError("after-draw");
}
