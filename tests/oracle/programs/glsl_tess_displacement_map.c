/* glsl_tess_displacement_map.c - displacement mapping: a quad patch tessellated at level 16 by a
 * control shader whose levels depend on a uniform, the evaluation shader reading a height map
 * (a GL_LINEAR 32x32 luminance texture of smooth bumps, sampler2D with textureLod) to lift each
 * generated vertex and to light it from the map's central differences; the fragment shader
 * tints by a second texture unit (a checker, glActiveTexture) sampled at the evaluation shader's
 * coordinates. Samplers in the evaluation and fragment stages, set with glUniform1i. */
#include "glsl_stages_oracle.h"

static const char *kVertex =
    "#version 400\n"
    "in vec2 position;\n"
    "out vec2 vPosition;\n"
    "void main() { vPosition = position; gl_Position = vec4(position, 0.0, 1.0); }\n";

static const char *kControl =
    "#version 400\n"
    "layout(vertices = 4) out;\n"
    "in vec2 vPosition[];\n"
    "out vec2 cPosition[];\n"
    "uniform float level;\n"
    "void main() {\n"
    "  cPosition[gl_InvocationID] = vPosition[gl_InvocationID];\n"
    "  for (int i = 0; i < 4; ++i) gl_TessLevelOuter[i] = level;\n"
    "  gl_TessLevelInner[0] = level; gl_TessLevelInner[1] = level;\n"
    "}\n";

static const char *kEvaluation =
    "#version 400\n"
    "layout(quads, equal_spacing, ccw) in;\n"
    "in vec2 cPosition[];\n"
    "uniform sampler2D heights;\n"
    "uniform mat4 clipFromObject;\n"
    "out vec2 uv;\n"
    "out float light;\n"
    "void main() {\n"
    "  uv = gl_TessCoord.xy;\n"
    "  vec2 p = mix(mix(cPosition[0], cPosition[1], uv.x), mix(cPosition[3], cPosition[2], uv.x), uv.y);\n"
    "  float h = textureLod(heights, uv, 0.0).r;\n"
    "  float e = 1.0 / 32.0;\n"
    "  float dx = textureLod(heights, uv + vec2(e, 0.0), 0.0).r - textureLod(heights, uv - vec2(e, 0.0), 0.0).r;\n"
    "  float dy = textureLod(heights, uv + vec2(0.0, e), 0.0).r - textureLod(heights, uv - vec2(0.0, e), 0.0).r;\n"
    "  vec3 n = normalize(vec3(-dx * 2.5, -dy * 2.5, 1.0));\n"
    "  light = 0.35 + 0.65 * max(dot(n, normalize(vec3(-0.4, -0.5, 0.75))), 0.0);\n"
    "  gl_Position = clipFromObject * vec4(p, 0.45 * h, 1.0);\n"
    "}\n";

static const char *kFragment =
    "#version 400\n"
    "in vec2 uv;\n"
    "in float light;\n"
    "uniform sampler2D tint;\n"
    "out vec4 result;\n"
    "void main() { result = vec4(texture(tint, uv * 3.0).rgb * light, 1.0); }\n";

void draw(void)
{
    enum { kMap = 32 };
    static GLubyte heights[kMap][kMap];
    for (int y = 0; y < kMap; ++y)
        for (int x = 0; x < kMap; ++x) {
            const float u = (x + 0.5f) / kMap, v = (y + 0.5f) / kMap;
            const float bump = expf(-((u - 0.35f) * (u - 0.35f) + (v - 0.4f) * (v - 0.4f)) * 18.0f) +
                               0.7f * expf(-((u - 0.72f) * (u - 0.72f) + (v - 0.66f) * (v - 0.66f)) * 30.0f);
            heights[y][x] = (GLubyte)(255.0f * (bump > 1.0f ? 1.0f : bump));
        }
    GLuint textures[2];
    glGenTextures(2, textures);
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D, textures[0]);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_LUMINANCE, kMap, kMap, 0, GL_LUMINANCE, GL_UNSIGNED_BYTE, heights);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    glActiveTexture(GL_TEXTURE1);
    const GLubyte a[4] = {235, 200, 120, 255}, b[4] = {120, 170, 230, 255};
    glBindTexture(GL_TEXTURE_2D, textures[1]);
    oracleCheckerTexture2D(64, 4, a, b);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glActiveTexture(GL_TEXTURE0);

    glClearColor(0.05f, 0.05f, 0.08f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    GLuint p = glslStages("displacement", kVertex, kControl, kEvaluation, NULL, kFragment);
    GLfloat view[16];
    glslStagesView(view, 50.0f, 20.0f);
    glUniformMatrix4fv(glGetUniformLocation(p, "clipFromObject"), 1, GL_FALSE, view);
    glUniform1f(glGetUniformLocation(p, "level"), 16.0f);
    glUniform1i(glGetUniformLocation(p, "heights"), 0);
    glUniform1i(glGetUniformLocation(p, "tint"), 1);
    GLint count = 0;
    glGetProgramiv(p, GL_ACTIVE_UNIFORMS, &count);
    printf("active-uniforms %d\n", count);
    oracleReportError("setup");
    const GLfloat quad[4][2] = {{-1.03f, -0.97f}, {0.99f, -1.01f}, {1.01f, 0.97f}, {-0.97f, 1.03f}};
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, 0, quad);
    glPatchParameteri(GL_PATCH_VERTICES, 4);
    glDrawArrays(GL_PATCHES, 0, 4);
    oracleReportError("draw");
    glDisableVertexAttribArray(0);
    glUseProgram(0);
    glDeleteProgram(p);
    glDeleteTextures(2, textures);
}
