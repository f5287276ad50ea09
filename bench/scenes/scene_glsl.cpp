// glsl-*: GLSL programs through the GL 2.0 shader entry points (both libraries compile the same
// source). Three full-screen fragment-shader passes and one vertex-heavy mesh:
//   glsl-phong    per-pixel Phong of a bumped surface, 2 lights, normal from the shader (2 passes)
//   glsl-noise    3D value noise, 4 octaves of fBm with loops, marble colouring (1 pass)
//   glsl-texture  8 bilinear lookups per pixel from two textures, dependent offsets (2 passes)
//   glsl-vertex   a 512x512 grid (524288 triangles) displaced by waves in the vertex shader, with
//                 per-vertex lighting; tiny fragment shader
// Work unit: shaded pixels (Mpix/s) for the fragment scenes, triangles for the vertex scene.
#include <cstdio>
#include <vector>

#include "glsl_shaders.h"
#include "scene_util.h"

namespace bench {
namespace {

GLuint compileProgram(const char* vertex, const char* fragment) {
  GLuint program = glCreateProgram();
  for (auto [type, source] : {std::pair{GLenum(GL_VERTEX_SHADER), vertex}, std::pair{GLenum(GL_FRAGMENT_SHADER), fragment}}) {
    GLuint shader = glCreateShader(type);
    glShaderSource(shader, 1, &source, nullptr);
    glCompileShader(shader);
    GLint ok = 0;
    glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
    if (!ok) {
      char log[4096];
      glGetShaderInfoLog(shader, sizeof log, nullptr, log);
      std::fprintf(stderr, "glsl scene: compile failed: %s\n", log);
    }
    glAttachShader(program, shader);
    glDeleteShader(shader);
  }
  glLinkProgram(program);
  GLint linked = 0;
  glGetProgramiv(program, GL_LINK_STATUS, &linked);
  if (!linked) {
    char log[4096];
    glGetProgramInfoLog(program, sizeof log, nullptr, log);
    std::fprintf(stderr, "glsl scene: link failed: %s\n", log);
  }
  return program;
}

constexpr const char* kWaveVertex = R"(#version 110
uniform float time;
varying vec3 shade;
void main() {
  vec4 p = gl_Vertex;
  float w1 = sin(p.x * 9.0 + time) * 0.04, w2 = cos(p.y * 7.0 + time * 1.3) * 0.04;
  p.z = w1 + w2;
  vec3 n = normalize(vec3(-cos(p.x * 9.0 + time) * 0.36, sin(p.y * 7.0 + time * 1.3) * 0.28, 1.0));
  vec3 eyeN = normalize(gl_NormalMatrix * n);
  vec3 l = normalize(vec3(0.4, 0.6, 1.0));
  float d = max(dot(eyeN, l), 0.0);
  float s = pow(max(dot(reflect(-l, eyeN), vec3(0.0, 0.0, 1.0)), 0.0), 16.0);
  shade = vec3(0.1, 0.15, 0.3) + vec3(0.2, 0.5, 0.8) * d + vec3(0.5) * s;
  gl_Position = gl_ModelViewProjectionMatrix * p;
}
)";

constexpr const char* kWaveFragment = R"(#version 110
varying vec3 shade;
void main() { gl_FragColor = vec4(shade, 1.0); }
)";

enum class Kind { Phong, Noise, Texture };

class FullscreenScene final : public Scene {
 public:
  explicit FullscreenScene(Kind kind) : kind_(kind) {}
  ~FullscreenScene() override {
    glUseProgram(0);
    if (program_) glDeleteProgram(program_);
    if (textures_[0]) glDeleteTextures(2, textures_);
  }

  void setup(int width, int height) override {
    pixels_ = double(width) * height;
    glViewport(0, 0, width, height);
    glDisable(GL_DEPTH_TEST);
    const char* fragment = kind_ == Kind::Phong ? kPhongFragment : kind_ == Kind::Noise ? kNoiseFragment : kTextureFragment;
    program_ = compileProgram(kFullscreenVertex, fragment);
    glUseProgram(program_);
    if (kind_ == Kind::Phong) {
      const GLfloat positions[6] = {-0.6f, 0.7f, 1.2f, 0.8f, -0.3f, 0.9f};
      const GLfloat colors[6] = {1.0f, 0.9f, 0.8f, 0.4f, 0.5f, 0.9f};
      glUniform3fv(glGetUniformLocation(program_, "lightPos"), 2, positions);
      glUniform3fv(glGetUniformLocation(program_, "lightColor"), 2, colors);
      glUniform1f(glGetUniformLocation(program_, "shininess"), 24.0f);
    }
    if (kind_ == Kind::Texture) {
      glActiveTexture(GL_TEXTURE0);
      textures_[0] = createTexture(makeCheckerImage(512, 16, 5), true, GL_LINEAR_MIPMAP_LINEAR, GL_LINEAR, GL_REPEAT);
      glActiveTexture(GL_TEXTURE1);
      textures_[1] = createTexture(makeCheckerImage(256, 8, 9), true, GL_LINEAR_MIPMAP_LINEAR, GL_LINEAR, GL_REPEAT);
      glActiveTexture(GL_TEXTURE0);
      glDisable(GL_TEXTURE_2D);
      glUniform1i(glGetUniformLocation(program_, "albedo"), 0);
      glUniform1i(glGetUniformLocation(program_, "detail"), 1);
    }
  }

  void drawFrame(int frameIndex) override {
    glClear(GL_COLOR_BUFFER_BIT);
    if (kind_ == Kind::Noise) glUniform1f(glGetUniformLocation(program_, "time"), 0.05f * float(frameIndex % 100));
    for (int pass = 0; pass < passes(); ++pass) {
      const float shift = 0.013f * float(pass);
      glBegin(GL_TRIANGLE_STRIP);
      glTexCoord2f(shift, 0.0f);
      glVertex2f(-1.0f, -1.0f);
      glTexCoord2f(1.0f + shift, 0.0f);
      glVertex2f(1.0f, -1.0f);
      glTexCoord2f(shift, 1.0f);
      glVertex2f(-1.0f, 1.0f);
      glTexCoord2f(1.0f + shift, 1.0f);
      glVertex2f(1.0f, 1.0f);
      glEnd();
    }
  }

  FrameWork work() const override { return {pixels_ * passes(), "Mpix/s", 0.0}; }

 private:
  int passes() const { return kind_ == Kind::Noise ? 1 : 2; }
  Kind kind_;
  GLuint program_ = 0;
  GLuint textures_[2] = {0, 0};
  double pixels_ = 0.0;
};

constexpr int kGrid = 512;

class WaveScene final : public Scene {
 public:
  ~WaveScene() override {
    glUseProgram(0);
    if (program_) glDeleteProgram(program_);
    if (buffers_[0]) glDeleteBuffers(2, buffers_);
  }

  void setup(int width, int height) override {
    glViewport(0, 0, width, height);
    glEnable(GL_DEPTH_TEST);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-0.08 * width / height, 0.08 * width / height, -0.08, 0.08, 0.1, 10.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(0.0f, 0.0f, -1.6f);
    glRotatef(-55.0f, 1.0f, 0.0f, 0.0f);
    std::vector<GLfloat> vertices;
    vertices.reserve(size_t(kGrid + 1) * (kGrid + 1) * 2);
    for (int j = 0; j <= kGrid; ++j)
      for (int i = 0; i <= kGrid; ++i) {
        vertices.push_back(-1.0f + 2.0f * float(i) / kGrid);
        vertices.push_back(-1.0f + 2.0f * float(j) / kGrid);
      }
    std::vector<GLuint> indices;
    indices.reserve(size_t(kGrid) * kGrid * 6);
    for (int j = 0; j < kGrid; ++j)
      for (int i = 0; i < kGrid; ++i) {
        const GLuint a = GLuint(j * (kGrid + 1) + i), b = a + 1, c = a + kGrid + 1, d = c + 1;
        indices.insert(indices.end(), {a, b, d, a, d, c});
      }
    indexCount_ = GLsizei(indices.size());
    glGenBuffers(2, buffers_);
    glBindBuffer(GL_ARRAY_BUFFER, buffers_[0]);
    glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(vertices.size() * sizeof(GLfloat)), vertices.data(), GL_STATIC_DRAW);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, buffers_[1]);
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, GLsizeiptr(indices.size() * sizeof(GLuint)), indices.data(), GL_STATIC_DRAW);
    glEnableClientState(GL_VERTEX_ARRAY);
    glVertexPointer(2, GL_FLOAT, 0, nullptr);
    program_ = compileProgram(kWaveVertex, kWaveFragment);
    glUseProgram(program_);
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
  }

  void drawFrame(int frameIndex) override {
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glUniform1f(glGetUniformLocation(program_, "time"), 0.1f * float(frameIndex % 64));
    glDrawElements(GL_TRIANGLES, indexCount_, GL_UNSIGNED_INT, nullptr);
  }

  FrameWork work() const override { return {double(indexCount_) / 3.0, "Mtris/s", 0.0}; }

 private:
  GLuint program_ = 0;
  GLuint buffers_[2] = {0, 0};
  GLsizei indexCount_ = 0;
};

}  // namespace

std::unique_ptr<Scene> makeGlslPhongScene() { return std::make_unique<FullscreenScene>(Kind::Phong); }
std::unique_ptr<Scene> makeGlslNoiseScene() { return std::make_unique<FullscreenScene>(Kind::Noise); }
std::unique_ptr<Scene> makeGlslTextureScene() { return std::make_unique<FullscreenScene>(Kind::Texture); }
std::unique_ptr<Scene> makeGlslVertexScene() { return std::make_unique<WaveScene>(); }

}  // namespace bench
