// Runtime faults end to end (issue 13): a lost device, exhausted GPU or host
// memory and a missing driver give a clear message and the Vulkan status (3),
// never a crash, and leave no output behind. Faults no driver produces on
// demand are injected with SDFC_FAIL_VULKAN_CALL (runtime/vulkan_check.h):
// the named call is skipped and reads as the given result.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "run_command.h"

namespace sdfc {
namespace {

namespace fs = std::filesystem;

using test::Finished;
Finished run(const std::string& command) { return test::run_command(command); }

bool has(const std::string& text, const std::string& what) { return text.find(what) != std::string::npos; }

const std::string kScene = std::string(SDFC_SOURCE_DIR) + "/examples/phong_shadows.sdf";

class Faults : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("sdfc-faults-" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string at(const std::string& name) const { return (dir_ / name).string(); }

  // sdfr with `fault` injected; the picture goes to out.png in the test's folder.
  Finished sdfr_with(const std::string& fault, const std::string& flags = "") const {
    return run("SDFC_FAIL_VULKAN_CALL=" + fault + " " + std::string(SDFR) + " " + kScene + " --device cpu --size 32x24 -o " +
               at("out.png") + " " + flags);
  }

  fs::path dir_;
};

TEST_F(Faults, ALostDeviceIsAClearErrorAndWritesNothing) {
  Finished r = sdfr_with("vkQueueSubmit:VK_ERROR_DEVICE_LOST");
  EXPECT_EQ(r.status, 3) << r.output;
  EXPECT_TRUE(has(r.output, "vkQueueSubmit failed: VK_ERROR_DEVICE_LOST: the GPU device was lost")) << r.output;
  EXPECT_TRUE(has(r.output, "nothing was written")) << r.output;
  EXPECT_FALSE(fs::exists(at("out.png")));
}

TEST_F(Faults, ALostDeviceLeavesAnEarlierPictureAsItWas) {
  ASSERT_EQ(run(std::string(SDFR) + " " + kScene + " --device cpu --size 32x24 -o " + at("out.png")).status, 0);
  const auto before = fs::file_size(at("out.png"));
  std::ofstream(at("out.png"), std::ios::binary | std::ios::app) << "marker";
  Finished r = sdfr_with("vkWaitForFences:VK_ERROR_DEVICE_LOST");
  EXPECT_EQ(r.status, 3) << r.output;
  EXPECT_EQ(fs::file_size(at("out.png")), before + 6);  // untouched, marker and all
}

TEST_F(Faults, GpuOutOfMemoryIsAClearError) {
  Finished r = sdfr_with("vkAllocateMemory:VK_ERROR_OUT_OF_DEVICE_MEMORY");
  EXPECT_EQ(r.status, 3) << r.output;
  EXPECT_TRUE(has(r.output, "VK_ERROR_OUT_OF_DEVICE_MEMORY: the GPU is out of memory")) << r.output;
  EXPECT_TRUE(has(r.output, "smaller '--size'")) << r.output;
  EXPECT_FALSE(fs::exists(at("out.png")));
}

// The injected fault skips the call, so nothing half-made is left: the
// validation layer, which reports objects not destroyed, stays silent.
TEST_F(Faults, AFaultUnwindsCleanlyUnderValidation) {
  Finished r = sdfr_with("vkCreateComputePipelines:VK_ERROR_OUT_OF_HOST_MEMORY", "--validation");
  EXPECT_EQ(r.status, 3) << r.output;
  EXPECT_TRUE(has(r.output, "the system is out of memory")) << r.output;
  EXPECT_FALSE(has(r.output, "Validation")) << r.output;
}

// A size the device cannot hold is refused before anything is allocated.
TEST_F(Faults, AnImageTooLargeForTheDeviceIsAUsageError) {
  Finished r = run(std::string(SDFR) + " " + kScene + " --device cpu --size 30000x30000 -o " + at("out.png"));
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_TRUE(has(r.output, "error: 30000x30000 needs a 14400000016 byte output buffer")) << r.output;
  EXPECT_FALSE(fs::exists(at("out.png")));
}

// No Vulkan driver at all: a clear message, no crash.
TEST_F(Faults, AMissingVulkanDriverIsAClearError) {
  Finished r = run("VK_ICD_FILENAMES=/nonexistent.json VK_DRIVER_FILES=/nonexistent.json " + std::string(SDFR) + " " + kScene +
                   " -o /dev/null --size 16x16");
  EXPECT_EQ(r.status, 3) << r.output;
  EXPECT_TRUE(has(r.output, "no Vulkan driver is installed")) << r.output;
}

// The viewer: a device lost while it runs ends it with the same message and status.
TEST_F(Faults, TheViewerReportsALostDevice) {
  Finished r = run("SDFC_FAIL_VULKAN_CALL=vkQueueSubmit:VK_ERROR_DEVICE_LOST " + std::string(SDFVIEW) + " " + kScene +
                   " --offscreen --device cpu --size 32x24 --screenshot " + at("shot.png"));
  EXPECT_EQ(r.status, 3) << r.output;
  EXPECT_TRUE(has(r.output, "sdfview: error: vkQueueSubmit failed: VK_ERROR_DEVICE_LOST: the GPU device was lost")) << r.output;
  EXPECT_FALSE(fs::exists(at("shot.png")));
}

}  // namespace
}  // namespace sdfc
