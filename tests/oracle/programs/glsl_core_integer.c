/* glsl_core_integer.c - GL 3.0 integer vertex input and uniforms in a 3.3 core context: an
 * ivec2 cell index from glVertexAttribIPointer(GL_SHORT) and a uint palette entry from
 * glVertexAttribIPointer(GL_UNSIGNED_BYTE) pick each quad's flat colour out of a uvec4 uniform
 * array set with glUniform4uiv; a disabled ivec4 input takes glVertexAttribI4i's current value;
 * glUniform1ui / glGetUniformuiv, glGetVertexAttribIiv / Iuiv and glGetFragDataLocation print
 * their values. The positions come from a buffer filled by glCopyBufferSubData (COPY_READ ->
 * ARRAY_BUFFER, then a second copy inside one buffer). */
#include "core_oracle.h"

static const char *kVertex =
    "#version 330 core\n"
    "layout(location = 0) in vec2 position;\n"
    "layout(location = 1) in ivec2 cell;\n"
    "layout(location = 2) in uint entry;\n"
    "layout(location = 3) in ivec4 shift;\n"
    "uniform uvec4 palette[4];\n"
    "uniform uint scaleBits;\n"
    "flat out vec3 vColour;\n"
    "void main() {\n"
    "  uvec4 c = palette[entry & 3u];\n"
    "  vColour = vec3(c.rgb) / float(scaleBits);\n"
    "  vec2 p = position + vec2(cell) * 0.3 + vec2(shift.xy) / 1000.0;\n"
    "  gl_Position = vec4(p - 0.9, 0.0, 1.0);\n"
    "}\n";

static const char *kFragment =
    "#version 330 core\n"
    "flat in vec3 vColour;\n"
    "layout(location = 0) out vec4 result;\n"
    "void main() { result = vec4(vColour, 1.0); }\n";

void draw(void)
{
    CoreOracle core;
    if (!coreOracleBegin(&core, 3, 3)) return;
    glClearColor(0.1f, 0.1f, 0.1f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    GLuint p = glslProgram("integer", kVertex, kFragment, NULL);
    printf("frag-data result %d missing %d\n", glGetFragDataLocation(p, "result"), glGetFragDataLocation(p, "nothing"));

    GLuint vao, buffers[4];
    glGenVertexArrays(1, &vao);
    glBindVertexArray(vao);
    glGenBuffers(4, buffers);
    /* 6 quads = 24 vertices as 4 separate triangles-of-two (drawn as 6 x 6 indices). */
    GLfloat quad[4][2] = {{0.0f, 0.0f}, {0.25f, 0.0f}, {0.25f, 0.25f}, {0.0f, 0.25f}};
    glBindBuffer(GL_COPY_READ_BUFFER, buffers[0]);
    glBufferData(GL_COPY_READ_BUFFER, sizeof quad, quad, GL_STATIC_DRAW);
    glBindBuffer(GL_ARRAY_BUFFER, buffers[1]);
    glBufferData(GL_ARRAY_BUFFER, 24 * 2 * sizeof(GLfloat), NULL, GL_STATIC_DRAW);
    for (int q = 0; q < 6; ++q)
        glCopyBufferSubData(GL_COPY_READ_BUFFER, GL_ARRAY_BUFFER, 0, (GLintptr)(q * sizeof quad), sizeof quad);
    /* Quad 5 becomes a thinner copy of quad 0's first half within the array buffer itself. */
    glBindBuffer(GL_COPY_WRITE_BUFFER, buffers[1]);
    glCopyBufferSubData(GL_ARRAY_BUFFER, GL_COPY_WRITE_BUFFER, 0, 5 * sizeof quad, 2 * sizeof quad[0]);
    oracleReportError("copies");
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, 0, (const void *)0);

    GLshort cells[24][2];
    GLubyte entries[24];
    for (int v = 0; v < 24; ++v) {
        cells[v][0] = (GLshort)((v / 4) % 3 * 2);
        cells[v][1] = (GLshort)((v / 4) / 3 * 3);
        entries[v] = (GLubyte)((v / 4) + 4 * (v % 2));  /* & 3 in the shader */
    }
    glBindBuffer(GL_ARRAY_BUFFER, buffers[2]);
    glBufferData(GL_ARRAY_BUFFER, sizeof cells + sizeof entries, NULL, GL_STATIC_DRAW);
    glBufferSubData(GL_ARRAY_BUFFER, 0, sizeof cells, cells);
    glBufferSubData(GL_ARRAY_BUFFER, sizeof cells, sizeof entries, entries);
    glEnableVertexAttribArray(1);
    glVertexAttribIPointer(1, 2, GL_SHORT, 0, (const void *)0);
    glEnableVertexAttribArray(2);
    glVertexAttribIPointer(2, 1, GL_UNSIGNED_BYTE, 0, (const void *)sizeof cells);
    glVertexAttribI4i(3, 40, -30, 7, -100000);
    GLint integer = -1, current[4] = {0};
    GLuint currentU[4] = {0};
    glGetVertexAttribiv(1, GL_VERTEX_ATTRIB_ARRAY_INTEGER, &integer);
    printf("array1 integer %d\n", integer);
    glGetVertexAttribIiv(2, GL_VERTEX_ATTRIB_ARRAY_TYPE, &integer);
    printf("array2 type 0x%x\n", integer);
    glGetVertexAttribIiv(3, GL_CURRENT_VERTEX_ATTRIB, current);
    printf("current3 %d %d %d %d\n", current[0], current[1], current[2], current[3]);
    glVertexAttribI4ui(4, 4000000000u, 1u, 2u, 3u);
    glGetVertexAttribIuiv(4, GL_CURRENT_VERTEX_ATTRIB, currentU);
    printf("current4 %u %u %u %u\n", currentU[0], currentU[1], currentU[2], currentU[3]);

    const GLuint palette[4][4] = {{250, 40, 30, 0}, {30, 240, 60, 0}, {40, 80, 250, 0}, {240, 220, 30, 0}};
    glUniform4uiv(glGetUniformLocation(p, "palette"), 4, &palette[0][0]);
    glUniform1ui(glGetUniformLocation(p, "scaleBits"), 255u);
    GLuint read[4] = {0};
    glGetUniformuiv(p, glGetUniformLocation(p, "palette[2]"), read);
    printf("palette2 %u %u %u %u\n", read[0], read[1], read[2], read[3]);
    glGetUniformuiv(p, glGetUniformLocation(p, "scaleBits"), read);
    printf("scale %u\n", read[0]);
    oracleReportError("setup");

    GLushort indices[36];
    for (int q = 0; q < 6; ++q) {
        const GLushort base = (GLushort)(q * 4);
        const GLushort tri[6] = {base, (GLushort)(base + 1), (GLushort)(base + 2), base, (GLushort)(base + 2), (GLushort)(base + 3)};
        memcpy(&indices[q * 6], tri, sizeof tri);
    }
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, buffers[3]);
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, sizeof indices, indices, GL_STATIC_DRAW);
    glDrawElements(GL_TRIANGLES, 36, GL_UNSIGNED_SHORT, (const void *)0);
    oracleReportError("draw");
    glFinish();
    glDeleteBuffers(4, buffers);
    glDeleteVertexArrays(1, &vao);
    glDeleteProgram(p);
    coreOracleEnd(&core);
}
