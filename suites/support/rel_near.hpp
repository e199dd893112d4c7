#pragma once
// EXPECT_REL_NEAR(actual, expected, tol) and ASSERT_REL_NEAR(actual, expected, tol): a relative
// comparison, passing when |actual − expected| <= tol·|expected|.
//
// Why: the ratio form EXPECT_NEAR(a / b, 1.0, tol) makes the same check (|a/b − 1| = |a − b|/|b|)
// but on failure prints only the ratio, so the log tells neither what was computed nor what it was
// compared with. These print both expressions, both values with 17 significant digits (every
// double round-trips), the relative error and the tolerance.
//
// expected == 0 fails ("relative error undefined: expected is 0") unless actual is exactly 0 too;
// compare with an absolute tolerance (EXPECT_NEAR) where 0 is a legitimate expectation. A NaN in
// actual, expected or tol fails.
#include <cmath>
#include <iomanip>
#include <limits>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

namespace ttdyn::test {

namespace rel_near_detail {
// 17 significant digits: one before the point, 16 after.
inline std::string seventeen_digits(double v) {
  std::ostringstream s;
  s << std::scientific << std::setprecision(std::numeric_limits<double>::max_digits10 - 1) << v;
  return s.str();
}
}  // namespace rel_near_detail

// The predicate-formatter of EXPECT_REL_NEAR / ASSERT_REL_NEAR (gtest's EXPECT_PRED_FORMAT3).
inline ::testing::AssertionResult rel_near_format(const char* actual_expr, const char* expected_expr,
                                                  const char* tol_expr, double actual,
                                                  double expected, double tol) {
  using rel_near_detail::seventeen_digits;
  const double difference = std::abs(actual - expected);
  if (expected == 0.0 && actual == 0.0) return ::testing::AssertionSuccess();
  // NaN compares false, so a NaN anywhere ends up among the failures.
  if (expected != 0.0 && difference <= tol * std::abs(expected)) return ::testing::AssertionSuccess();

  auto failure = ::testing::AssertionFailure();
  if (expected == 0.0)
    failure << "relative error undefined: expected is 0 (and actual is not), comparing "
            << actual_expr << " with " << expected_expr;
  else
    failure << "The relative error of " << actual_expr << " against " << expected_expr
            << " exceeds " << tol_expr;
  if (std::isnan(actual) || std::isnan(expected) || std::isnan(tol)) failure << " (NaN never passes)";
  failure << ", where\n"
          << "  actual:   " << actual_expr << " = " << seventeen_digits(actual) << "\n"
          << "  expected: " << expected_expr << " = " << seventeen_digits(expected) << "\n";
  if (expected != 0.0)
    failure << "  relative error |actual - expected| / |expected| = "
            << difference / std::abs(expected) << "\n";
  failure << "  tolerance: " << tol_expr << " = " << tol;
  return failure;
}

}  // namespace ttdyn::test

#define EXPECT_REL_NEAR(actual, expected, tol) \
  EXPECT_PRED_FORMAT3(::ttdyn::test::rel_near_format, actual, expected, tol)
#define ASSERT_REL_NEAR(actual, expected, tol) \
  ASSERT_PRED_FORMAT3(::ttdyn::test::rel_near_format, actual, expected, tol)
