#include "skitter/anim/dynamics_params.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace skitter::anim {
namespace {

constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();
constexpr float kInf = std::numeric_limits<float>::infinity();

TEST(DynamicsParams, DefaultIsTheThesisNeutralSet) {
  const DynamicsParams p;
  EXPECT_EQ(p.frequency_hz, 0.5f);
  EXPECT_EQ(p.damping, 0.5f);
  EXPECT_EQ(p.response, 1.0f);
  EXPECT_TRUE(p.valid());
  EXPECT_EQ(p.invalid_reason(), "");
}

TEST(DynamicsParams, KsFollowTheThesisFormulas) {
  // f = 1, zeta = 0.5, r = 2, worked by hand:
  //   k1 = 0.5 / pi              = 0.15915494309189535
  //   k2 = 1 / (2 pi)^2          = 0.025330295910584444
  //   k3 = 2 * 0.5 / (2 pi)      = 0.15915494309189535
  const DynamicsParams p{1.0f, 0.5f, 2.0f};
  EXPECT_NEAR(p.k1(), 0.15915494309189535, 1e-15);
  EXPECT_NEAR(p.k2(), 0.025330295910584444, 1e-16);
  EXPECT_NEAR(p.k3(), 0.15915494309189535, 1e-15);
  // The thesis's own consistency relations (its equations 3.8 - 3.10).
  const DynamicsParams q{0.8f, 1.4f, -0.5f};
  EXPECT_NEAR(q.k1() / (2.0 * std::sqrt(q.k2())), 1.4, 1e-6);
  EXPECT_NEAR(1.0 / (2.0 * 3.141592653589793 * std::sqrt(q.k2())), 0.8, 1e-6);
  EXPECT_NEAR(2.0 * q.k3() / q.k1(), -0.5, 1e-6);
}

TEST(DynamicsParams, ZeroDampingAndAnyFiniteResponseAreValid) {
  EXPECT_TRUE((DynamicsParams{1.0f, 0.0f, 0.0f}.valid()));
  EXPECT_TRUE((DynamicsParams{1.0f, 3.0f, -2.0f}.valid()));
  EXPECT_TRUE((DynamicsParams{1e-3f, 1.0f, 100.0f}.valid()));
}

struct InvalidCase {
  DynamicsParams params;
  const char* field;
};

TEST(DynamicsParams, EachInvalidFieldIsRejectedByName) {
  const InvalidCase cases[] = {
      {{0.0f, 0.5f, 1.0f}, "frequency_hz"},  {{-1.0f, 0.5f, 1.0f}, "frequency_hz"},
      {{kNaN, 0.5f, 1.0f}, "frequency_hz"},  {{kInf, 0.5f, 1.0f}, "frequency_hz"},
      {{-kInf, 0.5f, 1.0f}, "frequency_hz"}, {{1.0f, -0.1f, 1.0f}, "damping"},
      {{1.0f, kNaN, 1.0f}, "damping"},       {{1.0f, kInf, 1.0f}, "damping"},
      {{1.0f, 0.5f, kNaN}, "response"},      {{1.0f, 0.5f, kInf}, "response"},
      {{1.0f, 0.5f, -kInf}, "response"},
  };
  for (const InvalidCase& c : cases) {
    SCOPED_TRACE(c.field);
    EXPECT_FALSE(c.params.valid());
    EXPECT_NE(c.params.invalid_reason().find(c.field), std::string::npos)
        << c.params.invalid_reason();
    try {
      c.params.validate();
      ADD_FAILURE() << "validate() did not throw";
    } catch (const anim::Error& e) {
      EXPECT_NE(std::string(e.what()).find(c.field), std::string::npos) << e.what();
    }
  }
}

TEST(DynamicsMethod, NamesForTheCli) {
  EXPECT_STREQ(to_string(DynamicsMethod::kExact), "exact");
  EXPECT_STREQ(to_string(DynamicsMethod::kSeed), "seed");
}

}  // namespace
}  // namespace skitter::anim
