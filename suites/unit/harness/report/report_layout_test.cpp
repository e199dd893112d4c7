// The report page's layout (issue 14): a summary per case leads, failing cases first; the figures,
// claims and tables follow; the check rows come last, a collapsible block per case that is open
// for a failing case; every text the caller gave is on the page, escaped.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <string>

#include "tools/harness/report/html_report.hpp"

namespace ttdyn::test::report_layout {

using namespace ttdyn::harness::report;
using ::testing::HasSubstr;
using ::testing::Not;

// Two passing cases around a failing one whose id is a hostile string, a model figure, a figure
// of the failing case and one of a group the report does not list, a claims table, a section, a
// data table and a note.
Report sample() {
  Report r;
  r.checks.push_back({"H0-quarter-car", "body.z[m]", "rms-rel", 2e-7, 1e-6, true, ""});
  r.checks.push_back({"<b>&x", "wheel.z[m]", "rms-rel", 1e-2, 1e-6, false, "FAIL <i>worst</i>"});
  r.checks.push_back({"<b>&x", "body.z[m]", "rms-rel", 1e-8, 1e-6, true, ""});
  r.checks.push_back({"V2-quick", "car1.body.z[m]", "rms-rel", 1e-8, 1e-6, true, ""});
  r.runs = {{"H0-quarter-car", 0.25}, {"<b>&x", 12.5}, {"V2-quick", 3.0}, {"no-checks", 1.0}};
  r.figures.push_back({"a model figure", "out/track/t.png", "out/track/t.svg", "a caption"});
  r.figures.push_back({"an overlay", "out/check/a.png", "out/check/a.svg", "golden vs new", "<b>&x"});
  r.figures.push_back({"lost?", "out/check/b.png", "", "", "a group with no row"});
  r.claims.push_back({"Paper claims", "Fig. 9", {{"larger", "1", "2", false, "<note>"}}});
  r.sections.push_back({"A section", {"a paragraph"}});
  r.tables.push_back({"Convergence", "made so", {"peak"}, {{"1.0"}}});
  r.notes.push_back("a note");
  return r;
}

std::size_t at(const std::string& html, const std::string& what) {
  const auto p = html.find(what);
  EXPECT_NE(p, std::string::npos) << what;
  return p;
}

TEST(ReportPage, SummarisesEachGroupFailingFirstInTheAuditsOrder) {
  const auto s = case_summaries(sample());
  ASSERT_EQ(s.size(), 4u);
  EXPECT_EQ(s[0].group, "<b>&x");
  EXPECT_EQ(s[0].checks, 2u);
  EXPECT_EQ(s[0].failed, 1u);
  EXPECT_DOUBLE_EQ(s[0].wall_s, 12.5);
  EXPECT_EQ(s[1].group, "H0-quarter-car");
  EXPECT_EQ(s[2].group, "V2-quick");
  EXPECT_EQ(s[3].group, "no-checks");  // a run without check rows still has its row
  EXPECT_EQ(s[3].checks, 0u);
  Report no_run;
  no_run.checks.push_back({"track receptance", "peak", "relative offset", 0.01, 0.1, true, ""});
  EXPECT_LT(case_summaries(no_run).at(0).wall_s, 0.0);  // shown as "—"
}

TEST(ReportPage, LeadsWithTheSummaryThenFiguresClaimsTablesThenCheckRows) {
  const std::string h = report_html(sample(), "out");
  const auto summary = at(h, "<h2 id=\"summary\">");
  EXPECT_LT(summary, at(h, "<h2 id=\"figures\">"));
  EXPECT_LT(at(h, "<h2 id=\"figures\">"), at(h, "<h2 id=\"claims-0\">"));
  EXPECT_LT(at(h, "<h2 id=\"claims-0\">"), at(h, "<h2 id=\"section-0\">"));
  EXPECT_LT(at(h, "<h2 id=\"section-0\">"), at(h, "<h2 id=\"table-0\">"));
  EXPECT_LT(at(h, "<h2 id=\"table-0\">"), at(h, "<h2 id=\"checks\">"));
  EXPECT_LT(at(h, "<h2 id=\"checks\">"), at(h, "<h2 id=\"notes\">"));
  EXPECT_THAT(h, HasSubstr("4 checks, 3 passed, 1 failed"));
  EXPECT_THAT(h, HasSubstr("4 cases and check groups, 1 failing (listed first); the cases ran for "
                           "16.75 s in all."));
  // The failing case is the summary's first row, with its run time, linked to its block.
  EXPECT_THAT(h, HasSubstr("<tr class=\"failing\"><td><a href=\"#checks-0\">&lt;b&gt;&amp;x</a></td>"
                           "<td class=\"num\">2</td><td class=\"num\">1</td><td class=\"num\">1</td>"
                           "<td class=\"num\">12.50 s</td><td><span class=\"fail\">FAIL</span>"));
  EXPECT_LT(at(h, "&lt;b&gt;&amp;x</a>"), at(h, "H0-quarter-car</a>"));
  EXPECT_THAT(h, HasSubstr("<a href=\"#checks-3\">no-checks</a></td><td class=\"num\">0</td>"));
}

TEST(ReportPage, FoldsTheCheckRowsPerCaseOpenWhenTheCaseFailed) {
  const std::string h = report_html(sample(), "out");
  EXPECT_THAT(h, HasSubstr("<details id=\"checks-0\" open>\n<summary>&lt;b&gt;&amp;x: 2 checks, 1 "
                           "failed <span class=\"fail\">FAIL</span></summary>"));
  EXPECT_THAT(h, HasSubstr("<details id=\"checks-1\">\n<summary>H0-quarter-car: 1 check,"));
  // Every row is kept, with its message escaped, inside its case's block.
  const auto block = at(h, "<details id=\"checks-0\"");
  const auto row = at(h, "<td>wheel.z[m]</td><td>rms-rel</td><td class=\"num\">0.01</td>");
  EXPECT_LT(block, row);
  EXPECT_LT(row, at(h, "<details id=\"checks-1\""));
  EXPECT_THAT(h, HasSubstr("FAIL &lt;i&gt;worst&lt;/i&gt;"));
  EXPECT_THAT(h, HasSubstr("&lt;note&gt;"));
  EXPECT_THAT(h, Not(HasSubstr("<b>&x")));
}

// A case's overlays are drawn in its block, after its rows; the model figures, and a figure whose
// group has no summary row, under "Figures".
TEST(ReportPage, DrawsACasesFiguresInItsBlockAndTheOthersUnderFigures) {
  const std::string h = report_html(sample(), "out");
  const auto overlay = at(h, "<img src=\"check/a.png\" alt=\"an overlay\">");
  EXPECT_LT(at(h, "<td>wheel.z[m]</td>"), overlay);
  EXPECT_LT(overlay, at(h, "<details id=\"checks-1\""));
  const auto figures = at(h, "<h2 id=\"figures\">");
  EXPECT_LT(figures, at(h, "<img src=\"track/t.png\""));
  EXPECT_LT(at(h, "<img src=\"check/b.png\""), at(h, "<h2 id=\"claims-0\">"));
  EXPECT_THAT(h, HasSubstr("<a href=\"track/t.svg\">svg</a>"));
}

TEST(ReportPage, APageWithoutChecksHasNoSummary) {
  Report r = sample();
  r.checks.clear();
  r.runs.clear();
  const std::string h = report_html(r, "out");
  EXPECT_THAT(h, Not(HasSubstr("id=\"summary\"")));
  EXPECT_THAT(h, Not(HasSubstr("<details")));
  EXPECT_LT(at(h, "<h2 id=\"figures\">"), at(h, "<h2 id=\"claims-0\">"));
}

}  // namespace ttdyn::test::report_layout
