// The shader/sidecar pairing (driver/scene_sidecar.h) and the interface check
// sdfr applies to a .spv (backend/spirv_instructions.h).
#include <gtest/gtest.h>

#include <cstddef>
#include <string>
#include <vector>

#include "backend/spirv_backend.h"
#include "backend/spirv_instructions.h"
#include "driver/compile.h"
#include "driver/scene_sidecar.h"

namespace sdfc {
namespace {

CompileOutput interpreted(const std::string& source) {
  CompileOptions options;
  options.backend = Backend::Interpret;
  CompileOutput out = compile_source("s.sdf", source, options);
  EXPECT_TRUE(out.ok) << out.diagnostics;
  return out;
}

std::vector<std::byte> bytes_of(const std::vector<char>& v) {
  const auto* b = reinterpret_cast<const std::byte*>(v.data());
  return {b, b + v.size()};
}

bool has(const std::string& text, const std::string& what) { return text.find(what) != std::string::npos; }

TEST(SceneSidecar, APairReadsBackAndTheTaggedShaderStaysValid) {
  CompileOutput out = interpreted("sphere { }\nbox { position 2 0 0 }");
  PairedOutputs paired = pair_with_sidecar(out.spirv, out.scene_buffer);
  EXPECT_EQ(backend::validate_spirv(paired.spirv), "");
  EXPECT_TRUE(backend::source_extension(paired.spirv, "sdfc-scene ").has_value());
  SidecarRead read = read_sidecar(bytes_of(paired.sidecar), paired.spirv, "s.spv.scene", "s.spv");
  EXPECT_EQ(read.error, "");
  EXPECT_EQ(read.payload, out.scene_buffer);
}

// Each way a sidecar goes wrong is refused, and the message names the file to blame.
TEST(SceneSidecar, StaleTruncatedDamagedAndForeignSidecarsAreRefused) {
  CompileOutput a = interpreted("sphere { }\nbox { position 2 0 0 }");
  CompileOutput b = interpreted("sphere { radius 0.5 }");
  PairedOutputs pa = pair_with_sidecar(a.spirv, a.scene_buffer), pb = pair_with_sidecar(b.spirv, b.scene_buffer);
  auto error = [&](const std::vector<std::byte>& file, const std::vector<std::uint32_t>& spirv) {
    return read_sidecar(file, spirv, "s.spv.scene", "s.spv").error;
  };
  EXPECT_TRUE(has(error(bytes_of(pb.sidecar), pa.spirv), "'s.spv' and 's.spv.scene' come from different compiles"));
  EXPECT_TRUE(has(error(bytes_of(pa.sidecar), a.spirv), "come from different compiles"));  // an untagged shader
  std::vector<std::byte> truncated = bytes_of(pa.sidecar);
  truncated.resize(truncated.size() - 4);
  EXPECT_TRUE(has(error(truncated, pa.spirv), "'s.spv.scene' is truncated or damaged"));
  std::vector<std::byte> damaged = bytes_of(pa.sidecar);
  damaged.back() ^= std::byte{1};
  EXPECT_TRUE(has(error(damaged, pa.spirv), "'s.spv.scene' is damaged"));
  std::vector<std::byte> other_version = bytes_of(pa.sidecar);
  other_version[8] = std::byte{7};
  EXPECT_TRUE(has(error(other_version, pa.spirv), "is scene format 7"));
  EXPECT_TRUE(has(error(std::vector<std::byte>(3, std::byte{0}), pa.spirv), "is not a scene file written by sdfc"));
}

TEST(SpirvInterface, ForeignComputeShadersAreTold) {
  EXPECT_TRUE(backend::has_sdfc_interface(interpreted("sphere { }").spirv));
  backend::SpirvResult foreign = backend::glsl_to_spirv(
      "#version 450\nlayout(local_size_x = 1) in;\nlayout(std430, binding = 3) buffer B { uint x[]; } b;\n"
      "void main() { b.x[0] = 1u; }\n",
      {true});
  ASSERT_TRUE(foreign.ok()) << foreign.error;
  EXPECT_FALSE(backend::has_sdfc_interface(foreign.words));
}

}  // namespace
}  // namespace sdfc
