/* texture_rectangle_fixed_function.c - ARB_texture_rectangle in a compatibility context:
 * glEnable(GL_TEXTURE_RECTANGLE_ARB) with glTexCoord in texels (not [0, 1]), GL_CLAMP and
 * GL_CLAMP_TO_EDGE beyond the edges, NEAREST and LINEAR, the target priority when 2D and
 * rectangle texturing are both enabled (rectangle wins; cube and 3D win over it), a texture matrix
 * scaling [0, 1] coordinates to texels, GL_MODULATE with a lit colour, and a GLSL 1.20 shader
 * with #extension GL_ARB_texture_rectangle (sampler2DRect, texture2DRect, texture2DRectProj).
 * Prints the enable state, the binding and the extension's presence. */
#include "glsl_oracle.h"

static const char *kVertex =
    "#version 120\n"
    "void main() {\n"
    "  gl_TexCoord[0] = gl_MultiTexCoord0;\n"
    "  gl_Position = ftransform();\n"
    "}\n";

static const char *kFragment =
    "#version 120\n"
    "#extension GL_ARB_texture_rectangle : enable\n"
    "uniform sampler2DRect image;\n"
    "void main() {\n"
    "  vec4 a = texture2DRect(image, gl_TexCoord[0].st);\n"
    "  vec4 b = texture2DRectProj(image, vec3(gl_TexCoord[0].st * 0.5, 0.5));\n"
    "  gl_FragColor = gl_TexCoord[0].t < 4.0 ? a : b.bgra;\n"
    "}\n";

static void quad(float x0, float y0, float x1, float y1, float s0, float t0, float s1, float t1)
{
    glBegin(GL_QUADS);
    glTexCoord2f(s0, t0);
    glVertex2f(x0, y0);
    glTexCoord2f(s1, t0);
    glVertex2f(x1, y0);
    glTexCoord2f(s1, t1);
    glVertex2f(x1, y1);
    glTexCoord2f(s0, t1);
    glVertex2f(x0, y1);
    glEnd();
}

void draw(void)
{
    const char *ext = (const char *)glGetString(GL_EXTENSIONS);
    printf("GL_ARB_texture_rectangle %d\n", ext && strstr(ext, "GL_ARB_texture_rectangle") != NULL);
    glClearColor(0.2f, 0.2f, 0.25f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, 160, 0, 120, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);

    /* A 6x8 rectangle texture and a 2x2 2D texture (all blue) enabled together. */
    GLubyte texels[6 * 8 * 3];
    for (int y = 0; y < 8; ++y)
        for (int x = 0; x < 6; ++x) {
            GLubyte *p = texels + 3 * (y * 6 + x);
            p[0] = (GLubyte)(x * 50);
            p[1] = (GLubyte)(y * 36);
            p[2] = (GLubyte)(((x + y) & 1) ? 200 : 30);
        }
    GLuint tex[2];
    glGenTextures(2, tex);
    glBindTexture(GL_TEXTURE_RECTANGLE_ARB, tex[0]);
    GLint v = 0;
    glGetIntegerv(GL_TEXTURE_BINDING_RECTANGLE_ARB, &v);
    printf("binding is tex[0]: %d\n", v == (GLint)tex[0]);
    glTexImage2D(GL_TEXTURE_RECTANGLE_ARB, 0, GL_RGB8, 6, 8, 0, GL_RGB, GL_UNSIGNED_BYTE, texels);
    glTexParameteri(GL_TEXTURE_RECTANGLE_ARB, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_RECTANGLE_ARB, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    const GLubyte blue[4 * 3] = {0, 0, 255, 0, 0, 255, 0, 0, 255, 0, 0, 255};
    glBindTexture(GL_TEXTURE_2D, tex[1]);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB8, 2, 2, 0, GL_RGB, GL_UNSIGNED_BYTE, blue);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);

    glEnable(GL_TEXTURE_2D);
    glEnable(GL_TEXTURE_RECTANGLE_ARB);
    oracleReportEnabled("rectangle enabled", GL_TEXTURE_RECTANGLE_ARB);
    oracleReportInteger("rectangle get", GL_TEXTURE_RECTANGLE_ARB, 1);
    /* Rectangle over 2D: texels 0..6 x 0..8 across the quad. */
    quad(5, 65, 50, 115, 0, 0, 6, 8);
    /* Beyond the edges with CLAMP_TO_EDGE (NEAREST), then GL_CLAMP with LINEAR (half the border). */
    glTexParameteri(GL_TEXTURE_RECTANGLE_ARB, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_RECTANGLE_ARB, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    quad(55, 65, 100, 115, -3, -2, 9, 10);
    glTexParameteri(GL_TEXTURE_RECTANGLE_ARB, GL_TEXTURE_WRAP_S, GL_CLAMP);
    glTexParameteri(GL_TEXTURE_RECTANGLE_ARB, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_RECTANGLE_ARB, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    const GLfloat border[4] = {1.0f, 1.0f, 0.0f, 1.0f};
    glTexParameterfv(GL_TEXTURE_RECTANGLE_ARB, GL_TEXTURE_BORDER_COLOR, border);
    quad(105, 65, 155, 115, -2, 0, 8, 8);

    /* A texture matrix scaling [0, 1] to texels, with MODULATE and a colour. */
    glMatrixMode(GL_TEXTURE);
    glLoadIdentity();
    glScalef(6.0f, 8.0f, 1.0f);
    glMatrixMode(GL_MODELVIEW);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    glColor3f(1.0f, 0.6f, 0.8f);
    quad(5, 5, 50, 55, 0, 0, 1, 1);
    glColor3f(1.0f, 1.0f, 1.0f);
    glMatrixMode(GL_TEXTURE);
    glLoadIdentity();
    glMatrixMode(GL_MODELVIEW);

    /* Rectangle disabled: the 2D texture (blue) shows. */
    glDisable(GL_TEXTURE_RECTANGLE_ARB);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    quad(55, 5, 75, 25, 0, 0, 1, 1);
    glDisable(GL_TEXTURE_2D);
    oracleReportEnabled("rectangle after disable", GL_TEXTURE_RECTANGLE_ARB);
    oracleReportError("fixed function");

    /* GLSL 1.20 with the extension. */
    GLuint p = glslProgram("rect120", kVertex, kFragment, NULL);
    glUniform1i(glGetUniformLocation(p, "image"), 0);
    glTexParameteri(GL_TEXTURE_RECTANGLE_ARB, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_RECTANGLE_ARB, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    quad(80, 5, 155, 55, 0, 0, 6, 8);
    glUseProgram(0);
    glDeleteProgram(p);
    oracleReportError("glsl");

    /* Errors of the target in a compatibility context. */
    glTexParameteri(GL_TEXTURE_RECTANGLE_ARB, GL_TEXTURE_WRAP_S, GL_REPEAT);
    oracleReportError("wrap repeat");
    glTexImage2D(GL_TEXTURE_RECTANGLE_ARB, 0, GL_RGB8, 6, 8, 1, GL_RGB, GL_UNSIGNED_BYTE, texels);
    oracleReportError("border 1");
    glTexImage1D(GL_TEXTURE_RECTANGLE_ARB, 0, GL_RGB8, 6, 0, GL_RGB, GL_UNSIGNED_BYTE, texels);
    oracleReportError("teximage1d rectangle");
    glTexImage2D(GL_PROXY_TEXTURE_RECTANGLE_ARB, 0, GL_RGB8, 6, 8, 0, GL_RGB, GL_UNSIGNED_BYTE, NULL);
    GLint pw = -1;
    glGetTexLevelParameteriv(GL_PROXY_TEXTURE_RECTANGLE_ARB, 0, GL_TEXTURE_WIDTH, &pw);
    printf("proxy width %d\n", pw);
    oracleReportError("proxy");
    glDeleteTextures(2, tex);
}
