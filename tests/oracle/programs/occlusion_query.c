/* occlusion_query.c - GL 1.5 occlusion queries (section 4.1.6A): samples passed by quads that
 * are hidden, half hidden and visible behind an occluder, with colour and depth writes off as
 * programs do for visibility tests, a query compiled into a display list, one spanning a
 * glFlush, the object and target queries, and the errors (bad target, name 0, nested begin,
 * end without begin, results of an active or never begun query).  Then the ARB_imaging entry
 * points, which Mesa's llvmpipe does not implement: each must record INVALID_OPERATION and
 * leave its output untouched.  Quads sit on whole pixels under a pixel-exact glOrtho, so the
 * counts are exact. */
#include "oracle.h"

static void quad(float x0, float y0, float x1, float y1, float z)
{
    glBegin(GL_QUADS);
    glVertex3f(x0, y0, z);
    glVertex3f(x1, y0, z);
    glVertex3f(x1, y1, z);
    glVertex3f(x0, y1, z);
    glEnd();
}

static void report(const char *label, GLuint id)
{
    GLuint samples = 12345, available = 12345;
    GLint signedSamples = -1;
    /* The result first: whether it is available before that is the implementation's choice. */
    glGetQueryObjectuiv(id, GL_QUERY_RESULT, &samples);
    glGetQueryObjectiv(id, GL_QUERY_RESULT, &signedSamples);
    glGetQueryObjectuiv(id, GL_QUERY_RESULT_AVAILABLE, &available);
    printf("%s: available %u samples %u (signed %d)\n", label, available, samples, signedSamples);
    oracleReportError(label);
}

static void imagingErrors(void)
{
    GLubyte table[256 * 4] = {0};
    GLfloat f[16];
    GLint iv[16];
    for (int i = 0; i < 16; ++i) {
        f[i] = -7.0f;
        iv[i] = -7;
    }
    glColorTable(GL_COLOR_TABLE, GL_RGBA, 256, GL_RGBA, GL_UNSIGNED_BYTE, table);
    oracleReportError("glColorTable");
    glColorSubTable(GL_COLOR_TABLE, 0, 16, GL_RGBA, GL_UNSIGNED_BYTE, table);
    oracleReportError("glColorSubTable");
    glColorTableParameteriv(GL_COLOR_TABLE, GL_COLOR_TABLE_SCALE, iv);
    oracleReportError("glColorTableParameteriv");
    glColorTableParameterfv(GL_COLOR_TABLE, GL_COLOR_TABLE_BIAS, f);
    oracleReportError("glColorTableParameterfv");
    glCopyColorSubTable(GL_COLOR_TABLE, 0, 0, 0, 16);
    oracleReportError("glCopyColorSubTable");
    glCopyColorTable(GL_COLOR_TABLE, GL_RGBA, 0, 0, 16);
    oracleReportError("glCopyColorTable");
    glGetColorTable(GL_COLOR_TABLE, GL_RGBA, GL_UNSIGNED_BYTE, table);
    oracleReportError("glGetColorTable");
    glGetColorTableParameterfv(GL_COLOR_TABLE, GL_COLOR_TABLE_WIDTH, f);
    oracleReportError("glGetColorTableParameterfv");
    glGetColorTableParameteriv(GL_COLOR_TABLE, GL_COLOR_TABLE_WIDTH, iv);
    oracleReportError("glGetColorTableParameteriv");
    glHistogram(GL_HISTOGRAM, 256, GL_RGBA, GL_FALSE);
    oracleReportError("glHistogram");
    glResetHistogram(GL_HISTOGRAM);
    oracleReportError("glResetHistogram");
    glGetHistogram(GL_HISTOGRAM, GL_FALSE, GL_RGBA, GL_UNSIGNED_BYTE, table);
    oracleReportError("glGetHistogram");
    glGetHistogramParameterfv(GL_HISTOGRAM, GL_HISTOGRAM_WIDTH, f);
    oracleReportError("glGetHistogramParameterfv");
    glGetHistogramParameteriv(GL_HISTOGRAM, GL_HISTOGRAM_WIDTH, iv);
    oracleReportError("glGetHistogramParameteriv");
    glMinmax(GL_MINMAX, GL_RGBA, GL_FALSE);
    oracleReportError("glMinmax");
    glResetMinmax(GL_MINMAX);
    oracleReportError("glResetMinmax");
    glGetMinmax(GL_MINMAX, GL_FALSE, GL_RGBA, GL_UNSIGNED_BYTE, table);
    oracleReportError("glGetMinmax");
    glGetMinmaxParameterfv(GL_MINMAX, GL_MINMAX_FORMAT, f);
    oracleReportError("glGetMinmaxParameterfv");
    glGetMinmaxParameteriv(GL_MINMAX, GL_MINMAX_FORMAT, iv);
    oracleReportError("glGetMinmaxParameteriv");
    glConvolutionFilter1D(GL_CONVOLUTION_1D, GL_RGBA, 3, GL_RGBA, GL_UNSIGNED_BYTE, table);
    oracleReportError("glConvolutionFilter1D");
    glConvolutionFilter2D(GL_CONVOLUTION_2D, GL_RGBA, 3, 3, GL_RGBA, GL_UNSIGNED_BYTE, table);
    oracleReportError("glConvolutionFilter2D");
    glConvolutionParameterf(GL_CONVOLUTION_2D, GL_CONVOLUTION_BORDER_MODE, (GLfloat)GL_REDUCE);
    oracleReportError("glConvolutionParameterf");
    glConvolutionParameterfv(GL_CONVOLUTION_2D, GL_CONVOLUTION_FILTER_SCALE, f);
    oracleReportError("glConvolutionParameterfv");
    glConvolutionParameteri(GL_CONVOLUTION_2D, GL_CONVOLUTION_BORDER_MODE, GL_REDUCE);
    oracleReportError("glConvolutionParameteri");
    glConvolutionParameteriv(GL_CONVOLUTION_2D, GL_CONVOLUTION_FILTER_BIAS, iv);
    oracleReportError("glConvolutionParameteriv");
    glCopyConvolutionFilter1D(GL_CONVOLUTION_1D, GL_RGBA, 0, 0, 3);
    oracleReportError("glCopyConvolutionFilter1D");
    glCopyConvolutionFilter2D(GL_CONVOLUTION_2D, GL_RGBA, 0, 0, 3, 3);
    oracleReportError("glCopyConvolutionFilter2D");
    glGetConvolutionFilter(GL_CONVOLUTION_2D, GL_RGBA, GL_UNSIGNED_BYTE, table);
    oracleReportError("glGetConvolutionFilter");
    glGetConvolutionParameterfv(GL_CONVOLUTION_2D, GL_CONVOLUTION_WIDTH, f);
    oracleReportError("glGetConvolutionParameterfv");
    glGetConvolutionParameteriv(GL_CONVOLUTION_2D, GL_CONVOLUTION_WIDTH, iv);
    oracleReportError("glGetConvolutionParameteriv");
    glSeparableFilter2D(GL_SEPARABLE_2D, GL_RGBA, 3, 3, GL_RGBA, GL_UNSIGNED_BYTE, table, table);
    oracleReportError("glSeparableFilter2D");
    glGetSeparableFilter(GL_SEPARABLE_2D, GL_RGBA, GL_UNSIGNED_BYTE, table, table, table);
    oracleReportError("glGetSeparableFilter");
    int untouched = 1;
    for (int i = 0; i < 16; ++i) untouched = untouched && f[i] == -7.0f && iv[i] == -7;
    for (int i = 0; i < 256 * 4; ++i) untouched = untouched && table[i] == 0;
    printf("imaging outputs untouched %d\n", untouched);
}

void draw(void)
{
    GLint bits = -1, current = -1;
    glGetQueryiv(GL_SAMPLES_PASSED, GL_QUERY_COUNTER_BITS, &bits);
    printf("counter bits %d\n", bits);
    oracleReportError("counter bits");

    GLuint q[6];
    glGenQueries(6, q);
    printf("is query before begin %d\n", glIsQuery(q[0]));
    report("never begun", q[0]);

    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, kOracleWidth, 0, kOracleHeight, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glEnable(GL_DEPTH_TEST);
    glClearColor(0.1f, 0.1f, 0.15f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);

    /* The occluder, near. */
    glColor3f(0.8f, 0.8f, 0.8f);
    quad(20, 20, 100, 100, 0.5f);

    /* Visibility tests with writes off. */
    glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
    glDepthMask(GL_FALSE);
    glBeginQuery(GL_SAMPLES_PASSED, q[0]);
    glGetQueryiv(GL_SAMPLES_PASSED, GL_CURRENT_QUERY, &current);
    printf("current query is q0 %d\n", current == (GLint)q[0]);
    report("active", q[0]);
    glBeginQuery(GL_SAMPLES_PASSED, q[1]);
    oracleReportError("nested begin");
    quad(30, 30, 90, 90, -0.5f); /* hidden */
    glEndQuery(GL_SAMPLES_PASSED);
    report("hidden", q[0]);
    printf("is query after begin %d\n", glIsQuery(q[0]));

    glBeginQuery(GL_SAMPLES_PASSED, q[1]);
    quad(60, 40, 140, 60, -0.5f); /* 40 of 80 columns beyond the occluder */
    glEndQuery(GL_SAMPLES_PASSED);
    report("half hidden", q[1]);

    glBeginQuery(GL_SAMPLES_PASSED, q[2]);
    quad(110, 10, 150, 30, -0.5f); /* in the clear */
    glFlush();
    quad(110, 80, 120, 110, -0.5f);
    glEndQuery(GL_SAMPLES_PASSED);
    report("visible across a flush", q[2]);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glDepthMask(GL_TRUE);

    /* A query compiled into a display list, with the drawing it counts. */
    GLuint list = glGenLists(1);
    glNewList(list, GL_COMPILE);
    glBeginQuery(GL_SAMPLES_PASSED, q[3]);
    glColor3f(0.2f, 0.7f, 0.3f);
    quad(5, 105, 45, 115, 0.0f);
    glEndQuery(GL_SAMPLES_PASSED);
    glEndList();
    printf("is query after compiling %d\n", glIsQuery(q[3]));
    glCallList(list);
    report("display list", q[3]);

    /* Depth test off: every fragment reaching the test passes. */
    glDisable(GL_DEPTH_TEST);
    glBeginQuery(GL_SAMPLES_PASSED, q[4]);
    glColor3f(0.9f, 0.3f, 0.2f);
    quad(40, 40, 60, 50, -0.9f);
    glEndQuery(GL_SAMPLES_PASSED);
    report("depth test off", q[4]);

    /* Errors. */
    glBeginQuery(GL_SAMPLES_PASSED + 1, q[5]);
    oracleReportError("begin bad target");
    glBeginQuery(GL_SAMPLES_PASSED, 0);
    oracleReportError("begin name 0");
    glEndQuery(GL_SAMPLES_PASSED);
    oracleReportError("end without begin");
    glEndQuery(GL_SAMPLES_PASSED + 1);
    oracleReportError("end bad target");
    glGetQueryiv(GL_SAMPLES_PASSED, GL_QUERY_RESULT, &current);
    oracleReportError("getQueryiv bad pname");
    GLuint value = 7;
    glGetQueryObjectuiv(q[0], GL_CURRENT_QUERY, &value);
    printf("bad pname left %u\n", value);
    oracleReportError("getQueryObject bad pname");
    glGenQueries(-1, q);
    oracleReportError("gen negative");
    glBegin(GL_POINTS);
    glBeginQuery(GL_SAMPLES_PASSED, q[5]);
    glEnd();
    oracleReportError("begin inside glBegin");
    /* A name glGenQueries did not return is accepted by GL 1.5. */
    glBeginQuery(GL_SAMPLES_PASSED, 4242);
    glEndQuery(GL_SAMPLES_PASSED);
    report("ungenerated name", 4242);
    glDeleteQueries(6, q);
    printf("is query after delete %d\n", glIsQuery(q[0]));
    oracleReportError("delete");

    imagingErrors();

    /* Show the quads the counts came from. */
    glColor3f(0.3f, 0.4f, 0.9f);
    quad(60, 40, 140, 60, -0.5f);
    glColor3f(0.9f, 0.8f, 0.2f);
    quad(110, 10, 150, 30, -0.5f);
    quad(110, 80, 120, 110, -0.5f);
}
