#include "skitter/cli/tool.hpp"

#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <iostream>

#include "skitter/cli/exit_codes.hpp"

namespace skitter::cli {

void start_tool() {
  std::signal(SIGXFSZ, SIG_IGN);
}

int finish_stdout(std::string_view tool, int code) {
  // std::cout writes through stdout's buffer; its flush may be the write that fails, so errno
  // is taken from the first failure.
  errno = 0;
  std::cout.flush();
  int error = errno;
  const bool flushed = std::fflush(stdout) == 0;
  if (error == 0) error = errno;
  if (flushed && std::cout.good() && !std::ferror(stdout)) return code;
  std::cerr << tool << ": cannot write stdout: " << std::strerror(error != 0 ? error : EIO) << "\n";
  return kExitWriteFailed;
}

}  // namespace skitter::cli
