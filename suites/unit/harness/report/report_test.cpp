// Report plumbing: write_figure keeps .gp/.dat beside PNG/SVG and the figure can be rebuilt from
// them; the HTML index lists checks, figures (relative paths) and claims tables.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <unistd.h>

#include "tools/harness/report/figure.hpp"
#include "tools/harness/report/html_report.hpp"
#include "tools/harness/report/sensitivity_section.hpp"
#include "suites/support/scratch_folder.hpp"

namespace report_test {

namespace fs = std::filesystem;
using namespace ttdyn::harness;
using ::testing::HasSubstr;

fs::path report_scratch(const std::string& name) { return ttdyn::test::empty_scratch_folder(name); }

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

Figure two_sines() {
  Figure f;
  f.name = "overlay.body_z";
  f.title = "body.z: golden vs new";
  f.xlabel = "t [s]";
  f.ylabel = "body.z [m]";
  FigureSeries a{"golden", {}, {}}, b{"new", {}, {}};
  for (int i = 0; i <= 200; ++i) {
    a.x.push_back(0.005 * i);
    a.y.push_back(std::sin(2 * M_PI * 2 * 0.005 * i));
    b.x.push_back(0.005 * i);
    b.y.push_back(1.01 * std::sin(2 * M_PI * 2 * 0.005 * i));
  }
  f.series = {a, b};
  return f;
}

TEST(Figure, WritesTheFourFilesAndIsRebuildableFromThem) {
  if (!fs::exists("/usr/bin/gnuplot")) GTEST_SKIP() << "/usr/bin/gnuplot is absent";
  const fs::path dir = report_scratch("figure");
  const FigureFiles files = write_figure(two_sines(), dir.string());
  for (const auto& p : {files.gp, files.dat, files.png, files.svg}) {
    ASSERT_TRUE(fs::exists(p)) << p;
    EXPECT_GT(fs::file_size(p), 0u) << p;
  }
  // PNG magic number and an SVG root element: the terminals really produced those formats.
  EXPECT_EQ(slurp(files.png).substr(1, 3), "PNG");
  EXPECT_THAT(slurp(files.svg), HasSubstr("<svg"));
  // .dat holds both series as two index blocks of 201 rows.
  const std::string dat = slurp(files.dat);
  EXPECT_THAT(dat, HasSubstr("# series 1: new"));
  EXPECT_THAT(slurp(files.gp), HasSubstr("'overlay.body_z.dat' index 1"));  // single-quoted: no substitution
  // Rebuild from the kept script alone, as the header promises.
  fs::remove(files.png);
  const std::string cmd = "cd '" + dir.string() + "' && gnuplot overlay.body_z.gp 2>/dev/null";
  ASSERT_EQ(std::system(cmd.c_str()), 0);
  EXPECT_TRUE(fs::exists(files.png));
  EXPECT_FALSE(fs::exists(dir / "overlay.body_z.gnuplot.log"));  // removed on success
}

TEST(Figure, BadInputIsRefusedWithAReason) {
  Figure f = two_sines();
  f.name = "bad name/with slash";
  EXPECT_THROW(write_figure(f, report_scratch("bad").string()), std::runtime_error);
  f = two_sines();
  f.series[0].y.pop_back();
  try {
    write_figure(f, report_scratch("bad2").string());
    ADD_FAILURE() << "accepted a series with mismatched x and y";
  } catch (const std::runtime_error& e) {
    EXPECT_THAT(e.what(), HasSubstr("201 x and 200 y values"));
  }
}

TEST(Figure, MissingGnuplotIsAClearError) {
  // TTDYN_GNUPLOT points the writer at a binary; a non-executable one must be refused by name.
  ::setenv("TTDYN_GNUPLOT", "/nonexistent/gnuplot", 1);
  try {
    write_figure(two_sines(), report_scratch("nognuplot").string());
    ADD_FAILURE() << "no error without gnuplot";
  } catch (const std::runtime_error& e) {
    EXPECT_THAT(e.what(), HasSubstr("gnuplot not found"));
    EXPECT_THAT(e.what(), HasSubstr("gnuplot-nox"));
  }
  ::unsetenv("TTDYN_GNUPLOT");
}

TEST(HtmlReport, ListsChecksFiguresAndClaimsWithRelativePaths) {
  const fs::path out = report_scratch("html");
  report::Report r;
  r.title = "ttdyn quick audit";
  r.header_lines = {"git revision deadbeef"};
  r.checks.push_back({"H0-quarter-car", "body.z[m]", "rms-rel", 2e-7, 1e-6, true, "ok"});
  r.checks.push_back({"H0-quarter-car", "wheel.z[m]", "rms-rel", 1e-2, 1e-6, false,
                      "FAIL H0-quarter-car: channel wheel.z[m]: rms-rel = 0.01 > tolerance 1e-06"});
  r.figures.push_back({"H0 body.z", (out / "check/H0/body.z.png").string(),
                       (out / "check/H0/body.z.svg").string(), "golden vs new"});
  report::ClaimsTable claims;
  claims.title = "Paper claims";
  claims.source = "Ling et al., Fig. 13";
  claims.rows.push_back({"max lateral Sperling VTM at 400 km/h", "2.53", "2.41", false, "<synth>"});
  r.claims.push_back(claims);
  const std::string path = report::write_html_report(r, out.string());
  EXPECT_EQ(path, (out / "index.html").string());
  const std::string html = slurp(path);
  EXPECT_THAT(html, HasSubstr("2 checks, 1 passed, 1 failed"));
  EXPECT_THAT(html, HasSubstr("<td>wheel.z[m]</td><td>rms-rel</td><td class=\"num\">0.01</td>"
                              "<td class=\"num\">1e-06</td><td><span class=\"fail\">FAIL</span>"));
  EXPECT_THAT(html, HasSubstr("<img src=\"check/H0/body.z.png\""));
  EXPECT_THAT(html, HasSubstr("<a href=\"check/H0/body.z.svg\">svg</a>"));
  EXPECT_THAT(html, HasSubstr("<span class=\"fail\">does not hold</span>"));
  EXPECT_THAT(html, HasSubstr("&lt;synth&gt;"));  // escaped
  EXPECT_EQ(r.failures(), 1u);
}

// The sensitivity study's CSV becomes a report table (one row per run and car, a refused run says
// so) and its figure; an empty report folder gives nothing; the HTML escapes the cells.
TEST(HtmlReport, ShowsTheSensitivityStudyWhenItsFolderHoldsOne) {
  const fs::path out = report_scratch("sensitivity");
  EXPECT_TRUE(report::sensitivity_section(out.string()).tables.empty());
  fs::create_directories(out / "sensitivity");
  std::ofstream(out / "sensitivity" / "ride_sensitivity.csv")
      << "# ride sensitivity of V2-quick at revision abc; overrides: track.model=rigid\n"
         "run,key,factor,car,a,b,c,d,e,f,refused\n"
         "\"baseline\",,1,1,1.0e-03,2.0e-03,1.50,1.40,1.0000,1.0000,\n"
         "\"k ×2\",k,2,1,2.0e-03,2.0e-03,1.60,1.40,2.0000,1.0000,\n"
         "\"k ×0.5\",k,0.5,,,,,,,,static equilibrium not found <x>\n";
  const auto r = report::sensitivity_section(out.string());
  ASSERT_EQ(r.tables.size(), 1u);
  const auto& t = r.tables[0];
  ASSERT_EQ(t.rows.size(), 3u);
  EXPECT_EQ(t.rows[1], (std::vector<std::string>{"k ×2", "1", "2.0e-03", "2.0000", "2.0e-03",
                                                 "1.0000", "1.60", "1.40"}));
  EXPECT_THAT(t.rows[2][2], HasSubstr("did not complete: static equilibrium not found"));
  EXPECT_THAT(t.caption, HasSubstr("V2-quick at revision abc; overrides: track.model=rigid"));
  const std::string html = slurp(report::write_html_report(r, out.string()));
  EXPECT_THAT(html, HasSubstr("<td>k ×2</td><td>1</td><td>2.0e-03</td><td>2.0000</td>"));
  EXPECT_THAT(html, HasSubstr("not found &lt;x&gt;"));
}

}  // namespace report_test
