/* core_program_uniform.c - glProgramUniform* (GL 4.1 section 7.6.1, ARB_separate_shader_objects)
 * in a 4.1 core context: uniforms of a program that is not current are set by name (scalars,
 * vectors, integer and unsigned forms, matrices with and without transpose, array elements),
 * read back with glGetUniform*, and drawn with: two programs, each set while the other is
 * current, draw two quads. Then the errors: no such program, a shader's name, an unlinked
 * program, mismatched types and sizes, negative counts, location -1 (ignored only for a valid
 * program). Each CHECK line prints the glGetError the call left. */
#include "core_oracle.h"

#define CHECK(label, call)                                       \
    do {                                                         \
        while (glGetError() != GL_NO_ERROR) {                    \
        }                                                        \
        call;                                                    \
        printf("%-40s 0x%04x\n", label, glGetError());           \
    } while (0)

static const char *kVertex =
    "#version 410 core\n"
    "layout(location = 0) in vec2 position;\n"
    "uniform mat2 spin;\n"
    "uniform mat3x2 shift;\n"
    "uniform vec2 scale;\n"
    "void main() { gl_Position = vec4(spin * (position * scale) + shift * vec3(1.0), 0.0, 1.0); }\n";

static const char *kFragment =
    "#version 410 core\n"
    "uniform vec4 tint[2];\n"
    "uniform int pick;\n"
    "uniform uvec2 bits;\n"
    "uniform float weight;\n"
    "out vec4 result;\n"
    "void main() {\n"
    "    vec4 c = tint[pick] * weight;\n"
    "    if ((bits.x & 1u) != 0u) c.b = 1.0;\n"
    "    if (bits.y == 7u) c.g += 0.25;\n"
    "    result = c;\n"
    "}\n";

static void printUniform(GLuint program, const char *name, int count)
{
    GLfloat v[16] = {0};
    GLint location = glGetUniformLocation(program, name);
    glGetUniformfv(program, location, v);
    printf("%s:", name);
    for (int i = 0; i < count; ++i) printf(" %.3f", v[i]);
    printf("\n");
}

void draw(void)
{
    CoreOracle core;
    if (!coreOracleBegin(&core, 4, 1)) return;
    GLuint a = glslProgram("a", kVertex, kFragment, NULL);
    GLuint b = glslProgram("b", kVertex, kFragment, NULL);
    glUseProgram(0);

    /* Program a, set while b is current. */
    glUseProgram(b);
    const GLfloat spinA[4] = {0.8f, 0.2f, -0.2f, 0.8f};
    const GLfloat shiftRowsA[6] = {-0.5f, 0.0f, 0.1f, 0.2f, 0.1f, 0.1f}; /* 2 rows of 3, transposed */
    const GLfloat tintA[8] = {1.0f, 0.2f, 0.1f, 1.0f, 0.3f, 0.9f, 0.2f, 1.0f};
    const GLuint bitsA[2] = {1u, 0u};
    glProgramUniformMatrix2fv(a, glGetUniformLocation(a, "spin"), 1, GL_FALSE, spinA);
    glProgramUniformMatrix3x2fv(a, glGetUniformLocation(a, "shift"), 1, GL_TRUE, shiftRowsA);
    glProgramUniform2f(a, glGetUniformLocation(a, "scale"), 0.4f, 0.5f);
    glProgramUniform4fv(a, glGetUniformLocation(a, "tint"), 2, tintA);
    glProgramUniform1i(a, glGetUniformLocation(a, "pick"), 1);
    glProgramUniform2uiv(a, glGetUniformLocation(a, "bits"), 1, bitsA);
    glProgramUniform1f(a, glGetUniformLocation(a, "weight"), 0.9f);
    printf("after setting a, current is b: error 0x%04x\n", glGetError());

    /* Program b, set while a is current; element 1 of the array by its own location. */
    glUseProgram(a);
    glProgramUniformMatrix2fv(b, glGetUniformLocation(b, "spin"), 1, GL_FALSE, (const GLfloat[]){1, 0, 0, 1});
    glProgramUniformMatrix3x2fv(b, glGetUniformLocation(b, "shift"), 1, GL_FALSE,
                                (const GLfloat[]){0.35f, -0.1f, 0.0f, 0.2f, 0.1f, 0.0f});
    glProgramUniform2fv(b, glGetUniformLocation(b, "scale"), 1, (const GLfloat[]){0.3f, 0.6f});
    glProgramUniform4f(b, glGetUniformLocation(b, "tint[1]"), 0.2f, 0.4f, 0.9f, 1.0f);
    glProgramUniform1iv(b, glGetUniformLocation(b, "pick"), 1, (const GLint[]){1});
    glProgramUniform2ui(b, glGetUniformLocation(b, "bits"), 0u, 7u);
    glProgramUniform1fv(b, glGetUniformLocation(b, "weight"), 1, (const GLfloat[]){0.8f});
    printf("after setting b, current is a: error 0x%04x\n", glGetError());

    printUniform(a, "spin", 4);
    printUniform(a, "shift", 6);
    printUniform(a, "tint[1]", 4);
    printUniform(b, "shift", 6);
    printUniform(b, "tint[1]", 4);
    GLuint bits[2] = {9, 9};
    glGetUniformuiv(b, glGetUniformLocation(b, "bits"), bits);
    printf("b bits %u %u\n", bits[0], bits[1]);

    const GLfloat quad[] = {-1, -1, 1, -1, -1, 1, 1, 1};
    GLuint vao, vbo;
    glGenVertexArrays(1, &vao);
    glBindVertexArray(vao);
    glGenBuffers(1, &vbo);
    glBindBuffer(GL_ARRAY_BUFFER, vbo);
    glBufferData(GL_ARRAY_BUFFER, sizeof quad, quad, GL_STATIC_DRAW);
    glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, 0, 0);
    glEnableVertexAttribArray(0);
    glClearColor(0.05f, 0.05f, 0.1f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glUseProgram(a);
    glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
    glUseProgram(b);
    glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);

    /* Errors. */
    GLuint shader = glCreateShader(GL_FRAGMENT_SHADER);
    GLuint unlinked = glCreateProgram();
    GLint pick = glGetUniformLocation(a, "pick"), weight = glGetUniformLocation(a, "weight");
    GLint tint = glGetUniformLocation(a, "tint");
    CHECK("program 0", glProgramUniform1i(0, pick, 0));
    CHECK("no such program", glProgramUniform1i(4242, pick, 0));
    CHECK("a shader's name", glProgramUniform1i(shader, pick, 0));
    CHECK("unlinked program", glProgramUniform1i(unlinked, 0, 0));
    CHECK("unlinked program, location -1", glProgramUniform1i(unlinked, -1, 0));
    CHECK("no such program, location -1", glProgramUniform1f(4242, -1, 0.0f));
    CHECK("location -1", glProgramUniform1f(a, -1, 0.0f));
    CHECK("location past the end", glProgramUniform1f(a, 999, 0.0f));
    CHECK("float to an int", glProgramUniform1f(a, pick, 1.0f));
    CHECK("int to a float", glProgramUniform1i(a, weight, 1));
    CHECK("uint to an int", glProgramUniform1ui(a, pick, 1u));
    CHECK("vec2 to a float", glProgramUniform2f(a, weight, 1.0f, 2.0f));
    CHECK("count 2 to a non-array", glProgramUniform1fv(a, weight, 2, (const GLfloat[]){1, 2}));
    CHECK("count -1", glProgramUniform4fv(a, tint, -1, tintA));
    CHECK("matrix to a vector", glProgramUniformMatrix2fv(a, tint, 1, GL_FALSE, spinA));
    CHECK("count 3 to a 2-array (clamped)", glProgramUniform4fv(a, tint, 3, (const GLfloat[]){0, 0, 0, 0, 1, 1, 1, 1, 5, 5, 5, 5}));
    printUniform(a, "tint[1]", 4);
    CHECK("current program untouched", glUniform1f(glGetUniformLocation(b, "weight"), 0.8f));
    printUniform(a, "weight", 1);
    printUniform(b, "weight", 1);
    glDeleteShader(shader);
    glDeleteProgram(unlinked);
    coreOracleEnd(&core);
}
