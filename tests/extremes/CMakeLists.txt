# Numerical extremes on lavapipe against the converged CPU reference (README.md here).
add_executable(extremes_tests extreme_cases.cpp image_agreement.cpp extremes_test.cpp)
target_link_libraries(extremes_tests PRIVATE sdfc_render_test_support GTest::gtest_main)
gtest_discover_tests(extremes_tests PROPERTIES ENVIRONMENT "SDFC_DEVICE=cpu" DISCOVERY_TIMEOUT 60)
