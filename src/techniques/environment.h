// Environment mapping: cube maps made procedurally (sky, sun, horizon towers, a grid on the
// ground), loaded from six PNGs, or re-rendered from a point of the scene (dynamic cube maps, six
// 90-degree views into the faces of a cube texture); GL 1.x sphere maps made from a cube map; a
// skybox; and the surface shaders that look the environment up per pixel: mirror reflection,
// refraction (Snell's law, total internal reflection, dispersion), and Fresnel-weighted glass.
// Consumes the public API (textures, sampling, draws) and render::SceneRenderer for dynamic maps.
// Called by the demos and by user programs.
#pragma once

#include <array>
#include <memory>
#include <optional>
#include <string>

#include "glint/pipeline.h"
#include "io/error.h"
#include "io/mesh.h"
#include "render/scene_renderer.h"

namespace glint::techniques {

// The unit direction through face-local (s, t) in [0, 1] of cube face `face` (GL order +X, -X,
// +Y, -Y, +Z, -Z): the inverse of GL 1.5 Table 3.19, so selectCubeFace(cubeFaceDirection(f, s, t))
// gives back (f, s, t).
Vec3 cubeFaceDirection(int face, float s, float t);
// The camera at `centre` that renders face `face` of a cube map: 90-degree square frustum looking
// along the face's major axis, oriented so that window (x, y) maps to the face's (s, t).
render::CameraView cubeFaceCamera(Vec3 centre, int face, float zNear, float zFar);

// The procedural environment's colour seen along a unit world direction (y up).
Vec3 skyColor(Vec3 direction);
// A cube map of the procedural environment, size x size per face, with a full mip chain.
Texture makeSkyCubeMap(int size);
// A cube map from six PNG files in GL face order, each square and of one size; mipmapped.
io::Result<Texture> loadCubeMap(const std::array<std::string, 6>& paths);
// The sampler environment maps use: trilinear, clamped within faces.
SamplerState cubeMapSampler();

// The GL 1.x sphere map (GL_SPHERE_MAP texgen, GL 1.5 section 2.11.4) of a cube map as seen by a
// camera whose eye-to-world rotation is `worldFromEye`: texel (s, t) holds the environment along
// the reflection of the eye ray (0, 0, -1) about the normal (x, y, sqrt(1 - x^2 - y^2)),
// x = 2s - 1, y = 2t - 1. Texels outside the unit disc repeat the rim. Mipmapped.
Texture makeSphereMap(const Texture& cube, int size, const Mat4& worldFromEye);

// Draws the cube map as the background (a full-screen triangle, no depth test or writes). With
// debug shading the sky shows its level of detail in the mip view and is left out of the normals
// and uv views (it has neither), so the clear colour shows there.
void drawSkybox(Device& device, Framebuffer& target, const render::CameraView& camera, const Texture& cube,
                render::DebugShading debug = render::DebugShading::None);

enum class SurfaceModel : uint8_t {
  Reflect,         // mirror: the environment along reflect(I, N)
  Refract,         // glass: the environment along the refracted ray (TIR: reflected)
  FresnelExact,    // reflection and refraction mixed by the exact dielectric Fresnel equations
  FresnelSchlick,  // ... by Schlick's approximation
  SphereMap,       // mirror through a GL 1.x sphere map, texture coordinates per vertex
};

struct SurfaceMaterial {
  SurfaceModel model = SurfaceModel::Reflect;
  Vec3 tint{1.0f, 1.0f, 1.0f};  // multiplies the reflected colour (metal colour)
  Vec3 refractTint{1.0f, 1.0f, 1.0f};
  float outsideIndex = 1.0f;             // refractive index around the object
  Vec3 insideIndex{1.5f, 1.5f, 1.5f};   // per channel: different values give dispersion
  // Spheres: follow the refracted ray to its exit through the back of the sphere and refract it
  // again there (exact for a sphere); otherwise only the entry interface bends the ray.
  std::optional<Vec4> sphere;  // centre xyz, radius w (world)
  const Texture* sphereMap = nullptr;
  // Refract: lanes in total internal reflection are tinted by this colour (alpha = strength) so
  // the region is visible in a lecture; alpha 0 leaves them plain.
  Vec4 totalInternalReflectionMark{0.0f, 0.0f, 0.0f, 0.0f};
};

// Draws a mesh with an environment-mapped surface (depth tested against what is there). With
// debug shading: the world normal, the sphere-map coordinates as uv (the cube-map models have
// none), and the level of detail of the surface's main lookup (the reflected direction, the
// refracted one for the glass models, the sphere map).
void drawEnvironmentMapped(Device& device, Framebuffer& target, const render::CameraView& camera,
                           const io::Mesh& mesh, const Mat4& worldFromObject, const Texture& cube,
                           const SurfaceMaterial& material, render::DebugShading debug = render::DebugShading::None);

// A cube map re-rendered from a point: six views of a scene (with the skybox behind) into the
// faces of a cube texture, then mipmapped.
class DynamicCubeMap {
 public:
  explicit DynamicCubeMap(int size);
  DynamicCubeMap(const DynamicCubeMap&) = delete;
  DynamicCubeMap& operator=(const DynamicCubeMap&) = delete;

  // Renders the scene from `centre` (options.skipObjects should hold the object that will
  // reflect the map); background from `sky` when given.
  void render(Device& device, render::SceneRenderer& scene, Vec3 centre, const Texture* sky,
              render::RenderOptions options = {}, float zNear = 0.05f, float zFar = 200.0f);
  const Texture& texture() const { return texture_; }
  int size() const { return size_; }

 private:
  int size_;
  Texture texture_;
  std::array<std::unique_ptr<Framebuffer>, kCubeFaces> faces_;
};

}  // namespace glint::techniques
