// Internal helpers shared by state.cpp, get.cpp, attrib.cpp, dlist.cpp and arrays.cpp.
#pragma once

#include <vector>

#include "gl/context.h"

namespace glint::gl {

// The bool behind a glEnable capability (for the active texture unit where the cap is per unit),
// null for a cap that is not a plain flag (evaluator maps go through eval.h).
bool* capabilityFlag(GlContext& c, GLenum cap);
// Every server capability capabilityFlag knows, excluding the per-unit texture caps.
const std::vector<GLenum>& allCapabilities();
// The client array for GL_VERTEX_ARRAY etc. (texture coordinates: the client active unit).
ClientArray* clientArray(GlContext& c, GLenum array);
// A plane equation given in object coordinates, transformed to eye space (section 2.12).
glint::Vec4 planeToEye(const glint::Mat4& eyeFromObject, const glint::Vec4& plane);
// Valid glBlendFunc factors and glBlendEquation modes (state.cpp; also for the indexed forms).
bool validBlendFactor(GLenum f, bool isSource);
bool validBlendEquation(GLenum e);
// Section 6.1.2: a colour / normal component queried as an integer.
GLint integerFromNormalized(float v);

}  // namespace glint::gl
