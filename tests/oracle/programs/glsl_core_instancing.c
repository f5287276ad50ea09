/* glsl_core_instancing.c - GL 3.1-3.3 draw commands in a 3.3 core context: an instanced grid
 * (glDrawElementsInstanced) whose per-instance offsets advance every instance (divisor 1) and
 * colours every second instance (divisor 2), shaded by gl_InstanceID; glDrawArraysInstanced
 * with gl_InstanceID alone; base vertex (glDrawElementsBaseVertex, glDrawRangeElementsBaseVertex,
 * glDrawElementsInstancedBaseVertex, glMultiDrawElementsBaseVertex) picking quads out of one
 * vertex buffer; primitive restart (glPrimitiveRestartIndex with GL_PRIMITIVE_RESTART, and
 * GL_PRIMITIVE_RESTART_FIXED_INDEX) cutting triangle strips, fans, line strips and line loops;
 * glProvokingVertex choosing which vertex colours flat triangles. Prints the state queries. */
#include "core_oracle.h"

static const char *kVertex =
    "#version 330 core\n"
    "layout(location = 0) in vec2 position;\n"
    "layout(location = 1) in vec2 offset;\n"
    "layout(location = 2) in vec3 colour;\n"
    "uniform float instanceShade;\n"
    "flat out vec3 vColour;\n"
    "void main() {\n"
    "  vColour = colour * (1.0 - instanceShade * float(gl_InstanceID % 4) * 0.2);\n"
    "  gl_Position = vec4(position + offset + vec2(float(gl_InstanceID / 16) * 0.1, 0.0), 0.0, 1.0);\n"
    "}\n";

static const char *kFragment =
    "#version 330 core\n"
    "flat in vec3 vColour;\n"
    "out vec4 result;\n"
    "void main() { result = vec4(vColour, 1.0); }\n";

void draw(void)
{
    CoreOracle core;
    if (!coreOracleBegin(&core, 3, 3)) return;
    glClearColor(0.05f, 0.05f, 0.08f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    GLuint p = glslProgram("instancing", kVertex, kFragment, NULL);
    GLint shade = glGetUniformLocation(p, "instanceShade");

    GLuint vao;
    glGenVertexArrays(1, &vao);
    glBindVertexArray(vao);
    GLuint buffers[5];
    glGenBuffers(5, buffers);

    /* Positions: quad 0 (small, for the grid), quads 1..4 for the base-vertex row. */
    GLfloat positions[5 * 4][2];
    const GLfloat corners[4][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
    for (int q = 0; q < 5; ++q)
        for (int k = 0; k < 4; ++k) {
            const float size = q == 0 ? 0.14f : 0.16f;
            const float x0 = q == 0 ? 0.0f : -0.95f + 0.2f * (float)(q - 1);
            const float y0 = q == 0 ? 0.0f : -0.3f;
            positions[q * 4 + k][0] = x0 + corners[k][0] * size * (q == 0 ? 1.0f : 1.0f + 0.1f * (float)q);
            positions[q * 4 + k][1] = y0 + corners[k][1] * size;
        }
    glBindBuffer(GL_ARRAY_BUFFER, buffers[0]);
    glBufferData(GL_ARRAY_BUFFER, sizeof positions, positions, GL_STATIC_DRAW);
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, 0, (const void *)0);

    /* Per-instance offsets (divisor 1) and colours (divisor 2) in one buffer. */
    GLfloat offsets[12][2];
    for (int i = 0; i < 12; ++i) {
        offsets[i][0] = -0.95f + 0.17f * (float)(i % 6);
        offsets[i][1] = 0.2f + 0.2f * (float)(i / 6);
    }
    const GLubyte colours[6][3] = {{255, 60, 40}, {40, 255, 80}, {60, 90, 255}, {255, 230, 40}, {230, 60, 255}, {40, 230, 230}};
    glBindBuffer(GL_ARRAY_BUFFER, buffers[1]);
    glBufferData(GL_ARRAY_BUFFER, sizeof offsets + sizeof colours, NULL, GL_STATIC_DRAW);
    glBufferSubData(GL_ARRAY_BUFFER, 0, sizeof offsets, offsets);
    glBufferSubData(GL_ARRAY_BUFFER, sizeof offsets, sizeof colours, colours);
    glEnableVertexAttribArray(1);
    glVertexAttribPointer(1, 2, GL_FLOAT, GL_FALSE, 0, (const void *)0);
    glVertexAttribDivisor(1, 1);
    glEnableVertexAttribArray(2);
    glVertexAttribPointer(2, 3, GL_UNSIGNED_BYTE, GL_TRUE, 0, (const void *)sizeof offsets);
    glVertexAttribDivisor(2, 2);
    GLint divisor[3] = {-1, -1, -1};
    for (int i = 0; i < 3; ++i) glGetVertexAttribiv((GLuint)i, GL_VERTEX_ATTRIB_ARRAY_DIVISOR, &divisor[i]);
    printf("divisors %d %d %d\n", divisor[0], divisor[1], divisor[2]);

    const GLushort quad[6] = {0, 1, 2, 0, 2, 3};
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, buffers[2]);
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, sizeof quad, quad, GL_STATIC_DRAW);
    glUniform1f(shade, 1.0f);
    glDrawElementsInstanced(GL_TRIANGLES, 6, GL_UNSIGNED_SHORT, (const void *)0, 12);
    oracleReportError("instanced-elements");

    /* The base-vertex row: no per-instance arrays, a constant colour attribute. */
    glDisableVertexAttribArray(1);
    glDisableVertexAttribArray(2);
    glVertexAttrib2f(1, 0.0f, 0.0f);
    glVertexAttrib3f(2, 0.9f, 0.6f, 0.2f);
    glUniform1f(shade, 0.0f);
    glDrawElementsBaseVertex(GL_TRIANGLES, 6, GL_UNSIGNED_SHORT, (const void *)0, 4);
    glVertexAttrib3f(2, 0.2f, 0.8f, 0.9f);
    glDrawRangeElementsBaseVertex(GL_TRIANGLES, 0, 3, 6, GL_UNSIGNED_SHORT, (const void *)0, 8);
    /* Two instances of quad 3: instance 1 is shifted right by gl_InstanceID / 16 = 0 (no shift),
     * but shaded darker. */
    glVertexAttrib3f(2, 0.9f, 0.9f, 0.9f);
    glUniform1f(shade, 1.0f);
    glDrawElementsInstancedBaseVertex(GL_TRIANGLES, 6, GL_UNSIGNED_SHORT, (const void *)0, 2, 12);
    glUniform1f(shade, 0.0f);
    glVertexAttrib3f(2, 0.5f, 1.0f, 0.4f);
    const GLsizei counts[2] = {3, 3};
    const void *starts[2] = {(const void *)0, (const void *)(3 * sizeof(GLushort))};
    const GLint bases[2] = {16, 16};
    glMultiDrawElementsBaseVertex(GL_TRIANGLES, counts, GL_UNSIGNED_SHORT, starts, 2, bases);
    oracleReportError("base-vertex");

    /* glDrawArraysInstanced, gl_InstanceID only: 20 instances step right every 16. */
    glVertexAttrib3f(2, 1.0f, 0.4f, 0.7f);
    glVertexAttrib2f(1, 0.05f, -0.05f);
    glUniform1f(shade, 1.0f);
    glDrawArraysInstanced(GL_TRIANGLE_FAN, 16, 4, 20);
    oracleReportError("instanced-arrays");

    /* Primitive restart: a strip vertex buffer of 3 strips in a row at the bottom. */
    GLfloat strip[12][2];
    for (int s = 0; s < 3; ++s)
        for (int k = 0; k < 4; ++k) {
            strip[s * 4 + k][0] = -0.95f + 0.25f * (float)s + 0.1f * (float)(k / 2) + 0.03f * (float)(k % 2);
            strip[s * 4 + k][1] = -0.95f + 0.22f * (float)(k % 2);
        }
    glBindBuffer(GL_ARRAY_BUFFER, buffers[3]);
    glBufferData(GL_ARRAY_BUFFER, sizeof strip, strip, GL_STATIC_DRAW);
    glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, 0, (const void *)0);
    glVertexAttrib2f(1, 0.0f, 0.0f);
    glUniform1f(shade, 0.0f);
    glEnable(GL_PRIMITIVE_RESTART);
    glPrimitiveRestartIndex(0xFFFF);
    /* Core profile: indices come from the element buffer (strip, fan and line lists in one). */
    const GLushort stripIndices[14] = {0, 1, 2, 3, 0xFFFF, 4, 5, 6, 7, 0xFFFF, 8, 9, 10, 11};
    const GLuint fanIndices[9] = {0, 1, 3, 2, 7, 4, 5, 7, 8};
    const GLubyte lineIndices[11] = {0, 1, 3, 2, 0xFF, 4, 5, 7, 6, 0xFF, 8};
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, buffers[4]);
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, 128, NULL, GL_STATIC_DRAW);
    glBufferSubData(GL_ELEMENT_ARRAY_BUFFER, 0, sizeof stripIndices, stripIndices);
    glBufferSubData(GL_ELEMENT_ARRAY_BUFFER, 32, sizeof fanIndices, fanIndices);
    glBufferSubData(GL_ELEMENT_ARRAY_BUFFER, 80, sizeof lineIndices, lineIndices);
    glVertexAttrib3f(2, 0.3f, 0.9f, 0.3f);
    glDrawElements(GL_TRIANGLE_STRIP, 14, GL_UNSIGNED_SHORT, (const void *)0);
    GLint restartIndex = 0;
    glGetIntegerv(GL_PRIMITIVE_RESTART_INDEX, &restartIndex);
    printf("restart enabled %d index 0x%x fixed %d\n", glIsEnabled(GL_PRIMITIVE_RESTART), restartIndex,
           glIsEnabled(GL_PRIMITIVE_RESTART_FIXED_INDEX));
    /* A custom index (7) cuts a fan into two fans; base vertex does not change what is compared. */
    glPrimitiveRestartIndex(7);
    glVertexAttrib3f(2, 0.9f, 0.3f, 0.3f);
    glUniform1f(shade, 0.0f);
    glVertexAttrib2f(1, 0.75f, 0.0f);
    glDrawElementsBaseVertex(GL_TRIANGLE_FAN, 9, GL_UNSIGNED_INT, (const void *)32, 0);
    /* Fixed index (0xFF for bytes) wins over the custom index: line strips and loops. */
    glEnable(GL_PRIMITIVE_RESTART_FIXED_INDEX);
    glVertexAttrib3f(2, 1.0f, 1.0f, 0.3f);
    glVertexAttrib2f(1, 0.0f, 0.25f);
    glDrawElements(GL_LINE_STRIP, 11, GL_UNSIGNED_BYTE, (const void *)80);
    glVertexAttrib3f(2, 0.3f, 1.0f, 1.0f);
    glVertexAttrib2f(1, 0.75f, 0.25f);
    glDrawElements(GL_LINE_LOOP, 11, GL_UNSIGNED_BYTE, (const void *)80);
    printf("fixed enabled %d\n", glIsEnabled(GL_PRIMITIVE_RESTART_FIXED_INDEX));
    glDisable(GL_PRIMITIVE_RESTART_FIXED_INDEX);
    glDisable(GL_PRIMITIVE_RESTART);
    oracleReportError("restart");

    /* Provoking vertex: flat colours from the first or the last vertex of each triangle. */
    const GLfloat tri[6][5] = {{0.45f, -0.1f, 1.0f, 0.0f, 0.0f}, {0.65f, -0.1f, 0.0f, 1.0f, 0.0f}, {0.55f, 0.12f, 0.0f, 0.0f, 1.0f},
                               {0.7f, -0.1f, 1.0f, 0.0f, 0.0f},  {0.9f, -0.1f, 0.0f, 1.0f, 0.0f},  {0.8f, 0.12f, 0.0f, 0.0f, 1.0f}};
    glBufferData(GL_ARRAY_BUFFER, sizeof tri, tri, GL_STATIC_DRAW);
    glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, 5 * sizeof(GLfloat), (const void *)0);
    glEnableVertexAttribArray(2);
    glVertexAttribDivisor(2, 0);
    glVertexAttribPointer(2, 3, GL_FLOAT, GL_FALSE, 5 * sizeof(GLfloat), (const void *)(2 * sizeof(GLfloat)));
    glVertexAttrib2f(1, 0.0f, 0.0f);
    GLint provoking = 0;
    glGetIntegerv(GL_PROVOKING_VERTEX, &provoking);
    printf("provoking initial last %d\n", provoking == GL_LAST_VERTEX_CONVENTION);
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glProvokingVertex(GL_FIRST_VERTEX_CONVENTION);
    glGetIntegerv(GL_PROVOKING_VERTEX, &provoking);
    printf("provoking first %d\n", provoking == GL_FIRST_VERTEX_CONVENTION);
    glDrawArrays(GL_TRIANGLES, 3, 3);
    glVertexAttrib2f(1, 0.0f, -0.35f);
    glDrawArrays(GL_TRIANGLE_STRIP, 0, 6);
    glProvokingVertex(GL_LAST_VERTEX_CONVENTION);
    glVertexAttrib2f(1, 0.0f, -0.6f);
    glDrawArrays(GL_TRIANGLE_STRIP, 0, 6);
    oracleReportError("provoking");

    glFinish();
    glDeleteBuffers(5, buffers);
    glDeleteVertexArrays(1, &vao);
    glDeleteProgram(p);
    coreOracleEnd(&core);
}
