# Comparing a render with the CPU reference: the error metrics of the sweep
# (bench/sweep.cpp) and of the quality-knob render tests, and a scene file's
# reference picture for a tool that compiles through the public API.
add_library(sdfc_accuracy STATIC error_metrics.cpp render_comparison.cpp scene_reference.cpp)
target_include_directories(sdfc_accuracy PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_compile_features(sdfc_accuracy PUBLIC cxx_std_20)
target_link_libraries(sdfc_accuracy PUBLIC sdfc_ir sdfc_reference sdfc_runtime PRIVATE sdfc_compiler sdfc_shader_files)
