# GPU (lavapipe here, with the validation layer) against the CPU reference.
add_executable(render_tests render_support.cpp render_test.cpp feature_render_test.cpp)
target_link_libraries(render_tests PRIVATE sdfc_runtime sdfc_reference sdfc_compiler sdfc_shader_files GTest::gtest_main)
target_compile_definitions(render_tests PRIVATE SDFC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(render_tests PROPERTIES ENVIRONMENT "SDFC_DEVICE=cpu" DISCOVERY_TIMEOUT 60)
