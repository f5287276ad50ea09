/* glsl_cube_fresnel.c - environment mapping in GLSL: a samplerCube of six distinct faces,
 * reflect() and refract() of the eye vector, Schlick's Fresnel term mixing them (left sphere),
 * pure reflection (middle) and pure refraction with eta = 1/1.5 (right); the eye-space
 * vectors go back to world space through a uniform mat3 (glUniformMatrix3fv, transposed). */
#include "glsl_oracle.h"

static const char *kVertex =
    "#version 120\n"
    "varying vec3 normal;\n"
    "varying vec3 eyeDir;\n"
    "void main() {\n"
    "  vec4 eye = gl_ModelViewMatrix * gl_Vertex;\n"
    "  eyeDir = eye.xyz;\n"
    "  normal = gl_NormalMatrix * gl_Normal;\n"
    "  gl_Position = gl_ProjectionMatrix * eye;\n"
    "}\n";

static const char *kFragment =
    "#version 120\n"
    "uniform samplerCube environment;\n"
    "uniform mat3 worldFromEye;\n"
    "uniform int mode;\n"
    "varying vec3 normal;\n"
    "varying vec3 eyeDir;\n"
    "void main() {\n"
    "  vec3 n = normalize(normal);\n"
    "  vec3 i = normalize(eyeDir);\n"
    "  vec3 r = worldFromEye * reflect(i, n);\n"
    "  vec3 t = worldFromEye * refract(i, n, 1.0 / 1.5);\n"
    "  float f0 = pow((1.0 - 1.5) / (1.0 + 1.5), 2.0);\n"
    "  float fresnel = f0 + (1.0 - f0) * pow(1.0 - max(dot(-i, n), 0.0), 5.0);\n"
    "  vec4 reflected = textureCube(environment, r);\n"
    "  vec4 refracted = textureCube(environment, t) * vec4(0.85, 0.95, 1.0, 1.0);\n"
    "  if (mode == 0) gl_FragColor = mix(refracted, reflected, fresnel);\n"
    "  else if (mode == 1) gl_FragColor = reflected;\n"
    "  else gl_FragColor = refracted;\n"
    "}\n";

void draw(void)
{
    glClearColor(0.2f, 0.2f, 0.2f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    GLuint tex;
    glGenTextures(1, &tex);
    glBindTexture(GL_TEXTURE_CUBE_MAP, tex);
    const GLubyte colours[6][2][3] = {{{230, 60, 50}, {120, 20, 20}},   {{50, 200, 70}, {20, 90, 30}},
                                      {{240, 240, 90}, {120, 110, 30}}, {{60, 80, 230}, {20, 30, 110}},
                                      {{230, 130, 40}, {100, 50, 20}},  {{200, 70, 220}, {80, 30, 90}}};
    static GLubyte face[16][16][4];
    for (int f = 0; f < 6; ++f) {
        for (int y = 0; y < 16; ++y)
            for (int x = 0; x < 16; ++x) {
                const GLubyte *c = colours[f][((x / 4) + (y / 4)) % 2];
                face[y][x][0] = c[0], face[y][x][1] = c[1], face[y][x][2] = c[2], face[y][x][3] = 255;
            }
        glTexImage2D(GL_TEXTURE_CUBE_MAP_POSITIVE_X + f, 0, GL_RGBA, 16, 16, 0, GL_RGBA, GL_UNSIGNED_BYTE, face);
    }
    glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);

    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(40.0, (double)kOracleWidth / kOracleHeight, 1.0, 30.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    /* The view: a rotation about y by 25 degrees, then back by 8. worldFromEye is its inverse
     * rotation, given row by row (transpose = GL_TRUE). */
    glTranslatef(0.0f, 0.0f, -8.0f);
    glRotatef(25.0f, 0.0f, 1.0f, 0.0f);
    const float a = 25.0f * (float)M_PI / 180.0f, c = cosf(a), s = sinf(a);
    const GLfloat eyeFromWorldRows[9] = {c, 0.0f, s, 0.0f, 1.0f, 0.0f, -s, 0.0f, c};
    /* worldFromEye = transpose(eyeFromWorld): the rows of worldFromEye are eyeFromWorld's columns. */
    const GLfloat worldFromEyeRows[9] = {eyeFromWorldRows[0], eyeFromWorldRows[3], eyeFromWorldRows[6],
                                         eyeFromWorldRows[1], eyeFromWorldRows[4], eyeFromWorldRows[7],
                                         eyeFromWorldRows[2], eyeFromWorldRows[5], eyeFromWorldRows[8]};
    GLuint p = glslProgram("cube_fresnel", kVertex, kFragment, NULL);
    glUniform1i(glGetUniformLocation(p, "environment"), 0);
    glUniformMatrix3fv(glGetUniformLocation(p, "worldFromEye"), 1, GL_TRUE, worldFromEyeRows);
    GLUquadric *q = gluNewQuadric();
    for (int i = 0; i < 3; ++i) {
        glUniform1i(glGetUniformLocation(p, "mode"), i);
        glPushMatrix();
        glRotatef(-25.0f, 0.0f, 1.0f, 0.0f);
        glTranslatef(-2.3f + 2.3f * i, 0.0f, 0.0f);
        gluSphere(q, 1.0, 32, 24);
        glPopMatrix();
    }
    gluDeleteQuadric(q);
    glUseProgram(0);
    oracleReportError("after-draw");
}
