/* glsl_frag_data.c - gl_FragData[n] to several draw buffers: a framebuffer object
 * (GL_EXT_framebuffer_object) with three colour textures and a depth renderbuffer, glDrawBuffers
 * naming attachments 0, 2 and 1 (so gl_FragData[1] lands in attachment 2), a GLSL 1.10 shader
 * writing a lit colour, the eye-space normal and a procedural pattern from one pass over a GLU
 * sphere; the three textures are then shown side by side in the window (the third row's quad
 * shows gl_FragData[2] through attachment 1). GL_MAX_DRAW_BUFFERS is printed as >= 3. */
#include "glsl_oracle.h"

static const char *kVertex =
    "#version 110\n"
    "varying vec3 normal;\n"
    "varying vec2 coord;\n"
    "void main() {\n"
    "  normal = gl_NormalMatrix * gl_Normal;\n"
    "  coord = gl_Vertex.xy;\n"
    "  gl_Position = ftransform();\n"
    "}\n";

static const char *kFragment =
    "#version 110\n"
    "varying vec3 normal;\n"
    "varying vec2 coord;\n"
    "void main() {\n"
    "  vec3 n = normalize(normal);\n"
    "  float d = max(dot(n, normalize(vec3(0.3, 0.5, 1.0))), 0.0);\n"
    "  gl_FragData[0] = vec4(vec3(0.9, 0.6, 0.3) * (0.2 + 0.8 * d), 1.0);\n"
    "  gl_FragData[1] = vec4(n * 0.5 + 0.5, 1.0);\n"
    "  float s = step(0.5, fract((coord.x - coord.y) * 2.7));\n"
    "  gl_FragData[2] = vec4(s, 0.3, 1.0 - s, 1.0);\n"
    "}\n";

void draw(void)
{
    GLint maxBuffers = 0;
    glGetIntegerv(GL_MAX_DRAW_BUFFERS, &maxBuffers);
    printf("max draw buffers >= 3: %d\n", maxBuffers >= 3);

    GLuint tex[3], depth, fbo;
    glGenTextures(3, tex);
    for (int i = 0; i < 3; ++i) {
        glBindTexture(GL_TEXTURE_2D, tex[i]);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, 64, 64, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
    }
    glGenRenderbuffersEXT(1, &depth);
    glBindRenderbufferEXT(GL_RENDERBUFFER_EXT, depth);
    glRenderbufferStorageEXT(GL_RENDERBUFFER_EXT, GL_DEPTH_COMPONENT24, 64, 64);
    glGenFramebuffersEXT(1, &fbo);
    glBindFramebufferEXT(GL_FRAMEBUFFER_EXT, fbo);
    for (int i = 0; i < 3; ++i)
        glFramebufferTexture2DEXT(GL_FRAMEBUFFER_EXT, GL_COLOR_ATTACHMENT0_EXT + i, GL_TEXTURE_2D, tex[i], 0);
    glFramebufferRenderbufferEXT(GL_FRAMEBUFFER_EXT, GL_DEPTH_ATTACHMENT_EXT, GL_RENDERBUFFER_EXT, depth);
    printf("complete %d\n", glCheckFramebufferStatusEXT(GL_FRAMEBUFFER_EXT) == GL_FRAMEBUFFER_COMPLETE_EXT);
    GLenum buffers[] = {GL_COLOR_ATTACHMENT0_EXT, GL_COLOR_ATTACHMENT2_EXT, GL_COLOR_ATTACHMENT1_EXT};
    glDrawBuffers(3, buffers);
    GLint db1 = 0;
    glGetIntegerv(GL_DRAW_BUFFER1, &db1);
    printf("draw buffer 1 is attachment 2: %d\n", db1 == GL_COLOR_ATTACHMENT2_EXT);

    glViewport(0, 0, 64, 64);
    glClearColor(0.1f, 0.1f, 0.2f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    GLuint p = glslProgram("frag data", kVertex, kFragment, NULL);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(40.0, 1.0, 1.0, 20.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(0.0f, 0.0f, -5.0f);
    GLUquadric *q = gluNewQuadric();
    gluSphere(q, 1.5, 32, 24);
    gluDeleteQuadric(q);
    glUseProgram(0);
    glDeleteProgram(p);
    glDisable(GL_DEPTH_TEST);

    glBindFramebufferEXT(GL_FRAMEBUFFER_EXT, 0);
    glViewport(0, 0, kOracleWidth, kOracleHeight);
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0.0, 3.0, 0.0, 1.5, -1.0, 1.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glEnable(GL_TEXTURE_2D);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    for (int i = 0; i < 3; ++i) {
        glBindTexture(GL_TEXTURE_2D, tex[i]);
        float x = (float)i;
        glBegin(GL_QUADS);
        glTexCoord2f(0.0f, 0.0f); glVertex2f(x + 0.02f, 0.27f);
        glTexCoord2f(1.0f, 0.0f); glVertex2f(x + 0.98f, 0.27f);
        glTexCoord2f(1.0f, 1.0f); glVertex2f(x + 0.98f, 1.23f);
        glTexCoord2f(0.0f, 1.0f); glVertex2f(x + 0.02f, 1.23f);
        glEnd();
    }
    glDisable(GL_TEXTURE_2D);
    glDeleteFramebuffersEXT(1, &fbo);
    glDeleteRenderbuffersEXT(1, &depth);
    glDeleteTextures(3, tex);
}
