/* glsl_geometry_amplify.c - geometry shaders that emit more than they get:
 * 1. points in, triangle_strip out (max_vertices 8): each point becomes two separate quads
 *    (EndPrimitive between them), coloured by gl_PrimitiveIDIn;
 * 2. triangles in, triangle_strip out (max_vertices 9): each triangle drawn three times, shrunk
 *    towards its centre and shifted, one primitive each, the third left open (ended by the
 *    shader's return);
 * 3. #version 400 layout(invocations = 3): one triangle per invocation, placed by
 *    gl_InvocationID;
 * 4. a strip that emits more vertices than max_vertices (the extra ones are dropped).
 * Prints the GEOMETRY_* program state, GEOMETRY_SHADER_INVOCATIONS and the draw errors
 * (points into a triangle-input shader). */
#include "glsl_stages_oracle.h"

static const char *kVertex =
    "#version 150\n"
    "in vec2 position;\n"
    "void main() { gl_Position = vec4(position, 0.0, 1.0); }\n";

static const char *kPointsGeometry =
    "#version 150\n"
    "layout(points) in;\n"
    "layout(triangle_strip, max_vertices = 8) out;\n"
    "out vec3 colour;\n"
    "void quad(vec2 centre, float size, vec3 c) {\n"
    "  colour = c;\n"
    "  gl_Position = vec4(centre + vec2(-size, -size), 0.0, 1.0); EmitVertex();\n"
    "  gl_Position = vec4(centre + vec2(size, -size), 0.0, 1.0); EmitVertex();\n"
    "  gl_Position = vec4(centre + vec2(-size, size), 0.0, 1.0); EmitVertex();\n"
    "  gl_Position = vec4(centre + vec2(size, size), 0.0, 1.0); EmitVertex();\n"
    "  EndPrimitive();\n"
    "}\n"
    "void main() {\n"
    "  vec2 p = gl_in[0].gl_Position.xy;\n"
    "  float id = float(gl_PrimitiveIDIn);\n"
    "  vec3 c = vec3(0.2 + 0.15 * id, 0.9 - 0.12 * id, 0.35 + 0.1 * mod(id, 3.0));\n"
    "  quad(p, 0.07, c);\n"
    "  quad(p + vec2(0.0, -0.22), 0.04, c.bgr);\n"
    "}\n";

static const char *kTrianglesGeometry =
    "#version 150\n"
    "layout(triangles) in;\n"
    "layout(triangle_strip, max_vertices = 9) out;\n"
    "out vec3 colour;\n"
    "void main() {\n"
    "  vec4 centre = (gl_in[0].gl_Position + gl_in[1].gl_Position + gl_in[2].gl_Position) / 3.0;\n"
    "  for (int copy = 0; copy < 3; ++copy) {\n"
    "    float scale = 1.0 - 0.3 * float(copy);\n"
    "    vec4 shift = vec4(0.09 * float(copy), -0.05 * float(copy), 0.0, 0.0);\n"
    "    for (int i = 0; i < 3; ++i) {\n"
    "      colour = vec3(i == 0 ? 1.0 : 0.2, i == 1 ? 1.0 : 0.3 * float(copy), i == 2 ? 1.0 : 0.25) * (1.0 - 0.2 * float(gl_PrimitiveIDIn));\n"
    "      gl_Position = centre + scale * (gl_in[i].gl_Position - centre) + shift;\n"
    "      EmitVertex();\n"
    "    }\n"
    "    if (copy < 2) EndPrimitive();\n"
    "  }\n"
    "}\n";

static const char *kInvocationsGeometry =
    "#version 400\n"
    "layout(triangles, invocations = 3) in;\n"
    "layout(triangle_strip, max_vertices = 3) out;\n"
    "out vec3 colour;\n"
    "void main() {\n"
    "  vec4 offset = vec4(0.0, 0.2 * float(gl_InvocationID), 0.0, 0.0);\n"
    "  for (int i = 0; i < 3; ++i) {\n"
    "    colour = vec3(0.3 * float(gl_InvocationID), 0.5, 1.0 - 0.3 * float(gl_InvocationID));\n"
    "    gl_Position = gl_in[i].gl_Position + offset;\n"
    "    EmitVertex();\n"
    "  }\n"
    "}\n";

static const char *kOverflowGeometry =
    "#version 150\n"
    "layout(points) in;\n"
    "layout(triangle_strip, max_vertices = 4) out;\n"
    "out vec3 colour;\n"
    "void main() {\n"
    "  for (int i = 0; i < 8; ++i) {\n"
    "    colour = vec3(0.9, 0.6, 0.1);\n"
    "    gl_Position = vec4(gl_in[0].gl_Position.xy + vec2(0.09 * float(i / 2), 0.12 * float(i % 2)), 0.0, 1.0);\n"
    "    EmitVertex();\n"
    "  }\n"
    "}\n";

static const char *kFragment =
    "#version 150\n"
    "in vec3 colour;\n"
    "out vec4 result;\n"
    "void main() { result = vec4(colour, 1.0); }\n";

static void printLayout(const char *label, GLuint p)
{
    GLint out = -1, in = -1, type = -1, invocations = -1;
    glGetProgramiv(p, GL_GEOMETRY_VERTICES_OUT, &out);
    glGetProgramiv(p, GL_GEOMETRY_INPUT_TYPE, &in);
    glGetProgramiv(p, GL_GEOMETRY_OUTPUT_TYPE, &type);
    glGetProgramiv(p, GL_GEOMETRY_SHADER_INVOCATIONS, &invocations);
    printf("%s vertices-out=%d input=0x%04X output=0x%04X invocations=%d\n", label, out, in, type, invocations);
    oracleReportError(label);
}

void draw(void)
{
    glClearColor(0.05f, 0.05f, 0.08f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    const GLfloat points[6][2] = {{-0.83f, 0.61f}, {-0.61f, 0.69f}, {-0.39f, 0.57f}, {-0.17f, 0.73f}, {0.07f, 0.63f}, {0.29f, 0.59f}};
    const GLfloat triangles[6][2] = {{-0.93f, -0.27f}, {-0.43f, -0.33f}, {-0.69f, 0.29f},
                                     {-0.31f, -0.21f}, {0.17f, -0.29f}, {-0.05f, 0.31f}};
    const GLfloat small[3][2] = {{0.33f, -0.93f}, {0.63f, -0.89f}, {0.47f, -0.61f}};
    const GLfloat corner[2][2] = {{0.53f, 0.27f}, {0.53f, -0.03f}};
    glEnableVertexAttribArray(0);

    GLuint p1 = glslStages("points-to-quads", kVertex, NULL, NULL, kPointsGeometry, kFragment);
    printLayout("points-layout", p1);
    glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, 0, points);
    glDrawArrays(GL_POINTS, 0, 6);
    oracleReportError("points-draw");
    glDrawArrays(GL_TRIANGLES, 0, 3);
    oracleReportError("triangles-into-point-input");

    GLuint p2 = glslStages("triangle-copies", kVertex, NULL, NULL, kTrianglesGeometry, kFragment);
    printLayout("copies-layout", p2);
    glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, 0, triangles);
    glDrawArrays(GL_TRIANGLES, 0, 6);
    oracleReportError("copies-draw");
    glDrawArrays(GL_POINTS, 0, 3);
    oracleReportError("points-into-triangle-input");
    glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
    oracleReportError("strip-into-triangle-input");

    GLuint p3 = glslStages("invocations", kVertex, NULL, NULL, kInvocationsGeometry, kFragment);
    printLayout("invocations-layout", p3);
    glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, 0, small);
    glDrawArrays(GL_TRIANGLES, 0, 3);
    oracleReportError("invocations-draw");

    GLuint p4 = glslStages("overflow", kVertex, NULL, NULL, kOverflowGeometry, kFragment);
    printLayout("overflow-layout", p4);
    glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, 0, corner);
    glDrawArrays(GL_POINTS, 0, 2);
    oracleReportError("overflow-draw");

    glUseProgram(0);
    glDisableVertexAttribArray(0);
    glDeleteProgram(p1);
    glDeleteProgram(p2);
    glDeleteProgram(p3);
    glDeleteProgram(p4);
}
