// Planar mirrors by stencil and by render to texture (see mirrors.h).
#include "techniques/mirrors.h"

#include <algorithm>
#include <chrono>
#include <optional>

#include "techniques/optics.h"

namespace glint::techniques {

using simd::Float;

Vec4 PlanarMirror::plane() const { return planeFromPointNormal(centre, normal); }

std::array<Vec3, 4> PlanarMirror::corners() const {
  const Vec3 n = normalize(normal);
  const Vec3 u = normalize(up - n * dot(up, n));
  const Vec3 r = cross(u, n);  // right, seen from the reflecting side
  return {centre - r * halfWidth - u * halfHeight, centre + r * halfWidth - u * halfHeight,
          centre + r * halfWidth + u * halfHeight, centre - r * halfWidth + u * halfHeight};
}

namespace {

struct QuadVaryings {
  Vec4v projected;  // clip position of the mirror point (projective texture coordinates)
};

// A quad in world space (corners already transformed), optionally clipped by a plane.
struct QuadVertexShader final : VertexShader {
  Mat4 clipFromWorld;
  Vec4 clipPlane{0.0f, 0.0f, 0.0f, 1.0f};
  void run(const VertexInput& in, VertexOutput& out) const override {
    const Vec4v p(in.attributes[0].xyz(), Float(1.0f));
    out.position = clipFromWorld * p;
    varyingsOf<QuadVaryings>(out).projected = out.position;
    out.clipDistance[0] = Float(clipPlane.x) * p.x + Float(clipPlane.y) * p.y + Float(clipPlane.z) * p.z + Float(clipPlane.w);
  }
};

struct QuadFragmentShader final : FragmentShader {
  Vec4 color{0.0f, 0.0f, 0.0f, 0.0f};
  bool farDepth = false;
  // Debug shading: the quad's own (untextured) surface with its plane normal.
  render::DebugShading debug = render::DebugShading::None;
  Vec3 normal{0.0f, 0.0f, 0.0f};
  void run(const FragmentInput&, FragmentOutput& out) const override {
    if (debug != render::DebugShading::None) {
      render::DebugSurface surface;
      surface.normal = Vec3v(Float(normal.x), Float(normal.y), Float(normal.z));
      out.color[0] = render::debugColor(debug, surface);
    } else {
      out.color[0] = Vec4v(Float(color.x), Float(color.y), Float(color.z), Float(color.w));
    }
    if (farDepth) out.depth = Float(1.0f);
  }
};

// Samples the reflection texture at the mirror point's own window position, then applies the same
// surface blend the stencil method does with the blender. With debug shading the texture holds
// the debug view of the reflected world and is shown without the glass, as the stencil method
// shows it.
struct ProjectiveFragmentShader final : FragmentShader {
  const Texture* texture = nullptr;
  SamplerState sampler;
  Vec4 surface;
  bool debug = false;
  void run(const FragmentInput& in, FragmentOutput& out) const override {
    const Vec4v& q = varyingsOf<QuadVaryings>(in).projected;
    const Float s = q.x / q.w * 0.5f + 0.5f, t = q.y / q.w * 0.5f + 0.5f;
    const Vec3v reflected = sample(*texture, sampler, Vec3v(s, t, Float(0.0f))).xyz();
    const float glass = debug ? 0.0f : surface.w;
    const Vec3v c = mix(reflected, Vec3v(Float(surface.x), Float(surface.y), Float(surface.z)), Float(glass));
    out.color[0] = Vec4v(c, Float(1.0f));
  }
};

struct QuadPass {
  std::array<Vec3, 4> corners;
  std::optional<Vec4> clipPlane;
  RenderState state;
};

void drawQuad(Device& device, Framebuffer& target, const render::CameraView& camera, QuadPass pass,
              const FragmentShader& fs, bool writesDepth) {
  QuadVertexShader vs;
  vs.clipFromWorld = camera.clipFromView * camera.viewFromWorld;
  if (pass.clipPlane) {
    vs.clipPlane = *pass.clipPlane;
    pass.state.raster.clipDistanceMask = 1;
  }
  Program program;
  program.vertex = &vs;
  program.fragment = &fs;
  program.varyingCount = varyingCountOf<QuadVaryings>();
  program.writesDepth = writesDepth;
  pass.state.viewport = Viewport{0.0f, 0.0f, float(target.width()), float(target.height()), 0.0f, 1.0f};
  const float vertices[] = {pass.corners[0].x, pass.corners[0].y, pass.corners[0].z, pass.corners[1].x,
                            pass.corners[1].y, pass.corners[1].z, pass.corners[2].x, pass.corners[2].y,
                            pass.corners[2].z, pass.corners[3].x, pass.corners[3].y, pass.corners[3].z};
  VertexAttribute position;
  position.data = vertices;
  position.sizeBytes = sizeof vertices;
  position.components = 3;
  DrawCall call;
  call.primitive = Primitive::TriangleFan;
  call.attributes = std::span<const VertexAttribute>(&position, 1);
  call.count = 4;
  call.program = &program;
  call.state = &pass.state;
  call.target = &target;
  device.draw(call);
  device.flush();
}

StencilFace stencilFace(CompareFunc func, uint8_t reference, StencilOp pass) {
  StencilFace f;
  f.func = func;
  f.reference = reference;
  f.depthPass = pass;
  return f;
}

class StencilMirrorRenderer {
 public:
  StencilMirrorRenderer(Device& device, Framebuffer& target, render::SceneRenderer& scene, const render::CameraView& camera,
                        std::span<const PlanarMirror> mirrors, const MirrorOptions& options)
      : device_(device), target_(target), scene_(scene), camera_(camera), mirrors_(mirrors), options_(options) {
    costs_.resize(size_t(std::max(options.maxDepth, 0) + 1));
    for (size_t i = 0; i < costs_.size(); ++i) costs_[i].level = int(i);
  }

  std::vector<MirrorLevelCost> run() {
    ClearRequest clear;
    clear.color = clear.depth = clear.stencil = true;
    const io::Vec3& bg = scene_.scene().background;
    clear.colorValue = Vec4(bg[0], bg[1], bg[2], 1.0f);
    device_.clear(target_, clear);
    drawLevel(0, Mat4::identity(), -1, std::nullopt);
    return costs_;
  }

 private:
  // All corners beyond one side of the view volume (-w <= x, y, z <= w): nothing to draw.
  bool outsideFrustum(const std::array<Vec3, 4>& corners) const {
    const Mat4 clipFromWorld = camera_.clipFromView * camera_.viewFromWorld;
    Vec4 clip[4];
    for (int k = 0; k < 4; ++k) clip[k] = clipFromWorld * Vec4(corners[size_t(k)], 1.0f);
    for (int axis = 0; axis < 3; ++axis)
      for (float sign : {-1.0f, 1.0f}) {
        bool allOut = true;
        for (const Vec4& c : clip) allOut = allOut && sign * c[axis] > c.w;
        if (allOut) return true;
      }
    return false;
  }

  template <class F>
  void measure(int level, F&& pass) {
    const Statistics before = device_.statistics();
    const auto start = std::chrono::steady_clock::now();
    pass();
    const Statistics& after = device_.statistics();
    MirrorLevelCost& c = costs_[size_t(level)];
    c.milliseconds += std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    c.fragmentsShaded += after.fragmentsShaded - before.fragmentsShaded;
    c.pixelsWritten += after.pixelsWritten - before.pixelsWritten;
  }

  // Draws the world as transformed by worldFromScene into the pixels whose stencil equals
  // `level`; the mirrors seen there first, each recursively into its own marked region.
  void drawLevel(int level, const Mat4& worldFromScene, int parentMirror, std::optional<Vec4> clipPlane) {
    const uint8_t ref = uint8_t(level);
    for (int m = 0; m < int(mirrors_.size()); ++m) {
      if (m == parentMirror) continue;  // coplanar with the region being drawn into
      const PlanarMirror& mirror = mirrors_[size_t(m)];
      QuadPass pass;
      const std::array<Vec3, 4> local = mirror.corners();
      for (int k = 0; k < 4; ++k) {
        const Vec4 p = worldFromScene * Vec4(local[size_t(k)], 1.0f);
        pass.corners[size_t(k)] = p.xyz();
      }
      // The reflecting side must face the eye, and some of the mirror must be in the frustum.
      const Vec4 plane = transformPlane(worldFromScene, mirror.plane());
      if (signedDistance(plane, camera_.eye) <= 0.0f || outsideFrustum(pass.corners)) continue;
      pass.clipPlane = clipPlane;
      pass.state.depthStencil.depthTest = true;
      pass.state.depthStencil.stencilTest = true;

      if (level == options_.maxDepth) {
        // No deeper reflection: the mirror shows its own colour.
        QuadFragmentShader fs;
        fs.color = Vec4(options_.deepestColor, 1.0f);
        fs.debug = scene_.debugShading();
        fs.normal = plane.xyz();
        pass.state.depthStencil.front = pass.state.depthStencil.back = stencilFace(CompareFunc::Equal, ref, StencilOp::Keep);
        measure(level, [&] { drawQuad(device_, target_, camera_, pass, fs, false); });
        continue;
      }
      const int child = level + 1;
      ++costs_[size_t(child)].mirrorImages;
      QuadFragmentShader invisible;
      // 1. Mark the mirror's visible pixels: stencil level -> level + 1.
      QuadPass mark = pass;
      mark.state.blend.colorWriteMask = 0;
      mark.state.depthStencil.depthWrite = false;
      mark.state.depthStencil.front = mark.state.depthStencil.back = stencilFace(CompareFunc::Equal, ref, StencilOp::Increment);
      // 2. Reset depth to the far plane there, so the reflection can be drawn behind the glass.
      QuadPass far = pass;
      far.state.blend.colorWriteMask = 0;
      far.state.depthStencil.depthFunc = CompareFunc::Always;
      far.state.depthStencil.front = far.state.depthStencil.back = stencilFace(CompareFunc::Equal, uint8_t(child), StencilOp::Keep);
      QuadFragmentShader farShader;
      farShader.farDepth = true;
      measure(child, [&] {
        drawQuad(device_, target_, camera_, mark, invisible, false);
        drawQuad(device_, target_, camera_, far, farShader, true);
      });
      // 3. The reflected world, clipped to what lies on the far side of the mirror from the eye.
      const Mat4 reflected = reflectionMatrix(plane) * worldFromScene;
      std::optional<Vec4> childClip;
      if (options_.clipBehindMirror) childClip = Vec4(-plane.x, -plane.y, -plane.z, -plane.w);
      drawLevel(child, reflected, m, childClip);
      // 4. The glass blended over its reflection, writing its depth, and the stencil back to level.
      QuadPass glass = pass;
      glass.state.depthStencil.depthFunc = CompareFunc::Always;
      glass.state.depthStencil.front = glass.state.depthStencil.back = stencilFace(CompareFunc::Equal, uint8_t(child), StencilOp::Decrement);
      glass.state.blend.enabled = true;
      glass.state.blend.srcRgb = BlendFactor::SrcAlpha;
      glass.state.blend.dstRgb = BlendFactor::OneMinusSrcAlpha;
      glass.state.blend.srcAlpha = BlendFactor::Zero;  // the framebuffer keeps its (opaque) alpha
      glass.state.blend.dstAlpha = BlendFactor::One;
      // Debug views show the reflected world's view in the mirror, not the glass over it.
      if (scene_.debugShading() != render::DebugShading::None) glass.state.blend.colorWriteMask = 0;
      QuadFragmentShader glassShader;
      glassShader.color = options_.surfaceColor;
      measure(child, [&] { drawQuad(device_, target_, camera_, glass, glassShader, false); });
    }
    // The world at this level, in this level's pixels only.
    render::RenderOptions o;
    o.worldTransform = worldFromScene;
    o.clipPlane = clipPlane;
    o.stencilTest = true;
    o.stencil = stencilFace(CompareFunc::Equal, ref, StencilOp::Keep);
    o.clearColor = o.clearDepth = o.clearStencil = false;
    measure(level, [&] { scene_.render(device_, target_, camera_, o); });
  }

  Device& device_;
  Framebuffer& target_;
  render::SceneRenderer& scene_;
  const render::CameraView& camera_;
  std::span<const PlanarMirror> mirrors_;
  const MirrorOptions& options_;
  std::vector<MirrorLevelCost> costs_;
};

}  // namespace

std::vector<MirrorLevelCost> renderStencilMirrors(Device& device, Framebuffer& target, render::SceneRenderer& scene,
                                                  const render::CameraView& camera, std::span<const PlanarMirror> mirrors,
                                                  const MirrorOptions& options) {
  return StencilMirrorRenderer(device, target, scene, camera, mirrors, options).run();
}

render::CameraView reflectedCamera(const render::CameraView& camera, Vec4 plane) {
  const Mat4 r = reflectionMatrix(plane);
  render::CameraView view = camera;
  view.viewFromWorld = camera.viewFromWorld * r;
  const Vec4 eye = r * Vec4(camera.eye, 1.0f);
  view.eye = eye.xyz();
  return view;
}

void renderTextureMirror(Device& device, Framebuffer& target, render::SceneRenderer& scene,
                         const render::CameraView& camera, const PlanarMirror& mirror, Texture& reflection,
                         const MirrorOptions& options) {
  const int w = target.width(), h = target.height();
  if (reflection.type() != TextureType::k2D || reflection.levelCount() != 1 || reflection.width() != w ||
      reflection.height() != h)
    reflection = Texture(TextureType::k2D, Format::RGBA8, w, h, 1, 1);
  // 1. The reflected view, into the texture: its level 0 is the off-screen colour attachment.
  Framebuffer offscreen;
  offscreen.setColor(0, &reflection.level(0));
  offscreen.setDepth(offscreen.adopt(Image(Format::Depth24, w, h)));
  const Vec4 plane = mirror.plane();
  render::RenderOptions reflected;
  reflected.flipWinding = true;  // the reflected camera mirrors every triangle
  if (options.clipBehindMirror) reflected.clipPlane = plane;  // keep the reflecting side only
  reflected.clearStencil = false;
  scene.render(device, offscreen, reflectedCamera(camera, plane), reflected);
  reflection.touch();
  // 2. The scene itself, then the mirror with projective texture coordinates.
  scene.render(device, target, camera);
  ProjectiveFragmentShader fs;
  fs.texture = &reflection;
  fs.sampler.minFilter = Filter::Linear;
  fs.sampler.magFilter = Filter::Linear;
  fs.sampler.wrapS = fs.sampler.wrapT = Wrap::ClampToEdge;
  fs.surface = options.surfaceColor;
  fs.debug = scene.debugShading() != render::DebugShading::None;
  QuadPass pass;
  pass.corners = mirror.corners();
  pass.state.depthStencil.depthTest = true;
  if (signedDistance(plane, camera.eye) > 0.0f) drawQuad(device, target, camera, pass, fs, false);
}

Image mirrorCoverage(Device& device, int width, int height, const render::CameraView& camera, const PlanarMirror& mirror) {
  auto fb = Framebuffer::create(width, height, Format::RGBA8, false, false);
  ClearRequest clear;
  clear.color = true;
  device.clear(*fb, clear);
  QuadFragmentShader fs;
  fs.color = Vec4(1.0f, 1.0f, 1.0f, 1.0f);
  QuadPass pass;
  pass.corners = mirror.corners();
  drawQuad(device, *fb, camera, pass, fs, false);
  return *fb->color(0);
}

}  // namespace glint::techniques
