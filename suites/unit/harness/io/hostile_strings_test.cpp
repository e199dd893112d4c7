// Hostile strings (issue 18): what a case or golden file from a pull request can put into an
// identifier, a title or a channel name must never run a command, break out of a quoted string or
// leave its folder. The references are the targets' own rules: POSIX sh (single quotes expand
// nothing; checked by running /bin/sh), gnuplot (no substitution inside single quotes, '' for a
// quote; checked by running gnuplot on a figure), HTML (the five markup characters as entities).
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "tools/harness/golden/golden_folder.hpp"
#include "tools/harness/input_error.hpp"
#include "tools/harness/io/contained_path.hpp"
#include "tools/harness/io/identifier.hpp"
#include "tools/harness/io/text_quoting.hpp"
#include "tools/harness/report/figure.hpp"

namespace hostile_strings_test {

namespace fs = std::filesystem;
using namespace ttdyn::harness;

// Each names one way a string can escape its context.
std::vector<std::string> hostile_strings() {
  return {"it's",
          "\"double\" quotes",
          "`touch pwned`",
          "$(touch pwned)",
          "${HOME}",
          "@macro",
          "back\\slash\\",
          "line\nsystem 'touch pwned'",
          "carriage\rreturn",
          std::string("nul\0byte", 8),
          "../../../escaped",
          "/etc/passwd",
          "<script>alert(1)</script>&amp;",
          std::string(5000, 'x') + "`touch pwned`"};
}

// A fresh, empty folder for one test.
fs::path hostile_scratch(const std::string& name) {
  const fs::path p = fs::path(TTDYN_BINARY_DIR) / "hostile-strings" / name;
  fs::remove_all(p);
  fs::create_directories(p);
  return p;
}

std::string hostile_read_text(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

TEST(Identifier, AcceptsTheProjectsOwnIds) {
  for (const char* id : {"H0-quarter-car", "V1v-quick", "TTM-V1v-quick", "V2-quick", "equivalent",
                         "dt-half", "modes-2000", "versine-equivalent", "a.b_c+d"})
    EXPECT_TRUE(is_safe_identifier(id)) << id;
  for (const char* ch : {"car1.ws1.L.Q", "rail.L.z@ws1", "t", "car1.body.floor1.ay"})
    EXPECT_TRUE(is_safe_channel_name(ch)) << ch;
  EXPECT_TRUE(is_safe_path_component("V1v-quick@equivalent"));
}

TEST(Identifier, RefusesEveryHostileString) {
  for (const auto& s : hostile_strings()) {
    EXPECT_FALSE(is_safe_identifier(s)) << printable(s);
    EXPECT_FALSE(is_safe_channel_name(s)) << printable(s);
    EXPECT_FALSE(is_safe_path_component(s)) << printable(s);
  }
  for (const char* s : {"", ".", "..", ".hidden", "-flag", "a..b", "a/b", "a b", "@x", "a@b"})
    EXPECT_FALSE(is_safe_identifier(s)) << s;
  EXPECT_FALSE(is_safe_identifier(std::string(max_identifier_length + 1, 'a')));
  EXPECT_TRUE(is_safe_identifier(std::string(max_identifier_length, 'a')));
}

TEST(Identifier, ErrorNamesWhereAndTheRuleAndStaysPrintable) {
  try {
    require_safe_identifier(std::string("H0\n`x`\0y", 8), "case id", "c.toml:3: case.id");
    FAIL() << "accepted a hostile id";
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("c.toml:3: case.id: case id 'H0\\x0a`x`\\x00y' is not allowed"),
              std::string::npos) << m;
    for (char c : m) EXPECT_FALSE(static_cast<unsigned char>(c) < 0x20) << "control char in message";
  }
  EXPECT_LE(printable(std::string(10000, 'a')).size(), 120u);
}

TEST(ContainedPath, IsADirectChildOfTheRootOrRefused) {
  EXPECT_EQ(contained_path("/x/golden", "V1v-quick@equivalent", "case id"),
            "/x/golden/V1v-quick@equivalent");
  EXPECT_EQ(contained_path("golden/", "H0", "case id"), "golden/H0");
  for (const auto& s : hostile_strings())
    EXPECT_THROW(contained_path("/x/golden", s, "case id"), InputError) << printable(s);
}

// The shell's own reading of the quoted word must be the original string, and nothing runs.
TEST(ShellQuoted, ShReadsBackTheSameBytesAndRunsNothing) {
  const fs::path dir = hostile_scratch("shell");
  for (const auto& s : hostile_strings()) {
    if (s.find('\0') != std::string::npos) {
      EXPECT_THROW(shell_quoted(s), std::invalid_argument);
      continue;
    }
    const fs::path out = dir / "echo.out";
    const std::string cmd = "cd " + shell_quoted(dir.string()) + " && printf '%s' " +
                            shell_quoted(s) + " > " + shell_quoted(out.string());
    ASSERT_EQ(std::system(cmd.c_str()), 0) << printable(s);
    EXPECT_EQ(hostile_read_text(out), s) << printable(s);
    EXPECT_FALSE(fs::exists(dir / "pwned")) << printable(s);
  }
}

TEST(GnuplotQuoted, SingleQuotedWithQuotesDoubledAndNoControlCharacters) {
  EXPECT_EQ(gnuplot_quoted("it's"), "'it''s'");
  EXPECT_EQ(gnuplot_quoted("`date`"), "'`date`'");
  EXPECT_EQ(gnuplot_quoted("a\nb\rc"), "'a b c'");
  for (const auto& s : hostile_strings()) {
    const std::string q = gnuplot_quoted(s);
    ASSERT_GE(q.size(), 2u);
    EXPECT_EQ(q.front(), '\'');
    EXPECT_EQ(q.back(), '\'');
    // Inside, every quote is doubled: the literal cannot end early.
    const std::string inner = q.substr(1, q.size() - 2);
    for (std::size_t i = 0; i < inner.size(); ++i)
      if (inner[i] == '\'') {
        ASSERT_LT(i + 1, inner.size()) << printable(s);
        EXPECT_EQ(inner[i + 1], '\'') << printable(s);
        ++i;
      }
    for (char c : q) EXPECT_FALSE(static_cast<unsigned char>(c) < 0x20) << printable(s);
  }
}

// End to end through gnuplot: a figure whose title, axis labels and series titles are hostile is
// drawn, and no command in them runs (the file `pwned` would appear in the figure's folder, which
// is gnuplot's working directory, or in the test's).
TEST(GnuplotQuoted, HostileTitlesDrawAFigureAndRunNothing) {
  const fs::path dir = hostile_scratch("figure");
  const auto strings = hostile_strings();
  Figure fig;
  fig.name = "hostile";
  fig.title = "`touch pwned` $(touch pwned) @x it's \"q\"";
  fig.xlabel = "line\nsystem 'touch pwned'";
  fig.ylabel = std::string("nul\0`touch pwned`", 17);
  for (const auto& s : strings) fig.series.push_back({s, {0.0, 1.0}, {0.0, 1.0}, "lines"});
  FigureFiles files;
  try {
    files = write_figure(fig, dir.string());
  } catch (const std::runtime_error& e) {
    if (std::string(e.what()).find("gnuplot not found") != std::string::npos)
      GTEST_SKIP() << e.what();
    FAIL() << e.what();
  }
  EXPECT_GT(fs::file_size(files.png), 0u);
  EXPECT_FALSE(fs::exists(dir / "pwned"));
  EXPECT_FALSE(fs::exists(fs::current_path() / "pwned"));
  // The data file's comments stay comments: as many data lines as points.
  std::ifstream dat(files.dat);
  std::size_t data_lines = 0;
  for (std::string line; std::getline(dat, line);)
    if (!line.empty() && line[0] != '#') ++data_lines;
  EXPECT_EQ(data_lines, 2 * strings.size());
}

TEST(HtmlEscaped, MarkupCharactersBecomeEntities) {
  EXPECT_EQ(html_escaped("<a href=\"x\" title='y'>&</a>"),
            "&lt;a href=&quot;x&quot; title=&#39;y&#39;&gt;&amp;&lt;/a&gt;");
  for (const auto& s : hostile_strings()) {
    const std::string h = html_escaped(s);
    EXPECT_EQ(h.find_first_of("<>\"'"), std::string::npos) << printable(s);
    EXPECT_EQ(h.find('\0'), std::string::npos) << printable(s);
  }
}

TEST(SingleLine, ControlCharactersBecomeSpaces) {
  EXPECT_EQ(single_line(std::string("a\nb\0c\rd", 7)), "a b c d");
}

// A golden folder is a file a pull request can change too: a channel name in its series header or
// its manifest names overlay and diff files, so it is held to the channel alphabet on reading.
TEST(GoldenChannelNames, HostileNamesInAGoldenFolderAreRefused) {
  const fs::path src = fs::path(TTDYN_SOURCE_DIR) / "golden" / "H0-quarter-car";
  for (const std::string where : {"series", "manifest"}) {
    const fs::path dir = hostile_scratch("golden-" + where);
    for (const auto& e : fs::directory_iterator(src)) fs::copy_file(e.path(), dir / e.path().filename());
    const fs::path file = dir / (where == "series" ? "series.csv" : "manifest.toml");
    std::string text = hostile_read_text(file);
    // The H0 manifest lists no override: one is written in place of its first comment line.
    const std::string from = where == "series" ? "body.az[" : "# Golden outputs";
    const std::string to = where == "series"
                               ? "body.az`touch pwned`["
                               : "channel = [{name = \"../../x\", norm = \"rms\", tolerance = 1.0, "
                                 "reason = \"r\"}] #";
    const auto at = text.find(from);
    ASSERT_NE(at, std::string::npos);
    text.replace(at, from.size(), to);
    std::ofstream(file, std::ios::binary | std::ios::trunc) << text;
    try {
      (void)golden::read_golden(dir.string());
      FAIL() << "accepted a hostile channel name in " << file;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("channel name"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(file.filename().string()), std::string::npos) << e.what();
    }
  }
}

}  // namespace hostile_strings_test
