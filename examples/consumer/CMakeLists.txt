# A project of someone else's that uses an installed sdfc: it finds the CMake
# package, compiles three scenes at build time with sdfc_add_scene() — one
# embedded in the program as a C array, two beside it as .spv files, one of
# them with a scene buffer — and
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
set(ring_spv "${SDFC_SCENE_SPV}")
set(ring_reflection "${SDFC_SCENE_REFLECTION}")
# 48 objects as a scene grid: its words go beside the shader (field.spv.scene),
# bound at the binding the reflection names.
sdfc_add_scene(render_scenes scenes/field.sdf OPTIONS --scene-grids always)
target_compile_definitions(render_scenes PRIVATE LANTERN_SPV="${lantern_spv}" RING_SPV="${ring_spv}" RING_REFLECTION="${ring_reflection}"
                                                 FIELD_SPV="${SDFC_SCENE_SPV}" FIELD_REFLECTION="${SDFC_SCENE_REFLECTION}")
target_link_libraries(render_scenes PRIVATE Vulkan::Vulkan nlohmann_json::nlohmann_json)

add_executable(compile_at_runtime compile_at_runtime.cpp)
target_link_libraries(compile_at_runtime PRIVATE sdfc::compiler)
