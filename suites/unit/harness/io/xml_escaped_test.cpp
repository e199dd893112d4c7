// XML text for the JUnit files (issue 14 "JUnit for CI servers"): xml_escaped
// (tools/harness/io/text_quoting.hpp) against the XML 1.0 rules — the five markup characters as
// entities (§2.4, §4.6), tab/newline/CR as character references (attribute-value normalisation
// would turn them into spaces, §3.3.3), characters outside the "Char" production (§2.2) and bytes
// that are not UTF-8 as U+FFFD — and, as the independent reader, libxml2's xmllint
// (libxml2-utils, tools/setup/install-deps.sh): every escaped string makes a well-formed document
// whose attribute and text read back as the input. Then the `ttdyn check --junit` file built from
// hostile names (report/check_junit.hpp) is read back by xmllint.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "tools/harness/io/text_quoting.hpp"
#include "tools/harness/report/check_junit.hpp"

namespace xml_escaped_test {

namespace fs = std::filesystem;
using namespace ttdyn::harness;

const std::string kFffd = "\xEF\xBF\xBD";  // U+FFFD REPLACEMENT CHARACTER

bool have_xmllint() { return std::system("command -v xmllint >/dev/null 2>&1") == 0; }

fs::path scratch_file(const std::string& name, const std::string& text) {
  const fs::path dir = fs::path(TTDYN_BINARY_DIR) / "xml-escaped";
  fs::create_directories(dir);
  std::ofstream(dir / name, std::ios::binary) << text;
  return dir / name;
}

// stdout of `xmllint <args> <file>`; `ok` is false when xmllint exits nonzero.
std::string xmllint(const std::string& args, const fs::path& file, bool& ok) {
  const std::string cmd = "xmllint " + args + " " + shell_quoted(file.string()) + " 2>&1";
  FILE* p = popen(cmd.c_str(), "r");
  std::string out;
  char buf[4096];
  for (std::size_t n; p && (n = std::fread(buf, 1, sizeof buf, p)) > 0;) out.append(buf, n);
  ok = p && pclose(p) == 0;
  return out;
}

// The value of an XPath expression; xmllint ends it with one newline of its own.
std::string read_back(const fs::path& file, const std::string& xpath) {
  bool ok = false;
  std::string out = xmllint("--xpath " + shell_quoted(xpath), file, ok);
  EXPECT_TRUE(ok) << xpath << ": " << out;
  if (!out.empty() && out.back() == '\n') out.pop_back();
  return out;
}

TEST(XmlEscaped, MarkupCharactersBecomeEntities) {
  EXPECT_EQ(xml_escaped("a<b>&\"c'"), "a&lt;b&gt;&amp;&quot;c&apos;");
  EXPECT_EQ(xml_escaped("&amp;"), "&amp;amp;");  // an entity in the input stays text
  EXPECT_EQ(xml_escaped("worst sample 12 at t[s] = 0.5: new - golden <= 1e-3"),
            "worst sample 12 at t[s] = 0.5: new - golden &lt;= 1e-3");
}

TEST(XmlEscaped, WhitespaceControlsBecomeCharacterReferences) {
  EXPECT_EQ(xml_escaped("a\tb\nc\rd"), "a&#9;b&#10;c&#13;d");
}

TEST(XmlEscaped, CharactersXmlCannotHoldBecomeReplacementCharacters) {
  EXPECT_EQ(xml_escaped(std::string("nul\0x", 5)), "nul" + kFffd + "x");
  EXPECT_EQ(xml_escaped("\x01\x1f\x7f"), kFffd + kFffd + kFffd);
  EXPECT_EQ(xml_escaped("\xEF\xBF\xBE|\xEF\xBF\xBF"), kFffd + "|" + kFffd);  // U+FFFE, U+FFFF
  EXPECT_EQ(xml_escaped("bad \xFF byte"), "bad " + kFffd + " byte");
  EXPECT_EQ(xml_escaped("cut \xE2\x80"), "cut " + kFffd + kFffd);  // truncated sequence
  // Well-formed UTF-8 is kept: Δt, ≤, U+FFFD itself, a 4-byte character.
  EXPECT_EQ(xml_escaped("\xCE\x94t \xE2\x89\xA4 \xEF\xBF\xBD \xF0\x9F\x9A\x84"),
            "\xCE\x94t \xE2\x89\xA4 \xEF\xBF\xBD \xF0\x9F\x9A\x84");
}

// libxml2 as the reader: the escaped string in a double-quoted attribute, a single-quoted one and
// element text reads back as the input (with U+FFFD where XML cannot hold a character).
TEST(XmlEscaped, XmllintReadsEveryStringBack) {
  if (!have_xmllint()) GTEST_SKIP() << "xmllint not found (libxml2-utils, tools/setup/install-deps.sh)";
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"it's \"quoted\" <tag> & more", "it's \"quoted\" <tag> & more"},
      {"line\nnext\tcol\rret", "line\nnext\tcol\rret"},
      {std::string("nul\0`touch pwned`", 17), "nul" + kFffd + "`touch pwned`"},
      {"]]> <![CDATA[ --> <!--", "]]> <![CDATA[ --> <!--"},
      {"\xCE\x94t bad\xFF", "\xCE\x94t bad" + kFffd},
      {std::string(3000, 'x') + "&lt;", std::string(3000, 'x') + "&lt;"}};
  int k = 0;
  for (const auto& [input, expected] : cases) {
    const std::string e = xml_escaped(input);
    const fs::path f = scratch_file("case" + std::to_string(k++) + ".xml",
                                    "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<r a=\"" + e +
                                        "\" b='" + e + "'>" + e + "</r>\n");
    bool ok = false;
    const std::string lint = xmllint("--noout", f, ok);
    ASSERT_TRUE(ok) << f << ": " << lint;
    EXPECT_EQ(read_back(f, "string(/r/@a)"), expected) << f;
    EXPECT_EQ(read_back(f, "string(/r/@b)"), expected) << f;
    EXPECT_EQ(read_back(f, "string(/r)"), expected) << f;
  }
}

// The check report: a passing and a failing case with markup, quotes and a newline in their names
// and messages make a well-formed file with one <testcase> each and one <failure> per failing
// check, whose message reads back as the check's message.
TEST(CheckJunit, XmllintReadsTheTestCasesAndFailuresBack) {
  if (!have_xmllint()) GTEST_SKIP() << "xmllint not found (libxml2-utils, tools/setup/install-deps.sh)";
  golden::CaseCheck pass, fail;
  pass.case_id = "H0-quarter-car";
  pass.wall_s = 0.25;
  golden::CheckResult ok_check;
  ok_check.pass = true;
  pass.comparison.checks.push_back(ok_check);
  fail.case_id = "V1v<\"&'>@x";
  fail.wall_s = 1.5;
  golden::CheckResult bad;
  bad.case_id = fail.case_id;
  bad.channel = "car1.ws1.L.P";
  bad.unit = "N";
  bad.norm = "max_rel";
  bad.value = 0.012;
  bad.tolerance = 0.001;
  bad.worst_index = 42;
  bad.abscissa_name = "t[s]";
  bad.abscissa = 0.084;
  bad.golden_value = 70000.0;
  bad.new_value = 70840.0;
  bad.message = "FAIL V1v<\"&'>@x: channel car1.ws1.L.P[N]: max_rel = 0.012 > tolerance 0.001;\n"
                " worst sample 42 at t[s] = 0.084: golden = 70000, new = 70840";
  fail.comparison.checks = {ok_check, bad, bad};
  const fs::path f = scratch_file("check.xml", report::check_junit_xml({pass, fail}));
  bool ok = false;
  const std::string lint = xmllint("--noout", f, ok);
  ASSERT_TRUE(ok) << lint;
  EXPECT_EQ(read_back(f, "count(//testsuite/testcase)"), "2");
  EXPECT_EQ(read_back(f, "string(/testsuites/@failures)"), "1");
  EXPECT_EQ(read_back(f, "string(//testcase[2]/@name)"), fail.case_id);
  EXPECT_EQ(read_back(f, "count(//testcase[1]/failure)"), "0");
  EXPECT_EQ(read_back(f, "count(//testcase[2]/failure)"), "2");
  EXPECT_EQ(read_back(f, "string(//testcase[2]/failure[1]/@message)"), bad.message);
  const std::string details = read_back(f, "string(//testcase[2]/failure[1])");
  EXPECT_NE(details.find("worst sample: 42\nt[s]: 0.084\ngolden: 70000\nnew: 70840\n"),
            std::string::npos)
      << details;
}

}  // namespace xml_escaped_test
