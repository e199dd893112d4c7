// The one wording of a range violation (model/parameters/valid_range.hpp): bounds open and closed,
// the reason quoted, and numbers printed as the harness's fmt "{}" prints them, so that a message of
// the model and one of the harness read alike.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "model/parameters/valid_range.hpp"

namespace valid_range_test {

using ttdyn::parameters::shortest_text;
using ttdyn::parameters::ValidRange;

TEST(ValidRange, BoundsOpenAndClosed) {
  EXPECT_FALSE(ValidRange::positive().violation(1e-300));
  EXPECT_EQ(*ValidRange::positive().violation(0.0), "value 0 out of range: expected > 0");
  EXPECT_FALSE(ValidRange::non_negative().violation(0.0));
  EXPECT_EQ(*ValidRange::non_negative().violation(-1.0), "value -1 out of range: expected >= 0");
  const auto r = ValidRange::between(0.25, 0.5, "Kalker's table");
  EXPECT_FALSE(r.violation(0.25));
  EXPECT_FALSE(r.violation(0.5));
  EXPECT_EQ(*r.violation(0.6), "value 0.6 out of range: expected <= 0.5 (Kalker's table)");
  const auto open = ValidRange::above_up_to(0.0, 2.0, "why");
  EXPECT_TRUE(open.violation(0.0));
  EXPECT_FALSE(open.violation(2.0));
  EXPECT_EQ(*ValidRange::positive().violation(std::nan("")), "value must be finite");
  EXPECT_EQ(*ValidRange::between(-HUGE_VAL, HUGE_VAL, "any").violation(HUGE_VAL),
            "value must be finite");
}

TEST(ValidRange, TextOfTheRange) {
  EXPECT_EQ(ValidRange::positive().text(), "> 0");
  EXPECT_EQ(ValidRange::between(0.25, 0.5, "w").text(), ">= 0.25 and <= 0.5");
  EXPECT_EQ(ValidRange{}.text(), "any finite value");
}

// Values across the notations' switch points (1e-4 and 1e16) and the shortest digits.
TEST(ShortestText, PrintsAsFmtDoes) {
  const double values[] = {0.0,     -0.0,   1.0,     -5105.0,  -117060.0, -65e6,   0.1,
                           1.0 / 3, 1e-4,   9.99e-5, 1e-5,     1e-7,      2.5e-3,  123456.789,
                           1e15,    9.9e15, 1e16,    1.5e16,   -1e20,     8.2e10,  8.203125e10,
                           5e-324,  std::numeric_limits<double>::max()};
  for (double v : values) EXPECT_EQ(shortest_text(v), fmt::format("{}", v)) << v;
}

}  // namespace valid_range_test
