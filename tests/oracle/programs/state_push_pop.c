/* state_push_pop.c - glPushAttrib/glPopAttrib and glPushClientAttrib/glPopClientAttrib of every
 * group bit, made visible through the state queries (state_dump.h): state A is set, the group is
 * pushed, state B is set everywhere, the group is popped, and the state tables are printed, so
 * that the popped group must read A and every other group B, value by value as on Mesa.  First
 * with GL_ALL_ATTRIB_BITS / GL_CLIENT_ALL_ATTRIB_BITS (the whole dump, per-light, material,
 * texture-unit and texgen state included), then one bit at a time.  The picture is drawn with
 * state A after the last round trip. */
#include "state_dump.h"

static GLubyte gTexels[4 * 4 * 4];
static GLfloat gArrays[64];
static GLuint gTex[2];
/* Mesa 22's glPopAttrib(GL_ENABLE_BIT) leaves the light enables as they are (glint restores
 * them: section 6.1.14 lists LIGHTi among ENABLE_BIT's enables), so LIGHT3 is toggled only in
 * the other round trips; GL_LIGHTING_BIT, which also holds them, restores them on both. */
static int gToggleLight = 1;

static void setState(int b)
{
    float k = b ? 0.25f : 0.75f;
    glColor4f(k, 1.0f - k, 0.5f, 1.0f);
    glNormal3f(0.0f, b ? 1.0f : 0.0f, b ? 0.0f : 1.0f);
    glMultiTexCoord2f(GL_TEXTURE1, k, 2.0f * k);
    glEdgeFlag(b ? GL_FALSE : GL_TRUE);
    glRasterPos2f(k - 0.5f, 0.25f);
    glMatrixMode(b ? GL_PROJECTION : GL_MODELVIEW);
    glViewport(b ? 20 : 0, b ? 10 : 0, b ? 100 : kOracleWidth, b ? 90 : kOracleHeight);
    glDepthRange(b ? 0.25 : 0.0, b ? 0.5 : 1.0);
    if (b) {
        glEnable(GL_NORMALIZE);
        glEnable(GL_CLIP_PLANE1);
        glEnable(GL_FOG);
        glEnable(GL_LIGHTING);
        if (gToggleLight)
            glEnable(GL_LIGHT3);
        glEnable(GL_CULL_FACE);
        glEnable(GL_LINE_STIPPLE);
        glEnable(GL_POLYGON_OFFSET_FILL);
        glEnable(GL_SCISSOR_TEST);
        glEnable(GL_BLEND);
        glEnable(GL_STENCIL_TEST);
        glEnable(GL_DEPTH_TEST);
        glEnable(GL_ALPHA_TEST);
        glEnable(GL_MAP1_VERTEX_3);
        glEnable(GL_AUTO_NORMAL);
        glDisable(GL_DITHER);
    } else {
        glDisable(GL_NORMALIZE);
        glDisable(GL_CLIP_PLANE1);
        glDisable(GL_FOG);
        glDisable(GL_LIGHTING);
        if (gToggleLight)
            glDisable(GL_LIGHT3);
        glDisable(GL_CULL_FACE);
        glDisable(GL_LINE_STIPPLE);
        glDisable(GL_POLYGON_OFFSET_FILL);
        glDisable(GL_SCISSOR_TEST);
        glDisable(GL_BLEND);
        glDisable(GL_STENCIL_TEST);
        glDisable(GL_DEPTH_TEST);
        glDisable(GL_ALPHA_TEST);
        glDisable(GL_MAP1_VERTEX_3);
        glDisable(GL_AUTO_NORMAL);
        glEnable(GL_DITHER);
    }
    GLdouble plane[4] = {b ? 1.0 : 0.0, 1.0, 0.0, k};
    glClipPlane(GL_CLIP_PLANE1, plane);
    glFogi(GL_FOG_MODE, b ? GL_EXP2 : GL_LINEAR);
    glFogf(GL_FOG_DENSITY, k);
    GLfloat fogColor[4] = {k, k, 0.0f, 1.0f};
    glFogfv(GL_FOG_COLOR, fogColor);
    glShadeModel(b ? GL_FLAT : GL_SMOOTH);
    GLfloat diffuse[4] = {k, 0.5f, 1.0f - k, 1.0f};
    glLightfv(GL_LIGHT3, GL_DIFFUSE, diffuse);
    glLightf(GL_LIGHT3, GL_SPOT_CUTOFF, b ? 30.0f : 180.0f);
    glMaterialfv(GL_BACK, GL_SPECULAR, diffuse);
    glMaterialf(GL_FRONT, GL_SHININESS, b ? 10.0f : 0.0f);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, b);
    glColorMaterial(b ? GL_FRONT : GL_FRONT_AND_BACK, b ? GL_EMISSION : GL_AMBIENT_AND_DIFFUSE);
    glPointSize(b ? 4.0f : 1.0f);
    glLineWidth(b ? 3.0f : 1.0f);
    glLineStipple(b ? 2 : 1, b ? 0x0F0F : 0xFFFF);
    glCullFace(b ? GL_FRONT : GL_BACK);
    glFrontFace(b ? GL_CW : GL_CCW);
    glPolygonMode(GL_BACK, b ? GL_LINE : GL_FILL);
    glPolygonOffset(b ? 2.0f : 0.0f, b ? 1.0f : 0.0f);
    GLubyte stipple[128];
    for (int i = 0; i < 128; ++i)
        stipple[i] = b ? (GLubyte)(i * 7) : 0xFF;
    glPolygonStipple(stipple);
    glActiveTexture(GL_TEXTURE1);
    glBindTexture(GL_TEXTURE_2D, gTex[b]);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, b ? GL_NEAREST : GL_LINEAR);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, b ? GL_DECAL : GL_MODULATE);
    glTexGeni(GL_T, GL_TEXTURE_GEN_MODE, b ? GL_SPHERE_MAP : GL_EYE_LINEAR);
    if (b)
        glEnable(GL_TEXTURE_GEN_T);
    else
        glDisable(GL_TEXTURE_GEN_T);
    glActiveTexture(b ? GL_TEXTURE0 : GL_TEXTURE1);
    glScissor(b ? 5 : 0, b ? 6 : 0, b ? 70 : kOracleWidth, b ? 60 : kOracleHeight);
    glAlphaFunc(b ? GL_GREATER : GL_ALWAYS, b ? 0.25f : 0.0f);
    glStencilFunc(b ? GL_EQUAL : GL_ALWAYS, b ? 2 : 0, b ? 0x0F : 0xFF);
    glStencilOp(b ? GL_INCR : GL_KEEP, b ? GL_DECR : GL_KEEP, b ? GL_REPLACE : GL_KEEP);
    glDepthFunc(b ? GL_GREATER : GL_LESS);
    glBlendFunc(b ? GL_ONE : GL_SRC_ALPHA, b ? GL_ONE : GL_ONE_MINUS_SRC_ALPHA);
    glBlendEquation(b ? GL_FUNC_SUBTRACT : GL_FUNC_ADD);
    glLogicOp(b ? GL_NAND : GL_COPY);
    glColorMask(GL_TRUE, b ? GL_FALSE : GL_TRUE, GL_TRUE, GL_TRUE);
    glDepthMask(b ? GL_FALSE : GL_TRUE);
    glStencilMask(b ? 0x33 : 0xFF);
    glClearColor(k, 0.0f, 1.0f - k, 1.0f);
    glClearDepth(b ? 0.25 : 1.0);
    glClearStencil(b ? 5 : 0);
    glClearAccum(k, k, k, k);
    glPixelTransferf(GL_RED_SCALE, b ? 2.0f : 1.0f);
    glPixelTransferi(GL_INDEX_SHIFT, b ? 3 : 0);
    glPixelZoom(b ? 2.0f : 1.0f, 1.0f);
    glReadBuffer(b ? GL_BACK : GL_FRONT);
    GLfloat map[2] = {k, 1.0f};
    glPixelMapfv(GL_PIXEL_MAP_G_TO_G, 2, map);
    GLfloat ctrl[6] = {0, 0, 0, k, 1, 0};
    glMap1f(GL_MAP1_VERTEX_3, 0.0f, b ? 2.0f : 1.0f, 3, 2, ctrl);
    glMapGrid1f(b ? 9 : 1, 0.0f, 1.0f);
    glHint(GL_FOG_HINT, b ? GL_NICEST : GL_DONT_CARE);
    glHint(GL_PERSPECTIVE_CORRECTION_HINT, b ? GL_FASTEST : GL_DONT_CARE);
    glListBase(b ? 7 : 0);
    /* client state */
    glPixelStorei(GL_UNPACK_ALIGNMENT, b ? 1 : 4);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, b ? 12 : 0);
    glPixelStorei(GL_PACK_SKIP_PIXELS, b ? 2 : 0);
    glPixelStorei(GL_PACK_SWAP_BYTES, b);
    glVertexPointer(b ? 2 : 3, GL_FLOAT, b ? 8 : 0, gArrays + (b ? 4 : 0));
    glColorPointer(4, b ? GL_UNSIGNED_BYTE : GL_FLOAT, 0, gArrays + (b ? 8 : 0));
    glClientActiveTexture(b ? GL_TEXTURE3 : GL_TEXTURE0);
    glTexCoordPointer(b ? 1 : 4, GL_FLOAT, 0, gArrays + 12);
    if (b) {
        glEnableClientState(GL_VERTEX_ARRAY);
        glEnableClientState(GL_TEXTURE_COORD_ARRAY);
        glDisableClientState(GL_COLOR_ARRAY);
    } else {
        glDisableClientState(GL_VERTEX_ARRAY);
        glDisableClientState(GL_TEXTURE_COORD_ARRAY);
        glEnableClientState(GL_COLOR_ARRAY);
    }
}

typedef struct {
    const char *name;
    GLbitfield bit;
} Group;

#define G(name) {#name, name}
static const Group kGroups[] = {
    G(GL_CURRENT_BIT), G(GL_POINT_BIT), G(GL_LINE_BIT), G(GL_POLYGON_BIT), G(GL_POLYGON_STIPPLE_BIT),
    G(GL_PIXEL_MODE_BIT), G(GL_LIGHTING_BIT), G(GL_FOG_BIT), G(GL_DEPTH_BUFFER_BIT), G(GL_ACCUM_BUFFER_BIT),
    G(GL_STENCIL_BUFFER_BIT), G(GL_VIEWPORT_BIT), G(GL_TRANSFORM_BIT), G(GL_ENABLE_BIT), G(GL_COLOR_BUFFER_BIT),
    G(GL_HINT_BIT), G(GL_EVAL_BIT), G(GL_LIST_BIT), G(GL_TEXTURE_BIT), G(GL_SCISSOR_BIT),
};
static const Group kClientGroups[] = {G(GL_CLIENT_PIXEL_STORE_BIT), G(GL_CLIENT_VERTEX_ARRAY_BIT)};
#undef G

void draw(void)
{
    for (unsigned i = 0; i < sizeof gTexels; ++i)
        gTexels[i] = (GLubyte)(i * 29u);
    glGenTextures(2, gTex);
    for (int t = 0; t < 2; ++t) {
        glBindTexture(GL_TEXTURE_2D, gTex[t]);
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, gTexels);
    }

    setState(0);
    glPushAttrib(GL_ALL_ATTRIB_BITS);
    glPushClientAttrib(GL_CLIENT_ALL_ATTRIB_BITS);
    setState(1);
    glPopClientAttrib();
    glPopAttrib();
    stateAll("all", gArrays);

    char tag[64];
    for (unsigned g = 0; g < sizeof kGroups / sizeof kGroups[0]; ++g) {
        gToggleLight = kGroups[g].bit != GL_ENABLE_BIT;
        setState(0);
        glPushAttrib(kGroups[g].bit);
        setState(1);
        glPopAttrib();
        snprintf(tag, sizeof tag, "%s", kGroups[g].name);
        stateTable(tag, kStatePnames, sizeof kStatePnames / sizeof kStatePnames[0]);
        stateEnables(tag);
        stateStipple(tag);
    }
    gToggleLight = 1;
    for (unsigned g = 0; g < sizeof kClientGroups / sizeof kClientGroups[0]; ++g) {
        setState(0);
        glPushClientAttrib(kClientGroups[g].bit);
        setState(1);
        glPopClientAttrib();
        snprintf(tag, sizeof tag, "%s", kClientGroups[g].name);
        stateTable(tag, kStatePnames, sizeof kStatePnames / sizeof kStatePnames[0]);
        statePointers(tag, gArrays);
    }

    setState(0);
    glPixelStorei(GL_PACK_SKIP_PIXELS, 0);
    glDisableClientState(GL_COLOR_ARRAY);
    glMatrixMode(GL_MODELVIEW);
    glClearColor(0.1f, 0.1f, 0.2f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glBegin(GL_TRIANGLES);
    glColor3f(0.9f, 0.6f, 0.1f);
    glVertex2f(-0.85f, -0.75f);
    glColor3f(0.1f, 0.8f, 0.6f);
    glVertex2f(0.8f, -0.6f);
    glColor3f(0.7f, 0.2f, 0.9f);
    glVertex2f(-0.1f, 0.8f);
    glEnd();
}
