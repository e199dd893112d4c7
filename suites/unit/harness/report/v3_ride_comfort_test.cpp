// The V3 claims of the report (tools/harness/report/v3_ride_comfort.hpp) judge what they say: on
// golden folders written here with the paper's own Fig. 13 numbers every claim holds, and with the
// VTM and TTM swapped the comparative claims fail.
#include <gtest/gtest.h>

#include <filesystem>
#include <map>

#include "suites/support/scratch_folder.hpp"
#include "suites/unit/harness/report/sweep_points_fixture.hpp"
#include "tools/harness/report/v3_ride_comfort.hpp"

namespace v3_ride_comfort_test {

namespace fs = std::filesystem;
using ttdyn::harness::report::v3_ride_comfort_section;

// Lateral and vertical indices per model key (0 = VTM, 1/4/8 = TTM cars) at 300 and 400 km/h.
using Indices = std::map<int, std::pair<double, double>>;

ttdyn::harness::report::Report section_with(const Indices& v300, const Indices& v400) {
  auto metrics = [](const Indices& m) {
    ttdyn::test::ModelMetrics out;
    for (const auto& [key, w] : m)
      out[key] = {{"sperling_lateral", w.first}, {"sperling_vertical", w.second}};
    return out;
  };
  const fs::path root =
      ttdyn::test::write_two_speed_sweep("V3-quick", 300, metrics(v300), 400, metrics(v400), 2.0);
  return v3_ride_comfort_section(ttdyn::test::empty_scratch_folder("out").string(),
                                 {root.string()});
}

TEST(V3RideComfort, ThePapersOwnNumbersSatisfyEveryClaim) {
  // Fig. 13 at 400 km/h; at 300 km/h a smaller gap, the same order; vertical all 2.0.
  const Indices v400{{0, {2.53, 2.0}}, {1, {2.42, 2.0}}, {4, {2.28, 2.0}}, {8, {2.32, 2.0}}};
  const Indices v300{{0, {2.20, 2.0}}, {1, {2.15, 2.0}}, {4, {2.05, 2.0}}, {8, {2.10, 2.0}}};
  const auto r = section_with(v300, v400);
  ASSERT_EQ(r.claims.size(), 1u);
  ASSERT_EQ(r.claims[0].rows.size(), 6u);
  for (const auto& row : r.claims[0].rows) EXPECT_TRUE(row.holds) << row.claim << ": " << row.our_value;
  EXPECT_EQ(r.figures.size(), 2u);
}

TEST(V3RideComfort, ATrainRougherThanTheSingleCarFailsTheComparisons) {
  // VTM below every TTM car, trailing car highest: the comparative claims must fail.
  const Indices v400{{0, {1.58, 2.0}}, {1, {1.61, 2.0}}, {4, {1.72, 2.0}}, {8, {1.75, 2.0}}};
  const Indices v300{{0, {1.53, 2.0}}, {1, {1.55, 2.0}}, {4, {1.72, 2.0}}, {8, {1.73, 2.0}}};
  const auto r = section_with(v300, v400);
  ASSERT_EQ(r.claims.size(), 1u);
  const auto& rows = r.claims[0].rows;
  ASSERT_EQ(rows.size(), 6u);
  EXPECT_FALSE(rows[0].holds);  // VTM above TTM
  EXPECT_FALSE(rows[1].holds);  // a growing gap of the VTM above the TTM
  EXPECT_FALSE(rows[2].holds);  // middle car lowest
  EXPECT_FALSE(rows[3].holds);  // leading car highest
  EXPECT_FALSE(rows[4].holds);  // the paper's values at 400 km/h
  EXPECT_TRUE(rows[5].holds);   // vertical close: all equal here
}

}  // namespace v3_ride_comfort_test
