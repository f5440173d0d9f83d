#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <unistd.h>

#include "spirv_file.h"

namespace sdfc::rt {
namespace {

namespace fs = std::filesystem;

class SpirvFileTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const std::string test = ::testing::UnitTest::GetInstance()->current_test_info()->name();
    path_ = fs::temp_directory_path() / ("sdfc_spirv_" + std::to_string(::getpid()) + "_" + test + ".spv");
  }
  void TearDown() override { fs::remove(path_); }

  void write(const void* data, std::size_t bytes) {
    std::ofstream(path_, std::ios::binary)
        .write(static_cast<const char*>(data), static_cast<std::streamsize>(bytes));
  }

  fs::path path_;
};

TEST_F(SpirvFileTest, LoadsWords) {
  const std::vector<std::uint32_t> words{0x07230203, 0x00010300, 0, 8, 0};
  write(words.data(), words.size() * 4);
  const SpirvFile file = load_spirv_file(path_);
  ASSERT_TRUE(file.ok()) << file.error;
  EXPECT_EQ(file.words, words);
}

TEST_F(SpirvFileTest, RejectsWrongMagic) {
  const std::vector<std::uint32_t> words{0x03022307, 0x00010300};  // byte-swapped
  write(words.data(), words.size() * 4);
  const SpirvFile file = load_spirv_file(path_);
  EXPECT_FALSE(file.ok());
  EXPECT_NE(file.error.find("magic number 0x03022307"), std::string::npos) << file.error;
  EXPECT_TRUE(file.words.empty());
}

TEST_F(SpirvFileTest, RejectsSizeNotAMultipleOfFour) {
  const char text[] = "sphere(1)";  // e.g. a scene file with the wrong extension
  write(text, sizeof text - 1);
  const SpirvFile file = load_spirv_file(path_);
  EXPECT_FALSE(file.ok());
  EXPECT_NE(file.error.find("multiple of 4"), std::string::npos) << file.error;
}

TEST_F(SpirvFileTest, RejectsEmptyAndMissingFiles) {
  write("", 0);
  EXPECT_FALSE(load_spirv_file(path_).ok());
  fs::remove(path_);
  const SpirvFile missing = load_spirv_file(path_);
  EXPECT_NE(missing.error.find("cannot open"), std::string::npos) << missing.error;
}

TEST(SpirvCapabilities, FoundAmongTheLeadingCapabilityInstructions) {
  // header, OpCapability Shader (1), OpCapability Float16 (9), then OpMemoryModel (opcode 14)
  const std::vector<std::uint32_t> half = {0x07230203, 0x10300, 0, 1, 0, (2u << 16) | 17, 1, (2u << 16) | 17, 9, (3u << 16) | 14, 0, 1};
  EXPECT_TRUE(declares_capability(half, kCapabilityFloat16));
  EXPECT_TRUE(declares_capability(half, 1));
  EXPECT_FALSE(declares_capability(half, 10));
  // A 9 past the capabilities is not a capability.
  const std::vector<std::uint32_t> full = {0x07230203, 0x10300, 0, 1, 0, (2u << 16) | 17, 1, (3u << 16) | 14, 9, 9};
  EXPECT_FALSE(declares_capability(full, kCapabilityFloat16));
  EXPECT_FALSE(declares_capability(std::vector<std::uint32_t>{0x07230203}, kCapabilityFloat16));
}

}  // namespace
}  // namespace sdfc::rt
