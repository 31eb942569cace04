#include "skitter/core/split_mix64.hpp"

#include <gtest/gtest.h>

#include <cstdint>

namespace skitter::core {
namespace {

// The first outputs of splitmix64 from state 0, as published with Vigna's reference code.
TEST(SplitMix64, MatchesTheReferenceSequence) {
  SplitMix64 random{0};
  EXPECT_EQ(random.next(), 0xE220A8397B1DCDAFull);
  EXPECT_EQ(random.next(), 0x6E789E6AA1B965F4ull);
  EXPECT_EQ(random.next(), 0x06C45D188009454Full);
  EXPECT_EQ(random.next(), 0xF88BB8A8724C81ECull);
}

// uniform() is the top 24 bits over 2^24: 0xE220A8 / 2^24 for the first output from state 0.
TEST(SplitMix64, UniformTakesTheTop24Bits) {
  SplitMix64 random{0};
  EXPECT_FLOAT_EQ(random.uniform(), static_cast<float>(0xE220A8) / 16777216.0f);
  SplitMix64 scaled{0};
  EXPECT_FLOAT_EQ(scaled.uniform(-1.0f, 3.0f),
                  -1.0f + 4.0f * static_cast<float>(0xE220A8) / 16777216.0f);
  SplitMix64 many{12345};
  for (int i = 0; i < 10000; ++i) {
    const float u = many.uniform();
    ASSERT_GE(u, 0.0f);
    ASSERT_LT(u, 1.0f);
  }
}

}  // namespace
}  // namespace skitter::core
