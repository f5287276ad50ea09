/* core_xfb_geometry.c - transform feedback after a geometry shader (GL 3.3 core sections 2.13,
 * 2.15): the geometry shader turns each input point into a triangle strip of 4 vertices (two
 * triangles) with its own outputs, and those are captured (the vertex shader's are not); with
 * GL_RASTERIZER_DISCARD the capture still happens but nothing is drawn and glClear is ignored;
 * a buffer range too small for the whole draw stops at the last primitive that fits whole
 * (GL_TRANSFORM_FEEDBACK_PRIMITIVES_WRITTEN counts only those, GL_PRIMITIVES_GENERATED all).
 * Values printed with %.4f (exact binary fractions). */
#include "core_oracle.h"

static const char *kVertex =
    "#version 330 core\n"
    "layout(location = 0) in vec2 position;\n"
    "out vec2 vCentre;\n"
    "flat out int vIndex;\n"
    "void main() { vCentre = position; vIndex = gl_VertexID; gl_Position = vec4(position, 0.0, 1.0); }\n";

static const char *kGeometry =
    "#version 330 core\n"
    "layout(points) in;\n"
    "layout(triangle_strip, max_vertices = 4) out;\n"
    "in vec2 vCentre[];\n"
    "flat in int vIndex[];\n"
    "out vec3 gColour;\n"
    "flat out int gCorner;\n"
    "void main() {\n"
    "  for (int i = 0; i < 4; ++i) {\n"
    "    vec2 corner = vec2(float(i & 1), float(i >> 1)) * 0.25 - 0.125;\n"
    "    gColour = vec3(float(vIndex[0]) * 0.25, float(i) * 0.25, 0.5);\n"
    "    gCorner = vIndex[0] * 10 + i;\n"
    "    gl_Position = vec4(vCentre[0] + corner, 0.0, 1.0);\n"
    "    EmitVertex();\n"
    "  }\n"
    "  EndPrimitive();\n"
    "}\n";

static const char *kFragment =
    "#version 330 core\n"
    "in vec3 gColour;\n"
    "out vec4 result;\n"
    "void main() { result = vec4(gColour, 1.0); }\n";

static GLuint queryResult(GLuint q)
{
    GLuint value = 12345;
    glGetQueryObjectuiv(q, GL_QUERY_RESULT, &value);
    return value;
}

/* Records of 8 components: gCorner, gColour, gl_Position. */
static void printRecords(const char *label, GLuint buffer, int vertices)
{
    GLfloat data[8 * 32];
    glBindBuffer(GL_TRANSFORM_FEEDBACK_BUFFER, buffer);
    glGetBufferSubData(GL_TRANSFORM_FEEDBACK_BUFFER, 0, (GLsizeiptr)(vertices * 8 * sizeof(GLfloat)), data);
    printf("%s\n", label);
    for (int v = 0; v < vertices; ++v) {
        const GLfloat *d = data + 8 * v;
        GLint corner;
        memcpy(&corner, d, sizeof corner);
        printf("  %d corner=%d c=%.4f,%.4f,%.4f p=%.4f,%.4f,%.4f,%.4f\n", v, corner, d[1], d[2], d[3], d[4], d[5], d[6], d[7]);
    }
}

void draw(void)
{
    CoreOracle core;
    if (!coreOracleBegin(&core, 3, 3)) return;
    glViewport(0, 0, kOracleWidth, kOracleHeight);
    glClearColor(0.1f, 0.1f, 0.12f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);

    GLint ok = 0;
    GLuint p = glCreateProgram();
    GLuint shaders[3] = {glslCompile(GL_VERTEX_SHADER, kVertex, &ok), glslCompile(GL_GEOMETRY_SHADER, kGeometry, &ok),
                         glslCompile(GL_FRAGMENT_SHADER, kFragment, &ok)};
    for (int i = 0; i < 3; ++i) {
        glAttachShader(p, shaders[i]);
        glDeleteShader(shaders[i]);
    }
    static const char *const kNames[] = {"gCorner", "gColour", "gl_Position"};
    glTransformFeedbackVaryings(p, 3, kNames, GL_INTERLEAVED_ATTRIBS);
    glLinkProgram(p);
    glGetProgramiv(p, GL_LINK_STATUS, &ok);
    printf("geometry link=%d\n", ok);
    /* A vertex-shader output is not one of the geometry program's outputs: the link fails. */
    GLuint bad = glCreateProgram();
    GLuint badShaders[3] = {glslCompile(GL_VERTEX_SHADER, kVertex, &ok), glslCompile(GL_GEOMETRY_SHADER, kGeometry, &ok),
                            glslCompile(GL_FRAGMENT_SHADER, kFragment, &ok)};
    for (int i = 0; i < 3; ++i) {
        glAttachShader(bad, badShaders[i]);
        glDeleteShader(badShaders[i]);
    }
    static const char *const kBadNames[] = {"vCentre"};
    glTransformFeedbackVaryings(bad, 1, kBadNames, GL_INTERLEAVED_ATTRIBS);
    glLinkProgram(bad);
    glGetProgramiv(bad, GL_LINK_STATUS, &ok);
    printf("vertex-output-after-geometry link=%d\n", ok);
    glDeleteProgram(bad);
    oracleReportError("link");

    const GLfloat points[5][2] = {{-0.5f, -0.5f}, {0.5f, -0.5f}, {0.0f, 0.0f}, {-0.5f, 0.5f}, {0.5f, 0.5f}};
    GLuint vao, vbo, xfb, queries[2];
    glGenVertexArrays(1, &vao);
    glBindVertexArray(vao);
    glGenBuffers(1, &vbo);
    glBindBuffer(GL_ARRAY_BUFFER, vbo);
    glBufferData(GL_ARRAY_BUFFER, sizeof points, points, GL_STATIC_DRAW);
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, 0, (const void *)0);
    glGenBuffers(1, &xfb);
    glBindBuffer(GL_TRANSFORM_FEEDBACK_BUFFER, xfb);
    glBufferData(GL_TRANSFORM_FEEDBACK_BUFFER, 8 * 32 * sizeof(GLfloat), NULL, GL_STREAM_READ);
    glGenQueries(2, queries);
    glUseProgram(p);
    oracleReportError("setup");

    /* Drawn and captured: 2 points -> 4 triangles, 12 vertices. */
    glBindBufferBase(GL_TRANSFORM_FEEDBACK_BUFFER, 0, xfb);
    glBeginQuery(GL_PRIMITIVES_GENERATED, queries[0]);
    glBeginQuery(GL_TRANSFORM_FEEDBACK_PRIMITIVES_WRITTEN, queries[1]);
    glBeginTransformFeedback(GL_TRIANGLES);
    /* The draw mode is the geometry shader's input; the captured type its output. */
    glDrawArrays(GL_POINTS, 0, 2);
    glEndTransformFeedback();
    glEndQuery(GL_TRANSFORM_FEEDBACK_PRIMITIVES_WRITTEN);
    glEndQuery(GL_PRIMITIVES_GENERATED);
    printf("drawn generated=%u written=%u\n", queryResult(queries[0]), queryResult(queries[1]));
    printRecords("drawn", xfb, 12);
    oracleReportError("drawn");

    /* Rasterizer discard: captured, not drawn; glClear ignored too. */
    glEnable(GL_RASTERIZER_DISCARD);
    printf("discard enabled=%d\n", glIsEnabled(GL_RASTERIZER_DISCARD));
    glClearColor(1.0f, 1.0f, 1.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glBeginTransformFeedback(GL_TRIANGLES);
    glDrawArrays(GL_POINTS, 2, 3);
    glEndTransformFeedback();
    glDisable(GL_RASTERIZER_DISCARD);
    GLboolean discard = GL_TRUE;
    glGetBooleanv(GL_RASTERIZER_DISCARD, &discard);
    printf("discard after=%d\n", discard);
    printRecords("discarded", xfb, 18);
    oracleReportError("discard");

    /* Overflow: room for 7 vertices = 2 whole triangles (of the 6 that the 3 points make). */
    glBindBufferRange(GL_TRANSFORM_FEEDBACK_BUFFER, 0, xfb, 0, 7 * 8 * sizeof(GLfloat));
    static const GLfloat zeros[8 * 32];
    glBufferSubData(GL_TRANSFORM_FEEDBACK_BUFFER, 0, sizeof zeros, zeros);
    glBeginQuery(GL_PRIMITIVES_GENERATED, queries[0]);
    glBeginQuery(GL_TRANSFORM_FEEDBACK_PRIMITIVES_WRITTEN, queries[1]);
    glBeginTransformFeedback(GL_TRIANGLES);
    glDrawArrays(GL_POINTS, 0, 3);
    glEndTransformFeedback();
    glEndQuery(GL_TRANSFORM_FEEDBACK_PRIMITIVES_WRITTEN);
    glEndQuery(GL_PRIMITIVES_GENERATED);
    printf("overflow generated=%u written=%u\n", queryResult(queries[0]), queryResult(queries[1]));
    printRecords("overflow", xfb, 6);
    oracleReportError("overflow");

    /* PRIMITIVES_GENERATED counts without transform feedback too. */
    glBeginQuery(GL_PRIMITIVES_GENERATED, queries[0]);
    glDrawArrays(GL_POINTS, 3, 2);
    glEndQuery(GL_PRIMITIVES_GENERATED);
    printf("no-feedback generated=%u\n", queryResult(queries[0]));
    oracleReportError("generated");

    glBindVertexArray(0);
    glDeleteVertexArrays(1, &vao);
    glDeleteBuffers(1, &vbo);
    glDeleteBuffers(1, &xfb);
    glDeleteQueries(2, queries);
    glDeleteProgram(p);
    coreOracleEnd(&core);
}
