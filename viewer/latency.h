// Edit → frame latency of the viewer: for each saved version of the scene,
// the time from the save to the first frame that shows it with the
// interpreter (the preview) and with the specialized shader.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "live_compiler.h"

namespace sdfc::view {

struct EditLatency {
  std::uint64_t generation = 0;
  Clock::time_point saved_at;  // the script's write, else when the compile thread saw it
  double to_preview_ms = -1;       // -1: never shown (superseded, failed, or no preview)
  double to_specialized_ms = -1;
};

class LatencyLog {
 public:
  // A scripted save: the next version seen counts from here, not from when
  // the compile thread noticed it.
  void saved(Clock::time_point at) { pending_saves_.push_back(at); }
  // The first frame of a compile result reached the screen at `shown_at`
  // (ignored unless a save started the compile).
  void shown(const CompiledScene& scene, Clock::time_point shown_at);
  const std::vector<EditLatency>& edits() const { return edits_; }
  // One frame of the render loop took `ms`, with a compile running or not:
  // the loop must not slow down while the compile thread works.
  void frame(double ms, bool compiling) { (compiling ? compiling_frames_ms_ : idle_frames_ms_).push_back(ms); }

  // A table (p50, p95 and max of both latencies; frame times while compiling
  // and not) and the samples as JSON.
  std::string table() const;
  std::string json() const;

 private:
  EditLatency& entry(const CompiledScene& scene);
  std::vector<Clock::time_point> pending_saves_;
  std::vector<EditLatency> edits_;
  std::vector<double> idle_frames_ms_, compiling_frames_ms_;
};

}  // namespace sdfc::view
