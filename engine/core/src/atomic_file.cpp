#include "skitter/core/atomic_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <climits>
#include <cstdio>
#include <cstring>
#include <streambuf>
#include <system_error>
#include <vector>

namespace skitter::core {

namespace {

// Writes all `size` bytes to `fd`; returns 0, or the errno of the write that failed.
int write_all(int fd, const char* p, std::size_t size) {
  while (size > 0) {
    const ssize_t n = ::write(fd, p, size);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return n < 0 ? errno : EIO;
    p += n;
    size -= static_cast<std::size_t>(n);
  }
  return 0;
}

// Opens `target` for writing. An existing target that is not a regular file (a device, a FIFO)
// is opened in place and `temporary` cleared; otherwise a new temporary file beside it, whose name
// goes into `temporary` (reusing its storage), with the permissions of the file it replaces.
// Returns the descriptor, or -1 with errno set (and `temporary` cleared).
int open_for_replacing(const std::string& target, std::string& temporary) {
  static std::atomic<unsigned> counter{0};
  struct stat existing {};
  const bool exists = ::stat(target.c_str(), &existing) == 0;
  temporary.clear();
  if (exists && !S_ISREG(existing.st_mode)) return ::open(target.c_str(), O_WRONLY | O_CLOEXEC);
  // A name beside the target that no other writer (thread or process) picks:
  // DIR/.NAME.tmp.PID.COUNTER.ATTEMPT.
  const std::size_t slash = target.rfind('/');
  const std::size_t name = slash == std::string::npos ? 0 : slash + 1;
  const unsigned id = counter++;
  temporary.reserve(target.size() + 64);  // the longest suffix: no reallocation as ids grow
  for (int attempt = 0;; ++attempt) {
    char suffix[64];
    std::snprintf(suffix, sizeof suffix, ".tmp.%ld.%u.%d", static_cast<long>(::getpid()), id,
                  attempt);
    temporary.assign(target, 0, name);
    temporary.append(".").append(target, name, std::string::npos).append(suffix);
    const int fd = ::open(temporary.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
    if (fd >= 0) {
      if (exists) (void)::fchmod(fd, existing.st_mode & 07777);  // a replaced file keeps them
      return fd;
    }
    if (errno != EEXIST || attempt >= 100) {
      const int error = errno;
      temporary.clear();
      errno = error;
      return -1;
    }
  }
}

[[noreturn]] void throw_write_error(const std::string& path, int error) {
  std::string message = "cannot write ";
  message.append(path).append(": ").append(std::strerror(error));
  throw WriteError(message);
}

}  // namespace

// A stream buffer over a file descriptor that keeps the errno of the first failed write (an
// std::ofstream loses it), and drops everything after it.
class AtomicFile::Buffer : public std::streambuf {
 public:
  explicit Buffer(int fd) : fd_(fd), data_(1 << 16) { reset(); }
  ~Buffer() override { close(); }

  int error() const { return error_; }

  // Writes what is buffered and closes; false (error() set) when either fails.
  bool finish() {
    flush_data();
    const int result = close();
    if (result != 0 && error_ == 0) error_ = errno;
    return error_ == 0;
  }

 protected:
  int_type overflow(int_type c) override {
    if (!flush_data()) return traits_type::eof();
    if (!traits_type::eq_int_type(c, traits_type::eof())) {
      *pptr() = traits_type::to_char_type(c);
      pbump(1);
    }
    return traits_type::not_eof(c);
  }
  int sync() override { return flush_data() ? 0 : -1; }

 private:
  void reset() { setp(data_.data(), data_.data() + data_.size()); }

  bool flush_data() {
    const char* p = pbase();
    const std::size_t size = static_cast<std::size_t>(pptr() - pbase());
    reset();
    if (error_ == 0) error_ = write_all(fd_, p, size);
    return error_ == 0;
  }

  int close() {
    if (fd_ < 0) return 0;
    const int result = ::close(fd_);
    fd_ = -1;
    return result;
  }

  int fd_;
  int error_ = 0;
  std::vector<char> data_;
};

AtomicFile::AtomicFile(std::filesystem::path path) : path_(std::move(path)), target_(path_) {
  std::error_code ec;
  // Writing through a symlink replaces the file it points at, not the link.
  if (std::filesystem::is_symlink(std::filesystem::symlink_status(target_, ec))) {
    const std::filesystem::path resolved = std::filesystem::canonical(target_, ec);
    if (!ec) target_ = resolved;
  }
  std::string temporary;
  const int fd = open_for_replacing(target_.native(), temporary);
  if (fd < 0) fail(errno);
  temporary_ = temporary;
  buffer_ = std::make_unique<Buffer>(fd);
  stream_ = std::make_unique<std::ostream>(buffer_.get());
}

AtomicFile::~AtomicFile() {
  if (!done_ && !temporary_.empty()) {
    buffer_.reset();
    ::unlink(temporary_.c_str());
  }
}

std::ostream& AtomicFile::stream() {
  return *stream_;
}

void AtomicFile::commit() {
  if (done_) return;
  stream_->flush();
  if (!buffer_->finish()) fail(buffer_->error());
  if (!temporary_.empty() && ::rename(temporary_.c_str(), target_.c_str()) != 0) fail(errno);
  done_ = true;
}

void AtomicFile::fail(int error) {
  if (stream_) stream_->rdbuf(nullptr);  // later writes set badbit instead of reaching the file
  if (!temporary_.empty()) {
    buffer_.reset();
    ::unlink(temporary_.c_str());
  }
  done_ = true;
  throw_write_error(path_.string(), error);
}

void AtomicFileWriter::write(const std::string& path, std::string_view bytes) {
  // Writing through a symlink replaces the file it points at, not the link.
  struct stat link {};
  target_ = path;
  if (::lstat(path.c_str(), &link) == 0 && S_ISLNK(link.st_mode)) {
    target_.resize(PATH_MAX);
    if (::realpath(path.c_str(), target_.data()) != nullptr) {
      target_.resize(std::strlen(target_.c_str()));
    } else {
      target_ = path;
    }
  }
  const int fd = open_for_replacing(target_, temporary_);
  if (fd < 0) throw_write_error(path, errno);
  int error = write_all(fd, bytes.data(), bytes.size());
  if (::close(fd) != 0 && error == 0) error = errno;
  if (error == 0 && !temporary_.empty() && ::rename(temporary_.c_str(), target_.c_str()) != 0) {
    error = errno;
  }
  if (error != 0) {
    if (!temporary_.empty()) ::unlink(temporary_.c_str());
    throw_write_error(path, error);
  }
}

void AtomicFileWriter::write(const std::string& path, std::span<const std::uint8_t> bytes) {
  write(path, std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()));
}

void write_file_atomically(const std::filesystem::path& path, std::string_view bytes) {
  AtomicFileWriter().write(path.string(), bytes);
}

void write_file_atomically(const std::filesystem::path& path, std::span<const std::uint8_t> bytes) {
  write_file_atomically(
      path, std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()));
}

}  // namespace skitter::core
