/* glsl_errors.c - GL 2.0 shader-object error semantics (GL 2.1 sections 2.15, 2.7, 6.1.14):
 * wrong object kinds and unknown names, attaching twice, detaching what is not attached,
 * uniforms of the wrong size or type, locations of other programs, count > 1 on a non-array,
 * sampler values out of range, generic attribute indices out of range, bad pointer arguments,
 * queries of unlinked programs, and the state that must stay unchanged. Prints one error code
 * per call; draws one quad with the program at the end. */
#include "glsl_oracle.h"

static const char *kVertex =
    "#version 110\n"
    "attribute vec4 position;\n"
    "uniform vec3 tint;\n"
    "uniform float weights[3];\n"
    "void main() { gl_FrontColor = vec4(tint * (weights[0] + weights[2]), 1.0); gl_Position = position; }\n";
static const char *kFragment =
    "#version 110\n"
    "uniform sampler2D tex;\n"
    "uniform int useTex;\n"
    "void main() { gl_FragColor = useTex == 1 ? texture2D(tex, vec2(0.5)) : gl_Color; }\n";

#define E(label) oracleReportError(label)

void draw(void)
{
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glCreateShader(GL_TEXTURE_2D);
    E("create-shader-bad-type");
    GLuint vs = glCreateShader(GL_VERTEX_SHADER), fs = glCreateShader(GL_FRAGMENT_SHADER);
    GLuint prog = glCreateProgram();
    E("create-ok");
    glShaderSource(prog, 1, &kVertex, NULL);
    E("source-on-program");
    glShaderSource(12345, 1, &kVertex, NULL);
    E("source-unknown-name");
    glShaderSource(vs, -1, &kVertex, NULL);
    E("source-negative-count");
    glShaderSource(vs, 1, &kVertex, NULL);
    glShaderSource(fs, 1, &kFragment, NULL);
    glCompileShader(prog);
    E("compile-program");
    glCompileShader(vs);
    glCompileShader(fs);
    E("compile-ok");
    glAttachShader(vs, prog);
    E("attach-swapped");
    glAttachShader(prog, vs);
    glAttachShader(prog, vs);
    E("attach-twice");
    glDetachShader(prog, fs);
    E("detach-not-attached");
    glAttachShader(prog, fs);
    GLint v = -7;
    glGetProgramiv(prog, GL_COMPILE_STATUS, &v);
    E("programiv-bad-pname");
    printf("programiv-unchanged %d\n", v);
    glGetShaderiv(vs, GL_LINK_STATUS, &v);
    E("shaderiv-bad-pname");
    glGetUniformLocation(prog, "tint");
    E("uniform-location-unlinked");
    glGetAttribLocation(prog, "position");
    E("attrib-location-unlinked");
    glUseProgram(prog);
    E("use-unlinked");
    glBindAttribLocation(prog, 16, "position");
    E("bind-attrib-index-too-big");
    glBindAttribLocation(prog, 1, "gl_Vertex");
    E("bind-attrib-gl-prefix");
    glBindAttribLocation(prog, 0, "position");
    glLinkProgram(prog);
    glGetProgramiv(prog, GL_LINK_STATUS, &v);
    printf("linked %d\n", v);
    E("link-ok");
    GLint tint = glGetUniformLocation(prog, "tint"), weights = glGetUniformLocation(prog, "weights");
    GLint weights2 = glGetUniformLocation(prog, "weights[2]"), tex = glGetUniformLocation(prog, "tex");
    GLint useTex = glGetUniformLocation(prog, "useTex");
    printf("locations-found %d %d %d %d %d missing %d gl %d\n", tint >= 0, weights >= 0, weights2 >= 0, tex >= 0,
           useTex >= 0, glGetUniformLocation(prog, "nothing"), glGetUniformLocation(prog, "gl_ModelViewMatrix"));
    glUniform3f(tint, 1.0f, 0.5f, 0.25f);
    E("uniform-no-program");
    glUseProgram(prog);
    E("use-ok");
    glUniform3f(tint, 1.0f, 0.5f, 0.25f);
    E("uniform3f-ok");
    glUniform4f(tint, 1.0f, 0.5f, 0.25f, 1.0f);
    E("uniform-wrong-size");
    glUniform3i(tint, 1, 2, 3);
    E("uniform-int-on-float");
    glUniform1f(useTex, 1.0f);
    E("uniform-float-on-int");
    glUniform1f(tex, 0.0f);
    E("uniform-float-on-sampler");
    glUniform1i(tex, 100000);
    E("sampler-out-of-range");
    const GLfloat three[3] = {0.25f, 0.5f, 0.75f};
    glUniform3fv(tint, 2, three);
    E("count-on-non-array");
    glUniform1fv(weights, 3, three);
    E("array-ok");
    glUniform1fv(weights, -1, three);
    E("negative-count");
    glUniform1f(9999, 1.0f);
    E("bad-location");
    glUniform1f(-1, 1.0f);
    E("location-minus-one");
    const GLfloat m[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
    glUniformMatrix4fv(tint, 1, GL_FALSE, m);
    E("matrix-on-vector");
    GLfloat got[3] = {-1.0f, -1.0f, -1.0f};
    glGetUniformfv(prog, weights2, got);
    printf("weights[2]*4 %d\n", (int)(got[0] * 4.0f + 0.5f));
    glGetUniformfv(prog, tint, got);
    printf("tint*4 %d %d %d\n", (int)(got[0] * 4.0f + 0.5f), (int)(got[1] * 4.0f + 0.5f), (int)(got[2] * 4.0f + 0.5f));
    glGetUniformfv(prog, 9999, got);
    E("get-uniform-bad-location");
    glVertexAttrib4f(16, 0, 0, 0, 1);
    E("attrib-index-too-big");
    glVertexAttribPointer(0, 5, GL_FLOAT, GL_FALSE, 0, NULL);
    E("pointer-bad-size");
    glVertexAttribPointer(0, 4, GL_FLOAT, GL_FALSE, -4, NULL);
    E("pointer-negative-stride");
    glVertexAttribPointer(0, 4, GL_TEXTURE_2D, GL_FALSE, 0, NULL);
    E("pointer-bad-type");
    glEnableVertexAttribArray(16);
    E("enable-array-too-big");
    glGetVertexAttribiv(1, GL_TEXTURE_2D, &v);
    E("get-attrib-bad-pname");
    glVertexAttrib3f(2, 0.5f, 0.25f, 0.125f);
    GLfloat cur[4] = {0, 0, 0, 0};
    glGetVertexAttribfv(2, GL_CURRENT_VERTEX_ATTRIB, cur);
    printf("current-attrib*8 %d %d %d %d\n", (int)(cur[0] * 8), (int)(cur[1] * 8), (int)(cur[2] * 8), (int)(cur[3] * 8));
    glGetVertexAttribfv(0, GL_CURRENT_VERTEX_ATTRIB, cur);
    E("current-attrib-zero");
    glDeleteShader(prog);
    E("delete-shader-on-program");
    glDeleteProgram(vs);
    E("delete-program-on-shader");
    printf("is %d %d %d %d\n", glIsShader(vs), glIsProgram(prog), glIsShader(prog), glIsProgram(vs));
    glDeleteShader(vs);
    glGetShaderiv(vs, GL_DELETE_STATUS, &v);
    printf("flagged-delete %d is-shader %d\n", v, glIsShader(vs));
    E("after-flag");
    GLint current = -1;
    glGetIntegerv(GL_CURRENT_PROGRAM, &current);
    printf("current-is-prog %d\n", current == (GLint)prog);
    glDeleteProgram(prog);
    printf("deleted-but-current is-program %d\n", glIsProgram(prog));
    glUniform1i(useTex, 0);
    E("uniform-on-deleted-current");
    glBegin(GL_TRIANGLES);
    glUseProgram(0);
    glEnd();
    E("use-in-begin-end");
    const GLfloat quad[4][2] = {{-0.8f, -0.8f}, {0.8f, -0.8f}, {-0.8f, 0.8f}, {0.8f, 0.8f}};
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, 0, quad);
    glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
    glDisableVertexAttribArray(0);
    E("draw");
    glUseProgram(0);
    printf("after-unuse is-program %d\n", glIsProgram(prog));
}
