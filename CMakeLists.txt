cmake_minimum_required(VERSION 3.25)
project(glint VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

option(GLINT_BUILD_TESTS "Build the test suite" ON)
option(GLINT_BUILD_BENCHMARKS "Build the benchmarks" ON)
set(GLINT_SIMD "native" CACHE STRING "SIMD backend: native (vector extensions, AVX2 when the host has it) or scalar")
set(GLINT_SANITIZE "" CACHE STRING "Sanitizers to build with, e.g. address,undefined or thread")
option(GLINT_FUZZ "Build the libFuzzer targets in fuzz/ (clang only; fuzz/README.md)" OFF)

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)

find_package(Threads REQUIRED)
find_package(PNG REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(CLI11 REQUIRED)
find_package(tinyobjloader REQUIRED)

# Warnings every glint target builds with.
add_library(glint_warnings INTERFACE)
target_compile_options(glint_warnings INTERFACE -Wall -Wextra -Wno-unused-parameter -Wno-psabi)

# ISA flags: the SIMD layer is written once against GCC vector extensions; the compiler maps it
# to AVX2/FMA when the build host has them.
add_library(glint_isa INTERFACE)
# No fused multiply-add contraction: GCC contracts a * b + c by default in C++ when FMA is
# available, which changes rounding between the AVX2 build, an SSE-only host and the scalar
# fallback. Output must be bit-identical across all of them (tests/image compares both builds).
target_compile_options(glint_isa INTERFACE -ffp-contract=off)
if(GLINT_SIMD STREQUAL "native")
  include(CheckCXXSourceRuns)
  set(CMAKE_REQUIRED_FLAGS "-mavx2 -mfma")
  check_cxx_source_runs("#include <immintrin.h>
    int main(){ __m256 a=_mm256_set1_ps(1.f); a=_mm256_fmadd_ps(a,a,a); return _mm256_cvtss_f32(a)==2.f?0:1; }"
    GLINT_HOST_HAS_AVX2)
  unset(CMAKE_REQUIRED_FLAGS)
  if(GLINT_HOST_HAS_AVX2)
    target_compile_options(glint_isa INTERFACE -mavx2 -mfma -mf16c)
  endif()
elseif(GLINT_SIMD STREQUAL "scalar")
  target_compile_definitions(glint_isa INTERFACE GLINT_SIMD_SCALAR=1)
else()
  message(FATAL_ERROR "GLINT_SIMD must be native or scalar")
endif()

if(GLINT_SANITIZE)
  add_compile_options(-fsanitize=${GLINT_SANITIZE} -fno-omit-frame-pointer)
  add_link_options(-fsanitize=${GLINT_SANITIZE})
  # UBSan's vptr check needs the typeinfo of every polymorphic class it sees; Debian's glslang is
  # built without RTTI, so glint_glsl would not link.
  if(GLINT_SANITIZE MATCHES "undefined")
    add_compile_options(-fno-sanitize=vptr)
  endif()
endif()

add_subdirectory(src)
add_subdirectory(apps/glint)

if(GLINT_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(GLINT_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
add_subdirectory(fuzz)
