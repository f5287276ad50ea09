// Uniforms of program objects (GL 2.1 section 2.15.3): glGetUniformLocation, glUniform*,
// glUniformMatrix*, glGetUniformfv/iv, and the built-in state uniforms of compatibility GLSL
// (shading language 1.20 section 7.5: gl_ModelViewMatrix ... gl_Fog), which glslang leaves as
// ordinary uniforms named after the built-ins and this file writes from the GL state before
// each draw (shader_draw.cpp calls updateBuiltinUniforms).
#include <cmath>
#include <cstring>
#include <type_traits>

#include "gl/draw.h"
#include "gl/shader_state.h"

namespace glint::gl {
namespace {

using Compute = std::function<void(const GlContext&, float*)>;

void putMatrix(const Mat4& m, float* out) { std::memcpy(out, m.data(), 16 * sizeof(float)); }
void putVec(Vec4 v, float* out) {
  out[0] = v.x;
  out[1] = v.y;
  out[2] = v.z;
  out[3] = v.w;
}

// "name[3]" -> 3 (and strips the index from `name`); -1 without an index.
int takeIndex(std::string& name) {
  if (name.empty() || name.back() != ']') return -1;
  const size_t open = name.rfind('[');
  if (open == std::string::npos) return -1;
  const int index = std::atoi(name.c_str() + open + 1);
  name.resize(open);
  return index;
}

Mat4 textureMatrix(const GlContext& c, int unit) {
  return unit >= 0 && unit < kMaxTextureUnits ? c.textureMatrix[size_t(unit)].top() : Mat4::identity();
}

// A matrix built-in with its Inverse / Transpose / InverseTranspose variants.
bool matrixBuiltin(const std::string& base, int index, Compute* out) {
  std::function<Mat4(const GlContext&)> source;
  std::string rest;
  auto starts = [&](const char* prefix) {
    if (base.rfind(prefix, 0) != 0) return false;
    rest = base.substr(std::strlen(prefix));
    return true;
  };
  if (starts("gl_ModelViewProjectionMatrix")) source = [](const GlContext& c) { return c.projection.top() * c.modelview.top(); };
  else if (starts("gl_ModelViewMatrix")) source = [](const GlContext& c) { return c.modelview.top(); };
  else if (starts("gl_ProjectionMatrix")) source = [](const GlContext& c) { return c.projection.top(); };
  else if (starts("gl_TextureMatrix")) source = [index](const GlContext& c) { return textureMatrix(c, index); };
  else return false;
  const bool inv = rest == "Inverse" || rest == "InverseTranspose";
  const bool tr = rest == "Transpose" || rest == "InverseTranspose";
  if (!rest.empty() && !inv && !tr) return false;
  *out = [source, inv, tr](const GlContext& c, float* v) {
    Mat4 m = source(c);
    if (inv) m = inverse(m);
    if (tr) m = transpose(m);
    putMatrix(m, v);
  };
  return true;
}

const Light& lightOf(const GlContext& c, int i) {
  static const Light kUnused{};
  return i >= 0 && i < kMaxLights ? c.s.lighting.lights[size_t(i)] : kUnused;
}

bool lightBuiltin(const std::string& member, int i, Compute* out, int* floats) {
  *floats = 4;
  if (member == "ambient") *out = [i](const GlContext& c, float* v) { putVec(lightOf(c, i).ambient, v); };
  else if (member == "diffuse") *out = [i](const GlContext& c, float* v) { putVec(lightOf(c, i).diffuse, v); };
  else if (member == "specular") *out = [i](const GlContext& c, float* v) { putVec(lightOf(c, i).specular, v); };
  else if (member == "position") *out = [i](const GlContext& c, float* v) { putVec(lightOf(c, i).position, v); };
  else if (member == "halfVector") {
    // The infinite-viewer half vector of the light direction (what Mesa provides).
    *out = [i](const GlContext& c, float* v) {
      const Vec4 p = lightOf(c, i).position;
      const Vec3 h = normalize(normalize(Vec3(p.x, p.y, p.z)) + Vec3(0.0f, 0.0f, 1.0f));
      putVec(Vec4(h, 0.0f), v);
    };
  } else if (member == "spotDirection") {
    *floats = 3;
    *out = [i](const GlContext& c, float* v) {
      const Vec3 d = lightOf(c, i).spotDirection;
      v[0] = d.x, v[1] = d.y, v[2] = d.z;
    };
  } else {
    *floats = 1;
    if (member == "spotExponent") *out = [i](const GlContext& c, float* v) { *v = lightOf(c, i).spotExponent; };
    else if (member == "spotCutoff") *out = [i](const GlContext& c, float* v) { *v = lightOf(c, i).spotCutoff; };
    else if (member == "spotCosCutoff")
      *out = [i](const GlContext& c, float* v) { *v = std::cos(lightOf(c, i).spotCutoff * float(M_PI) / 180.0f); };
    else if (member == "constantAttenuation") *out = [i](const GlContext& c, float* v) { *v = lightOf(c, i).constantAttenuation; };
    else if (member == "linearAttenuation") *out = [i](const GlContext& c, float* v) { *v = lightOf(c, i).linearAttenuation; };
    else if (member == "quadraticAttenuation") *out = [i](const GlContext& c, float* v) { *v = lightOf(c, i).quadraticAttenuation; };
    else return false;
  }
  return true;
}

bool materialBuiltin(const std::string& member, int face, Compute* out, int* floats) {
  *floats = 4;
  if (member == "emission") *out = [face](const GlContext& c, float* v) { putVec(c.s.lighting.material[size_t(face)].emission, v); };
  else if (member == "ambient") *out = [face](const GlContext& c, float* v) { putVec(c.s.lighting.material[size_t(face)].ambient, v); };
  else if (member == "diffuse") *out = [face](const GlContext& c, float* v) { putVec(c.s.lighting.material[size_t(face)].diffuse, v); };
  else if (member == "specular") *out = [face](const GlContext& c, float* v) { putVec(c.s.lighting.material[size_t(face)].specular, v); };
  else if (member == "shininess") {
    *floats = 1;
    *out = [face](const GlContext& c, float* v) { *v = c.s.lighting.material[size_t(face)].shininess; };
  } else {
    return false;
  }
  return true;
}

Vec4 product(Vec4 a, Vec4 b) { return Vec4(a.x * b.x, a.y * b.y, a.z * b.z, a.w * b.w); }

}  // namespace

bool builtinUniform(const std::string& fullName, ProgramObject::BuiltinUniform* out) {
  std::string base = fullName, member;
  if (const size_t dot = base.find('.'); dot != std::string::npos) {
    member = base.substr(dot + 1);
    base.resize(dot);
  }
  const int index = takeIndex(base);
  const int i = std::max(index, 0);
  Compute f;
  int floats = 16;
  if (member.empty() && matrixBuiltin(base, i, &f)) {
  } else if (base == "gl_NormalMatrix") {
    floats = 9;
    f = [](const GlContext& c, float* v) {
      const Mat4 n = normalMatrix(c.modelview.top());
      for (int col = 0; col < 3; ++col)
        for (int row = 0; row < 3; ++row) v[col * 3 + row] = n.m[col][row];
    };
  } else if (base == "gl_NormalScale") {
    // GL 1.5 section 2.11.3's rescale factor of the modelview matrix. GLSL 1.20 section 7.5 does
    // not tie it to GL_RESCALE_NORMAL, and Mesa reports it whether or not that is enabled.
    floats = 1;
    f = [](const GlContext& c, float* v) {
      *v = 1.0f;
      const Mat4 inv = inverse(c.modelview.top());
      const float len = std::sqrt(inv.m[0][2] * inv.m[0][2] + inv.m[1][2] * inv.m[1][2] + inv.m[2][2] * inv.m[2][2]);
      if (len > 0.0f) *v = 1.0f / len;
    };
  } else if (base == "gl_DepthRange") {
    floats = 1;
    if (member == "near") f = [](const GlContext& c, float* v) { *v = float(c.s.viewport.nearDepth); };
    else if (member == "far") f = [](const GlContext& c, float* v) { *v = float(c.s.viewport.farDepth); };
    else if (member == "diff") f = [](const GlContext& c, float* v) { *v = float(c.s.viewport.farDepth - c.s.viewport.nearDepth); };
    else return false;
  } else if (base == "gl_ClipPlane") {
    floats = 4;
    f = [i](const GlContext& c, float* v) { putVec(i < kMaxClipPlanes ? c.s.transform.clipPlane[size_t(i)] : Vec4(0.0f), v); };
  } else if (base == "gl_Point") {
    floats = 1;
    if (member == "size") f = [](const GlContext& c, float* v) { *v = c.s.point.size; };
    else if (member == "sizeMin") f = [](const GlContext& c, float* v) { *v = c.s.point.sizeMin; };
    else if (member == "sizeMax") f = [](const GlContext& c, float* v) { *v = c.s.point.sizeMax; };
    else if (member == "fadeThresholdSize") f = [](const GlContext& c, float* v) { *v = c.s.point.fadeThreshold; };
    else if (member == "distanceConstantAttenuation") f = [](const GlContext& c, float* v) { *v = c.s.point.distanceAttenuation.x; };
    else if (member == "distanceLinearAttenuation") f = [](const GlContext& c, float* v) { *v = c.s.point.distanceAttenuation.y; };
    else if (member == "distanceQuadraticAttenuation") f = [](const GlContext& c, float* v) { *v = c.s.point.distanceAttenuation.z; };
    else return false;
  } else if (base == "gl_FrontMaterial" || base == "gl_BackMaterial") {
    if (!materialBuiltin(member, base == "gl_BackMaterial" ? 1 : 0, &f, &floats)) return false;
  } else if (base == "gl_LightSource") {
    if (!lightBuiltin(member, i, &f, &floats)) return false;
  } else if (base == "gl_LightModel" && member == "ambient") {
    floats = 4;
    f = [](const GlContext& c, float* v) { putVec(c.s.lighting.modelAmbient, v); };
  } else if ((base == "gl_FrontLightModelProduct" || base == "gl_BackLightModelProduct") && member == "sceneColor") {
    // Section 2.14.1: e_cm + a_cm * a_cs; alpha is the diffuse material's (as in lighting).
    floats = 4;
    const size_t face = base == "gl_BackLightModelProduct" ? 1 : 0;
    f = [face](const GlContext& c, float* v) {
      const Material& m = c.s.lighting.material[face];
      const Vec4 a = c.s.lighting.modelAmbient;
      putVec(Vec4(m.emission.x + m.ambient.x * a.x, m.emission.y + m.ambient.y * a.y, m.emission.z + m.ambient.z * a.z, m.diffuse.w), v);
    };
  } else if (base == "gl_FrontLightProduct" || base == "gl_BackLightProduct") {
    floats = 4;
    const size_t face = base == "gl_BackLightProduct" ? 1 : 0;
    if (member == "ambient") f = [face, i](const GlContext& c, float* v) { putVec(product(c.s.lighting.material[face].ambient, lightOf(c, i).ambient), v); };
    else if (member == "diffuse") f = [face, i](const GlContext& c, float* v) { putVec(product(c.s.lighting.material[face].diffuse, lightOf(c, i).diffuse), v); };
    else if (member == "specular") f = [face, i](const GlContext& c, float* v) { putVec(product(c.s.lighting.material[face].specular, lightOf(c, i).specular), v); };
    else return false;
  } else if (base == "gl_TextureEnvColor") {
    floats = 4;
    f = [i](const GlContext& c, float* v) { putVec(i < kMaxTextureUnits ? c.s.texture.unit[size_t(i)].env.color : Vec4(0.0f), v); };
  } else if (base.size() == 12 && (base.rfind("gl_EyePlane", 0) == 0) ) {
    floats = 4;
    const int coord = std::string("STRQ").find(base[11]);
    if (coord < 0) return false;
    f = [i, coord](const GlContext& c, float* v) { putVec(i < kMaxTextureUnits ? c.s.texture.unit[size_t(i)].gen[size_t(coord)].eyePlane : Vec4(0.0f), v); };
  } else if (base.size() == 15 && base.rfind("gl_ObjectPlane", 0) == 0) {
    floats = 4;
    const int coord = std::string("STRQ").find(base[14]);
    if (coord < 0) return false;
    f = [i, coord](const GlContext& c, float* v) { putVec(i < kMaxTextureUnits ? c.s.texture.unit[size_t(i)].gen[size_t(coord)].objectPlane : Vec4(0.0f), v); };
  } else if (base == "gl_Fog") {
    floats = 1;
    if (member == "color") {
      floats = 4;
      f = [](const GlContext& c, float* v) { putVec(c.s.fog.color, v); };
    } else if (member == "density") f = [](const GlContext& c, float* v) { *v = c.s.fog.density; };
    else if (member == "start") f = [](const GlContext& c, float* v) { *v = c.s.fog.start; };
    else if (member == "end") f = [](const GlContext& c, float* v) { *v = c.s.fog.end; };
    else if (member == "scale") f = [](const GlContext& c, float* v) { *v = 1.0f / (c.s.fog.end - c.s.fog.start); };
    else return false;
  } else {
    return false;
  }
  out->compute = std::move(f);
  out->floats = floats;
  return true;
}

void updateBuiltinUniforms(GlContext& c, ProgramObject& p) {
  float v[16];
  for (ProgramObject::BuiltinUniform& b : p.builtins) {
    b.compute(c, v);
    if (b.value.size() == size_t(b.floats) && std::memcmp(b.value.data(), v, size_t(b.floats) * sizeof(float)) == 0) continue;
    settleProgram(c, p);
    b.value.assign(v, v + b.floats);
    p.program->setUniform(b.name, std::span<const float>(v, size_t(b.floats)));
  }
}

namespace {

enum class Given { Float, Int, Matrix, UInt };

// The program glUniform* (kCurrentProgram) or glProgramUniform* (a name) sets: null after the
// error - INVALID_OPERATION without a current program; for a name, GL 4.1 section 2.11.7's
// INVALID_VALUE (no object) or INVALID_OPERATION (a shader, or not linked).
constexpr GLuint kCurrentProgram = ~0u;
ProgramObject* uniformTarget(GlContext& c, GLuint program) {
  ShaderState& s = shaderState(c);
  if (program == kCurrentProgram) {
    if (!s.current) setError(c, GL_INVALID_OPERATION);
    return s.current.get();
  }
  ProgramObject* p = findProgram(c, program);
  if (p && !p->linked) return setError(c, GL_INVALID_OPERATION), nullptr;
  return p;
}

// glUniform* (GL 2.1 section 2.15.3) and glProgramUniform* (GL 4.1 section 2.11.7): `count`
// elements of `components` values at `location` of `program` (kCurrentProgram: the current one).
// Errors: no such program (uniformTarget), a location of another size or type, count > 1 on a
// non-array: INVALID_OPERATION; count < 0: INVALID_VALUE; location -1: ignored.
template <class T>
void uniform(GlContext& c, GLuint program, GLint location, GLsizei count, int components, Given given, const T* values,
             int columns = 1, bool transpose = false) {
  if (c.insideBeginEnd) return setError(c, GL_INVALID_OPERATION);
  ProgramObject* target = uniformTarget(c, program);
  if (!target) return;
  if (count < 0) return setError(c, GL_INVALID_VALUE);
  if (location == -1) return;
  ProgramObject& p = *target;
  if (location < -1 || size_t(location) >= p.locations.size()) return setError(c, GL_INVALID_OPERATION);
  const UniformLocation& l = p.locations[size_t(location)];
  const glsl::ActiveUniform& u = l.info;
  using K = glsl::ValueKind;
  const bool matrix = given == Given::Matrix;
  if (matrix != (u.columns > 1) || u.rows * u.columns != components * columns) return setError(c, GL_INVALID_OPERATION);
  if (matrix && u.columns != columns) return setError(c, GL_INVALID_OPERATION);
  if (given == Given::Float && (u.kind == K::Int || u.kind == K::UInt || u.kind == K::Sampler)) return setError(c, GL_INVALID_OPERATION);
  if (given == Given::Int && (u.kind == K::Float || u.kind == K::UInt)) return setError(c, GL_INVALID_OPERATION);
  // GL 3.0 section 2.20.3: glUniform*ui sets uint (and bool) uniforms only.
  if (given == Given::UInt && u.kind != K::UInt && u.kind != K::Bool) return setError(c, GL_INVALID_OPERATION);
  if (u.kind == K::Sampler && components != 1) return setError(c, GL_INVALID_OPERATION);
  if (count > 1 && u.arraySize == 1) return setError(c, GL_INVALID_OPERATION);
  if (count == 0) return;
  const GLsizei n = std::min<GLsizei>(count, u.arraySize - l.element);
  const int per = components * columns;
  if constexpr (!std::is_unsigned_v<T>)
    if (u.kind == K::Sampler)
      for (GLsizei k = 0; k < n; ++k)
        if (values[k] < 0 || values[k] >= T(kMaxTextureImageUnits)) return setError(c, GL_INVALID_VALUE);
  std::vector<T> data(values, values + size_t(n) * size_t(per));
  if (matrix && transpose) {
    // Rows given: element (row r, column k) is at r * columns + k.
    const int rows = components;
    for (GLsizei e = 0; e < n; ++e)
      for (int col = 0; col < columns; ++col)
        for (int row = 0; row < rows; ++row) data[size_t(e * per + col * rows + row)] = values[e * per + row * columns + col];
  }
  if (!beginStateChange(c)) return;
  settleProgram(c, p);
  if constexpr (std::is_unsigned_v<T>) {
    std::vector<int32_t> bits(data.size());
    std::memcpy(bits.data(), data.data(), data.size() * sizeof(int32_t));
    p.program->setUniform(l.name, std::span<const int32_t>(bits));
  } else {
    p.program->setUniform(l.name, std::span<const T>(data));
  }
}

template <class T>
void getUniform(GlContext& c, GLuint program, GLint location, T* params) {
  if (c.insideBeginEnd) return setError(c, GL_INVALID_OPERATION);
  ShaderState& s = shaderState(c);
  auto it = s.programs.find(program);
  if (it == s.programs.end()) return setError(c, s.shaders.count(program) ? GL_INVALID_OPERATION : GL_INVALID_VALUE);
  ProgramObject& p = *it->second;
  if (!p.linked || location < 0 || size_t(location) >= p.locations.size()) return setError(c, GL_INVALID_OPERATION);
  const UniformLocation& l = p.locations[size_t(location)];
  const size_t n = size_t(l.info.rows * l.info.columns);
  if constexpr (std::is_same_v<T, GLfloat>) {
    if (l.info.kind == glsl::ValueKind::Sampler) {
      std::vector<int32_t> units(n);
      p.program->getUniform(l.name, std::span<int32_t>(units));
      for (size_t k = 0; k < n; ++k) params[k] = GLfloat(units[k]);
      return;
    }
    p.program->getUniform(l.name, std::span<float>(params, n));
  } else {
    std::vector<int32_t> v(n);
    if (l.info.kind == glsl::ValueKind::Float) {
      std::vector<float> f(n);
      p.program->getUniform(l.name, std::span<float>(f));
      for (size_t k = 0; k < n; ++k) params[k] = GLint(f[k]);
      return;
    }
    p.program->getUniform(l.name, std::span<int32_t>(v));
    for (size_t k = 0; k < n; ++k) params[k] = v[k];
  }
}

// The array forms copy the values now (section 5.4: a display list keeps the values, not the
// pointer): `count` elements of components x columns values.
template <class T>
void uniformArray(GLuint program, GLint location, GLsizei count, const T* value, int components, Given given,
                            int columns = 1, bool transpose = false) {
  std::vector<T> v;
  if (count > 0 && value) v.assign(value, value + size_t(count) * size_t(components * columns));
  listable([=](GlContext& c) {
    uniform(c, program, location, v.empty() ? std::min(count, 0) : count, components, given, v.data(), columns, transpose);
  });
}

}  // namespace
}  // namespace glint::gl

using namespace glint::gl;

GLINT_GL_API GLint GLAPIENTRY glGetUniformLocation(GLuint program, const GLchar* name) {
  return immediateReturn<GLint>(-1, [&](GlContext& c) -> GLint {
    if (c.insideBeginEnd) return setError(c, GL_INVALID_OPERATION), -1;
    ShaderState& s = shaderState(c);
    auto it = s.programs.find(program);
    if (it == s.programs.end()) return setError(c, s.shaders.count(program) ? GL_INVALID_OPERATION : GL_INVALID_VALUE), -1;
    const ProgramObject& p = *it->second;
    if (!p.linked) return setError(c, GL_INVALID_OPERATION), -1;
    if (!name || std::strncmp(name, "gl_", 3) == 0) return -1;
    std::string wanted = name;
    // "arr" and "arr[0]" both name element 0.
    for (size_t k = 0; k < p.locations.size(); ++k) {
      const UniformLocation& l = p.locations[k];
      if (l.name == wanted || (l.info.arraySize > 1 && l.element == 0 && l.info.name == wanted)) return GLint(k);
    }
    return -1;
  });
}

// Each form twice: glUniform* on the current program, glProgramUniform* (GL 4.1) on a named one.
#define GLINT_UNIFORM_SCALARS(suffix, T, given, n, ...)                                             \
  GLINT_GL_API void GLAPIENTRY glUniform##suffix(GLint location, __VA_ARGS__) {                     \
    listable([=](GlContext& c) {                                                                      \
      const T v[] = {GLINT_UNIFORM_ARGS_##n};                                                         \
      uniform(c, kCurrentProgram, location, 1, n, given, v);                                          \
    });                                                                                               \
  }                                                                                                   \
  GLINT_GL_API void GLAPIENTRY glProgramUniform##suffix(GLuint program, GLint location, __VA_ARGS__) { \
    listable([=](GlContext& c) {                                                                      \
      const T v[] = {GLINT_UNIFORM_ARGS_##n};                                                         \
      uniform(c, program, location, 1, n, given, v);                                                  \
    });                                                                                               \
  }
#define GLINT_UNIFORM_ARGS_1 v0
#define GLINT_UNIFORM_ARGS_2 v0, v1
#define GLINT_UNIFORM_ARGS_3 v0, v1, v2
#define GLINT_UNIFORM_ARGS_4 v0, v1, v2, v3
GLINT_UNIFORM_SCALARS(1f, GLfloat, Given::Float, 1, GLfloat v0)
GLINT_UNIFORM_SCALARS(2f, GLfloat, Given::Float, 2, GLfloat v0, GLfloat v1)
GLINT_UNIFORM_SCALARS(3f, GLfloat, Given::Float, 3, GLfloat v0, GLfloat v1, GLfloat v2)
GLINT_UNIFORM_SCALARS(4f, GLfloat, Given::Float, 4, GLfloat v0, GLfloat v1, GLfloat v2, GLfloat v3)
GLINT_UNIFORM_SCALARS(1i, GLint, Given::Int, 1, GLint v0)
GLINT_UNIFORM_SCALARS(2i, GLint, Given::Int, 2, GLint v0, GLint v1)
GLINT_UNIFORM_SCALARS(3i, GLint, Given::Int, 3, GLint v0, GLint v1, GLint v2)
GLINT_UNIFORM_SCALARS(4i, GLint, Given::Int, 4, GLint v0, GLint v1, GLint v2, GLint v3)
GLINT_UNIFORM_SCALARS(1ui, GLuint, Given::UInt, 1, GLuint v0)
GLINT_UNIFORM_SCALARS(2ui, GLuint, Given::UInt, 2, GLuint v0, GLuint v1)
GLINT_UNIFORM_SCALARS(3ui, GLuint, Given::UInt, 3, GLuint v0, GLuint v1, GLuint v2)
GLINT_UNIFORM_SCALARS(4ui, GLuint, Given::UInt, 4, GLuint v0, GLuint v1, GLuint v2, GLuint v3)

#define GLINT_UNIFORM_VECTOR(suffix, T, given, n)                                                   \
  GLINT_GL_API void GLAPIENTRY glUniform##suffix(GLint location, GLsizei count, const T* value) {      \
    uniformArray<T>(kCurrentProgram, location, count, value, n, given);                   \
  }                                                                                                 \
  GLINT_GL_API void GLAPIENTRY glProgramUniform##suffix(GLuint program, GLint location, GLsizei count, \
                                                        const T* value) {                           \
    uniformArray<T>(program, location, count, value, n, given);                           \
  }
GLINT_UNIFORM_VECTOR(1fv, GLfloat, Given::Float, 1)
GLINT_UNIFORM_VECTOR(2fv, GLfloat, Given::Float, 2)
GLINT_UNIFORM_VECTOR(3fv, GLfloat, Given::Float, 3)
GLINT_UNIFORM_VECTOR(4fv, GLfloat, Given::Float, 4)
GLINT_UNIFORM_VECTOR(1iv, GLint, Given::Int, 1)
GLINT_UNIFORM_VECTOR(2iv, GLint, Given::Int, 2)
GLINT_UNIFORM_VECTOR(3iv, GLint, Given::Int, 3)
GLINT_UNIFORM_VECTOR(4iv, GLint, Given::Int, 4)
GLINT_UNIFORM_VECTOR(1uiv, GLuint, Given::UInt, 1)
GLINT_UNIFORM_VECTOR(2uiv, GLuint, Given::UInt, 2)
GLINT_UNIFORM_VECTOR(3uiv, GLuint, Given::UInt, 3)
GLINT_UNIFORM_VECTOR(4uiv, GLuint, Given::UInt, 4)

// glUniformMatrix{C}x{R}fv: C columns of R rows.
#define GLINT_UNIFORM_MATRIX(suffix, columns, rows)                                                         \
  GLINT_GL_API void GLAPIENTRY glUniformMatrix##suffix(GLint location, GLsizei count, GLboolean transpose,  \
                                                       const GLfloat* value) {                             \
    uniformArray<GLfloat>(kCurrentProgram, location, count, value, rows, Given::Matrix, columns, \
                                    transpose != GL_FALSE);                                                \
  }                                                                                                        \
  GLINT_GL_API void GLAPIENTRY glProgramUniformMatrix##suffix(GLuint program, GLint location, GLsizei count, \
                                                              GLboolean transpose, const GLfloat* value) {  \
    uniformArray<GLfloat>(program, location, count, value, rows, Given::Matrix, columns,         \
                                    transpose != GL_FALSE);                                                \
  }
GLINT_UNIFORM_MATRIX(2fv, 2, 2)
GLINT_UNIFORM_MATRIX(3fv, 3, 3)
GLINT_UNIFORM_MATRIX(4fv, 4, 4)
GLINT_UNIFORM_MATRIX(2x3fv, 2, 3)
GLINT_UNIFORM_MATRIX(3x2fv, 3, 2)
GLINT_UNIFORM_MATRIX(2x4fv, 2, 4)
GLINT_UNIFORM_MATRIX(4x2fv, 4, 2)
GLINT_UNIFORM_MATRIX(3x4fv, 3, 4)
GLINT_UNIFORM_MATRIX(4x3fv, 4, 3)

GLINT_GL_API void GLAPIENTRY glGetUniformfv(GLuint program, GLint location, GLfloat* params) {
  immediate([&](GlContext& c) { getUniform(c, program, location, params); });
}
GLINT_GL_API void GLAPIENTRY glGetUniformiv(GLuint program, GLint location, GLint* params) {
  immediate([&](GlContext& c) { getUniform(c, program, location, params); });
}
GLINT_GL_API void GLAPIENTRY glGetUniformuiv(GLuint program, GLint location, GLuint* params) {
  immediate([&](GlContext& c) { getUniform(c, program, location, params); });
}
GLINT_GL_ALIAS(glUniform1uiEXT, glUniform1ui);
GLINT_GL_ALIAS(glUniform2uiEXT, glUniform2ui);
GLINT_GL_ALIAS(glUniform3uiEXT, glUniform3ui);
GLINT_GL_ALIAS(glUniform4uiEXT, glUniform4ui);
GLINT_GL_ALIAS(glUniform1uivEXT, glUniform1uiv);
GLINT_GL_ALIAS(glUniform2uivEXT, glUniform2uiv);
GLINT_GL_ALIAS(glUniform3uivEXT, glUniform3uiv);
GLINT_GL_ALIAS(glUniform4uivEXT, glUniform4uiv);
GLINT_GL_ALIAS(glGetUniformuivEXT, glGetUniformuiv);

// ARB_shader_objects names.
GLINT_GL_API GLint GLAPIENTRY glGetUniformLocationARB(GLhandleARB program, const GLcharARB* name) {
  return glGetUniformLocation(program, name);
}
GLINT_GL_ALIAS(glUniform1fARB, glUniform1f);
GLINT_GL_ALIAS(glUniform2fARB, glUniform2f);
GLINT_GL_ALIAS(glUniform3fARB, glUniform3f);
GLINT_GL_ALIAS(glUniform4fARB, glUniform4f);
GLINT_GL_ALIAS(glUniform1iARB, glUniform1i);
GLINT_GL_ALIAS(glUniform2iARB, glUniform2i);
GLINT_GL_ALIAS(glUniform3iARB, glUniform3i);
GLINT_GL_ALIAS(glUniform4iARB, glUniform4i);
GLINT_GL_ALIAS(glUniform1fvARB, glUniform1fv);
GLINT_GL_ALIAS(glUniform2fvARB, glUniform2fv);
GLINT_GL_ALIAS(glUniform3fvARB, glUniform3fv);
GLINT_GL_ALIAS(glUniform4fvARB, glUniform4fv);
GLINT_GL_ALIAS(glUniform1ivARB, glUniform1iv);
GLINT_GL_ALIAS(glUniform2ivARB, glUniform2iv);
GLINT_GL_ALIAS(glUniform3ivARB, glUniform3iv);
GLINT_GL_ALIAS(glUniform4ivARB, glUniform4iv);
GLINT_GL_ALIAS(glUniformMatrix2fvARB, glUniformMatrix2fv);
GLINT_GL_ALIAS(glUniformMatrix3fvARB, glUniformMatrix3fv);
GLINT_GL_ALIAS(glUniformMatrix4fvARB, glUniformMatrix4fv);
GLINT_GL_API void GLAPIENTRY glGetUniformfvARB(GLhandleARB program, GLint location, GLfloat* params) {
  glGetUniformfv(program, location, params);
}
GLINT_GL_API void GLAPIENTRY glGetUniformivARB(GLhandleARB program, GLint location, GLint* params) {
  glGetUniformiv(program, location, params);
}
