// The V5 claims of the report (tools/harness/report/v5_small_curve.hpp) judge what they say: on
// point folders written here with numbers shaped like the paper's Fig. 15 (the vertical indices
// spreading with speed, ΔP/P̄ rising towards 1) both claims hold; with the spread shrinking and the
// wheels well loaded both fail.
#include <gtest/gtest.h>

#include "suites/support/scratch_folder.hpp"
#include "suites/unit/harness/report/sweep_points_fixture.hpp"
#include "tools/harness/report/v5_small_curve.hpp"

namespace v5_small_curve_test {

using ttdyn::test::ModelMetrics;

// Vertical Sperling of the VTM and cars 1 / 4 / 8, and one ΔP/P̄ for all.
ModelMetrics models(const double (&w)[4], double dpp) {
  ModelMetrics out;
  const int keys[4] = {0, 1, 4, 8};
  for (int i = 0; i < 4; ++i) out[keys[i]] = {{"sperling_vertical", w[i]}, {"dP_over_P_max", dpp}};
  return out;
}

ttdyn::harness::report::Report section_with(const ModelMetrics& v100, const ModelMetrics& v120) {
  const auto root = ttdyn::test::write_two_speed_sweep("V5-quick", 100, v100, 120, v120, 1.0);
  return ttdyn::harness::report::v5_small_curve_section(
      ttdyn::test::empty_scratch_folder("out").string(), {root.string()});
}

TEST(V5SmallCurve, NumbersShapedLikeThePapersSatisfyEveryClaim) {
  const auto r = section_with(models({1.80, 1.85, 1.78, 1.90}, 0.70),
                              models({2.10, 2.30, 2.00, 2.45}, 0.95));
  ASSERT_EQ(r.claims.size(), 1u);
  ASSERT_EQ(r.claims[0].rows.size(), 2u);
  for (const auto& row : r.claims[0].rows) EXPECT_TRUE(row.holds) << row.claim << ": " << row.our_value;
  EXPECT_EQ(r.figures.size(), 2u);
}

TEST(V5SmallCurve, AShrinkingSpreadAndLoadedWheelsFailBothClaims) {
  const auto r = section_with(models({1.80, 2.00, 1.70, 2.10}, 0.50),
                              models({1.90, 1.95, 1.85, 2.00}, 0.60));
  ASSERT_EQ(r.claims.size(), 1u);
  const auto& rows = r.claims[0].rows;
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_FALSE(rows[0].holds);  // the spread grows with speed
  EXPECT_FALSE(rows[1].holds);  // ΔP/P̄ approaches 1 (0.60 < 0.9)
}

}  // namespace v5_small_curve_test
