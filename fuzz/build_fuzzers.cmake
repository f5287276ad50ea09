# Configures and builds the libFuzzer targets with clang in BINARY_DIR (run by the ctest fixture
# fuzz.build; see fuzz/CMakeLists.txt). Usage:
#   cmake -DSOURCE_DIR=<repo> -DBINARY_DIR=<build>/fuzz -DCXX=clang++ -DC=clang -P build_fuzzers.cmake
# Every glint target is built with ASan + UBSan (UB aborts, so libFuzzer reports it) and with
# libFuzzer's coverage instrumentation; only the fuzzers and what they need are built.
foreach(var SOURCE_DIR BINARY_DIR CXX C)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "build_fuzzers.cmake: ${var} is not set")
  endif()
endforeach()
# -O1 and line tables only: this build runs for seconds in `make test`, so its compile time
# counts more than its speed; stacks still name file and line.
set(flags "-fsanitize=fuzzer-no-link -fno-sanitize-recover=undefined -gline-tables-only")
# The compiler cache when there is one (`make` sets CCACHE_BASEDIR).
set(launcher)
find_program(ccache ccache)
if(ccache)
  set(launcher -DCMAKE_CXX_COMPILER_LAUNCHER=${ccache} -DCMAKE_C_COMPILER_LAUNCHER=${ccache})
endif()
execute_process(
  COMMAND ${CMAKE_COMMAND} -S ${SOURCE_DIR} -B ${BINARY_DIR}
    -DCMAKE_BUILD_TYPE=Release "-DCMAKE_CXX_FLAGS_RELEASE=-O1 -DNDEBUG" "-DCMAKE_C_FLAGS_RELEASE=-O1 -DNDEBUG"
    -DCMAKE_CXX_COMPILER=${CXX} -DCMAKE_C_COMPILER=${C} ${launcher}
    "-DCMAKE_CXX_FLAGS=${flags}" "-DCMAKE_C_FLAGS=${flags}"
    -DGLINT_FUZZ=ON -DGLINT_SANITIZE=address,undefined -DGLINT_BUILD_TESTS=OFF -DGLINT_BUILD_BENCHMARKS=OFF
  RESULT_VARIABLE configured)
if(NOT configured EQUAL 0)
  message(FATAL_ERROR "configuring the fuzz build in ${BINARY_DIR} failed")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} --build ${BINARY_DIR} --target glint_fuzzers -j 2 RESULT_VARIABLE built)
if(NOT built EQUAL 0)
  message(FATAL_ERROR "building the fuzzers in ${BINARY_DIR} failed")
endif()
