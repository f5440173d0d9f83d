#include "driver/scene_sidecar.h"

#include <cstring>

#include <fmt/format.h>

#include "backend/spirv_instructions.h"

namespace sdfc {

namespace {

constexpr char kMagic[8] = {'S', 'D', 'F', 'C', 'S', 'C', 'N', '\0'};
constexpr const char* kTagPrefix = "sdfc-scene ";

struct Header {
  char magic[8];
  std::uint32_t version;
  std::uint32_t reserved;
  std::uint64_t payload_bytes;
  std::uint64_t checksum;
};
static_assert(sizeof(Header) == kSidecarHeaderBytes);

// FNV-1a, 64 bits: a checksum against stale and damaged files, not an attacker.
std::uint64_t checksum(std::span<const std::byte> bytes) {
  std::uint64_t h = 0xcbf29ce484222325ull;
  for (std::byte b : bytes) h = (h ^ static_cast<std::uint8_t>(b)) * 0x100000001b3ull;
  return h;
}

}  // namespace

PairedOutputs pair_with_sidecar(std::span<const std::uint32_t> spirv, std::span<const std::byte> payload) {
  Header h{};
  std::memcpy(h.magic, kMagic, sizeof kMagic);
  h.version = kSidecarVersion;
  h.payload_bytes = payload.size();
  h.checksum = checksum(payload);
  PairedOutputs out;
  out.spirv = backend::with_source_extension(spirv, fmt::format("{}{:016x}", kTagPrefix, h.checksum));
  out.sidecar.resize(sizeof h + payload.size());
  std::memcpy(out.sidecar.data(), &h, sizeof h);
  if (!payload.empty()) std::memcpy(out.sidecar.data() + sizeof h, payload.data(), payload.size());
  return out;
}

SidecarRead read_sidecar(std::span<const std::byte> file, std::span<const std::uint32_t> spirv, const std::string& sidecar_name,
                         const std::string& shader_name) {
  auto fail = [](std::string message) { return SidecarRead{{}, std::move(message)}; };
  Header h{};
  if (file.size() < sizeof h || (std::memcpy(&h, file.data(), sizeof h), std::memcmp(h.magic, kMagic, sizeof kMagic) != 0))
    return fail(fmt::format("'{}' is not a scene file written by sdfc", sidecar_name));
  if (h.version != kSidecarVersion)
    return fail(fmt::format("'{}' is scene format {}, this sdfr reads format {}: recompile the scene with this sdfc", sidecar_name,
                            h.version, kSidecarVersion));
  std::span<const std::byte> payload = file.subspan(sizeof h);
  if (payload.size() != h.payload_bytes)
    return fail(fmt::format("'{}' is truncated or damaged: {} bytes of scene where its header says {}", sidecar_name,
                            payload.size(), h.payload_bytes));
  if (checksum(payload) != h.checksum)
    return fail(fmt::format("'{}' is damaged: its scene does not match its checksum", sidecar_name));
  std::optional<std::string> tag = backend::source_extension(spirv, kTagPrefix);
  if (!tag || *tag != fmt::format("{:016x}", h.checksum))
    return fail(fmt::format("'{}' and '{}' come from different compiles (one of them is stale): compile the scene again with "
                            "sdfc to write both",
                            shader_name, sidecar_name));
  return {{payload.begin(), payload.end()}, ""};
}

}  // namespace sdfc
