// Geometry and tessellation shaders in the drop-in, through the real OSMesa ABI (the test
// dlopens the built libOSMesa.so.8, GLINT_OSMESA_PATH): which context versions accept the new
// shader types and name the new limits (Mesa's contexts all report 4.5, so the oracle cannot
// check this), the patch state, and patches drawn with the default levels.
#include <gtest/gtest.h>

#define GL_GLEXT_PROTOTYPES
#include <GL/gl.h>
#include <GL/glext.h>
#include <GL/osmesa.h>

#include <vector>

#include "support/dropin.h"

namespace {

using glint::test::dropInLibrary;

constexpr int kSize = 32;

// A context of the given core version (0.0: the compatibility context), current on a buffer.
class Context {
 public:
  Context(int major, int minor) : buffer_(size_t(kSize) * kSize, 0) {
    if (major == 0) {
      ctx_ = GL(OSMesaCreateContextExt)(OSMESA_RGBA, 24, 8, 0, nullptr);
    } else {
      const int attribs[] = {OSMESA_FORMAT, OSMESA_RGBA, OSMESA_DEPTH_BITS, 24, OSMESA_PROFILE, OSMESA_CORE_PROFILE,
                             OSMESA_CONTEXT_MAJOR_VERSION, major, OSMESA_CONTEXT_MINOR_VERSION, minor, 0};
      ctx_ = GL(OSMesaCreateContextAttribs)(attribs, nullptr);
    }
    if (ctx_) GL(OSMesaMakeCurrent)(ctx_, buffer_.data(), GL_UNSIGNED_BYTE, kSize, kSize);
  }
  ~Context() {
    GL(OSMesaMakeCurrent)(nullptr, nullptr, 0, 0, 0);
    if (ctx_) GL(OSMesaDestroyContext)(ctx_);
  }
  bool ok() const { return ctx_ != nullptr; }
  uint32_t pixel(int x, int y) const { return buffer_[size_t(y) * kSize + size_t(x)]; }

 private:
  OSMesaContext ctx_ = nullptr;
  std::vector<uint32_t> buffer_;
};

GLenum error() { return GL(glGetError)(); }

// glCreateShader(type) != 0, with the error it left.
std::pair<bool, GLenum> creates(GLenum type) {
  const GLuint s = GL(glCreateShader)(type);
  const GLenum e = error();
  if (s) GL(glDeleteShader)(s);
  return {s != 0, e};
}

GLint integer(GLenum pname) {
  GLint v[4] = {-1, -1, -1, -1};
  GL(glGetIntegerv)(pname, v);
  return v[0];
}

TEST(GlShaderStages, CoreVersionsGateTheStages) {
  ASSERT_NE(dropInLibrary(), nullptr) << dlerror();
  {
    Context c(3, 1);
    ASSERT_TRUE(c.ok());
    EXPECT_EQ(creates(GL_GEOMETRY_SHADER), std::make_pair(false, GLenum(GL_INVALID_ENUM)));
    EXPECT_EQ(creates(GL_VERTEX_SHADER), std::make_pair(true, GLenum(GL_NO_ERROR)));
    integer(GL_MAX_GEOMETRY_OUTPUT_VERTICES);
    EXPECT_EQ(error(), GLenum(GL_INVALID_ENUM));
  }
  {
    Context c(3, 3);
    ASSERT_TRUE(c.ok());
    EXPECT_EQ(creates(GL_GEOMETRY_SHADER), std::make_pair(true, GLenum(GL_NO_ERROR)));
    EXPECT_EQ(creates(GL_TESS_CONTROL_SHADER), std::make_pair(false, GLenum(GL_INVALID_ENUM)));
    EXPECT_EQ(creates(GL_TESS_EVALUATION_SHADER), std::make_pair(false, GLenum(GL_INVALID_ENUM)));
    EXPECT_EQ(integer(GL_MAX_GEOMETRY_OUTPUT_VERTICES), 256);
    EXPECT_EQ(error(), GLenum(GL_NO_ERROR));
    integer(GL_MAX_PATCH_VERTICES);
    EXPECT_EQ(error(), GLenum(GL_INVALID_ENUM));
  }
  for (const auto& [major, minor] : {std::pair{4, 0}, std::pair{4, 5}, std::pair{0, 0}}) {
    Context c(major, minor);
    ASSERT_TRUE(c.ok());
    for (GLenum type : {GL_GEOMETRY_SHADER, GL_TESS_CONTROL_SHADER, GL_TESS_EVALUATION_SHADER})
      EXPECT_EQ(creates(type), std::make_pair(true, GLenum(GL_NO_ERROR))) << major << "." << minor << " " << type;
    EXPECT_EQ(integer(GL_MAX_PATCH_VERTICES), 32);
    EXPECT_EQ(integer(GL_MAX_TESS_GEN_LEVEL), 64);
    EXPECT_EQ(integer(GL_PATCH_VERTICES), 3);
    EXPECT_EQ(error(), GLenum(GL_NO_ERROR));
  }
}

TEST(GlShaderStages, PatchStateIsPerContextAndValidated) {
  ASSERT_NE(dropInLibrary(), nullptr) << dlerror();
  Context c(0, 0);
  ASSERT_TRUE(c.ok());
  GL(glPatchParameteri)(GL_PATCH_VERTICES, 32);
  EXPECT_EQ(error(), GLenum(GL_NO_ERROR));
  EXPECT_EQ(integer(GL_PATCH_VERTICES), 32);
  GL(glPatchParameteri)(GL_PATCH_VERTICES, 33);
  EXPECT_EQ(error(), GLenum(GL_INVALID_VALUE));
  EXPECT_EQ(integer(GL_PATCH_VERTICES), 32);
  const GLfloat outer[4] = {2.5f, 3.0f, 4.0f, 5.0f};
  GL(glPatchParameterfv)(GL_PATCH_DEFAULT_OUTER_LEVEL, outer);
  GLfloat got[4] = {};
  GL(glGetFloatv)(GL_PATCH_DEFAULT_OUTER_LEVEL, got);
  EXPECT_EQ(got[0], 2.5f);
  EXPECT_EQ(got[3], 5.0f);
  GL(glGetFloatv)(GL_PATCH_DEFAULT_INNER_LEVEL, got);
  EXPECT_EQ(got[0], 1.0f);
  EXPECT_EQ(got[1], 1.0f);
  EXPECT_EQ(error(), GLenum(GL_NO_ERROR));
  Context other(4, 0);
  ASSERT_TRUE(other.ok());
  EXPECT_EQ(integer(GL_PATCH_VERTICES), 3);
  EXPECT_NE(reinterpret_cast<void*>(GL(OSMesaGetProcAddress)("glPatchParameterfv")), nullptr);
}

GLuint compile(GLenum type, const char* source) {
  const GLuint s = GL(glCreateShader)(type);
  GL(glShaderSource)(s, 1, &source, nullptr);
  GL(glCompileShader)(s);
  GLint ok = 0;
  GL(glGetShaderiv)(s, GL_COMPILE_STATUS, &ok);
  EXPECT_EQ(ok, 1) << source;
  return s;
}

// A full-viewport quad patch without a control shader: drawn with the default levels, culled
// when an outer level it uses is 0 (GL 4.6 section 11.2.2).
TEST(GlShaderStages, PatchesDrawWithDefaultLevels) {
  ASSERT_NE(dropInLibrary(), nullptr) << dlerror();
  Context c(0, 0);
  ASSERT_TRUE(c.ok());
  const GLuint p = GL(glCreateProgram)();
  for (auto [type, source] : {std::pair{GLenum(GL_VERTEX_SHADER), "#version 400\nin vec2 position;\n"
                                                                  "void main() { gl_Position = vec4(position, 0.0, 1.0); }\n"},
                              std::pair{GLenum(GL_TESS_EVALUATION_SHADER),
                                        "#version 400\nlayout(quads) in;\nvoid main() {\n"
                                        "  vec2 t = gl_TessCoord.xy;\n"
                                        "  gl_Position = mix(mix(gl_in[0].gl_Position, gl_in[1].gl_Position, t.x),\n"
                                        "                    mix(gl_in[3].gl_Position, gl_in[2].gl_Position, t.x), t.y);\n}\n"},
                              std::pair{GLenum(GL_FRAGMENT_SHADER), "#version 400\nout vec4 c;\nvoid main() { c = vec4(1.0); }\n"}}) {
    const GLuint s = compile(type, source);
    GL(glAttachShader)(p, s);
  }
  GL(glBindAttribLocation)(p, 0, "position");
  GL(glLinkProgram)(p);
  GLint linked = 0, mode = 0;
  GL(glGetProgramiv)(p, GL_LINK_STATUS, &linked);
  ASSERT_EQ(linked, 1);
  GL(glGetProgramiv)(p, GL_TESS_GEN_MODE, &mode);
  EXPECT_EQ(mode, GL_QUADS);
  GL(glUseProgram)(p);
  const GLfloat corners[4][2] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
  GL(glEnableVertexAttribArray)(0);
  GL(glVertexAttribPointer)(0, 2, GL_FLOAT, GL_FALSE, 0, corners);
  GL(glPatchParameteri)(GL_PATCH_VERTICES, 4);
  GL(glDrawArrays)(GL_TRIANGLES, 0, 3);
  EXPECT_EQ(error(), GLenum(GL_INVALID_OPERATION));
  GL(glDrawArrays)(GL_PATCHES, 0, 4);
  GL(glFinish)();
  EXPECT_EQ(error(), GLenum(GL_NO_ERROR));
  EXPECT_EQ(c.pixel(kSize / 2, kSize / 2), 0xffffffffu);
  GL(glClear)(GL_COLOR_BUFFER_BIT);
  const GLfloat culled[4] = {1.0f, 0.0f, 1.0f, 1.0f};
  GL(glPatchParameterfv)(GL_PATCH_DEFAULT_OUTER_LEVEL, culled);
  GL(glDrawArrays)(GL_PATCHES, 0, 4);
  GL(glFinish)();
  EXPECT_EQ(c.pixel(kSize / 2, kSize / 2), 0u);
  GL(glUseProgram)(0);
  GL(glDrawArrays)(GL_PATCHES, 0, 4);
  EXPECT_EQ(error(), GLenum(GL_INVALID_OPERATION));
  GL(glDeleteProgram)(p);
}

}  // namespace
