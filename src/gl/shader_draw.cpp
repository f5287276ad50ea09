// Drawing with a program object (GL 2.1 section 2.15): draw.cpp's drawAttributes hands the
// conventional attribute streams here when glUseProgram installed a program. This file maps
// them, the generic attribute arrays and current values onto the program's attribute
// locations, writes the built-in uniforms, binds each sampler's texture unit, and issues the
// DrawCall with the GLSL program instead of the fixed-function one.
#include <algorithm>
#include <cstring>

#include "gl/buffer_state.h"
#include "gl/draw.h"
#include "gl/shader_state.h"

namespace glint::gl {
namespace {

ComponentType componentTypeOf(GLenum type) {
  switch (type) {
    case GL_BYTE: return ComponentType::Int8;
    case GL_UNSIGNED_BYTE: return ComponentType::UInt8;
    case GL_SHORT: return ComponentType::Int16;
    case GL_UNSIGNED_SHORT: return ComponentType::UInt16;
    case GL_INT: return ComponentType::Int32;
    case GL_UNSIGNED_INT: return ComponentType::UInt32;
    case GL_DOUBLE: return ComponentType::Float64;
    default: return ComponentType::Float32;
  }
}

int typeBytes(GLenum type) {
  switch (type) {
    case GL_BYTE: case GL_UNSIGNED_BYTE: return 1;
    case GL_SHORT: case GL_UNSIGNED_SHORT: return 2;
    case GL_DOUBLE: return 8;
    default: return 4;
  }
}

// Client memory has no known extent; the draw reads exactly the elements it names.
constexpr size_t kUnboundedClientBytes = size_t(1) << 62;

VertexAttribute genericStream(GlContext& c, const GenericArray& a) {
  if (packedVertexType(a.type)) return packedVertexStream(c, a);  // vertex_packed.cpp
  VertexAttribute va;
  va.type = componentTypeOf(a.type);
  va.components = a.size;
  va.normalized = a.normalized;
  va.stride = a.stride ? a.stride : a.size * typeBytes(a.type);
  if (a.buffer) {
    // An offset past the store reads nothing (and forms no pointer past it: UBSan).
    const size_t offset = reinterpret_cast<uintptr_t>(a.pointer), size = a.buffer->data.size();
    va.data = a.buffer->data.data() + (offset <= size ? offset : 0);
    va.sizeBytes = offset < size ? size - offset : 0;
  } else {
    va.data = a.pointer;
    va.sizeBytes = kUnboundedClientBytes;
  }
  return va;
}

VertexAttribute vec4Stream(const std::vector<Vec4>& v, uint32_t count) {
  VertexAttribute va;
  va.data = v.data();
  va.sizeBytes = size_t(count) * sizeof(Vec4);
  va.components = 4;
  va.stride = sizeof(Vec4);
  return va;
}

VertexAttribute constantStream(Vec4 v) {
  VertexAttribute va;
  va.value = v;
  return va;
}

Primitive primitiveFor(GLenum mode) {
  switch (mode) {
    case GL_POINTS: return Primitive::Points;
    case GL_LINES: return Primitive::Lines;
    case GL_LINE_LOOP: return Primitive::LineLoop;
    case GL_LINE_STRIP: return Primitive::LineStrip;
    case GL_TRIANGLE_STRIP: return Primitive::TriangleStrip;
    case GL_TRIANGLE_FAN: return Primitive::TriangleFan;
    case GL_QUADS: return Primitive::Quads;
    case GL_QUAD_STRIP: return Primitive::QuadStrip;
    case GL_POLYGON: return Primitive::Polygon;
    case GL_PATCHES: return Primitive::Patches;
    default: return Primitive::Triangles;
  }
}

int targetIndex(TextureType t) {
  switch (t) {
    case TextureType::k1D: return kTex1D;
    case TextureType::k3D: return kTex3D;
    case TextureType::kCube: return kTexCube;
    default: return kTex2D;
  }
}

// Section 2.15.4: each sampler reads the texture bound to its unit's target of the sampler's
// type. Units whose texture changed since the last draw are rebound (after queued draws finish).
void bindSamplers(GlContext& c, ProgramObject& p) {
  for (const glsl::ActiveUniform& u : p.uniforms) {
    if (u.kind != glsl::ValueKind::Sampler) continue;
    for (int e = 0; e < u.arraySize; ++e) {
      const std::string name = u.arraySize > 1 ? u.name + "[" + std::to_string(e) + "]" : u.name;
      const int unit = p.program->samplerUnit(name);
      if (unit < 0 || unit >= kMaxTextureUnits) continue;
      const std::shared_ptr<TextureObject>& t = c.s.texture.unit[size_t(unit)].bound[size_t(targetIndex(u.samplerType))];
      if (!t) continue;
      c.frame.keepAlive.push_back(t);
      const size_t u8 = size_t(unit);
      // A sampler object bound to the unit overrides the texture's sampling state (GL 3.3).
      const SamplerState sampler = effectiveSampler(c, unit, *t);
      if (p.unitTexture[u8] == &t->texture && std::memcmp(&p.unitSampler[u8], &sampler, sizeof(SamplerState)) == 0) continue;
      settleProgram(c, p);
      p.program->bindTexture(unit, &t->texture, sampler);
      p.unitTexture[u8] = &t->texture;
      p.unitSampler[u8] = sampler;
    }
  }
}

}  // namespace

bool drawWithProgram(GlContext& c, GLenum mode, std::span<const VertexAttribute> attributes, uint32_t first, uint32_t count,
                     const IndexInput* indices) {
  ShaderState* s = shaderStateIfAny(c);
  if (!s || !s->current) return false;
  ProgramObject& p = *s->current;
  if (!p.program) return true;
  Framebuffer* fb = drawFramebuffer(c);
  if (!fb || !fb->isComplete()) return true;
  if (s->frameToken.expired() || s->renderStateSerial != c.stateSerial || !s->renderState) {
    if (s->frameToken.expired()) {
      auto token = std::make_shared<int>(0);
      c.frame.keepAlive.push_back(token);
      s->frameToken = token;
    }
    RenderState rs = buildRenderState(c);
    // GL 2.1 section 2.15.4: gl_PointSize decides point sizes when VERTEX_PROGRAM_POINT_SIZE is
    // on (a program that does not write it gives size 1), glPointSize otherwise.
    rs.raster.programPointSize = s->vertexProgramPointSize;
    c.frame.renderStates.push_back(rs);
    s->renderState = &c.frame.renderStates.back();
    s->renderStateSerial = c.stateSerial;
  }
  updateBuiltinUniforms(c, p);
  bindSamplers(c, p);
  updateUniformBlocks(c, p);
  if (p.program->twoSidedColor() != s->vertexProgramTwoSide) {
    settleProgram(c, p);
    p.program->setTwoSidedColor(s->vertexProgramTwoSide);
  }
  const std::span<const Vec4> planes = p.program->clipPlanes();
  if (!std::equal(c.s.transform.clipPlane.begin(), c.s.transform.clipPlane.end(), planes.begin(),
                  [](const Vec4& a, const Vec4& b) { return a.x == b.x && a.y == b.y && a.z == b.z && a.w == b.w; })) {
    settleProgram(c, p);
    p.program->setClipPlanes(c.s.transform.clipPlane);
  }

  // An immediate-mode batch: its generic attributes were recorded per vertex.
  const bool fromBatch = !s->arrayDraw && !attributes.empty() && c.batch.count > 0 &&
                         attributes[kAttribPosition].data == c.batch.attribs[kAttribPosition].data();
  std::array<VertexAttribute, kMaxAttributes> streams{};
  for (const AttributeSource& src : p.sources) {
    VertexAttribute& va = streams[size_t(src.location)];
    if (src.ffSlot >= 0) {
      if (size_t(src.ffSlot) < attributes.size()) va = attributes[size_t(src.ffSlot)];
      // gl_Vertex reads generic array 0 when that is enabled instead (they alias, section 2.7).
      if (src.ffSlot == kAttribPosition && s->arrayDraw && s->generic[0].enabled) va = genericStream(c, s->generic[0]);
      if (src.ffSlot == kAttribPosition && s->listGeneric && !s->listGeneric->values[0].empty())
        va = vec4Stream(s->listGeneric->values[0], uint32_t(s->listGeneric->values[0].size()));
    } else if (src.generic >= 0 && src.generic < kMaxVertexAttribs) {
      const int g = src.generic;
      const std::vector<Vec4>& recorded = s->batchGeneric[size_t(g)];
      const std::vector<Vec4>* listed = s->listGeneric ? &s->listGeneric->values[size_t(g)] : nullptr;
      if (listed && !listed->empty()) va = vec4Stream(*listed, uint32_t(listed->size()));
      else if (s->arrayDraw && s->generic[size_t(g)].enabled) va = genericStream(c, s->generic[size_t(g)]);
      else if (g == 0 && !attributes.empty()) va = attributes[kAttribPosition];
      else if (fromBatch && recorded.size() >= c.batch.count) va = vec4Stream(recorded, c.batch.count);
      else va = constantStream(s->genericCurrent[size_t(g)]);
    } else {
      va = constantStream(src.constant);
    }
  }
  DrawCall call;
  call.primitive = primitiveFor(mode);
  call.attributes = std::span<const VertexAttribute>(streams.data(), streams.size());
  call.first = first;
  call.count = count;
  call.indices = indices;
  call.program = &p.program->program();
  call.state = s->renderState;
  call.target = fb;
  call.patchVertices = s->patchVertices;
  call.patchDefaultLevels = s->patchDefaultLevels;
  // Device::draw shades the vertices before it returns; the fragment stage runs at the flush,
  // so the program object stays alive (and unchanged, settleProgram) until then.
  c.frame.keepAlive.push_back(s->current);
  p.inFlight = true;
  // Per-instance arrays (glVertexAttribDivisor) by attribute location.
  std::array<const GenericArray*, kMaxAttributes> instanced{};
  if (s->arrayDraw && !s->listGeneric)
    for (const AttributeSource& src : p.sources)
      if (src.generic >= 0 && src.generic < kMaxVertexAttribs && s->generic[size_t(src.generic)].enabled &&
          s->generic[size_t(src.generic)].divisor > 0)
        instanced[size_t(src.location)] = &s->generic[size_t(src.generic)];
  drawInstances(c, call, streams, instanced);
  return true;
}

bool* shaderCapabilityFlag(GlContext& c, GLenum cap) {
  if (cap == GL_VERTEX_PROGRAM_POINT_SIZE) return &shaderState(c).vertexProgramPointSize;
  if (cap == GL_VERTEX_PROGRAM_TWO_SIDE) return &shaderState(c).vertexProgramTwoSide;
  return vertexCapabilityFlag(c, cap);
}

int queryShaderState(GlContext& c, GLenum pname, double* v) {
  switch (pname) {
    case GL_CURRENT_PROGRAM: {
      const ShaderState* s = shaderStateIfAny(c);
      v[0] = s && s->current ? s->current->name : 0;
      return 1;
    }
    case GL_MAX_VERTEX_ATTRIBS: v[0] = kMaxVertexAttribs; return 1;
    case GL_MAX_TEXTURE_IMAGE_UNITS: case GL_MAX_COMBINED_TEXTURE_IMAGE_UNITS: case GL_MAX_VERTEX_TEXTURE_IMAGE_UNITS:
      v[0] = kMaxTextureImageUnits;
      return 1;
    case GL_MAX_TEXTURE_COORDS: v[0] = kMaxTextureCoords; return 1;
    case GL_MAX_VARYING_FLOATS: v[0] = kMaxVaryings; return 1;
    case GL_MAX_VERTEX_UNIFORM_COMPONENTS: case GL_MAX_FRAGMENT_UNIFORM_COMPONENTS: v[0] = 4096; return 1;
    case GL_DRAW_BUFFER0: v[0] = c.s.colorBuffer.drawBuffer; return 1;
    default:
      if (const int n = queryStageState(c, pname, v)) return n;
      return queryVertexArrayState(c, pname, v);
  }
}

}  // namespace glint::gl
