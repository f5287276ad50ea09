// Core-profile contexts (OSMesaCreateContextAttribs with OSMESA_CORE_PROFILE, GL 3.1-4.5) and
// what a minimal core program needs beyond the GL 2.1 shader entry points: vertex array objects
// (GL 3.0 section 2.10: glGenVertexArrays, glBindVertexArray, glDeleteVertexArrays,
// glIsVertexArray), glGetStringi, glBindFragDataLocation and the version queries. A VAO holds the
// generic arrays and the element buffer binding; binding one swaps them in and out of the
// context's live state (ShaderState::generic, VertexArrayState::elementArrayBuffer).
#include <cstdio>
#include <cstring>
#include <string>
#include <string_view>
#include <vector>

#include "gl/draw.h"
#include "gl/shader_state.h"

namespace glint::gl {

void markCoreProfile(GlContext& c, int major, int minor) {
  ShaderState& s = shaderState(c);
  s.coreMajor = major;
  s.coreMinor = minor;
}

const char* contextVersionString(GlContext& c) {
  ShaderState& s = shaderState(c);
  if (s.coreMajor == 0) return "2.1 glint 0.1";
  if (s.versionString.empty()) {
    char text[64];
    std::snprintf(text, sizeof text, "%d.%d (Core Profile) glint 0.1", s.coreMajor, s.coreMinor);
    s.versionString = text;
  }
  return s.versionString.c_str();
}

const char* shadingLanguageVersionString(GlContext& c) {
  const ShaderState& s = shaderState(c);
  const int version = s.coreMajor * 10 + s.coreMinor;
  switch (version) {
    case 0: return "1.20";
    case 31: return "1.40";
    case 32: return "1.50";
    case 33: return "3.30";
    case 40: return "4.00";
    case 41: return "4.10";
    case 42: return "4.20";
    case 43: return "4.30";
    case 44: return "4.40";
    default: return "4.50";
  }
}

namespace {

void bindVertexArray(GlContext& c, GLuint name) {
  ShaderState& s = shaderState(c);
  if (name != 0 && !s.vertexArrays.count(name)) return setError(c, GL_INVALID_OPERATION);
  if (name == s.boundVertexArray) return;
  if (!beginStateChange(c)) return;
  VertexArrayObject& old = s.vertexArrays[s.boundVertexArray];
  old.generic = s.generic;
  old.elementArrayBuffer = c.client.arrays.elementArrayBuffer;
  const VertexArrayObject& next = s.vertexArrays[name];
  s.generic = next.generic;
  c.client.arrays.elementArrayBuffer = next.elementArrayBuffer;
  s.boundVertexArray = name;
}

// GL_EXTENSIONS' names; a core profile before 4.0 rejects the tessellation shader types
// (shader_objects.cpp isShaderType), so it does not list GL_ARB_tessellation_shader.
std::vector<std::string> extensionNames(bool tessellation) {
  std::vector<std::string> names;
  const char* all = extensionsString();
  for (const char* p = all; p && *p;) {
    const char* end = std::strchr(p, ' ');
    if (!end) end = p + std::strlen(p);
    if (end > p && (tessellation || std::string_view(p, size_t(end - p)) != "GL_ARB_tessellation_shader")) names.emplace_back(p, end);
    p = *end ? end + 1 : end;
  }
  return names;
}

bool namesTessellation(const ShaderState* s) { return !s || s->coreMajor == 0 || s->coreMajor >= 4; }

}  // namespace

int queryVertexArrayState(GlContext& c, GLenum pname, double* v) {
  const ShaderState* s = shaderStateIfAny(c);
  switch (pname) {
    case GL_VERTEX_ARRAY_BINDING: v[0] = s ? s->boundVertexArray : 0; return 1;
    case GL_MAJOR_VERSION: v[0] = s && s->coreMajor ? s->coreMajor : 2; return 1;
    case GL_MINOR_VERSION: v[0] = s && s->coreMajor ? s->coreMinor : 1; return 1;
    case GL_NUM_EXTENSIONS: v[0] = double(extensionNames(namesTessellation(s)).size()); return 1;
    case GL_CONTEXT_PROFILE_MASK: v[0] = s && s->coreMajor ? GL_CONTEXT_CORE_PROFILE_BIT : GL_CONTEXT_COMPATIBILITY_PROFILE_BIT; return 1;
    default: return 0;
  }
}

}  // namespace glint::gl

using namespace glint::gl;

GLINT_GL_API void GLAPIENTRY glGenVertexArrays(GLsizei n, GLuint* arrays) {
  immediate([&](GlContext& c) {
    if (c.insideBeginEnd) return setError(c, GL_INVALID_OPERATION);
    if (n < 0) return setError(c, GL_INVALID_VALUE);
    ShaderState& s = shaderState(c);
    for (GLsizei i = 0; i < n; ++i) {
      while (s.vertexArrays.count(s.nextVertexArray)) ++s.nextVertexArray;
      arrays[i] = s.nextVertexArray;
      s.vertexArrays[s.nextVertexArray++] = VertexArrayObject{};
    }
  });
}

GLINT_GL_API void GLAPIENTRY glBindVertexArray(GLuint array) {
  immediate([&](GlContext& c) {
    if (c.insideBeginEnd) return setError(c, GL_INVALID_OPERATION);
    bindVertexArray(c, array);
  });
}

GLINT_GL_API void GLAPIENTRY glDeleteVertexArrays(GLsizei n, const GLuint* arrays) {
  immediate([&](GlContext& c) {
    if (c.insideBeginEnd) return setError(c, GL_INVALID_OPERATION);
    if (n < 0) return setError(c, GL_INVALID_VALUE);
    ShaderState& s = shaderState(c);
    for (GLsizei i = 0; i < n; ++i) {
      if (arrays[i] == 0 || !s.vertexArrays.count(arrays[i])) continue;
      // Deleting the bound object binds 0 first (GL 3.0 section 2.10).
      if (arrays[i] == s.boundVertexArray) bindVertexArray(c, 0);
      s.vertexArrays.erase(arrays[i]);
    }
  });
}

GLINT_GL_API GLboolean GLAPIENTRY glIsVertexArray(GLuint array) {
  return immediateReturn<GLboolean>(GL_FALSE, [&](GlContext& c) -> GLboolean {
    const ShaderState* s = shaderStateIfAny(c);
    return array != 0 && s && s->vertexArrays.count(array) ? GL_TRUE : GL_FALSE;
  });
}

GLINT_GL_API const GLubyte* GLAPIENTRY glGetStringi(GLenum name, GLuint index) {
  return immediateReturn<const GLubyte*>(nullptr, [&](GlContext& c) -> const GLubyte* {
    if (name != GL_EXTENSIONS) return setError(c, GL_INVALID_ENUM), nullptr;
    // The list never changes, so the strings stay valid for the process (programs keep them).
    static const std::vector<std::string> withTessellation = extensionNames(true), withoutTessellation = extensionNames(false);
    const std::vector<std::string>& names = namesTessellation(shaderStateIfAny(c)) ? withTessellation : withoutTessellation;
    if (index >= names.size()) return setError(c, GL_INVALID_VALUE), nullptr;
    return reinterpret_cast<const GLubyte*>(names[index].c_str());
  });
}

GLINT_GL_API void GLAPIENTRY glBindFragDataLocation(GLuint program, GLuint color, const GLchar* name) {
  immediate([&](GlContext& c) {
    if (c.insideBeginEnd) return setError(c, GL_INVALID_OPERATION);
    if (color >= GLuint(glint::kMaxColorOutputs)) return setError(c, GL_INVALID_VALUE);
    ShaderState& s = shaderState(c);
    auto it = s.programs.find(program);
    if (it == s.programs.end()) return setError(c, s.shaders.count(program) ? GL_INVALID_OPERATION : GL_INVALID_VALUE);
    if (!name || std::strncmp(name, "gl_", 3) == 0) return setError(c, GL_INVALID_OPERATION);
    for (auto& [n, i] : it->second->boundFragData)
      if (n == name) {
        i = int(color);
        return;
      }
    it->second->boundFragData.push_back({name, int(color)});
  });
}
