// Shader and program objects (GL 2.1 sections 2.15.1-2.15.3, 6.1.14): glCreateShader,
// glShaderSource, glCompileShader, glCreateProgram, glAttachShader, glLinkProgram,
// glUseProgram, the object queries, and the ARB_shader_objects names programs still call.
// Compiling checks one stage with glslang (its log, with line numbers, is the info log);
// linking compiles the vertex + fragment pair into a glsl::Program (src/glsl) and builds the
// uniform-location and attribute tables that shader_uniforms.cpp and shader_draw.cpp use.
#include <algorithm>
#include <cstring>

#include "gl/buffer_state.h"
#include "gl/draw.h"
#include "gl/shader_state.h"
#include "gl/transform_feedback.h"

namespace glint::gl {

ShaderState& shaderState(GlContext& c) {
  if (!c.shaderPrivate) c.shaderPrivate = std::make_shared<ShaderState>();
  return *static_cast<ShaderState*>(c.shaderPrivate.get());
}

void settleProgram(GlContext& c, ProgramObject& p) {
  if (!p.inFlight) return;
  if (c.device && c.device->hasPendingWork()) c.device->flush();
  for (auto& [name, other] : shaderState(c).programs) other->inFlight = false;
  p.inFlight = false;
}

namespace {

// Built-in vertex attributes and the conventional slots they read (GL 2.1 section 2.7).
int conventionalSlot(const std::string& name, Vec4* constant) {
  if (name == "gl_Vertex") return kAttribPosition;
  if (name == "gl_Normal") return kAttribNormal;
  if (name == "gl_Color") return kAttribColor;
  if (name == "gl_SecondaryColor") return kAttribSecondaryColor;
  if (name == "gl_FogCoord") return kAttribFogCoord;
  if (name.rfind("gl_MultiTexCoord", 0) == 0 && name.size() == 17) {
    const int unit = name[16] - '0';
    if (unit >= 0 && unit < kMaxTextureUnits) return kAttribTexCoord0 + unit;
    *constant = Vec4(0.0f, 0.0f, 0.0f, 1.0f);
    return -2;
  }
  return -1;
}

// What a program without a vertex or fragment shader runs in that stage: the fixed-function
// transform with colours and texture coordinates passed through (no lighting, no texgen), and
// the interpolated primary colour.
constexpr const char* kDefaultVertexShader = R"(#version 110
void main() {
  gl_Position = ftransform();
  gl_FrontColor = gl_Color;
  gl_FrontSecondaryColor = gl_SecondaryColor;
  gl_TexCoord[0] = gl_TextureMatrix[0] * gl_MultiTexCoord0;
  gl_TexCoord[1] = gl_TextureMatrix[1] * gl_MultiTexCoord1;
  gl_TexCoord[2] = gl_TextureMatrix[2] * gl_MultiTexCoord2;
  gl_TexCoord[3] = gl_TextureMatrix[3] * gl_MultiTexCoord3;
  gl_FogFragCoord = abs((gl_ModelViewMatrix * gl_Vertex).z);
}
)";
constexpr const char* kDefaultFragmentShader = "#version 110\nvoid main() { gl_FragColor = gl_Color; }\n";

// Geometry shaders are GL 3.2, tessellation shaders GL 4.0 (ARB_tessellation_shader) in a core
// profile of that version or later. The compatibility context takes them too: Mesa's
// compatibility context (GL 4.5) does, and programs written for it pass them there.
bool isShaderType(GlContext& c, GLenum t) {
  const ShaderState& s = shaderState(c);
  const int version = s.coreMajor * 10 + s.coreMinor;
  switch (t) {
    case GL_VERTEX_SHADER: case GL_FRAGMENT_SHADER: return true;
    case GL_GEOMETRY_SHADER: return version == 0 || version >= 32;
    case GL_TESS_CONTROL_SHADER: case GL_TESS_EVALUATION_SHADER: return version == 0 || version >= 40;
    default: return false;
  }
}

glsl::Stage stageOf(GLenum type) {
  switch (type) {
    case GL_VERTEX_SHADER: return glsl::Stage::Vertex;
    case GL_TESS_CONTROL_SHADER: return glsl::Stage::TessControl;
    case GL_TESS_EVALUATION_SHADER: return glsl::Stage::TessEvaluation;
    case GL_GEOMETRY_SHADER: return glsl::Stage::Geometry;
    default: return glsl::Stage::Fragment;
  }
}

}  // namespace

// GL 2.1 section 2.15: a name of the wrong kind is INVALID_OPERATION, an unknown one
// INVALID_VALUE.
ShaderObject* findShader(GlContext& c, GLuint name) {
  ShaderState& s = shaderState(c);
  if (auto it = s.shaders.find(name); it != s.shaders.end()) return it->second.get();
  setError(c, s.programs.count(name) ? GL_INVALID_OPERATION : GL_INVALID_VALUE);
  return nullptr;
}
ProgramObject* findProgram(GlContext& c, GLuint name) {
  ShaderState& s = shaderState(c);
  if (auto it = s.programs.find(name); it != s.programs.end()) return it->second.get();
  setError(c, s.shaders.count(name) ? GL_INVALID_OPERATION : GL_INVALID_VALUE);
  return nullptr;
}

void releaseShader(ShaderState& s, GLuint name) {
  auto it = s.shaders.find(name);
  if (it == s.shaders.end()) return;
  if (--it->second->attachCount <= 0 && it->second->deletePending) s.shaders.erase(it);
}

void destroyProgram(ShaderState& s, GLuint name) {
  auto it = s.programs.find(name);
  if (it == s.programs.end()) return;
  const std::vector<GLuint> attached = it->second->attached;
  s.programs.erase(it);
  for (GLuint sh : attached) releaseShader(s, sh);
}

GLenum uniformGlType(const glsl::ActiveUniform& u) {
  using K = glsl::ValueKind;
  if (u.kind == K::Sampler) {
    switch (u.samplerType) {
      case TextureType::k1D: return u.shadow ? GL_SAMPLER_1D_SHADOW : GL_SAMPLER_1D;
      case TextureType::k2D: return u.shadow ? GL_SAMPLER_2D_SHADOW : GL_SAMPLER_2D;
      case TextureType::k3D: return GL_SAMPLER_3D;
      case TextureType::kCube: return GL_SAMPLER_CUBE;
      case TextureType::k1DArray: return u.shadow ? GL_SAMPLER_1D_ARRAY_SHADOW : GL_SAMPLER_1D_ARRAY;
      case TextureType::k2DArray: return u.shadow ? GL_SAMPLER_2D_ARRAY_SHADOW : GL_SAMPLER_2D_ARRAY;
      case TextureType::kRect: return u.shadow ? GL_SAMPLER_2D_RECT_SHADOW : GL_SAMPLER_2D_RECT;
      case TextureType::kBuffer: return GL_SAMPLER_BUFFER;
    }
  }
  if (u.columns > 1) {
    static constexpr GLenum kMatrices[3][3] = {{GL_FLOAT_MAT2, GL_FLOAT_MAT2x3, GL_FLOAT_MAT2x4},
                                               {GL_FLOAT_MAT3x2, GL_FLOAT_MAT3, GL_FLOAT_MAT3x4},
                                               {GL_FLOAT_MAT4x2, GL_FLOAT_MAT4x3, GL_FLOAT_MAT4}};
    return kMatrices[std::clamp(u.columns, 2, 4) - 2][std::clamp(u.rows, 2, 4) - 2];
  }
  const int n = std::clamp(u.rows, 1, 4) - 1;
  switch (u.kind) {
    case K::Int: return std::array<GLenum, 4>{GL_INT, GL_INT_VEC2, GL_INT_VEC3, GL_INT_VEC4}[n];
    case K::UInt: return std::array<GLenum, 4>{GL_UNSIGNED_INT, GL_UNSIGNED_INT_VEC2, GL_UNSIGNED_INT_VEC3, GL_UNSIGNED_INT_VEC4}[n];
    case K::Bool: return std::array<GLenum, 4>{GL_BOOL, GL_BOOL_VEC2, GL_BOOL_VEC3, GL_BOOL_VEC4}[n];
    default: return std::array<GLenum, 4>{GL_FLOAT, GL_FLOAT_VEC2, GL_FLOAT_VEC3, GL_FLOAT_VEC4}[n];
  }
}

// The name GL reports for an active uniform: arrays with "[0]" (as Mesa does).
std::string reportedName(const glsl::ActiveUniform& u) { return u.arraySize > 1 ? u.name + "[0]" : u.name; }

void copyString(const std::string& s, GLsizei bufSize, GLsizei* length, GLchar* out) {
  GLsizei n = 0;
  if (out && bufSize > 0) {
    n = GLsizei(std::min<size_t>(s.size(), size_t(bufSize - 1)));
    std::memcpy(out, s.data(), size_t(n));
    out[n] = '\0';
  }
  if (length) *length = n;
}

namespace {

void linkProgram(GlContext& c, ProgramObject& p) {
  ShaderState& s = shaderState(c);
  p.linked = false;
  p.validated = false;
  p.log.clear();
  const ShaderObject* stages[5] = {};  // indexed like glsl::Stage
  // Further shader objects of a stage (GL 2.0 section 2.15.2: several may be attached; one
  // has main), linked into the stage by the front end.
  std::vector<std::string_view> more[5];
  for (GLuint name : p.attached) {
    auto it = s.shaders.find(name);
    if (it == s.shaders.end()) continue;
    const ShaderObject& sh = *it->second;
    if (!sh.compiled) {
      p.log = "error: linking with an uncompiled shader\n";
      return;
    }
    const ShaderObject*& slot = stages[int(stageOf(sh.type))];
    if (slot)
      more[int(stageOf(sh.type))].push_back(sh.source);
    else
      slot = &sh;
  }
  const ShaderObject* vs = stages[int(glsl::Stage::Vertex)];
  const ShaderObject* fs = stages[int(glsl::Stage::Fragment)];
  const ShaderObject* tcs = stages[int(glsl::Stage::TessControl)];
  const ShaderObject* tes = stages[int(glsl::Stage::TessEvaluation)];
  const ShaderObject* gs = stages[int(glsl::Stage::Geometry)];
  if (!vs && !fs && !tcs && !tes && !gs) {
    p.log = "error: no shaders attached\n";
    return;
  }
  // GL 4.6 section 7.3 (LinkProgram): a non-separable program with tessellation or geometry
  // shaders needs a vertex shader, and a control shader needs an evaluation shader.
  if ((tcs || tes || gs) && !vs) {
    p.log = std::string("error: a program with ") + (gs ? "a geometry" : "tessellation") + " shader needs a vertex shader\n";
    return;
  }
  if (tcs && !tes) {
    p.log = "error: a tessellation control shader needs a tessellation evaluation shader\n";
    return;
  }
  glsl::CompileOptions options;
  for (const auto& [name, index] : p.boundAttributes) options.attributeLocations.push_back({name, index});
  options.fragDataLocations = p.boundFragData;
  options.feedbackVaryings = feedbackVaryingsToLink(p);  // transform_feedback.cpp
  // Vertex + fragment programs take the two-stage path (compatibility built-ins included).
  auto compile = [&](const glsl::CompileOptions& o) {
    const std::string_view vertex = vs ? std::string_view(vs->source) : kDefaultVertexShader;
    const std::string_view fragment = fs ? std::string_view(fs->source) : kDefaultFragmentShader;
    const bool several = std::any_of(std::begin(more), std::end(more), [](const auto& m) { return !m.empty(); });
    if (!tcs && !tes && !gs && !several) return glsl::Program::compile(vertex, fragment, o);
    glsl::ShaderStages all;
    all.vertex.glsl = vertex;
    all.fragment.glsl = fragment;
    all.vertex.moreGlsl = more[int(glsl::Stage::Vertex)];
    all.fragment.moreGlsl = more[int(glsl::Stage::Fragment)];
    all.tessControl.moreGlsl = more[int(glsl::Stage::TessControl)];
    all.tessEvaluation.moreGlsl = more[int(glsl::Stage::TessEvaluation)];
    all.geometry.moreGlsl = more[int(glsl::Stage::Geometry)];
    if (tcs) all.tessControl.glsl = tcs->source;
    if (tes) all.tessEvaluation.glsl = tes->source;
    if (gs) all.geometry.glsl = gs->source;
    return glsl::Program::compile(all, o);
  };
  glsl::CompileResult r = compile(options);
  if (!r.ok()) {
    p.log = r.log.empty() ? std::string("error: link failed\n") : r.log;
    return;
  }
  if (std::string e = checkLinkedFeedback(p, *r.program); !e.empty()) {
    p.log = e;
    return;
  }
  // Generic attributes read the generic index they are bound to (or were given); built-in ones
  // must not share a location with a generic one: relink with every location explicit if so.
  std::vector<glsl::ActiveAttribute> attrs = r.program->activeAttributes();
  uint32_t generic = 0, builtin = 0;
  for (const glsl::ActiveAttribute& a : attrs) {
    Vec4 constant;
    uint32_t& mask = conventionalSlot(a.name, &constant) == -1 ? generic : builtin;
    for (int col = 0; col < a.columns; ++col) mask |= 1u << (a.location + col);
  }
  if (generic & builtin) {
    glsl::CompileOptions again = options;
    uint32_t used = generic;
    for (const glsl::ActiveAttribute& a : attrs) {
      Vec4 constant;
      if (conventionalSlot(a.name, &constant) == -1) {
        again.attributeLocations.push_back({a.name, a.location});
        continue;
      }
      int loc = 0;
      while (loc < kMaxAttributes && (used >> loc & 1)) ++loc;
      if (loc == kMaxAttributes) {
        p.log = "error: too many vertex attributes\n";
        return;
      }
      used |= 1u << loc;
      again.attributeLocations.push_back({a.name, loc});
    }
    r = compile(again);
    if (!r.ok()) {
      p.log = r.log;
      return;
    }
    attrs = r.program->activeAttributes();
  }
  // Queued draws may still read the old executable: it lives until the flush.
  if (p.program) c.frame.keepAlive.push_back(p.program);
  p.inFlight = false;
  p.program = std::move(r.program);
  p.log = r.log;
  p.sources.clear();
  p.attributes.clear();
  for (const glsl::ActiveAttribute& a : attrs) {
    AttributeSource src;
    Vec4 constant(0.0f, 0.0f, 0.0f, 1.0f);
    const int slot = conventionalSlot(a.name, &constant);
    for (int col = 0; col < a.columns; ++col) {
      src.location = a.location + col;
      src.ffSlot = slot >= 0 ? slot : -1;
      src.generic = slot == -1 ? a.location + col : -1;
      src.constant = constant;
      p.sources.push_back(src);
    }
    p.attributes.push_back(a);
  }
  p.uniforms.clear();
  p.locations.clear();
  p.builtins.clear();
  for (const glsl::ActiveUniform& u : p.program->activeUniforms()) {
    p.uniforms.push_back(u);
    if (u.name.rfind("gl_", 0) == 0) {
      // Arrays of built-ins (gl_TextureMatrix[], gl_ClipPlane[]) element by element.
      for (int e = 0; e < u.arraySize; ++e) {
        ProgramObject::BuiltinUniform b;
        b.name = u.arraySize > 1 ? u.name + "[" + std::to_string(e) + "]" : u.name;
        if (builtinUniform(b.name, &b)) p.builtins.push_back(std::move(b));
      }
      continue;
    }
    if (u.block >= 0) continue;  // uniform-block members have no location (GL 3.1 section 2.11.4)
    for (int e = 0; e < u.arraySize; ++e)
      p.locations.push_back({u.arraySize > 1 ? u.name + "[" + std::to_string(e) + "]" : u.name, u, e});
  }
  p.writesPointSize = false;
  p.layouts = p.program->stageLayouts();
  p.linkedFeedbackVaryings = p.feedbackVaryings;
  p.linkedFeedbackMode = p.feedbackMode;
  p.unitTexture.fill(nullptr);
  p.linked = true;
}

GLuint createShader(GlContext& c, GLenum type) {
  if (!isShaderType(c, type)) return setError(c, GL_INVALID_ENUM), 0u;
  ShaderState& s = shaderState(c);
  auto sh = std::make_shared<ShaderObject>();
  sh->name = s.nextName++;
  sh->type = type;
  s.shaders[sh->name] = sh;
  return sh->name;
}

GLuint createProgram(GlContext& c) {
  ShaderState& s = shaderState(c);
  auto p = std::make_shared<ProgramObject>();
  p->name = s.nextName++;
  s.programs[p->name] = p;
  return p->name;
}

void deleteShader(GlContext& c, GLuint name) {
  if (name == 0) return;
  ShaderObject* sh = findShader(c, name);
  if (!sh) return;
  sh->deletePending = true;
  if (sh->attachCount == 0) shaderState(c).shaders.erase(name);
}

void deleteProgram(GlContext& c, GLuint name) {
  if (name == 0) return;
  ProgramObject* p = findProgram(c, name);
  if (!p) return;
  p->deletePending = true;
  ShaderState& s = shaderState(c);
  if (s.current.get() != p) destroyProgram(s, name);
}

void useProgram(GlContext& c, GLuint name) {
  // GL 3.3 section 2.15.2 (ARB_transform_feedback2: unless paused).
  if (transformFeedbackRecording(c)) return setError(c, GL_INVALID_OPERATION);
  ShaderState& s = shaderState(c);
  std::shared_ptr<ProgramObject> next;
  if (name != 0) {
    ProgramObject* p = findProgram(c, name);
    if (!p) return;
    if (!p->linked) return setError(c, GL_INVALID_OPERATION);
    next = s.programs[name];
  }
  if (!beginStateChange(c)) return;
  if (s.current && s.current != next && s.current->deletePending) destroyProgram(s, s.current->name);
  s.current = std::move(next);
}

void getShaderiv(GlContext& c, GLuint name, GLenum pname, GLint* params) {
  ShaderObject* sh = findShader(c, name);
  if (!sh) return;
  switch (pname) {
    case GL_SHADER_TYPE: *params = GLint(sh->type); break;
    case GL_DELETE_STATUS: *params = sh->deletePending; break;
    case GL_COMPILE_STATUS: *params = sh->compiled; break;
    case GL_INFO_LOG_LENGTH: *params = sh->log.empty() ? 0 : GLint(sh->log.size() + 1); break;
    case GL_SHADER_SOURCE_LENGTH: *params = sh->source.empty() ? 0 : GLint(sh->source.size() + 1); break;
    default: setError(c, GL_INVALID_ENUM);
  }
}

GLenum primitiveEnum(Primitive t) {
  switch (t) {
    case Primitive::Points: return GL_POINTS;
    case Primitive::Lines: return GL_LINES;
    case Primitive::LineStrip: return GL_LINE_STRIP;
    case Primitive::TriangleStrip: return GL_TRIANGLE_STRIP;
    default: return GL_TRIANGLES;
  }
}

// glGetProgramiv's geometry (GL 3.2 section 6.1.16, GL 4.0 for invocations) and tessellation
// (GL 4.0 section 6.1.18) layout queries: INVALID_OPERATION for a program that is not linked or
// has no shader of that stage. False for any other pname.
bool stageLayoutQuery(GlContext& c, const ProgramObject& p, GLenum pname, GLint* params) {
  const glsl::StageLayouts& l = p.layouts;
  const ShaderState& s = shaderState(c);
  const int version = s.coreMajor * 10 + s.coreMinor;
  const bool geometryNames = version == 0 || version >= 32, tessNames = version == 0 || version >= 40;
  bool has = false, named = tessNames;  // named: the context's version has this pname
  GLint value = 0;
  switch (pname) {
    case GL_GEOMETRY_VERTICES_OUT: named = geometryNames; has = l.geometry; value = l.geometryMaxVertices; break;
    case GL_GEOMETRY_INPUT_TYPE: named = geometryNames; has = l.geometry; value = GLint(primitiveEnum(l.geometryInput)); break;
    case GL_GEOMETRY_OUTPUT_TYPE: named = geometryNames; has = l.geometry; value = GLint(primitiveEnum(l.geometryOutput)); break;
    case GL_GEOMETRY_SHADER_INVOCATIONS: has = l.geometry; value = l.geometryInvocations; break;  // GL 4.0
    case GL_TESS_CONTROL_OUTPUT_VERTICES: has = l.tessControl; value = l.tessControlOutputVertices; break;
    case GL_TESS_GEN_MODE:
      has = l.tessEvaluation;
      value = l.tess.domain == TessDomain::Quads ? GL_QUADS : l.tess.domain == TessDomain::Isolines ? GL_ISOLINES : GL_TRIANGLES;
      break;
    case GL_TESS_GEN_SPACING:
      has = l.tessEvaluation;
      value = l.tess.spacing == TessSpacing::FractionalEven  ? GL_FRACTIONAL_EVEN
              : l.tess.spacing == TessSpacing::FractionalOdd ? GL_FRACTIONAL_ODD
                                                             : GL_EQUAL;
      break;
    case GL_TESS_GEN_VERTEX_ORDER: has = l.tessEvaluation; value = l.tess.clockwise ? GL_CW : GL_CCW; break;
    case GL_TESS_GEN_POINT_MODE: has = l.tessEvaluation; value = l.tess.pointMode ? GL_TRUE : GL_FALSE; break;
    default: return false;
  }
  if (!named) return false;
  if (!p.linked || !has) {
    setError(c, GL_INVALID_OPERATION);
    return true;
  }
  *params = value;
  return true;
}

size_t maxNameLength(const auto& list, auto nameOf) {
  size_t n = 0;
  for (const auto& v : list) n = std::max(n, nameOf(v).size() + 1);
  return n;
}

void getProgramiv(GlContext& c, GLuint name, GLenum pname, GLint* params) {
  ProgramObject* p = findProgram(c, name);
  if (!p) return;
  switch (pname) {
    case GL_DELETE_STATUS: *params = p->deletePending; break;
    case GL_LINK_STATUS: *params = p->linked; break;
    case GL_VALIDATE_STATUS: *params = p->validated; break;
    case GL_INFO_LOG_LENGTH: *params = p->log.empty() ? 0 : GLint(p->log.size() + 1); break;
    case GL_ATTACHED_SHADERS: *params = GLint(p->attached.size()); break;
    case GL_ACTIVE_ATTRIBUTES: *params = p->linked ? GLint(p->attributes.size()) : 0; break;
    case GL_ACTIVE_ATTRIBUTE_MAX_LENGTH:
      *params = p->linked ? GLint(maxNameLength(p->attributes, [](const glsl::ActiveAttribute& a) { return a.name; })) : 0;
      break;
    case GL_ACTIVE_UNIFORMS: *params = p->linked ? GLint(p->uniforms.size()) : 0; break;
    case GL_ACTIVE_UNIFORM_MAX_LENGTH:
      *params = p->linked ? GLint(maxNameLength(p->uniforms, [](const glsl::ActiveUniform& u) { return reportedName(u); })) : 0;
      break;
    default:
      if (!stageLayoutQuery(c, *p, pname, params) && !uniformBlockProgramQuery(c, *p, pname, params) &&
          !feedbackProgramQuery(c, *p, pname, params))
        setError(c, GL_INVALID_ENUM);
  }
}

}  // namespace

}  // namespace glint::gl

using namespace glint::gl;

GLINT_GL_API GLuint GLAPIENTRY glCreateShader(GLenum type) {
  return immediateReturn<GLuint>(0, [&](GlContext& c) -> GLuint {
    if (c.insideBeginEnd) return setError(c, GL_INVALID_OPERATION), 0u;
    return createShader(c, type);
  });
}

GLINT_GL_API void GLAPIENTRY glShaderSource(GLuint shader, GLsizei count, const GLchar* const* string, const GLint* length) {
  immediate([&](GlContext& c) {
    if (c.insideBeginEnd) return setError(c, GL_INVALID_OPERATION);
    ShaderObject* sh = findShader(c, shader);
    if (!sh) return;
    if (count < 0 || (count > 0 && !string)) return setError(c, GL_INVALID_VALUE);
    std::string source;
    for (GLsizei i = 0; i < count; ++i) {
      if (!string[i]) continue;
      if (length && length[i] >= 0) source.append(string[i], size_t(length[i]));
      else source.append(string[i]);
    }
    sh->source = std::move(source);
  });
}

GLINT_GL_API void GLAPIENTRY glCompileShader(GLuint shader) {
  immediate([&](GlContext& c) {
    if (c.insideBeginEnd) return setError(c, GL_INVALID_OPERATION);
    ShaderObject* sh = findShader(c, shader);
    if (!sh) return;
    const glint::glsl::StageCheck r = glint::glsl::checkStage(stageOf(sh->type), sh->source);
    sh->compiled = r.ok;
    sh->log = r.log;
  });
}

GLINT_GL_API void GLAPIENTRY glDeleteShader(GLuint shader) {
  immediate([&](GlContext& c) {
    if (c.insideBeginEnd) return setError(c, GL_INVALID_OPERATION);
    deleteShader(c, shader);
  });
}

GLINT_GL_API GLuint GLAPIENTRY glCreateProgram(void) {
  return immediateReturn<GLuint>(0, [&](GlContext& c) -> GLuint {
    if (c.insideBeginEnd) return setError(c, GL_INVALID_OPERATION), 0u;
    return createProgram(c);
  });
}

GLINT_GL_API void GLAPIENTRY glAttachShader(GLuint program, GLuint shader) {
  immediate([&](GlContext& c) {
    if (c.insideBeginEnd) return setError(c, GL_INVALID_OPERATION);
    ProgramObject* p = findProgram(c, program);
    if (!p) return;
    ShaderObject* sh = findShader(c, shader);
    if (!sh) return;
    if (std::find(p->attached.begin(), p->attached.end(), shader) != p->attached.end()) return setError(c, GL_INVALID_OPERATION);
    p->attached.push_back(shader);
    ++sh->attachCount;
  });
}

GLINT_GL_API void GLAPIENTRY glDetachShader(GLuint program, GLuint shader) {
  immediate([&](GlContext& c) {
    if (c.insideBeginEnd) return setError(c, GL_INVALID_OPERATION);
    ProgramObject* p = findProgram(c, program);
    if (!p) return;
    if (!findShader(c, shader)) return;
    auto it = std::find(p->attached.begin(), p->attached.end(), shader);
    if (it == p->attached.end()) return setError(c, GL_INVALID_OPERATION);
    p->attached.erase(it);
    releaseShader(shaderState(c), shader);
  });
}

GLINT_GL_API void GLAPIENTRY glLinkProgram(GLuint program) {
  immediate([&](GlContext& c) {
    if (c.insideBeginEnd) return setError(c, GL_INVALID_OPERATION);
    ProgramObject* p = findProgram(c, program);
    if (!p) return;
    // GL 3.3 section 2.15.2: not the program an active transform feedback object records with.
    if (transformFeedbackUsesProgram(c, *p)) return setError(c, GL_INVALID_OPERATION);
    if (c.batch.pending()) submitPendingBatch(c);
    ++c.stateSerial;
    linkProgram(c, *p);
  });
}

GLINT_GL_API void GLAPIENTRY glValidateProgram(GLuint program) {
  immediate([&](GlContext& c) {
    if (c.insideBeginEnd) return setError(c, GL_INVALID_OPERATION);
    ProgramObject* p = findProgram(c, program);
    if (!p) return;
    p->validated = p->linked;
    if (!p->linked) p->log += "error: program is not linked\n";
  });
}

GLINT_GL_API void GLAPIENTRY glUseProgram(GLuint program) {
  listable([=](GlContext& c) { useProgram(c, program); });
}

GLINT_GL_API void GLAPIENTRY glDeleteProgram(GLuint program) {
  immediate([&](GlContext& c) {
    if (c.insideBeginEnd) return setError(c, GL_INVALID_OPERATION);
    deleteProgram(c, program);
  });
}

GLINT_GL_API GLboolean GLAPIENTRY glIsShader(GLuint shader) {
  return immediateReturn<GLboolean>(GL_FALSE, [&](GlContext& c) -> GLboolean {
    if (c.insideBeginEnd) return setError(c, GL_INVALID_OPERATION), GLboolean(GL_FALSE);
    return shaderState(c).shaders.count(shader) ? GL_TRUE : GL_FALSE;
  });
}

GLINT_GL_API GLboolean GLAPIENTRY glIsProgram(GLuint program) {
  return immediateReturn<GLboolean>(GL_FALSE, [&](GlContext& c) -> GLboolean {
    if (c.insideBeginEnd) return setError(c, GL_INVALID_OPERATION), GLboolean(GL_FALSE);
    return shaderState(c).programs.count(program) ? GL_TRUE : GL_FALSE;
  });
}

GLINT_GL_API void GLAPIENTRY glGetShaderiv(GLuint shader, GLenum pname, GLint* params) {
  immediate([&](GlContext& c) {
    if (c.insideBeginEnd) return setError(c, GL_INVALID_OPERATION);
    getShaderiv(c, shader, pname, params);
  });
}

GLINT_GL_API void GLAPIENTRY glGetProgramiv(GLuint program, GLenum pname, GLint* params) {
  immediate([&](GlContext& c) {
    if (c.insideBeginEnd) return setError(c, GL_INVALID_OPERATION);
    getProgramiv(c, program, pname, params);
  });
}

GLINT_GL_API void GLAPIENTRY glGetShaderInfoLog(GLuint shader, GLsizei bufSize, GLsizei* length, GLchar* infoLog) {
  immediate([&](GlContext& c) {
    if (c.insideBeginEnd) return setError(c, GL_INVALID_OPERATION);
    if (bufSize < 0) return setError(c, GL_INVALID_VALUE);
    if (ShaderObject* sh = findShader(c, shader)) copyString(sh->log, bufSize, length, infoLog);
  });
}

GLINT_GL_API void GLAPIENTRY glGetProgramInfoLog(GLuint program, GLsizei bufSize, GLsizei* length, GLchar* infoLog) {
  immediate([&](GlContext& c) {
    if (c.insideBeginEnd) return setError(c, GL_INVALID_OPERATION);
    if (bufSize < 0) return setError(c, GL_INVALID_VALUE);
    if (ProgramObject* p = findProgram(c, program)) copyString(p->log, bufSize, length, infoLog);
  });
}

GLINT_GL_API void GLAPIENTRY glGetShaderSource(GLuint shader, GLsizei bufSize, GLsizei* length, GLchar* source) {
  immediate([&](GlContext& c) {
    if (c.insideBeginEnd) return setError(c, GL_INVALID_OPERATION);
    if (bufSize < 0) return setError(c, GL_INVALID_VALUE);
    if (ShaderObject* sh = findShader(c, shader)) copyString(sh->source, bufSize, length, source);
  });
}

GLINT_GL_API void GLAPIENTRY glGetAttachedShaders(GLuint program, GLsizei maxCount, GLsizei* count, GLuint* shaders) {
  immediate([&](GlContext& c) {
    if (c.insideBeginEnd) return setError(c, GL_INVALID_OPERATION);
    if (maxCount < 0) return setError(c, GL_INVALID_VALUE);
    ProgramObject* p = findProgram(c, program);
    if (!p) return;
    GLsizei n = 0;
    for (GLuint sh : p->attached)
      if (n < maxCount && shaders) shaders[n++] = sh;
    if (count) *count = n;
  });
}

GLINT_GL_API void GLAPIENTRY glGetActiveUniform(GLuint program, GLuint index, GLsizei bufSize, GLsizei* length, GLint* size,
                                                GLenum* type, GLchar* name) {
  immediate([&](GlContext& c) {
    if (c.insideBeginEnd) return setError(c, GL_INVALID_OPERATION);
    ProgramObject* p = findProgram(c, program);
    if (!p) return;
    if (index >= p->uniforms.size() || !p->linked) return setError(c, GL_INVALID_VALUE);
    if (bufSize < 0) return setError(c, GL_INVALID_VALUE);
    const glint::glsl::ActiveUniform& u = p->uniforms[index];
    copyString(reportedName(u), bufSize, length, name);
    if (size) *size = u.arraySize;
    if (type) *type = uniformGlType(u);
  });
}

GLINT_GL_API void GLAPIENTRY glGetActiveAttrib(GLuint program, GLuint index, GLsizei bufSize, GLsizei* length, GLint* size,
                                               GLenum* type, GLchar* name) {
  immediate([&](GlContext& c) {
    if (c.insideBeginEnd) return setError(c, GL_INVALID_OPERATION);
    ProgramObject* p = findProgram(c, program);
    if (!p) return;
    if (index >= p->attributes.size() || !p->linked) return setError(c, GL_INVALID_VALUE);
    if (bufSize < 0) return setError(c, GL_INVALID_VALUE);
    const glint::glsl::ActiveAttribute& a = p->attributes[index];
    copyString(a.name, bufSize, length, name);
    if (size) *size = 1;
    glint::glsl::ActiveUniform shape;
    shape.kind = a.kind;
    shape.columns = a.columns;
    shape.rows = a.rows;
    if (type) *type = uniformGlType(shape);
  });
}

GLINT_GL_API GLint GLAPIENTRY glGetAttribLocation(GLuint program, const GLchar* name) {
  return immediateReturn<GLint>(-1, [&](GlContext& c) -> GLint {
    if (c.insideBeginEnd) return setError(c, GL_INVALID_OPERATION), -1;
    ProgramObject* p = findProgram(c, program);
    if (!p) return -1;
    if (!p->linked) return setError(c, GL_INVALID_OPERATION), -1;
    if (!name || std::strncmp(name, "gl_", 3) == 0) return -1;
    for (const glint::glsl::ActiveAttribute& a : p->attributes)
      if (a.name == name) return a.location;
    return -1;
  });
}

GLINT_GL_API void GLAPIENTRY glBindAttribLocation(GLuint program, GLuint index, const GLchar* name) {
  immediate([&](GlContext& c) {
    if (c.insideBeginEnd) return setError(c, GL_INVALID_OPERATION);
    if (index >= GLuint(kMaxVertexAttribs)) return setError(c, GL_INVALID_VALUE);
    ProgramObject* p = findProgram(c, program);
    if (!p || !name) return;
    if (std::strncmp(name, "gl_", 3) == 0) return setError(c, GL_INVALID_OPERATION);
    for (auto& [n, i] : p->boundAttributes)
      if (n == name) {
        i = int(index);
        return;
      }
    p->boundAttributes.push_back({name, int(index)});
  });
}

// ---- ARB_shader_objects / ARB_vertex_shader names -----------------------------------------------
// Same commands under the ARB names; handles are the same names (GLhandleARB is an unsigned int).

GLINT_GL_API GLhandleARB GLAPIENTRY glCreateShaderObjectARB(GLenum shaderType) { return glCreateShader(shaderType); }
GLINT_GL_API GLhandleARB GLAPIENTRY glCreateProgramObjectARB(void) { return glCreateProgram(); }
GLINT_GL_API void GLAPIENTRY glShaderSourceARB(GLhandleARB shader, GLsizei count, const GLcharARB** string, const GLint* length) {
  glShaderSource(shader, count, string, length);
}
GLINT_GL_API void GLAPIENTRY glCompileShaderARB(GLhandleARB shader) { glCompileShader(shader); }
GLINT_GL_API void GLAPIENTRY glAttachObjectARB(GLhandleARB program, GLhandleARB shader) { glAttachShader(program, shader); }
GLINT_GL_API void GLAPIENTRY glDetachObjectARB(GLhandleARB program, GLhandleARB shader) { glDetachShader(program, shader); }
GLINT_GL_API void GLAPIENTRY glLinkProgramARB(GLhandleARB program) { glLinkProgram(program); }
GLINT_GL_API void GLAPIENTRY glValidateProgramARB(GLhandleARB program) { glValidateProgram(program); }
GLINT_GL_API void GLAPIENTRY glUseProgramObjectARB(GLhandleARB program) { glUseProgram(program); }

GLINT_GL_API void GLAPIENTRY glDeleteObjectARB(GLhandleARB object) {
  immediate([&](GlContext& c) {
    if (c.insideBeginEnd) return setError(c, GL_INVALID_OPERATION);
    if (object == 0) return;
    ShaderState& s = shaderState(c);
    if (s.shaders.count(object)) deleteShader(c, object);
    else if (s.programs.count(object)) deleteProgram(c, object);
    else setError(c, GL_INVALID_VALUE);
  });
}

GLINT_GL_API GLhandleARB GLAPIENTRY glGetHandleARB(GLenum pname) {
  return immediateReturn<GLhandleARB>(0, [&](GlContext& c) -> GLhandleARB {
    if (pname != GL_PROGRAM_OBJECT_ARB) return setError(c, GL_INVALID_ENUM), 0u;
    ShaderState& s = shaderState(c);
    return s.current ? s.current->name : 0u;
  });
}

GLINT_GL_API void GLAPIENTRY glGetObjectParameterivARB(GLhandleARB object, GLenum pname, GLint* params) {
  immediate([&](GlContext& c) {
    if (c.insideBeginEnd) return setError(c, GL_INVALID_OPERATION);
    ShaderState& s = shaderState(c);
    const bool shader = s.shaders.count(object) != 0;
    if (!shader && !s.programs.count(object)) return setError(c, GL_INVALID_VALUE);
    if (pname == GL_OBJECT_TYPE_ARB) {
      *params = shader ? GL_SHADER_OBJECT_ARB : GL_PROGRAM_OBJECT_ARB;
      return;
    }
    if (pname == GL_OBJECT_SUBTYPE_ARB) {
      if (!shader) return setError(c, GL_INVALID_OPERATION);
      *params = GLint(s.shaders[object]->type);
      return;
    }
    if (shader) {
      // ARB_shader_objects' GL_OBJECT_*_ARB values equal GL 2.0's GL_COMPILE_STATUS etc.
      if (pname == GL_LINK_STATUS || pname == GL_VALIDATE_STATUS || pname == GL_ATTACHED_SHADERS) return setError(c, GL_INVALID_OPERATION);
      getShaderiv(c, object, pname, params);
    } else {
      if (pname == GL_COMPILE_STATUS || pname == GL_SHADER_SOURCE_LENGTH) return setError(c, GL_INVALID_OPERATION);
      getProgramiv(c, object, pname, params);
    }
  });
}

GLINT_GL_API void GLAPIENTRY glGetObjectParameterfvARB(GLhandleARB object, GLenum pname, GLfloat* params) {
  GLint v = 0;
  GLenum before = GL_NO_ERROR;
  if (GlContext* c = currentContext()) before = c->error;
  glGetObjectParameterivARB(object, pname, &v);
  if (GlContext* c = currentContext(); c && (before != GL_NO_ERROR || c->error == GL_NO_ERROR)) *params = GLfloat(v);
}

GLINT_GL_API void GLAPIENTRY glGetInfoLogARB(GLhandleARB object, GLsizei maxLength, GLsizei* length, GLcharARB* infoLog) {
  immediate([&](GlContext& c) {
    if (c.insideBeginEnd) return setError(c, GL_INVALID_OPERATION);
    if (maxLength < 0) return setError(c, GL_INVALID_VALUE);
    ShaderState& s = shaderState(c);
    if (auto it = s.shaders.find(object); it != s.shaders.end()) return copyString(it->second->log, maxLength, length, infoLog);
    if (auto it = s.programs.find(object); it != s.programs.end()) return copyString(it->second->log, maxLength, length, infoLog);
    setError(c, GL_INVALID_VALUE);
  });
}

GLINT_GL_API void GLAPIENTRY glGetAttachedObjectsARB(GLhandleARB program, GLsizei maxCount, GLsizei* count, GLhandleARB* objects) {
  glGetAttachedShaders(program, maxCount, count, objects);
}
GLINT_GL_API void GLAPIENTRY glGetShaderSourceARB(GLhandleARB shader, GLsizei maxLength, GLsizei* length, GLcharARB* source) {
  glGetShaderSource(shader, maxLength, length, source);
}
GLINT_GL_API void GLAPIENTRY glGetActiveUniformARB(GLhandleARB program, GLuint index, GLsizei maxLength, GLsizei* length,
                                                   GLint* size, GLenum* type, GLcharARB* name) {
  glGetActiveUniform(program, index, maxLength, length, size, type, name);
}
GLINT_GL_API void GLAPIENTRY glGetActiveAttribARB(GLhandleARB program, GLuint index, GLsizei maxLength, GLsizei* length,
                                                  GLint* size, GLenum* type, GLcharARB* name) {
  glGetActiveAttrib(program, index, maxLength, length, size, type, name);
}
GLINT_GL_API GLint GLAPIENTRY glGetAttribLocationARB(GLhandleARB program, const GLcharARB* name) {
  return glGetAttribLocation(program, name);
}
GLINT_GL_API void GLAPIENTRY glBindAttribLocationARB(GLhandleARB program, GLuint index, const GLcharARB* name) {
  glBindAttribLocation(program, index, name);
}
