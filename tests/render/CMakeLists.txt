# GPU (lavapipe here, with the validation layer) against the CPU reference.
# The support (one validated context, compile + render, the reference
# comparison) is shared with the extremes suite.
add_library(sdfc_render_test_support STATIC render_support.cpp)
target_include_directories(sdfc_render_test_support PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(sdfc_render_test_support PUBLIC sdfc_runtime sdfc_reference sdfc_compiler sdfc_shader_files GTest::gtest)
target_compile_definitions(sdfc_render_test_support PUBLIC SDFC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_executable(render_tests render_test.cpp feature_render_test.cpp quality_knob_test.cpp analytic_normals_test.cpp
                            field_probe_test.cpp shading_artefacts_test.cpp live_shading_test.cpp)
target_link_libraries(render_tests PRIVATE sdfc_render_test_support sdfc_accuracy GTest::gtest_main)
gtest_discover_tests(render_tests PROPERTIES ENVIRONMENT "SDFC_DEVICE=cpu" DISCOVERY_TIMEOUT 60)
