// The fixed-function tessellator (see tessellator.h).
#include "pipeline/tessellator.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <utility>

namespace glint::pipeline {

namespace {

constexpr double kGrid = 65536.0;  // coordinates are multiples of 2^-16

float snap(double x) { return float(std::round(x * kGrid) / kGrid); }

// The level a tessellation level of exactly 1 turns into when it must subdivide (1 + epsilon).
EffectiveLevel justAboveOne(TessSpacing spacing) { return effectiveLevel(std::nextafter(1.0f, 2.0f), spacing); }

class Builder {
 public:
  Builder(TessellatedPatch& out, bool triangleDomain) : out_(out), triangleDomain_(triangleDomain) {}

  // A vertex at (u, v), already on the grid; w = 1 - u - v (exact on the grid) for triangles.
  uint32_t vertex(float u, float v) {
    const float w = triangleDomain_ ? (1.0f - u) - v : 0.0f;
    out_.coords.push_back(Vec3(u, v, w));
    return uint32_t(out_.coords.size() - 1);
  }
  void triangle(uint32_t a, uint32_t b, uint32_t c) { out_.indices.insert(out_.indices.end(), {a, b, c}); }

  // One polyline of a ring side: vertex indices and the position of each along the side's
  // direction (any increasing measure, the same for the two polylines stitched together).
  struct Polyline {
    std::vector<uint32_t> v;
    std::vector<float> t;
    void add(uint32_t index, float position) {
      v.push_back(index);
      t.push_back(position);
    }
  };

  // Triangles between an outer polyline and an inner one (possibly a single point), both running
  // counter-clockwise around the region's interior, which lies to their left: walk both, always
  // taking the step whose next vertex comes first along the side.
  void stitch(const Polyline& outer, const Polyline& inner) {
    const size_t a = outer.v.size() - 1, b = inner.v.size() - 1;
    size_t i = 0, j = 0;
    while (i < a || j < b) {
      const bool advanceOuter = j == b || (i < a && outer.t[i + 1] <= inner.t[j + 1]);
      if (advanceOuter) {
        triangle(outer.v[i], outer.v[i + 1], inner.v[j]);
        ++i;
      } else {
        triangle(outer.v[i], inner.v[j + 1], inner.v[j]);
        ++j;
      }
    }
  }

 private:
  TessellatedPatch& out_;
  bool triangleDomain_;
};

bool culled(float level) { return !(level > 0.0f); }

// Triangle domain (section 11.2.2.1). Ring k's corners are (1 - 2s, s, s), (s, 1 - 2s, s),
// (s, s, 1 - 2s): the spec's construction puts each inner corner where the perpendiculars to the
// two edges through the subdivision points next to the outer corner meet, which in barycentric
// terms moves s by 2/3 of that point's distance along the edge.
void tessellateTriangles(const TessLayout& layout, const TessLevels& levels, TessellatedPatch& out) {
  Builder b(out, true);
  const TessSpacing spacing = layout.spacing;
  EffectiveLevel outer[3] = {effectiveLevel(levels.outer[0], spacing), effectiveLevel(levels.outer[1], spacing),
                             effectiveLevel(levels.outer[2], spacing)};
  EffectiveLevel inner = effectiveLevel(levels.inner[0], spacing);
  if (inner.n == 1) {
    if (outer[0].n == 1 && outer[1].n == 1 && outer[2].n == 1) {
      // The spec's single triangle: (0, 0, 1), (1, 0, 0), (0, 1, 0).
      b.triangle(b.vertex(0.0f, 0.0f), b.vertex(1.0f, 0.0f), b.vertex(0.0f, 1.0f));
      return;
    }
    inner = justAboveOne(spacing);
  }

  // Side j of a ring runs from corner j to corner j + 1: A (u = 1) -> B (v = 1) -> C (w = 1),
  // counter-clockwise in (u, v). The outer edges on those sides are w = 0, u = 0 and v = 0.
  const int outerOfSide[3] = {2, 0, 1};
  auto corner = [](double s, int c) {
    const double big = 1.0 - 2.0 * s;
    return c == 0 ? std::pair{big, s} : c == 1 ? std::pair{s, big} : std::pair{s, s};
  };
  auto pointOn = [&](double s, int side, float t) {
    const auto [xu, xv] = corner(s, side);
    const auto [yu, yv] = corner(s, (side + 1) % 3);
    return std::pair{snap(xu + double(t) * (yu - xu)), snap(xv + double(t) * (yv - xv))};
  };

  // Ring 0: the outer edges.
  std::vector<float> positions;
  Builder::Polyline ringSides[3];
  {
    std::vector<uint32_t> cornerIndex = {b.vertex(1.0f, 0.0f), b.vertex(0.0f, 1.0f), b.vertex(0.0f, 0.0f)};
    for (int side = 0; side < 3; ++side) {
      subdivideEdge(outer[outerOfSide[side]], spacing, positions);
      ringSides[side].add(cornerIndex[size_t(side)], 0.0f);
      for (size_t i = 1; i + 1 < positions.size(); ++i) {
        const auto [u, v] = pointOn(0.0, side, positions[i]);
        ringSides[side].add(b.vertex(u, v), positions[i]);
      }
      ringSides[side].add(cornerIndex[size_t(side + 1) % 3], 1.0f);
    }
  }

  double s = 0.0;
  for (int k = 0;; ++k) {
    const int n = inner.n - 2 * k;  // segments per side of ring k's inner-level subdivision
    std::vector<float> ringPositions;
    subdivideEdge(EffectiveLevel{inner.f - 2.0f * float(k), n}, spacing, ringPositions);
    const double d = ringPositions[1];  // where the next ring's corners project onto this ring's sides
    const double next = s + (2.0 / 3.0) * d * (1.0 - 3.0 * s);
    const int innerN = n - 2;
    Builder::Polyline innerSides[3];
    if (innerN == 0) {
      const float third = snap(1.0 / 3.0);
      const uint32_t centre = b.vertex(third, third);
      for (auto& side : innerSides) side.add(centre, 0.5f);
    } else {
      std::vector<float> innerPositions;
      subdivideEdge(EffectiveLevel{inner.f - 2.0f * float(k + 1), innerN}, spacing, innerPositions);
      uint32_t corners[3];
      for (int c = 0; c < 3; ++c) {
        const auto [u, v] = corner(next, c);
        corners[c] = b.vertex(snap(u), snap(v));
      }
      for (int side = 0; side < 3; ++side) {
        auto along = [&](float q) { return float(d + double(q) * (1.0 - 2.0 * d)); };
        innerSides[side].add(corners[side], along(0.0f));
        for (size_t i = 1; i + 1 < innerPositions.size(); ++i) {
          const auto [u, v] = pointOn(next, side, innerPositions[i]);
          innerSides[side].add(b.vertex(u, v), along(innerPositions[i]));
        }
        innerSides[side].add(corners[(side + 1) % 3], along(1.0f));
      }
    }
    for (int side = 0; side < 3; ++side) b.stitch(ringSides[side], innerSides[side]);
    if (innerN == 0) return;
    if (innerN == 1) {
      b.triangle(innerSides[0].v[0], innerSides[1].v[0], innerSides[2].v[0]);
      return;
    }
    // The inner ring becomes the next outer ring, its positions in its own edge units.
    std::vector<float> innerPositions;
    subdivideEdge(EffectiveLevel{inner.f - 2.0f * float(k + 1), innerN}, spacing, innerPositions);
    for (auto& side : innerSides) side.t = innerPositions;
    for (int side = 0; side < 3; ++side) ringSides[side] = std::move(innerSides[side]);
    s = next;
  }
}

// Quad domain (section 11.2.2.2): an inner grid of inner[0] x inner[1] cells whose rings are
// stitched together; the outermost ring takes the outer levels.
void tessellateQuads(const TessLayout& layout, const TessLevels& levels, TessellatedPatch& out) {
  Builder b(out, false);
  const TessSpacing spacing = layout.spacing;
  EffectiveLevel outer[4];
  bool allOne = true;
  for (int i = 0; i < 4; ++i) {
    outer[i] = effectiveLevel(levels.outer[i], spacing);
    allOne &= outer[i].n == 1;
  }
  EffectiveLevel innerU = effectiveLevel(levels.inner[0], spacing), innerV = effectiveLevel(levels.inner[1], spacing);
  if (allOne && innerU.n == 1 && innerV.n == 1) {
    const uint32_t a = b.vertex(0.0f, 0.0f), c1 = b.vertex(1.0f, 0.0f), c2 = b.vertex(1.0f, 1.0f), c3 = b.vertex(0.0f, 1.0f);
    b.triangle(a, c1, c2);
    b.triangle(a, c2, c3);
    return;
  }
  if (innerU.n == 1) innerU = justAboveOne(spacing);
  if (innerV.n == 1) innerV = justAboveOne(spacing);
  std::vector<float> us, vs;
  subdivideEdge(innerU, spacing, us);
  subdivideEdge(innerV, spacing, vs);
  const int m = innerU.n, n = innerV.n;
  std::map<std::pair<int, int>, uint32_t> grid;  // inner grid points (ring >= 1) by (i, j)
  auto gridPoint = [&](int i, int j) {
    auto [it, inserted] = grid.try_emplace({i, j}, 0u);
    if (inserted) it->second = b.vertex(us[size_t(i)], vs[size_t(j)]);
    return it->second;
  };
  // Position along a side, counter-clockwise: bottom u, right v, top -u, left -v.
  auto along = [](int side, const Vec3& c) { return side == 0 ? c.x : side == 1 ? c.y : side == 2 ? -c.x : -c.y; };

  // Ring 0: bottom v = 0 (outer[1]), right u = 1 (outer[2]), top v = 1 (outer[3]), left u = 0 (outer[0]).
  Builder::Polyline ring[4];
  {
    const uint32_t corners[4] = {b.vertex(0.0f, 0.0f), b.vertex(1.0f, 0.0f), b.vertex(1.0f, 1.0f), b.vertex(0.0f, 1.0f)};
    const int outerOfSide[4] = {1, 2, 3, 0};
    std::vector<float> p;
    for (int side = 0; side < 4; ++side) {
      subdivideEdge(outer[outerOfSide[side]], spacing, p);
      ring[side].add(corners[side], along(side, out.coords[corners[side]]));
      for (size_t i = 1; i + 1 < p.size(); ++i) {
        const float t = p[i], r = 1.0f - p[i];
        const uint32_t v = side == 0 ? b.vertex(t, 0.0f) : side == 1 ? b.vertex(1.0f, t) : side == 2 ? b.vertex(r, 1.0f) : b.vertex(0.0f, r);
        ring[side].add(v, along(side, out.coords[v]));
      }
      const uint32_t last = corners[(side + 1) % 4];
      ring[side].add(last, along(side, out.coords[last]));
    }
  }
  int k = 0;
  for (; m - 2 * k >= 2 && n - 2 * k >= 2; ++k) {
    const int i0 = k + 1, i1 = m - k - 1, j0 = k + 1, j1 = n - k - 1;
    Builder::Polyline next[4];
    auto add = [&](int side, int i, int j) {
      const uint32_t v = gridPoint(i, j);
      next[side].add(v, along(side, out.coords[v]));
    };
    for (int i = i0; i <= i1; ++i) add(0, i, j0);
    for (int j = j0; j <= j1; ++j) add(1, i1, j);
    for (int i = i1; i >= i0; --i) add(2, i, j1);
    for (int j = j1; j >= j0; --j) add(3, i0, j);
    for (int side = 0; side < 4; ++side) b.stitch(ring[side], next[side]);
    for (int side = 0; side < 4; ++side) ring[side] = std::move(next[side]);
  }
  // What is left inside the last ring is empty (a line or a point) or one row or column of cells.
  if (m - 2 * k >= 1 && n - 2 * k >= 1) {
    for (int j = k; j < n - k; ++j)
      for (int i = k; i < m - k; ++i) {
        const uint32_t a = gridPoint(i, j), c1 = gridPoint(i + 1, j), c2 = gridPoint(i + 1, j + 1), c3 = gridPoint(i, j + 1);
        b.triangle(a, c1, c2);
        b.triangle(a, c2, c3);
      }
  }
}

// Isolines (section 11.2.2.3): outer[0] lines at v = 0, 1/n, ..., (n-1)/n (always equal
// spacing), each cut by outer[1] with the layout's spacing.
void tessellateIsolines(const TessLayout& layout, const TessLevels& levels, TessellatedPatch& out) {
  Builder b(out, false);
  const int lines = effectiveLevel(levels.outer[0], TessSpacing::Equal).n;
  std::vector<float> p;
  subdivideEdge(effectiveLevel(levels.outer[1], layout.spacing), layout.spacing, p);
  for (int j = 0; j < lines; ++j) {
    const float v = snap(double(j) / double(lines));
    const uint32_t first = b.vertex(p[0], v);
    for (size_t i = 1; i < p.size(); ++i) {
      b.vertex(p[i], v);
      out.indices.push_back(first + uint32_t(i) - 1);
      out.indices.push_back(first + uint32_t(i));
    }
  }
}

}  // namespace

EffectiveLevel effectiveLevel(float level, TessSpacing spacing) {
  const float lo = spacing == TessSpacing::FractionalEven ? 2.0f : 1.0f;
  const float hi = spacing == TessSpacing::FractionalOdd ? kMaxTessLevel - 1.0f : kMaxTessLevel;
  const float f = level >= lo ? std::min(level, hi) : lo;  // NaN takes the low bound
  switch (spacing) {
    case TessSpacing::Equal: {
      const int n = int(std::ceil(f));
      return {float(n), n};
    }
    case TessSpacing::FractionalEven: return {f, 2 * int(std::ceil(f * 0.5f))};
    case TessSpacing::FractionalOdd: return {f, 2 * int(std::ceil((f - 1.0f) * 0.5f)) + 1};
  }
  return {1.0f, 1};
}

void subdivideEdge(const EffectiveLevel& level, TessSpacing spacing, std::vector<float>& p) {
  const int n = std::max(level.n, 1);
  p.assign(size_t(n) + 1, 0.0f);
  p[size_t(n)] = 1.0f;
  if (n == 1) return;
  double full = 1.0 / double(level.f), shortLength = (double(level.f) - n + 2) / (2.0 * double(level.f));
  if (spacing == TessSpacing::Equal) full = shortLength = 1.0 / n;
  // The two short segments sit beside the middle: segments n/2 - 1 and n/2 for even n, either
  // side of the middle segment for odd n.
  const int shortA = n % 2 == 0 ? n / 2 - 1 : (n - 1) / 2 - 1;
  double at = 0.0;
  for (int i = 1; i <= n / 2; ++i) {
    at += i - 1 == shortA ? shortLength : full;
    p[size_t(i)] = snap(at);
  }
  for (int i = n / 2 + 1; i < n; ++i) p[size_t(i)] = 1.0f - p[size_t(n - i)];
  if (n % 2 == 0) p[size_t(n / 2)] = 0.5f;
}

bool tessellate(const TessLayout& layout, const TessLevels& levels, TessellatedPatch& out) {
  out.clear();
  out.verticesPerPrimitive = layout.domain == TessDomain::Isolines ? 2 : 3;
  const int usedOuter = layout.domain == TessDomain::Triangles ? 3 : layout.domain == TessDomain::Quads ? 4 : 2;
  for (int i = 0; i < usedOuter; ++i)
    if (culled(levels.outer[i])) return false;
  switch (layout.domain) {
    case TessDomain::Triangles: tessellateTriangles(layout, levels, out); break;
    case TessDomain::Quads: tessellateQuads(layout, levels, out); break;
    case TessDomain::Isolines: tessellateIsolines(layout, levels, out); break;
  }
  if (layout.pointMode) {
    // Each distinct vertex once (every coordinate above was generated once).
    out.indices.resize(out.coords.size());
    for (size_t i = 0; i < out.indices.size(); ++i) out.indices[i] = uint32_t(i);
    out.verticesPerPrimitive = 1;
  } else if (layout.clockwise && out.verticesPerPrimitive == 3) {
    for (size_t i = 0; i + 2 < out.indices.size(); i += 3) std::swap(out.indices[i + 1], out.indices[i + 2]);
  }
  return true;
}

}  // namespace glint::pipeline
