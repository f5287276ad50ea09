// glint_scenes: the OSMesa scene benchmark driver. Creates a 1280x720 RGBA8 OSMesa context with
// 24-bit depth and 8-bit stencil, runs one scene (scene_*.cpp) through warm-up and timed frames
// (each ending in glFinish), and prints a human line plus one machine-readable `BENCH {json}` line
// for bench/run. Links the system libOSMesa.so.8; LD_LIBRARY_PATH=<glint build>/lib swaps in glint,
// and the JSON names the library that was really loaded so the caller can check.
#include "scene.h"

#include <GL/osmesa.h>
#include <dlfcn.h>
#include <png.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <functional>
#include <string>
#include <vector>

namespace {

constexpr int kWidth = 1280;
constexpr int kHeight = 720;

struct SceneEntry {
  const char* name;
  const char* description;
  std::function<std::unique_ptr<bench::Scene>()> make;
};

const std::vector<SceneEntry>& sceneTable() {
  static const std::vector<SceneEntry> table = {
      {"triangles", "1M+ small lit triangles, glDrawElements from client arrays",
       [] { return bench::makeTrianglesScene(false); }},
      {"triangles-vbo", "1M+ small lit triangles, glDrawElements from buffer objects",
       [] { return bench::makeTrianglesScene(true); }},
      {"fill", "16 full-screen bilinear textured quads, MODULATE, alpha-blended",
       [] { return bench::makeFillScene(); }},
      {"depth-b2f", "16 full-screen Gouraud quads, depth-tested, back to front",
       [] { return bench::makeDepthScene(false); }},
      {"depth-f2b", "16 full-screen Gouraud quads, depth-tested, front to back (early-z)",
       [] { return bench::makeDepthScene(true); }},
      {"particles", "20000 blended textured sprites, ~10x overdraw, depth test, no depth writes",
       [] { return bench::makeParticlesScene(); }},
      {"texmin", "grazing-angle floor, trilinear (LINEAR_MIPMAP_LINEAR)",
       [] { return bench::makeTexminScene(GL_LINEAR_MIPMAP_LINEAR); }},
      {"texmin-lmn", "grazing-angle floor, LINEAR_MIPMAP_NEAREST",
       [] { return bench::makeTexminScene(GL_LINEAR_MIPMAP_NEAREST); }},
      {"reflection", "stencil planar mirror: object twice, translucent textured floor",
       [] { return bench::makeReflectionScene(); }},
      {"drawcalls", "10000 glBegin/glEnd batches with state changes between them",
       [] { return bench::makeDrawcallsScene(false); }},
      {"drawcalls-list", "the drawcalls batches, each compiled into a display list",
       [] { return bench::makeDrawcallsScene(true); }},
      {"gears", "the classic three gears, flat-shaded and lit, display lists",
       [] { return bench::makeGearsScene(); }},
      {"glsl-phong", "GLSL: 2 full-screen passes of per-pixel Phong, 2 lights, shader-made normals",
       [] { return bench::makeGlslPhongScene(); }},
      {"glsl-noise", "GLSL: 1 full-screen pass of 4-octave 3D value noise (marble)",
       [] { return bench::makeGlslNoiseScene(); }},
      {"glsl-texture", "GLSL: 2 full-screen passes of 8 trilinear lookups per pixel, 2 textures",
       [] { return bench::makeGlslTextureScene(); }},
      {"glsl-vertex", "GLSL: 512x512 grid (524288 triangles) displaced and lit in the vertex shader",
       [] { return bench::makeGlslVertexScene(); }},
  };
  return table;
}

struct Options {
  std::string scene;
  double warmupSeconds = 0.25;
  double seconds = 0.6;
  int minFrames = 3;
  int fixedFrames = 0;  // when > 0, time exactly this many frames
  std::vector<std::string> outputs;
};

void printUsage() {
  std::fprintf(stderr,
               "usage: glint_scenes SCENE [--seconds S] [--warmup S] [--min-frames N] [--frames N]\n"
               "                          [--out FILE.png|FILE.ppm]...\n"
               "       glint_scenes --list\n"
               "Renders SCENE at %dx%d through libOSMesa and prints a BENCH {json} line.\n",
               kWidth, kHeight);
}

bool parseOptions(int argc, char** argv, Options& options) {
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    auto value = [&]() -> const char* { return i + 1 < argc ? argv[++i] : nullptr; };
    if (arg == "--list") {
      for (const SceneEntry& entry : sceneTable()) std::printf("%-15s %s\n", entry.name, entry.description);
      std::exit(0);
    } else if (arg == "--seconds" || arg == "--warmup" || arg == "--min-frames" || arg == "--frames" ||
               arg == "--out") {
      const char* text = value();
      if (!text) return false;
      if (arg == "--seconds") options.seconds = std::atof(text);
      if (arg == "--warmup") options.warmupSeconds = std::atof(text);
      if (arg == "--min-frames") options.minFrames = std::max(1, std::atoi(text));
      if (arg == "--frames") options.fixedFrames = std::max(1, std::atoi(text));
      if (arg == "--out") options.outputs.emplace_back(text);
    } else if (!arg.empty() && arg[0] != '-' && options.scene.empty()) {
      options.scene = arg;
    } else {
      return false;
    }
  }
  return !options.scene.empty();
}

// The framebuffer holds rows bottom-up (OSMESA_Y_UP); images are written top-down, RGB only
// because blending leaves alpha below 255 and viewers would show the frame translucent.
std::vector<uint8_t> topDownRgb(const std::vector<uint8_t>& rgba) {
  std::vector<uint8_t> rgb(static_cast<size_t>(kWidth) * kHeight * 3);
  for (int y = 0; y < kHeight; ++y) {
    const uint8_t* source = &rgba[static_cast<size_t>(kHeight - 1 - y) * kWidth * 4];
    uint8_t* target = &rgb[static_cast<size_t>(y) * kWidth * 3];
    for (int x = 0; x < kWidth; ++x) {
      target[3 * x + 0] = source[4 * x + 0];
      target[3 * x + 1] = source[4 * x + 1];
      target[3 * x + 2] = source[4 * x + 2];
    }
  }
  return rgb;
}

bool writePpm(const std::string& path, const std::vector<uint8_t>& rgb) {
  FILE* file = std::fopen(path.c_str(), "wb");
  if (!file) return false;
  std::fprintf(file, "P6\n%d %d\n255\n", kWidth, kHeight);
  const bool written = std::fwrite(rgb.data(), 1, rgb.size(), file) == rgb.size();
  return std::fclose(file) == 0 && written;
}

bool writePng(const std::string& path, const std::vector<uint8_t>& rgb) {
  png_image image;
  std::memset(&image, 0, sizeof image);
  image.version = PNG_IMAGE_VERSION;
  image.width = kWidth;
  image.height = kHeight;
  image.format = PNG_FORMAT_RGB;
  return png_image_write_to_file(&image, path.c_str(), 0, rgb.data(), kWidth * 3, nullptr) != 0;
}

bool writeImage(const std::string& path, const std::vector<uint8_t>& rgba) {
  const std::vector<uint8_t> rgb = topDownRgb(rgba);
  const bool isPpm = path.size() > 4 && path.compare(path.size() - 4, 4, ".ppm") == 0;
  return isPpm ? writePpm(path, rgb) : writePng(path, rgb);
}

// The shared object that provides OSMesaCreateContextExt in this process: Mesa's or glint's.
std::string loadedLibraryPath() {
  void* symbol = dlsym(RTLD_DEFAULT, "OSMesaCreateContextExt");
  Dl_info info;
  if (symbol && dladdr(symbol, &info) && info.dli_fname) return info.dli_fname;
  return "unknown";
}

std::string jsonEscape(const char* text) {
  std::string result;
  for (const char* p = text ? text : ""; *p; ++p) {
    const unsigned char c = static_cast<unsigned char>(*p);
    if (c == '"' || c == '\\') {
      result += '\\';
      result += static_cast<char>(c);
    } else if (c < 0x20) {
      char escaped[8];
      std::snprintf(escaped, sizeof escaped, "\\u%04x", c);
      result += escaped;
    } else {
      result += static_cast<char>(c);
    }
  }
  return result;
}

const char* glString(GLenum name) {
  const GLubyte* value = glGetString(name);
  return value ? reinterpret_cast<const char*>(value) : "";
}

}  // namespace

int main(int argc, char** argv) {
  Options options;
  if (!parseOptions(argc, argv, options)) {
    printUsage();
    return 2;
  }
  const auto entry = std::find_if(sceneTable().begin(), sceneTable().end(),
                                  [&](const SceneEntry& e) { return options.scene == e.name; });
  if (entry == sceneTable().end()) {
    std::fprintf(stderr, "glint_scenes: unknown scene '%s' (try --list)\n", options.scene.c_str());
    return 2;
  }

  OSMesaContext context = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, nullptr);
  if (!context) {
    std::fprintf(stderr, "glint_scenes: OSMesaCreateContextExt failed\n");
    return 1;
  }
  std::vector<uint8_t> framebuffer(static_cast<size_t>(kWidth) * kHeight * 4);
  if (!OSMesaMakeCurrent(context, framebuffer.data(), GL_UNSIGNED_BYTE, kWidth, kHeight)) {
    std::fprintf(stderr, "glint_scenes: OSMesaMakeCurrent failed\n");
    OSMesaDestroyContext(context);
    return 1;
  }

  std::unique_ptr<bench::Scene> scene = entry->make();
  scene->setup(kWidth, kHeight);

  using Clock = std::chrono::steady_clock;
  auto secondsSince = [](Clock::time_point start) {
    return std::chrono::duration<double>(Clock::now() - start).count();
  };
  int frameIndex = 0;
  const Clock::time_point warmupStart = Clock::now();
  do {
    scene->drawFrame(frameIndex++);
    glFinish();
  } while (frameIndex < 2 || secondsSince(warmupStart) < options.warmupSeconds);

  int timedFrames = 0;
  const Clock::time_point timedStart = Clock::now();
  double elapsed = 0.0;
  for (;;) {
    scene->drawFrame(frameIndex++);
    glFinish();
    ++timedFrames;
    elapsed = secondsSince(timedStart);
    if (options.fixedFrames > 0 ? timedFrames >= options.fixedFrames
                                : timedFrames >= options.minFrames && elapsed >= options.seconds) {
      break;
    }
  }
  const GLenum error = glGetError();

  // The saved frame uses a fixed frame index so both libraries draw exactly the same picture.
  if (!options.outputs.empty()) {
    scene->drawFrame(0);
    glFinish();
    for (const std::string& path : options.outputs) {
      if (!writeImage(path, framebuffer)) {
        std::fprintf(stderr, "glint_scenes: cannot write %s\n", path.c_str());
        OSMesaDestroyContext(context);
        return 1;
      }
    }
  }

  const bench::FrameWork work = scene->work();
  const double fps = timedFrames / elapsed;
  const double metric = work.amount * fps / 1e6;
  const double bytesPerSecond = work.bytesTouched * fps;
  const char* lpThreads = std::getenv("LP_NUM_THREADS");
  const char* glintThreads = std::getenv("GLINT_THREADS");
  const std::string library = loadedLibraryPath();
  std::printf("%-15s %8.2f fps  %10.2f %-9s (%d frames in %.3f s) on %s\n", entry->name, fps, metric,
              work.unit, timedFrames, elapsed, glString(GL_RENDERER));
  std::printf(
      "BENCH {\"scene\":\"%s\",\"width\":%d,\"height\":%d,\"frames\":%d,\"seconds\":%.6f,"
      "\"fps\":%.4f,\"unit\":\"%s\",\"metric\":%.4f,\"work_per_frame\":%.0f,"
      "\"bytes_per_frame\":%.0f,\"bytes_per_second\":%.0f,\"gl_error\":%u,"
      "\"renderer\":\"%s\",\"vendor\":\"%s\",\"version\":\"%s\",\"library\":\"%s\","
      "\"lp_num_threads\":\"%s\",\"glint_threads\":\"%s\"}\n",
      entry->name, kWidth, kHeight, timedFrames, elapsed, fps, work.unit, metric, work.amount,
      work.bytesTouched, bytesPerSecond, static_cast<unsigned>(error),
      jsonEscape(glString(GL_RENDERER)).c_str(), jsonEscape(glString(GL_VENDOR)).c_str(),
      jsonEscape(glString(GL_VERSION)).c_str(), jsonEscape(library.c_str()).c_str(),
      jsonEscape(lpThreads ? lpThreads : "").c_str(), jsonEscape(glintThreads ? glintThreads : "").c_str());
  std::fflush(stdout);

  scene.reset();
  OSMesaDestroyContext(context);
  return error == GL_NO_ERROR ? 0 : 3;
}
