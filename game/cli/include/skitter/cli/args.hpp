#pragma once
// The command-line parser every Skitter tool uses: "--name value" options, "--flag" flags and
// positional words, every value parsed exactly. Anything wrong throws UsageError with one line
// naming the option and the value as written (quoted, see quote.hpp):
//   - an unknown option, or a positional word where the tool takes none;
//   - a missing or empty value, or a value that looks like an option (`--out --help`);
//   - a number that is not the whole text (std::from_chars), not finite, or out of range.
// `--help` (or `-h`) anywhere an option may stand ends parsing: help() is then true and the tool
// prints its usage to stdout and exits 0.

#include <cstdint>
#include <map>
#include <set>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace skitter::cli {

struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct ImageSize {
  std::uint32_t width = 0;
  std::uint32_t height = 0;
};

// `option` is the option's name as given ("--count"), for the message.
long long parse_integer(std::string_view option, std::string_view text, long long lo, long long hi);
double parse_number(std::string_view option, std::string_view text);  // any finite double
// "WxH", both sides in kMinImageSide..kMaxImageSide (limits.hpp).
ImageSize parse_image_size(std::string_view option, std::string_view text);

class Args {
 public:
  // args: the words after the tool's (or subcommand's) name. options take a value, flags do not;
  // names without the leading "--". max_positionals: how many other words are allowed.
  Args(const std::vector<std::string>& args, const std::set<std::string>& options,
       const std::set<std::string>& flags, std::size_t max_positionals = 0);

  bool help() const { return help_; }
  bool has(const std::string& name) const;
  const std::vector<std::string>& positionals() const { return positionals_; }

  std::string text(const std::string& name, const std::string& fallback) const;
  std::string required_text(const std::string& name) const;
  double number(const std::string& name, double fallback) const;
  double required_number(const std::string& name) const;
  long long integer(const std::string& name, long long fallback, long long lo, long long hi) const;
  // One of `choices` (exactly as written): its index; `fallback` when the option is absent.
  std::size_t choice(const std::string& name, const std::vector<std::string>& choices,
                     std::size_t fallback) const;
  ImageSize image_size(const std::string& name, ImageSize fallback) const;

 private:
  std::map<std::string, std::string> values_;
  std::set<std::string> flags_;
  std::vector<std::string> positionals_;
  bool help_ = false;
};

}  // namespace skitter::cli
