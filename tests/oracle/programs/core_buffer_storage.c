/* core_buffer_storage.c - buffers without binding (GL 4.5 direct state access), immutable
 * storage (GL 4.4 glBufferStorage) and invalidation (GL 4.3) in a 4.5 core context:
 * glCreateBuffers objects, glNamedBufferStorage with each flag combination's rules, a persistent
 * mapping written while a draw reads the buffer, glNamedBufferSubData only with
 * DYNAMIC_STORAGE_BIT, glCopyNamedBufferSubData / glGetNamedBufferSubData, the parameter queries
 * (IMMUTABLE_STORAGE, STORAGE_FLAGS of mutable and immutable stores), and every error: names that
 * are no buffer (0, never generated, generated but not created), respecifying immutable storage,
 * mapping with access the storage does not allow, bad flags. Each CHECK line prints the
 * glGetError the call left. The image: two quads whose vertices come from a persistently mapped
 * buffer and from one filled by glCopyNamedBufferSubData. */
#include "core_oracle.h"

#define CHECK(label, call)                                       \
    do {                                                         \
        while (glGetError() != GL_NO_ERROR) {                    \
        }                                                        \
        call;                                                    \
        printf("%-44s 0x%04x\n", label, glGetError());           \
    } while (0)

/* Mesa's libOSMesa exports none of GL 4.5's direct-state-access functions: both libraries are
 * asked through OSMesaGetProcAddress, as a GL 4.5 program would. */
#define DSA_FUNCTIONS(X) X(CreateBuffers, PFNGLCREATEBUFFERSPROC) X(NamedBufferStorage, PFNGLNAMEDBUFFERSTORAGEPROC) X(NamedBufferData, PFNGLNAMEDBUFFERDATAPROC) X(NamedBufferSubData, PFNGLNAMEDBUFFERSUBDATAPROC) X(GetNamedBufferSubData, PFNGLGETNAMEDBUFFERSUBDATAPROC) X(CopyNamedBufferSubData, PFNGLCOPYNAMEDBUFFERSUBDATAPROC) X(MapNamedBuffer, PFNGLMAPNAMEDBUFFERPROC) X(MapNamedBufferRange, PFNGLMAPNAMEDBUFFERRANGEPROC) X(UnmapNamedBuffer, PFNGLUNMAPNAMEDBUFFERPROC) X(GetNamedBufferParameteriv, PFNGLGETNAMEDBUFFERPARAMETERIVPROC) X(GetNamedBufferParameteri64v, PFNGLGETNAMEDBUFFERPARAMETERI64VPROC) X(GetNamedBufferPointerv, PFNGLGETNAMEDBUFFERPOINTERVPROC)
#define DECLARE(name, type) static type p##name;
DSA_FUNCTIONS(DECLARE)
#define glCreateBuffers pCreateBuffers
#define glNamedBufferStorage pNamedBufferStorage
#define glNamedBufferData pNamedBufferData
#define glNamedBufferSubData pNamedBufferSubData
#define glGetNamedBufferSubData pGetNamedBufferSubData
#define glCopyNamedBufferSubData pCopyNamedBufferSubData
#define glMapNamedBuffer pMapNamedBuffer
#define glMapNamedBufferRange pMapNamedBufferRange
#define glUnmapNamedBuffer pUnmapNamedBuffer
#define glGetNamedBufferParameteriv pGetNamedBufferParameteriv
#define glGetNamedBufferParameteri64v pGetNamedBufferParameteri64v
#define glGetNamedBufferPointerv pGetNamedBufferPointerv

static int loadFunctions(void)
{
    int ok = 1;
#define LOAD(name, type) ok &= (p##name = (type)oracleProc("gl" #name)) != NULL;
    DSA_FUNCTIONS(LOAD)
    return ok;
}

static const char *kVertex =
    "#version 450 core\n"
    "layout(location = 0) in vec2 position;\n"
    "layout(location = 1) in vec3 color;\n"
    "out vec3 shade;\n"
    "void main() { shade = color; gl_Position = vec4(position, 0.0, 1.0); }\n";

static const char *kFragment =
    "#version 450 core\n"
    "in vec3 shade;\n"
    "out vec4 result;\n"
    "void main() { result = vec4(shade, 1.0); }\n";

static void printParameters(const char *label, GLuint buffer)
{
    GLint size = -1, usage = -1, immutable = -1, flags = -1, mapped = -1;
    GLint64 size64 = -1;
    glGetNamedBufferParameteriv(buffer, GL_BUFFER_SIZE, &size);
    glGetNamedBufferParameteri64v(buffer, GL_BUFFER_SIZE, &size64);
    glGetNamedBufferParameteriv(buffer, GL_BUFFER_USAGE, &usage);
    glGetNamedBufferParameteriv(buffer, GL_BUFFER_IMMUTABLE_STORAGE, &immutable);
    glGetNamedBufferParameteriv(buffer, GL_BUFFER_STORAGE_FLAGS, &flags);
    glGetNamedBufferParameteriv(buffer, GL_BUFFER_MAPPED, &mapped);
    printf("%s: size %d/%lld usage 0x%04x immutable %d flags 0x%x mapped %d\n", label, size, (long long)size64,
           usage, immutable, flags, mapped);
}

void draw(void)
{
    CoreOracle core;
    if (!coreOracleBegin(&core, 4, 5)) return;
    printf("functions found %d\n", loadFunctions());
    glslProgram("storage", kVertex, kFragment, NULL);
    GLuint vao;
    glGenVertexArrays(1, &vao);
    glBindVertexArray(vao);

    GLuint buffers[4] = {0};
    glCreateBuffers(4, buffers);
    printf("created are buffers %d %d\n", glIsBuffer(buffers[0]), glIsBuffer(buffers[3]));
    printParameters("created", buffers[0]);

    /* A persistent, coherent mapping written while drawing: quad one. */
    const GLbitfield persistent = GL_MAP_WRITE_BIT | GL_MAP_PERSISTENT_BIT | GL_MAP_COHERENT_BIT;
    glNamedBufferStorage(buffers[0], 4 * 5 * sizeof(GLfloat), NULL, persistent);
    printParameters("persistent storage", buffers[0]);
    GLfloat *mapped = (GLfloat *)glMapNamedBufferRange(buffers[0], 0, 4 * 5 * sizeof(GLfloat), persistent);
    printf("mapped %d error 0x%04x\n", mapped != NULL, glGetError());
    const GLfloat quadA[20] = {-0.9f, -0.8f, 1, 0.2f, 0.2f, -0.1f, -0.8f, 1, 0.6f, 0.2f,
                               -0.9f, 0.6f,  0.2f, 0.2f, 1, -0.1f, 0.7f, 0.9f, 0.9f, 0.2f};
    if (mapped) memcpy(mapped, quadA, sizeof quadA);
    glBindBuffer(GL_ARRAY_BUFFER, buffers[0]);
    glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, 5 * sizeof(GLfloat), (void *)0);
    glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, 5 * sizeof(GLfloat), (void *)(2 * sizeof(GLfloat)));
    glEnableVertexAttribArray(0);
    glEnableVertexAttribArray(1);
    glClearColor(0.1f, 0.1f, 0.12f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
    printf("draw while mapped persistently: 0x%04x\n", glGetError());
    CHECK("sub-data without DYNAMIC_STORAGE", glNamedBufferSubData(buffers[0], 0, 4, quadA));
    CHECK("buffer data on immutable storage", glNamedBufferData(buffers[0], 16, NULL, GL_STATIC_DRAW));
    CHECK("storage again", glNamedBufferStorage(buffers[0], 16, NULL, 0));
    CHECK("bound buffer storage again", glBufferStorage(GL_ARRAY_BUFFER, 16, NULL, 0));
    CHECK("map again while mapped", glMapNamedBufferRange(buffers[0], 0, 4, GL_MAP_WRITE_BIT));
    CHECK("unmap", glUnmapNamedBuffer(buffers[0]));
    CHECK("read map of write-only storage", glMapNamedBufferRange(buffers[0], 0, 4, GL_MAP_READ_BIT));
    CHECK("glMapNamedBuffer read of write-only storage", glMapNamedBuffer(buffers[0], GL_READ_ONLY));

    /* Dynamic storage filled by sub-data, then copied into a mutable buffer: quad two. */
    const GLfloat quadB[20] = {0.1f, -0.7f, 0.2f, 0.9f, 0.3f, 0.9f, -0.8f, 0.2f, 0.5f, 0.9f,
                               0.2f, 0.8f,  0.9f, 0.9f, 0.2f, 0.8f, 0.6f, 0.1f, 0.8f, 0.6f};
    glNamedBufferStorage(buffers[1], sizeof quadB, NULL, GL_DYNAMIC_STORAGE_BIT | GL_MAP_READ_BIT);
    glNamedBufferSubData(buffers[1], 0, sizeof quadB, quadB);
    printParameters("dynamic storage", buffers[1]);
    glNamedBufferData(buffers[2], sizeof quadB, NULL, GL_DYNAMIC_COPY);
    printParameters("mutable", buffers[2]);
    glCopyNamedBufferSubData(buffers[1], buffers[2], 0, 0, sizeof quadB);
    GLfloat back[4] = {0};
    glGetNamedBufferSubData(buffers[2], 4 * sizeof(GLfloat), sizeof back, back);
    printf("copied %.2f %.2f %.2f %.2f error 0x%04x\n", back[0], back[1], back[2], back[3], glGetError());
    const GLfloat *readBack = (const GLfloat *)glMapNamedBuffer(buffers[1], GL_READ_ONLY);
    printf("read map of dynamic storage %.2f error 0x%04x\n", readBack ? readBack[2] : -1.0f, glGetError());
    void *pointer = NULL;
    glGetNamedBufferPointerv(buffers[1], GL_BUFFER_MAP_POINTER, &pointer);
    printf("map pointer matches %d\n", pointer == (const void *)readBack);
    glUnmapNamedBuffer(buffers[1]);
    glBindBuffer(GL_ARRAY_BUFFER, buffers[2]);
    glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, 5 * sizeof(GLfloat), (void *)0);
    glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, 5 * sizeof(GLfloat), (void *)(2 * sizeof(GLfloat)));
    glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);

    /* Names that are no buffer object. */
    GLuint generated = 0;
    glGenBuffers(1, &generated);
    CHECK("named data, buffer 0", glNamedBufferData(0, 16, NULL, GL_STATIC_DRAW));
    CHECK("named data, never generated", glNamedBufferData(4242, 16, NULL, GL_STATIC_DRAW));
    CHECK("named data, generated not created", glNamedBufferData(generated, 16, NULL, GL_STATIC_DRAW));
    CHECK("named storage, never generated", glNamedBufferStorage(4242, 16, NULL, 0));
    CHECK("named sub-data, never generated", glNamedBufferSubData(4242, 0, 4, quadA));
    CHECK("copy from no buffer", glCopyNamedBufferSubData(4242, buffers[2], 0, 0, 4));
    CHECK("copy to no buffer", glCopyNamedBufferSubData(buffers[2], 4242, 0, 0, 4));
    CHECK("map no buffer", glMapNamedBufferRange(4242, 0, 4, GL_MAP_READ_BIT));
    CHECK("unmap no buffer", glUnmapNamedBuffer(4242));
    GLint value = -7;
    CHECK("parameter of no buffer", glGetNamedBufferParameteriv(4242, GL_BUFFER_SIZE, &value));
    CHECK("bad parameter", glGetNamedBufferParameteriv(buffers[2], GL_BUFFER_BINDING, &value));
    printf("value untouched %d\n", value);
    CHECK("bad pointer name", glGetNamedBufferPointerv(buffers[2], GL_BUFFER_SIZE, &pointer));
    CHECK("create -1", glCreateBuffers(-1, &generated));

    /* glBufferStorage's argument rules. */
    CHECK("storage size 0", glNamedBufferStorage(buffers[3], 0, NULL, 0));
    CHECK("storage size -1", glNamedBufferStorage(buffers[3], -1, NULL, 0));
    CHECK("storage unknown flag", glNamedBufferStorage(buffers[3], 16, NULL, 0x80000));
    CHECK("storage persistent without read/write", glNamedBufferStorage(buffers[3], 16, NULL, GL_MAP_PERSISTENT_BIT));
    CHECK("storage coherent without persistent",
          glNamedBufferStorage(buffers[3], 16, NULL, GL_MAP_WRITE_BIT | GL_MAP_COHERENT_BIT));
    CHECK("bound storage, no buffer bound", (glBindBuffer(GL_COPY_WRITE_BUFFER, 0),
                                             glBufferStorage(GL_COPY_WRITE_BUFFER, 16, NULL, 0)));
    CHECK("bound storage, bad target", glBufferStorage(GL_TEXTURE_2D, 16, NULL, 0));
    CHECK("storage client bit", glNamedBufferStorage(buffers[3], 16, NULL, GL_CLIENT_STORAGE_BIT | GL_MAP_READ_BIT));
    printParameters("client storage", buffers[3]);
    CHECK("persistent map of non-persistent storage",
          glMapNamedBufferRange(buffers[3], 0, 4, GL_MAP_READ_BIT | GL_MAP_PERSISTENT_BIT));
    CHECK("persistent map of a mutable store",
          glMapNamedBufferRange(buffers[2], 0, 4, GL_MAP_READ_BIT | GL_MAP_PERSISTENT_BIT));
    CHECK("sub-data into a persistent mapping", glNamedBufferSubData(buffers[2], 0, 4, quadB));
    CHECK("get sub-data of a persistent mapping", glGetNamedBufferSubData(buffers[2], 0, 4, back));
    CHECK("unmap mutable", glUnmapNamedBuffer(buffers[2]));
    CHECK("sub-data past the end", glNamedBufferSubData(buffers[2], 70, 16, quadB));
    /* (An offset near 2^63 crashes Mesa 22, whose offset + size overflows; glint's robustness
     * probes cover it.) */

    /* Invalidation: only errors to see. */
    CHECK("invalidate data", glInvalidateBufferData(buffers[2]));
    CHECK("invalidate sub-data", glInvalidateBufferSubData(buffers[2], 4, 8));
    CHECK("invalidate past the end", glInvalidateBufferSubData(buffers[2], 4, 800));
    CHECK("invalidate no buffer", glInvalidateBufferData(4242));
    glMapNamedBuffer(buffers[2], GL_READ_ONLY);
    CHECK("invalidate while mapped", glInvalidateBufferData(buffers[2]));
    glUnmapNamedBuffer(buffers[2]);
    coreOracleEnd(&core);
}
