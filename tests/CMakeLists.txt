find_package(GTest REQUIRED)
include(GoogleTest)

# Unit tests, one file per stage: tests/unit/<stage>_test.cpp.
file(GLOB GLINT_UNIT_TESTS CONFIGURE_DEPENDS unit/*_test.cpp)
# GLSL tests (glsl_*_test.cpp) need glint_glsl, which is built only when glslang is installed.
if(NOT TARGET glint_glsl)
  list(FILTER GLINT_UNIT_TESTS EXCLUDE REGEX "/glsl_[^/]*_test\\.cpp$")
endif()
add_executable(glint_unit_tests ${GLINT_UNIT_TESTS})
target_include_directories(glint_unit_tests PRIVATE ${PROJECT_SOURCE_DIR}/src ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(glint_unit_tests PRIVATE glint GTest::gtest_main glint_warnings)
if(TARGET glint_io)
  target_link_libraries(glint_unit_tests PRIVATE glint_io)
endif()
target_compile_definitions(glint_unit_tests PRIVATE GLINT_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data")
if(TARGET glint_inspect)
  target_link_libraries(glint_unit_tests PRIVATE glint_inspect)
endif()
if(TARGET glint_techniques)
  target_link_libraries(glint_unit_tests PRIVATE glint_techniques)
endif()
if(TARGET glint_glsl)
  target_link_libraries(glint_unit_tests PRIVATE glint_glsl)
endif()
# The fixed-function shaders are compiled in directly: libOSMesa exports only the GL ABI.
file(GLOB GLINT_GL_FF_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/gl/ff_*.cpp)
target_sources(glint_unit_tests PRIVATE ${GLINT_GL_FF_SOURCES})
# Likewise the context-free pixel transfer (with the texture format codecs it uses), evaluator
# and feedback code.
target_sources(glint_unit_tests PRIVATE ${PROJECT_SOURCE_DIR}/src/gl/pixel_transfer.cpp
  ${PROJECT_SOURCE_DIR}/src/gl/texture_formats.cpp ${PROJECT_SOURCE_DIR}/src/gl/eval.cpp
  ${PROJECT_SOURCE_DIR}/src/gl/feedback.cpp)
gtest_discover_tests(glint_unit_tests PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)

# The scalar SIMD fallback (GLINT_SIMD_SCALAR), tested in every build: the core library compiled
# again from the same sources without ISA flags, and the pipeline/SIMD/math unit tests against it.
if(NOT GLINT_SIMD STREQUAL "scalar")
  get_target_property(GLINT_SCALAR_SOURCES glint SOURCES)
  add_library(glint_scalar STATIC ${GLINT_SCALAR_SOURCES})
  target_include_directories(glint_scalar PUBLIC ${PROJECT_SOURCE_DIR}/include PRIVATE ${PROJECT_SOURCE_DIR}/src)
  target_compile_definitions(glint_scalar PUBLIC GLINT_SIMD_SCALAR=1)
  target_compile_options(glint_scalar PUBLIC -ffp-contract=off)
  target_link_libraries(glint_scalar PUBLIC Threads::Threads PRIVATE glint_warnings)
  file(GLOB GLINT_SCALAR_UNIT_TESTS CONFIGURE_DEPENDS unit/pipeline_*_test.cpp unit/simd_test.cpp unit/math_test.cpp)
  add_executable(glint_unit_tests_scalar ${GLINT_SCALAR_UNIT_TESTS})
  target_include_directories(glint_unit_tests_scalar PRIVATE ${PROJECT_SOURCE_DIR}/src ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(glint_unit_tests_scalar PRIVATE glint_scalar GTest::gtest_main glint_warnings)
  gtest_discover_tests(glint_unit_tests_scalar TEST_PREFIX scalar. PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)
endif()

foreach(dir image oracle robustness viewer)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
# The GL state tests (gl_state_test.cpp) dlopen the built libOSMesa.so.8 and call its ABI.
if(TARGET glint_gl)
  add_dependencies(glint_unit_tests glint_gl)
  target_compile_definitions(glint_unit_tests PRIVATE GLINT_OSMESA_PATH="$<TARGET_FILE:glint_gl>")
  target_link_libraries(glint_unit_tests PRIVATE ${CMAKE_DL_LIBS})
endif()
