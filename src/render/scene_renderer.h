// Draws a SceneDescription with glint's public API: per-pixel Phong (Blinn-Phong) shading of every
// object with up to 8 lights, diffuse textures with mipmaps, alpha-blended objects after the
// opaque ones, back to front. The CLI renders scene files with it and the techniques (mirrors,
// environment maps) render the scene from other viewpoints with it, so the options carry what
// they need: an extra world-space transform (a reflection), a clip plane, winding flip, and
// stencil state.
// Consumes: scene::SceneDescription (src/scene). Produces: draw calls on a glint::Device.
#pragma once

#include <array>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "glint/pipeline.h"
#include "io/error.h"
#include "scene/scene_file.h"

namespace glint::render {

struct CameraView {
  Mat4 viewFromWorld = Mat4::identity();
  Mat4 clipFromView = Mat4::identity();
  Vec3 eye{0.0f, 0.0f, 0.0f};
};

// The scene's own camera for an image of the given aspect ratio.
CameraView cameraFromScene(const scene::Camera& camera, float aspect);

// Debug views (src/inspect): what the fragment shader writes instead of lit colour.
//   Normals: world normal * 0.5 + 0.5; Uv: fract(u), fract(v), 0; MipLevel: (lambda / 16, 1 if
//   textured else 0, 0) with lambda the level of detail the sampler computes (section 3.8.8),
//   clamped to the texture's levels. Alpha is 1 (every object drawn as opaque).
enum class DebugShading : uint8_t { None, Normals, Uv, MipLevel };

// What a shader knows about the surface it shades, for the debug views. Every shader that honours
// DebugShading (the scene renderer's, the techniques' and the demos') fills one and writes
// debugColor() instead of its lit colour.
struct DebugSurface {
  Vec3v normal{simd::Float(0.0f)};  // world space, any length; zero where the shader has none
  bool hasUv = false;
  Vec2v uv{simd::Float(0.0f)};  // texture coordinates (hasUv)
  // The texture whose level of detail the mip view shows, sampled at `coords`: (s, t, 0) for 2D
  // textures, the direction for cube maps. Null: untextured.
  const Texture* texture = nullptr;
  SamplerState sampler;
  Vec3v coords{simd::Float(0.0f)};
};
// The colour `shading` writes for the surface (see DebugShading; untextured surfaces read (0, 0)
// in the uv view and grey in the mip view).
Vec4v debugColor(DebugShading shading, const DebugSurface& surface);

struct RenderOptions {
  // Applied to every object after its own transform (e.g. a mirror's reflection).
  Mat4 worldTransform = Mat4::identity();
  // Reflections reverse the winding of everything they draw.
  bool flipWinding = false;
  // World-space plane (a, b, c, d): only points with a x + b y + c z + d >= 0 are drawn.
  std::optional<Vec4> clipPlane;
  // Stencil state used for every draw (test off by default).
  bool stencilTest = false;
  StencilFace stencil;
  // Objects (by index) not to draw, e.g. the mirror itself in its own reflection.
  std::vector<int> skipObjects;
  bool clearColor = true;
  bool clearDepth = true;
  bool clearStencil = true;
  // Scale on every light's intensity and on the ambient light (e.g. dimmer reflections).
  float lightScale = 1.0f;
};

class SceneRenderer {
 public:
  // Loads every object's geometry and every texture; fails with the file error of the first that
  // cannot be read.
  static io::Result<std::unique_ptr<SceneRenderer>> create(const scene::SceneDescription& scene);
  ~SceneRenderer();

  const scene::SceneDescription& scene() const { return scene_; }

  // Draws the scene into `target` and flushes the device.
  void render(Device& device, Framebuffer& target, const CameraView& camera, const RenderOptions& options = {});

  // Debug shading for every later render() (None: lit colour). The techniques drawing around this
  // renderer (mirror surfaces, environment-mapped objects) read it so that their own shaders
  // write the same view.
  void setDebugShading(DebugShading shading) { debugShading_ = shading; }
  DebugShading debugShading() const { return debugShading_; }

  // World-space bounds of object i's geometry (after its transform).
  std::array<Vec3, 2> objectBounds(int object) const;

  struct GpuTexture;
  struct GpuMesh;

 private:
  explicit SceneRenderer(scene::SceneDescription scene);

  scene::SceneDescription scene_;
  std::vector<std::unique_ptr<GpuMesh>> meshes_;        // one per object
  std::vector<std::unique_ptr<GpuTexture>> textures_;  // owned, shared by materials
  std::vector<const GpuTexture*> sceneTextures_;       // per scene material (null: untextured)
  DebugShading debugShading_ = DebugShading::None;
};

// A mesh as vertex input: attribute 0 = position (xyz), 1 = normal (xyz), 2 = texcoord (uv; reads
// (0, 0, 0, 1) when the mesh has none), and its whole index list as 32-bit indices. The views point
// into `mesh`, which must outlive the draw.
struct MeshInput {
  std::array<VertexAttribute, 3> attributes;
  IndexInput indices;
};
MeshInput meshInput(const io::Mesh& mesh);

// The framebuffer's colour attachment 0 as an 8-bit image with rows top-down (PNG order).
io::Image8 readColor(const Framebuffer& framebuffer);

}  // namespace glint::render
