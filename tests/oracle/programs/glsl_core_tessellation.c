/* glsl_core_tessellation.c - tessellation and geometry shaders in a core profile:
 * OSMesaCreateContextAttribs with OSMESA_CORE_PROFILE 4.0, #version 400 core shaders using the
 * built-in gl_in[] / gl_out[] blocks, a vertex array object whose element buffer holds two quad
 * patches (glDrawElements(GL_PATCHES)), a control shader that picks the inner level per patch
 * from gl_PrimitiveID and the outer levels from a uniform array, fractional_odd spacing, and a
 * geometry shader that shades each generated triangle flat by its face normal (the surface
 * is gently curved: the triangulation inside a patch is the implementation's) and colours it by
 * the evaluation shader's gl_PrimitiveID (the patch). The core
 * context renders into its own buffer; the image is copied into the oracle's buffer with
 * glDrawPixels. */
#include "glsl_stages_oracle.h"
#include "core_oracle.h"


static const char *kVertex =
    "#version 400 core\n"
    "layout(location = 0) in vec3 position;\n"
    "void main() { gl_Position = vec4(position, 1.0); }\n";

static const char *kControl =
    "#version 400 core\n"
    "layout(vertices = 4) out;\n"
    "uniform float outerLevels[4];\n"
    "void main() {\n"
    "  gl_out[gl_InvocationID].gl_Position = gl_in[gl_InvocationID].gl_Position;\n"
    "  if (gl_InvocationID == 0) {\n"
    "    for (int i = 0; i < 4; ++i) gl_TessLevelOuter[i] = outerLevels[i];\n"
    "    gl_TessLevelInner[0] = gl_PrimitiveID == 0 ? 3.4 : 6.2;\n"
    "    gl_TessLevelInner[1] = gl_PrimitiveID == 0 ? 5.1 : 2.3;\n"
    "  }\n"
    "}\n";

static const char *kEvaluation =
    "#version 400 core\n"
    "layout(quads, fractional_odd_spacing, ccw) in;\n"
    "uniform mat4 clipFromObject;\n"
    "out vec3 object;\n"
    "out int patchId;\n"
    "void main() {\n"
    "  vec2 t = gl_TessCoord.xy;\n"
    "  patchId = gl_PrimitiveID;\n"
    "  vec4 p = mix(mix(gl_in[0].gl_Position, gl_in[1].gl_Position, t.x), mix(gl_in[3].gl_Position, gl_in[2].gl_Position, t.x), t.y);\n"
    "  p.z += 0.12 * sin(3.1 * t.x) * sin(3.1 * t.y);\n"
    "  object = p.xyz;\n"
    "  gl_Position = clipFromObject * p;\n"
    "}\n";

static const char *kGeometry =
    "#version 400 core\n"
    "layout(triangles) in;\n"
    "layout(triangle_strip, max_vertices = 3) out;\n"
    "in vec3 object[];\n"
    "in int patchId[];\n"
    "out vec3 colour;\n"
    "void main() {\n"
    "  vec3 n = normalize(cross(object[1] - object[0], object[2] - object[0]));\n"
    "  float d = 0.6 + 0.4 * max(dot(n, normalize(vec3(0.3, -0.5, 0.8))), 0.0);\n"
    "  for (int i = 0; i < 3; ++i) {\n"
    "    colour = vec3(0.35 + 0.65 * float(patchId[0]), 0.55, 0.9) * d;\n"
    "    gl_Position = gl_in[i].gl_Position;\n"
    "    EmitVertex();\n"
    "  }\n"
    "}\n";

static const char *kFragment =
    "#version 400 core\n"
    "in vec3 colour;\n"
    "layout(location = 0) out vec4 result;\n"
    "void main() { result = vec4(colour, 1.0); }\n";

void draw(void)
{
    CoreOracle core;
    if (!coreOracleBegin(&core, 4, 0)) return;
    GLint major = 0, minor = 0;
    glGetIntegerv(GL_MAJOR_VERSION, &major);
    glGetIntegerv(GL_MINOR_VERSION, &minor);
    printf("version>=4.0 %d\n", major * 10 + minor >= 40);
    glViewport(0, 0, kOracleWidth, kOracleHeight);
    glClearColor(0.08f, 0.08f, 0.1f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);

    /* The oracle's compatibility context computes the view matrix; both contexts share nothing else. */
    GLuint p = glslStages("core-tessellation", kVertex, kControl, kEvaluation, kGeometry, kFragment);
    GLint mode = 0, spacing = 0, vertices = 0, out = 0;
    glGetProgramiv(p, GL_TESS_GEN_MODE, &mode);
    glGetProgramiv(p, GL_TESS_GEN_SPACING, &spacing);
    glGetProgramiv(p, GL_TESS_CONTROL_OUTPUT_VERTICES, &vertices);
    glGetProgramiv(p, GL_GEOMETRY_VERTICES_OUT, &out);
    printf("mode=0x%04X spacing=0x%04X control-vertices=%d geometry-vertices=%d\n", mode, spacing, vertices, out);
    oracleReportError("queries");

    const GLfloat positions[6][3] = {{-0.95f, -0.55f, 0.0f}, {0.0f, -0.55f, 0.0f}, {0.95f, -0.55f, 0.0f},
                                     {-0.95f, 0.6f, 0.0f},   {0.0f, 0.6f, 0.0f},   {0.95f, 0.6f, 0.0f}};
    const GLushort indices[8] = {0, 1, 4, 3, 1, 2, 5, 4};
    GLuint vao, buffers[2];
    glGenVertexArrays(1, &vao);
    glBindVertexArray(vao);
    glGenBuffers(2, buffers);
    glBindBuffer(GL_ARRAY_BUFFER, buffers[0]);
    glBufferData(GL_ARRAY_BUFFER, sizeof positions, positions, GL_STATIC_DRAW);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 0, (const void *)0);
    glEnableVertexAttribArray(0);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, buffers[1]);
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, sizeof indices, indices, GL_STATIC_DRAW);

    /* clipFromObject: a fixed perspective tilt (rows written out, column-major). */
    const float f = 1.0f / tanf(22.5f * (float)M_PI / 180.0f), aspect = (float)kOracleWidth / kOracleHeight;
    const float angle = -40.0f * (float)M_PI / 180.0f, c = cosf(angle), s = sinf(angle);
    const float n = 0.5f, far = 20.0f, dz = -2.6f;
    /* view = translate(0, 0, dz) * rotateX(angle); clip = perspective * view. */
    const GLfloat clip[16] = {f / aspect, 0, 0, 0,
                              0, f * c, (far + n) / (n - far) * s, -s,
                              0, -f * s, (far + n) / (n - far) * c, -c,
                              0, 0, (far + n) / (n - far) * dz + 2.0f * far * n / (n - far), -dz};
    glUniformMatrix4fv(glGetUniformLocation(p, "clipFromObject"), 1, GL_FALSE, clip);
    const GLfloat outer[4] = {2.6f, 4.3f, 3.7f, 5.4f};
    glUniform1fv(glGetUniformLocation(p, "outerLevels"), 4, outer);
    glPatchParameteri(GL_PATCH_VERTICES, 4);
    glDrawElements(GL_PATCHES, 8, GL_UNSIGNED_SHORT, (const void *)0);
    oracleReportError("patches-draw");
    glDrawElements(GL_LINES, 8, GL_UNSIGNED_SHORT, (const void *)0);
    oracleReportError("lines-with-tessellation");
    glFinish();
    glBindVertexArray(0);
    glDeleteVertexArrays(1, &vao);
    glDeleteBuffers(2, buffers);
    glDeleteProgram(p);

    coreOracleEnd(&core);
}
