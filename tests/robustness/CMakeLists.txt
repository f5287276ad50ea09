# Robustness probes (label `robustness`): the CLI on hostile files and arguments (cli_probes.sh,
# one ctest test per probe) and geometry through the C++ API (*_test.cpp, one gtest binary).
# Hangs are caught by ctest TIMEOUT properties, never by wall-clock asserts.
set(GLINT_CLI_PROBES
  missing_file missing_obj directory directory_obj fifo device empty_scene syntax_error truncated_scene binary_scene
  obj_wrong_index obj_huge_index obj_binary obj_truncated_face mesh_missing
  texture_truncated texture_random_bytes texture_huge_declared texture_directory texture_missing
  size_huge size_zero size_negative size_garbage size_overflow scene_huge_output
  output_missing_dir output_under_file output_is_directory output_kept_on_failure bench_missing
  nan_model success_replaces)
if(TARGET glint_cli)
  foreach(probe ${GLINT_CLI_PROBES})
    add_test(NAME robustness.cli.${probe}
      COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_probes.sh $<TARGET_FILE:glint_cli> ${CMAKE_CURRENT_SOURCE_DIR}/data ${probe})
    set_tests_properties(robustness.cli.${probe} PROPERTIES LABELS robustness TIMEOUT 120)
  endforeach()
endif()

file(GLOB GLINT_ROBUSTNESS_TESTS CONFIGURE_DEPENDS *_test.cpp)
if(GLINT_ROBUSTNESS_TESTS)
  add_executable(glint_robustness_tests ${GLINT_ROBUSTNESS_TESTS})
  target_include_directories(glint_robustness_tests PRIVATE ${PROJECT_SOURCE_DIR}/src)
  target_link_libraries(glint_robustness_tests PRIVATE glint GTest::gtest_main glint_warnings)
  gtest_discover_tests(glint_robustness_tests TEST_PREFIX robustness.
    PROPERTIES LABELS robustness TIMEOUT 300 DISCOVERY_TIMEOUT 60)
endif()

# The drop-in under several threads and without a context (programs linked to libOSMesa.so.8).
if(TARGET glint_gl)
  find_path(GLINT_ROBUSTNESS_OSMESA_INCLUDE GL/osmesa.h)
  add_executable(glint_gl_threads gl_threads.cpp)
  target_include_directories(glint_gl_threads PRIVATE ${GLINT_ROBUSTNESS_OSMESA_INCLUDE})
  target_link_libraries(glint_gl_threads PRIVATE glint_gl Threads::Threads glint_warnings)
  add_test(NAME robustness.gl.threads COMMAND glint_gl_threads 4 100)
  set_tests_properties(robustness.gl.threads PROPERTIES LABELS robustness TIMEOUT 600)

  add_executable(glint_gl_limits gl_limits.cpp)
  target_include_directories(glint_gl_limits PRIVATE ${GLINT_ROBUSTNESS_OSMESA_INCLUDE})
  target_link_libraries(glint_gl_limits PRIVATE glint_gl glint_warnings)
  add_test(NAME robustness.gl.limits COMMAND glint_gl_limits)
  set_tests_properties(robustness.gl.limits PROPERTIES LABELS robustness TIMEOUT 300)

  add_executable(glint_gl_no_context gl_no_context.cpp)
  target_include_directories(glint_gl_no_context PRIVATE ${GLINT_ROBUSTNESS_OSMESA_INCLUDE})
  target_link_libraries(glint_gl_no_context PRIVATE ${CMAKE_DL_LIBS} glint_warnings)
  add_dependencies(glint_gl_no_context glint_gl)
  add_test(NAME robustness.gl.no_context COMMAND glint_gl_no_context $<TARGET_FILE:glint_gl>)
  set_tests_properties(robustness.gl.no_context PROPERTIES LABELS robustness TIMEOUT 120)
endif()

# `make test`'s ThreadSanitizer subset (label sanitize): a second build of glint, the drop-in and
# the probes with -fsanitize=thread in <build>/tsan (fixture sanitize.tsan.build), then several
# contexts on several threads, each with 4 rasterizer workers, and the geometry probes at 4
# workers. The whole suite under both sanitizers is `make test-sanitize`. Not registered inside a
# sanitizer build itself.
# clang, as for the fuzzers: GCC 12 with sanitizers needs many CPU-minutes for src/texture/sampler.cpp.
find_program(GLINT_TSAN_CXX NAMES clang++-14 clang++)
find_program(GLINT_TSAN_C NAMES clang-14 clang)
if(TARGET glint_gl AND NOT GLINT_SANITIZE AND GLINT_TSAN_CXX AND GLINT_TSAN_C)
  set(tsanBuild ${CMAKE_BINARY_DIR}/tsan)
  add_test(NAME sanitize.tsan.build
    COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DBINARY_DIR=${tsanBuild}
      -DCXX=${GLINT_TSAN_CXX} -DC=${GLINT_TSAN_C} -P ${CMAKE_CURRENT_SOURCE_DIR}/build_tsan.cmake)
  set_tests_properties(sanitize.tsan.build PROPERTIES FIXTURES_SETUP glint_tsan LABELS sanitize TIMEOUT 1500)
  add_test(NAME sanitize.tsan.gl_threads COMMAND ${tsanBuild}/bin/glint_gl_threads 4 24)
  add_test(NAME sanitize.tsan.geometry_probes COMMAND ${tsanBuild}/bin/glint_robustness_tests)
  set_tests_properties(sanitize.tsan.gl_threads sanitize.tsan.geometry_probes PROPERTIES
    FIXTURES_REQUIRED glint_tsan LABELS sanitize TIMEOUT 900
    ENVIRONMENT "GLINT_THREADS=4;TSAN_OPTIONS=halt_on_error=1:second_deadlock_stack=1")
endif()
