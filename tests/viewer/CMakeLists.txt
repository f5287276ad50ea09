# The live viewer under Xvfb (label `viewer`): needs the viewer (SDL2) and Xvfb, xdotool and xwd
# (scripts/setup.sh installs them).
if(TARGET glint_viewer AND TARGET glint_cli)
  add_executable(glint_image_compare image_compare.cpp)
  target_link_libraries(glint_image_compare PRIVATE glint_io glint_warnings)
  add_test(NAME viewer_xvfb
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/viewer_test.sh $<TARGET_FILE:glint_cli> $<TARGET_FILE:glint_image_compare>
                   ${CMAKE_CURRENT_BINARY_DIR}/out)
  set_tests_properties(viewer_xvfb PROPERTIES LABELS viewer TIMEOUT 180)
endif()
# `glint demo --view / --stats` (no window needed).
if(TARGET glint_cli AND TARGET glint_image_compare)
  add_test(NAME cli_demo_views
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/demo_view_test.sh $<TARGET_FILE:glint_cli> $<TARGET_FILE:glint_image_compare>
                   ${CMAKE_CURRENT_BINARY_DIR}/out_demo)
  set_tests_properties(cli_demo_views PROPERTIES LABELS "unit;viewer" TIMEOUT 180)
endif()
