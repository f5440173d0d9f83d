# The interpreter backend: the scene buffer's encoding, the CLIs, and the
# generic shader's renders against the specialized shader's on lavapipe (with
# the validation layer). The context and the specialized-render helpers are
# tests/render's render_support, linked in.
add_executable(interpreter_tests
  "${PROJECT_SOURCE_DIR}/tests/render/render_support.cpp"
  interpreter_support.cpp
  encoding_test.cpp
  interpreter_render_test.cpp)
target_include_directories(interpreter_tests PRIVATE "${PROJECT_SOURCE_DIR}/tests/render")
target_link_libraries(interpreter_tests PRIVATE sdfc_runtime sdfc_reference sdfc_compiler sdfc_shader_files GTest::gtest_main)
target_compile_definitions(interpreter_tests PRIVATE
  SDFC_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  SDFC_BINARY="$<TARGET_FILE:sdfc>"
  SDFR_BINARY="$<TARGET_FILE:sdfr>")
add_dependencies(interpreter_tests sdfc sdfr)
gtest_discover_tests(interpreter_tests PROPERTIES ENVIRONMENT "SDFC_DEVICE=cpu" DISCOVERY_TIMEOUT 60)
