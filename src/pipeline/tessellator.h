// The fixed-function tessellation primitive generator (GL 4.6 section 11.2.2): consumes a
// patch's layout (domain, spacing, orientation, point mode) and tessellation levels, produces the
// domain coordinates (gl_TessCoord) of the generated vertices, each once, and the triangles,
// lines or points that connect them. Called by the tessellation stage (tessellation.cpp) once
// per patch; the evaluation shader then runs on the coordinates.
//
// Patterns (the spec leaves the connectivity and the fractional segment lengths to the
// implementation; glint's choices):
// - Levels are clamped and rounded per spacing: equal [1, 64] up to an integer n; fractional_even
//   [2, 64] up to an even n; fractional_odd [1, 63] up to an odd n. A fractional level f with
//   n > 1 cuts an edge into n - 2 segments of length 1/f and two shorter ones of length
//   (f - n + 2) / (2f), placed symmetrically beside the edge's middle, so the points move
//   continuously with f and merge pairwise as f falls to n - 2.
// - Triangles and quads are concentric rings built from the inner levels; the outermost ring's
//   edges are then subdivided by the outer levels and stitched to the next ring by walking both
//   edges in order of their position along the edge.
// - Coordinates are snapped to multiples of 2^-16, and the second half of every edge mirrors the
//   first (p[n - i] = 1 - p[i], exact on that grid), so two patches sharing an edge with equal
//   outer levels generate bit-identical coordinates along it whichever way they traverse it.
// - Triangles are counter-clockwise in the (u, v) plane (u right, v up) unless layout.clockwise.
// - A patch is culled when an outer level it uses is <= 0 or NaN.
#pragma once

#include <cstdint>
#include <vector>

#include "glint/math.h"
#include "glint/pipeline.h"

namespace glint::pipeline {

struct TessellatedPatch {
  std::vector<Vec3> coords;       // (u, v, w) per generated vertex
  std::vector<uint32_t> indices;  // verticesPerPrimitive per primitive, into coords
  int verticesPerPrimitive = 3;   // 3 triangles, 2 isolines, 1 point mode
  void clear() {
    coords.clear();
    indices.clear();
  }
};

// A level after the spacing's clamping and rounding: n segments; f is the clamped level (= n
// for equal spacing).
struct EffectiveLevel {
  float f;
  int n;
};
EffectiveLevel effectiveLevel(float level, TessSpacing spacing);

// Positions 0 = p[0] < ... < p[n] = 1 along an edge with that effective level (snapped, mirrored).
void subdivideEdge(const EffectiveLevel& level, TessSpacing spacing, std::vector<float>& p);

// Fills `out` for one patch; returns false (out empty) when the patch is culled.
bool tessellate(const TessLayout& layout, const TessLevels& levels, TessellatedPatch& out);

}  // namespace glint::pipeline
