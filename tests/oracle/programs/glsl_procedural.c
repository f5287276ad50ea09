/* glsl_procedural.c - procedural textures with loops and branches: a Mandelbrot iteration
 * (for loop with break, iteration count as colour) on the left, bricks with mortar
 * (floor/fract/step, if/else) on the right, and a ring pattern with a while loop and a
 * user function between; every value from the interpolated texture coordinate. */
#include "glsl_oracle.h"

static const char *kVertex =
    "#version 110\n"
    "varying vec2 uv;\n"
    "void main() { uv = gl_MultiTexCoord0.st; gl_Position = gl_ModelViewProjectionMatrix * gl_Vertex; }\n";

static const char *kFragment =
    "#version 110\n"
    "varying vec2 uv;\n"
    "uniform int maxIterations;\n"
    "uniform vec3 brickColor;\n"
    "vec3 rings(vec2 p) {\n"
    "  float r = length(p - vec2(0.5));\n"
    "  int k = 0;\n"
    "  while (r > 0.08 && k < 6) { r -= 0.08; k++; }\n"
    "  return mod(float(k), 2.0) < 0.5 ? vec3(0.9, 0.85, 0.3) : vec3(0.2, 0.3, 0.6);\n"
    "}\n"
    "void main() {\n"
    "  if (uv.x < 0.4) {\n"
    "    vec2 c = vec2(uv.x / 0.4 * 2.6 - 2.0, uv.y * 2.4 - 1.2);\n"
    "    vec2 z = vec2(0.0);\n"
    "    int n = 0;\n"
    "    for (int i = 0; i < 64; i++) {\n"
    "      if (i >= maxIterations) break;\n"
    "      z = vec2(z.x * z.x - z.y * z.y, 2.0 * z.x * z.y) + c;\n"
    "      if (dot(z, z) > 4.0) break;\n"
    "      n++;\n"
    "    }\n"
    "    float t = float(n) / float(maxIterations);\n"
    "    gl_FragColor = n == maxIterations ? vec4(0.0, 0.0, 0.0, 1.0) : vec4(t, t * t, sqrt(t), 1.0);\n"
    "  } else if (uv.x < 0.6) {\n"
    "    gl_FragColor = vec4(rings(vec2((uv.x - 0.4) * 5.0, uv.y)), 1.0);\n"
    "  } else {\n"
    "    vec2 b = vec2((uv.x - 0.6) * 10.0, uv.y * 12.0);\n"
    "    if (fract(b.y * 0.5) > 0.5) b.x += 0.5;\n"
    "    vec2 f = fract(b);\n"
    "    float mortar = step(0.08, f.x) * step(0.12, f.y);\n"
    "    gl_FragColor = vec4(mix(vec3(0.75), brickColor * (0.8 + 0.2 * fract(floor(b.x) * 0.37)), mortar), 1.0);\n"
    "  }\n"
    "}\n";

void draw(void)
{
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0.0, 1.0, 0.0, 1.0, -1.0, 1.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    GLuint p = glslProgram("procedural", kVertex, kFragment, NULL);
    glUniform1i(glGetUniformLocation(p, "maxIterations"), 40);
    glUniform3f(glGetUniformLocation(p, "brickColor"), 0.7f, 0.25f, 0.15f);
    glBegin(GL_TRIANGLES);
    glTexCoord2f(0.0f, 0.0f); glVertex2f(0.0f, 0.0f);
    glTexCoord2f(1.0f, 0.0f); glVertex2f(1.0f, 0.0f);
    glTexCoord2f(1.0f, 1.0f); glVertex2f(1.0f, 1.0f);
    glTexCoord2f(0.0f, 0.0f); glVertex2f(0.0f, 0.0f);
    glTexCoord2f(1.0f, 1.0f); glVertex2f(1.0f, 1.0f);
    glTexCoord2f(0.0f, 1.0f); glVertex2f(0.0f, 1.0f);
    glEnd();
    glUseProgram(0);
    oracleReportError("after-draw");
}
