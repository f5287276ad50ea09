# Configures and builds the ThreadSanitizer subset that `make test` runs (ctest fixture
# sanitize.tsan.build; see tests/robustness/CMakeLists.txt): the drop-in, the threaded-contexts
# probe and the geometry probes, with -fsanitize=thread, in BINARY_DIR. Usage:
#   cmake -DSOURCE_DIR=<repo> -DBINARY_DIR=<build>/tsan -DCXX=<c++> -DC=<cc> -P build_tsan.cmake
foreach(var SOURCE_DIR BINARY_DIR CXX C)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "build_tsan.cmake: ${var} is not set")
  endif()
endforeach()
set(launcher)
find_program(ccache ccache)
if(ccache)
  set(launcher -DCMAKE_CXX_COMPILER_LAUNCHER=${ccache} -DCMAKE_C_COMPILER_LAUNCHER=${ccache})
endif()
execute_process(
  COMMAND ${CMAKE_COMMAND} -S ${SOURCE_DIR} -B ${BINARY_DIR} -DCMAKE_BUILD_TYPE=RelWithDebInfo
    "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O1 -gline-tables-only -DNDEBUG"
    "-DCMAKE_C_FLAGS_RELWITHDEBINFO=-O1 -gline-tables-only -DNDEBUG"
    -DCMAKE_CXX_COMPILER=${CXX} -DCMAKE_C_COMPILER=${C} ${launcher}
    -DGLINT_SANITIZE=thread -DGLINT_BUILD_TESTS=ON -DGLINT_BUILD_BENCHMARKS=OFF
  OUTPUT_QUIET RESULT_VARIABLE configured)
if(NOT configured EQUAL 0)
  message(FATAL_ERROR "configuring the ThreadSanitizer build in ${BINARY_DIR} failed")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} --build ${BINARY_DIR} -j 2
    --target glint_gl_threads glint_robustness_tests RESULT_VARIABLE built)
if(NOT built EQUAL 0)
  message(FATAL_ERROR "building the ThreadSanitizer subset in ${BINARY_DIR} failed")
endif()
