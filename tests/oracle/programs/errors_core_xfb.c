/* errors_core_xfb.c - the errors of transform feedback (GL 3.3 core section 2.15,
 * ARB_transform_feedback2 / 3 as in GL 4.0) in a 4.0 core context: glTransformFeedbackVaryings'
 * arguments, glBeginTransformFeedback without a program, varyings or buffers, draws of the wrong
 * primitive class, what may not change while active (program, indexed bindings, object binding,
 * varyings, relinking the program), pause / resume / end out of order, the object calls and
 * glDrawTransformFeedback. Each line is one call's glGetError; nothing is drawn. */
#include "core_oracle.h"

static const char *kVertex =
    "#version 330 core\n"
    "layout(location = 0) in vec2 position;\n"
    "out vec2 vA;\n"
    "out float vB;\n"
    "void main() { vA = position; vB = position.x; gl_Position = vec4(position, 0.0, 1.0); }\n";
static const char *kFragment =
    "#version 330 core\n"
    "out vec4 result;\n"
    "void main() { result = vec4(1.0); }\n";

#define CHECK(label, call)                                  \
    do {                                                    \
        call;                                               \
        printf("%-44s 0x%04X\n", label, glGetError());      \
    } while (0)

static GLuint program(const char *const *names, int count, GLenum mode)
{
    GLint ok = 0;
    GLuint p = glCreateProgram();
    GLuint vs = glslCompile(GL_VERTEX_SHADER, kVertex, &ok);
    GLuint fs = glslCompile(GL_FRAGMENT_SHADER, kFragment, &ok);
    glAttachShader(p, vs);
    glAttachShader(p, fs);
    glDeleteShader(vs);
    glDeleteShader(fs);
    if (count > 0) glTransformFeedbackVaryings(p, count, names, mode);
    glLinkProgram(p);
    glGetProgramiv(p, GL_LINK_STATUS, &ok);
    printf("program link=%d\n", ok);
    return p;
}

void draw(void)
{
    CoreOracle core;
    if (!coreOracleBegin(&core, 4, 0)) return;
    static const char *const kOne[] = {"vA"};
    static const char *const kTwo[] = {"vA", "vB"};
    static const char *const kMissing[] = {"vA", "nothing"};
    static const char *const kNext[] = {"vA", "gl_NextBuffer", "vB"};
    static const char *const kTooManyNext[] = {"vA", "gl_NextBuffer", "gl_NextBuffer", "gl_NextBuffer", "gl_NextBuffer", "vB"};
    static const char *const kSkip[] = {"vA", "gl_SkipComponents2", "vB"};
    static const char *const kFive[] = {"vA", "vB", "vA", "vB", "vA"};
    GLuint plain = program(NULL, 0, 0);
    GLuint one = program(kOne, 1, GL_INTERLEAVED_ATTRIBS);
    GLuint two = program(kTwo, 2, GL_SEPARATE_ATTRIBS);
    GLuint missing = program(kMissing, 2, GL_INTERLEAVED_ATTRIBS);
    GLuint skip = program(kSkip, 3, GL_INTERLEAVED_ATTRIBS);
    GLint count = -1;
    glGetProgramiv(skip, GL_TRANSFORM_FEEDBACK_VARYINGS, &count);
    printf("skip varyings=%d\n", count);
    for (int i = 0; i < count; ++i) {
        char name[64] = {0};
        GLsizei length = -1, size = -1;
        GLenum type = 1;
        glGetTransformFeedbackVarying(skip, (GLuint)i, sizeof name, &length, &size, &type, name);
        printf("  skip varying %d '%s' size=%d type=0x%04X\n", i, name, size, type);
    }
    GLuint shader = glCreateShader(GL_VERTEX_SHADER);
    GLuint vao, buffers[2], objects[2], query;
    glGenVertexArrays(1, &vao);
    glBindVertexArray(vao);
    glGenBuffers(2, buffers);
    glBindBuffer(GL_ARRAY_BUFFER, buffers[0]);
    glBufferData(GL_ARRAY_BUFFER, 64, NULL, GL_STATIC_DRAW);
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, 0, (const void *)0);
    glBindBuffer(GL_TRANSFORM_FEEDBACK_BUFFER, buffers[1]);
    glBufferData(GL_TRANSFORM_FEEDBACK_BUFFER, 1024, NULL, GL_STREAM_READ);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, buffers[0]);
    glGenQueries(1, &query);
    oracleReportError("setup");

    /* glTransformFeedbackVaryings */
    CHECK("varyings bad mode", glTransformFeedbackVaryings(one, 1, kOne, GL_RGBA));
    CHECK("varyings count -1", glTransformFeedbackVaryings(one, -1, kOne, GL_INTERLEAVED_ATTRIBS));
    CHECK("varyings separate 5", glTransformFeedbackVaryings(one, 5, kFive, GL_SEPARATE_ATTRIBS));
    CHECK("varyings interleaved 5", glTransformFeedbackVaryings(plain, 5, kFive, GL_INTERLEAVED_ATTRIBS));
    CHECK("varyings shader name", glTransformFeedbackVaryings(shader, 1, kOne, GL_INTERLEAVED_ATTRIBS));
    CHECK("varyings unknown name", glTransformFeedbackVaryings(9999, 1, kOne, GL_INTERLEAVED_ATTRIBS));
    CHECK("varyings next-buffer separate", glTransformFeedbackVaryings(plain, 3, kNext, GL_SEPARATE_ATTRIBS));
    CHECK("varyings skip separate", glTransformFeedbackVaryings(plain, 3, kSkip, GL_SEPARATE_ATTRIBS));
    CHECK("varyings 5 buffers interleaved", glTransformFeedbackVaryings(plain, 6, kTooManyNext, GL_INTERLEAVED_ATTRIBS));
    CHECK("varyings reset plain", glTransformFeedbackVaryings(plain, 0, NULL, GL_INTERLEAVED_ATTRIBS));
    CHECK("get varying index 1 of 1", {
        char name[8];
        GLsizei size;
        GLenum type;
        glGetTransformFeedbackVarying(one, 1, sizeof name, NULL, &size, &type, name);
    });
    CHECK("get varying unknown program", {
        char name[8];
        GLsizei size;
        GLenum type;
        glGetTransformFeedbackVarying(9999, 0, sizeof name, NULL, &size, &type, name);
    });

    /* glBeginTransformFeedback */
    glUseProgram(one);
    CHECK("begin line-strip", glBeginTransformFeedback(GL_LINE_STRIP));
    CHECK("begin no buffer", glBeginTransformFeedback(GL_POINTS));
    glUseProgram(plain);
    glBindBufferBase(GL_TRANSFORM_FEEDBACK_BUFFER, 0, buffers[1]);
    CHECK("begin no varyings", glBeginTransformFeedback(GL_POINTS));
    glUseProgram(missing);
    printf("use unlinked 0x%04X\n", glGetError());
    glUseProgram(0);
    CHECK("begin no program", glBeginTransformFeedback(GL_POINTS));
    glUseProgram(two);
    CHECK("begin separate, one buffer", glBeginTransformFeedback(GL_POINTS));
    glBindBufferRange(GL_TRANSFORM_FEEDBACK_BUFFER, 1, buffers[1], 512, 256);
    CHECK("begin separate, two buffers", glBeginTransformFeedback(GL_POINTS));
    CHECK("begin again", glBeginTransformFeedback(GL_POINTS));
    CHECK("end", glEndTransformFeedback());
    CHECK("end again", glEndTransformFeedback());

    /* While active */
    glUseProgram(one);
    CHECK("begin lines", glBeginTransformFeedback(GL_LINES));
    CHECK("draw points", glDrawArrays(GL_POINTS, 0, 4));
    CHECK("draw triangles", glDrawArrays(GL_TRIANGLES, 0, 3));
    CHECK("draw line-loop", glDrawArrays(GL_LINE_LOOP, 0, 3));
    CHECK("draw elements triangle-strip", glDrawElements(GL_TRIANGLE_STRIP, 3, GL_UNSIGNED_SHORT, (const void *)0));
    CHECK("draw lines", glDrawArrays(GL_LINES, 0, 2));
    CHECK("use other program", glUseProgram(plain));
    CHECK("use same program", glUseProgram(one));
    CHECK("link active program", glLinkProgram(one));
    CHECK("link other program", glLinkProgram(plain));
    CHECK("bind-base while active", glBindBufferBase(GL_TRANSFORM_FEEDBACK_BUFFER, 0, buffers[1]));
    CHECK("bind-range while active", glBindBufferRange(GL_TRANSFORM_FEEDBACK_BUFFER, 1, buffers[1], 0, 64));
    CHECK("bind-base index 9 while active", glBindBufferBase(GL_TRANSFORM_FEEDBACK_BUFFER, 9, buffers[1]));
    CHECK("bind generic while active", glBindBuffer(GL_TRANSFORM_FEEDBACK_BUFFER, buffers[1]));
    CHECK("varyings while active", glTransformFeedbackVaryings(plain, 1, kOne, GL_INTERLEAVED_ATTRIBS));
    CHECK("begin query generated", glBeginQuery(GL_PRIMITIVES_GENERATED, query));
    CHECK("begin query generated again", glBeginQuery(GL_PRIMITIVES_GENERATED, query));
    CHECK("end query generated", glEndQuery(GL_PRIMITIVES_GENERATED));
    CHECK("end query written (none)", glEndQuery(GL_TRANSFORM_FEEDBACK_PRIMITIVES_WRITTEN));
    GLint active = -1, paused = -1;
    glGetIntegerv(GL_TRANSFORM_FEEDBACK_ACTIVE, &active);
    glGetIntegerv(GL_TRANSFORM_FEEDBACK_PAUSED, &paused);
    printf("active=%d paused=%d\n", active, paused);
    CHECK("bind object while active", glBindTransformFeedback(GL_TRANSFORM_FEEDBACK, 0));
    CHECK("resume unpaused", glResumeTransformFeedback());
    CHECK("pause", glPauseTransformFeedback());
    CHECK("pause again", glPauseTransformFeedback());
    glGetIntegerv(GL_TRANSFORM_FEEDBACK_PAUSED, &paused);
    printf("paused=%d\n", paused);
    CHECK("draw triangles while paused", glDrawArrays(GL_TRIANGLES, 0, 3));
    CHECK("use other program while paused", glUseProgram(plain));
    CHECK("link active program while paused", glLinkProgram(one));
    CHECK("bind-base while paused", glBindBufferBase(GL_TRANSFORM_FEEDBACK_BUFFER, 0, buffers[1]));
    CHECK("resume with other program", glResumeTransformFeedback());
    glUseProgram(one);
    CHECK("resume", glResumeTransformFeedback());
    CHECK("end", glEndTransformFeedback());

    /* Transform feedback objects */
    CHECK("gen -1", glGenTransformFeedbacks(-1, objects));
    CHECK("gen 2", glGenTransformFeedbacks(2, objects));
    printf("is before bind %d %d, is 0 %d\n", glIsTransformFeedback(objects[0]), glIsTransformFeedback(objects[1]),
           glIsTransformFeedback(0));
    CHECK("bind bad target", glBindTransformFeedback(GL_TRANSFORM_FEEDBACK_BUFFER, objects[0]));
    CHECK("bind unknown", glBindTransformFeedback(GL_TRANSFORM_FEEDBACK, 777));
    CHECK("bind object 0", glBindTransformFeedback(GL_TRANSFORM_FEEDBACK, objects[0]));
    GLint binding = -1;
    glGetIntegerv(GL_TRANSFORM_FEEDBACK_BINDING, &binding);
    printf("binding-is-object0 %d is %d\n", binding == (GLint)objects[0], glIsTransformFeedback(objects[0]));
    /* The new object's indexed bindings are its own (none). */
    glGetIntegeri_v(GL_TRANSFORM_FEEDBACK_BUFFER_BINDING, 0, &binding);
    printf("object0 buffer 0 = %d\n", binding);
    CHECK("indexed binding index 4", glGetIntegeri_v(GL_TRANSFORM_FEEDBACK_BUFFER_BINDING, 4, &binding));
    CHECK("begin object without buffer", glBeginTransformFeedback(GL_POINTS));
    CHECK("draw-feedback never ended", glDrawTransformFeedback(GL_POINTS, objects[0]));
    glBindBufferBase(GL_TRANSFORM_FEEDBACK_BUFFER, 0, buffers[1]);
    CHECK("begin object", glBeginTransformFeedback(GL_POINTS));
    CHECK("delete active object", glDeleteTransformFeedbacks(1, objects));
    CHECK("pause object", glPauseTransformFeedback());
    CHECK("bind other object while paused", glBindTransformFeedback(GL_TRANSFORM_FEEDBACK, objects[1]));
    CHECK("pause other object", glPauseTransformFeedback());
    CHECK("end other object", glEndTransformFeedback());
    CHECK("rebind object 0", glBindTransformFeedback(GL_TRANSFORM_FEEDBACK, objects[0]));
    glGetIntegerv(GL_TRANSFORM_FEEDBACK_ACTIVE, &active);
    glGetIntegerv(GL_TRANSFORM_FEEDBACK_PAUSED, &paused);
    printf("object0 active=%d paused=%d\n", active, paused);
    CHECK("resume object 0", glResumeTransformFeedback());
    CHECK("end object 0", glEndTransformFeedback());
    CHECK("draw-feedback bad mode", glDrawTransformFeedback(GL_RGBA, objects[0]));
    CHECK("draw-feedback unknown", glDrawTransformFeedback(GL_POINTS, 777));
    CHECK("draw-feedback ended", glDrawTransformFeedback(GL_POINTS, objects[0]));
    CHECK("draw-feedback-stream 4", glDrawTransformFeedbackStream(GL_POINTS, objects[0], 4));
    CHECK("draw-feedback-instanced 0", glDrawTransformFeedbackInstanced(GL_POINTS, objects[0], 0));
    CHECK("delete -1", glDeleteTransformFeedbacks(-1, objects));
    CHECK("delete bound object 0", glDeleteTransformFeedbacks(1, objects));
    glGetIntegerv(GL_TRANSFORM_FEEDBACK_BINDING, &binding);
    printf("binding after delete %d is %d\n", binding, glIsTransformFeedback(objects[0]));
    glGetIntegeri_v(GL_TRANSFORM_FEEDBACK_BUFFER_BINDING, 0, &binding);
    printf("default object buffer 0 is-buffer1 %d\n", binding == (GLint)buffers[1]);
    CHECK("pause inactive", glPauseTransformFeedback());
    CHECK("resume inactive", glResumeTransformFeedback());
    CHECK("delete object 1", glDeleteTransformFeedbacks(1, &objects[1]));

    glUseProgram(0);
    glBindVertexArray(0);
    glDeleteVertexArrays(1, &vao);
    glDeleteBuffers(2, buffers);
    glDeleteQueries(1, &query);
    glDeleteShader(shader);
    glDeleteProgram(plain);
    glDeleteProgram(one);
    glDeleteProgram(two);
    glDeleteProgram(missing);
    glDeleteProgram(skip);
    coreOracleEnd(&core);
}
