// FixedFunctionCache: turns a FixedFunctionState into a shape key (looked up in a cache of built
// kernels) plus per-draw uniform blocks (snapshotted in a per-frame pool), and wires both into a
// glint::Program. Called by the GL draw path once per draw (see fixed_function.h).
#include <cmath>
#include <cstring>
#include <deque>
#include <numbers>
#include <unordered_map>

#include "gl/ff_program.h"

namespace glint::gl {

namespace {

bool isIdentity(const Mat4& m) { return m == Mat4::identity(); }

bool textureMatches(const Texture& texture, FfTextureTarget target) {
  switch (target) {
    case FfTextureTarget::k1D: return texture.type() == TextureType::k1D;
    case FfTextureTarget::k2D: return texture.type() == TextureType::k2D;
    case FfTextureTarget::k3D: return texture.type() == TextureType::k3D;
    case FfTextureTarget::Cube: return texture.type() == TextureType::kCube;
    case FfTextureTarget::Rect: return texture.type() == TextureType::kRect;
    case FfTextureTarget::None: return false;
  }
  return false;
}

// GL 1.5 section 3.8.10 (end): an enabled unit whose texture is not complete behaves as if
// texturing were disabled on it (Mesa does the same for fixed function).
bool unitActive(const FfTextureUnit& unit) {
  return unit.target != FfTextureTarget::None && unit.texture != nullptr && textureMatches(*unit.texture, unit.target) &&
         unit.texture->isComplete(unit.sampler);
}

bool texGenNeedsNormal(uint8_t mode) {
  auto m = FfTexGenMode(mode);
  return m == FfTexGenMode::SphereMap || m == FfTexGenMode::ReflectionMap || m == FfTexGenMode::NormalMap;
}

bool trackedFace(const FfLightingState& l, int face) {
  if (!l.colorMaterial) return false;
  return l.colorMaterialFace == FfFace::FrontAndBack || (face == 0) == (l.colorMaterialFace == FfFace::Front);
}

bool tracks(const FfLightingState& l, int face, FfColorMaterialMode property) {
  if (!trackedFace(l, face)) return false;
  if (l.colorMaterialMode == property) return true;
  return l.colorMaterialMode == FfColorMaterialMode::AmbientAndDiffuse &&
         (property == FfColorMaterialMode::Ambient || property == FfColorMaterialMode::Diffuse);
}

bool isZero(const Vec3& v) { return v.x == 0.0f && v.y == 0.0f && v.z == 0.0f; }
Vec3 rgb(const Vec4& v) { return {v.x, v.y, v.z}; }
Vec3 normalized(Vec3 v) {
  float len = std::sqrt(dot(v, v));
  return len > 0.0f ? v / len : v;
}

// FNV-1a over 8-byte words (the key is hashed once per draw whose state changed).
struct ShapeKeyHash {
  size_t operator()(const FfShapeKey& key) const {
    const auto* p = reinterpret_cast<const uint8_t*>(&key);
    uint64_t h = 1469598103934665603ull;
    size_t i = 0;
    for (; i + 8 <= sizeof key; i += 8) {
      uint64_t word;
      std::memcpy(&word, p + i, 8);
      h = (h ^ word) * 1099511628211ull;
    }
    for (; i < sizeof key; ++i) h = (h ^ p[i]) * 1099511628211ull;
    return size_t(h ^ (h >> 29));
  }
};
struct ShapeKeyEqual {
  bool operator()(const FfShapeKey& a, const FfShapeKey& b) const { return std::memcmp(&a, &b, sizeof a) == 0; }
};

}  // namespace

FfShapeKey ffShapeKey(const FixedFunctionState& s) {
  FfShapeKey key;
  std::memset(&key, 0, sizeof key);
  FfVertexKey& v = key.vertex;
  FfFragmentKey& f = key.fragment;
  const FfLightingState& l = s.lighting;

  v.lighting = l.enabled;
  if (l.enabled) {
    v.twoSide = l.twoSide;
    v.localViewer = l.localViewer;
    v.separateSpecular = l.separateSpecular;
    v.colorMaterial = l.colorMaterial;
    if (l.colorMaterial) {
      v.colorMaterialFace = uint8_t(l.colorMaterialFace);
      v.colorMaterialMode = uint8_t(l.colorMaterialMode);
    }
    for (int i = 0; i < kFfMaxLights; ++i) {
      const FfLight& light = l.lights[i];
      FfLightKind kind = FfLightKind::Off;
      // Mesa applies spotlight and attenuation terms to positional lights only; for directional
      // lights the spec's attenuation is 1 and Mesa ignores the cutoff, and so do we.
      if (light.enabled)
        kind = light.position.w == 0.0f     ? FfLightKind::Directional
               : light.spotCutoff != 180.0f ? FfLightKind::Spot
                                            : FfLightKind::Positional;
      v.lightKind[i] = uint8_t(kind);
    }
  }
  bool usesNormal = l.enabled;
  v.normalize = s.normalize;
  v.rescaleNormal = s.rescaleNormal && !s.normalize;  // normalizing makes rescaling irrelevant

  for (int u = 0; u < kFfMaxTextureUnits; ++u) {
    const FfTextureUnit& unit = s.units[u];
    if (!unitActive(unit)) continue;
    v.unitEnabled[u] = 1;
    for (int c = 0; c < 4; ++c) {
      FfTexGenMode mode = unit.texGen[c].mode;
      // Sphere mapping defines s and t only (section 2.11.4); glTexGen rejects it for r and q.
      if (mode == FfTexGenMode::SphereMap && c >= 2) mode = FfTexGenMode::Off;
      v.texGen[u][c] = uint8_t(mode);
      usesNormal |= texGenNeedsNormal(v.texGen[u][c]);
    }
    v.textureMatrix[u] = !isIdentity(unit.textureMatrix);

    FfUnitKey& k = f.units[u];
    k.target = uint8_t(unit.target);
    // Depth comparison (GL 1.4 ARB_shadow) through glint::sampleShadow, which takes 2D textures.
    k.shadow = unit.sampler.compareEnabled && isDepthFormat(unit.texture->format()) &&
              (unit.target == FfTextureTarget::k2D || unit.target == FfTextureTarget::Rect);
    k.baseFormat = uint8_t(unit.baseFormat);
    k.envMode = uint8_t(unit.envMode);
    if (unit.envMode == FfTexEnvMode::Combine) {
      k.combineRgb = uint8_t(unit.combineRgb);
      k.combineAlpha = uint8_t(unit.combineAlpha);
      for (int a = 0; a < 3; ++a) {
        k.sourceRgb[a] = uint8_t(unit.sourceRgb[a]);
        k.sourceAlpha[a] = uint8_t(unit.sourceAlpha[a]);
        k.operandRgb[a] = uint8_t(unit.operandRgb[a]);
        k.operandAlpha[a] = uint8_t(unit.operandAlpha[a]);
      }
    }
    k.coordReplace = unit.coordReplace;
  }
  if (!usesNormal) v.normalize = v.rescaleNormal = 0;

  // Section 3.9: colour sum applies when COLOR_SUM is enabled and always while lighting is on;
  // with lighting on it only adds something under SEPARATE_SPECULAR_COLOR.
  bool colorSum = l.enabled ? l.separateSpecular : s.colorSum;
  v.colorSum = f.colorSum = colorSum;
  v.fog = s.fog.enabled;
  v.fogSource = s.fog.enabled ? uint8_t(s.fog.source) : 0;
  f.fog = s.fog.enabled ? uint8_t(1 + int(s.fog.mode)) : 0;
  f.twoSide = v.twoSide;
  v.clipPlaneMask = s.clipPlaneMask & uint8_t((1u << kFfMaxClipPlanes) - 1);
  const float* att = s.point.distanceAttenuation;
  v.pointAttenuation = !(att[0] == 1.0f && att[1] == 0.0f && att[2] == 0.0f);
  v.flat = s.shadeModel == FfShadeModel::Flat;
  return key;
}

FfVaryingLayout ffVaryingLayout(const FfShapeKey& key) {
  FfVaryingLayout layout;
  int n = 0;
  layout.frontColor = n, n += 4;
  if (key.vertex.twoSide) layout.backColor = n, n += 4;
  if (key.vertex.colorSum) {
    layout.frontSecondary = n, n += 4;
    if (key.vertex.twoSide) layout.backSecondary = n, n += 4;
  }
  for (int u = 0; u < kFfMaxTextureUnits; ++u)
    if (key.vertex.unitEnabled[u]) layout.texCoord[u] = n, n += 4;
  if (key.vertex.fog) layout.fogCoord = n, n += 1;
  layout.count = n;
  return layout;
}

FfVaryingLayout ffVaryingLayout(const FixedFunctionState& state) { return ffVaryingLayout(ffShapeKey(state)); }

namespace {

// One built shape: kernels plus the Program fields that do not depend on uniforms.
struct Shape {
  explicit Shape(const FfShapeKey& key) : vertex(key), fragment(key) {
    FfVaryingLayout layout = ffVaryingLayout(key);
    base.attributeMask = vertex.attributeMask();
    base.varyingCount = layout.count;
    Interpolation colors = key.vertex.flat ? Interpolation::Flat : Interpolation::Smooth;
    for (int i = 0; i < layout.count; ++i) base.interpolation[i] = Interpolation::Smooth;
    for (int first : {layout.frontColor, layout.backColor, layout.frontSecondary, layout.backSecondary})
      if (first >= 0)
        for (int i = 0; i < 4; ++i) base.interpolation[first + i] = colors;
    base.colorOutputCount = 1;
  }
  FfVertexKernel vertex;
  FfFragmentKernel fragment;
  Program base;
};

// One draw's snapshot: uniforms and the shaders and Program that refer to them.
struct Snapshot {
  const Shape* shape = nullptr;
  FfVertexUniforms vertexUniforms;
  FfFragmentUniforms fragmentUniforms;
  FfVertexShader vertexShader{nullptr, nullptr};
  FfFragmentShader fragmentShader{nullptr, nullptr};
  Program program;
};

constexpr size_t kSnapshotsPerChunk = 64;

void fillVertexUniforms(const FixedFunctionState& s, const FfVertexKey& key, const Mat4& normalMatrix, FfVertexUniforms& u) {
  u.clipFromObject = s.projection * s.modelview;
  u.eyeFromObject = s.modelview;
  u.normalMatrix = normalMatrix;
  // Section 2.11.3: f = 1 / sqrt(m31^2 + m32^2 + m33^2) over the inverse modelview's third row,
  // which is the normal matrix's third column.
  float m31 = normalMatrix.at(0, 2), m32 = normalMatrix.at(1, 2), m33 = normalMatrix.at(2, 2);
  float len = std::sqrt(m31 * m31 + m32 * m32 + m33 * m33);
  u.rescale = len > 0.0f ? 1.0f / len : 1.0f;

  const FfLightingState& l = s.lighting;
  const FfMaterial* materials[2] = {&l.front, &l.back};
  if (key.lighting) {
    for (int face = 0; face < 2; ++face) {
      const FfMaterial& m = *materials[face];
      u.emission[face] = m.emission;
      u.ambient[face] = m.ambient;
      u.diffuse[face] = m.diffuse;
      u.specular[face] = m.specular;
      u.shininess[face] = m.shininess;
      Vec3 scene{0.0f, 0.0f, 0.0f};
      if (!tracks(l, face, FfColorMaterialMode::Emission)) scene += rgb(m.emission);
      if (!tracks(l, face, FfColorMaterialMode::Ambient)) scene += rgb(m.ambient) * rgb(l.modelAmbient);
      u.sceneColor[face] = scene;
    }
    u.modelAmbient = l.modelAmbient;
    int n = 0;
    for (int i = 0; i < kFfMaxLights; ++i) {
      auto kind = FfLightKind(key.lightKind[i]);
      if (kind == FfLightKind::Off) continue;
      const FfLight& light = l.lights[i];
      FfLightUniforms& lu = u.lights[n++];
      if (kind == FfLightKind::Directional) {
        Vec3 vp = normalized(rgb(light.position));
        lu.position = Vec4(vp, 0.0f);
        lu.halfVector = normalized(vp + Vec3(0.0f, 0.0f, 1.0f));
      } else {
        lu.position = Vec4(rgb(light.position) / light.position.w, 1.0f);
      }
      lu.spotDirection = normalized(light.spotDirection);
      lu.spotExponent = light.spotExponent;
      lu.spotCosCutoff = std::cos(light.spotCutoff * std::numbers::pi_v<float> / 180.0f);
      lu.attenuation[0] = light.constantAttenuation;
      lu.attenuation[1] = light.linearAttenuation;
      lu.attenuation[2] = light.quadraticAttenuation;
      lu.lightAmbient = rgb(light.ambient);
      lu.lightDiffuse = rgb(light.diffuse);
      lu.lightSpecular = rgb(light.specular);
      for (int face = 0; face < 2; ++face) {
        const FfMaterial& m = *materials[face];
        lu.ambient[face] = rgb(light.ambient) * rgb(m.ambient);
        lu.diffuse[face] = rgb(light.diffuse) * rgb(m.diffuse);
        lu.specular[face] = rgb(light.specular) * rgb(m.specular);
        bool tracked = tracks(l, face, FfColorMaterialMode::Specular);
        lu.specularActive[face] = !isZero(tracked ? rgb(light.specular) : lu.specular[face]);
      }
    }
    u.lightCount = n;
  }
  for (int unit = 0; unit < kFfMaxTextureUnits; ++unit) {
    if (!key.unitEnabled[unit]) continue;
    for (int c = 0; c < 4; ++c) {
      u.objectPlane[unit][c] = s.units[unit].texGen[c].objectPlane;
      u.eyePlane[unit][c] = s.units[unit].texGen[c].eyePlane;
    }
    u.textureMatrix[unit] = s.units[unit].textureMatrix;
  }
  for (int i = 0; i < kFfMaxClipPlanes; ++i)
    if (key.clipPlaneMask >> i & 1) u.clipPlanes[i] = s.clipPlanes[i];
  u.pointSize = s.point.size;
  u.pointMin = s.point.minSize;
  u.pointMax = s.point.maxSize;
  for (int i = 0; i < 3; ++i) u.pointAttenuation[i] = s.point.distanceAttenuation[i];
}

void fillFragmentUniforms(const FixedFunctionState& s, const FfFragmentKey& key, FfFragmentUniforms& u) {
  for (int unit = 0; unit < kFfMaxTextureUnits; ++unit) {
    if (FfTextureTarget(key.units[unit].target) == FfTextureTarget::None) continue;
    const FfTextureUnit& su = s.units[unit];
    FfUnitUniforms& uu = u.units[unit];
    uu.texture = su.texture;
    uu.sampler = su.sampler;
    uu.lodBias = su.lodBias;
    uu.envColor = su.envColor;
    uu.rgbScale = su.rgbScale;
    uu.alphaScale = su.alphaScale;
  }
  if (key.fog) {
    u.fogColor = s.fog.color;
    u.fogDensity = s.fog.density;
    u.fogEnd = s.fog.end;
    // Linear fog with end == start is a division by zero in the spec's formula; Mesa treats the
    // factor as 1 then (no fog) and so do we by making the slope zero.
    float range = s.fog.end - s.fog.start;
    u.fogInverseRange = range != 0.0f ? 1.0f / range : 0.0f;
    if (range == 0.0f) u.fogEnd = 1.0f;
  }
}

}  // namespace

struct FixedFunctionCache::Impl {
  std::unordered_map<FfShapeKey, std::unique_ptr<Shape>, ShapeKeyHash, ShapeKeyEqual> shapes;
  std::deque<std::unique_ptr<Snapshot[]>> chunks;
  size_t used = 0;  // snapshots handed out this frame
  Snapshot* last = nullptr;
  // The shape of the previous draw: consecutive draws mostly share it, and then the key is only
  // compared, not hashed.
  FfShapeKey lastKey{};
  const Shape* lastShape = nullptr;
  Mat4 lastModelview = Mat4::identity();
  Mat4 lastNormalMatrix = Mat4::identity();

  Snapshot& allocate() {
    size_t chunk = used / kSnapshotsPerChunk;
    if (chunk == chunks.size()) chunks.push_back(std::make_unique<Snapshot[]>(kSnapshotsPerChunk));
    return chunks[chunk][used++ % kSnapshotsPerChunk];
  }

  const Mat4& normalMatrixFor(const FixedFunctionState& s) {
    if (!s.normalMatrixFromModelview) return s.normalMatrix;
    if (!(s.modelview == lastModelview)) {
      lastModelview = s.modelview;
      lastNormalMatrix = glint::normalMatrix(s.modelview);
    }
    return lastNormalMatrix;
  }
};

FixedFunctionCache::FixedFunctionCache() : impl_(std::make_unique<Impl>()) {}
FixedFunctionCache::~FixedFunctionCache() = default;

const Program& FixedFunctionCache::program(const FixedFunctionState& state) {
  Impl& m = *impl_;
  FfShapeKey key = ffShapeKey(state);
  const Shape* shape = m.lastShape;
  if (!shape || std::memcmp(&key, &m.lastKey, sizeof key) != 0) {
    auto it = m.shapes.find(key);
    if (it == m.shapes.end()) it = m.shapes.emplace(key, std::make_unique<Shape>(key)).first;
    shape = it->second.get();
    m.lastKey = key;
    m.lastShape = shape;
  }

  // Build the uniforms in the next free snapshot (zero-filled, so equal values compare equal as
  // bytes), and hand it back, reusing the previous snapshot, when nothing changed.
  Snapshot& snap = m.allocate();
  std::memset(static_cast<void*>(&snap.vertexUniforms), 0, sizeof snap.vertexUniforms);
  std::memset(static_cast<void*>(&snap.fragmentUniforms), 0, sizeof snap.fragmentUniforms);
  fillVertexUniforms(state, key.vertex, m.normalMatrixFor(state), snap.vertexUniforms);
  fillFragmentUniforms(state, key.fragment, snap.fragmentUniforms);
  if (m.last && m.last->shape == shape &&
      std::memcmp(&m.last->vertexUniforms, &snap.vertexUniforms, sizeof snap.vertexUniforms) == 0 &&
      std::memcmp(&m.last->fragmentUniforms, &snap.fragmentUniforms, sizeof snap.fragmentUniforms) == 0) {
    --m.used;
    return m.last->program;
  }

  snap.shape = shape;
  snap.vertexShader = FfVertexShader(&shape->vertex, &snap.vertexUniforms);
  snap.fragmentShader = FfFragmentShader(&shape->fragment, &snap.fragmentUniforms);
  snap.program = shape->base;
  snap.program.vertex = &snap.vertexShader;
  snap.program.fragment = &snap.fragmentShader;
  m.last = &snap;
  return snap.program;
}

void FixedFunctionCache::resetFrame() {
  impl_->used = 0;
  impl_->last = nullptr;
}

size_t FixedFunctionCache::shapeCount() const { return impl_->shapes.size(); }
size_t FixedFunctionCache::snapshotCount() const { return impl_->used; }

}  // namespace glint::gl
