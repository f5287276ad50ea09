// Scenes shared by the determinism unit tests, the image tests and the benchmarks: each renders
// with the public C++ API into a caller's Device and Framebuffer and flushes.
//   determinismScene: thousands of triangles over many draws with depth, stencil and blending,
//   including draws larger than the parallel front end's chunk threshold (6144 elements) of
//   every splittable type, and primitive ids in the colours, so any dependence on thread count
//   or chunking shows in the pixels.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "support/render.h"

namespace glint::test {

// A small deterministic generator (no <random>: its distributions differ between libraries).
struct Lcg {
  uint32_t state;
  explicit Lcg(uint32_t seed) : state(seed) {}
  uint32_t next() {
    state = state * 1664525u + 1013904223u;
    return state >> 8;
  }
  float uniform() { return float(next() & 0xffffff) / 16777216.0f; }  // [0, 1)
  float range(float a, float b) { return a + (b - a) * uniform(); }
};

inline void determinismScene(Device& device, Framebuffer& fb) {
  const int w = fb.width(), h = fb.height();
  ClearRequest clear;
  clear.color = clear.depth = clear.stencil = true;
  clear.colorValue = Vec4(0.1f, 0.1f, 0.15f, 1.0f);
  device.clear(fb, clear);

  // Colour from the vertex colour, tinted by the primitive id so chunk numbering shows.
  static const auto vs = makeVertexShader([](const VertexInput& in, VertexOutput& out) {
    out.position = in.attributes[0];
    varyingsOf<Vec4v>(out) = in.attributes[1];
  });
  static const auto fs = makeFragmentShader([](const FragmentInput& in, FragmentOutput& out) {
    Vec4v c = varyingsOf<Vec4v>(in);
    const float tint = float(in.primitiveId % 7) * (1.0f / 14.0f);
    c.x = c.x * (1.0f - tint) + tint;
    out.color[0] = c;
  });
  static Program program = [] {
    Program p;
    p.vertex = vs.get();
    p.fragment = fs.get();
    p.attributeMask = 0b11;
    p.varyingCount = 4;
    return p;
  }();

  RenderState base;
  base.viewport = Viewport{0, 0, float(w), float(h), 0, 1};
  base.depthStencil.depthTest = true;
  base.depthStencil.depthFunc = CompareFunc::LessEqual;
  base.depthStencil.stencilTest = true;
  base.depthStencil.front.depthPass = base.depthStencil.back.depthPass = StencilOp::IncrementWrap;
  base.depthStencil.front.depthFail = base.depthStencil.back.depthFail = StencilOp::Invert;

  Lcg rng(12345);
  // Calls that draw several numbers take them in a fixed order, last argument first: the order
  // GCC gave the unsequenced arguments these scenes were first written with (the reference
  // images), now the same for every compiler.
  auto colour = [&](float alpha) {
    const float b = rng.uniform(), g = rng.uniform(), r = rng.uniform();
    return Vec4(r, g, b, alpha);
  };
  auto vertex = [&](float x, float y, float z, Vec4 c) {
    // Perspective-ish w so interpolation is not affine.
    const float wc = 1.0f + 0.5f * rng.uniform();
    return Vertex{x * wc, y * wc, z * wc, wc, c.x, c.y, c.z, c.w};
  };
  std::vector<Vertex> v;
  auto submit = [&](Primitive p, const RenderState& s) {
    auto attributes = vertexAttributes(v);
    DrawCall call;
    call.primitive = p;
    call.attributes = attributes;
    call.count = uint32_t(v.size());
    call.program = &program;
    call.state = &s;
    call.target = &fb;
    device.draw(call);
    v.clear();
  };

  // 1. 4000 small blended triangles in one draw (12000 elements: chunked).
  RenderState blended = base;
  blended.blend.enabled = true;
  blended.blend.srcRgb = blended.blend.srcAlpha = BlendFactor::SrcAlpha;
  blended.blend.dstRgb = blended.blend.dstAlpha = BlendFactor::OneMinusSrcAlpha;
  for (int i = 0; i < 4000; ++i) {
    const float cx = rng.range(-1.1f, 1.1f), cy = rng.range(-1.1f, 1.1f), z = rng.range(-0.9f, 0.9f);
    const float s = rng.range(0.01f, 0.12f);
    const Vec4 c = colour(rng.range(0.2f, 0.9f));
    v.push_back(vertex(cx - s, cy - s, z, c));
    const Vec4 c2 = colour(c.w);
    const float dz = rng.range(-0.1f, 0.1f);
    v.push_back(vertex(cx + s, cy - s * 0.3f, z + dz, c2));
    v.push_back(vertex(cx + rng.range(-s, s), cy + s, z, c));
  }
  submit(Primitive::Triangles, blended);

  // 2. A long additive triangle strip (7000 elements: chunked with overlap), a ribbon sweeping
  // back and forth.
  RenderState additive = base;
  additive.blend.enabled = true;
  additive.blend.dstRgb = additive.blend.dstAlpha = BlendFactor::One;
  for (int i = 0; i < 7000; ++i) {
    const float t = float(i / 2) / 3500.0f;
    const float x = -1.0f + 2.0f * std::fabs(std::fmod(t * 7.0f, 2.0f) - 1.0f);
    const float y = -0.9f + 1.8f * t + (i % 2 ? 0.05f : -0.05f);
    v.push_back(vertex(x, y, 0.2f * std::sin(t * 40.0f), Vec4(0.05f, 0.03f, 0.02f, 0.1f)));
  }
  submit(Primitive::TriangleStrip, additive);

  // 3. A quad strip (6500 elements) and quads (6400 elements), depth tested, opaque.
  for (int i = 0; i < 6500; ++i) {
    const float t = float(i / 2) / 3250.0f;
    const float a = t * 25.0f;
    const float r = 0.2f + 0.7f * t + (i % 2 ? 0.04f : 0.0f);
    v.push_back(vertex(r * std::cos(a), r * std::sin(a), -0.3f + 0.6f * t, colour(1.0f)));
  }
  submit(Primitive::QuadStrip, base);
  for (int i = 0; i < 1600; ++i) {
    const float cx = rng.range(-1, 1), cy = rng.range(-1, 1), s = rng.range(0.005f, 0.05f), z = rng.range(-1, 1);
    const Vec4 c = colour(1.0f);
    v.push_back(vertex(cx - s, cy - s, z, c));
    v.push_back(vertex(cx + s, cy - s, z, c));
    v.push_back(vertex(cx + s, cy + s, z, c));
    v.push_back(vertex(cx - s, cy + s, z, c));
  }
  submit(Primitive::Quads, base);

  // 4. Lines (7000 elements) and points (6500), blended.
  RenderState lines = blended;
  lines.raster.lineWidth = 2.0f;
  for (int i = 0; i < 3500; ++i) {
    const float x = rng.range(-1, 1), y = rng.range(-1, 1);
    const Vec4 c1 = colour(0.5f);
    const float z1 = rng.range(-1, 1);
    v.push_back(vertex(x, y, z1, c1));
    const Vec4 c2 = colour(0.5f);
    const float z2 = rng.range(-1, 1), dy = rng.range(-0.2f, 0.2f), dx = rng.range(-0.2f, 0.2f);
    v.push_back(vertex(x + dx, y + dy, z2, c2));
  }
  submit(Primitive::Lines, lines);
  RenderState points = blended;
  points.raster.pointSize = 3.0f;
  for (int i = 0; i < 6500; ++i) {
    const Vec4 c = colour(0.7f);
    const float z = rng.range(-1, 1), y = rng.range(-1, 1), x = rng.range(-1, 1);
    v.push_back(vertex(x, y, z, c));
  }
  submit(Primitive::Points, points);

  // 5. Many small draws of every other type, culling and polygon modes.
  for (int d = 0; d < 60; ++d) {
    RenderState s = (d % 3 == 0) ? blended : base;
    s.raster.cull = d % 4 == 1 ? CullMode::Back : CullMode::None;
    s.raster.frontMode = d % 5 == 2 ? PolygonMode::Line : PolygonMode::Fill;
    const Primitive types[] = {Primitive::TriangleFan, Primitive::Polygon, Primitive::LineLoop, Primitive::LineStrip};
    const Primitive p = types[d % 4];
    const float cx = rng.range(-0.8f, 0.8f), cy = rng.range(-0.8f, 0.8f), r = rng.range(0.05f, 0.3f);
    for (int k = 0; k < 9; ++k) {
      const float a = 6.2831853f * float(k) / 9.0f;
      const Vec4 c = colour(0.6f);
      const float z = rng.range(-0.5f, 0.5f);
      v.push_back(vertex(cx + r * std::cos(a), cy + r * std::sin(a), z, c));
    }
    submit(p, s);
  }
  device.flush();
}

}  // namespace glint::test
