#pragma once
// Counts the messages of the VK_EXT_debug_utils messenger by severity, so a test can require a
// clean run (no warning, no error) and a tool can print `validation: E errors, W warnings`.

#include <atomic>
#include <cstdint>
#include <mutex>
#include <string>
#include <string_view>
#include <vector>

namespace skitter::render {

enum class MessageSeverity { kVerbose, kInfo, kWarning, kError };

class ValidationCounter {
 public:
  static constexpr std::size_t kMaxKeptMessages = 16;

  void record(MessageSeverity severity, std::string_view message);

  std::uint32_t errors() const { return errors_; }
  std::uint32_t warnings() const { return warnings_; }
  std::uint32_t infos() const { return infos_; }
  std::uint32_t verbose() const { return verbose_; }
  // Warnings and errors, the first kMaxKeptMessages of them, for failure reports.
  std::vector<std::string> problems() const;
  // "validation: E errors, W warnings"
  std::string summary() const;

 private:
  std::atomic<std::uint32_t> errors_{0}, warnings_{0}, infos_{0}, verbose_{0};
  mutable std::mutex mutex_;
  std::vector<std::string> problems_;
};

}  // namespace skitter::render
