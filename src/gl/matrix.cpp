// Matrix stacks (GL 1.5 section 2.11.2): glMatrixMode, load/multiply (transposed too), the
// classic constructors, push/pop with STACK_OVERFLOW / STACK_UNDERFLOW. All are compiled into
// display lists; the current matrix is the top of the stack glMatrixMode selects.
#include <cmath>

#include "gl/draw.h"

using namespace glint::gl;
using glint::Mat4;

namespace glint::gl {
MatrixStack& currentStack(GlContext& c) {
  switch (c.s.transform.matrixMode) {
    case GL_PROJECTION: return c.projection;
    case GL_TEXTURE: return c.textureMatrix[c.s.texture.activeUnit];
    case GL_COLOR: return c.color;
    default: return c.modelview;
  }
}
}  // namespace glint::gl

namespace {

void loadMatrix(const Mat4& m) {
  listable([=](GlContext& c) {
    if (!beginStateChange(c)) return;
    currentStack(c).top() = m;
  });
}
void multMatrix(const Mat4& m) {
  listable([=](GlContext& c) {
    if (!beginStateChange(c)) return;
    Mat4& top = currentStack(c).top();
    top = top * m;
  });
}
template <class T>
Mat4 fromColumns(const T* p) {
  Mat4 r;
  for (int col = 0; col < 4; ++col)
    for (int row = 0; row < 4; ++row) r.m[col][row] = float(p[col * 4 + row]);
  return r;
}
template <class T>
Mat4 fromRows(const T* p) {
  return glint::transpose(fromColumns(p));
}

}  // namespace

GLINT_GL_API void GLAPIENTRY glMatrixMode(GLenum mode) {
  listable([=](GlContext& c) {
    if (!beginStateChange(c)) return;
    if (mode != GL_MODELVIEW && mode != GL_PROJECTION && mode != GL_TEXTURE && mode != GL_COLOR)
      return setError(c, GL_INVALID_ENUM);
    c.s.transform.matrixMode = mode;
  });
}
GLINT_GL_API void GLAPIENTRY glLoadIdentity(void) { loadMatrix(Mat4::identity()); }
GLINT_GL_API void GLAPIENTRY glLoadMatrixf(const GLfloat* m) { if (!currentContext()) return; loadMatrix(fromColumns(m)); }
GLINT_GL_API void GLAPIENTRY glLoadMatrixd(const GLdouble* m) { if (!currentContext()) return; loadMatrix(fromColumns(m)); }
GLINT_GL_API void GLAPIENTRY glMultMatrixf(const GLfloat* m) { if (!currentContext()) return; multMatrix(fromColumns(m)); }
GLINT_GL_API void GLAPIENTRY glMultMatrixd(const GLdouble* m) { if (!currentContext()) return; multMatrix(fromColumns(m)); }
GLINT_GL_API void GLAPIENTRY glLoadTransposeMatrixf(const GLfloat* m) { if (!currentContext()) return; loadMatrix(fromRows(m)); }
GLINT_GL_API void GLAPIENTRY glLoadTransposeMatrixd(const GLdouble* m) { if (!currentContext()) return; loadMatrix(fromRows(m)); }
GLINT_GL_API void GLAPIENTRY glMultTransposeMatrixf(const GLfloat* m) { if (!currentContext()) return; multMatrix(fromRows(m)); }
GLINT_GL_API void GLAPIENTRY glMultTransposeMatrixd(const GLdouble* m) { if (!currentContext()) return; multMatrix(fromRows(m)); }
GLINT_GL_ALIAS(glLoadTransposeMatrixfARB, glLoadTransposeMatrixf);
GLINT_GL_ALIAS(glLoadTransposeMatrixdARB, glLoadTransposeMatrixd);
GLINT_GL_ALIAS(glMultTransposeMatrixfARB, glMultTransposeMatrixf);
GLINT_GL_ALIAS(glMultTransposeMatrixdARB, glMultTransposeMatrixd);

// Built in double precision like GL implementations do, then rounded once.
GLINT_GL_API void GLAPIENTRY glRotated(GLdouble angle, GLdouble x, GLdouble y, GLdouble z) {
  double len = std::sqrt(x * x + y * y + z * z);
  if (len == 0.0) return multMatrix(Mat4::identity());
  x /= len, y /= len, z /= len;
  double a = angle * M_PI / 180.0, cs = std::cos(a), sn = std::sin(a), t = 1.0 - cs;
  double r[16] = {x * x * t + cs,     y * x * t + z * sn, z * x * t - y * sn, 0,
                  x * y * t - z * sn, y * y * t + cs,     z * y * t + x * sn, 0,
                  x * z * t + y * sn, y * z * t - x * sn, z * z * t + cs,     0,
                  0,                  0,                  0,                  1};
  multMatrix(fromColumns(r));
}
GLINT_GL_API void GLAPIENTRY glRotatef(GLfloat angle, GLfloat x, GLfloat y, GLfloat z) { glRotated(angle, x, y, z); }
GLINT_GL_API void GLAPIENTRY glTranslated(GLdouble x, GLdouble y, GLdouble z) {
  double r[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, x, y, z, 1};
  multMatrix(fromColumns(r));
}
GLINT_GL_API void GLAPIENTRY glTranslatef(GLfloat x, GLfloat y, GLfloat z) { glTranslated(x, y, z); }
GLINT_GL_API void GLAPIENTRY glScaled(GLdouble x, GLdouble y, GLdouble z) {
  double r[16] = {x, 0, 0, 0, 0, y, 0, 0, 0, 0, z, 0, 0, 0, 0, 1};
  multMatrix(fromColumns(r));
}
GLINT_GL_API void GLAPIENTRY glScalef(GLfloat x, GLfloat y, GLfloat z) { glScaled(x, y, z); }

GLINT_GL_API void GLAPIENTRY glFrustum(GLdouble l, GLdouble r, GLdouble b, GLdouble t, GLdouble n, GLdouble f) {
  if (n <= 0.0 || f <= 0.0 || l == r || b == t || n == f) {
    listable([](GlContext& c) {
      if (!beginStateChange(c)) return;
      setError(c, GL_INVALID_VALUE);
    });
    return;
  }
  double m[16] = {2 * n / (r - l),   0, 0, 0, 0, 2 * n / (t - b), 0, 0, (r + l) / (r - l), (t + b) / (t - b),
                  -(f + n) / (f - n), -1, 0, 0, -2 * f * n / (f - n), 0};
  multMatrix(fromColumns(m));
}
GLINT_GL_API void GLAPIENTRY glOrtho(GLdouble l, GLdouble r, GLdouble b, GLdouble t, GLdouble n, GLdouble f) {
  if (l == r || b == t || n == f) {
    listable([](GlContext& c) {
      if (!beginStateChange(c)) return;
      setError(c, GL_INVALID_VALUE);
    });
    return;
  }
  double m[16] = {2 / (r - l), 0, 0, 0, 0, 2 / (t - b), 0, 0, 0, 0, -2 / (f - n), 0,
                  -(r + l) / (r - l), -(t + b) / (t - b), -(f + n) / (f - n), 1};
  multMatrix(fromColumns(m));
}

GLINT_GL_API void GLAPIENTRY glPushMatrix(void) {
  listable([](GlContext& c) {
    if (!beginStateChange(c)) return;
    MatrixStack& st = currentStack(c);
    if (int(st.stack.size()) >= st.maxDepth) return setError(c, GL_STACK_OVERFLOW);
    st.stack.push_back(st.top());
  });
}
GLINT_GL_API void GLAPIENTRY glPopMatrix(void) {
  listable([](GlContext& c) {
    if (!beginStateChange(c)) return;
    MatrixStack& st = currentStack(c);
    if (st.stack.size() <= 1) return setError(c, GL_STACK_UNDERFLOW);
    st.stack.pop_back();
  });
}
