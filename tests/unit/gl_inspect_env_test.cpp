// Inspection of programs on the drop-in (src/gl/debug_output.h) through the real OSMesa ABI: the
// test dlopens the built libOSMesa.so.8 (GLINT_OSMESA_PATH), sets GLINT_TRACE_PIXEL,
// GLINT_TRACE_FILE, GLINT_DUMP or GLINT_STATS before creating the context (they are read then),
// draws with plain GL calls and checks what the library wrote at glFinish.
#include <gtest/gtest.h>

#define GL_GLEXT_PROTOTYPES
#include <GL/gl.h>
#include <GL/glext.h>
#include <GL/osmesa.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "io/png.h"
#include "support/dropin.h"

namespace {

using glint::test::dropInLibrary;

constexpr int kSize = 16;

std::filesystem::path scratch(const std::string& name) {
  auto dir = std::filesystem::temp_directory_path() / ("glint_inspect_env_" + std::to_string(getpid()) + "_" + name);
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

std::string readFile(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// A context created with the given variables set (and unset again right after creation, so
// that no other test sees them).
class InspectEnv : public ::testing::Test {
 protected:
  void create(const std::vector<std::pair<const char*, std::string>>& variables) {
    ASSERT_NE(dropInLibrary(), nullptr) << dlerror();
    for (const auto& [name, value] : variables) setenv(name, value.c_str(), 1);
    ctx_ = GL(OSMesaCreateContextExt)(OSMESA_RGBA, 24, 8, 0, nullptr);
    for (const auto& [name, value] : variables) unsetenv(name);
    ASSERT_NE(ctx_, nullptr);
    buffer_.assign(size_t(kSize) * kSize, 0);
    ASSERT_TRUE(GL(OSMesaMakeCurrent)(ctx_, buffer_.data(), GL_UNSIGNED_BYTE, kSize, kSize));
  }
  void TearDown() override {
    if (!ctx_) return;
    GL(OSMesaMakeCurrent)(nullptr, nullptr, 0, 0, 0);
    GL(OSMesaDestroyContext)(ctx_);
  }
  void triangle(float x0, float y0, float x1, float y1, float x2, float y2, float z) {
    GL(glBegin)(GL_TRIANGLES);
    GL(glVertex3f)(x0, y0, z);
    GL(glVertex3f)(x1, y1, z);
    GL(glVertex3f)(x2, y2, z);
    GL(glEnd)();
  }

  OSMesaContext ctx_ = nullptr;
  std::vector<uint32_t> buffer_;  // RGBA bytes, bottom row first (OSMESA_Y_UP)
};

// Three overlapping triangles over window pixel (5, 5), each its own draw: the first fails the
// depth test, the second the stencil test, the third passes and is blended over the clear colour.
TEST_F(InspectEnv, TracePixelNamesTheFatesOfThreeOverlappingTriangles) {
  const auto dir = scratch("trace");
  const auto file = dir / "trace.txt";
  create({{"GLINT_TRACE_PIXEL", "5,5"}, {"GLINT_TRACE_FILE", file.string()}});
  GL(glClearColor)(0.0f, 0.0f, 1.0f, 1.0f);
  GL(glClearDepth)(0.5);
  GL(glClearStencil)(0);
  GL(glClear)(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);

  GL(glEnable)(GL_DEPTH_TEST);  // window z 0.75 against the cleared 0.5: LESS fails
  GL(glColor4f)(0.0f, 1.0f, 0.0f, 1.0f);
  triangle(-1, -1, 1, -1, -1, 1, 0.5f);
  GL(glDisable)(GL_DEPTH_TEST);

  GL(glEnable)(GL_STENCIL_TEST);  // reference 1 EQUAL stored 0 fails
  GL(glStencilFunc)(GL_EQUAL, 1, 0xff);
  GL(glColor4f)(1.0f, 1.0f, 0.0f, 1.0f);
  triangle(-1, -1, 1, -1, -1, 1, 0.0f);
  GL(glDisable)(GL_STENCIL_TEST);

  GL(glEnable)(GL_DEPTH_TEST);  // window z 0.25 passes
  GL(glEnable)(GL_BLEND);
  GL(glBlendFunc)(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  GL(glColor4f)(1.0f, 0.0f, 0.0f, 0.5f);
  triangle(-1, -1, 1, -1, -1, 1, -0.5f);
  GL(glFinish)();

  const std::string text = readFile(file);
  ASSERT_NE(text.find("glint: frame "), std::string::npos) << text;
  EXPECT_NE(text.find("pixel (5, 5) in window coordinates (y up): 3 fragments"), std::string::npos) << text;
  const size_t first = text.find("#1 draw 0"), second = text.find("#2 draw 1"), third = text.find("#3 draw 2");
  ASSERT_NE(first, std::string::npos) << text;
  ASSERT_NE(second, std::string::npos) << text;
  ASSERT_NE(third, std::string::npos) << text;
  const size_t depth = text.find("killed by depth test"), stencil = text.find("killed by stencil test"),
               blend = text.find("blend: source");
  ASSERT_NE(depth, std::string::npos) << text;
  ASSERT_NE(stencil, std::string::npos) << text;
  ASSERT_NE(blend, std::string::npos) << text;
  EXPECT_TRUE(first < depth && depth < second) << text;
  EXPECT_TRUE(second < stencil && stencil < third) << text;
  EXPECT_GT(blend, third) << text;
  EXPECT_NE(text.find("depth test: fragment 0.750000 less stored 0.500000 -> fail"), std::string::npos) << text;
  EXPECT_NE(text.find("stencil test: ref 1 & 0xff equal stored 0"), std::string::npos) << text;
  // The blend wrote half red over blue: (0.5, 0, 0.5).
  const uint32_t p = buffer_[size_t(5) * kSize + 5];
  EXPECT_NEAR(int(p & 0xff), 128, 1);
  EXPECT_EQ(int((p >> 8) & 0xff), 0);
  EXPECT_NEAR(int((p >> 16) & 0xff), 128, 1);

  // The next frame's history starts again from draw 0 and holds only its own fragments.
  GL(glDisable)(GL_BLEND);
  triangle(-1, -1, 1, -1, -1, 1, -0.9f);
  GL(glFinish)();
  const std::string both = readFile(file);
  const std::string second_frame = both.substr(text.size());
  EXPECT_NE(second_frame.find("glint: frame "), std::string::npos) << both;
  EXPECT_NE(second_frame.find(": 1 fragment\n"), std::string::npos) << second_frame;
  EXPECT_NE(second_frame.find("#1 draw 0"), std::string::npos) << second_frame;
  std::filesystem::remove_all(dir);
}

// GLINT_DUMP writes the colour, depth and stencil buffers at glFinish; each decodes to what the
// framebuffer holds (colour exactly, depth within 16 bits, stencil exactly).
TEST_F(InspectEnv, DumpWritesBuffersThatDecodeToTheFramebuffer) {
  const auto dir = scratch("dump");
  create({{"GLINT_DUMP", dir.string()}});
  GL(glClearColor)(0.2f, 0.4f, 0.6f, 1.0f);
  GL(glClear)(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
  GL(glEnable)(GL_DEPTH_TEST);
  GL(glEnable)(GL_STENCIL_TEST);
  GL(glStencilFunc)(GL_ALWAYS, 3, 0xff);
  GL(glStencilOp)(GL_KEEP, GL_KEEP, GL_REPLACE);
  GL(glBegin)(GL_TRIANGLES);  // depth varies across the triangle
  GL(glColor3f)(1.0f, 0.0f, 0.0f);
  GL(glVertex3f)(-1.0f, -1.0f, -0.8f);
  GL(glColor3f)(0.0f, 1.0f, 0.0f);
  GL(glVertex3f)(1.0f, -1.0f, 0.1f);
  GL(glColor3f)(0.0f, 0.0f, 1.0f);
  GL(glVertex3f)(-1.0f, 1.0f, 0.6f);
  GL(glEnd)();
  GL(glFinish)();

  std::string prefix;
  int sets = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    const std::string name = entry.path().filename().string();
    if (name.size() > 10 && name.compare(name.size() - 10, 10, "_color.png") == 0) {
      prefix = (dir / name.substr(0, name.size() - 10)).string();
      ++sets;
    }
  }
  ASSERT_EQ(sets, 1) << "one frame, one set of files";
  EXPECT_TRUE(std::regex_match(std::filesystem::path(prefix).filename().string(), std::regex("frame_[0-9]{4}")))
      << prefix;

  auto color = glint::io::readPng(prefix + "_color.png");
  ASSERT_TRUE(color) << color.error().toString();
  ASSERT_EQ(color->width, kSize);
  ASSERT_EQ(color->height, kSize);
  for (int y = 0; y < kSize; ++y)
    for (int x = 0; x < kSize; ++x) {
      const uint32_t p = buffer_[size_t(y) * kSize + x];  // bottom row first
      const uint8_t* q = &color->rgba[(size_t(kSize - 1 - y) * kSize + x) * 4];
      for (int c = 0; c < 4; ++c) ASSERT_EQ(int(q[c]), int((p >> (8 * c)) & 0xff)) << x << "," << y << " channel " << c;
    }

  std::vector<float> depth(size_t(kSize) * kSize);
  std::vector<uint8_t> stencil(size_t(kSize) * kSize);
  GL(glReadPixels)(0, 0, kSize, kSize, GL_DEPTH_COMPONENT, GL_FLOAT, depth.data());
  GL(glReadPixels)(0, 0, kSize, kSize, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, stencil.data());
  auto depthPng = glint::io::readPngFloat(prefix + "_depth.png");
  ASSERT_TRUE(depthPng) << depthPng.error().toString();
  auto stencilPng = glint::io::readPng(prefix + "_stencil.png");
  ASSERT_TRUE(stencilPng) << stencilPng.error().toString();
  int covered = 0, distinctDepths = 0;
  float lastDepth = -1.0f;
  for (int y = 0; y < kSize; ++y)
    for (int x = 0; x < kSize; ++x) {
      const size_t i = size_t(y) * kSize + x, row = (size_t(kSize - 1 - y) * kSize + x) * 4;
      EXPECT_NEAR(depthPng->rgba[row], depth[i], 0.5f / 65535.0f + 1e-7f) << x << "," << y;
      EXPECT_EQ(int(stencilPng->rgba[row]), int(stencil[i])) << x << "," << y;
      covered += stencil[i] == 3;
      if (depth[i] != lastDepth) ++distinctDepths, lastDepth = depth[i];
    }
  EXPECT_GT(covered, 60);  // the triangle is half the window: stencil 3 there, 0 elsewhere
  EXPECT_GT(distinctDepths, 20);
  EXPECT_TRUE(std::filesystem::exists(prefix + "_stencil_view.png"));
  std::filesystem::remove_all(dir);
}

// GLINT_STATS: a cube of 12 triangles seen from outside with back faces culled sets up 6.
TEST_F(InspectEnv, StatsOfACulledCubeSetUpSixOfTwelveTriangles) {
  create({{"GLINT_STATS", "1"}});
  GL(glClear)(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  GL(glMatrixMode)(GL_PROJECTION);
  GL(glFrustum)(-0.1, 0.1, -0.1, 0.1, 0.2, 20.0);
  GL(glMatrixMode)(GL_MODELVIEW);
  GL(glTranslatef)(0.0f, 0.0f, -4.0f);
  GL(glRotatef)(30.0f, 1.0f, 0.0f, 0.0f);
  GL(glRotatef)(40.0f, 0.0f, 1.0f, 0.0f);
  GL(glEnable)(GL_CULL_FACE);
  GL(glEnable)(GL_DEPTH_TEST);
  // Six faces, each two counter-clockwise triangles seen from outside.
  const float v[8][3] = {{-1, -1, -1}, {1, -1, -1}, {1, 1, -1}, {-1, 1, -1},
                         {-1, -1, 1},  {1, -1, 1},  {1, 1, 1},  {-1, 1, 1}};
  const int faces[6][4] = {{4, 5, 6, 7}, {1, 0, 3, 2}, {5, 1, 2, 6}, {0, 4, 7, 3}, {7, 6, 2, 3}, {0, 1, 5, 4}};
  testing::internal::CaptureStderr();
  GL(glBegin)(GL_TRIANGLES);
  for (const auto& f : faces)
    for (int k : {0, 1, 2, 0, 2, 3}) GL(glVertex3fv)(v[f[k]]);
  GL(glEnd)();
  GL(glFinish)();
  const std::string text = testing::internal::GetCapturedStderr();
  auto counter = [&](const std::string& name) -> long {
    std::smatch m;
    if (!std::regex_search(text, m, std::regex("  " + name + " +([0-9]+)\n"))) return -1;
    return std::stol(m[1]);
  };
  EXPECT_NE(text.find("glint: frame "), std::string::npos) << text;
  EXPECT_EQ(counter("primitives assembled"), 12) << text;
  EXPECT_EQ(counter("primitives culled or rejected"), 6) << text;
  EXPECT_EQ(counter("primitives clipped"), 0) << text;
  EXPECT_EQ(counter("triangles set up"), 6) << text;
  EXPECT_EQ(counter("vertices shaded"), 36) << text;
  EXPECT_GT(counter("fragments rasterized"), 0) << text;
  EXPECT_EQ(counter("fragments rasterized"), counter("pixels written")) << text;  // convex: no overdraw
  EXPECT_NE(text.find("time: raster and fragments"), std::string::npos) << text;
}

// Without the variables nothing is written: no history, no statistics, at glFinish.
TEST_F(InspectEnv, NothingIsWrittenWithoutTheVariables) {
  create({});
  testing::internal::CaptureStderr();
  GL(glClear)(GL_COLOR_BUFFER_BIT);
  triangle(-1, -1, 1, -1, -1, 1, 0.0f);
  GL(glFinish)();
  EXPECT_EQ(testing::internal::GetCapturedStderr(), "");
}

}  // namespace
