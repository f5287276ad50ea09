/* errors_core_vertex.c - the errors of the GL 3.0-3.3 buffer, uniform-block, draw and vertex
 * commands in a 3.3 core context: indexed bindings out of range or misaligned
 * (GL_UNIFORM_BUFFER_OFFSET_ALIGNMENT), glGetIntegeri_v indices and pnames, uniform-block
 * indices, glMapBufferRange's access-bit and range rules, glFlushMappedBufferRange,
 * glCopyBufferSubData overlap and bounds, draws while a buffer is mapped, divisors on bad
 * indices, base-vertex and instanced draws with bad modes or counts, glProvokingVertex, and the
 * sync-object misuse. Each line prints the glGetError the call left, then state that must be
 * unchanged. */
#include "core_oracle.h"

#define CHECK(label, call)                                       \
    do {                                                         \
        while (glGetError() != GL_NO_ERROR) {                    \
        }                                                        \
        call;                                                    \
        printf("%-34s 0x%04x\n", label, glGetError());           \
    } while (0)

static const char *kVertex =
    "#version 330 core\n"
    "layout(location = 0) in vec2 position;\n"
    "layout(std140) uniform Block { vec4 tint; mat4 m; };\n"
    "void main() { gl_Position = m * vec4(position, 0.0, 1.0) + tint; }\n";

static const char *kFragment =
    "#version 330 core\n"
    "out vec4 result;\n"
    "void main() { result = vec4(1.0); }\n";

void draw(void)
{
    CoreOracle core;
    if (!coreOracleBegin(&core, 3, 3)) return;
    GLuint p = glslProgram("errors", kVertex, kFragment, NULL);
    GLuint vao, buffers[3];
    glGenVertexArrays(1, &vao);
    glGenBuffers(3, buffers);
    GLint maxBindings = 0, alignment = 0;
    glGetIntegerv(GL_MAX_UNIFORM_BUFFER_BINDINGS, &maxBindings);
    glGetIntegerv(GL_UNIFORM_BUFFER_OFFSET_ALIGNMENT, &alignment);
    glBindBuffer(GL_UNIFORM_BUFFER, buffers[0]);
    glBufferData(GL_UNIFORM_BUFFER, 1024, NULL, GL_DYNAMIC_DRAW);

    /* Indexed bindings. */
    CHECK("bind-base bad target", glBindBufferBase(GL_ARRAY_BUFFER, 0, buffers[0]));
    CHECK("bind-base index = max", glBindBufferBase(GL_UNIFORM_BUFFER, (GLuint)maxBindings, buffers[0]));
    CHECK("bind-base ungenerated name", glBindBufferBase(GL_UNIFORM_BUFFER, 0, 4242));
    CHECK("bind-range size 0", glBindBufferRange(GL_UNIFORM_BUFFER, 1, buffers[0], 0, 0));
    CHECK("bind-range size < 0", glBindBufferRange(GL_UNIFORM_BUFFER, 1, buffers[0], 0, -16));
    CHECK("bind-range offset < 0", glBindBufferRange(GL_UNIFORM_BUFFER, 1, buffers[0], -16, 16));
    CHECK("bind-range misaligned", glBindBufferRange(GL_UNIFORM_BUFFER, 1, buffers[0], alignment / 2, 16));
    CHECK("bind-range aligned", glBindBufferRange(GL_UNIFORM_BUFFER, 1, buffers[0], alignment, 64));
    CHECK("bind-range zero buffer", glBindBufferRange(GL_UNIFORM_BUFFER, 2, 0, 3, 0));
    CHECK("bind-range tfb offset 2", glBindBufferRange(GL_TRANSFORM_FEEDBACK_BUFFER, 0, buffers[1], 2, 16));
    CHECK("bind-range tfb index 4", glBindBufferRange(GL_TRANSFORM_FEEDBACK_BUFFER, 4, buffers[1], 0, 16));
    GLint value = -1;
    CHECK("integeri bad index", glGetIntegeri_v(GL_UNIFORM_BUFFER_BINDING, (GLuint)maxBindings, &value));
    CHECK("integeri bad pname", glGetIntegeri_v(GL_ARRAY_BUFFER_BINDING, 0, &value));
    GLint64 value64 = -1;
    CHECK("integer64i start", glGetInteger64i_v(GL_UNIFORM_BUFFER_START, 1, &value64));
    printf("binding1 start %lld\n", (long long)value64);
    glGetIntegeri_v(GL_UNIFORM_BUFFER_SIZE, 1, &value);
    printf("binding1 size %d\n", value);

    /* Uniform blocks. */
    GLuint block = glGetUniformBlockIndex(p, "Block");
    printf("block index valid %d missing %d\n", block != GL_INVALID_INDEX, glGetUniformBlockIndex(p, "Nope") == GL_INVALID_INDEX);
    CHECK("block-binding bad index", glUniformBlockBinding(p, 7, 0));
    CHECK("block-binding binding = max", glUniformBlockBinding(p, block, (GLuint)maxBindings));
    CHECK("block-binding not a program", glUniformBlockBinding(9999, 0, 0));
    CHECK("block-iv bad index", glGetActiveUniformBlockiv(p, 7, GL_UNIFORM_BLOCK_DATA_SIZE, &value));
    CHECK("block-iv bad pname", glGetActiveUniformBlockiv(p, block, GL_UNIFORM_TYPE, &value));
    char name[32];
    CHECK("block-name bad index", glGetActiveUniformBlockName(p, 7, sizeof name, NULL, name));
    GLuint bad = 99;
    CHECK("uniformsiv bad index", glGetActiveUniformsiv(p, 1, &bad, GL_UNIFORM_OFFSET, &value));
    GLuint zero = 0;
    CHECK("uniformsiv bad pname", glGetActiveUniformsiv(p, 1, &zero, GL_UNIFORM_BLOCK_DATA_SIZE, &value));
    CHECK("uniform-name bad index", glGetActiveUniformName(p, 99, sizeof name, NULL, name));
    glGetActiveUniformBlockiv(p, block, GL_UNIFORM_BLOCK_BINDING, &value);
    printf("block binding unchanged %d\n", value);

    /* glMapBufferRange. */
    CHECK("map bad target", glMapBufferRange(GL_TEXTURE_2D, 0, 16, GL_MAP_READ_BIT));
    CHECK("map negative offset", glMapBufferRange(GL_UNIFORM_BUFFER, -4, 16, GL_MAP_READ_BIT));
    CHECK("map past end", glMapBufferRange(GL_UNIFORM_BUFFER, 1000, 64, GL_MAP_READ_BIT));
    CHECK("map length 0", glMapBufferRange(GL_UNIFORM_BUFFER, 0, 0, GL_MAP_READ_BIT));
    CHECK("map no read/write", glMapBufferRange(GL_UNIFORM_BUFFER, 0, 16, GL_MAP_INVALIDATE_RANGE_BIT));
    CHECK("map unknown bit", glMapBufferRange(GL_UNIFORM_BUFFER, 0, 16, GL_MAP_WRITE_BIT | 0x1000));
    CHECK("map read + invalidate", glMapBufferRange(GL_UNIFORM_BUFFER, 0, 16, GL_MAP_READ_BIT | GL_MAP_INVALIDATE_BUFFER_BIT));
    CHECK("map read + unsynchronized", glMapBufferRange(GL_UNIFORM_BUFFER, 0, 16, GL_MAP_READ_BIT | GL_MAP_UNSYNCHRONIZED_BIT));
    CHECK("map flush without write", glMapBufferRange(GL_UNIFORM_BUFFER, 0, 16, GL_MAP_READ_BIT | GL_MAP_FLUSH_EXPLICIT_BIT));
    CHECK("map no buffer", glMapBufferRange(GL_COPY_READ_BUFFER, 0, 16, GL_MAP_READ_BIT));
    CHECK("flush not mapped", glFlushMappedBufferRange(GL_UNIFORM_BUFFER, 0, 16));
    CHECK("map write + flush", glMapBufferRange(GL_UNIFORM_BUFFER, 64, 128, GL_MAP_WRITE_BIT | GL_MAP_FLUSH_EXPLICIT_BIT));
    CHECK("map again", glMapBufferRange(GL_UNIFORM_BUFFER, 0, 16, GL_MAP_READ_BIT));
    GLint64 mapOffset = -1, mapLength = -1;
    GLint flags = -1;
    glGetBufferParameteri64v(GL_UNIFORM_BUFFER, GL_BUFFER_MAP_OFFSET, &mapOffset);
    glGetBufferParameteri64v(GL_UNIFORM_BUFFER, GL_BUFFER_MAP_LENGTH, &mapLength);
    glGetBufferParameteriv(GL_UNIFORM_BUFFER, GL_BUFFER_ACCESS_FLAGS, &flags);
    printf("mapped offset %lld length %lld flags 0x%x\n", (long long)mapOffset, (long long)mapLength, flags);
    CHECK("flush past mapping", glFlushMappedBufferRange(GL_UNIFORM_BUFFER, 100, 64));
    CHECK("flush negative", glFlushMappedBufferRange(GL_UNIFORM_BUFFER, -1, 4));
    CHECK("flush inside", glFlushMappedBufferRange(GL_UNIFORM_BUFFER, 16, 64));
    CHECK("subdata while mapped", glBufferSubData(GL_UNIFORM_BUFFER, 0, 4, &value));
    CHECK("unmap", glUnmapBuffer(GL_UNIFORM_BUFFER));
    CHECK("unmap again", glUnmapBuffer(GL_UNIFORM_BUFFER));
    CHECK("i64v bad pname", glGetBufferParameteri64v(GL_UNIFORM_BUFFER, GL_BUFFER_MAP_POINTER, &value64));

    /* glCopyBufferSubData. */
    glBindBuffer(GL_COPY_READ_BUFFER, buffers[0]);
    glBindBuffer(GL_COPY_WRITE_BUFFER, buffers[0]);
    CHECK("copy bad target", glCopyBufferSubData(GL_TEXTURE_2D, GL_COPY_WRITE_BUFFER, 0, 0, 4));
    CHECK("copy overlap", glCopyBufferSubData(GL_COPY_READ_BUFFER, GL_COPY_WRITE_BUFFER, 0, 8, 16));
    CHECK("copy same, disjoint", glCopyBufferSubData(GL_COPY_READ_BUFFER, GL_COPY_WRITE_BUFFER, 0, 512, 16));
    CHECK("copy past end", glCopyBufferSubData(GL_COPY_READ_BUFFER, GL_COPY_WRITE_BUFFER, 1000, 0, 64));
    CHECK("copy negative size", glCopyBufferSubData(GL_COPY_READ_BUFFER, GL_COPY_WRITE_BUFFER, 0, 512, -4));
    glBindBuffer(GL_COPY_WRITE_BUFFER, 0);
    CHECK("copy no write buffer", glCopyBufferSubData(GL_COPY_READ_BUFFER, GL_COPY_WRITE_BUFFER, 0, 0, 4));
    glBindBuffer(GL_COPY_WRITE_BUFFER, buffers[2]);
    glBufferData(GL_COPY_WRITE_BUFFER, 64, NULL, GL_STATIC_DRAW);
    glMapBuffer(GL_COPY_WRITE_BUFFER, GL_WRITE_ONLY);
    CHECK("copy into mapped", glCopyBufferSubData(GL_COPY_READ_BUFFER, GL_COPY_WRITE_BUFFER, 0, 0, 4));
    glUnmapBuffer(GL_COPY_WRITE_BUFFER);

    /* Draws and vertex state. */
    CHECK("divisor without vao", glVertexAttribDivisor(0, 1));
    glBindVertexArray(vao);
    CHECK("divisor bad index", glVertexAttribDivisor(16, 1));
    glBindBuffer(GL_ARRAY_BUFFER, buffers[1]);
    glBufferData(GL_ARRAY_BUFFER, 64, NULL, GL_STATIC_DRAW);
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, 0, (const void *)0);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, buffers[2]);
    CHECK("instanced bad mode", glDrawArraysInstanced(GL_QUADS + 100, 0, 3, 2));
    CHECK("instanced negative count", glDrawArraysInstanced(GL_TRIANGLES, 0, 3, -1));
    CHECK("instanced zero instances", glDrawArraysInstanced(GL_TRIANGLES, 0, 3, 0));
    CHECK("elements-instanced bad type", glDrawElementsInstanced(GL_TRIANGLES, 3, GL_FLOAT, (const void *)0, 2));
    CHECK("base-vertex bad mode", glDrawElementsBaseVertex(0x7777, 3, GL_UNSIGNED_SHORT, (const void *)0, 2));
    CHECK("base-vertex negative count", glDrawElementsBaseVertex(GL_TRIANGLES, -3, GL_UNSIGNED_SHORT, (const void *)0, 2));
    CHECK("range-base-vertex end < start", glDrawRangeElementsBaseVertex(GL_TRIANGLES, 5, 2, 3, GL_UNSIGNED_SHORT, (const void *)0, 1));
    const GLsizei counts[1] = {3};
    const void *offsets[1] = {(const void *)0};
    const GLint bases[1] = {1};
    CHECK("multi-base-vertex bad mode", glMultiDrawElementsBaseVertex(0x7777, counts, GL_UNSIGNED_SHORT, offsets, 1, bases));
    CHECK("multi-base-vertex count < 0", glMultiDrawElementsBaseVertex(GL_TRIANGLES, counts, GL_UNSIGNED_SHORT, offsets, -1, bases));
    glMapBuffer(GL_ARRAY_BUFFER, GL_WRITE_ONLY);
    CHECK("draw with mapped array", glDrawArrays(GL_TRIANGLES, 0, 3));
    CHECK("draw-elements with mapped array", glDrawElements(GL_TRIANGLES, 3, GL_UNSIGNED_SHORT, (const void *)0));
    glUnmapBuffer(GL_ARRAY_BUFFER);
    CHECK("provoking bad mode", glProvokingVertex(GL_TRIANGLES));
    glGetIntegerv(GL_PROVOKING_VERTEX, &value);
    printf("provoking still last %d\n", value == GL_LAST_VERTEX_CONVENTION);

    /* Sync objects. */
    GLsync bogus = (GLsync)(size_t)0x1234;
    CHECK("fence bad condition", glFenceSync(0x1234, 0));
    CHECK("fence bad flags", glFenceSync(GL_SYNC_GPU_COMMANDS_COMPLETE, 1));
    glDrawArrays(GL_TRIANGLES, 0, 3);
    GLsync fence = glFenceSync(GL_SYNC_GPU_COMMANDS_COMPLETE, 0);
    printf("fence is-sync %d bogus %d null %d\n", glIsSync(fence), glIsSync(bogus), glIsSync(NULL));
    CHECK("client-wait bogus", glClientWaitSync(bogus, 0, 0));
    CHECK("client-wait bad flags", glClientWaitSync(fence, 0x8, 0));
    CHECK("wait bogus", glWaitSync(bogus, 0, GL_TIMEOUT_IGNORED));
    CHECK("wait flags", glWaitSync(fence, 1, GL_TIMEOUT_IGNORED));
    CHECK("wait timeout", glWaitSync(fence, 0, 5));
    CHECK("wait ok", glWaitSync(fence, 0, GL_TIMEOUT_IGNORED));
    GLenum waited = glClientWaitSync(fence, GL_SYNC_FLUSH_COMMANDS_BIT, 1000000000ull);
    printf("client-wait done %d\n", waited == GL_ALREADY_SIGNALED || waited == GL_CONDITION_SATISFIED);
    GLint syncValue[4] = {-1, -1, -1, -1};
    GLsizei syncLength = -1;
    glGetSynciv(fence, GL_OBJECT_TYPE, 1, &syncLength, &syncValue[0]);
    glGetSynciv(fence, GL_SYNC_CONDITION, 1, NULL, &syncValue[1]);
    glGetSynciv(fence, GL_SYNC_FLAGS, 1, NULL, &syncValue[2]);
    glGetSynciv(fence, GL_SYNC_STATUS, 1, NULL, &syncValue[3]);
    printf("sync type 0x%x condition 0x%x flags %d status 0x%x length %d\n", syncValue[0], syncValue[1], syncValue[2],
           syncValue[3], syncLength);
    printf("client-wait again already %d\n", glClientWaitSync(fence, 0, 0) == GL_ALREADY_SIGNALED);
    CHECK("synciv bad pname", glGetSynciv(fence, GL_TEXTURE_2D, 1, NULL, syncValue));
    CHECK("synciv bogus", glGetSynciv(bogus, GL_SYNC_STATUS, 1, NULL, syncValue));
    CHECK("delete sync null", glDeleteSync(NULL));
    CHECK("delete sync bogus", glDeleteSync(bogus));
    CHECK("delete sync", glDeleteSync(fence));
    printf("deleted is-sync %d\n", glIsSync(fence));
    CHECK("client-wait deleted", glClientWaitSync(fence, 0, 0));

    /* 64-bit queries. */
    GLint64 wide = 0, t1 = 0, t2 = 0;
    GLint narrow = 0;
    glGetInteger64v(GL_MAX_SERVER_WAIT_TIMEOUT, &wide);
    printf("max-server-wait positive %d\n", wide > 0);
    glGetInteger64v(GL_MAX_UNIFORM_BLOCK_SIZE, &wide);
    glGetIntegerv(GL_MAX_UNIFORM_BLOCK_SIZE, &narrow);
    printf("64-bit block size matches %d\n", wide == narrow);
    glGetInteger64v(GL_TIMESTAMP, &t1);
    glGetInteger64v(GL_TIMESTAMP, &t2);
    printf("timestamps positive %d ordered %d\n", t1 > 0, t2 >= t1);
    CHECK("integer64 bad pname", glGetInteger64v(GL_TEXTURE_2D + 1, &wide));

    glDeleteBuffers(3, buffers);
    glDeleteVertexArrays(1, &vao);
    glDeleteProgram(p);
    coreOracleEnd(&core);
}
