// EXPECT_REL_NEAR / ASSERT_REL_NEAR (suites/support/rel_near.hpp): which comparisons pass, that the
// others fail, and that a failure names both expressions and prints both values in full.
#include <cmath>
#include <limits>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest-spi.h>
#include <gtest/gtest.h>

#include "suites/support/rel_near.hpp"

namespace rel_near_test {

using ::testing::HasSubstr;
using ttdyn::test::rel_near_format;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

TEST(RelNear, PassesWithinTheToleranceRelativeToExpected) {
  EXPECT_REL_NEAR(1.0, 1.0, 0.0);
  EXPECT_REL_NEAR(1.0 + 1e-9, 1.0, 1e-8);
  EXPECT_REL_NEAR(1.0e6 + 1.0, 1.0e6, 1e-5);  // an absolute difference of 1, relative 1e-6
  EXPECT_REL_NEAR(-2.0e-9, -2.1e-9, 0.05);    // negative values: |expected| scales the tolerance
  ASSERT_REL_NEAR(3.0e4, 3.0e4 * (1.0 - 1e-13), 1e-12);
}

TEST(RelNear, PassesOnTheBoundary) {
  // |5 − 4| = 0.25·|4| exactly in binary floating point: the bound is inclusive.
  EXPECT_REL_NEAR(5.0, 4.0, 0.25);
  EXPECT_REL_NEAR(3.0, 4.0, 0.25);
}

TEST(RelNear, BothZeroPasses) {
  EXPECT_REL_NEAR(0.0, 0.0, 0.0);
  EXPECT_REL_NEAR(-0.0, 0.0, 1e-12);
}

TEST(RelNear, FailsBeyondTheTolerance) {
  const double actual = 1.01;
  const double expected = 1.0;
  EXPECT_NONFATAL_FAILURE(EXPECT_REL_NEAR(actual, expected, 1e-3), "exceeds 1e-3");
  EXPECT_NONFATAL_FAILURE(EXPECT_REL_NEAR(-1.0, 1.0, 1.5), "relative error");  // 2 > 1.5
  EXPECT_NONFATAL_FAILURE(EXPECT_REL_NEAR(1.0e6 + 1.0, 1.0e6, 1e-7), "1.0000010000000000e+06");
}

TEST(RelNear, FailureMessageHasBothExpressionsAndBothValues) {
  const double computed = 1.01;
  const double reference = 1.0;
  EXPECT_NONFATAL_FAILURE(EXPECT_REL_NEAR(computed, reference, 1e-3),
                          "actual:   computed = 1.0100000000000000e+00");
  EXPECT_NONFATAL_FAILURE(EXPECT_REL_NEAR(computed, reference, 1e-3),
                          "expected: reference = 1.0000000000000000e+00");

  const auto r = rel_near_format("computed", "reference", "kTol", computed, reference, 1e-3);
  ASSERT_FALSE(r);
  const std::string m = r.message();
  EXPECT_THAT(m, HasSubstr("computed = 1.0100000000000000e+00"));
  EXPECT_THAT(m, HasSubstr("reference = 1.0000000000000000e+00"));
  EXPECT_THAT(m, HasSubstr("relative error |actual - expected| / |expected| = 0.01"));
  EXPECT_THAT(m, HasSubstr("tolerance: kTol = 0.001"));
}

TEST(RelNear, SeventeenDigitsTellNeighbouringDoublesApart) {
  const double next = std::nextafter(1.0, 2.0);  // 1 + 2⁻⁵²
  const auto r = rel_near_format("next", "one", "0.0", next, 1.0, 0.0);
  ASSERT_FALSE(r);
  EXPECT_THAT(r.message(), HasSubstr("next = 1.0000000000000002e+00"));
  EXPECT_THAT(r.message(), HasSubstr("one = 1.0000000000000000e+00"));
}

TEST(RelNear, ExpectedZeroFailsWithAClearMessage) {
  const double half = 0.5;
  EXPECT_NONFATAL_FAILURE(EXPECT_REL_NEAR(half, 0.0, 1e9),
                          "relative error undefined: expected is 0");
  EXPECT_NONFATAL_FAILURE(EXPECT_REL_NEAR(half, 0.0, 1e9), "half = 5.0000000000000000e-01");
  EXPECT_NONFATAL_FAILURE(EXPECT_REL_NEAR(std::numeric_limits<double>::denorm_min(), 0.0, 1e9),
                          "expected is 0");
}

TEST(RelNear, NaNFails) {
  EXPECT_NONFATAL_FAILURE(EXPECT_REL_NEAR(kNaN, 1.0, 1e9), "kNaN = nan");
  EXPECT_NONFATAL_FAILURE(EXPECT_REL_NEAR(1.0, kNaN, 1e9), "kNaN = nan");
  EXPECT_NONFATAL_FAILURE(EXPECT_REL_NEAR(kNaN, kNaN, 1e9), "relative error");
  EXPECT_NONFATAL_FAILURE(EXPECT_REL_NEAR(1.0, 1.0 + 1e-12, kNaN), "tolerance: kNaN = nan");
  EXPECT_NONFATAL_FAILURE(EXPECT_REL_NEAR(kNaN, 0.0, 1.0), "expected is 0");
  EXPECT_NONFATAL_FAILURE(EXPECT_REL_NEAR(kNaN, 1.0, 1e9), "NaN never passes");
}

TEST(RelNear, AssertIsFatal) {
  EXPECT_FATAL_FAILURE(ASSERT_REL_NEAR(2.0, 1.0, 0.5), "actual:   2.0 = 2.0000000000000000e+00");
  EXPECT_FATAL_FAILURE(ASSERT_REL_NEAR(1.0, 0.0, 0.5), "relative error undefined: expected is 0");
}

}  // namespace rel_near_test
