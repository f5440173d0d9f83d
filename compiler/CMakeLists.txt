add_library(sdfc_compiler STATIC
  diag/source.cpp
  diag/diagnostics.cpp
  syntax/lexer.cpp
  syntax/parser.cpp
  ir/ir.cpp
  ir/op_info.cpp
  ir/primitives.cpp
  ir/affine.cpp
  ir/camera_rays.cpp
  ir/printer.cpp
  ir/verifier.cpp
  lower/property_reader.cpp
  lower/primitives.cpp
  lower/modifiers.cpp
  lower/lower.cpp
  passes/rewrite.cpp
  passes/fuse_transforms.cpp
  passes/zero_blends.cpp
  passes/camera_relative.cpp
  passes/local_step_scale.cpp
  passes/step_scale.cpp
  passes/distortion_guards.cpp
  passes/simplify.cpp
  passes/union_bvh.cpp
  passes/pipeline.cpp
  analysis/bounds.cpp
  analysis/lipschitz.cpp
  codegen/glsl_literals.cpp
  codegen/primitive_calls.cpp
  codegen/sdf_emitter.cpp
  codegen/scene_table.cpp
  codegen/glsl_codegen.cpp
  backend/spirv_backend.cpp
  backend/unique_debug_names.cpp
  backend/spirv_instructions.cpp
  backend/interpreter/scene_encoding.cpp
  backend/interpreter/interpreter_shader.cpp
  driver/compile.cpp
  driver/output_file.cpp
  driver/parameter_values.cpp
)
target_include_directories(sdfc_compiler PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(sdfc_compiler
  PUBLIC fmt::fmt-header-only
  PRIVATE sdfc_shader_files glslang::glslang glslang::SPIRV glslang::glslang-default-resource-limits
          SPIRV-Tools-opt SPIRV-Tools-static)

add_executable(sdfc cli/sdfc_main.cpp)
target_link_libraries(sdfc PRIVATE sdfc_compiler CLI11::CLI11)
