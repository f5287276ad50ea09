// The demos' debug shading (DemoOptions::debugShading, behind `glint demo --view normals|uv|mip`):
// every demo writes another image under each shading, the mip view of the textures demo's floor
// climbs levels with distance, the normals view of the shading demo holds unit normals facing the
// camera, and the uv view separates the sphere-mapped sphere (coordinates) from the cube-mapped one
// (none).
#include <gtest/gtest.h>

#include <cmath>

#include "render/scene_renderer.h"
#include "techniques/demos.h"

namespace glint::techniques {
namespace {

const uint8_t* at(const io::Image8& image, int x, int y) {  // y from the top
  return &image.rgba[(size_t(y) * size_t(image.width) + size_t(x)) * 4];
}

io::Image8 demoImage(const char* name, int w, int h, render::DebugShading shading) {
  Device device;
  DemoOptions o;
  o.width = w;
  o.height = h;
  o.debugShading = shading;
  auto result = runDemo(name, o, device);
  EXPECT_TRUE(result) << name;
  return result ? std::move(result->image) : io::Image8{};
}

TEST(TechniquesDebugViews, EveryDemoWritesEachDebugShading) {
  for (const DemoInfo& info : demoList()) {
    const io::Image8 lit = demoImage(info.name, 160, 90, render::DebugShading::None);
    for (render::DebugShading s : {render::DebugShading::Normals, render::DebugShading::Uv, render::DebugShading::MipLevel}) {
      const io::Image8 view = demoImage(info.name, 160, 90, s);
      ASSERT_EQ(view.rgba.size(), lit.rgba.size()) << info.name;
      size_t differing = 0;
      for (size_t i = 0; i < lit.rgba.size(); i += 4)
        differing += view.rgba[i] != lit.rgba[i] || view.rgba[i + 1] != lit.rgba[i + 1] || view.rgba[i + 2] != lit.rgba[i + 2];
      // At least a tenth of the image is a surface that the view recolours.
      EXPECT_GT(differing, lit.rgba.size() / 4 / 10) << info.name << " shading " << int(s);
    }
  }
}

TEST(TechniquesDebugViews, MipLevelClimbsAlongTheTexturedFloor) {
  const int w = 320, h = 180;
  const io::Image8 image = demoImage("textures", w, h, render::DebugShading::MipLevel);
  // The floor's middle strip (LINEAR_MIPMAP_NEAREST) runs up the centre column from near to far.
  std::vector<int> lambdas;  // red = lambda / 16, textured pixels only (green 255, blue 0)
  for (int y = h - 1; y >= int(float(h) * 0.38f); --y) {
    const uint8_t* p = at(image, w / 2, y);
    if (p[1] == 255 && p[2] == 0) lambdas.push_back(p[0]);
  }
  ASSERT_GT(lambdas.size(), 30u);
  EXPECT_LT(lambdas.front(), lambdas.back());
  EXPECT_GT(lambdas.back(), 255 * 3 / 16) << "the far floor reads level 3 or beyond";
  // Never down by more than rounding from one row to the next farther one.
  for (size_t i = 1; i < lambdas.size(); ++i) EXPECT_GE(lambdas[i] + 2, lambdas[i - 1]) << "row " << i;
}

TEST(TechniquesDebugViews, NormalsOfTheShadedTorusAreUnitAndFaceTheCamera) {
  const io::Image8 image = demoImage("shading", 300, 180, render::DebugShading::Normals);
  int unit = 0, facing = 0;
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) {
      const uint8_t* p = at(image, x, y);
      const float n[3] = {p[0] / 127.5f - 1.0f, p[1] / 127.5f - 1.0f, p[2] / 127.5f - 1.0f};
      const float len = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
      if (std::abs(len - 1.0f) > 0.03f) continue;
      ++unit;
      facing += n[2] > -0.2f;  // the camera looks down -z from +z
    }
  EXPECT_GT(unit, 300 * 180 / 10);
  EXPECT_GT(facing, unit * 9 / 10);
}

TEST(TechniquesDebugViews, UvShowsSphereMapCoordinatesOnlyOnTheSphereMappedSphere) {
  const int w = 320, h = 180;
  const io::Image8 image = demoImage("envmap", w, h, render::DebugShading::Uv);
  // Chrome sphere on the left (cube map: no texture coordinates), sphere-mapped one on the right;
  // rows below the sphere-map inset at the top right.
  auto coloured = [&](int x0, int x1) {
    int n = 0;
    for (int y = h / 3; y < h; ++y)
      for (int x = x0; x < x1; ++x) {
        const uint8_t* p = at(image, x, y);
        n += (p[0] > 24 || p[1] > 24) && p[2] == 0;
      }
    return n;
  };
  EXPECT_GT(coloured(2 * w / 3, w), 500);
  EXPECT_EQ(coloured(0, w / 3), 0);
}

}  // namespace
}  // namespace glint::techniques
