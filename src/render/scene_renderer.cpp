// Scene rendering on the public API (see scene_renderer.h).
#include "render/scene_renderer.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <deque>

#include "glint/texture.h"
#include "scene/shapes.h"

namespace glint::render {

using simd::Float;
using simd::Mask;

namespace {

Vec3 toVec3(const io::Vec3& v) { return Vec3(v[0], v[1], v[2]); }

struct Varyings {
  Vec3v worldPosition;
  Vec3v worldNormal;
  Vec2v uv;
};

// Vertex shader: object -> world -> clip; normals by the inverse transpose.
struct PhongVertexShader final : VertexShader {
  Mat4 worldFromObject;
  Mat4 normalFromObject;
  Mat4 clipFromWorld;
  Vec4 clipPlane{0.0f, 0.0f, 0.0f, 1.0f};
  Vec2 uvScale{1.0f, 1.0f};

  void run(const VertexInput& in, VertexOutput& out) const override {
    Vec4v world = worldFromObject * Vec4v(in.attributes[0].xyz(), Float(1.0f));
    out.position = clipFromWorld * world;
    Varyings& v = varyingsOf<Varyings>(out);
    v.worldPosition = world.xyz();
    v.worldNormal = normalFromObject.transformDirection(in.attributes[1].xyz());
    v.uv = Vec2v(in.attributes[2].x * uvScale.x, in.attributes[2].y * uvScale.y);
    out.clipDistance[0] = Float(clipPlane.x) * world.x + Float(clipPlane.y) * world.y + Float(clipPlane.z) * world.z +
                          Float(clipPlane.w);
  }
};

struct ShaderLight {
  bool directional;
  Vec3 position;   // world (point, spot)
  Vec3 direction;  // world, unit: where the light travels
  Vec3 color;
  Vec3 attenuation;
  float spotCosCutoff;  // -1: not a spot
  float spotExponent;
};

// Fragment shader: Blinn-Phong per pixel (ambient + diffuse + specular per light, emission),
// optionally modulated by a texture; two-sided objects light their back faces with the flipped
// normal.
struct PhongFragmentShader final : FragmentShader {
  Vec3 ambient, diffuse, specular, emission;
  float shininess = 0.0f;
  float opacity = 1.0f;
  Vec3 eye;
  Vec3 sceneAmbient;
  std::vector<ShaderLight> lights;
  const Texture* texture = nullptr;
  SamplerState sampler;

  void run(const FragmentInput& in, FragmentOutput& out) const override {
    const Varyings& v = varyingsOf<Varyings>(in);
    Vec3v n = normalize(v.worldNormal);
    if (!in.frontFacing) n = -n;
    const Vec3v p = v.worldPosition;
    const Vec3v toEye = normalize(Vec3v(Float(eye.x), Float(eye.y), Float(eye.z)) - p);
    Vec3v kd(Float(diffuse.x), Float(diffuse.y), Float(diffuse.z));
    Float alpha(opacity);
    if (texture) {
      Vec4v t = sample(*texture, sampler, Vec3v(v.uv.x, v.uv.y, Float(0.0f)));
      kd = kd * t.xyz();
      alpha = alpha * t.w;
    }
    Vec3v color(Float(emission.x + ambient.x * sceneAmbient.x), Float(emission.y + ambient.y * sceneAmbient.y),
                Float(emission.z + ambient.z * sceneAmbient.z));
    for (const ShaderLight& light : lights) {
      Vec3v l;
      Float attenuation(1.0f);
      if (light.directional) {
        l = Vec3v(Float(-light.direction.x), Float(-light.direction.y), Float(-light.direction.z));
      } else {
        Vec3v d = Vec3v(Float(light.position.x), Float(light.position.y), Float(light.position.z)) - p;
        Float dist = length(d);
        l = d / dist;
        attenuation = Float(1.0f) / (Float(light.attenuation.x) + Float(light.attenuation.y) * dist +
                                     Float(light.attenuation.z) * dist * dist);
        if (light.spotCosCutoff > -1.0f) {
          Float cosAngle = -dot(l, Vec3v(Float(light.direction.x), Float(light.direction.y), Float(light.direction.z)));
          Float spot = simd::pow(simd::max(cosAngle, Float(0.0f)), Float(light.spotExponent));
          attenuation = attenuation * simd::select(simd::lessThan(cosAngle, Float(light.spotCosCutoff)), Float(0.0f), spot);
        }
      }
      const Float nDotL = dot(n, l);
      const Float lambert = simd::max(nDotL, Float(0.0f));
      const Vec3v lightColor(Float(light.color.x) * attenuation, Float(light.color.y) * attenuation,
                             Float(light.color.z) * attenuation);
      color += kd * lightColor * lambert;
      if (shininess > 0.0f || specular.x + specular.y + specular.z > 0.0f) {
        const Vec3v h = normalize(l + toEye);
        Float s = simd::pow(simd::max(dot(n, h), Float(0.0f)), Float(std::max(shininess, 1.0f)));
        s = simd::select(simd::greaterThan(nDotL, Float(0.0f)), s, Float(0.0f));
        color += Vec3v(Float(specular.x), Float(specular.y), Float(specular.z)) * lightColor * s;
      }
    }
    out.color[0] = Vec4v(color, alpha);
  }
};

// Fragment shader of the debug views (SceneRenderer::setDebugShading).
struct DebugFragmentShader final : FragmentShader {
  DebugShading shading = DebugShading::Normals;
  const Texture* texture = nullptr;
  SamplerState sampler;

  void run(const FragmentInput& in, FragmentOutput& out) const override {
    const Varyings& v = varyingsOf<Varyings>(in);
    DebugSurface surface;
    surface.normal = v.worldNormal;
    surface.hasUv = true;
    surface.uv = v.uv;
    surface.texture = texture;
    surface.sampler = sampler;
    surface.coords = Vec3v(v.uv.x, v.uv.y, Float(0.0f));
    out.color[0] = debugColor(shading, surface);
  }
};

// lambda of GL 1.5 section 3.8.8 for coordinates u, v in texels of level 0: log2 of rho, the
// larger length of the x and y derivatives (the bound of equation 3.18), plus the sampler's bias,
// clamped to the levels the sampler reads.
Float levelOfDetail(const Texture& texture, const SamplerState& sampler, const Float& u, const Float& v) {
  const Float ux = simd::dFdx(u), vx = simd::dFdx(v);
  const Float uy = simd::dFdy(u), vy = simd::dFdy(v);
  const Float rho2 = simd::max(ux * ux + vx * vx, uy * uy + vy * vy);
  Float lambda = simd::log2(simd::max(rho2, Float(1e-20f))) * 0.5f + Float(sampler.lodBias);
  lambda = simd::clamp(lambda, Float(sampler.minLod), Float(sampler.maxLod));
  const bool mipmapped = sampler.minFilter != Filter::Nearest && sampler.minFilter != Filter::Linear;
  const float top = mipmapped ? float(texture.topLevel(sampler)) : 0.0f;
  return simd::clamp(lambda, Float(0.0f), Float(top));
}

}  // namespace

Vec4v debugColor(DebugShading shading, const DebugSurface& surface) {
  const Float zero(0.0f), one(1.0f);
  switch (shading) {
    case DebugShading::None:
    case DebugShading::Normals: {
      const Float len2 = dot(surface.normal, surface.normal);
      const Vec3v n = surface.normal * simd::select(simd::greaterThan(len2, zero), simd::rsqrt(len2), zero);
      return Vec4v(n.x * 0.5f + 0.5f, n.y * 0.5f + 0.5f, n.z * 0.5f + 0.5f, one);
    }
    case DebugShading::Uv:
      if (!surface.hasUv) return Vec4v(zero, zero, zero, one);
      return Vec4v(simd::fract(surface.uv.x), simd::fract(surface.uv.y), zero, one);
    case DebugShading::MipLevel: {
      if (!surface.texture) return Vec4v(zero, zero, zero, one);
      const Texture& texture = *surface.texture;
      const Vec3v& c = surface.coords;
      Float lambda;
      if (texture.type() == TextureType::kCube) {
        // Section 3.8.6: the face coordinates s = (sc / |ma| + 1) / 2, t = (tc / |ma| + 1) / 2 of the
        // major axis, per lane (a quad straddling a face edge takes each lane's own face).
        const Float ax = simd::abs(c.x), ay = simd::abs(c.y), az = simd::abs(c.z);
        const simd::Mask xMajor = simd::greaterEqual(ax, ay) & simd::greaterEqual(ax, az);
        const simd::Mask yMajor = ~xMajor & simd::greaterEqual(ay, az);
        const Float ma = simd::select(xMajor, ax, simd::select(yMajor, ay, az));
        const Float sc = simd::select(xMajor, c.z, c.x), tc = simd::select(yMajor, c.z, c.y);
        const Float texels = Float(0.5f * float(texture.width())) / simd::max(ma, Float(1e-20f));
        lambda = levelOfDetail(texture, surface.sampler, sc * texels, tc * texels);
      } else {
        lambda = levelOfDetail(texture, surface.sampler, c.x * float(texture.width()), c.y * float(texture.height()));
      }
      return Vec4v(lambda * (1.0f / 16.0f), one, zero, one);
    }
  }
  return Vec4v(zero, zero, zero, one);
}


struct SceneRenderer::GpuTexture {
  Texture texture;
  SamplerState sampler;
};

struct SceneRenderer::GpuMesh {
  io::Mesh mesh;
  std::vector<scene::SceneMaterial> materials;  // the OBJ's own materials (ranges index them)
  std::vector<const GpuTexture*> materialTextures;
  Mat4 worldFromObject = Mat4::identity();
  std::array<Vec3, 2> bounds;
};

CameraView cameraFromScene(const scene::Camera& camera, float aspect) {
  CameraView view;
  view.eye = toVec3(camera.position);
  view.viewFromWorld = lookAt(view.eye, toVec3(camera.target), toVec3(camera.up));
  if (camera.projection == scene::Projection::Perspective) {
    view.clipFromView = perspective(camera.fovYDegrees, aspect, camera.nearPlane, camera.farPlane);
  } else {
    float h = camera.orthoHeight * 0.5f;
    view.clipFromView = ortho(-h * aspect, h * aspect, -h, h, camera.nearPlane, camera.farPlane);
  }
  return view;
}

SceneRenderer::SceneRenderer(scene::SceneDescription scene) : scene_(std::move(scene)) {}
SceneRenderer::~SceneRenderer() = default;

namespace {

// Texture from an RGBA8 image with rows top-down: GL's t = 0 is the bottom row.
std::unique_ptr<SceneRenderer::GpuTexture> makeTexture(const io::Image8& image, const scene::Texture& desc) {
  auto gpu = std::make_unique<SceneRenderer::GpuTexture>();
  Image level(Format::RGBA8, image.width, image.height);
  for (int y = 0; y < image.height; ++y)
    std::memcpy(level.row<uint8_t>(image.height - 1 - y), image.rgba.data() + size_t(y) * size_t(image.width) * 4,
                size_t(image.width) * 4);
  gpu->texture = Texture(TextureType::k2D);
  gpu->texture.setLevel(0, 0, std::move(level));
  const bool linear = desc.filter == scene::TextureFilter::Linear;
  if (desc.mipmaps) {
    gpu->texture.generateMipmaps(0);
    gpu->sampler.minFilter = linear ? Filter::LinearMipmapLinear : Filter::NearestMipmapNearest;
  } else {
    gpu->sampler.minFilter = linear ? Filter::Linear : Filter::Nearest;
  }
  gpu->sampler.magFilter = linear ? Filter::Linear : Filter::Nearest;
  Wrap wrap = desc.wrap == scene::TextureWrap::Repeat  ? Wrap::Repeat
              : desc.wrap == scene::TextureWrap::Mirror ? Wrap::MirroredRepeat
                                                        : Wrap::ClampToEdge;
  gpu->sampler.wrapS = gpu->sampler.wrapT = wrap;
  return gpu;
}

}  // namespace

io::Result<std::unique_ptr<SceneRenderer>> SceneRenderer::create(const scene::SceneDescription& scene) {
  std::unique_ptr<SceneRenderer> r(new SceneRenderer(scene));
  auto textureFor = [&](const scene::Texture& t) -> io::Result<const GpuTexture*> {
    if (!t.present()) return static_cast<const GpuTexture*>(nullptr);
    auto image = scene::loadTextureImage(r->scene_, t);
    if (!image) return image.error();
    r->textures_.push_back(makeTexture(*image, t));
    return static_cast<const GpuTexture*>(r->textures_.back().get());
  };
  std::vector<const GpuTexture*> sceneTextures;
  for (const scene::SceneMaterial& m : r->scene_.materials) {
    auto t = textureFor(m.texture);
    if (!t) return t.error();
    sceneTextures.push_back(*t);
  }
  for (const scene::SceneObject& object : r->scene_.objects) {
    auto geometry = scene::buildObjectGeometry(r->scene_, object);
    if (!geometry) return geometry.error();
    auto gpu = std::make_unique<GpuMesh>();
    gpu->mesh = std::move(geometry->mesh);
    gpu->materials = std::move(geometry->materials);
    for (const scene::SceneMaterial& m : gpu->materials) {
      auto t = textureFor(m.texture);
      if (!t) return t.error();
      gpu->materialTextures.push_back(*t);
    }
    gpu->worldFromObject = Mat4::fromColumnMajor(object.transform.worldFromObject().data());
    Vec3 lo(1e30f), hi(-1e30f);
    for (size_t i = 0; i + 2 < gpu->mesh.positions.size(); i += 3) {
      Vec4 p = gpu->worldFromObject *
               Vec4(gpu->mesh.positions[i], gpu->mesh.positions[i + 1], gpu->mesh.positions[i + 2], 1.0f);
      lo = min(lo, p.xyz());
      hi = max(hi, p.xyz());
    }
    gpu->bounds = {lo, hi};
    r->meshes_.push_back(std::move(gpu));
  }
  r->sceneTextures_ = std::move(sceneTextures);
  return r;
}

std::array<Vec3, 2> SceneRenderer::objectBounds(int object) const { return meshes_[size_t(object)]->bounds; }

void SceneRenderer::render(Device& device, Framebuffer& target, const CameraView& camera, const RenderOptions& options) {
  const int width = target.width(), height = target.height();
  ClearRequest clear;
  clear.color = options.clearColor;
  clear.colorValue = Vec4(toVec3(scene_.background), 1.0f);
  clear.depth = options.clearDepth;
  clear.stencil = options.clearStencil;
  if (clear.color || clear.depth || clear.stencil) device.clear(target, clear);

  const Mat4 clipFromWorld = camera.clipFromView * camera.viewFromWorld;
  // The eye in the (possibly reflected) world the objects are drawn in.
  std::vector<ShaderLight> lights;
  for (const scene::Light& l : scene_.lights) {
    ShaderLight s;
    s.directional = l.type == scene::LightType::Directional;
    Vec4 p = options.worldTransform * Vec4(toVec3(l.position), 1.0f);
    s.position = p.xyz() / p.w;
    s.direction = normalize(options.worldTransform.transformDirection(toVec3(l.direction)));
    s.color = toVec3(l.color) * (l.intensity * options.lightScale);
    s.attenuation = toVec3(l.attenuation);
    s.spotCosCutoff = l.type == scene::LightType::Spot ? std::cos(l.spotCutoffDegrees * 3.14159265f / 180.0f) : -1.0f;
    s.spotExponent = l.spotExponent;
    lights.push_back(s);
  }
  const Vec3 sceneAmbient = toVec3(scene_.ambient) * options.lightScale;

  // Shaders and programs live until the flush at the end.
  std::deque<PhongVertexShader> vertexShaders;
  std::deque<PhongFragmentShader> fragmentShaders;
  std::deque<DebugFragmentShader> debugShaders;
  std::deque<Program> programs;
  std::deque<RenderState> states;
  std::deque<std::array<VertexAttribute, 3>> attributeSets;
  std::deque<IndexInput> indexInputs;

  struct Pending {
    int object;
    float depth;
  };
  std::vector<Pending> translucent;

  auto drawObject = [&](int index, bool blendPass) {
    const scene::SceneObject& object = scene_.objects[size_t(index)];
    GpuMesh& gpu = *meshes_[size_t(index)];
    const io::Mesh& mesh = gpu.mesh;
    if (mesh.indices.empty()) return;
    auto& attrs = attributeSets.emplace_back(meshInput(mesh).attributes);

    const Mat4 worldFromObject = options.worldTransform * gpu.worldFromObject;
    RenderState& state = states.emplace_back();
    state.viewport = Viewport{0.0f, 0.0f, float(width), float(height), 0.0f, 1.0f};
    state.depthStencil.depthTest = true;
    state.depthStencil.depthFunc = CompareFunc::Less;
    state.depthStencil.depthWrite = !blendPass;
    state.depthStencil.stencilTest = options.stencilTest;
    state.depthStencil.front = state.depthStencil.back = options.stencil;
    // A reflection (negative determinant) turns counter-clockwise faces clockwise.
    const bool flip = (determinant(worldFromObject) < 0.0f) != options.flipWinding;
    state.raster.frontCounterClockwise = !flip;
    state.raster.cull = object.doubleSided ? CullMode::None : CullMode::Back;
    if (options.clipPlane) state.raster.clipDistanceMask = 1;
    if (blendPass) {
      state.blend.enabled = true;
      state.blend.srcRgb = state.blend.srcAlpha = BlendFactor::SrcAlpha;
      state.blend.dstRgb = state.blend.dstAlpha =
          object.blend == scene::BlendMode::Additive ? BlendFactor::One : BlendFactor::OneMinusSrcAlpha;
    }

    PhongVertexShader& vs = vertexShaders.emplace_back();
    vs.worldFromObject = worldFromObject;
    vs.normalFromObject = normalMatrix(worldFromObject);
    vs.clipFromWorld = clipFromWorld;
    if (options.clipPlane) vs.clipPlane = *options.clipPlane;

    // One draw per material range.
    std::vector<io::MeshRange> ranges = mesh.ranges;
    if (ranges.empty()) ranges.push_back(io::MeshRange{0, uint32_t(mesh.indices.size()), -1});
    for (const io::MeshRange& range : ranges) {
      const scene::SceneMaterial* material = nullptr;
      const GpuTexture* texture = nullptr;
      if (object.material >= 0) {
        material = &scene_.materials[size_t(object.material)];
        texture = sceneTextures_[size_t(object.material)];
      } else if (range.material >= 0 && size_t(range.material) < gpu.materials.size()) {
        material = &gpu.materials[size_t(range.material)];
        texture = gpu.materialTextures[size_t(range.material)];
      }
      static const scene::SceneMaterial kDefault;
      if (!material) material = &kDefault;
      PhongFragmentShader& fs = fragmentShaders.emplace_back();
      fs.ambient = toVec3(material->ambient);
      fs.diffuse = toVec3(material->diffuse);
      fs.specular = toVec3(material->specular);
      fs.emission = toVec3(material->emission);
      fs.shininess = material->shininess;
      fs.opacity = material->opacity;
      Vec4 eyeWorld = Vec4(camera.eye, 1.0f);
      fs.eye = eyeWorld.xyz();
      fs.sceneAmbient = sceneAmbient;
      fs.lights = lights;
      if (texture) {
        fs.texture = &texture->texture;
        fs.sampler = texture->sampler;
        vs.uvScale = Vec2(material->texture.repeat[0], material->texture.repeat[1]);
      }

      Program& program = programs.emplace_back();
      program.vertex = &vs;
      program.fragment = &fs;
      if (debugShading_ != DebugShading::None) {
        DebugFragmentShader& debug = debugShaders.emplace_back();
        debug.shading = debugShading_;
        debug.texture = fs.texture;
        debug.sampler = fs.sampler;
        program.fragment = &debug;
      }
      program.attributeMask = 0b111;
      program.varyingCount = varyingCountOf<Varyings>();

      IndexInput& indices = indexInputs.emplace_back();
      indices.data = mesh.indices.data() + range.firstIndex;
      indices.sizeBytes = size_t(range.indexCount) * sizeof(uint32_t);
      indices.type = IndexType::UInt32;

      DrawCall call;
      call.primitive = Primitive::Triangles;
      call.attributes = std::span<const VertexAttribute>(attrs.data(), attrs.size());
      call.count = range.indexCount;
      call.indices = &indices;
      call.program = &program;
      call.state = &state;
      call.target = &target;
      device.draw(call);
    }
  };

  for (int i = 0; i < int(scene_.objects.size()); ++i) {
    if (std::find(options.skipObjects.begin(), options.skipObjects.end(), i) != options.skipObjects.end()) continue;
    const scene::SceneObject& object = scene_.objects[size_t(i)];
    if (object.blend != scene::BlendMode::Opaque) {
      const auto& b = meshes_[size_t(i)]->bounds;
      Vec3 centre = (b[0] + b[1]) * 0.5f;
      Vec4 c = options.worldTransform * Vec4(centre, 1.0f);
      Vec4 v = camera.viewFromWorld * c;
      translucent.push_back({i, v.z});
      continue;
    }
    drawObject(i, false);
  }
  // Back to front: the most negative view-space z first.
  std::stable_sort(translucent.begin(), translucent.end(), [](const Pending& a, const Pending& b) { return a.depth < b.depth; });
  for (const Pending& p : translucent) drawObject(p.object, true);
  device.flush();
}

MeshInput meshInput(const io::Mesh& mesh) {
  MeshInput in;
  auto& attrs = in.attributes;
  attrs[0].data = mesh.positions.data();
  attrs[0].sizeBytes = mesh.positions.size() * sizeof(float);
  attrs[0].components = 3;
  attrs[1].data = mesh.normals.data();
  attrs[1].sizeBytes = mesh.normals.size() * sizeof(float);
  attrs[1].components = 3;
  attrs[2].data = mesh.texcoords.empty() ? nullptr : mesh.texcoords.data();
  attrs[2].sizeBytes = mesh.texcoords.size() * sizeof(float);
  attrs[2].components = 2;
  attrs[2].value = Vec4(0.0f, 0.0f, 0.0f, 1.0f);
  in.indices.data = mesh.indices.data();
  in.indices.sizeBytes = mesh.indices.size() * sizeof(uint32_t);
  in.indices.type = IndexType::UInt32;
  return in;
}

io::Image8 readColor(const Framebuffer& framebuffer) {
  io::Image8 out;
  const Image* color = framebuffer.color(0);
  if (!color) return out;
  out.width = color->width();
  out.height = color->height();
  out.rgba.resize(size_t(out.width) * size_t(out.height) * 4);
  for (int y = 0; y < out.height; ++y) {
    if (color->format() == Format::RGBA8) {
      std::memcpy(out.rgba.data() + size_t(y) * size_t(out.width) * 4, color->row<uint8_t>(out.height - 1 - y),
                  size_t(out.width) * 4);
    } else {
      const float* src = color->row<float>(out.height - 1 - y);
      uint8_t* dst = out.rgba.data() + size_t(y) * size_t(out.width) * 4;
      for (int i = 0; i < out.width * 4; ++i)
        dst[i] = uint8_t(std::clamp(src[i], 0.0f, 1.0f) * 255.0f + 0.5f);
    }
  }
  return out;
}

}  // namespace glint::render
