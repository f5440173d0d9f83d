add_executable(reference_tests
  scenes.cpp
  dual_test.cpp
  primitive_test.cpp
  primitive_catalogue_test.cpp
  gradient_test.cpp
  csg_test.cpp
  transform_test.cpp
  analytic_test.cpp
  tracer_test.cpp
  operators_test.cpp
  camera_relative_test.cpp
  analysis_field_test.cpp)
target_link_libraries(reference_tests PRIVATE GTest::gtest_main sdfc_reference sdfc_compiler)
gtest_discover_tests(reference_tests)
target_compile_definitions(reference_tests PRIVATE SDFC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
