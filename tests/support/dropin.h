// The built drop-in library (libOSMesa.so.8, GLINT_OSMESA_PATH), opened with dlopen for unit
// tests that call the GL / OSMesa C ABI exactly as a program does (gl_state_test.cpp,
// gl_inspect_env_test.cpp, gl_shader_stages_test.cpp). The test binary does not link the
// drop-in: glint's own symbols would clash with the core's, and the library must be the one
// programs load.
#pragma once

#include <dlfcn.h>
#include <gtest/gtest.h>

namespace glint::test {

// The opened library, or null (dlerror() says why).
inline void* dropInLibrary() {
  static void* lib = dlopen(GLINT_OSMESA_PATH, RTLD_NOW | RTLD_LOCAL);
  return lib;
}

// The library's definition of `name`; a missing one fails the test (and returns null).
template <class F>
F* dropInFunction(const char* name) {
  void* p = dlsym(dropInLibrary(), name);
  if (!p) ADD_FAILURE() << "missing symbol " << name;
  return reinterpret_cast<F*>(p);
}

}  // namespace glint::test

// GL(glClear)(GL_COLOR_BUFFER_BIT): calls the drop-in's glClear with the prototype of <GL/gl.h>.
#define GL(name) ::glint::test::dropInFunction<decltype(::name)>(#name)
