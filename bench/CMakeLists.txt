# sdfc-bench: GPU time, evaluations per pixel, compile-time split and SPIR-V
# size over a fixed set of generated scenes (see README.md).
add_executable(sdfc-bench
  bench_main.cpp
  plot.cpp
  results.cpp
  targets.cpp
  scenes.cpp
  sweep.cpp
  variants.cpp
  warm_up.cpp)
target_include_directories(sdfc-bench PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(sdfc-bench PRIVATE
  sdfc_runtime sdfc_compiler sdfc_accuracy sdfc_reference sdfc_shader_files fmt::fmt-header-only CLI11::CLI11
  nlohmann_json::nlohmann_json)

if(SDFC_BUILD_TESTS)
  # End to end on lavapipe with the validation layer: two small scenes, tiny
  # images, so the benchmark keeps working as the compiler changes.
  add_test(NAME bench_smoke
           COMMAND sdfc-bench --quick --validation --device cpu --scenes seed,grid16 --sizes 64x48
                   --out "${CMAKE_CURRENT_BINARY_DIR}/smoke")
endif()
