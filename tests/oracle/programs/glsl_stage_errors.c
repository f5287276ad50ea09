/* glsl_stage_errors.c - compile and link errors of geometry and tessellation shaders, and the
 * program queries' errors:
 * - compile errors whose info log must name the right line ("0:<line>", the form glslang and
 *   Mesa's compiler share): an undeclared identifier in a geometry shader (line 7), a type
 *   mismatch in a tessellation control shader (line 6), an unknown layout identifier in a
 *   tessellation evaluation shader (line 2), EmitVertex in a vertex shader (line 3);
 * - link failures (status 0, non-empty log): a control shader without an evaluation shader,
 *   geometry and evaluation shaders without a vertex shader, a geometry shader without an input
 *   primitive or without max_vertices, an evaluation shader without a domain, a control shader
 *   without layout(vertices), a varying whose type differs
 *   between the vertex and geometry shaders (and an evaluation input that no stage writes, which
 *   links: the input is undefined);
 * - glGetProgramiv of GEOMETRY_* / TESS_* state on programs without that stage or not linked
 *   (INVALID_OPERATION), GL_SHADER_TYPE of the new shader types;
 * - draw errors in Mesa's order (count, then the program's mode check, then the index type), at
 *   glDrawArrays / glDrawElements / glBegin, and glBegin(GL_PATCHES) drawing a patch;
 * then a program that did link draws. */
#include "glsl_stages_oracle.h"

static void check(const char *label, GLenum type, const char *source, int line)
{
    GLint ok = -1, length = -1;
    GLuint s = glCreateShader(type);
    glShaderSource(s, 1, &source, NULL);
    glCompileShader(s);
    glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
    glGetShaderiv(s, GL_INFO_LOG_LENGTH, &length);
    char log[4096] = "", want[32];
    glGetShaderInfoLog(s, sizeof log, NULL, log);
    snprintf(want, sizeof want, "0:%d", line);
    fprintf(stderr, "%s log: %s\n", label, log);
    printf("%s compile=%d log-nonempty=%d names-line-%d=%d\n", label, ok, length > 1, line, strstr(log, want) != NULL);
    glDeleteShader(s);
}

/* Links the given stages (each must compile) and prints the link status and whether it logged. */
static GLuint linkOnly(const char *label, const char *vs, const char *tcs, const char *tes, const char *gs, const char *fs)
{
    const GLenum types[5] = {GL_VERTEX_SHADER, GL_TESS_CONTROL_SHADER, GL_TESS_EVALUATION_SHADER, GL_GEOMETRY_SHADER,
                             GL_FRAGMENT_SHADER};
    const char *sources[5] = {vs, tcs, tes, gs, fs};
    GLint allOk = 1, linked = -1, length = -1;
    GLuint p = glCreateProgram();
    for (int i = 0; i < 5; ++i) {
        if (!sources[i]) continue;
        GLint ok = 0;
        GLuint s = glslCompile(types[i], sources[i], &ok);
        allOk = allOk && ok;
        glAttachShader(p, s);
        glDeleteShader(s);
    }
    glLinkProgram(p);
    glGetProgramiv(p, GL_LINK_STATUS, &linked);
    glGetProgramiv(p, GL_INFO_LOG_LENGTH, &length);
    char log[4096] = "";
    glGetProgramInfoLog(p, sizeof log, NULL, log);
    fprintf(stderr, "%s link log: %s\n", label, log);
    /* A successful link may log warnings (Mesa's for an unwritten input), so only failures'
     * logs are checked. */
    printf("%s compile=%d link=%d failure-logged=%d\n", label, allOk, linked, linked || length > 1);
    oracleReportError(label);
    return p;
}

static const char *kVertex =
    "#version 400\n"
    "in vec2 position;\n"
    "out vec2 vPosition;\n"
    "void main() { vPosition = position; gl_Position = vec4(position, 0.0, 1.0); }\n";
static const char *kFragment =
    "#version 400\n"
    "out vec4 result;\n"
    "void main() { result = vec4(0.9, 0.6, 0.2, 1.0); }\n";
static const char *kControl =
    "#version 400\n"
    "layout(vertices = 3) out;\n"
    "in vec2 vPosition[];\n"
    "out vec2 cPosition[];\n"
    "void main() {\n"
    "  cPosition[gl_InvocationID] = vPosition[gl_InvocationID];\n"
    "  gl_TessLevelOuter[0] = 2.0; gl_TessLevelOuter[1] = 2.0; gl_TessLevelOuter[2] = 2.0; gl_TessLevelInner[0] = 2.0;\n"
    "}\n";
static const char *kEvaluation =
    "#version 400\n"
    "layout(triangles) in;\n"
    "in vec2 vPosition[];\n"
    "void main() { vec3 t = gl_TessCoord; gl_Position = vec4(t.x * vPosition[0] + t.y * vPosition[1] + t.z * vPosition[2], 0.0, 1.0); }\n";
static const char *kGeometry =
    "#version 400\n"
    "layout(triangles) in;\n"
    "layout(triangle_strip, max_vertices = 3) out;\n"
    "void main() { for (int i = 0; i < 3; ++i) { gl_Position = gl_in[i].gl_Position; EmitVertex(); } }\n";

void draw(void)
{
    glClearColor(0.1f, 0.15f, 0.2f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);

    check("geometry-undeclared", GL_GEOMETRY_SHADER,
          "#version 150\n"
          "layout(triangles) in;\n"
          "layout(triangle_strip, max_vertices = 3) out;\n"
          "void main() {\n"
          "  for (int i = 0; i < 3; ++i) {\n"
          "    gl_Position = gl_in[i].gl_Position;\n"
          "    gl_Position.x += undeclaredOffset;\n"
          "    EmitVertex();\n"
          "  }\n"
          "}\n", 7);
    check("control-type-mismatch", GL_TESS_CONTROL_SHADER,
          "#version 400\n"
          "layout(vertices = 3) out;\n"
          "void main() {\n"
          "  gl_out[gl_InvocationID].gl_Position = gl_in[gl_InvocationID].gl_Position;\n"
          "  gl_TessLevelOuter[0] = 3.0;\n"
          "  gl_TessLevelInner[0] = vec3(1.0);\n"
          "}\n", 6);
    check("evaluation-bad-layout", GL_TESS_EVALUATION_SHADER,
          "#version 400\n"
          "layout(triangles, sideways_spacing) in;\n"
          "void main() { gl_Position = gl_in[0].gl_Position; }\n", 2);
    check("vertex-emits", GL_VERTEX_SHADER,
          "#version 150\n"
          "void main() {\n"
          "  EmitVertex();\n"
          "  gl_Position = vec4(0.0);\n"
          "}\n", 3);
    check("geometry-good", GL_GEOMETRY_SHADER, kGeometry, 1);

    GLuint s = glCreateShader(GL_TESS_EVALUATION_SHADER);
    GLint type = 0;
    glGetShaderiv(s, GL_SHADER_TYPE, &type);
    printf("shader-type 0x%04X\n", type);
    glDeleteShader(s);
    s = glCreateShader(GL_GEOMETRY_SHADER);
    glGetShaderiv(s, GL_SHADER_TYPE, &type);
    printf("shader-type 0x%04X\n", type);
    glDeleteShader(s);
    oracleReportError("shader-types");

    GLuint p[9];
    p[0] = linkOnly("control-without-evaluation", kVertex, kControl, NULL, NULL, kFragment);
    p[1] = linkOnly("geometry-without-vertex", NULL, NULL, NULL, kGeometry, kFragment);
    p[2] = linkOnly("evaluation-without-vertex", NULL, NULL, kEvaluation, NULL, kFragment);
    p[3] = linkOnly("geometry-without-input", kVertex, NULL, NULL,
                    "#version 400\n"
                    "layout(triangle_strip, max_vertices = 3) out;\n"
                    "void main() { gl_Position = vec4(0.0); EmitVertex(); }\n",
                    kFragment);
    p[4] = linkOnly("geometry-without-max-vertices", kVertex, NULL, NULL,
                    "#version 400\n"
                    "layout(points) in;\n"
                    "layout(points) out;\n"
                    "void main() { gl_Position = gl_in[0].gl_Position; EmitVertex(); }\n",
                    kFragment);
    p[5] = linkOnly("evaluation-without-domain", kVertex, NULL,
                    "#version 400\n"
                    "layout(equal_spacing) in;\n"
                    "void main() { gl_Position = gl_in[0].gl_Position; }\n",
                    NULL, kFragment);
    p[6] = linkOnly("control-without-vertices", kVertex,
                    "#version 400\n"
                    "void main() { gl_TessLevelOuter[0] = 1.0; }\n",
                    kEvaluation, NULL, kFragment);
    p[7] = linkOnly("evaluation-input-unwritten", kVertex, kControl,
                    "#version 400\n"
                    "layout(triangles) in;\n"
                    "in vec2 cPosition[];\n"
                    "in vec3 neverWritten[];\n"
                    "void main() { gl_Position = vec4(cPosition[0] + neverWritten[1].xy, 0.0, 1.0); }\n",
                    NULL, kFragment);
    p[8] = linkOnly("geometry-varying-type", kVertex, NULL, NULL,
                    "#version 400\n"
                    "layout(triangles) in;\n"
                    "layout(triangle_strip, max_vertices = 3) out;\n"
                    "in vec3 vPosition[];\n"
                    "void main() { for (int i = 0; i < 3; ++i) { gl_Position = vec4(vPosition[i], 1.0); EmitVertex(); } }\n",
                    kFragment);

    /* Queries of stage state the program does not have. */
    GLint value = -7;
    glGetProgramiv(p[0], GL_TESS_GEN_MODE, &value);
    oracleReportError("tess-mode-unlinked");
    GLuint good = glslStages("vertex-geometry", kVertex, NULL, NULL, kGeometry, kFragment);
    glGetProgramiv(good, GL_TESS_GEN_SPACING, &value);
    oracleReportError("tess-spacing-without-evaluation");
    glGetProgramiv(good, GL_TESS_CONTROL_OUTPUT_VERTICES, &value);
    oracleReportError("control-vertices-without-control");
    glGetProgramiv(good, GL_GEOMETRY_VERTICES_OUT, &value);
    printf("vertices-out %d\n", value);
    oracleReportError("vertices-out");
    GLuint tess = glslStages("vertex-evaluation", kVertex, NULL, kEvaluation, NULL, kFragment);
    glGetProgramiv(tess, GL_GEOMETRY_INPUT_TYPE, &value);
    oracleReportError("geometry-input-without-geometry");
    glGetProgramiv(tess, GL_TESS_GEN_VERTEX_ORDER, &value);
    printf("vertex-order 0x%04X\n", value);
    glGetProgramiv(tess, GL_TESS_GEN_SPACING, &value);
    printf("spacing 0x%04X\n", value);
    oracleReportError("evaluation-defaults");
    glUseProgram(p[0]);
    oracleReportError("use-failed-link");

    /* Draw-time errors and their order: count before the program's mode check, the mode check
     * before the index type; a zero count is still checked; glBegin too. */
    const GLfloat none[8] = {0};
    glUseProgram(0);
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, 0, none);
    glDrawArrays(GL_PATCHES, 0, -1);
    oracleReportError("patches-negative-count");
    glDrawArrays(GL_PATCHES, 0, 0);
    oracleReportError("patches-zero-count");
    glDrawElements(GL_PATCHES, 3, GL_FLOAT, none);
    oracleReportError("patches-bad-index-type");
    glDrawArrays(0x000F, 0, 3);
    oracleReportError("mode-0x0F");
    glBegin(GL_PATCHES);
    oracleReportError("begin-patches-without-program");
    glEnd();
    glGetError();
    glUseProgram(tess);
    glDrawArrays(GL_TRIANGLES, 0, -1);
    oracleReportError("triangles-negative-count-tessellation");
    glBegin(GL_TRIANGLES);
    oracleReportError("begin-triangles-tessellation");
    glEnd();
    glGetError();
    /* glBegin(GL_PATCHES) with the evaluation program: one patch of generic vertices (left). */
    glPatchParameteri(GL_PATCH_VERTICES, 3);
    glBegin(GL_PATCHES);
    glVertexAttrib2f(0, -0.97f, 0.23f);
    glVertexAttrib2f(0, -0.43f, 0.27f);
    glVertexAttrib2f(0, -0.71f, 0.93f);
    glEnd();
    oracleReportError("begin-patches-tessellation");

    /* Something visible: the vertex + geometry program draws a triangle. */
    const GLfloat triangle[3][2] = {{-0.71f, -0.63f}, {0.67f, -0.59f}, {-0.03f, 0.73f}};
    glUseProgram(good);
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, 0, triangle);
    glDrawArrays(GL_TRIANGLES, 0, 3);
    oracleReportError("draw");
    glDisableVertexAttribArray(0);
    glUseProgram(0);
    for (int i = 0; i < 9; ++i) glDeleteProgram(p[i]);
    glDeleteProgram(good);
    glDeleteProgram(tess);
}
