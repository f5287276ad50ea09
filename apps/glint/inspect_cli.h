// The CLI's debugging options and subcommands (inspect.cpp): --view and --stats on render and
// bench, `glint trace` (pixel history) and `glint view` (the live SDL2 viewer).
#pragma once

#include <CLI/CLI.hpp>

#include <string>

#include "glint/pipeline.h"
#include "io/png.h"
#include "render/scene_renderer.h"
#include "techniques/demos.h"

namespace glint::cli {

struct InspectOptions {
  std::string view;  // debug view name, empty: normal rendering
  bool stats = false;
  bool active() const { return !view.empty() || stats; }
};

// Adds --view NAME and --stats to a subcommand.
void addInspectOptions(CLI::App* command, InspectOptions& options);
// Checks the view name; returns an error message or "".
std::string checkInspectOptions(const InspectOptions& options);
// Renders one frame of the scene as the options ask (the debug view's image, or the colour
// buffer) with detailed statistics when --stats.
io::Image8 renderInspected(render::SceneRenderer& renderer, Device& device, Framebuffer& target,
                           const render::CameraView& camera, const InspectOptions& options);
// Runs a demo as the options ask: with a view, the result's image is the view of the demo's
// image framebuffer (techniques::DemoOptions::onImageTarget), drawn with the view's debug shading
// (DemoOptions::debugShading); detailed statistics when --stats.
io::Result<techniques::DemoResult> runDemoInspected(const std::string& name, techniques::DemoOptions options, Device& device,
                                                    const InspectOptions& inspect);
// Prints the device's statistics per frame when --stats.
void printInspectStatistics(const Device& device, const InspectOptions& options, int frames);

void registerInspectCommands(CLI::App& app);
// Exit status of trace/view, or -1 if neither was invoked.
int runInspectCommands();

}  // namespace glint::cli
