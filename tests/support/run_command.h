// Runs a shell command for the end-to-end tests of the programs: its exit
// status and its stdout and stderr together.
#pragma once
#include <cstdio>
#include <string>
#include <sys/wait.h>

namespace sdfc::test {

struct Finished {
  int status;  // the exit status; -1 when it did not exit (a signal)
  std::string output;
};

inline Finished run_command(const std::string& command) {
  std::string output;
  FILE* pipe = popen((command + " 2>&1").c_str(), "r");
  if (!pipe) return {-1, ""};
  char buffer[4096];
  while (std::size_t n = std::fread(buffer, 1, sizeof buffer, pipe)) output.append(buffer, n);
  const int status = pclose(pipe);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, output};
}

}  // namespace sdfc::test
