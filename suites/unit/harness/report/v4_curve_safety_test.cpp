// The V4 claims of the report (tools/harness/report/v4_curve_safety.hpp) judge what they say: on
// point folders written here with numbers shaped like the paper's Fig. 14 (the VTM's Q/P far above
// the train's, the middle car lowest, ΔP/P̄ alike and above 0.8 at 400 km/h) every claim holds; with
// the VTM below the train and ΔP/P̄ apart and below the limit the comparative claims fail.
#include <gtest/gtest.h>

#include <filesystem>

#include "suites/support/scratch_folder.hpp"
#include "suites/unit/harness/report/sweep_points_fixture.hpp"
#include "tools/harness/report/v4_curve_safety.hpp"

namespace v4_curve_safety_test {

using ttdyn::test::ModelMetrics;

ModelMetrics models(double vtm_qp, double car1_qp, double car4_qp, double car8_qp, double vtm_dpp,
                    double ttm_dpp) {
  auto m = [](double qp, double dpp) {
    return std::map<std::string, double>{{"Q_over_P_max", qp}, {"dP_over_P_max", dpp}};
  };
  return {{0, m(vtm_qp, vtm_dpp)}, {1, m(car1_qp, ttm_dpp)}, {4, m(car4_qp, ttm_dpp)},
          {8, m(car8_qp, ttm_dpp)}};
}

ttdyn::harness::report::Report section_with(const ModelMetrics& v300, const ModelMetrics& v400) {
  const auto root = ttdyn::test::write_two_speed_sweep("V4-quick", 300, v300, 400, v400, 0.1);
  return ttdyn::harness::report::v4_curve_safety_section(
      ttdyn::test::empty_scratch_folder("out").string(), {root.string()});
}

TEST(V4CurveSafety, NumbersShapedLikeThePapersSatisfyEveryClaim) {
  const auto r = section_with(models(0.30, 0.20, 0.15, 0.18, 0.60, 0.62),
                              models(0.55, 0.30, 0.22, 0.27, 0.85, 0.84));
  ASSERT_EQ(r.claims.size(), 1u);
  ASSERT_EQ(r.claims[0].rows.size(), 6u);
  for (const auto& row : r.claims[0].rows) EXPECT_TRUE(row.holds) << row.claim << ": " << row.our_value;
  EXPECT_EQ(r.figures.size(), 2u);
}

TEST(V4CurveSafety, ASingleCarBelowTheTrainFailsTheComparisons) {
  // The VTM's Q/P below the train's, the leading car lowest, ΔP/P̄ apart and below 0.8.
  const auto r = section_with(models(0.20, 0.21, 0.25, 0.24, 0.30, 0.50),
                              models(0.22, 0.26, 0.30, 0.28, 0.40, 0.60));
  ASSERT_EQ(r.claims.size(), 1u);
  const auto& rows = r.claims[0].rows;
  ASSERT_EQ(rows.size(), 6u);
  EXPECT_FALSE(rows[0].holds);  // the VTM far above the TTM
  EXPECT_TRUE(rows[1].holds);   // both indices grow with speed: they do here
  EXPECT_FALSE(rows[2].holds);  // the models' difference grows
  EXPECT_FALSE(rows[3].holds);  // the middle car lowest
  EXPECT_FALSE(rows[4].holds);  // ΔP/P̄ close between the models
  EXPECT_FALSE(rows[5].holds);  // ΔP/P̄ above 0.8 beyond 350 km/h
}

TEST(V4CurveSafety, AnAbsentPointGivesANoteNamingItsCommandAndNoClaims) {
  const auto root = ttdyn::test::empty_scratch_folder("golden");
  const auto r = ttdyn::harness::report::v4_curve_safety_section(
      ttdyn::test::empty_scratch_folder("out").string(), {root.string()});
  EXPECT_TRUE(r.claims.empty());
  // V4-full (preferred) is passed over first, then V4-quick: each absence is a note with its command.
  ASSERT_GE(r.notes.size(), 2u);
  EXPECT_NE(r.notes[0].find("V4-full@v200-c1 absent"), std::string::npos) << r.notes[0];
  EXPECT_NE(r.notes[1].find("V4-quick@v300-c1 absent"), std::string::npos) << r.notes[1];
  for (std::size_t k = 0; k < 2; ++k)
    EXPECT_NE(r.notes[k].find("golden update"), std::string::npos) << r.notes[k];
}

}  // namespace v4_curve_safety_test
