#pragma once
/// @file
/// Output files written whole or not at all. The bytes go to a temporary file in the target's
/// folder, which is flushed, closed and checked, then renamed over the target: a failed write
/// removes the temporary file and leaves an existing target untouched, never a truncated file.
/// A target that exists and is not a regular file (a device such as /dev/stdout, a FIFO) is
/// written in place, since renaming over it would replace it; its writes are checked the same way.

#include <cstdint>
#include <filesystem>
#include <memory>
#include <ostream>
#include <span>
#include <string>
#include <string_view>

#include "skitter/core/error.hpp"

namespace skitter::core {

/// A failed write. what() is "cannot write FILE: reason", FILE as the caller named it.
struct WriteError : Error {
  using Error::Error;
};

/// One output file. Write through stream(), then commit(); destroyed uncommitted, it removes its
/// temporary file. Under `ulimit -f` the process must ignore SIGXFSZ (the default kills it) for a
/// write past the limit to fail with EFBIG and be reported.
class AtomicFile {
 public:
  /// Creates the temporary file; throws WriteError when it cannot (no such folder, no permission).
  explicit AtomicFile(std::filesystem::path path);
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  /// Buffered; the first failed write is remembered and reported by commit().
  std::ostream& stream();
  /// Flushes, closes and checks the temporary file, then renames it over the target. Throws
  /// WriteError, having removed the temporary file.
  void commit();

  const std::filesystem::path& path() const { return path_; }

 private:
  class Buffer;
  [[noreturn]] void fail(int error);

  std::filesystem::path path_;  // as the caller named it, for messages
  std::filesystem::path target_;
  std::filesystem::path temporary_;  // empty when written in place
  std::unique_ptr<Buffer> buffer_;
  std::unique_ptr<std::ostream> stream_;
  bool done_ = false;
};

/// Writes whole files the same way, one after another (frames of a sequence): it keeps its name
/// buffers from file to file, and writes the bytes straight to the file, so once a path no longer
/// than any before has been written, a write allocates nothing (a target reached through a
/// symlink aside). One per thread.
class AtomicFileWriter {
 public:
  /// Throws WriteError ("cannot write PATH: reason"), having removed the temporary file.
  void write(const std::string& path, std::string_view bytes);
  void write(const std::string& path, std::span<const std::uint8_t> bytes);

 private:
  std::string target_;     // the path, or the file a symlink points at
  std::string temporary_;  // empty when written in place
};

/// Writes the whole file through an AtomicFileWriter. Throws WriteError.
void write_file_atomically(const std::filesystem::path& path, std::string_view bytes);
void write_file_atomically(const std::filesystem::path& path, std::span<const std::uint8_t> bytes);

}  // namespace skitter::core
