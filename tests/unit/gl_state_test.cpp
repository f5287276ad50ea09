// The GL 1.5 state machine through the real OSMesa ABI: the test dlopens the built
// libOSMesa.so.8 (GLINT_OSMESA_PATH) and calls its exported entry points, so it checks exactly
// what a GL program sees: error semantics, state queries and their conversions, matrix stacks,
// display-list record/replay, attribute stacks, and a rendered triangle in the user's buffer.
#include <gtest/gtest.h>

#define GL_GLEXT_PROTOTYPES
#include <GL/gl.h>
#include <GL/glext.h>
#include <GL/osmesa.h>

#include <cmath>
#include <vector>

#include "support/dropin.h"

namespace {

using glint::test::dropInLibrary;

class GlState : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_NE(dropInLibrary(), nullptr) << dlerror();
    ctx_ = GL(OSMesaCreateContextExt)(OSMESA_RGBA, 24, 8, 16, nullptr);
    ASSERT_NE(ctx_, nullptr);
    buffer_.assign(size_t(kSize) * kSize, 0);
    ASSERT_TRUE(GL(OSMesaMakeCurrent)(ctx_, buffer_.data(), GL_UNSIGNED_BYTE, kSize, kSize));
  }
  void TearDown() override {
    GL(OSMesaMakeCurrent)(nullptr, nullptr, 0, 0, 0);
    GL(OSMesaDestroyContext)(ctx_);
  }
  GLenum error() { return GL(glGetError)(); }
  GLint integer(GLenum pname) {
    GLint v[16] = {};
    GL(glGetIntegerv)(pname, v);
    return v[0];
  }
  uint32_t pixel(int x, int y) const { return buffer_[size_t(y) * kSize + x]; }

  static constexpr int kSize = 32;
  OSMesaContext ctx_ = nullptr;
  std::vector<uint32_t> buffer_;
};

TEST_F(GlState, FirstErrorIsKeptUntilRead) {
  GL(glEnable)(0x1234);          // INVALID_ENUM
  GL(glLineWidth)(-1.0f);        // INVALID_VALUE, not recorded: an error is pending
  EXPECT_EQ(error(), GLenum(GL_INVALID_ENUM));
  EXPECT_EQ(error(), GLenum(GL_NO_ERROR));
}

TEST_F(GlState, ErroneousCallChangesNothing) {
  GL(glDepthFunc)(GL_GREATER);
  GL(glDepthFunc)(GL_TEXTURE_2D);
  EXPECT_EQ(error(), GLenum(GL_INVALID_ENUM));
  EXPECT_EQ(integer(GL_DEPTH_FUNC), GL_GREATER);
  GL(glLineWidth)(3.0f);
  GL(glLineWidth)(0.0f);
  EXPECT_EQ(error(), GLenum(GL_INVALID_VALUE));
  GLfloat w = 0.0f;
  GL(glGetFloatv)(GL_LINE_WIDTH, &w);
  EXPECT_EQ(w, 3.0f);
}

TEST_F(GlState, StateCommandsInsideBeginEndAreInvalidOperations) {
  GL(glBegin)(GL_TRIANGLES);
  GL(glDepthFunc)(GL_ALWAYS);
  GL(glEnd)();
  EXPECT_EQ(error(), GLenum(GL_INVALID_OPERATION));
  EXPECT_EQ(integer(GL_DEPTH_FUNC), GL_LESS);
  GL(glEnd)();  // no matching glBegin
  EXPECT_EQ(error(), GLenum(GL_INVALID_OPERATION));
}

TEST_F(GlState, EnablesAreQueryableEverywhere) {
  EXPECT_FALSE(GL(glIsEnabled)(GL_LIGHT3));
  GL(glEnable)(GL_LIGHT3);
  EXPECT_TRUE(GL(glIsEnabled)(GL_LIGHT3));
  GLboolean b = GL_FALSE;
  GL(glGetBooleanv)(GL_LIGHT3, &b);
  EXPECT_EQ(b, GL_TRUE);
  EXPECT_TRUE(GL(glIsEnabled)(GL_DITHER));  // the one cap enabled initially
  GL(glActiveTexture)(GL_TEXTURE2);
  GL(glEnable)(GL_TEXTURE_2D);
  GL(glActiveTexture)(GL_TEXTURE0);
  EXPECT_FALSE(GL(glIsEnabled)(GL_TEXTURE_2D));
  GL(glActiveTexture)(GL_TEXTURE2);
  EXPECT_TRUE(GL(glIsEnabled)(GL_TEXTURE_2D));
  EXPECT_EQ(error(), GLenum(GL_NO_ERROR));
}

TEST_F(GlState, GetConvertsPerSection612) {
  GL(glClearColor)(1.0f, 0.5f, 0.0f, -3.0f);  // clamped to [0,1]
  GLint c[4];
  GL(glGetIntegerv)(GL_COLOR_CLEAR_VALUE, c);
  EXPECT_EQ(c[0], 2147483647);
  EXPECT_NEAR(double(c[1]), 1073741823.0, 1.0);
  EXPECT_EQ(c[2], 0);
  EXPECT_EQ(c[3], 0);
  GL(glPointSize)(2.6f);
  EXPECT_EQ(integer(GL_POINT_SIZE), 3);  // rounded
  GLdouble d[4];
  GL(glGetDoublev)(GL_VIEWPORT, d);
  EXPECT_EQ(d[2], double(kSize));
  EXPECT_EQ(integer(GL_DEPTH_BITS), 24);
  EXPECT_EQ(integer(GL_STENCIL_BITS), 8);
  EXPECT_EQ(integer(GL_MAX_TEXTURE_UNITS), 8);  // as Mesa
}

TEST_F(GlState, MatrixStacksOverflowAndUnderflow) {
  GL(glMatrixMode)(GL_MODELVIEW);
  GL(glPopMatrix)();
  EXPECT_EQ(error(), GLenum(GL_STACK_UNDERFLOW));
  int depth = integer(GL_MAX_MODELVIEW_STACK_DEPTH);
  for (int i = 1; i < depth; ++i) GL(glPushMatrix)();
  EXPECT_EQ(error(), GLenum(GL_NO_ERROR));
  EXPECT_EQ(integer(GL_MODELVIEW_STACK_DEPTH), depth);
  GL(glPushMatrix)();
  EXPECT_EQ(error(), GLenum(GL_STACK_OVERFLOW));
  EXPECT_EQ(integer(GL_MODELVIEW_STACK_DEPTH), depth);
}

TEST_F(GlState, MatrixOperationsComposeLikeTheSpec) {
  GL(glMatrixMode)(GL_MODELVIEW);
  GL(glLoadIdentity)();
  GL(glTranslatef)(1.0f, 2.0f, 3.0f);
  GL(glPushMatrix)();
  GL(glScalef)(2.0f, 2.0f, 2.0f);
  GLfloat m[16];
  GL(glGetFloatv)(GL_MODELVIEW_MATRIX, m);
  EXPECT_EQ(m[0], 2.0f);
  EXPECT_EQ(m[12], 1.0f);
  EXPECT_EQ(m[13], 2.0f);
  EXPECT_EQ(m[14], 3.0f);
  GL(glPopMatrix)();
  GL(glGetFloatv)(GL_TRANSPOSE_MODELVIEW_MATRIX, m);
  EXPECT_EQ(m[0], 1.0f);
  EXPECT_EQ(m[3], 1.0f);  // row-major: translation in the last column
  GL(glRotatef)(90.0f, 0.0f, 0.0f, 1.0f);
  GL(glGetFloatv)(GL_MODELVIEW_MATRIX, m);
  EXPECT_NEAR(m[1], 1.0f, 1e-6f);  // x axis maps to y
  EXPECT_NEAR(m[4], -1.0f, 1e-6f);
  GL(glFrustum)(-1, 1, -1, 1, -1, 10);  // near <= 0
  EXPECT_EQ(error(), GLenum(GL_INVALID_VALUE));
}

TEST_F(GlState, DisplayListsRecordAndReplay) {
  GLuint list = GL(glGenLists)(2);
  ASSERT_NE(list, 0u);
  EXPECT_TRUE(GL(glIsList)(list + 1));
  GL(glNewList)(list, GL_COMPILE);
  GL(glColor3f)(0.0f, 1.0f, 0.0f);
  GL(glLineWidth)(5.0f);
  GL(glEndList)();
  // GL_COMPILE only records.
  GLfloat color[4];
  GL(glGetFloatv)(GL_CURRENT_COLOR, color);
  EXPECT_EQ(color[1], 1.0f);
  EXPECT_EQ(color[0], 1.0f);
  EXPECT_EQ(integer(GL_LINE_WIDTH), 1);
  GL(glCallList)(list);
  GL(glGetFloatv)(GL_CURRENT_COLOR, color);
  EXPECT_EQ(color[0], 0.0f);
  EXPECT_EQ(integer(GL_LINE_WIDTH), 5);
  // Non-listable commands execute at once even while compiling.
  GL(glNewList)(list + 1, GL_COMPILE_AND_EXECUTE);
  GL(glPointSize)(4.0f);
  EXPECT_EQ(integer(GL_LIST_INDEX), GLint(list + 1));
  GL(glEndList)();
  EXPECT_EQ(integer(GL_POINT_SIZE), 4);
  // glCallLists with a byte array and the list base.
  GL(glLineWidth)(1.0f);
  GL(glListBase)(list);
  GLubyte offsets[1] = {0};
  GL(glCallLists)(1, GL_UNSIGNED_BYTE, offsets);
  EXPECT_EQ(integer(GL_LINE_WIDTH), 5);
  GL(glNewList)(list, 0x9999);
  EXPECT_EQ(error(), GLenum(GL_INVALID_ENUM));
  GL(glDeleteLists)(list, 2);
  EXPECT_FALSE(GL(glIsList)(list));
}

TEST_F(GlState, DisplayListNestingIsLimited) {
  // A list that calls itself stops at the nesting limit instead of recursing forever.
  GLuint list = GL(glGenLists)(1);
  GL(glNewList)(list, GL_COMPILE);
  GL(glPushMatrix)();
  GL(glCallList)(list);
  GL(glEndList)();
  GL(glCallList)(list);
  // 32 pushes fit the stack; the rest overflow.
  EXPECT_EQ(error(), GLenum(GL_STACK_OVERFLOW));
  EXPECT_EQ(integer(GL_MODELVIEW_STACK_DEPTH), integer(GL_MAX_MODELVIEW_STACK_DEPTH));
}

TEST_F(GlState, PushPopAttribRestoresOnlyTheMaskedGroups) {
  GL(glPushAttrib)(GL_LINE_BIT | GL_ENABLE_BIT);
  GL(glLineWidth)(7.0f);
  GL(glEnable)(GL_BLEND);
  GL(glDepthFunc)(GL_EQUAL);
  GL(glPopAttrib)();
  EXPECT_EQ(integer(GL_LINE_WIDTH), 1);
  EXPECT_FALSE(GL(glIsEnabled)(GL_BLEND));
  EXPECT_EQ(integer(GL_DEPTH_FUNC), GL_EQUAL);  // not in the mask
  GL(glPopAttrib)();
  EXPECT_EQ(error(), GLenum(GL_STACK_UNDERFLOW));
}

TEST_F(GlState, LightPositionIsStoredInEyeSpace) {
  GL(glMatrixMode)(GL_MODELVIEW);
  GL(glTranslatef)(0.0f, 0.0f, -5.0f);
  GLfloat p[4] = {1.0f, 0.0f, 0.0f, 1.0f};
  GL(glLightfv)(GL_LIGHT0, GL_POSITION, p);
  GLfloat q[4];
  GL(glGetLightfv)(GL_LIGHT0, GL_POSITION, q);
  EXPECT_EQ(q[0], 1.0f);
  EXPECT_EQ(q[2], -5.0f);
}

TEST_F(GlState, TextureObjectsBindAndQuery) {
  GLuint t[2];
  GL(glGenTextures)(2, t);
  GL(glBindTexture)(GL_TEXTURE_2D, t[0]);
  EXPECT_EQ(integer(GL_TEXTURE_BINDING_2D), GLint(t[0]));
  GLubyte texels[4 * 4 * 4] = {};
  GL(glTexImage2D)(GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels);
  GLint w = 0;
  GL(glGetTexLevelParameteriv)(GL_TEXTURE_2D, 0, GL_TEXTURE_WIDTH, &w);
  EXPECT_EQ(w, 4);
  // GL 2.0: any size (ARB_texture_non_power_of_two); negative sizes are INVALID_VALUE.
  GL(glTexImage2D)(GL_TEXTURE_2D, 0, GL_RGBA, 3, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels);
  EXPECT_EQ(error(), GLenum(GL_NO_ERROR));
  GL(glGetTexLevelParameteriv)(GL_TEXTURE_2D, 0, GL_TEXTURE_WIDTH, &w);
  EXPECT_EQ(w, 3);
  GL(glTexImage2D)(GL_TEXTURE_2D, 0, GL_RGBA, -3, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels);
  EXPECT_EQ(error(), GLenum(GL_INVALID_VALUE));
  GL(glBindTexture)(GL_TEXTURE_1D, t[0]);  // already a 2D texture
  EXPECT_EQ(error(), GLenum(GL_INVALID_OPERATION));
  GL(glTexParameteri)(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  GLint f = 0;
  GL(glGetTexParameteriv)(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, &f);
  EXPECT_EQ(f, GL_LINEAR);
  GL(glDeleteTextures)(1, t);
  EXPECT_EQ(integer(GL_TEXTURE_BINDING_2D), 0);
  EXPECT_FALSE(GL(glIsTexture)(t[0]));
}

TEST_F(GlState, ProcAddressFindsEntryPointsAndAliases) {
  EXPECT_EQ(reinterpret_cast<void*>(GL(OSMesaGetProcAddress)("glMultiTexCoord2f")),
            reinterpret_cast<void*>(GL(OSMesaGetProcAddress)("glMultiTexCoord2fARB")));
  EXPECT_NE(GL(OSMesaGetProcAddress)("glBindBufferARB"), nullptr);
  EXPECT_EQ(GL(OSMesaGetProcAddress)("glNoSuchFunction"), nullptr);
}

TEST_F(GlState, TriangleReachesTheUserBuffer) {
  GL(glClearColor)(0.0f, 0.0f, 1.0f, 1.0f);
  GL(glClear)(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  GL(glBegin)(GL_TRIANGLES);
  GL(glColor3f)(1.0f, 0.0f, 0.0f);
  GL(glVertex2f)(-1.0f, -1.0f);
  GL(glVertex2f)(1.0f, -1.0f);
  GL(glVertex2f)(-1.0f, 1.0f);
  GL(glEnd)();
  GL(glFinish)();
  EXPECT_EQ(error(), GLenum(GL_NO_ERROR));
  // RGBA bytes in memory: red in the lower-left half (Y up), blue (the clear) upper right.
  EXPECT_EQ(pixel(2, 2), 0xff0000ffu);
  EXPECT_EQ(pixel(kSize - 2, kSize - 2), 0xffff0000u);
}

TEST_F(GlState, NoCurrentContextDoesNothing) {
  GL(OSMesaMakeCurrent)(nullptr, nullptr, 0, 0, 0);
  GL(glEnable)(GL_BLEND);
  GL(glBegin)(GL_TRIANGLES);
  EXPECT_EQ(GL(glGetError)(), GLenum(GL_NO_ERROR));
  EXPECT_EQ(GL(OSMesaGetCurrentContext)(), nullptr);
}

}  // namespace
