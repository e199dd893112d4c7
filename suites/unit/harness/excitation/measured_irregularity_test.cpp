// Measured irregularity files (docs/model.md §8): units, conversion from mm, and every malformed file
// refused with an InputError naming file:line and the column; the in-memory data's Hermite table.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

#include "model/excitation/measured_irregularity.hpp"
#include "tools/harness/excitation/measured_irregularity_csv.hpp"
#include "tools/harness/input_error.hpp"
#include "suites/support/scratch_folder.hpp"

namespace measured_irregularity_test {

namespace ex = ttdyn::excitation;
using ttdyn::harness::InputError;
using ttdyn::harness::read_measured_irregularity_csv;

std::string write_temp(const std::string& name, const std::string& text) {
  const auto dir = ttdyn::test::scratch_folder();
  const auto p = (dir / name).string();
  std::ofstream(p) << text;
  return p;
}
// Expects an InputError whose message contains every fragment.
void expect_refused(const std::string& path, std::initializer_list<std::string> fragments) {
  try {
    (void)read_measured_irregularity_csv(path);
    ADD_FAILURE() << path << " was accepted";
  } catch (const InputError& e) {
    for (const auto& f : fragments)
      EXPECT_NE(std::string(e.what()).find(f), std::string::npos) << "message: " << e.what() << "\nmissing: " << f;
  }
}
const char* kHeader = "s[m],left_vertical[m],right_vertical[m],left_lateral[m],right_lateral[m]\n";

TEST(MeasuredCsv, ReadsMetresAndConvertsMillimetres) {
  const auto p = write_temp("ok.csv",
                            "# measured, a comment line\n"
                            "s [m], left_vertical[mm], right_vertical[m], right_lateral[ mm ], left_lateral[m], gauge[m]\n"
                            "0.0, 1.5, 0.001, -2.0, 0.0, 9.9\n"
                            "\n"
                            "0.25, -0.5, 0.0, 0.0, 0.0005, 9.9\n");
  const auto d = read_measured_irregularity_csv(p);
  ASSERT_EQ(d.s.size(), 2u);
  EXPECT_DOUBLE_EQ(d.left_vertical[0], 1.5e-3);  // [mm] → m
  EXPECT_DOUBLE_EQ(d.right_vertical[0], 1e-3);
  EXPECT_DOUBLE_EQ(d.right_lateral[0], -2.0e-3);  // columns found by name, any order
  EXPECT_DOUBLE_EQ(d.left_lateral[1], 5e-4);
  EXPECT_DOUBLE_EQ(d.s[1], 0.25);
}

TEST(MeasuredCsv, MalformedFilesNameTheLine) {
  const std::string h = kHeader;
  auto p = write_temp("nan.csv", h + "0,0,0,0,0\n0.25,nan,0,0,0\n");
  expect_refused(p, {p + ":3", "left_vertical", "not finite"});
  p = write_temp("text.csv", h + "0,0,0,0,0\n0.25,0,abc,0,0\n");
  expect_refused(p, {p + ":3", "right_vertical", "not a number"});
  p = write_temp("order.csv", h + "0,0,0,0,0\n0.5,0,0,0,0\n# c\n0.25,0,0,0,0\n");
  expect_refused(p, {p + ":5", "s[m]", "does not increase"});
  p = write_temp("repeat.csv", h + "0,0,0,0,0\n0,0,0,0,0\n");
  expect_refused(p, {p + ":3", "does not increase"});
  p = write_temp("count.csv", h + "0,0,0,0,0\n0.25,0,0,0\n");
  expect_refused(p, {p + ":3", "expected 5 fields", "found 4"});
  p = write_temp("unit.csv", "# c\ns[m],left_vertical[cm],right_vertical[m],left_lateral[m],right_lateral[m]\n0,0,0,0,0\n");
  expect_refused(p, {p + ":2", "left_vertical[cm]", "unit 'cm'"});
  p = write_temp("s_mm.csv", "s[mm],left_vertical[m],right_vertical[m],left_lateral[m],right_lateral[m]\n0,0,0,0,0\n");
  expect_refused(p, {p + ":1", "s[mm]", "distance must be [m]"});
  p = write_temp("nounit.csv", "s[m],left_vertical,right_vertical[m],left_lateral[m],right_lateral[m]\n0,0,0,0,0\n");
  expect_refused(p, {p + ":1", "left_vertical", "unit ''"});
  p = write_temp("missing.csv", "s[m],left_vertical[m],right_vertical[m],left_lateral[m]\n0,0,0,0\n");
  expect_refused(p, {p + ":1", "right_lateral", "missing column"});
  p = write_temp("unknown.csv", "s[m],left_vertcal[m],right_vertical[m],left_lateral[m],right_lateral[m]\n0,0,0,0,0\n");
  expect_refused(p, {p + ":1", "unknown column 'left_vertcal'"});
  p = write_temp("short.csv", h + "0,0,0,0,0\n");
  expect_refused(p, {p, "at least 2 data rows"});
  expect_refused("/nonexistent/track.csv", {"/nonexistent/track.csv"});
}

TEST(MeasuredData, ValidateNamesArrayAndSample) {
  ex::MeasuredIrregularityData d;
  d.s = {0.0, 1.0, 2.0};
  d.left_vertical = {0, 0, 0};
  d.right_vertical = {0, NAN, 0};
  d.left_lateral = {0, 0, 0};
  d.right_lateral = {0, 0};
  try {
    d.validate();
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("right_vertical[1]"), std::string::npos) << e.what();
  }
  d.right_vertical = {0, 0, 0};
  EXPECT_THROW(d.validate(), std::invalid_argument);  // right_lateral has 2 samples
}

TEST(MeasuredData, HermiteTableIsExactForQuadraticsOnNonUniformGrids) {
  // Three-point slopes are exact for a quadratic and the cubic Hermite then reproduces it, so
  // z = s² (and a linear lateral) is recovered to rounding between arbitrary non-uniform nodes.
  ex::MeasuredIrregularityData d;
  for (double s : {1.0, 1.3, 1.35, 2.0, 2.9, 3.0, 4.5}) {
    d.s.push_back(s);
    d.left_vertical.push_back(1e-3 * s * s);
    d.right_vertical.push_back(-1e-3 * s * s);
    d.left_lateral.push_back(2e-3 * s);
    d.right_lateral.push_back(0.0);
  }
  const ex::MeasuredIrregularity m(d);
  for (double s = 1.0; s <= 4.5; s += 0.0731) {
    const auto w = m.at(s);
    EXPECT_NEAR(w.left.vertical, 1e-3 * s * s, 1e-17) << s;
    EXPECT_NEAR(w.left.d_vertical_ds, 2e-3 * s, 1e-16) << s;
    EXPECT_NEAR(w.right.vertical, -1e-3 * s * s, 1e-17) << s;
    EXPECT_NEAR(w.left.d_lateral_ds, 2e-3, 1e-16) << s;
  }
  // Outside the data the track is perfect (sampled_irregularity.hpp).
  EXPECT_EQ(m.at(0.99).left.vertical, 0.0);
  EXPECT_EQ(m.at(4.51).left.d_vertical_ds, 0.0);
  EXPECT_EQ(m.first(), 1.0);
  EXPECT_EQ(m.last(), 4.5);
}

}  // namespace measured_irregularity_test
