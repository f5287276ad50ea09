/* glsl_tess_points.c - GLSL 4.00 tessellation without a control shader and with point_mode:
 * 1. triangles, point_mode, equal spacing, no control shader: the levels are
 *    glPatchParameterfv's GL_PATCH_DEFAULT_OUTER_LEVEL / _INNER_LEVEL, the generated vertices
 *    drawn as points;
 * 2. quads, point_mode, equal spacing with a control shader that reads gl_PatchVerticesIn (4
 *    patch vertices in, 1 control point out);
 * 3. two triangle patches from one glDrawElements(GL_PATCHES) sharing an edge, coloured by
 *    gl_PrimitiveID in the evaluation shader;
 * 4. isolines into a geometry shader (lines in, triangle_strip out) that widens each segment
 *    into a ribbon; then the same evaluation shader with a triangle-input geometry shader, which
 *    cannot draw (INVALID_OPERATION).
 * Also the glPatchParameter* errors and the patch state queries. glPatchParameterfv is looked up
 * through OSMesaGetProcAddress (Mesa's libOSMesa does not export it). */
#include "glsl_stages_oracle.h"

static const char *kVertex =
    "#version 400\n"
    "in vec2 position;\n"
    "out vec2 vPosition;\n"
    "void main() { vPosition = position; gl_Position = vec4(position, 0.0, 1.0); }\n";

static const char *kTrianglePoints =
    "#version 400\n"
    "layout(triangles, equal_spacing, point_mode) in;\n"
    "in vec2 vPosition[];\n"
    "out vec3 colour;\n"
    "void main() {\n"
    "  vec3 t = gl_TessCoord;\n"
    "  colour = vec3(0.3 + 0.7 * t.x, 0.3 + 0.7 * t.y, 0.3 + 0.7 * t.z);\n"
    "  gl_Position = vec4(t.x * vPosition[0] + t.y * vPosition[1] + t.z * vPosition[2], 0.0, 1.0);\n"
    "}\n";

static const char *kQuadControl =
    "#version 400\n"
    "layout(vertices = 1) out;\n"
    "in vec2 vPosition[];\n"
    "patch out vec4 lower, upper;\n"
    "void main() {\n"
    "  vec2 p[4];\n"
    "  for (int i = 0; i < gl_PatchVerticesIn; ++i) p[i] = vPosition[i];\n"
    "  lower = vec4(p[0], p[1]); upper = vec4(p[3], p[2]);\n"
    "  gl_TessLevelOuter[0] = 3.0; gl_TessLevelOuter[1] = 4.0;\n"
    "  gl_TessLevelOuter[2] = 5.0; gl_TessLevelOuter[3] = 2.0;\n"
    "  gl_TessLevelInner[0] = 6.0; gl_TessLevelInner[1] = 4.0;\n"
    "}\n";

static const char *kQuadPoints =
    "#version 400\n"
    "layout(quads, equal_spacing, point_mode) in;\n"
    "patch in vec4 lower, upper;\n"
    "out vec3 colour;\n"
    "void main() {\n"
    "  vec2 t = gl_TessCoord.xy;\n"
    "  colour = vec3(1.0, 0.4 + 0.6 * t.x, 0.4 + 0.6 * t.y);\n"
    "  gl_Position = vec4(mix(mix(lower.xy, lower.zw, t.x), mix(upper.xy, upper.zw, t.x), t.y), 0.0, 1.0);\n"
    "}\n";

static const char *kTriangleIds =
    "#version 400\n"
    "layout(triangles, equal_spacing, ccw) in;\n"
    "in vec2 vPosition[];\n"
    "out vec3 colour;\n"
    "void main() {\n"
    "  vec3 t = gl_TessCoord;\n"
    "  colour = gl_PrimitiveID == 0 ? vec3(0.2, 0.5 + 0.5 * t.x, 0.9) : vec3(0.9, 0.5 + 0.5 * t.y, 0.2);\n"
    "  vec2 p = t.x * vPosition[0] + t.y * vPosition[1] + t.z * vPosition[2];\n"
    "  gl_Position = vec4(p + vec2(0.0, 0.05 * sin(9.0 * p.x)), 0.0, 1.0);\n"
    "}\n";

static const char *kIsolines =
    "#version 400\n"
    "layout(isolines, equal_spacing) in;\n"
    "in vec2 vPosition[];\n"
    "out vec3 tColour;\n"
    "void main() {\n"
    "  vec2 t = gl_TessCoord.xy;\n"
    "  vec2 p = mix(mix(vPosition[0], vPosition[1], t.x), mix(vPosition[3], vPosition[2], t.x), t.y);\n"
    "  tColour = vec3(0.4 + 0.6 * t.y, 0.9, 0.4 + 0.6 * t.x);\n"
    "  gl_Position = vec4(p.x, p.y + 0.06 * sin(7.0 * p.x + 3.0 * t.y), 0.0, 1.0);\n"
    "}\n";

static const char *kRibbon =
    "#version 400\n"
    "layout(lines) in;\n"
    "layout(triangle_strip, max_vertices = 4) out;\n"
    "in vec3 tColour[];\n"
    "out vec3 colour;\n"
    "void main() {\n"
    "  vec2 d = normalize(gl_in[1].gl_Position.xy - gl_in[0].gl_Position.xy);\n"
    "  vec4 side = vec4(-d.y, d.x, 0.0, 0.0) * 0.025;\n"
    "  for (int i = 0; i < 2; ++i) {\n"
    "    colour = tColour[i];\n"
    "    gl_Position = gl_in[i].gl_Position - side; EmitVertex();\n"
    "    gl_Position = gl_in[i].gl_Position + side; EmitVertex();\n"
    "  }\n"
    "}\n";

static const char *kTriangleInput =
    "#version 400\n"
    "layout(triangles) in;\n"
    "layout(triangle_strip, max_vertices = 3) out;\n"
    "in vec3 tColour[];\n"
    "out vec3 colour;\n"
    "void main() { for (int i = 0; i < 3; ++i) { colour = tColour[i]; gl_Position = gl_in[i].gl_Position; EmitVertex(); } }\n";

static const char *kFragment =
    "#version 400\n"
    "in vec3 colour;\n"
    "out vec4 result;\n"
    "void main() { result = vec4(colour, 1.0); }\n";

static void printLevels(const char *label)
{
    GLfloat outer[4] = {-1, -1, -1, -1}, inner[2] = {-1, -1};
    glGetFloatv(GL_PATCH_DEFAULT_OUTER_LEVEL, outer);
    glGetFloatv(GL_PATCH_DEFAULT_INNER_LEVEL, inner);
    printf("%s outer %d %d %d %d inner %d %d (x4)\n", label, (int)(outer[0] * 4), (int)(outer[1] * 4), (int)(outer[2] * 4),
           (int)(outer[3] * 4), (int)(inner[0] * 4), (int)(inner[1] * 4));
    oracleReportError(label);
}

void draw(void)
{
    PFNGLPATCHPARAMETERFVPROC patchParameterfv = (PFNGLPATCHPARAMETERFVPROC)oracleProc("glPatchParameterfv");
    glClearColor(0.05f, 0.05f, 0.07f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glEnableVertexAttribArray(0);
    glPointSize(3.0f);
    printLevels("default-levels");

    glPatchParameteri(GL_PATCH_VERTICES, 0);
    oracleReportError("patch-vertices-0");
    glPatchParameteri(GL_PATCH_VERTICES, 33);
    oracleReportError("patch-vertices-33");
    glPatchParameteri(GL_PATCH_DEFAULT_OUTER_LEVEL, 3);
    oracleReportError("patch-parameteri-bad-pname");
    const GLfloat outer[4] = {5.0f, 6.0f, 4.0f, 9.0f}, inner[2] = {4.0f, 7.0f};
    patchParameterfv(GL_PATCH_VERTICES, outer);
    oracleReportError("patch-parameterfv-bad-pname");
    patchParameterfv(GL_PATCH_DEFAULT_OUTER_LEVEL, outer);
    patchParameterfv(GL_PATCH_DEFAULT_INNER_LEVEL, inner);
    printLevels("set-levels");

    /* 1: default levels, point mode, top left. */
    const GLfloat triangle[3][2] = {{-0.93f, 0.13f}, {-0.13f, 0.17f}, {-0.55f, 0.91f}};
    GLuint p1 = glslStages("triangle-points", kVertex, NULL, kTrianglePoints, NULL, kFragment);
    GLint pointMode = -1;
    glGetProgramiv(p1, GL_TESS_GEN_POINT_MODE, &pointMode);
    printf("point-mode %d\n", pointMode);
    glGetProgramiv(p1, GL_TESS_CONTROL_OUTPUT_VERTICES, &pointMode);
    oracleReportError("output-vertices-without-control-shader");
    glPatchParameteri(GL_PATCH_VERTICES, 3);
    glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, 0, triangle);
    glDrawArrays(GL_PATCHES, 0, 3);
    oracleReportError("triangle-points-draw");

    /* 2: a control shader with one output vertex, point mode, top right. */
    const GLfloat quad[4][2] = {{0.11f, 0.13f}, {0.89f, 0.17f}, {0.93f, 0.87f}, {0.07f, 0.91f}};
    GLuint p2 = glslStages("quad-points", kVertex, kQuadControl, kQuadPoints, NULL, kFragment);
    GLint vertices = -1;
    glGetProgramiv(p2, GL_TESS_CONTROL_OUTPUT_VERTICES, &vertices);
    printf("output-vertices %d\n", vertices);
    glPatchParameteri(GL_PATCH_VERTICES, 4);
    glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, 0, quad);
    glDrawArrays(GL_PATCHES, 0, 4);
    oracleReportError("quad-points-draw");

    /* 3: two patches through an element array, bottom left. */
    const GLfloat shared[4][2] = {{-0.91f, -0.87f}, {-0.11f, -0.83f}, {-0.87f, -0.13f}, {-0.15f, -0.09f}};
    const GLubyte indices[6] = {0, 1, 2, 2, 1, 3};
    GLuint p3 = glslStages("primitive-ids", kVertex, NULL, kTriangleIds, NULL, kFragment);
    glPatchParameteri(GL_PATCH_VERTICES, 3);
    glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, 0, shared);
    glDrawElements(GL_PATCHES, 6, GL_UNSIGNED_BYTE, indices);
    oracleReportError("primitive-ids-draw");
    glDrawElements(GL_TRIANGLES, 6, GL_UNSIGNED_BYTE, indices);
    oracleReportError("triangles-elements-with-tessellation");

    /* 4: isolines widened by a geometry shader, bottom right. */
    const GLfloat lines[4][2] = {{0.09f, -0.91f}, {0.91f, -0.87f}, {0.89f, -0.07f}, {0.13f, -0.11f}};
    GLuint p4 = glslStages("isoline-ribbons", kVertex, NULL, kIsolines, kRibbon, kFragment);
    glPatchParameteri(GL_PATCH_VERTICES, 4);
    glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, 0, lines);
    glDrawArrays(GL_PATCHES, 0, 4);
    oracleReportError("isoline-ribbons-draw");
    GLuint p5 = glslStages("isolines-into-triangles", kVertex, NULL, kIsolines, kTriangleInput, kFragment);
    glDrawArrays(GL_PATCHES, 0, 4);
    oracleReportError("isolines-into-triangle-input");
    GLint patchVertices = 0;
    glGetIntegerv(GL_PATCH_VERTICES, &patchVertices);
    printf("patch-vertices %d\n", patchVertices);

    glUseProgram(0);
    glDisableVertexAttribArray(0);
    glDeleteProgram(p1);
    glDeleteProgram(p2);
    glDeleteProgram(p3);
    glDeleteProgram(p4);
    glDeleteProgram(p5);
}
