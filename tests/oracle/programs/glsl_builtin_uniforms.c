/* glsl_builtin_uniforms.c - the compatibility built-in state uniforms (GLSL 1.20 section 7.5) a
 * fragment shader can show as colours, each in its own band, after the GL state is set and
 * changed between two draws (so a stale value shows): gl_Fog (colour, density, start, end,
 * scale), gl_TextureMatrix[1], gl_TextureEnvColor[1], gl_DepthRange, gl_Point (size, sizes,
 * attenuation), gl_NormalScale, gl_EyePlaneS[1] / gl_ObjectPlaneT[0], gl_ClipPlane[0],
 * gl_LightSource[2] (spot direction, cutoff, attenuation), gl_FrontLightProduct[0],
 * gl_BackMaterial, gl_LightModel, gl_ModelViewMatrixInverse, gl_ProjectionMatrixTranspose. */
#include "glsl_oracle.h"

static const char *kVertex =
    "#version 120\n"
    "void main() { gl_Position = ftransform(); }\n";

static const char *kFragment =
    "#version 120\n"
    "uniform int band;\n"
    "vec4 pick(int b) {\n"
    "  if (b == 0) return gl_Fog.color;\n"
    "  if (b == 1) return vec4(gl_Fog.density, gl_Fog.start * 0.1, gl_Fog.end * 0.05, gl_Fog.scale * 4.0);\n"
    "  if (b == 2) return gl_TextureMatrix[1][3] * 0.5 + 0.5;\n"
    "  if (b == 3) return gl_TextureEnvColor[1];\n"
    "  if (b == 4) return vec4(gl_DepthRange.near, gl_DepthRange.far, gl_DepthRange.diff + 0.5, 1.0);\n"
    "  if (b == 5) return vec4(gl_Point.size * 0.1, gl_Point.sizeMin * 0.5, gl_Point.sizeMax * 0.02, gl_Point.distanceLinearAttenuation);\n"
    "  if (b == 6) return vec4(gl_NormalScale * 0.25, gl_Point.fadeThresholdSize * 0.2, gl_Point.distanceQuadraticAttenuation, 1.0);\n"
    "  if (b == 7) return gl_EyePlaneS[1] * 0.5 + 0.5;\n"
    "  if (b == 8) return gl_ObjectPlaneT[0] * 0.5 + 0.5;\n"
    "  if (b == 9) return gl_ClipPlane[0] * 0.25 + 0.5;\n"
    "  if (b == 10) return vec4(gl_LightSource[2].spotDirection * 0.5 + 0.5, gl_LightSource[2].spotCutoff / 90.0);\n"
    "  if (b == 11) return vec4(gl_LightSource[2].spotCosCutoff, gl_LightSource[2].constantAttenuation * 0.5, gl_LightSource[2].linearAttenuation, gl_LightSource[2].quadraticAttenuation * 2.0);\n"
    "  if (b == 12) return gl_FrontLightProduct[0].diffuse;\n"
    "  if (b == 13) return gl_BackMaterial.diffuse;\n"
    "  if (b == 14) return gl_LightModel.ambient;\n"
    "  if (b == 15) return gl_ModelViewMatrixInverse[3] * 0.25 + 0.5;\n"
    "  return gl_ProjectionMatrixTranspose[0] * 0.5 + 0.5;\n"
    "}\n"
    "void main() { gl_FragColor = vec4(pick(band).rgb, 1.0) * (0.5 + 0.5 * pick(band).a); }\n";

static void setState(float k)
{
    GLfloat fog[] = {0.2f * k, 0.7f, 0.4f, 1.0f};
    glFogfv(GL_FOG_COLOR, fog);
    glFogf(GL_FOG_DENSITY, 0.3f * k);
    glFogf(GL_FOG_START, 2.0f * k);
    glFogf(GL_FOG_END, 8.0f + k);
    glActiveTexture(GL_TEXTURE1);
    glMatrixMode(GL_TEXTURE);
    glLoadIdentity();
    glTranslatef(0.3f * k, -0.2f, 0.1f);
    GLfloat env[] = {0.9f, 0.3f * k, 0.5f, 0.8f};
    glTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, env);
    GLfloat eyeS[] = {0.5f, -0.3f * k, 0.2f, 0.4f};
    glMatrixMode(GL_MODELVIEW);
    glTexGenfv(GL_S, GL_EYE_PLANE, eyeS);
    glActiveTexture(GL_TEXTURE0);
    GLfloat objT[] = {-0.4f, 0.6f, 0.3f * k, -0.2f};
    glTexGenfv(GL_T, GL_OBJECT_PLANE, objT);
    glDepthRange(0.1 * k, 0.9);
    glPointSize(3.0f * k);
    glPointParameterf(GL_POINT_SIZE_MIN, 0.5f * k);
    glPointParameterf(GL_POINT_SIZE_MAX, 20.0f);
    glPointParameterf(GL_POINT_FADE_THRESHOLD_SIZE, 2.0f * k);
    GLfloat atten[] = {1.0f, 0.25f * k, 0.4f};
    glPointParameterfv(GL_POINT_DISTANCE_ATTENUATION, atten);
    GLdouble plane[] = {0.5 * k, -1.0, 0.25, 0.75};
    glClipPlane(GL_CLIP_PLANE0, plane);
    GLfloat spotDir[] = {0.3f, -0.6f * k, -0.7f};
    glLightfv(GL_LIGHT2, GL_SPOT_DIRECTION, spotDir);
    glLightf(GL_LIGHT2, GL_SPOT_CUTOFF, 30.0f * k);
    glLightf(GL_LIGHT2, GL_CONSTANT_ATTENUATION, 0.5f * k);
    glLightf(GL_LIGHT2, GL_LINEAR_ATTENUATION, 0.3f);
    glLightf(GL_LIGHT2, GL_QUADRATIC_ATTENUATION, 0.1f * k);
    GLfloat diffuse[] = {0.8f, 0.6f * k, 0.4f, 1.0f}, matDiffuse[] = {0.5f, 0.9f, 0.3f * k, 0.7f};
    glLightfv(GL_LIGHT0, GL_DIFFUSE, diffuse);
    glMaterialfv(GL_FRONT, GL_DIFFUSE, matDiffuse);
    GLfloat backDiffuse[] = {0.2f * k, 0.3f, 0.9f, 0.6f};
    glMaterialfv(GL_BACK, GL_DIFFUSE, backDiffuse);
    GLfloat ambient[] = {0.1f, 0.4f * k, 0.2f, 1.0f};
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, ambient);
}

void draw(void)
{
    GLuint p = glslProgram("built-in uniforms", kVertex, kFragment, NULL);
    if (!p) return;
    GLint band = glGetUniformLocation(p, "band");
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0.0, 17.0, 0.0, 2.0, -1.0, 1.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(0.0f, 0.0f, 0.0f);
    for (int row = 0; row < 2; ++row) {
        setState(row ? 1.6f : 1.0f);
        glDepthRange(row ? 0.16 : 0.1, 0.9);
        glLoadIdentity();
        glScalef(1.0f, 1.0f, row ? 1.25f : 1.0f);
        for (int b = 0; b < 17; ++b) {
            glUniform1i(band, b);
            float x = (float)b, y = (float)row;
            glRectf(x + 0.05f, y + 0.05f, x + 0.95f, y + 0.95f);
        }
    }
    glDepthRange(0.0, 1.0);
}
