// sdfc's library API: compile a signed-distance-function scene (.sdf) to a
// raymarching compute shader — SPIR-V, its GLSL, reflection (what a host needs
// to dispatch it) and diagnostics as data — from a string or a file.
//
// Nothing throws across this API: every failure, sdfc's own bugs included,
// comes back as a Result with ok == false and its diagnostics. The sdfc
// command line is built on exactly these calls. Thread-safe: compiles may run
// on several threads at once.
//
//   #include <sdfc/sdfc.h>
//   sdfc::api::Result r = sdfc::api::compile_source("sphere { radius 1 }", "ball.sdf");
//   if (!r.ok) { std::fputs(r.diagnostics_text.c_str(), stderr); return 1; }
//   upload(r.spirv);  // std::vector<std::uint32_t>; r.reflection: JSON
#pragma once
#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace sdfc::api {

inline constexpr std::string_view kVersion = "0.1.0";

enum class Backend {
  Specialized,  // one shader made for this scene (the default)
  Interpret,    // the generic interpreter shader; the scene travels as data (Result::scene_buffer)
};
// The Vulkan version the SPIR-V is for; it fixes the SPIR-V version (1.0, 1.3, 1.5, 1.6).
enum class TargetEnv { Vulkan1_0, Vulkan1_1, Vulkan1_2, Vulkan1_3 };
// Large unions as a compile-time grid (README "Scene grids").
enum class SceneGrids { Auto, Always, Off };
// How a large union that gets no grid is walked as a scene table; Off keeps
// every union straight-line code (the benchmark's measurement of the choice).
enum class SceneTables { Preorder, NearestFirst, Off };
enum class Severity { Error, Warning, Note };
// What the shader's entry point does (README "The field probe").
enum class Kernel {
  Render,      // sphere-trace and shade an image (the default)
  FieldProbe,  // the distance, material and normal at points the host writes into the output buffer
};

struct Options {
  bool optimize = true;  // -O (false: -O0)
  Backend backend = Backend::Specialized;
  TargetEnv target_env = TargetEnv::Vulkan1_1;
  SceneGrids scene_grids = SceneGrids::Auto;
  bool glsl_only = false;        // stop after generating GLSL: no SPIR-V, no reflection
  bool camera_relative = true;   // false: world coordinates in the shader (to compare precision)
  bool includes = true;          // false: every `include` is an error (untrusted text)
  // Live parameter values instead of their defaults: "NAME=VALUE".
  std::vector<std::string> parameters;
  // Quality knobs over the scene's `render { }`, by their names there:
  // {"epsilon", "1e-4"}, {"normals", "tetrahedral"}, {"quality", "draft"}.
  std::vector<std::pair<std::string, std::string>> quality;
  std::vector<std::string> passes;          // only these optimization passes (empty: all)
  std::vector<std::string> print_ir_after;  // pass names, or "all": the IR into Result::ir_dumps
  std::size_t error_limit = 20;             // errors in diagnostics_text (0: all); `diagnostics` has all
  SceneTables scene_tables = SceneTables::Preorder;
  // A measurement build: the shader counts primitive evaluations and bounding
  // tests per pixel and writes (evaluations, tests, 0, t) in place of the colour.
  bool count_evaluations = false;
  // A viewer's build: the camera comes from the push constants (interface.h's
  // live camera, made with camera_basis() below) whenever the host sets one.
  bool live_camera = false;
  Kernel kernel = Kernel::Render;
  // Names for the reflection's "file" fields: the .spv as the host will load it
  // (its scene buffer's sidecar is this + ".scene").
  std::string shader_file;
};

struct IncludedFrom {
  std::string file;
  std::uint32_t line = 0;
};

struct Diagnostic {
  Severity severity = Severity::Error;
  std::string code;     // stable: "E402" (grammar/reference.md, "Diagnostic codes")
  std::string message;
  std::string file;     // empty: not about a place in a file
  std::uint32_t line = 0, column = 0;          // 1-based; 0: the whole file
  std::uint32_t end_line = 0, end_column = 0;  // one past the last character
  std::vector<IncludedFrom> included_from;     // outermost first
};

struct Timings {
  double frontend_ms = 0, passes_ms = 0, codegen_ms = 0, glslang_ms = 0, spirv_opt_ms = 0, spirv_val_ms = 0;
  double total_ms() const { return frontend_ms + passes_ms + codegen_ms + glslang_ms + spirv_opt_ms + spirv_val_ms; }
};

// The scene's `animation { duration; fps; loop }`: what a renderer steps
// through. A scene without one has frames == 0.
struct Animation {
  double duration = 0;  // seconds: `time` ranges over [0, duration]
  double fps = 0;
  bool loop = false;        // the last instant is the first: not a frame of its own
  std::uint32_t frames = 0;  // frame i shows time i / fps
  int time_slot = -1, frame_slot = -1;  // where `time` and `frame` are in Result::parameter_values
};

struct Result {
  bool ok = false;
  bool unreadable_input = false;  // the file could not be read: an I/O error, not the scene's
  bool internal_error = false;    // a bug in sdfc: please report it
  // Validated by spirv-val for target_env. With a scene buffer, tagged with
  // the sidecar's checksum (an OpSourceExtension), so a host can tell a stale pair.
  std::vector<std::uint32_t> spirv;
  std::string glsl;                   // the generated compute shader
  std::string reflection;             // JSON (schemas/reflection.schema.json); empty with glsl_only
  // The read-only storage buffer at binding 1 (the reflection says when a
  // shader reads one: big scenes' tables and grids, the interpreter's scene).
  std::vector<std::byte> scene_buffer;
  // The file to write beside the .spv as <shader>.scene when scene_buffer is
  // not empty (sdfr and sdfview read it): a header, then scene_buffer.
  std::vector<char> sidecar;
  std::vector<Diagnostic> diagnostics;  // every one, in source order, notes after theirs
  std::string diagnostics_text;         // the same as clang-style text (file:line:col: error: ...)
  std::vector<std::string> dependencies;  // every file the scene included (for depfiles and watches)
  std::string ir;            // the IR after the passes
  std::string ir_dumps;      // Options::print_ir_after
  std::string grid_report;   // the scene grids' cells, lists and memory ("" when none)
  double grid_build_ms = 0;  // the time spent building them
  std::size_t grid_bytes = 0;  // their share of scene_buffer
  Timings timings;
  // The quality knobs in effect, for people: "balanced: epsilon 0.001, 512/512 steps, ...".
  std::string quality_summary;
  // What to push for the live parameters, by slot (the reflection's
  // "parameters"): Options::parameters' values, else the defaults.
  std::vector<float> parameter_values;
  Animation animation;
};

// `values` (Result::parameter_values) with the clock at frame `frame` (time
// frame / fps), or at `seconds` (clamped to the duration; `frame` is the one
// the instant falls in). Unchanged for a scene without an animation.
std::vector<float> parameters_at_frame(const Animation& animation, std::vector<float> values, std::uint32_t frame);
std::vector<float> parameters_at_time(const Animation& animation, std::vector<float> values, double seconds);

// `name` is the file name the diagnostics give (includes are relative to it).
Result compile_source(std::string_view source, std::string_view name, const Options& options = {}) noexcept;
Result compile_file(const std::string& path, const Options& options = {}) noexcept;

// 0: ok; 1: errors in the input; 2: the input could not be read (sdfc's exit status).
int exit_status(const Result& result) noexcept;

// The diagnostics for tools: JSON (schemas/diagnostics.schema.json) or SARIF 2.1.0.
std::string diagnostics_json(const Result& result);
std::string diagnostics_sarif(const Result& result);

// The sidecar file (Result::sidecar) holds this header, then scene_buffer.
inline constexpr std::size_t kSidecarHeaderBytes = 32;

// glslc's -mfmt: "bin", "num" (comma-separated hex words) or "c" (the same in
// braces, to #include into an array initializer). Empty for an unknown format.
std::string format_spirv(std::span<const std::uint32_t> words, std::string_view format);
bool is_spirv_format(std::string_view format);

std::string spirv_assembly(std::span<const std::uint32_t> words);  // spirv-dis
std::string scene_buffer_text(const Result& result);               // the interpreter's scene, readable
// A Make rule: `target` depends on the scene and each of `dependencies`.
std::string depfile_rule(std::string_view target, std::string_view scene, const std::vector<std::string>& dependencies);

// Loading what sdfc wrote, as a host (sdfr) does before handing it to a driver.
// "" when `words` is valid SPIR-V for Vulkan 1.1, else spirv-val's message.
std::string validate_spirv(std::span<const std::uint32_t> words);
// Whether `words` has a compute entry point with sdfc's output buffer (interface.h).
bool is_sdfc_shader(std::span<const std::uint32_t> words);
// Whether the shader reads a scene buffer (the interpreter's scene, or a scene table): its sidecar.
bool reads_scene_buffer(std::span<const std::uint32_t> words);
struct SidecarContents {
  std::vector<std::byte> scene_buffer;  // empty when `error` is set
  std::string error;                    // why it cannot be used with this shader
};
// Checks a sidecar file's bytes against itself and against the shader it
// belongs to (`interpreter`: and the scene buffer's own layout); the names
// are for the messages.
SidecarContents read_sidecar(std::span<const std::byte> file, std::span<const std::uint32_t> spirv, bool interpreter,
                             const std::string& sidecar_name, const std::string& shader_name);

// "" when `value` is one the quality knob `name` accepts, else why not.
std::string check_quality_knob(const std::string& name, const std::string& value);

// The quality knobs, from the compiler's one table of them: what a tool needs
// to offer each as a flag that accepts exactly what `render { }` does.
struct QualityKnob {
  std::string name;                  // in `render { }` and Options::quality: "epsilon"
  std::string flag;                  // "--epsilon"
  std::string help;                  // one line, its range included
  std::string range;                 // "number > 0", "whole number 1–10000", "`hard` or `soft`"
  std::vector<std::string> choices;  // a choice's names; empty for a number
  std::string default_value;         // before presets and the view: "0.001", "central"
};
std::vector<QualityKnob> quality_knobs();

struct PassInfo {
  std::string name, description;
  bool always = false;  // part of the meaning: runs at -O0 too
};
std::vector<PassInfo> passes();

// The camera model every sdfc shader uses (the reflection's "camera": an eye,
// a target, an up direction and a vertical field of view), as the basis a
// host pushes for a live camera: the eye, unit vectors towards the target,
// screen right and screen up, and tan(fov / 2).
struct CameraBasis {
  std::array<double, 3> position{}, forward{}, right{}, up{};
  double tan_half_fov = 0;
};
CameraBasis camera_basis(std::array<double, 3> position, std::array<double, 3> target, std::array<double, 3> up,
                         double fov_degrees);

}  // namespace sdfc::api
