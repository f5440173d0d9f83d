// The one table of quality knobs (compiler/ir/render_quality.h,
// SDFC_QUALITY_KNOBS) walked against everything generated from it: every knob
// is accepted by `render { }` and by the flags of every tool with the same
// range and the same message, and appears in the reflection, its schema,
// grammar/reference.md and the README.
#include <fstream>
#include <sstream>

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <sdfc/sdfc.h>

#include "shell/quality_flags.h"
#include "driver/compile.h"
#include "ir/render_quality.h"
#include "run_command.h"

namespace sdfc {
namespace {

using nlohmann::json;

std::string read_file(const std::string& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// Values in, at and just past each end of a knob's range, a fraction for a
// count, extremes of a float, and words.
std::vector<std::string> probes(const ir::KnobInfo& k) {
  std::vector<std::string> out;
  if (k.kind == ir::KnobKind::Choice) {
    for (std::string_view c : k.choices) out.emplace_back(c);
    out.insert(out.end(), {"bogus", "1"});
    return out;
  }
  const double span = k.high - k.low;
  for (double v : {k.low, k.high, k.low - 1, k.low - 1e-9, k.high + 1, k.high * 2, k.low + span / 2, k.low + 0.5, 0.0, -1.0,
                   1e-31, 1e31})
    out.push_back(fmt::format("{}", v));
  out.emplace_back("abc");
  return out;
}

// "" when `render { }` takes the value, else the error it reports about the
// knob's own line (a clash with another knob, reported at `render`, aside).
std::string render_error(const ir::KnobInfo& k, const std::string& value) {
  CompileOptions options;
  options.stop_after_glsl = true;
  CompileOutput out = compile_source("t.sdf", fmt::format("render {{\n  {} {}\n}}\nsphere {{ }}\n", k.name, value), options);
  std::istringstream lines(out.diagnostics);
  for (std::string line; std::getline(lines, line);)
    if (line.starts_with("t.sdf:2:") && line.find("error:") != std::string::npos) return line;
  return "";
}

TEST(KnobTable, RenderBlockAndEveryFlagParserAcceptTheSameValues) {
  for (const ir::KnobInfo& k : ir::kKnobs) {
    for (const std::string& value : probes(k)) {
      SCOPED_TRACE(fmt::format("{} {}", k.name, value));
      const std::string in_file = render_error(k, value);
      const std::string by_api = api::check_quality_knob(std::string(k.name), value);
      EXPECT_EQ(in_file.empty(), by_api.empty()) << "render { }: " << in_file << "\nflag: " << by_api;
      // The same words (the file's says where, and names what it found).
      if (!by_api.empty() && !in_file.empty()) {
        const std::string words = by_api.substr(0, std::min(by_api.find(" (got"), by_api.find(", got")));
        if (!by_api.starts_with(fmt::format("'{}' expects a", k.name))) {  // text that is no number: no such thing in a file
          EXPECT_NE(in_file.find(words), std::string::npos) << in_file << "\nvs " << by_api;
        }
      }
      // The flags every tool adds (shell/quality_flags.h) refuse it as a usage error.
      CLI::App app;
      cli::add_quality_flags(app, [](const std::string& knob, const std::string& v) { return api::check_quality_knob(knob, v); });
      std::vector<std::string> args = {value, std::string(k.flag)};  // CLI11 parses a reversed vector
      bool parsed = true;
      try {
        app.parse(args);
      } catch (const CLI::ParseError&) {
        parsed = false;
      }
      EXPECT_EQ(parsed, by_api.empty());
    }
  }
}

// The programs themselves: every flag in each one's --help, and a value out
// of range refused with the table's message and a usage error.
TEST(KnobTable, EveryToolOffersEveryKnobAsAFlag) {
  const std::string scene = std::string(SDFC_SOURCE_DIR) + "/examples/blends.sdf";
  for (const std::string tool : {SDFC_BINARY, SDFR_BINARY, SDFVIEW_BINARY}) {
    test::Finished help = test::run_command(tool + " --help");
    EXPECT_EQ(help.status, 0) << tool;
    for (const ir::KnobInfo& k : ir::kKnobs) {
      EXPECT_NE(help.output.find(std::string(k.flag)), std::string::npos) << tool << " lacks " << k.flag;
      if (k.kind == ir::KnobKind::Choice) continue;
      const std::string refused = fmt::format("{}", k.high * 2 + 1);
      test::Finished run = test::run_command(fmt::format("{} {} {} {}", tool, scene, k.flag, refused));
      EXPECT_NE(run.status, 0) << tool << " " << k.flag << " " << refused;
      EXPECT_NE(run.output.find(api::check_quality_knob(std::string(k.name), refused)), std::string::npos)
          << tool << ": " << run.output;
    }
  }
  // The sweep takes lists of every knob's values.
  test::Finished sweep = test::run_command(std::string(SDFC_BENCH_BINARY) + " sweep --help");
  EXPECT_EQ(sweep.status, 0);
  for (const ir::KnobInfo& k : ir::kKnobs)
    EXPECT_NE(sweep.output.find(std::string(k.flag)), std::string::npos) << "the sweep lacks " << k.flag;
}

TEST(KnobTable, ThePublicListIsTheTable) {
  const std::vector<api::QualityKnob> knobs = api::quality_knobs();
  ASSERT_EQ(knobs.size(), ir::kKnobCount);
  for (std::size_t i = 0; i < knobs.size(); ++i) {
    EXPECT_EQ(knobs[i].name, ir::kKnobs[i].name);
    EXPECT_EQ(knobs[i].flag, ir::kKnobs[i].flag);
    EXPECT_EQ(knobs[i].range, ir::knob_range_text(ir::kKnobs[i]));
    EXPECT_EQ(knobs[i].choices.size(), ir::kKnobs[i].choices.size());
    // Its default is a value it accepts.
    EXPECT_EQ(api::check_quality_knob(knobs[i].name, knobs[i].default_value), "") << knobs[i].name;
  }
}

TEST(KnobTable, TheReflectionAndItsSchemaCarryEveryKnob) {
  api::Result r = api::compile_source("sphere { }", "t.sdf");
  ASSERT_TRUE(r.ok) << r.diagnostics_text;
  const json render = json::parse(r.reflection)["render"];
  const json schema = json::parse(read_file(std::string(SDFC_SOURCE_DIR) + "/schemas/reflection.schema.json"));
  const json& render_schema = schema["properties"]["render"];
  // The default camera is the one the presets' lengths are for, and a unit
  // sphere bounds nothing beyond max_distance: every knob at its default.
  for (const api::QualityKnob& k : api::quality_knobs()) {
    ASSERT_TRUE(render.contains(k.name)) << k.name;
    EXPECT_TRUE(render_schema["properties"].contains(k.name)) << k.name;
    EXPECT_NE(std::find(render_schema["required"].begin(), render_schema["required"].end(), k.name), render_schema["required"].end())
        << k.name;
    if (render[k.name].is_string()) EXPECT_EQ(render[k.name].get<std::string>(), k.default_value) << k.name;
    else EXPECT_EQ(render[k.name].get<double>(), std::stod(k.default_value)) << k.name;
  }
}

TEST(KnobTable, TheReferenceDocumentsEveryKnobWithItsRange) {
  const std::string reference = read_file(std::string(SDFC_SOURCE_DIR) + "/grammar/reference.md");
  for (const ir::KnobInfo& k : ir::kKnobs) {
    const std::string row = fmt::format("| `{}` | {}", k.name, ir::knob_range_text(k));
    EXPECT_NE(reference.find(row), std::string::npos) << "grammar/reference.md has no row starting " << row;
  }
  // The README's table of what each knob trades names every flag.
  const std::string readme = read_file(std::string(SDFC_SOURCE_DIR) + "/README.md");
  const std::string trades = readme.substr(readme.find("## Speed versus accuracy"));
  for (const ir::KnobInfo& k : ir::kKnobs)
    EXPECT_NE(trades.find(fmt::format("`{}`", k.flag)), std::string::npos) << "README, Speed versus accuracy, lacks " << k.flag;
}

TEST(KnobTable, APresetCountsAsNotSetAndMaxStepsCarriesShadowSteps) {
  ir::RenderSettings s;
  ir::set_knob(s, ir::Knob::epsilon, 1e-4);
  EXPECT_TRUE(s.set_by_user(ir::Knob::epsilon));
  ir::set_knob(s, ir::Knob::quality, static_cast<double>(ir::Quality::Exact));
  EXPECT_FALSE(s.set_by_user(ir::Knob::epsilon));  // the preset's, fitted to the view
  EXPECT_EQ(s.epsilon, ir::preset_knobs(ir::Quality::Exact).epsilon);
  ir::set_knob(s, ir::Knob::max_steps, 100);
  EXPECT_EQ(s.shadow_steps, 100u);
  ir::set_knob(s, ir::Knob::shadow_steps, 50);
  ir::set_knob(s, ir::Knob::max_steps, 200);
  EXPECT_EQ(s.shadow_steps, 50u);  // set by the user: stays
}

}  // namespace
}  // namespace sdfc
