/* glsl_normal_map.c - tangent-space normal mapping: a procedural normal-map texture of bumps,
 * a generic vertex attribute "tangent" bound with glBindAttribLocation and fed from a vertex
 * buffer by glVertexAttribPointer beside conventional glVertexPointer / glNormalPointer /
 * glTexCoordPointer arrays, drawn with glDrawElements; light position from a uniform vec3. */
#include "glsl_oracle.h"

static const char *kVertex =
    "#version 110\n"
    "attribute vec3 tangent;\n"
    "varying vec3 lightTs;\n"
    "varying vec3 viewTs;\n"
    "uniform vec3 lightEye;\n"
    "void main() {\n"
    "  vec3 n = normalize(gl_NormalMatrix * gl_Normal);\n"
    "  vec3 t = normalize(gl_NormalMatrix * tangent);\n"
    "  vec3 b = cross(n, t);\n"
    "  vec3 eye = (gl_ModelViewMatrix * gl_Vertex).xyz;\n"
    "  vec3 l = lightEye - eye;\n"
    "  lightTs = vec3(dot(l, t), dot(l, b), dot(l, n));\n"
    "  viewTs = vec3(dot(-eye, t), dot(-eye, b), dot(-eye, n));\n"
    "  gl_TexCoord[0] = gl_MultiTexCoord0;\n"
    "  gl_Position = gl_ModelViewProjectionMatrix * gl_Vertex;\n"
    "}\n";

static const char *kFragment =
    "#version 110\n"
    "uniform sampler2D normalMap;\n"
    "varying vec3 lightTs;\n"
    "varying vec3 viewTs;\n"
    "void main() {\n"
    "  vec3 n = normalize(texture2D(normalMap, gl_TexCoord[0].st).xyz * 2.0 - 1.0);\n"
    "  vec3 l = normalize(lightTs);\n"
    "  vec3 h = normalize(l + normalize(viewTs));\n"
    "  float d = max(dot(n, l), 0.0);\n"
    "  float s = pow(max(dot(n, h), 0.0), 24.0);\n"
    "  gl_FragColor = vec4(vec3(0.08) + vec3(0.75, 0.55, 0.4) * d + vec3(0.5) * s, 1.0);\n"
    "}\n";

static void bindTangent(GLuint p) { glBindAttribLocation(p, 6, "tangent"); }

void draw(void)
{
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    /* Normal map: a 4x4 grid of hemispherical bumps, normals encoded as n * 0.5 + 0.5. */
    static GLubyte map[64][64][4];
    for (int y = 0; y < 64; ++y)
        for (int x = 0; x < 64; ++x) {
            float u = (x % 16 + 0.5f) / 8.0f - 1.0f, v = (y % 16 + 0.5f) / 8.0f - 1.0f;
            float r2 = u * u + v * v, nx = 0.0f, ny = 0.0f, nz = 1.0f;
            if (r2 < 0.8f) {
                nz = sqrtf(1.0f - r2 * 0.9f);
                nx = u * 0.9f;
                ny = v * 0.9f;
                float len = sqrtf(nx * nx + ny * ny + nz * nz);
                nx /= len, ny /= len, nz /= len;
            }
            map[y][x][0] = (GLubyte)((nx * 0.5f + 0.5f) * 255.0f + 0.5f);
            map[y][x][1] = (GLubyte)((ny * 0.5f + 0.5f) * 255.0f + 0.5f);
            map[y][x][2] = (GLubyte)((nz * 0.5f + 0.5f) * 255.0f + 0.5f);
            map[y][x][3] = 255;
        }
    GLuint tex;
    glGenTextures(1, &tex);
    glBindTexture(GL_TEXTURE_2D, tex);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 64, 64, 0, GL_RGBA, GL_UNSIGNED_BYTE, map);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);

    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(45.0, (double)kOracleWidth / kOracleHeight, 1.0, 20.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(0.0f, 0.0f, -3.0f);
    glRotatef(-40.0f, 1.0f, 0.0f, 0.0f);
    glRotatef(15.0f, 0.0f, 0.0f, 1.0f);

    /* A quad as a 2x2 grid: position, normal, texcoord, tangent interleaved in one VBO. */
    GLfloat vertices[9][11];
    for (int j = 0; j < 3; ++j)
        for (int i = 0; i < 3; ++i) {
            GLfloat *v = vertices[j * 3 + i];
            v[0] = -1.5f + 1.5f * i, v[1] = -1.2f + 1.2f * j, v[2] = 0.0f;
            v[3] = 0.0f, v[4] = 0.0f, v[5] = 1.0f;
            v[6] = i * 1.0f, v[7] = j * 1.0f;
            v[8] = 1.0f, v[9] = 0.0f, v[10] = 0.0f;
        }
    const GLushort indices[24] = {0, 1, 4, 0, 4, 3, 1, 2, 5, 1, 5, 4, 3, 4, 7, 3, 7, 6, 4, 5, 8, 4, 8, 7};
    GLuint buffers[2];
    glGenBuffers(2, buffers);
    glBindBuffer(GL_ARRAY_BUFFER, buffers[0]);
    glBufferData(GL_ARRAY_BUFFER, sizeof vertices, vertices, GL_STATIC_DRAW);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, buffers[1]);
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, sizeof indices, indices, GL_STATIC_DRAW);
    const GLsizei stride = 11 * sizeof(GLfloat);
    glEnableClientState(GL_VERTEX_ARRAY);
    glVertexPointer(3, GL_FLOAT, stride, (const void *)0);
    glEnableClientState(GL_NORMAL_ARRAY);
    glNormalPointer(GL_FLOAT, stride, (const void *)(3 * sizeof(GLfloat)));
    glEnableClientState(GL_TEXTURE_COORD_ARRAY);
    glTexCoordPointer(2, GL_FLOAT, stride, (const void *)(6 * sizeof(GLfloat)));
    glEnableVertexAttribArray(6);
    glVertexAttribPointer(6, 3, GL_FLOAT, GL_FALSE, stride, (const void *)(8 * sizeof(GLfloat)));

    GLuint p = glslProgram("normal_map", kVertex, kFragment, bindTangent);
    printf("tangent-location %d\n", glGetAttribLocation(p, "tangent"));
    glUniform1i(glGetUniformLocation(p, "normalMap"), 0);
    glUniform3f(glGetUniformLocation(p, "lightEye"), -1.5f, 1.5f, 1.0f);
    glDrawElements(GL_TRIANGLES, 24, GL_UNSIGNED_SHORT, (const void *)0);
    glDisableVertexAttribArray(6);
    glUseProgram(0);
    oracleReportError("after-draw");
}
