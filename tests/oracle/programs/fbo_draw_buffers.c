/* fbo_draw_buffers.c - several colour attachments of an EXT_framebuffer_object: glDrawBuffers
 * (ARB_draw_buffers, written against GL 1.5) sends the single fixed-function colour to three
 * textures at once (cleared together, then a depth-tested scene), glDrawBuffer(COLOR_ATTACHMENT1)
 * alone adds a stripe to one of them, glReadBuffer reads each attachment back; the three
 * textures are then shown side by side in the window. Also the draw-buffer queries and errors. */
#include "oracle.h"

static void quad(float x0, float y0, float x1, float y1, float z)
{
    glBegin(GL_QUADS);
    glVertex3f(x0, y0, z); glVertex3f(x1, y0, z); glVertex3f(x1, y1, z); glVertex3f(x0, y1, z);
    glEnd();
}

void draw(void)
{
    PFNGLGENFRAMEBUFFERSEXTPROC genFramebuffers = (PFNGLGENFRAMEBUFFERSEXTPROC)oracleProc("glGenFramebuffersEXT");
    PFNGLBINDFRAMEBUFFEREXTPROC bindFramebuffer = (PFNGLBINDFRAMEBUFFEREXTPROC)oracleProc("glBindFramebufferEXT");
    PFNGLFRAMEBUFFERTEXTURE2DEXTPROC framebufferTexture2D = (PFNGLFRAMEBUFFERTEXTURE2DEXTPROC)oracleProc("glFramebufferTexture2DEXT");
    PFNGLGENRENDERBUFFERSEXTPROC genRenderbuffers = (PFNGLGENRENDERBUFFERSEXTPROC)oracleProc("glGenRenderbuffersEXT");
    PFNGLBINDRENDERBUFFEREXTPROC bindRenderbuffer = (PFNGLBINDRENDERBUFFEREXTPROC)oracleProc("glBindRenderbufferEXT");
    PFNGLRENDERBUFFERSTORAGEEXTPROC renderbufferStorage = (PFNGLRENDERBUFFERSTORAGEEXTPROC)oracleProc("glRenderbufferStorageEXT");
    PFNGLFRAMEBUFFERRENDERBUFFEREXTPROC framebufferRenderbuffer = (PFNGLFRAMEBUFFERRENDERBUFFEREXTPROC)oracleProc("glFramebufferRenderbufferEXT");
    PFNGLCHECKFRAMEBUFFERSTATUSEXTPROC checkStatus = (PFNGLCHECKFRAMEBUFFERSTATUSEXTPROC)oracleProc("glCheckFramebufferStatusEXT");
    PFNGLDRAWBUFFERSARBPROC drawBuffers = (PFNGLDRAWBUFFERSARBPROC)oracleProc("glDrawBuffersARB");

    GLuint textures[3], framebuffer, depth;
    glGenTextures(3, textures);
    for (int i = 0; i < 3; ++i) {
        glBindTexture(GL_TEXTURE_2D, textures[i]);
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 32, 32, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    }
    genFramebuffers(1, &framebuffer);
    bindFramebuffer(GL_FRAMEBUFFER_EXT, framebuffer);
    for (int i = 0; i < 3; ++i)
        framebufferTexture2D(GL_FRAMEBUFFER_EXT, GL_COLOR_ATTACHMENT0_EXT + i, GL_TEXTURE_2D, textures[i], 0);
    genRenderbuffers(1, &depth);
    bindRenderbuffer(GL_RENDERBUFFER_EXT, depth);
    renderbufferStorage(GL_RENDERBUFFER_EXT, GL_DEPTH_COMPONENT24, 32, 32);
    framebufferRenderbuffer(GL_FRAMEBUFFER_EXT, GL_DEPTH_ATTACHMENT_EXT, GL_RENDERBUFFER_EXT, depth);

    const GLenum three[3] = {GL_COLOR_ATTACHMENT0_EXT, GL_COLOR_ATTACHMENT2_EXT, GL_COLOR_ATTACHMENT1_EXT};
    drawBuffers(3, three);
    oracleReportError("draw-buffers-three");
    printf("framebuffer-status 0x%04X\n", (unsigned)checkStatus(GL_FRAMEBUFFER_EXT));
    oracleReportInteger("draw-buffer0", GL_DRAW_BUFFER0_ARB, 1);
    oracleReportInteger("draw-buffer1", GL_DRAW_BUFFER1_ARB, 1);
    oracleReportInteger("draw-buffer2", GL_DRAW_BUFFER2_ARB, 1);

    glViewport(0, 0, 32, 32);
    glClearColor(0.2f, 0.36f, 0.6f, 1.0f);  /* no x.5 ties: glint rounds clears half up, Mesa to even */
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glColor3f(1.0f, 0.8f, 0.1f);
    quad(-0.8f, -0.8f, 0.4f, 0.4f, 0.2f);
    glColor3f(0.1f, 0.8f, 0.3f);
    glBegin(GL_TRIANGLES);
    glVertex3f(-0.2f, -0.9f, -0.5f); glVertex3f(0.9f, -0.2f, 0.9f); glVertex3f(0.1f, 0.9f, -0.5f);
    glEnd();

    /* Only attachment 1 gets a red stripe. */
    glDrawBuffer(GL_COLOR_ATTACHMENT1_EXT);
    oracleReportInteger("after-draw-buffer0", GL_DRAW_BUFFER0_ARB, 1);
    oracleReportInteger("after-draw-buffer1", GL_DRAW_BUFFER1_ARB, 1);
    glDisable(GL_DEPTH_TEST);
    glColor3f(0.9f, 0.1f, 0.1f);
    quad(-1.0f, 0.6f, 1.0f, 0.9f, 0.0f);
    oracleReportError("stripe");

    /* Each attachment read back at a pixel inside the stripe and one inside the quad. */
    for (int i = 0; i < 3; ++i) {
        GLubyte stripe[4], square[4];
        glReadBuffer(GL_COLOR_ATTACHMENT0_EXT + i);
        glReadPixels(16, 28, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, stripe);
        glReadPixels(6, 6, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, square);
        printf("attachment%d stripe %d %d %d square %d %d %d\n", i, stripe[0], stripe[1], stripe[2], square[0], square[1],
               square[2]);
    }

    /* Errors: a negative count, a buffer twice, a window buffer on a framebuffer object. */
    const GLenum twice[2] = {GL_COLOR_ATTACHMENT0_EXT, GL_COLOR_ATTACHMENT0_EXT};
    drawBuffers(-1, three);
    oracleReportError("draw-buffers-negative");
    drawBuffers(2, twice);
    oracleReportError("draw-buffers-twice");
    const GLenum window[1] = {GL_FRONT_LEFT};
    drawBuffers(1, window);
    oracleReportError("draw-buffers-window-buffer-on-fbo");
    const GLenum bad[1] = {0x1234};
    drawBuffers(1, bad);
    oracleReportError("draw-buffers-bad-enum");
    oracleReportInteger("kept-draw-buffer0", GL_DRAW_BUFFER0_ARB, 1);

    /* The window: the three textures side by side. */
    bindFramebuffer(GL_FRAMEBUFFER_EXT, 0);
    oracleReportInteger("window-draw-buffer0", GL_DRAW_BUFFER0_ARB, 1);
    glViewport(0, 0, kOracleWidth, kOracleHeight);
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glEnable(GL_TEXTURE_2D);
    glColor3f(1.0f, 1.0f, 1.0f);
    for (int i = 0; i < 3; ++i) {
        glBindTexture(GL_TEXTURE_2D, textures[i]);
        float x0 = -0.95f + 0.65f * i;
        glBegin(GL_QUADS);
        glTexCoord2f(0, 0); glVertex2f(x0, -0.6f);
        glTexCoord2f(1, 0); glVertex2f(x0 + 0.6f, -0.6f);
        glTexCoord2f(1, 1); glVertex2f(x0 + 0.6f, 0.6f);
        glTexCoord2f(0, 1); glVertex2f(x0, 0.6f);
        glEnd();
    }
    glDisable(GL_TEXTURE_2D);
    oracleReportError("shown");
}
