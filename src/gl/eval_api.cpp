// The evaluator entry points (GL 1.5 section 5.1): glMap1/2, glGetMap, glMapGrid, glEvalCoord,
// glEvalPoint, glEvalMesh. Evaluated vertices go into gl-state's immediate mode (emitVertex,
// beginPrimitive, endPrimitive) with the evaluated normal / colour / texture coordinate used for
// that vertex only: the current values are restored afterwards, as section 5.1 requires.
#include <cmath>
#include <vector>

#include "gl/context.h"
#include "gl/eval.h"

using namespace glint::gl;

namespace {

class ContextSink final : public EvalSink {
 public:
  explicit ContextSink(GlContext& c) : c_(c) {}
  void begin(GLenum mode) override { beginPrimitive(c_, mode); }
  void end() override { endPrimitive(c_); }
  void vertex(const EvalVertex& v) override {
    // Outside glBegin/glEnd a vertex has no effect (section 2.6.3).
    if (!c_.insideBeginEnd) return;
    const CurrentState saved = c_.s.current;
    if (v.hasNormal) c_.s.current.normal = v.normal;
    if (v.hasColor) c_.s.current.color = v.color;
    if (v.hasIndex) c_.s.current.index = v.index;
    if (v.hasTexCoord) c_.s.current.texCoord[0] = v.texCoord;
    emitVertex(c_, v.position);
    c_.s.current = saved;
  }

 private:
  GlContext& c_;
};

int targetComponents(GLenum target) {
  if (target >= GL_MAP1_COLOR_4 && target <= GL_MAP1_VERTEX_4) return evalTargetComponents(int(target - GL_MAP1_COLOR_4));
  if (target >= GL_MAP2_COLOR_4 && target <= GL_MAP2_VERTEX_4) return evalTargetComponents(int(target - GL_MAP2_COLOR_4));
  return 0;
}

// The control points are read at call time (display lists keep a copy, section 5.4): copies
// order points of `stride` values, tightly packed to k.
template <class T>
std::vector<double> copyCurve(const T* points, int stride, int order, int k) {
  std::vector<double> out;
  if (!points || order < 1 || order > kMaxEvalOrder || stride < k) return out;
  out.resize(size_t(order * k));
  for (int i = 0; i < order; ++i)
    for (int c = 0; c < k; ++c) out[size_t(i * k + c)] = double(points[i * stride + c]);
  return out;
}

template <class T>
void map1(GLenum target, T u1, T u2, GLint stride, GLint order, const T* points) {
  const int k = target <= GL_MAP1_VERTEX_4 ? targetComponents(target) : 0;
  std::vector<double> copy = copyCurve(points, stride, order, k);
  listable([=, copy = std::move(copy)](GlContext& c) {
    if (!beginStateChange(c)) return;
    if (k == 0) return setError(c, GL_INVALID_ENUM);
    if (u1 == u2 || stride < k || order < 1 || order > kMaxEvalOrder) return setError(c, GL_INVALID_VALUE);
    if (c.s.texture.activeUnit != 0) return setError(c, GL_INVALID_OPERATION);  // GL 1.2.1 section F.2.13
    if (copy.empty()) return;
    if (GLenum e = setMap1(c.eval, target, u1, u2, k, order, copy.data()); e != GL_NO_ERROR) setError(c, e);
  });
}

template <class T>
void map2(GLenum target, T u1, T u2, GLint ustride, GLint uorder, T v1, T v2, GLint vstride, GLint vorder,
          const T* points) {
  const int k = target >= GL_MAP2_COLOR_4 ? targetComponents(target) : 0;
  const bool valid = k > 0 && u1 != u2 && v1 != v2 && uorder >= 1 && uorder <= kMaxEvalOrder && vorder >= 1 &&
                     vorder <= kMaxEvalOrder && ustride >= k && vstride >= k;
  std::vector<double> copy;
  if (valid && points) {
    copy.resize(size_t(uorder * vorder * k));
    for (int i = 0; i < uorder; ++i)
      for (int j = 0; j < vorder; ++j)
        for (int e = 0; e < k; ++e) copy[size_t((i * vorder + j) * k + e)] = double(points[i * ustride + j * vstride + e]);
  }
  listable([=, copy = std::move(copy)](GlContext& c) {
    if (!beginStateChange(c)) return;
    if (k == 0) return setError(c, GL_INVALID_ENUM);
    if (!valid) return setError(c, GL_INVALID_VALUE);
    // Maps are not per texture unit: defining one with ACTIVE_TEXTURE != TEXTURE0 is an error (GL
    // 1.2.1 section F.2.13, kept by Mesa).
    if (c.s.texture.activeUnit != 0) return setError(c, GL_INVALID_OPERATION);
    if (copy.empty()) return;
    const GLenum e = setMap2(c.eval, target, u1, u2, vorder * k, uorder, v1, v2, k, vorder, copy.data());
    if (e != GL_NO_ERROR) setError(c, e);
  });
}

template <class T>
void getMapValues(GLenum target, GLenum query, T* v) {
  immediate([=](GlContext& c) {
    if (c.insideBeginEnd) return setError(c, GL_INVALID_OPERATION);
    std::vector<double> values;
    const GLenum e = getMap(c.eval, target, query, values);
    if (e != GL_NO_ERROR) return setError(c, e);
    for (size_t i = 0; i < values.size(); ++i) v[i] = T(values[i]);
  });
}

void evalCoord1Cmd(float u) {
  listable([=](GlContext& c) {
    ContextSink sink(c);
    evalCoord1(c.eval, u, sink);
  });
}

void evalCoord2Cmd(float u, float v) {
  listable([=](GlContext& c) {
    ContextSink sink(c);
    evalCoord2(c.eval, u, v, sink);
  });
}

}  // namespace

GLINT_GL_API void GLAPIENTRY glMap1f(GLenum target, GLfloat u1, GLfloat u2, GLint stride, GLint order,
                                     const GLfloat* points) {
  map1(target, u1, u2, stride, order, points);
}
GLINT_GL_API void GLAPIENTRY glMap1d(GLenum target, GLdouble u1, GLdouble u2, GLint stride, GLint order,
                                     const GLdouble* points) {
  map1(target, u1, u2, stride, order, points);
}
GLINT_GL_API void GLAPIENTRY glMap2f(GLenum target, GLfloat u1, GLfloat u2, GLint ustride, GLint uorder, GLfloat v1,
                                     GLfloat v2, GLint vstride, GLint vorder, const GLfloat* points) {
  map2(target, u1, u2, ustride, uorder, v1, v2, vstride, vorder, points);
}
GLINT_GL_API void GLAPIENTRY glMap2d(GLenum target, GLdouble u1, GLdouble u2, GLint ustride, GLint uorder,
                                     GLdouble v1, GLdouble v2, GLint vstride, GLint vorder, const GLdouble* points) {
  map2(target, u1, u2, ustride, uorder, v1, v2, vstride, vorder, points);
}

GLINT_GL_API void GLAPIENTRY glGetMapfv(GLenum target, GLenum query, GLfloat* v) { getMapValues(target, query, v); }
GLINT_GL_API void GLAPIENTRY glGetMapdv(GLenum target, GLenum query, GLdouble* v) { getMapValues(target, query, v); }
GLINT_GL_API void GLAPIENTRY glGetMapiv(GLenum target, GLenum query, GLint* v) {
  immediate([=](GlContext& c) {
    if (c.insideBeginEnd) return setError(c, GL_INVALID_OPERATION);
    std::vector<double> values;
    const GLenum e = getMap(c.eval, target, query, values);
    if (e != GL_NO_ERROR) return setError(c, e);
    // Integer queries round (section 6.1.2).
    for (size_t i = 0; i < values.size(); ++i) v[i] = GLint(std::lround(values[i]));
  });
}

GLINT_GL_API void GLAPIENTRY glEvalCoord1f(GLfloat u) { evalCoord1Cmd(u); }
GLINT_GL_API void GLAPIENTRY glEvalCoord1d(GLdouble u) { evalCoord1Cmd(float(u)); }
GLINT_GL_API void GLAPIENTRY glEvalCoord1fv(const GLfloat* u) { if (!currentContext()) return; evalCoord1Cmd(u[0]); }
GLINT_GL_API void GLAPIENTRY glEvalCoord1dv(const GLdouble* u) { if (!currentContext()) return; evalCoord1Cmd(float(u[0])); }
GLINT_GL_API void GLAPIENTRY glEvalCoord2f(GLfloat u, GLfloat v) { evalCoord2Cmd(u, v); }
GLINT_GL_API void GLAPIENTRY glEvalCoord2d(GLdouble u, GLdouble v) { evalCoord2Cmd(float(u), float(v)); }
GLINT_GL_API void GLAPIENTRY glEvalCoord2fv(const GLfloat* u) { if (!currentContext()) return; evalCoord2Cmd(u[0], u[1]); }
GLINT_GL_API void GLAPIENTRY glEvalCoord2dv(const GLdouble* u) { if (!currentContext()) return; evalCoord2Cmd(float(u[0]), float(u[1])); }

GLINT_GL_API void GLAPIENTRY glMapGrid1f(GLint un, GLfloat u1, GLfloat u2) {
  listable([=](GlContext& c) {
    if (!beginStateChange(c)) return;
    if (GLenum e = setMapGrid1(c.eval, un, u1, u2); e != GL_NO_ERROR) setError(c, e);
  });
}
GLINT_GL_API void GLAPIENTRY glMapGrid1d(GLint un, GLdouble u1, GLdouble u2) { glMapGrid1f(un, GLfloat(u1), GLfloat(u2)); }
GLINT_GL_API void GLAPIENTRY glMapGrid2f(GLint un, GLfloat u1, GLfloat u2, GLint vn, GLfloat v1, GLfloat v2) {
  listable([=](GlContext& c) {
    if (!beginStateChange(c)) return;
    if (GLenum e = setMapGrid2(c.eval, un, u1, u2, vn, v1, v2); e != GL_NO_ERROR) setError(c, e);
  });
}
GLINT_GL_API void GLAPIENTRY glMapGrid2d(GLint un, GLdouble u1, GLdouble u2, GLint vn, GLdouble v1, GLdouble v2) {
  glMapGrid2f(un, GLfloat(u1), GLfloat(u2), vn, GLfloat(v1), GLfloat(v2));
}

GLINT_GL_API void GLAPIENTRY glEvalPoint1(GLint i) {
  listable([=](GlContext& c) {
    ContextSink sink(c);
    evalPoint1(c.eval, i, sink);
  });
}
GLINT_GL_API void GLAPIENTRY glEvalPoint2(GLint i, GLint j) {
  listable([=](GlContext& c) {
    ContextSink sink(c);
    evalPoint2(c.eval, i, j, sink);
  });
}
GLINT_GL_API void GLAPIENTRY glEvalMesh1(GLenum mode, GLint i1, GLint i2) {
  listable([=](GlContext& c) {
    if (c.insideBeginEnd) return setError(c, GL_INVALID_OPERATION);
    if (mode != GL_POINT && mode != GL_LINE) return setError(c, GL_INVALID_ENUM);
    ContextSink sink(c);
    evalMesh1(c.eval, mode, i1, i2, sink);
  });
}
GLINT_GL_API void GLAPIENTRY glEvalMesh2(GLenum mode, GLint i1, GLint i2, GLint j1, GLint j2) {
  listable([=](GlContext& c) {
    if (c.insideBeginEnd) return setError(c, GL_INVALID_OPERATION);
    if (mode != GL_POINT && mode != GL_LINE && mode != GL_FILL) return setError(c, GL_INVALID_ENUM);
    ContextSink sink(c);
    evalMesh2(c.eval, mode, i1, i2, j1, j2, sink);
  });
}
