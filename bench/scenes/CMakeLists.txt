# Scene benchmarks on the OSMesa C ABI. glint_scenes links the *system* libOSMesa.so.8 by full
# path (no build-tree RPATH), so bench/run can swap in glint with LD_LIBRARY_PATH=<build>/lib.
# Not registered with ctest: benchmarks never run as tests.
#
# The directory also builds on its own (cmake -S bench/scenes), which bench/run falls back to
# when the whole project does not configure, so the Mesa side can always be measured.
if(CMAKE_CURRENT_SOURCE_DIR STREQUAL CMAKE_SOURCE_DIR)
  cmake_minimum_required(VERSION 3.25)
  project(glint_scene_bench LANGUAGES C CXX)
  set(CMAKE_CXX_STANDARD 20)
  set(CMAKE_CXX_STANDARD_REQUIRED ON)
  if(NOT CMAKE_BUILD_TYPE)
    set(CMAKE_BUILD_TYPE Release)
  endif()
  set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
  find_package(Threads REQUIRED)
  find_package(PNG REQUIRED)
  add_library(glint_warnings INTERFACE)
  target_compile_options(glint_warnings INTERFACE -Wall -Wextra -Wno-unused-parameter -Wno-psabi)
endif()

find_library(GLINT_SYSTEM_OSMESA NAMES OSMesa REQUIRED)
find_path(GLINT_OSMESA_INCLUDE GL/osmesa.h REQUIRED)

add_executable(glint_scenes main.cpp scene_util.cpp scene_triangles.cpp scene_fill.cpp scene_depth.cpp
  scene_particles.cpp scene_texmin.cpp scene_reflection.cpp scene_drawcalls.cpp scene_gears.cpp scene_glsl.cpp)
target_include_directories(glint_scenes PRIVATE ${GLINT_OSMESA_INCLUDE})
target_link_libraries(glint_scenes PRIVATE ${GLINT_SYSTEM_OSMESA} PNG::PNG ${CMAKE_DL_LIBS} glint_warnings)

add_executable(glint_bandwidth bandwidth.cpp)
target_link_libraries(glint_bandwidth PRIVATE Threads::Threads glint_warnings)
