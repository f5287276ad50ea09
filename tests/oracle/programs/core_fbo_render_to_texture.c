/* core_fbo_render_to_texture.c - GL 3.0 core framebuffer objects in a 3.3 core context: a 64x64
 * RGBA8 texture at GL_COLOR_ATTACHMENT0 and a GL_DEPTH24_STENCIL8 renderbuffer at
 * GL_DEPTH_STENCIL_ATTACHMENT; a scene drawn into it with the depth test (overlapping rectangles
 * at different depths) and the stencil test (a stencil-marked window, then a rectangle drawn only
 * inside it); then the default framebuffer samples the texture on two quads. Prints the status,
 * attachment and renderbuffer queries and pixels read back from the FBO. */
#include "core_fbo_oracle.h"

void draw(void)
{
    CoreOracle core;
    if (!coreOracleBegin(&core, 3, 3)) return;
    CoreDraw d;
    coreDrawInit(&d);
    GLuint colour = glslProgram("colour", kCoreColorVertex, kCoreColorFragment, NULL);
    GLuint textured = glslProgram("textured", kCoreTextureVertex, kCoreTextureFragment, NULL);

    GLuint tex = coreColorTexture(64, 64);
    GLuint rb, fbo;
    glGenRenderbuffers(1, &rb);
    glBindRenderbuffer(GL_RENDERBUFFER, rb);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH24_STENCIL8, 64, 64);
    glGenFramebuffers(1, &fbo);
    glBindFramebuffer(GL_FRAMEBUFFER, fbo);
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, tex, 0);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT, GL_RENDERBUFFER, rb);
    printf("status 0x%04x\n", glCheckFramebufferStatus(GL_FRAMEBUFFER));
    GLint v[8];
    glGetFramebufferAttachmentParameteriv(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_FRAMEBUFFER_ATTACHMENT_OBJECT_TYPE, &v[0]);
    glGetFramebufferAttachmentParameteriv(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_FRAMEBUFFER_ATTACHMENT_TEXTURE_LEVEL, &v[1]);
    glGetFramebufferAttachmentParameteriv(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_FRAMEBUFFER_ATTACHMENT_RED_SIZE, &v[2]);
    glGetFramebufferAttachmentParameteriv(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_FRAMEBUFFER_ATTACHMENT_COMPONENT_TYPE, &v[3]);
    glGetFramebufferAttachmentParameteriv(GL_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT, GL_FRAMEBUFFER_ATTACHMENT_OBJECT_TYPE, &v[4]);
    glGetFramebufferAttachmentParameteriv(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_FRAMEBUFFER_ATTACHMENT_DEPTH_SIZE, &v[5]);
    glGetFramebufferAttachmentParameteriv(GL_FRAMEBUFFER, GL_STENCIL_ATTACHMENT, GL_FRAMEBUFFER_ATTACHMENT_STENCIL_SIZE, &v[6]);
    glGetFramebufferAttachmentParameteriv(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_FRAMEBUFFER_ATTACHMENT_COLOR_ENCODING, &v[7]);
    printf("colour type 0x%04x level %d red %d component 0x%04x encoding 0x%04x\n", v[0], v[1], v[2], v[3], v[7]);
    printf("depth-stencil type 0x%04x depth %d stencil %d\n", v[4], v[5], v[6]);
    glGetRenderbufferParameteriv(GL_RENDERBUFFER, GL_RENDERBUFFER_WIDTH, &v[0]);
    glGetRenderbufferParameteriv(GL_RENDERBUFFER, GL_RENDERBUFFER_HEIGHT, &v[1]);
    glGetRenderbufferParameteriv(GL_RENDERBUFFER, GL_RENDERBUFFER_INTERNAL_FORMAT, &v[2]);
    glGetRenderbufferParameteriv(GL_RENDERBUFFER, GL_RENDERBUFFER_DEPTH_SIZE, &v[3]);
    glGetRenderbufferParameteriv(GL_RENDERBUFFER, GL_RENDERBUFFER_STENCIL_SIZE, &v[4]);
    printf("renderbuffer %dx%d format 0x%04x depth %d stencil %d\n", v[0], v[1], v[2], v[3], v[4]);
    glGetIntegerv(GL_FRAMEBUFFER_BINDING, &v[0]);
    glGetIntegerv(GL_READ_FRAMEBUFFER_BINDING, &v[1]);
    glGetIntegerv(GL_RENDERBUFFER_BINDING, &v[2]);
    printf("bindings draw=fbo %d read=fbo %d rb %d is %d %d\n", v[0] == (GLint)fbo, v[1] == (GLint)fbo, v[2] == (GLint)rb,
           glIsFramebuffer(fbo), glIsRenderbuffer(rb));
    oracleReportError("setup");

    /* The scene, in the FBO's 64x64. */
    glViewport(0, 0, 64, 64);
    glClearColor(0.1f, 0.15f, 0.3f, 1.0f);
    glClearDepth(1.0);
    glClearStencil(0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
    glUseProgram(colour);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    coreDrawRect(&d, -0.9f, -0.9f, 0.3f, 0.3f, 0.2f, 0.9f, 0.2f, 0.2f, 1.0f);  /* red, nearer */
    coreDrawRect(&d, -0.3f, -0.3f, 0.9f, 0.9f, 0.5f, 0.2f, 0.9f, 0.2f, 1.0f);  /* green, behind red */
    coreDrawRect(&d, 0.0f, -0.8f, 0.8f, 0.0f, -0.5f, 0.9f, 0.9f, 0.1f, 1.0f);  /* yellow, nearest */
    /* The stencil: a window marked 1 without touching colour or depth, then blue only inside it. */
    glEnable(GL_STENCIL_TEST);
    glStencilFunc(GL_ALWAYS, 1, 0xff);
    glStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE);
    glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
    glDepthMask(GL_FALSE);
    glDisable(GL_DEPTH_TEST);
    coreDrawRect(&d, -0.5f, 0.4f, 0.5f, 0.8f, 0.0f, 0, 0, 0, 1);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glDepthMask(GL_TRUE);
    glStencilFunc(GL_EQUAL, 1, 0xff);
    glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
    coreDrawRect(&d, -0.95f, 0.5f, 0.95f, 0.7f, 0.0f, 0.2f, 0.4f, 1.0f, 1.0f);
    glDisable(GL_STENCIL_TEST);
    oracleReportError("scene");
    corePrintPixel("fbo red", 8, 8);
    corePrintPixel("fbo green", 50, 50);
    corePrintPixel("fbo overlap", 28, 28);
    corePrintPixel("fbo yellow", 44, 12);
    corePrintPixel("fbo stencil-in", 32, 52);
    corePrintPixel("fbo stencil-out", 4, 52);
    GLfloat depth = -1.0f;
    glReadPixels(8, 8, 1, 1, GL_DEPTH_COMPONENT, GL_FLOAT, &depth);
    GLubyte stencil = 9;
    glReadPixels(32, 52, 1, 1, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, &stencil);
    printf("fbo depth(8,8)~0.6 %d stencil(32,52) %d\n", depth > 0.59f && depth < 0.61f, stencil);

    /* Sample it in the default framebuffer. */
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glDisable(GL_DEPTH_TEST);
    glViewport(0, 0, kOracleWidth, kOracleHeight);
    glClearColor(0.3f, 0.3f, 0.3f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    coreDrawTextured(&d, textured, tex, -0.5f, 0.0f, 0.45f, 0.8f);
    coreDrawTextured(&d, textured, tex, 0.5f, 0.0f, -0.45f, 0.6f); /* mirrored */
    oracleReportError("sample");
    glDeleteFramebuffers(1, &fbo);
    glDeleteRenderbuffers(1, &rb);
    glDeleteTextures(1, &tex);
    printf("deleted is %d %d\n", glIsFramebuffer(fbo), glIsRenderbuffer(rb));
    coreOracleEnd(&core);
}
