// The technique demos behind `glint demo NAME` and `glint fresnel-plot`: each builds a lecture
// scene, renders it with the techniques of this directory and returns the image with a short
// report (what was drawn, costs, measured differences). The scenes are exposed so tests can
// render and probe them.
// Consumes the techniques and render::SceneRenderer; called by apps/glint/demos.cpp and tests.
#pragma once

#include <functional>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "glint/pipeline.h"
#include "io/error.h"
#include "io/png.h"
#include "scene/scene_file.h"
#include "techniques/mirrors.h"

namespace glint::techniques {

struct DemoOptions {
  int width = 1280;
  int height = 720;
  int depth = 4;            // recursive-mirrors: reflection levels
  int frame = 0;            // dynamic-envmap: animation frame (120 frames per loop)
  float eta = 1.5f;         // fresnel, fresnel-plot: index of the glass (light comes from n = 1)
  std::string cubeMapDir;   // envmap: px.png nx.png py.png ny.png pz.png nz.png instead of the sky
  // Debug shading (the CLI's and viewer's normals, uv and mip views): every shader of the demo
  // writes render::debugColor of its surface instead of its colour.
  render::DebugShading debugShading = render::DebugShading::None;
  // Called with the framebuffer that becomes the image, before anything is drawn into it (the
  // CLI's --view attaches its debug-view recorder there). Demos made of panels paste the panels
  // into it, so for them it sees the pasting and the labels.
  std::function<void(Framebuffer&)> onImageTarget;
};

struct DemoResult {
  io::Image8 image;
  std::string report;
  std::unique_ptr<Framebuffer> framebuffer;  // the image's framebuffer (depth, stencil), when kept
};

struct DemoInfo {
  const char* name;
  const char* description;
};
std::span<const DemoInfo> demoList();

// Renders demo `name`; fails for an unknown name or an unreadable cube map.
io::Result<DemoResult> runDemo(const std::string& name, const DemoOptions& options, Device& device);
// Reflectance against incidence angle for Rs, Rp, their mean and Schlick, with the error curve.
DemoResult renderFresnelPlot(const DemoOptions& options, Device& device);

// The scenes (mirror surfaces are separate: they are drawn by the mirror techniques).
struct MirrorScene {
  scene::SceneDescription scene;
  std::vector<PlanarMirror> mirrors;
};
// A wall mirror behind a row of objects on a checker floor, seen at an angle.
MirrorScene mirrorDemoScene();
// Two facing mirrors with frames; `straight`: camera midway looking perpendicular at one of them
// (nested frames are concentric), else the demo's oblique view with objects between the mirrors.
MirrorScene facingMirrorsScene(bool straight);

}  // namespace glint::techniques
