# sdfc-bench: GPU time, evaluations per pixel, compile-time split and SPIR-V
# size over a fixed set of generated scenes (see README.md).
add_executable(sdfc-bench
  bench_main.cpp
  results.cpp
  targets.cpp
  scenes.cpp
  sweep.cpp
  variants.cpp
  warm_up.cpp)
target_include_directories(sdfc-bench PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(sdfc-bench PRIVATE
  sdfc_runtime sdfc_compiler sdfc_accuracy sdfc_reference sdfc_shader_files sdfc_shell fmt::fmt-header-only
  nlohmann_json::nlohmann_json)

if(SDFC_BUILD_TESTS)
  # End to end on lavapipe with the validation layer: two small scenes, tiny
  # images, so the benchmark keeps working as the compiler changes.
  # Then its plot, drawn by matplotlib from results.json.
  add_test(NAME bench_smoke
           COMMAND sh -c "$<TARGET_FILE:sdfc-bench> --quick --validation --device cpu --scenes seed,grid16 --sizes 64x48 \
--out '${CMAKE_CURRENT_BINARY_DIR}/smoke' && rm -f '${CMAKE_CURRENT_BINARY_DIR}/smoke/gpu_time_vs_primitives.png' && \
/usr/bin/python3 '${PROJECT_SOURCE_DIR}/bench/plot-bench.py' '${CMAKE_CURRENT_BINARY_DIR}/smoke/results.json' && \
test -s '${CMAKE_CURRENT_BINARY_DIR}/smoke/gpu_time_vs_primitives.png'")
endif()

if(SDFC_BUILD_TESTS)
  # The sweep and its plot as a user runs them (two knobs, a tiny image).
  add_test(NAME sweep_plot_smoke
           COMMAND sh -c "$<TARGET_FILE:sdfc-bench> sweep '${PROJECT_SOURCE_DIR}/examples/blends.sdf' --device cpu --validation \
--size 48x36 --frames 1 --warmup 0 --normals central,forward --out '${CMAKE_CURRENT_BINARY_DIR}/sweep-smoke' > /dev/null && \
/usr/bin/python3 '${PROJECT_SOURCE_DIR}/bench/plot-sweep.py' '${CMAKE_CURRENT_BINARY_DIR}/sweep-smoke/sweep.json' && \
test -s '${CMAKE_CURRENT_BINARY_DIR}/sweep-smoke/sweep.png'")
endif()
