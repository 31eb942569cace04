#include "skitter/core/quote.hpp"

#include <gtest/gtest.h>

#include <string>

namespace skitter::core {
namespace {

TEST(QuotedExcerpt, QuotesPrintableTextAsIs) {
  EXPECT_EQ(quoted_excerpt("jump"), "'jump'");
  EXPECT_EQ(quoted_excerpt(""), "''");
  EXPECT_EQ(quoted_excerpt(std::string(kMaxExcerptBytes, 'a')),
            "'" + std::string(kMaxExcerptBytes, 'a') + "'");
}

TEST(QuotedExcerpt, EscapesControlAndNonAsciiBytes) {
  EXPECT_EQ(quoted_excerpt("a\x1b[31mb\n\t\x7f"), "'a\\x1b[31mb\\x0a\\x09\\x7f'");
  EXPECT_EQ(quoted_excerpt("\xc3\xa9"), "'\\xc3\\xa9'");
  EXPECT_EQ(quoted_excerpt(std::string("a\0b", 3)), "'a\\x00b'");
}

TEST(QuotedExcerpt, CutsLongInput) {
  const std::string q = quoted_excerpt(std::string(500000, 'w'));
  EXPECT_EQ(q, "'" + std::string(kMaxExcerptBytes, 'w') + "...'");
}

// The budget is on the escaped text, so a run of escapes cannot make the message four times as
// long as one of printable text.
TEST(PrintableExcerpt, BudgetCountsEscapedBytes) {
  EXPECT_EQ(printable_excerpt(std::string(10, '\x1b'), 8), "\\x1b\\x1b...");
  EXPECT_EQ(printable_excerpt("abc\x01", 4), "abc\\x01");  // an escape may overrun by 3
  EXPECT_EQ(printable_excerpt("abcdef", 3), "abc...");
  EXPECT_EQ(printable_excerpt("abc", 3), "abc");
}

TEST(JsonPointerToken, EscapesTildeAndSlashThenBytes) {
  EXPECT_EQ(json_pointer_token("a/b~c"), "a~1b~0c");
  EXPECT_EQ(json_pointer_token("\x1b"), "\\x1b");
  EXPECT_EQ(json_pointer_token(std::string(100, 'k')), std::string(kMaxExcerptBytes, 'k') + "...");
}

}  // namespace
}  // namespace skitter::core
