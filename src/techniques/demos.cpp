// The technique demos (see demos.h). Each demo: build the scene, render with the technique,
// compose panels and labels, report what it measured.
#include "techniques/demos.h"

#include <algorithm>
#include <chrono>
#include <cstring>
#include <cmath>
#include <cstdio>
#include <memory>

#include "render/scene_renderer.h"
#include "scene/shapes.h"
#include "techniques/canvas.h"
#include "techniques/environment.h"
#include "techniques/optics.h"

namespace glint::techniques {

using simd::Float;
using simd::Mask;

namespace {

constexpr float kPi = 3.14159265358979f;

// ---------------------------------------------------------------------------------------------
// Scene building

int addMaterial(scene::SceneDescription& s, io::Vec3 diffuse, io::Vec3 specular, float shininess,
                io::Vec3 emission = {0.0f, 0.0f, 0.0f}) {
  scene::SceneMaterial m;
  m.diffuse = diffuse;
  m.ambient = diffuse;
  m.specular = specular;
  m.shininess = shininess;
  m.emission = emission;
  s.materials.push_back(m);
  return int(s.materials.size()) - 1;
}

int addCheckerMaterial(scene::SceneDescription& s, float repeat) {
  scene::SceneMaterial m;
  m.diffuse = {0.9f, 0.9f, 0.9f};
  m.ambient = m.diffuse;
  m.specular = {0.12f, 0.12f, 0.12f};
  m.shininess = 20.0f;
  m.texture.image = std::make_shared<const io::Image8>(scene::makeCheckerTexture(512, 8));
  m.texture.repeat = {repeat, repeat};
  s.materials.push_back(m);
  return int(s.materials.size()) - 1;
}

scene::SceneObject& addObject(scene::SceneDescription& s, const char* name, scene::ShapeType type, io::Vec3 at,
                              int material) {
  scene::SceneObject o;
  o.name = name;
  o.shape.type = type;
  o.transform.translate = at;
  o.material = material;
  s.objects.push_back(o);
  return s.objects.back();
}

scene::Light directional(io::Vec3 direction, io::Vec3 color, float intensity) {
  scene::Light l;
  l.type = scene::LightType::Directional;
  Vec3 d = normalize(Vec3(direction[0], direction[1], direction[2]));
  l.direction = {d.x, d.y, d.z};
  l.color = color;
  l.intensity = intensity;
  return l;
}

// Four bars around a mirror, a little in front of its plane.
void addFrame(scene::SceneDescription& s, const PlanarMirror& m, float bar, int material) {
  const Vec3 n = normalize(m.normal), u = normalize(m.up), r = cross(u, n);
  struct Bar {
    Vec3 offset;
    Vec3 size;
  };
  const Bar bars[] = {
      {u * (m.halfHeight + bar * 0.5f), r * (2.0f * m.halfWidth + 2.0f * bar) + u * bar},
      {u * -(m.halfHeight + bar * 0.5f), r * (2.0f * m.halfWidth + 2.0f * bar) + u * bar},
      {r * (m.halfWidth + bar * 0.5f), r * bar + u * (2.0f * m.halfHeight)},
      {r * -(m.halfWidth + bar * 0.5f), r * bar + u * (2.0f * m.halfHeight)},
  };
  for (const Bar& b : bars) {
    const Vec3 c = m.centre + b.offset - n * (bar * 0.25f);
    scene::SceneObject& o = addObject(s, "frame", scene::ShapeType::Cube, {c.x, c.y, c.z}, material);
    // Axis-aligned mirrors only need the absolute extents (plus depth along the normal).
    const Vec3 ext = Vec3(std::fabs(b.size.x), std::fabs(b.size.y), std::fabs(b.size.z)) +
                     Vec3(std::fabs(n.x), std::fabs(n.y), std::fabs(n.z)) * (bar * 0.9f);
    o.transform.scale = {std::max(ext.x, 1e-3f), std::max(ext.y, 1e-3f), std::max(ext.z, 1e-3f)};
  }
}

render::CameraView sceneCamera(const scene::SceneDescription& s, int width, int height) {
  return render::cameraFromScene(s.camera, float(width) / float(height));
}

std::unique_ptr<render::SceneRenderer> makeRenderer(const scene::SceneDescription& s, const DemoOptions& o) {
  auto r = render::SceneRenderer::create(s);
  // Built-in scenes use only shapes and in-memory textures: creation cannot fail.
  if (!r) return nullptr;
  (*r)->setDebugShading(o.debugShading);
  return std::move(*r);
}

std::string format(const char* fmt, auto... args) {
  char buf[512];
  std::snprintf(buf, sizeof buf, fmt, args...);
  return buf;
}

std::string costTable(const std::vector<MirrorLevelCost>& costs) {
  std::string out = "level  mirror images  time (ms)  fragments shaded  pixels written\n";
  for (const MirrorLevelCost& c : costs)
    out += format("%5d  %13d  %9.2f  %16llu  %14llu\n", c.level, c.mirrorImages, c.milliseconds,
                  (unsigned long long)c.fragmentsShaded, (unsigned long long)c.pixelsWritten);
  return out;
}

Vec4 kWhite(1.0f, 1.0f, 1.0f, 1.0f);

float labelScale(int height) { return std::max(1.0f, std::round(float(height) / 240.0f)); }

}  // namespace

// ---------------------------------------------------------------------------------------------
// Mirror scenes

MirrorScene mirrorDemoScene() {
  MirrorScene ms;
  scene::SceneDescription& s = ms.scene;
  s.background = {0.05f, 0.06f, 0.08f};
  s.ambient = {0.18f, 0.18f, 0.2f};
  s.camera.position = {4.2f, 2.6f, 6.8f};
  s.camera.target = {-0.6f, 1.1f, -1.2f};
  s.camera.fovYDegrees = 42.0f;
  s.camera.nearPlane = 0.1f;
  s.camera.farPlane = 60.0f;
  s.lights.push_back(directional({0.5f, -0.8f, -0.35f}, {1.0f, 0.95f, 0.88f}, 0.85f));
  s.lights.push_back(directional({-0.6f, -0.3f, -0.7f}, {0.5f, 0.6f, 0.85f}, 0.35f));
  const int checker = addCheckerMaterial(s, 5.0f);
  const int red = addMaterial(s, {0.8f, 0.12f, 0.1f}, {0.9f, 0.9f, 0.9f}, 80.0f);
  const int gold = addMaterial(s, {0.78f, 0.57f, 0.2f}, {1.0f, 0.85f, 0.5f}, 50.0f);
  const int blue = addMaterial(s, {0.15f, 0.32f, 0.8f}, {0.6f, 0.6f, 0.7f}, 30.0f);
  const int green = addMaterial(s, {0.2f, 0.65f, 0.3f}, {0.5f, 0.5f, 0.5f}, 40.0f);
  const int wood = addMaterial(s, {0.45f, 0.28f, 0.14f}, {0.2f, 0.2f, 0.2f}, 20.0f);
  const int purple = addMaterial(s, {0.6f, 0.2f, 0.75f}, {0.7f, 0.7f, 0.7f}, 60.0f);

  scene::SceneObject& floor = addObject(s, "floor", scene::ShapeType::Plane, {0.0f, 0.0f, 0.0f}, checker);
  floor.shape.width = floor.shape.depth = 20.0f;
  floor.shape.segments = 8;
  PlanarMirror mirror;
  mirror.centre = Vec3(0.0f, 1.75f, -3.0f);
  mirror.normal = Vec3(0.0f, 0.0f, 1.0f);
  mirror.halfWidth = 3.0f;
  mirror.halfHeight = 1.45f;
  ms.mirrors.push_back(mirror);
  addFrame(s, mirror, 0.18f, wood);

  scene::SceneObject& sphere = addObject(s, "sphere", scene::ShapeType::Sphere, {-1.6f, 0.8f, -0.6f}, red);
  sphere.shape.radius = 0.8f;
  sphere.shape.slices = 64;
  sphere.shape.stacks = 32;
  scene::SceneObject& torus = addObject(s, "torus", scene::ShapeType::Torus, {0.6f, 1.1f, -1.4f}, gold);
  torus.shape.majorRadius = 0.75f;
  torus.shape.minorRadius = 0.28f;
  torus.transform.rotationAxis = {0.0f, 0.0f, 1.0f};
  torus.transform.rotationDegrees = 0.0f;
  torus.transform.rotationAxis = {1.0f, 0.0f, 0.0f};
  torus.transform.rotationDegrees = 80.0f;
  scene::SceneObject& cube = addObject(s, "cube", scene::ShapeType::Cube, {2.2f, 0.5f, 0.2f}, blue);
  cube.transform.rotationDegrees = 30.0f;
  cube.shape.size = 1.0f;
  scene::SceneObject& cone = addObject(s, "cone", scene::ShapeType::Cone, {-0.2f, 0.6f, 1.2f}, green);
  cone.shape.radius = 0.5f;
  cone.shape.height = 1.2f;
  // Behind the mirror: must never appear in it.
  scene::SceneObject& hidden = addObject(s, "behind the mirror", scene::ShapeType::Cylinder, {-1.0f, 0.9f, -4.2f}, purple);
  hidden.shape.radius = 0.6f;
  hidden.shape.height = 1.8f;
  return ms;
}

MirrorScene facingMirrorsScene(bool straight) {
  MirrorScene ms;
  scene::SceneDescription& s = ms.scene;
  s.background = {0.03f, 0.035f, 0.05f};
  s.ambient = {0.2f, 0.2f, 0.22f};
  s.lights.push_back(directional({0.35f, -0.85f, -0.25f}, {1.0f, 0.95f, 0.88f}, 0.8f));
  s.lights.push_back(directional({-0.5f, -0.4f, 0.6f}, {0.5f, 0.6f, 0.85f}, 0.35f));
  const int checker = addCheckerMaterial(s, 3.0f);
  const int frame = addMaterial(s, {0.0f, 0.0f, 0.0f}, {0.0f, 0.0f, 0.0f}, 0.0f, {0.95f, 0.45f, 0.05f});
  PlanarMirror a, b;
  a.centre = Vec3(0.0f, 1.6f, -4.0f);
  a.normal = Vec3(0.0f, 0.0f, 1.0f);
  a.halfWidth = 2.6f;
  a.halfHeight = 1.4f;
  b = a;
  b.centre = Vec3(0.0f, 1.6f, 4.0f);
  b.normal = Vec3(0.0f, 0.0f, -1.0f);
  ms.mirrors = {a, b};
  // The straight view (tests) counts nested frames: wide enough to stay a pixel wide deep down.
  const float bar = straight ? 0.3f : 0.12f;
  addFrame(s, a, bar, frame);
  addFrame(s, b, bar, frame);
  scene::SceneObject& floor = addObject(s, "floor", scene::ShapeType::Plane, {0.0f, 0.0f, 0.0f}, checker);
  floor.shape.width = 7.0f;
  floor.shape.depth = 8.0f;
  floor.shape.uvRepeat = 2.0f;
  if (straight) {
    s.camera.position = {0.0f, 1.6f, 0.0f};
    s.camera.target = {0.0f, 1.6f, -4.0f};
    s.camera.fovYDegrees = 60.0f;
  } else {
    const int red = addMaterial(s, {0.8f, 0.12f, 0.1f}, {0.9f, 0.9f, 0.9f}, 80.0f);
    const int blue = addMaterial(s, {0.15f, 0.32f, 0.8f}, {0.6f, 0.6f, 0.7f}, 30.0f);
    const int green = addMaterial(s, {0.2f, 0.65f, 0.3f}, {0.5f, 0.5f, 0.5f}, 40.0f);
    scene::SceneObject& sphere = addObject(s, "sphere", scene::ShapeType::Sphere, {-1.0f, 0.55f, -1.5f}, red);
    sphere.shape.radius = 0.55f;
    scene::SceneObject& cube = addObject(s, "cube", scene::ShapeType::Cube, {1.2f, 0.4f, 0.5f}, blue);
    cube.shape.size = 0.8f;
    cube.transform.rotationDegrees = 25.0f;
    scene::SceneObject& cone = addObject(s, "cone", scene::ShapeType::Cone, {-0.4f, 0.5f, 1.8f}, green);
    cone.shape.radius = 0.4f;
    cone.shape.height = 1.0f;
    s.camera.position = {1.5f, 2.0f, 2.4f};
    s.camera.target = {-0.6f, 1.4f, -4.0f};
    s.camera.fovYDegrees = 55.0f;
  }
  s.camera.nearPlane = 0.05f;
  s.camera.farPlane = 200.0f;
  return ms;
}

namespace {

std::unique_ptr<Framebuffer> newTarget(int w, int h) { return Framebuffer::create(w, h, Format::RGBA8, true, true); }

// The framebuffer that becomes the demo's image, shown to DemoOptions::onImageTarget before
// anything is drawn into it.
std::unique_ptr<Framebuffer> imageTarget(const DemoOptions& o, int w, int h) {
  auto fb = newTarget(w, h);
  if (o.onImageTarget) o.onImageTarget(*fb);
  return fb;
}

// The image with alpha forced opaque (blended passes leave alpha < 1 where the scene had none).
DemoResult finish(std::unique_ptr<Framebuffer> fb, std::string report) {
  DemoResult r{render::readColor(*fb), std::move(report), std::move(fb)};
  for (size_t i = 3; i < r.image.rgba.size(); i += 4) r.image.rgba[i] = 255;
  return r;
}

// ---------------------------------------------------------------------------------------------
// mirror, recursive-mirrors, mirror-texture

DemoResult demoMirror(const DemoOptions& o, Device& device) {
  MirrorScene ms = mirrorDemoScene();
  auto renderer = makeRenderer(ms.scene, o);
  auto fb = imageTarget(o, o.width, o.height);
  const render::CameraView camera = sceneCamera(ms.scene, o.width, o.height);
  device.resetStatistics();
  auto costs = renderStencilMirrors(device, *fb, *renderer, camera, ms.mirrors);
  Canvas c;
  const float k = labelScale(o.height);
  c.label(10 * k, 10 * k, "PLANAR MIRROR: STENCIL + REFLECTION MATRIX + CLIP PLANE", k);
  c.draw(device, *fb);
  return finish(std::move(fb), "planar mirror by stencil (1 reflection; the purple cylinder stands behind the mirror and is clipped "
                     "out of the reflection)\n" +
                         costTable(costs));
}

DemoResult demoRecursiveMirrors(const DemoOptions& o, Device& device) {
  MirrorScene ms = facingMirrorsScene(false);
  auto renderer = makeRenderer(ms.scene, o);
  auto fb = imageTarget(o, o.width, o.height);
  const render::CameraView camera = sceneCamera(ms.scene, o.width, o.height);
  MirrorOptions mo;
  mo.maxDepth = std::clamp(o.depth, 0, 250);
  auto costs = renderStencilMirrors(device, *fb, *renderer, camera, ms.mirrors, mo);
  Canvas c;
  const float k = labelScale(o.height);
  c.label(10 * k, 10 * k, format("FACING MIRRORS, DEPTH %d (STENCIL VALUE = LEVEL)", mo.maxDepth), k);
  c.draw(device, *fb);
  return finish(std::move(fb), format("two facing mirrors, recursion depth %d\n", mo.maxDepth) + costTable(costs));
}

DemoResult demoMirrorTexture(const DemoOptions& o, Device& device) {
  MirrorScene ms = mirrorDemoScene();
  auto renderer = makeRenderer(ms.scene, o);
  const int pw = std::max(8, o.width / 2), ph = std::max(8, o.height / 2);
  const render::CameraView camera = sceneCamera(ms.scene, pw, ph);
  auto stencilFb = newTarget(pw, ph);
  auto t0 = std::chrono::steady_clock::now();
  renderStencilMirrors(device, *stencilFb, *renderer, camera, ms.mirrors);
  auto t1 = std::chrono::steady_clock::now();
  auto textureFb = newTarget(pw, ph);
  Texture reflection;
  renderTextureMirror(device, *textureFb, *renderer, camera, ms.mirrors[0], reflection);
  auto t2 = std::chrono::steady_clock::now();
  const io::Image8 a = render::readColor(*stencilFb), b = render::readColor(*textureFb);
  // Compare over the mirror's pixels (where the methods differ at all).
  Image coverage = mirrorCoverage(device, pw, ph, camera, ms.mirrors[0]);
  Framebuffer coverageFb;
  coverageFb.setColor(0, &coverage);
  const io::Image8 mask = render::readColor(coverageFb);
  const ImageDifference inMirror = compareImages(a, b, 8, &mask);
  const ImageDifference whole = compareImages(a, b, 8);

  auto fb = imageTarget(o, o.width, o.height);
  ClearRequest clear;
  clear.color = true;
  clear.colorValue = Vec4(0.1f, 0.1f, 0.12f, 1.0f);
  device.clear(*fb, clear);
  device.flush();
  uploadColor(a, *fb, 0, 0);
  uploadColor(b, *fb, pw, 0);
  uploadColor(differenceImage(a, b, 64.0f), *fb, 0, ph);
  Canvas c;
  const float k = labelScale(o.height);
  c.label(8 * k, 8 * k, "STENCIL MIRROR", k);
  c.label(pw + 8 * k, 8 * k, "RENDER TO TEXTURE, PROJECTIVE UV", k);
  c.label(8 * k, ph + 8 * k, "DIFFERENCE X64", k);
  float y = ph + 20 * k;
  const std::string lines[] = {
      "IN THE MIRROR:",
      format("MEAN |DIFF| %.3f / 255", inMirror.meanAbsolute),
      format("MAX |DIFF| %d / 255", inMirror.maxAbsolute),
      format("PIXELS > 8: %.2f%%", 100.0 * inMirror.fractionAbove),
      "WHOLE IMAGE:",
      format("MEAN |DIFF| %.3f / 255", whole.meanAbsolute),
      format("STENCIL %.0f MS, TEXTURE %.0f MS", std::chrono::duration<double, std::milli>(t1 - t0).count(),
             std::chrono::duration<double, std::milli>(t2 - t1).count()),
  };
  for (const std::string& line : lines) {
    c.text(pw + 12 * k, y, line, k, kWhite);
    y += 11 * k;
  }
  c.draw(device, *fb);
  return finish(std::move(fb), format("stencil mirror vs render-to-texture mirror (%dx%d each)\n"
                            "in the mirror (%zu pixels): mean |diff| %.3f/255, max %d/255, %.2f%% of pixels differ by more "
                            "than 8\nwhole image: mean |diff| %.3f/255, max %d/255\n"
                            "time: stencil %.1f ms, texture %.1f ms\n",
                            pw, ph, inMirror.pixels, inMirror.meanAbsolute, inMirror.maxAbsolute,
                            100.0 * inMirror.fractionAbove, whole.meanAbsolute, whole.maxAbsolute,
                            std::chrono::duration<double, std::milli>(t1 - t0).count(),
                            std::chrono::duration<double, std::milli>(t2 - t1).count()));
}

}  // namespace

namespace {

// ---------------------------------------------------------------------------------------------
// envmap, dynamic-envmap, refraction, fresnel

render::CameraView lookCamera(Vec3 eye, Vec3 target, float fovY, int w, int h) {
  render::CameraView c;
  c.eye = eye;
  c.viewFromWorld = lookAt(eye, target, Vec3(0.0f, 1.0f, 0.0f));
  c.clipFromView = perspective(fovY, float(w) / float(h), 0.05f, 200.0f);
  return c;
}

Mat4 placed(Vec3 at, float degrees = 0.0f, Vec3 axis = Vec3(0.0f, 1.0f, 0.0f), float s = 1.0f) {
  return translate(at) * rotate(degrees, axis) * scale(Vec3(s));
}

// The label's pixel position for a world point (below it by `drop` pixels), centred on the text.
Vec2 labelAt(const render::CameraView& camera, Vec3 p, int w, int h, std::string_view text, float k) {
  const Vec4 c = camera.clipFromView * (camera.viewFromWorld * Vec4(p, 1.0f));
  const float x = (c.x / c.w * 0.5f + 0.5f) * float(w), y = (0.5f - c.y / c.w * 0.5f) * float(h);
  return Vec2(x - Canvas::textWidth(text, k) * 0.5f, y);
}

void clearTarget(Device& device, Framebuffer& fb) {
  ClearRequest clear;
  clear.color = clear.depth = clear.stencil = true;
  device.clear(fb, clear);
}

// Cube faces of about the resolution the view needs (a 90-degree face spans ~1.5 image heights).
int skySize(int height) {
  int size = 64;
  while (size < 512 && size < height) size *= 2;
  return size;
}

io::Result<Texture> environmentFor(const DemoOptions& o) {
  if (o.cubeMapDir.empty()) return makeSkyCubeMap(skySize(o.height));
  std::array<std::string, 6> paths;
  const char* names[] = {"px.png", "nx.png", "py.png", "ny.png", "pz.png", "nz.png"};
  for (int i = 0; i < 6; ++i) paths[size_t(i)] = o.cubeMapDir + "/" + names[i];
  return loadCubeMap(paths);
}

io::Result<DemoResult> demoEnvmap(const DemoOptions& o, Device& device) {
  auto cube = environmentFor(o);
  if (!cube) return cube.error();
  const int w = o.width, h = o.height;
  auto fb = imageTarget(o, w, h);
  const render::CameraView camera = lookCamera(Vec3(0.0f, 0.9f, 7.2f), Vec3(0.0f, 0.1f, 0.0f), 38.0f, w, h);
  clearTarget(device, *fb);
  drawSkybox(device, *fb, camera, *cube, o.debugShading);
  const io::Mesh sphere = scene::makeSphere(1.0f, 96, 48);
  const io::Mesh torus = scene::makeTorus(0.85f, 0.32f, 96, 48);
  SurfaceMaterial chrome;
  chrome.tint = Vec3(0.95f, 0.95f, 0.97f);
  drawEnvironmentMapped(device, *fb, camera, sphere, placed(Vec3(-2.5f, 0.0f, 0.0f)), *cube, chrome, o.debugShading);
  SurfaceMaterial gold = chrome;
  gold.tint = Vec3(1.0f, 0.78f, 0.42f);
  drawEnvironmentMapped(device, *fb, camera, torus, placed(Vec3(0.0f, 0.0f, 0.0f), 70.0f, Vec3(1.0f, 0.25f, 0.0f)), *cube,
                        gold, o.debugShading);
  // GL 1.x: a sphere map made from the cube map for this camera, texture coordinates per vertex.
  const Mat4 worldFromEye = inverse(camera.viewFromWorld);
  Texture sphereMap = makeSphereMap(*cube, 256, worldFromEye);
  SurfaceMaterial sphereMapped = chrome;
  sphereMapped.model = SurfaceModel::SphereMap;
  sphereMapped.sphereMap = &sphereMap;
  drawEnvironmentMapped(device, *fb, camera, sphere, placed(Vec3(2.5f, 0.0f, 0.0f)), *cube, sphereMapped, o.debugShading);

  // The sphere map itself, inset at the top right.
  const int inset = std::max(16, h / 4);
  Framebuffer insetFb;
  Image insetImage(Format::RGBA8, sphereMap.width(), sphereMap.height());
  std::memcpy(insetImage.data(), sphereMap.level(0).data(), sphereMap.level(0).sizeBytes());
  insetFb.setColor(0, &insetImage);
  io::Image8 full = render::readColor(insetFb), scaled;
  scaled.width = scaled.height = inset;
  scaled.rgba.resize(size_t(inset) * size_t(inset) * 4);
  for (int y = 0; y < inset; ++y)
    for (int x = 0; x < inset; ++x)
      for (int ch = 0; ch < 4; ++ch)
        scaled.rgba[(size_t(y) * size_t(inset) + size_t(x)) * 4 + size_t(ch)] =
            full.rgba[(size_t(y * full.height / inset) * size_t(full.width) + size_t(x * full.width / inset)) * 4 + size_t(ch)];
  const float k = labelScale(h);
  const int margin = int(8 * k);
  uploadColor(scaled, *fb, w - inset - margin, margin);
  Canvas c;
  c.label(10 * k, 10 * k, "ENVIRONMENT MAPPING", k);
  const float ks = std::max(1.0f, k - 1.0f);
  c.label(float(w - margin) - Canvas::textWidth("SPHERE MAP TEXTURE", ks), float(inset + margin + 4 * k), "SPHERE MAP TEXTURE", ks);
  const char* names[] = {"CUBE MAP: REFLECT(I,N)", "CUBE MAP, GOLD TINT", "SPHERE MAP (GL 1.X)"};
  const float xs[] = {-2.5f, 0.0f, 2.5f};
  for (int i = 0; i < 3; ++i) {
    Vec2 p = labelAt(camera, Vec3(xs[i], -1.3f, 0.0f), w, h, names[i], ks);
    c.label(p.x, p.y, names[i], ks);
  }
  c.draw(device, *fb);
  return finish(std::move(fb), std::string("static cube map (") + (o.cubeMapDir.empty() ? "procedural sky" : o.cubeMapDir) +
                         ", mipmapped) reflected per pixel by a sphere and a torus; the right sphere uses "
                         "a 256^2 sphere map made from the cube map for this view, with per-vertex GL_SPHERE_MAP texgen\n");
}

// The dynamic scene: a chrome sphere on a floor with objects orbiting it.
scene::SceneDescription orbitScene(int frame) {
  scene::SceneDescription s;
  s.background = {0.5f, 0.6f, 0.7f};
  s.ambient = {0.25f, 0.25f, 0.27f};
  s.lights.push_back(directional({0.45f, -0.8f, 0.35f}, {1.0f, 0.96f, 0.9f}, 0.85f));
  s.lights.push_back(directional({-0.5f, -0.3f, -0.6f}, {0.5f, 0.6f, 0.85f}, 0.3f));
  const int checker = addCheckerMaterial(s, 6.0f);
  scene::SceneObject& floor = addObject(s, "floor", scene::ShapeType::Plane, {0.0f, 0.0f, 0.0f}, checker);
  floor.shape.width = floor.shape.depth = 24.0f;
  floor.shape.segments = 8;
  const float t = 2.0f * kPi * float(frame % 120) / 120.0f;
  struct Orbiter {
    scene::ShapeType type;
    io::Vec3 color;
    float radius, height, phase, speed;
  };
  const Orbiter orbiters[] = {
      {scene::ShapeType::Cube, {0.85f, 0.15f, 0.1f}, 2.6f, 0.5f, 0.0f, 1.0f},
      {scene::ShapeType::Sphere, {0.2f, 0.7f, 0.3f}, 2.9f, 1.2f, 2.1f, 1.0f},
      {scene::ShapeType::Cone, {0.2f, 0.35f, 0.9f}, 2.4f, 0.55f, 4.2f, 1.0f},
      {scene::ShapeType::Torus, {0.95f, 0.75f, 0.2f}, 3.6f, 1.9f, 1.0f, -2.0f},
  };
  for (const Orbiter& b : orbiters) {
    const int m = addMaterial(s, b.color, {0.7f, 0.7f, 0.7f}, 50.0f);
    const float a = b.phase + b.speed * t;
    scene::SceneObject& obj = addObject(s, "orbiter", b.type,
                                        {b.radius * std::cos(a), b.height + 0.25f * std::sin(2.0f * a), b.radius * std::sin(a)}, m);
    obj.shape.radius = 0.45f;
    obj.shape.size = 0.8f;
    obj.shape.height = 0.9f;
    obj.shape.majorRadius = 0.4f;
    obj.shape.minorRadius = 0.15f;
    obj.transform.rotationAxis = {0.3f, 1.0f, 0.2f};
    obj.transform.rotationAxis = {0.28f, 0.93f, 0.19f};
    obj.transform.rotationDegrees = a * 180.0f / kPi * 1.5f;
  }
  return s;
}

DemoResult demoDynamicEnvmap(const DemoOptions& o, Device& device) {
  const int w = o.width, h = o.height;
  const Texture sky = makeSkyCubeMap(skySize(o.height / 3));
  scene::SceneDescription s = orbitScene(o.frame);
  auto renderer = makeRenderer(s, o);
  const Vec3 centre(0.0f, 1.1f, 0.0f);
  DynamicCubeMap dynamic(skySize(o.height / 3));
  device.resetStatistics();
  auto t0 = std::chrono::steady_clock::now();
  dynamic.render(device, *renderer, centre, &sky);
  auto t1 = std::chrono::steady_clock::now();
  const uint64_t faceFragments = device.statistics().fragmentsShaded;

  auto fb = imageTarget(o, w, h);
  const render::CameraView camera = lookCamera(Vec3(0.0f, 2.9f, 7.8f), Vec3(0.0f, 0.9f, 0.0f), 40.0f, w, h);
  clearTarget(device, *fb);
  drawSkybox(device, *fb, camera, sky, o.debugShading);
  render::RenderOptions ro;
  ro.clearColor = false;
  renderer->render(device, *fb, camera, ro);
  SurfaceMaterial chrome;
  chrome.tint = Vec3(0.92f, 0.93f, 0.95f);
  const io::Mesh sphere = scene::makeSphere(1.1f, 96, 48);
  drawEnvironmentMapped(device, *fb, camera, sphere, placed(centre), dynamic.texture(), chrome, o.debugShading);
  auto t2 = std::chrono::steady_clock::now();

  // The six faces along the bottom, in GL order.
  const float k = labelScale(h);
  const int face = std::max(8, h / 7), margin = int(6 * k);
  Canvas c;
  for (int f = 0; f < kCubeFaces; ++f) {
    // Shown as cube-face images are stored (row 0 = t = 0 at the top), so each face reads upright.
    const Image& level = dynamic.texture().level(0, f);
    io::Image8 full, scaled;
    full.width = level.width();
    full.height = level.height();
    full.rgba.assign(level.data(), level.data() + size_t(full.width) * size_t(full.height) * 4);
    scaled.width = scaled.height = face;
    scaled.rgba.resize(size_t(face) * size_t(face) * 4);
    for (int y = 0; y < face; ++y)
      for (int x = 0; x < face; ++x)
        for (int ch = 0; ch < 4; ++ch)
          scaled.rgba[(size_t(y) * size_t(face) + size_t(x)) * 4 + size_t(ch)] =
              full.rgba[(size_t(y * full.height / face) * size_t(full.width) + size_t(x * full.width / face)) * 4 + size_t(ch)];
    const int x = margin + f * (face + margin), y = h - face - margin;
    uploadColor(scaled, *fb, x, y);
    const char* names[] = {"+X", "-X", "+Y", "-Y", "+Z", "-Z"};
    c.label(float(x + 3 * k), float(y + 3 * k), names[f], k);
  }
  c.label(10 * k, 10 * k, format("DYNAMIC CUBE MAP, FRAME %d: 6 RENDERS FROM THE SPHERE'S CENTRE", o.frame), k);
  c.draw(device, *fb);
  return finish(std::move(fb), format("dynamic cube map, frame %d: 6 faces of %d^2 rendered from the sphere centre in %.1f ms "
                            "(%llu fragments), main view %.1f ms\n",
                            o.frame, dynamic.size(), std::chrono::duration<double, std::milli>(t1 - t0).count(),
                            (unsigned long long)faceFragments, std::chrono::duration<double, std::milli>(t2 - t1).count()));
}

DemoResult demoRefraction(const DemoOptions& o, Device& device) {
  const int w = o.width, h = o.height;
  const Texture sky = makeSkyCubeMap(skySize(o.height));
  auto fb = imageTarget(o, w, h);
  const render::CameraView camera = lookCamera(Vec3(0.0f, 0.5f, 9.0f), Vec3(0.0f, 0.15f, 0.0f), 36.0f, w, h);
  clearTarget(device, *fb);
  drawSkybox(device, *fb, camera, sky, o.debugShading);
  const float r = 0.95f;
  const io::Mesh sphere = scene::makeSphere(r, 96, 48);
  struct Case {
    const char* label;
    const char* detail;
    float outside;
    Vec3 inside;
  };
  const Case cases[] = {
      {"WATER", "N = 1.33", 1.0f, Vec3(1.33f)},
      {"GLASS", "N = 1.5", 1.0f, Vec3(1.5f)},
      {"DISPERSION", "R 1.45 G 1.52 B 1.62", 1.0f, Vec3(1.45f, 1.52f, 1.62f)},
      {"AIR BUBBLE IN WATER", "1.0 IN 1.33: TIR", 1.33f, Vec3(1.0f)},
  };
  const float xs[] = {-3.3f, -1.1f, 1.1f, 3.3f};
  const float k = labelScale(h);
  Canvas c;
  for (int i = 0; i < 4; ++i) {
    const Vec3 at(xs[i], 0.0f, 0.0f);
    SurfaceMaterial glass;
    glass.model = SurfaceModel::Refract;
    glass.outsideIndex = cases[i].outside;
    glass.insideIndex = cases[i].inside;
    glass.sphere = Vec4(at, r);
    glass.refractTint = Vec3(0.97f, 0.99f, 1.0f);
    glass.totalInternalReflectionMark = Vec4(1.0f, 0.2f, 0.7f, 0.35f);
    drawEnvironmentMapped(device, *fb, camera, sphere, placed(at), sky, glass, o.debugShading);
    const float ks = std::max(1.0f, k - 1.0f);
    Vec2 p = labelAt(camera, at + Vec3(0.0f, -1.25f, 0.0f), w, h, cases[i].label, ks);
    c.label(p.x, p.y, cases[i].label, ks);
    p = labelAt(camera, at + Vec3(0.0f, -1.25f, 0.0f), w, h, cases[i].detail, ks);
    c.label(p.x, p.y + 11.0f * ks, cases[i].detail, ks);
  }
  c.label(10 * k, 10 * k, "REFRACTION: SNELL'S LAW THROUGH BOTH SURFACES OF EACH SPHERE", k);
  c.label(10 * k, 22 * k, format("TIR (PINK) PAST THE CRITICAL ANGLE %.1f DEG", criticalAngle(1.33f, 1.0f) * 180.0f / kPi),
          k);
  c.draw(device, *fb);
  return finish(std::move(fb), format("refraction through spheres (entry and exit interfaces): water 1.33, glass 1.5, dispersion "
                            "1.45/1.52/1.62, air bubble in water (total internal reflection beyond %.2f degrees, tinted)\n",
                            criticalAngle(1.33f, 1.0f) * 180.0f / kPi));
}

DemoResult demoFresnel(const DemoOptions& o, Device& device) {
  const int w = o.width, h = o.height, pw = std::max(8, w / 2);
  const Texture sky = makeSkyCubeMap(skySize(o.height));
  const render::CameraView camera = lookCamera(Vec3(0.0f, 0.5f, 5.0f), Vec3(0.0f, 0.0f, 0.0f), 40.0f, pw, h);
  const float r = 1.15f;
  const io::Mesh sphere = scene::makeSphere(r, 128, 64);
  io::Image8 panels[2];
  for (int i = 0; i < 2; ++i) {
    auto fb = newTarget(pw, h);
    clearTarget(device, *fb);
    drawSkybox(device, *fb, camera, sky, o.debugShading);
    SurfaceMaterial glass;
    glass.model = i == 0 ? SurfaceModel::FresnelExact : SurfaceModel::FresnelSchlick;
    glass.insideIndex = Vec3(o.eta);
    glass.sphere = Vec4(0.0f, 0.0f, 0.0f, r);
    drawEnvironmentMapped(device, *fb, camera, sphere, Mat4::identity(), sky, glass, o.debugShading);
    panels[i] = render::readColor(*fb);
  }
  const ImageDifference d = compareImages(panels[0], panels[1], 4);
  auto fb = imageTarget(o, w, h);
  clearTarget(device, *fb);
  device.flush();
  uploadColor(panels[0], *fb, 0, 0);
  uploadColor(panels[1], *fb, pw, 0);
  // The difference, amplified, inset at the bottom right.
  const int iw = pw / 3, ih = h / 3;
  io::Image8 diff = differenceImage(panels[0], panels[1], 20.0f), inset;
  inset.width = iw;
  inset.height = ih;
  inset.rgba.resize(size_t(iw) * size_t(ih) * 4);
  for (int y = 0; y < ih; ++y)
    for (int x = 0; x < iw; ++x)
      for (int ch = 0; ch < 4; ++ch)
        inset.rgba[(size_t(y) * size_t(iw) + size_t(x)) * 4 + size_t(ch)] =
            diff.rgba[(size_t(y * h / ih) * size_t(pw) + size_t(x * pw / iw)) * 4 + size_t(ch)];
  const float k = labelScale(h), ks = std::max(1.0f, k - 1.0f);
  uploadColor(inset, *fb, w - iw - int(8 * ks), h - ih - int(8 * ks));
  Canvas c;
  c.fillRect(float(pw) - k, 0.0f, float(pw) + k, float(h), Vec4(0.0f, 0.0f, 0.0f, 1.0f));
  c.label(10 * ks, 10 * ks, format("EXACT FRESNEL (RS+RP)/2, N = %.2f", o.eta), ks);
  c.label(pw + 10 * ks, 10 * ks, format("SCHLICK R0+(1-R0)(1-COS)^5, R0 = %.4f", fresnelR0(1.0f, o.eta)), ks);
  c.label(float(w) - 8 * ks - Canvas::textWidth("|EXACT - SCHLICK| X20", ks), float(h - ih) - 20 * ks, "|EXACT - SCHLICK| X20", ks);
  c.label(10 * ks, float(h) - 18 * ks, format("MEAN |DIFF| %.2f/255, MAX %d/255", d.meanAbsolute, d.maxAbsolute), ks);
  c.draw(device, *fb);
  return finish(std::move(fb), format("glass sphere (n = %.3f) mixing reflection and refraction: exact Fresnel (left) vs Schlick "
                            "(right); image difference mean %.3f/255, max %d/255, %.2f%% of pixels differ by more than 4\n",
                            o.eta, d.meanAbsolute, d.maxAbsolute, 100.0 * d.fractionAbove));
}

}  // namespace

namespace {

// ---------------------------------------------------------------------------------------------
// shading: flat, Gouraud, Phong; ambient, diffuse, specular alone

struct ShadingLight {
  Vec3 position{3.5f, 4.0f, 5.0f};
  Vec3 color{1.0f, 1.0f, 1.0f};
  Vec3 ambient{0.22f, 0.22f, 0.25f};
  Vec3 diffuse{0.85f, 0.32f, 0.18f};
  Vec3 specular{0.9f, 0.9f, 0.9f};
  float shininess = 40.0f;
  Vec3 eye{0.0f, 0.0f, 4.6f};
};

enum ShadingTerms : int { kAmbient = 1, kDiffuse = 2, kSpecular = 4, kAllTerms = 7 };

// Blinn-Phong at one point: ambient + diffuse (N.L) + specular (N.H)^shininess.
Vec3v blinnPhong(const ShadingLight& L, const Vec3v& p, const Vec3v& nIn, int terms) {
  const Vec3v n = normalize(nIn);
  const Vec3v l = normalize(Vec3v(Float(L.position.x), Float(L.position.y), Float(L.position.z)) - p);
  const Vec3v v = normalize(Vec3v(Float(L.eye.x), Float(L.eye.y), Float(L.eye.z)) - p);
  const Float nl = dot(n, l);
  Vec3v c(Float(0.0f));
  auto term = [](Vec3 k) { return Vec3v(Float(k.x), Float(k.y), Float(k.z)); };
  if (terms & kAmbient) c += term(L.ambient * L.diffuse);
  if (terms & kDiffuse) c += term(L.diffuse * L.color) * simd::max(nl, Float(0.0f));
  if (terms & kSpecular) {
    const Vec3v hv = normalize(l + v);
    const Float s = simd::pow(simd::max(dot(n, hv), Float(0.0f)), Float(L.shininess));
    c += term(L.specular * L.color) * simd::select(simd::greaterThan(nl, Float(0.0f)), s, Float(0.0f));
  }
  return c;
}

struct ShadingVaryings {
  Vec3v position;
  Vec3v normal;
  Vec3v color;
};

struct ShadingVertexShader final : VertexShader {
  Mat4 worldFromObject, normalFromObject, clipFromWorld;
  ShadingLight light;
  bool perVertex = false;
  void run(const VertexInput& in, VertexOutput& out) const override {
    const Vec4v p = worldFromObject * Vec4v(in.attributes[0].xyz(), Float(1.0f));
    out.position = clipFromWorld * p;
    ShadingVaryings& v = varyingsOf<ShadingVaryings>(out);
    v.position = p.xyz();
    v.normal = normalFromObject.transformDirection(in.attributes[1].xyz());
    v.color = perVertex ? blinnPhong(light, v.position, v.normal, kAllTerms) : Vec3v(Float(0.0f));
  }
};

struct ShadingFragmentShader final : FragmentShader {
  ShadingLight light;
  bool perVertex = false;
  int terms = kAllTerms;
  render::DebugShading debug = render::DebugShading::None;
  void run(const FragmentInput& in, FragmentOutput& out) const override {
    const ShadingVaryings& v = varyingsOf<ShadingVaryings>(in);
    if (debug != render::DebugShading::None) {
      render::DebugSurface surface;
      surface.normal = v.normal;
      out.color[0] = render::debugColor(debug, surface);
      return;
    }
    const Vec3v c = perVertex ? v.color : blinnPhong(light, v.position, v.normal, terms);
    out.color[0] = Vec4v(simd::clamp(c.x, Float(0.0f), Float(1.0f)), simd::clamp(c.y, Float(0.0f), Float(1.0f)),
                         simd::clamp(c.z, Float(0.0f), Float(1.0f)), Float(1.0f));
  }
};

// Every triangle with its own three vertices and its face normal (flat shading's input).
io::Mesh facetted(const io::Mesh& m) {
  io::Mesh out;
  for (size_t t = 0; t + 2 < m.indices.size(); t += 3) {
    Vec3 p[3];
    for (int k = 0; k < 3; ++k) {
      const uint32_t i = m.indices[t + size_t(k)];
      p[k] = Vec3(m.positions[3 * i], m.positions[3 * i + 1], m.positions[3 * i + 2]);
    }
    const Vec3 n = normalize(cross(p[1] - p[0], p[2] - p[0]));
    for (int k = 0; k < 3; ++k) {
      out.positions.insert(out.positions.end(), {p[k].x, p[k].y, p[k].z});
      out.normals.insert(out.normals.end(), {n.x, n.y, n.z});
      out.texcoords.insert(out.texcoords.end(), {0.0f, 0.0f});
      out.indices.push_back(uint32_t(out.indices.size()));
    }
  }
  return out;
}

void drawShaded(Device& device, Framebuffer& fb, const io::Mesh& mesh, const Mat4& worldFromObject,
                const render::CameraView& camera, const ShadingLight& light, bool perVertex, bool flat, int terms,
                render::DebugShading debug) {
  ShadingVertexShader vs;
  vs.worldFromObject = worldFromObject;
  vs.normalFromObject = normalMatrix(worldFromObject);
  vs.clipFromWorld = camera.clipFromView * camera.viewFromWorld;
  vs.light = light;
  vs.perVertex = perVertex;
  ShadingFragmentShader fs;
  fs.light = light;
  fs.perVertex = perVertex;
  fs.terms = terms;
  fs.debug = debug;
  Program program;
  program.vertex = &vs;
  program.fragment = &fs;
  program.attributeMask = 0b11;
  program.varyingCount = varyingCountOf<ShadingVaryings>();
  // GL_FLAT: the whole triangle takes the provoking (last) vertex's colour (GL 1.5 section 2.14.7).
  if (flat)
    for (int i = 6; i < 9; ++i) program.interpolation[i] = Interpolation::Flat;
  RenderState state;
  state.viewport = Viewport{0.0f, 0.0f, float(fb.width()), float(fb.height()), 0.0f, 1.0f};
  state.depthStencil.depthTest = true;
  state.raster.cull = CullMode::Back;
  const render::MeshInput input = render::meshInput(mesh);
  DrawCall call;
  call.attributes = input.attributes;
  call.count = uint32_t(mesh.indices.size());
  call.indices = &input.indices;
  call.program = &program;
  call.state = &state;
  call.target = &fb;
  device.draw(call);
  device.flush();
}

DemoResult demoShading(const DemoOptions& o, Device& device) {
  const int w = o.width, h = o.height, pw = std::max(8, w / 3), ph = std::max(8, h / 2);
  const io::Mesh torus = scene::makeTorus(1.0f, 0.45f, 28, 14);
  const io::Mesh flatTorus = facetted(torus);
  const Mat4 model = rotate(62.0f, Vec3(1.0f, 0.0f, 0.0f)) * rotate(-20.0f, Vec3(0.0f, 1.0f, 0.0f));
  ShadingLight light;
  render::CameraView camera;
  camera.eye = light.eye;
  camera.viewFromWorld = lookAt(light.eye, Vec3(0.0f), Vec3(0.0f, 1.0f, 0.0f));
  camera.clipFromView = perspective(38.0f, float(pw) / float(ph), 0.1f, 50.0f);
  struct Panel {
    const char* label;
    bool perVertex, flat;
    int terms;
  };
  const Panel panels[] = {
      {"FLAT (ONE COLOUR PER FACE)", true, true, kAllTerms},
      {"GOURAUD (LIT PER VERTEX)", true, false, kAllTerms},
      {"PHONG (LIT PER PIXEL)", false, false, kAllTerms},
      {"AMBIENT KA*IA", false, false, kAmbient},
      {"DIFFUSE KD*MAX(N.L,0)", false, false, kDiffuse},
      {"SPECULAR KS*(N.H)^40", false, false, kSpecular},
  };
  auto fb = imageTarget(o, w, h);
  clearTarget(device, *fb);
  device.flush();
  const float k = labelScale(h);
  const float ks = std::max(1.0f, k - 1.0f);
  Canvas c;
  for (int i = 0; i < 6; ++i) {
    auto panel = newTarget(pw, ph);
    ClearRequest clear;
    clear.color = clear.depth = true;
    clear.colorValue = Vec4(0.09f + 0.015f * float(i / 3), 0.1f, 0.13f, 1.0f);
    device.clear(*panel, clear);
    drawShaded(device, *panel, panels[i].flat ? flatTorus : torus, model, camera, light, panels[i].perVertex, panels[i].flat,
               panels[i].terms, o.debugShading);
    const int x = (i % 3) * pw, y = (i / 3) * ph;
    pasteColor(*panel, *fb, x, y);
    c.label(float(x) + 8 * ks, float(y) + 8 * ks, panels[i].label, ks);
  }
  c.fillRect(0.0f, float(ph) - 1.0f, float(w), float(ph) + 1.0f, Vec4(0.0f, 0.0f, 0.0f, 1.0f));
  c.fillRect(float(pw) - 1.0f, 0.0f, float(pw) + 1.0f, float(h), Vec4(0.0f, 0.0f, 0.0f, 1.0f));
  c.fillRect(float(2 * pw) - 1.0f, 0.0f, float(2 * pw) + 1.0f, float(h), Vec4(0.0f, 0.0f, 0.0f, 1.0f));
  c.draw(device, *fb);
  return finish(std::move(fb), format("one torus (%zu triangles), point light: flat (face normals, provoking vertex), Gouraud "
                            "(Blinn-Phong per vertex), Phong (per pixel); below, the per-pixel terms alone\n",
                            torus.triangleCount()));
}

// ---------------------------------------------------------------------------------------------
// textures: wrap modes, filters, mip levels

struct TexVaryings {
  Vec2v uv;
  Vec3v world;
};

struct TexVertexShader final : VertexShader {
  Mat4 clipFromWorld;
  void run(const VertexInput& in, VertexOutput& out) const override {
    out.position = clipFromWorld * Vec4v(in.attributes[0].xyz(), Float(1.0f));
    TexVaryings& v = varyingsOf<TexVaryings>(out);
    v.uv = Vec2v(in.attributes[1].x, in.attributes[1].y);
    v.world = in.attributes[0].xyz();
  }
};

// Strip i (world x in [x0 + i * width, x0 + (i + 1) * width)) samples choice i.
struct StripFragmentShader final : FragmentShader {
  struct Choice {
    const Texture* texture;
    SamplerState sampler;
  };
  std::vector<Choice> choices;
  float x0 = 0.0f, width = 1.0f;
  bool separators = false;
  render::DebugShading debug = render::DebugShading::None;
  void run(const FragmentInput& in, FragmentOutput& out) const override {
    const TexVaryings& v = varyingsOf<TexVaryings>(in);
    const simd::Int strip = simd::toInt(simd::floor((v.world.x - x0) / width));
    const Vec3v coords(v.uv.x, v.uv.y, Float(0.0f));
    Vec4v c(Float(0.0f));
    for (int i = 0; i < int(choices.size()); ++i) {
      const Mask lanes = simd::equal(strip, simd::Int(i)) | (i == 0 ? simd::lessThan(strip, simd::Int(0)) : Mask::none()) |
                         (i + 1 == int(choices.size()) ? simd::greaterThan(strip, simd::Int(i)) : Mask::none());
      if (simd::none(lanes & in.coverage)) continue;
      const Choice& choice = choices[size_t(i)];
      Vec4v s;
      if (debug != render::DebugShading::None) {
        // The quads are planar: their normal is that of the plane through the world positions.
        render::DebugSurface surface;
        surface.normal = cross(Vec3v(simd::dFdx(v.world.x), simd::dFdx(v.world.y), simd::dFdx(v.world.z)),
                               Vec3v(simd::dFdy(v.world.x), simd::dFdy(v.world.y), simd::dFdy(v.world.z)));
        surface.hasUv = true;
        surface.uv = v.uv;
        surface.texture = choice.texture;
        surface.sampler = choice.sampler;
        surface.coords = coords;
        s = render::debugColor(debug, surface);
      } else {
        s = Vec4v(sample(*choice.texture, choice.sampler, coords).xyz(), Float(1.0f));
      }
      for (int ch = 0; ch < 4; ++ch) c[ch] = simd::select(lanes, s[ch], c[ch]);
    }
    if (separators && debug == render::DebugShading::None) {
      // A thin dark line on each strip boundary.
      const Float f = simd::fract((v.world.x - x0) / width);
      const Mask edge = simd::lessThan(simd::min(f, Float(1.0f) - f), Float(0.012f));
      for (int ch = 0; ch < 3; ++ch) c[ch] = simd::select(edge, Float(0.05f), c[ch]);
    }
    out.color[0] = Vec4v(c.xyz(), Float(1.0f));
  }
};

void drawTexturedQuads(Device& device, Framebuffer& fb, const Mat4& clipFromWorld, const std::vector<float>& vertices,
                       const StripFragmentShader& fs) {
  TexVertexShader vs;
  vs.clipFromWorld = clipFromWorld;
  Program program;
  program.vertex = &vs;
  program.fragment = &fs;
  program.attributeMask = 0b11;
  program.varyingCount = varyingCountOf<TexVaryings>();
  RenderState state;
  state.viewport = Viewport{0.0f, 0.0f, float(fb.width()), float(fb.height()), 0.0f, 1.0f};
  VertexAttribute attrs[2];
  attrs[0].data = vertices.data();
  attrs[0].sizeBytes = vertices.size() * sizeof(float);
  attrs[0].components = 3;
  attrs[0].stride = 5 * sizeof(float);
  attrs[1].data = vertices.data() + 3;
  attrs[1].sizeBytes = (vertices.size() - 3) * sizeof(float);
  attrs[1].components = 2;
  attrs[1].stride = 5 * sizeof(float);
  DrawCall call;
  call.primitive = Primitive::Quads;
  call.attributes = attrs;
  call.count = uint32_t(vertices.size() / 5);
  call.program = &program;
  call.state = &state;
  call.target = &fb;
  device.draw(call);
  device.flush();
}

void addQuad(std::vector<float>& v, Vec3 a, Vec3 b, Vec3 c, Vec3 d, Vec2 uv0, Vec2 uv1) {
  const float q[] = {a.x, a.y, a.z, uv0.x, uv0.y, b.x, b.y, b.z, uv1.x, uv0.y,
                     c.x, c.y, c.z, uv1.x, uv1.y, d.x, d.y, d.z, uv0.x, uv1.y};
  v.insert(v.end(), std::begin(q), std::end(q));
}

Texture textureFromImage(const io::Image8& image, bool mipmaps) {
  Texture t(TextureType::k2D, Format::RGBA8, image.width, image.height, 1, mipmaps ? 0 : 1);
  for (int y = 0; y < image.height; ++y)
    std::memcpy(t.level(0).row<uint8_t>(image.height - 1 - y), image.rgba.data() + size_t(y) * size_t(image.width) * 4,
                size_t(image.width) * 4);
  if (mipmaps) t.generateMipmaps(0);
  return t;
}

const Vec3 kMipTints[] = {{1.0f, 0.25f, 0.2f}, {1.0f, 0.6f, 0.1f}, {0.95f, 0.95f, 0.2f}, {0.3f, 0.9f, 0.3f},
                          {0.2f, 0.85f, 0.95f}, {0.3f, 0.4f, 1.0f}, {0.7f, 0.35f, 1.0f}, {1.0f, 0.4f, 0.8f},
                          {0.8f, 0.8f, 0.8f}};

DemoResult demoTextures(const DemoOptions& o, Device& device) {
  const int w = o.width, h = o.height, bandH = std::max(8, int(float(h) * 0.38f)), floorH = std::max(8, h - bandH);
  const float k = labelScale(h), ks = std::max(1.0f, k - 1.0f);

  // An asymmetric image (an F on a gradient, blue edge) so every wrap mode is recognisable.
  io::Image8 letter;
  letter.width = letter.height = 64;
  letter.rgba.resize(64 * 64 * 4);
  for (int y = 0; y < 64; ++y)
    for (int x = 0; x < 64; ++x) {
      uint8_t* p = &letter.rgba[size_t(y * 64 + x) * 4];
      const int gx = (x - 12) / 8, gy = (y - 4) / 8;
      const bool ink = x >= 12 && gx < 5 && y >= 4 && gy < 7 && glyphPixel('F', gx, gy);
      const bool edge = x < 2 || y < 2 || x > 61 || y > 61;
      const Vec3 c = ink ? Vec3(0.1f, 0.1f, 0.1f) : edge ? Vec3(0.1f, 0.3f, 0.9f) : Vec3(0.95f, 0.6f + 0.35f * x / 63.0f, 0.5f);
      p[0] = uint8_t(c.x * 255.0f);
      p[1] = uint8_t(c.y * 255.0f);
      p[2] = uint8_t(c.z * 255.0f);
      p[3] = 255;
    }
  const Texture letterTexture = textureFromImage(letter, false);
  const Texture checker = textureFromImage(scene::makeCheckerTexture(256, 8), true);
  Texture tinted = checker;
  for (int level = 0; level < tinted.levelCount(); ++level) {
    Image& img = tinted.level(level);
    const Vec3 tint = kMipTints[std::min(level, 8)];
    for (int y = 0; y < img.height(); ++y) {
      uint8_t* row = img.row<uint8_t>(y);
      for (int x = 0; x < img.width(); ++x)
        for (int ch = 0; ch < 3; ++ch) row[4 * x + ch] = uint8_t(float(row[4 * x + ch]) * (0.35f + 0.65f * tint[ch]));
    }
  }
  tinted.touch();

  auto fb = imageTarget(o, w, h);
  clearTarget(device, *fb);
  device.flush();
  Canvas c;

  // Top band: the wrap modes on texture coordinates [-1, 2]^2.
  {
    auto band = newTarget(w, bandH);
    ClearRequest clear;
    clear.color = true;
    clear.colorValue = Vec4(0.12f, 0.13f, 0.16f, 1.0f);
    device.clear(*band, clear);
    const Wrap wraps[] = {Wrap::Repeat, Wrap::MirroredRepeat, Wrap::ClampToEdge, Wrap::ClampToBorder};
    const char* names[] = {"REPEAT", "MIRRORED_REPEAT", "CLAMP_TO_EDGE", "CLAMP_TO_BORDER"};
    const float side = std::min(float(bandH) - 26.0f * ks, float(w) / 4.0f - 20.0f);
    for (int i = 0; i < 4; ++i) {
      StripFragmentShader fs;
      fs.debug = o.debugShading;
      SamplerState s;
      s.wrapS = s.wrapT = wraps[i];
      s.minFilter = Filter::Linear;
      s.magFilter = Filter::Nearest;
      s.borderColor = Vec4(0.95f, 0.85f, 0.2f, 1.0f);
      fs.choices.push_back({&letterTexture, s});
      const float x0 = (float(i) + 0.5f) * float(w) / 4.0f - side * 0.5f, y0 = 8.0f * ks;
      std::vector<float> quad;
      // Pixel coordinates, y down: texture t = -1 at the bottom edge.
      addQuad(quad, Vec3(x0, y0 + side, 0.0f), Vec3(x0 + side, y0 + side, 0.0f), Vec3(x0 + side, y0, 0.0f), Vec3(x0, y0, 0.0f),
              Vec2(-1.0f, -1.0f), Vec2(2.0f, 2.0f));
      drawTexturedQuads(device, *band, ortho(0.0f, float(w), float(bandH), 0.0f, -1.0f, 1.0f), quad, fs);
      c.label(x0 + side * 0.5f - Canvas::textWidth(names[i], ks) * 0.5f, y0 + side + 6.0f * ks, names[i], ks);
    }
    pasteColor(*band, *fb, 0, 0);
  }

  // Bottom: one floor plane, a strip per min filter, and the tinted mip levels.
  {
    auto floor = newTarget(w, floorH);
    ClearRequest clear;
    clear.color = clear.depth = true;
    clear.colorValue = Vec4(0.55f, 0.65f, 0.8f, 1.0f);
    device.clear(*floor, clear);
    const Filter filters[] = {Filter::Nearest, Filter::Linear, Filter::NearestMipmapNearest, Filter::LinearMipmapNearest,
                              Filter::NearestMipmapLinear, Filter::LinearMipmapLinear};
    const char* names[] = {"NEAREST", "LINEAR", "N_MIP_N", "L_MIP_N", "N_MIP_L", "L_MIP_L", "MIP LEVEL"};
    StripFragmentShader fs;
    fs.debug = o.debugShading;
    for (Filter f : filters) {
      SamplerState s;
      s.minFilter = f;
      s.magFilter = Filter::Linear;
      fs.choices.push_back({&checker, s});
    }
    SamplerState trilinear;
    trilinear.minFilter = Filter::LinearMipmapLinear;
    fs.choices.push_back({&tinted, trilinear});
    const float strip = 1.75f, x0 = -strip * 3.5f;
    fs.x0 = x0;
    fs.width = strip;
    fs.separators = true;
    std::vector<float> quad;
    const float zNear = 6.0f, zFar = -150.0f, uvScale = 0.5f;
    addQuad(quad, Vec3(x0, 0.0f, zNear), Vec3(-x0, 0.0f, zNear), Vec3(-x0, 0.0f, zFar), Vec3(x0, 0.0f, zFar),
            Vec2(x0 * uvScale, -zNear * uvScale), Vec2(-x0 * uvScale, -zFar * uvScale));
    const render::CameraView camera = lookCamera(Vec3(0.0f, 2.4f, 8.5f), Vec3(0.0f, 0.0f, -2.0f), 45.0f, w, floorH);
    drawTexturedQuads(device, *floor, camera.clipFromView * camera.viewFromWorld, quad, fs);
    pasteColor(*floor, *fb, 0, bandH);
    for (int i = 0; i < 7; ++i) {
      Vec2 p = labelAt(camera, Vec3(x0 + (float(i) + 0.5f) * strip, 0.0f, 3.5f), w, floorH, names[i], ks);
      const float x = std::clamp(p.x, 4.0f * ks, float(w) - 4.0f * ks - Canvas::textWidth(names[i], ks));
      c.label(x, float(bandH) + p.y - 12.0f * ks, names[i], ks);
    }
    // The tint legend: which colour is which level.
    float lx = float(w) - 10.0f * ks - 10.0f * 12.0f * ks, ly = float(bandH) + 8.0f * ks;
    c.label(lx, ly, "LEVEL", ks);
    for (int level = 0; level < std::min(9, tinted.levelCount()); ++level) {
      const float bx = lx + 36.0f * ks + float(level) * 10.0f * ks;
      const Vec3 t = kMipTints[level];
      c.fillRect(bx, ly - ks, bx + 9.0f * ks, ly + 8.0f * ks, Vec4(t, 1.0f));
      c.text(bx + 2.0f * ks, ly, std::to_string(level), ks, Vec4(0.0f, 0.0f, 0.0f, 1.0f));
    }
  }
  c.fillRect(0.0f, float(bandH) - 1.0f, float(w), float(bandH) + 1.0f, Vec4(0.0f, 0.0f, 0.0f, 1.0f));
  c.draw(device, *fb);
  return finish(std::move(fb), "wrap modes on texture coordinates [-1, 2] (above); below, one floor plane with a strip per "
                     "minification filter and the mip levels of a tinted copy (level 0 red, 1 orange, 2 yellow, ...)\n");
}

}  // namespace

// ---------------------------------------------------------------------------------------------
// fresnel-plot

DemoResult renderFresnelPlot(const DemoOptions& o, Device& device) {
  const int w = o.width, h = o.height;
  const float n1 = 1.0f, n2 = o.eta;
  const float s = std::max(1.0f, std::round(float(h) / 360.0f));  // text scale
  auto fb = newTarget(w, h);
  ClearRequest clear;
  clear.color = true;
  clear.colorValue = Vec4(1.0f, 1.0f, 1.0f, 1.0f);
  device.clear(*fb, clear);

  const float left = 14.0f * kGlyphAdvance * s * 0.5f + 16.0f * s, right = float(w) - 20.0f * s;
  const float top = 26.0f * s, mainBottom = float(h) * 0.66f;
  const float errTop = mainBottom + 30.0f * s, errBottom = float(h) - 26.0f * s;
  auto X = [&](float degrees) { return left + (right - left) * degrees / 90.0f; };
  auto Y = [&](float r) { return top + (mainBottom - top) * (1.0f - r); };

  constexpr int kSamples = 721;
  std::vector<Vec2> rs, rp, mean, schlick, error;
  std::vector<float> err(kSamples);
  float maxError = 0.0f, maxErrorAngle = 0.0f;
  for (int i = 0; i < kSamples; ++i) {
    const float deg = 90.0f * float(i) / float(kSamples - 1);
    const float cosI = std::cos(deg * kPi / 180.0f);
    const FresnelTerms f = fresnelDielectric(cosI, n1, n2);
    const float sch = fresnelSchlick(cosI, n1, n2);
    rs.push_back(Vec2(X(deg), Y(f.rs)));
    rp.push_back(Vec2(X(deg), Y(f.rp)));
    mean.push_back(Vec2(X(deg), Y(f.mean())));
    schlick.push_back(Vec2(X(deg), Y(sch)));
    err[size_t(i)] = sch - f.mean();
    if (std::fabs(err[size_t(i)]) > maxError) {
      maxError = std::fabs(err[size_t(i)]);
      maxErrorAngle = deg;
    }
  }
  // The error axis: a round range covering the largest error.
  float range = 0.005f;
  for (float r : {0.005f, 0.01f, 0.02f, 0.05f, 0.1f, 0.2f, 0.5f, 1.0f})
    if (maxError <= r) {
      range = r;
      break;
    }
  auto YE = [&](float e) { return errTop + (errBottom - errTop) * (0.5f - 0.5f * e / range); };
  for (int i = 0; i < kSamples; ++i) error.push_back(Vec2(X(90.0f * float(i) / float(kSamples - 1)), YE(err[size_t(i)])));

  Canvas c;
  const Vec4 grid(0.85f, 0.86f, 0.88f, 1.0f), axis(0.1f, 0.1f, 0.12f, 1.0f), ink(0.15f, 0.15f, 0.18f, 1.0f);
  for (int d = 0; d <= 90; d += 10) {
    c.line(Vec2(X(float(d)), top), Vec2(X(float(d)), mainBottom), 1.0f, grid);
    c.line(Vec2(X(float(d)), errTop), Vec2(X(float(d)), errBottom), 1.0f, grid);
    const std::string t = std::to_string(d);
    c.text(X(float(d)) - Canvas::textWidth(t, s) * 0.5f, mainBottom + 4.0f * s, t, s, ink);
    c.text(X(float(d)) - Canvas::textWidth(t, s) * 0.5f, errBottom + 4.0f * s, t, s, ink);
  }
  for (int i = 0; i <= 10; ++i) {
    const float r = float(i) / 10.0f;
    c.line(Vec2(left, Y(r)), Vec2(right, Y(r)), 1.0f, grid);
    const std::string t = format("%.1f", r);
    c.text(left - Canvas::textWidth(t, s) - 4.0f * s, Y(r) - 3.5f * s, t, s, ink);
  }
  for (float e : {-range, -range * 0.5f, 0.0f, range * 0.5f, range}) {
    c.line(Vec2(left, YE(e)), Vec2(right, YE(e)), 1.0f, e == 0.0f ? Vec4(0.6f, 0.6f, 0.62f, 1.0f) : grid);
    const std::string t = format("%+.3f", e);
    c.text(left - Canvas::textWidth(t, s) - 4.0f * s, YE(e) - 3.5f * s, t, s, ink);
  }
  c.line(Vec2(left, top), Vec2(left, mainBottom), 1.5f, axis);
  c.line(Vec2(left, mainBottom), Vec2(right, mainBottom), 1.5f, axis);
  c.line(Vec2(left, errTop), Vec2(left, errBottom), 1.5f, axis);
  c.line(Vec2(left, errBottom), Vec2(right, errBottom), 1.5f, axis);

  // Brewster's angle (Rp = 0) and, from the denser side, the critical angle.
  auto dashed = [&](float deg, float y0, float y1, Vec4 color) {
    for (float y = y0; y < y1; y += 8.0f * s) c.line(Vec2(X(deg), y), Vec2(X(deg), std::min(y1, y + 4.0f * s)), 1.5f, color);
  };
  const float brewster = brewsterAngle(n1, n2) * 180.0f / kPi;
  const Vec4 brewsterColor(0.45f, 0.45f, 0.5f, 1.0f);
  dashed(brewster, top, mainBottom, brewsterColor);
  c.text(X(brewster) + 4.0f * s, Y(0.93f), format("BREWSTER %.1f", brewster), s, brewsterColor);
  if (n1 > n2) {
    const float critical = criticalAngle(n1, n2) * 180.0f / kPi;
    dashed(critical, top, mainBottom, Vec4(0.8f, 0.3f, 0.1f, 1.0f));
    c.text(X(critical) + 4.0f * s, Y(0.85f), format("CRITICAL %.1f (TIR)", critical), s, Vec4(0.8f, 0.3f, 0.1f, 1.0f));
  }

  const Vec4 cRs(0.15f, 0.35f, 0.85f, 1.0f), cRp(0.85f, 0.2f, 0.15f, 1.0f), cMean(0.1f, 0.1f, 0.1f, 1.0f),
      cSchlick(0.1f, 0.65f, 0.3f, 1.0f), cErr(0.6f, 0.2f, 0.7f, 1.0f);
  const float lw = 2.5f * s * 0.67f + 0.5f;
  c.polyline(rs, lw, cRs);
  c.polyline(rp, lw, cRp);
  c.polyline(schlick, lw, cSchlick);
  c.polyline(mean, lw, cMean);
  c.polyline(error, lw, cErr);

  // Title, axis names, legend.
  const std::string title = format("FRESNEL REFLECTANCE, N1 = %.2f TO N2 = %.2f (R0 = %.4f)", n1, n2, fresnelR0(n1, n2));
  c.text((float(w) - Canvas::textWidth(title, s)) * 0.5f, 8.0f * s, title, s, axis);
  c.text(right - Canvas::textWidth("INCIDENCE ANGLE (DEG)", s), mainBottom + 14.0f * s, "INCIDENCE ANGLE (DEG)", s, ink);
  c.text(left + 6.0f * s, errTop - 10.0f * s,
         format("ERROR SCHLICK - EXACT MEAN (MAX |ERR| %.4f AT %.1f DEG)", maxError, maxErrorAngle), s, cErr);
  struct Entry {
    const char* name;
    Vec4 color;
  };
  const Entry legend[] = {{"RS  (S-POLARIZED)", cRs}, {"RP  (P-POLARIZED)", cRp}, {"(RS+RP)/2  UNPOLARIZED", cMean},
                          {"SCHLICK", cSchlick}};
  const float lx = left + 14.0f * s, ly = top + 10.0f * s;
  c.fillRect(lx - 6.0f * s, ly - 6.0f * s, lx + 170.0f * s, ly + 4 * 12.0f * s + 2.0f * s, Vec4(1.0f, 1.0f, 1.0f, 0.9f));
  for (int i = 0; i < 4; ++i) {
    const float y = ly + float(i) * 12.0f * s + 3.5f * s;
    c.line(Vec2(lx, y), Vec2(lx + 22.0f * s, y), lw, legend[i].color);
    c.text(lx + 28.0f * s, y - 3.5f * s, legend[i].name, s, ink);
  }
  c.draw(device, *fb);
  return DemoResult{render::readColor(*fb),
                    format("Fresnel reflectance from n1 = %.3f into n2 = %.3f: R0 = %.5f, Brewster %.2f deg%s; max |Schlick - "
                           "exact| = %.5f at %.2f deg\n",
                           n1, n2, fresnelR0(n1, n2), brewster,
                           n1 > n2 ? format(", critical %.2f deg", criticalAngle(n1, n2) * 180.0f / kPi).c_str() : "",
                           maxError, maxErrorAngle)};
}

// ---------------------------------------------------------------------------------------------
// The registry

namespace {

constexpr DemoInfo kDemos[] = {
    {"mirror", "planar mirror: stencil marks the mirror, the scene is drawn reflected (reflection matrix, flipped "
               "winding, user clip plane), the glass blended on top, then the scene"},
    {"recursive-mirrors", "two facing mirrors; --depth N levels (default 4), each confined to its parent by stencil "
                          "value = level; cost per level reported"},
    {"mirror-texture", "the reflected view rendered into a texture (off-screen framebuffer) and mapped with projective "
                       "texture coordinates, next to the stencil method, with their difference"},
    {"envmap", "static cube map (procedural sky, or --cubemap DIR with px/nx/py/ny/pz/nz.png) reflected per pixel, and "
               "GL 1.x sphere mapping from a sphere map made from the cube map"},
    {"dynamic-envmap", "the cube map re-rendered each frame from the sphere's centre (6 views of 90 degrees) so it "
                       "reflects the objects orbiting it; --frame N of a 120-frame loop"},
    {"refraction", "Snell's law per pixel through both surfaces of spheres: water, glass, chromatic dispersion, and an "
                   "air bubble showing total internal reflection"},
    {"fresnel", "glass mixing reflection and refraction by the exact Fresnel equations (left) and Schlick's "
                "approximation (right); --eta N"},
    {"shading", "flat, Gouraud and Phong shading of one torus, and the ambient, diffuse and specular terms alone"},
    {"textures", "the wrap modes, the six minification filters side by side on one plane, and tinted mip levels"},
};

}  // namespace

std::span<const DemoInfo> demoList() { return kDemos; }

io::Result<DemoResult> runDemo(const std::string& name, const DemoOptions& options, Device& device) {
  if (name == "mirror") return demoMirror(options, device);
  if (name == "recursive-mirrors") return demoRecursiveMirrors(options, device);
  if (name == "mirror-texture") return demoMirrorTexture(options, device);
  if (name == "envmap") return demoEnvmap(options, device);
  if (name == "dynamic-envmap") return demoDynamicEnvmap(options, device);
  if (name == "refraction") return demoRefraction(options, device);
  if (name == "fresnel") return demoFresnel(options, device);
  if (name == "shading") return demoShading(options, device);
  if (name == "textures") return demoTextures(options, device);
  std::string known;
  for (const DemoInfo& d : kDemos) known += std::string(known.empty() ? "" : ", ") + d.name;
  return io::makeError("demo", "unknown demo '" + name + "' (known: " + known + ")");
}

}  // namespace glint::techniques
