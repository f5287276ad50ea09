// The ARB_imaging subset of GL 1.2-1.5 (section 3.6.3, optional: colour tables,
// convolution, histogram and minmax): glint does not implement it and does not
// announce GL_ARB_imaging. The entry points exist so that programs linked
// against Mesa's libOSMesa load unchanged, and each records
// GL_INVALID_OPERATION and changes nothing, as Mesa 22's do (it dropped the
// subset too); output pointers are never written. glBlendColor and
// glBlendEquation, which GL 1.4 made core, are real (state.cpp); the colour
// matrix is real too (matrix.cpp). Consumes GlContext (context.h); called by GL
// programs.
#include "gl/context.h"

namespace glint::gl {
namespace {

void unsupportedImaging() {
  immediate([](GlContext& c) { setError(c, GL_INVALID_OPERATION); });
}

}  // namespace
}  // namespace glint::gl

using namespace glint::gl;

GLINT_GL_API void GLAPIENTRY glColorTable(GLenum target, GLenum internalformat, GLsizei width, GLenum format,
                                          GLenum type, const GLvoid* table) {
  unsupportedImaging();
}
GLINT_GL_API void GLAPIENTRY glColorSubTable(GLenum target, GLsizei start, GLsizei count, GLenum format, GLenum type,
                                             const GLvoid* data) {
  unsupportedImaging();
}
GLINT_GL_API void GLAPIENTRY glColorTableParameteriv(GLenum target, GLenum pname, const GLint* params) {
  unsupportedImaging();
}
GLINT_GL_API void GLAPIENTRY glColorTableParameterfv(GLenum target, GLenum pname, const GLfloat* params) {
  unsupportedImaging();
}
GLINT_GL_API void GLAPIENTRY glCopyColorSubTable(GLenum target, GLsizei start, GLint x, GLint y, GLsizei width) {
  unsupportedImaging();
}
GLINT_GL_API void GLAPIENTRY glCopyColorTable(GLenum target, GLenum internalformat, GLint x, GLint y, GLsizei width) {
  unsupportedImaging();
}
GLINT_GL_API void GLAPIENTRY glGetColorTable(GLenum target, GLenum format, GLenum type, GLvoid* table) {
  unsupportedImaging();
}
GLINT_GL_API void GLAPIENTRY glGetColorTableParameterfv(GLenum target, GLenum pname, GLfloat* params) {
  unsupportedImaging();
}
GLINT_GL_API void GLAPIENTRY glGetColorTableParameteriv(GLenum target, GLenum pname, GLint* params) {
  unsupportedImaging();
}
GLINT_GL_API void GLAPIENTRY glHistogram(GLenum target, GLsizei width, GLenum internalformat, GLboolean sink) {
  unsupportedImaging();
}
GLINT_GL_API void GLAPIENTRY glResetHistogram(GLenum target) { unsupportedImaging(); }
GLINT_GL_API void GLAPIENTRY glGetHistogram(GLenum target, GLboolean reset, GLenum format, GLenum type,
                                            GLvoid* values) {
  unsupportedImaging();
}
GLINT_GL_API void GLAPIENTRY glGetHistogramParameterfv(GLenum target, GLenum pname, GLfloat* params) {
  unsupportedImaging();
}
GLINT_GL_API void GLAPIENTRY glGetHistogramParameteriv(GLenum target, GLenum pname, GLint* params) {
  unsupportedImaging();
}
GLINT_GL_API void GLAPIENTRY glMinmax(GLenum target, GLenum internalformat, GLboolean sink) { unsupportedImaging(); }
GLINT_GL_API void GLAPIENTRY glResetMinmax(GLenum target) { unsupportedImaging(); }
GLINT_GL_API void GLAPIENTRY glGetMinmax(GLenum target, GLboolean reset, GLenum format, GLenum types, GLvoid* values) {
  unsupportedImaging();
}
GLINT_GL_API void GLAPIENTRY glGetMinmaxParameterfv(GLenum target, GLenum pname, GLfloat* params) {
  unsupportedImaging();
}
GLINT_GL_API void GLAPIENTRY glGetMinmaxParameteriv(GLenum target, GLenum pname, GLint* params) {
  unsupportedImaging();
}
GLINT_GL_API void GLAPIENTRY glConvolutionFilter1D(GLenum target, GLenum internalformat, GLsizei width, GLenum format,
                                                   GLenum type, const GLvoid* image) {
  unsupportedImaging();
}
GLINT_GL_API void GLAPIENTRY glConvolutionFilter2D(GLenum target, GLenum internalformat, GLsizei width, GLsizei height,
                                                   GLenum format, GLenum type, const GLvoid* image) {
  unsupportedImaging();
}
GLINT_GL_API void GLAPIENTRY glConvolutionParameterf(GLenum target, GLenum pname, GLfloat params) {
  unsupportedImaging();
}
GLINT_GL_API void GLAPIENTRY glConvolutionParameterfv(GLenum target, GLenum pname, const GLfloat* params) {
  unsupportedImaging();
}
GLINT_GL_API void GLAPIENTRY glConvolutionParameteri(GLenum target, GLenum pname, GLint params) {
  unsupportedImaging();
}
GLINT_GL_API void GLAPIENTRY glConvolutionParameteriv(GLenum target, GLenum pname, const GLint* params) {
  unsupportedImaging();
}
GLINT_GL_API void GLAPIENTRY glCopyConvolutionFilter1D(GLenum target, GLenum internalformat, GLint x, GLint y,
                                                       GLsizei width) {
  unsupportedImaging();
}
GLINT_GL_API void GLAPIENTRY glCopyConvolutionFilter2D(GLenum target, GLenum internalformat, GLint x, GLint y,
                                                       GLsizei width, GLsizei height) {
  unsupportedImaging();
}
GLINT_GL_API void GLAPIENTRY glGetConvolutionFilter(GLenum target, GLenum format, GLenum type, GLvoid* image) {
  unsupportedImaging();
}
GLINT_GL_API void GLAPIENTRY glGetConvolutionParameterfv(GLenum target, GLenum pname, GLfloat* params) {
  unsupportedImaging();
}
GLINT_GL_API void GLAPIENTRY glGetConvolutionParameteriv(GLenum target, GLenum pname, GLint* params) {
  unsupportedImaging();
}
GLINT_GL_API void GLAPIENTRY glSeparableFilter2D(GLenum target, GLenum internalformat, GLsizei width, GLsizei height,
                                                 GLenum format, GLenum type, const GLvoid* row, const GLvoid* column) {
  unsupportedImaging();
}
GLINT_GL_API void GLAPIENTRY glGetSeparableFilter(GLenum target, GLenum format, GLenum type, GLvoid* row,
                                                  GLvoid* column, GLvoid* span) {
  unsupportedImaging();
}
