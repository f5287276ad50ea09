/* core_conditional_render.c - GL 3.0 conditional rendering and GL 3.3 queries in a 3.3 core
 * context: a GL_SAMPLES_PASSED and a GL_ANY_SAMPLES_PASSED query over a rectangle hidden
 * behind a nearer one (no samples pass) and over a visible one; then rectangles and a
 * glClearBuffer drawn under glBeginConditionalRender with each of the four modes, the ones
 * conditioned on the hidden query skipped. A GL_TIME_ELAPSED query and two glQueryCounter
 * timestamps around the draws check the timer's order. Prints the query results. */
#include "core_fbo_oracle.h"

void draw(void)
{
    PFNGLQUERYCOUNTERPROC queryCounter = (PFNGLQUERYCOUNTERPROC)oracleProc("glQueryCounter");
    PFNGLGETQUERYOBJECTUI64VPROC getQueryObjectui64v = (PFNGLGETQUERYOBJECTUI64VPROC)oracleProc("glGetQueryObjectui64v");
    CoreOracle core;
    if (!coreOracleBegin(&core, 3, 3)) return;
    CoreDraw d;
    coreDrawInit(&d);
    GLuint colour = glslProgram("colour", kCoreColorVertex, kCoreColorFragment, NULL);
    GLuint q[6];
    glGenQueries(6, q);
    glViewport(0, 0, kOracleWidth, kOracleHeight);
    glClearColor(0.15f, 0.15f, 0.2f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glUseProgram(colour);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    queryCounter(q[4], GL_TIMESTAMP);
    glBeginQuery(GL_TIME_ELAPSED, q[5]);
    coreDrawRect(&d, -0.9f, -0.9f, -0.1f, -0.1f, -0.5f, 0.8f, 0.8f, 0.8f, 1.0f); /* the occluder */
    /* Hidden: behind the occluder. */
    glBeginQuery(GL_SAMPLES_PASSED, q[0]);
    coreDrawRect(&d, -0.8f, -0.8f, -0.2f, -0.2f, 0.5f, 1, 0, 0, 1);
    glEndQuery(GL_SAMPLES_PASSED);
    glBeginQuery(GL_ANY_SAMPLES_PASSED, q[1]);
    coreDrawRect(&d, -0.8f, -0.8f, -0.2f, -0.2f, 0.5f, 1, 0, 0, 1);
    glEndQuery(GL_ANY_SAMPLES_PASSED);
    /* Visible: a 16x12 pixel rectangle in the clear. */
    glBeginQuery(GL_SAMPLES_PASSED, q[2]);
    coreDrawRect(&d, 0.1f, -0.9f, 0.3f, -0.7f, 0.0f, 0, 1, 0, 1);
    glEndQuery(GL_SAMPLES_PASSED);
    glBeginQuery(GL_ANY_SAMPLES_PASSED, q[3]);
    coreDrawRect(&d, 0.4f, -0.9f, 0.6f, -0.7f, 0.0f, 0, 1, 1, 1);
    glEndQuery(GL_ANY_SAMPLES_PASSED);
    GLuint r[4];
    for (int i = 0; i < 4; ++i) glGetQueryObjectuiv(q[i], GL_QUERY_RESULT, &r[i]);
    printf("hidden samples %u any %u visible samples %u any %u\n", r[0], r[1], r[2], r[3]);
    oracleReportError("queries");

    /* Conditional rendering in the four modes: on the hidden queries nothing is drawn. */
    const GLenum modes[4] = {GL_QUERY_WAIT, GL_QUERY_NO_WAIT, GL_QUERY_BY_REGION_WAIT, GL_QUERY_BY_REGION_NO_WAIT};
    glDisable(GL_DEPTH_TEST);
    for (int m = 0; m < 4; ++m) {
        const float x = -0.9f + 0.45f * m;
        glBeginConditionalRender(q[0 + (m & 1)], modes[m]);
        coreDrawRect(&d, x, 0.0f, x + 0.35f, 0.35f, 0.0f, 1, 0, 1, 1); /* skipped */
        glEndConditionalRender();
        glBeginConditionalRender(q[2 + (m & 1)], modes[m]);
        coreDrawRect(&d, x, 0.45f, x + 0.35f, 0.8f, 0.0f, 1, 0.6f, 0.1f, 1); /* drawn */
        glEndConditionalRender();
    }
    /* Clears obey it too. */
    glEnable(GL_SCISSOR_TEST);
    const GLfloat yellow[4] = {1, 1, 0, 1}, cyan[4] = {0, 1, 1, 1};
    glScissor(120, 30, 20, 20);
    glBeginConditionalRender(q[1], GL_QUERY_WAIT);
    glClearBufferfv(GL_COLOR, 0, yellow); /* skipped */
    glEndConditionalRender();
    glScissor(144, 30, 12, 20);
    glBeginConditionalRender(q[3], GL_QUERY_WAIT);
    glClearBufferfv(GL_COLOR, 0, cyan); /* drawn */
    glEndConditionalRender();
    glDisable(GL_SCISSOR_TEST);
    oracleReportError("conditional");
    glEndQuery(GL_TIME_ELAPSED);
    GLuint64 t0 = 0, t1 = 0, elapsed = 0;
    queryCounter(q[0], GL_TIMESTAMP);
    oracleReportError("timestamp-reuses-occlusion");
    GLuint spare;
    glGenQueries(1, &spare);
    queryCounter(spare, GL_TIMESTAMP);
    getQueryObjectui64v(q[4], GL_QUERY_RESULT, &t0);
    getQueryObjectui64v(spare, GL_QUERY_RESULT, &t1);
    getQueryObjectui64v(q[5], GL_QUERY_RESULT, &elapsed);
    /* The elapsed time is not compared with t1 - t0: llvmpipe measures it at other points of its
     * pipeline than its timestamps, so under load it can exceed their difference. */
    printf("timestamps ordered %d elapsed plausible %d\n", t1 >= t0 && t0 > 0, elapsed < 10000000000ull);
    GLint available = 0;
    glGetQueryObjectiv(q[5], GL_QUERY_RESULT_AVAILABLE, &available);
    printf("available %d\n", available);
    oracleReportError("timers");
    corePrintPixel("skipped", 20, 70);
    corePrintPixel("drawn", 20, 100);
    corePrintPixel("clear-skipped", 125, 35);
    corePrintPixel("clear-drawn", 150, 35);
    coreOracleEnd(&core);
}
