// The full-screen GLSL fragment shaders of the glsl-* scenes (scene_glsl.cpp), shared with the
// GLSL-vs-C++ stage benchmark (bench/stages/glsl_twin_bench.cpp), which renders them beside C++
// twins written against glint's pipeline API. GLSL 1.10: uv is the only varying.
#pragma once

namespace bench {

inline constexpr const char* kFullscreenVertex = R"(#version 110
varying vec2 uv;
void main() { uv = gl_MultiTexCoord0.st; gl_Position = gl_Vertex; }
)";

inline constexpr const char* kPhongFragment = R"(#version 110
varying vec2 uv;
uniform vec3 lightPos[2];
uniform vec3 lightColor[2];
uniform float shininess;
void main() {
  vec2 cell = fract(uv * vec2(8.0, 4.5)) - 0.5;
  float r2 = dot(cell, cell);
  vec3 n = normalize(vec3(cell * 1.6 * step(r2, 0.2), 0.6));
  vec3 p = vec3(uv * 2.0 - 1.0, 0.0);
  vec3 v = vec3(0.0, 0.0, 1.0);
  vec3 color = vec3(0.05, 0.05, 0.08);
  for (int i = 0; i < 2; ++i) {
    vec3 l = normalize(lightPos[i] - p);
    float d = max(dot(n, l), 0.0);
    float s = pow(max(dot(reflect(-l, n), v), 0.0), shininess);
    color += lightColor[i] * (vec3(0.7, 0.45, 0.3) * d + vec3(0.6) * s);
  }
  gl_FragColor = vec4(color, 1.0);
}
)";

inline constexpr const char* kNoiseFragment = R"(#version 110
varying vec2 uv;
uniform float time;
float hash(vec3 p) { return fract(sin(dot(p, vec3(127.1, 311.7, 74.7))) * 43758.5453); }
float noise(vec3 p) {
  vec3 i = floor(p);
  vec3 f = fract(p);
  f = f * f * (3.0 - 2.0 * f);
  float a = mix(mix(hash(i), hash(i + vec3(1.0, 0.0, 0.0)), f.x), mix(hash(i + vec3(0.0, 1.0, 0.0)), hash(i + vec3(1.0, 1.0, 0.0)), f.x), f.y);
  float b = mix(mix(hash(i + vec3(0.0, 0.0, 1.0)), hash(i + vec3(1.0, 0.0, 1.0)), f.x), mix(hash(i + vec3(0.0, 1.0, 1.0)), hash(i + vec3(1.0)), f.x), f.y);
  return mix(a, b, f.z);
}
void main() {
  vec3 p = vec3(uv * vec2(6.0, 3.4), time);
  float sum = 0.0, amplitude = 0.5;
  for (int o = 0; o < 4; ++o) {
    sum += amplitude * noise(p);
    p *= 2.03;
    amplitude *= 0.5;
  }
  float marble = 0.5 + 0.5 * sin(uv.x * 20.0 + sum * 8.0);
  gl_FragColor = vec4(mix(vec3(0.15, 0.1, 0.25), vec3(0.95, 0.9, 0.8), marble), 1.0);
}
)";

inline constexpr const char* kTextureFragment = R"(#version 110
varying vec2 uv;
uniform sampler2D albedo;
uniform sampler2D detail;
void main() {
  vec4 offset = texture2D(detail, uv * 3.0);
  vec2 base = uv * 2.0 + (offset.rg - 0.5) * 0.05;
  vec4 sum = vec4(0.0);
  for (int i = 0; i < 6; ++i) sum += texture2D(albedo, base + vec2(float(i) * 0.0021, float(i) * 0.0013));
  vec4 d = texture2D(detail, uv * 7.0 + sum.rg * 0.01);
  gl_FragColor = sum / 6.0 * (0.6 + 0.8 * d);
}
)";

}  // namespace bench
