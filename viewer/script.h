// `sdfview --script FILE`: steps that drive the viewer without a person, one
// per line ('#' starts a comment), run in order, one step per frame unless a
// step waits:
//   wait-frames N              render N frames
//   wait-compile [SECONDS]     until the newest version of the scene is showing
//                              as the specialized shader, or failed (default 60 s)
//   write-file TARGET SOURCE   save SOURCE's text as TARGET the way editors do:
//                              a temporary file in TARGET's folder, renamed over it
//   write-partial TARGET SOURCE BYTES
//                              write only SOURCE's first BYTES bytes, in place
//                              (a save caught half-way)
//   screenshot PATH            the current view as a PNG
//   status PATH                the viewer's state as JSON (compiles, error, ...)
//   set-param NAME VALUE       move a parameter's slider
//   view NAME                  shaded | distance | exhausted | normal | steps | evaluations
//   orbit YAW PITCH            degrees
//   pan RIGHT UP               in view heights
//   zoom FACTOR                > 1 moves closer
//   reset-camera | frame-scene
//   resize WIDTH HEIGHT        the window (or the offscreen image)
//   quit
#pragma once
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace sdfc::view {

enum class StepKind {
  WaitFrames, WaitCompile, WriteFile, WritePartial, Screenshot, Status, SetParam, SetTime, Play, View, Quality,
  Orbit, Pan, Zoom, ResetCamera, FrameScene, Resize, Quit,
};

struct ScriptStep {
  StepKind kind;
  std::vector<std::string> args;  // as written; numbers already checked
  std::uint32_t line = 0;
};

struct Script {
  std::vector<ScriptStep> steps;
  std::string error;  // "FILE:LINE: error: ..." when the script is malformed
  bool ok() const { return error.empty(); }
};

Script parse_script(const std::filesystem::path& path);
Script parse_script_text(const std::string& name, const std::string& text);

// What write-file does: TARGET's new text in a temporary file beside it,
// renamed over it. Returns "" or why it failed.
std::string save_like_an_editor(const std::filesystem::path& target, const std::string& text);

}  // namespace sdfc::view
