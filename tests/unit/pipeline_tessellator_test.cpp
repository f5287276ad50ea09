// The fixed-function tessellator (GL 4.6 section 11.2.2): vertex and primitive counts per domain,
// spacing and level, worked out by hand from the spec's ring construction; clamping and rounding
// of levels; fractional segment lengths; culling; winding; point mode; that the primitives tile
// the domain; and that shared edges generate identical coordinates.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>
#include <tuple>
#include <vector>

#include "pipeline/tessellator.h"

namespace glint::pipeline {
namespace {

TessLayout layoutOf(TessDomain domain, TessSpacing spacing = TessSpacing::Equal, bool cw = false, bool points = false) {
  TessLayout l;
  l.domain = domain;
  l.spacing = spacing;
  l.clockwise = cw;
  l.pointMode = points;
  return l;
}

TessLevels levelsOf(float o0, float o1, float o2, float o3, float i0, float i1) {
  TessLevels l;
  l.outer[0] = o0;
  l.outer[1] = o1;
  l.outer[2] = o2;
  l.outer[3] = o3;
  l.inner[0] = i0;
  l.inner[1] = i1;
  return l;
}
TessLevels uniform(float level) { return levelsOf(level, level, level, level, level, level); }

struct Counts {
  size_t vertices, primitives;
};
Counts countsOf(const TessLayout& layout, const TessLevels& levels) {
  TessellatedPatch p;
  EXPECT_TRUE(tessellate(layout, levels, p));
  return {p.coords.size(), p.indices.size() / size_t(p.verticesPerPrimitive)};
}

// Signed area in the (u, v) plane.
double signedArea(const TessellatedPatch& p, size_t t) {
  const Vec3& a = p.coords[p.indices[t]];
  const Vec3& b = p.coords[p.indices[t + 1]];
  const Vec3& c = p.coords[p.indices[t + 2]];
  return 0.5 * ((double(b.x) - a.x) * (double(c.y) - a.y) - (double(c.x) - a.x) * (double(b.y) - a.y));
}

TEST(TessellatorLevels, ClampAndRoundPerSpacing) {
  // equal: [1, 64], up to an integer; fractional_even: [2, 64], up to even; fractional_odd: [1, 63], up to odd.
  EXPECT_EQ(effectiveLevel(2.1f, TessSpacing::Equal).n, 3);
  EXPECT_EQ(effectiveLevel(0.3f, TessSpacing::Equal).n, 1);
  EXPECT_EQ(effectiveLevel(100.0f, TessSpacing::Equal).n, 64);
  EXPECT_EQ(effectiveLevel(2.1f, TessSpacing::FractionalEven).n, 4);
  EXPECT_EQ(effectiveLevel(1.0f, TessSpacing::FractionalEven).n, 2);
  EXPECT_EQ(effectiveLevel(100.0f, TessSpacing::FractionalEven).n, 64);
  EXPECT_EQ(effectiveLevel(1.0f, TessSpacing::FractionalOdd).n, 1);
  EXPECT_EQ(effectiveLevel(1.5f, TessSpacing::FractionalOdd).n, 3);
  EXPECT_EQ(effectiveLevel(3.0f, TessSpacing::FractionalOdd).n, 3);
  EXPECT_EQ(effectiveLevel(3.01f, TessSpacing::FractionalOdd).n, 5);
  EXPECT_EQ(effectiveLevel(64.0f, TessSpacing::FractionalOdd).n, 63);
  EXPECT_FLOAT_EQ(effectiveLevel(64.0f, TessSpacing::FractionalOdd).f, 63.0f);
  EXPECT_EQ(effectiveLevel(std::numeric_limits<float>::quiet_NaN(), TessSpacing::Equal).n, 1);
}

TEST(TessellatorLevels, FractionalEdgesHaveTwoShorterSegmentsBesideTheMiddle) {
  std::vector<float> p;
  // Odd f = 2.5, n = 3: 1 segment of 1/f = 0.4 and two of (f - n + 2) / 2f = 0.3.
  subdivideEdge(effectiveLevel(2.5f, TessSpacing::FractionalOdd), TessSpacing::FractionalOdd, p);
  ASSERT_EQ(p.size(), 4u);
  EXPECT_NEAR(p[1], 0.3f, 1e-4f);
  EXPECT_NEAR(p[2], 0.7f, 1e-4f);
  // Even f = 3, n = 4: segments 1/3, 1/6, 1/6, 1/3.
  subdivideEdge(effectiveLevel(3.0f, TessSpacing::FractionalEven), TessSpacing::FractionalEven, p);
  ASSERT_EQ(p.size(), 5u);
  EXPECT_NEAR(p[1], 1.0f / 3.0f, 1e-4f);
  EXPECT_EQ(p[2], 0.5f);
  EXPECT_NEAR(p[3], 2.0f / 3.0f, 1e-4f);
  // Odd f = 4, n = 5: 1/4, 1/8, 1/4, 1/8, 1/4.
  subdivideEdge(effectiveLevel(4.0f, TessSpacing::FractionalOdd), TessSpacing::FractionalOdd, p);
  ASSERT_EQ(p.size(), 6u);
  EXPECT_NEAR(p[1], 0.25f, 1e-4f);
  EXPECT_NEAR(p[2], 0.375f, 1e-4f);
  EXPECT_NEAR(p[3], 0.625f, 1e-4f);
  // Equal spacing: n equal segments.
  subdivideEdge(effectiveLevel(3.5f, TessSpacing::Equal), TessSpacing::Equal, p);
  ASSERT_EQ(p.size(), 5u);
  EXPECT_EQ(p[1], 0.25f);
  EXPECT_EQ(p[2], 0.5f);
  EXPECT_EQ(p[3], 0.75f);
  // Every subdivision mirrors exactly: p[n - i] == 1 - p[i].
  for (TessSpacing s : {TessSpacing::Equal, TessSpacing::FractionalEven, TessSpacing::FractionalOdd})
    for (float f = 1.0f; f <= 64.0f; f += 0.37f) {
      subdivideEdge(effectiveLevel(f, s), s, p);
      const size_t n = p.size() - 1;
      for (size_t i = 0; i <= n; ++i) ASSERT_EQ(p[n - i], 1.0f - p[i]) << "level " << f;
      for (size_t i = 0; i < n; ++i) ASSERT_LE(p[i], p[i + 1]);
    }
}

// Triangles: ring k of inner level n has n - 2k segments per side (3(n - 2k) vertices), down to
// one triangle (n odd) or the centre point (n even); each ring strip with a outer and b inner
// segments per side has a + b triangles per side.
TEST(TessellatorTriangles, CountsForEqualSpacing) {
  const TessLayout tri = layoutOf(TessDomain::Triangles);
  Counts c = countsOf(tri, uniform(1.0f));  // the single triangle
  EXPECT_EQ(c.vertices, 3u);
  EXPECT_EQ(c.primitives, 1u);
  c = countsOf(tri, uniform(2.0f));  // 6 edge vertices + centre; 3 sides x (2 + 0)
  EXPECT_EQ(c.vertices, 7u);
  EXPECT_EQ(c.primitives, 6u);
  c = countsOf(tri, uniform(3.0f));  // 9 + 3; 3 x (3 + 1) + 1
  EXPECT_EQ(c.vertices, 12u);
  EXPECT_EQ(c.primitives, 13u);
  c = countsOf(tri, uniform(4.0f));  // 12 + 6 + 1; 3 x (4 + 2) + 3 x (2 + 0)
  EXPECT_EQ(c.vertices, 19u);
  EXPECT_EQ(c.primitives, 24u);
  c = countsOf(tri, uniform(2.5f));  // rounds up to 3
  EXPECT_EQ(c.vertices, 12u);
  EXPECT_EQ(c.primitives, 13u);
  // Inner 4, outer 1, 2, 3: outer ring 3 corners + 0 + 1 + 2; ring 1: 6; centre 1.
  // Strips: (1 + 2) + (2 + 2) + (3 + 2) and 3 x 2.
  c = countsOf(tri, levelsOf(1, 2, 3, 0, 4, 0));
  EXPECT_EQ(c.vertices, 13u);
  EXPECT_EQ(c.primitives, 18u);
  // Inner 1 with an outer level above 1 acts as 1 + epsilon, i.e. 2: a centre point appears.
  c = countsOf(tri, levelsOf(3, 1, 1, 0, 1, 0));
  EXPECT_EQ(c.vertices, 3u + 2u + 1u);
  EXPECT_EQ(c.primitives, 3u + 1u + 1u);
}

TEST(TessellatorTriangles, CountsForFractionalSpacing) {
  // fractional_odd 2.5 -> 3 segments; fractional_even 2.5 -> 4; fractional_even 1 -> clamped to 2.
  Counts c = countsOf(layoutOf(TessDomain::Triangles, TessSpacing::FractionalOdd), uniform(2.5f));
  EXPECT_EQ(c.vertices, 12u);
  EXPECT_EQ(c.primitives, 13u);
  c = countsOf(layoutOf(TessDomain::Triangles, TessSpacing::FractionalEven), uniform(2.5f));
  EXPECT_EQ(c.vertices, 19u);
  EXPECT_EQ(c.primitives, 24u);
  c = countsOf(layoutOf(TessDomain::Triangles, TessSpacing::FractionalEven), uniform(1.0f));
  EXPECT_EQ(c.vertices, 7u);
  EXPECT_EQ(c.primitives, 6u);
  // fractional_odd inner 1 with outer 2 (-> 3): inner becomes 1 + epsilon -> 3 segments, so a
  // (tiny) inner triangle: 9 + 3 vertices, 3 x (3 + 1) + 1 triangles.
  c = countsOf(layoutOf(TessDomain::Triangles, TessSpacing::FractionalOdd), levelsOf(2, 2, 2, 0, 1, 0));
  EXPECT_EQ(c.vertices, 12u);
  EXPECT_EQ(c.primitives, 13u);
}

TEST(TessellatorQuads, CountsPerSpacingAndLevel) {
  const TessLayout quad = layoutOf(TessDomain::Quads);
  // Uniform level n: the (n + 1)^2 grid, 2 n^2 triangles.
  for (int n : {1, 2, 3, 4, 7}) {
    Counts c = countsOf(quad, uniform(float(n)));
    EXPECT_EQ(c.vertices, size_t((n + 1) * (n + 1))) << n;
    EXPECT_EQ(c.primitives, size_t(2 * n * n)) << n;
  }
  // Inner 3 x 2, outer all 1: 4 corners + the degenerate inner ring, a line of 2 grid points;
  // strips bottom (1 + 1), right (1 + 0), top (1 + 1), left (1 + 0).
  Counts c = countsOf(quad, levelsOf(1, 1, 1, 1, 3, 2));
  EXPECT_EQ(c.vertices, 6u);
  EXPECT_EQ(c.primitives, 6u);
  // Inner 3 x 3, outers 2, 3, 4, 5: ring 0 has 4 + 1 + 2 + 3 + 4 vertices; ring 1 is one 1 x 1
  // cell (4 vertices). Strips: (3 + 1) + (4 + 1) + (5 + 1) + (2 + 1), plus the cell's 2.
  c = countsOf(quad, levelsOf(2, 3, 4, 5, 3, 3));
  EXPECT_EQ(c.vertices, 14u + 4u);
  EXPECT_EQ(c.primitives, 18u + 2u);
  // fractional_even 3 -> 4: as equal 4; fractional_odd 3.5 -> 5.
  c = countsOf(layoutOf(TessDomain::Quads, TessSpacing::FractionalEven), uniform(3.0f));
  EXPECT_EQ(c.vertices, 25u);
  EXPECT_EQ(c.primitives, 32u);
  c = countsOf(layoutOf(TessDomain::Quads, TessSpacing::FractionalOdd), uniform(3.5f));
  EXPECT_EQ(c.vertices, 36u);
  EXPECT_EQ(c.primitives, 50u);
}

TEST(TessellatorIsolines, CountsPerSpacing) {
  // outer[0] lines (equal spacing always) of outer[1] segments each.
  Counts c = countsOf(layoutOf(TessDomain::Isolines), levelsOf(3, 4, 0, 0, 0, 0));
  EXPECT_EQ(c.vertices, 15u);
  EXPECT_EQ(c.primitives, 12u);
  c = countsOf(layoutOf(TessDomain::Isolines, TessSpacing::FractionalOdd), levelsOf(2.2f, 2.5f, 0, 0, 0, 0));
  EXPECT_EQ(c.vertices, 3u * 4u);
  EXPECT_EQ(c.primitives, 3u * 3u);
  c = countsOf(layoutOf(TessDomain::Isolines, TessSpacing::FractionalEven), levelsOf(1, 2.5f, 0, 0, 0, 0));
  EXPECT_EQ(c.vertices, 5u);
  EXPECT_EQ(c.primitives, 4u);
  // The lines sit at v = 0, 1/3, 2/3 (never v = 1).
  TessellatedPatch p;
  ASSERT_TRUE(tessellate(layoutOf(TessDomain::Isolines), levelsOf(3, 1, 0, 0, 0, 0), p));
  std::set<float> vs;
  for (const Vec3& v : p.coords) vs.insert(v.y);
  EXPECT_EQ(vs.size(), 3u);
  EXPECT_EQ(*vs.begin(), 0.0f);
  EXPECT_NEAR(*vs.rbegin(), 2.0f / 3.0f, 1e-4f);
}

TEST(Tessellator, LevelsAtOrBelowZeroCullThePatch) {
  TessellatedPatch p;
  const float nan = std::numeric_limits<float>::quiet_NaN();
  EXPECT_FALSE(tessellate(layoutOf(TessDomain::Triangles), levelsOf(0, 2, 2, 2, 2, 2), p));
  EXPECT_TRUE(p.coords.empty());
  EXPECT_FALSE(tessellate(layoutOf(TessDomain::Triangles), levelsOf(2, 2, -1, 2, 2, 2), p));
  EXPECT_FALSE(tessellate(layoutOf(TessDomain::Triangles), levelsOf(2, nan, 2, 2, 2, 2), p));
  EXPECT_FALSE(tessellate(layoutOf(TessDomain::Quads), levelsOf(2, 2, 2, 0, 2, 2), p));
  EXPECT_FALSE(tessellate(layoutOf(TessDomain::Isolines), levelsOf(2, 0, 2, 2, 2, 2), p));
  // Levels a domain does not use do not cull; inner levels never do (they clamp to the minimum).
  EXPECT_TRUE(tessellate(layoutOf(TessDomain::Triangles), levelsOf(1, 1, 1, 0, 0, 0), p));
  EXPECT_EQ(p.coords.size(), 3u);
  EXPECT_TRUE(tessellate(layoutOf(TessDomain::Isolines), levelsOf(1, 1, 0, 0, 0, 0), p));
  EXPECT_TRUE(tessellate(layoutOf(TessDomain::Quads), levelsOf(1, 1, 1, 1, -5, nan), p));
  EXPECT_EQ(p.coords.size(), 4u);
}

TEST(Tessellator, LevelsClampToTheMaximum) {
  // 100 -> 64 (equal, fractional_even) and 63 (fractional_odd).
  Counts c = countsOf(layoutOf(TessDomain::Quads), uniform(100.0f));
  EXPECT_EQ(c.vertices, 65u * 65u);
  EXPECT_EQ(c.primitives, 2u * 64u * 64u);
  c = countsOf(layoutOf(TessDomain::Quads, TessSpacing::FractionalOdd), uniform(1e9f));
  EXPECT_EQ(c.vertices, 64u * 64u);
  c = countsOf(layoutOf(TessDomain::Isolines, TessSpacing::FractionalEven), levelsOf(500, 500, 0, 0, 0, 0));
  EXPECT_EQ(c.vertices, 64u * 65u);
  EXPECT_EQ(c.primitives, 64u * 64u);
}

// Every triangle is counter-clockwise in (u, v) (clockwise with cw) and the areas sum to the
// domain's: the triangles tile the domain without overlaps. With equal spacing none has zero
// area; fractional spacing may make some vanish (points merge as a level falls to n - 2).
TEST(Tessellator, TrianglesTileTheDomainWithTheRequestedWinding) {
  const float levels[] = {1.0f, 1.3f, 2.0f, 2.7f, 3.0f, 4.5f, 5.0f, 7.9f, 12.0f, 33.3f};
  for (TessDomain domain : {TessDomain::Triangles, TessDomain::Quads})
    for (TessSpacing spacing : {TessSpacing::Equal, TessSpacing::FractionalEven, TessSpacing::FractionalOdd})
      for (bool cw : {false, true})
        for (int a = 0; a < 10; ++a)
          for (int b = 0; b < 10; b += 3) {
            const TessLevels lv = levelsOf(levels[a], levels[b], levels[(a + b) % 10], levels[(a * 3 + 1) % 10],
                                           levels[b], levels[(a + 5) % 10]);
            TessellatedPatch p;
            ASSERT_TRUE(tessellate(layoutOf(domain, spacing, cw), lv, p));
            double total = 0.0;
            for (size_t t = 0; t < p.indices.size(); t += 3) {
              const double area = signedArea(p, t);
              if (spacing == TessSpacing::Equal) {
                ASSERT_NE(area, 0.0) << "triangle " << t / 3;
              }
              ASSERT_GE(cw ? -area : area, 0.0) << "triangle " << t / 3;
              total += std::fabs(area);
            }
            EXPECT_NEAR(total, domain == TessDomain::Triangles ? 0.5 : 1.0, 1e-5)
                << "domain " << int(domain) << " spacing " << int(spacing) << " levels " << a << "," << b;
            for (const Vec3& v : p.coords) {
              ASSERT_GE(v.x, 0.0f);
              ASSERT_GE(v.y, 0.0f);
              ASSERT_GE(v.z, 0.0f);
              if (domain == TessDomain::Triangles) {
                ASSERT_EQ(v.x + v.y + v.z, 1.0f);
              }
            }
          }
}

TEST(Tessellator, PointModeEmitsEachVertexOnce) {
  for (TessDomain domain : {TessDomain::Triangles, TessDomain::Quads, TessDomain::Isolines}) {
    TessellatedPatch p;
    ASSERT_TRUE(tessellate(layoutOf(domain, TessSpacing::FractionalOdd, false, true), uniform(3.7f), p));
    EXPECT_EQ(p.verticesPerPrimitive, 1);
    EXPECT_EQ(p.indices.size(), p.coords.size());
    std::set<std::tuple<float, float, float>> distinct;
    for (uint32_t i : p.indices) distinct.insert({p.coords[i].x, p.coords[i].y, p.coords[i].z});
    EXPECT_EQ(distinct.size(), p.coords.size());
  }
  // Triangles at uniform equal 3: the 12 vertices counted above.
  TessellatedPatch p;
  ASSERT_TRUE(tessellate(layoutOf(TessDomain::Triangles, TessSpacing::Equal, false, true), uniform(3.0f), p));
  EXPECT_EQ(p.indices.size(), 12u);
}

// Coordinates on an edge depend only on that edge's outer level, and are symmetric, so a
// neighbour traversing the edge the other way generates the same points.
std::vector<float> edgePoints(const TessellatedPatch& p, bool (*onEdge)(const Vec3&), float (*along)(const Vec3&)) {
  std::vector<float> t;
  for (const Vec3& v : p.coords)
    if (onEdge(v)) t.push_back(along(v));
  std::sort(t.begin(), t.end());
  return t;
}

TEST(Tessellator, SharedEdgesGenerateTheSameCoordinates) {
  for (TessSpacing spacing : {TessSpacing::Equal, TessSpacing::FractionalEven, TessSpacing::FractionalOdd}) {
    // Quads: patch A's u = 1 edge (outer[2]) meets patch B's u = 0 edge (outer[0]).
    TessellatedPatch a, b;
    ASSERT_TRUE(tessellate(layoutOf(TessDomain::Quads, spacing), levelsOf(3, 2, 5.3f, 7, 4.4f, 2.2f), a));
    ASSERT_TRUE(tessellate(layoutOf(TessDomain::Quads, spacing), levelsOf(5.3f, 9, 1, 3, 6.1f, 8.8f), b));
    auto right = [](const Vec3& v) { return v.x == 1.0f; };
    auto left = [](const Vec3& v) { return v.x == 0.0f; };
    auto vOf = [](const Vec3& v) { return v.y; };
    auto flippedV = [](const Vec3& v) { return 1.0f - v.y; };
    EXPECT_EQ(edgePoints(a, right, vOf), edgePoints(b, left, vOf));
    EXPECT_EQ(edgePoints(a, right, vOf), edgePoints(b, left, flippedV));  // the neighbour mirrored
    EXPECT_EQ(edgePoints(a, right, vOf).size(), size_t(effectiveLevel(5.3f, spacing).n + 1));
    // Triangles: A's u = 0 edge (outer[0], from v = 1 to w = 1) against B's w = 0 edge (outer[2]).
    ASSERT_TRUE(tessellate(layoutOf(TessDomain::Triangles, spacing), levelsOf(6.6f, 2, 3, 0, 5.5f, 0), a));
    ASSERT_TRUE(tessellate(layoutOf(TessDomain::Triangles, spacing), levelsOf(1, 4, 6.6f, 0, 2.5f, 0), b));
    auto uZero = [](const Vec3& v) { return v.x == 0.0f; };
    auto wZero = [](const Vec3& v) { return v.z == 0.0f; };
    EXPECT_EQ(edgePoints(a, uZero, vOf), edgePoints(b, wZero, vOf));
    EXPECT_EQ(edgePoints(a, uZero, vOf), edgePoints(b, wZero, [](const Vec3& v) { return v.x; }));
  }
}

}  // namespace
}  // namespace glint::pipeline
