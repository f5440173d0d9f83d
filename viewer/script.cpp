#include "script.h"

#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>
#include <string_view>

#include <fmt/format.h>
#include <unistd.h>

namespace sdfc::view {
namespace {

struct StepSpec {
  std::string_view name;
  StepKind kind;
  std::size_t min_args, max_args;
  std::size_t numbers_from;  // args from this index on must be numbers
};

constexpr StepSpec kSteps[] = {
    {"wait-frames", StepKind::WaitFrames, 1, 1, 0},
    {"wait-compile", StepKind::WaitCompile, 0, 1, 0},
    {"write-file", StepKind::WriteFile, 2, 2, 2},
    {"write-partial", StepKind::WritePartial, 3, 3, 2},
    {"screenshot", StepKind::Screenshot, 1, 1, 1},
    {"status", StepKind::Status, 1, 1, 1},
    {"set-param", StepKind::SetParam, 2, 2, 1},
    {"set-time", StepKind::SetTime, 1, 1, 0},
    {"play", StepKind::Play, 0, 0, 0},
    {"view", StepKind::View, 1, 1, 1},
    {"quality", StepKind::Quality, 1, 1, 1},
    {"orbit", StepKind::Orbit, 2, 2, 0},
    {"pan", StepKind::Pan, 2, 2, 0},
    {"zoom", StepKind::Zoom, 1, 1, 0},
    {"reset-camera", StepKind::ResetCamera, 0, 0, 0},
    {"frame-scene", StepKind::FrameScene, 0, 0, 0},
    {"resize", StepKind::Resize, 2, 2, 0},
    {"quit", StepKind::Quit, 0, 0, 0},
};

bool is_number(const std::string& text) {
  double value = 0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  return error == std::errc() && end == text.data() + text.size() && std::isfinite(value);
}

}  // namespace

Script parse_script_text(const std::string& name, const std::string& text) {
  Script script;
  std::istringstream lines(text);
  std::string line;
  for (std::uint32_t number = 1; std::getline(lines, line); ++number) {
    if (const auto hash = line.find('#'); hash != std::string::npos) line.resize(hash);
    std::istringstream words(line);
    std::vector<std::string> tokens;
    for (std::string word; words >> word;) tokens.push_back(word);
    if (tokens.empty()) continue;
    const StepSpec* spec = nullptr;
    for (const StepSpec& s : kSteps)
      if (s.name == tokens[0]) spec = &s;
    auto fail = [&](const std::string& message) {
      script.error = fmt::format("{}:{}: error: {}", name, number, message);
      return script;
    };
    if (!spec) return fail(fmt::format("unknown step '{}'", tokens[0]));
    ScriptStep step{spec->kind, {tokens.begin() + 1, tokens.end()}, number};
    if (step.args.size() < spec->min_args || step.args.size() > spec->max_args)
      return fail(fmt::format("'{}' takes {} argument(s), got {}", spec->name,
                              spec->min_args == spec->max_args ? fmt::format("{}", spec->min_args)
                                                               : fmt::format("{} to {}", spec->min_args, spec->max_args),
                              step.args.size()));
    for (std::size_t i = spec->numbers_from; i < step.args.size(); ++i)
      if (!is_number(step.args[i])) return fail(fmt::format("'{}': '{}' is not a number", spec->name, step.args[i]));
    script.steps.push_back(std::move(step));
  }
  return script;
}

Script parse_script(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    Script script;
    script.error = fmt::format("sdfview: error: cannot read script '{}'", path.string());
    return script;
  }
  std::stringstream text;
  text << in.rdbuf();
  return parse_script_text(path.string(), text.str());
}

std::string save_like_an_editor(const std::filesystem::path& target, const std::string& text) {
  std::filesystem::path tmp = target;
  tmp += fmt::format(".sdfview-{}.tmp", getpid());
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    out << text;
    if (!out) return fmt::format("cannot write '{}'", tmp.string());
  }
  std::error_code error;
  std::filesystem::rename(tmp, target, error);
  if (error) return fmt::format("cannot rename '{}' over '{}': {}", tmp.string(), target.string(), error.message());
  return {};
}

}  // namespace sdfc::view
