// The extremes suite: scenes at the edges of 32-bit floats and sphere
// tracing (tests/extremes/README.md), rendered on lavapipe with the
// validation layer and compared with the converged double-precision CPU
// reference traced in world coordinates. Each case must meet its bound, or
// warn, or be refused, as extreme_cases.cpp says; no case may write a NaN.
// With SDFC_EXTREMES_TABLE=FILE the run writes its table there
// (tools/update-extremes-table.sh regenerates the README).
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <map>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "extreme_cases.h"
#include "image_agreement.h"
#include "image_output.h"
#include "interface.h"
#include "render_support.h"

namespace sdfc::extremes {
namespace {

constexpr std::uint32_t kSize = 96;

struct Row {
  ExtremeCase c;
  std::string verdict;
  std::size_t non_finite = 0;
  double off_reference = -1, off_reference_before = -1;  // -1: not measured
  double off_origin = -1, off_origin_before = -1;
  double exhausted = -1;
  std::size_t reference_exhausted = 0;
  bool warned = false;
};

std::vector<Row>& rows() {
  static std::vector<Row> all;
  return all;
}

CompileOutput compile_case(const ExtremeCase& c, bool camera_relative) {
  CompileOptions options;
  options.camera_relative = camera_relative;
  return compile_source(c.name + ".sdf", c.scene, options);
}

// The shaded frames of cases that others must look like, by name.
const rt::Frame& shaded_of(const std::string& name) {
  static std::map<std::string, rt::Frame> frames;
  if (auto it = frames.find(name); it != frames.end()) return it->second;
  for (const ExtremeCase& c : extreme_cases())
    if (c.name == name) return frames[name] = test::render(compile_case(c, true), iface::kViewShaded, kSize, kSize);
  throw std::logic_error("no extremes case " + name);
}

class Extreme : public ::testing::TestWithParam<ExtremeCase> {};

TEST_P(Extreme, MeetsItsBoundOrSaysWhy) {
  const ExtremeCase& c = GetParam();
  Row row{c};
  CompileOutput after = compile_case(c, true);
  std::cout << after.diagnostics;
  if (c.expect == Expect::Refuse) {
    EXPECT_FALSE(after.ok) << c.name << " should be refused";
    EXPECT_NE(after.diagnostics.find(c.message), std::string::npos) << after.diagnostics;
    EXPECT_NE(after.diagnostics.find("error:"), std::string::npos);
    row.verdict = after.ok ? "NOT REFUSED" : "refused";
    rows().push_back(row);
    return;
  }
  ASSERT_TRUE(after.ok && after.module) << after.diagnostics;
  row.warned = after.diagnostics.find("warning:") != std::string::npos;
  const bool warned_as_expected = !c.message.empty() && after.diagnostics.find(c.message) != std::string::npos;
  if (c.expect == Expect::Warn) { EXPECT_TRUE(warned_as_expected) << "expected a warning with '" << c.message << "':\n" << after.diagnostics; }

  CompileOutput before = compile_case(c, false);
  ASSERT_TRUE(before.ok && before.module) << before.diagnostics;
  rt::Frame shaded = test::render(after, iface::kViewShaded, kSize, kSize);
  rt::Frame normals = test::render(after, iface::kViewNormal, kSize, kSize);
  rt::Frame normals_before = test::render(before, iface::kViewNormal, kSize, kSize);
  row.non_finite = rt::count_non_finite(shaded) + rt::count_non_finite(normals);
  EXPECT_EQ(row.non_finite, 0u) << "NaN or Inf pixels";
  row.exhausted = shaded.exhausted_primary_fraction();

  // The truth: the scene as written, in double precision, with no step cap that matters.
  reference::TraceImage cpu =
      reference::trace(*before.module, kSize, kSize, 0, reference::TraceOptions::converged());
  row.reference_exhausted = cpu.exhausted;
  row.off_reference = agree_with_reference(normals, cpu, *after.module).fraction();
  row.off_reference_before = agree_with_reference(normals_before, cpu, *after.module).fraction();
  if (!c.same_as.empty()) {
    const rt::Frame& origin = shaded_of(c.same_as);
    row.off_origin = agree_in_colour(shaded, origin).fraction();
    row.off_origin_before = agree_in_colour(test::render(before, iface::kViewShaded, kSize, kSize), origin).fraction();
  }
  std::cout << fmt::format("[ {} ] off vs reference {:.4f} (absolute coordinates {:.4f}), off vs origin {:.4f} ({:.4f}), "
                           "exhausted {:.4f}, reference exhausted {}\n",
                           c.name, row.off_reference, row.off_reference_before, row.off_origin, row.off_origin_before,
                           row.exhausted, row.reference_exhausted);
  if (c.expect == Expect::Match) {
    EXPECT_EQ(cpu.exhausted, 0u) << "the reference must converge";
    EXPECT_LE(row.off_reference, c.bound) << "pixels more than one pixel off the reference";
    if (!c.same_as.empty()) { EXPECT_LE(row.off_origin, c.bound) << "pixels more than one pixel off the scene at the origin"; }
    EXPECT_LE(row.exhausted, rt::Frame::kExhaustedWarningFraction) << "primary rays out of steps";
    const bool met = row.off_reference <= c.bound && (c.same_as.empty() || row.off_origin <= c.bound) &&
                     row.exhausted <= rt::Frame::kExhaustedWarningFraction && cpu.exhausted == 0 && row.non_finite == 0;
    row.verdict = met ? "meets bound" : "FAILS";
  } else {
    row.verdict = warned_as_expected && row.non_finite == 0 ? "warned" : "FAILS";
  }
  EXPECT_TRUE(test::context().validation_messages().empty()) << test::context().validation_messages().front();
  rows().push_back(row);
}

std::string case_name(const ::testing::TestParamInfo<ExtremeCase>& info) { return info.param.name; }

INSTANTIATE_TEST_SUITE_P(Extremes, Extreme, ::testing::ValuesIn(extreme_cases()), case_name);

std::string percent(double v) { return v < 0 ? "–" : fmt::format("{:.2f} %", 100 * v); }

// Writes the table when asked (tools/update-extremes-table.sh).
class TableWriter : public ::testing::Environment {
 public:
  void TearDown() override {
    const char* path = std::getenv("SDFC_EXTREMES_TABLE");
    if (!path) return;
    std::string out =
        "| case | group | expected | NaN/Inf | off vs reference | (absolute coords) | off vs origin | (absolute coords) | "
        "exhausted | reference exhausted | warning | verdict |\n"
        "|---|---|---|---|---|---|---|---|---|---|---|---|\n";
    for (const Row& r : rows()) {
      const char* expected = r.c.expect == Expect::Match ? "match" : r.c.expect == Expect::Warn ? "warning" : "refusal";
      std::string bound = r.c.expect == Expect::Match ? fmt::format(" ≤ {:.1f} %", 100 * r.c.bound) : "";
      out += fmt::format("| `{}` | {} | {}{} | {} | {} | {} | {} | {} | {} | {} | {} | {} |\n", r.c.name, r.c.group, expected,
                         bound, r.c.expect == Expect::Refuse ? "–" : std::to_string(r.non_finite), percent(r.off_reference),
                         percent(r.off_reference_before), percent(r.off_origin), percent(r.off_origin_before),
                         percent(r.exhausted), r.c.expect == Expect::Refuse ? "–" : std::to_string(r.reference_exhausted),
                         r.c.message.empty() ? (r.warned ? "(some)" : "none") : "`" + r.c.message + "`", r.verdict);
    }
    std::ofstream(path) << out;
  }
};

const auto* const kTable = ::testing::AddGlobalTestEnvironment(new TableWriter);

}  // namespace
}  // namespace sdfc::extremes
