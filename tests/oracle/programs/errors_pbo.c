/* errors_pbo.c - GL 2.1 pixel buffer objects (ARB_pixel_buffer_object): the binding points and
 * their queries, deletion unbinding, glPushClientAttrib(GL_CLIENT_PIXEL_STORE_BIT), and the
 * INVALID_OPERATION of every pixel command whose access through a bound pack / unpack buffer
 * would pass the buffer's end (computed with the full store modes), is misaligned for the type,
 * or uses a mapped buffer; offset 0 (NULL) is a valid offset. Errors only; a small image. */
#include "oracle.h"

#define OFFSET(n) ((GLvoid *)(size_t)(n))

static void report(const char *label) { oracleReportError(label); }

void draw(void)
{
    glClearColor(0.1f, 0.2f, 0.3f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    GLuint b[4];
    glGenBuffers(4, b);

    /* Bindings and queries. */
    glBindBuffer(GL_PIXEL_PACK_BUFFER, b[0]);
    report("bind-pack");
    glBindBufferARB(GL_PIXEL_UNPACK_BUFFER_ARB, b[1]);
    report("bind-unpack-arb");
    oracleReportInteger("pack-binding", GL_PIXEL_PACK_BUFFER_BINDING, 1);
    oracleReportInteger("unpack-binding", GL_PIXEL_UNPACK_BUFFER_BINDING, 1);
    GLint64 i64 = -1;
    glGetInteger64v(GL_PIXEL_UNPACK_BUFFER_BINDING, &i64);
    printf("unpack-binding-64 %d\n", (int)i64);
    GLboolean bv = 7;
    glGetBooleanv(GL_PIXEL_PACK_BUFFER_BINDING, &bv);
    printf("pack-binding-bool %d\n", bv);
    GLfloat fv = -1;
    glGetFloatv(GL_PIXEL_UNPACK_BUFFER_BINDING, &fv);
    printf("unpack-binding-float %g\n", fv);
    report("queries");

    /* Buffer commands on the two targets. */
    GLubyte bytes[256];
    for (int i = 0; i < 256; ++i) bytes[i] = (GLubyte)(i * 7 + 1);
    glBufferData(GL_PIXEL_UNPACK_BUFFER, 256, bytes, GL_STREAM_DRAW);
    glBufferData(GL_PIXEL_PACK_BUFFER, 64, NULL, GL_STREAM_READ);
    report("buffer-data");
    GLint size = 0, usage = 0;
    glGetBufferParameteriv(GL_PIXEL_UNPACK_BUFFER, GL_BUFFER_SIZE, &size);
    glGetBufferParameteriv(GL_PIXEL_PACK_BUFFER, GL_BUFFER_USAGE, &usage);
    printf("unpack-size %d pack-usage 0x%04X\n", size, usage);
    glBufferSubData(GL_PIXEL_UNPACK_BUFFER, 250, 10, bytes);
    report("subdata-past-end");
    GLubyte got[4] = {0};
    glGetBufferSubData(GL_PIXEL_UNPACK_BUFFER, 3, 4, got);
    printf("get-subdata %d %d %d %d\n", got[0], got[1], got[2], got[3]);
    glBindBuffer(GL_COPY_READ_BUFFER, b[1]);
    glCopyBufferSubData(GL_COPY_READ_BUFFER, GL_PIXEL_PACK_BUFFER, 16, 0, 32);
    report("copy-to-pack");
    glBindBuffer(GL_COPY_READ_BUFFER, 0);
    GLubyte *m = (GLubyte *)glMapBufferRange(GL_PIXEL_PACK_BUFFER, 4, 8, GL_MAP_READ_BIT);
    printf("map-range %d %d\n", m ? m[0] : -1, m ? m[7] : -1);
    glUnmapBuffer(GL_PIXEL_PACK_BUFFER);
    report("map-range");

    /* Unpack: glTexImage2D / glTexSubImage2D with the full store modes. */
    GLuint tex;
    glGenTextures(1, &tex);
    glBindTexture(GL_TEXTURE_2D, tex);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
    report("teximage-offset0-256");     /* exactly 8*8*4 = 256 bytes */
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, OFFSET(1));
    report("teximage-offset1-past-end");
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, OFFSET(1));
    report("teximage-offset1-fits");
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 0, GL_RGBA, GL_UNSIGNED_SHORT, OFFSET(2));
    report("teximage-ushort-offset2");
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 2, 2, 0, GL_RGBA, GL_UNSIGNED_SHORT, OFFSET(3));
    report("teximage-ushort-offset3");
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 2, 2, 0, GL_RGBA, GL_FLOAT, OFFSET(6));
    report("teximage-float-offset6");
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 2, 2, 0, GL_RGB, GL_UNSIGNED_SHORT_5_6_5, OFFSET(1));
    report("teximage-565-offset1");
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 2, 2, 0, GL_RGBA, GL_UNSIGNED_INT_8_8_8_8, OFFSET(2));
    report("teximage-8888-offset2");
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 16);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
    report("teximage-rowlength16-fits"); /* 3*64 + 16 = 208 */
    glPixelStorei(GL_UNPACK_SKIP_ROWS, 1);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
    report("teximage-skiprows1-fits");  /* 4*64 + 16 = 272 > 256 */
    glPixelStorei(GL_UNPACK_SKIP_ROWS, 0);
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, 11);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
    report("teximage-skippixels11");   /* 44 + 208 = 252 */
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, 13);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
    report("teximage-skippixels13");   /* 52 + 208 = 260 */
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, 0);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 8);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 5, 8, 0, GL_RGB, GL_UNSIGNED_BYTE, NULL);
    report("teximage-align8-rgb5x8");  /* rows of 16: 7*16 + 15 = 127 */
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 5, 16, 0, GL_RGB, GL_UNSIGNED_BYTE, NULL);
    report("teximage-align8-rgb5x16"); /* 15*16 + 15 = 255 */
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 5, 17, 0, GL_RGB, GL_UNSIGNED_BYTE, NULL);
    report("teximage-align8-rgb5x17"); /* 16*16 + 15 = 271 */
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
    glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, 8, 8, GL_RGBA, GL_UNSIGNED_BYTE, OFFSET(0));
    report("texsubimage-fits");
    glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, 8, 8, GL_RGBA, GL_UNSIGNED_BYTE, OFFSET(4));
    report("texsubimage-past-end");
    glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, 2, 2, GL_RGBA, GL_FLOAT, OFFSET(2));
    report("texsubimage-float-misaligned");
    glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, 0, 0, GL_RGBA, GL_UNSIGNED_BYTE, OFFSET(1000));
    report("texsubimage-empty-far");
    glTexSubImage2D(GL_TEXTURE_2D, 0, 6, 6, 4, 4, GL_RGBA, GL_UNSIGNED_BYTE, OFFSET(1000));
    report("texsubimage-bad-rect-first");
    GLuint tex3;
    glGenTextures(1, &tex3);
    glBindTexture(GL_TEXTURE_3D, tex3);
    glPixelStorei(GL_UNPACK_IMAGE_HEIGHT, 4);
    glTexImage3D(GL_TEXTURE_3D, 0, GL_RGBA, 2, 2, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
    report("teximage3d-imageheight4-fits"); /* 3*32 + 1*8 + 8 = 112 */
    glPixelStorei(GL_UNPACK_SKIP_IMAGES, 5);
    glTexImage3D(GL_TEXTURE_3D, 0, GL_RGBA, 2, 2, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
    report("teximage3d-skipimages5");       /* 8*32 + 16 = 272 */
    glPixelStorei(GL_UNPACK_SKIP_IMAGES, 0);
    glPixelStorei(GL_UNPACK_IMAGE_HEIGHT, 0);
    glTexImage1D(GL_TEXTURE_1D, 0, GL_RGBA, 64, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
    report("teximage1d-fits");
    glTexImage1D(GL_TEXTURE_1D, 0, GL_RGBA, 64, 0, GL_RGBA, GL_UNSIGNED_BYTE, OFFSET(4));
    report("teximage1d-past-end");
    glTexImage2D(GL_PROXY_TEXTURE_2D, 0, GL_RGBA, 64, 64, 0, GL_RGBA, GL_UNSIGNED_BYTE, OFFSET(4));
    report("proxy-ignores-buffer");

    /* Unpack: glDrawPixels, glBitmap, glPolygonStipple, glPixelMap. */
    glRasterPos2f(-0.9f, -0.9f);
    glDrawPixels(8, 8, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
    report("drawpixels-fits");
    glDrawPixels(8, 9, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
    report("drawpixels-past-end");
    glDrawPixels(2, 2, GL_RGBA, GL_UNSIGNED_SHORT, OFFSET(1));
    report("drawpixels-misaligned");
    glDrawPixels(-1, 2, GL_RGBA, GL_UNSIGNED_BYTE, OFFSET(1000));
    report("drawpixels-negative-first");
    glDrawPixels(0, 2, GL_RGBA, GL_UNSIGNED_BYTE, OFFSET(1000));
    report("drawpixels-empty");
    glBitmap(32, 64, 0, 0, 1, 0, NULL);
    report("bitmap-fits");              /* 64 rows of 4 bytes */
    glBitmap(32, 65, 0, 0, 1, 0, NULL);
    report("bitmap-past-end");
    glBitmap(8, 8, 0, 0, 1, 0, OFFSET(249));
    report("bitmap-offset249");         /* rows of 4 bytes: 249 + 29 > 256 */
    glBitmap(8, 8, 0, 0, 1, 0, OFFSET(3));
    report("bitmap-odd-offset-fits");   /* no alignment for GL_BITMAP */
    glPolygonStipple(NULL);
    report("stipple-fits");             /* 128 bytes */
    glPolygonStipple(OFFSET(129));
    report("stipple-past-end");
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 64);
    glPolygonStipple(NULL);
    report("stipple-rowlength64");      /* 31*8 + 4 = 252 */
    glPixelStorei(GL_UNPACK_SKIP_ROWS, 1);
    glPolygonStipple(NULL);
    report("stipple-rowlength64-skip1");
    glPixelStorei(GL_UNPACK_SKIP_ROWS, 0);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
    glPixelMapfv(GL_PIXEL_MAP_R_TO_R, 64, NULL);
    report("pixelmapfv-fits");
    glPixelMapfv(GL_PIXEL_MAP_R_TO_R, 65, NULL);
    report("pixelmapfv-past-end");
    glPixelMapfv(GL_PIXEL_MAP_R_TO_R, 4, OFFSET(2));
    report("pixelmapfv-misaligned");
    glPixelMapusv(GL_PIXEL_MAP_G_TO_G, 2, OFFSET(254));
    report("pixelmapusv-last-word");
    glPixelMapuiv(GL_PIXEL_MAP_B_TO_B, 2, OFFSET(252));
    report("pixelmapuiv-past-end");
    glPixelMapfv(GL_PIXEL_MAP_R_TO_R, 1, (const GLfloat *)bytes);
    report("pixelmap-client-pointer-as-offset");
    glPixelMapfv(GL_PIXEL_MAP_R_TO_R, 0, NULL);
    report("pixelmap-size0");
    glBindBuffer(GL_PIXEL_UNPACK_BUFFER, 0);
    const GLfloat one = 1.0f;
    glPixelMapfv(GL_PIXEL_MAP_R_TO_R, 1, &one); /* identity again */
    glBindBuffer(GL_PIXEL_UNPACK_BUFFER, b[1]);
    report("pixelmap-restored");

    /* Mapped unpack buffer: every reader fails. */
    glMapBuffer(GL_PIXEL_UNPACK_BUFFER, GL_READ_ONLY);
    glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, 2, 2, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
    report("mapped-texsubimage");
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 2, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
    report("mapped-teximage");
    glDrawPixels(2, 2, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
    report("mapped-drawpixels");
    glBitmap(8, 8, 0, 0, 0, 0, NULL);
    report("mapped-bitmap");
    glPolygonStipple(NULL);
    report("mapped-stipple");
    glPixelMapfv(GL_PIXEL_MAP_A_TO_A, 2, NULL);
    report("mapped-pixelmap");
    glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, 0, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
    report("mapped-texsubimage-empty");
    glUnmapBuffer(GL_PIXEL_UNPACK_BUFFER);
    report("unmapped");

    /* Pack: glReadPixels, glGetTexImage, glGetPolygonStipple, glGetPixelMap (64-byte buffer). */
    glReadPixels(0, 0, 4, 4, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
    report("readpixels-fits");
    glReadPixels(0, 0, 4, 5, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
    report("readpixels-past-end");
    glReadPixels(0, 0, 2, 2, GL_RGBA, GL_UNSIGNED_BYTE, OFFSET(48));
    report("readpixels-at-48");
    glReadPixels(0, 0, 2, 2, GL_RGBA, GL_UNSIGNED_BYTE, OFFSET(49));
    report("readpixels-at-49");
    glReadPixels(0, 0, 1, 1, GL_RGBA, GL_FLOAT, OFFSET(2));
    report("readpixels-float-misaligned");
    glReadPixels(0, 0, 0, 1, GL_RGBA, GL_UNSIGNED_BYTE, OFFSET(4096));
    report("readpixels-empty");
    glGetTexImage(GL_TEXTURE_1D, 5, GL_RGBA, GL_UNSIGNED_BYTE, OFFSET(4096));
    report("getteximage-no-level");
    glReadPixels(0, 0, -1, 1, GL_RGBA, GL_UNSIGNED_BYTE, OFFSET(4096));
    report("readpixels-negative-first");
    glPixelStorei(GL_PACK_ALIGNMENT, 8);
    glReadPixels(0, 0, 3, 3, GL_RGB, GL_UNSIGNED_BYTE, NULL);
    report("readpixels-align8");       /* 2*16 + 9 = 41 */
    glPixelStorei(GL_PACK_SKIP_ROWS, 2);
    glReadPixels(0, 0, 3, 3, GL_RGB, GL_UNSIGNED_BYTE, NULL);
    report("readpixels-align8-skip2"); /* 4*16 + 9 = 73 */
    glPixelStorei(GL_PACK_SKIP_ROWS, 0);
    glPixelStorei(GL_PACK_ALIGNMENT, 4);
    glBindTexture(GL_TEXTURE_2D, tex);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
    glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
    report("getteximage-fits");
    glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, OFFSET(1));
    report("getteximage-past-end");
    glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_SHORT, OFFSET(2));
    report("getteximage-ushort-past-end");
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 2, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
    glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_SHORT, OFFSET(3));
    report("getteximage-ushort-misaligned");
    glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_SHORT, OFFSET(32));
    report("getteximage-ushort-at-32");
    glGetPolygonStipple(NULL);
    report("getstipple-past-end");      /* 128 > 64 */
    glBindBuffer(GL_PIXEL_UNPACK_BUFFER, 0);
    GLfloat ramp[16];
    for (int i = 0; i < 16; ++i) ramp[i] = i / 15.0f;
    glPixelMapfv(GL_PIXEL_MAP_I_TO_R, 16, ramp);
    glBindBuffer(GL_PIXEL_UNPACK_BUFFER, b[1]);
    report("pixelmap-i-to-r");
    glGetPixelMapfv(GL_PIXEL_MAP_I_TO_R, NULL);
    report("getpixelmapfv-fits");
    glGetPixelMapfv(GL_PIXEL_MAP_I_TO_R, OFFSET(4));
    report("getpixelmapfv-past-end");
    glGetPixelMapfv(GL_PIXEL_MAP_I_TO_R, OFFSET(2));
    report("getpixelmapfv-misaligned");
    glGetPixelMapusv(GL_PIXEL_MAP_I_TO_R, OFFSET(32));
    report("getpixelmapusv-fits");
    glGetPixelMapusv(GL_PIXEL_MAP_I_TO_R, OFFSET(33));
    report("getpixelmapusv-misaligned");
    glGetPixelMapuiv(GL_PIXEL_MAP_I_TO_R, OFFSET(8));
    report("getpixelmapuiv-past-end");
    glGetPixelMapuiv(GL_PIXEL_MAP_I_TO_R, NULL);
    report("getpixelmapuiv-fits");
    glMapBuffer(GL_PIXEL_PACK_BUFFER, GL_WRITE_ONLY);
    glReadPixels(0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
    report("mapped-readpixels");
    glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
    report("mapped-getteximage");
    glGetPolygonStipple(NULL);
    report("mapped-getstipple");
    glGetPixelMapfv(GL_PIXEL_MAP_I_TO_R, NULL);
    report("mapped-getpixelmap");
    glUnmapBuffer(GL_PIXEL_PACK_BUFFER);
    glBufferData(GL_PIXEL_PACK_BUFFER, 0, NULL, GL_STREAM_READ);
    glReadPixels(0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
    report("readpixels-empty-store");

    /* glPushClientAttrib(GL_CLIENT_PIXEL_STORE_BIT) saves both bindings; VERTEX_ARRAY does not. */
    glPushClientAttrib(GL_CLIENT_PIXEL_STORE_BIT);
    glBindBuffer(GL_PIXEL_PACK_BUFFER, b[2]);
    glBindBuffer(GL_PIXEL_UNPACK_BUFFER, 0);
    glPopClientAttrib();
    oracleReportInteger("popped-pack", GL_PIXEL_PACK_BUFFER_BINDING, 1);
    oracleReportInteger("popped-unpack", GL_PIXEL_UNPACK_BUFFER_BINDING, 1);
    glPushClientAttrib(GL_CLIENT_VERTEX_ARRAY_BIT);
    glBindBuffer(GL_PIXEL_PACK_BUFFER, b[2]);
    glPopClientAttrib();
    oracleReportInteger("popped-va-pack", GL_PIXEL_PACK_BUFFER_BINDING, 1);
    report("client-attrib");

    /* Deleting a bound buffer unbinds it. */
    glDeleteBuffers(1, &b[2]);
    oracleReportInteger("deleted-pack", GL_PIXEL_PACK_BUFFER_BINDING, 1);
    glDeleteBuffers(1, &b[1]);
    oracleReportInteger("deleted-unpack", GL_PIXEL_UNPACK_BUFFER_BINDING, 1);
    report("deleted");
    glBindBuffer(GL_PIXEL_PACK_BUFFER + 2, b[0]);
    report("bad-target");

    glDeleteTextures(1, &tex);
    glDeleteTextures(1, &tex3);
    glDeleteBuffers(4, b);
    /* Something in the image: a client-memory glDrawPixels after all buffers are gone. */
    GLubyte px[16 * 16 * 4];
    for (int i = 0; i < 16 * 16; ++i) {
        px[i * 4] = (GLubyte)(i * 3); px[i * 4 + 1] = 200; px[i * 4 + 2] = (GLubyte)(255 - i); px[i * 4 + 3] = 255;
    }
    glRasterPos2f(0.0f, 0.0f);
    glDrawPixels(16, 16, GL_RGBA, GL_UNSIGNED_BYTE, px);
    report("client-drawpixels");
}
