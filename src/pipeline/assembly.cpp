// Primitive counts per type (see assembly.h).
#include "pipeline/assembly.h"

namespace glint::pipeline {

uint32_t primitiveCount(Primitive p, size_t count) {
  size_t n = 0;
  switch (p) {
    case Primitive::Points: n = count; break;
    case Primitive::Lines: n = count / 2; break;
    case Primitive::LineStrip: n = count >= 2 ? count - 1 : 0; break;
    case Primitive::LineLoop: n = count >= 2 ? count : 0; break;
    case Primitive::Triangles: n = count / 3; break;
    case Primitive::TriangleStrip:
    case Primitive::TriangleFan: n = count >= 3 ? count - 2 : 0; break;
    case Primitive::Quads: n = count / 4; break;
    case Primitive::QuadStrip: n = count >= 4 ? (count - 2) / 2 : 0; break;
    case Primitive::Polygon: n = count >= 3 ? 1 : 0; break;
    case Primitive::Patches: break;  // counted by the tessellation stage (patch size is per draw)
  }
  return uint32_t(n);
}

}  // namespace glint::pipeline

namespace glint {

const char* primitiveName(Primitive p) {
  switch (p) {
    case Primitive::Points: return "points";
    case Primitive::Lines: return "lines";
    case Primitive::LineLoop: return "line loop";
    case Primitive::LineStrip: return "line strip";
    case Primitive::Triangles: return "triangles";
    case Primitive::TriangleStrip: return "triangle strip";
    case Primitive::TriangleFan: return "triangle fan";
    case Primitive::Quads: return "quads";
    case Primitive::QuadStrip: return "quad strip";
    case Primitive::Polygon: return "polygon";
    case Primitive::Patches: return "patches";
  }
  return "?";
}

}  // namespace glint

