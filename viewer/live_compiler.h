// The compile thread of the viewer. It waits on the scene file's directory
// (file_watcher.h), and for every saved version compiles twice: first for the
// interpreter (front end, passes and a scene buffer; its generic shader is
// compiled once per process), which the render loop can show at once, then
// the specialized shader through glslang, spirv-opt and pipeline creation.
// The render loop never waits: it takes finished results when it draws.
#pragma once
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include <sdfc/sdfc.h>

#include "compute_pipeline.h"
#include "file_watcher.h"
#include "scene_facts.h"

namespace sdfc::rt {
class VulkanContext;
}

namespace sdfc::view {

using Clock = std::chrono::steady_clock;
// Quality knobs by their `render { }` names, over the file's (api::Options::quality).
using QualityKnobs = std::vector<std::pair<std::string, std::string>>;

enum class ShaderKind { Interpreter, Specialized };
const char* shader_kind_name(ShaderKind kind);

// One finished compile of one version of the file.
struct CompiledScene {
  std::uint64_t generation = 0;  // which version: 1 is the file as first read
  ShaderKind kind = ShaderKind::Specialized;
  bool instrumented = false;     // counts evaluations (the evaluations view)
  Clock::time_point changed_at;  // when the compile thread saw the save
  bool from_save = false;        // a save started it (not the first read or a request)
  bool ok = false;
  std::string diagnostics;       // rendered, clang style; warnings too when ok
  // The rest only when ok.
  std::optional<SceneFacts> facts;  // from the reflection
  std::shared_ptr<const rt::ComputePipeline> pipeline;
  std::vector<std::byte> scene_buffer;
  api::Timings timings;
  double pipeline_ms = 0;        // vkCreateComputePipelines; 0 for a cached interpreter pipeline
};

class LiveCompiler {
 public:
  // Starts the thread, which compiles the file once at once. `preview`:
  // compile for the interpreter before the specialized shader.
  // `quality`: command-line knobs over the file's render { }.
  LiveCompiler(const rt::VulkanContext& context, std::filesystem::path file, bool preview = true,
               bool optimize = true, QualityKnobs quality = {});
  ~LiveCompiler();  // stops and joins the thread
  LiveCompiler(const LiveCompiler&) = delete;
  LiveCompiler& operator=(const LiveCompiler&) = delete;

  // Finished compiles since the last call, oldest first.
  std::vector<CompiledScene> take_results();
  // Compile the file again (instrumented or not), as after a save.
  void request(bool instrumented);
  // The quality knobs over the file's render { } from the next compile on
  // (the overlay's quality choice); compiles again at once.
  void set_quality(QualityKnobs quality);
  // The live parameter values the interpreter bakes into its scene buffer (it
  // has no push constants for them); names or values a new version of the
  // file no longer allows are dropped.
  void set_parameter_values(std::map<std::string, double> values);
  // How many compiles have started (interpreter and specialized each count):
  // what a slider move must not change.
  std::uint64_t compiles_started() const { return compiles_started_.load(); }
  // Whether a compile is running or about to.
  bool busy() const { return busy_.load(); }

 private:
  void run();
  // Applies `change` under the lock and wakes the thread for a compile.
  void request_with(const std::function<void()>& change);
  void compile(std::uint64_t generation, Clock::time_point changed_at, bool instrumented, bool from_save);
  // True when a newer save or request is waiting: the current compile is stale.
  bool superseded();
  std::shared_ptr<const rt::ComputePipeline> interpreter_pipeline(const std::vector<std::uint32_t>& spirv,
                                                                  bool instrumented, double& created_ms);
  void post(CompiledScene result);
  // Edits of the files the scene includes recompile it too.
  void watch_included(const std::vector<std::string>& files);

  const rt::VulkanContext& context_;
  std::filesystem::path file_;
  bool preview_;
  bool optimize_;

  std::mutex mutex_;                  // guards the members below it
  QualityKnobs quality_;
  std::vector<CompiledScene> results_;
  std::map<std::string, double> parameter_values_;
  bool requested_ = true;             // compile the first version at once
  bool saved_ = false;                // the request came from a save
  bool instrumented_ = false;
  bool stop_ = false;

  std::atomic<std::uint64_t> compiles_started_{0};
  std::atomic<bool> busy_{true};
  // Compile-thread only.
  std::optional<FileWatcher> watcher_;
  std::string watch_warning_;  // why there is no watcher, for the first result
  std::shared_ptr<const rt::ComputePipeline> interpreter_[2];  // by instrumented
  int wake_fd_ = -1;                                           // eventfd: a request or stop
  std::thread thread_;
};

}  // namespace sdfc::view
