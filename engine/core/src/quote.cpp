#include "skitter/core/quote.hpp"

namespace skitter::core {

std::string printable_excerpt(std::string_view text, std::size_t max_bytes) {
  static constexpr char kHex[] = "0123456789abcdef";
  std::string out;
  for (const char ch : text) {
    if (out.size() >= max_bytes) {
      out += "...";
      break;
    }
    const auto byte = static_cast<unsigned char>(ch);
    if (byte >= 0x20 && byte < 0x7f) {
      out += ch;
    } else {
      out += "\\x";
      out += kHex[byte >> 4];
      out += kHex[byte & 0xf];
    }
  }
  return out;
}

std::string quoted_excerpt(std::string_view text, std::size_t max_bytes) {
  return "'" + printable_excerpt(text, max_bytes) + "'";
}

std::string json_pointer_token(std::string_view name) {
  std::string token;
  for (const char ch : name) {
    if (ch == '~') {
      token += "~0";
    } else if (ch == '/') {
      token += "~1";
    } else {
      token += ch;
    }
  }
  return printable_excerpt(token);
}

}  // namespace skitter::core
