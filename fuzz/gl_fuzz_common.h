// Shared by the GL fuzz targets (gl_fuzzer.cpp: GL 1.x calls; gl_shaders_fuzzer.cpp: buffers,
// framebuffers, GLSL programs and the GL 3.x API): the reader that turns fuzz bytes into GL
// arguments, and the library loader.
#pragma once

#ifndef GL_GLEXT_PROTOTYPES
#define GL_GLEXT_PROTOTYPES
#endif
#include <GL/gl.h>
#include <GL/glext.h>
#include <dlfcn.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <span>

namespace glint::fuzz {

inline constexpr int kMaxSide = 64;          // drawables and client images are at most this wide and high
inline constexpr int kArrayVertices = 1024;  // client array draws use at most this many vertices

// Reads arguments from the input; past its end every read is zero, so any input is a program.
class Reader {
 public:
  // `enums`: the valid values enumeration() picks from most of the time.
  Reader(const std::uint8_t* data, std::size_t size, std::span<const GLenum> enums)
      : data_(data), size_(size), enums_(enums) {}
  bool done() const { return pos_ >= size_; }
  std::uint8_t byte() { return pos_ < size_ ? data_[pos_++] : 0; }
  std::uint32_t u32() {
    std::uint32_t v = 0;
    for (int i = 0; i < 4; ++i) v |= std::uint32_t(byte()) << (8 * i);
    return v;
  }
  GLint anyInt() {
    std::uint8_t s = byte();
    switch (s % 8) {
      case 0: return GLint(s >> 3) - 4;  // -4..27
      case 1: {
        constexpr GLint kHostile[] = {-1, 0, 1, std::numeric_limits<GLint>::min(), std::numeric_limits<GLint>::max(),
                                      1 << 16, 1 << 20, 1 << 30, -(1 << 30), 65535, 4096, 16385};
        return kHostile[(s >> 3) % (sizeof(kHostile) / sizeof(kHostile[0]))];
      }
      case 2: return GLint(enumeration());
      case 3: return GLint(u32());
      default: return GLint(byte());
    }
  }
  GLsizei size() { return anyInt(); }
  GLenum enumeration() {
    std::uint8_t s = byte();
    if (s < 224) return enums_[(s | (std::uint32_t(byte()) << 8)) % enums_.size()];
    if (s < 240) return GLenum(byte()) | (GLenum(byte()) << 8);
    return GLenum(u32());
  }
  GLfloat anyFloat() {
    std::uint8_t s = byte();
    switch (s % 6) {
      case 0: {
        constexpr float kHostile[] = {std::numeric_limits<float>::quiet_NaN(), std::numeric_limits<float>::infinity(),
                                      -std::numeric_limits<float>::infinity(), 1e30f, -1e30f, 0.0f, -0.0f, 1e-30f,
                                      std::numeric_limits<float>::max(), std::numeric_limits<float>::denorm_min(),
                                      -1.0f, 1.0f, 1e6f, -1e6f, 2e9f, 65536.0f};
        return kHostile[(s >> 3) % (sizeof(kHostile) / sizeof(kHostile[0]))];
      }
      case 1: {
        std::uint32_t bits = u32();
        float f;
        std::memcpy(&f, &bits, 4);
        return f;
      }
      default: return (float(byte()) - 128.0f) / 32.0f;  // -4 .. 4 in steps of 1/32
    }
  }
  // A side length for a client image: small, or negative (which the library must reject).
  GLsizei side() {
    std::uint8_t s = byte();
    if (s >= 250) return -GLsizei(s - 249);
    return GLsizei(s % (kMaxSide + 1));
  }
  // A vertex count or first index for client array draws: within the arrays, or negative.
  GLint arrayCount() {
    GLint v = GLint(byte()) | (GLint(byte()) << 8);
    if (v >= 0xff00) return -GLint(v & 0xff) - 1;
    return v % (kArrayVertices / 2);
  }

 private:
  const std::uint8_t* data_;
  std::size_t size_;
  std::span<const GLenum> enums_;
  std::size_t pos_ = 0;
};

template <class Function, class... Args>
void call(Function* function, Args... args) {
  if (function) function(args...);
}

// The OSMesa library under test: GLINT_FUZZ_GL_LIB when set, else `builtIn` (the instrumented
// copy of the drop-in that fuzz/CMakeLists.txt builds). Exits when there is none.
inline void* openLibrary(const char* builtIn, const char* fuzzer) {
  const char* path = std::getenv("GLINT_FUZZ_GL_LIB");
  if (path == nullptr || *path == '\0') path = builtIn;
  if (*path == '\0') {
    std::fprintf(stderr, "%s: no GL library: set GLINT_FUZZ_GL_LIB to an OSMesa library\n", fuzzer);
    std::exit(1);
  }
  void* library = dlopen(path, RTLD_NOW | RTLD_LOCAL);
  if (library == nullptr) {
    std::fprintf(stderr, "%s: dlopen %s: %s\n", fuzzer, path, dlerror());
    std::exit(1);
  }
  return library;
}

// LLVMFuzzerInitialize's common part: two rasterizer workers (the threaded back end without one
// thread per core per input), then the library.
inline void* openLibraryForFuzzing(const char* builtIn, const char* fuzzer) {
  setenv("GLINT_THREADS", "2", 0);
  return openLibrary(builtIn, fuzzer);
}

// Exits unless the library has the OSMesa entry points every input needs.
inline void requireOsmesa(bool present, const char* fuzzer) {
  if (present) return;
  std::fprintf(stderr, "%s: the library lacks the OSMesa entry points\n", fuzzer);
  std::exit(1);
}

// The drawable's depth and stencil bits from an input's first byte (bits 0-1 and 2).
inline GLint depthBitsOf(std::uint8_t config) { return (config & 3) == 0 ? 0 : (config & 3) == 1 ? 16 : 24; }
inline GLint stencilBitsOf(std::uint8_t config) { return config & 4 ? 8 : 0; }

}  // namespace glint::fuzz
