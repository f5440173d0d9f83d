// Where an animation's frames go: numbered PNGs ("frames/%04d.png") or one
// clip that ffmpeg encodes (.mp4, .gif, .webm, .mkv, .mov). Nothing lands
// half-written: each PNG goes through a temporary file, and a clip is
// encoded under a temporary name and renamed into place after its last frame.
#pragma once
#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>

#include "image_output.h"

namespace sdfc::rt {

// The file of frame `frame` for a printf-style pattern with exactly one
// %d or %0Nd ("out/%04d.png" → "out/0012.png"); nullopt when `pattern` has
// no such field, more than one, or any other % field.
std::optional<std::filesystem::path> numbered_path(const std::filesystem::path& pattern, std::uint32_t frame);
// A name ffmpeg makes a clip of, by its extension.
bool is_clip_path(const std::filesystem::path& path);
// ffmpeg on PATH, or "" when it is not installed.
std::string find_ffmpeg();

struct SequenceOptions {
  std::uint32_t width = 0, height = 0;
  double fps = 30;
  bool loop = true;  // a GIF loops forever, else plays once
};

// One frame after another into a PNG pattern or a clip.
class FrameSequence {
 public:
  // "" and a sequence, or why `output` cannot take one (no ffmpeg, a bad pattern).
  static std::unique_ptr<FrameSequence> open(const std::filesystem::path& output, const SequenceOptions& options,
                                             std::string& error);
  virtual ~FrameSequence() = default;
  // Frame `index` (0, 1, ... in order); "" on success, else why not.
  virtual std::string add(std::uint32_t index, const Rgba8Image& image) = 0;
  // After the last frame: the clip into place. "" on success.
  virtual std::string finish() = 0;
  // What the user gets, for the report: "frames/%04d.png" or "clip.mp4".
  virtual std::string description() const = 0;
};

}  // namespace sdfc::rt
