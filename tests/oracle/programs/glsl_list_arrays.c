/* glsl_list_arrays.c - generic vertex attributes in display lists (GL 2.1 section 5.4: arrays
 * are read when the list is compiled): glDrawArrays from generic array 0 (positions, client
 * memory) and a normalized GL_UNSIGNED_BYTE colour array in a buffer object; glDrawElements of
 * a fan; the arrays overwritten and disabled after compiling (the list keeps what it read);
 * glVertexAttrib* per vertex between glBegin and glEnd inside a list; the current generic value
 * a list leaves behind. */
#include "glsl_oracle.h"

static const char *kVertex =
    "#version 110\n"
    "attribute vec2 pos;\n"
    "attribute vec3 tint;\n"
    "uniform vec2 offset;\n"
    "varying vec3 c;\n"
    "void main() { c = tint; gl_Position = vec4(pos + offset, 0.0, 1.0); }\n";

static const char *kFragment =
    "#version 110\n"
    "varying vec3 c;\n"
    "void main() { gl_FragColor = vec4(c, 1.0); }\n";

static void bind(GLuint p)
{
    glBindAttribLocation(p, 0, "pos");
    glBindAttribLocation(p, 3, "tint");
}

void draw(void)
{
    static float pos[] = {-0.42f, -0.4f, 0.4f, -0.38f, 0.02f, 0.41f,
                          0.0f, 0.0f, 0.41f, 0.0f, 0.29f, 0.29f, 0.0f, 0.42f, -0.29f, 0.3f, -0.4f, 0.01f};
    static const GLubyte colors[] = {230, 40, 40, 40, 230, 40, 40, 40, 230,
                                     240, 240, 240, 200, 60, 60, 200, 200, 60, 60, 200, 60, 60, 200, 200, 60, 60, 200};
    static const GLushort fan[] = {3, 4, 5, 6, 7, 8};
    GLuint p = glslProgram("list arrays", kVertex, kFragment, bind);
    if (!p) return;
    GLint offset = glGetUniformLocation(p, "offset");
    glClearColor(0.1f, 0.1f, 0.12f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);

    GLuint vbo;
    glGenBuffers(1, &vbo);
    glBindBuffer(GL_ARRAY_BUFFER, vbo);
    glBufferData(GL_ARRAY_BUFFER, sizeof colors, colors, GL_STATIC_DRAW);
    glVertexAttribPointer(3, 3, GL_UNSIGNED_BYTE, GL_TRUE, 0, (const void *)0);
    glBindBuffer(GL_ARRAY_BUFFER, 0);
    glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, 0, pos);
    glEnableVertexAttribArray(0);
    glEnableVertexAttribArray(3);

    GLuint lists = glGenLists(3);
    glNewList(lists, GL_COMPILE);
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glEndList();
    glNewList(lists + 1, GL_COMPILE);
    glDrawElements(GL_TRIANGLE_FAN, 6, GL_UNSIGNED_SHORT, fan);
    glEndList();
    /* Changed and disabled after compiling: the lists keep the values they read. */
    for (int i = 0; i < 18; ++i) pos[i] *= 0.2f;
    glDisableVertexAttribArray(3);
    glVertexAttrib3f(3, 1.0f, 0.0f, 1.0f);

    glNewList(lists + 2, GL_COMPILE);
    glBegin(GL_TRIANGLES);
    glVertexAttrib3f(3, 0.9f, 0.6f, 0.1f); glVertexAttrib2f(0, -0.35f, -0.3f);
    glVertexAttrib3f(3, 0.1f, 0.6f, 0.9f); glVertexAttrib2f(0, 0.4f, -0.35f);
    glVertexAttrib3f(3, 0.6f, 0.9f, 0.1f); glVertexAttrib2f(0, 0.0f, 0.38f);
    glEnd();
    glVertexAttrib3f(3, 0.25f, 0.5f, 0.75f);
    glEndList();
    printf("compile error 0x%x\n", glGetError());

    glUniform2f(offset, -0.5f, 0.45f);
    glCallList(lists);
    glUniform2f(offset, 0.5f, 0.45f);
    glCallList(lists + 1);
    glUniform2f(offset, -0.5f, -0.5f);
    glCallList(lists + 2);
    GLfloat v[4];
    glGetVertexAttribfv(3, GL_CURRENT_VERTEX_ATTRIB, v);
    printf("current after list %d %d %d\n", (int)(v[0] * 4.0f + 0.5f), (int)(v[1] * 4.0f + 0.5f), (int)(v[2] * 4.0f + 0.5f));
    /* The current arrays (scaled, colour disabled) drawn directly, for contrast. */
    glUniform2f(offset, 0.5f, -0.5f);
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glDisableVertexAttribArray(0);
    glDeleteLists(lists, 3);
    glDeleteBuffers(1, &vbo);
}
