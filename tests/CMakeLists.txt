find_package(GTest CONFIG REQUIRED)
include(GoogleTest)

add_subdirectory(compiler)
add_subdirectory(reference)
add_subdirectory(runtime)
add_subdirectory(render)
add_subdirectory(interpreter)
add_subdirectory(extremes)
