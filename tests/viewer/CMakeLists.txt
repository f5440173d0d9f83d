find_package(nlohmann_json CONFIG REQUIRED)

# The viewer's parts without a window: scripts, the camera, the file watcher,
# the latency log, and the compile thread on lavapipe.
add_executable(viewer_tests
  script_test.cpp
  orbit_camera_test.cpp
  file_watcher_test.cpp
  latency_test.cpp
  live_compiler_test.cpp)
target_include_directories(viewer_tests PRIVATE "${PROJECT_SOURCE_DIR}/tests/runtime")
target_link_libraries(viewer_tests PRIVATE GTest::gtest_main sdfc_viewer sdfc_compiler sdfc_shader_files)  # the tests hold the viewer against the compiler's own camera model
gtest_discover_tests(viewer_tests PROPERTIES ENVIRONMENT "SDFC_DEVICE=cpu")

# sdfview itself in a window: under Xvfb (tools/install-deps.sh installs it).
add_executable(viewer_window_tests viewer_window_test.cpp)
target_link_libraries(viewer_window_tests PRIVATE GTest::gtest_main fmt::fmt-header-only nlohmann_json::nlohmann_json sdfc_ir)
target_compile_definitions(viewer_window_tests PRIVATE SDFVIEW_PATH="$<TARGET_FILE:sdfview>"
                                                       SDFR_PATH="$<TARGET_FILE:sdfr>")
add_dependencies(viewer_window_tests sdfview sdfr)
add_test(NAME viewer_window
         COMMAND xvfb-run -a -s "-screen 0 1024x768x24" $<TARGET_FILE:viewer_window_tests>)
set_tests_properties(viewer_window PROPERTIES ENVIRONMENT "SDFC_DEVICE=cpu" TIMEOUT 600)
