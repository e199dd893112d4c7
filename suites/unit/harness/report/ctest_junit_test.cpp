// The quick audit reads CTest's JUnit output into report rows: passes, failures with their
// message, skipped tests, and an unreadable file refused.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "tools/harness/input_error.hpp"
#include "tools/harness/report/ctest_junit.hpp"
#include "suites/support/scratch_folder.hpp"

namespace ctest_junit_test {

using namespace ttdyn::harness;

TEST(CtestJunit, PassFailAndSkipAreReadWithTheFailureMessage) {
  const auto path = (ttdyn::test::scratch_folder() / "junit.xml").string();
  std::ofstream(path) << R"(<?xml version="1.0" encoding="UTF-8"?>
<testsuite name="Linux" tests="3" failures="1">
  <testcase name="Hertz.SphereOnPlane" classname="Hertz.SphereOnPlane" time="0.01" status="run"/>
  <testcase name="Track.Winkler" classname="Track.Winkler" time="1.5" status="fail">
    <failure message="deflection 0.9 &gt; 0.85"/>
  </testcase>
  <testcase name="Gnuplot.Figure" classname="Gnuplot.Figure" time="0" status="notrun"><skipped/></testcase>
</testsuite>)";
  const auto r = report::read_ctest_junit(path);
  ASSERT_EQ(r.size(), 3u);
  EXPECT_TRUE(r[0].passed);
  EXPECT_EQ(r[0].name, "Hertz.SphereOnPlane");
  EXPECT_FALSE(r[1].passed);
  EXPECT_EQ(r[1].message, "deflection 0.9 > 0.85");
  EXPECT_DOUBLE_EQ(r[1].time_s, 1.5);
  EXPECT_TRUE(r[2].skipped);
  report::Report rep;
  report::add_ctest_results(rep, r, "ctest");
  EXPECT_EQ(rep.failures(), 1u);
}

TEST(CtestJunit, MissingOrEmptyFileIsRefused) {
  EXPECT_THROW(report::read_ctest_junit("/nonexistent/junit.xml"), InputError);
  const auto path = (ttdyn::test::scratch_folder() / "junit_empty.xml").string();
  std::ofstream(path) << "<testsuite/>";
  EXPECT_THROW(report::read_ctest_junit(path), InputError);
}

}  // namespace ctest_junit_test
