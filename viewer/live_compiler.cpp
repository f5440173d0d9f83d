#include "live_compiler.h"

#include <cerrno>
#include <fstream>
#include <sstream>
#include <system_error>

#include <fmt/format.h>
#include <poll.h>
#include <sys/eventfd.h>
#include <unistd.h>

#include "file_watcher.h"

namespace sdfc::view {

const char* shader_kind_name(ShaderKind kind) {
  return kind == ShaderKind::Interpreter ? "interpreter (preview)" : "specialized";
}

namespace {

double ms_since(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

std::optional<std::string> read_file(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return std::nullopt;
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// `out` as the result of a `kind` compile, with the pipeline `make_pipeline`
// builds from it (which may throw: then the result failed and says why).
template <typename MakePipeline>
CompiledScene finish(const CompiledScene& base, ShaderKind kind, api::Result& out, MakePipeline make_pipeline) {
  CompiledScene result = base;
  result.kind = kind;
  result.ok = out.ok;
  result.diagnostics = out.diagnostics_text;
  result.timings = out.timings;
  if (!out.ok) return result;
  try {
    result.pipeline = make_pipeline(out, result.pipeline_ms);
    result.facts = scene_facts(out.reflection, out.quality_summary);
    result.scene_buffer = std::move(out.scene_buffer);
  } catch (const std::exception& e) {
    result.ok = false;
    result.pipeline.reset();
    result.diagnostics += fmt::format("sdfview: error: the {} pipeline: {}\n", shader_kind_name(kind), e.what());
  }
  return result;
}

}  // namespace

LiveCompiler::LiveCompiler(const rt::VulkanContext& context, std::filesystem::path file, bool preview,
                           bool optimize, QualityKnobs quality)
    : context_(context), file_(std::move(file)), preview_(preview), optimize_(optimize), quality_(std::move(quality)) {
  // (quality_ is guarded by mutex_; the thread starts below, after it is set.)
  wake_fd_ = eventfd(0, EFD_NONBLOCK | EFD_CLOEXEC);
  if (wake_fd_ < 0) throw std::system_error(errno, std::generic_category(), "eventfd");
  thread_ = std::thread([this] { run(); });
}

LiveCompiler::~LiveCompiler() {
  {
    const std::lock_guard lock(mutex_);
    stop_ = true;
  }
  const std::uint64_t one = 1;
  [[maybe_unused]] const ssize_t n = write(wake_fd_, &one, sizeof one);
  thread_.join();
  close(wake_fd_);
}

std::vector<CompiledScene> LiveCompiler::take_results() {
  const std::lock_guard lock(mutex_);
  return std::exchange(results_, {});
}

void LiveCompiler::request(bool instrumented) {
  request_with([&] { instrumented_ = instrumented; });
}

void LiveCompiler::set_quality(QualityKnobs quality) {
  request_with([&] { quality_ = std::move(quality); });
}

void LiveCompiler::request_with(const std::function<void()>& change) {
  {
    const std::lock_guard lock(mutex_);
    change();
    requested_ = true;
    busy_ = true;
  }
  const std::uint64_t one = 1;
  [[maybe_unused]] const ssize_t n = write(wake_fd_, &one, sizeof one);
}

void LiveCompiler::set_parameter_values(std::map<std::string, double> values) {
  const std::lock_guard lock(mutex_);
  parameter_values_ = std::move(values);
}

void LiveCompiler::post(CompiledScene result) {
  result.diagnostics = std::exchange(watch_warning_, {}) + result.diagnostics;
  const std::lock_guard lock(mutex_);
  results_.push_back(std::move(result));
}

void LiveCompiler::watch_included(const std::vector<std::string>& files) {
  if (!watcher_) return;
  for (const std::string& f : files) {
    try {
      watcher_->watch(f);
    } catch (const std::system_error& e) {
      watch_warning_ += fmt::format("sdfview: warning: edits of '{}' will not be seen: {}\n", f, e.what());
    }
  }
}

// Events for other files in the directory (a screenshot, a status file, an
// editor's backup) do not count: a compile dropped for them would never be
// redone, as no request follows.
bool LiveCompiler::superseded() {
  const bool saved = watcher_ && watcher_->poll();
  const std::lock_guard lock(mutex_);
  if (saved) requested_ = saved_ = true;
  return requested_ || stop_;
}

void LiveCompiler::run() {
  // A watcher that cannot start (the directory vanished) still leaves the
  // first compile and requests working.
  try {
    watcher_.emplace(file_);
  } catch (const std::system_error& e) {
    watch_warning_ = fmt::format("sdfview: warning: edits will not be seen: {}\n", e.what());
  }
  std::uint64_t generation = 0;
  for (;;) {
    bool instrumented = false;
    {
      const std::lock_guard lock(mutex_);
      if (stop_) return;
      instrumented = instrumented_;
      if (requested_) {
        requested_ = false;
        busy_ = true;
        compile(++generation, Clock::now(), instrumented, std::exchange(saved_, false));
        continue;
      }
      busy_ = false;  // under the lock: a request made now sets it again, and the poll below sees it
    }
    pollfd fds[2] = {{wake_fd_, POLLIN, 0}, {watcher_ ? watcher_->fd() : -1, POLLIN, 0}};
    if (::poll(fds, 2, -1) < 0 && errno != EINTR) return;
    std::uint64_t drained = 0;
    while (read(wake_fd_, &drained, sizeof drained) > 0) {
    }
    if (watcher_ && watcher_->poll()) {
      const std::lock_guard lock(mutex_);
      requested_ = true;
      saved_ = true;
    }
  }
}

// Called with mutex_ held; releases it while compiling.
void LiveCompiler::compile(std::uint64_t generation, Clock::time_point changed_at, bool instrumented,
                           bool from_save) {
  std::map<std::string, double> values = parameter_values_;
  const QualityKnobs quality = quality_;
  mutex_.unlock();
  struct Relock {
    std::mutex& m;
    ~Relock() { m.lock(); }
  } relock{mutex_};

  CompiledScene base;
  base.generation = generation;
  base.instrumented = instrumented;
  base.changed_at = changed_at;
  base.from_save = from_save;
  const std::optional<std::string> source = read_file(file_);
  if (!source) {
    base.diagnostics = fmt::format("sdfview: error: cannot read '{}'\n", file_.string());
    post(std::move(base));
    return;
  }

  api::Options options;
  options.optimize = optimize_;
  options.quality = quality;
  options.live_camera = true;
  options.count_evaluations = instrumented;

  if (preview_) {
    ++compiles_started_;
    api::Options interpret = options;
    interpret.backend = api::Backend::Interpret;
    for (const auto& [name, value] : values) interpret.parameters.push_back(fmt::format("{}={}", name, value));
    api::Result out = api::compile_source(*source, file_.string(), interpret);
    watch_included(out.dependencies);
    if (!out.ok && !interpret.parameters.empty()) {
      // The edit renamed a parameter or narrowed its range: its defaults, then.
      interpret.parameters.clear();
      out = api::compile_source(*source, file_.string(), interpret);
    }
    CompiledScene preview = finish(base, ShaderKind::Interpreter, out, [&](const api::Result& o, double& ms) {
      return interpreter_pipeline(o.spirv, instrumented, ms);
    });
    const bool failed = !preview.ok;
    post(std::move(preview));
    // The specialized compile reads the same text: it fails the same way.
    if (failed || superseded()) return;
  }

  ++compiles_started_;
  api::Result out = api::compile_source(*source, file_.string(), options);
  watch_included(out.dependencies);
  if (out.ok && superseded()) return;  // a newer version is waiting: skip the pipeline
  CompiledScene specialized = finish(base, ShaderKind::Specialized, out, [&](const api::Result& o, double& ms) {
    const auto start = Clock::now();
    auto pipeline = std::make_shared<const rt::ComputePipeline>(context_, o.spirv, rt::bindings_for(o.scene_buffer));
    ms = ms_since(start);
    return pipeline;
  });
  post(std::move(specialized));
}

std::shared_ptr<const rt::ComputePipeline> LiveCompiler::interpreter_pipeline(const std::vector<std::uint32_t>& spirv,
                                                                              bool instrumented, double& created_ms) {
  std::shared_ptr<const rt::ComputePipeline>& cached = interpreter_[instrumented ? 1 : 0];
  created_ms = 0;
  if (!cached) {
    const auto start = Clock::now();
    cached = std::make_shared<const rt::ComputePipeline>(context_, spirv, rt::PipelineBindings::OutputAndScene);
    created_ms = ms_since(start);
  }
  return cached;
}

}  // namespace sdfc::view
