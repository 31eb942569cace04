#pragma once
// Runs a shell command line, capturing stdout, stderr and the exit code (for the probe and
// window tests, which need a process of their own).

#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace skitter::render::testing {

struct ProcessResult {
  int exit_code = -1;
  std::string out;
  std::string err;
};

inline ProcessResult run_command(const std::string& command_line) {
  const std::string err_path =
      (std::filesystem::temp_directory_path() /
       ("skitter_render_test_" + std::to_string(::getpid()) + "_stderr.txt"))
          .string();
  const std::string command = command_line + " 2>'" + err_path + "'";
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

}  // namespace skitter::render::testing
