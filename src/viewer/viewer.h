// The live viewer: an SDL2 window showing a scene or a technique demo rendered by glint, with
// orbit (left drag) and zoom (wheel) for scenes, keys for the debug views (1-9, 0; V cycles),
// N / B for the next / previous demo (the scene comes before the first demo), H for the
// fps/statistics overlay, R to reset the camera, P to write a screenshot, Q or Esc to quit.
// Until the camera is moved the view is exactly the scene's camera, so a screenshot equals
// `glint render --view NAME`; a demo's equals `glint demo NAME --view NAME` at the window's size
// (dynamic-envmap advances one animation frame per frame shown). Demos draw with their own
// shaders: the normals, uv and mip views show their colour image instead.
// Called by `glint view` (apps/glint/inspect.cpp); built only when SDL2 is found.
#pragma once

#include <string>

#include "inspect/views.h"
#include "scene/scene_file.h"

namespace glint::viewer {

struct ViewerOptions {
  inspect::View view = inspect::View::Color;
  std::string screenshot;  // PNG written on key P, and after `frames` frames
  int frames = 0;          // quit after this many frames (0: when closed)
  bool hud = true;
  std::string demo;        // start with this demo (techniques::demoList) instead of the scene
};

// Runs until the window closes; returns an error message (also for an unknown demo), or "" on
// success.
std::string runViewer(const scene::SceneDescription& scene, const ViewerOptions& options);

}  // namespace glint::viewer
