#include "viewer.h"

#include <fmt/ranges.h>

#include <cmath>
#include <fstream>
#include <thread>
#include <map>
#include <memory>
#include <stdexcept>

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "compute_pipeline.h"
#include "image_output.h"
#include "interface.h"
#include "latency.h"
#include "live_compiler.h"
#include "orbit_camera.h"
#include "overlay.h"
#include "renderer.h"
#include "script.h"
#include "swapchain.h"
#include "shell/exit_codes.h"
#include "vulkan_check.h"
#include "window.h"

namespace sdfc::view {
namespace {

using cli::kInputError;
using cli::kOk;
using cli::kUsageError;
using cli::kValidationFailed;
using cli::kVulkanError;

constexpr double kDefaultCompileWaitSeconds = 60;

double ms_since(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

// What draws the picture now. The renderer refers to the pipeline: it is
// declared after it, so it is destroyed first.
struct Showing {
  CompiledScene scene;  // its pipeline and scene buffer moved below
  std::shared_ptr<const rt::ComputePipeline> pipeline;
  std::unique_ptr<rt::Renderer> renderer;
};

// A live parameter as the user left it: kept over an edit unless the file
// changed its default or its range no longer holds it.
struct ParameterChoice {
  double file_default = 0;
  double value = 0;
};

class Viewer {
 public:
  explicit Viewer(const ViewerOptions& options);
  int run();
  // Releases everything on the device, then reports what the validation
  // layer said about the whole run: kValidationFailed when anything.
  int finish(int status);

 private:
  void take_compiles();
  void install(CompiledScene scene);
  void handle_input(double frame_seconds);
  void render_and_present();
  // The animation's clock: advanced by the last frame's time while playing,
  // written into the time and frame parameters.
  void run_clock();
  std::uint32_t clock_frame() const;
  // Runs script steps; false when the script quits. Sets failed_ on a bad step.
  bool step_script();
  bool compile_settled() const;
  void write_status(const std::filesystem::path& path) const;
  bool screenshot(const std::filesystem::path& path);
  void set_view(std::uint32_t view);
  void set_quality(int choice);
  void resize(std::uint32_t width, std::uint32_t height);
  void render_size(std::uint32_t& width, std::uint32_t& height) const;

  ViewerOptions options_;
  // Destroyed in reverse: the render and compile objects before the context,
  // the context (and its surface) before the window.
  std::unique_ptr<Window> window_;
  std::unique_ptr<rt::VulkanContext> context_;
  std::unique_ptr<Swapchain> swapchain_;
  std::unique_ptr<Overlay> overlay_;
  std::unique_ptr<LiveCompiler> compiler_;
  std::optional<Showing> showing_;

  std::optional<OrbitCamera> camera_;
  std::optional<SceneCamera> file_camera_;
  std::map<std::string, ParameterChoice> parameter_choices_;
  OverlayControls controls_;
  std::uint32_t offscreen_width_, offscreen_height_;
  double time_ = 0;  // seconds into the scene's animation
  bool playing_ = false;

  std::string error_;  // the last failed compile's diagnostics
  std::uint64_t error_generation_ = 0;
  std::uint64_t latest_generation_ = 0;  // of any result, good or bad
  std::uint64_t printed_generation_ = 0;  // diagnostics printed up to here
  std::vector<CompiledScene> installed_since_present_;  // metadata only, for the latency log
  LatencyLog latency_;

  rt::Frame frame_;
  rt::Rgba8Image picture_;
  std::uint32_t display_view_ = iface::kViewShaded;
  double frame_ms_ = 0;
  double render_ms_ = 0, picture_ms_ = 0, present_ms_ = 0;  // the parts of a frame, wall clock
  std::uint64_t frames_ = 0;
  std::uint64_t screenshots_ = 0;

  Script script_;
  std::size_t script_at_ = 0;
  std::uint64_t wait_frames_ = 0;
  std::optional<Clock::time_point> compile_deadline_;
  std::optional<std::uint64_t> generation_at_write_;  // set by a write step, cleared by wait-compile
  bool failed_ = false;
  double last_x_ = 0, last_y_ = 0;
};

Viewer::Viewer(const ViewerOptions& options)
    : options_(options), offscreen_width_(options.width), offscreen_height_(options.height) {
  const std::optional<std::uint32_t> view = rt::parse_view_mode(options.view);
  if (!view) throw std::invalid_argument(fmt::format("--view must be {} (got '{}')", rt::kViewModeNames, options.view));
  controls_.view = *view;
  time_ = options.time.value_or(0);
  playing_ = !options.offscreen && !options.time;
  controls_.time = float(time_), controls_.playing = playing_;
  if (options.script) {
    script_ = parse_script(*options.script);
    if (!script_.ok()) throw std::invalid_argument(script_.error);
  } else if (options.offscreen && !options.screenshot) {
    throw std::invalid_argument("--offscreen needs --script or --screenshot: there is no window to close");
  }

  rt::ContextOptions context_options{.device = options.device, .validation = options.validation};
  if (!options.offscreen) {
    window_ = std::make_unique<Window>(fmt::format("sdfview - {}", options.scene.filename().string()), options.width,
                                       options.height);
    context_options.instance_extensions = Window::required_instance_extensions();
    context_options.create_surface = [this](VkInstance instance) { return window_->create_surface(instance); };
  }
  context_ = std::make_unique<rt::VulkanContext>(context_options);
  fmt::print("device: {}\n", context_->device_name());
  if (window_) {
    std::uint32_t w = 0, h = 0;
    window_->framebuffer_size(w, h);
    swapchain_ = std::make_unique<Swapchain>(*context_, w, h);
    overlay_ = std::make_unique<Overlay>(*context_, *window_, *swapchain_);
  }
  // The interpreter is slow on CPU devices (lavapipe runs both sides of its
  // switch for every lane): there a preview frame took longer than the
  // specialized compile (bench/results/lavapipe-viewer), so auto skips it.
  const bool preview = options.preview == Preview::On || (options.preview == Preview::Auto && !context_->is_cpu());
  fmt::print("preview: {}\n", preview ? "interpreter, then the specialized shader" : "none (the specialized shader only)");
  compiler_ = std::make_unique<LiveCompiler>(*context_, options.scene, preview, options.optimize, options.quality);
  if (controls_.view == iface::kViewEvaluations) compiler_->request(true);
}

void Viewer::install(CompiledScene scene) {
  // The renderer first: if the device refuses it, nothing else changes.
  Showing next;
  next.pipeline = std::move(scene.pipeline);
  next.renderer = std::make_unique<rt::Renderer>(*context_, *next.pipeline, scene.scene_buffer);
  scene.scene_buffer.clear();
  const SceneFacts& facts = *scene.facts;
  const SceneCamera& camera = facts.camera;
  // The user's camera stays over an edit unless the file's camera changed.
  if (!camera_ || !file_camera_ || !(camera == *file_camera_)) camera_.emplace(camera);
  file_camera_ = camera;

  std::map<std::string, ParameterChoice> choices;
  controls_.parameters.clear();
  for (const SceneParameter& p : facts.parameters) {
    ParameterChoice choice{p.default_value, p.default_value};
    if (auto old = parameter_choices_.find(p.name); old != parameter_choices_.end() &&
                                                   old->second.file_default == p.default_value &&
                                                   old->second.value >= p.min && old->second.value <= p.max)
      choice.value = old->second.value;
    choices[p.name] = choice;
    controls_.parameters.push_back(float(choice.value));
  }
  parameter_choices_ = std::move(choices);

  next.scene = std::move(scene);
  showing_.reset();  // the old renderer before the new one is used
  showing_ = std::move(next);

  CompiledScene meta;
  meta.generation = showing_->scene.generation;
  meta.kind = showing_->scene.kind;
  meta.changed_at = showing_->scene.changed_at;
  meta.from_save = showing_->scene.from_save;
  installed_since_present_.push_back(meta);
}

void Viewer::take_compiles() {
  for (CompiledScene& result : compiler_->take_results()) {
    latest_generation_ = std::max(latest_generation_, result.generation);
    // Once per version (the preview and the specialized compile say the
    // same), and a failure whose text is not already the error showing.
    const bool new_version = result.generation > printed_generation_;
    if (!result.diagnostics.empty() && (new_version || (!result.ok && result.diagnostics != error_)))
      fmt::print(stderr, "{}", result.diagnostics);
    printed_generation_ = std::max(printed_generation_, result.generation);
    if (!result.ok) {
      error_ = result.diagnostics.empty() ? "the compile failed" : result.diagnostics;
      error_generation_ = result.generation;
      continue;
    }
    if (showing_) {
      const CompiledScene& now = showing_->scene;
      if (result.generation < now.generation) continue;  // stale
      if (result.generation == now.generation && result.kind == ShaderKind::Interpreter &&
          now.kind == ShaderKind::Specialized && now.instrumented == result.instrumented)
        continue;
    }
    const std::uint64_t generation = result.generation;
    try {
      install(std::move(result));
    } catch (const std::invalid_argument& e) {  // e.g. a scene buffer larger than the device allows
      error_ = fmt::format("sdfview: error: {}\n", e.what());
      error_generation_ = generation;
      fmt::print(stderr, "{}", error_);
      continue;
    }
    if (generation >= error_generation_) {
      if (!error_.empty()) fmt::print(stderr, "sdfview: {} compiles again\n", options_.scene.string());
      error_.clear();
    }
  }
  // The parameter values the interpreter bakes in, for the next compile.
  std::map<std::string, double> values;
  for (const auto& [name, choice] : parameter_choices_) values[name] = choice.value;
  compiler_->set_parameter_values(std::move(values));
}

// The overlay's quality choice (OverlayControls::quality) over the command line's knobs.
void Viewer::set_quality(int choice) {
  controls_.quality = choice;
  std::vector<std::pair<std::string, std::string>> quality = options_.quality;
  if (choice > 0) quality.emplace_back("quality", quality_presets()[std::size_t(choice - 1)]);
  compiler_->set_quality(std::move(quality));
  // As after a save: wait-compile waits for the version this starts.
  generation_at_write_ = std::max(latest_generation_, generation_at_write_.value_or(0));
}

void Viewer::set_view(std::uint32_t view) {
  if (view >= iface::kViewCount) return;
  const bool was = controls_.view == iface::kViewEvaluations, is = view == iface::kViewEvaluations;
  controls_.view = view;
  if (was != is) compiler_->request(is);  // evaluations need the instrumented build
}

void Viewer::resize(std::uint32_t width, std::uint32_t height) {
  if (window_) {
    window_->set_size(width, height);
  } else {
    offscreen_width_ = width;
    offscreen_height_ = height;
  }
}

void Viewer::render_size(std::uint32_t& width, std::uint32_t& height) const {
  if (swapchain_) {
    width = swapchain_->extent().width;
    height = swapchain_->extent().height;
  } else {
    width = offscreen_width_;
    height = offscreen_height_;
  }
  const float scale = std::clamp(controls_.render_scale, 0.05f, 1.0f);
  if (width > 0) width = std::max(1u, std::uint32_t(std::lround(width * scale)));
  if (height > 0) height = std::max(1u, std::uint32_t(std::lround(height * scale)));
}

void Viewer::handle_input(double frame_seconds) {
  double x = 0, y = 0;
  window_->cursor(x, y);
  const double dx = x - last_x_, dy = y - last_y_;
  last_x_ = x;
  last_y_ = y;
  if (!overlay_->wants_mouse() && camera_) {
    std::uint32_t w = 0, h = 0;
    window_->framebuffer_size(w, h);
    if (window_->mouse_down(GLFW_MOUSE_BUTTON_LEFT)) camera_->orbit(dx * 0.3, dy * 0.3);
    if ((window_->mouse_down(GLFW_MOUSE_BUTTON_RIGHT) || window_->mouse_down(GLFW_MOUSE_BUTTON_MIDDLE)) && h > 0)
      camera_->pan(-dx / h, dy / h);
    if (const double scroll = window_->take_scroll(); scroll != 0) camera_->zoom(std::pow(1.1, scroll));
  } else {
    window_->take_scroll();
  }
  const std::vector<int> keys = window_->take_key_presses();
  if (overlay_->wants_keyboard()) return;
  for (int key : keys) {
    if (key == GLFW_KEY_R) controls_.reset_camera = true;
    if (key == GLFW_KEY_F) controls_.frame_scene = true;
    if (key == GLFW_KEY_P) controls_.screenshot = true;
    if (key == GLFW_KEY_SPACE) controls_.playing = !controls_.playing;
    if (key == GLFW_KEY_ESCAPE) glfwSetWindowShouldClose(window_->handle(), GLFW_TRUE);
    if (key >= GLFW_KEY_1 && key < GLFW_KEY_1 + int(iface::kViewCount)) set_view(std::uint32_t(key - GLFW_KEY_1));
  }
  if (camera_) {
    const double speed = 0.5 * frame_seconds;  // half the target distance per second
    const double forward = (window_->key_down(GLFW_KEY_W) ? 1 : 0) - (window_->key_down(GLFW_KEY_S) ? 1 : 0);
    const double right = (window_->key_down(GLFW_KEY_D) ? 1 : 0) - (window_->key_down(GLFW_KEY_A) ? 1 : 0);
    if (forward != 0 || right != 0) camera_->fly(forward * speed, right * speed);
  }
}

std::uint32_t Viewer::clock_frame() const {
  const SceneAnimation& a = *showing_->scene.facts->animation;
  return std::uint32_t(std::min(std::floor(time_ * a.fps + 1e-9), double(a.frames - 1)));
}

void Viewer::run_clock() {
  if (!showing_ || !showing_->scene.facts->animation) return;
  const SceneAnimation& a = *showing_->scene.facts->animation;
  // The overlay's timeline and play box, as the user left them last frame.
  if (swapchain_) time_ = controls_.time, playing_ = controls_.playing;
  if (playing_) {
    time_ += frame_ms_ / 1000;
    if (a.loop) {
      time_ = std::fmod(time_, a.duration);
    } else if (time_ >= a.duration) {
      time_ = a.duration;  // played once: stop at the end
      playing_ = false;
    }
  }
  time_ = std::clamp(time_, 0.0, a.duration);
  const auto& params = showing_->scene.facts->parameters;
  for (std::size_t i = 0; i < params.size() && i < controls_.parameters.size(); ++i) {
    if (params[i].role == "time") controls_.parameters[i] = float(time_);
    if (params[i].role == "frame") controls_.parameters[i] = float(clock_frame());
  }
  controls_.time = float(time_);
  controls_.playing = playing_;
}

void Viewer::render_and_present() {
  run_clock();
  if (controls_.reset_camera && file_camera_) camera_.emplace(*file_camera_);
  if (controls_.frame_scene && camera_ && showing_)
    if (const auto& extent = showing_->scene.facts->framing) camera_->frame(*extent);
  if (controls_.screenshot) {
    const std::string stem = options_.scene.stem().string();
    screenshot(fmt::format("sdfview-{}-{}.png", stem, ++screenshots_));
  }
  controls_.reset_camera = controls_.frame_scene = controls_.screenshot = false;

  std::uint32_t width = 0, height = 0;
  render_size(width, height);
  if (showing_ && width > 0 && height > 0) {
    const bool instrumented = showing_->scene.instrumented;
    // An instrumented build writes counts in every view; without one the
    // evaluations view waits, showing shaded.
    display_view_ = instrumented ? iface::kViewEvaluations
                    : controls_.view == iface::kViewEvaluations ? iface::kViewShaded
                                                                : controls_.view;
    const std::uint32_t shader_view = instrumented ? iface::kViewShaded : display_view_;
    rt::Renderer& renderer = *showing_->renderer;
    renderer.set_parameters(controls_.parameters);
    renderer.set_camera(live_camera(camera_->camera(), showing_->scene.facts->world_origin));
    const Clock::time_point render_start = Clock::now();
    frame_ = renderer.render(width, height, shader_view, 1, true);
    render_ms_ = ms_since(render_start);
    const Clock::time_point picture_start = Clock::now();
    picture_ = rt::to_rgba8(frame_, display_view_);
    picture_ms_ = ms_since(picture_start);
    ++frames_;
  }
  for (std::size_t i = 0; i < controls_.parameters.size(); ++i)
    if (showing_ && i < showing_->scene.facts->parameters.size())
      parameter_choices_[showing_->scene.facts->parameters[i].name].value = controls_.parameters[i];

  if (swapchain_) {
    OverlayFacts facts;
    facts.scene = options_.scene.string();
    facts.device = context_->device_name();
    facts.showing = showing_ ? shader_kind_name(showing_->scene.kind) : "nothing yet";
    if (showing_ && showing_->scene.instrumented) facts.showing += ", instrumented";
    facts.generation = showing_ ? showing_->scene.generation : 0;
    facts.compiles = compiler_->compiles_started();
    facts.compiling = compiler_->busy();
    // lavapipe's timestamps in a window read a few microseconds (offscreen
    // they are right): on a CPU device the render's wall time says it.
    facts.gpu_ms = frame_.gpu_ms.empty() || context_->is_cpu() ? -1 : frame_.gpu_ms.back();
    facts.frame_ms = frame_ms_;
    facts.render_ms = render_ms_;
    facts.picture_ms = picture_ms_;
    facts.present_ms = present_ms_;
    facts.width = frame_.width;
    facts.height = frame_.height;
    if (showing_) {
      facts.timings = showing_->scene.timings;
      facts.pipeline_ms = showing_->scene.pipeline_ms;
      facts.warnings = showing_->scene.diagnostics;
      facts.parameters = &showing_->scene.facts->parameters;
      if (const auto& animation = showing_->scene.facts->animation) {
        facts.animation = &*animation;
        facts.frame = clock_frame();
      }
      facts.quality = showing_->scene.facts->quality_summary;
    }
    facts.error = error_;
    facts.exhausted_primary = frame_.exhausted_primary;
    facts.exhausted_fraction = frame_.exhausted_primary_fraction();
    if (rt::is_heat_view(display_view_)) facts.heat = rt::heat_scale(frame_);
    if (camera_) facts.camera = camera_->camera();
    const std::uint32_t view_before = controls_.view;
    const int quality_before = controls_.quality;
    overlay_->build(facts, controls_);
    if (controls_.quality != quality_before) set_quality(controls_.quality);
    if (controls_.view != view_before) {
      const std::uint32_t chosen = controls_.view;
      controls_.view = view_before;
      set_view(chosen);
    }
    const Clock::time_point present_start = Clock::now();
    const bool presented = swapchain_->present(picture_, [&](VkCommandBuffer cmd) { overlay_->record(cmd); });
    present_ms_ = ms_since(present_start);
    if (!presented) {
      std::uint32_t w = 0, h = 0;
      window_->framebuffer_size(w, h);
      swapchain_->recreate(w, h);
      overlay_->swapchain_changed(*swapchain_);
    }
  }
  const Clock::time_point shown_at = Clock::now();
  if (frame_.width > 0)
    for (const CompiledScene& scene : installed_since_present_) latency_.shown(scene, shown_at);
  if (frame_.width > 0) installed_since_present_.clear();
}

bool Viewer::compile_settled() const {
  if (compiler_->busy()) return false;
  if (generation_at_write_ && latest_generation_ <= *generation_at_write_) return false;  // the save not seen yet
  const bool wants_instrumented = controls_.view == iface::kViewEvaluations;
  const bool failed_last = error_generation_ == latest_generation_ && !error_.empty();
  if (failed_last) return true;
  return showing_ && showing_->scene.generation == latest_generation_ &&
         showing_->scene.kind == ShaderKind::Specialized && showing_->scene.instrumented == wants_instrumented &&
         installed_since_present_.empty();
}

bool Viewer::screenshot(const std::filesystem::path& path) {
  if (picture_.width == 0) {
    fmt::print(stderr, "sdfview: error: no picture to save as '{}' yet\n", path.string());
    return false;
  }
  if (const std::string error = rt::write_png(path, picture_); !error.empty()) {
    fmt::print(stderr, "sdfview: error: {}\n", error);
    return false;
  }
  fmt::print("screenshot: {} ({}x{}, {})\n", path.string(), picture_.width, picture_.height,
             rt::view_mode_name(display_view_));
  return true;
}

void Viewer::write_status(const std::filesystem::path& path) const {
  nlohmann::json j;
  j["generation"] = showing_ ? showing_->scene.generation : 0;
  j["latest_generation"] = latest_generation_;
  j["shader"] = showing_ ? (showing_->scene.kind == ShaderKind::Specialized ? "specialized" : "interpreter") : "none";
  j["instrumented"] = showing_ && showing_->scene.instrumented;
  j["compiles_started"] = compiler_->compiles_started();
  j["error"] = error_;
  j["view"] = std::string(rt::view_mode_name(display_view_));
  j["width"] = frame_.width;
  j["height"] = frame_.height;
  j["frames"] = frames_;
  j["gpu_ms"] = frame_.gpu_ms.empty() ? 0.0 : frame_.gpu_ms.back();
  j["frame_ms"] = frame_ms_;
  j["render_ms"] = render_ms_;
  j["picture_ms"] = picture_ms_;
  j["present_ms"] = present_ms_;
  j["exhausted_primary"] = frame_.exhausted_primary;
  if (showing_ && showing_->scene.facts) {
    const SceneFacts& f = *showing_->scene.facts;
    j["quality"] = f.render;  // every knob as compiled (the reflection's "render")
    j["quality"].erase("background");
    j["quality"]["preset"] = f.render["quality"];
    j["quality"]["summary"] = f.quality_summary;
  }
  nlohmann::json params = nlohmann::json::object();
  for (const auto& [name, choice] : parameter_choices_) params[name] = choice.value;
  j["parameters"] = params;
  if (showing_ && showing_->scene.facts->animation)
    j["animation"] = {{"time", time_}, {"frame", clock_frame()}, {"playing", playing_}};
  if (camera_) {
    const SceneCamera c = camera_->camera();
    j["camera"] = {{"position", {c.position.x, c.position.y, c.position.z}},
                   {"target", {c.target.x, c.target.y, c.target.z}}};
  }
  const std::string text = j.dump(2) + "\n";
  std::filesystem::path tmp = path;
  tmp += ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary);
    out << text;
  }
  std::filesystem::rename(tmp, path);
}

bool Viewer::step_script() {
  while (script_at_ < script_.steps.size()) {
    const ScriptStep& step = script_.steps[script_at_];
    auto fail = [&](const std::string& message) {
      fmt::print(stderr, "{}:{}: error: {}\n", options_.script->string(), step.line, message);
      failed_ = true;
      return false;
    };
    auto number = [&](std::size_t i) { return std::stod(step.args[i]); };
    switch (step.kind) {
      case StepKind::WaitFrames:
        if (wait_frames_ == 0) wait_frames_ = std::uint64_t(std::max(0.0, number(0))) + 1;
        if (--wait_frames_ > 0) return true;
        break;
      case StepKind::WaitCompile: {
        if (!compile_deadline_)
          compile_deadline_ = Clock::now() + std::chrono::milliseconds(std::int64_t(
                                                 1000 * (step.args.empty() ? kDefaultCompileWaitSeconds : number(0))));
        if (!compile_settled()) {
          if (Clock::now() > *compile_deadline_) return fail("wait-compile timed out");
          return true;
        }
        compile_deadline_.reset();
        generation_at_write_.reset();
        break;
      }
      case StepKind::WriteFile:
      case StepKind::WritePartial: {
        std::ifstream in(step.args[1], std::ios::binary);
        if (!in) return fail(fmt::format("cannot read '{}'", step.args[1]));
        std::string text{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
        generation_at_write_ = std::max(latest_generation_, generation_at_write_.value_or(0));
        latency_.saved(Clock::now());
        if (step.kind == StepKind::WriteFile) {
          if (const std::string error = save_like_an_editor(step.args[0], text); !error.empty()) return fail(error);
        } else {
          text.resize(std::min(text.size(), std::size_t(std::max(0.0, number(2)))));
          std::ofstream out(step.args[0], std::ios::binary | std::ios::trunc);
          out << text;
          if (!out) return fail(fmt::format("cannot write '{}'", step.args[0]));
        }
        break;
      }
      case StepKind::Screenshot:
        if (!screenshot(step.args[0])) return fail("screenshot failed");
        break;
      case StepKind::Status:
        write_status(step.args[0]);
        break;
      case StepKind::SetParam: {
        if (!showing_) return fail("set-param before any version of the scene compiled");
        const auto& params = showing_->scene.facts->parameters;
        auto it = std::ranges::find(params, step.args[0], &SceneParameter::name);
        if (it == params.end()) return fail(fmt::format("the scene has no parameter '{}'", step.args[0]));
        if (it->role != "user") return fail(fmt::format("'{}' is the animation's clock: use set-time SECONDS", it->name));
        const double value = number(1);
        if (value < it->min || value > it->max)
          return fail(fmt::format("'{}' = {} is outside its range [{}, {}]", it->name, value, it->min, it->max));
        controls_.parameters[std::size_t(it - params.begin())] = float(value);
        parameter_choices_[it->name].value = value;
        break;
      }
      case StepKind::SetTime: {  // the clock at an instant, paused there
        if (!showing_) return fail("set-time before any version of the scene compiled");
        const auto& animation = showing_->scene.facts->animation;
        if (!animation) return fail("set-time: the scene has no 'animation' block");
        const double value = number(0);
        if (value < 0 || value > animation->duration)
          return fail(fmt::format("set-time {} is outside the animation, [0, {}] seconds", value, animation->duration));
        time_ = value, playing_ = false;
        controls_.time = float(value), controls_.playing = false;
        run_clock();
        break;
      }
      case StepKind::Play:
        playing_ = controls_.playing = true;
        break;
      case StepKind::View: {
        const std::optional<std::uint32_t> view = rt::parse_view_mode(step.args[0]);
        if (!view) return fail(fmt::format("view must be {}", rt::kViewModeNames));
        set_view(*view);
        break;
      }
      case StepKind::Quality: {
        // "file": the file's (and the command line's) knobs, else a preset, as the overlay's choice.
        const std::vector<std::string> presets = quality_presets();
        const auto preset = std::ranges::find(presets, step.args[0]);
        if (step.args[0] != "file" && preset == presets.end())
          return fail(fmt::format("quality must be file, {}", fmt::join(presets, ", ")));
        set_quality(preset == presets.end() ? 0 : int(preset - presets.begin()) + 1);
        break;
      }
      case StepKind::Orbit:
        if (camera_) camera_->orbit(number(0), number(1));
        break;
      case StepKind::Pan:
        if (camera_) camera_->pan(number(0), number(1));
        break;
      case StepKind::Zoom:
        if (camera_) camera_->zoom(number(0));
        break;
      case StepKind::ResetCamera:
        controls_.reset_camera = true;
        break;
      case StepKind::FrameScene:
        controls_.frame_scene = true;
        break;
      case StepKind::Resize: {
        const double w = number(0), h = number(1);
        if (w < 1 || h < 1 || w > 16384 || h > 16384) return fail("resize takes sizes from 1 to 16384");
        resize(std::uint32_t(w), std::uint32_t(h));
        break;
      }
      case StepKind::Quit:
        script_at_ = script_.steps.size();
        return false;
    }
    ++script_at_;
    // Steps that change what is drawn take effect in the next frame.
    if (step.kind != StepKind::Status && step.kind != StepKind::WaitCompile) return true;
  }
  return !options_.offscreen;  // a finished script leaves a window open, ends an offscreen run
}

int Viewer::run() {
  bool running = true;
  while (running) {
    const Clock::time_point start = Clock::now();
    if (window_) {
      window_->poll_events();
      if (window_->should_close()) break;
      std::uint32_t w = 0, h = 0;
      window_->framebuffer_size(w, h);
      if (w != swapchain_->extent().width || h != swapchain_->extent().height) {
        swapchain_->recreate(w, h);
        overlay_->swapchain_changed(*swapchain_);
      }
      handle_input(frame_ms_ / 1000);
    }
    take_compiles();
    render_and_present();
    if (options_.script) running = step_script() && !failed_;
    if (options_.screenshot && compile_settled() && showing_ && frame_.width > 0) {
      if (!screenshot(*options_.screenshot)) failed_ = true;
      running = false;
    }
    if (!showing_ && !error_.empty() && options_.screenshot && !compiler_->busy()) {
      failed_ = true;  // the file does not compile: nothing to save
      running = false;
    }
    if (!showing_) std::this_thread::sleep_for(std::chrono::milliseconds(2));  // nothing to draw yet
    frame_ms_ = ms_since(start);
    if (showing_) latency_.frame(frame_ms_, compiler_->busy());
  }
  if (!latency_.edits().empty()) {
    fmt::print("{}", latency_.table());
    if (options_.latency_json) {
      std::ofstream out(*options_.latency_json, std::ios::binary);
      out << latency_.json();
    }
  }
  return failed_ ? kInputError : kOk;
}

int Viewer::finish(int status) {
  showing_.reset();
  compiler_.reset();  // joins the compile thread, which holds pipelines
  overlay_.reset();
  swapchain_.reset();
  return rt::report_validation(*context_) ? kValidationFailed : status;
}

}  // namespace

int run_viewer(const ViewerOptions& options) {
  std::unique_ptr<Viewer> viewer;
  try {
    viewer = std::make_unique<Viewer>(options);
  } catch (const std::invalid_argument& e) {
    fmt::print(stderr, "sdfview: error: {}\n", e.what());
    return kUsageError;
  } catch (const std::exception& e) {
    fmt::print(stderr, "sdfview: error: {}\n", e.what());
    return kVulkanError;
  }
  int status = kOk;
  try {
    status = viewer->run();
  } catch (const std::exception& e) {
    fmt::print(stderr, "sdfview: error: {}\n", e.what());
    status = kVulkanError;
  }
  try {
    status = viewer->finish(status);
  } catch (const std::exception& e) {
    fmt::print(stderr, "sdfview: error: {}\n", e.what());
    status = kVulkanError;
  }
  return status;
}

}  // namespace sdfc::view
