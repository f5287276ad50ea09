/* errors_compressed_textures.c - GL 1.3's compressed texture entry points (section 3.8.3) with
 * internal formats that are not compressed formats of the implementation: uncompressed and
 * generic compressed formats are INVALID_ENUM, bad targets INVALID_ENUM, negative sizes and
 * borders INVALID_VALUE, calls inside glBegin/glEnd INVALID_OPERATION; glCompressedTexSubImage*
 * with an uncompressed format is INVALID_ENUM, glGetCompressedTexImage of an uncompressed
 * texture INVALID_OPERATION. The bound texture keeps its image throughout. Every entry point is
 * also looked up through OSMesaGetProcAddress (the ARB names too). */
#include "oracle.h"

static void reportProc(const char *name)
{
    printf("proc %s %s\n", name, OSMesaGetProcAddress(name) ? "found" : "missing");
}

void draw(void)
{
    static GLubyte data[16 * 16 * 4];
    memset(data, 90, sizeof data);
    glClear(GL_COLOR_BUFFER_BIT);
    oracleReportError("initial");
    reportProc("glCompressedTexImage1D");
    reportProc("glCompressedTexImage2D");
    reportProc("glCompressedTexImage3D");
    reportProc("glCompressedTexSubImage1D");
    reportProc("glCompressedTexSubImage2D");
    reportProc("glCompressedTexSubImage3D");
    reportProc("glGetCompressedTexImage");
    reportProc("glCompressedTexImage2DARB");
    reportProc("glGetCompressedTexImageARB");

    GLuint texture;
    glGenTextures(1, &texture);
    glBindTexture(GL_TEXTURE_2D, texture);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, data);
    oracleReportError("plain-image");

    glCompressedTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 8, 8, 0, 256, data);
    oracleReportError("image2d-uncompressed-format");
    glCompressedTexImage2D(GL_TEXTURE_2D, 0, GL_COMPRESSED_RGB, 8, 8, 0, 32, data);
    oracleReportError("image2d-generic-compressed-rgb");
    glCompressedTexImage2D(GL_TEXTURE_2D, 0, GL_COMPRESSED_RGBA, 8, 8, 0, 64, data);
    oracleReportError("image2d-generic-compressed-rgba");
    glCompressedTexImage2D(GL_TEXTURE_2D, 0, 0x1234, 8, 8, 0, 32, data);
    oracleReportError("image2d-bad-format");
    glCompressedTexImage2D(GL_TEXTURE_2D, 0, GL_LUMINANCE, 8, 8, 0, 64, data);
    oracleReportError("image2d-luminance");
    glCompressedTexImage1D(GL_TEXTURE_1D, 0, GL_RGB, 8, 0, 24, data);
    oracleReportError("image1d-uncompressed-format");
    glCompressedTexImage3D(GL_TEXTURE_3D, 0, GL_RGBA, 4, 4, 4, 0, 256, data);
    oracleReportError("image3d-uncompressed-format");
    glCompressedTexImage1D(GL_TEXTURE_1D, 0, GL_COMPRESSED_ALPHA, 8, 0, 8, data);
    oracleReportError("image1d-generic-compressed");
    /* The format is refused before the target, the level, the size and the border. */
    glCompressedTexImage2D(0x1234, 0, GL_RGBA, 8, 8, 0, 256, data);
    oracleReportError("image2d-bad-target");
    glCompressedTexImage2D(GL_TEXTURE_2D, -1, GL_RGBA, 8, 8, 0, 256, data);
    oracleReportError("image2d-negative-level");
    glCompressedTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, -8, 8, 0, 256, data);
    oracleReportError("image2d-negative-width");
    glCompressedTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 8, 8, 1, 256, data);
    oracleReportError("image2d-border");
    glCompressedTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 8, 8, 0, -1, data);
    oracleReportError("image2d-negative-size");
    glCompressedTexImage2D(GL_PROXY_TEXTURE_2D, 0, GL_RGBA, 8, 8, 0, 256, data);
    oracleReportError("image2d-proxy");
    glCompressedTexImage2D(GL_TEXTURE_CUBE_MAP_POSITIVE_X, 0, GL_RGBA, 8, 8, 0, 256, data);
    oracleReportError("image2d-cube-face");
    glCompressedTexImage3D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 4, 0, 256, data);
    oracleReportError("image3d-wrong-target");

    glCompressedTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, 4, 4, GL_RGBA, 64, data);
    oracleReportError("sub2d-uncompressed-format");
    glCompressedTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, 4, 4, GL_COMPRESSED_RGB, 32, data);
    oracleReportError("sub2d-generic-format");
    glCompressedTexSubImage1D(GL_TEXTURE_1D, 0, 0, 4, GL_RGB, 12, data);
    oracleReportError("sub1d-uncompressed-format");
    glCompressedTexSubImage3D(GL_TEXTURE_3D, 0, 0, 0, 0, 4, 4, 4, GL_RGBA, 64, data);
    oracleReportError("sub3d-uncompressed-format");
    glCompressedTexSubImage3D(GL_TEXTURE_3D, 0, 0, 0, 0, 4, 4, 4, GL_COMPRESSED_RGB, 64, data);
    oracleReportError("sub3d-generic-format");
    glCompressedTexSubImage3D(GL_TEXTURE_2D, 0, 0, 0, 0, 4, 4, 4, GL_RGBA, 64, data);
    oracleReportError("sub3d-wrong-target");
    glCompressedTexSubImage2D(0x1234, 0, 0, 0, 4, 4, GL_RGBA, 64, data);
    oracleReportError("sub2d-bad-target");
    glCompressedTexSubImage2D(GL_TEXTURE_CUBE_MAP, 0, 0, 0, 4, 4, GL_RGBA, 64, data);
    oracleReportError("sub2d-cube-map-target");
    glCompressedTexSubImage2D(GL_TEXTURE_CUBE_MAP_POSITIVE_X, 0, 0, 0, 4, 4, GL_RGBA, 64, data);
    oracleReportError("sub2d-cube-face");
    glCompressedTexSubImage2D(GL_TEXTURE_2D, -1, 0, 0, 4, 4, GL_RGBA, 64, data);
    oracleReportError("sub2d-negative-level");
    glCompressedTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, 4, 4, 0x1234, 64, data);
    oracleReportError("sub2d-bad-format");
    glCompressedTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, 4, 4, GL_RGBA, 63, data);
    oracleReportError("sub2d-wrong-size");
    glCompressedTexSubImage1D(GL_TEXTURE_2D, 0, 0, 4, GL_RGBA, 16, data);
    oracleReportError("sub1d-wrong-target");

    GLint compressed = -1;
    glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_COMPRESSED, &compressed);
    printf("texture-compressed %d\n", compressed);
    oracleReportError("query-compressed");
    glGetCompressedTexImage(GL_TEXTURE_2D, 0, data);
    oracleReportError("get-compressed-of-uncompressed");
    glGetCompressedTexImage(0x1234, 0, data);
    oracleReportError("get-compressed-bad-target");
    glGetCompressedTexImage(GL_TEXTURE_2D, -1, data);
    oracleReportError("get-compressed-negative-level");
    glGetCompressedTexImage(GL_TEXTURE_2D, 3, data);
    oracleReportError("get-compressed-missing-level");
    glGetCompressedTexImage(GL_PROXY_TEXTURE_2D, 0, data);
    oracleReportError("get-compressed-proxy");
    glGetCompressedTexImage(GL_TEXTURE_CUBE_MAP, 0, data);
    oracleReportError("get-compressed-cube-map-target");
    glGetCompressedTexImage(GL_TEXTURE_CUBE_MAP_POSITIVE_X, 0, data);
    oracleReportError("get-compressed-missing-cube-face");
    glBindTexture(GL_TEXTURE_1D, texture + 100);
    glTexImage1D(GL_TEXTURE_1D, 0, GL_RGBA, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, data);
    glGetCompressedTexImage(GL_TEXTURE_1D, 0, data);
    oracleReportError("get-compressed-1d-uncompressed");
    glBindTexture(GL_TEXTURE_1D, 0);

    glBegin(GL_TRIANGLES);
    glCompressedTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 8, 8, 0, 256, data);
    glEnd();
    oracleReportError("image2d-inside-begin-end");
    glBegin(GL_TRIANGLES);
    glCompressedTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, 4, 4, GL_RGBA, 64, data);
    glEnd();
    oracleReportError("sub2d-inside-begin-end");

    /* In a display list the error comes when the list executes. */
    GLuint list = glGenLists(1);
    glNewList(list, GL_COMPILE);
    glCompressedTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 8, 8, 0, 256, data);
    glEndList();
    oracleReportError("list-compiled");
    glCallList(list);
    oracleReportError("list-executed");
    glDeleteLists(list, 1);

    GLint width = 0, format = 0;
    glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_WIDTH, &width);
    glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_INTERNAL_FORMAT, &format);
    printf("image-kept %d 0x%04X\n", width, format);
    oracleReportError("final-queries");

    /* The texture still draws. */
    glEnable(GL_TEXTURE_2D);
    glBegin(GL_QUADS);
    glTexCoord2f(0, 0); glVertex2f(-0.8f, -0.8f);
    glTexCoord2f(1, 0); glVertex2f(0.8f, -0.8f);
    glTexCoord2f(1, 1); glVertex2f(0.8f, 0.8f);
    glTexCoord2f(0, 1); glVertex2f(-0.8f, 0.8f);
    glEnd();
    glDeleteTextures(1, &texture);
    GLint formats = -1;
    glGetIntegerv(GL_NUM_COMPRESSED_TEXTURE_FORMATS, &formats);
    printf("num-compressed-formats-nonnegative %d\n", formats >= 0);
}
