// Runs the built hoverlab executable (HOVERLAB_EXE, set by CMake for app_test) as a user would.
#pragma once

#include <sys/wait.h>

#include <cstdio>
#include <string>

namespace hoverlab::testing {

struct CommandResult {
  int status = -1;     // exit status; -1 if it did not exit normally
  std::string output;  // stdout and stderr together
};

// Runs COMMAND_LINE through the shell (for a launcher in front of hoverlab: mpirun ... HOVERLAB_EXE ...).
inline CommandResult RunCommand(const std::string& command_line) {
  const std::string command = command_line + " 2>&1";
  CommandResult result;
  FILE* pipe = ::popen(command.c_str(), "r");
  if (!pipe) return result;
  char buffer[4096];
  std::size_t n = 0;
  while ((n = std::fread(buffer, 1, sizeof buffer, pipe)) > 0) result.output.append(buffer, n);
  const int status = ::pclose(pipe);
  result.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return result;
}

inline CommandResult RunHoverlab(const std::string& args) { return RunCommand(std::string(HOVERLAB_EXE) + " " + args); }

}  // namespace hoverlab::testing
