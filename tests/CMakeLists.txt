find_package(GTest CONFIG REQUIRED)
include(GoogleTest)

add_subdirectory(compiler)
add_subdirectory(reference)
add_subdirectory(accuracy)
add_subdirectory(runtime)
add_subdirectory(render)
add_subdirectory(interpreter)
add_subdirectory(extremes)
add_subdirectory(differential)
add_subdirectory(viewer)
add_subdirectory(bench)
add_subdirectory(editors)
add_subdirectory(schemas)
if(SDFC_SANITIZE)
  add_subdirectory(sanitizers)
endif()
# examples/consumer built against sdfc installed into a fresh prefix, run on the
# Vulkan device, and its incremental rebuilds checked; then sdfr and sdfview
# built against that prefix alone (tests/shells) and run (tools/test-consumer.sh).
# Not in sanitizer builds: their libraries need the sanitizer runtime at every link.
if(NOT SDFC_SANITIZE AND NOT SDFC_FUZZ)
  add_test(NAME consumer_builds_from_installed_package
           COMMAND bash "${PROJECT_SOURCE_DIR}/tools/test-consumer.sh" "${PROJECT_BINARY_DIR}" "${CMAKE_CURRENT_BINARY_DIR}/consumer")
  set_tests_properties(consumer_builds_from_installed_package PROPERTIES RUN_SERIAL TRUE)
endif()
