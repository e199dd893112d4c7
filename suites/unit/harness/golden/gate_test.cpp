// The gate end to end on the harness's smoke case H0-quarter-car (docs/model.md §11 "the gate must be
// shown to work"): a golden folder written from a run passes a rerun (bit-identical by the house
// determinism rule), and a 1 % change of a stiffness or a mass fails it, leaving a diff CSV and an
// overlay figure. Uses a scratch golden root, never the committed golden/ folder.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include <unistd.h>

#include "tools/harness/golden/check_case.hpp"
#include "tools/harness/golden/golden_folder.hpp"
#include "tools/harness/report/quick_audit.hpp"
#include "tools/harness/run/run_case.hpp"

namespace gate_test {

namespace fs = std::filesystem;
using namespace ttdyn::harness;
using namespace ttdyn::harness::golden;
using ::testing::HasSubstr;

const std::string h0 = std::string(TTDYN_SOURCE_DIR) + "/suites/cases/H0-quarter-car.toml";

class Gate : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    root_ = fs::temp_directory_path() / ("ttdyn-gate-test-" + std::to_string(::getpid()));
    fs::remove_all(root_);
    write_golden_folder(run_case(load_case(h0)), (root_ / "golden").string());
  }
  static void TearDownTestSuite() { fs::remove_all(root_); }
  CaseCheckOptions options(std::vector<Override> o = {}) const {
    CaseCheckOptions c;
    c.golden_root = (root_ / "golden").string();
    c.out_dir = (root_ / "out").string();
    c.overrides = std::move(o);
    return c;
  }
  static fs::path root_;
};
fs::path Gate::root_;

TEST_F(Gate, RerunPasses) {
  const CaseCheck c = check_case(h0, options());
  EXPECT_TRUE(c.passed()) << describe(c, true);
  EXPECT_EQ(c.case_id, "H0-quarter-car");
  EXPECT_GE(c.comparison.checks.size(), 2u);  // at least the abscissa and one channel
  EXPECT_TRUE(c.diff_files.empty());
}

TEST_F(Gate, OnePercentOfEachStiffnessAndMassFails) {
  for (const char* key : {"quarter_car.contact_stiffness", "quarter_car.suspension_stiffness",
                          "quarter_car.sprung_mass", "quarter_car.unsprung_mass"}) {
    const CaseCheck c = check_case(h0, options({{Override::Kind::scale, key, "1.01"}}));
    EXPECT_FALSE(c.passed()) << key;
    ASSERT_FALSE(c.diff_files.empty()) << key;
    // The diff CSV has the golden abscissa and golden/new/diff columns.
    std::ifstream in(c.diff_files.front());
    std::string header;
    std::getline(in, header);
    EXPECT_THAT(header, HasSubstr("t[s],golden["));
    EXPECT_THAT(header, HasSubstr("],diff["));
    const std::string msg = describe(c, false);
    EXPECT_THAT(msg, HasSubstr("FAIL H0-quarter-car: channel "));
    EXPECT_THAT(msg, HasSubstr("worst sample"));
    if (fs::exists("/usr/bin/gnuplot")) {
      ASSERT_FALSE(c.figures.empty()) << key;
      EXPECT_TRUE(fs::exists(c.figures.front().png));
    }
  }
}

TEST_F(Gate, MissingGoldenFolderIsAFailedCheckNamingTheCommand) {
  CaseCheckOptions o = options();
  o.golden_root = (root_ / "empty").string();
  const CaseCheck c = check_case(h0, o);
  EXPECT_FALSE(c.passed());
  ASSERT_EQ(c.comparison.checks.size(), 1u);
  EXPECT_THAT(c.comparison.checks[0].message, HasSubstr("ttdyn golden update"));
}

}  // namespace gate_test

namespace gate_test {

// The README's main job: the quick tier checked and collected into index.html, with the caller's
// extra sections (here a claims table) appended.
TEST_F(Gate, QuickAuditReportListsEveryCheckAndFigure) {
  ttdyn::harness::report::QuickAuditOptions o;
  o.golden_root = (root_ / "golden").string();
  o.out_dir = (root_ / "audit").string();
  o.echo = false;
  ttdyn::harness::report::ClaimsTable claims{"Paper claims", "test", {{"a claim", "1", "2", false, ""}}};
  o.extra.claims.push_back(claims);
  const auto r = ttdyn::harness::report::build_quick_audit_report(o);
  // Every quick case in suites/cases/ is listed; H0 (tagged quick) is one, and with a golden root
  // holding only H0 any other quick case appears as a failed "no golden folder" row.
  EXPECT_GE(r.cases, 1u);
  EXPECT_EQ(r.index_html, (root_ / "audit" / "index.html").string());
  std::ifstream in(r.index_html);
  std::stringstream html;
  html << in.rdbuf();
  EXPECT_THAT(html.str(), HasSubstr("<td>H0-quarter-car</td><td>body.z[m]</td><td>rms-rel</td>"));
  EXPECT_THAT(html.str(), HasSubstr("does not hold"));
  if (fs::exists("/usr/bin/gnuplot")) {
    EXPECT_THAT(html.str(), HasSubstr("<img src=\"check/H0-quarter-car/body.z.overlay.png\""));
  }
}

}  // namespace gate_test
