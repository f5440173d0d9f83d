// Verified IR → the interpreter's scene buffer: a header (camera, march
// settings, ambient, background, counts), the materials, the lights, and the
// SDF as a program for the generic shader's stack machine. The layout, the
// opcodes and the stack sizes are in shaders/interpreter_layout.h, which the
// shader splices in; this is its only writer.
#pragma once
#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "diag/diagnostics.h"
#include "ir/ir.h"

namespace sdfc::interp {

struct EncodeOptions {
  // Skip union operands whose bounding sphere cannot beat the running minimum
  // (kOpSkipUnlessCloser), where the specialized shader has its early-outs (-O).
  bool early_outs = false;
};

struct EncodedScene {
  std::vector<std::byte> bytes;  // empty when the scene could not be encoded
  std::uint32_t instructions = 0;
  std::uint32_t program_words = 0;
  // The deepest each stack gets while the program runs (<= the sizes in the layout).
  std::uint32_t value_stack_depth = 0;
  std::uint32_t point_stack_depth = 0;
  bool ok() const { return !bytes.empty(); }
};

// Deterministic: the same module and options give the same bytes. A scene the
// shader's fixed stacks cannot evaluate (or absurdly large) is an error in
// `diagnostics`, at the source of the node where it overflows, and the result
// is empty. Throws std::logic_error on unverified IR.
EncodedScene encode_scene(const ir::Module& module, const EncodeOptions& options, Diagnostics& diagnostics);

// "" when `bytes` is a well-formed scene buffer of this version (header,
// sections and instruction boundaries agree), else why not.
std::string check_scene_buffer(std::span<const std::byte> bytes);

// The listing's name for an opcode of interpreter_layout.h ("sphere", "union",
// "push_twist", ...); "?" for an unknown one.
const char* opcode_name(std::uint32_t opcode);

// A readable listing of a well-formed buffer (header, materials, lights, one
// instruction per line), for tests and debugging.
std::string disassemble_scene(std::span<const std::byte> bytes);

}  // namespace sdfc::interp
