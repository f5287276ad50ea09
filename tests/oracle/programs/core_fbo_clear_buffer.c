/* core_fbo_clear_buffer.c - per draw buffer state in a 3.3 core context: an FBO with two RGBA8
 * texture attachments (drawn to as draw buffers 0 and 1 by a program with two outputs) and a
 * DEPTH24_STENCIL8 renderbuffer. glClearBufferfv gives each colour buffer its own colour (one of
 * them scissored, one with a glColorMaski mask), glClearBufferfi the depth and stencil;
 * glColorMaski and glEnablei / glBlendFunci / glBlendEquationi give the two buffers different
 * masks and blending while one rectangle is drawn; the depth and stencil cleared values decide
 * what later rectangles pass. The two textures are then shown side by side. Prints pixels of
 * both buffers and the indexed state queries. */
#include "core_fbo_oracle.h"

static void printBuffer(const char *label, GLenum buffer, int x, int y)
{
    glReadBuffer(buffer);
    corePrintPixel(label, x, y);
}

void draw(void)
{
    CoreOracle core;
    if (!coreOracleBegin(&core, 3, 3)) return;
    CoreDraw d;
    coreDrawInit(&d);
    GLuint colour = glslProgram("colour", kCoreColorVertex, kCoreColorFragment, NULL);
    GLuint textured = glslProgram("textured", kCoreTextureVertex, kCoreTextureFragment, NULL);
    GLuint tex[2] = {coreColorTexture(64, 64), coreColorTexture(64, 64)};
    GLuint rb, fbo;
    glGenRenderbuffers(1, &rb);
    glBindRenderbuffer(GL_RENDERBUFFER, rb);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH24_STENCIL8, 64, 64);
    glGenFramebuffers(1, &fbo);
    glBindFramebuffer(GL_FRAMEBUFFER, fbo);
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, tex[0], 0);
    glFramebufferTexture(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT1, tex[1], 0);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT, GL_RENDERBUFFER, rb);
    const GLenum buffers[2] = {GL_COLOR_ATTACHMENT0, GL_COLOR_ATTACHMENT1};
    glDrawBuffers(2, buffers);
    printf("status 0x%04x\n", glCheckFramebufferStatus(GL_FRAMEBUFFER));
    GLint db[2];
    glGetIntegerv(GL_DRAW_BUFFER0, &db[0]);
    glGetIntegerv(GL_DRAW_BUFFER1, &db[1]);
    printf("draw buffers 0x%04x 0x%04x\n", db[0], db[1]);
    glViewport(0, 0, 64, 64);

    /* Clears: buffer 0 whole, buffer 1 whole then a scissored part with green masked off. */
    const GLfloat blue[4] = {0.1f, 0.2f, 0.8f, 1.0f}, orange[4] = {0.9f, 0.5f, 0.1f, 1.0f}, white[4] = {1, 1, 1, 1};
    glClearBufferfv(GL_COLOR, 0, blue);
    glClearBufferfv(GL_COLOR, 1, orange);
    glEnable(GL_SCISSOR_TEST);
    glScissor(32, 32, 32, 32);
    glColorMaski(1, GL_TRUE, GL_FALSE, GL_TRUE, GL_TRUE);
    glClearBufferfv(GL_COLOR, 1, white);
    glColorMaski(1, GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glDisable(GL_SCISSOR_TEST);
    /* Depth 0.5 and stencil 3 everywhere, then stencil 7 in the left half. */
    glClearBufferfi(GL_DEPTH_STENCIL, 0, 0.5f, 3);
    glEnable(GL_SCISSOR_TEST);
    glScissor(0, 0, 32, 64);
    const GLint seven = 7;
    glClearBufferiv(GL_STENCIL, 0, &seven);
    glDisable(GL_SCISSOR_TEST);
    oracleReportError("clears");
    printBuffer("buffer0", GL_COLOR_ATTACHMENT0, 4, 4);
    printBuffer("buffer1", GL_COLOR_ATTACHMENT1, 4, 4);
    printBuffer("buffer1 scissored", GL_COLOR_ATTACHMENT1, 56, 56);
    GLfloat z = -1;
    GLubyte st[2] = {0, 0};
    glReadPixels(10, 10, 1, 1, GL_DEPTH_COMPONENT, GL_FLOAT, &z);
    glReadPixels(10, 10, 1, 1, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, &st[0]);
    glReadPixels(56, 10, 1, 1, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, &st[1]);
    printf("depth %.3f stencil %d %d\n", z, st[0], st[1]);

    /* Per-buffer state: buffer 0 writes only red and alpha; buffer 1 blends additively. */
    glColorMaski(0, GL_TRUE, GL_FALSE, GL_FALSE, GL_TRUE);
    glEnablei(GL_BLEND, 1);
    glBlendFunci(1, GL_ONE, GL_ONE);
    glBlendEquationi(1, GL_FUNC_ADD);
    GLboolean mask0[4], mask1[4];
    glGetBooleani_v(GL_COLOR_WRITEMASK, 0, mask0);
    glGetBooleani_v(GL_COLOR_WRITEMASK, 1, mask1);
    GLboolean blendFlags[2];
    glGetBooleani_v(GL_BLEND, 0, &blendFlags[0]);
    glGetBooleani_v(GL_BLEND, 1, &blendFlags[1]);
    printf("mask0 %d%d%d%d mask1 %d%d%d%d blend %d %d isenabledi %d %d isenabled %d\n", mask0[0], mask0[1], mask0[2],
           mask0[3], mask1[0], mask1[1], mask1[2], mask1[3], blendFlags[0], blendFlags[1], glIsEnabledi(GL_BLEND, 0),
           glIsEnabledi(GL_BLEND, 1), glIsEnabled(GL_BLEND));
    glUseProgram(colour);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    /* z = 0 -> depth 0.5: fails LESS against the cleared 0.5; z = -0.2 -> 0.4 passes. */
    coreDrawRect(&d, -0.9f, -0.9f, 0.9f, -0.4f, 0.0f, 0.9f, 0.9f, 0.9f, 1.0f);
    coreDrawRect(&d, -0.9f, -0.3f, 0.9f, 0.3f, -0.2f, 0.32f, 0.62f, 0.22f, 1.0f);
    glDisable(GL_DEPTH_TEST);
    /* Stencil 7 only: the left half. */
    glEnable(GL_STENCIL_TEST);
    glStencilFunc(GL_EQUAL, 7, 0xff);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glDisablei(GL_BLEND, 1);
    coreDrawRect(&d, -0.9f, 0.5f, 0.9f, 0.9f, 0.0f, 0.1f, 0.9f, 0.9f, 1.0f);
    glDisable(GL_STENCIL_TEST);
    oracleReportError("draws");
    glGetBooleani_v(GL_COLOR_WRITEMASK, 0, mask0);
    printf("after glColorMask mask0 %d%d%d%d blend1 %d\n", mask0[0], mask0[1], mask0[2], mask0[3], glIsEnabledi(GL_BLEND, 1));
    printBuffer("buffer0 depth-fail", GL_COLOR_ATTACHMENT0, 32, 10);
    printBuffer("buffer0 masked", GL_COLOR_ATTACHMENT0, 32, 32);
    printBuffer("buffer1 blended", GL_COLOR_ATTACHMENT1, 10, 32);
    printBuffer("buffer1 blended", GL_COLOR_ATTACHMENT1, 54, 36);
    printBuffer("buffer0 stencil-in", GL_COLOR_ATTACHMENT0, 10, 56);
    printBuffer("buffer0 stencil-out", GL_COLOR_ATTACHMENT0, 54, 56);
    printBuffer("buffer1 stencil-in", GL_COLOR_ATTACHMENT1, 10, 56);

    /* Show both buffers. */
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glViewport(0, 0, kOracleWidth, kOracleHeight);
    const GLfloat grey[4] = {0.2f, 0.2f, 0.2f, 1.0f};
    glClearBufferfv(GL_COLOR, 0, grey);
    coreDrawTextured(&d, textured, tex[0], -0.5f, 0.0f, 0.45f, 0.6f);
    coreDrawTextured(&d, textured, tex[1], 0.5f, 0.0f, 0.45f, 0.6f);
    oracleReportError("show");
    coreOracleEnd(&core);
}
