#include "skitter/cli/quote.hpp"

#include <gtest/gtest.h>

#include <string>

namespace skitter::cli {
namespace {

TEST(CliQuote, QuotesPrintableTextAsIs) {
  EXPECT_EQ(quote("jump"), "'jump'");
  EXPECT_EQ(quote(""), "''");
  EXPECT_EQ(quote(std::string(kMaxQuoted, 'a')), "'" + std::string(kMaxQuoted, 'a') + "'");
}

TEST(CliQuote, EscapesControlAndNonAsciiBytes) {
  EXPECT_EQ(quote("a\x1b[31mb\n\t\x7f"), "'a\\x1b[31mb\\x0a\\x09\\x7f'");
  EXPECT_EQ(quote("\xc3\xa9"), "'\\xc3\\xa9'");
  EXPECT_EQ(quote(std::string("a\0b", 3)), "'a\\x00b'");
}

TEST(CliQuote, CutsLongInput) {
  const std::string q = quote(std::string(500000, 'w'));
  EXPECT_EQ(q, "'" + std::string(kMaxQuoted, 'w') + "...'");
}

}  // namespace
}  // namespace skitter::cli
