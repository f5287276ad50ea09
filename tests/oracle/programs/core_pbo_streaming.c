/* core_pbo_streaming.c - pixel buffer objects in a GL 3.3 core context: a texture streamed
 * through a pixel unpack buffer (orphaned with glBufferData, filled through glMapBufferRange
 * with INVALIDATE_BUFFER, uploaded with glTexSubImage2D from offset 0) over three frames, an
 * integer texture (GL_R32UI) uploaded from the buffer, and read-back through a pixel pack
 * buffer: glReadPixels as bytes and floats, glGetTexImage of the integer texture, mapped with
 * glMapBufferRange(GL_MAP_READ_BIT) and printed; and the core errors of an access past the
 * pack buffer's end and into a mapped buffer. */
#include "core_oracle.h"

#define OFFSET(n) ((GLvoid *)(size_t)(n))

static const char *kVertex =
    "#version 330 core\n"
    "layout(location = 0) in vec2 position;\n"
    "uniform vec4 rect;\n"
    "out vec2 uv;\n"
    "void main() { uv = position; gl_Position = vec4(rect.xy + position * rect.zw, 0.0, 1.0); }\n";

static const char *kFragment =
    "#version 330 core\n"
    "in vec2 uv;\n"
    "uniform sampler2D image;\n"
    "uniform usampler2D counts;\n"
    "uniform int useCounts;\n"
    "out vec4 result;\n"
    "void main() {\n"
    "  if (useCounts != 0) { uint c = texture(counts, uv).r; result = vec4(float(c & 255u) / 255.0, float(c >> 8) / 255.0, 0.5, 1.0); }\n"
    "  else result = texture(image, uv);\n"
    "}\n";

static unsigned checksum(const GLubyte *p, size_t n)
{
    unsigned h = 2166136261u;
    for (size_t i = 0; i < n; ++i) h = (h ^ p[i]) * 16777619u;
    return h;
}

/* Pixel-exact rectangle in window coordinates of the 160x120 buffer. */
static void drawRect(GLint rect, int x, int y, int w, int h)
{
    glUniform4f(rect, 2.0f * x / kOracleWidth - 1.0f, 2.0f * y / kOracleHeight - 1.0f, 2.0f * w / kOracleWidth,
                2.0f * h / kOracleHeight);
    glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
}

void draw(void)
{
    CoreOracle core;
    if (!coreOracleBegin(&core, 3, 3)) return;
    glViewport(0, 0, kOracleWidth, kOracleHeight);
    glClearColor(0.05f, 0.1f, 0.15f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    GLuint program = glslProgram("core-pbo", kVertex, kFragment, NULL);
    glUseProgram(program);
    glUniform1i(glGetUniformLocation(program, "image"), 0);
    glUniform1i(glGetUniformLocation(program, "counts"), 1);
    GLint rect = glGetUniformLocation(program, "rect");
    GLint useCounts = glGetUniformLocation(program, "useCounts");

    GLuint vao, vbo;
    glGenVertexArrays(1, &vao);
    glBindVertexArray(vao);
    glGenBuffers(1, &vbo);
    glBindBuffer(GL_ARRAY_BUFFER, vbo);
    const GLfloat corners[8] = {0, 0, 1, 0, 0, 1, 1, 1};
    glBufferData(GL_ARRAY_BUFFER, sizeof corners, corners, GL_STATIC_DRAW);
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, 0, OFFSET(0));

    enum { kSize = 32 };
    GLuint tex[2];
    glGenTextures(2, tex);
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D, tex[0]);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, kSize, kSize, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL);

    GLuint pbo[2];
    glGenBuffers(2, pbo);
    glBindBuffer(GL_PIXEL_UNPACK_BUFFER, pbo[0]);
    oracleReportError("setup");
    /* Three frames: orphan, map, fill, unmap, upload, draw. */
    for (int frame = 0; frame < 3; ++frame) {
        glBufferData(GL_PIXEL_UNPACK_BUFFER, kSize * kSize * 4, NULL, GL_STREAM_DRAW);
        GLubyte *m = (GLubyte *)glMapBufferRange(GL_PIXEL_UNPACK_BUFFER, 0, kSize * kSize * 4,
                                                 GL_MAP_WRITE_BIT | GL_MAP_INVALIDATE_BUFFER_BIT);
        if (!m) {
            printf("frame %d unmappable\n", frame);
            break;
        }
        for (int y = 0; y < kSize; ++y)
            for (int x = 0; x < kSize; ++x) {
                GLubyte *t = m + (y * kSize + x) * 4;
                t[0] = (GLubyte)(x * 8 + frame * 40);
                t[1] = (GLubyte)(y * 8);
                t[2] = (GLubyte)((((x + frame * 3) / 4 + y / 4) & 1) * 180 + 40);
                t[3] = 255;
            }
        GLboolean unmapped = glUnmapBuffer(GL_PIXEL_UNPACK_BUFFER);
        glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, kSize, kSize, GL_RGBA, GL_UNSIGNED_BYTE, OFFSET(0));
        glUniform1i(useCounts, 0);
        drawRect(rect, 8 + frame * 40, 72, kSize, kSize);
        printf("frame %d unmapped %d\n", frame, unmapped);
        oracleReportError("frame");
    }

    /* An integer texture from the same buffer, rows of 20 texels, skip 2 rows. */
    GLuint counts[20 * 18];
    for (int i = 0; i < 20 * 18; ++i) counts[i] = (GLuint)(i * 97 % 65536);
    glBufferData(GL_PIXEL_UNPACK_BUFFER, sizeof counts, counts, GL_STATIC_DRAW);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 20);
    glPixelStorei(GL_UNPACK_SKIP_ROWS, 2);
    glActiveTexture(GL_TEXTURE1);
    glBindTexture(GL_TEXTURE_2D, tex[1]);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_R32UI, 16, 16, 0, GL_RED_INTEGER, GL_UNSIGNED_INT, OFFSET(4));
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
    glPixelStorei(GL_UNPACK_SKIP_ROWS, 0);
    glUniform1i(useCounts, 1);
    drawRect(rect, 8, 16, 48, 48);
    glBindBuffer(GL_PIXEL_UNPACK_BUFFER, 0);
    oracleReportError("integer-upload");

    /* Read-back through a pack buffer. */
    enum { kPack = kSize * kSize * 4 + 16 * 16 * 4 + 8 * 4 * 16 };
    glBindBuffer(GL_PIXEL_PACK_BUFFER, pbo[1]);
    glBufferData(GL_PIXEL_PACK_BUFFER, kPack, NULL, GL_STREAM_READ);
    glReadPixels(88, 72, kSize, kSize, GL_RGBA, GL_UNSIGNED_BYTE, OFFSET(0));
    glGetTexImage(GL_TEXTURE_2D, 0, GL_RED_INTEGER, GL_UNSIGNED_INT, OFFSET(kSize * kSize * 4));
    glReadPixels(96, 80, 8, 4, GL_RGBA, GL_FLOAT, OFFSET(kSize * kSize * 4 + 16 * 16 * 4));
    oracleReportError("readback");
    const GLubyte *m = (const GLubyte *)glMapBufferRange(GL_PIXEL_PACK_BUFFER, 0, kPack, GL_MAP_READ_BIT);
    if (m) {
        printf("frame-2 readback checksum %08x pixel(5,7) %d %d %d %d\n", checksum(m, kSize * kSize * 4),
               m[(7 * kSize + 5) * 4], m[(7 * kSize + 5) * 4 + 1], m[(7 * kSize + 5) * 4 + 2], m[(7 * kSize + 5) * 4 + 3]);
        GLuint ints[16 * 16];
        memcpy(ints, m + kSize * kSize * 4, sizeof ints);
        printf("integer texels %u %u %u %u checksum %08x\n", ints[0], ints[1], ints[16], ints[255],
               checksum((const GLubyte *)ints, sizeof ints));
        GLfloat f[8 * 4 * 4];
        memcpy(f, m + kSize * kSize * 4 + 16 * 16 * 4, sizeof f);
        printf("float pixel %.4f %.4f %.4f %.4f\n", f[0], f[1], f[2], f[3]);
    }
    oracleReportError("mapped");
    glReadPixels(0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, OFFSET(0));
    oracleReportError("readpixels-while-mapped");
    glUnmapBuffer(GL_PIXEL_PACK_BUFFER);
    glReadPixels(0, 0, kSize, kSize + 40, GL_RGBA, GL_UNSIGNED_BYTE, OFFSET(0));
    oracleReportError("readpixels-past-end");
    glReadPixels(0, 0, 1, 1, GL_RGBA, GL_FLOAT, OFFSET(2));
    oracleReportError("readpixels-misaligned");
    GLint binding = -1;
    glGetIntegerv(GL_PIXEL_PACK_BUFFER_BINDING, &binding);
    printf("pack-binding-is-pbo1 %d\n", binding == (GLint)pbo[1]);
    glBindBuffer(GL_PIXEL_PACK_BUFFER, 0);

    glDeleteBuffers(2, pbo);
    glDeleteBuffers(1, &vbo);
    glDeleteVertexArrays(1, &vao);
    glDeleteTextures(2, tex);
    glDeleteProgram(program);
    oracleReportError("core-done");
    coreOracleEnd(&core);
}
