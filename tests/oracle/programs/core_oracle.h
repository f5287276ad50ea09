/* core_oracle.h - a core-profile context for the oracle programs (core_*.c, glsl_core_*.c).
 *
 * oracle.c's main() makes a compatibility context current and saves its buffer as the image.
 * A core-profile program calls coreOracleBegin(major, minor) first: it creates an
 * OSMesaCreateContextAttribs context (RGBA, 24 depth, 8 stencil bits, OSMESA_CORE_PROFILE,
 * the requested version) rendering into its own kOracleWidth x kOracleHeight buffer, prints
 * "core-context <0|1>" and makes it current. coreOracleEnd() finishes it, switches back to the
 * compatibility context, copies the core image into the oracle's buffer with glDrawPixels and
 * destroys the core context. Both libraries print the same lines.
 */
#ifndef CORE_ORACLE_H
#define CORE_ORACLE_H

#include "glsl_oracle.h"

#include <stdlib.h>

typedef struct CoreOracle {
    OSMesaContext compat;
    OSMesaContext core;
    GLubyte *pixels;
} CoreOracle;

/* Returns 0 (after printing "core-context 0") when the library refuses the context. */
static inline int coreOracleBegin(CoreOracle *o, int major, int minor)
{
    const int attribs[] = {OSMESA_FORMAT, OSMESA_RGBA, OSMESA_DEPTH_BITS, 24, OSMESA_STENCIL_BITS, 8,
                           OSMESA_PROFILE, OSMESA_CORE_PROFILE, OSMESA_CONTEXT_MAJOR_VERSION, major,
                           OSMESA_CONTEXT_MINOR_VERSION, minor, 0};
    o->compat = OSMesaGetCurrentContext();
    o->core = OSMesaCreateContextAttribs(attribs, NULL);
    printf("core-context %d\n", o->core != NULL);
    if (!o->core) return 0;
    o->pixels = calloc((size_t)kOracleWidth * kOracleHeight * 4, 1);
    OSMesaMakeCurrent(o->core, o->pixels, GL_UNSIGNED_BYTE, kOracleWidth, kOracleHeight);
    glViewport(0, 0, kOracleWidth, kOracleHeight);
    return 1;
}

static inline void coreOracleEnd(CoreOracle *o)
{
    glFinish();
    GLint width = 0, height = 0, format = 0;
    void *buffer = NULL;
    OSMesaGetColorBuffer(o->compat, &width, &height, &format, &buffer);
    OSMesaMakeCurrent(o->compat, buffer, GL_UNSIGNED_BYTE, width, height);
    glWindowPos2i(0, 0);
    glDrawPixels(kOracleWidth, kOracleHeight, GL_RGBA, GL_UNSIGNED_BYTE, o->pixels);
    OSMesaDestroyContext(o->core);
    free(o->pixels);
}

#endif
