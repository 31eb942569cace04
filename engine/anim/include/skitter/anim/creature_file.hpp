#pragma once
/// @file
/// Creature files: a creature definition as JSON (format documented in assets/creatures/README.md).
/// Every key is checked: unknown keys, wrong types, out-of-range values, truncated or binary files
/// all give one CreatureFileError naming the file, the key path and the reason, e.g.
///   crab.json: /legs/3/bones/1/length: must be > 0 (got -0.2)

#include <filesystem>
#include <string>
#include <string_view>

#include "skitter/anim/creature.hpp"
#include "skitter/anim/error.hpp"

namespace skitter::anim {

/// The one error type of creature files.
class CreatureFileError : public Error {
 public:
  /// what() is "<file>: <key_path>: <reason>" (without the key path when it is empty).
  CreatureFileError(std::string file, std::string key_path, std::string reason);
  const std::string& file() const { return file_; }
  const std::string& key_path() const { return key_path_; }
  const std::string& reason() const { return reason_; }

 private:
  std::string file_;
  std::string key_path_;
  std::string reason_;
};

/// Files larger than this are refused before they are read.
inline constexpr std::size_t kMaxCreatureFileBytes = 1u << 20;

/// Parses a creature from JSON text; `file` names it in errors. Throws CreatureFileError.
CreatureHandle parse_creature_json(std::string_view text, const std::string& file);

/// Reads and parses a creature file. Throws CreatureFileError (also for a missing file, a
/// directory, or a file over kMaxCreatureFileBytes).
CreatureHandle load_creature_file(const std::filesystem::path& path);

/// The creature as a creature file (every key written), which parse_creature_json reads back to
/// the same definition.
std::string creature_to_json(const CreatureDefinition& creature);

}  // namespace skitter::anim
