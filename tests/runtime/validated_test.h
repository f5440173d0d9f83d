// Fixture for tests that touch a device: a lavapipe-or-whatever context with
// the validation layer on, and a failure if the layer said anything by the
// time the test body (and every object it created) is gone.
#pragma once
#include <optional>
#include <string>

#include <gtest/gtest.h>

#include "vulkan_context.h"

namespace sdfc::rt::test {

inline std::string join_lines(const std::vector<std::string>& lines) {
  std::string text;
  for (const std::string& line : lines) text += line + "\n";
  return text;
}

class ValidatedTest : public ::testing::Test {
 protected:
  void SetUp() override { context_.emplace(ContextOptions{.validation = true}); }
  void TearDown() override {
    if (!context_) return;  // SetUp failed and reported why
    EXPECT_TRUE(context_->validation_messages().empty()) << join_lines(context_->validation_messages());
  }
  const VulkanContext& context() const { return *context_; }

 private:
  std::optional<VulkanContext> context_;  // optional: VulkanContext is not movable
};

}  // namespace sdfc::rt::test
