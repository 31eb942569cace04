#include "skitter/cli/args.hpp"

#include <charconv>
#include <cmath>
#include <system_error>

#include "skitter/cli/limits.hpp"
#include "skitter/core/quote.hpp"

namespace skitter::cli {

namespace {

bool is_option(std::string_view word) {
  return word.size() > 2 && word.substr(0, 2) == "--";
}
bool is_help(std::string_view word) {
  return word == "--help" || word == "-h";
}

// Built by appending: GCC 12 warns falsely (-Wrestrict) on chains of string operator+.
[[noreturn]] void fail(std::string_view option, std::string_view text, std::string_view why) {
  std::string message = "option ";
  message.append(option).append(": ").append(core::quoted_excerpt(text)).append(" ").append(why);
  throw UsageError(message);
}

bool whole_integer(std::string_view text, long long& value) {
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  return ec == std::errc() && end == text.data() + text.size();
}

}  // namespace

long long parse_integer(std::string_view option, std::string_view text, long long lo,
                        long long hi) {
  long long value = 0;
  if (!whole_integer(text, value) || value < lo || value > hi) {
    fail(option, text,
         "is not a whole number in " + std::to_string(lo) + ".." + std::to_string(hi));
  }
  return value;
}

double parse_number(std::string_view option, std::string_view text) {
  double value = 0.0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (ec != std::errc() || end != text.data() + text.size() || !std::isfinite(value)) {
    fail(option, text, "is not a finite number");
  }
  return value;
}

ImageSize parse_image_size(std::string_view option, std::string_view text) {
  const std::size_t x = text.find('x');
  long long w = 0, h = 0;
  if (x == std::string_view::npos || !whole_integer(text.substr(0, x), w) ||
      !whole_integer(text.substr(x + 1), h) || w < kMinImageSide || w > kMaxImageSide ||
      h < kMinImageSide || h > kMaxImageSide) {
    fail(option, text,
         "is not WxH with both in " + std::to_string(kMinImageSide) + ".." +
             std::to_string(kMaxImageSide));
  }
  return {static_cast<std::uint32_t>(w), static_cast<std::uint32_t>(h)};
}

Args::Args(const std::vector<std::string>& args, const std::set<std::string>& options,
           const std::set<std::string>& flags, std::size_t max_positionals) {
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& word = args[i];
    if (is_help(word)) {
      help_ = true;
      return;
    }
    if (!is_option(word)) {
      if (positionals_.size() >= max_positionals) {
        throw UsageError("unexpected argument " + core::quoted_excerpt(word));
      }
      positionals_.push_back(word);
      continue;
    }
    const std::string name = word.substr(2);
    if (flags.count(name)) {
      flags_.insert(name);
    } else if (options.count(name)) {
      // A value that looks like an option means the value was left out (`--out --help`).
      if (i + 1 >= args.size() || args[i + 1].empty() || is_option(args[i + 1])) {
        std::string message = "option " + word + " needs a value";
        if (i + 1 < args.size())
          message.append(" (got ").append(core::quoted_excerpt(args[i + 1])).append(")");
        throw UsageError(message);
      }
      values_[name] = args[++i];
    } else {
      throw UsageError("unknown option " + core::quoted_excerpt(word));
    }
  }
}

bool Args::has(const std::string& name) const {
  return flags_.count(name) > 0 || values_.count(name) > 0;
}

std::string Args::text(const std::string& name, const std::string& fallback) const {
  const auto it = values_.find(name);
  return it == values_.end() ? fallback : it->second;
}

std::string Args::required_text(const std::string& name) const {
  const auto it = values_.find(name);
  if (it == values_.end()) throw UsageError("missing required option --" + name);
  return it->second;
}

std::size_t Args::choice(const std::string& name, const std::vector<std::string>& choices,
                         std::size_t fallback) const {
  const auto it = values_.find(name);
  if (it == values_.end()) return fallback;
  std::string why = "is not ";
  for (std::size_t i = 0; i < choices.size(); ++i) {
    if (it->second == choices[i]) return i;
    why.append(i == 0 ? "" : i + 1 == choices.size() ? " or " : ", ").append(choices[i]);
  }
  fail("--" + name, it->second, why);
}

double Args::number(const std::string& name, double fallback) const {
  const auto it = values_.find(name);
  return it == values_.end() ? fallback : parse_number("--" + name, it->second);
}

double Args::required_number(const std::string& name) const {
  return parse_number("--" + name, required_text(name));
}

long long Args::integer(const std::string& name, long long fallback, long long lo,
                        long long hi) const {
  const auto it = values_.find(name);
  return it == values_.end() ? fallback : parse_integer("--" + name, it->second, lo, hi);
}

ImageSize Args::image_size(const std::string& name, ImageSize fallback) const {
  const auto it = values_.find(name);
  return it == values_.end() ? fallback : parse_image_size("--" + name, it->second);
}

}  // namespace skitter::cli
