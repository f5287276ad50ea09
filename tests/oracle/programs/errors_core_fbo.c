/* errors_core_fbo.c - the GL 3.0-3.3 core framebuffer API's error rules in a 3.3 core context:
 * ungenerated names, wrong targets and attachments, framebuffer texture and renderbuffer
 * errors, completeness statuses, INVALID_FRAMEBUFFER_OPERATION of draws, clears, reads and
 * blits, glBlitFramebuffer's rules (4.3.2), glDrawBuffers / glReadBuffer on framebuffer objects,
 * glClearBuffer* buffers and draw buffer indices, indexed enables and masks, conditional
 * rendering misuse, timer queries, and glGetString(GL_EXTENSIONS). Each line is a label and
 * the glGetError after the call (plus a value where the call returns one). */
#include "core_oracle.h"

static void report(const char *label) { printf("%-28s 0x%04x\n", label, glGetError()); }
static void status(const char *label) { printf("%-28s status 0x%04x\n", label, glCheckFramebufferStatus(GL_FRAMEBUFFER)); }

void draw(void)
{
    /* GL 3.3 timer-query entry points are not in libOSMesa's export list: looked up. */
    PFNGLQUERYCOUNTERPROC queryCounter = (PFNGLQUERYCOUNTERPROC)oracleProc("glQueryCounter");
    PFNGLGETQUERYOBJECTI64VPROC getQueryObjecti64v = (PFNGLGETQUERYOBJECTI64VPROC)oracleProc("glGetQueryObjecti64v");
    PFNGLGETQUERYOBJECTUI64VPROC getQueryObjectui64v = (PFNGLGETQUERYOBJECTUI64VPROC)oracleProc("glGetQueryObjectui64v");
    CoreOracle core;
    if (!coreOracleBegin(&core, 3, 3)) return;
    GLint v = -7;
    GLuint fbo[3], rb[4], tex[3];
    glGenFramebuffers(3, fbo);
    glGenRenderbuffers(4, rb);
    glGenTextures(3, tex);
    report("gen");

    glBindFramebuffer(GL_TEXTURE_2D, fbo[0]); report("bind-fb-target");
    glBindFramebuffer(GL_FRAMEBUFFER, 77); report("bind-fb-ungenerated");
    printf("is-fb-ungenerated %d is-fb-unbound %d\n", glIsFramebuffer(77), glIsFramebuffer(fbo[2]));
    glBindRenderbuffer(GL_RENDERBUFFER, 78); report("bind-rb-ungenerated");
    glBindRenderbuffer(GL_FRAMEBUFFER, rb[0]); report("bind-rb-target");
    printf("check-target 0x%04x\n", glCheckFramebufferStatus(GL_TEXTURE_2D)); report("check-target");
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, tex[0], 0); report("fbtex-default-fb");
    glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, 4, 4); report("rbstorage-none-bound");
    glGetFramebufferAttachmentParameteriv(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_FRAMEBUFFER_ATTACHMENT_OBJECT_TYPE, &v); report("default-query-color0");
    glGetFramebufferAttachmentParameteriv(GL_FRAMEBUFFER, GL_FRONT_LEFT, GL_FRAMEBUFFER_ATTACHMENT_OBJECT_TYPE, &v); printf("default-front-left type 0x%04x\n", v); report("default-front-left");
    glGetFramebufferAttachmentParameteriv(GL_FRAMEBUFFER, GL_DEPTH, GL_FRAMEBUFFER_ATTACHMENT_DEPTH_SIZE, &v); printf("default-depth size %d\n", v); report("default-depth");
    glGetFramebufferAttachmentParameteriv(GL_FRAMEBUFFER, GL_STENCIL, GL_FRAMEBUFFER_ATTACHMENT_STENCIL_SIZE, &v); printf("default-stencil size %d\n", v); report("default-stencil");
    glGetFramebufferAttachmentParameteriv(GL_FRAMEBUFFER, GL_FRONT_LEFT, GL_FRAMEBUFFER_ATTACHMENT_RED_SIZE, &v); printf("default-red size %d\n", v); report("default-red");
    glGetFramebufferAttachmentParameteriv(GL_FRAMEBUFFER, GL_BACK_LEFT, GL_FRAMEBUFFER_ATTACHMENT_OBJECT_TYPE, &v); printf("default-back-left type 0x%04x\n", v); report("default-back-left");

    glBindTexture(GL_TEXTURE_2D, tex[0]);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, 16, 16, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
    glBindTexture(GL_TEXTURE_3D, tex[1]);
    glTexImage3D(GL_TEXTURE_3D, 0, GL_RGBA8, 8, 8, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
    report("textures");

    glBindFramebuffer(GL_FRAMEBUFFER, fbo[0]); report("bind-fb");
    status("empty");
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0 + 40, GL_TEXTURE_2D, tex[0], 0); report("fbtex-attachment-40");
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_BACK, GL_TEXTURE_2D, tex[0], 0); report("fbtex-attachment-back");
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, 99, 0); report("fbtex-no-texture");
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_CUBE_MAP_POSITIVE_X, tex[0], 0); report("fbtex-textarget-mismatch");
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_3D, tex[1], 0); report("fbtex2d-3d-textarget");
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, tex[0], -1); report("fbtex-level-neg");
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, tex[0], 20); report("fbtex-level-20");
    glFramebufferTexture2D(GL_TEXTURE_2D, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, tex[0], 0); report("fbtex-target");
    glFramebufferTextureLayer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT1, tex[0], 0, 0); report("fblayer-2d-texture");
    glFramebufferTextureLayer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT1, tex[1], 0, -1); report("fblayer-neg-layer");
    glFramebufferTextureLayer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT1, tex[1], 0, 2); report("fblayer-3d");
    glGetFramebufferAttachmentParameteriv(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT1, GL_FRAMEBUFFER_ATTACHMENT_TEXTURE_LAYER, &v); printf("layer %d\n", v); report("query-layer");
    glFramebufferTexture(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT1, 0, 0); report("fbtex-detach");
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT1, GL_TEXTURE_2D, rb[0]); report("fbrb-rbtarget");
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT1, GL_RENDERBUFFER, 79); report("fbrb-ungenerated");
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT1, GL_RENDERBUFFER, rb[3]); report("fbrb-never-bound");
    glGetFramebufferAttachmentParameteriv(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT2, GL_FRAMEBUFFER_ATTACHMENT_OBJECT_NAME, &v); printf("none-name %d\n", v); report("query-none-name");
    glGetFramebufferAttachmentParameteriv(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT2, GL_FRAMEBUFFER_ATTACHMENT_TEXTURE_LEVEL, &v); report("query-none-level");
    glGetFramebufferAttachmentParameteriv(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT2, GL_FRAMEBUFFER_ATTACHMENT_RED_SIZE, &v); report("query-none-red");
    glGetFramebufferAttachmentParameteriv(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER_WIDTH, &v); report("query-bad-pname");
    status("nothing-attached");
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, tex[0], 0); report("fbtex-ok");
    status("tex-only");

    glBindRenderbuffer(GL_RENDERBUFFER, rb[0]); report("bind-rb");
    glRenderbufferStorage(GL_RENDERBUFFER, GL_LUMINANCE8, 4, 4); report("rbstorage-luminance");
    glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH24_STENCIL8, -1, 4); report("rbstorage-neg");
    glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH24_STENCIL8, 100000, 4); report("rbstorage-huge");
    glRenderbufferStorageMultisample(GL_RENDERBUFFER, -1, GL_RGBA8, 4, 4); report("rbms-samples-neg");
    glRenderbufferStorageMultisample(GL_RENDERBUFFER, 0, GL_DEPTH24_STENCIL8, 16, 16); report("rbms-0");
    glGetRenderbufferParameteriv(GL_RENDERBUFFER, GL_RENDERBUFFER_SAMPLES, &v); printf("samples %d\n", v);
    glGetRenderbufferParameteriv(GL_RENDERBUFFER, GL_RENDERBUFFER_DEPTH_SIZE, &v); printf("depth-size %d\n", v);
    glGetRenderbufferParameteriv(GL_RENDERBUFFER, GL_RENDERBUFFER_STENCIL_SIZE, &v); printf("stencil-size %d\n", v);
    glGetRenderbufferParameteriv(GL_RENDERBUFFER, GL_RENDERBUFFER_RED_SIZE, &v); printf("red-size %d\n", v);
    glGetRenderbufferParameteriv(GL_RENDERBUFFER, GL_FRAMEBUFFER_ATTACHMENT_OBJECT_TYPE, &v); report("rbparam-bad-pname");
    glGetIntegerv(GL_MAX_SAMPLES, &v); printf("max-samples>=4 %d\n", v >= 4);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT, GL_RENDERBUFFER, rb[0]); report("attach-depth-stencil");
    glGetFramebufferAttachmentParameteriv(GL_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT, GL_FRAMEBUFFER_ATTACHMENT_OBJECT_NAME, &v); printf("ds-name-is-rb %d\n", v == (GLint)rb[0]); report("query-ds-same");
    glGetFramebufferAttachmentParameteriv(GL_FRAMEBUFFER, GL_STENCIL_ATTACHMENT, GL_FRAMEBUFFER_ATTACHMENT_STENCIL_SIZE, &v); printf("ds-stencil-size %d\n", v);
    glGetFramebufferAttachmentParameteriv(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_FRAMEBUFFER_ATTACHMENT_DEPTH_SIZE, &v); printf("ds-depth-size %d\n", v);
    glGetFramebufferAttachmentParameteriv(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_FRAMEBUFFER_ATTACHMENT_COMPONENT_TYPE, &v); printf("ds-depth-type 0x%04x\n", v);
    glGetFramebufferAttachmentParameteriv(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_FRAMEBUFFER_ATTACHMENT_COMPONENT_TYPE, &v); printf("color-type 0x%04x\n", v);
    glGetFramebufferAttachmentParameteriv(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_FRAMEBUFFER_ATTACHMENT_COLOR_ENCODING, &v); printf("color-encoding 0x%04x\n", v);
    glGetFramebufferAttachmentParameteriv(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_FRAMEBUFFER_ATTACHMENT_ALPHA_SIZE, &v); printf("color-alpha %d\n", v);
    report("queries");
    status("tex16-ds4");

    glBindRenderbuffer(GL_RENDERBUFFER, rb[1]);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_STENCIL_INDEX8, 16, 16);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_STENCIL_ATTACHMENT, GL_RENDERBUFFER, rb[1]); report("attach-stencil8");
    glGetFramebufferAttachmentParameteriv(GL_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT, GL_FRAMEBUFFER_ATTACHMENT_OBJECT_NAME, &v); report("query-ds-differ");
    status("separate-stencil");
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_STENCIL_ATTACHMENT, GL_RENDERBUFFER, 0);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT1, GL_RENDERBUFFER, rb[0]); report("attach-ds-as-color");
    status("ds-as-color");
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT1, GL_RENDERBUFFER, 0);
    glBindRenderbuffer(GL_RENDERBUFFER, rb[2]);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT1, GL_RENDERBUFFER, rb[2]); report("attach-empty-rb");
    status("zero-size-rb");
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT1, GL_RENDERBUFFER, 0);

    GLenum bufs[4] = {GL_COLOR_ATTACHMENT0, GL_COLOR_ATTACHMENT3, GL_NONE, GL_NONE};
    glDrawBuffers(2, bufs); report("drawbuffers-missing-att");
    status("draw-buffer-missing");
    glReadBuffer(GL_COLOR_ATTACHMENT5); report("readbuffer-att5");
    status("read-buffer-missing");
    glReadBuffer(GL_COLOR_ATTACHMENT0);
    glDrawBuffers(1, bufs);
    bufs[1] = GL_BACK;
    glDrawBuffers(2, bufs); report("drawbuffers-back-in-fbo");
    bufs[1] = GL_COLOR_ATTACHMENT0;
    glDrawBuffers(2, bufs); report("drawbuffers-duplicate");
    glDrawBuffers(9, bufs); report("drawbuffers-too-many");
    glDrawBuffer(GL_FRONT); report("drawbuffer-front-in-fbo");
    glReadBuffer(GL_COLOR_ATTACHMENT0 + 20); report("readbuffer-att20");
    glReadBuffer(GL_BACK); report("readbuffer-back-in-fbo");
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glDrawBuffer(GL_COLOR_ATTACHMENT0); report("drawbuffer-att0-default");
    glReadBuffer(GL_COLOR_ATTACHMENT0); report("readbuffer-att0-default");
    glBindFramebuffer(GL_FRAMEBUFFER, fbo[0]);

    /* An incomplete framebuffer: draws, clears, reads and blits. */
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, fbo[1]); report("bind-draw-fb");
    glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &v); printf("draw-binding-is-1 %d\n", v == (GLint)fbo[1]);
    glGetIntegerv(GL_READ_FRAMEBUFFER_BINDING, &v); printf("read-binding-is-0 %d\n", v == (GLint)fbo[0]);
    printf("draw-status 0x%04x read-status 0x%04x\n", glCheckFramebufferStatus(GL_DRAW_FRAMEBUFFER), glCheckFramebufferStatus(GL_READ_FRAMEBUFFER));
    glClear(GL_COLOR_BUFFER_BIT); report("clear-incomplete");
    glBlitFramebuffer(0, 0, 4, 4, 0, 0, 4, 4, GL_COLOR_BUFFER_BIT, GL_NEAREST); report("blit-incomplete-draw");
    GLuint vao;
    glGenVertexArrays(1, &vao);
    glBindVertexArray(vao);
    glDrawArrays(GL_TRIANGLES, 0, 3); report("draw-incomplete");
    GLubyte pixel[16];
    glBindFramebuffer(GL_READ_FRAMEBUFFER, fbo[1]);
    glReadPixels(0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, pixel); report("readpixels-incomplete");
    glBindFramebuffer(GL_READ_FRAMEBUFFER, fbo[0]);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, 0);

    /* Blit rules (4.3.2). */
    glBlitFramebuffer(0, 0, 4, 4, 0, 0, 4, 4, 0x8000, GL_NEAREST); report("blit-bad-mask");
    glBlitFramebuffer(0, 0, 4, 4, 0, 0, 4, 4, GL_COLOR_BUFFER_BIT, GL_LINEAR_MIPMAP_LINEAR); report("blit-bad-filter");
    glBlitFramebuffer(0, 0, 4, 4, 0, 0, 4, 4, GL_DEPTH_BUFFER_BIT, GL_LINEAR); report("blit-depth-linear");
    glBlitFramebuffer(0, 0, 4, 4, 0, 0, 4, 4, GL_DEPTH_BUFFER_BIT, GL_NEAREST); report("blit-depth-ok");
    glBlitFramebuffer(0, 0, 4, 4, 0, 0, 4, 4, GL_STENCIL_BUFFER_BIT, GL_NEAREST); report("blit-stencil-missing-src");
    glBlitFramebuffer(0, 0, 4, 4, 0, 0, 8, 8, GL_COLOR_BUFFER_BIT, GL_LINEAR); report("blit-color-linear");

    /* glClearBuffer. */
    const GLfloat f4[4] = {1, 0, 0, 1};
    const GLint i4[4] = {1, 0, 0, 1};
    glClearBufferfv(GL_DEPTH, 1, f4); report("clearbuf-depth-index1");
    glClearBufferfv(GL_COLOR, 8, f4); report("clearbuf-color-index8");
    glClearBufferfv(GL_STENCIL, 0, f4); report("clearbuf-fv-stencil");
    glClearBufferiv(GL_DEPTH, 0, i4); report("clearbuf-iv-depth");
    glClearBufferuiv(GL_DEPTH, 0, (const GLuint *)i4); report("clearbuf-uiv-depth");
    glClearBufferfi(GL_COLOR, 0, 1.0f, 0); report("clearbuf-fi-color");
    glClearBufferfi(GL_DEPTH_STENCIL, 1, 1.0f, 0); report("clearbuf-fi-index1");
    glClearBufferfv(GL_DEPTH_STENCIL, 0, f4); report("clearbuf-fv-ds");
    glClearBufferfv(GL_FRONT, 0, f4); report("clearbuf-front");
    glClearBufferfi(GL_DEPTH_STENCIL, 0, 1.0f, 0); report("clearbuf-fi-ok");
    glClearBufferfv(GL_COLOR, 3, f4); report("clearbuf-color-none");

    /* Indexed state. */
    glColorMaski(8, 1, 1, 1, 1); report("colormaski-8");
    glEnablei(GL_BLEND, 8); report("enablei-8");
    glEnablei(GL_DEPTH_TEST, 0); report("enablei-depth");
    printf("isenabledi %d\n", glIsEnabledi(GL_BLEND, 9)); report("isenabledi-9");
    GLboolean b[4];
    glGetBooleani_v(GL_COLOR_WRITEMASK, 9, b); report("getbooleani-9");
    glGetBooleani_v(GL_DEPTH_TEST, 0, b); report("getbooleani-bad");
    glClampColor(GL_CLAMP_FRAGMENT_COLOR, GL_TRUE); report("clampcolor-fragment-core");
    glClampColor(GL_CLAMP_READ_COLOR, 7); report("clampcolor-read-bad");
    glClampColor(GL_CLAMP_READ_COLOR, GL_FIXED_ONLY); report("clampcolor-read-fixed");

    /* Conditional rendering and timer queries. */
    GLuint q[3];
    glGenQueries(3, q);
    glBeginConditionalRender(q[0], GL_QUERY_WAIT); report("condrender-never-begun");
    glBeginConditionalRender(555, GL_QUERY_WAIT); report("condrender-unknown");
    glBeginQuery(GL_SAMPLES_PASSED, q[0]);
    glBeginConditionalRender(q[0], GL_QUERY_WAIT); report("condrender-active-query");
    glEndQuery(GL_SAMPLES_PASSED);
    glBeginConditionalRender(q[0], 0x1234); report("condrender-bad-mode");
    glEndConditionalRender(); report("endcondrender-inactive");
    glBeginConditionalRender(q[0], GL_QUERY_NO_WAIT); report("condrender-ok");
    glBeginConditionalRender(q[0], GL_QUERY_NO_WAIT); report("condrender-nested");
    glEndConditionalRender(); report("endcondrender");
    queryCounter(q[1], GL_TIME_ELAPSED); report("querycounter-bad-target");
    queryCounter(q[1], GL_TIMESTAMP); report("querycounter-ok");
    glBeginQuery(GL_TIMESTAMP, q[2]); report("beginquery-timestamp");
    glBeginQuery(GL_TIME_ELAPSED, q[1]); report("beginquery-elapsed-was-ts");
    glBeginQuery(GL_TIME_ELAPSED, q[2]); report("beginquery-elapsed");
    glBeginQuery(GL_ANY_SAMPLES_PASSED, q[2]); report("beginquery-any-same-id");
    glEndQuery(GL_TIME_ELAPSED);
    GLint64 t = -1;
    getQueryObjecti64v(q[2], GL_QUERY_RESULT, &t); printf("elapsed>=0 %d\n", t >= 0); report("elapsed-result");
    GLuint64 ts = 0;
    getQueryObjectui64v(q[1], GL_QUERY_RESULT, &ts); printf("timestamp>0 %d\n", ts > 0); report("timestamp-result");
    glGetQueryiv(GL_TIMESTAMP, GL_QUERY_COUNTER_BITS, &v); printf("ts-bits>=30 %d\n", v >= 30); report("ts-bits");
    glGetQueryiv(GL_TIME_ELAPSED, GL_CURRENT_QUERY, &v); printf("current %d\n", v); report("elapsed-current");

    const GLubyte *ext = glGetString(GL_EXTENSIONS);
    printf("extensions-null %d\n", ext == NULL); report("getstring-extensions");
    glGetStringi(GL_EXTENSIONS, 0); report("getstringi-0");

    /* Reading colour: CLAMP_READ_COLOR on a float buffer; no read buffer. */
    GLuint ffb, frb;
    glGenFramebuffers(1, &ffb);
    glGenRenderbuffers(1, &frb);
    glBindRenderbuffer(GL_RENDERBUFFER, frb);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA32F, 4, 4);
    glBindFramebuffer(GL_FRAMEBUFFER, ffb);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, frb);
    status("float");
    const GLfloat outside[4] = {2.0f, -1.0f, 0.5f, 1.0f};
    glClearBufferfv(GL_COLOR, 0, outside);
    GLfloat px[4] = {0, 0, 0, 0};
    glClampColor(GL_CLAMP_READ_COLOR, GL_FALSE);
    glReadPixels(1, 1, 1, 1, GL_RGBA, GL_FLOAT, px);
    printf("clamp-false %.2f %.2f %.2f %.2f\n", px[0], px[1], px[2], px[3]);
    glClampColor(GL_CLAMP_READ_COLOR, GL_TRUE);
    glReadPixels(1, 1, 1, 1, GL_RGBA, GL_FLOAT, px);
    printf("clamp-true %.2f %.2f %.2f %.2f\n", px[0], px[1], px[2], px[3]);
    glClampColor(GL_CLAMP_READ_COLOR, GL_FIXED_ONLY);
    glReadPixels(1, 1, 1, 1, GL_RGBA, GL_FLOAT, px);
    printf("clamp-fixed-only %.2f %.2f %.2f %.2f\n", px[0], px[1], px[2], px[3]);
    glGetIntegerv(GL_CLAMP_READ_COLOR, &v); printf("clamp-read-color 0x%04x\n", v);
    report("float-reads");
    glReadBuffer(GL_NONE);
    glReadPixels(1, 1, 1, 1, GL_RGBA, GL_FLOAT, px); report("readpixels-no-readbuffer");
    glReadBuffer(GL_COLOR_ATTACHMENT1);
    glReadPixels(1, 1, 1, 1, GL_RGBA, GL_FLOAT, px); report("readpixels-empty-attachment");
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glDeleteFramebuffers(1, &ffb);
    glDeleteRenderbuffers(1, &frb);

    glDeleteFramebuffers(-1, fbo); report("delete-fb-neg");
    glDeleteRenderbuffers(-1, rb); report("delete-rb-neg");
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glDeleteFramebuffers(3, fbo);
    printf("is-fb-deleted %d\n", glIsFramebuffer(fbo[0]));
    glBindFramebuffer(GL_FRAMEBUFFER, fbo[0]); report("bind-deleted");
    coreOracleEnd(&core);
}
