// Several OSMesa contexts on several threads render independently and correctly at the same time.
// Links the drop-in (libOSMesa.so.8, so LD_LIBRARY_PATH may point it at any OSMesa) and checks:
//   1. each of kSceneCount scenes rendered alone, on the main thread, in a fresh context, gives a
//      reference image;
//   2. `threads` threads then each create their own context(s) and buffers and render the scenes
//      in a rotating order `iterations` times, concurrently: every frame must be bit-identical to
//      its reference. Threads also resize their buffer (scenes have different sizes), destroy
//      and recreate their context, and one thread in two alternates two contexts of its own.
// Scenes create their objects (textures, buffer objects, display lists) in the context that draws
// them, so nothing is shared between threads (GL leaves cross-thread sharing to the application).
// Usage: gl_threads [threads] [iterations]; exit 0 when every frame matches, 1 otherwise.
// Registered by tests/robustness/CMakeLists.txt (label robustness; also run under ThreadSanitizer).
#define GL_GLEXT_PROTOTYPES 1
#include <GL/osmesa.h>
#include <GL/gl.h>
#include <GL/glext.h>

#include <atomic>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

namespace {

struct Image {
  int width = 0, height = 0;
  std::vector<unsigned char> rgba;
};

// Scene 0: smooth-shaded overlapping triangles with depth test in a perspective frustum.
void drawTriangles(int w, int h) {
  glViewport(0, 0, w, h);
  glClearColor(0.1f, 0.2f, 0.3f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glFrustum(-1, 1, -1, 1, 1, 10);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glTranslatef(0, 0, -3);
  glRotatef(30, 1, 1, 0);
  glShadeModel(GL_SMOOTH);
  glBegin(GL_TRIANGLES);
  for (int i = 0; i < 24; ++i) {
    float a = float(i) * 0.2618f;
    glColor3f(0.5f + 0.5f * std::cos(a), 0.5f + 0.5f * std::sin(a), float(i % 3) / 2.0f);
    glVertex3f(std::cos(a), std::sin(a), float(i % 5) * 0.2f - 0.4f);
    glColor3f(1, 1, 1);
    glVertex3f(0, 0, 0.8f);
    glColor3f(0, 0, float(i) / 24.0f);
    glVertex3f(std::cos(a + 0.5f), std::sin(a + 0.5f), -0.5f);
  }
  glEnd();
}

// Scene 1: a mipmapped checker texture on a tilted quad, with fog and blending over a gradient.
void drawTextured(int w, int h) {
  glViewport(0, 0, w, h);
  glClearColor(0.9f, 0.9f, 0.8f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  GLuint tex = 0;
  glGenTextures(1, &tex);
  glBindTexture(GL_TEXTURE_2D, tex);
  for (int level = 0, size = 32; size >= 1; ++level, size /= 2) {
    std::vector<unsigned char> texels(size_t(size) * size * 4);
    for (int y = 0; y < size; ++y)
      for (int x = 0; x < size; ++x) {
        unsigned char* t = &texels[(size_t(y) * size + x) * 4];
        bool on = ((x * 8 / size) + (y * 8 / size)) % 2 == 0 || size < 8;
        t[0] = on ? 255 : 20;
        t[1] = on ? (unsigned char)(level * 40) : 120;
        t[2] = on ? 30 : 220;
        t[3] = 200;
      }
    glTexImage2D(GL_TEXTURE_2D, level, GL_RGBA, size, size, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels.data());
  }
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glFrustum(-0.5, 0.5, -0.5, 0.5, 1, 20);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glBegin(GL_QUADS);
  glColor3f(0.2f, 0.8f, 0.2f);
  glVertex3f(-5, -5, -2);
  glVertex3f(5, -5, -2);
  glColor3f(0.8f, 0.2f, 0.8f);
  glVertex3f(5, 5, -2);
  glVertex3f(-5, 5, -2);
  glEnd();
  glEnable(GL_TEXTURE_2D);
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  glEnable(GL_FOG);
  glFogi(GL_FOG_MODE, GL_LINEAR);
  glFogf(GL_FOG_START, 1.0f);
  glFogf(GL_FOG_END, 15.0f);
  const GLfloat fogColor[4] = {0.5f, 0.5f, 0.6f, 1.0f};
  glFogfv(GL_FOG_COLOR, fogColor);
  glRotatef(-70, 1, 0, 0);
  glColor3f(1, 1, 1);
  glBegin(GL_QUADS);
  glTexCoord2f(0, 0);
  glVertex3f(-2, -1.5f, 0);
  glTexCoord2f(8, 0);
  glVertex3f(2, -1.5f, 0);
  glTexCoord2f(8, 8);
  glVertex3f(2, -15, 0);
  glTexCoord2f(0, 8);
  glVertex3f(-2, -15, 0);
  glEnd();
  glDeleteTextures(1, &tex);
}

// Scene 2: a lit sphere from a buffer object drawn with glDrawElements, inside a display list.
void drawLitSphere(int w, int h) {
  glViewport(0, 0, w, h);
  glClearColor(0, 0, 0, 0);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  constexpr int kSlices = 24, kStacks = 16;
  std::vector<GLfloat> vertices;
  for (int j = 0; j <= kStacks; ++j)
    for (int i = 0; i <= kSlices; ++i) {
      float phi = float(j) / kStacks * 3.14159265f, theta = float(i) / kSlices * 6.2831853f;
      float x = std::sin(phi) * std::cos(theta), y = std::cos(phi), z = std::sin(phi) * std::sin(theta);
      vertices.insert(vertices.end(), {x, y, z, x, y, z});  // position, normal
    }
  std::vector<GLushort> indices;
  for (int j = 0; j < kStacks; ++j)
    for (int i = 0; i < kSlices; ++i) {
      GLushort a = GLushort(j * (kSlices + 1) + i), b = GLushort(a + kSlices + 1);
      indices.insert(indices.end(), {a, b, GLushort(a + 1), GLushort(a + 1), b, GLushort(b + 1)});
    }
  GLuint buffers[2] = {0, 0};
  glGenBuffers(2, buffers);
  glBindBuffer(GL_ARRAY_BUFFER, buffers[0]);
  glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(vertices.size() * sizeof(GLfloat)), vertices.data(), GL_STATIC_DRAW);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, buffers[1]);
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, GLsizeiptr(indices.size() * sizeof(GLushort)), indices.data(),
               GL_STATIC_DRAW);
  glEnableClientState(GL_VERTEX_ARRAY);
  glEnableClientState(GL_NORMAL_ARRAY);
  glVertexPointer(3, GL_FLOAT, 6 * sizeof(GLfloat), nullptr);
  glNormalPointer(GL_FLOAT, 6 * sizeof(GLfloat), reinterpret_cast<const GLvoid*>(3 * sizeof(GLfloat)));
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  const GLfloat lightPosition[4] = {1, 1, 2, 0};
  const GLfloat diffuse[4] = {0.9f, 0.5f, 0.2f, 1};
  const GLfloat specular[4] = {1, 1, 1, 1};
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(-1.5, 1.5, -1.5, 1.5, -3, 3);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glLightfv(GL_LIGHT0, GL_POSITION, lightPosition);
  glMaterialfv(GL_FRONT, GL_DIFFUSE, diffuse);
  glMaterialfv(GL_FRONT, GL_SPECULAR, specular);
  glMaterialf(GL_FRONT, GL_SHININESS, 40);
  GLuint list = glGenLists(1);
  glNewList(list, GL_COMPILE);
  glDrawElements(GL_TRIANGLES, GLsizei(indices.size()), GL_UNSIGNED_SHORT, nullptr);
  glEndList();
  glRotatef(20, 1, 0, 0);
  glCallList(list);
  glTranslatef(0.9f, -0.6f, 0.5f);
  glScalef(0.4f, 0.4f, 0.4f);
  glEnable(GL_NORMALIZE);
  glCallList(list);
  glDeleteLists(list, 1);
  glDisableClientState(GL_VERTEX_ARRAY);
  glDisableClientState(GL_NORMAL_ARRAY);
  glBindBuffer(GL_ARRAY_BUFFER, 0);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, 0);
  glDeleteBuffers(2, buffers);
}

// Scene 3: wide stippled lines, big points, a stencil mask and the alpha test.
void drawLinesPointsStencil(int w, int h) {
  glViewport(0, 0, w, h);
  glClearColor(0.3f, 0.3f, 0.3f, 1);
  glClearStencil(0);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(0, w, 0, h, -1, 1);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glEnable(GL_STENCIL_TEST);
  glStencilFunc(GL_ALWAYS, 1, 0xff);
  glStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE);
  glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
  glBegin(GL_TRIANGLES);
  glVertex2f(0, 0);
  glVertex2f(float(w), 0);
  glVertex2f(float(w) * 0.5f, float(h));
  glEnd();
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  glStencilFunc(GL_EQUAL, 1, 0xff);
  glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
  glEnable(GL_LINE_STIPPLE);
  glLineStipple(2, 0x33ff);
  glLineWidth(3);
  glBegin(GL_LINES);
  for (int i = 0; i < 16; ++i) {
    glColor3f(float(i) / 16, 1 - float(i) / 16, 0.5f);
    glVertex2f(0, float(i * h) / 16);
    glVertex2f(float(w), float(h - i * h / 16));
  }
  glEnd();
  glDisable(GL_LINE_STIPPLE);
  glEnable(GL_ALPHA_TEST);
  glAlphaFunc(GL_GREATER, 0.5f);
  glPointSize(5);
  glBegin(GL_POINTS);
  for (int i = 0; i < 64; ++i) {
    glColor4f(1, float(i % 8) / 8, 0, float(i % 4) / 3);
    glVertex2f(float((i * 37) % w), float((i * 23) % h));
  }
  glEnd();
  glDisable(GL_ALPHA_TEST);
  glDisable(GL_STENCIL_TEST);
}

struct Scene {
  const char* name;
  int width, height;
  void (*draw)(int, int);
};
constexpr Scene kScenes[] = {
    {"triangles", 96, 64, drawTriangles},
    {"textured", 128, 128, drawTextured},
    {"lit_sphere", 200, 150, drawLitSphere},
    {"lines_points_stencil", 64, 200, drawLinesPointsStencil},
};
constexpr int kSceneCount = int(sizeof(kScenes) / sizeof(kScenes[0]));

OSMesaContext createContext() { return OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, nullptr); }

// Renders scene `s` into `buffer` with `ctx` current (resetting the state the scenes change by
// pushing and popping every attribute), and returns the pixels.
bool renderScene(OSMesaContext ctx, std::vector<unsigned char>& buffer, int s, Image& out, std::string& why) {
  const Scene& scene = kScenes[s];
  // The buffer a context is bound to must stay valid while bound: release before reallocating.
  OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
  buffer.assign(size_t(scene.width) * scene.height * 4, 0xcd);
  if (!OSMesaMakeCurrent(ctx, buffer.data(), GL_UNSIGNED_BYTE, scene.width, scene.height)) {
    why = "OSMesaMakeCurrent failed";
    return false;
  }
  glPushAttrib(GL_ALL_ATTRIB_BITS);
  glMatrixMode(GL_PROJECTION);
  glPushMatrix();
  glMatrixMode(GL_MODELVIEW);
  glPushMatrix();
  scene.draw(scene.width, scene.height);
  glMatrixMode(GL_PROJECTION);
  glPopMatrix();
  glMatrixMode(GL_MODELVIEW);
  glPopMatrix();
  glPopAttrib();
  glFinish();
  if (GLenum e = glGetError(); e != GL_NO_ERROR) {
    why = "glGetError " + std::to_string(e);
    return false;
  }
  out.width = scene.width;
  out.height = scene.height;
  out.rgba = buffer;
  return true;
}

std::mutex gReportMutex;
std::atomic<int> gFailures{0};

void report(int thread, int iteration, const char* scene, const std::string& what) {
  std::lock_guard<std::mutex> lock(gReportMutex);
  std::fprintf(stderr, "gl_threads: thread %d iteration %d scene %s: %s\n", thread, iteration, scene, what.c_str());
  gFailures.fetch_add(1);
}

std::string firstDifference(const Image& got, const Image& want) {
  if (got.width != want.width || got.height != want.height) return "size differs";
  for (size_t i = 0; i < got.rgba.size(); ++i)
    if (got.rgba[i] != want.rgba[i]) {
      size_t pixel = i / 4;
      return "differs from the scene rendered alone at pixel (" + std::to_string(pixel % size_t(want.width)) + ", " +
             std::to_string(pixel / size_t(want.width)) + ") channel " + std::to_string(i % 4) + ": " +
             std::to_string(got.rgba[i]) + " vs " + std::to_string(want.rgba[i]);
    }
  return "";
}

void worker(int t, int iterations, const std::vector<Image>& references) {
  // Odd threads alternate two contexts of their own on the same thread.
  OSMesaContext contexts[2] = {createContext(), (t % 2) ? createContext() : nullptr};
  std::vector<unsigned char> buffers[2];
  if (!contexts[0] || ((t % 2) && !contexts[1])) {
    report(t, -1, "-", "OSMesaCreateContextExt failed");
    return;
  }
  for (int i = 0; i < iterations; ++i) {
    int s = (t + i) % kSceneCount;
    int which = (t % 2) ? i % 2 : 0;
    // Every seventh frame starts from a brand-new context.
    if (i % 7 == 6) {
      OSMesaDestroyContext(contexts[which]);
      contexts[which] = createContext();
      if (!contexts[which]) {
        report(t, i, kScenes[s].name, "OSMesaCreateContextExt failed");
        break;
      }
    }
    Image got;
    std::string why;
    if (!renderScene(contexts[which], buffers[which], s, got, why)) {
      report(t, i, kScenes[s].name, why);
      continue;
    }
    if (std::string diff = firstDifference(got, references[size_t(s)]); !diff.empty()) report(t, i, kScenes[s].name, diff);
  }
  OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
  for (OSMesaContext c : contexts)
    if (c) OSMesaDestroyContext(c);
}

}  // namespace

int main(int argc, char** argv) {
  int threads = argc > 1 ? std::atoi(argv[1]) : 4;
  int iterations = argc > 2 ? std::atoi(argv[2]) : 24;
  if (threads < 1 || iterations < 1) {
    std::fprintf(stderr, "usage: gl_threads [threads >= 1] [iterations >= 1]\n");
    return 2;
  }
  std::vector<Image> references(kSceneCount);
  for (int s = 0; s < kSceneCount; ++s) {
    OSMesaContext ctx = createContext();
    std::vector<unsigned char> buffer;
    std::string why;
    if (!ctx || !renderScene(ctx, buffer, s, references[size_t(s)], why)) {
      std::fprintf(stderr, "gl_threads: reference %s: %s\n", kScenes[s].name, ctx ? why.c_str() : "no context");
      return 1;
    }
    OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
    OSMesaDestroyContext(ctx);
    // A reference that is one flat colour would make the comparison meaningless.
    const auto& px = references[size_t(s)].rgba;
    bool flat = true;
    for (size_t i = 4; i < px.size() && flat; ++i) flat = px[i] == px[i % 4];
    if (flat) {
      std::fprintf(stderr, "gl_threads: reference %s is a single colour\n", kScenes[s].name);
      return 1;
    }
  }
  std::vector<std::thread> pool;
  for (int t = 0; t < threads; ++t) pool.emplace_back(worker, t, iterations, std::cref(references));
  for (auto& th : pool) th.join();
  int failures = gFailures.load();
  std::printf("gl_threads: %d threads x %d frames, %d mismatching or failed frames\n", threads, iterations, failures);
  return failures == 0 ? 0 : 1;
}
