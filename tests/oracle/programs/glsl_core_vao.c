/* glsl_core_vao.c - a minimal core-profile program: OSMesaCreateContextAttribs with
 * OSMESA_PROFILE = OSMESA_CORE_PROFILE, version 3.3; #version 330 core shaders with
 * layout(location) inputs and a user fragment output; two vertex array objects, each with its own
 * buffer, attribute layout and element buffer, drawn by binding them in turn. The core context
 * renders into its own buffer; the result is copied into the oracle's buffer with glDrawPixels. */
#include "core_oracle.h"


static const char *kVertex =
    "#version 330 core\n"
    "layout(location = 0) in vec2 position;\n"
    "layout(location = 1) in vec3 colour;\n"
    "uniform vec2 offset;\n"
    "out vec3 vColour;\n"
    "void main() { vColour = colour; gl_Position = vec4(position + offset, 0.0, 1.0); }\n";

static const char *kFragment =
    "#version 330 core\n"
    "in vec3 vColour;\n"
    "out vec4 result;\n"
    "void main() { result = vec4(vColour * (0.75 + 0.25 * step(0.5, fract(gl_FragCoord.x / 16.0))), 1.0); }\n";

void draw(void)
{
    CoreOracle core;
    if (!coreOracleBegin(&core, 3, 3)) return;
    GLint major = 0, minor = 0, profile = 0;
    glGetIntegerv(GL_MAJOR_VERSION, &major);
    glGetIntegerv(GL_MINOR_VERSION, &minor);
    glGetIntegerv(GL_CONTEXT_PROFILE_MASK, &profile);
    printf("version>=3.3 %d core-bit %d\n", major * 10 + minor >= 33, (profile & GL_CONTEXT_CORE_PROFILE_BIT) != 0);
    oracleReportError("core-queries");
    glViewport(0, 0, kOracleWidth, kOracleHeight);
    glClearColor(0.1f, 0.1f, 0.12f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);

    GLuint p = glslProgram("core", kVertex, kFragment, NULL);
    GLuint vao[2], vbo[3];
    glGenVertexArrays(2, vao);
    glGenBuffers(3, vbo);
    /* VAO 0: a triangle, interleaved position + colour. */
    const GLfloat triangle[3][5] = {{-0.8f, -0.7f, 1.0f, 0.2f, 0.1f}, {0.1f, -0.7f, 0.1f, 1.0f, 0.2f}, {-0.35f, 0.7f, 0.2f, 0.3f, 1.0f}};
    glBindVertexArray(vao[0]);
    glBindBuffer(GL_ARRAY_BUFFER, vbo[0]);
    glBufferData(GL_ARRAY_BUFFER, sizeof triangle, triangle, GL_STATIC_DRAW);
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, 5 * sizeof(GLfloat), (const void *)0);
    glEnableVertexAttribArray(1);
    glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, 5 * sizeof(GLfloat), (const void *)(2 * sizeof(GLfloat)));
    /* VAO 1: an indexed quad, positions and normalized unsigned-byte colours in one buffer. */
    const GLfloat quad[4][2] = {{0.2f, -0.6f}, {0.85f, -0.6f}, {0.85f, 0.6f}, {0.2f, 0.6f}};
    const GLubyte colours[4][4] = {{250, 200, 40, 255}, {250, 200, 40, 255}, {40, 200, 250, 255}, {40, 200, 250, 255}};
    const GLushort indices[6] = {0, 1, 2, 0, 2, 3};
    glBindVertexArray(vao[1]);
    glBindBuffer(GL_ARRAY_BUFFER, vbo[1]);
    glBufferData(GL_ARRAY_BUFFER, sizeof quad + sizeof colours, NULL, GL_STATIC_DRAW);
    glBufferSubData(GL_ARRAY_BUFFER, 0, sizeof quad, quad);
    glBufferSubData(GL_ARRAY_BUFFER, sizeof quad, sizeof colours, colours);
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, 0, (const void *)0);
    glEnableVertexAttribArray(1);
    glVertexAttribPointer(1, 4, GL_UNSIGNED_BYTE, GL_TRUE, 0, (const void *)sizeof quad);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, vbo[2]);
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, sizeof indices, indices, GL_STATIC_DRAW);
    GLint binding = -1;
    glGetIntegerv(GL_VERTEX_ARRAY_BINDING, &binding);
    printf("binding-is-vao1 %d is-vao %d %d\n", binding == (GLint)vao[1], glIsVertexArray(vao[0]), glIsVertexArray(12345));
    oracleReportError("setup");

    GLint offset = glGetUniformLocation(p, "offset");
    glBindVertexArray(vao[0]);
    glUniform2f(offset, 0.0f, 0.0f);
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glBindVertexArray(vao[1]);
    glUniform2f(offset, -0.05f, 0.1f);
    glDrawElements(GL_TRIANGLES, 6, GL_UNSIGNED_SHORT, (const void *)0);
    glBindVertexArray(vao[0]);
    glUniform2f(offset, 0.9f, 0.25f);
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glBindVertexArray(0);
    oracleReportError("core-draw");
    glFinish();
    glDeleteVertexArrays(2, vao);
    glDeleteBuffers(3, vbo);
    glDeleteProgram(p);

    coreOracleEnd(&core);
}
