#include "file_watcher.h"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <system_error>

#include <sys/inotify.h>
#include <unistd.h>

namespace sdfc::view {

FileWatcher::FileWatcher(const std::filesystem::path& file) {
  fd_ = inotify_init1(IN_NONBLOCK | IN_CLOEXEC);
  if (fd_ < 0) throw std::system_error(errno, std::generic_category(), "inotify_init1");
  try {
    watch(file);
  } catch (...) {
    close(fd_);
    throw;
  }
}

void FileWatcher::watch(const std::filesystem::path& file) {
  std::filesystem::path dir = file.parent_path();
  if (dir.empty()) dir = ".";
  // Complete writes only (close after writing, a rename into place), not
  // IN_MODIFY: a file caught half-written is compiled once it is closed.
  const std::uint32_t mask = IN_CLOSE_WRITE | IN_MOVED_TO | IN_CREATE | IN_DELETE | IN_MOVED_FROM;
  // The same directory twice is the same descriptor: inotify says so.
  const int wd = inotify_add_watch(fd_, dir.c_str(), mask);
  if (wd < 0) throw std::system_error(errno, std::generic_category(), "cannot watch '" + dir.string() + "'");
  const std::pair<int, std::string> entry{wd, file.filename().string()};
  if (std::find(files_.begin(), files_.end(), entry) == files_.end()) files_.push_back(entry);
}

FileWatcher::~FileWatcher() {
  if (fd_ >= 0) close(fd_);
}

bool FileWatcher::poll() {
  bool changed = false;
  alignas(inotify_event) char buffer[16 * 1024];
  for (;;) {
    const ssize_t n = read(fd_, buffer, sizeof buffer);
    if (n <= 0) break;  // EAGAIN: nothing more pending
    for (ssize_t at = 0; at < n;) {
      const auto* event = reinterpret_cast<const inotify_event*>(buffer + at);
      if (event->len > 0)
        for (const auto& [wd, name] : files_) changed |= wd == event->wd && name == event->name;
      at += static_cast<ssize_t>(sizeof(inotify_event) + event->len);
    }
  }
  return changed;
}

}  // namespace sdfc::view
