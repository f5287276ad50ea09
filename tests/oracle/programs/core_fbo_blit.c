/* core_fbo_blit.c - glBlitFramebuffer with separate GL_READ_FRAMEBUFFER / GL_DRAW_FRAMEBUFFER
 * bindings in a 3.3 core context: a 32x24 source FBO (RGBA8 renderbuffer + DEPTH24_STENCIL8)
 * holding a pattern and a depth ramp, blitted to the window 1:1 (NEAREST), scaled up
 * (NEAREST and LINEAR), mirrored in x and y, scaled down, and scissored; the source's depth
 * blitted into a second FBO and read back there; glReadPixels reading the read FBO while the
 * window is the draw framebuffer. Prints pixels, depth values and the bindings. */
#include "core_fbo_oracle.h"

void draw(void)
{
    CoreOracle core;
    if (!coreOracleBegin(&core, 3, 3)) return;
    CoreDraw d;
    coreDrawInit(&d);
    GLuint colour = glslProgram("colour", kCoreColorVertex, kCoreColorFragment, NULL);

    GLuint rb[4], fbo[2];
    glGenRenderbuffers(4, rb);
    glGenFramebuffers(2, fbo);
    glBindRenderbuffer(GL_RENDERBUFFER, rb[0]);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, 32, 24);
    glBindRenderbuffer(GL_RENDERBUFFER, rb[1]);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH24_STENCIL8, 32, 24);
    glBindRenderbuffer(GL_RENDERBUFFER, rb[2]);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, 32, 24);
    glBindRenderbuffer(GL_RENDERBUFFER, rb[3]);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH24_STENCIL8, 32, 24);
    glBindFramebuffer(GL_FRAMEBUFFER, fbo[0]);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, rb[0]);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT, GL_RENDERBUFFER, rb[1]);
    glBindFramebuffer(GL_FRAMEBUFFER, fbo[1]);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, rb[2]);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT, GL_RENDERBUFFER, rb[3]);
    printf("status %04x %04x\n", glCheckFramebufferStatus(GL_FRAMEBUFFER), (glBindFramebuffer(GL_FRAMEBUFFER, fbo[0]), glCheckFramebufferStatus(GL_FRAMEBUFFER)));

    /* The source: four coloured quadrants, a white bar, depth rising left to right. */
    glViewport(0, 0, 32, 24);
    glClearColor(0, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glUseProgram(colour);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_ALWAYS);
    coreDrawRect(&d, -1, -1, 0, 0, -0.5f, 1, 0, 0, 1);
    coreDrawRect(&d, 0, -1, 1, 0, 0.0f, 0, 1, 0, 1);
    coreDrawRect(&d, -1, 0, 0, 1, 0.25f, 0, 0, 1, 1);
    coreDrawRect(&d, 0, 0, 1, 1, 0.5f, 1, 1, 0, 1);
    coreDrawRect(&d, -0.75f, -0.125f, 0.75f, 0.125f, 0.75f, 1, 1, 1, 1);
    glDisable(GL_DEPTH_TEST);
    oracleReportError("source");

    /* Window as draw framebuffer, source FBO as read framebuffer. */
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, 0);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, fbo[0]);
    GLint b[2];
    glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &b[0]);
    glGetIntegerv(GL_READ_FRAMEBUFFER_BINDING, &b[1]);
    printf("draw-binding %d read-binding-is-src %d\n", b[0], b[1] == (GLint)fbo[0]);
    glViewport(0, 0, kOracleWidth, kOracleHeight);
    glClearColor(0.25f, 0.25f, 0.25f, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glBlitFramebuffer(0, 0, 32, 24, 4, 4, 36, 28, GL_COLOR_BUFFER_BIT, GL_NEAREST);        /* 1:1 */
    glBlitFramebuffer(0, 0, 32, 24, 40, 4, 104, 52, GL_COLOR_BUFFER_BIT, GL_NEAREST);      /* 2x */
    glBlitFramebuffer(0, 0, 32, 24, 108, 4, 156, 40, GL_COLOR_BUFFER_BIT, GL_LINEAR);      /* 1.5x linear */
    glBlitFramebuffer(0, 0, 32, 24, 36, 60, 4, 84, GL_COLOR_BUFFER_BIT, GL_NEAREST);       /* mirrored x */
    glBlitFramebuffer(32, 24, 0, 0, 40, 60, 72, 84, GL_COLOR_BUFFER_BIT, GL_NEAREST);      /* source reversed: both */
    glBlitFramebuffer(0, 0, 32, 24, 76, 60, 92, 72, GL_COLOR_BUFFER_BIT, GL_NEAREST);      /* half */
    glEnable(GL_SCISSOR_TEST);
    glScissor(100, 64, 30, 20);
    glBlitFramebuffer(0, 0, 32, 24, 96, 56, 160, 104, GL_COLOR_BUFFER_BIT, GL_NEAREST);    /* scissored */
    glDisable(GL_SCISSOR_TEST);
    glBlitFramebuffer(0, 0, 32, 24, 4, 90, 68, 114, GL_COLOR_BUFFER_BIT, GL_LINEAR);       /* 2x wide linear */
    oracleReportError("blits");

    /* glReadPixels reads the read framebuffer (the source FBO), not the window. */
    corePrintPixel("read-fbo", 4, 4);
    corePrintPixel("read-fbo", 28, 20);
    corePrintPixel("read-fbo", 16, 12);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
    corePrintPixel("window 1:1", 6, 6);
    corePrintPixel("window 2x", 44, 8);
    corePrintPixel("window 2x", 100, 48);
    corePrintPixel("window mirror-x", 6, 62);
    corePrintPixel("window mirror-xy", 42, 62);
    corePrintPixel("window half", 78, 62);
    corePrintPixel("window half", 90, 70);
    corePrintPixel("window scissor-in", 110, 70);
    corePrintPixel("window scissor-out", 98, 58);

    /* Depth: source depth into the second FBO (cleared to 1), read there. */
    glBindFramebuffer(GL_FRAMEBUFFER, fbo[1]);
    glClearColor(0, 0, 0, 0);
    glClearDepth(1.0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, fbo[0]);
    glBlitFramebuffer(0, 0, 32, 24, 0, 0, 16, 24, GL_DEPTH_BUFFER_BIT, GL_NEAREST);
    oracleReportError("depth-blit");
    glBindFramebuffer(GL_READ_FRAMEBUFFER, fbo[1]);
    GLfloat z[4];
    glReadPixels(2, 2, 1, 1, GL_DEPTH_COMPONENT, GL_FLOAT, &z[0]);
    glReadPixels(12, 2, 1, 1, GL_DEPTH_COMPONENT, GL_FLOAT, &z[1]);
    glReadPixels(8, 12, 1, 1, GL_DEPTH_COMPONENT, GL_FLOAT, &z[2]);
    glReadPixels(20, 2, 1, 1, GL_DEPTH_COMPONENT, GL_FLOAT, &z[3]);
    printf("blitted depth %.3f %.3f %.3f untouched %.3f\n", z[0], z[1], z[2], z[3]);
    /* Draw into fbo[1] with the blitted depth: only where the copy is farther than 0.3. */
    glViewport(0, 0, 32, 24);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glUseProgram(colour);
    coreDrawRect(&d, -1, -1, 1, 1, -0.4f, 1, 0, 1, 1);
    glDisable(GL_DEPTH_TEST);
    corePrintPixel("depth-tested", 2, 2);
    corePrintPixel("depth-tested", 12, 2);
    corePrintPixel("depth-tested", 20, 2);
    /* And show fbo[1] in the window. */
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, 0);
    glBlitFramebuffer(0, 0, 32, 24, 120, 106, 152, 118, GL_COLOR_BUFFER_BIT, GL_NEAREST);
    oracleReportError("end");
    coreOracleEnd(&core);
}
