add_executable(runtime_tests
  dispatch_test.cpp
  image_output_test.cpp
  spirv_file_test.cpp
  vulkan_context_test.cpp)
target_link_libraries(runtime_tests PRIVATE GTest::gtest_main sdfc_runtime sdfc_compiler sdfc_shader_files)
# lavapipe: deterministic, and present on every build machine.
gtest_discover_tests(runtime_tests PROPERTIES ENVIRONMENT "SDFC_DEVICE=cpu")

# The programs themselves under injected faults (a lost device, no memory).
add_executable(runtime_fault_tests faults_test.cpp)
target_include_directories(runtime_fault_tests PRIVATE "${PROJECT_SOURCE_DIR}/tests/support")
target_link_libraries(runtime_fault_tests PRIVATE GTest::gtest_main)
target_compile_definitions(runtime_fault_tests PRIVATE
  SDFC_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  SDFR="$<TARGET_FILE:sdfr>"
  SDFVIEW="$<TARGET_FILE:sdfview>")
add_dependencies(runtime_fault_tests sdfr sdfview)
gtest_discover_tests(runtime_fault_tests PROPERTIES ENVIRONMENT "SDFC_DEVICE=cpu")

# sdfr's animations: --time, --animate to numbered PNGs and, through ffmpeg, to clips.
add_executable(animation_cli_tests animation_cli_test.cpp)
target_include_directories(animation_cli_tests PRIVATE "${PROJECT_SOURCE_DIR}/tests/support")
target_link_libraries(animation_cli_tests PRIVATE GTest::gtest_main)
target_compile_definitions(animation_cli_tests PRIVATE SDFR="$<TARGET_FILE:sdfr>")
add_dependencies(animation_cli_tests sdfr)
gtest_discover_tests(animation_cli_tests PROPERTIES ENVIRONMENT "SDFC_DEVICE=cpu")
