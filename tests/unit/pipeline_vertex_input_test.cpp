// Vertex input (GL 1.5 section 2.8): every component type, normalized integers (Table 2.9),
// strides and offsets, 1-4 components with (0, 0, 0, 1) defaults, BGRA, constant attributes,
// index types, primitive restart, base vertex, and robust access (reads outside the buffers give
// zeros and never crash).
#include <gtest/gtest.h>

#include <cstring>
#include <limits>

#include "pipeline/vertex_processing.h"
#include "support/render.h"

namespace glint {
namespace {

using test::Harness;
using test::Vertex;

Vec4 fetch(const VertexAttribute& a, uint32_t id) {
  VertexInput in;
  const VertexAttribute attrs[1] = {a};
  pipeline::fetchAttributes(attrs, 1u, &id, 1, in);
  return Vec4(in.attributes[0].x[0], in.attributes[0].y[0], in.attributes[0].z[0], in.attributes[0].w[0]);
}

template <class T>
VertexAttribute attribute(const std::vector<T>& data, ComponentType type, int components, bool normalized) {
  VertexAttribute a;
  a.data = data.data();
  a.sizeBytes = data.size() * sizeof(T);
  a.type = type;
  a.components = components;
  a.normalized = normalized;
  return a;
}

template <class T>
void expectType(ComponentType type) {
  using L = std::numeric_limits<T>;
  const std::vector<T> data = {L::max(), L::min(), T(0), T(1), T(3), T(-1), T(7), T(8)};
  // Unnormalized: converted as is.
  Vec4 v = fetch(attribute(data, type, 4, false), 0);
  EXPECT_EQ(v.x, float(L::max()));
  EXPECT_EQ(v.y, float(L::min()));
  EXPECT_EQ(v.z, 0.0f);
  EXPECT_EQ(v.w, 1.0f);
  if constexpr (std::is_integral_v<T>) {
    // Table 2.9: unsigned c / (2^b - 1); signed (2c + 1) / (2^b - 1).
    v = fetch(attribute(data, type, 4, true), 0);
    const double maxU = double(std::numeric_limits<std::make_unsigned_t<T>>::max());
    auto norm = [&](T c) { return std::is_signed_v<T> ? (2.0 * double(c) + 1.0) / maxU : double(c) / maxU; };
    EXPECT_FLOAT_EQ(v.x, float(norm(L::max())));
    EXPECT_FLOAT_EQ(v.y, float(norm(L::min())));
    EXPECT_FLOAT_EQ(v.z, float(norm(T(0))));
    EXPECT_FLOAT_EQ(v.w, float(norm(T(1))));
    if (std::is_signed_v<T>) {
      EXPECT_FLOAT_EQ(v.x, 1.0f);
      EXPECT_FLOAT_EQ(v.y, -1.0f);
    } else {
      EXPECT_FLOAT_EQ(v.x, 1.0f);
      EXPECT_FLOAT_EQ(v.y, 0.0f);
    }
  }
  // Second vertex, tightly packed: components 4..7.
  v = fetch(attribute(data, type, 4, false), 1);
  EXPECT_EQ(v.x, float(T(3)));
  EXPECT_EQ(v.y, float(T(-1)));
  EXPECT_EQ(v.w, float(T(8)));
}

TEST(VertexInput, EveryComponentType) {
  expectType<float>(ComponentType::Float32);
  expectType<double>(ComponentType::Float64);
  expectType<int8_t>(ComponentType::Int8);
  expectType<uint8_t>(ComponentType::UInt8);
  expectType<int16_t>(ComponentType::Int16);
  expectType<uint16_t>(ComponentType::UInt16);
  expectType<int32_t>(ComponentType::Int32);
  expectType<uint32_t>(ComponentType::UInt32);
}

TEST(VertexInput, MissingComponentsDefaultTo0001) {
  const std::vector<float> data = {5, 6, 7, 8, 9, 10, 11, 12};
  for (int n = 1; n <= 4; ++n) {
    Vec4 v = fetch(attribute(data, ComponentType::Float32, n, false), 1);
    const float expected[4] = {float(5 + n), n >= 2 ? float(6 + n) : 0.0f, n >= 3 ? float(7 + n) : 0.0f,
                               n >= 4 ? float(8 + n) : 1.0f};
    for (int c = 0; c < 4; ++c) EXPECT_EQ(v[c], expected[c]) << n << " components, c " << c;
  }
}

TEST(VertexInput, StridesOffsetsAndBgra) {
  // Interleaved: 3 floats position, 4 bytes colour (B, G, R, A), stride 16.
  struct Packed {
    float p[3];
    uint8_t bgra[4];
  };
  std::vector<Packed> v = {{{1, 2, 3}, {10, 20, 30, 40}}, {{4, 5, 6}, {50, 60, 70, 80}}};
  VertexAttribute pos;
  pos.data = v.data();
  pos.sizeBytes = v.size() * sizeof(Packed);
  pos.components = 3;
  pos.stride = sizeof(Packed);
  VertexAttribute col;
  col.data = reinterpret_cast<const uint8_t*>(v.data()) + offsetof(Packed, bgra);
  col.sizeBytes = pos.sizeBytes - offsetof(Packed, bgra);
  col.type = ComponentType::UInt8;
  col.components = 4;
  col.normalized = true;
  col.bgra = true;
  col.stride = sizeof(Packed);
  Vec4 p = fetch(pos, 1);
  EXPECT_EQ(p.x, 4.0f);
  EXPECT_EQ(p.z, 6.0f);
  EXPECT_EQ(p.w, 1.0f);
  Vec4 c = fetch(col, 1);
  EXPECT_FLOAT_EQ(c.x, 70 / 255.0f);  // R came third
  EXPECT_FLOAT_EQ(c.y, 60 / 255.0f);
  EXPECT_FLOAT_EQ(c.z, 50 / 255.0f);
  EXPECT_FLOAT_EQ(c.w, 80 / 255.0f);
}

TEST(VertexInput, ConstantAndUnboundAttributes) {
  VertexAttribute constant;
  constant.value = Vec4(0.25f, 0.5f, 0.75f, 2.0f);
  Vec4 v = fetch(constant, 12345);
  EXPECT_EQ(v.x, 0.25f);
  EXPECT_EQ(v.w, 2.0f);
  // An attribute the program reads but the draw does not supply: (0, 0, 0, 1).
  VertexInput in;
  uint32_t id = 0;
  pipeline::fetchAttributes({}, 1u << 5, &id, 1, in);
  EXPECT_EQ(in.attributes[5].x[0], 0.0f);
  EXPECT_EQ(in.attributes[5].w[0], 1.0f);
}

TEST(VertexInput, OutOfRangeReadsZeros) {
  const std::vector<float> data = {1, 2, 3, 4, 5, 6, 7, 8};
  VertexAttribute a = attribute(data, ComponentType::Float32, 4, false);
  Vec4 v = fetch(a, 2);  // just past the end
  for (int c = 0; c < 4; ++c) EXPECT_EQ(v[c], 0.0f);
  v = fetch(a, 0xffffffffu);  // offset overflows
  for (int c = 0; c < 4; ++c) EXPECT_EQ(v[c], 0.0f);
  a.sizeBytes = 28;  // vertex 1 only partly inside
  v = fetch(a, 1);
  for (int c = 0; c < 4; ++c) EXPECT_EQ(v[c], 0.0f);
  a.stride = 1 << 30;
  v = fetch(a, 7);
  for (int c = 0; c < 4; ++c) EXPECT_EQ(v[c], 0.0f);
}

// Through the device: vertex i is a point at pixel (i, 0) of a 16 x 4 window.
struct IndexedRig {
  Harness h{16, 4};
  test::ConstantProgram program;
  std::vector<Vertex> vertices;
  IndexedRig() {
    h.clear();
    for (int i = 0; i < 16; ++i) vertices.push_back(h.at(float(i) + 0.5f, 1.5f));
  }
  template <class T>
  void draw(Primitive p, const std::vector<T>& indices, IndexType type, int32_t baseVertex = 0, bool restart = false,
            uint32_t restartIndex = 0xffffffffu, uint32_t count = 0) {
    IndexInput in;
    in.data = indices.data();
    in.sizeBytes = indices.size() * sizeof(T);
    in.type = type;
    in.baseVertex = baseVertex;
    in.primitiveRestart = restart;
    in.restartIndex = restartIndex;
    ASSERT_TRUE(h.draw(p, vertices, program.program, &in, count ? count : uint32_t(indices.size())));
    h.flush();
  }
  std::vector<int> lit() {
    std::vector<int> xs;
    for (int x = 0; x < 16; ++x)
      if (h.pixel(x, 1)) xs.push_back(x);
    return xs;
  }
};

TEST(VertexInput, IndexTypesAndBaseVertex) {
  {
    IndexedRig r;
    r.draw(Primitive::Points, std::vector<uint8_t>{3, 5, 7}, IndexType::UInt8);
    EXPECT_EQ(r.lit(), (std::vector<int>{3, 5, 7}));
  }
  {
    IndexedRig r;
    r.draw(Primitive::Points, std::vector<uint16_t>{1, 2, 9}, IndexType::UInt16, 2);
    EXPECT_EQ(r.lit(), (std::vector<int>{3, 4, 11}));
  }
  {
    IndexedRig r;
    r.draw(Primitive::Points, std::vector<uint32_t>{14, 15, 0}, IndexType::UInt32, -2);
    EXPECT_EQ(r.lit(), (std::vector<int>{12, 13}));  // index 0 - 2 is out of range: nothing
  }
}

TEST(VertexInput, PrimitiveRestart) {
  IndexedRig r;
  // Line strip 0 -> 3, restart, 6 -> 9: pixels 0..2 and 6..8, nothing between 3 and 6.
  r.draw(Primitive::LineStrip, std::vector<uint16_t>{0, 3, 0xffff, 6, 9}, IndexType::UInt16, 0, true, 0xffff);
  EXPECT_EQ(r.lit(), (std::vector<int>{0, 1, 2, 6, 7, 8}));
  // Without restart enabled the value is an (out-of-range) index, never a crash.
  IndexedRig n;
  n.draw(Primitive::Points, std::vector<uint16_t>{0, 3, 0xffff, 6, 9}, IndexType::UInt16);
  EXPECT_EQ(n.lit(), (std::vector<int>{0, 3, 6, 9}));
}

TEST(VertexInput, IndicesPastTheEndReadZero) {
  {
    // The elements past the data read index 0, which is the restart index here: nothing drawn.
    IndexedRig r;
    r.draw(Primitive::Points, std::vector<uint8_t>{3, 5}, IndexType::UInt8, 0, true, 0, 4);
    EXPECT_EQ(r.lit(), (std::vector<int>{3, 5}));
  }
  {
    // Without restart they are index 0, offset by the base vertex like any other index.
    IndexedRig r;
    r.draw(Primitive::Points, std::vector<uint16_t>{3, 5}, IndexType::UInt16, 2, false, 0xffffffffu, 4);
    EXPECT_EQ(r.lit(), (std::vector<int>{2, 5, 7}));
  }
}

TEST(VertexInput, OutOfRangeIndicesNeverCrash) {
  IndexedRig r;
  // Huge indices, an index buffer shorter than count (the rest reads index 0), wrapping base vertex.
  r.draw(Primitive::Points, std::vector<uint32_t>{0xfffffff0u, 4, 0x7fffffffu}, IndexType::UInt32, 0, false,
         0xffffffffu, 6);
  EXPECT_EQ(r.lit(), (std::vector<int>{0, 4}));
  IndexedRig w;
  w.draw(Primitive::Triangles, std::vector<uint32_t>{0xffffffffu, 1, 2, 3, 4, 5}, IndexType::UInt32, 0x7fffffff);
  SUCCEED();
}

}  // namespace
}  // namespace glint
