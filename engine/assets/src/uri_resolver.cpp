#include "uri_resolver.hpp"

#include <algorithm>
#include <system_error>

#include "gltf_json_checks.hpp"
#include "skitter/core/quote.hpp"

namespace skitter::assets::detail {

namespace {

namespace fs = std::filesystem;

constexpr const char* kAllowed =
    " (only relative paths inside the model's folder and data URIs are allowed)";

int hex_value(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

// RFC 3986: a scheme is ALPHA *( ALPHA / DIGIT / "+" / "-" / "." ) before the first ':', and a
// relative path has no ':' in its first segment.
bool has_scheme(std::string_view uri) {
  const std::size_t colon = uri.find(':');
  if (colon == std::string_view::npos || colon == 0) return false;
  const auto alpha = [](char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z'); };
  if (!alpha(uri[0])) return false;
  return std::all_of(uri.begin(), uri.begin() + static_cast<std::ptrdiff_t>(colon), [&](char c) {
    return alpha(c) || (c >= '0' && c <= '9') || c == '+' || c == '-' || c == '.';
  });
}

// RFC 3986 percent-decoding; false on a '%' not followed by two hex digits.
bool percent_decode(std::string_view s, std::string& out) {
  out.clear();
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s[i] != '%') {
      out += s[i];
      continue;
    }
    if (i + 2 >= s.size()) return false;
    const int hi = hex_value(s[i + 1]);
    const int lo = hex_value(s[i + 2]);
    if (hi < 0 || lo < 0) return false;
    out += static_cast<char>(hi * 16 + lo);
    i += 2;
  }
  return true;
}

// True when `p` names something strictly below `root` (both absolute and normal).
bool strictly_inside(const fs::path& p, const fs::path& root) {
  auto pi = p.begin();
  for (auto ri = root.begin(); ri != root.end(); ++ri, ++pi)
    if (pi == p.end() || *pi != *ri) return false;
  return std::any_of(pi, p.end(), [](const fs::path& part) { return !part.empty(); });
}

}  // namespace

ModelFolder::ModelFolder(const fs::path& base_dir) {
  if (base_dir.empty()) return;
  std::error_code ec;
  root_ = fs::canonical(base_dir, ec);
  if (!ec) return;
  root_ = fs::weakly_canonical(fs::absolute(base_dir, ec), ec);
  if (ec) root_ = fs::absolute(base_dir, ec).lexically_normal();
}

bool ModelFolder::resolve(std::string_view uri, fs::path& out, std::string& reason) const {
  const std::string quoted = "uri " + core::quoted_excerpt(uri, kMaxQuotedUriChars);
  if (has_scheme(uri)) {
    reason = quoted + " has a scheme" + kAllowed;
    return false;
  }
  std::string decoded;
  if (!percent_decode(uri, decoded)) {
    reason = quoted + " has a '%' that is not followed by two hex digits";
    return false;
  }
  if (decoded.empty() || decoded.find('\0') != std::string::npos) {
    reason = quoted + " is empty or contains a NUL byte";
    return false;
  }
  if (decoded.front() == '/') {
    reason = quoted + " is an absolute path" + kAllowed;
    return false;
  }
  if (root_.empty()) {
    reason = quoted + " names a file, but the model has no folder (it was loaded from memory)";
    return false;
  }
  // First lexically, so that a uri like "../../etc/passwd" is refused without touching the file
  // system; then with symlinks followed, which lexical normalisation cannot see.
  const fs::path joined = root_ / fs::path(decoded);
  std::error_code ec;
  fs::path real;
  if (strictly_inside(joined.lexically_normal(), root_)) real = fs::weakly_canonical(joined, ec);
  if (real.empty() || ec || !strictly_inside(real, root_)) {
    reason = quoted + " points outside the model's folder";
    return false;
  }
  out = real;
  return true;
}

std::string tinygltf_file_name(std::string_view uri) {
  // A copy of dlib::urldecode in tiny_gltf.h (2.7): '+' is a space, and "%XY" is decoded only
  // when two more characters follow it, bad digits counting as 0.
  const auto digit = [](char c) {
    const int v = hex_value(c);
    return v < 0 ? 0 : v;
  };
  std::string out;
  for (std::size_t i = 0; i < uri.size(); ++i) {
    if (uri[i] == '+') {
      out += ' ';
    } else if (uri[i] == '%' && uri.size() > i + 2) {
      out += static_cast<char>((digit(uri[i + 1]) << 4) | digit(uri[i + 2]));
      i += 2;
    } else {
      out += uri[i];
    }
  }
  return out;
}

}  // namespace skitter::assets::detail
