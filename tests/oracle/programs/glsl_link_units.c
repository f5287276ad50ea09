/* glsl_link_units.c - GLSL link rules real programs lean on:
 *  - several shader objects of one stage in one program (GL 2.0 section 2.15.2): the vertex
 *    stage's main in one object, its lighting function in another; the fragment stage's main,
 *    a stripe function and a uniform declared in two objects; drawn on a lit GLU sphere and a
 *    quad; a stage with two mains or none fails to link;
 *  - a fragment input the vertex shader does not write: a link error in GLSL 1.10 / 1.20,
 *    linked (undefined value, so not drawn) from 1.30 on; an unwritten input never read links
 *    in every version.
 * stdout: compile/link status lines and the uniform location found in both objects (>= 0). */
#include "glsl_oracle.h"

static const char *kVertexMain =
    "#version 110\n"
    "vec4 lit(vec3 n, vec3 eye);\n"
    "varying vec2 coord;\n"
    "void main() {\n"
    "  vec4 eye = gl_ModelViewMatrix * gl_Vertex;\n"
    "  gl_FrontColor = lit(normalize(gl_NormalMatrix * gl_Normal), eye.xyz);\n"
    "  coord = gl_Vertex.xy;\n"
    "  gl_Position = gl_ProjectionMatrix * eye;\n"
    "}\n";

static const char *kVertexLighting =
    "#version 110\n"
    "vec4 lit(vec3 n, vec3 eye) {\n"
    "  vec3 l = normalize(gl_LightSource[0].position.xyz - eye);\n"
    "  float d = max(dot(n, l), 0.0);\n"
    "  return vec4(gl_FrontMaterial.ambient.rgb * 0.3 + gl_FrontMaterial.diffuse.rgb * d, 1.0);\n"
    "}\n";

static const char *kFragmentMain =
    "#version 110\n"
    "uniform vec3 tint;\n"
    "float stripes(vec2 p);\n"
    "vec3 shade(vec3 c);\n"
    "varying vec2 coord;\n"
    "void main() {\n"
    "  gl_FragColor = vec4(shade(gl_Color.rgb * mix(0.45, 1.0, stripes(coord))), 1.0);\n"
    "}\n";

static const char *kFragmentStripes =
    "#version 110\n"
    "float stripes(vec2 p) { return step(0.5, fract((p.x + p.y) * 2.3)); }\n";

static const char *kFragmentShade =
    "#version 110\n"
    "uniform vec3 tint;\n"
    "vec3 shade(vec3 c) { return c * tint; }\n";

static GLuint attach(GLuint p, GLenum type, const char *source)
{
    GLint ok;
    GLuint s = glslCompile(type, source, &ok);
    glAttachShader(p, s);
    glDeleteShader(s);
    return (GLuint)ok;
}

static GLuint link(const char *label, GLuint p, int compiled)
{
    GLint linked = 0;
    glLinkProgram(p);
    glGetProgramiv(p, GL_LINK_STATUS, &linked);
    if (!linked) {
        char log[4096];
        glGetProgramInfoLog(p, sizeof log, NULL, log);
        fprintf(stderr, "%s link log: %s\n", label, log);
    }
    printf("%s compile=%d link=%d\n", label, compiled, linked);
    return linked ? p : 0;
}

static void unwritten(const char *version)
{
    char vs[512], fs[512], label[64];
    int modern = version[0] != '1' || version[1] >= '3';
    if (modern) {
        snprintf(vs, sizeof vs, "#version %s\nin vec4 p;\nout vec4 other;\nvoid main() { gl_Position = p; other = p; }\n", version);
        snprintf(fs, sizeof fs, "#version %s\nin vec4 missing;\nout vec4 c;\nvoid main() { c = missing + vec4(0.5); }\n", version);
    } else {
        snprintf(vs, sizeof vs, "#version %s\nvarying vec4 other;\nvoid main() { gl_Position = ftransform(); other = gl_Vertex; }\n", version);
        snprintf(fs, sizeof fs, "#version %s\nvarying vec4 missing;\nvoid main() { gl_FragColor = missing + vec4(0.5); }\n", version);
    }
    snprintf(label, sizeof label, "unwritten-read %s", version);
    glDeleteProgram(glslProgram(label, vs, fs, NULL));
    if (modern) {
        snprintf(fs, sizeof fs, "#version %s\nin vec4 missing;\nout vec4 c;\nvoid main() { c = vec4(0.5); }\n", version);
    } else {
        snprintf(fs, sizeof fs, "#version %s\nvarying vec4 missing;\nvoid main() { gl_FragColor = vec4(0.5); }\n", version);
    }
    snprintf(label, sizeof label, "unwritten-unread %s", version);
    glDeleteProgram(glslProgram(label, vs, fs, NULL));
}

void draw(void)
{
    static const char *versions[] = {"110", "120", "130", "140", "150", "330", "450"};
    for (unsigned i = 0; i < sizeof versions / sizeof *versions; ++i) unwritten(versions[i]);
    glUseProgram(0);

    GLuint two = glCreateProgram();
    int c = attach(two, GL_VERTEX_SHADER, kVertexMain) & attach(two, GL_FRAGMENT_SHADER, kFragmentMain);
    c &= attach(two, GL_VERTEX_SHADER, kVertexMain);
    link("two vertex mains", two, c);
    glDeleteProgram(two);

    GLuint none = glCreateProgram();
    c = attach(none, GL_VERTEX_SHADER, kVertexLighting) & attach(none, GL_FRAGMENT_SHADER, kFragmentMain);
    c &= attach(none, GL_FRAGMENT_SHADER, kFragmentStripes) & attach(none, GL_FRAGMENT_SHADER, kFragmentShade);
    link("no vertex main", none, c);
    glDeleteProgram(none);

    GLuint p = glCreateProgram();
    c = attach(p, GL_FRAGMENT_SHADER, kFragmentStripes);
    c &= attach(p, GL_VERTEX_SHADER, kVertexLighting);
    c &= attach(p, GL_FRAGMENT_SHADER, kFragmentMain);
    c &= attach(p, GL_VERTEX_SHADER, kVertexMain);
    c &= attach(p, GL_FRAGMENT_SHADER, kFragmentShade);
    GLint attached = 0;
    glGetProgramiv(p, GL_ATTACHED_SHADERS, &attached);
    printf("attached %d\n", attached);
    if (!link("units", p, c)) return;
    glUseProgram(p);
    GLint tint = glGetUniformLocation(p, "tint");
    printf("tint found %d\n", tint >= 0);
    glUniform3f(tint, 1.0f, 0.8f, 0.6f);

    glClearColor(0.1f, 0.15f, 0.2f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-0.8, 0.8, -0.6, 0.6, 2.0, 20.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    GLfloat light[] = {2.0f, 3.0f, 4.0f, 1.0f};
    glLightfv(GL_LIGHT0, GL_POSITION, light);
    GLfloat red[] = {0.9f, 0.3f, 0.2f, 1.0f}, blue[] = {0.3f, 0.5f, 0.9f, 1.0f};
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, red);
    glTranslatef(-0.9f, 0.0f, -5.0f);
    GLUquadric *q = gluNewQuadric();
    gluSphere(q, 1.0, 40, 30);
    gluDeleteQuadric(q);
    glLoadIdentity();
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, blue);
    glTranslatef(1.2f, 0.0f, -5.0f);
    glRotatef(-25.0f, 0.0f, 1.0f, 0.0f);
    glBegin(GL_TRIANGLES);
    glNormal3f(0.0f, 0.0f, 1.0f);
    glVertex3f(-0.7f, -1.1f, 0.0f);
    glVertex3f(0.9f, -1.1f, 0.0f);
    glVertex3f(0.9f, 1.2f, 0.0f);
    glVertex3f(-0.7f, -1.1f, 0.0f);
    glVertex3f(0.9f, 1.2f, 0.0f);
    glVertex3f(-0.7f, 1.2f, 0.0f);
    glEnd();
}
