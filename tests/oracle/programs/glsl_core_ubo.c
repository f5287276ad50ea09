/* glsl_core_ubo.c - GL 3.1 uniform blocks in a 3.3 core context: a std140 block "Scene" holding
 * a mat4, a vec3 array, a struct and a row_major mat3, declared by two programs that read it
 * through one binding point (glUniformBlockBinding); an instance-named block, an array of
 * blocks bound element by element, and a #version 420 block with layout(binding = N). Between
 * draws the buffer changes through glBufferSubData, glMapBufferRange, glMapBuffer and a rebind of another range
 * (glBindBufferRange at an aligned offset); each quad shows the block contents of its draw.
 * Prints the block queries (indices valid, data sizes, member offsets / strides / matrix
 * strides / row-major flags by name, bindings, referenced-by flags) and the indexed binding
 * state (glGetIntegeri_v / glGetInteger64i_v). */
#include "core_oracle.h"

#define SCENE_DECL                                                                               \
    "struct Light { vec3 colour; float gain; };\n"                                               \
    "layout(std140) uniform Scene { mat4 transform; vec3 tints[3]; Light light; layout(row_major) " \
    "mat3 rot; float scale; };\n"

static const char *kVertexA =
    "#version 330 core\n" SCENE_DECL
    "out vec3 vColour;\n"
    "void main() {\n"
    "  vec2 corner = vec2(gl_VertexID & 1, gl_VertexID >> 1);\n"
    "  vec3 p = rot * vec3(corner * 2.0 - 1.0, 0.0) * scale;\n"
    "  gl_Position = transform * vec4(p, 1.0);\n"
    "  vColour = tints[gl_VertexID % 3] * light.colour * light.gain;\n"
    "}\n";

static const char *kFragmentA =
    "#version 330 core\n"
    "in vec3 vColour;\n"
    "out vec4 result;\n"
    "void main() { result = vec4(vColour, 1.0); }\n";

static const char *kVertexB =
    "#version 330 core\n" SCENE_DECL
    "uniform Extra { vec2 shift; float fade; } extra;\n"
    "out vec3 vColour;\n"
    "void main() {\n"
    "  vec2 corner = vec2(gl_VertexID & 1, gl_VertexID >> 1);\n"
    "  vec3 p = rot * vec3(corner * 2.0 - 1.0, 0.0) * scale;\n"
    "  gl_Position = transform * vec4(p, 1.0) + vec4(extra.shift, 0.0, 0.0);\n"
    "  vColour = tints[(gl_VertexID + 1) % 3] * light.colour * extra.fade;\n"
    "}\n";

static const char *kFragmentB =
    "#version 330 core\n"
    "uniform Palette { vec4 colour; } palettes[2];\n"
    "in vec3 vColour;\n"
    "out vec4 result;\n"
    "void main() { result = vec4(vColour, 1.0) * 0.5 + palettes[0].colour * 0.25 + palettes[1].colour * 0.25; }\n";

static const char *kVertexC =
    "#version 420 core\n"
    "layout(std140, binding = 7) uniform Place { vec4 rect; };\n"
    "void main() {\n"
    "  vec2 corner = vec2(gl_VertexID & 1, gl_VertexID >> 1);\n"
    "  gl_Position = vec4(mix(rect.xy, rect.zw, corner), 0.0, 1.0);\n"
    "}\n";

static const char *kFragmentC =
    "#version 420 core\n"
    "layout(binding = 8) uniform Shade { vec4 colour; } shade;\n"
    "out vec4 result;\n"
    "void main() { result = shade.colour; }\n";

/* std140 offsets of Scene (in floats): transform 0, tints 16 (stride 4), light.colour 28,
 * light.gain 31, rot 32 (rows, stride 4), scale 44; 48 floats = 192 bytes. */
enum { kSceneFloats = 48, kSecondRange = 256 };

static void fillScene(float *s, float tx, float ty, float size, float angle, float gain)
{
    memset(s, 0, kSceneFloats * sizeof(float));
    s[0] = size; s[5] = size; s[10] = 1.0f; s[15] = 1.0f;
    s[12] = tx; s[13] = ty;
    const float tints[3][3] = {{1.0f, 0.3f, 0.2f}, {0.2f, 1.0f, 0.3f}, {0.3f, 0.4f, 1.0f}};
    for (int i = 0; i < 3; ++i)
        for (int k = 0; k < 3; ++k) s[16 + 4 * i + k] = tints[i][k];
    s[28] = 0.9f; s[29] = 0.8f; s[30] = 1.0f; s[31] = gain;
    /* row_major: row r of the rotation at 32 + 4 r. */
    const float c = cosf(angle), n = sinf(angle);
    s[32] = c; s[33] = -n; s[34] = 0.0f;
    s[36] = n; s[37] = c; s[38] = 0.0f;
    s[40] = 0.0f; s[41] = 0.0f; s[42] = 1.0f;
    s[44] = 0.8f;
}

static void printMembers(GLuint p, const char *label, const char *blockName, int n, const char **names)
{
    GLuint idx[8];
    GLint offset[8], arrayStride[8], matrixStride[8], rowMajor[8], size[8], type[8];
    glGetUniformIndices(p, n, names, idx);
    glGetActiveUniformsiv(p, n, idx, GL_UNIFORM_OFFSET, offset);
    glGetActiveUniformsiv(p, n, idx, GL_UNIFORM_ARRAY_STRIDE, arrayStride);
    glGetActiveUniformsiv(p, n, idx, GL_UNIFORM_MATRIX_STRIDE, matrixStride);
    glGetActiveUniformsiv(p, n, idx, GL_UNIFORM_IS_ROW_MAJOR, rowMajor);
    glGetActiveUniformsiv(p, n, idx, GL_UNIFORM_SIZE, size);
    glGetActiveUniformsiv(p, n, idx, GL_UNIFORM_TYPE, type);
    for (int i = 0; i < n; ++i) {
        GLint block = -2;
        glGetActiveUniformsiv(p, 1, &idx[i], GL_UNIFORM_BLOCK_INDEX, &block);
        char name[64] = "";
        glGetActiveUniformName(p, idx[i], sizeof name, NULL, name);
        printf("%s %s: name=%s offset=%d array-stride=%d matrix-stride=%d row-major=%d size=%d type=0x%x in-block=%d\n",
               label, names[i], name, offset[i], arrayStride[i], matrixStride[i], rowMajor[i], size[i], type[i],
               block == (GLint)glGetUniformBlockIndex(p, blockName));
    }
}

static void printBlock(GLuint p, const char *label, const char *name)
{
    GLuint index = glGetUniformBlockIndex(p, name);
    if (index == GL_INVALID_INDEX) {
        printf("%s %s: invalid index\n", label, name);
        return;
    }
    GLint size = 0, members = 0, binding = -1, nameLength = 0, vs = -1, fs = -1;
    glGetActiveUniformBlockiv(p, index, GL_UNIFORM_BLOCK_DATA_SIZE, &size);
    glGetActiveUniformBlockiv(p, index, GL_UNIFORM_BLOCK_ACTIVE_UNIFORMS, &members);
    glGetActiveUniformBlockiv(p, index, GL_UNIFORM_BLOCK_BINDING, &binding);
    glGetActiveUniformBlockiv(p, index, GL_UNIFORM_BLOCK_NAME_LENGTH, &nameLength);
    glGetActiveUniformBlockiv(p, index, GL_UNIFORM_BLOCK_REFERENCED_BY_VERTEX_SHADER, &vs);
    glGetActiveUniformBlockiv(p, index, GL_UNIFORM_BLOCK_REFERENCED_BY_FRAGMENT_SHADER, &fs);
    char blockName[64] = "";
    GLsizei length = 0;
    glGetActiveUniformBlockName(p, index, sizeof blockName, &length, blockName);
    GLint indices[16] = {0};
    glGetActiveUniformBlockiv(p, index, GL_UNIFORM_BLOCK_ACTIVE_UNIFORM_INDICES, indices);
    int allInBlock = 1;
    for (int i = 0; i < members && i < 16; ++i) {
        GLuint u = (GLuint)indices[i];
        GLint b = -1;
        glGetActiveUniformsiv(p, 1, &u, GL_UNIFORM_BLOCK_INDEX, &b);
        allInBlock &= b == (GLint)index || strchr(name, '[') != NULL;
    }
    printf("%s %s: name=%s length=%d data-size=%d members=%d binding=%d name-length=%d vs=%d fs=%d members-in-block=%d\n",
           label, name, blockName, length, size, members, binding, nameLength, vs, fs, allInBlock);
}

static void drawQuad(void) { glDrawArrays(GL_TRIANGLE_STRIP, 0, 4); }

void draw(void)
{
    CoreOracle core;
    if (!coreOracleBegin(&core, 4, 2)) return;
    glClearColor(0.08f, 0.08f, 0.1f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    GLint limits[3];
    glGetIntegerv(GL_MAX_UNIFORM_BUFFER_BINDINGS, &limits[0]);
    glGetIntegerv(GL_UNIFORM_BUFFER_OFFSET_ALIGNMENT, &limits[1]);
    glGetIntegerv(GL_MAX_UNIFORM_BLOCK_SIZE, &limits[2]);
    printf("limits bindings>=36 %d alignment %d block-size>=16384 %d\n", limits[0] >= 36, limits[1], limits[2] >= 16384);

    GLuint a = glslProgram("scene-a", kVertexA, kFragmentA, NULL);
    GLuint b = glslProgram("scene-b", kVertexB, kFragmentB, NULL);
    GLuint c = glslProgram("place-c", kVertexC, kFragmentC, NULL);
    GLint blocks = -1, maxName = -1;
    glGetProgramiv(b, GL_ACTIVE_UNIFORM_BLOCKS, &blocks);
    glGetProgramiv(b, GL_ACTIVE_UNIFORM_BLOCK_MAX_NAME_LENGTH, &maxName);
    printf("program-b blocks=%d max-name=%d\n", blocks, maxName);
    printBlock(a, "a", "Scene");
    printBlock(b, "b", "Scene");
    printBlock(b, "b", "Extra");
    printBlock(b, "b", "Palette");
    printBlock(b, "b", "Palette[1]");
    printBlock(b, "b", "Palette[2]");
    printBlock(b, "b", "extra");
    printBlock(c, "c", "Place");
    printBlock(c, "c", "Shade");
    const char *sceneMembers[] = {"transform", "tints", "tints[2]", "light.colour", "light.gain", "rot", "scale"};
    printMembers(a, "a", "Scene", 7, sceneMembers);
    const char *extraMembers[] = {"Extra.shift", "Extra.fade", "Palette.colour"};
    printMembers(b, "b", "Extra", 3, extraMembers);
    const char *missing[] = {"shift", "extra.shift", "Palette[0].colour"};
    GLuint missingIndices[3] = {0, 0, 0};
    glGetUniformIndices(b, 3, missing, missingIndices);
    printf("b unknown names invalid %d %d %d\n", missingIndices[0] == GL_INVALID_INDEX, missingIndices[1] == GL_INVALID_INDEX,
           missingIndices[2] == GL_INVALID_INDEX);
    oracleReportError("queries");

    GLuint vao;
    glGenVertexArrays(1, &vao);
    glBindVertexArray(vao);
    GLuint buffers[4];
    glGenBuffers(4, buffers);
    float scene[kSceneFloats];
    glBindBuffer(GL_UNIFORM_BUFFER, buffers[0]);
    glBufferData(GL_UNIFORM_BUFFER, kSecondRange + kSceneFloats * sizeof(float), NULL, GL_DYNAMIC_DRAW);
    GLint64 uboSize = 0;
    glGetBufferParameteri64v(GL_UNIFORM_BUFFER, GL_BUFFER_SIZE, &uboSize);
    printf("scene buffer size %lld\n", (long long)uboSize);
    fillScene(scene, -0.7f, 0.55f, 0.22f, 0.3f, 1.0f);
    glBufferSubData(GL_UNIFORM_BUFFER, 0, sizeof scene, scene);
    fillScene(scene, -0.1f, 0.55f, 0.22f, -0.5f, 0.6f);
    glBufferSubData(GL_UNIFORM_BUFFER, kSecondRange, sizeof scene, scene);
    /* Extra, and the two Palette elements, in one buffer at aligned offsets. */
    const float extra[2][4] = {{0.0f, -0.6f, 0.9f, 0.0f}, {0.35f, -0.6f, 0.5f, 0.0f}};
    const float palettes[2][4] = {{1.0f, 1.0f, 0.0f, 1.0f}, {0.0f, 0.2f, 1.0f, 1.0f}};
    glBindBuffer(GL_UNIFORM_BUFFER, buffers[1]);
    glBufferData(GL_UNIFORM_BUFFER, 256, NULL, GL_STATIC_DRAW);
    glBufferSubData(GL_UNIFORM_BUFFER, 0, sizeof extra, extra);
    glBufferSubData(GL_UNIFORM_BUFFER, 64, sizeof palettes[0], palettes[0]);
    glBufferSubData(GL_UNIFORM_BUFFER, 128, sizeof palettes[1], palettes[1]);
    const float place[4] = {0.45f, 0.2f, 0.9f, 0.9f};
    const float shade[4] = {0.9f, 0.5f, 0.1f, 1.0f};
    glBindBuffer(GL_UNIFORM_BUFFER, buffers[2]);
    glBufferData(GL_UNIFORM_BUFFER, sizeof place, place, GL_STATIC_DRAW);
    glBindBuffer(GL_UNIFORM_BUFFER, buffers[3]);
    glBufferData(GL_UNIFORM_BUFFER, sizeof shade, shade, GL_STATIC_DRAW);

    /* Both programs read Scene through binding 1. */
    glUniformBlockBinding(a, glGetUniformBlockIndex(a, "Scene"), 1);
    glUniformBlockBinding(b, glGetUniformBlockIndex(b, "Scene"), 1);
    glUniformBlockBinding(b, glGetUniformBlockIndex(b, "Extra"), 2);
    glUniformBlockBinding(b, glGetUniformBlockIndex(b, "Palette[0]"), 3);
    glUniformBlockBinding(b, glGetUniformBlockIndex(b, "Palette[1]"), 4);
    glBindBufferRange(GL_UNIFORM_BUFFER, 1, buffers[0], 0, sizeof scene);
    glBindBufferRange(GL_UNIFORM_BUFFER, 2, buffers[1], 0, 16);
    glBindBufferRange(GL_UNIFORM_BUFFER, 3, buffers[1], 64, 16);
    glBindBufferRange(GL_UNIFORM_BUFFER, 4, buffers[1], 128, 16);
    glBindBufferBase(GL_UNIFORM_BUFFER, 7, buffers[2]);
    glBindBufferBase(GL_UNIFORM_BUFFER, 8, buffers[3]);
    printBlock(b, "bound", "Palette[1]");
    GLint value = -1;
    GLint64 value64 = -1;
    glGetIntegerv(GL_UNIFORM_BUFFER_BINDING, &value);
    printf("generic-binding-is-last %d\n", value == (GLint)buffers[3]);
    glGetIntegeri_v(GL_UNIFORM_BUFFER_BINDING, 3, &value);
    printf("binding3-is-buffer1 %d\n", value == (GLint)buffers[1]);
    glGetIntegeri_v(GL_UNIFORM_BUFFER_START, 3, &value);
    glGetInteger64i_v(GL_UNIFORM_BUFFER_SIZE, 3, &value64);
    printf("binding3 start=%d size=%lld\n", value, (long long)value64);
    glGetInteger64i_v(GL_UNIFORM_BUFFER_START, 7, &value64);
    glGetIntegeri_v(GL_UNIFORM_BUFFER_SIZE, 7, &value);
    printf("binding7 start=%lld size=%d\n", (long long)value64, value);
    glGetIntegeri_v(GL_UNIFORM_BUFFER_BINDING, 9, &value);
    printf("binding9 %d\n", value);
    oracleReportError("setup");

    glUseProgram(a);
    drawQuad();                                    /* row 1, left: first range */
    glBindBufferRange(GL_UNIFORM_BUFFER, 1, buffers[0], kSecondRange, sizeof scene);
    drawQuad();                                    /* row 1, middle: the second range */
    /* glBufferSubData between draws: the second range moves right and turns. */
    fillScene(scene, 0.5f, 0.55f, 0.18f, 0.9f, 1.0f);
    glBindBuffer(GL_UNIFORM_BUFFER, buffers[0]);
    glBufferSubData(GL_UNIFORM_BUFFER, kSecondRange, sizeof scene, scene);
    drawQuad();
    /* Program B shares binding 1 (now the updated second range); its quads sit lower. */
    glUseProgram(b);
    drawQuad();
    /* glMapBufferRange writes over the second range: a new place, scale and angle. */
    float *mapped = (float *)glMapBufferRange(GL_UNIFORM_BUFFER, kSecondRange, sizeof scene,
                                              GL_MAP_WRITE_BIT | GL_MAP_INVALIDATE_RANGE_BIT);
    if (mapped) {
        fillScene(scene, -0.65f, 0.05f, 0.25f, 0.2f, 1.0f);
        memcpy(mapped, scene, sizeof scene);
        glUnmapBuffer(GL_UNIFORM_BUFFER);
    }
    drawQuad();
    /* glMapBuffer: only the tint of the first element changes. */
    mapped = (float *)glMapBuffer(GL_UNIFORM_BUFFER, GL_WRITE_ONLY);
    if (mapped) {
        mapped[kSecondRange / 4 + 16] = 0.2f;
        glUnmapBuffer(GL_UNIFORM_BUFFER);
    }
    glBindBufferRange(GL_UNIFORM_BUFFER, 1, buffers[0], kSecondRange, sizeof scene);
    drawQuad();
    /* Extra from its second element (a re-ranged binding 2). */
    glBindBufferRange(GL_UNIFORM_BUFFER, 2, buffers[1], 16, 16);
    drawQuad();
    glUseProgram(a);
    drawQuad();  /* A sees the mapped update too */
    glUseProgram(c);
    drawQuad();
    /* Rebinding the block to another binding point. */
    glUniformBlockBinding(c, glGetUniformBlockIndex(c, "Shade"), 3);
    const float place2[4] = {0.45f, -0.95f, 0.95f, -0.3f};
    glBindBuffer(GL_UNIFORM_BUFFER, buffers[2]);
    glBufferSubData(GL_UNIFORM_BUFFER, 0, sizeof place2, place2);
    drawQuad();
    printBlock(c, "rebound", "Shade");
    oracleReportError("draws");
    glFinish();
    glDeleteBuffers(4, buffers);
    glGetIntegeri_v(GL_UNIFORM_BUFFER_BINDING, 1, &value);
    printf("binding1-after-delete %d\n", value);
    glDeleteVertexArrays(1, &vao);
    glDeleteProgram(a);
    glDeleteProgram(b);
    glDeleteProgram(c);
    coreOracleEnd(&core);
}
