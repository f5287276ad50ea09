// Primitive assembly (GL 1.5 section 2.6.1): turns a run of vertex elements of one primitive type
// into points, lines and triangles. Quads, quad strips and polygons become triangles here, with
// the spec's provoking vertex (Table 2.12, and GL 3.2's first-vertex convention of the same
// table) and edge flags marking which triangle edges lie on the
// original polygon's boundary (for polygon line/point mode). Strips alternate winding so every
// triangle keeps the orientation of the first.
//
// Quads split along the same diagonal as Mesa's, so that colours interpolate across them the
// same way the oracle's do.
#pragma once

#include <cstddef>
#include <cstdint>

#include "glint/pipeline.h"

namespace glint::pipeline {

struct AssembledPrimitive {
  uint32_t v[3];
  uint8_t vertexCount;  // 1, 2 or 3
  uint8_t edgeMask;     // triangles: bit i set = edge v[i] -> v[(i+1)%3] is a boundary edge
  uint32_t provoking;   // element whose attributes flat shading uses
  uint32_t primitiveId;
};

// Number of primitives (as gl_PrimitiveID counts them) in a run of `count` elements.
uint32_t primitiveCount(Primitive p, size_t count);

// elt(i) returns the element for vertex i of the run; emit(const AssembledPrimitive&) is called
// for each primitive in order. Incomplete trailing primitives are ignored, as the spec says.
// `convention` picks the provoking vertex: Last is GL 1.5's (and glProvokingVertex's default),
// First is GL 3.2 Table 2.12's other column, where quads follow it too (as
// QUADS_FOLLOW_PROVOKING_VERTEX_CONVENTION is true in Mesa) and polygons keep their first vertex.
template <class GetElt, class Emit>
void assemble(Primitive type, size_t count, uint32_t firstPrimitiveId, ProvokingVertex convention, GetElt&& elt,
              Emit&& emit) {
  const bool first = convention == ProvokingVertex::First;
  AssembledPrimitive p{};
  auto point = [&](uint32_t a, uint32_t id) {
    p.v[0] = a;
    p.vertexCount = 1;
    p.edgeMask = 0;
    p.provoking = a;
    p.primitiveId = id;
    emit(p);
  };
  auto line = [&](uint32_t a, uint32_t b, uint32_t id) {
    p.v[0] = a;
    p.v[1] = b;
    p.vertexCount = 2;
    p.edgeMask = 0;
    p.provoking = first ? a : b;
    p.primitiveId = id;
    emit(p);
  };
  auto triangle = [&](uint32_t a, uint32_t b, uint32_t c, uint8_t edges, uint32_t provoking, uint32_t id) {
    p.v[0] = a;
    p.v[1] = b;
    p.v[2] = c;
    p.vertexCount = 3;
    p.edgeMask = edges;
    p.provoking = provoking;
    p.primitiveId = id;
    emit(p);
  };
  uint32_t id = firstPrimitiveId;
  switch (type) {
    case Primitive::Points:
      for (size_t i = 0; i < count; ++i) point(elt(i), id++);
      break;
    case Primitive::Lines:
      for (size_t i = 0; i + 1 < count; i += 2) line(elt(i), elt(i + 1), id++);
      break;
    case Primitive::LineStrip:
    case Primitive::LineLoop:
      if (count >= 2) {
        for (size_t i = 0; i + 1 < count; ++i) line(elt(i), elt(i + 1), id++);
        if (type == Primitive::LineLoop) line(elt(count - 1), elt(0), id++);
      }
      break;
    case Primitive::Triangles:
      for (size_t i = 0; i + 2 < count; i += 3) {
        uint32_t a = elt(i), c = elt(i + 2);
        triangle(a, elt(i + 1), c, 7, first ? a : c, id++);
      }
      break;
    case Primitive::TriangleStrip:
      // Triangle i is (i, i+1, i+2), provoking i+2 (last) or i (first), whichever way it is wound.
      for (size_t i = 0; i + 2 < count; ++i) {
        uint32_t a = elt(i), b = elt(i + 1), c = elt(i + 2);
        const uint32_t provoking = first ? a : c;
        if (i & 1)
          triangle(b, a, c, 7, provoking, id++);
        else
          triangle(a, b, c, 7, provoking, id++);
      }
      break;
    case Primitive::TriangleFan:
      // Triangle i is (0, i, i+1): provoking i+1 (last) or i (first; never the hub).
      if (count >= 3) {
        uint32_t hub = elt(0);
        for (size_t i = 1; i + 1 < count; ++i) {
          uint32_t b = elt(i), c = elt(i + 1);
          triangle(hub, b, c, 7, first ? b : c, id++);
        }
      }
      break;
    case Primitive::Quads:
      // Quad (0,1,2,3) -> (0,1,2) + (0,2,3), split along the 0-2 diagonal as Mesa does for smooth
      // shading; the provoking vertex is the quad's last (Table 2.12: 4i) or first (4i - 3).
      for (size_t i = 0; i + 3 < count; i += 4) {
        uint32_t a = elt(i), b = elt(i + 1), c = elt(i + 2), d = elt(i + 3);
        const uint32_t provoking = first ? a : d;
        triangle(a, b, c, 0b011, provoking, id);
        triangle(a, c, d, 0b110, provoking, id);
        ++id;
      }
      break;
    case Primitive::QuadStrip:
      // Quad i is the polygon (2i, 2i+1, 2i+3, 2i+2), split like a quad; the provoking vertex is
      // 2i+3 (Table 2.12: 2i + 2, 1-based) or 2i (first: 2i - 1, 1-based).
      for (size_t i = 0; i + 3 < count; i += 2) {
        uint32_t a = elt(i), b = elt(i + 1), c = elt(i + 2), d = elt(i + 3);
        const uint32_t provoking = first ? a : d;
        triangle(a, b, d, 0b011, provoking, id);
        triangle(a, d, c, 0b110, provoking, id);
        ++id;
      }
      break;
    case Primitive::Polygon:
      // A fan around vertex 0, emitted as (i, i+1, 0); the provoking vertex is the first (Table 2.12).
      if (count >= 3) {
        uint32_t hub = elt(0);
        for (size_t i = 1; i + 1 < count; ++i) {
          uint8_t edges = 0b001;               // (i, i+1) is always on the boundary
          if (i == 1) edges |= 0b100;          // (0, 1)
          if (i + 2 == count) edges |= 0b010;  // (n-1, 0)
          triangle(elt(i), elt(i + 1), hub, edges, hub, id);
        }
        ++id;
      }
      break;
    case Primitive::Patches: break;  // patches go to the tessellation stage (tessellation.h)
  }
}

}  // namespace glint::pipeline
