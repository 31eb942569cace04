#include "skitter/cli/quote.hpp"

#include <algorithm>

namespace skitter::cli {

std::string quote(std::string_view text) {
  constexpr char kHex[] = "0123456789abcdef";
  const std::string_view shown = text.substr(0, std::min(text.size(), kMaxQuoted));
  std::string q = "'";
  for (const char c : shown) {
    const auto byte = static_cast<unsigned char>(c);
    if (byte >= 0x20 && byte < 0x7f) {
      q.push_back(c);
    } else {
      q.append("\\x").push_back(kHex[byte >> 4]);
      q.push_back(kHex[byte & 15]);
    }
  }
  if (shown.size() < text.size()) q.append("...");
  q.push_back('\'');
  return q;
}

}  // namespace skitter::cli
