/* glsl_multitexture.c - two texture units sampled in a GLSL 1.20 fragment shader through
 * sampler2D uniforms (units 0 and 1), texture coordinates from gl_MultiTexCoord0/1 through
 * gl_TextureMatrix[] and gl_TexCoord[]; the second unit's matrix scrolls and scales its
 * coordinates; the vertex colour (gl_Color -> gl_FrontColor) modulates the result. */
#include "glsl_oracle.h"

static const char *kVertex =
    "#version 120\n"
    "void main() {\n"
    "  gl_Position = ftransform();\n"
    "  gl_FrontColor = gl_Color;\n"
    "  gl_TexCoord[0] = gl_TextureMatrix[0] * gl_MultiTexCoord0;\n"
    "  gl_TexCoord[1] = gl_TextureMatrix[1] * gl_MultiTexCoord1;\n"
    "}\n";

static const char *kFragment =
    "#version 120\n"
    "uniform sampler2D base;\n"
    "uniform sampler2D detail;\n"
    "uniform float mixAmount;\n"
    "void main() {\n"
    "  vec4 a = texture2D(base, gl_TexCoord[0].st);\n"
    "  vec4 b = texture2D(detail, gl_TexCoord[1].st);\n"
    "  gl_FragColor = gl_Color * mix(a, a * b * 1.6, mixAmount);\n"
    "}\n";

void draw(void)
{
    glClearColor(0.1f, 0.1f, 0.1f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    GLuint tex[2];
    glGenTextures(2, tex);
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D, tex[0]);
    const GLubyte a[4] = {230, 200, 60, 255}, b[4] = {40, 90, 200, 255};
    oracleCheckerTexture2D(64, 8, a, b);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glActiveTexture(GL_TEXTURE1);
    glBindTexture(GL_TEXTURE_2D, tex[1]);
    GLubyte gradient[32][32][4];
    for (int y = 0; y < 32; ++y)
        for (int x = 0; x < 32; ++x) {
            gradient[y][x][0] = (GLubyte)(x * 8);
            gradient[y][x][1] = (GLubyte)(255 - y * 8);
            gradient[y][x][2] = (GLubyte)((x + y) * 4);
            gradient[y][x][3] = 255;
        }
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 32, 32, 0, GL_RGBA, GL_UNSIGNED_BYTE, gradient);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glMatrixMode(GL_TEXTURE);
    glLoadIdentity();
    glTranslatef(0.25f, 0.1f, 0.0f);
    glScalef(1.5f, 1.5f, 1.0f);
    glActiveTexture(GL_TEXTURE0);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(45.0, (double)kOracleWidth / kOracleHeight, 1.0, 20.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(0.0f, 0.0f, -3.2f);
    glRotatef(-35.0f, 1.0f, 0.0f, 0.0f);
    GLuint p = glslProgram("multitexture", kVertex, kFragment, NULL);
    glUniform1i(glGetUniformLocation(p, "base"), 0);
    glUniform1i(glGetUniformLocation(p, "detail"), 1);
    glUniform1f(glGetUniformLocation(p, "mixAmount"), 0.75f);
    glBegin(GL_TRIANGLES);
    const float v[4][2] = {{-1.4f, -1.1f}, {1.4f, -1.1f}, {1.4f, 1.1f}, {-1.4f, 1.1f}};
    const float t[4][2] = {{0.0f, 0.0f}, {2.0f, 0.0f}, {2.0f, 2.0f}, {0.0f, 2.0f}};
    const float col[4][3] = {{1.0f, 0.9f, 0.8f}, {0.8f, 1.0f, 0.9f}, {0.9f, 0.8f, 1.0f}, {1.0f, 1.0f, 1.0f}};
    const int order[6] = {0, 1, 2, 0, 2, 3};
    for (int k = 0; k < 6; ++k) {
        int i = order[k];
        glColor3fv(col[i]);
        glMultiTexCoord2f(GL_TEXTURE0, t[i][0], t[i][1]);
        glMultiTexCoord2f(GL_TEXTURE1, t[i][0] * 0.5f, t[i][1] * 0.5f);
        glVertex2f(v[i][0], v[i][1]);
    }
    glEnd();
    glUseProgram(0);
    oracleReportError("after-draw");
}
