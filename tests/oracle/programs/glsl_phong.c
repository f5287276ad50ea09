/* glsl_phong.c - per-pixel Phong (left) and Blinn-Phong (right) in GLSL 1.10 on GLU spheres,
 * reading the compatibility built-ins: gl_Vertex, gl_Normal, gl_NormalMatrix,
 * gl_ModelViewMatrix, gl_ProjectionMatrix, gl_LightSource[0], gl_FrontMaterial,
 * gl_LightModel; a uniform int picks the model, a uniform float scales the specular term. */
#include "glsl_oracle.h"

static const char *kVertex =
    "#version 110\n"
    "varying vec3 normal;\n"
    "varying vec3 eyePos;\n"
    "void main() {\n"
    "  vec4 eye = gl_ModelViewMatrix * gl_Vertex;\n"
    "  eyePos = eye.xyz;\n"
    "  normal = gl_NormalMatrix * gl_Normal;\n"
    "  gl_Position = gl_ProjectionMatrix * eye;\n"
    "}\n";

static const char *kFragment =
    "#version 110\n"
    "varying vec3 normal;\n"
    "varying vec3 eyePos;\n"
    "uniform int blinn;\n"
    "uniform float specularScale;\n"
    "void main() {\n"
    "  vec3 n = normalize(normal);\n"
    "  vec3 l = normalize(gl_LightSource[0].position.xyz - eyePos);\n"
    "  vec3 v = normalize(-eyePos);\n"
    "  float diffuse = max(dot(n, l), 0.0);\n"
    "  float spec = 0.0;\n"
    "  if (diffuse > 0.0) {\n"
    "    if (blinn == 1) spec = pow(max(dot(n, normalize(l + v)), 0.0), gl_FrontMaterial.shininess * 4.0);\n"
    "    else spec = pow(max(dot(reflect(-l, n), v), 0.0), gl_FrontMaterial.shininess);\n"
    "  }\n"
    "  vec4 c = gl_FrontMaterial.ambient * (gl_LightModel.ambient + gl_LightSource[0].ambient)\n"
    "         + gl_FrontMaterial.diffuse * gl_LightSource[0].diffuse * diffuse\n"
    "         + gl_FrontMaterial.specular * gl_LightSource[0].specular * spec * specularScale;\n"
    "  gl_FragColor = vec4(c.rgb, gl_FrontMaterial.diffuse.a);\n"
    "}\n";

void draw(void)
{
    glClearColor(0.05f, 0.05f, 0.1f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(40.0, (double)kOracleWidth / kOracleHeight, 1.0, 30.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    gluLookAt(0.0, 0.0, 7.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0);
    const GLfloat position[] = {-3.0f, 3.0f, 4.0f, 1.0f}, white[] = {1.0f, 0.95f, 0.9f, 1.0f};
    const GLfloat ambient[] = {0.1f, 0.1f, 0.15f, 1.0f};
    glLightfv(GL_LIGHT0, GL_POSITION, position);
    glLightfv(GL_LIGHT0, GL_DIFFUSE, white);
    glLightfv(GL_LIGHT0, GL_SPECULAR, white);
    glLightfv(GL_LIGHT0, GL_AMBIENT, ambient);
    GLuint p = glslProgram("phong", kVertex, kFragment, NULL);
    glUniform1f(glGetUniformLocation(p, "specularScale"), 0.9f);
    const GLfloat materials[2][4] = {{0.8f, 0.25f, 0.2f, 1.0f}, {0.25f, 0.5f, 0.9f, 1.0f}};
    const GLfloat specular[] = {0.9f, 0.9f, 0.9f, 1.0f};
    GLUquadric *q = gluNewQuadric();
    for (int i = 0; i < 2; ++i) {
        glUniform1i(glGetUniformLocation(p, "blinn"), i);
        glMaterialfv(GL_FRONT, GL_DIFFUSE, materials[i]);
        glMaterialfv(GL_FRONT, GL_AMBIENT, materials[i]);
        glMaterialfv(GL_FRONT, GL_SPECULAR, specular);
        glMaterialf(GL_FRONT, GL_SHININESS, 20.0f + 20.0f * i);
        glPushMatrix();
        glTranslatef(-1.3f + 2.6f * i, 0.0f, 0.0f);
        glRotatef(30.0f, 1.0f, 0.0f, 0.0f);
        gluSphere(q, 1.15, 32, 24);
        glPopMatrix();
    }
    gluDeleteQuadric(q);
    glUseProgram(0);
    oracleReportError("after-draw");
}
