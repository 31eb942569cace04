#include "skitter/core/atomic_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstring>
#include <streambuf>
#include <system_error>
#include <vector>

namespace skitter::core {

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
    std::size_t left = static_cast<std::size_t>(pptr() - pbase());
    reset();
    while (error_ == 0 && left > 0) {
      const ssize_t n = ::write(fd_, p, left);
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) {
        error_ = n < 0 ? errno : EIO;
        break;
      }
      p += n;
      left -= static_cast<std::size_t>(n);
    }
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

namespace {

// A name beside the target that no other writer (thread or process) picks.
std::filesystem::path temporary_name(const std::filesystem::path& target, int attempt) {
  static std::atomic<unsigned> counter{0};
  std::string name = ".";
  name.append(target.filename().string()).append(".tmp.").append(std::to_string(::getpid()));
  name.append(".").append(std::to_string(counter++)).append(".").append(std::to_string(attempt));
  return target.parent_path() / name;
}

}  // namespace

AtomicFile::AtomicFile(std::filesystem::path path) : path_(std::move(path)), target_(path_) {
  std::error_code ec;
  // Writing through a symlink replaces the file it points at, not the link.
  if (std::filesystem::is_symlink(std::filesystem::symlink_status(target_, ec))) {
    const std::filesystem::path resolved = std::filesystem::canonical(target_, ec);
    if (!ec) target_ = resolved;
  }
  struct stat existing {};
  const bool exists = ::stat(target_.c_str(), &existing) == 0;
  int fd = -1;
  if (exists && !S_ISREG(existing.st_mode)) {
    fd = ::open(target_.c_str(), O_WRONLY | O_CLOEXEC);
    if (fd < 0) fail(errno);
  } else {
    for (int attempt = 0; fd < 0; ++attempt) {
      temporary_ = temporary_name(target_, attempt);
      fd = ::open(temporary_.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
      if (fd < 0 && (errno != EEXIST || attempt >= 100)) {
        const int error = errno;
        temporary_.clear();
        fail(error);
      }
    }
    // A replaced file keeps its permissions.
    if (exists) (void)::fchmod(fd, existing.st_mode & 07777);
  }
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
  std::string message = "cannot write ";
  message.append(path_.string()).append(": ").append(std::strerror(error));
  throw WriteError(message);
}

void write_file_atomically(const std::filesystem::path& path, std::string_view bytes) {
  AtomicFile file(path);
  file.stream().write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  file.commit();
}

void write_file_atomically(const std::filesystem::path& path, std::span<const std::uint8_t> bytes) {
  write_file_atomically(
      path, std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()));
}

}  // namespace skitter::core
