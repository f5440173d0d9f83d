# sdfview, the hot-reload viewer: a thin shell (sdfview_main.cpp) over
# sdfc_viewer, which is the live-editing machinery over the compiler and the
# runtime. The window, swapchain and overlay need GLFW and Dear ImGui; the
# rest (file watching, background compiles, camera, scripts) does not.
find_package(glfw3 CONFIG REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
find_package(nlohmann_json CONFIG REQUIRED)

# Debian ships Dear ImGui's core as libimgui.a and its platform/renderer
# backends only as sources: build the two we use from there.
set(SDFC_IMGUI_BACKENDS_DIR "/usr/share/doc/libimgui-dev/examples/backends"
    CACHE PATH "Dear ImGui backend sources (imgui_impl_glfw.cpp, imgui_impl_vulkan.cpp)")
add_library(sdfc_imgui_backends STATIC
  "${SDFC_IMGUI_BACKENDS_DIR}/imgui_impl_glfw.cpp"
  "${SDFC_IMGUI_BACKENDS_DIR}/imgui_impl_vulkan.cpp")
target_include_directories(sdfc_imgui_backends SYSTEM PUBLIC /usr/include/imgui/backends)
target_compile_options(sdfc_imgui_backends PRIVATE -w)  # not our code
target_link_libraries(sdfc_imgui_backends PUBLIC PkgConfig::IMGUI glfw Vulkan::Vulkan)

add_library(sdfc_viewer STATIC
  file_watcher.cpp
  live_compiler.cpp
  scene_facts.cpp
  orbit_camera.cpp
  script.cpp
  latency.cpp
  window.cpp
  swapchain.cpp
  overlay.cpp
  viewer.cpp)
target_include_directories(sdfc_viewer PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(sdfc_viewer
  PUBLIC sdfc_runtime sdfc_api sdfc_shell
  PUBLIC nlohmann_json::nlohmann_json
  PRIVATE sdfc_imgui_backends sdfc_shader_files fmt::fmt-header-only Threads::Threads)

add_executable(sdfview sdfview_main.cpp)
target_link_libraries(sdfview PRIVATE sdfc_viewer sdfc_shell fmt::fmt-header-only)
