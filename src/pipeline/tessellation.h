// The tessellation stage of the front end: for one patch (DrawCall::patchVertices shaded
// vertices), runs the control shader (or passes the patch through with the draw's default
// levels), the fixed-function tessellator (tessellator.h) and the evaluation shader on blocks of
// simd::kLanes generated vertices. Produces ShadedVertices with clip codes plus the primitives
// connecting them, which the device's front end (device.cpp, runPatches) sends to the geometry
// shader or straight to clipping and setup like any assembled primitive.
#pragma once

#include <cstdint>
#include <vector>

#include "glint/pipeline.h"
#include "pipeline/tessellator.h"
#include "pipeline/vertex.h"

namespace glint::pipeline {

// Per-chunk scratch, reused across patches.
struct PatchScratch {
  std::vector<GeometryVertex> input, control;
  TessellatedPatch generated;
  float patch[kMaxPatchVaryings] = {};
  uint64_t patchesCulled = 0;
};

// A scalar copy of shaded vertex `v` (position, point size, clip distances, varyings).
void toGeometryVertex(const float* v, const VertexLayout& layout, GeometryVertex& out);

struct PatchJob {
  const Program* program = nullptr;
  int patchVertices = 3;
  TessLevels defaultLevels;
  GuardBand guardBand;
  ClipPlanesInUse clipPlanes;
};

// Tessellates the patch whose vertices are in[slots[0 .. patchVertices)]. `out` is reset to the
// generated vertices and scratch.generated holds the primitives (indices into `out`). Returns
// false when the patch is culled (a used outer level <= 0 or NaN).
bool tessellatePatch(const PatchJob& job, const ShadedVertices& in, const uint32_t* slots, uint32_t primitiveId,
                     PatchScratch& scratch, ShadedVertices& out);

}  // namespace glint::pipeline
