#pragma once
/// @file
/// fnmatch-like name patterns for joint names in creature files' `rig` section.

#include <string_view>

namespace skitter::rig {

/// True when `text` matches `pattern` as a whole: `*` matches any run of characters (also none),
/// `?` exactly one character, every other character itself (case-sensitive). No character classes
/// or escapes: joint names with `*` or `?` are matched by a pattern that uses `?` in their place.
bool glob_match(std::string_view pattern, std::string_view text);

/// True when the pattern has a `*` or `?` (otherwise it names one joint exactly).
bool is_glob(std::string_view pattern);

}  // namespace skitter::rig
