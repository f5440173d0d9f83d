add_executable(runtime_tests
  dispatch_test.cpp
  image_output_test.cpp
  spirv_file_test.cpp
  vulkan_context_test.cpp)
target_link_libraries(runtime_tests PRIVATE GTest::gtest_main sdfc_runtime sdfc_compiler sdfc_shader_files)
# lavapipe: deterministic, and present on every build machine.
gtest_discover_tests(runtime_tests PROPERTIES ENVIRONMENT "SDFC_DEVICE=cpu")
