// Vertex fetch and vertex shading: reads attribute streams (robustly: nothing out of bounds),
// converts them to float (GL 1.5 Table 2.9), runs the vertex shader on blocks of simd::kLanes
// vertices and stores the results as ShadedVertices with clip codes. Called by the device's front
// end for each chunk of a draw.
#pragma once

#include <span>

#include "glint/pipeline.h"
#include "pipeline/vertex.h"

namespace glint::pipeline {

// Fills in.attributes[i] for every attribute i in attributeMask, for the `count` (<= kLanes)
// vertex ids; missing attributes read (0, 0, 0, 1).
void fetchAttributes(std::span<const VertexAttribute> attributes, uint32_t attributeMask, const uint32_t* ids,
                     int count, VertexInput& in);

struct VertexShadingJob {
  const Program* program = nullptr;
  std::span<const VertexAttribute> attributes;
  int edgeFlagAttribute = -1;
  int instanceId = 0;
  GuardBand guardBand;
  ClipPlanesInUse clipPlanes;
  // Window coordinates are computed (into out.window()) when out.hasWindow(); then this is the
  // draw's viewport.
  const Viewport* viewport = nullptr;
};

// Shades vertices ids[0..count) into out[outStart ..); edgeFlags (if not null) gets each
// vertex's edge flag. With out.hasWindow() each vertex's window coordinates are stored as well,
// bit-identical to the scalar transform in setup (same operations in the same order).
void shadeVertices(const VertexShadingJob& job, const uint32_t* ids, size_t count, ShadedVertices& out,
                   size_t outStart, uint8_t* edgeFlags);

}  // namespace glint::pipeline
