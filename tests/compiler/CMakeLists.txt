add_executable(compiler_tests
  lexer_test.cpp
  parser_test.cpp
  lower_test.cpp
  view_checks_test.cpp
  diagnostics_test.cpp
  diagnostic_codes_test.cpp
  ir_test.cpp
  passes_test.cpp
  codegen_test.cpp
  primitives_test.cpp
  golden_test.cpp
  cli_test.cpp
  modifiers_test.cpp
  lipschitz_test.cpp
  quality_test.cpp
  limits_test.cpp
  expressions_test.cpp
  shapes_test.cpp
  includes_test.cpp
  messages_test.cpp
  scene_sidecar_test.cpp
  spirv_backend_test.cpp
  grid_test.cpp
  api_test.cpp
  knob_table_test.cpp
  shell_includes_test.cpp
  scene_helpers.cpp)
target_link_libraries(compiler_tests PRIVATE sdfc_compiler sdfc_shell sdfc_reference GTest::gtest_main nlohmann_json::nlohmann_json SPIRV-Tools-static)
target_include_directories(compiler_tests PRIVATE "${PROJECT_SOURCE_DIR}/tests/support")
target_compile_definitions(compiler_tests PRIVATE
  SDFC_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  SDFC_BINARY="$<TARGET_FILE:sdfc>"
  SDFR_BINARY="$<TARGET_FILE:sdfr>"
  SDFVIEW_BINARY="$<TARGET_FILE:sdfview>"
  SDFC_BENCH_BINARY="$<TARGET_FILE:sdfc-bench>")
# knob_table_test runs every tool's flag parser.
add_dependencies(compiler_tests sdfc sdfr sdfview sdfc-bench)
gtest_discover_tests(compiler_tests WORKING_DIRECTORY "${PROJECT_SOURCE_DIR}")

# The README's library-API example, cut from the README at configure time,
# built and run as written: the documented code cannot rot.
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${PROJECT_SOURCE_DIR}/README.md")
file(READ "${PROJECT_SOURCE_DIR}/README.md" readme)
string(FIND "${readme}" "**The library API.**" at)
if(at EQUAL -1)
  message(FATAL_ERROR "README.md: no **The library API.** paragraph")
endif()
string(SUBSTRING "${readme}" ${at} -1 readme)
string(FIND "${readme}" "```cpp\n" at)
math(EXPR at "${at} + 7")
string(SUBSTRING "${readme}" ${at} -1 readme)
string(FIND "${readme}" "```" end)
string(SUBSTRING "${readme}" 0 ${end} readme_example)
# CONFIGURE writes only when the text changed (no rebuild on every configure).
file(CONFIGURE OUTPUT "${CMAKE_CURRENT_BINARY_DIR}/readme_api_example.cpp" CONTENT "${readme_example}" @ONLY)
add_executable(readme_api_example "${CMAKE_CURRENT_BINARY_DIR}/readme_api_example.cpp")
target_link_libraries(readme_api_example PRIVATE sdfc_compiler)
add_test(NAME readme_api_example_runs COMMAND readme_api_example)
