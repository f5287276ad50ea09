/* glsl_geometry_wireframe.c - GLSL 1.50 geometry shaders on a lit height-field mesh (indexed
 * triangles from a VBO and an element buffer, generic attribute 0):
 * 1. a single-pass wireframe: the geometry shader (triangles in, triangle_strip out,
 *    max_vertices 3) computes the face normal and each vertex's window-space distance to the
 *    opposite edge (noperspective), the fragment shader lights the face and darkens near edges;
 * 2. normal display: a second program whose geometry shader turns each triangle into a line
 *    (line_strip out, max_vertices 2) from the centroid along the face normal.
 * Prints the programs' GEOMETRY_VERTICES_OUT / INPUT_TYPE / OUTPUT_TYPE and the error state. */
#include "glsl_stages_oracle.h"

static const char *kVertex =
    "#version 150\n"
    "in vec3 position;\n"
    "out vec3 vObject;\n"
    "void main() { vObject = position; gl_Position = vec4(position, 1.0); }\n";

static const char *kWireGeometry =
    "#version 150\n"
    "layout(triangles) in;\n"
    "layout(triangle_strip, max_vertices = 3) out;\n"
    "in vec3 vObject[];\n"
    "uniform mat4 clipFromObject;\n"
    "uniform vec2 viewport;\n"
    "noperspective out vec3 edgeDistance;\n"
    "out vec3 faceNormal;\n"
    "void main() {\n"
    "  vec4 clip[3];\n"
    "  vec2 window[3];\n"
    "  for (int i = 0; i < 3; ++i) {\n"
    "    clip[i] = clipFromObject * vec4(vObject[i], 1.0);\n"
    "    window[i] = 0.5 * viewport * (clip[i].xy / clip[i].w);\n"
    "  }\n"
    "  vec3 n = normalize(cross(vObject[1] - vObject[0], vObject[2] - vObject[0]));\n"
    "  float area = abs((window[1].x - window[0].x) * (window[2].y - window[0].y) -\n"
    "                   (window[2].x - window[0].x) * (window[1].y - window[0].y));\n"
    "  for (int i = 0; i < 3; ++i) {\n"
    "    vec2 a = window[(i + 1) % 3], b = window[(i + 2) % 3];\n"
    "    float d = area / length(b - a);\n"
    "    edgeDistance = vec3(0.0);\n"
    "    edgeDistance[i] = d;\n"
    "    faceNormal = n;\n"
    "    gl_Position = clip[i];\n"
    "    EmitVertex();\n"
    "  }\n"
    "  EndPrimitive();\n"
    "}\n";

static const char *kWireFragment =
    "#version 150\n"
    "noperspective in vec3 edgeDistance;\n"
    "in vec3 faceNormal;\n"
    "out vec4 colour;\n"
    "void main() {\n"
    "  vec3 l = normalize(vec3(0.4, -0.5, 0.8));\n"
    "  float diffuse = abs(dot(normalize(faceNormal), l));\n"
    "  vec3 fill = vec3(0.25, 0.55, 0.85) * (0.25 + 0.75 * diffuse);\n"
    "  float d = min(edgeDistance.x, min(edgeDistance.y, edgeDistance.z));\n"
    "  float wire = 1.0 - smoothstep(0.4, 1.4, d);\n"
    "  colour = vec4(mix(fill, vec3(1.0, 0.95, 0.6), wire), 1.0);\n"
    "}\n";

static const char *kNormalGeometry =
    "#version 150\n"
    "layout(triangles) in;\n"
    "layout(line_strip, max_vertices = 2) out;\n"
    "in vec3 vObject[];\n"
    "uniform mat4 clipFromObject;\n"
    "out vec3 lineColour;\n"
    "void main() {\n"
    "  vec3 centre = (vObject[0] + vObject[1] + vObject[2]) / 3.0;\n"
    "  vec3 n = normalize(cross(vObject[1] - vObject[0], vObject[2] - vObject[0]));\n"
    "  lineColour = vec3(1.0, 0.3, 0.2);\n"
    "  gl_Position = clipFromObject * vec4(centre, 1.0);\n"
    "  EmitVertex();\n"
    "  lineColour = vec3(1.0, 1.0, 0.3);\n"
    "  gl_Position = clipFromObject * vec4(centre + 0.18 * n, 1.0);\n"
    "  EmitVertex();\n"
    "}\n";

static const char *kNormalFragment =
    "#version 150\n"
    "in vec3 lineColour;\n"
    "out vec4 colour;\n"
    "void main() { colour = vec4(lineColour, 1.0); }\n";

enum { kGrid = 7 };

static float height(float x, float y) { return 0.18f * sinf(2.2f * x + 0.6f) * cosf(1.9f * y - 0.3f); }

static void printLayout(const char *label, GLuint p)
{
    GLint out = -1, in = -1, type = -1;
    glGetProgramiv(p, GL_GEOMETRY_VERTICES_OUT, &out);
    glGetProgramiv(p, GL_GEOMETRY_INPUT_TYPE, &in);
    glGetProgramiv(p, GL_GEOMETRY_OUTPUT_TYPE, &type);
    printf("%s vertices-out=%d input=0x%04X output=0x%04X\n", label, out, in, type);
    oracleReportError(label);
}

void draw(void)
{
    glClearColor(0.08f, 0.08f, 0.1f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);

    GLfloat vertices[(kGrid + 1) * (kGrid + 1)][3];
    for (int j = 0; j <= kGrid; ++j)
        for (int i = 0; i <= kGrid; ++i) {
            const float x = -1.0f + 2.0f * i / kGrid + 0.013f, y = -1.0f + 2.0f * j / kGrid + 0.007f;
            vertices[j * (kGrid + 1) + i][0] = x;
            vertices[j * (kGrid + 1) + i][1] = y;
            vertices[j * (kGrid + 1) + i][2] = height(x, y);
        }
    GLushort indices[kGrid * kGrid * 6];
    int n = 0;
    for (int j = 0; j < kGrid; ++j)
        for (int i = 0; i < kGrid; ++i) {
            const GLushort a = (GLushort)(j * (kGrid + 1) + i), b = (GLushort)(a + 1), c = (GLushort)(a + kGrid + 1),
                           d = (GLushort)(c + 1);
            indices[n++] = a; indices[n++] = b; indices[n++] = d;
            indices[n++] = a; indices[n++] = d; indices[n++] = c;
        }
    GLuint buffers[2];
    glGenBuffers(2, buffers);
    glBindBuffer(GL_ARRAY_BUFFER, buffers[0]);
    glBufferData(GL_ARRAY_BUFFER, sizeof vertices, vertices, GL_STATIC_DRAW);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, buffers[1]);
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, sizeof indices, indices, GL_STATIC_DRAW);
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 0, (const void *)0);

    GLfloat view[16];
    glslStagesView(view, 55.0f, 25.0f);
    GLuint wire = glslStages("wireframe", kVertex, NULL, NULL, kWireGeometry, kWireFragment);
    printLayout("wireframe-layout", wire);
    glUniformMatrix4fv(glGetUniformLocation(wire, "clipFromObject"), 1, GL_FALSE, view);
    glUniform2f(glGetUniformLocation(wire, "viewport"), (float)kOracleWidth, (float)kOracleHeight);
    glDrawElements(GL_TRIANGLES, n, GL_UNSIGNED_SHORT, (const void *)0);
    oracleReportError("wireframe-draw");

    GLuint normals = glslStages("normals", kVertex, NULL, NULL, kNormalGeometry, kNormalFragment);
    printLayout("normals-layout", normals);
    glUniformMatrix4fv(glGetUniformLocation(normals, "clipFromObject"), 1, GL_FALSE, view);
    glDepthFunc(GL_LEQUAL);
    glDrawElements(GL_TRIANGLES, n, GL_UNSIGNED_SHORT, (const void *)0);
    oracleReportError("normals-draw");
    /* A geometry shader taking triangles cannot draw lines or points. */
    glDrawArrays(GL_LINES, 0, 4);
    oracleReportError("lines-into-triangle-input");

    glUseProgram(0);
    glDisableVertexAttribArray(0);
    glBindBuffer(GL_ARRAY_BUFFER, 0);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, 0);
    glDeleteBuffers(2, buffers);
    glDeleteProgram(wire);
    glDeleteProgram(normals);
}
