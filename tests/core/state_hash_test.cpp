#include "skitter/core/state_hash.hpp"

#include <gtest/gtest.h>

#include <cstring>

namespace skitter::core {
namespace {

TEST(StateHash, MatchesPublishedFnv1aVectors) {
  // FNV-1a 64 test vectors (Fowler/Noll/Vo): "" -> cbf29ce484222325, "a" -> af63dc4c8601ec8c,
  // "foobar" -> 85944171f73967e8.
  auto digest = [](const char* s) {
    StateHash h;
    h.add_bytes(std::as_bytes(std::span<const char>(s, std::strlen(s))));
    return h.hex();
  };
  EXPECT_EQ(digest(""), "cbf29ce484222325");
  EXPECT_EQ(digest("a"), "af63dc4c8601ec8c");
  EXPECT_EQ(digest("foobar"), "85944171f73967e8");
}

TEST(StateHash, SignedZerosHashAlike) {
  StateHash a, b;
  a.add(0.0f);
  b.add(-0.0f);
  EXPECT_EQ(a.value(), b.value());
}

TEST(StateHash, OrderMatters) {
  StateHash a, b;
  a.add(1.0f);
  a.add(2.0f);
  b.add(2.0f);
  b.add(1.0f);
  EXPECT_NE(a.value(), b.value());
}

}  // namespace
}  // namespace skitter::core
