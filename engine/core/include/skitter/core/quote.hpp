#pragma once
/// @file
/// Input echoed in an error message, made safe for a terminal: every byte outside printable ASCII
/// written as \xNN and the text cut with "..." once the escaped form reaches max_bytes, so a
/// hostile file, argument or script cannot flood the terminal or send it escape sequences. The one
/// helper for every module and tool.

#include <cstddef>
#include <string>
#include <string_view>

namespace skitter::core {

/// Escaped bytes shown of one echoed value, by default.
inline constexpr std::size_t kMaxExcerptBytes = 64;

/// The escaped text, without quotes. The escaped form stops at the first byte that starts at or
/// after max_bytes (an escape may overrun by up to 3 bytes); "..." follows when input was left out.
std::string printable_excerpt(std::string_view text, std::size_t max_bytes = kMaxExcerptBytes);

/// printable_excerpt in single quotes: 'text' or 'text...'.
std::string quoted_excerpt(std::string_view text, std::size_t max_bytes = kMaxExcerptBytes);

/// A member name as one JSON pointer reference token (RFC 6901: ~ as ~0, / as ~1), then as
/// printable_excerpt, for the key paths that glTF and creature-file errors name.
std::string json_pointer_token(std::string_view name);

}  // namespace skitter::core
