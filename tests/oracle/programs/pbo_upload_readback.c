/* pbo_upload_readback.c - GL 2.1 pixel buffer objects in a compatibility context: texture
 * uploads (glTexImage2D / glTexSubImage2D / glTexImage3D) from a pixel unpack buffer with
 * non-trivial unpack state (row length, skip pixels / rows / images, image height, alignment,
 * BGRA and 4_4_4_4 data), glDrawPixels, glBitmap, glPolygonStipple and glPixelMapfv from the
 * buffer, glReadPixels / glGetTexImage / glGetPolygonStipple / glGetPixelMapfv into a pixel pack
 * buffer read back with glMapBuffer (checksums and pixels printed), and a display list compiled
 * with an unpack buffer bound whose buffer is then overwritten before glCallList: the list draws
 * the data of compile time. */
#include "oracle.h"

#define OFFSET(n) ((GLvoid *)(size_t)(n))

static unsigned checksum(const GLubyte *p, size_t n)
{
    unsigned h = 2166136261u;
    for (size_t i = 0; i < n; ++i) h = (h ^ p[i]) * 16777619u;
    return h;
}

static void printMapped(const char *label, GLenum target, size_t n)
{
    const GLubyte *m = (const GLubyte *)glMapBuffer(target, GL_READ_ONLY);
    if (!m) {
        printf("%s unmappable\n", label);
        return;
    }
    printf("%s checksum %08x first %d %d %d %d last %d\n", label, checksum(m, n), m[0], m[1], m[2], m[3], m[n - 1]);
    glUnmapBuffer(target);
}

static void resetUnpack(void)
{
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, 0);
    glPixelStorei(GL_UNPACK_SKIP_ROWS, 0);
    glPixelStorei(GL_UNPACK_SKIP_IMAGES, 0);
    glPixelStorei(GL_UNPACK_IMAGE_HEIGHT, 0);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    glPixelStorei(GL_UNPACK_LSB_FIRST, GL_FALSE);
}

static void texturedQuad(GLuint tex, int x0, int y0, int x1, int y1)
{
    glBindTexture(GL_TEXTURE_2D, tex);
    glEnable(GL_TEXTURE_2D);
    glBegin(GL_QUADS);
    glTexCoord2f(0, 0); glVertex2i(x0, y0);
    glTexCoord2f(1, 0); glVertex2i(x1, y0);
    glTexCoord2f(1, 1); glVertex2i(x1, y1);
    glTexCoord2f(0, 1); glVertex2i(x0, y1);
    glEnd();
    glDisable(GL_TEXTURE_2D);
}

void draw(void)
{
    glClearColor(0.15f, 0.15f, 0.2f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, kOracleWidth, 0, kOracleHeight, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);

    /* One unpack buffer holding a 40-texel-wide RGBA picture starting at byte 64. */
    enum { kRowTexels = 40, kRows = 24, kBase = 64 };
    static GLubyte source[kBase + kRowTexels * kRows * 4 + 64];
    for (size_t i = 0; i < sizeof source; ++i) source[i] = (GLubyte)(i * 37 + (i >> 7) * 11);
    for (int y = 0; y < kRows; ++y)
        for (int x = 0; x < kRowTexels; ++x) {
            GLubyte *t = source + kBase + (y * kRowTexels + x) * 4;
            t[0] = (GLubyte)(x * 6); t[1] = (GLubyte)(y * 10); t[2] = (GLubyte)(((x / 4 + y / 4) & 1) * 200 + 30); t[3] = 255;
        }
    GLuint buffers[4];
    glGenBuffers(4, buffers);
    glBindBuffer(GL_PIXEL_UNPACK_BUFFER, buffers[0]);
    glBufferData(GL_PIXEL_UNPACK_BUFFER, sizeof source, source, GL_STATIC_DRAW);

    /* glTexImage2D: 16x16 texels from (3, 2) of the picture. */
    GLuint tex[3];
    glGenTextures(3, tex);
    glBindTexture(GL_TEXTURE_2D, tex[0]);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, kRowTexels);
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, 3);
    glPixelStorei(GL_UNPACK_SKIP_ROWS, 2);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, 16, 16, 0, GL_RGBA, GL_UNSIGNED_BYTE, OFFSET(kBase));
    oracleReportError("teximage-from-pbo");
    /* glTexSubImage2D: a 6x5 BGRA patch (rows of 7 texels) and a 4x4 RGBA 4_4_4_4 patch (4-bit
     * components expand exactly both ways; 5-bit ones round differently in Mesa). */
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 7);
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, 0);
    glPixelStorei(GL_UNPACK_SKIP_ROWS, 0);
    glTexSubImage2D(GL_TEXTURE_2D, 0, 4, 4, 6, 5, GL_BGRA, GL_UNSIGNED_BYTE, OFFSET(12));
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 2);
    glTexSubImage2D(GL_TEXTURE_2D, 0, 11, 10, 4, 4, GL_RGBA, GL_UNSIGNED_SHORT_4_4_4_4, OFFSET(200));
    oracleReportError("texsubimage-from-pbo");
    resetUnpack();
    texturedQuad(tex[0], 4, 66, 52, 114);

    /* glTexImage3D: 3 images of 4x4 RGBA, image height 6, one skipped image. */
    glBindTexture(GL_TEXTURE_3D, tex[2]);
    glPixelStorei(GL_UNPACK_IMAGE_HEIGHT, 6);
    glPixelStorei(GL_UNPACK_SKIP_IMAGES, 1);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 5);
    glTexImage3D(GL_TEXTURE_3D, 0, GL_RGBA8, 4, 4, 3, 0, GL_RGBA, GL_UNSIGNED_BYTE, OFFSET(8));
    oracleReportError("teximage3d-from-pbo");
    resetUnpack();
    glBindBuffer(GL_PIXEL_UNPACK_BUFFER, 0);
    GLubyte volume[4 * 4 * 3 * 4];
    glGetTexImage(GL_TEXTURE_3D, 0, GL_RGBA, GL_UNSIGNED_BYTE, volume);
    printf("teximage3d checksum %08x\n", checksum(volume, sizeof volume));
    glBindBuffer(GL_PIXEL_UNPACK_BUFFER, buffers[0]);

    /* glDrawPixels: 13x9 RGB bytes, alignment 1, zoomed 3x. */
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glPixelZoom(3.0f, 3.0f);
    glWindowPos2i(60, 70);
    glDrawPixels(13, 9, GL_RGB, GL_UNSIGNED_BYTE, OFFSET(kBase + 5));
    glPixelZoom(1.0f, 1.0f);
    resetUnpack();
    oracleReportError("drawpixels-from-pbo");

    /* glBitmap: 20x20 bits, LSB first, 4-byte rows, skip 3 pixels and 2 rows. */
    glPixelStorei(GL_UNPACK_LSB_FIRST, GL_TRUE);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 32);
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, 3);
    glPixelStorei(GL_UNPACK_SKIP_ROWS, 2);
    glColor3f(1.0f, 0.9f, 0.2f);
    glWindowPos2i(110, 72);
    glBitmap(20, 20, 0, 0, 22, 0, OFFSET(300));
    glBitmap(20, 20, 0, 0, 0, 0, OFFSET(301));
    resetUnpack();
    oracleReportError("bitmap-from-pbo");

    /* glPolygonStipple from the buffer. */
    glPolygonStipple(OFFSET(kBase + 3));
    glEnable(GL_POLYGON_STIPPLE);
    glColor3f(0.3f, 0.9f, 0.9f);
    glRecti(4, 4, 60, 56);
    glDisable(GL_POLYGON_STIPPLE);
    oracleReportError("stipple-from-pbo");

    /* glPixelMapfv from the buffer (a 4-entry ramp), read back into a pack buffer. */
    const GLfloat ramp[4] = {0.0f, 0.25f, 0.75f, 1.0f};
    glBufferSubData(GL_PIXEL_UNPACK_BUFFER, 0, sizeof ramp, ramp);
    glPixelMapfv(GL_PIXEL_MAP_I_TO_G, 4, OFFSET(0));
    glBufferSubData(GL_PIXEL_UNPACK_BUFFER, 0, 16, source);

    /* Pack buffer: glReadPixels of the drawn pixels with pack row length 20, skips 2 / 1. */
    enum { kPackSize = 20 * 10 * 4 + 64 };
    GLubyte fill[kPackSize];
    for (int i = 0; i < kPackSize; ++i) fill[i] = (GLubyte)(i ^ 0x5a);
    glBindBuffer(GL_PIXEL_PACK_BUFFER, buffers[1]);
    glBufferData(GL_PIXEL_PACK_BUFFER, kPackSize, fill, GL_STREAM_READ);
    glPixelStorei(GL_PACK_ROW_LENGTH, 20);
    glPixelStorei(GL_PACK_SKIP_PIXELS, 2);
    glPixelStorei(GL_PACK_SKIP_ROWS, 1);
    glReadPixels(60, 70, 16, 8, GL_RGBA, GL_UNSIGNED_BYTE, OFFSET(0));
    oracleReportError("readpixels-into-pbo");
    printMapped("readpixels", GL_PIXEL_PACK_BUFFER, kPackSize);
    glPixelStorei(GL_PACK_ROW_LENGTH, 0);
    glPixelStorei(GL_PACK_SKIP_PIXELS, 0);
    glPixelStorei(GL_PACK_SKIP_ROWS, 0);
    /* glReadPixels as GL_BGRA at an offset, and as luminance floats. */
    glReadPixels(61, 71, 5, 3, GL_BGRA, GL_UNSIGNED_BYTE, OFFSET(400));
    glReadPixels(110, 72, 4, 2, GL_LUMINANCE, GL_FLOAT, OFFSET(600));
    printMapped("readpixels-bgra-float", GL_PIXEL_PACK_BUFFER, kPackSize);
    /* glGetTexImage of the uploaded texture, RGB rows padded to 8 bytes. */
    glPixelStorei(GL_PACK_ALIGNMENT, 8);
    glBindBuffer(GL_PIXEL_PACK_BUFFER, buffers[2]);
    glBufferData(GL_PIXEL_PACK_BUFFER, 16 * 48 + 8, NULL, GL_STREAM_READ);
    glBindTexture(GL_TEXTURE_2D, tex[0]);
    glGetTexImage(GL_TEXTURE_2D, 0, GL_RGB, GL_UNSIGNED_BYTE, OFFSET(8));
    oracleReportError("getteximage-into-pbo");
    {
        const GLubyte *m = (const GLubyte *)glMapBuffer(GL_PIXEL_PACK_BUFFER, GL_READ_ONLY);
        if (m) {
            printf("getteximage checksum %08x texel(5,6) %d %d %d\n", checksum(m + 8, 16 * 48), m[8 + 6 * 48 + 15],
                   m[8 + 6 * 48 + 16], m[8 + 6 * 48 + 17]);
            glUnmapBuffer(GL_PIXEL_PACK_BUFFER);
        }
    }
    glPixelStorei(GL_PACK_ALIGNMENT, 4);
    /* glGetPolygonStipple and glGetPixelMapfv into the same buffer. */
    glGetPolygonStipple(OFFSET(0));
    glGetPixelMapfv(GL_PIXEL_MAP_I_TO_G, OFFSET(128));
    oracleReportError("getstipple-getpixelmap-into-pbo");
    {
        const GLubyte *m = (const GLubyte *)glMapBuffer(GL_PIXEL_PACK_BUFFER, GL_READ_ONLY);
        if (m) {
            GLfloat map[4];
            memcpy(map, m + 128, sizeof map);
            printf("stipple checksum %08x row0 %d %d %d %d map %g %g %g %g\n", checksum(m, 128), m[0], m[1], m[2], m[3],
                   map[0], map[1], map[2], map[3]);
            glUnmapBuffer(GL_PIXEL_PACK_BUFFER);
        }
    }
    glBindBuffer(GL_PIXEL_PACK_BUFFER, 0);
    GLfloat identity[1] = {0.0f};
    glBindBuffer(GL_PIXEL_UNPACK_BUFFER, 0);
    glPixelMapfv(GL_PIXEL_MAP_I_TO_G, 1, identity);

    /* A display list compiled with an unpack buffer bound: its data are read at compile time. */
    GLubyte red[16 * 16 * 4], green[16 * 16 * 4];
    for (int i = 0; i < 16 * 16; ++i) {
        red[i * 4] = 230; red[i * 4 + 1] = (GLubyte)(i & 0x3f); red[i * 4 + 2] = (GLubyte)(i >> 2); red[i * 4 + 3] = 255;
        green[i * 4] = 0; green[i * 4 + 1] = 255; green[i * 4 + 2] = 0; green[i * 4 + 3] = 255;
    }
    glBindBuffer(GL_PIXEL_UNPACK_BUFFER, buffers[3]);
    glBufferData(GL_PIXEL_UNPACK_BUFFER, sizeof red, red, GL_STREAM_DRAW);
    GLuint list = glGenLists(1);
    glNewList(list, GL_COMPILE);
    glWindowPos2i(66, 8);
    glPixelZoom(2.0f, 2.0f);
    glDrawPixels(16, 16, GL_RGBA, GL_UNSIGNED_BYTE, OFFSET(0));
    glPixelZoom(1.0f, 1.0f);
    glBindTexture(GL_TEXTURE_2D, tex[1]);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, 8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, OFFSET(0));
    glTexSubImage2D(GL_TEXTURE_2D, 0, 2, 2, 4, 4, GL_RGBA, GL_UNSIGNED_BYTE, OFFSET(512));
    glEndList();
    oracleReportError("list-compiled");
    glBufferSubData(GL_PIXEL_UNPACK_BUFFER, 0, sizeof green, green);
    glCallList(list);
    oracleReportError("list-called");
    glBindBuffer(GL_PIXEL_UNPACK_BUFFER, 0);
    glBindTexture(GL_TEXTURE_2D, tex[1]);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    texturedQuad(tex[1], 110, 10, 150, 50);
    GLubyte px[4] = {0};
    glReadPixels(70, 12, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
    printf("list-drawpixels pixel %d %d %d %d\n", px[0], px[1], px[2], px[3]);
    GLubyte texels[8 * 8 * 4];
    glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels);
    printf("list-texture checksum %08x texel(0,0) %d %d %d texel(3,3) %d %d %d\n", checksum(texels, sizeof texels),
           texels[0], texels[1], texels[2], texels[(3 * 8 + 3) * 4], texels[(3 * 8 + 3) * 4 + 1], texels[(3 * 8 + 3) * 4 + 2]);

    glDeleteLists(list, 1);
    glDeleteTextures(3, tex);
    glDeleteBuffers(4, buffers);
    oracleReportError("done");
}
