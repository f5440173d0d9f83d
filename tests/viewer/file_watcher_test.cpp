#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <thread>

#include <poll.h>

#include "file_watcher.h"
#include "scratch_dir.h"
#include "script.h"

namespace sdfc::view {
namespace {

// poll() until the watcher reports or a second passes.
bool changed_within_a_second(FileWatcher& watcher) {
  pollfd fd{watcher.fd(), POLLIN, 0};
  ::poll(&fd, 1, 1000);
  return watcher.poll();
}

class FileWatcherTest : public ::testing::Test {
 protected:
  void SetUp() override { std::ofstream(file_) << "sphere { }\n"; }
  test::ScratchDir dir_{"sdfview-watch"};
  std::filesystem::path file_ = dir_ / "scene.sdf";
};

TEST_F(FileWatcherTest, SeesEverySaveByRenameNotJustTheFirst) {
  FileWatcher watcher(file_);
  EXPECT_FALSE(watcher.poll());
  for (int save = 0; save < 3; ++save) {
    ASSERT_EQ(save_like_an_editor(file_, "box { }\n"), "");
    EXPECT_TRUE(changed_within_a_second(watcher)) << "save " << save;
    EXPECT_FALSE(watcher.poll()) << "a save is one change";
  }
}

TEST_F(FileWatcherTest, SeesAnInPlaceWrite) {
  FileWatcher watcher(file_);
  std::ofstream(file_, std::ios::trunc) << "box { }\n";
  EXPECT_TRUE(changed_within_a_second(watcher));
}

TEST_F(FileWatcherTest, IgnoresOtherFilesInTheDirectory) {
  FileWatcher watcher(file_);
  std::ofstream(dir_ / "other.sdf") << "box { }\n";
  std::ofstream(dir_ / "scene.sdf.bak") << "box { }\n";
  pollfd fd{watcher.fd(), POLLIN, 0};
  ::poll(&fd, 1, 200);
  EXPECT_FALSE(watcher.poll());
}

TEST_F(FileWatcherTest, SeesAnIncludedFileInAnotherDirectory) {
  std::filesystem::create_directories(dir_ / "lib");
  const std::filesystem::path library = dir_ / "lib" / "materials.sdf";
  std::ofstream(library) << "material red { }\n";
  FileWatcher watcher(file_);
  watcher.watch(library);
  watcher.watch(library);  // twice is once
  std::ofstream(dir_ / "lib" / "other.sdf") << "box { }\n";
  ASSERT_EQ(save_like_an_editor(library, "material red { diffuse 1 0 0 }\n"), "");
  EXPECT_TRUE(changed_within_a_second(watcher));
  EXPECT_FALSE(watcher.poll());
  ASSERT_EQ(save_like_an_editor(file_, "box { }\n"), "");
  EXPECT_TRUE(changed_within_a_second(watcher)) << "the scene itself still counts";
}

TEST_F(FileWatcherTest, AMissingDirectoryIsAnError) {
  EXPECT_THROW(FileWatcher(dir_ / "no-such-dir" / "scene.sdf"), std::system_error);
}

}  // namespace
}  // namespace sdfc::view
