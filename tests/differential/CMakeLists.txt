# Differential testing: generated scenes in every form (-O, -O0, the
# interpreter) against the CPU reference, on lavapipe with validation.
add_library(sdfc_differential STATIC scene_generator.cpp differential.cpp reducer.cpp)
target_include_directories(sdfc_differential PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(sdfc_differential PUBLIC sdfc_compiler sdfc_runtime sdfc_reference sdfc_image_agreement
                                        sdfc_shader_files fmt::fmt-header-only)

# The bounded pass CI runs, the reducer, and the reduced scenes it found.
add_executable(differential_tests differential_test.cpp reducer_test.cpp)
target_link_libraries(differential_tests PRIVATE sdfc_differential GTest::gtest_main)
target_compile_definitions(differential_tests PRIVATE SDFC_FOUND_DIR="${CMAKE_CURRENT_SOURCE_DIR}/found")
gtest_discover_tests(differential_tests PROPERTIES ENVIRONMENT "SDFC_DEVICE=cpu" DISCOVERY_TIMEOUT 60)

# The longer run as one command: sdfc-difftest --seeds 0-10000.
add_executable(sdfc-difftest difftest_main.cpp)
target_link_libraries(sdfc-difftest PRIVATE sdfc_differential CLI11::CLI11 nlohmann_json::nlohmann_json)
