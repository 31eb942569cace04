#pragma once
// Where an external buffer or image uri may point: only at files inside the model's folder. The
// uri is percent-decoded and resolved (".." and symlinks) before anything is opened or stat'ed,
// and a refusal reads the same whether or not the target exists.

#include <cstddef>
#include <filesystem>
#include <string>
#include <string_view>

namespace skitter::assets::detail {

// Characters of a uri quoted in an error message (printable, then "...").
inline constexpr std::size_t kMaxQuotedUriChars = 200;

class ModelFolder {
 public:
  // `base_dir` empty: the model has no folder (loaded from memory) and every file uri is refused.
  explicit ModelFolder(const std::filesystem::path& base_dir);

  // Resolves a uri that is not a data URI to a path strictly inside the folder, with no symlink
  // left in it. On refusal returns false and sets `reason`, which starts with "uri '...'"; the
  // file system is only consulted to follow symlinks inside the folder.
  bool resolve(std::string_view uri, std::filesystem::path& out, std::string& reason) const;

 private:
  std::filesystem::path root_;  // canonical; empty when there is no folder
};

// The file name tinygltf asks its file-system callbacks for, given a uri: tinygltf's own
// percent-decoding (which also turns '+' into a space), so its requests can be matched to the
// uris checked here.
std::string tinygltf_file_name(std::string_view uri);

}  // namespace skitter::assets::detail
