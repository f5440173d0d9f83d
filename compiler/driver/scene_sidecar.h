// The file sdfc writes beside a shader that reads a scene buffer
// (<shader>.spv.scene: the interpreter's scene, or a specialized shader's
// scene table), and how a reader knows it belongs to that shader: a header
// with a magic, the format version, the payload's size and a checksum of it,
// and the same checksum as a tag in the shader (OpSourceExtension
// "sdfc-scene <checksum>"). A sidecar from another compile, a truncated or
// corrupt one, or a shader without the tag is refused with which file is stale.
#pragma once
#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace sdfc {

inline constexpr std::uint32_t kSidecarVersion = 1;
// The payload (the buffer's contents) starts this many bytes into the file.
inline constexpr std::size_t kSidecarHeaderBytes = 32;

struct PairedOutputs {
  std::vector<std::uint32_t> spirv;  // tagged with the sidecar's checksum
  std::vector<char> sidecar;         // header + payload
};

// The shader and sidecar files for a compile whose scene buffer is `payload`.
PairedOutputs pair_with_sidecar(std::span<const std::uint32_t> spirv, std::span<const std::byte> payload);

struct SidecarRead {
  std::vector<std::byte> payload;  // empty when `error` is set
  std::string error;               // why the sidecar cannot be used with this shader
};

// Checks `file` (the sidecar's bytes) against itself and against `spirv`;
// names are for the messages.
SidecarRead read_sidecar(std::span<const std::byte> file, std::span<const std::uint32_t> spirv, const std::string& sidecar_name,
                         const std::string& shader_name);

}  // namespace sdfc
