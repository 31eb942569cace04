#pragma once
// Input echoed in an error message, made safe for a terminal: in single quotes, cut after
// kMaxQuoted bytes with "...", and every byte outside printable ASCII written as \xNN, so a
// hostile argument or script cannot flood the terminal or send it escape sequences.

#include <cstddef>
#include <string>
#include <string_view>

namespace skitter::cli {

inline constexpr std::size_t kMaxQuoted = 64;

std::string quote(std::string_view text);

}  // namespace skitter::cli
