// Primitive assembly (GL 1.5 section 2.6.1) for all ten primitive types: how many primitives a run
// of vertices makes, which vertices each uses in which order (strips keep the first triangle's
// winding), and the provoking vertex of flat shading (Table 2.12: the last vertex of each
// primitive, the first for polygons, vertex 0 for the closing segment of a line loop; GL 3.2's
// first-vertex convention: the first of each primitive, i for fan triangle (0, i, i+1)).
// Checked both on pipeline::assemble directly and through the Device with flat-shaded colours.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "pipeline/assembly.h"
#include "support/render.h"

namespace glint {
namespace {

using pipeline::AssembledPrimitive;
using test::Harness;
using test::Vertex;

std::vector<AssembledPrimitive> run(Primitive type, size_t count, ProvokingVertex convention = ProvokingVertex::Last) {
  std::vector<AssembledPrimitive> out;
  // Elements are 100 + i so element values and positions cannot be confused.
  pipeline::assemble(type, count, 0, convention, [](size_t i) { return uint32_t(100 + i); },
                     [&](const AssembledPrimitive& p) { out.push_back(p); });
  return out;
}

std::vector<uint32_t> verts(const AssembledPrimitive& p) { return std::vector<uint32_t>(p.v, p.v + p.vertexCount); }

TEST(Assembly, PrimitiveCountsFollowTheSpec) {
  struct Case {
    Primitive type;
    size_t count;
    uint32_t primitives;
  };
  const Case cases[] = {
      {Primitive::Points, 7, 7},        {Primitive::Lines, 7, 3},         {Primitive::LineStrip, 1, 0},
      {Primitive::LineStrip, 5, 4},     {Primitive::LineLoop, 1, 0},      {Primitive::LineLoop, 5, 5},
      {Primitive::Triangles, 8, 2},     {Primitive::TriangleStrip, 2, 0}, {Primitive::TriangleStrip, 7, 5},
      {Primitive::TriangleFan, 7, 5},   {Primitive::Quads, 11, 2},        {Primitive::QuadStrip, 3, 0},
      {Primitive::QuadStrip, 9, 3},     {Primitive::Polygon, 2, 0},       {Primitive::Polygon, 9, 1},
  };
  for (const Case& c : cases) {
    EXPECT_EQ(pipeline::primitiveCount(c.type, c.count), c.primitives) << primitiveName(c.type) << " " << c.count;
    // assemble emits one primitive per count, or two triangles per quad, n - 2 per polygon.
    auto prims = run(c.type, c.count);
    uint32_t distinctIds = 0;
    for (size_t i = 0; i < prims.size(); ++i)
      if (i == 0 || prims[i].primitiveId != prims[i - 1].primitiveId) ++distinctIds;
    EXPECT_EQ(distinctIds, c.primitives) << primitiveName(c.type) << " " << c.count;
  }
}

TEST(Assembly, PointsAndLines) {
  auto points = run(Primitive::Points, 3);
  ASSERT_EQ(points.size(), 3u);
  for (uint32_t i = 0; i < 3; ++i) {
    EXPECT_EQ(verts(points[i]), std::vector<uint32_t>{100 + i});
    EXPECT_EQ(points[i].provoking, 100 + i);
  }
  auto lines = run(Primitive::Lines, 5);  // the fifth vertex is an incomplete line: ignored
  ASSERT_EQ(lines.size(), 2u);
  EXPECT_EQ(verts(lines[1]), (std::vector<uint32_t>{102, 103}));
  EXPECT_EQ(lines[1].provoking, 103u);
  auto strip = run(Primitive::LineStrip, 4);
  ASSERT_EQ(strip.size(), 3u);
  EXPECT_EQ(verts(strip[2]), (std::vector<uint32_t>{102, 103}));
  EXPECT_EQ(strip[2].provoking, 103u);
  auto loop = run(Primitive::LineLoop, 4);
  ASSERT_EQ(loop.size(), 4u);
  EXPECT_EQ(verts(loop[3]), (std::vector<uint32_t>{103, 100}));
  EXPECT_EQ(loop[3].provoking, 100u);  // Table 2.12: the closing segment's provoking vertex is vertex 1 (1-based)
}

TEST(Assembly, TrianglesStripsAndFans) {
  auto tris = run(Primitive::Triangles, 6);
  ASSERT_EQ(tris.size(), 2u);
  EXPECT_EQ(verts(tris[1]), (std::vector<uint32_t>{103, 104, 105}));
  EXPECT_EQ(tris[1].provoking, 105u);
  EXPECT_EQ(tris[1].edgeMask, 7);

  // Strip triangle i uses vertices i, i+1, i+2; odd ones swap the first two to keep the winding.
  auto strip = run(Primitive::TriangleStrip, 6);
  ASSERT_EQ(strip.size(), 4u);
  EXPECT_EQ(verts(strip[0]), (std::vector<uint32_t>{100, 101, 102}));
  EXPECT_EQ(verts(strip[1]), (std::vector<uint32_t>{102, 101, 103}));
  EXPECT_EQ(verts(strip[2]), (std::vector<uint32_t>{102, 103, 104}));
  EXPECT_EQ(verts(strip[3]), (std::vector<uint32_t>{104, 103, 105}));
  for (uint32_t i = 0; i < 4; ++i) EXPECT_EQ(strip[i].provoking, 102 + i);

  auto fan = run(Primitive::TriangleFan, 5);
  ASSERT_EQ(fan.size(), 3u);
  for (uint32_t i = 0; i < 3; ++i) {
    EXPECT_EQ(verts(fan[i]), (std::vector<uint32_t>{100, 101 + i, 102 + i}));
    EXPECT_EQ(fan[i].provoking, 102 + i);
  }
}

// GL 3.2 Table 2.12, first-vertex column (1-based there): lines 2i-1, strips i, loop i (the
// closing segment's is vertex n), triangles 3i-2, strip i, fan i+1, quads 4i-3, quad strip 2i-1,
// polygon 1. Only the provoking vertex changes, never the vertices or their order.
TEST(Assembly, FirstVertexConvention) {
  struct Case {
    Primitive type;
    size_t count;
    std::vector<uint32_t> provoking;  // per emitted primitive (both triangles of a quad)
  };
  const Case cases[] = {
      {Primitive::Points, 3, {100, 101, 102}},
      {Primitive::Lines, 4, {100, 102}},
      {Primitive::LineStrip, 4, {100, 101, 102}},
      {Primitive::LineLoop, 4, {100, 101, 102, 103}},
      {Primitive::Triangles, 6, {100, 103}},
      {Primitive::TriangleStrip, 5, {100, 101, 102}},
      {Primitive::TriangleFan, 5, {101, 102, 103}},
      {Primitive::Quads, 8, {100, 100, 104, 104}},
      {Primitive::QuadStrip, 6, {100, 100, 102, 102}},
      {Primitive::Polygon, 5, {100, 100, 100}},
  };
  for (const Case& c : cases) {
    const auto first = run(c.type, c.count, ProvokingVertex::First);
    const auto last = run(c.type, c.count, ProvokingVertex::Last);
    ASSERT_EQ(first.size(), c.provoking.size()) << primitiveName(c.type);
    ASSERT_EQ(first.size(), last.size()) << primitiveName(c.type);
    for (size_t i = 0; i < first.size(); ++i) {
      EXPECT_EQ(first[i].provoking, c.provoking[i]) << primitiveName(c.type) << " primitive " << i;
      EXPECT_EQ(verts(first[i]), verts(last[i])) << primitiveName(c.type) << " primitive " << i;
      EXPECT_EQ(first[i].edgeMask, last[i].edgeMask) << primitiveName(c.type) << " primitive " << i;
    }
  }
}

// Quads, quad strips and polygons become triangles whose boundary edges (edge flags) are exactly
// the polygon's, with the spec's provoking vertex.
TEST(Assembly, QuadsQuadStripsAndPolygons) {
  auto boundaryEdges = [](const std::vector<AssembledPrimitive>& tris, uint32_t id) {
    std::vector<std::pair<uint32_t, uint32_t>> edges;
    for (const auto& t : tris) {
      if (t.primitiveId != id) continue;
      for (int e = 0; e < 3; ++e)
        if (t.edgeMask & (1 << e)) edges.push_back({t.v[e], t.v[(e + 1) % 3]});
    }
    std::sort(edges.begin(), edges.end());
    return edges;
  };
  using Edges = std::vector<std::pair<uint32_t, uint32_t>>;

  auto quads = run(Primitive::Quads, 8);
  ASSERT_EQ(quads.size(), 4u);
  for (const auto& t : quads) EXPECT_EQ(t.provoking, t.primitiveId == 0 ? 103u : 107u);
  EXPECT_EQ(boundaryEdges(quads, 1), (Edges{{104, 105}, {105, 106}, {106, 107}, {107, 104}}));

  // Quad strip quad i is (2i, 2i+1, 2i+3, 2i+2); its provoking vertex is 2i+3.
  auto qs = run(Primitive::QuadStrip, 6);
  ASSERT_EQ(qs.size(), 4u);
  for (const auto& t : qs) EXPECT_EQ(t.provoking, 103u + 2 * t.primitiveId);
  Edges e1 = boundaryEdges(qs, 1);
  // Edges of quad (102, 103, 105, 104) in some direction each.
  ASSERT_EQ(e1.size(), 4u);
  auto has = [&](uint32_t a, uint32_t b) {
    return std::find(e1.begin(), e1.end(), std::make_pair(a, b)) != e1.end() ||
           std::find(e1.begin(), e1.end(), std::make_pair(b, a)) != e1.end();
  };
  EXPECT_TRUE(has(102, 103) && has(103, 105) && has(105, 104) && has(104, 102));

  auto poly = run(Primitive::Polygon, 5);
  ASSERT_EQ(poly.size(), 3u);
  for (const auto& t : poly) {
    EXPECT_EQ(t.provoking, 100u);
    EXPECT_EQ(t.primitiveId, 0u);
  }
  EXPECT_EQ(boundaryEdges(poly, 0), (Edges{{100, 101}, {101, 102}, {102, 103}, {103, 104}, {104, 100}}));
}

// Every triangle a strip, fan, quad list, quad strip or polygon makes from a consistently wound
// input has the winding of that input (so culling treats them alike).
TEST(Assembly, DecompositionsKeepTheWinding) {
  // Vertex positions: a zig-zag strip (bottom, top, bottom, ...) and a convex polygon, both CCW.
  std::vector<std::pair<double, double>> zigzag, convex;
  for (int i = 0; i < 10; ++i) zigzag.push_back({double(i / 2) + (i % 2) * 0.3, double(i % 2)});
  for (int i = 0; i < 10; ++i)
    convex.push_back({std::cos(2 * std::numbers::pi * i / 10), std::sin(2 * std::numbers::pi * i / 10)});
  // Quad strip: even vertices on the top row, odd on the bottom, left to right, so every GL quad
  // (2i, 2i+1, 2i+3, 2i+2) is counter-clockwise.
  std::vector<std::pair<double, double>> qstrip;
  for (int i = 0; i < 10; ++i) qstrip.push_back({double(i / 2), i % 2 ? 0.0 : 1.0});
  auto area = [](const std::vector<std::pair<double, double>>& pos, const AssembledPrimitive& t) {
    auto p = [&](int k) { return pos[t.v[k] - 100]; };
    return (p(1).first - p(0).first) * (p(2).second - p(0).second) -
           (p(2).first - p(0).first) * (p(1).second - p(0).second);
  };
  struct Case {
    Primitive type;
    const std::vector<std::pair<double, double>>* pos;
    size_t count;
  };
  for (const Case& c : {Case{Primitive::TriangleStrip, &zigzag, 10}, Case{Primitive::TriangleFan, &convex, 10},
                        Case{Primitive::Quads, &convex, 4}, Case{Primitive::QuadStrip, &qstrip, 10},
                        Case{Primitive::Polygon, &convex, 10}}) {
    auto prims = run(c.type, c.count);
    ASSERT_FALSE(prims.empty());
    const double first = area(*c.pos, prims[0]);
    EXPECT_NE(first, 0.0);
    for (const auto& t : prims)
      EXPECT_GT(area(*c.pos, t) * first, 0.0) << primitiveName(c.type) << " primitive " << t.primitiveId;
  }
}

// Through the Device: each vertex carries a distinct flat colour (red = vertex index + 1), so the
// colour inside each primitive names its provoking vertex.
class AssemblyImage : public ::testing::Test {
 protected:
  Harness h{64, 64};
  test::ColorProgram program{Interpolation::Flat};
  void SetUp() override { h.clear(); }
  std::vector<Vertex> tagged(std::vector<std::pair<float, float>> positions) {
    std::vector<Vertex> v;
    for (size_t i = 0; i < positions.size(); ++i)
      v.push_back(h.at(positions[i].first, positions[i].second, Vec4(float(i + 1) / 255.0f, 0.0f, 0.0f, 1.0f)));
    return v;
  }
  // The vertex that provoked the pixel's colour, or -1 for background.
  int provokedBy(int x, int y) { return h.pixel(x, y) ? h.channel(x, y, 0) - 1 : -1; }
  void draw(Primitive type, const std::vector<Vertex>& v) {
    ASSERT_TRUE(h.draw(type, v, program.program));
    h.flush();
  }
};

TEST_F(AssemblyImage, Points) {
  draw(Primitive::Points, tagged({{5.5f, 5.5f}, {20.5f, 7.5f}, {40.5f, 50.5f}}));
  EXPECT_EQ(provokedBy(5, 5), 0);
  EXPECT_EQ(provokedBy(20, 7), 1);
  EXPECT_EQ(provokedBy(40, 50), 2);
  EXPECT_EQ(h.countPixels(0), 64 * 64 - 3);
}

TEST_F(AssemblyImage, Lines) {
  draw(Primitive::Lines, tagged({{2.5f, 5.5f}, {30.5f, 5.5f}, {2.5f, 9.5f}, {30.5f, 9.5f}, {50.5f, 50.5f}}));
  EXPECT_EQ(provokedBy(10, 5), 1);
  EXPECT_EQ(provokedBy(10, 9), 3);
  EXPECT_EQ(h.countPixels(0), 64 * 64 - 56);  // two 28-pixel lines; the odd vertex draws nothing
}

TEST_F(AssemblyImage, LineStripAndLoop) {
  // A square outline: strip draws three sides, loop all four; the closing side is vertex 0's.
  auto square = tagged({{10.5f, 10.5f}, {30.5f, 10.5f}, {30.5f, 30.5f}, {10.5f, 30.5f}});
  ASSERT_TRUE(h.draw(Primitive::LineStrip, square, program.program));
  h.flush();
  EXPECT_EQ(provokedBy(20, 10), 1);
  EXPECT_EQ(provokedBy(30, 20), 2);
  EXPECT_EQ(provokedBy(20, 30), 3);
  EXPECT_EQ(provokedBy(10, 20), -1);
  h.clear();
  draw(Primitive::LineLoop, square);
  EXPECT_EQ(provokedBy(10, 20), 0);
  EXPECT_EQ(provokedBy(20, 30), 3);
}

TEST_F(AssemblyImage, TrianglesStripAndFan) {
  draw(Primitive::Triangles, tagged({{2, 2}, {20, 2}, {2, 20}, {30, 30}, {60, 30}, {30, 60}}));
  EXPECT_EQ(provokedBy(6, 6), 2);
  EXPECT_EQ(provokedBy(38, 38), 5);

  // Strip: bottom vertices at y = 4, top at y = 28; triangle i's provoking vertex is i + 2.
  h.clear();
  std::vector<std::pair<float, float>> zigzag;
  for (int i = 0; i < 8; ++i) zigzag.push_back({4.0f + 8.0f * float(i), i % 2 ? 28.0f : 4.0f});
  draw(Primitive::TriangleStrip, tagged(zigzag));
  for (int i = 0; i < 6; ++i) {
    const float cx = (zigzag[size_t(i)].first + zigzag[size_t(i) + 1].first + zigzag[size_t(i) + 2].first) / 3.0f;
    const float cy = (zigzag[size_t(i)].second + zigzag[size_t(i) + 1].second + zigzag[size_t(i) + 2].second) / 3.0f;
    EXPECT_EQ(provokedBy(int(cx), int(cy)), i + 2) << "strip triangle " << i;
  }

  // Fan around (32, 32): triangle i (hub, i + 1, i + 2) is provoked by vertex i + 2.
  h.clear();
  std::vector<std::pair<float, float>> fan = {{32, 32}};
  for (int i = 0; i <= 6; ++i) {
    const double a = 2 * std::numbers::pi * i / 6;
    fan.push_back({float(32 + 28 * std::cos(a)), float(32 + 28 * std::sin(a))});
  }
  draw(Primitive::TriangleFan, tagged(fan));
  for (int i = 0; i < 6; ++i) {
    const double a = 2 * std::numbers::pi * (i + 0.5) / 6;
    EXPECT_EQ(provokedBy(int(32 + 14 * std::cos(a)), int(32 + 14 * std::sin(a))), i + 2) << "fan triangle " << i;
  }
}

// RasterState::provokingVertex = First through the Device: the fused GL_TRIANGLES path, a strip,
// a fan and a geometry-free quad all take their first vertex (fan: the first after the hub).
TEST_F(AssemblyImage, FirstVertexConventionThroughTheDevice) {
  h.state.raster.provokingVertex = ProvokingVertex::First;
  draw(Primitive::Triangles, tagged({{2, 2}, {20, 2}, {2, 20}, {30, 30}, {60, 30}, {30, 60}}));
  EXPECT_EQ(provokedBy(6, 6), 0);
  EXPECT_EQ(provokedBy(38, 38), 3);
  h.clear();
  // Partly outside the viewport, so the clipped path provokes too.
  draw(Primitive::Triangles, tagged({{-20, 2}, {40, 2}, {10, 40}}));
  EXPECT_EQ(provokedBy(10, 10), 0);
  h.clear();
  std::vector<std::pair<float, float>> zigzag;
  for (int i = 0; i < 8; ++i) zigzag.push_back({4.0f + 8.0f * float(i), i % 2 ? 28.0f : 4.0f});
  draw(Primitive::TriangleStrip, tagged(zigzag));
  for (int i = 0; i < 6; ++i) {
    const float cx = (zigzag[size_t(i)].first + zigzag[size_t(i) + 1].first + zigzag[size_t(i) + 2].first) / 3.0f;
    const float cy = (zigzag[size_t(i)].second + zigzag[size_t(i) + 1].second + zigzag[size_t(i) + 2].second) / 3.0f;
    EXPECT_EQ(provokedBy(int(cx), int(cy)), i) << "strip triangle " << i;
  }
  h.clear();
  std::vector<std::pair<float, float>> fan = {{32, 32}};
  for (int i = 0; i <= 6; ++i) {
    const double a = 2 * std::numbers::pi * i / 6;
    fan.push_back({float(32 + 28 * std::cos(a)), float(32 + 28 * std::sin(a))});
  }
  draw(Primitive::TriangleFan, tagged(fan));
  for (int i = 0; i < 6; ++i) {
    const double a = 2 * std::numbers::pi * (i + 0.5) / 6;
    EXPECT_EQ(provokedBy(int(32 + 14 * std::cos(a)), int(32 + 14 * std::sin(a))), i + 1) << "fan triangle " << i;
  }
  h.clear();
  draw(Primitive::Quads, tagged({{2, 2}, {20, 2}, {20, 20}, {2, 20}}));
  EXPECT_EQ(provokedBy(15, 5), 0);
  EXPECT_EQ(provokedBy(5, 15), 0);
}

TEST_F(AssemblyImage, QuadsQuadStripAndPolygon) {
  draw(Primitive::Quads, tagged({{2, 2}, {20, 2}, {20, 20}, {2, 20}, {30, 30}, {60, 30}, {60, 60}, {30, 60}}));
  // Both triangles of each quad take the quad's last vertex (4i + 3).
  EXPECT_EQ(provokedBy(15, 5), 3);
  EXPECT_EQ(provokedBy(5, 15), 3);
  EXPECT_EQ(provokedBy(55, 35), 7);
  EXPECT_EQ(provokedBy(35, 55), 7);

  // Quad strip: pairs (bottom, top) left to right; quad i is provoked by vertex 2i + 3.
  h.clear();
  std::vector<std::pair<float, float>> qs;
  for (int i = 0; i < 4; ++i) {
    qs.push_back({4.0f + 18.0f * float(i), 4.0f});
    qs.push_back({4.0f + 18.0f * float(i), 40.0f});
  }
  draw(Primitive::QuadStrip, tagged(qs));
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(provokedBy(8 + 18 * i, 8), 2 * i + 3) << "quad " << i;
    EXPECT_EQ(provokedBy(18 + 18 * i, 36), 2 * i + 3) << "quad " << i;
  }

  // Polygon: every triangle of the fan takes the first vertex.
  h.clear();
  std::vector<std::pair<float, float>> pentagon;
  for (int i = 0; i < 5; ++i) {
    const double a = 2 * std::numbers::pi * i / 5 + 0.3;
    pentagon.push_back({float(32 + 28 * std::cos(a)), float(32 + 28 * std::sin(a))});
  }
  draw(Primitive::Polygon, tagged(pentagon));
  int covered = 0;
  for (int y = 0; y < 64; ++y)
    for (int x = 0; x < 64; ++x) {
      const int v = provokedBy(x, y);
      if (v >= 0) {
        ++covered;
        EXPECT_EQ(v, 0) << x << "," << y;
      }
    }
  EXPECT_GT(covered, 1500);
}

}  // namespace
}  // namespace glint
