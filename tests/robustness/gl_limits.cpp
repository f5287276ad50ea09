// Hostile arguments through the drop-in's GL ABI (the geometry probes in geometry_probes_test.cpp
// do the same through the C++ API): huge counts, indices and offsets past the end of buffer
// objects, textures and renderbuffers of absurd sizes, line widths and point sizes of 1e6,
// viewports and scissors outside the framebuffer, NaN / infinite / w = 0 / 1e30 vertices.
// Each probe states the GL behaviour it expects; writes outside the drawable are caught by the
// sanitizer builds (make test-sanitize). Usage: gl_limits; exit 0 when every probe passes.
// Registered by tests/robustness/CMakeLists.txt (label robustness).
#define GL_GLEXT_PROTOTYPES 1
#include <GL/osmesa.h>
#include <GL/gl.h>
#include <GL/glext.h>

#include <climits>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <string>
#include <vector>

namespace {

constexpr int kSide = 64;
std::vector<unsigned char> gBuffer(kSide * kSide * 4);
int gFailures = 0;

void check(bool ok, const char* probe, const std::string& what) {
  if (ok) return;
  std::fprintf(stderr, "gl_limits: %s: %s\n", probe, what.c_str());
  ++gFailures;
}

std::string hex(GLenum e) {
  char text[16];
  std::snprintf(text, sizeof text, "0x%04X", e);
  return text;
}

void expectError(const char* probe, GLenum want) {
  GLenum got = glGetError();
  check(got == want, probe, "glGetError " + hex(got) + ", expected " + hex(want));
  while (glGetError() != GL_NO_ERROR) {
  }
}

// Clears to black with a neutral state: orthographic [-1,1] projection, white colour.
void resetFrame() {
  glViewport(0, 0, kSide, kSide);
  glDisable(GL_SCISSOR_TEST);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glClearColor(0, 0, 0, 0);
  glClear(GL_COLOR_BUFFER_BIT);
  glColor4f(1, 1, 1, 1);
  glLineWidth(1);
  glPointSize(1);
}

// Pixels whose red channel is set, after glFinish.
int litPixels() {
  glFinish();
  int lit = 0;
  for (int i = 0; i < kSide * kSide; ++i) lit += gBuffer[size_t(i) * 4] != 0;
  return lit;
}

// Number of rows (or columns) containing at least one lit pixel.
int litRows(bool columns) {
  glFinish();
  int rows = 0;
  for (int a = 0; a < kSide; ++a) {
    bool any = false;
    for (int b = 0; b < kSide && !any; ++b) {
      int x = columns ? a : b, y = columns ? b : a;
      any = gBuffer[(size_t(y) * kSide + x) * 4] != 0;
    }
    rows += any;
  }
  return rows;
}

void probeHugeCounts() {
  resetFrame();
  const GLfloat triangle[9] = {-1, -1, 0, 1, -1, 0, 0, 1, 0};
  GLuint vbo = 0;
  glGenBuffers(1, &vbo);
  glBindBuffer(GL_ARRAY_BUFFER, vbo);
  glBufferData(GL_ARRAY_BUFFER, sizeof triangle, triangle, GL_STATIC_DRAW);
  glEnableClientState(GL_VERTEX_ARRAY);
  glVertexPointer(3, GL_FLOAT, 0, nullptr);
  // INT_MAX vertices would need tens of gigabytes of transformed vertices: OUT_OF_MEMORY, no draw.
  glDrawArrays(GL_TRIANGLES, 0, INT_MAX);
  expectError("glDrawArrays(INT_MAX) from a 3-vertex buffer", GL_OUT_OF_MEMORY);
  GLuint ibo = 0;
  const GLuint indices[3] = {0, 1, 2};
  glGenBuffers(1, &ibo);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, ibo);
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, sizeof indices, indices, GL_STATIC_DRAW);
  glDrawElements(GL_TRIANGLES, INT_MAX, GL_UNSIGNED_INT, nullptr);
  expectError("glDrawElements(INT_MAX) from a 3-index buffer", GL_OUT_OF_MEMORY);
  glDrawRangeElements(GL_TRIANGLES, 0, 2, INT_MAX, GL_UNSIGNED_INT, nullptr);
  expectError("glDrawRangeElements(INT_MAX) from a 3-index buffer", GL_OUT_OF_MEMORY);
  check(litPixels() == 0, "huge counts", "a failed draw drew something");
  // The context still draws afterwards.
  glDrawArrays(GL_TRIANGLES, 0, 3);
  expectError("glDrawArrays(3) after the huge ones", GL_NO_ERROR);
  check(litPixels() > kSide * kSide / 4, "huge counts", "the context no longer draws");
  // A buffer object larger than any address space the library accepts.
  glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(1) << 50, nullptr, GL_STATIC_DRAW);
  expectError("glBufferData(2^50 bytes)", GL_OUT_OF_MEMORY);
  glDisableClientState(GL_VERTEX_ARRAY);
  glBindBuffer(GL_ARRAY_BUFFER, 0);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, 0);
  glDeleteBuffers(1, &vbo);
  glDeleteBuffers(1, &ibo);
}

// Offsets and sizes whose sum wraps around a 64-bit integer (INT64_MAX + 16): every buffer command
// refuses them with INVALID_VALUE and touches no memory. (Mesa 22 crashes on glBufferSubData's.)
void probeWrappingBufferRanges() {
  GLuint buffers[2] = {0, 0};
  glGenBuffers(2, buffers);
  glBindBuffer(GL_COPY_READ_BUFFER, buffers[0]);
  glBindBuffer(GL_COPY_WRITE_BUFFER, buffers[1]);
  unsigned char bytes[64] = {0};
  glBufferData(GL_COPY_READ_BUFFER, 64, bytes, GL_DYNAMIC_DRAW);
  glBufferData(GL_COPY_WRITE_BUFFER, 64, bytes, GL_DYNAMIC_DRAW);
  expectError("glBufferData(64 bytes)", GL_NO_ERROR);
  const GLintptr huge = std::numeric_limits<GLintptr>::max();
  glBufferSubData(GL_COPY_READ_BUFFER, huge, 16, bytes);
  expectError("glBufferSubData at INT64_MAX", GL_INVALID_VALUE);
  glBufferSubData(GL_COPY_READ_BUFFER, 16, huge, bytes);
  expectError("glBufferSubData of INT64_MAX bytes", GL_INVALID_VALUE);
  glGetBufferSubData(GL_COPY_READ_BUFFER, huge, 16, bytes);
  expectError("glGetBufferSubData at INT64_MAX", GL_INVALID_VALUE);
  glCopyBufferSubData(GL_COPY_READ_BUFFER, GL_COPY_WRITE_BUFFER, huge, 0, 16);
  expectError("glCopyBufferSubData from INT64_MAX", GL_INVALID_VALUE);
  glCopyBufferSubData(GL_COPY_READ_BUFFER, GL_COPY_WRITE_BUFFER, 0, huge, 16);
  expectError("glCopyBufferSubData to INT64_MAX", GL_INVALID_VALUE);
  const bool mapped = glMapBufferRange(GL_COPY_READ_BUFFER, huge, 16, GL_MAP_READ_BIT) != nullptr;
  expectError("glMapBufferRange at INT64_MAX", GL_INVALID_VALUE);
  check(!mapped, "glMapBufferRange at INT64_MAX", "returned a pointer");
  glMapBufferRange(GL_COPY_READ_BUFFER, 0, 64, GL_MAP_WRITE_BIT | GL_MAP_FLUSH_EXPLICIT_BIT);
  glFlushMappedBufferRange(GL_COPY_READ_BUFFER, 16, huge);
  expectError("glFlushMappedBufferRange of INT64_MAX bytes", GL_INVALID_VALUE);
  glUnmapBuffer(GL_COPY_READ_BUFFER);
  glDeleteBuffers(2, buffers);
  expectError("after the wrapping ranges", GL_NO_ERROR);
}

void probeIndicesPastTheEnd() {
  // Vertex 0 is off-screen-free: a full-screen triangle (0, 1, 2) and vertex 0 at the centre
  // would be invisible; indices read past the end become 0 and make degenerate triangles.
  const GLfloat vertices[9] = {-1, -1, 0, 3, -1, 0, -1, 3, 0};
  const GLushort indices[3] = {0, 1, 2};
  GLuint buffers[2] = {0, 0};
  glGenBuffers(2, buffers);
  glBindBuffer(GL_ARRAY_BUFFER, buffers[0]);
  glBufferData(GL_ARRAY_BUFFER, sizeof vertices, vertices, GL_STATIC_DRAW);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, buffers[1]);
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, sizeof indices, indices, GL_STATIC_DRAW);
  glEnableClientState(GL_VERTEX_ARRAY);
  glVertexPointer(3, GL_FLOAT, 0, nullptr);

  resetFrame();
  glDrawElements(GL_TRIANGLES, 3, GL_UNSIGNED_SHORT, nullptr);
  expectError("glDrawElements within the buffer", GL_NO_ERROR);
  check(litPixels() == kSide * kSide, "glDrawElements within the buffer", "does not cover the viewport");

  // Indices 3..5 lie past the end of the 3-index buffer: they read as 0, triangle (0,0,0).
  resetFrame();
  glDrawElements(GL_TRIANGLES, 6, GL_UNSIGNED_SHORT, nullptr);
  expectError("glDrawElements reading 3 indices past the end", GL_NO_ERROR);
  check(litPixels() == kSide * kSide, "glDrawElements reading 3 indices past the end", "first triangle missing");
  resetFrame();
  glDrawRangeElements(GL_TRIANGLES, 0, 2, 6, GL_UNSIGNED_SHORT, nullptr);
  expectError("glDrawRangeElements reading 3 indices past the end", GL_NO_ERROR);
  check(litPixels() == kSide * kSide, "glDrawRangeElements reading 3 indices past the end", "first triangle missing");

  // An index offset far past the end: every index reads as 0, nothing is drawn.
  resetFrame();
  glDrawElements(GL_TRIANGLES, 300, GL_UNSIGNED_SHORT, reinterpret_cast<const GLvoid*>(size_t(1) << 40));
  expectError("glDrawElements at offset 2^40", GL_NO_ERROR);
  check(litPixels() == 0, "glDrawElements at offset 2^40", "drew from indices past the end");

  // Indices that name vertices past the end of the vertex buffer: those vertices read as zeros
  // (robust access may give w = 0 or 1), so triangle (0, 1, 1000) covers at most the lower half.
  const GLushort farIndices[3] = {0, 1, 1000};
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, sizeof farIndices, farIndices, GL_STATIC_DRAW);
  resetFrame();
  glDrawElements(GL_TRIANGLES, 3, GL_UNSIGNED_SHORT, nullptr);
  expectError("glDrawElements naming vertex 1000 of 3", GL_NO_ERROR);
  int lit = litPixels();
  check(lit <= kSide * kSide / 2, "glDrawElements naming vertex 1000 of 3",
        std::to_string(lit) + " pixels lit, expected the lower half at most");
  // A vertex pointer offset past the end: every vertex reads as 0 (degenerate, nothing drawn).
  glVertexPointer(3, GL_FLOAT, 0, reinterpret_cast<const GLvoid*>(size_t(1) << 40));
  resetFrame();
  glDrawArrays(GL_TRIANGLES, 0, 3);
  expectError("glDrawArrays at vertex offset 2^40", GL_NO_ERROR);
  check(litPixels() == 0, "glDrawArrays at vertex offset 2^40", "drew vertices from past the end");

  glDisableClientState(GL_VERTEX_ARRAY);
  glBindBuffer(GL_ARRAY_BUFFER, 0);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, 0);
  glDeleteBuffers(2, buffers);
}

void probeAbsurdTextures() {
  GLuint tex = 0;
  glGenTextures(1, &tex);
  glBindTexture(GL_TEXTURE_2D, tex);
  GLint maxSize = 0;
  glGetIntegerv(GL_MAX_TEXTURE_SIZE, &maxSize);
  // Section 3.8.1: a width or height above the maximum (or negative) is INVALID_VALUE.
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 1 << 20, 1 << 20, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
  expectError("glTexImage2D 2^20 x 2^20", GL_INVALID_VALUE);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, INT_MAX, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
  expectError("glTexImage2D INT_MAX x 1", GL_INVALID_VALUE);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, maxSize * 2, maxSize * 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
  expectError("glTexImage2D twice GL_MAX_TEXTURE_SIZE", GL_INVALID_VALUE);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, -1, 16, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
  expectError("glTexImage2D width -1", GL_INVALID_VALUE);
  glTexImage2D(GL_TEXTURE_2D, 40, GL_RGBA, 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
  expectError("glTexImage2D level 40", GL_INVALID_VALUE);
  glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, 4, 4, GL_RGBA, GL_UNSIGNED_BYTE, gBuffer.data());
  expectError("glTexSubImage2D into an undefined level", GL_INVALID_OPERATION);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 16, 16, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
  expectError("glTexImage2D 16 x 16", GL_NO_ERROR);
  // x + width overflows a signed int: still outside the level, INVALID_VALUE (section 3.8.2).
  glTexSubImage2D(GL_TEXTURE_2D, 0, INT_MAX - 1, INT_MAX - 1, 4, 4, GL_RGBA, GL_UNSIGNED_BYTE, gBuffer.data());
  expectError("glTexSubImage2D at INT_MAX - 1", GL_INVALID_VALUE);
  glCopyTexSubImage2D(GL_TEXTURE_2D, 0, INT_MAX - 1, 0, 0, 0, 4, 4);
  expectError("glCopyTexSubImage2D at INT_MAX - 1", GL_INVALID_VALUE);
  // A proxy above the maximum size is INVALID_VALUE too (as with Mesa) and leaves width 0.
  glTexImage2D(GL_PROXY_TEXTURE_2D, 0, GL_RGBA, 1 << 20, 1 << 20, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
  expectError("proxy 2^20 x 2^20", GL_INVALID_VALUE);
  GLint proxyWidth = -1;
  glGetTexLevelParameteriv(GL_PROXY_TEXTURE_2D, 0, GL_TEXTURE_WIDTH, &proxyWidth);
  check(proxyWidth == 0, "proxy 2^20 x 2^20", "GL_TEXTURE_WIDTH " + std::to_string(proxyWidth));
  GLint max3d = 0;
  glGetIntegerv(GL_MAX_3D_TEXTURE_SIZE, &max3d);
  glTexImage3D(GL_TEXTURE_3D, 0, GL_RGBA, max3d * 2, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
  expectError("glTexImage3D twice GL_MAX_3D_TEXTURE_SIZE", GL_INVALID_VALUE);
  glDeleteTextures(1, &tex);

  GLuint rb = 0;
  glGenRenderbuffersEXT(1, &rb);
  glBindRenderbufferEXT(GL_RENDERBUFFER_EXT, rb);
  GLint maxRb = 0;
  glGetIntegerv(GL_MAX_RENDERBUFFER_SIZE_EXT, &maxRb);
  glRenderbufferStorageEXT(GL_RENDERBUFFER_EXT, GL_RGBA8, maxRb + 1, 1);
  expectError("glRenderbufferStorageEXT wider than GL_MAX_RENDERBUFFER_SIZE", GL_INVALID_VALUE);
  glRenderbufferStorageEXT(GL_RENDERBUFFER_EXT, GL_RGBA8, INT_MAX, INT_MAX);
  expectError("glRenderbufferStorageEXT INT_MAX x INT_MAX", GL_INVALID_VALUE);
  glRenderbufferStorageEXT(GL_RENDERBUFFER_EXT, GL_DEPTH_COMPONENT24, -5, 8);
  expectError("glRenderbufferStorageEXT width -5", GL_INVALID_VALUE);
  glBindRenderbufferEXT(GL_RENDERBUFFER_EXT, 0);
  glDeleteRenderbuffersEXT(1, &rb);
}

void probeHugeLinesAndPoints() {
  GLfloat lineRange[2] = {0, 0}, pointRange[2] = {0, 0};
  glGetFloatv(GL_ALIASED_LINE_WIDTH_RANGE, lineRange);
  glGetFloatv(GL_ALIASED_POINT_SIZE_RANGE, pointRange);
  check(lineRange[1] >= 1 && lineRange[1] < 1e6f, "GL_ALIASED_LINE_WIDTH_RANGE", std::to_string(lineRange[1]));
  check(pointRange[1] >= 1 && pointRange[1] < 1e6f, "GL_ALIASED_POINT_SIZE_RANGE", std::to_string(pointRange[1]));
  // A horizontal line of width 1e6 is as wide as the largest supported width (section 3.4.2).
  resetFrame();
  glLineWidth(1e6f);
  expectError("glLineWidth(1e6)", GL_NO_ERROR);
  GLfloat width = 0;
  glGetFloatv(GL_LINE_WIDTH, &width);
  check(width == 1e6f, "glLineWidth(1e6)", "GL_LINE_WIDTH reads " + std::to_string(width) + ", not the value set");
  glBegin(GL_LINES);
  glVertex2f(-1, 0);
  glVertex2f(1, 0);
  glEnd();
  int rows = litRows(false);
  check(rows > 0 && rows <= int(std::ceil(lineRange[1])) + 1, "line of width 1e6",
        std::to_string(rows) + " rows lit, the widest line is " + std::to_string(lineRange[1]));
  resetFrame();
  glPointSize(1e6f);
  expectError("glPointSize(1e6)", GL_NO_ERROR);
  glBegin(GL_POINTS);
  glVertex2f(0, 0);
  glEnd();
  int columns = litRows(true);
  check(columns > 0 && columns <= int(std::ceil(pointRange[1])) + 1, "point of size 1e6",
        std::to_string(columns) + " columns lit, the largest point is " + std::to_string(pointRange[1]));
  glLineWidth(-1);
  expectError("glLineWidth(-1)", GL_INVALID_VALUE);
  glPointSize(0);
  expectError("glPointSize(0)", GL_INVALID_VALUE);
  glLineWidth(std::numeric_limits<float>::infinity());
  glPointSize(std::numeric_limits<float>::quiet_NaN());
  glBegin(GL_LINES);
  glVertex2f(-1, 0);
  glVertex2f(1, 0);
  glEnd();
  glBegin(GL_POINTS);
  glVertex2f(0, 0);
  glEnd();
  litPixels();
  while (glGetError() != GL_NO_ERROR) {
  }
}

void probeViewportsAndScissors() {
  GLint maxViewport[2] = {0, 0};
  glGetIntegerv(GL_MAX_VIEWPORT_DIMS, maxViewport);
  // Section 2.11.1: viewport width and height are clamped to GL_MAX_VIEWPORT_DIMS.
  resetFrame();
  glViewport(INT_MIN / 2, INT_MIN / 2, INT_MAX, INT_MAX);
  expectError("glViewport(INT_MIN / 2, INT_MAX)", GL_NO_ERROR);
  GLint viewport[4] = {0, 0, 0, 0};
  glGetIntegerv(GL_VIEWPORT, viewport);
  check(viewport[2] == maxViewport[0] && viewport[3] == maxViewport[1], "glViewport(INT_MAX)",
        "width/height " + std::to_string(viewport[2]) + "x" + std::to_string(viewport[3]) + ", not clamped");
  glRectf(-1, -1, 1, 1);
  litPixels();
  resetFrame();
  glViewport(kSide * 4, kSide * 4, kSide, kSide);
  glRectf(-1, -1, 1, 1);
  check(litPixels() == 0, "viewport entirely outside", "drew inside the framebuffer");
  resetFrame();
  glViewport(-kSide / 2, -kSide / 2, kSide, kSide);
  glRectf(-1, -1, 1, 1);
  check(litPixels() == kSide * kSide / 4, "viewport half outside", "expected one quarter of the pixels");
  glViewport(0, 0, -1, 4);
  expectError("glViewport width -1", GL_INVALID_VALUE);
  resetFrame();
  glEnable(GL_SCISSOR_TEST);
  glScissor(-1000, -1000, 500, 500);
  glRectf(-1, -1, 1, 1);
  glClearColor(1, 1, 1, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  check(litPixels() == 0, "scissor entirely outside", "drew or cleared inside the framebuffer");
  glScissor(kSide / 2, kSide / 2, INT_MAX, INT_MAX);
  glClear(GL_COLOR_BUFFER_BIT);
  check(litPixels() == kSide * kSide / 4, "scissor INT_MAX wide", "expected one quarter cleared");
  glScissor(0, 0, -1, 1);
  expectError("glScissor width -1", GL_INVALID_VALUE);
  glDisable(GL_SCISSOR_TEST);
}

void probeHostileVertices() {
  const float nan = std::numeric_limits<float>::quiet_NaN(), inf = std::numeric_limits<float>::infinity();
  resetFrame();
  glBegin(GL_TRIANGLES);
  glVertex4f(nan, 0, 0, 1);
  glVertex4f(1, 0, 0, 1);
  glVertex4f(0, 1, 0, 1);
  glVertex4f(-1, -1, 0, 0);  // w = 0 at a finite point
  glVertex4f(1, -1, 0, 0);
  glVertex4f(0, 1, 0, 0);
  glVertex4f(0, 0, 0, nan);
  glVertex4f(1, 0, 0, inf);
  glVertex4f(0, 1, 0, -inf);
  glEnd();
  expectError("NaN / w = 0 / infinite-w triangles", GL_NO_ERROR);
  check(litPixels() == 0, "NaN / w = 0 triangles", "drew something");
  resetFrame();
  glBegin(GL_TRIANGLES);
  glVertex3f(-1e30f, -1e30f, 0);
  glVertex3f(1e30f, -1e30f, 0);
  glVertex3f(0, 1e30f, 0);
  glEnd();
  check(litPixels() == kSide * kSide, "a triangle spanning 1e30", "does not cover the viewport");
  resetFrame();
  glBegin(GL_TRIANGLE_STRIP);
  glVertex3f(inf, 0, 0);
  glVertex3f(-inf, inf, 0);
  glVertex3f(0, -inf, 0);
  glVertex3f(0, 0, inf);
  glEnd();
  glBegin(GL_LINES);
  glVertex4f(0, 0, 0, 0);
  glVertex4f(1e30f, 1e30f, 0, 1e-30f);
  glEnd();
  glBegin(GL_POINTS);
  glVertex4f(1e30f, 0, 0, 1e-30f);
  glVertex4f(nan, nan, nan, nan);
  glEnd();
  litPixels();
  expectError("infinite strips, lines and points", GL_NO_ERROR);
}

}  // namespace

int main() {
  OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, nullptr);
  if (!ctx || !OSMesaMakeCurrent(ctx, gBuffer.data(), GL_UNSIGNED_BYTE, kSide, kSide)) {
    std::fprintf(stderr, "gl_limits: cannot create a context\n");
    return 1;
  }
  probeHugeCounts();
  probeIndicesPastTheEnd();
  probeWrappingBufferRanges();
  probeAbsurdTextures();
  probeHugeLinesAndPoints();
  probeViewportsAndScissors();
  probeHostileVertices();
  OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
  OSMesaDestroyContext(ctx);
  std::printf("gl_limits: %d failed checks\n", gFailures);
  return gFailures == 0 ? 0 : 1;
}
