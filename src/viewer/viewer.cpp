// The live viewer (see viewer.h).
#include "viewer/viewer.h"

#include <SDL.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <optional>

#include "inspect/canvas.h"
#include "inspect/statistics.h"
#include "io/png.h"
#include "render/scene_renderer.h"
#include "techniques/demos.h"

namespace glint::viewer {

namespace {

constexpr inspect::View kKeyViews[10] = {inspect::View::EarlyZ,  inspect::View::Color,     inspect::View::Depth,
                                         inspect::View::Stencil, inspect::View::Overdraw,  inspect::View::Normals,
                                         inspect::View::Uv,      inspect::View::Mip,       inspect::View::Triangles,
                                         inspect::View::Culled};

// Orbit around the scene camera's target: yaw about world y, pitch, distance.
struct Orbit {
  Vec3 target{0.0f}, up{0.0f, 1.0f, 0.0f};
  float yaw = 0.0f, pitch = 0.0f, distance = 1.0f;
  bool moved = false;

  static Orbit from(const scene::Camera& c) {
    Orbit o;
    o.target = Vec3(c.target[0], c.target[1], c.target[2]);
    o.up = Vec3(c.up[0], c.up[1], c.up[2]);
    const Vec3 d = Vec3(c.position[0], c.position[1], c.position[2]) - o.target;
    o.distance = std::max(length(d), 1e-3f);
    o.yaw = std::atan2(d.x, d.z);
    o.pitch = std::asin(std::clamp(d.y / o.distance, -1.0f, 1.0f));
    return o;
  }
  Vec3 eye() const {
    return target + Vec3(std::sin(yaw) * std::cos(pitch), std::sin(pitch), std::cos(yaw) * std::cos(pitch)) * distance;
  }
};

struct Sdl {
  SDL_Window* window = nullptr;
  SDL_Renderer* renderer = nullptr;
  SDL_Texture* texture = nullptr;
  ~Sdl() {
    if (texture) SDL_DestroyTexture(texture);
    if (renderer) SDL_DestroyRenderer(renderer);
    if (window) SDL_DestroyWindow(window);
    SDL_Quit();
  }
};

// What the window shows, read back from the renderer (the screen's pixels, not our buffer).
std::string writeScreenshot(const Sdl& sdl, int width, int height, const std::string& path) {
  io::Image8 image;
  image.width = width;
  image.height = height;
  image.rgba.resize(size_t(width) * size_t(height) * 4);
  if (SDL_RenderReadPixels(sdl.renderer, nullptr, SDL_PIXELFORMAT_ABGR8888, image.rgba.data(), width * 4) != 0)
    return std::string("screenshot: ") + SDL_GetError();
  for (size_t i = 3; i < image.rgba.size(); i += 4) image.rgba[i] = 255;
  auto written = io::writePng(path, image);
  if (!written) return written.error().toString();
  std::printf("screenshot: %s\n", path.c_str());
  std::fflush(stdout);
  return "";
}

// One frame of demo `name` at the window's size, as `glint demo NAME --view VIEW` renders it.
io::Result<io::Image8> renderDemoView(const std::string& name, int width, int height, int frame, inspect::View view,
                                      Device& device) {
  techniques::DemoOptions o;
  o.width = width;
  o.height = height;
  o.frame = frame;
  o.debugShading = inspect::viewShading(view);
  std::optional<inspect::ViewCapture> capture;
  if (view != inspect::View::Color)
    o.onImageTarget = [&](Framebuffer& target) { capture.emplace(view, device, target); };
  auto result = techniques::runDemo(name, o, device);
  if (!result) return result.error();
  if (capture && result->framebuffer) return capture->finish();
  return std::move(result->image);
}

}  // namespace

std::string runViewer(const scene::SceneDescription& scene, const ViewerOptions& options) {
  auto renderer = render::SceneRenderer::create(scene);
  if (!renderer) return renderer.error().toString();
  const int width = scene.width, height = scene.height;

  if (SDL_Init(SDL_INIT_VIDEO) != 0) return std::string("SDL: ") + SDL_GetError();
  Sdl sdl;
  sdl.window = SDL_CreateWindow("glint view", 0, 0, width, height, SDL_WINDOW_SHOWN);
  if (!sdl.window) return std::string("SDL window: ") + SDL_GetError();
  sdl.renderer = SDL_CreateRenderer(sdl.window, -1, SDL_RENDERER_SOFTWARE);
  if (!sdl.renderer) return std::string("SDL renderer: ") + SDL_GetError();
  // RGBA bytes in memory (io::Image8's layout) are ABGR8888 on little-endian machines.
  sdl.texture = SDL_CreateTexture(sdl.renderer, SDL_PIXELFORMAT_ABGR8888, SDL_TEXTUREACCESS_STREAMING, width, height);
  if (!sdl.texture) return std::string("SDL texture: ") + SDL_GetError();

  // What is shown: -1 the scene, else an index into the demo list (N / B step through both).
  const auto demos = techniques::demoList();
  int source = -1;
  if (!options.demo.empty()) {
    for (size_t i = 0; i < demos.size(); ++i)
      if (options.demo == demos[i].name) source = int(i);
    if (source < 0) {
      std::string known;
      for (const techniques::DemoInfo& d : demos) known += std::string(known.empty() ? "" : ", ") + d.name;
      return "--demo: unknown demo '" + options.demo + "' (known: " + known + ")";
    }
  }
  int demoFrame = 0;  // animation frame of the demo shown, from 0 when it is selected

  Device device;
  device.setDetailedStatistics(true);
  auto framebuffer = Framebuffer::create(width, height);
  const float aspect = float(width) / float(height);
  const render::CameraView sceneCamera = render::cameraFromScene(scene.camera, aspect);
  Orbit orbit = Orbit::from(scene.camera);
  inspect::View view = options.view;
  bool hud = options.hud, dragging = false, running = true;
  int frame = 0;
  double fps = 0.0;
  auto last = std::chrono::steady_clock::now();

  while (running) {
    bool screenshot = false;
    SDL_Event e;
    while (SDL_PollEvent(&e)) {
      switch (e.type) {
        case SDL_QUIT: running = false; break;
        case SDL_MOUSEBUTTONDOWN:
          if (e.button.button == SDL_BUTTON_LEFT) dragging = true;
          break;
        case SDL_MOUSEBUTTONUP:
          if (e.button.button == SDL_BUTTON_LEFT) dragging = false;
          break;
        case SDL_MOUSEMOTION:
          if (dragging && (e.motion.xrel || e.motion.yrel)) {
            orbit.yaw -= float(e.motion.xrel) * 0.01f;
            orbit.pitch = std::clamp(orbit.pitch + float(e.motion.yrel) * 0.01f, -1.5f, 1.5f);
            orbit.moved = true;
          }
          break;
        case SDL_MOUSEWHEEL:
          if (e.wheel.y) {
            orbit.distance *= std::pow(0.9f, float(e.wheel.y));
            orbit.moved = true;
          }
          break;
        case SDL_KEYDOWN: {
          const SDL_Keycode k = e.key.keysym.sym;
          if (k >= SDLK_0 && k <= SDLK_9) view = kKeyViews[k - SDLK_0];
          if (k == SDLK_v) view = inspect::kAllViews[(int(view) + 1) % std::size(inspect::kAllViews)];
          if (k == SDLK_h) hud = !hud;
          if (k == SDLK_n || k == SDLK_b) {
            const int count = int(demos.size()) + 1;  // the scene and each demo
            source = (source + 1 + (k == SDLK_n ? 1 : count - 1)) % count - 1;
            demoFrame = 0;
          }
          if (k == SDLK_r) orbit = Orbit::from(scene.camera);
          if (k == SDLK_p && !options.screenshot.empty()) screenshot = true;
          if (k == SDLK_q || k == SDLK_ESCAPE) running = false;
          break;
        }
        default: break;
      }
    }
    if (!running) break;

    device.resetStatistics();
    io::Image8 image;
    if (source < 0) {
      render::CameraView camera = sceneCamera;
      if (orbit.moved) {
        camera.eye = orbit.eye();
        camera.viewFromWorld = lookAt(camera.eye, orbit.target, orbit.up);
      }
      image = inspect::renderSceneView(**renderer, device, *framebuffer, camera, view);
    } else {
      auto shown = renderDemoView(demos[size_t(source)].name, width, height, demoFrame++,
                                  view, device);
      if (!shown) return shown.error().toString();
      image = std::move(*shown);
    }
    const Statistics stats = device.statistics();

    const auto now = std::chrono::steady_clock::now();
    const double seconds = std::chrono::duration<double>(now - last).count();
    last = now;
    fps = fps == 0.0 ? 1.0 / std::max(seconds, 1e-6) : fps * 0.8 + 0.2 / std::max(seconds, 1e-6);
    if (hud) {
      char title[160];
      std::snprintf(title, sizeof title, "%.1f FPS  %s  VIEW %s  (KEYS 0-9 V N B H R P Q)", fps,
                    source < 0 ? "SCENE" : demos[size_t(source)].name, inspect::viewName(view));
      const std::string text = std::string(title) + "\n" + inspect::formatStatisticsShort(stats);
      const int h = 5 * inspect::kLineAdvance + 6;
      inspect::shadeRect(image, 0, height - h, width, h, inspect::Rgb{0, 0, 0}, 0.65f);
      inspect::drawText(image, 4, height - h + 4, text, inspect::Rgb{255, 255, 160});
    }
    SDL_UpdateTexture(sdl.texture, nullptr, image.rgba.data(), width * 4);
    SDL_RenderClear(sdl.renderer);
    SDL_RenderCopy(sdl.renderer, sdl.texture, nullptr, nullptr);
    ++frame;
    const bool lastFrame = options.frames > 0 && frame >= options.frames;
    if ((screenshot || (lastFrame && !options.screenshot.empty()))) {
      std::string error = writeScreenshot(sdl, width, height, options.screenshot);
      if (!error.empty()) return error;
    }
    SDL_RenderPresent(sdl.renderer);
    if (lastFrame) break;
  }
  return "";
}

}  // namespace glint::viewer
