#include <cstdlib>
#include <optional>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include "validated_test.h"
#include "vulkan_check.h"
#include "vulkan_context.h"

namespace sdfc::rt {
namespace {

// Sets an environment variable for one scope, restoring the previous value.
class ScopedEnv {
 public:
  ScopedEnv(const char* name, const char* value) : name_(name) {
    if (const char* old = std::getenv(name)) old_ = old;
    ::setenv(name, value, 1);
  }
  ~ScopedEnv() {
    if (old_) ::setenv(name_, old_->c_str(), 1);
    else ::unsetenv(name_);
  }
  ScopedEnv(const ScopedEnv&) = delete;
  ScopedEnv& operator=(const ScopedEnv&) = delete;

 private:
  const char* name_;
  std::optional<std::string> old_;
};

TEST(VulkanCheck, NamesTheCallAndTheResult) {
  EXPECT_NO_THROW(check(VK_SUCCESS, "vkCreateDevice(physical, &info, nullptr, &device)"));
  try {
    check(VK_ERROR_INITIALIZATION_FAILED, "vkCreateDevice(physical, &info, nullptr, &device)");
    FAIL() << "check() did not throw";
  } catch (const VulkanError& e) {
    EXPECT_STREQ(e.what(), "vkCreateDevice failed: VK_ERROR_INITIALIZATION_FAILED");
    EXPECT_EQ(e.result(), VK_ERROR_INITIALIZATION_FAILED);
  }
  EXPECT_EQ(result_name(static_cast<VkResult>(-12345)), "VkResult(-12345)");
}

TEST(DevicePreference, Parses) {
  EXPECT_EQ(parse_device_preference("auto"), DevicePreference::Auto);
  EXPECT_EQ(parse_device_preference("gpu"), DevicePreference::Gpu);
  EXPECT_EQ(parse_device_preference("cpu"), DevicePreference::Cpu);
  EXPECT_EQ(parse_device_preference("GPU"), std::nullopt);
  EXPECT_EQ(parse_device_preference(""), std::nullopt);
}

using VulkanContextTest = test::ValidatedTest;

TEST_F(VulkanContextTest, ValidationOnPicksADeviceWithoutMessages) {
  EXPECT_TRUE(context().validation_enabled());
  EXPECT_FALSE(context().device_name().empty());
  EXPECT_NE(context().device(), VK_NULL_HANDLE);
  EXPECT_NE(context().queue(), VK_NULL_HANDLE);
  EXPECT_NE(context().command_pool(), VK_NULL_HANDLE);
  EXPECT_GT(context().timestamp_period(), 0.0f);
  EXPECT_TRUE(context().validation_messages().empty()) << test::join_lines(context().validation_messages());
}

// Without this the "no messages" checks elsewhere would prove nothing.
TEST(VulkanContext, RecordsValidationMessages) {
  const VulkanContext context({.device = DevicePreference::Cpu, .validation = true});
  VkBufferCreateInfo info{VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO};
  info.size = 0;  // invalid: VUID-VkBufferCreateInfo-size-00912
  info.usage = VK_BUFFER_USAGE_STORAGE_BUFFER_BIT;
  VkBuffer buffer = VK_NULL_HANDLE;
  if (vkCreateBuffer(context.device(), &info, nullptr, &buffer) == VK_SUCCESS)
    vkDestroyBuffer(context.device(), buffer, nullptr);
  ASSERT_FALSE(context.validation_messages().empty());
  EXPECT_NE(context.validation_messages().front().find("size-00912"), std::string::npos)
      << test::join_lines(context.validation_messages());
}

TEST(VulkanContext, AutoDefersToSdfcDevice) {
  const ScopedEnv env("SDFC_DEVICE", "cpu");
  const VulkanContext context;
  EXPECT_TRUE(context.is_cpu()) << context.device_name();
  EXPECT_FALSE(context.validation_enabled());
}

TEST(VulkanContext, ExplicitChoiceOverridesSdfcDevice) {
  const ScopedEnv env("SDFC_DEVICE", "gpu");
  const VulkanContext context({.device = DevicePreference::Cpu});
  EXPECT_TRUE(context.is_cpu()) << context.device_name();
}

TEST(VulkanContext, BadSdfcDeviceIsRejected) {
  const ScopedEnv env("SDFC_DEVICE", "tpu");
  EXPECT_THROW(VulkanContext{}, std::invalid_argument);
}

TEST(VulkanContext, SdfcValidationForcesValidationOn) {
  const ScopedEnv env("SDFC_VALIDATION", "1");
  const VulkanContext context({.device = DevicePreference::Cpu});
  EXPECT_TRUE(context.validation_enabled());
}

// Machine-dependent: a real GPU where there is one, else a clear error.
TEST(VulkanContext, GpuPreferenceGivesAGpuOrSaysThereIsNone) {
  try {
    const VulkanContext context({.device = DevicePreference::Gpu});
    EXPECT_FALSE(context.is_cpu()) << context.device_name();
  } catch (const VulkanError& e) {
    EXPECT_NE(std::string(e.what()).find("no GPU Vulkan device"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace sdfc::rt
