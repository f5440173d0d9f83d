# A project of someone else's that uses an installed sdfc: it finds the CMake
# package, compiles two scenes at build time with sdfc_add_scene() — one
# embedded in the program as a C array, one beside it as a .spv file — and
# dispatches them with its own Vulkan code, driven only by their reflection
# JSON. A second program compiles a scene at run time with the library API.
#
#   cmake -S examples/consumer -B consumer-build -G Ninja -DCMAKE_PREFIX_PATH=<sdfc's install prefix>
#   cmake --build consumer-build && consumer-build/render_scenes
cmake_minimum_required(VERSION 3.25)
project(sdfc_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(sdfc 0.1 CONFIG REQUIRED)
find_package(Vulkan REQUIRED)
find_package(nlohmann_json CONFIG REQUIRED)

add_executable(render_scenes render_scenes.cpp)
# Embedded: lantern_spirv.h declares lantern_spirv[] and LANTERN_SPIRV_REFLECTION.
sdfc_add_scene(render_scenes scenes/lantern.sdf HEADER lantern_spirv.h)
set(lantern_spv "${SDFC_SCENE_SPV}")
# A file beside the program, compiled with sdfc's own flags.
sdfc_add_scene(render_scenes scenes/ring.sdf OPTIONS -O --quality draft --target-env vulkan1.2)
target_compile_definitions(render_scenes PRIVATE RING_SPV="${SDFC_SCENE_SPV}" RING_REFLECTION="${SDFC_SCENE_REFLECTION}"
                                                 LANTERN_SPV="${lantern_spv}")
target_link_libraries(render_scenes PRIVATE Vulkan::Vulkan nlohmann_json::nlohmann_json)

add_executable(compile_at_runtime compile_at_runtime.cpp)
target_link_libraries(compile_at_runtime PRIVATE sdfc::compiler)
