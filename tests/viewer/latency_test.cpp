#include <gtest/gtest.h>

#include "latency.h"

namespace sdfc::view {
namespace {

CompiledScene saved_scene(std::uint64_t generation, ShaderKind kind, Clock::time_point seen) {
  CompiledScene s;
  s.generation = generation;
  s.kind = kind;
  s.changed_at = seen;
  s.from_save = true;
  return s;
}

TEST(LatencyLog, CountsFromTheScriptedSaveAndKeepsTheFirstFrame) {
  const Clock::time_point t0 = Clock::now();
  using std::chrono::milliseconds;
  LatencyLog log;
  log.saved(t0);
  log.shown(saved_scene(2, ShaderKind::Interpreter, t0 + milliseconds(1)), t0 + milliseconds(10));
  log.shown(saved_scene(2, ShaderKind::Specialized, t0 + milliseconds(1)), t0 + milliseconds(40));
  log.shown(saved_scene(2, ShaderKind::Specialized, t0 + milliseconds(1)), t0 + milliseconds(90));  // a later frame
  // No scripted save: counts from when the compile thread saw it.
  log.shown(saved_scene(3, ShaderKind::Specialized, t0 + milliseconds(100)), t0 + milliseconds(120));
  ASSERT_EQ(log.edits().size(), 2u);
  EXPECT_NEAR(log.edits()[0].to_preview_ms, 10, 1e-6);
  EXPECT_NEAR(log.edits()[0].to_specialized_ms, 40, 1e-6);
  EXPECT_NEAR(log.edits()[1].to_specialized_ms, 20, 1e-6);
  EXPECT_LT(log.edits()[1].to_preview_ms, 0) << "never shown as a preview";
  EXPECT_NE(log.table().find("interpreter preview"), std::string::npos);
  EXPECT_NE(log.json().find("\"p95_ms\""), std::string::npos);
}

}  // namespace
}  // namespace sdfc::view
