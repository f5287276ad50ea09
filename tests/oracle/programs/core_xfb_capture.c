/* core_xfb_capture.c - transform feedback (GL 3.3 core section 2.15): a vertex shader's outputs
 * captured into buffer objects, interleaved (an int, a vec3, a mat2 and gl_Position in one
 * buffer) and separate (a vec3 and a uvec2 into two ranges of one buffer, bound with
 * glBindBufferRange at an offset), for points, lines and triangles, with line strips, line loops,
 * triangle strips and fans captured as independent primitives; the GL_PRIMITIVES_GENERATED and
 * GL_TRANSFORM_FEEDBACK_PRIMITIVES_WRITTEN queries; glGetTransformFeedbackVarying and the
 * program and indexed-binding queries. The captured values are read back with glGetBufferSubData
 * and printed with %.4f (they are exact binary fractions, so both libraries print them alike).
 * The draws also rasterize, so the image shows them. */
#include "core_oracle.h"

static const char *kVertex =
    "#version 330 core\n"
    "layout(location = 0) in vec2 position;\n"
    "out vec3 vColour;\n"
    "flat out int vId;\n"
    "flat out uvec2 vU;\n"
    "out mat2 vM;\n"
    "out float vUnread;\n"
    "void main() {\n"
    "  vColour = vec3(position * 0.5 + 0.5, 0.25);\n"
    "  vId = gl_VertexID * 3 - 4;\n"
    "  vU = uvec2(uint(gl_VertexID), 7u);\n"
    "  vM = mat2(position.x, position.y, 1.0, -2.0);\n"
    "  vUnread = position.x * 4.0;\n"
    "  gl_Position = vec4(position, 0.0, 1.0);\n"
    "  gl_PointSize = 3.0;\n"
    "}\n";

static const char *kFragment =
    "#version 330 core\n"
    "in vec3 vColour;\n"
    "out vec4 result;\n"
    "void main() { result = vec4(vColour, 1.0); }\n";

static GLuint linkWith(const char *label, const char *const *names, int count, GLenum mode)
{
    GLint ok = 0;
    GLuint p = glCreateProgram();
    GLuint vs = glslCompile(GL_VERTEX_SHADER, kVertex, &ok);
    GLuint fs = glslCompile(GL_FRAGMENT_SHADER, kFragment, &ok);
    glAttachShader(p, vs);
    glAttachShader(p, fs);
    glDeleteShader(vs);
    glDeleteShader(fs);
    glTransformFeedbackVaryings(p, count, names, mode);
    glLinkProgram(p);
    glGetProgramiv(p, GL_LINK_STATUS, &ok);
    GLint varyings = -1, maxLength = -1, bufferMode = -1;
    glGetProgramiv(p, GL_TRANSFORM_FEEDBACK_VARYINGS, &varyings);
    glGetProgramiv(p, GL_TRANSFORM_FEEDBACK_VARYING_MAX_LENGTH, &maxLength);
    glGetProgramiv(p, GL_TRANSFORM_FEEDBACK_BUFFER_MODE, &bufferMode);
    printf("%s link=%d varyings=%d max-length=%d mode=0x%04X\n", label, ok, varyings, maxLength, bufferMode);
    for (int i = 0; i < varyings; ++i) {
        char name[64] = {0};
        GLsizei length = -1, size = -1;
        GLenum type = 0;
        glGetTransformFeedbackVarying(p, (GLuint)i, sizeof name, &length, &size, &type, name);
        printf("  varying %d '%s' length=%d size=%d type=0x%04X\n", i, name, length, size, type);
    }
    oracleReportError(label);
    return p;
}

/* Interleaved records of 12 components: vId, vColour, vM, gl_Position. */
static void printInterleaved(const char *label, GLuint buffer, int vertices)
{
    GLfloat data[12 * 24];
    glBindBuffer(GL_TRANSFORM_FEEDBACK_BUFFER, buffer);
    glGetBufferSubData(GL_TRANSFORM_FEEDBACK_BUFFER, 0, (GLsizeiptr)(vertices * 12 * sizeof(GLfloat)), data);
    printf("%s\n", label);
    for (int v = 0; v < vertices; ++v) {
        const GLfloat *d = data + 12 * v;
        GLint id;
        memcpy(&id, d, sizeof id);
        printf("  %d id=%d c=%.4f,%.4f,%.4f m=%.4f,%.4f,%.4f,%.4f p=%.4f,%.4f,%.4f,%.4f\n", v, id, d[1], d[2], d[3], d[4], d[5],
               d[6], d[7], d[8], d[9], d[10], d[11]);
    }
}

static GLuint queryResult(GLuint q)
{
    GLuint value = 12345;
    glGetQueryObjectuiv(q, GL_QUERY_RESULT, &value);
    return value;
}

void draw(void)
{
    CoreOracle core;
    if (!coreOracleBegin(&core, 3, 3)) return;
    glViewport(0, 0, kOracleWidth, kOracleHeight);
    glClearColor(0.1f, 0.1f, 0.12f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glEnable(GL_PROGRAM_POINT_SIZE);

    GLint limits[3] = {-1, -1, -1};
    glGetIntegerv(GL_MAX_TRANSFORM_FEEDBACK_SEPARATE_ATTRIBS, &limits[0]);
    glGetIntegerv(GL_MAX_TRANSFORM_FEEDBACK_INTERLEAVED_COMPONENTS, &limits[1]);
    glGetIntegerv(GL_MAX_TRANSFORM_FEEDBACK_SEPARATE_COMPONENTS, &limits[2]);
    printf("limits separate-attribs>=4 %d interleaved>=64 %d separate-components>=4 %d\n", limits[0] >= 4, limits[1] >= 64,
           limits[2] >= 4);

    static const char *const kInterleaved[] = {"vId", "vColour", "vM", "gl_Position"};
    static const char *const kSeparate[] = {"vColour", "vU"};
    GLuint interleaved = linkWith("interleaved", kInterleaved, 4, GL_INTERLEAVED_ATTRIBS);
    GLuint separate = linkWith("separate", kSeparate, 2, GL_SEPARATE_ATTRIBS);

    /* Eight vertices on a circle-ish path, exact binary fractions. */
    const GLfloat positions[8][2] = {{-0.75f, -0.5f}, {-0.25f, -0.75f}, {0.25f, -0.5f}, {0.75f, -0.75f},
                                     {-0.75f, 0.5f},  {-0.25f, 0.75f},  {0.25f, 0.5f},  {0.75f, 0.75f}};
    GLuint vao, vbo, xfb[2], queries[2];
    glGenVertexArrays(1, &vao);
    glBindVertexArray(vao);
    glGenBuffers(1, &vbo);
    glBindBuffer(GL_ARRAY_BUFFER, vbo);
    glBufferData(GL_ARRAY_BUFFER, sizeof positions, positions, GL_STATIC_DRAW);
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, 0, (const void *)0);
    glGenBuffers(2, xfb);
    glBindBuffer(GL_TRANSFORM_FEEDBACK_BUFFER, xfb[0]);
    glBufferData(GL_TRANSFORM_FEEDBACK_BUFFER, 12 * 24 * sizeof(GLfloat), NULL, GL_STREAM_READ);
    glBindBuffer(GL_TRANSFORM_FEEDBACK_BUFFER, xfb[1]);
    glBufferData(GL_TRANSFORM_FEEDBACK_BUFFER, 1024, NULL, GL_STREAM_READ);
    glGenQueries(2, queries);
    oracleReportError("setup");

    /* Interleaved, one draw per primitive class, each into a fresh capture. */
    struct {
        const char *label;
        GLenum feedbackMode, drawMode;
        GLint first;
        GLsizei count;
        int vertices; /* captured */
    } runs[] = {
        {"points", GL_POINTS, GL_POINTS, 0, 3, 3},
        {"lines", GL_LINES, GL_LINES, 0, 5, 4},
        {"line-strip", GL_LINES, GL_LINE_STRIP, 1, 4, 6},
        {"line-loop", GL_LINES, GL_LINE_LOOP, 4, 3, 6},
        {"triangles", GL_TRIANGLES, GL_TRIANGLES, 0, 3, 3},
        {"triangle-strip", GL_TRIANGLES, GL_TRIANGLE_STRIP, 2, 5, 9},
        {"triangle-fan", GL_TRIANGLES, GL_TRIANGLE_FAN, 3, 5, 9},
    };
    glUseProgram(interleaved);
    glBindBufferBase(GL_TRANSFORM_FEEDBACK_BUFFER, 0, xfb[0]);
    for (size_t r = 0; r < sizeof runs / sizeof runs[0]; ++r) {
        glBeginQuery(GL_PRIMITIVES_GENERATED, queries[0]);
        glBeginQuery(GL_TRANSFORM_FEEDBACK_PRIMITIVES_WRITTEN, queries[1]);
        glBeginTransformFeedback(runs[r].feedbackMode);
        glDrawArrays(runs[r].drawMode, runs[r].first, runs[r].count);
        glEndTransformFeedback();
        glEndQuery(GL_TRANSFORM_FEEDBACK_PRIMITIVES_WRITTEN);
        glEndQuery(GL_PRIMITIVES_GENERATED);
        printf("%s generated=%u written=%u\n", runs[r].label, queryResult(queries[0]), queryResult(queries[1]));
        printInterleaved(runs[r].label, xfb[0], runs[r].vertices);
        oracleReportError(runs[r].label);
    }

    /* Two draws in one capture append; an indexed draw too. */
    const GLushort indices[4] = {7, 0, 6, 1};
    GLuint ebo;
    glGenBuffers(1, &ebo);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, ebo);
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, sizeof indices, indices, GL_STATIC_DRAW);
    glBeginTransformFeedback(GL_POINTS);
    glDrawArrays(GL_POINTS, 5, 2);
    glDrawElements(GL_POINTS, 4, GL_UNSIGNED_SHORT, (const void *)0);
    glEndTransformFeedback();
    printInterleaved("appended", xfb[0], 6);
    oracleReportError("appended");

    /* Separate: vColour into [16, 16 + 96) of xfb[1], vU into [256, 256 + 64). */
    glUseProgram(separate);
    glBindBufferRange(GL_TRANSFORM_FEEDBACK_BUFFER, 0, xfb[1], 16, 96);
    glBindBufferRange(GL_TRANSFORM_FEEDBACK_BUFFER, 1, xfb[1], 256, 64);
    GLint binding = -1;
    GLint64 start = -1, size = -1;
    glGetIntegeri_v(GL_TRANSFORM_FEEDBACK_BUFFER_BINDING, 1, &binding);
    glGetInteger64i_v(GL_TRANSFORM_FEEDBACK_BUFFER_START, 1, &start);
    glGetInteger64i_v(GL_TRANSFORM_FEEDBACK_BUFFER_SIZE, 1, &size);
    printf("indexed binding-is-xfb1 %d start=%d size=%d\n", binding == (GLint)xfb[1], (int)start, (int)size);
    glBeginQuery(GL_TRANSFORM_FEEDBACK_PRIMITIVES_WRITTEN, queries[1]);
    glBeginTransformFeedback(GL_TRIANGLES);
    glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
    glEndTransformFeedback();
    glEndQuery(GL_TRANSFORM_FEEDBACK_PRIMITIVES_WRITTEN);
    printf("separate written=%u\n", queryResult(queries[1]));
    GLfloat colours[18];
    GLuint us[12];
    glBindBuffer(GL_TRANSFORM_FEEDBACK_BUFFER, xfb[1]);
    glGetBufferSubData(GL_TRANSFORM_FEEDBACK_BUFFER, 16, sizeof colours, colours);
    glGetBufferSubData(GL_TRANSFORM_FEEDBACK_BUFFER, 256, sizeof us, us);
    for (int v = 0; v < 6; ++v)
        printf("  separate %d c=%.4f,%.4f,%.4f u=%u,%u\n", v, colours[3 * v], colours[3 * v + 1], colours[3 * v + 2], us[2 * v],
               us[2 * v + 1]);
    oracleReportError("separate");

    glBindVertexArray(0);
    glDeleteVertexArrays(1, &vao);
    glDeleteBuffers(1, &vbo);
    glDeleteBuffers(1, &ebo);
    glDeleteBuffers(2, xfb);
    glDeleteQueries(2, queries);
    glDeleteProgram(interleaved);
    glDeleteProgram(separate);
    coreOracleEnd(&core);
}
