#pragma once
// Runs a command line through the shell for a test that drives one of the project's programs
// (ribrender, ribtool, thesis-scene): its exit status (-1 when it did not exit normally) and
// what it wrote to stdout and stderr, together.
#include <sys/wait.h>

#include <cstdio>
#include <string>
#include <utility>

namespace ribfarm::test {

inline std::pair<int, std::string> runShell(const std::string& command) {
  FILE* pipe = popen((command + " 2>&1").c_str(), "r");
  if (!pipe) return {-1, "cannot run " + command};
  std::string text;
  char buffer[4096];
  while (size_t n = fread(buffer, 1, sizeof buffer, pipe)) text.append(buffer, n);
  const int status = pclose(pipe);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, text};
}

}  // namespace ribfarm::test
