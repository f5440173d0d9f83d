#include "ir/node_fields.h"
#include "backend/interpreter/scene_encoding.h"

#include <algorithm>
#include <bit>
#include <cstring>
#include <initializer_list>
#include <stdexcept>

#include <fmt/format.h>

#include "analysis/bounds.h"
#include "codegen/scene_constants.h"
#include "interpreter_layout.h"
#include "ir/camera_rays.h"
#include "ir/op_info.h"
#include "ir/verifier.h"

namespace sdfc::interp {

namespace {

// The primitives keep ir::Op's numbering, so the encoder and the shader's
// switch need no table between them.
constexpr bool primitive_opcodes_match_ir() {
  constexpr std::pair<ir::Op, uint> kPairs[] = {
      {ir::Op::Sphere, kOpSphere},       {ir::Op::Box, kOpBox},
      {ir::Op::RoundBox, kOpRoundBox},   {ir::Op::BoxFrame, kOpBoxFrame},
      {ir::Op::Torus, kOpTorus},         {ir::Op::CappedTorus, kOpCappedTorus},
      {ir::Op::Link, kOpLink},           {ir::Op::InfiniteCylinder, kOpInfiniteCylinder},
      {ir::Op::Cylinder, kOpCylinder},   {ir::Op::RoundedCylinder, kOpRoundedCylinder},
      {ir::Op::Cone, kOpCone},           {ir::Op::CappedCone, kOpCappedCone},
      {ir::Op::RoundCone, kOpRoundCone}, {ir::Op::Plane, kOpPlane},
      {ir::Op::HexPrism, kOpHexPrism},   {ir::Op::TriPrism, kOpTriPrism},
      {ir::Op::Capsule, kOpCapsule},     {ir::Op::Ellipsoid, kOpEllipsoid},
      {ir::Op::Octahedron, kOpOctahedron}, {ir::Op::Pyramid, kOpPyramid},
  };
  for (auto [op, code] : kPairs)
    if (static_cast<uint>(op) != code) return false;
  return std::size(kPairs) == kOpLastPrimitive + 1 && static_cast<uint>(ir::Op::Union) == kOpLastPrimitive + 1;
}
static_assert(primitive_opcodes_match_ir(), "interpreter_layout.h's primitive opcodes must follow ir::Op");

// Far more than any written scene; stops a shared subtree that the tree walk
// would copy exponentially often from exhausting memory.
constexpr std::size_t kMaxProgramWords = std::size_t{1} << 22;

uint float_bits(double value) { return std::bit_cast<uint>(static_cast<float>(value)); }
float bits_float(uint bits) { return std::bit_cast<float>(bits); }
uvec4 word(double x, double y = 0, double z = 0, double w = 0) { return {float_bits(x), float_bits(y), float_bits(z), float_bits(w)}; }
uvec4 word(const ir::Vec3& v, double w = 0) { return word(v.x, v.y, v.z, w); }

// A scene constant into its header slot: `component` is x, y, z, w or xyz.
float& slot(vec4& v, char c) { return c == 'x' ? v.x : c == 'y' ? v.y : c == 'z' ? v.z : v.w; }
uint& slot(uvec4& v, char c) { return c == 'x' ? v.x : c == 'y' ? v.y : c == 'z' ? v.z : v.w; }
void write_constant(vec4& field, const char* component, double value) { slot(field, component[0]) = static_cast<float>(value); }
void write_constant(uvec4& field, const char* component, std::uint32_t value) { slot(field, component[0]) = value; }
void write_constant(vec4& field, const char*, const ir::Vec3& v) {
  field.x = static_cast<float>(v.x), field.y = static_cast<float>(v.y), field.z = static_cast<float>(v.z);
}
// A live colour: the module is bound by then, so its value is the one to write.
void write_constant(vec4& field, const char* component, const codegen::LiveVec3& v) { write_constant(field, component, v.value); }

int param_count(ir::Op op) {
  int n = 0;
  for (const ir::ParamField& f : ir::op_info(op).params) n += f.width;
  return n;
}

bool linear_is_identity(const ir::Node& n) { return ir::transform_linear(n) == identity3(); }

class ProgramEncoder {
 public:
  ProgramEncoder(const ir::Module& m, const EncodeOptions& options, uint first_word, Diagnostics& diags)
      : m_(m), options_(options), first_word_(first_word), diags_(diags) {
    if (options.early_outs) spheres_ = analysis::bounding_spheres(m), floors_ = analysis::sphere_value_floors(m);
  }

  bool encode() {
    node(m_.root);
    return !failed_;
  }

  std::vector<uvec4> words;
  uint instructions = 0;
  uint max_values = 0, max_points = 0;

 private:
  // Appends one instruction; returns the index of its head in `words`.
  std::size_t emit(uint op, uint aux, uint transform, const std::vector<uvec4>& params) {
    std::size_t at = words.size();
    words.push_back({op, static_cast<uint>(params.size()), aux, transform});
    words.insert(words.end(), params.begin(), params.end());
    ++instructions;
    if (words.size() > kMaxProgramWords && !failed_) {
      fail(m_.root, fmt::format("the scene is too large for the interpreter: its program exceeds {} words", kMaxProgramWords));
    }
    return at;
  }

  void fail(ir::NodeId at, std::string message) {
    diags_.error(DiagnosticCode::InterpreterLimit, m_.origin(at), std::move(message));
    failed_ = true;
  }

  void push_value(ir::NodeId at) {
    max_values = std::max(max_values, ++values_);
    if (values_ > kValueStackSize && !value_overflow_reported_) {
      value_overflow_reported_ = true;
      fail(at, fmt::format("this object is nested too deeply for the interpreter: evaluating it needs more than the {} "
                           "values its stack holds (nest fewer objects inside one another, or use the specialized backend)",
                           kValueStackSize));
    }
  }
  void pop_value() { --values_; }

  void push_point(ir::NodeId at) {
    max_points = std::max(max_points, ++points_);
    if (points_ > kPointStackSize && !point_overflow_reported_) {
      point_overflow_reported_ = true;
      fail(at, fmt::format("this object is nested too deeply for the interpreter: it needs more than the {} nested "
                           "coordinate frames its point stack holds (nest fewer transformed or modified objects inside "
                           "one another, or use the specialized backend)",
                           kPointStackSize));
    }
  }
  void pop_point() { --points_; }

  // Leaves the node's value on the value stack and the point stack as it was.
  void node(ir::NodeId id) {
    if (failed_) return;  // one error is enough; stop before a runaway program grows further
    const ir::Node& n = m_.node(id);
    const auto& k = n.params;
    using enum ir::Op;
    using ir::at;
    if (ir::is_primitive(n.op)) return primitive(id, n, kTransformNone, {});
    switch (n.op) {
      case ir::Op::Union: return union_chain(id);
      case ir::Op::Intersect: return binary(n, kOpIntersect, {});
      case ir::Op::Subtract: return binary(n, kOpSubtract, {});
      // k = 0 is exactly the hard operator (the blend would divide by k), as in the specialized shader.
      case ir::Op::SmoothUnion: return k[at(SmoothUnion, "k")] == 0 ? binary(n, kOpUnion, {}) : binary(n, kOpSmoothUnion, {word(k[at(SmoothUnion, "k")])});
      case ir::Op::SmoothIntersect:
        return k[at(SmoothIntersect, "k")] == 0 ? binary(n, kOpIntersect, {}) : binary(n, kOpSmoothIntersect, {word(k[at(SmoothIntersect, "k")])});
      case ir::Op::SmoothSubtract:
        return k[at(SmoothSubtract, "k")] == 0 ? binary(n, kOpSubtract, {}) : binary(n, kOpSmoothSubtract, {word(k[at(SmoothSubtract, "k")])});
      case ir::Op::ChamferUnion: return binary(n, kOpChamferUnion, {word(k[at(ChamferUnion, "r")])});
      case ir::Op::StairsUnion: return binary(n, kOpStairsUnion, {word(k[at(StairsUnion, "r")], k[at(StairsUnion, "steps")])});
      case ir::Op::ColumnsUnion: return binary(n, kOpColumnsUnion, {word(k[at(ColumnsUnion, "r")], k[at(ColumnsUnion, "columns")])});
      case ir::Op::GrooveSubtract: return binary(n, kOpGrooveSubtract, {word(k[at(GrooveSubtract, "depth")], k[at(GrooveSubtract, "half_width")])});
      case ir::Op::TongueUnion: return binary(n, kOpTongueUnion, {word(k[at(TongueUnion, "height")], k[at(TongueUnion, "half_width")])});
      case ir::Op::Round: return unary(n, kOpRound, word(k[at(Round, "r")]));
      case ir::Op::Onion: return unary(n, kOpOnion, word(k[at(Onion, "t")]));
      case ir::Op::Displace: return unary(n, kOpDisplace, word(k[at(Displace, "amplitude")], k[at(Displace, "frequency")]));
      case ir::Op::Elongate: return domain(n, id, kOpPushElongate, 0, {word(k[at(Elongate, "h", 0)], k[at(Elongate, "h", 1)], k[at(Elongate, "h", 2)])});
      case ir::Op::Twist: return distortion(n, id, kOpPushTwist, static_cast<uint>(ir::twist_axis(n)), k[ir::kTwistRate]);
      case ir::Op::Bend: return distortion(n, id, kOpPushBend, 0, k[ir::kBendRate]);
      case ir::Op::Repeat: return domain(n, id, kOpPushRepeat, 0, {word(k[at(Repeat, "period", 0)], k[at(Repeat, "period", 1)], k[at(Repeat, "period", 2)]), word(k[at(Repeat, "count", 0)], k[at(Repeat, "count", 1)], k[at(Repeat, "count", 2)])});
      case ir::Op::Mirror:
        return domain(n, id, kOpPushMirror, 0, {word(k[at(Mirror, "axes", 0)] != 0 ? 1 : 0, k[at(Mirror, "axes", 1)] != 0 ? 1 : 0, k[at(Mirror, "axes", 2)] != 0 ? 1 : 0)});
      case ir::Op::RepeatPolar: return domain(n, id, kOpPushPolar, static_cast<uint>(k[at(RepeatPolar, "axis")]), {word(k[at(RepeatPolar, "count")])});
      case ir::Op::Transform: return transform(id, n);
      SDFC_PRIMITIVE_CASES break;
    }
    throw std::logic_error(fmt::format("internal compiler error: the interpreter has no instruction for '{}'", ir::op_name(n.op)));
  }

  // `prefix`: the words of a fused transform (kTransformTranslate / Affine).
  void primitive(ir::NodeId id, const ir::Node& n, uint transform, std::initializer_list<uvec4> prefix) {
    std::vector<uvec4> params(prefix);
    int count = param_count(n.op);
    for (int i = 0; i < count; i += 4)
      params.push_back(word(n.params[i], i + 1 < count ? n.params[i + 1] : 0, i + 2 < count ? n.params[i + 2] : 0,
                            i + 3 < count ? n.params[i + 3] : 0));
    emit(static_cast<uint>(n.op), n.material, transform, params);
    push_value(id);
  }

  void binary(const ir::Node& n, uint op, const std::vector<uvec4>& params) {
    node(n.operands[0]);
    node(n.operands[1]);
    emit(op, 0, 0, params);
    pop_value();
  }

  void unary(const ir::Node& n, uint op, uvec4 params) {
    node(n.operands[0]);
    emit(op, 0, 0, {params});
  }

  // The child evaluated at a moved point.
  void domain(const ir::Node& n, ir::NodeId id, uint op, uint aux, const std::vector<uvec4>& params) {
    emit(op, aux, 0, params);
    push_point(id);
    node(n.operands[0]);
    emit(kOpPop, 0, 0, {});
    pop_point();
  }

  // Twist and bend, with their bounding-sphere guard (as sdf_emitter.cpp's rotate_plane).
  void distortion(const ir::Node& n, ir::NodeId id, uint op, uint axis, double rate) {
    emit(op, axis, 0, {word(rate)});
    push_point(id);
    node(n.operands[0]);
    if (const ir::DistortionGuard g = ir::guard(n); !g.active()) {  // unbounded child: no guard
      emit(kOpPop, 0, 0, {});
    } else {
      emit(kOpPopGuard, 0, 0, {word(g.sphere_radius, g.threshold())});
    }
    pop_point();
  }

  void transform(ir::NodeId id, const ir::Node& n) {
    const Mat3 k = ir::transform_linear(n);
    const ir::Vec3 o = ir::transform_offset(n);
    const double s = ir::transform_scale(n);
    bool translate = linear_is_identity(n);
    const ir::Node& child = m_.node(n.operands[0]);
    if (ir::is_primitive(child.op)) {  // the common case: one instruction per placed object
      if (translate) return primitive(id, child, kTransformTranslate, {word(o.x, o.y, o.z, s)});
      return primitive(id, child, kTransformAffine,
                       {word(k[0], k[1], k[2], o.x), word(k[3], k[4], k[5], o.y), word(k[6], k[7], k[8], o.z), word(s)});
    }
    if (translate) emit(kOpPushTranslate, 0, 0, {word(o.x, o.y, o.z)});
    else emit(kOpPushAffine, 0, 0, {word(k[0], k[1], k[2], o.x), word(k[3], k[4], k[5], o.y), word(k[6], k[7], k[8], o.z)});
    push_point(id);
    node(n.operands[0]);
    if (s == 1) emit(kOpPop, 0, 0, {});
    else emit(kOpPopScale, 0, 0, {word(s)});
    pop_point();
  }

  // A tree of unions as a running minimum on top of the value stack, its
  // operands in the tree's left-to-right order: min is associative and the
  // leftmost operand wins ties either way, so distances and materials are
  // those of the tree. With early-outs, a non-primitive operand (or subtree)
  // whose bounding sphere cannot beat the minimum so far is skipped, exactly
  // where sdf_emitter.cpp's union_with_early_outs skips it.
  void union_chain(ir::NodeId root) {
    bool have = false;
    join(root, have);
  }

  void join(ir::NodeId id, bool& have) {
    if (failed_) return;
    const ir::Node& n = m_.node(id);
    const double floor = options_.early_outs ? floors_[id.index] : 0.0;
    bool guard = options_.early_outs && have && spheres_[id.index].bounded() && floor > 0 && !ir::is_cheap_placed_primitive(m_, id);
    std::size_t skip = 0;
    if (guard) {
      // A second word carries a value floor below 1 (point_expressions.h, sphere_may_beat).
      std::vector<uvec4> sphere{word(spheres_[id.index].center, spheres_[id.index].radius)};
      if (floor < 1) sphere.push_back(word(floor * (1 - 1e-6)));
      skip = emit(kOpSkipUnlessCloser, 0, 0, sphere);
    }
    if (n.op == ir::Op::Union) {
      join(n.operands[0], have);
      join(n.operands[1], have);
    } else {
      node(id);
      if (have) {
        emit(kOpUnion, 0, 0, {});
        pop_value();
      }
      have = true;
    }
    if (guard) words[skip].z = first_word_ + static_cast<uint>(words.size());
  }

  const ir::Module& m_;
  EncodeOptions options_;
  uint first_word_;  // where the program starts in words[]
  Diagnostics& diags_;
  std::vector<analysis::BoundingSphere> spheres_;
  std::vector<double> floors_;  // analysis::sphere_value_floors
  uint values_ = 0, points_ = 0;
  bool failed_ = false, value_overflow_reported_ = false, point_overflow_reported_ = false;
};

template <typename T>
void append_bytes(std::vector<std::byte>& out, const T& value) {
  const auto* p = reinterpret_cast<const std::byte*>(&value);
  out.insert(out.end(), p, p + sizeof(T));
}

uvec4 read_word(std::span<const std::byte> bytes, std::size_t index) {
  uvec4 w;
  std::memcpy(&w, bytes.data() + sizeof(SceneHeader) + index * sizeof(uvec4), sizeof w);
  return w;
}

SceneHeader read_header(std::span<const std::byte> bytes) {
  SceneHeader h;
  std::memcpy(&h, bytes.data(), sizeof h);
  return h;
}

}  // namespace

EncodedScene encode_scene(const ir::Module& module, const EncodeOptions& options, Diagnostics& diagnostics) {
  if (auto errors = ir::verify(module); !errors.empty())
    throw std::logic_error("internal compiler error: interpreter encoder given unverified IR: " + errors.front());
  // Live parameters are baked in at their defaults: the buffer is the scene's data.
  const ir::Module bound = module.parameters.empty() ? ir::Module{} : ir::bind_parameters(module, ir::default_parameter_values(module));
  const ir::Module& m = module.parameters.empty() ? module : bound;

  const uint materials_at = 0;
  const uint lights_at = materials_at + kMaterialWords * static_cast<uint>(m.materials.size());
  const uint program_at = lights_at + kLightWords * static_cast<uint>(m.lights.size());

  ProgramEncoder program(m, options, program_at, diagnostics);
  if (!program.encode()) return {};

  const ir::RenderSettings& s = m.settings;
  const ir::CameraBasis cam = ir::camera_basis(m.camera);
  const uint total_words = program_at + static_cast<uint>(program.words.size());
  SceneHeader header{};
  header.format = {kSceneMagic, kSceneVersion, total_words, 0};
  header.counts = {0, static_cast<uint>(m.materials.size()), static_cast<uint>(m.lights.size()), program.instructions};
  header.sections = {materials_at, lights_at, program_at, static_cast<uint>(program.words.size())};
  // The constants the specialized shader bakes in (codegen/scene_constants.h).
  using codegen::live;  // the table's live colours: bound by now, so their values
#define SDFC_ENCODE(name, type, field, component, value, when) write_constant(header.field, #component, value);
  SDFC_SCENE_CONSTANTS(SDFC_ENCODE)
#undef SDFC_ENCODE
  static_assert(static_cast<uint>(ir::NormalEstimator::Forward) == 1 && static_cast<uint>(ir::NormalEstimator::Tetrahedral) == 2 &&
                static_cast<uint>(ir::ShadowKind::Soft) == 1);  // interpreter.glsl's numbers
  // Analytic normals are derived in specialized code (codegen/gradient_emitter.h);
  // the interpreter's preview shows the tetrahedral estimate, the nearest in cost.
  ir::NormalEstimator normals = s.normals == ir::NormalEstimator::Analytic ? ir::NormalEstimator::Tetrahedral : s.normals;
  header.options.y = static_cast<uint>(normals);
  header.options.z = static_cast<uint>(s.shadows);

  EncodedScene out;
  out.bytes.reserve(sizeof(SceneHeader) + std::size_t{total_words} * sizeof(uvec4));
  append_bytes(out.bytes, header);
  for (const ir::Material& mat : m.materials) {
    append_bytes(out.bytes, word(mat.diffuse, mat.specular));
    append_bytes(out.bytes, word(mat.shininess));
  }
  for (const ir::Light& l : m.lights) {
    bool directional = l.kind == ir::LightKind::Directional;
    append_bytes(out.bytes, uvec4{directional ? kLightDirectional : kLightPoint, l.shadows ? 1u : 0u, 0, 0});
    append_bytes(out.bytes, directional ? word(-l.direction.x, -l.direction.y, -l.direction.z) : word(l.position));
    append_bytes(out.bytes, word(l.color.x * l.intensity, l.color.y * l.intensity, l.color.z * l.intensity));
  }
  for (const uvec4& w : program.words) append_bytes(out.bytes, w);
  out.instructions = program.instructions;
  out.program_words = static_cast<uint>(program.words.size());
  out.value_stack_depth = program.max_values;
  out.point_stack_depth = program.max_points;
  return out;
}

std::string check_scene_buffer(std::span<const std::byte> bytes) {
  if (bytes.size() < sizeof(SceneHeader)) return fmt::format("{} bytes is too small for a scene buffer", bytes.size());
  SceneHeader h = read_header(bytes);
  if (h.format.x != kSceneMagic) return "not an sdfc scene buffer (bad magic number)";
  if (h.format.y != kSceneVersion) return fmt::format("scene buffer version {}, expected {}", h.format.y, kSceneVersion);
  if (bytes.size() != sizeof(SceneHeader) + std::size_t{h.format.z} * sizeof(uvec4))
    return fmt::format("the scene buffer is {} bytes; its header says {}", bytes.size(),
                       sizeof(SceneHeader) + std::size_t{h.format.z} * sizeof(uvec4));
  std::size_t total = h.format.z;
  if (h.sections.x + std::size_t{h.counts.y} * kMaterialWords > total || h.sections.y + std::size_t{h.counts.z} * kLightWords > total ||
      std::size_t{h.sections.z} + h.sections.w > total || h.counts.y == 0)
    return "the scene buffer's sections do not fit in it";
  // Walk the program: every instruction within it, opcodes and materials
  // known, skips forward to an instruction (or the end).
  std::size_t pc = h.sections.z, end = std::size_t{h.sections.z} + h.sections.w;
  std::vector<std::size_t> starts, targets;
  while (pc < end) {
    uvec4 head = read_word(bytes, pc);
    if (head.x >= kOpCount) return fmt::format("unknown opcode {} at word {}", head.x, pc);
    if (head.x <= kOpLastPrimitive && head.z >= h.counts.y) return fmt::format("material #{} at word {} does not exist", head.z, pc);
    if (head.x == kOpSkipUnlessCloser) {
      if (head.z <= pc || head.z > end) return fmt::format("the skip at word {} to word {} leaves the program", pc, head.z);
      targets.push_back(head.z);
    }
    starts.push_back(pc);
    pc += 1 + std::size_t{head.y};
  }
  if (pc != end || starts.size() != h.counts.w) return "the program's instructions do not add up to its size";
  for (std::size_t t : targets)
    if (t != end && !std::binary_search(starts.begin(), starts.end(), t))
      return fmt::format("a skip lands at word {}, inside an instruction", t);
  return "";
}

const char* opcode_name(uint op) {
  static constexpr const char* kOperatorNames[] = {
#define SDFC_OPCODE_NAME(name, opcode, text) #text,
      SDFC_INTERPRETER_OPERATORS(SDFC_OPCODE_NAME)
#undef SDFC_OPCODE_NAME
  };
  static_assert(std::size(kOperatorNames) == kOpCount - kOpLastPrimitive - 1);
  if (op <= kOpLastPrimitive) return ir::op_name(static_cast<ir::Op>(op));
  return op < kOpCount ? kOperatorNames[op - kOpLastPrimitive - 1] : "?";
}

// The operators' opcodes follow the primitives' one after another, so the
// names above are theirs by index.
constexpr bool operators_in_order() {
  uint expected = kOpLastPrimitive + 1;
#define SDFC_OPCODE_CHECK(name, opcode, text) \
  if (opcode != expected++) return false;
  SDFC_INTERPRETER_OPERATORS(SDFC_OPCODE_CHECK)
#undef SDFC_OPCODE_CHECK
  return expected == kOpCount;
}
static_assert(operators_in_order());

namespace {

std::string vec_text(const vec4& v) { return fmt::format("({}, {}, {}, {})", v.x, v.y, v.z, v.w); }
vec4 as_vec(const uvec4& w) { return {bits_float(w.x), bits_float(w.y), bits_float(w.z), bits_float(w.w)}; }

}  // namespace

std::string disassemble_scene(std::span<const std::byte> bytes) {
  if (std::string error = check_scene_buffer(bytes); !error.empty()) return "; invalid scene buffer: " + error + "\n";
  SceneHeader h = read_header(bytes);
  std::string out = fmt::format("; sdfc scene buffer v{}: {} bytes, {} materials, {} lights, {} instructions in {} words\n",
                                h.format.y, bytes.size(), h.counts.y, h.counts.z, h.counts.w, h.sections.w);
  out += fmt::format("camera position {} forward {} right {} up {}\n", vec_text(h.camera_position), vec_text(h.camera_forward),
                     vec_text(h.camera_right), vec_text(h.camera_up));
  out += fmt::format("march max_steps {} (epsilon, max_distance, normal_delta, step_scale) {}\n", h.counts.x, vec_text(h.march));
  out += fmt::format("background {} ambient {}\n", vec_text(h.background), vec_text(h.ambient));
  out += fmt::format("quality (epsilon_pixels, omega, softness, ao_distance) {} shadow_steps {} normals {} shadows {} "
                     "ambient_occlusion {}\n",
                     vec_text(h.quality), h.options.x, h.options.y, h.options.z, h.options.w);
  for (uint i = 0; i < h.counts.y; ++i) {
    std::size_t at = h.sections.x + std::size_t{i} * kMaterialWords;
    out += fmt::format("material #{} (diffuse, specular) {} shininess {}\n", i, vec_text(as_vec(read_word(bytes, at))),
                       as_vec(read_word(bytes, at + 1)).x);
  }
  for (uint i = 0; i < h.counts.z; ++i) {
    std::size_t at = h.sections.y + std::size_t{i} * kLightWords;
    uvec4 info = read_word(bytes, at);
    out += fmt::format("light #{} {} shadows {} {} {} radiance {}\n", i, info.x == kLightDirectional ? "directional" : "point",
                       info.y ? "on" : "off", info.x == kLightDirectional ? "to_light" : "position",
                       vec_text(as_vec(read_word(bytes, at + 1))), vec_text(as_vec(read_word(bytes, at + 2))));
  }
  std::size_t pc = h.sections.z, end = std::size_t{h.sections.z} + h.sections.w;
  while (pc < end) {
    uvec4 head = read_word(bytes, pc);
    std::string line = fmt::format("{:5}: {}", pc, opcode_name(head.x));
    if (head.x <= kOpLastPrimitive) {
      line += fmt::format(" material #{}", head.z);
      if (head.w == kTransformTranslate) line += " translated";
      if (head.w == kTransformAffine) line += " affine";
    } else if (head.x == kOpPushTwist || head.x == kOpPushPolar) {
      line += fmt::format(" axis {}", "xyz"[std::min<uint>(head.z, 2)]);
    } else if (head.x == kOpSkipUnlessCloser) {
      line += fmt::format(" to {}", head.z);
    }
    for (uint i = 0; i < head.y; ++i) line += " " + vec_text(as_vec(read_word(bytes, pc + 1 + i)));
    out += line + "\n";
    pc += 1 + std::size_t{head.y};
  }
  return out;
}

}  // namespace sdfc::interp
