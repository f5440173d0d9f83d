# The benchmark's sweep and sdfr's statistics, run as a user runs them.
add_executable(bench_cli_tests sweep_cli_test.cpp)
target_include_directories(bench_cli_tests PRIVATE "${PROJECT_SOURCE_DIR}/tests/support")
target_link_libraries(bench_cli_tests PRIVATE nlohmann_json::nlohmann_json GTest::gtest_main)
target_compile_definitions(bench_cli_tests PRIVATE
  SDFC_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  SDFC_BENCH="$<TARGET_FILE:sdfc-bench>"
  SDFR="$<TARGET_FILE:sdfr>"
  SDFC="$<TARGET_FILE:sdfc>")
add_dependencies(bench_cli_tests sdfc-bench sdfr sdfc)
gtest_discover_tests(bench_cli_tests PROPERTIES ENVIRONMENT "SDFC_DEVICE=cpu" DISCOVERY_TIMEOUT 60)
