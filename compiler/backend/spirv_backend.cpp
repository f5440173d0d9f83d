#include "backend/spirv_backend.h"

#include <chrono>
#include <mutex>

#include <glslang/Public/ResourceLimits.h>
#include <glslang/Public/ShaderLang.h>
#include <glslang/SPIRV/GlslangToSpv.h>
#include <spirv-tools/libspirv.hpp>
#include <spirv-tools/optimizer.hpp>

#include "backend/unique_debug_names.h"

namespace sdfc::backend {

namespace {

spv_target_env tools_env(TargetEnv env) {
  switch (env) {
    case TargetEnv::Vulkan1_0: return SPV_ENV_VULKAN_1_0;
    case TargetEnv::Vulkan1_1: return SPV_ENV_VULKAN_1_1;
    case TargetEnv::Vulkan1_2: return SPV_ENV_VULKAN_1_2;
    case TargetEnv::Vulkan1_3: return SPV_ENV_VULKAN_1_3;
  }
  return SPV_ENV_VULKAN_1_1;
}

glslang::EShTargetClientVersion client_version(TargetEnv env) {
  switch (env) {
    case TargetEnv::Vulkan1_0: return glslang::EShTargetVulkan_1_0;
    case TargetEnv::Vulkan1_1: return glslang::EShTargetVulkan_1_1;
    case TargetEnv::Vulkan1_2: return glslang::EShTargetVulkan_1_2;
    case TargetEnv::Vulkan1_3: return glslang::EShTargetVulkan_1_3;
  }
  return glslang::EShTargetVulkan_1_1;
}

glslang::EShTargetLanguageVersion language_version(TargetEnv env) {
  switch (env) {
    case TargetEnv::Vulkan1_0: return glslang::EShTargetSpv_1_0;
    case TargetEnv::Vulkan1_1: return glslang::EShTargetSpv_1_3;
    case TargetEnv::Vulkan1_2: return glslang::EShTargetSpv_1_5;
    case TargetEnv::Vulkan1_3: return glslang::EShTargetSpv_1_6;
  }
  return glslang::EShTargetSpv_1_3;
}

double ms_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

// glslang keeps process-wide tables; initialise them once, thread-safely.
void ensure_glslang_initialized() {
  static std::once_flag once;
  std::call_once(once, [] { glslang::InitializeProcess(); });
}

}  // namespace

const char* name_of(TargetEnv env) {
  switch (env) {
    case TargetEnv::Vulkan1_0: return "vulkan1.0";
    case TargetEnv::Vulkan1_1: return "vulkan1.1";
    case TargetEnv::Vulkan1_2: return "vulkan1.2";
    case TargetEnv::Vulkan1_3: return "vulkan1.3";
  }
  return "vulkan1.1";
}

std::uint32_t spirv_version(TargetEnv env) { return static_cast<std::uint32_t>(language_version(env)); }

std::string validate_spirv(std::span<const std::uint32_t> words, TargetEnv env) {
  spvtools::SpirvTools tools(tools_env(env));
  std::string messages;
  tools.SetMessageConsumer([&messages](spv_message_level_t, const char*, const spv_position_t& pos, const char* text) {
    messages += "word " + std::to_string(pos.index) + ": " + text + "\n";
  });
  if (tools.Validate(words.data(), words.size())) return {};
  return messages.empty() ? std::string("spirv-val rejected the module\n") : messages;
}

std::string disassemble(std::span<const std::uint32_t> words) {
  // The newest environment reads every version sdfc writes.
  spvtools::SpirvTools tools(SPV_ENV_VULKAN_1_3);
  std::string text;
  if (!tools.Disassemble(words.data(), words.size(), &text,
                         SPV_BINARY_TO_TEXT_OPTION_FRIENDLY_NAMES | SPV_BINARY_TO_TEXT_OPTION_INDENT))
    return "; disassembly failed\n";
  return text;
}

SpirvResult glsl_to_spirv(std::string_view glsl, const SpirvOptions& options) {
  ensure_glslang_initialized();
  SpirvResult result;
  auto start = std::chrono::steady_clock::now();

  glslang::TShader shader(EShLangCompute);
  const char* text = glsl.data();
  const int length = static_cast<int>(glsl.size());
  const char* name = "scene.comp";
  shader.setStringsWithLengthsAndNames(&text, &length, &name, 1);
  shader.setEnvInput(glslang::EShSourceGlsl, EShLangCompute, glslang::EShClientVulkan, 100);
  shader.setEnvClient(glslang::EShClientVulkan, client_version(options.target_env));
  shader.setEnvTarget(glslang::EShTargetSpv, language_version(options.target_env));
  const auto messages = static_cast<EShMessages>(EShMsgSpvRules | EShMsgVulkanRules);
  if (!shader.parse(GetDefaultResources(), 450, false, messages)) {
    result.error = std::string(shader.getInfoLog()) + shader.getInfoDebugLog();
    return result;
  }
  glslang::TProgram program;
  program.addShader(&shader);
  if (!program.link(messages)) {
    result.error = std::string(program.getInfoLog()) + program.getInfoDebugLog();
    return result;
  }
  glslang::SpvOptions spv_options;
  spv_options.disableOptimizer = true;  // SPIRV-Tools runs below, timed on its own
  spv_options.validate = false;
  spv::SpvBuildLogger logger;
  glslang::GlslangToSpv(*program.getIntermediate(EShLangCompute), result.words, &logger, &spv_options);
  make_debug_names_unique(result.words);
  result.glslang_ms = ms_since(start);

  if (options.optimize) {
    start = std::chrono::steady_clock::now();
    spvtools::Optimizer optimizer(tools_env(options.target_env));
    std::string opt_messages;
    optimizer.SetMessageConsumer([&opt_messages](spv_message_level_t level, const char*, const spv_position_t&, const char* m) {
      if (level <= SPV_MSG_ERROR) opt_messages += std::string(m) + "\n";
    });
    // Function-local passes only. spirv-opt's performance recipe inlines
    // scene_distance() into all of its ~10 call sites and then optimizes the
    // result: for a 256-object grid that took 3.7 s and made the module 5x
    // larger (1.56 MB), growing faster than the scene. The GPU driver inlines
    // anyway. What is left turns glslang's locals and argument copies into
    // SSA values and drops dead code. CCP and redundancy elimination were
    // here too: they cost a third of spirv-opt's time on grid1024 and saved
    // 0.03 % of its size (0.6 % of showcase's), which the driver gets anyway.
    optimizer.RegisterPass(spvtools::CreateLocalSingleBlockLoadStoreElimPass())
        .RegisterPass(spvtools::CreateLocalSingleStoreElimPass())
        .RegisterPass(spvtools::CreateSSARewritePass())
        .RegisterPass(spvtools::CreateSimplificationPass())
        .RegisterPass(spvtools::CreateAggressiveDCEPass());
    // The optimizer's own check of its input repeats the validation that the
    // output gets below; glslang's output is checked there, after the passes.
    spvtools::OptimizerOptions optimizer_options;
    optimizer_options.set_run_validator(false);
    std::vector<std::uint32_t> optimized;
    if (!optimizer.Run(result.words.data(), result.words.size(), &optimized, optimizer_options)) {
      result.error = "spirv-opt failed:\n" + opt_messages;
      result.words.clear();
      return result;
    }
    result.words = std::move(optimized);
    result.optimize_ms = ms_since(start);
  }

  start = std::chrono::steady_clock::now();
  result.error = validate_spirv(result.words, options.target_env);
  if (!result.error.empty()) {
    result.error = "spirv-val: " + result.error;
    result.words.clear();
  }
  result.validate_ms = ms_since(start);
  return result;
}

}  // namespace sdfc::backend
