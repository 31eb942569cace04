#include "skitter/cli/args.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "skitter/cli/limits.hpp"

namespace skitter::cli {
namespace {

std::string usage_error(const std::vector<std::string>& words) {
  try {
    const Args args(words, {"out", "count", "f", "size"}, {"json"});
  } catch (const UsageError& e) {
    return e.what();
  }
  return "";
}

template <class F>
std::string error_of(F f) {
  try {
    f();
  } catch (const UsageError& e) {
    return e.what();
  }
  return "";
}

TEST(CliArgs, ParsesOptionsFlagsAndPositionals) {
  const Args a({"model.glb", "--out", "x.png", "--json", "--count", "-3", "--f", "0.25"},
               {"out", "count", "f"}, {"json"}, 1);
  EXPECT_FALSE(a.help());
  ASSERT_EQ(a.positionals().size(), 1u);
  EXPECT_EQ(a.positionals()[0], "model.glb");
  EXPECT_EQ(a.text("out", ""), "x.png");
  EXPECT_TRUE(a.has("json"));
  EXPECT_EQ(a.integer("count", 0, -10, 10), -3);
  EXPECT_EQ(a.number("f", 0.0), 0.25);
  EXPECT_EQ(a.integer("missing", 7, 0, 1), 7) << "the fallback is not range-checked";
}

TEST(CliArgs, IntegersAreExactAndRangeChecked) {
  EXPECT_EQ(parse_integer("--n", "4294967295", 0, 1ll << 40), 4294967295ll);
  // Values that a 32-bit or sscanf("%u") parse wraps into range.
  for (const char* text : {"4294967296", "4294967297", "18446744073709551616", "-4294967295",
                           "99999999999999999999999"}) {
    EXPECT_NE(error_of([&] { parse_integer("--n", text, 0, 100); }), "") << text;
  }
  for (const char* text : {"", "+5", " 5", "5 ", "5x", "0x10", "1e3", "1.0", "--5", "5-"}) {
    EXPECT_NE(error_of([&] { parse_integer("--n", text, -100, 100); }), "") << text;
  }
  EXPECT_EQ(error_of([] { parse_integer("--count", "4294967297", 1, 1000); }),
            "option --count: '4294967297' is not a whole number in 1..1000");
}

TEST(CliArgs, NumbersAreFiniteAndWhole) {
  EXPECT_EQ(parse_number("--t", "1e-9"), 1e-9);
  EXPECT_EQ(parse_number("--t", "-2.5"), -2.5);
  for (const char* text : {"", "nan", "inf", "-inf", "1e400", "1.5s", " 1", "0x1p3", "+1"}) {
    EXPECT_NE(error_of([&] { parse_number("--t", text); }), "") << text;
  }
}

TEST(CliArgs, ChoicesAreExactAndListedWhenWrong) {
  const Args a({"--shading", "gouraud"}, {"shading", "shadows"}, {});
  EXPECT_EQ(a.choice("shading", {"phong", "gouraud"}, 0), 1u);
  EXPECT_EQ(a.choice("shadows", {"off", "on"}, 1), 1u) << "absent: the fallback";
  EXPECT_EQ(
      error_of([] {
        Args({"--shading", "Gouraud"}, {"shading"}, {}).choice("shading", {"phong", "gouraud"}, 0);
      }),
      "option --shading: 'Gouraud' is not phong or gouraud");
  EXPECT_EQ(error_of([] {
              Args({"--m", "x"}, {"m"}, {}).choice("m", {"a", "b", "c"}, 0);
            }),
            "option --m: 'x' is not a, b or c");
}

TEST(CliArgs, ImageSizesDoNotWrap) {
  const ImageSize s = parse_image_size("--size", "320x200");
  EXPECT_EQ(s.width, 320u);
  EXPECT_EQ(s.height, 200u);
  const std::string max = std::to_string(kMaxImageSide);
  EXPECT_EQ(parse_image_size("--size", max + "x" + max).width, kMaxImageSide);
  // 4294967456 = 2^32 + 160 and 4294967386 = 2^32 + 90: sscanf("%u") gave 160x90.
  EXPECT_EQ(error_of([] { parse_image_size("--size", "4294967456x4294967386"); }),
            "option --size: '4294967456x4294967386' is not WxH with both in 16..8192");
  for (const char* text : {"", "640", "640x", "x480", "640x480x2", "640X480", "-640x480",
                           "640x-480", "15x100", "100x8193", "640x480 ", "+640x480"}) {
    EXPECT_NE(error_of([&] { parse_image_size("--size", text); }), "") << text;
  }
}

TEST(CliArgs, OptionLikeValuesAreMissingValues) {
  EXPECT_EQ(usage_error({"--out", "--help"}), "option --out needs a value (got '--help')");
  EXPECT_EQ(usage_error({"--out", "--json"}), "option --out needs a value (got '--json')");
  EXPECT_EQ(usage_error({"--out"}), "option --out needs a value");
  EXPECT_EQ(usage_error({"--out", ""}), "option --out needs a value (got '')");
  // A negative number is a value, not an option.
  EXPECT_EQ(usage_error({"--count", "-1"}), "");
}

TEST(CliArgs, UnknownOptionsAndStrayWordsAreNamed) {
  EXPECT_EQ(usage_error({"--bogus"}), "unknown option '--bogus'");
  EXPECT_EQ(usage_error({"stray"}), "unexpected argument 'stray'");
  EXPECT_EQ(usage_error({"--\x1b[2J"}), "unknown option '--\\x1b[2J'");
  const std::string long_name = "--" + std::string(500000, 'a');
  EXPECT_LT(usage_error({long_name}).size(), 100u);
}

TEST(CliArgs, HelpEndsParsing) {
  for (const std::vector<std::string>& words : std::vector<std::vector<std::string>>{
           {"--help"}, {"-h"}, {"--json", "--help", "--bogus"}, {"--count", "x", "--help"}}) {
    const Args a(words, {"count"}, {"json"});
    EXPECT_TRUE(a.help()) << words[0];
  }
  EXPECT_NE(usage_error({"--bogus", "--help"}), "") << "an error before --help still counts";
}

TEST(CliArgs, RequiredOptionsAreNamed) {
  const Args a({}, {"f"}, {});
  EXPECT_EQ(error_of([&] { a.required_number("f"); }), "missing required option --f");
}

}  // namespace
}  // namespace skitter::cli
