// GlContext construction (the initial state of GL 1.5's Tables 6.5-6.33 that is not a member
// default), and the per-thread current context. Called by osmesa.cpp.
#include "gl/context.h"

namespace glint::gl {

namespace {
thread_local GlContext* tCurrent = nullptr;
}  // namespace

GlContext* currentContext() { return tCurrent; }
void setCurrentContext(GlContext* c) { tCurrent = c; }

GlContext::GlContext() {
  // Light 0 is white; the others are black (Table 6.11).
  s.lighting.lights[0].diffuse = {1.0f, 1.0f, 1.0f, 1.0f};
  s.lighting.lights[0].specular = {1.0f, 1.0f, 1.0f, 1.0f};
  for (auto& unit : s.texture.unit) {
    unit.gen[0].objectPlane = unit.gen[0].eyePlane = {1.0f, 0.0f, 0.0f, 0.0f};
    unit.gen[1].objectPlane = unit.gen[1].eyePlane = {0.0f, 1.0f, 0.0f, 0.0f};
  }
  modelview.maxDepth = kMaxModelviewStackDepth;
  projection.maxDepth = kMaxProjectionStackDepth;
  color.maxDepth = kMaxColorStackDepth;
  for (auto& m : textureMatrix) m.maxDepth = kMaxTextureStackDepth;
  static constexpr GLenum kTargets[kTexTargetCount] = {GL_TEXTURE_1D,       GL_TEXTURE_2D,       GL_TEXTURE_3D,
                                                       GL_TEXTURE_CUBE_MAP, GL_TEXTURE_1D_ARRAY, GL_TEXTURE_2D_ARRAY,
                                                       GL_TEXTURE_RECTANGLE, GL_TEXTURE_BUFFER};
  static constexpr glint::TextureType kTypes[kTexTargetCount] = {
      glint::TextureType::k1D,      glint::TextureType::k2D,      glint::TextureType::k3D,
      glint::TextureType::kCube,    glint::TextureType::k1DArray, glint::TextureType::k2DArray,
      glint::TextureType::kRect,    glint::TextureType::kBuffer};
  for (int t = 0; t < kTexTargetCount; ++t) {
    defaultTextures[t] = std::make_shared<TextureObject>();
    defaultTextures[t]->target = kTargets[t];
    defaultTextures[t]->texture = glint::Texture(kTypes[t]);
    if (t == kTexRect) setRectangleDefaults(*defaultTextures[t]);
    for (auto& unit : s.texture.unit) unit.bound[t] = defaultTextures[t];
  }
  fixedFunction = std::make_unique<FixedFunctionCache>();
}

GlContext::~GlContext() = default;

const glint::Mat4& modelviewMatrix(const GlContext& c) { return c.modelview.top(); }

}  // namespace glint::gl
