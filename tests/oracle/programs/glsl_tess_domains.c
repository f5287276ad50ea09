/* glsl_tess_domains.c - GLSL 4.00 tessellation: a displaced, lit patch for every domain and
 * spacing, one tile each (glViewport), back faces culled so that each vertex order shows only if
 * the tessellator winds its triangles as declared (the cw tiles mirror their control points):
 *   row 1: triangles equal ccw | triangles fractional_even cw | triangles fractional_odd ccw | quads equal cw
 *   row 2: quads fractional_even ccw | quads fractional_odd cw | isolines equal | isolines fractional_odd
 * A tessellation control shader (layout(vertices = 3 or 4)) passes the control points on, sets
 * fractional levels from uniforms and writes a per-patch tint; the evaluation shader places
 * gl_TessCoord on the patch, displaces it by a height function and lights it with the
 * analytic normal. Prints each program's TESS_* and TESS_CONTROL_OUTPUT_VERTICES state, the
 * patch state and the draw errors. */
#include "glsl_stages_oracle.h"

static const char *kVertex =
    "#version 400\n"
    "in vec2 position;\n"
    "out vec2 vPosition;\n"
    "void main() { vPosition = position; gl_Position = vec4(position, 0.0, 1.0); }\n";

static const char *kControlFormat =
    "#version 400\n"
    "layout(vertices = %d) out;\n"
    "in vec2 vPosition[];\n"
    "out vec2 cPosition[];\n"
    "patch out vec3 tint;\n"
    "uniform vec4 outer;\n"
    "uniform vec2 inner;\n"
    "void main() {\n"
    "  cPosition[gl_InvocationID] = vPosition[gl_InvocationID];\n"
    "  if (gl_InvocationID == 0) {\n"
    "    gl_TessLevelOuter[0] = outer.x; gl_TessLevelOuter[1] = outer.y;\n"
    "    gl_TessLevelOuter[2] = outer.z; gl_TessLevelOuter[3] = outer.w;\n"
    "    gl_TessLevelInner[0] = inner.x; gl_TessLevelInner[1] = inner.y;\n"
    "    tint = vec3(0.9, 0.55 + 0.1 * float(gl_PatchVerticesIn), 0.3);\n"
    "  }\n"
    "}\n";

/* %s: the layout qualifiers; %s: the patch position from gl_TessCoord. */
static const char *kEvaluationFormat =
    "#version 400\n"
    "layout(%s) in;\n"
    "in vec2 cPosition[];\n"
    "patch in vec3 tint;\n"
    "uniform mat4 clipFromObject;\n"
    "out vec3 colour;\n"
    "void main() {\n"
    "  vec3 t = gl_TessCoord;\n"
    "  vec2 p = %s;\n"
    "  float h = 0.22 * sin(2.6 * p.x + 0.4) * cos(2.3 * p.y - 0.2);\n"
    "  vec3 n = normalize(vec3(-0.22 * 2.6 * cos(2.6 * p.x + 0.4) * cos(2.3 * p.y - 0.2),\n"
    "                          0.22 * 2.3 * sin(2.6 * p.x + 0.4) * sin(2.3 * p.y - 0.2), 1.0));\n"
    "  float diffuse = max(dot(n, normalize(vec3(0.5, -0.4, 0.8))), 0.0);\n"
    "  colour = mix(tint, vec3(t.x, t.y, 1.0 - t.y), 0.35) * (0.3 + 0.7 * diffuse);\n"
    "  gl_Position = clipFromObject * vec4(p, h, 1.0);\n"
    "}\n";

static const char *kTrianglePosition = "t.x * cPosition[0] + t.y * cPosition[1] + t.z * cPosition[2]";
static const char *kQuadPosition = "mix(mix(cPosition[0], cPosition[1], t.x), mix(cPosition[3], cPosition[2], t.x), t.y)";

static const char *kFragment =
    "#version 400\n"
    "in vec3 colour;\n"
    "out vec4 result;\n"
    "void main() { result = vec4(colour, 1.0); }\n";

static const char *enumName(GLint v)
{
    switch (v) {
    case GL_TRIANGLES: return "triangles";
    case GL_QUADS: return "quads";
    case GL_ISOLINES: return "isolines";
    case GL_EQUAL: return "equal";
    case GL_FRACTIONAL_EVEN: return "fractional_even";
    case GL_FRACTIONAL_ODD: return "fractional_odd";
    case GL_CW: return "cw";
    case GL_CCW: return "ccw";
    default: return "?";
    }
}

struct Tile {
    const char *layout;
    int quad;     /* 4 control points (quads, isolines) or 3 (triangles) */
    int mirror;   /* cw: control points mirrored so the cw triangles face the viewer */
};

void draw(void)
{
    static const struct Tile kTiles[8] = {
        {"triangles, equal_spacing, ccw", 0, 0},
        {"triangles, fractional_even_spacing, cw", 0, 1},
        {"triangles, fractional_odd_spacing, ccw", 0, 0},
        {"quads, equal_spacing, cw", 1, 1},
        {"quads, fractional_even_spacing, ccw", 1, 0},
        {"quads, fractional_odd_spacing, cw", 1, 1},
        {"isolines, equal_spacing", 1, 0},
        {"isolines, fractional_odd_spacing", 1, 0},
    };
    static const GLfloat kTriangle[3][2] = {{0.93f, -0.87f}, {-0.07f, 0.91f}, {-0.89f, -0.83f}};
    static const GLfloat kTriangleMirrored[3][2] = {{-0.07f, 0.91f}, {0.93f, -0.87f}, {-0.89f, -0.83f}};
    static const GLfloat kQuad[4][2] = {{-0.87f, -0.89f}, {0.91f, -0.85f}, {0.85f, 0.93f}, {-0.83f, 0.87f}};
    static const GLfloat kQuadMirrored[4][2] = {{0.91f, -0.85f}, {-0.87f, -0.89f}, {-0.83f, 0.87f}, {0.85f, 0.93f}};

    glClearColor(0.06f, 0.06f, 0.09f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_CULL_FACE);
    glEnableVertexAttribArray(0);
    GLint maxPatch = 0, maxLevel = 0, patchVertices = 0;
    glGetIntegerv(GL_MAX_PATCH_VERTICES, &maxPatch);
    glGetIntegerv(GL_MAX_TESS_GEN_LEVEL, &maxLevel);
    glGetIntegerv(GL_PATCH_VERTICES, &patchVertices);
    printf("max-patch-vertices %d max-tess-gen-level %d patch-vertices %d\n", maxPatch, maxLevel, patchVertices);

    GLfloat view[16];
    glMatrixMode(GL_MODELVIEW);
    glPushMatrix();
    glLoadIdentity();
    gluPerspective(40.0, 40.0 / 60.0, 0.5, 20.0);
    glTranslatef(0.0f, 0.0f, -3.6f);
    glRotatef(-35.0f, 1.0f, 0.0f, 0.0f);
    glGetFloatv(GL_MODELVIEW_MATRIX, view);
    glPopMatrix();

    for (int i = 0; i < 8; ++i) {
        const struct Tile *t = &kTiles[i];
        char control[2048], evaluation[4096], label[32];
        snprintf(control, sizeof control, kControlFormat, t->quad ? 4 : 3);
        snprintf(evaluation, sizeof evaluation, kEvaluationFormat, t->layout, t->quad ? kQuadPosition : kTrianglePosition);
        snprintf(label, sizeof label, "tile%d", i);
        GLuint p = glslStages(label, kVertex, control, evaluation, NULL, kFragment);
        GLint mode = 0, spacing = 0, order = 0, points = -1, vertices = 0;
        glGetProgramiv(p, GL_TESS_GEN_MODE, &mode);
        glGetProgramiv(p, GL_TESS_GEN_SPACING, &spacing);
        glGetProgramiv(p, GL_TESS_GEN_VERTEX_ORDER, &order);
        glGetProgramiv(p, GL_TESS_GEN_POINT_MODE, &points);
        glGetProgramiv(p, GL_TESS_CONTROL_OUTPUT_VERTICES, &vertices);
        printf("%s mode=%s spacing=%s order=%s point-mode=%d output-vertices=%d\n", label, enumName(mode), enumName(spacing),
               enumName(order), points, vertices);
        oracleReportError("queries");
        glViewport((i % 4) * 40, (1 - i / 4) * 60, 40, 60);
        glUniformMatrix4fv(glGetUniformLocation(p, "clipFromObject"), 1, GL_FALSE, view);
        if (i >= 6)
            glUniform4f(glGetUniformLocation(p, "outer"), 5.0f, 6.4f, 1.0f, 1.0f);
        else
            glUniform4f(glGetUniformLocation(p, "outer"), 3.3f, 4.6f, 2.7f, 5.2f);
        glUniform2f(glGetUniformLocation(p, "inner"), 3.8f, 2.4f);
        const void *points4 = t->mirror ? (const void *)kQuadMirrored : (const void *)kQuad;
        const void *points3 = t->mirror ? (const void *)kTriangleMirrored : (const void *)kTriangle;
        glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, 0, t->quad ? points4 : points3);
        glPatchParameteri(GL_PATCH_VERTICES, t->quad ? 4 : 3);
        glDrawArrays(GL_PATCHES, 0, t->quad ? 4 : 3);
        oracleReportError("patch-draw");
        glDrawArrays(GL_TRIANGLES, 0, 3);
        oracleReportError("triangles-with-tessellation");
        glUseProgram(0);
        glDeleteProgram(p);
    }
    glDrawArrays(GL_PATCHES, 0, 3);
    oracleReportError("patches-without-program");
    glGetIntegerv(GL_PATCH_VERTICES, &patchVertices);
    printf("patch-vertices %d\n", patchVertices);
    glDisableVertexAttribArray(0);
    glDisable(GL_CULL_FACE);
    glViewport(0, 0, kOracleWidth, kOracleHeight);
}
