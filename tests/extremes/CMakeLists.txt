# Numerical extremes on lavapipe against the converged CPU reference (README.md here).
# Image agreement ("more than one pixel off") is shared with tests/differential.
add_library(sdfc_image_agreement STATIC image_agreement.cpp)
target_include_directories(sdfc_image_agreement PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(sdfc_image_agreement PUBLIC sdfc_runtime sdfc_reference)
add_executable(extremes_tests extreme_cases.cpp extremes_test.cpp scale_invariance_test.cpp)
target_link_libraries(extremes_tests PRIVATE sdfc_render_test_support sdfc_image_agreement GTest::gtest_main)
gtest_discover_tests(extremes_tests PROPERTIES ENVIRONMENT "SDFC_DEVICE=cpu" DISCOVERY_TIMEOUT 60)
