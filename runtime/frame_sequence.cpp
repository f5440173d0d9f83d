#include "frame_sequence.h"

#include <cerrno>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <string_view>
#include <system_error>
#include <vector>

#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fmt/format.h>

extern char** environ;

namespace sdfc::rt {

std::optional<std::filesystem::path> numbered_path(const std::filesystem::path& pattern, std::uint32_t frame) {
  const std::string text = pattern.string();
  std::string out;
  int fields = 0;
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (text[i] != '%') {
      out += text[i];
      continue;
    }
    if (i + 1 < text.size() && text[i + 1] == '%') {  // %% is a percent sign
      out += '%';
      ++i;
      continue;
    }
    // %d or %0Nd, N one digit: the frame, zero-padded to N digits.
    std::size_t j = i + 1;
    int width = 0;
    if (j + 1 < text.size() && text[j] == '0' && text[j + 1] >= '1' && text[j + 1] <= '9') {
      width = text[j + 1] - '0';
      j += 2;
    }
    if (j >= text.size() || text[j] != 'd') return std::nullopt;
    out += fmt::format("{:0{}}", frame, width);
    ++fields;
    i = j;
  }
  if (fields != 1) return std::nullopt;
  return std::filesystem::path(out);
}

namespace {

// The container ffmpeg writes for each clip extension (given with -f, so the
// temporary file's name need not say it).
const char* clip_format(const std::filesystem::path& path) {
  const std::string ext = path.extension().string();
  if (ext == ".mp4") return "mp4";
  if (ext == ".gif") return "gif";
  if (ext == ".webm") return "webm";
  if (ext == ".mkv") return "matroska";
  if (ext == ".mov") return "mov";
  return nullptr;
}

class PngSequence final : public FrameSequence {
 public:
  explicit PngSequence(std::filesystem::path pattern) : pattern_(std::move(pattern)) {}

  std::string add(std::uint32_t index, const Rgba8Image& image) override {
    const std::filesystem::path path = *numbered_path(pattern_, index);  // checked by open()
    if (index == 0 && path.has_parent_path()) {
      std::error_code ec;
      std::filesystem::create_directories(path.parent_path(), ec);
      if (ec) return fmt::format("cannot create '{}': {}", path.parent_path().string(), ec.message());
    }
    return write_png(path, image);
  }
  std::string finish() override { return {}; }
  std::string description() const override { return pattern_.string(); }

 private:
  std::filesystem::path pattern_;
};

// ffmpeg reading raw RGBA frames from a pipe, writing a temporary file that
// finish() renames over the output.
class ClipSequence final : public FrameSequence {
 public:
  ~ClipSequence() override {
    if (pid_ <= 0) return;
    if (pipe_ >= 0) close(pipe_);
    kill(pid_, SIGTERM);
    int status = 0;
    waitpid(pid_, &status, 0);
    std::error_code ignored;
    std::filesystem::remove(temporary_, ignored);
  }

  static std::unique_ptr<FrameSequence> start(const std::filesystem::path& output, const SequenceOptions& o,
                                              std::string& error) {
    const std::string ffmpeg = find_ffmpeg();
    if (ffmpeg.empty()) {
      error = fmt::format("'{}' is a clip, and clips are encoded by ffmpeg, which is not installed (apt install ffmpeg); "
                          "or write numbered PNGs, e.g. -o frames/%04d.png",
                          output.string());
      return nullptr;
    }
    auto clip = std::unique_ptr<ClipSequence>(new ClipSequence);
    clip->output_ = output;
    clip->temporary_ = output.parent_path() / ("." + output.filename().string() + ".partial");
    clip->frame_bytes_ = std::size_t{o.width} * o.height * 4;
    const bool gif = output.extension() == ".gif";
    std::vector<std::string> args = {ffmpeg, "-hide_banner", "-loglevel", "error", "-y",
                                     "-f", "rawvideo", "-pix_fmt", "rgba", "-video_size", fmt::format("{}x{}", o.width, o.height),
                                     "-framerate", fmt::format("{}", o.fps), "-i", "pipe:0"};
    if (gif) {
      // One palette for the whole clip, made from its frames: far fewer bands than the fixed one.
      args.insert(args.end(), {"-vf", "split[a][b];[a]palettegen=stats_mode=diff[p];[b][p]paletteuse", "-loop", o.loop ? "0" : "-1"});
    } else {
      // The players' pixel format, which needs even sizes.
      args.insert(args.end(), {"-vf", "pad=ceil(iw/2)*2:ceil(ih/2)*2", "-pix_fmt", "yuv420p"});
    }
    args.insert(args.end(), {"-f", clip_format(output), clip->temporary_.string()});
    if (std::string e = clip->spawn(args); !e.empty()) {
      error = e;
      return nullptr;
    }
    return clip;
  }

  std::string add(std::uint32_t, const Rgba8Image& image) override {
    if (image.pixels.size() != frame_bytes_) return "a frame of another size than the clip's";
    const auto* data = image.pixels.data();
    std::size_t left = image.pixels.size();
    while (left > 0) {
      const ssize_t n = write(pipe_, data, left);
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) return fmt::format("ffmpeg stopped reading frames ({})", std::strerror(errno));
      data += n;
      left -= static_cast<std::size_t>(n);
    }
    return {};
  }

  std::string finish() override {
    close(pipe_);
    pipe_ = -1;
    int status = 0;
    while (waitpid(pid_, &status, 0) < 0 && errno == EINTR) {
    }
    pid_ = 0;
    std::error_code ec;
    if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
      std::filesystem::remove(temporary_, ec);
      return fmt::format("ffmpeg failed making '{}' (exit status {}); nothing was written", output_.string(),
                         WIFEXITED(status) ? WEXITSTATUS(status) : -1);
    }
    std::filesystem::rename(temporary_, output_, ec);
    if (ec) {
      std::filesystem::remove(temporary_, ec);
      return fmt::format("cannot write '{}': {}", output_.string(), ec.message());
    }
    return {};
  }

  std::string description() const override { return output_.string(); }

 private:
  ClipSequence() = default;

  std::string spawn(const std::vector<std::string>& args) {
    int fds[2];
    if (pipe(fds) != 0) return fmt::format("cannot start ffmpeg: {}", std::strerror(errno));
    // A write to an ffmpeg that has quit fails with EPIPE instead of ending sdfr.
    std::signal(SIGPIPE, SIG_IGN);
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_adddup2(&actions, fds[0], STDIN_FILENO);
    posix_spawn_file_actions_addclose(&actions, fds[1]);
    std::vector<char*> argv;
    for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    const int result = posix_spawn(&pid_, args[0].c_str(), &actions, nullptr, argv.data(), environ);
    posix_spawn_file_actions_destroy(&actions);
    close(fds[0]);
    if (result != 0) {
      close(fds[1]);
      pid_ = 0;
      return fmt::format("cannot start ffmpeg: {}", std::strerror(result));
    }
    pipe_ = fds[1];
    return {};
  }

  std::filesystem::path output_, temporary_;
  std::size_t frame_bytes_ = 0;
  pid_t pid_ = 0;
  int pipe_ = -1;
};

}  // namespace

bool is_clip_path(const std::filesystem::path& path) { return clip_format(path) != nullptr; }

std::string find_ffmpeg() {
  const char* path = std::getenv("PATH");
  std::string_view dirs = path ? path : "/usr/bin:/bin";
  while (!dirs.empty()) {
    const std::size_t colon = dirs.find(':');
    const std::filesystem::path candidate = std::filesystem::path(dirs.substr(0, colon)) / "ffmpeg";
    if (access(candidate.c_str(), X_OK) == 0) return candidate.string();
    dirs = colon == std::string_view::npos ? std::string_view{} : dirs.substr(colon + 1);
  }
  return {};
}

std::unique_ptr<FrameSequence> FrameSequence::open(const std::filesystem::path& output, const SequenceOptions& options,
                                                   std::string& error) {
  if (is_clip_path(output)) return ClipSequence::start(output, options, error);
  if (!numbered_path(output, 0)) {
    error = fmt::format("'{}' takes one picture; an animation needs a numbered name with one %d or %04d "
                        "(e.g. frames/%04d.png) or a clip (.mp4, .gif, .webm, .mkv, .mov)",
                        output.string());
    return nullptr;
  }
  return std::make_unique<PngSequence>(output);
}

}  // namespace sdfc::rt
