# The thin Vulkan runtime: device setup, one compute pipeline, dispatch + readback, PNG output.
add_library(sdfc_runtime STATIC
  compute_pipeline.cpp
  frame_sequence.cpp
  image_output.cpp
  keep_libraries_loaded.cpp
  render_stats.cpp
  renderer.cpp
  spirv_file.cpp
  timing_stats.cpp
  vulkan_check.cpp
  vulkan_context.cpp)
target_include_directories(sdfc_runtime PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_compile_features(sdfc_runtime PUBLIC cxx_std_20)  # std::span in the public headers
# Header-only fmt: the binaries are carried to machines without libfmt.
target_link_libraries(sdfc_runtime
  PUBLIC Vulkan::Vulkan
  PRIVATE fmt::fmt-header-only sdfc_shader_files sdfc_io ${CMAKE_DL_LIBS})

add_executable(sdfr sdfr_main.cpp)
target_link_libraries(sdfr PRIVATE
  sdfc_runtime sdfc_api sdfc_io sdfc_shell sdfc_shader_files fmt::fmt-header-only)
