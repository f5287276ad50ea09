/* core_debug_output.c - debug output (GL 4.3 / KHR_debug) in a 4.3 core context: the initial
 * state and limits, application messages into the log (ordering, overflow, retrieval with short
 * buffers), glDebugMessageControl by source / type / severity and by id list, debug groups (their
 * push / pop messages, per-group control state restored on pop, stack overflow and underflow),
 * the message GL errors generate (source, type and severity only: the text is the library's),
 * the callback (replacing the log, user parameter, glGetPointerv), GL_DEBUG_OUTPUT disabled,
 * object labels on every kind of object (set, replace, remove, truncated reads, bad names) and
 * every error of these commands; first, in the compatibility context, a message and the labels
 * of display lists and of the default transform feedback object. Each CHECK line prints the
 * glGetError the call left. The image is a quad drawn inside a debug group. */
#include "core_oracle.h"

#define CHECK(label, call)                                       \
    do {                                                         \
        while (glGetError() != GL_NO_ERROR) {                    \
        }                                                        \
        call;                                                    \
        printf("%-36s 0x%04x\n", label, glGetError());           \
    } while (0)

/* Prints and removes every message in the log; API errors print without id and text. */
static void drainLog(const char *label)
{
    GLint count = 0;
    glGetIntegerv(GL_DEBUG_LOGGED_MESSAGES, &count);
    printf("%s: %d logged\n", label, count);
    for (;;) {
        GLenum source = 0, type = 0, severity = 0;
        GLuint id = 0;
        GLsizei length = 0;
        char text[256];
        GLint next = 0;
        glGetIntegerv(GL_DEBUG_NEXT_LOGGED_MESSAGE_LENGTH, &next);
        if (glGetDebugMessageLog(1, sizeof text, &source, &type, &id, &severity, &length, text) == 0) break;
        if (source == GL_DEBUG_SOURCE_API && type == GL_DEBUG_TYPE_ERROR)
            printf("  api error severity 0x%04x\n", severity);
        else
            printf("  0x%04x 0x%04x id %u 0x%04x len %d next %d \"%s\"\n", source, type, id, severity, length,
                   next, text);
    }
}

static void insert(GLenum source, GLenum type, GLuint id, GLenum severity, const char *text)
{
    glDebugMessageInsert(source, type, id, severity, -1, text);
}

typedef struct Received {
    int count;
    GLenum lastType;
    GLuint lastId;
    const void *user;
    char text[64];
} Received;

static void GLAPIENTRY onMessage(GLenum source, GLenum type, GLuint id, GLenum severity, GLsizei length,
                                 const GLchar *message, const void *user)
{
    (void)source;
    (void)severity;
    Received *r = (Received *)user;
    /* Only the messages this program causes: the library may add notes of its own. */
    if (type == GL_DEBUG_TYPE_OTHER || type == GL_DEBUG_TYPE_PERFORMANCE) return;
    r->count++;
    r->lastType = type;
    r->lastId = id;
    r->user = user;
    if (type != GL_DEBUG_TYPE_ERROR) snprintf(r->text, sizeof r->text, "%.*s", (int)length, message);
}

static void label(GLenum identifier, GLuint name, const char *what)
{
    char text[64] = "unchanged";
    GLsizei length = -1;
    while (glGetError() != GL_NO_ERROR) {
    }
    glObjectLabel(identifier, name, -1, what);
    GLenum set = glGetError();
    glGetObjectLabel(identifier, name, sizeof text, &length, text);
    GLenum get = glGetError();
    printf("label 0x%04x set 0x%04x get 0x%04x len %d \"%s\"\n", identifier, set, get, length, text);
}

static const char *kVertex =
    "#version 330 core\n"
    "layout(location = 0) in vec2 position;\n"
    "void main() { gl_Position = vec4(position, 0.0, 1.0); }\n";

static const char *kFragment =
    "#version 330 core\n"
    "out vec4 result;\n"
    "void main() { result = vec4(0.2, 0.7, 0.4, 1.0); }\n";

void draw(void)
{
    /* The compatibility context has debug output too (KHR_debug), display-list labels included. */
    glEnable(GL_DEBUG_OUTPUT);
    insert(GL_DEBUG_SOURCE_APPLICATION, GL_DEBUG_TYPE_MARKER, 1, GL_DEBUG_SEVERITY_NOTIFICATION, "compatibility");
    GLuint list = glGenLists(1);
    glNewList(list, GL_COMPILE);
    glEndList();
    label(GL_DISPLAY_LIST, list, "display list");
    label(GL_DISPLAY_LIST, list + 7, "no such list");
    label(GL_TRANSFORM_FEEDBACK, 0, "default transform feedback");
    drainLog("compatibility");
    glDisable(GL_DEBUG_OUTPUT);

    CoreOracle core;
    if (!coreOracleBegin(&core, 4, 3)) return;

    /* Initial state (OSMesa contexts are never debug contexts) and limits. */
    GLint value = -1;
    glGetIntegerv(GL_CONTEXT_FLAGS, &value);
    printf("context flags %d\n", value);
    printf("debug output %d synchronous %d\n", glIsEnabled(GL_DEBUG_OUTPUT), glIsEnabled(GL_DEBUG_OUTPUT_SYNCHRONOUS));
    const GLenum limits[] = {GL_MAX_DEBUG_MESSAGE_LENGTH, GL_MAX_DEBUG_LOGGED_MESSAGES, GL_MAX_DEBUG_GROUP_STACK_DEPTH,
                             GL_MAX_LABEL_LENGTH, GL_DEBUG_LOGGED_MESSAGES, GL_DEBUG_NEXT_LOGGED_MESSAGE_LENGTH,
                             GL_DEBUG_GROUP_STACK_DEPTH};
    GLint maxLogged = 0, maxDepth = 0, maxLength = 0, maxLabel = 0;
    for (unsigned i = 0; i < sizeof limits / sizeof limits[0]; ++i) {
        value = -1;
        glGetIntegerv(limits[i], &value);
        printf("limit 0x%04x %d\n", limits[i], value);
        if (limits[i] == GL_MAX_DEBUG_LOGGED_MESSAGES) maxLogged = value;
        if (limits[i] == GL_MAX_DEBUG_GROUP_STACK_DEPTH) maxDepth = value;
        if (limits[i] == GL_MAX_DEBUG_MESSAGE_LENGTH) maxLength = value;
        if (limits[i] == GL_MAX_LABEL_LENGTH) maxLabel = value;
    }
    void *pointer = (void *)1;
    glGetPointerv(GL_DEBUG_CALLBACK_FUNCTION, &pointer);
    printf("callback initially %d\n", pointer == NULL);
    drainLog("initial");

    /* With output disabled, nothing is logged. */
    insert(GL_DEBUG_SOURCE_APPLICATION, GL_DEBUG_TYPE_MARKER, 1, GL_DEBUG_SEVERITY_NOTIFICATION, "dropped");
    glEnable(0x1234);
    drainLog("disabled");
    while (glGetError() != GL_NO_ERROR) {
    }

    glEnable(GL_DEBUG_OUTPUT);
    glEnable(GL_DEBUG_OUTPUT_SYNCHRONOUS);
    printf("debug output %d synchronous %d\n", glIsEnabled(GL_DEBUG_OUTPUT), glIsEnabled(GL_DEBUG_OUTPUT_SYNCHRONOUS));

    /* Application messages: order kept, default filter (LOW severity and above... and notifications). */
    insert(GL_DEBUG_SOURCE_APPLICATION, GL_DEBUG_TYPE_MARKER, 10, GL_DEBUG_SEVERITY_NOTIFICATION, "marker");
    insert(GL_DEBUG_SOURCE_THIRD_PARTY, GL_DEBUG_TYPE_PORTABILITY, 11, GL_DEBUG_SEVERITY_LOW, "third party low");
    insert(GL_DEBUG_SOURCE_APPLICATION, GL_DEBUG_TYPE_PERFORMANCE, 12, GL_DEBUG_SEVERITY_HIGH, "app high");
    glDebugMessageInsert(GL_DEBUG_SOURCE_APPLICATION, GL_DEBUG_TYPE_OTHER, 13, GL_DEBUG_SEVERITY_MEDIUM, 5,
                         "counted text");
    drainLog("inserted");

    /* Overflow: beyond the maximum the newest messages are dropped. */
    for (int i = 0; i < maxLogged + 3; ++i) {
        char text[32];
        snprintf(text, sizeof text, "message %d", i);
        insert(GL_DEBUG_SOURCE_APPLICATION, GL_DEBUG_TYPE_OTHER, 100 + (GLuint)i, GL_DEBUG_SEVERITY_HIGH, text);
    }
    drainLog("overflow");

    /* Retrieval with arrays and a text buffer too small for the second message. */
    insert(GL_DEBUG_SOURCE_APPLICATION, GL_DEBUG_TYPE_OTHER, 200, GL_DEBUG_SEVERITY_HIGH, "short");
    insert(GL_DEBUG_SOURCE_APPLICATION, GL_DEBUG_TYPE_OTHER, 201, GL_DEBUG_SEVERITY_HIGH, "a much longer message");
    insert(GL_DEBUG_SOURCE_APPLICATION, GL_DEBUG_TYPE_OTHER, 202, GL_DEBUG_SEVERITY_HIGH, "third");
    {
        GLenum sources[3] = {0}, types[3] = {0}, severities[3] = {0};
        GLuint ids[3] = {0};
        GLsizei lengths[3] = {0};
        char text[12];
        memset(text, '#', sizeof text);
        GLuint got = glGetDebugMessageLog(3, sizeof text, sources, types, ids, severities, lengths, text);
        printf("fetched %u: ids %u %u lengths %d %d text \"%s\"\n", got, ids[0], ids[1], lengths[0], lengths[1], text);
        got = glGetDebugMessageLog(3, 0, sources, types, ids, severities, lengths, NULL);
        printf("fetched without text %u id %u\n", got, got ? ids[0] : 0);
        drainLog("after partial fetch");
    }

    /* Filters by source, type and severity, then by ids. */
    glDebugMessageControl(GL_DEBUG_SOURCE_APPLICATION, GL_DONT_CARE, GL_DEBUG_SEVERITY_LOW, 0, NULL, GL_FALSE);
    insert(GL_DEBUG_SOURCE_APPLICATION, GL_DEBUG_TYPE_OTHER, 300, GL_DEBUG_SEVERITY_LOW, "app low filtered");
    insert(GL_DEBUG_SOURCE_APPLICATION, GL_DEBUG_TYPE_OTHER, 301, GL_DEBUG_SEVERITY_HIGH, "app high kept");
    insert(GL_DEBUG_SOURCE_THIRD_PARTY, GL_DEBUG_TYPE_OTHER, 302, GL_DEBUG_SEVERITY_LOW, "third low kept");
    glDebugMessageControl(GL_DONT_CARE, GL_DEBUG_TYPE_MARKER, GL_DONT_CARE, 0, NULL, GL_FALSE);
    insert(GL_DEBUG_SOURCE_THIRD_PARTY, GL_DEBUG_TYPE_MARKER, 303, GL_DEBUG_SEVERITY_HIGH, "marker filtered");
    const GLuint ids[] = {400, 402};
    glDebugMessageControl(GL_DEBUG_SOURCE_APPLICATION, GL_DEBUG_TYPE_OTHER, GL_DONT_CARE, 2, ids, GL_FALSE);
    insert(GL_DEBUG_SOURCE_APPLICATION, GL_DEBUG_TYPE_OTHER, 400, GL_DEBUG_SEVERITY_HIGH, "id 400 filtered");
    insert(GL_DEBUG_SOURCE_APPLICATION, GL_DEBUG_TYPE_OTHER, 401, GL_DEBUG_SEVERITY_HIGH, "id 401 kept");
    insert(GL_DEBUG_SOURCE_THIRD_PARTY, GL_DEBUG_TYPE_OTHER, 400, GL_DEBUG_SEVERITY_HIGH, "third id 400 kept");
    glDebugMessageControl(GL_DEBUG_SOURCE_APPLICATION, GL_DEBUG_TYPE_OTHER, GL_DONT_CARE, 1, ids, GL_TRUE);
    insert(GL_DEBUG_SOURCE_APPLICATION, GL_DEBUG_TYPE_OTHER, 400, GL_DEBUG_SEVERITY_HIGH, "id 400 back");
    /* A later severity rule overrides an earlier id rule and the other way round. */
    glDebugMessageControl(GL_DONT_CARE, GL_DONT_CARE, GL_DEBUG_SEVERITY_HIGH, 0, NULL, GL_FALSE);
    insert(GL_DEBUG_SOURCE_APPLICATION, GL_DEBUG_TYPE_OTHER, 400, GL_DEBUG_SEVERITY_HIGH, "high filtered");
    glDebugMessageControl(GL_DEBUG_SOURCE_APPLICATION, GL_DEBUG_TYPE_OTHER, GL_DONT_CARE, 1, ids, GL_TRUE);
    insert(GL_DEBUG_SOURCE_APPLICATION, GL_DEBUG_TYPE_OTHER, 400, GL_DEBUG_SEVERITY_HIGH, "id enabled again");
    glDebugMessageControl(GL_DONT_CARE, GL_DONT_CARE, GL_DONT_CARE, 0, NULL, GL_TRUE);
    drainLog("filters");

    /* Errors of glDebugMessageControl and glDebugMessageInsert. */
    CHECK("control bad source", glDebugMessageControl(0x1234, GL_DONT_CARE, GL_DONT_CARE, 0, NULL, GL_TRUE));
    CHECK("control bad type", glDebugMessageControl(GL_DONT_CARE, 0x1234, GL_DONT_CARE, 0, NULL, GL_TRUE));
    CHECK("control bad severity", glDebugMessageControl(GL_DONT_CARE, GL_DONT_CARE, 0x1234, 0, NULL, GL_TRUE));
    CHECK("control ids, source dont-care",
          glDebugMessageControl(GL_DONT_CARE, GL_DEBUG_TYPE_OTHER, GL_DONT_CARE, 1, ids, GL_TRUE));
    CHECK("control ids, type dont-care",
          glDebugMessageControl(GL_DEBUG_SOURCE_API, GL_DONT_CARE, GL_DONT_CARE, 1, ids, GL_TRUE));
    CHECK("control ids, severity set",
          glDebugMessageControl(GL_DEBUG_SOURCE_API, GL_DEBUG_TYPE_OTHER, GL_DEBUG_SEVERITY_LOW, 1, ids, GL_TRUE));
    CHECK("control negative count",
          glDebugMessageControl(GL_DEBUG_SOURCE_API, GL_DEBUG_TYPE_OTHER, GL_DONT_CARE, -1, ids, GL_TRUE));
    CHECK("insert source api", insert(GL_DEBUG_SOURCE_API, GL_DEBUG_TYPE_OTHER, 1, GL_DEBUG_SEVERITY_HIGH, "x"));
    CHECK("insert bad type", insert(GL_DEBUG_SOURCE_APPLICATION, 0x1234, 1, GL_DEBUG_SEVERITY_HIGH, "x"));
    CHECK("insert bad severity", insert(GL_DEBUG_SOURCE_APPLICATION, GL_DEBUG_TYPE_OTHER, 1, 0x1234, "x"));
    CHECK("insert type dont-care", insert(GL_DEBUG_SOURCE_APPLICATION, GL_DONT_CARE, 1, GL_DEBUG_SEVERITY_HIGH, "x"));
    {
        char *longText = calloc((size_t)maxLength + 2, 1);
        memset(longText, 'x', (size_t)maxLength);
        CHECK("insert length = max", insert(GL_DEBUG_SOURCE_APPLICATION, GL_DEBUG_TYPE_OTHER, 1,
                                            GL_DEBUG_SEVERITY_HIGH, longText));
        longText[maxLength - 1] = '\0';
        CHECK("insert length = max - 1", insert(GL_DEBUG_SOURCE_APPLICATION, GL_DEBUG_TYPE_OTHER, 2,
                                                GL_DEBUG_SEVERITY_HIGH, longText));
        free(longText);
    }
    CHECK("log count 0", glGetDebugMessageLog(0, 0, NULL, NULL, NULL, NULL, NULL, NULL));
    CHECK("log negative buffer", glGetDebugMessageLog(1, -1, NULL, NULL, NULL, NULL, NULL, NULL));
    drainLog("after errors");

    /* Errors generate API error messages. */
    glEnable(0x1234);
    glBindBuffer(GL_ARRAY_BUFFER, 4242);
    glViewport(0, 0, -1, 1);
    while (glGetError() != GL_NO_ERROR) {
    }
    drainLog("api errors");
    glDebugMessageControl(GL_DEBUG_SOURCE_API, GL_DEBUG_TYPE_ERROR, GL_DONT_CARE, 0, NULL, GL_FALSE);
    glEnable(0x1234);
    while (glGetError() != GL_NO_ERROR) {
    }
    drainLog("api errors filtered");
    glDebugMessageControl(GL_DONT_CARE, GL_DONT_CARE, GL_DONT_CARE, 0, NULL, GL_TRUE);

    /* Groups: push / pop messages, control state per group, depth. */
    glPushDebugGroup(GL_DEBUG_SOURCE_APPLICATION, 500, -1, "outer");
    glGetIntegerv(GL_DEBUG_GROUP_STACK_DEPTH, &value);
    printf("depth %d\n", value);
    glDebugMessageControl(GL_DEBUG_SOURCE_APPLICATION, GL_DONT_CARE, GL_DONT_CARE, 0, NULL, GL_FALSE);
    insert(GL_DEBUG_SOURCE_APPLICATION, GL_DEBUG_TYPE_OTHER, 501, GL_DEBUG_SEVERITY_HIGH, "in outer, filtered");
    glPushDebugGroup(GL_DEBUG_SOURCE_THIRD_PARTY, 502, 5, "inner group");
    insert(GL_DEBUG_SOURCE_APPLICATION, GL_DEBUG_TYPE_OTHER, 503, GL_DEBUG_SEVERITY_HIGH, "in inner, inherited");
    insert(GL_DEBUG_SOURCE_THIRD_PARTY, GL_DEBUG_TYPE_OTHER, 504, GL_DEBUG_SEVERITY_HIGH, "in inner, third");
    glGetIntegerv(GL_DEBUG_GROUP_STACK_DEPTH, &value);
    printf("depth %d\n", value);
    glPopDebugGroup();
    glPopDebugGroup();
    insert(GL_DEBUG_SOURCE_APPLICATION, GL_DEBUG_TYPE_OTHER, 505, GL_DEBUG_SEVERITY_HIGH, "after pop, restored");
    drainLog("groups");
    CHECK("pop at depth 1", glPopDebugGroup());
    CHECK("push bad source", glPushDebugGroup(GL_DEBUG_SOURCE_API, 1, -1, "x"));
    for (int i = 1; i < maxDepth; ++i) glPushDebugGroup(GL_DEBUG_SOURCE_APPLICATION, (GLuint)i, -1, "deep");
    glGetIntegerv(GL_DEBUG_GROUP_STACK_DEPTH, &value);
    printf("depth %d\n", value);
    CHECK("push beyond max", glPushDebugGroup(GL_DEBUG_SOURCE_APPLICATION, 1, -1, "too deep"));
    for (int i = 1; i < maxDepth; ++i) glPopDebugGroup();
    glGetIntegerv(GL_DEBUG_GROUP_STACK_DEPTH, &value);
    printf("depth %d\n", value);
    while (glGetError() != GL_NO_ERROR) {
    }
    glDebugMessageControl(GL_DONT_CARE, GL_DEBUG_TYPE_PUSH_GROUP, GL_DONT_CARE, 0, NULL, GL_FALSE);
    glDebugMessageControl(GL_DONT_CARE, GL_DEBUG_TYPE_POP_GROUP, GL_DONT_CARE, 0, NULL, GL_FALSE);
    drainLog("deep groups");
    glDebugMessageControl(GL_DONT_CARE, GL_DONT_CARE, GL_DONT_CARE, 0, NULL, GL_TRUE);

    /* The callback replaces the log. */
    Received received = {0};
    glDebugMessageCallback(onMessage, &received);
    void *function = NULL, *user = NULL;
    glGetPointerv(GL_DEBUG_CALLBACK_FUNCTION, &function);
    glGetPointerv(GL_DEBUG_CALLBACK_USER_PARAM, &user);
    printf("callback set %d user %d\n", function == (void *)onMessage, user == (void *)&received);
    insert(GL_DEBUG_SOURCE_APPLICATION, GL_DEBUG_TYPE_MARKER, 600, GL_DEBUG_SEVERITY_NOTIFICATION, "to callback");
    printf("received %d type 0x%04x id %u user %d \"%s\"\n", received.count, received.lastType, received.lastId,
           received.user == (void *)&received, received.text);
    glEnable(0x1234);
    printf("received %d type 0x%04x\n", received.count, received.lastType);
    while (glGetError() != GL_NO_ERROR) {
    }
    drainLog("with callback");
    glDebugMessageCallback(NULL, NULL);
    insert(GL_DEBUG_SOURCE_APPLICATION, GL_DEBUG_TYPE_MARKER, 601, GL_DEBUG_SEVERITY_NOTIFICATION, "to log again");
    drainLog("callback removed");

    /* Object labels. */
    GLuint program = glslProgram("labels", kVertex, kFragment, NULL);
    GLuint shader = glCreateShader(GL_VERTEX_SHADER);
    GLuint buffer, texture, vao, framebuffer, renderbuffer, sampler, query;
    glGenBuffers(1, &buffer);
    glBindBuffer(GL_ARRAY_BUFFER, buffer);
    glGenTextures(1, &texture);
    glBindTexture(GL_TEXTURE_2D, texture);
    glGenVertexArrays(1, &vao);
    glBindVertexArray(vao);
    glGenFramebuffers(1, &framebuffer);
    glBindFramebuffer(GL_FRAMEBUFFER, framebuffer);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glGenRenderbuffers(1, &renderbuffer);
    glBindRenderbuffer(GL_RENDERBUFFER, renderbuffer);
    glGenSamplers(1, &sampler);
    glBindSampler(0, sampler);
    glGenQueries(1, &query);
    glBeginQuery(GL_SAMPLES_PASSED, query);
    glEndQuery(GL_SAMPLES_PASSED);
    label(GL_BUFFER, buffer, "buffer");
    label(GL_SHADER, shader, "shader");
    label(GL_PROGRAM, program, "program");
    label(GL_VERTEX_ARRAY, vao, "vertex array");
    label(GL_QUERY, query, "query");
    label(GL_SAMPLER, sampler, "sampler");
    label(GL_TEXTURE, texture, "texture");
    label(GL_RENDERBUFFER, renderbuffer, "renderbuffer");
    label(GL_FRAMEBUFFER, framebuffer, "framebuffer");
    label(GL_BUFFER, buffer, "buffer renamed");
    label(GL_BUFFER, 4242, "no such buffer");
    label(GL_TEXTURE, 4242, "no such texture");
    label(GL_PROGRAM, shader, "a shader as a program");
    label(GL_SHADER, program, "a program as a shader");
    label(0x1234, buffer, "bad identifier");
    label(GL_DISPLAY_LIST, 1, "display list in core");
    {
        char text[8];
        GLsizei length = -1;
        glGetObjectLabel(GL_BUFFER, buffer, sizeof text, &length, text);
        printf("truncated len %d \"%s\"\n", length, text);
        length = -1;
        glGetObjectLabel(GL_BUFFER, buffer, 0, &length, NULL);
        printf("length only %d\n", length);
        CHECK("get label negative size", glGetObjectLabel(GL_BUFFER, buffer, -1, &length, text));
        glObjectLabel(GL_BUFFER, buffer, 3, "abcdef");
        glGetObjectLabel(GL_BUFFER, buffer, sizeof text, &length, text);
        printf("counted label len %d \"%s\"\n", length, text);
        glObjectLabel(GL_BUFFER, buffer, 0, NULL);
        text[0] = 'z';
        glGetObjectLabel(GL_BUFFER, buffer, sizeof text, &length, text);
        printf("removed label len %d \"%s\"\n", length, text);
        char *longLabel = calloc((size_t)maxLabel + 2, 1);
        memset(longLabel, 'y', (size_t)maxLabel);
        CHECK("label length = max", glObjectLabel(GL_TEXTURE, texture, -1, longLabel));
        CHECK("label counted length = max", glObjectLabel(GL_TEXTURE, texture, maxLabel, longLabel));
        CHECK("label negative length", glObjectLabel(GL_TEXTURE, texture, -2, "x"));
        free(longLabel);
        glGetObjectLabel(GL_TEXTURE, texture, sizeof text, &length, text);
        printf("texture label kept len %d \"%s\"\n", length, text);
    }
    GLsync sync = glFenceSync(GL_SYNC_GPU_COMMANDS_COMPLETE, 0);
    {
        char text[16] = "unchanged";
        GLsizei length = -1;
        CHECK("ptr label", glObjectPtrLabel(sync, -1, "fence"));
        CHECK("get ptr label", glGetObjectPtrLabel(sync, sizeof text, &length, text));
        printf("ptr label len %d \"%s\"\n", length, text);
        CHECK("ptr label not a sync", glObjectPtrLabel((void *)&length, -1, "bad"));
        CHECK("get ptr label not a sync", glGetObjectPtrLabel((void *)&length, sizeof text, &length, text));
    }
    glDeleteSync(sync);
    glDeleteBuffers(1, &buffer);
    label(GL_BUFFER, buffer, "deleted buffer");
    /* A new object has no label, whatever name it got. (Names glGenBuffers returned but no
     * glBindBuffer created yet are not labelled here: the spec says they are not objects,
     * Mesa accepts labels for them.) */
    glGenBuffers(1, &buffer);
    glBindBuffer(GL_ARRAY_BUFFER, buffer);
    {
        char text[16] = "unchanged";
        GLsizei length = -1;
        glGetObjectLabel(GL_BUFFER, buffer, sizeof text, &length, text);
        printf("new buffer len %d \"%s\"\n", length, text);
    }
    while (glGetError() != GL_NO_ERROR) {
    }
    drainLog("labels");

    /* Draw inside a group; debug state leaves rendering alone. */
    glPushDebugGroup(GL_DEBUG_SOURCE_APPLICATION, 700, -1, "draw");
    const GLfloat quad[] = {-0.6f, -0.5f, 0.7f, -0.4f, -0.5f, 0.6f, 0.5f, 0.5f};
    GLuint vbo;
    glGenBuffers(1, &vbo);
    glBindBuffer(GL_ARRAY_BUFFER, vbo);
    glBufferData(GL_ARRAY_BUFFER, sizeof quad, quad, GL_STATIC_DRAW);
    glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, 0, 0);
    glEnableVertexAttribArray(0);
    glUseProgram(program);
    glClearColor(0.1f, 0.1f, 0.2f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
    glPopDebugGroup();
    drainLog("draw");
    printf("final error 0x%04x\n", glGetError());
    coreOracleEnd(&core);
}
