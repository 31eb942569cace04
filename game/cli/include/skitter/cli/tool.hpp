#pragma once
// What every tool's main does around its work, so failed writes are reported the same way.

#include <string_view>

namespace skitter::cli {

// Call first in main. Ignores SIGXFSZ: under a file-size limit (`ulimit -f`) a write past it
// then fails with EFBIG and is reported as `cannot write FILE`, instead of the signal killing the
// tool and leaving a truncated file.
void start_tool();

// Call last: flushes stdout and returns `code`, or kExitWriteFailed after printing
// "TOOL: cannot write stdout: reason" when stdout could not be written (a full disk).
int finish_stdout(std::string_view tool, int code);

}  // namespace skitter::cli
