#pragma once
// Runs a program as a user would, capturing stdout, stderr and the exit code, for the tests of
// the command-line tools and of anything that needs a process of its own.

#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace skitter::testing {

struct ProcessResult {
  int exit_code = -1;  // 128 + signal when killed by one
  std::string out;
  std::string err;
};

// A path in the temp folder unique to this process and call.
inline std::string temp_path(const std::string& name) {
  static std::atomic<int> counter{0};
  // Appended piece by piece: GCC 12 warns falsely (-Wrestrict) on a chain of string operator+.
  std::string file = "skitter_test_";
  file.append(std::to_string(::getpid())).append("_").append(std::to_string(counter++)).append("_");
  file.append(name);
  return (std::filesystem::temp_directory_path() / file).string();
}

// Runs a shell command line (quote arguments yourself).
inline ProcessResult run_command(const std::string& command_line) {
  const std::string err_path = temp_path("stderr.txt");
  std::string command = command_line;
  command.append(" 2>'").append(err_path).append("'");
  ProcessResult result;
  FILE* pipe = ::popen(command.c_str(), "r");
  if (pipe == nullptr) return result;
  char buffer[4096];
  std::size_t n;
  while ((n = std::fread(buffer, 1, sizeof buffer, pipe)) > 0) result.out.append(buffer, n);
  const int status = ::pclose(pipe);
  result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  std::ifstream err(err_path);
  std::stringstream ss;
  ss << err.rdbuf();
  result.err = ss.str();
  std::filesystem::remove(err_path);
  return result;
}

// Runs a shell command line under a file-size limit of `blocks` 512-byte blocks (`ulimit -f` in
// sh), so a write past it fails (with EFBIG, in a tool that ignores SIGXFSZ).
inline ProcessResult run_with_file_size_limit(int blocks, const std::string& command_line) {
  std::string command = "sh -c 'ulimit -f ";
  command.append(std::to_string(blocks)).append(" && exec \"$@\"' sh ").append(command_line);
  return run_command(command);
}

#ifdef SKITTER_BIN_DIR
// Runs one of the project's executables from the build's bin folder.
inline ProcessResult run_tool(const std::string& tool, const std::string& args) {
  std::string command = "'";
  command.append(SKITTER_BIN_DIR).append("/").append(tool).append("' ").append(args);
  return run_command(command);
}
#endif

}  // namespace skitter::testing
