// Environment maps and the surfaces that reflect or refract them (see environment.h).
#include "techniques/environment.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <vector>

#include "io/png.h"
#include "techniques/optics.h"

namespace glint::techniques {

using simd::Float;
using simd::Mask;

namespace {

Vec3v broadcast(Vec3 v) { return Vec3v(Float(v.x), Float(v.y), Float(v.z)); }

float smoothstep(float e0, float e1, float x) {
  const float t = std::clamp((x - e0) / (e1 - e0), 0.0f, 1.0f);
  return t * t * (3.0f - 2.0f * t);
}

uint8_t toUnorm8(float v) { return uint8_t(std::clamp(v, 0.0f, 1.0f) * 255.0f + 0.5f); }

}  // namespace

Vec3 cubeFaceDirection(int face, float s, float t) {
  // Table 3.19: s = (sc / |ma| + 1) / 2, t = (tc / |ma| + 1) / 2; with |ma| = 1, solve for r.
  const float sc = 2.0f * s - 1.0f, tc = 2.0f * t - 1.0f;
  Vec3 r;
  switch (face) {
    case 0: r = Vec3(1.0f, -tc, -sc); break;   // +X: sc = -rz, tc = -ry
    case 1: r = Vec3(-1.0f, -tc, sc); break;   // -X: sc = +rz, tc = -ry
    case 2: r = Vec3(sc, 1.0f, tc); break;     // +Y: sc = +rx, tc = +rz
    case 3: r = Vec3(sc, -1.0f, -tc); break;   // -Y: sc = +rx, tc = -rz
    case 4: r = Vec3(sc, -tc, 1.0f); break;    // +Z: sc = +rx, tc = -ry
    default: r = Vec3(-sc, -tc, -1.0f); break; // -Z: sc = -rx, tc = -ry
  }
  return normalize(r);
}

render::CameraView cubeFaceCamera(Vec3 centre, int face, float zNear, float zFar) {
  // Window x grows with s and window y with t: right = dir(1, .5) - dir(.5, .5), up likewise.
  const Vec3 forward = cubeFaceDirection(face, 0.5f, 0.5f);
  const Vec3 up = cubeFaceDirection(face, 0.5f, 1.0f) - forward;
  render::CameraView view;
  view.eye = centre;
  view.viewFromWorld = lookAt(centre, centre + forward, normalize(up));
  view.clipFromView = perspective(90.0f, 1.0f, zNear, zFar);
  return view;
}

Vec3 skyColor(Vec3 d) {
  const Vec3 horizon(0.86f, 0.89f, 0.93f);
  const float azimuth = std::atan2(d.x, -d.z);  // 0 toward -z, increasing toward +x
  if (d.y >= 0.0f) {
    const Vec3 zenith(0.18f, 0.36f, 0.78f);
    Vec3 c = mix(horizon, zenith, std::pow(d.y, 0.55f));
    // Towers on the horizon in four colours, so reflections show which way is which.
    struct Tower {
      float azimuth, halfWidth, height;
      Vec3 color;
    };
    static const Tower kTowers[] = {
        {0.55f, 0.07f, 0.20f, {0.85f, 0.20f, 0.15f}},  {1.57f, 0.10f, 0.16f, {0.20f, 0.65f, 0.25f}},
        {3.14f, 0.06f, 0.24f, {0.95f, 0.75f, 0.15f}},  {-1.57f, 0.09f, 0.18f, {0.55f, 0.25f, 0.75f}},
        {-0.35f, 0.04f, 0.12f, {0.30f, 0.30f, 0.35f}}, {-0.9f, 0.05f, 0.14f, {0.30f, 0.30f, 0.35f}},
        {2.3f, 0.05f, 0.12f, {0.30f, 0.30f, 0.35f}},   {-2.4f, 0.06f, 0.13f, {0.30f, 0.30f, 0.35f}},
    };
    for (const Tower& t : kTowers) {
      float da = std::fabs(std::remainder(azimuth - t.azimuth, 6.2831853f));
      if (da < t.halfWidth && d.y < t.height) {
        // Window rows make the towers readable when distorted.
        const bool window = std::fmod(d.y * 60.0f, 1.0f) > 0.6f && std::fmod((da / t.halfWidth) * 3.0f, 1.0f) > 0.45f;
        c = window ? t.color * 0.55f + Vec3(0.35f) : t.color;
      }
    }
    // The sun and its glow.
    const Vec3 sun = normalize(Vec3(0.45f, 0.55f, -0.70f));
    const float cs = dot(d, sun);
    c = c + Vec3(1.0f, 0.9f, 0.7f) * (0.35f * std::pow(std::max(cs, 0.0f), 64.0f));
    if (cs > 0.9985f) c = Vec3(1.0f, 0.97f, 0.88f) * 1.0f;
    return c;
  }
  // Ground: a plane one unit below with a grid of 0.2-unit cells, fading into haze at the horizon.
  const float dist = 1.0f / std::max(-d.y, 1e-4f);
  const float gx = d.x * dist * 5.0f, gz = d.z * dist * 5.0f;
  const bool checker = (int(std::floor(gx)) + int(std::floor(gz))) & 1;
  Vec3 g = checker ? Vec3(0.42f, 0.40f, 0.36f) : Vec3(0.62f, 0.60f, 0.55f);
  const float fx = std::fabs(gx - std::round(gx)), fz = std::fabs(gz - std::round(gz));
  if (std::min(fx, fz) < 0.05f) g = Vec3(0.22f, 0.23f, 0.27f);
  const float haze = smoothstep(0.0f, 1.0f, std::min(1.0f, dist / 12.0f));
  return mix(g, horizon * 0.9f, haze);
}

Texture makeSkyCubeMap(int size) {
  Texture cube(TextureType::kCube, Format::RGBA8, size, size, 1, 0);
  for (int face = 0; face < kCubeFaces; ++face) {
    Image& level = cube.level(0, face);
    for (int y = 0; y < size; ++y) {
      uint8_t* row = level.row<uint8_t>(y);
      for (int x = 0; x < size; ++x) {
        // 2x2 supersampling keeps the grid lines from aliasing at the face's resolution.
        Vec3 c(0.0f);
        for (int j = 0; j < 2; ++j)
          for (int i = 0; i < 2; ++i)
            c = c + skyColor(cubeFaceDirection(face, (float(x) + 0.25f + 0.5f * float(i)) / float(size),
                                               (float(y) + 0.25f + 0.5f * float(j)) / float(size)));
        c = c * 0.25f;
        row[4 * x + 0] = toUnorm8(c.x);
        row[4 * x + 1] = toUnorm8(c.y);
        row[4 * x + 2] = toUnorm8(c.z);
        row[4 * x + 3] = 255;
      }
    }
  }
  cube.generateMipmaps(0);
  return cube;
}

io::Result<Texture> loadCubeMap(const std::array<std::string, 6>& paths) {
  Texture cube(TextureType::kCube);
  int size = 0;
  for (int face = 0; face < kCubeFaces; ++face) {
    auto image = io::readPng(paths[size_t(face)]);
    if (!image) return image.error();
    if (image->width != image->height) return io::makeError(paths[size_t(face)], "cube map face is not square");
    if (face == 0) size = image->width;
    if (image->width != size)
      return io::makeError(paths[size_t(face)], "cube map faces differ in size (" + std::to_string(image->width) +
                                                    " vs " + std::to_string(size) + ")");
    Image level(Format::RGBA8, size, size);
    // PNG rows are top-down; GL's t = 0 is the first row of the image.
    for (int y = 0; y < size; ++y)
      std::memcpy(level.row<uint8_t>(size - 1 - y), image->rgba.data() + size_t(y) * size_t(size) * 4, size_t(size) * 4);
    cube.setLevel(0, face, std::move(level));
  }
  cube.generateMipmaps(0);
  return cube;
}

SamplerState cubeMapSampler() {
  SamplerState s;
  s.minFilter = Filter::LinearMipmapLinear;
  s.magFilter = Filter::Linear;
  s.wrapS = s.wrapT = s.wrapR = Wrap::ClampToEdge;
  return s;
}

Texture makeSphereMap(const Texture& cube, int size, const Mat4& worldFromEye) {
  Texture sphere(TextureType::k2D, Format::RGBA8, size, size, 1, 0);
  const SamplerState sampler = cubeMapSampler();
  Image& level = sphere.level(0);
  for (int y = 0; y < size; ++y) {
    uint8_t* row = level.row<uint8_t>(y);
    for (int x0 = 0; x0 < size; x0 += simd::kLanes) {
      Vec3v dir;
      for (int lane = 0; lane < simd::kLanes; ++lane) {
        float nx = 2.0f * (float(x0 + lane) + 0.5f) / float(size) - 1.0f;
        float ny = 2.0f * (float(y) + 0.5f) / float(size) - 1.0f;
        const float r2 = nx * nx + ny * ny;
        if (r2 > 1.0f) {  // outside the disc: the rim's colour (the direction behind the viewer)
          const float k = 0.9999f / std::sqrt(r2);
          nx *= k;
          ny *= k;
        }
        const Vec3 n(nx, ny, std::sqrt(std::max(0.0f, 1.0f - nx * nx - ny * ny)));
        const Vec3 r = reflect(Vec3(0.0f, 0.0f, -1.0f), n);
        const Vec3 w = worldFromEye.transformDirection(r);
        dir.x.set(lane, w.x);
        dir.y.set(lane, w.y);
        dir.z.set(lane, w.z);
      }
      const Vec4v c = sampleLod(cube, sampler, dir, Float(0.0f));
      for (int lane = 0; lane < simd::kLanes && x0 + lane < size; ++lane)
        for (int ch = 0; ch < 4; ++ch) row[4 * (x0 + lane) + ch] = toUnorm8(ch == 3 ? 1.0f : c[ch][lane]);
    }
  }
  sphere.generateMipmaps(0);
  return sphere;
}

namespace {

struct SkyVaryings {
  Vec4v farPoint;  // homogeneous world point on the far plane, linear in screen space
};

}  // namespace

void drawSkybox(Device& device, Framebuffer& target, const render::CameraView& camera, const Texture& cube,
                render::DebugShading debug) {
  if (debug == render::DebugShading::Normals || debug == render::DebugShading::Uv) return;
  const Mat4 worldFromClip = inverse(camera.clipFromView * camera.viewFromWorld);
  const Vec3 eye = camera.eye;
  const SamplerState sampler = cubeMapSampler();
  auto vs = makeVertexShader([worldFromClip](const VertexInput& in, VertexOutput& out) {
    const Vec4v& p = in.attributes[0];
    out.position = Vec4v(p.x, p.y, Float(0.999999f), Float(1.0f));
    varyingsOf<SkyVaryings>(out).farPoint = worldFromClip * Vec4v(p.x, p.y, Float(1.0f), Float(1.0f));
  });
  auto fs = makeFragmentShader([eye, &cube, sampler, debug](const FragmentInput& in, FragmentOutput& out) {
    const Vec4v& h = varyingsOf<SkyVaryings>(in).farPoint;
    const Vec3v dir = h.xyz() / h.w - broadcast(eye);
    if (debug != render::DebugShading::None) {
      render::DebugSurface surface;
      surface.texture = &cube;
      surface.sampler = sampler;
      surface.coords = dir;
      out.color[0] = render::debugColor(debug, surface);
      return;
    }
    out.color[0] = Vec4v(sample(cube, sampler, dir).xyz(), Float(1.0f));
  });
  Program program;
  program.vertex = vs.get();
  program.fragment = fs.get();
  program.varyingCount = varyingCountOf<SkyVaryings>();
  program.interpolation[0] = program.interpolation[1] = program.interpolation[2] = program.interpolation[3] =
      Interpolation::NoPerspective;
  RenderState state;
  state.viewport = Viewport{0.0f, 0.0f, float(target.width()), float(target.height()), 0.0f, 1.0f};
  static const float kTriangle[] = {-1.0f, -1.0f, 3.0f, -1.0f, -1.0f, 3.0f};
  VertexAttribute position;
  position.data = kTriangle;
  position.sizeBytes = sizeof kTriangle;
  position.components = 2;
  DrawCall call;
  call.attributes = std::span<const VertexAttribute>(&position, 1);
  call.count = 3;
  call.program = &program;
  call.state = &state;
  call.target = &target;
  device.draw(call);
  device.flush();
}

namespace {

struct SurfaceVaryings {
  Vec3v worldPosition;
  Vec3v worldNormal;
  Vec2v sphereMapCoords;
};

struct SurfaceVertexShader final : VertexShader {
  Mat4 worldFromObject, normalFromObject, clipFromWorld, viewFromWorld;
  bool sphereMap = false;
  void run(const VertexInput& in, VertexOutput& out) const override {
    const Vec4v world = worldFromObject * Vec4v(in.attributes[0].xyz(), Float(1.0f));
    out.position = clipFromWorld * world;
    SurfaceVaryings& v = varyingsOf<SurfaceVaryings>(out);
    v.worldPosition = world.xyz();
    v.worldNormal = normalFromObject.transformDirection(in.attributes[1].xyz());
    if (sphereMap) {
      // GL 1.5 equations 2.4-2.5: u = unit eye-space position, r = u - 2 n (n.u),
      // m = 2 sqrt(rx^2 + ry^2 + (rz + 1)^2), (s, t) = (rx / m + 1/2, ry / m + 1/2), per vertex.
      const Vec3v u = normalize((viewFromWorld * world).xyz());
      const Vec3v n = normalize(viewFromWorld.transformDirection(v.worldNormal));
      const Vec3v r = reflect(u, n);
      const Float m = Float(2.0f) * simd::sqrt(r.x * r.x + r.y * r.y + (r.z + 1.0f) * (r.z + 1.0f));
      v.sphereMapCoords = Vec2v(r.x / m + 0.5f, r.y / m + 0.5f);
    } else {
      v.sphereMapCoords = Vec2v(Float(0.0f), Float(0.0f));
    }
  }
};

struct SurfaceFragmentShader final : FragmentShader {
  SurfaceMaterial material;
  Vec3 eye;
  const Texture* cube = nullptr;
  SamplerState sampler = cubeMapSampler();
  render::DebugShading debug = render::DebugShading::None;

  static SamplerState sphereMapSampler() {
    SamplerState s;
    s.minFilter = Filter::LinearMipmapLinear;
    s.wrapS = s.wrapT = Wrap::ClampToEdge;
    return s;
  }

  // The debug view of the surface: its normal, its sphere-map coordinates, its main lookup.
  Vec4v debugShade(const SurfaceVaryings& v, const Vec3v& i, const Vec3v& n) const {
    render::DebugSurface surface;
    surface.normal = n;
    surface.texture = cube;
    surface.sampler = sampler;
    switch (material.model) {
      case SurfaceModel::Reflect: surface.coords = reflect(i, n); break;
      case SurfaceModel::SphereMap:
        surface.hasUv = true;
        surface.uv = v.sphereMapCoords;
        surface.texture = material.sphereMap;
        surface.sampler = sphereMapSampler();
        surface.coords = Vec3v(v.sphereMapCoords.x, v.sphereMapCoords.y, Float(0.0f));
        break;
      case SurfaceModel::Refract:
      case SurfaceModel::FresnelExact:
      case SurfaceModel::FresnelSchlick:
        surface.coords = refract(i, n, Float(material.outsideIndex / material.insideIndex.y)).direction;
        break;
    }
    return render::debugColor(debug, surface);
  }

  Vec3v lookup(const Vec3v& dir) const { return sample(*cube, sampler, dir).xyz(); }

  // The environment seen through the surface for one index ratio, and the TIR lanes.
  Vec3v refracted(const Vec3v& p, const Vec3v& i, const Vec3v& n, float insideIndex, Mask* tir) const {
    const float etaIn = material.outsideIndex / insideIndex;
    RefractResult in = refract(i, n, Float(etaIn));
    Vec3v dir = in.direction;
    *tir = in.totalInternalReflection;
    if (material.sphere) {
      // The ray crosses the sphere: from p on the surface along t to p + t (-2 t.(p - c)).
      const Vec3v c = broadcast(material.sphere->xyz());
      const Vec3v t = normalize(dir);
      const Float along = Float(-2.0f) * dot(t, p - c);
      const Vec3v exit = p + t * along;
      const Vec3v nOut = normalize(exit - c);
      RefractResult out = refract(t, -nOut, Float(insideIndex / material.outsideIndex));
      for (int k = 0; k < 3; ++k) dir[k] = simd::select(in.totalInternalReflection, dir[k], out.direction[k]);
      *tir |= ~in.totalInternalReflection & out.totalInternalReflection;
    }
    return lookup(dir);
  }

  void run(const FragmentInput& in, FragmentOutput& out) const override {
    const SurfaceVaryings& v = varyingsOf<SurfaceVaryings>(in);
    Vec3v n = normalize(v.worldNormal);
    if (!in.frontFacing) n = -n;
    const Vec3v p = v.worldPosition;
    const Vec3v i = normalize(p - broadcast(eye));
    if (debug != render::DebugShading::None) {
      out.color[0] = debugShade(v, i, n);
      return;
    }
    Vec3v color;
    switch (material.model) {
      case SurfaceModel::Reflect: color = lookup(reflect(i, n)) * broadcast(material.tint); break;
      case SurfaceModel::SphereMap: {
        color = sample(*material.sphereMap, sphereMapSampler(),
                       Vec3v(v.sphereMapCoords.x, v.sphereMapCoords.y, Float(0.0f))).xyz() *
                broadcast(material.tint);
        break;
      }
      case SurfaceModel::Refract:
      case SurfaceModel::FresnelExact:
      case SurfaceModel::FresnelSchlick: {
        const Vec3 idx = material.insideIndex;
        Mask tir;
        if (idx.x == idx.y && idx.y == idx.z) {
          color = refracted(p, i, n, idx.x, &tir);
        } else {
          Mask tg, tb;
          Vec3v r = refracted(p, i, n, idx.x, &tir), g = refracted(p, i, n, idx.y, &tg), b = refracted(p, i, n, idx.z, &tb);
          color = Vec3v(r.x, g.y, b.z);
          tir |= tg | tb;
        }
        color = color * broadcast(material.refractTint);
        if (material.model == SurfaceModel::Refract) {
          const Vec4 mark = material.totalInternalReflectionMark;
          if (mark.w > 0.0f) {
            const Vec3v marked = mix(color, broadcast(mark.xyz()), Float(mark.w));
            for (int k = 0; k < 3; ++k) color[k] = simd::select(tir, marked[k], color[k]);
          }
          break;
        }
        // Reflectance from the exact equations or Schlick's, at the entry interface.
        const Float cosI = -dot(i, n);
        const Float eta(material.outsideIndex / idx.y);
        const Float f = material.model == SurfaceModel::FresnelExact ? fresnelDielectric(cosI, eta) : fresnelSchlick(cosI, eta);
        const Vec3v reflected = lookup(reflect(i, n)) * broadcast(material.tint);
        color = color * (Float(1.0f) - f) + reflected * f;
        break;
      }
    }
    out.color[0] = Vec4v(color, Float(1.0f));
  }
};

}  // namespace

void drawEnvironmentMapped(Device& device, Framebuffer& target, const render::CameraView& camera,
                           const io::Mesh& mesh, const Mat4& worldFromObject, const Texture& cube,
                           const SurfaceMaterial& material, render::DebugShading debug) {
  SurfaceVertexShader vs;
  vs.worldFromObject = worldFromObject;
  vs.normalFromObject = normalMatrix(worldFromObject);
  vs.clipFromWorld = camera.clipFromView * camera.viewFromWorld;
  vs.viewFromWorld = camera.viewFromWorld;
  vs.sphereMap = material.model == SurfaceModel::SphereMap && material.sphereMap;
  SurfaceFragmentShader fs;
  fs.material = material;
  if (material.model == SurfaceModel::SphereMap && !material.sphereMap) fs.material.model = SurfaceModel::Reflect;
  fs.eye = camera.eye;
  fs.cube = &cube;
  fs.debug = debug;
  Program program;
  program.vertex = &vs;
  program.fragment = &fs;
  program.attributeMask = 0b11;
  program.varyingCount = varyingCountOf<SurfaceVaryings>();
  RenderState state;
  state.viewport = Viewport{0.0f, 0.0f, float(target.width()), float(target.height()), 0.0f, 1.0f};
  state.depthStencil.depthTest = true;
  state.raster.cull = CullMode::Back;
  state.raster.frontCounterClockwise = determinant(worldFromObject) >= 0.0f;
  const render::MeshInput input = render::meshInput(mesh);
  DrawCall call;
  call.attributes = input.attributes;
  call.count = uint32_t(mesh.indices.size());
  call.indices = &input.indices;
  call.program = &program;
  call.state = &state;
  call.target = &target;
  device.draw(call);
  device.flush();
}

DynamicCubeMap::DynamicCubeMap(int size) : size_(size), texture_(TextureType::kCube, Format::RGBA8, size, size, 1, 0) {
  for (int face = 0; face < kCubeFaces; ++face) {
    faces_[size_t(face)] = std::make_unique<Framebuffer>();
    faces_[size_t(face)]->setDepth(faces_[size_t(face)]->adopt(Image(Format::Depth24, size, size)));
  }
}

void DynamicCubeMap::render(Device& device, render::SceneRenderer& scene, Vec3 centre, const Texture* sky,
                            render::RenderOptions options, float zNear, float zFar) {
  for (int face = 0; face < kCubeFaces; ++face) {
    Framebuffer& fb = *faces_[size_t(face)];
    // Render to texture: the face's level 0 is the colour attachment.
    fb.setColor(0, &texture_.level(0, face));
    const render::CameraView camera = cubeFaceCamera(centre, face, zNear, zFar);
    render::RenderOptions o = options;
    o.clearStencil = false;
    if (sky) {
      drawSkybox(device, fb, camera, *sky);
      o.clearColor = false;
    }
    scene.render(device, fb, camera, o);
  }
  texture_.generateMipmaps(0);
  texture_.touch();
}

}  // namespace glint::techniques
