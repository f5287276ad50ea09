// The contract between the scene harness (main.cpp) and each benchmark scene (scene_*.cpp).
// A scene sets up its GL state and data once, then draws whole frames on request; the harness
// owns the OSMesa context, the clock, glFinish and the output. Scenes use only OpenGL 1.x
// entry points from Debian's <GL/gl.h> / <GL/glext.h>, so the same binary runs on Mesa and glint.
#pragma once

#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>
#include <GL/glext.h>

#include <memory>
#include <string>

namespace bench {

// What one frame costs: `amount` units of work (triangles or pixels, in millions per second once
// divided by frame time) and, where the scene is framebuffer-bound, the bytes it must move.
struct FrameWork {
  double amount = 0.0;             // work units per frame (e.g. triangles submitted)
  const char* unit = "Mtris/s";    // how amount*fps/1e6 is labelled
  double bytesTouched = 0.0;       // bandwidth model per frame; 0 when the scene has none
};

class Scene {
 public:
  virtual ~Scene() = default;
  // Called once with the context current; creates textures, lists, buffers, sets fixed state.
  virtual void setup(int width, int height) = 0;
  // Draws one complete frame (including its clear). The harness calls glFinish afterwards.
  // frameIndex drives animation; the same index always produces the same image.
  virtual void drawFrame(int frameIndex) = 0;
  virtual FrameWork work() const = 0;
};

std::unique_ptr<Scene> makeTrianglesScene(bool useBufferObjects);
std::unique_ptr<Scene> makeFillScene();
std::unique_ptr<Scene> makeDepthScene(bool frontToBack);
std::unique_ptr<Scene> makeParticlesScene();
std::unique_ptr<Scene> makeTexminScene(GLenum minFilter);
std::unique_ptr<Scene> makeReflectionScene();
std::unique_ptr<Scene> makeDrawcallsScene(bool useDisplayLists);
std::unique_ptr<Scene> makeGearsScene();
// GLSL programs through the GL 2.0 shader entry points (scene_glsl.cpp).
std::unique_ptr<Scene> makeGlslPhongScene();
std::unique_ptr<Scene> makeGlslNoiseScene();
std::unique_ptr<Scene> makeGlslTextureScene();
std::unique_ptr<Scene> makeGlslVertexScene();

}  // namespace bench
