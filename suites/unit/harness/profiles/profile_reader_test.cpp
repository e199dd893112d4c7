// Profile readers (docs/model.md §7.1): the shipped SIMPACK files with their flags applied, the CSV
// convention header, and bad files refused with file:line and the reason.
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "suites/unit/contact/contact_fixtures.hpp"
#include "tools/harness/input_error.hpp"
#include "suites/support/scratch_folder.hpp"

namespace profile_reader_test {
using namespace ttdyn;
using ::testing::HasSubstr;

std::string write_temp(const std::string& name, const std::string& text) {
  const auto path = ttdyn::test::scratch_folder() / name;
  std::ofstream(path) << text;
  return path.string();
}

std::string error_of(const std::string& path) {
  try {
    harness::read_profile_file(path);
  } catch (const harness::InputError& e) {
    return e.what();
  }
  return "(accepted)";
}

// A valid CSV body of n points on a 300 mm circle arc (a rail crown), in mm.
std::string crown_rows(int n) {
  std::string s;
  for (int i = 0; i < n; ++i) {
    const double y = -30.0 + 60.0 * i / (n - 1);
    s += std::to_string(y) + "," + std::to_string(300.0 - std::sqrt(300.0 * 300.0 - y * y)) + "\n";
  }
  return s;
}

TEST(ProfileReader, WheelFileFlagsAreApplied) {
  const auto f = harness::read_profile_file(contact::fixtures::profile_path("MBench_S1002_v3.prw"));
  EXPECT_EQ(f.simpack_type, 1);
  // 399 point lines, the commented-out first one (y = +70 mm) is skipped.
  ASSERT_EQ(f.points.size(), 399u);
  // inversion = 1 reverses the raw order (+69.6 … −60 mm); mirror.y = 1 negates y: the list now
  // starts at the field side (+60 mm) and ends at the flange back (−69.6 mm). Values are the file's
  // numbers / 1000 (units.len.f = 1000), so the tolerance is rounding only.
  EXPECT_NEAR(f.points.front().y, 0.060, 1e-12);
  EXPECT_NEAR(f.points.front().z, -2.6356764e-3, 1e-12);
  EXPECT_NEAR(f.points.back().y, -0.069612628, 1e-12);
  EXPECT_NEAR(f.points.back().z, 0.013485642, 1e-12);
  // The model orients every profile by increasing y: flange back first.
  const contact::Profile& p = contact::fixtures::s1002();
  EXPECT_NEAR(p.points().front().y, -0.069612628, 1e-12);
  EXPECT_NEAR(p.y_max(), 0.060, 1e-12);
}

TEST(ProfileReader, RailFileWithNearVerticalGaugeFaceIsAccepted) {
  const auto f = harness::read_profile_file(contact::fixtures::profile_path("MBench_UIC60_v3.prr"));
  EXPECT_EQ(f.simpack_type, 0);
  ASSERT_EQ(f.points.size(), 495u);
  // First step of the gauge face: 2e−6 mm in y for 5.1e−5 mm in z (nearly vertical), accepted.
  EXPECT_NEAR(f.points[1].y - f.points[0].y, 2e-9, 1e-15);
  const contact::Profile& p = contact::fixtures::uic60();
  // Crown at the file's y ≈ 0, z ≈ 0 (the highest point; z is down).
  EXPECT_NEAR(p.z_min(), 0.0, 1e-5);
}

TEST(ProfileReader, CsvConventionHeader) {
  // y toward the track centre and z up, in metres: both axes flip into the model's frame.
  std::string body = "# a crown written inward/up in metres\ny_in[m],z_up[m]\n";
  for (int i = 0; i < 12; ++i)
    body += std::to_string(0.001 * i) + "," + std::to_string(-0.0001 * i * i) + "\n";
  const auto f = harness::read_profile_file(write_temp("in_up.csv", body));
  ASSERT_EQ(f.points.size(), 12u);
  EXPECT_DOUBLE_EQ(f.points[3].y, -0.003);
  EXPECT_DOUBLE_EQ(f.points[3].z, 0.0009);
  const auto g = harness::read_profile_file(write_temp("mm.csv", "y_out[mm],z_down[mm]\n" + crown_rows(20)));
  EXPECT_NEAR(g.points.front().y, -0.030, 1e-9);
}

TEST(ProfileReader, TooFewPointsRefusedWithLine) {
  const auto path = write_temp("few.csv", "y_out[mm],z_down[mm]\n" + crown_rows(9));
  EXPECT_THAT(error_of(path), HasSubstr(path + ":10: 9 profile points, at least 10"));
}

TEST(ProfileReader, NaNRefusedWithLine) {
  std::string rows = crown_rows(12);
  rows.replace(rows.find('\n') + 1, 0, "nan,1.0\n");  // becomes line 3
  const auto path = write_temp("nan.csv", "y_out[mm],z_down[mm]\n" + rows);
  EXPECT_THAT(error_of(path), HasSubstr(path + ":3: coordinate is not a finite number"));
}

TEST(ProfileReader, ReversalRefusedWithLine) {
  // Lines 2..6 run outward, line 7 jumps back inward: not monotonic along the arc.
  std::string rows = "y_out[mm],z_down[mm]\n0,0\n1,0\n2,0\n3,0\n4,0\n2.5,0.1\n";
  for (int i = 5; i < 12; ++i) rows += std::to_string(i) + ",0\n";
  const auto path = write_temp("reverse.csv", rows);
  EXPECT_THAT(error_of(path), HasSubstr(path + ":7: profile is not monotonic along its arc"));
}

TEST(ProfileReader, RepeatedPointRefusedWithLine) {
  std::string rows = "y_out[mm],z_down[mm]\n0,0\n1,0\n1,0\n";
  for (int i = 2; i < 12; ++i) rows += std::to_string(i) + ",0\n";
  const auto path = write_temp("repeat.csv", rows);
  EXPECT_THAT(error_of(path), HasSubstr(path + ":4: point repeats the previous point"));
}

TEST(ProfileReader, UnknownUnitRefusedWithLine) {
  const auto csv = write_temp("unit.csv", "# inches\ny_out[in],z_down[in]\n" + crown_rows(12));
  EXPECT_THAT(error_of(csv), HasSubstr(csv + ":2: header column 'y_out[in]': unknown unit 'in'"));
  std::string prr = "  spline.begin\n    units.len = 'inch'\n    point.begin\n";
  for (int i = 0; i < 12; ++i) prr += std::to_string(i) + " 0.0\n";
  prr += "    point.end\n  spline.end\n";
  const auto sp = write_temp("unit.prr", prr);
  EXPECT_THAT(error_of(sp), HasSubstr(sp + ":2: units.len: unknown unit 'inch'"));
}

TEST(ProfileReader, ConventionMustBeNamed) {
  const auto path = write_temp("noconv.csv", "y[mm],z[mm]\n" + crown_rows(12));
  EXPECT_THAT(error_of(path), HasSubstr(path + ":1: header column 'y[mm]': expected y_out or y_in"));
}

}  // namespace profile_reader_test
