/* state_get_changed.c - every GL 1.5 state-table entry after a long run of state-changing calls
 * (each group of chapter 6 set away from its default: current values, arrays and buffers,
 * matrices, lighting of several lights, materials, rasterization, texture objects of every target
 * with mipmaps and borders, environments and texgen on several units, pixel store/transfer/maps,
 * evaluators, hints, fragment operations, masks and clear values), read back through every query
 * form (state_dump.h).  stdout is compared line by line with Mesa's; the picture, a smooth
 * triangle, is drawn before. */
#include "state_dump.h"

static GLubyte gPixels[4 * 8 * 8 * 8];
static GLfloat gArrays[256];
static GLuint gSelect[64];
static GLfloat gFeedback[64];

static GLuint tex[4];

static void changeTextures(void)
{
    glGenTextures(4, tex);
    for (unsigned k = 0; k < sizeof gPixels; ++k)
        gPixels[k] = (GLubyte)(k * 37u + 11u);

    glBindTexture(GL_TEXTURE_1D, tex[0]);
    glTexImage1D(GL_TEXTURE_1D, 0, GL_LUMINANCE8_ALPHA8, 8, 0, GL_LUMINANCE_ALPHA, GL_UNSIGNED_BYTE, gPixels);
    glTexImage1D(GL_TEXTURE_1D, 1, GL_LUMINANCE8_ALPHA8, 4, 0, GL_LUMINANCE_ALPHA, GL_UNSIGNED_BYTE, gPixels);
    glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_WRAP_S, GL_MIRRORED_REPEAT);
    glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_NEAREST);
    glTexParameterf(GL_TEXTURE_1D, GL_TEXTURE_PRIORITY, 0.25f);

    glBindTexture(GL_TEXTURE_2D, tex[1]);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, gPixels);
    glTexImage2D(GL_TEXTURE_2D, 1, GL_RGBA8, 2, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, gPixels);
    glTexImage2D(GL_TEXTURE_2D, 2, GL_RGBA8, 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, gPixels);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_BORDER);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP);
    GLfloat borderColor[4] = {0.25f, 0.5f, 0.75f, 1.0f};
    glTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, borderColor);
    glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_MIN_LOD, -2.5f);
    glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_MAX_LOD, 6.5f);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_BASE_LEVEL, 1);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, 2);
    glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_LOD_BIAS, 0.5f);
    glTexParameteri(GL_TEXTURE_2D, GL_GENERATE_MIPMAP, GL_TRUE);

    glBindTexture(GL_TEXTURE_3D, tex[2]);
    glTexImage3D(GL_TEXTURE_3D, 0, GL_INTENSITY, 2, 4, 2, 0, GL_LUMINANCE, GL_UNSIGNED_BYTE, gPixels);
    glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_WRAP_R, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_3D, GL_DEPTH_TEXTURE_MODE, GL_ALPHA);
    glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_COMPARE_MODE, GL_COMPARE_R_TO_TEXTURE);
    glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_COMPARE_FUNC, GL_GEQUAL);

    glBindTexture(GL_TEXTURE_CUBE_MAP, tex[3]);
    for (int face = 0; face < 6; ++face)
        glTexImage2D(GL_TEXTURE_CUBE_MAP_POSITIVE_X + face, 0, 3, 2, 2, 0, GL_RGB, GL_UNSIGNED_BYTE, gPixels);
    glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
}

static void changeUnits(void)
{
    glActiveTexture(GL_TEXTURE1);
    /* A complete texture on this unit; units 3 and 6 generate coordinates without texturing. */
    glBindTexture(GL_TEXTURE_2D, tex[1]);
    glEnable(GL_TEXTURE_2D);
    glEnable(GL_TEXTURE_GEN_S);
    glEnable(GL_TEXTURE_GEN_Q);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_COMBINE);
    glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_RGB, GL_INTERPOLATE);
    glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_ALPHA, GL_ADD_SIGNED);
    glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE2_RGB, GL_CONSTANT);
    glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE1_ALPHA, GL_PRIMARY_COLOR);
    glTexEnvi(GL_TEXTURE_ENV, GL_OPERAND0_RGB, GL_ONE_MINUS_SRC_COLOR);
    glTexEnvi(GL_TEXTURE_ENV, GL_OPERAND2_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glTexEnvf(GL_TEXTURE_ENV, GL_RGB_SCALE, 2.0f);
    glTexEnvf(GL_TEXTURE_ENV, GL_ALPHA_SCALE, 4.0f);
    GLfloat envColor[4] = {0.5f, 0.25f, 1.0f, 0.75f};
    glTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, envColor);
    glTexEnvf(GL_TEXTURE_FILTER_CONTROL, GL_TEXTURE_LOD_BIAS, -1.5f);
    glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_EYE_LINEAR);
    glTexGeni(GL_T, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP);
    glTexGeni(GL_R, GL_TEXTURE_GEN_MODE, GL_REFLECTION_MAP);
    glTexGeni(GL_R, GL_TEXTURE_GEN_MODE, GL_NORMAL_MAP);
    GLfloat objectPlane[4] = {1.0f, 2.0f, 3.0f, 4.0f};
    glTexGenfv(GL_S, GL_OBJECT_PLANE, objectPlane);
    glMatrixMode(GL_MODELVIEW);
    glPushMatrix();
    glTranslatef(0.0f, 0.0f, -2.0f);
    glScalef(2.0f, 2.0f, 2.0f);
    GLfloat eyePlane[4] = {0.5f, 0.0f, 0.25f, 1.0f};
    glTexGenfv(GL_S, GL_EYE_PLANE, eyePlane);
    glTexGenfv(GL_T, GL_EYE_PLANE, eyePlane);
    glPopMatrix();
    glMatrixMode(GL_TEXTURE);
    glScalef(2.0f, 4.0f, 1.0f);
    glPushMatrix();
    glMultiTexCoord4f(GL_TEXTURE1, 0.5f, 0.25f, 0.125f, 2.0f);

    glActiveTexture(GL_TEXTURE3);
    glEnable(GL_TEXTURE_CUBE_MAP);
    glEnable(GL_TEXTURE_1D);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_DECAL);
    glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_RGB, GL_DOT3_RGBA);
    glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE0_RGB, GL_TEXTURE1);
    glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP);
    glTexGeni(GL_T, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP);
    glTexGeni(GL_R, GL_TEXTURE_GEN_MODE, GL_REFLECTION_MAP);
    glEnable(GL_TEXTURE_GEN_S);
    glEnable(GL_TEXTURE_GEN_T);
    glEnable(GL_TEXTURE_GEN_R);
    glMatrixMode(GL_TEXTURE);
    glTranslatef(0.5f, 0.0f, 0.0f);
    glMultiTexCoord2f(GL_TEXTURE3, 3.0f, -1.0f);

    glActiveTexture(GL_TEXTURE6);
    glTexGeni(GL_R, GL_TEXTURE_GEN_MODE, GL_NORMAL_MAP);
    glTexGeni(GL_Q, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR);
    GLfloat qPlane[4] = {0.25f, 0.0f, 1.0f, 2.0f};
    glTexGenfv(GL_Q, GL_OBJECT_PLANE, qPlane);
    glEnable(GL_TEXTURE_GEN_R);
    glEnable(GL_TEXTURE_GEN_Q);
    glEnable(GL_TEXTURE_GEN_T);
    glMultiTexCoord4f(GL_TEXTURE6, 0.125f, 0.25f, 0.375f, 1.0f);
    glActiveTexture(GL_TEXTURE7);
    glEnable(GL_TEXTURE_3D);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_ADD);
    glMultiTexCoord1f(GL_TEXTURE7, 0.75f);

    glActiveTexture(GL_TEXTURE2);
    glClientActiveTexture(GL_TEXTURE5);
    glTexCoordPointer(3, GL_SHORT, 12, gArrays + 20);
    glEnableClientState(GL_TEXTURE_COORD_ARRAY);
    glMatrixMode(GL_MODELVIEW);
}

static void changeLighting(void)
{
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT1);
    glEnable(GL_LIGHT6);
    glEnable(GL_COLOR_MATERIAL);
    glColorMaterial(GL_BACK, GL_SPECULAR);
    GLfloat a[4] = {0.1f, 0.2f, 0.3f, 0.4f}, d[4] = {0.5f, 0.25f, 0.125f, 1.0f};
    /* Values whose eye-space images are integers or have fractions below 0.5: glGetLightiv and
     * glGetTexGeniv round (section 6.1.2, glint), Mesa truncates. */
    GLfloat pos[4] = {1.0f, 2.0f, 3.0f, 1.0f}, dir[4] = {0.0f, -1.0f, 2.0f, 0.0f};
    glMatrixMode(GL_MODELVIEW);
    glPushMatrix();
    glTranslatef(1.0f, 0.0f, -1.0f);
    glRotatef(90.0f, 0.0f, 1.0f, 0.0f);
    glLightfv(GL_LIGHT1, GL_AMBIENT, a);
    glLightfv(GL_LIGHT1, GL_DIFFUSE, d);
    glLightfv(GL_LIGHT1, GL_POSITION, pos);
    glLightfv(GL_LIGHT1, GL_SPOT_DIRECTION, dir);
    glLightf(GL_LIGHT1, GL_SPOT_CUTOFF, 45.0f);
    glLightf(GL_LIGHT1, GL_SPOT_EXPONENT, 12.0f);
    glLightf(GL_LIGHT1, GL_CONSTANT_ATTENUATION, 2.0f);
    glLightf(GL_LIGHT1, GL_LINEAR_ATTENUATION, 0.25f);
    glLightf(GL_LIGHT1, GL_QUADRATIC_ATTENUATION, 0.125f);
    glLightfv(GL_LIGHT6, GL_SPECULAR, d);
    glLightfv(GL_LIGHT6, GL_POSITION, dir);
    glPopMatrix();
    GLfloat ambient[4] = {0.3f, 0.3f, 0.5f, 1.0f};
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, ambient);
    glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, GL_TRUE);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
    glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SEPARATE_SPECULAR_COLOR);
    GLfloat emission[4] = {0.0f, 0.5f, 0.0f, 1.0f};
    glMaterialfv(GL_FRONT, GL_EMISSION, emission);
    glMaterialf(GL_BACK, GL_SHININESS, 64.0f);
    glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT, a);
    GLfloat indexes[3] = {1.0f, 2.0f, 3.0f};
    glMaterialfv(GL_FRONT, GL_COLOR_INDEXES, indexes);
    glShadeModel(GL_FLAT);
    glEnable(GL_NORMALIZE);
}

static void changeEverythingElse(void)
{
    glColor4f(0.25f, 0.5f, 0.75f, 1.0f);
    glSecondaryColor3f(0.5f, 0.0f, 1.0f);
    glNormal3f(0.0f, 0.6f, 0.8f);
    glFogCoordf(3.5f);
    glEdgeFlag(GL_FALSE);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-1.0, 1.0, -0.75, 0.75, 1.0, 10.0);
    glPushMatrix();
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(0.0f, 0.0f, -3.0f);
    glPushMatrix();
    glRotatef(30.0f, 1.0f, 0.0f, 0.0f);
    glMatrixMode(GL_MODELVIEW);
    glViewport(10, 5, 140, 110);
    glDepthRange(0.25, 0.75);
    glEnable(GL_RESCALE_NORMAL);
    GLdouble plane[4] = {1.0, 0.0, -1.0, 0.5};
    glClipPlane(GL_CLIP_PLANE2, plane);
    glEnable(GL_CLIP_PLANE2);
    glRasterPos3f(0.25f, -0.25f, 0.5f);
    /* After glRasterPos: in RGBA mode Mesa does not latch the current index into the raster
     * index (stays 1), glint does (section 2.13); either way the query below is pinned. */
    glIndexi(5);

    glEnable(GL_FOG);
    glFogi(GL_FOG_MODE, GL_LINEAR);
    glFogf(GL_FOG_START, 1.5f);
    glFogf(GL_FOG_END, 9.0f);
    glFogf(GL_FOG_DENSITY, 0.25f);
    glFogf(GL_FOG_INDEX, 2.0f);
    GLfloat fogColor[4] = {0.75f, 0.5f, 0.25f, 0.0f};
    glFogfv(GL_FOG_COLOR, fogColor);
    glFogi(GL_FOG_COORDINATE_SOURCE, GL_FOG_COORDINATE);
    glEnable(GL_COLOR_SUM);

    glPointSize(3.5f);
    glEnable(GL_POINT_SMOOTH);
    glPointParameterf(GL_POINT_SIZE_MIN, 2.0f);
    glPointParameterf(GL_POINT_SIZE_MAX, 20.0f);
    glPointParameterf(GL_POINT_FADE_THRESHOLD_SIZE, 1.5f);
    GLfloat atten[3] = {1.0f, 0.5f, 0.25f};
    glPointParameterfv(GL_POINT_DISTANCE_ATTENUATION, atten);
    glLineWidth(2.5f);
    glEnable(GL_LINE_SMOOTH);
    glLineStipple(3, 0xF0F1);
    glEnable(GL_LINE_STIPPLE);
    glEnable(GL_CULL_FACE);
    glCullFace(GL_FRONT_AND_BACK);
    glFrontFace(GL_CW);
    glEnable(GL_POLYGON_SMOOTH);
    glPolygonMode(GL_FRONT, GL_LINE);
    glPolygonMode(GL_BACK, GL_POINT);
    glPolygonOffset(1.5f, 2.0f);
    glEnable(GL_POLYGON_OFFSET_LINE);
    GLubyte stipple[128];
    for (int k = 0; k < 128; ++k)
        stipple[k] = (GLubyte)(k * 13 + 1);
    glPolygonStipple(stipple);
    glEnable(GL_POLYGON_STIPPLE);
    glEnable(GL_SAMPLE_ALPHA_TO_ONE);
    glSampleCoverage(0.5f, GL_TRUE);

    glEnable(GL_SCISSOR_TEST);
    glScissor(3, 4, 100, 90);
    glEnable(GL_ALPHA_TEST);
    glAlphaFunc(GL_GEQUAL, 0.25f);
    glEnable(GL_STENCIL_TEST);
    glStencilFunc(GL_NOTEQUAL, 3, 0x7f);
    glStencilOp(GL_INCR, GL_DECR_WRAP, GL_INVERT);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_GEQUAL);
    glEnable(GL_BLEND);
    glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_DST_COLOR, GL_ONE, GL_CONSTANT_ALPHA);
    glBlendEquationSeparate(GL_FUNC_REVERSE_SUBTRACT, GL_MAX);
    glBlendColor(0.25f, 0.5f, 0.75f, 0.125f);
    glDisable(GL_DITHER);
    glEnable(GL_COLOR_LOGIC_OP);
    glLogicOp(GL_XOR);
    glColorMask(GL_TRUE, GL_FALSE, GL_TRUE, GL_FALSE);
    glDepthMask(GL_FALSE);
    glStencilMask(0x3c);
    glIndexMask(0x0f);
    glClearColor(0.5f, 0.25f, 0.75f, 1.0f);
    glClearIndex(7.0f);
    glClearDepth(0.5);
    glClearStencil(9);
    glClearAccum(-0.5f, 0.25f, 0.5f, 1.0f);
    glDrawBuffer(GL_FRONT);
    glReadBuffer(GL_FRONT);

    glPixelStorei(GL_UNPACK_SWAP_BYTES, GL_TRUE);
    glPixelStorei(GL_UNPACK_LSB_FIRST, GL_TRUE);
    glPixelStorei(GL_UNPACK_IMAGE_HEIGHT, 8);
    glPixelStorei(GL_UNPACK_SKIP_IMAGES, 1);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 17);
    glPixelStorei(GL_UNPACK_SKIP_ROWS, 2);
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, 3);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 2);
    glPixelStorei(GL_PACK_SWAP_BYTES, GL_TRUE);
    glPixelStorei(GL_PACK_LSB_FIRST, GL_TRUE);
    glPixelStorei(GL_PACK_IMAGE_HEIGHT, 5);
    glPixelStorei(GL_PACK_SKIP_IMAGES, 2);
    glPixelStorei(GL_PACK_ROW_LENGTH, 33);
    glPixelStorei(GL_PACK_SKIP_ROWS, 4);
    glPixelStorei(GL_PACK_SKIP_PIXELS, 5);
    glPixelStorei(GL_PACK_ALIGNMENT, 8);
    glPixelTransferi(GL_MAP_COLOR, GL_TRUE);
    glPixelTransferi(GL_MAP_STENCIL, GL_TRUE);
    glPixelTransferi(GL_INDEX_SHIFT, -2);
    glPixelTransferi(GL_INDEX_OFFSET, 5);
    glPixelTransferf(GL_RED_SCALE, 0.5f);
    glPixelTransferf(GL_GREEN_SCALE, 2.0f);
    glPixelTransferf(GL_BLUE_SCALE, 1.5f);
    glPixelTransferf(GL_ALPHA_SCALE, 0.25f);
    glPixelTransferf(GL_DEPTH_SCALE, 3.0f);
    glPixelTransferf(GL_RED_BIAS, 0.125f);
    glPixelTransferf(GL_GREEN_BIAS, -0.25f);
    glPixelTransferf(GL_BLUE_BIAS, 0.5f);
    glPixelTransferf(GL_ALPHA_BIAS, 1.0f);
    glPixelTransferf(GL_DEPTH_BIAS, -0.5f);
    glPixelZoom(2.0f, -1.5f);
    GLfloat mapR[4] = {0.0f, 0.25f, 0.5f, 1.0f};
    GLuint mapI[8] = {7, 6, 5, 4, 3, 2, 1, 0};
    GLushort mapS[2] = {3, 1};
    glPixelMapfv(GL_PIXEL_MAP_R_TO_R, 4, mapR);
    glPixelMapfv(GL_PIXEL_MAP_I_TO_A, 4, mapR);
    glPixelMapuiv(GL_PIXEL_MAP_I_TO_I, 8, mapI);
    glPixelMapusv(GL_PIXEL_MAP_S_TO_S, 2, mapS);

    /* Evaluator maps are server state of unit 0 only: INVALID_OPERATION on another unit. */
    GLfloat ctrl1[3 * 3] = {0, 0, 0, 1, 2, 0, 2, 0, 1};
    glMap1f(GL_MAP1_VERTEX_3, 0.5f, 2.0f, 3, 3, ctrl1);
    oracleReportError("map1-on-unit2");
    glActiveTexture(GL_TEXTURE0);
    glMap1f(GL_MAP1_VERTEX_3, 0.5f, 2.0f, 3, 3, ctrl1);
    glEnable(GL_MAP1_VERTEX_3);
    GLfloat ctrl2[2 * 2 * 4] = {0, 0, 0, 1, 1, 0, 0, 1, 0, 1, 0, 1, 1, 1, 1, 0.5f};
    glMap2f(GL_MAP2_COLOR_4, 0.0f, 1.0f, 4, 2, -1.0f, 1.0f, 8, 2, ctrl2);
    glEnable(GL_MAP2_COLOR_4);
    glMapGrid1f(7, 0.5f, 1.5f);
    glMapGrid2f(3, 0.0f, 1.0f, 5, -1.0f, 0.25f);
    glEnable(GL_AUTO_NORMAL);
    glActiveTexture(GL_TEXTURE2);

    glHint(GL_PERSPECTIVE_CORRECTION_HINT, GL_NICEST);
    glHint(GL_POINT_SMOOTH_HINT, GL_FASTEST);
    glHint(GL_LINE_SMOOTH_HINT, GL_NICEST);
    glHint(GL_POLYGON_SMOOTH_HINT, GL_FASTEST);
    glHint(GL_FOG_HINT, GL_NICEST);
    glHint(GL_GENERATE_MIPMAP_HINT, GL_NICEST);
    glHint(GL_TEXTURE_COMPRESSION_HINT, GL_FASTEST);

    glVertexPointer(3, GL_FLOAT, 16, gArrays);
    glEnableClientState(GL_VERTEX_ARRAY);
    glNormalPointer(GL_BYTE, 3, gArrays + 8);
    glColorPointer(3, GL_UNSIGNED_SHORT, 0, gArrays + 12);
    glEnableClientState(GL_COLOR_ARRAY);
    glSecondaryColorPointer(3, GL_UNSIGNED_BYTE, 4, gArrays + 16);
    glIndexPointer(GL_SHORT, 6, gArrays + 24);
    glEdgeFlagPointer(5, gArrays + 28);
    glEnableClientState(GL_EDGE_FLAG_ARRAY);
    glFogCoordPointer(GL_DOUBLE, 24, gArrays + 32);
    GLuint buffers[2];
    glGenBuffers(2, buffers);
    glBindBuffer(GL_ARRAY_BUFFER, buffers[0]);
    glBufferData(GL_ARRAY_BUFFER, 64, NULL, GL_STATIC_DRAW);
    glNormalPointer(GL_SHORT, 0, (const void *)8);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, buffers[1]);

    glListBase(40);
    glSelectBuffer(64, gSelect);
    glFeedbackBuffer(64, GL_3D_COLOR_TEXTURE, gFeedback);
    glPushAttrib(GL_FOG_BIT);
    glPushClientAttrib(GL_CLIENT_PIXEL_STORE_BIT);
}

void draw(void)
{
    /* The picture comes first, so that the dumped state need not be undone for drawing. */
    glClearColor(0.3f, 0.2f, 0.1f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glBegin(GL_TRIANGLES);
    glColor3f(0.2f, 0.9f, 0.4f);
    glVertex2f(-0.9f, -0.8f);
    glColor3f(0.9f, 0.2f, 0.4f);
    glVertex2f(0.8f, -0.5f);
    glColor3f(0.2f, 0.3f, 0.9f);
    glVertex2f(0.1f, 0.85f);
    glEnd();
    glFlush();

    changeTextures();
    changeUnits();
    changeLighting();
    changeEverythingElse();
    glActiveTexture(GL_TEXTURE0);
    stateAll("changed", gArrays);
    stateTexture("changed", GL_TEXTURE_1D, "tex1d", GL_TEXTURE_1D, 2, 0);
    stateTexture("changed", GL_TEXTURE_2D, "tex2d", GL_TEXTURE_2D, 3, 0);
    stateTexture("changed", GL_TEXTURE_3D, "tex3d", GL_TEXTURE_3D, 1, 0);
    stateTexture("changed", GL_TEXTURE_CUBE_MAP, "cube", GL_TEXTURE_CUBE_MAP_NEGATIVE_Z, 1, 0);
    glActiveTexture(GL_TEXTURE2);
    statePname("changed-unit2", "GL_ACTIVE_TEXTURE", GL_ACTIVE_TEXTURE, 1, kCompared);
    statePname("changed-unit2", "GL_CLIENT_ACTIVE_TEXTURE", GL_CLIENT_ACTIVE_TEXTURE, 1, kCompared);
    glActiveTexture(GL_TEXTURE0);
}
