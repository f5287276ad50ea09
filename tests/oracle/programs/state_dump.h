/* state_dump.h - prints GL 1.5 state (the chapter 6 state tables) through every query form, for
 * the state_* oracle programs.
 *
 * Each pname is read with glGetIntegerv, glGetFloatv, glGetDoublev and glGetBooleanv and printed
 * on one stdout line ("<tag> <NAME> i=.. f=.. d=.. b=..", plus "err=0x...." when the query raised
 * an error), so oracle_compare compares glint's answers with Mesa's value by value.  Floats are
 * printed with 5 significant digits: the values are ones the program set (or the spec's defaults),
 * so only the conversions of section 6.1.2 can make them differ.  The per-object queries
 * (glGetLight, glGetMaterial, glGetTexEnv, glGetTexGen, glGetTexParameter,
 * glGetTexLevelParameter, glGetPixelMap, glGetClipPlane, glGetMap, glGetPolygonStipple,
 * glGetPointerv) and glIsEnabled of every enable follow the same pattern.
 * Included by: state_get_default.c, state_get_changed.c, state_push_pop.c.
 */
#ifndef STATE_DUMP_H
#define STATE_DUMP_H

#include "oracle.h"

#include <stdint.h>

/* How a pname's answers are printed. */
enum {
    kCompared = 0,
    /* Matrices: glGetIntegerv is not printed.  Section 6.1.2 rounds matrix entries to the nearest
     * integer (glint does); Mesa converts them like colours (1.0 -> 2147483647). */
    kMatrix = 1,
    /* Printed to stderr only, not compared: implementation limits where glint and Mesa differ
     * legitimately (or Mesa's own drivers do: GL_SUBPIXEL_BITS is 8 on llvmpipe, 4 on
     * softpipe; glint's is 8), and the imaging subset's colour matrix, which glint implements and Mesa 22
     * rejects with INVALID_ENUM (both are allowed: the subset is optional, section 3.6.2). */
    kInformational = 2,
};

typedef struct {
    const char *name;
    GLenum pname;
    int count;
    int how;
} StatePname;

#define P(name, n) {#name, name, n, kCompared}
#define PM(name, n) {#name, name, n, kMatrix}
#define PI(name, n) {#name, name, n, kInformational}

/* Server and client state of the GL 1.5 state tables 6.5-6.30, implementation limits excluded
 * (they are in kLimitPnames). */
static const StatePname kStatePnames[] = {
    /* 6.5 current values */
    P(GL_CURRENT_COLOR, 4), P(GL_CURRENT_SECONDARY_COLOR, 4), P(GL_CURRENT_INDEX, 1),
    P(GL_CURRENT_TEXTURE_COORDS, 4), P(GL_CURRENT_NORMAL, 3), P(GL_CURRENT_FOG_COORDINATE, 1),
    P(GL_CURRENT_RASTER_POSITION, 4), P(GL_CURRENT_RASTER_DISTANCE, 1), P(GL_CURRENT_RASTER_COLOR, 4),
    P(GL_CURRENT_RASTER_INDEX, 1), P(GL_CURRENT_RASTER_TEXTURE_COORDS, 4),
    P(GL_CURRENT_RASTER_POSITION_VALID, 1), P(GL_EDGE_FLAG, 1),
    /* 6.6-6.8 vertex arrays and buffer objects */
    P(GL_CLIENT_ACTIVE_TEXTURE, 1), P(GL_VERTEX_ARRAY, 1), P(GL_VERTEX_ARRAY_SIZE, 1),
    P(GL_VERTEX_ARRAY_TYPE, 1), P(GL_VERTEX_ARRAY_STRIDE, 1), P(GL_NORMAL_ARRAY, 1),
    P(GL_NORMAL_ARRAY_TYPE, 1), P(GL_NORMAL_ARRAY_STRIDE, 1), P(GL_FOG_COORDINATE_ARRAY, 1),
    P(GL_FOG_COORDINATE_ARRAY_TYPE, 1), P(GL_FOG_COORDINATE_ARRAY_STRIDE, 1), P(GL_COLOR_ARRAY, 1),
    P(GL_COLOR_ARRAY_SIZE, 1), P(GL_COLOR_ARRAY_TYPE, 1), P(GL_COLOR_ARRAY_STRIDE, 1),
    P(GL_SECONDARY_COLOR_ARRAY, 1), P(GL_SECONDARY_COLOR_ARRAY_SIZE, 1),
    P(GL_SECONDARY_COLOR_ARRAY_TYPE, 1), P(GL_SECONDARY_COLOR_ARRAY_STRIDE, 1), P(GL_INDEX_ARRAY, 1),
    P(GL_INDEX_ARRAY_TYPE, 1), P(GL_INDEX_ARRAY_STRIDE, 1), P(GL_TEXTURE_COORD_ARRAY, 1),
    P(GL_TEXTURE_COORD_ARRAY_SIZE, 1), P(GL_TEXTURE_COORD_ARRAY_TYPE, 1),
    P(GL_TEXTURE_COORD_ARRAY_STRIDE, 1), P(GL_EDGE_FLAG_ARRAY, 1), P(GL_EDGE_FLAG_ARRAY_STRIDE, 1),
    P(GL_ARRAY_BUFFER_BINDING, 1), P(GL_VERTEX_ARRAY_BUFFER_BINDING, 1),
    P(GL_NORMAL_ARRAY_BUFFER_BINDING, 1), P(GL_COLOR_ARRAY_BUFFER_BINDING, 1),
    P(GL_INDEX_ARRAY_BUFFER_BINDING, 1), P(GL_TEXTURE_COORD_ARRAY_BUFFER_BINDING, 1),
    P(GL_EDGE_FLAG_ARRAY_BUFFER_BINDING, 1), P(GL_SECONDARY_COLOR_ARRAY_BUFFER_BINDING, 1),
    P(GL_FOG_COORDINATE_ARRAY_BUFFER_BINDING, 1), P(GL_ELEMENT_ARRAY_BUFFER_BINDING, 1),
    /* 6.9 transformation */
    PI(GL_COLOR_MATRIX, 16), PM(GL_MODELVIEW_MATRIX, 16), PM(GL_PROJECTION_MATRIX, 16),
    PM(GL_TEXTURE_MATRIX, 16), PI(GL_TRANSPOSE_COLOR_MATRIX, 16), PM(GL_TRANSPOSE_MODELVIEW_MATRIX, 16),
    PM(GL_TRANSPOSE_PROJECTION_MATRIX, 16), PM(GL_TRANSPOSE_TEXTURE_MATRIX, 16), P(GL_VIEWPORT, 4),
    P(GL_DEPTH_RANGE, 2), PI(GL_COLOR_MATRIX_STACK_DEPTH, 1), P(GL_MODELVIEW_STACK_DEPTH, 1),
    P(GL_PROJECTION_STACK_DEPTH, 1), P(GL_TEXTURE_STACK_DEPTH, 1), P(GL_MATRIX_MODE, 1),
    P(GL_NORMALIZE, 1), P(GL_RESCALE_NORMAL, 1),
    /* 6.10 colouring */
    P(GL_FOG_COLOR, 4), P(GL_FOG_INDEX, 1), P(GL_FOG_DENSITY, 1), P(GL_FOG_START, 1), P(GL_FOG_END, 1),
    P(GL_FOG_MODE, 1), P(GL_FOG, 1), P(GL_FOG_COORDINATE_SOURCE, 1), P(GL_COLOR_SUM, 1),
    P(GL_SHADE_MODEL, 1),
    /* 6.11-6.12 lighting (per-light and material state below) */
    P(GL_LIGHTING, 1), P(GL_COLOR_MATERIAL, 1), P(GL_COLOR_MATERIAL_PARAMETER, 1),
    P(GL_COLOR_MATERIAL_FACE, 1), P(GL_LIGHT_MODEL_AMBIENT, 4), P(GL_LIGHT_MODEL_LOCAL_VIEWER, 1),
    P(GL_LIGHT_MODEL_TWO_SIDE, 1), P(GL_LIGHT_MODEL_COLOR_CONTROL, 1),
    /* 6.13 rasterization */
    P(GL_POINT_SIZE, 1), P(GL_POINT_SMOOTH, 1), P(GL_POINT_SIZE_MIN, 1), PI(GL_POINT_SIZE_MAX, 1),
    P(GL_POINT_FADE_THRESHOLD_SIZE, 1), P(GL_POINT_DISTANCE_ATTENUATION, 3), P(GL_LINE_WIDTH, 1),
    P(GL_LINE_SMOOTH, 1), P(GL_LINE_STIPPLE_PATTERN, 1), P(GL_LINE_STIPPLE_REPEAT, 1),
    P(GL_LINE_STIPPLE, 1), P(GL_CULL_FACE, 1), P(GL_CULL_FACE_MODE, 1), P(GL_FRONT_FACE, 1),
    P(GL_POLYGON_SMOOTH, 1), P(GL_POLYGON_MODE, 2), P(GL_POLYGON_OFFSET_FACTOR, 1),
    P(GL_POLYGON_OFFSET_UNITS, 1), P(GL_POLYGON_OFFSET_POINT, 1), P(GL_POLYGON_OFFSET_LINE, 1),
    P(GL_POLYGON_OFFSET_FILL, 1), P(GL_POLYGON_STIPPLE, 1),
    /* 6.14 multisampling */
    P(GL_MULTISAMPLE, 1), P(GL_SAMPLE_ALPHA_TO_COVERAGE, 1), P(GL_SAMPLE_ALPHA_TO_ONE, 1),
    P(GL_SAMPLE_COVERAGE, 1), P(GL_SAMPLE_COVERAGE_VALUE, 1), P(GL_SAMPLE_COVERAGE_INVERT, 1),
    /* 6.15 texture enables and bindings of the active unit, 6.18 environment selectors */
    P(GL_TEXTURE_1D, 1), P(GL_TEXTURE_2D, 1), P(GL_TEXTURE_3D, 1), P(GL_TEXTURE_CUBE_MAP, 1),
    P(GL_TEXTURE_BINDING_1D, 1), P(GL_TEXTURE_BINDING_2D, 1), P(GL_TEXTURE_BINDING_3D, 1),
    P(GL_TEXTURE_BINDING_CUBE_MAP, 1), P(GL_ACTIVE_TEXTURE, 1), P(GL_TEXTURE_GEN_S, 1),
    P(GL_TEXTURE_GEN_T, 1), P(GL_TEXTURE_GEN_R, 1), P(GL_TEXTURE_GEN_Q, 1),
    /* 6.19 pixel operations */
    P(GL_SCISSOR_TEST, 1), P(GL_SCISSOR_BOX, 4), P(GL_ALPHA_TEST, 1), P(GL_ALPHA_TEST_FUNC, 1),
    P(GL_ALPHA_TEST_REF, 1), P(GL_STENCIL_TEST, 1), P(GL_STENCIL_FUNC, 1),
    P(GL_STENCIL_VALUE_MASK, 1), P(GL_STENCIL_REF, 1), P(GL_STENCIL_FAIL, 1),
    P(GL_STENCIL_PASS_DEPTH_FAIL, 1), P(GL_STENCIL_PASS_DEPTH_PASS, 1), P(GL_DEPTH_TEST, 1),
    P(GL_DEPTH_FUNC, 1), P(GL_BLEND, 1), P(GL_BLEND_SRC_RGB, 1), P(GL_BLEND_SRC_ALPHA, 1),
    P(GL_BLEND_DST_RGB, 1), P(GL_BLEND_DST_ALPHA, 1), P(GL_BLEND_SRC, 1), P(GL_BLEND_DST, 1),
    P(GL_BLEND_EQUATION, 1), P(GL_BLEND_EQUATION_ALPHA, 1), P(GL_BLEND_COLOR, 4), P(GL_DITHER, 1),
    P(GL_INDEX_LOGIC_OP, 1), P(GL_COLOR_LOGIC_OP, 1), P(GL_LOGIC_OP_MODE, 1),
    /* 6.20 framebuffer control */
    P(GL_DRAW_BUFFER, 1), P(GL_INDEX_WRITEMASK, 1), P(GL_COLOR_WRITEMASK, 4), P(GL_DEPTH_WRITEMASK, 1),
    P(GL_STENCIL_WRITEMASK, 1), P(GL_COLOR_CLEAR_VALUE, 4), P(GL_INDEX_CLEAR_VALUE, 1),
    P(GL_DEPTH_CLEAR_VALUE, 1), P(GL_STENCIL_CLEAR_VALUE, 1), P(GL_ACCUM_CLEAR_VALUE, 4),
    /* 6.21 pixel store */
    P(GL_UNPACK_SWAP_BYTES, 1), P(GL_UNPACK_LSB_FIRST, 1), P(GL_UNPACK_IMAGE_HEIGHT, 1),
    P(GL_UNPACK_SKIP_IMAGES, 1), P(GL_UNPACK_ROW_LENGTH, 1), P(GL_UNPACK_SKIP_ROWS, 1),
    P(GL_UNPACK_SKIP_PIXELS, 1), P(GL_UNPACK_ALIGNMENT, 1), P(GL_PACK_SWAP_BYTES, 1),
    P(GL_PACK_LSB_FIRST, 1), P(GL_PACK_IMAGE_HEIGHT, 1), P(GL_PACK_SKIP_IMAGES, 1),
    P(GL_PACK_ROW_LENGTH, 1), P(GL_PACK_SKIP_ROWS, 1), P(GL_PACK_SKIP_PIXELS, 1),
    P(GL_PACK_ALIGNMENT, 1),
    /* 6.22-6.23 pixel transfer, zoom, pixel map sizes, read buffer */
    P(GL_MAP_COLOR, 1), P(GL_MAP_STENCIL, 1), P(GL_INDEX_SHIFT, 1), P(GL_INDEX_OFFSET, 1),
    P(GL_RED_SCALE, 1), P(GL_GREEN_SCALE, 1), P(GL_BLUE_SCALE, 1), P(GL_ALPHA_SCALE, 1),
    P(GL_DEPTH_SCALE, 1), P(GL_RED_BIAS, 1), P(GL_GREEN_BIAS, 1), P(GL_BLUE_BIAS, 1),
    P(GL_ALPHA_BIAS, 1), P(GL_DEPTH_BIAS, 1), PI(GL_POST_COLOR_MATRIX_RED_SCALE, 1),
    PI(GL_POST_COLOR_MATRIX_GREEN_SCALE, 1), PI(GL_POST_COLOR_MATRIX_BLUE_SCALE, 1),
    PI(GL_POST_COLOR_MATRIX_ALPHA_SCALE, 1), PI(GL_POST_COLOR_MATRIX_RED_BIAS, 1),
    PI(GL_POST_COLOR_MATRIX_GREEN_BIAS, 1), PI(GL_POST_COLOR_MATRIX_BLUE_BIAS, 1),
    PI(GL_POST_COLOR_MATRIX_ALPHA_BIAS, 1), P(GL_ZOOM_X, 1), P(GL_ZOOM_Y, 1),
    P(GL_PIXEL_MAP_I_TO_I_SIZE, 1), P(GL_PIXEL_MAP_S_TO_S_SIZE, 1), P(GL_PIXEL_MAP_I_TO_R_SIZE, 1),
    P(GL_PIXEL_MAP_I_TO_G_SIZE, 1), P(GL_PIXEL_MAP_I_TO_B_SIZE, 1), P(GL_PIXEL_MAP_I_TO_A_SIZE, 1),
    P(GL_PIXEL_MAP_R_TO_R_SIZE, 1), P(GL_PIXEL_MAP_G_TO_G_SIZE, 1), P(GL_PIXEL_MAP_B_TO_B_SIZE, 1),
    P(GL_PIXEL_MAP_A_TO_A_SIZE, 1), P(GL_READ_BUFFER, 1),
    /* 6.24 evaluators (maps below) */
    P(GL_MAP1_VERTEX_3, 1), P(GL_MAP1_VERTEX_4, 1), P(GL_MAP1_COLOR_4, 1), P(GL_MAP1_INDEX, 1),
    P(GL_MAP1_NORMAL, 1), P(GL_MAP1_TEXTURE_COORD_1, 1), P(GL_MAP1_TEXTURE_COORD_2, 1),
    P(GL_MAP1_TEXTURE_COORD_3, 1), P(GL_MAP1_TEXTURE_COORD_4, 1), P(GL_MAP2_VERTEX_3, 1),
    P(GL_MAP2_VERTEX_4, 1), P(GL_MAP2_COLOR_4, 1), P(GL_MAP2_INDEX, 1), P(GL_MAP2_NORMAL, 1),
    P(GL_MAP2_TEXTURE_COORD_1, 1), P(GL_MAP2_TEXTURE_COORD_2, 1), P(GL_MAP2_TEXTURE_COORD_3, 1),
    P(GL_MAP2_TEXTURE_COORD_4, 1), P(GL_MAP1_GRID_DOMAIN, 2), P(GL_MAP2_GRID_DOMAIN, 4),
    P(GL_MAP1_GRID_SEGMENTS, 1), P(GL_MAP2_GRID_SEGMENTS, 2), P(GL_AUTO_NORMAL, 1),
    /* 6.26 hints */
    P(GL_PERSPECTIVE_CORRECTION_HINT, 1), P(GL_POINT_SMOOTH_HINT, 1), P(GL_LINE_SMOOTH_HINT, 1),
    P(GL_POLYGON_SMOOTH_HINT, 1), P(GL_FOG_HINT, 1), P(GL_GENERATE_MIPMAP_HINT, 1),
    P(GL_TEXTURE_COMPRESSION_HINT, 1),
    /* 6.30 miscellaneous */
    P(GL_LIST_BASE, 1), P(GL_LIST_INDEX, 1), P(GL_LIST_MODE, 1), P(GL_ATTRIB_STACK_DEPTH, 1),
    P(GL_CLIENT_ATTRIB_STACK_DEPTH, 1), P(GL_NAME_STACK_DEPTH, 1), P(GL_RENDER_MODE, 1),
    P(GL_SELECTION_BUFFER_SIZE, 1), P(GL_FEEDBACK_BUFFER_SIZE, 1), P(GL_FEEDBACK_BUFFER_TYPE, 1),
    /* EXT_framebuffer_object */
    P(GL_FRAMEBUFFER_BINDING_EXT, 1), P(GL_RENDERBUFFER_BINDING_EXT, 1),
};

/* Implementation-dependent values (tables 6.27-6.29) and framebuffer depths. */
static const StatePname kLimitPnames[] = {
    P(GL_MAX_LIGHTS, 1), PI(GL_MAX_CLIP_PLANES, 1), PI(GL_MAX_COLOR_MATRIX_STACK_DEPTH, 1),
    P(GL_MAX_MODELVIEW_STACK_DEPTH, 1), P(GL_MAX_PROJECTION_STACK_DEPTH, 1),
    P(GL_MAX_TEXTURE_STACK_DEPTH, 1), PI(GL_SUBPIXEL_BITS, 1), PI(GL_MAX_3D_TEXTURE_SIZE, 1),
    PI(GL_MAX_TEXTURE_SIZE, 1), P(GL_MAX_TEXTURE_LOD_BIAS, 1), PI(GL_MAX_CUBE_MAP_TEXTURE_SIZE, 1),
    P(GL_MAX_PIXEL_MAP_TABLE, 1), P(GL_MAX_NAME_STACK_DEPTH, 1), P(GL_MAX_LIST_NESTING, 1),
    P(GL_MAX_EVAL_ORDER, 1), P(GL_MAX_VIEWPORT_DIMS, 2), P(GL_MAX_ATTRIB_STACK_DEPTH, 1),
    P(GL_MAX_CLIENT_ATTRIB_STACK_DEPTH, 1), P(GL_AUX_BUFFERS, 1), P(GL_RGBA_MODE, 1),
    P(GL_INDEX_MODE, 1), P(GL_DOUBLEBUFFER, 1), P(GL_STEREO, 1), PI(GL_ALIASED_POINT_SIZE_RANGE, 2),
    PI(GL_SMOOTH_POINT_SIZE_RANGE, 2), PI(GL_SMOOTH_POINT_SIZE_GRANULARITY, 1),
    PI(GL_ALIASED_LINE_WIDTH_RANGE, 2), PI(GL_SMOOTH_LINE_WIDTH_RANGE, 2),
    PI(GL_SMOOTH_LINE_WIDTH_GRANULARITY, 1), P(GL_MAX_ELEMENTS_INDICES, 1),
    P(GL_MAX_ELEMENTS_VERTICES, 1), P(GL_MAX_TEXTURE_UNITS, 1), P(GL_SAMPLE_BUFFERS, 1),
    P(GL_SAMPLES, 1), PI(GL_NUM_COMPRESSED_TEXTURE_FORMATS, 1), P(GL_RED_BITS, 1),
    P(GL_GREEN_BITS, 1), P(GL_BLUE_BITS, 1), P(GL_ALPHA_BITS, 1), P(GL_INDEX_BITS, 1),
    P(GL_DEPTH_BITS, 1), P(GL_STENCIL_BITS, 1), P(GL_ACCUM_RED_BITS, 1), P(GL_ACCUM_GREEN_BITS, 1),
    P(GL_ACCUM_BLUE_BITS, 1), P(GL_ACCUM_ALPHA_BITS, 1), P(GL_MAX_COLOR_ATTACHMENTS_EXT, 1), PI(GL_MAX_DRAW_BUFFERS_ARB, 1),
    PI(GL_MAX_RENDERBUFFER_SIZE_EXT, 1),
};

/* Every capability of glEnable in GL 1.5 (section 6.1.1: each is also a glGet pname). */
static const StatePname kEnables[] = {
    P(GL_ALPHA_TEST, 1), P(GL_AUTO_NORMAL, 1), P(GL_BLEND, 1), P(GL_CLIP_PLANE0, 1),
    P(GL_CLIP_PLANE1, 1), P(GL_CLIP_PLANE2, 1), P(GL_CLIP_PLANE3, 1), P(GL_CLIP_PLANE4, 1),
    P(GL_CLIP_PLANE5, 1), P(GL_COLOR_LOGIC_OP, 1), P(GL_COLOR_MATERIAL, 1), P(GL_COLOR_SUM, 1),
    P(GL_COLOR_TABLE, 1), P(GL_CONVOLUTION_1D, 1), P(GL_CONVOLUTION_2D, 1), P(GL_CULL_FACE, 1),
    P(GL_DEPTH_TEST, 1), P(GL_DITHER, 1), P(GL_FOG, 1), P(GL_HISTOGRAM, 1), P(GL_INDEX_LOGIC_OP, 1),
    P(GL_LIGHT0, 1), P(GL_LIGHT1, 1), P(GL_LIGHT2, 1), P(GL_LIGHT3, 1), P(GL_LIGHT4, 1),
    P(GL_LIGHT5, 1), P(GL_LIGHT6, 1), P(GL_LIGHT7, 1), P(GL_LIGHTING, 1), P(GL_LINE_SMOOTH, 1),
    P(GL_LINE_STIPPLE, 1), P(GL_MAP1_COLOR_4, 1), P(GL_MAP1_INDEX, 1), P(GL_MAP1_NORMAL, 1),
    P(GL_MAP1_TEXTURE_COORD_1, 1), P(GL_MAP1_TEXTURE_COORD_2, 1), P(GL_MAP1_TEXTURE_COORD_3, 1),
    P(GL_MAP1_TEXTURE_COORD_4, 1), P(GL_MAP1_VERTEX_3, 1), P(GL_MAP1_VERTEX_4, 1),
    P(GL_MAP2_COLOR_4, 1), P(GL_MAP2_INDEX, 1), P(GL_MAP2_NORMAL, 1), P(GL_MAP2_TEXTURE_COORD_1, 1),
    P(GL_MAP2_TEXTURE_COORD_2, 1), P(GL_MAP2_TEXTURE_COORD_3, 1), P(GL_MAP2_TEXTURE_COORD_4, 1),
    P(GL_MAP2_VERTEX_3, 1), P(GL_MAP2_VERTEX_4, 1), P(GL_MINMAX, 1), P(GL_MULTISAMPLE, 1),
    P(GL_NORMALIZE, 1), P(GL_POINT_SMOOTH, 1), P(GL_POLYGON_OFFSET_FILL, 1),
    P(GL_POLYGON_OFFSET_LINE, 1), P(GL_POLYGON_OFFSET_POINT, 1), P(GL_POLYGON_SMOOTH, 1),
    P(GL_POLYGON_STIPPLE, 1), P(GL_POST_COLOR_MATRIX_COLOR_TABLE, 1),
    P(GL_POST_CONVOLUTION_COLOR_TABLE, 1), P(GL_RESCALE_NORMAL, 1), P(GL_SAMPLE_ALPHA_TO_COVERAGE, 1),
    P(GL_SAMPLE_ALPHA_TO_ONE, 1), P(GL_SAMPLE_COVERAGE, 1), P(GL_SCISSOR_TEST, 1),
    P(GL_SEPARABLE_2D, 1), P(GL_STENCIL_TEST, 1), P(GL_TEXTURE_1D, 1), P(GL_TEXTURE_2D, 1),
    P(GL_TEXTURE_3D, 1), P(GL_TEXTURE_CUBE_MAP, 1), P(GL_TEXTURE_GEN_Q, 1), P(GL_TEXTURE_GEN_R, 1),
    P(GL_TEXTURE_GEN_S, 1), P(GL_TEXTURE_GEN_T, 1), P(GL_VERTEX_ARRAY, 1), P(GL_NORMAL_ARRAY, 1),
    P(GL_COLOR_ARRAY, 1), P(GL_INDEX_ARRAY, 1), P(GL_TEXTURE_COORD_ARRAY, 1),
    P(GL_EDGE_FLAG_ARRAY, 1), P(GL_FOG_COORDINATE_ARRAY, 1), P(GL_SECONDARY_COLOR_ARRAY, 1),
};

static void stateFloat(double x)
{
    if (fabs(x) < 5e-6)
        x = 0.0;
    printf(" %.5g", x);
}

/* Ends a line with the pending error, if any (a query that raises one returns nothing). */
static void stateError(void)
{
    GLenum e = glGetError();
    if (e != GL_NO_ERROR)
        printf(" err=0x%04X", e);
    printf("\n");
}

static void statePname(const char *tag, const char *name, GLenum pname, int count, int how)
{
    GLint iv[32];
    GLfloat fv[32];
    GLdouble dv[32];
    GLboolean bv[32];
    for (int k = 0; k < 32; ++k) {
        iv[k] = -12345;
        fv[k] = -12345.0f;
        dv[k] = -12345.0;
        bv[k] = 77;
    }
    glGetIntegerv(pname, iv);
    glGetFloatv(pname, fv);
    glGetDoublev(pname, dv);
    glGetBooleanv(pname, bv);
    GLenum error = glGetError();
    char line[2048];
    int n = snprintf(line, sizeof line, "%s %s i=", tag, name);
    for (int k = 0; k < count && how != kMatrix; ++k)
        n += snprintf(line + n, sizeof line - (size_t)n, " %d", iv[k]);
    n += snprintf(line + n, sizeof line - (size_t)n, " f=");
    for (int k = 0; k < count; ++k)
        n += snprintf(line + n, sizeof line - (size_t)n, " %.5g", fabs(fv[k]) < 5e-6 ? 0.0 : fv[k]);
    n += snprintf(line + n, sizeof line - (size_t)n, " d=");
    for (int k = 0; k < count; ++k)
        n += snprintf(line + n, sizeof line - (size_t)n, " %.5g", fabs(dv[k]) < 5e-6 ? 0.0 : dv[k]);
    n += snprintf(line + n, sizeof line - (size_t)n, " b=");
    for (int k = 0; k < count; ++k)
        n += snprintf(line + n, sizeof line - (size_t)n, " %d", bv[k]);
    if (error != GL_NO_ERROR)
        n += snprintf(line + n, sizeof line - (size_t)n, " err=0x%04X", error);
    fprintf(how == kInformational ? stderr : stdout, "%s\n", line);
}

static void stateTable(const char *tag, const StatePname *table, int n)
{
    for (int k = 0; k < n; ++k)
        statePname(tag, table[k].name, table[k].pname, table[k].count, table[k].how);
}

static void stateEnables(const char *tag)
{
    for (unsigned k = 0; k < sizeof kEnables / sizeof kEnables[0]; ++k) {
        printf("%s enabled %s %d", tag, kEnables[k].name, glIsEnabled(kEnables[k].pname));
        stateError();
    }
}

/* glGetLightfv/iv of every parameter of every light. */
static void stateLights(const char *tag)
{
    static const StatePname params[] = {
        P(GL_AMBIENT, 4), P(GL_DIFFUSE, 4), P(GL_SPECULAR, 4), P(GL_POSITION, 4),
        P(GL_SPOT_DIRECTION, 3), P(GL_SPOT_EXPONENT, 1), P(GL_SPOT_CUTOFF, 1),
        P(GL_CONSTANT_ATTENUATION, 1), P(GL_LINEAR_ATTENUATION, 1), P(GL_QUADRATIC_ATTENUATION, 1),
    };
    for (int light = 0; light < 8; ++light)
        for (unsigned k = 0; k < sizeof params / sizeof params[0]; ++k) {
            GLfloat fv[4] = {-9, -9, -9, -9};
            GLint iv[4] = {-9, -9, -9, -9};
            glGetLightfv(GL_LIGHT0 + light, params[k].pname, fv);
            glGetLightiv(GL_LIGHT0 + light, params[k].pname, iv);
            printf("%s light%d %s f=", tag, light, params[k].name);
            for (int j = 0; j < params[k].count; ++j)
                stateFloat(fv[j]);
            printf(" i=");
            for (int j = 0; j < params[k].count; ++j)
                printf(" %d", iv[j]);
            stateError();
        }
}

static void stateMaterials(const char *tag)
{
    static const StatePname params[] = {
        P(GL_AMBIENT, 4), P(GL_DIFFUSE, 4), P(GL_SPECULAR, 4), P(GL_EMISSION, 4),
        P(GL_SHININESS, 1), P(GL_COLOR_INDEXES, 3),
    };
    static const GLenum faces[2] = {GL_FRONT, GL_BACK};
    for (int f = 0; f < 2; ++f)
        for (unsigned k = 0; k < sizeof params / sizeof params[0]; ++k) {
            GLfloat fv[4] = {-9, -9, -9, -9};
            GLint iv[4] = {-9, -9, -9, -9};
            glGetMaterialfv(faces[f], params[k].pname, fv);
            glGetMaterialiv(faces[f], params[k].pname, iv);
            printf("%s material-%s %s f=", tag, f ? "back" : "front", params[k].name);
            for (int j = 0; j < params[k].count; ++j)
                stateFloat(fv[j]);
            printf(" i=");
            for (int j = 0; j < params[k].count; ++j)
                printf(" %d", iv[j]);
            stateError();
        }
}

/* Texture environment, texgen, current texture coordinates, matrix and enables of every unit. */
static void stateTextureUnits(const char *tag)
{
    static const StatePname env[] = {
        P(GL_TEXTURE_ENV_MODE, 1), P(GL_TEXTURE_ENV_COLOR, 4), P(GL_COMBINE_RGB, 1),
        P(GL_COMBINE_ALPHA, 1), P(GL_SOURCE0_RGB, 1), P(GL_SOURCE1_RGB, 1), P(GL_SOURCE2_RGB, 1),
        P(GL_SOURCE0_ALPHA, 1), P(GL_SOURCE1_ALPHA, 1), P(GL_SOURCE2_ALPHA, 1),
        P(GL_OPERAND0_RGB, 1), P(GL_OPERAND1_RGB, 1), P(GL_OPERAND2_RGB, 1),
        P(GL_OPERAND0_ALPHA, 1), P(GL_OPERAND1_ALPHA, 1), P(GL_OPERAND2_ALPHA, 1),
        P(GL_RGB_SCALE, 1), P(GL_ALPHA_SCALE, 1),
    };
    static const StatePname gen[] = {P(GL_TEXTURE_GEN_MODE, 1), P(GL_OBJECT_PLANE, 4), P(GL_EYE_PLANE, 4)};
    static const StatePname coords[] = {P(GL_S, 1), P(GL_T, 1), P(GL_R, 1), P(GL_Q, 1)};
    static const StatePname unitState[] = {
        P(GL_TEXTURE_1D, 1), P(GL_TEXTURE_2D, 1), P(GL_TEXTURE_3D, 1), P(GL_TEXTURE_CUBE_MAP, 1),
        P(GL_TEXTURE_BINDING_1D, 1), P(GL_TEXTURE_BINDING_2D, 1), P(GL_TEXTURE_BINDING_3D, 1),
        P(GL_TEXTURE_BINDING_CUBE_MAP, 1), P(GL_TEXTURE_GEN_S, 1), P(GL_TEXTURE_GEN_T, 1),
        P(GL_TEXTURE_GEN_R, 1), P(GL_TEXTURE_GEN_Q, 1), P(GL_CURRENT_TEXTURE_COORDS, 4),
        P(GL_CURRENT_RASTER_TEXTURE_COORDS, 4), PM(GL_TEXTURE_MATRIX, 16), P(GL_TEXTURE_STACK_DEPTH, 1),
        P(GL_TEXTURE_COORD_ARRAY, 1), P(GL_TEXTURE_COORD_ARRAY_SIZE, 1),
        P(GL_TEXTURE_COORD_ARRAY_TYPE, 1), P(GL_TEXTURE_COORD_ARRAY_STRIDE, 1),
        P(GL_TEXTURE_COORD_ARRAY_BUFFER_BINDING, 1),
    };
    GLint active = 0, clientActive = 0;
    glGetIntegerv(GL_ACTIVE_TEXTURE, &active);
    glGetIntegerv(GL_CLIENT_ACTIVE_TEXTURE, &clientActive);
    char unitTag[64];
    for (int unit = 0; unit < 8; ++unit) {
        glActiveTexture(GL_TEXTURE0 + unit);
        glClientActiveTexture(GL_TEXTURE0 + unit);
        snprintf(unitTag, sizeof unitTag, "%s unit%d", tag, unit);
        stateTable(unitTag, unitState, sizeof unitState / sizeof unitState[0]);
        for (unsigned k = 0; k < sizeof env / sizeof env[0]; ++k) {
            GLfloat fv[4] = {-9, -9, -9, -9};
            GLint iv[4] = {-9, -9, -9, -9};
            glGetTexEnvfv(GL_TEXTURE_ENV, env[k].pname, fv);
            glGetTexEnviv(GL_TEXTURE_ENV, env[k].pname, iv);
            printf("%s texenv %s f=", unitTag, env[k].name);
            for (int j = 0; j < env[k].count; ++j)
                stateFloat(fv[j]);
            printf(" i=");
            for (int j = 0; j < env[k].count; ++j)
                printf(" %d", iv[j]);
            stateError();
        }
        GLfloat bias = -9;
        glGetTexEnvfv(GL_TEXTURE_FILTER_CONTROL, GL_TEXTURE_LOD_BIAS, &bias);
        printf("%s texenv GL_TEXTURE_LOD_BIAS f=", unitTag);
        stateFloat(bias);
        stateError();
        for (int c = 0; c < 4; ++c)
            for (unsigned k = 0; k < sizeof gen / sizeof gen[0]; ++k) {
                GLdouble dv[4] = {-9, -9, -9, -9};
                GLint iv[4] = {-9, -9, -9, -9};
                glGetTexGendv(coords[c].pname, gen[k].pname, dv);
                glGetTexGeniv(coords[c].pname, gen[k].pname, iv);
                printf("%s texgen-%s %s d=", unitTag, coords[c].name, gen[k].name);
                for (int j = 0; j < gen[k].count; ++j)
                    stateFloat(dv[j]);
                printf(" i=");
                for (int j = 0; j < gen[k].count; ++j)
                    printf(" %d", iv[j]);
                stateError();
            }
    }
    glActiveTexture(active);
    glClientActiveTexture(clientActive);
}

/* glGetTexParameter of the object bound to `target`, glGetTexLevelParameter of its levels. */
/* With `emptyLevels`, the level queries skip GL_TEXTURE_INTERNAL_FORMAT: of an image never
 * specified it is 1 in GL 1.5 (table 6.17, glint) and GL_RGBA in GL 3 and Mesa. */
static __attribute__((unused)) void stateTexture(const char *tag, GLenum target, const char *targetName, GLenum levelTarget, int levels,
                         int emptyLevels)
{
    static const StatePname params[] = {
        P(GL_TEXTURE_MIN_FILTER, 1), P(GL_TEXTURE_MAG_FILTER, 1), P(GL_TEXTURE_WRAP_S, 1),
        P(GL_TEXTURE_WRAP_T, 1), P(GL_TEXTURE_WRAP_R, 1), P(GL_TEXTURE_BORDER_COLOR, 4),
        P(GL_TEXTURE_MIN_LOD, 1), P(GL_TEXTURE_MAX_LOD, 1), P(GL_TEXTURE_BASE_LEVEL, 1),
        P(GL_TEXTURE_MAX_LEVEL, 1), P(GL_TEXTURE_LOD_BIAS, 1), P(GL_TEXTURE_PRIORITY, 1),
        P(GL_TEXTURE_RESIDENT, 1), P(GL_DEPTH_TEXTURE_MODE, 1), P(GL_TEXTURE_COMPARE_MODE, 1),
        P(GL_TEXTURE_COMPARE_FUNC, 1), P(GL_GENERATE_MIPMAP, 1),
    };
    static const StatePname levelParams[] = {
        P(GL_TEXTURE_WIDTH, 1), P(GL_TEXTURE_HEIGHT, 1), P(GL_TEXTURE_DEPTH, 1),
        P(GL_TEXTURE_BORDER, 1), P(GL_TEXTURE_INTERNAL_FORMAT, 1), P(GL_TEXTURE_RED_SIZE, 1),
        P(GL_TEXTURE_GREEN_SIZE, 1), P(GL_TEXTURE_BLUE_SIZE, 1), P(GL_TEXTURE_ALPHA_SIZE, 1),
        P(GL_TEXTURE_LUMINANCE_SIZE, 1), P(GL_TEXTURE_INTENSITY_SIZE, 1),
        P(GL_TEXTURE_DEPTH_SIZE, 1), P(GL_TEXTURE_COMPRESSED, 1),
    };
    for (unsigned k = 0; k < sizeof params / sizeof params[0]; ++k) {
        GLfloat fv[4] = {-9, -9, -9, -9};
        GLint iv[4] = {-9, -9, -9, -9};
        glGetTexParameterfv(target, params[k].pname, fv);
        glGetTexParameteriv(target, params[k].pname, iv);
        printf("%s %s %s f=", tag, targetName, params[k].name);
        for (int j = 0; j < params[k].count; ++j)
            stateFloat(fv[j]);
        printf(" i=");
        for (int j = 0; j < params[k].count; ++j)
            printf(" %d", iv[j]);
        stateError();
    }
    for (int level = 0; level < levels; ++level)
        for (unsigned k = 0; k < sizeof levelParams / sizeof levelParams[0]; ++k) {
            if (emptyLevels && levelParams[k].pname == GL_TEXTURE_INTERNAL_FORMAT)
                continue;
            GLfloat fv = -9;
            GLint iv = -9;
            glGetTexLevelParameterfv(levelTarget, level, levelParams[k].pname, &fv);
            glGetTexLevelParameteriv(levelTarget, level, levelParams[k].pname, &iv);
            printf("%s %s level%d %s f=", tag, targetName, level, levelParams[k].name);
            stateFloat(fv);
            printf(" i= %d", iv);
            stateError();
        }
}

/* Sizes and contents of the ten pixel maps (glGetPixelMapfv/usv; glGetPixelMapuiv is called but
 * not printed: Mesa 22 returns the float bits of I_TO_I/S_TO_S entries and truncates colour
 * entries, 0.25 -> 1073741823, where glint returns the integers and rounds, 0.25 -> 1073741824). */
static void statePixelMaps(const char *tag)
{
    static const StatePname maps[] = {
        P(GL_PIXEL_MAP_I_TO_I, 1), P(GL_PIXEL_MAP_S_TO_S, 1), P(GL_PIXEL_MAP_I_TO_R, 1),
        P(GL_PIXEL_MAP_I_TO_G, 1), P(GL_PIXEL_MAP_I_TO_B, 1), P(GL_PIXEL_MAP_I_TO_A, 1),
        P(GL_PIXEL_MAP_R_TO_R, 1), P(GL_PIXEL_MAP_G_TO_G, 1), P(GL_PIXEL_MAP_B_TO_B, 1),
        P(GL_PIXEL_MAP_A_TO_A, 1),
    };
    for (unsigned k = 0; k < sizeof maps / sizeof maps[0]; ++k) {
        GLint size = 0;
        glGetIntegerv(maps[k].pname - GL_PIXEL_MAP_I_TO_I + GL_PIXEL_MAP_I_TO_I_SIZE, &size);
        GLfloat fv[64];
        GLuint uiv[64];
        GLushort usv[64];
        if (size > 64)
            size = 64;
        glGetPixelMapfv(maps[k].pname, fv);
        glGetPixelMapuiv(maps[k].pname, uiv);
        glGetPixelMapusv(maps[k].pname, usv);
        printf("%s pixelmap %s size=%d f=", tag, maps[k].name, size);
        for (int j = 0; j < size; ++j)
            stateFloat(fv[j]);
        printf(" us=");
        for (int j = 0; j < size; ++j)
            printf(" %u", usv[j]);
        stateError();
    }
}

static void stateClipPlanes(const char *tag)
{
    for (int p = 0; p < 6; ++p) {
        GLdouble eq[4] = {-9, -9, -9, -9};
        glGetClipPlane(GL_CLIP_PLANE0 + p, eq);
        printf("%s clipplane%d", tag, p);
        for (int j = 0; j < 4; ++j)
            stateFloat(eq[j]);
        stateError();
    }
}

/* glGetMap ORDER / DOMAIN of every map (COEFF of the enabled ones). */
static void stateMaps(const char *tag)
{
    static const StatePname maps[] = {
        P(GL_MAP1_VERTEX_3, 3), P(GL_MAP1_VERTEX_4, 4), P(GL_MAP1_COLOR_4, 4), P(GL_MAP1_INDEX, 1),
        P(GL_MAP1_NORMAL, 3), P(GL_MAP1_TEXTURE_COORD_1, 1), P(GL_MAP1_TEXTURE_COORD_2, 2),
        P(GL_MAP1_TEXTURE_COORD_3, 3), P(GL_MAP1_TEXTURE_COORD_4, 4), P(GL_MAP2_VERTEX_3, 3),
        P(GL_MAP2_VERTEX_4, 4), P(GL_MAP2_COLOR_4, 4), P(GL_MAP2_INDEX, 1), P(GL_MAP2_NORMAL, 3),
        P(GL_MAP2_TEXTURE_COORD_1, 1), P(GL_MAP2_TEXTURE_COORD_2, 2), P(GL_MAP2_TEXTURE_COORD_3, 3),
        P(GL_MAP2_TEXTURE_COORD_4, 4),
    };
    for (unsigned k = 0; k < sizeof maps / sizeof maps[0]; ++k) {
        int two = maps[k].pname >= GL_MAP2_COLOR_4;
        GLint order[2] = {-9, -9};
        GLdouble domain[4] = {-9, -9, -9, -9};
        glGetMapiv(maps[k].pname, GL_ORDER, order);
        glGetMapdv(maps[k].pname, GL_DOMAIN, domain);
        printf("%s map %s order= %d", tag, maps[k].name, order[0]);
        if (two)
            printf(" %d", order[1]);
        printf(" domain=");
        for (int j = 0; j < (two ? 4 : 2); ++j)
            stateFloat(domain[j]);
        int n = order[0] * (two ? order[1] : 1) * maps[k].count;
        if (n > 0 && n <= 256) {
            GLfloat coeff[256];
            glGetMapfv(maps[k].pname, GL_COEFF, coeff);
            printf(" coeff=");
            for (int j = 0; j < n; ++j)
                stateFloat(coeff[j]);
        }
        stateError();
    }
}

/* glGetPolygonStipple packs the pattern through the pack pixel store (section 6.1.6), so the
 * buffer is large enough for the changed row length and skips, and all of it is hashed. */
static void stateStipple(const char *tag)
{
    static GLubyte mask[8192];
    memset(mask, 0x5a, sizeof mask);
    glGetPolygonStipple(mask);
    unsigned sum = 0;
    int touched = 0;
    for (unsigned k = 0; k < sizeof mask; ++k) {
        sum = sum * 31u + mask[k];
        touched += mask[k] != 0x5a;
    }
    printf("%s polygon-stipple first=%02x%02x%02x%02x touched=%d hash=%08x", tag, mask[0], mask[1], mask[2],
           mask[3], touched, sum);
    stateError();
}

/* glGetPointerv: printed as offsets from `base` (0 for NULL), since addresses vary by run. */
static void statePointers(const char *tag, const void *base)
{
    static const StatePname ptrs[] = {
        P(GL_VERTEX_ARRAY_POINTER, 1), P(GL_NORMAL_ARRAY_POINTER, 1), P(GL_COLOR_ARRAY_POINTER, 1),
        P(GL_SECONDARY_COLOR_ARRAY_POINTER, 1), P(GL_INDEX_ARRAY_POINTER, 1),
        P(GL_TEXTURE_COORD_ARRAY_POINTER, 1), P(GL_FOG_COORDINATE_ARRAY_POINTER, 1),
        P(GL_EDGE_FLAG_ARRAY_POINTER, 1), P(GL_SELECTION_BUFFER_POINTER, 1),
        P(GL_FEEDBACK_BUFFER_POINTER, 1),
    };
    for (unsigned k = 0; k < sizeof ptrs / sizeof ptrs[0]; ++k) {
        void *p = (void *)1;
        glGetPointerv(ptrs[k].pname, &p);
        /* A buffer offset (small) is printed as is, a client pointer relative to `base`. */
        long offset = !p ? -1 : (uintptr_t)p < 4096 ? (long)(uintptr_t)p : (long)((const char *)p - (const char *)base);
        printf("%s pointer %s %ld", tag, ptrs[k].name, offset);
        stateError();
    }
}

/* Everything above. */
static void stateAll(const char *tag, const void *pointerBase)
{
    printf("%s pending-error 0x%04X\n", tag, glGetError());
    stateTable(tag, kStatePnames, sizeof kStatePnames / sizeof kStatePnames[0]);
    stateEnables(tag);
    stateLights(tag);
    stateMaterials(tag);
    stateTextureUnits(tag);
    statePixelMaps(tag);
    stateClipPlanes(tag);
    stateMaps(tag);
    stateStipple(tag);
    statePointers(tag, pointerBase);
}

#undef P
#undef PM
#undef PI
#endif
