# libFuzzer targets (see fuzz/README.md).
#
# Two roles, chosen by GLINT_FUZZ:
# - GLINT_FUZZ=ON: this is the clang build under <build>/fuzz, configured by build_fuzzers.cmake
#   with AddressSanitizer + UBSan and libFuzzer coverage instrumentation on every glint target.
#   It defines fuzz_scene, fuzz_obj, fuzz_png, fuzz_gl, fuzz_gl_shaders and the umbrella target
#   glint_fuzzers.
# - otherwise (the ordinary build, tests on): registers the ctest tests, label `fuzz`, that build
#   that clang configuration (fixture fuzz.build) and run each fuzzer for a bounded time over its
#   committed seeds in fuzz/corpus/<target>/ and the crash regressions in fuzz/regressions/<target>/.
set(GLINT_FUZZ_TARGETS scene obj png)

if(GLINT_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "GLINT_FUZZ needs clang (libFuzzer); configure with CMAKE_CXX_COMPILER=clang++")
  endif()
  add_custom_target(glint_fuzzers)
  foreach(t ${GLINT_FUZZ_TARGETS})
    add_executable(fuzz_${t} ${t}_fuzzer.cpp)
    target_link_libraries(fuzz_${t} PRIVATE glint_io glint_warnings)
    target_compile_definitions(fuzz_${t} PRIVATE GLINT_FUZZ_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data")
    target_link_options(fuzz_${t} PRIVATE -fsanitize=fuzzer)
    add_dependencies(glint_fuzzers fuzz_${t})
  endforeach()

  # The GL fuzzer dlopens an OSMesa library. When the drop-in exists, an instrumented copy of it is
  # built from the same sources: as a plain shared library (no --no-undefined), whose sanitizer
  # and coverage symbols resolve against the fuzzer executable's runtimes when it is loaded.
  # fuzz_gl: the GL 1.x calls; fuzz_gl_shaders: buffers, framebuffers, GLSL and the GL 3.x API.
  foreach(t gl gl_shaders)
    add_executable(fuzz_${t} ${t}_fuzzer.cpp)
    target_link_libraries(fuzz_${t} PRIVATE ${CMAKE_DL_LIBS} glint_warnings)
    target_link_options(fuzz_${t} PRIVATE -fsanitize=fuzzer)
  endforeach()
  if(TARGET glint_gl)
    get_target_property(glSources glint_gl SOURCES)
    get_target_property(glIncludes glint_gl INCLUDE_DIRECTORIES)
    get_target_property(glDefinitions glint_gl COMPILE_DEFINITIONS)
    add_library(glint_gl_fuzz SHARED ${glSources})
    target_include_directories(glint_gl_fuzz PRIVATE ${glIncludes})
    if(glDefinitions)
      target_compile_definitions(glint_gl_fuzz PRIVATE ${glDefinitions})
    endif()
    set_target_properties(glint_gl_fuzz PROPERTIES CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
    get_target_property(glLinks glint_gl LINK_LIBRARIES)
    list(FILTER glLinks EXCLUDE REGEX "no-undefined")
    target_link_libraries(glint_gl_fuzz PRIVATE ${glLinks})
    foreach(t gl gl_shaders)
      target_compile_definitions(fuzz_${t} PRIVATE GLINT_FUZZ_GL_LIBRARY="$<TARGET_FILE:glint_gl_fuzz>")
      add_dependencies(fuzz_${t} glint_gl_fuzz)
    endforeach()
  endif()
  add_dependencies(glint_fuzzers fuzz_gl fuzz_gl_shaders)

  # The drop-in's robustness probes (tests/robustness/gl_*.cpp) linked to the same instrumented
  # library, so `make test` runs them under ASan + UBSan at no extra build of glint (ctest
  # sanitize.asan.*, registered by tests/robustness/CMakeLists.txt).
  # Their own umbrella target (built by the fixture sanitize.asan.build), so a problem with them
  # never stops the fuzzers.
  add_custom_target(glint_sanitize_probes)
  if(TARGET glint_gl)
    find_path(probeOsmesaInclude GL/osmesa.h)
    foreach(p threads limits no_context)
      add_executable(probe_gl_${p} ${PROJECT_SOURCE_DIR}/tests/robustness/gl_${p}.cpp)
      target_include_directories(probe_gl_${p} PRIVATE ${probeOsmesaInclude})
      target_link_libraries(probe_gl_${p} PRIVATE Threads::Threads ${CMAKE_DL_LIBS} glint_warnings)
      if(NOT p STREQUAL "no_context")
        target_link_libraries(probe_gl_${p} PRIVATE glint_gl_fuzz)
      endif()
      add_dependencies(glint_sanitize_probes probe_gl_${p})
    endforeach()
  endif()
  return()
endif()

if(NOT GLINT_BUILD_TESTS)
  return()
endif()
find_program(GLINT_FUZZ_CXX NAMES clang++-14 clang++)
find_program(GLINT_FUZZ_C NAMES clang-14 clang)
if(NOT GLINT_FUZZ_CXX OR NOT GLINT_FUZZ_C)
  message(STATUS "fuzz: clang not found, fuzz tests not registered (scripts/setup.sh installs it)")
  return()
endif()

set(fuzzBuild ${CMAKE_BINARY_DIR}/fuzz)
# Seconds each fuzzer runs in `make test`; override with -DGLINT_FUZZ_SECONDS=N for longer runs.
set(GLINT_FUZZ_SECONDS 40 CACHE STRING "Seconds each fuzz test runs")

add_test(NAME fuzz.build
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DBINARY_DIR=${fuzzBuild}
    -DCXX=${GLINT_FUZZ_CXX} -DC=${GLINT_FUZZ_C} -P ${CMAKE_CURRENT_SOURCE_DIR}/build_fuzzers.cmake)
# Building glint a second time with sanitizers takes minutes on two cores.
set_tests_properties(fuzz.build PROPERTIES FIXTURES_SETUP glint_fuzzers LABELS fuzz TIMEOUT 1500)

set(fuzzTargets ${GLINT_FUZZ_TARGETS})
if(TARGET glint_gl)
  list(APPEND fuzzTargets gl gl_shaders)
endif()
foreach(t ${fuzzTargets})
  add_test(NAME fuzz.${t}
    COMMAND ${CMAKE_COMMAND} -DFUZZER=${fuzzBuild}/bin/fuzz_${t} -DWORK_DIR=${fuzzBuild}/work/${t}
      -DSEEDS=${CMAKE_CURRENT_SOURCE_DIR}/corpus/${t} -DREGRESSIONS=${CMAKE_CURRENT_SOURCE_DIR}/regressions/${t}
      -DSECONDS=${GLINT_FUZZ_SECONDS} -P ${CMAKE_CURRENT_SOURCE_DIR}/run_fuzzer.cmake)
  # libFuzzer stops itself after SECONDS; the timeout only catches a wedged process.
  math(EXPR fuzzTimeout "${GLINT_FUZZ_SECONDS} * 3 + 120")
  set_tests_properties(fuzz.${t} PROPERTIES FIXTURES_REQUIRED glint_fuzzers LABELS fuzz TIMEOUT ${fuzzTimeout})
endforeach()

# The drop-in's robustness probes under ASan + UBSan, built in the fuzz build (label sanitize).
if(TARGET glint_gl)
  set(probeEnv "ASAN_OPTIONS=detect_leaks=1:abort_on_error=1" "UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1"
    "GLINT_THREADS=4")
  add_test(NAME sanitize.asan.gl_threads COMMAND ${fuzzBuild}/bin/probe_gl_threads 4 24)
  add_test(NAME sanitize.asan.gl_limits COMMAND ${fuzzBuild}/bin/probe_gl_limits)
  add_test(NAME sanitize.asan.gl_no_context COMMAND ${fuzzBuild}/bin/probe_gl_no_context ${fuzzBuild}/lib/libglint_gl_fuzz.so)
  add_test(NAME sanitize.asan.build COMMAND ${CMAKE_COMMAND} --build ${fuzzBuild} --target glint_sanitize_probes -j 2)
  set_tests_properties(sanitize.asan.build PROPERTIES FIXTURES_REQUIRED glint_fuzzers FIXTURES_SETUP glint_asan_probes
    LABELS sanitize TIMEOUT 600)
  foreach(t gl_threads gl_limits gl_no_context)
    set_tests_properties(sanitize.asan.${t} PROPERTIES FIXTURES_REQUIRED "glint_fuzzers;glint_asan_probes" LABELS sanitize
      ENVIRONMENT "${probeEnv}" TIMEOUT 600)
  endforeach()
endif()
