/* core_xfb_objects.c - transform feedback objects (ARB_transform_feedback2 / GL 4.0 section
 * 2.14) in a 4.0 core context: two objects, each with its own buffer binding, capture a
 * transformed mesh (gl_Position and a colour); one capture is paused around a draw that is not
 * recorded (with another program in use) and resumed; then glDrawTransformFeedback and
 * glDrawTransformFeedbackInstanced draw exactly the captured vertices from those buffers, whose
 * count the program never tells the GL. The image shows the redrawn meshes; stdout the
 * PRIMITIVES_WRITTEN counts and a few captured values (%.4f, exact binary fractions). */
#include "core_oracle.h"

static const char *kCaptureVertex =
    "#version 400 core\n"
    "layout(location = 0) in vec2 position;\n"
    "uniform vec2 offset;\n"
    "uniform float scale;\n"
    "out vec3 vColour;\n"
    "void main() {\n"
    "  vColour = vec3(position * 0.5 + 0.5, offset.x + 0.5);\n"
    "  gl_Position = vec4(position * scale + offset, 0.0, 1.0);\n"
    "}\n";
static const char *kCaptureFragment =
    "#version 400 core\n"
    "in vec3 vColour;\n"
    "out vec4 result;\n"
    "void main() { result = vec4(vColour, 1.0); }\n";

static const char *kReplayVertex =
    "#version 400 core\n"
    "layout(location = 0) in vec4 position;\n"
    "layout(location = 1) in vec3 colour;\n"
    "out vec3 vColour;\n"
    "void main() {\n"
    "  vColour = colour;\n"
    "  gl_Position = position + vec4(0.0, float(gl_InstanceID) * 0.5, 0.0, 0.0);\n"
    "}\n";
static const char *kReplayFragment =
    "#version 400 core\n"
    "in vec3 vColour;\n"
    "out vec4 result;\n"
    "void main() { result = vec4(vColour, 1.0); }\n";

static GLuint queryResult(GLuint q)
{
    GLuint value = 12345;
    glGetQueryObjectuiv(q, GL_QUERY_RESULT, &value);
    return value;
}

static void printCaptured(const char *label, GLuint buffer, int vertices)
{
    GLfloat data[7 * 4];
    glBindBuffer(GL_ARRAY_BUFFER, buffer);
    glGetBufferSubData(GL_ARRAY_BUFFER, 0, (GLsizeiptr)(vertices * 7 * sizeof(GLfloat)), data);
    for (int v = 0; v < vertices; ++v) {
        const GLfloat *d = data + 7 * v;
        printf("%s %d p=%.4f,%.4f,%.4f,%.4f c=%.4f,%.4f,%.4f\n", label, v, d[0], d[1], d[2], d[3], d[4], d[5], d[6]);
    }
}

void draw(void)
{
    CoreOracle core;
    if (!coreOracleBegin(&core, 4, 0)) return;
    glViewport(0, 0, kOracleWidth, kOracleHeight);
    glClearColor(0.1f, 0.1f, 0.12f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);

    GLint ok = 0;
    GLuint capture = glCreateProgram();
    GLuint s0 = glslCompile(GL_VERTEX_SHADER, kCaptureVertex, &ok), s1 = glslCompile(GL_FRAGMENT_SHADER, kCaptureFragment, &ok);
    glAttachShader(capture, s0);
    glAttachShader(capture, s1);
    glDeleteShader(s0);
    glDeleteShader(s1);
    static const char *const kNames[] = {"gl_Position", "vColour"};
    glTransformFeedbackVaryings(capture, 2, kNames, GL_INTERLEAVED_ATTRIBS);
    glLinkProgram(capture);
    glGetProgramiv(capture, GL_LINK_STATUS, &ok);
    printf("capture link=%d\n", ok);
    GLuint replay = glslProgram("replay", kReplayVertex, kReplayFragment, NULL);

    /* A fan of 6 triangles (8 vertices) around the origin, and a 2-triangle quad. */
    const GLfloat mesh[8][2] = {{0.0f, 0.0f},   {1.0f, 0.0f},   {0.5f, 1.0f},  {-0.5f, 1.0f},
                                {-1.0f, 0.0f}, {-0.5f, -1.0f}, {0.5f, -1.0f}, {1.0f, 0.0f}};
    GLuint vao[2], vbo, captured[2], objects[2], query;
    glGenVertexArrays(2, vao);
    glBindVertexArray(vao[0]);
    glGenBuffers(1, &vbo);
    glBindBuffer(GL_ARRAY_BUFFER, vbo);
    glBufferData(GL_ARRAY_BUFFER, sizeof mesh, mesh, GL_STATIC_DRAW);
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, 0, (const void *)0);
    glGenBuffers(2, captured);
    glGenTransformFeedbacks(2, objects);
    glGenQueries(1, &query);
    for (int i = 0; i < 2; ++i) {
        glBindTransformFeedback(GL_TRANSFORM_FEEDBACK, objects[i]);
        glBindBuffer(GL_TRANSFORM_FEEDBACK_BUFFER, captured[i]);
        glBufferData(GL_TRANSFORM_FEEDBACK_BUFFER, 64 * 7 * sizeof(GLfloat), NULL, GL_STREAM_COPY);
        glBindBufferBase(GL_TRANSFORM_FEEDBACK_BUFFER, 0, captured[i]);
    }
    oracleReportError("setup");

    GLint offset = glGetUniformLocation(capture, "offset"), scale = glGetUniformLocation(capture, "scale");
    glUseProgram(capture);
    glEnable(GL_RASTERIZER_DISCARD);
    /* Object 0: the fan, left, in two parts with a paused draw between. */
    glBindTransformFeedback(GL_TRANSFORM_FEEDBACK, objects[0]);
    glBeginQuery(GL_TRANSFORM_FEEDBACK_PRIMITIVES_WRITTEN, query);
    glUniform2f(offset, -0.5f, -0.5f);
    glUniform1f(scale, 0.25f);
    glBeginTransformFeedback(GL_TRIANGLES);
    glDrawArrays(GL_TRIANGLE_FAN, 0, 5);
    glPauseTransformFeedback();
    glUseProgram(replay);
    glDrawArrays(GL_TRIANGLES, 0, 3); /* not recorded */
    glUseProgram(capture);
    glResumeTransformFeedback();
    glDrawArrays(GL_TRIANGLE_FAN, 0, 1); /* nothing */
    glDrawArrays(GL_TRIANGLES, 0, 0);
    glDrawArrays(GL_TRIANGLE_STRIP, 4, 4);
    glEndTransformFeedback();
    glEndQuery(GL_TRANSFORM_FEEDBACK_PRIMITIVES_WRITTEN);
    printf("object0 written=%u\n", queryResult(query));
    /* Object 1: the fan again, right, larger, in one go. */
    glBindTransformFeedback(GL_TRANSFORM_FEEDBACK, objects[1]);
    glBeginQuery(GL_TRANSFORM_FEEDBACK_PRIMITIVES_WRITTEN, query);
    glUniform2f(offset, 0.45f, -0.2f);
    glUniform1f(scale, 0.4f);
    glBeginTransformFeedback(GL_TRIANGLES);
    glDrawArrays(GL_TRIANGLE_FAN, 0, 8);
    glEndTransformFeedback();
    glEndQuery(GL_TRANSFORM_FEEDBACK_PRIMITIVES_WRITTEN);
    printf("object1 written=%u\n", queryResult(query));
    glDisable(GL_RASTERIZER_DISCARD);
    glBindTransformFeedback(GL_TRANSFORM_FEEDBACK, 0);
    printCaptured("object0", captured[0], 4);
    oracleReportError("capture");

    /* Replay from the captured buffers: record = vec4 position, vec3 colour. */
    glUseProgram(replay);
    glBindVertexArray(vao[1]);
    glEnableVertexAttribArray(0);
    glEnableVertexAttribArray(1);
    glBindBuffer(GL_ARRAY_BUFFER, captured[0]);
    glVertexAttribPointer(0, 4, GL_FLOAT, GL_FALSE, 7 * sizeof(GLfloat), (const void *)0);
    glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, 7 * sizeof(GLfloat), (const void *)(4 * sizeof(GLfloat)));
    glDrawTransformFeedbackInstanced(GL_TRIANGLES, objects[0], 2);
    oracleReportError("replay object0");
    glBindBuffer(GL_ARRAY_BUFFER, captured[1]);
    glVertexAttribPointer(0, 4, GL_FLOAT, GL_FALSE, 7 * sizeof(GLfloat), (const void *)0);
    glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, 7 * sizeof(GLfloat), (const void *)(4 * sizeof(GLfloat)));
    glDrawTransformFeedback(GL_TRIANGLES, objects[1]);
    /* The same vertices as a line strip. */
    glDrawTransformFeedbackStream(GL_LINE_STRIP, objects[1], 0);
    oracleReportError("replay object1");

    glBindVertexArray(0);
    glDeleteVertexArrays(2, vao);
    glDeleteBuffers(1, &vbo);
    glDeleteBuffers(2, captured);
    glDeleteTransformFeedbacks(2, objects);
    glDeleteQueries(1, &query);
    glDeleteProgram(capture);
    glDeleteProgram(replay);
    coreOracleEnd(&core);
}
