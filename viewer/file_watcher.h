// Tells when a file has been saved, by watching its directory with inotify.
// Editors save by writing a temporary file and renaming it over the old one;
// a watch on the file itself follows the old inode and goes deaf after the
// first such save, so the directory is watched and events filtered by name.
#pragma once
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace sdfc::view {

class FileWatcher {
 public:
  // Throws std::system_error when the directory cannot be watched.
  explicit FileWatcher(const std::filesystem::path& file);
  // Also tells of `file` (a file the scene includes): its directory is
  // watched too, once. Throws std::system_error as the constructor does.
  void watch(const std::filesystem::path& file);
  ~FileWatcher();
  FileWatcher(const FileWatcher&) = delete;
  FileWatcher& operator=(const FileWatcher&) = delete;

  // Reads every pending event without blocking; true when the file was
  // written and closed, renamed into place, created or removed since the
  // last call. A burst of events (an editor's write, rename and attribute
  // change) is one change.
  bool poll();
  // Readable when events are pending: for poll(2), to wait on it.
  int fd() const { return fd_; }

 private:
  int fd_ = -1;
  std::vector<std::pair<int, std::string>> files_;  // (directory's watch descriptor, file name), in order added
};

}  // namespace sdfc::view
