// Pixel buffer objects through the drop-in's C ABI (src/gl/pixel_buffers.cpp), beside the oracle
// programs errors_pbo / pbo_upload_readback: a failed access changes nothing, an access may end
// exactly at the store's end, a bitmap needs its last partial byte inside the buffer (Mesa's
// bound stops one byte short, so no oracle can compare it), pack writes touch only the image's
// bytes, and with no current context nothing is read through the offsets.
#include <gtest/gtest.h>

#define GL_GLEXT_PROTOTYPES
#include <GL/gl.h>
#include <GL/glext.h>
#include <GL/osmesa.h>

#include <cstdint>
#include <vector>

#include "support/dropin.h"

namespace {

using glint::test::dropInLibrary;

// A buffer offset in a pixel command's pointer argument.
void* offset(size_t n) { return reinterpret_cast<void*>(n); }

class GlPixelBuffers : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_NE(dropInLibrary(), nullptr) << dlerror();
    ctx_ = GL(OSMesaCreateContextExt)(OSMESA_RGBA, 24, 8, 0, nullptr);
    ASSERT_NE(ctx_, nullptr);
    buffer_.assign(size_t(kSize) * kSize, 0);
    ASSERT_TRUE(GL(OSMesaMakeCurrent)(ctx_, buffer_.data(), GL_UNSIGNED_BYTE, kSize, kSize));
    GL(glGenBuffers)(1, &pbo_);
  }
  void TearDown() override {
    GL(glDeleteBuffers)(1, &pbo_);
    GL(OSMesaMakeCurrent)(nullptr, nullptr, 0, 0, 0);
    GL(OSMesaDestroyContext)(ctx_);
  }
  GLenum error() { return GL(glGetError)(); }
  void unpackBuffer(const std::vector<uint8_t>& bytes) {
    GL(glBindBuffer)(GL_PIXEL_UNPACK_BUFFER, pbo_);
    GL(glBufferData)(GL_PIXEL_UNPACK_BUFFER, GLsizeiptr(bytes.size()), bytes.data(), GL_STATIC_DRAW);
  }

  static constexpr int kSize = 16;
  OSMesaContext ctx_ = nullptr;
  GLuint pbo_ = 0;
  std::vector<uint32_t> buffer_;
};

TEST_F(GlPixelBuffers, FailedTexImageLeavesTheLevelAsItWas) {
  GLuint tex = 0;
  GL(glGenTextures)(1, &tex);
  GL(glBindTexture)(GL_TEXTURE_2D, tex);
  GL(glTexImage2D)(GL_TEXTURE_2D, 0, GL_RGBA, 2, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
  unpackBuffer(std::vector<uint8_t>(63, 7));
  GL(glTexImage2D)(GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);  // needs 64
  EXPECT_EQ(error(), GLenum(GL_INVALID_OPERATION));
  GLint width = 0;
  GL(glGetTexLevelParameteriv)(GL_TEXTURE_2D, 0, GL_TEXTURE_WIDTH, &width);
  EXPECT_EQ(width, 2);
  GL(glDeleteTextures)(1, &tex);
}

TEST_F(GlPixelBuffers, AnAccessMayEndExactlyAtTheStoreEnd) {
  GLuint tex = 0;
  GL(glGenTextures)(1, &tex);
  GL(glBindTexture)(GL_TEXTURE_2D, tex);
  std::vector<uint8_t> bytes(20);
  for (size_t i = 0; i < bytes.size(); ++i) bytes[i] = uint8_t(10 + i);
  unpackBuffer(bytes);
  GL(glTexImage2D)(GL_TEXTURE_2D, 0, GL_RGBA, 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, offset(16));
  EXPECT_EQ(error(), GLenum(GL_NO_ERROR));
  GL(glTexImage2D)(GL_TEXTURE_2D, 0, GL_RGBA, 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, offset(17));
  EXPECT_EQ(error(), GLenum(GL_INVALID_OPERATION));
  GL(glBindBuffer)(GL_PIXEL_UNPACK_BUFFER, 0);
  uint8_t texel[4] = {};
  GL(glGetTexImage)(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, texel);
  EXPECT_EQ(texel[0], 26);  // the last four bytes of the buffer
  EXPECT_EQ(texel[3], 29);
  GL(glDeleteTextures)(1, &tex);
}

TEST_F(GlPixelBuffers, BitmapNeedsItsLastPartialByte) {
  unpackBuffer(std::vector<uint8_t>(4, 0xff));
  GL(glPixelStorei)(GL_UNPACK_ALIGNMENT, 1);
  GL(glBitmap)(4, 1, 0, 0, 0, 0, static_cast<const GLubyte*>(offset(3)));  // reads byte 3
  EXPECT_EQ(error(), GLenum(GL_NO_ERROR));
  GL(glBitmap)(4, 1, 0, 0, 0, 0, static_cast<const GLubyte*>(offset(4)));  // would read byte 4
  EXPECT_EQ(error(), GLenum(GL_INVALID_OPERATION));
}

TEST_F(GlPixelBuffers, StoreModesThatOverflowTheExtentAreRejected) {
  // Row length and image height near INT_MAX: the image's byte extent passes 2^64, which must
  // not wrap around to a small extent that fits the 64-byte buffer.
  GLuint tex = 0;
  GL(glGenTextures)(1, &tex);
  GL(glBindTexture)(GL_TEXTURE_3D, tex);
  unpackBuffer(std::vector<uint8_t>(64, 1));
  GL(glPixelStorei)(GL_UNPACK_ROW_LENGTH, 0x7fffffff);
  GL(glPixelStorei)(GL_UNPACK_IMAGE_HEIGHT, 0x7fffffff);
  GL(glTexImage3D)(GL_TEXTURE_3D, 0, GL_RGBA, 2, 2, 3, 0, GL_RGBA, GL_FLOAT, nullptr);
  EXPECT_EQ(error(), GLenum(GL_INVALID_OPERATION));
  // A 2D image ignores IMAGE_HEIGHT: with the default row length it fits.
  GL(glPixelStorei)(GL_UNPACK_ROW_LENGTH, 0);
  GL(glTexImage2D)(GL_TEXTURE_2D, 0, GL_RGBA, 2, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
  EXPECT_EQ(error(), GLenum(GL_NO_ERROR));
  GL(glDeleteTextures)(1, &tex);
}

TEST_F(GlPixelBuffers, ReadPixelsIntoAPackBufferWritesOnlyTheImage) {
  GL(glClearColor)(1.0f, 0.0f, 0.0f, 1.0f);
  GL(glClear)(GL_COLOR_BUFFER_BIT);
  std::vector<uint8_t> fill(32, 0xab);
  GL(glBindBuffer)(GL_PIXEL_PACK_BUFFER, pbo_);
  GL(glBufferData)(GL_PIXEL_PACK_BUFFER, GLsizeiptr(fill.size()), fill.data(), GL_STREAM_READ);
  GL(glReadPixels)(0, 0, 2, 1, GL_RGBA, GL_UNSIGNED_BYTE, offset(8));
  EXPECT_EQ(error(), GLenum(GL_NO_ERROR));
  std::vector<uint8_t> got(32);
  GL(glGetBufferSubData)(GL_PIXEL_PACK_BUFFER, 0, 32, got.data());
  for (size_t i = 0; i < 32; ++i) {
    const bool inImage = i >= 8 && i < 16;
    const uint8_t expected = !inImage ? 0xab : (i % 4 == 0 || i % 4 == 3) ? 255 : 0;
    EXPECT_EQ(got[i], expected) << "byte " << i;
  }
  // Mapped: INVALID_OPERATION and the store is untouched.
  GL(glClearColor)(0.0f, 1.0f, 0.0f, 1.0f);
  GL(glClear)(GL_COLOR_BUFFER_BIT);
  ASSERT_NE(GL(glMapBuffer)(GL_PIXEL_PACK_BUFFER, GL_READ_ONLY), nullptr);
  GL(glReadPixels)(0, 0, 2, 1, GL_RGBA, GL_UNSIGNED_BYTE, offset(8));
  EXPECT_EQ(error(), GLenum(GL_INVALID_OPERATION));
  GL(glUnmapBuffer)(GL_PIXEL_PACK_BUFFER);
  GL(glGetBufferSubData)(GL_PIXEL_PACK_BUFFER, 8, 4, got.data());
  EXPECT_EQ(got[0], 255);
  EXPECT_EQ(got[1], 0);
}

TEST_F(GlPixelBuffers, NoContextDoesNothing) {
  GL(OSMesaMakeCurrent)(nullptr, nullptr, 0, 0, 0);
  GL(glBindBuffer)(GL_PIXEL_UNPACK_BUFFER, 1);
  GL(glDrawPixels)(4, 4, GL_RGBA, GL_UNSIGNED_BYTE, offset(4));
  GL(glBitmap)(4, 4, 0, 0, 0, 0, static_cast<const GLubyte*>(offset(4)));
  GL(glPolygonStipple)(static_cast<const GLubyte*>(offset(4)));
  GL(glPixelMapfv)(GL_PIXEL_MAP_R_TO_R, 4, static_cast<const GLfloat*>(offset(4)));
  GL(glGetPixelMapfv)(GL_PIXEL_MAP_R_TO_R, static_cast<GLfloat*>(offset(4)));
  GL(glReadPixels)(0, 0, 4, 4, GL_RGBA, GL_UNSIGNED_BYTE, offset(4));
  ASSERT_TRUE(GL(OSMesaMakeCurrent)(ctx_, buffer_.data(), GL_UNSIGNED_BYTE, kSize, kSize));
  EXPECT_EQ(error(), GLenum(GL_NO_ERROR));
}

}  // namespace
