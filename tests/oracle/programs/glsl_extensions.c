/* glsl_extensions.c - what the compatibility context announces for its shader stages, and that
 * the announcement holds: GL_EXTENSIONS names GL_ARB_tessellation_shader (and the other shader
 * extensions below) on both libraries, glGetStringi lists the same names as GL_EXTENSIONS, and a
 * GLSL 1.50 tessellation pair enabled with "#extension GL_ARB_tessellation_shader : require"
 * compiles, links and draws a displaced triangle patch; a #version 130 vertex shader with
 * "#extension GL_ARB_explicit_attrib_location" gets its layout(location) (a triangle whose
 * vertices are emitted by glVertexAttrib(0) after setting attribute 5).
 * GL_ARB_geometry_shader4 (its own API, glProgramParameteriARB) is absent from both. */
#include "glsl_oracle.h"

typedef const GLubyte *(APIENTRY *GetStringiFn)(GLenum, GLuint);
typedef void (APIENTRY *PatchParameteriFn)(GLenum, GLint);

static int announced(const char *name)
{
    const char *all = (const char *)glGetString(GL_EXTENSIONS);
    size_t n = strlen(name);
    for (const char *p = all; p && (p = strstr(p, name)) != NULL; p += n)
        if ((p == all || p[-1] == ' ') && (p[n] == ' ' || p[n] == '\0')) return 1;
    return 0;
}

static const char *kVertex =
    "#version 150\n"
    "in vec4 position;\n"
    "void main() { gl_Position = position; }\n";

static const char *kControl =
    "#version 150\n"
    "#extension GL_ARB_tessellation_shader : require\n"
    "layout(vertices = 3) out;\n"
    "void main() {\n"
    "  gl_out[gl_InvocationID].gl_Position = gl_in[gl_InvocationID].gl_Position;\n"
    "  gl_TessLevelOuter[0] = 6.0; gl_TessLevelOuter[1] = 6.0; gl_TessLevelOuter[2] = 6.0;\n"
    "  gl_TessLevelInner[0] = 6.0;\n"
    "}\n";

static const char *kEvaluation =
    "#version 150\n"
    "#extension GL_ARB_tessellation_shader : require\n"
    "layout(triangles, equal_spacing, ccw) in;\n"
    "out vec3 weights;\n"
    "void main() {\n"
    "  vec3 b = gl_TessCoord;\n"
    "  vec4 p = b.x * gl_in[0].gl_Position + b.y * gl_in[1].gl_Position + b.z * gl_in[2].gl_Position;\n"
    "  float bulge = 0.5 * b.x * b.y * b.z * 27.0 * 0.15;\n"
    "  gl_Position = vec4(p.xy * (1.0 + bulge), p.z, p.w);\n"
    "  weights = b;\n"
    "}\n";

static const char *kFragment =
    "#version 150\n"
    "in vec3 weights;\n"
    "out vec4 color;\n"
    "void main() { color = vec4(0.2 + 0.8 * weights, 1.0); }\n";

static const char *kLocationVertex =
    "#version 130\n"
    "#extension GL_ARB_explicit_attrib_location : require\n"
    "layout(location = 5) in vec4 corner;\n"
    "void main() { gl_Position = corner; gl_FrontColor = vec4(0.9, 0.8, 0.2, 1.0); }\n";

void draw(void)
{
    static const char *names[] = {"GL_ARB_shader_objects", "GL_ARB_vertex_shader", "GL_ARB_fragment_shader",
                                  "GL_ARB_shading_language_100", "GL_ARB_draw_buffers", "GL_ARB_tessellation_shader",
                                  "GL_ARB_vertex_array_object", "GL_ARB_explicit_attrib_location",
                                  "GL_ARB_geometry_shader4", "GL_EXT_geometry_shader4"};
    for (unsigned i = 0; i < sizeof names / sizeof *names; ++i) printf("%s %d\n", names[i], announced(names[i]));

    GetStringiFn getStringi = (GetStringiFn)oracleProc("glGetStringi");
    GLint count = 0, listed = 0;
    glGetIntegerv(GL_NUM_EXTENSIONS, &count);
    for (GLint i = 0; i < count; ++i) listed += announced((const char *)getStringi(GL_EXTENSIONS, (GLuint)i));
    const char *all = (const char *)glGetString(GL_EXTENSIONS);
    GLint words = 0;
    for (const char *p = all; *p; ++p)
        if (*p != ' ' && (p == all || p[-1] == ' ')) ++words;
    printf("stringi matches string %d\n", count > 0 && listed == count && words == count);

    glClearColor(0.1f, 0.1f, 0.15f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);

    GLint ok = 1, all_ok = 1, linked = 0;
    GLuint p = glCreateProgram();
    GLenum types[] = {GL_VERTEX_SHADER, GL_TESS_CONTROL_SHADER, GL_TESS_EVALUATION_SHADER, GL_FRAGMENT_SHADER};
    const char *sources[] = {kVertex, kControl, kEvaluation, kFragment};
    for (int i = 0; i < 4; ++i) {
        GLuint s = glslCompile(types[i], sources[i], &ok);
        all_ok &= ok;
        glAttachShader(p, s);
        glDeleteShader(s);
    }
    glBindAttribLocation(p, 0, "position");
    glLinkProgram(p);
    glGetProgramiv(p, GL_LINK_STATUS, &linked);
    printf("tessellation by extension compile=%d link=%d\n", all_ok, linked);
    if (linked) {
        glUseProgram(p);
        ((PatchParameteriFn)oracleProc("glPatchParameteri"))(GL_PATCH_VERTICES, 3);
        glBegin(GL_PATCHES);
        glVertexAttrib2f(0, -0.95f, -0.9f);
        glVertexAttrib2f(0, 0.35f, -0.8f);
        glVertexAttrib2f(0, -0.35f, 0.85f);
        glEnd();
        glUseProgram(0);
    }

    GLuint q = glslProgram("explicit location", kLocationVertex, NULL, NULL);
    if (q) {
        printf("corner location %d\n", glGetAttribLocation(q, "corner"));
        glBegin(GL_TRIANGLES);
        glVertexAttrib2f(5, 0.25f, -0.7f);
        glVertexAttrib2f(0, 0.0f, 0.0f);
        glVertexAttrib2f(5, 0.95f, -0.3f);
        glVertexAttrib2f(0, 0.0f, 0.0f);
        glVertexAttrib2f(5, 0.55f, 0.8f);
        glVertexAttrib2f(0, 0.0f, 0.0f);
        glEnd();
        glUseProgram(0);
    }
}
