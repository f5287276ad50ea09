// Debug views: false-colour images of what the pipeline did, each with a legend.
//   depth      linearised depth (near bright), cleared pixels dark blue
//   stencil    one colour per stencil value
//   overdraw   fragments rasterized per pixel, heat map
//   normals    world normal (scene renderer's debug shading), x y z -> r g b
//   uv         texture coordinates (fractional part) -> r g
//   mip        mip level the sampler reads, one colour per level (scene renderer's debug shading)
//   triangles  the primitive (draw, primitive id) that wrote each pixel
//   culled     what clipping and culling removed, outlined over the dimmed image
//   early-z    fragments the early depth/stencil test spared the shader, vs shaded ones
// The counting views run on a ViewRecorder, an observer attached to the Device for the frame;
// depth and stencil read the framebuffer; normals, uv and mip need the scene's shaders to write
// them (render::SceneRenderer::setDebugShading, techniques::DemoOptions::debugShading). Used by the CLI (render --view, demos), the live
// viewer and, later, the GL drop-in.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "glint/pipeline.h"
#include "inspect/canvas.h"
#include "io/png.h"
#include "pipeline/observer.h"
#include "render/scene_renderer.h"

namespace glint::inspect {

enum class View : uint8_t { Color, Depth, Stencil, Overdraw, Normals, Uv, Mip, Triangles, Culled, EarlyZ };

inline constexpr View kAllViews[] = {View::Color,   View::Depth, View::Stencil,   View::Overdraw, View::Normals,
                                     View::Uv,      View::Mip,   View::Triangles, View::Culled,   View::EarlyZ};

const char* viewName(View view);
std::optional<View> parseView(std::string_view name);
// "color, depth, stencil, ..." for help texts.
std::string viewNameList();
// Whether the view needs a ViewRecorder attached while drawing.
bool viewNeedsRecorder(View view);
// The scene renderer's shading for the view (None for all but normals, uv, mip).
render::DebugShading viewShading(View view);

// How to linearise window depth: perspective (near, far of the projection) or linear.
struct DepthMapping {
  bool perspective = false;
  float nearPlane = 0.0f, farPlane = 1.0f;
};

// Observer that counts, per pixel of one framebuffer, fragments rasterized, spared by the early
// tests, killed after shading and written, remembers the primitive that wrote each pixel, and
// collects the primitives the front end removed.
class ViewRecorder final : public pipeline::Observer {
 public:
  explicit ViewRecorder(const Framebuffer& target);

  void fragmentBlock(pipeline::FragmentBlock::Stage stage, const pipeline::FragmentBlock& block) override;
  void primitiveRemoved(const pipeline::RemovedPrimitive& p) override;

  int width() const { return width_; }
  int height() const { return height_; }
  // Pixel (x, y) in window coordinates (y up).
  int overdraw(int x, int y) const { return rasterized_[index(x, y)]; }
  int earlyKilled(int x, int y) const { return earlyKilled_[index(x, y)]; }
  int lateKilled(int x, int y) const { return lateKilled_[index(x, y)]; }
  int written(int x, int y) const { return written_[index(x, y)]; }
  // The draw index and primitive id of the last fragment written, if any.
  std::optional<std::pair<uint32_t, uint32_t>> writer(int x, int y) const;

  struct Removed {
    pipeline::RemovedPrimitive::Reason reason;
    int vertexCount;
    float x[pipeline::kMaxClippedVertices], y[pipeline::kMaxClippedVertices];
  };
  const std::vector<Removed>& removed() const { return removed_; }

 private:
  size_t index(int x, int y) const { return size_t(y) * size_t(width_) + size_t(x); }
  const Framebuffer* target_;
  int width_, height_;
  std::vector<uint16_t> rasterized_, earlyKilled_, lateKilled_, written_;
  std::vector<uint32_t> writerDraw_, writerPrimitive_;  // draw + 1 (0: none)
  std::vector<Removed> removed_;
};

// The false-colour image of `view` (rows top-down) with its legend. `recorder` is required for
// the counting views (else the image says so); Color returns the colour buffer as is.
io::Image8 composeView(View view, const Framebuffer& target, const ViewRecorder* recorder,
                       const DepthMapping& depth = {}, bool legend = true);

// One frame of a view around arbitrary drawing (demos, the GL drop-in): attaches a recorder if
// the view needs one, and composes the image at the end.
class ViewCapture {
 public:
  ViewCapture(View view, Device& device, const Framebuffer& target);
  ~ViewCapture();
  ViewCapture(const ViewCapture&) = delete;
  ViewCapture& operator=(const ViewCapture&) = delete;
  // Flushes the device, detaches and composes.
  io::Image8 finish(const DepthMapping& depth = {}, bool legend = true);
  const ViewRecorder* recorder() const { return recorder_.get(); }

 private:
  View view_;
  Device& device_;
  const Framebuffer& target_;
  std::unique_ptr<ViewRecorder> recorder_;
  bool attached_ = false;
};

// Renders the scene with `view` into `target` (using the view's debug shading) and composes it.
io::Image8 renderSceneView(render::SceneRenderer& renderer, Device& device, Framebuffer& target,
                           const render::CameraView& camera, View view, bool legend = true);
// Depth mapping of a scene camera.
DepthMapping depthMappingOf(const scene::Camera& camera);

// Colours shared by views and legends.
Rgb heatColor(float t);                 // t in [0, 1]: black, blue, cyan, green, yellow, red, white
Rgb mipLevelColor(int level);           // distinct per level
Rgb idColor(uint32_t a, uint32_t b);    // hashed, bright

}  // namespace glint::inspect
