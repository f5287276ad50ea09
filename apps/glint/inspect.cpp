// The CLI's debugging options and subcommands (see inspect_cli.h): argument parsing and calls
// into src/inspect and src/viewer.
//   glint trace [FILE] --pixel X,Y [--size WxH] [--window] [--json]
//   glint view [FILE] [--size WxH] [--view NAME] [--demo NAME] [--screenshot PATH --frames N] [--no-hud]
#include <cstdio>
#include <optional>

#include "cli.h"
#include "inspect/pixel_trace.h"
#include "inspect/statistics.h"
#include "inspect/views.h"
#include "inspect_cli.h"
#if GLINT_HAVE_VIEWER
#include "viewer/viewer.h"
#endif

namespace glint::cli {

void addInspectOptions(CLI::App* command, InspectOptions& options) {
  command->add_option("--view", options.view, "Debug view: " + inspect::viewNameList());
  command->add_flag("--stats", options.stats, "Print per-frame pipeline statistics (kills per test, time per stage)");
}

std::string checkInspectOptions(const InspectOptions& options) {
  if (!options.view.empty() && !inspect::parseView(options.view))
    return "--view: unknown view '" + options.view + "' (one of " + inspect::viewNameList() + ")";
  return "";
}

io::Image8 renderInspected(render::SceneRenderer& renderer, Device& device, Framebuffer& target,
                           const render::CameraView& camera, const InspectOptions& options) {
  device.setDetailedStatistics(options.stats);
  if (options.view.empty()) {
    renderer.render(device, target, camera);
    return render::readColor(target);
  }
  return inspect::renderSceneView(renderer, device, target, camera, *inspect::parseView(options.view));
}


io::Result<techniques::DemoResult> runDemoInspected(const std::string& name, techniques::DemoOptions options, Device& device,
                                                    const InspectOptions& inspect) {
  device.setDetailedStatistics(inspect.stats);
  device.resetStatistics();
  std::optional<inspect::ViewCapture> capture;
  const std::optional<inspect::View> view = inspect.view.empty() ? std::nullopt : inspect::parseView(inspect.view);
  if (view) {
    options.debugShading = inspect::viewShading(*view);
    options.onImageTarget = [&](Framebuffer& target) { capture.emplace(*view, device, target); };
  }
  auto result = techniques::runDemo(name, options, device);
  if (!result || !view) return result;
  if (!capture || !result->framebuffer) return io::makeError("demo", "--view: demo '" + name + "' has no image framebuffer");
  result->image = capture->finish();
  return result;
}

void printInspectStatistics(const Device& device, const InspectOptions& options, int frames) {
  if (!options.stats) return;
  std::printf("%s", inspect::formatStatistics(device.statistics(), frames).c_str());
}

namespace {

struct TraceArgs {
  std::string file, size, pixel;
  bool json = false, window = false;
};
TraceArgs traceArgs;
CLI::App* traceCommand = nullptr;

struct ViewArgs {
  std::string file, size, view = "color", screenshot, demo;
  int frames = 0;
  bool noHud = false;
};
ViewArgs viewArgs;
CLI::App* viewCommand = nullptr;

int runTrace() {
  int px = 0, py = 0;
  char comma = 0;
  if (std::sscanf(traceArgs.pixel.c_str(), "%d%c%d", &px, &comma, &py) != 3 || comma != ',')
    return fail("--pixel: expected X,Y, got '" + traceArgs.pixel + "'");
  auto scene = loadScene(traceArgs.file);
  if (!scene) return fail(scene.error().toString());
  if (!traceArgs.size.empty() && !parseSize(traceArgs.size, &scene->width, &scene->height))
    return fail("--size: expected WxH, got '" + traceArgs.size + "'");
  if (px < 0 || py < 0 || px >= scene->width || py >= scene->height)
    return fail("--pixel: (" + std::to_string(px) + ", " + std::to_string(py) + ") is outside the " +
                std::to_string(scene->width) + "x" + std::to_string(scene->height) + " image");
  auto renderer = render::SceneRenderer::create(*scene);
  if (!renderer) return fail(renderer.error().toString());
  Device device;
  auto framebuffer = Framebuffer::create(scene->width, scene->height);
  // Image coordinates (the PNG's, y down) unless --window (GL's, y up).
  const int wy = traceArgs.window ? py : scene->height - 1 - py;
  inspect::PixelTrace trace(px, wy, framebuffer.get());
  device.setObserver(&trace);
  render::CameraView camera = render::cameraFromScene(scene->camera, float(scene->width) / float(scene->height));
  (*renderer)->render(device, *framebuffer, camera);
  device.setObserver(nullptr);
  if (traceArgs.json) {
    std::printf("%s", inspect::traceJson(trace, framebuffer.get()).c_str());
  } else {
    if (!traceArgs.window) std::printf("image pixel (%d, %d) = ", px, py);
    std::printf("%s", inspect::formatTrace(trace, framebuffer.get()).c_str());
  }
  return 0;
}

int runView() {
#if GLINT_HAVE_VIEWER
  auto view = inspect::parseView(viewArgs.view);
  if (!view) return fail("--view: unknown view '" + viewArgs.view + "' (one of " + inspect::viewNameList() + ")");
  auto scene = loadScene(viewArgs.file);
  if (!scene) return fail(scene.error().toString());
  if (!viewArgs.size.empty() && !parseSize(viewArgs.size, &scene->width, &scene->height))
    return fail("--size: expected WxH, got '" + viewArgs.size + "'");
  viewer::ViewerOptions options;
  options.view = *view;
  options.screenshot = viewArgs.screenshot;
  options.frames = viewArgs.frames;
  options.hud = !viewArgs.noHud;
  options.demo = viewArgs.demo;
  std::string error = viewer::runViewer(*scene, options);
  if (!error.empty()) return fail(error);
  return 0;
#else
  return fail("view: this glint was built without SDL2 (install libsdl2-dev and rebuild)");
#endif
}

}  // namespace

void registerInspectCommands(CLI::App& app) {
  traceCommand = app.add_subcommand("trace", "Pixel history: every fragment that reached one pixel and its fate");
  traceCommand->add_option("FILE", traceArgs.file, "Scene file or OBJ model; omit for the default scene");
  traceCommand->add_option("--pixel", traceArgs.pixel, "X,Y of the pixel (image coordinates, origin top-left)")->required();
  traceCommand->add_option("--size", traceArgs.size, "Image size WxH");
  traceCommand->add_flag("--window", traceArgs.window, "X,Y are GL window coordinates (origin bottom-left)");
  traceCommand->add_flag("--json", traceArgs.json, "Print JSON for tools");

  viewCommand = app.add_subcommand("view", "Live viewer (SDL2): orbit with the left mouse button, zoom with the wheel");
  viewCommand->add_option("FILE", viewArgs.file, "Scene file or OBJ model; omit for the default scene");
  viewCommand->add_option("--size", viewArgs.size, "Window size WxH");
  viewCommand->add_option("--view", viewArgs.view, "Initial debug view: " + inspect::viewNameList())->capture_default_str();
  viewCommand->add_option("--demo", viewArgs.demo, "Start with a built-in demo (glint demo --list) instead of the scene; N / B switch");
  viewCommand->add_option("--screenshot", viewArgs.screenshot,
                          "Write the window's contents to this PNG (after --frames frames, or on key P) ");
  viewCommand->add_option("--frames", viewArgs.frames, "Quit after this many frames (0: run until closed)");
  viewCommand->add_flag("--no-hud", viewArgs.noHud, "Start with the fps/statistics overlay hidden (key H toggles)");
}

int runInspectCommands() {
  if (traceCommand && traceCommand->parsed()) return runTrace();
  if (viewCommand && viewCommand->parsed()) return runView();
  return -1;
}

}  // namespace glint::cli
