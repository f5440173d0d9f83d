# The IR and what every stage shares: diagnostics, the IR with its verifier
# and printer, and the analyses over it (the compiler's own field evaluator
# among them). The CPU reference builds on this alone; no product code links
# the reference: tests, accuracy/ and the bench do.
add_library(sdfc_ir STATIC
  diag/source.cpp
  diag/codes.cpp
  diag/diagnostics.cpp
  diag/diagnostics_json.cpp
  ir/ir.cpp
  ir/live_expr.cpp
  ir/op_info.cpp
  ir/primitives.cpp
  ir/affine.cpp
  ir/camera_rays.cpp
  ir/render_quality.cpp
  ir/printer.cpp
  ir/verifier.cpp
  analysis/bounds.cpp
  analysis/field.cpp
  analysis/lipschitz.cpp
  analysis/representable.cpp
)
target_include_directories(sdfc_ir PUBLIC "$<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>")
target_link_libraries(sdfc_ir PUBLIC fmt::fmt-header-only PRIVATE nlohmann_json::nlohmann_json)

add_library(sdfc_compiler STATIC
  syntax/lexer.cpp
  syntax/parser.cpp
  syntax/includes.cpp
  lower/expressions.cpp
  lower/property_reader.cpp
  lower/primitives.cpp
  lower/modifiers.cpp
  lower/settings_blocks.cpp
  lower/lower.cpp
  passes/rewrite.cpp
  passes/fuse_transforms.cpp
  passes/zero_blends.cpp
  passes/fit_to_view.cpp
  passes/camera_relative.cpp
  passes/local_step_scale.cpp
  passes/step_scale.cpp
  passes/distortion_guards.cpp
  passes/simplify.cpp
  passes/union_bvh.cpp
  passes/pipeline.cpp
  codegen/glsl_literals.cpp
  codegen/primitive_calls.cpp
  codegen/point_expressions.cpp
  codegen/gradient_emitter.cpp
  codegen/half_precision.cpp
  codegen/sdf_emitter.cpp
  codegen/union_running_min.cpp
  codegen/union_table.cpp
  codegen/union_grid.cpp
  codegen/scene_table.cpp
  codegen/grid_build.cpp
  codegen/scene_grid.cpp
  codegen/glsl_codegen.cpp
  codegen/shader_frame.cpp
  codegen/scene_constants.cpp
  backend/spirv_backend.cpp
  backend/unique_debug_names.cpp
  backend/spirv_instructions.cpp
  backend/interpreter/scene_encoding.cpp
  backend/interpreter/interpreter_shader.cpp
  driver/compile.cpp
  driver/deep_stack.cpp
  driver/depfile.cpp
  driver/reflection.cpp
  driver/spirv_formats.cpp
  driver/parameter_values.cpp
  driver/scene_sidecar.cpp
  driver/quality_overrides.cpp
  driver/view_checks.cpp
  api/api.cpp
)
# The public API header (<sdfc/sdfc.h>) is installed; the stages' headers are not.
target_include_directories(sdfc_compiler PUBLIC "$<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>"
                                                "$<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>" "$<INSTALL_INTERFACE:include>")
target_link_libraries(sdfc_compiler
  PUBLIC sdfc_ir fmt::fmt-header-only
  PRIVATE Threads::Threads nlohmann_json::nlohmann_json sdfc_shader_files glslang::glslang glslang::SPIRV glslang::glslang-default-resource-limits
          SPIRV-Tools-opt SPIRV-Tools-static)

# What a program outside the compiler may use: the public header and the
# library behind it, as the installed package's sdfc::compiler offers them.
# The stages' headers are not on its include path, so a shell (sdfr, sdfview)
# that includes one does not build.
add_library(sdfc_api INTERFACE)
target_include_directories(sdfc_api INTERFACE "${PROJECT_SOURCE_DIR}/include")
target_link_libraries(sdfc_api INTERFACE "$<LINK_ONLY:sdfc_compiler>")

add_executable(sdfc cli/sdfc_main.cpp)
target_link_libraries(sdfc PRIVATE sdfc_compiler sdfc_io sdfc_shell fmt::fmt-header-only)
