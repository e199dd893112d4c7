// The paper's equations and the code that implements them stay findable (docs/model.md §15):
// every equation of the paper has one row in the table of docs/model.md §15; each row names a file
// that exists, a function declared in it whose doc comment carries the grep-able tag
// `[Ling Eq. N]`, and a test file and test that exist; and every tag written in the code names one
// of the paper's equations, one per tag (a range is written out: `[Ling Eq. 1] [Ling Eq. 2]`).
// It reads the repository's own sources (TTDYN_SOURCE_DIR): it compares the documentation with
// the code, not the model with itself.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <utility>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;

// The paper numbers its equations (1) to (21), all in its §2 (docs/model.md §15 lists them).
constexpr int kPaperEquations = 21;
// Code lines after a tag's comment block in which the function's name must appear: a declaration
// may be preceded by `template <...>` or split over a return type line.
constexpr int kDeclarationLines = 3;

const fs::path kRoot = TTDYN_SOURCE_DIR;

std::string read_text(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::vector<std::string> split_lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

std::string trim(std::string s) {
  const auto b = s.find_first_not_of(" \t`");
  if (b == std::string::npos) return "";
  const auto e = s.find_last_not_of(" \t`\r");
  return s.substr(b, e - b + 1);
}

struct Row {
  int equation = 0;
  std::string implementation;  // "path:Function" or "not implemented ..."
  std::string test;            // "path:Suite.Name"
  std::string note;
  int line = 0;                // in docs/model.md
};

// The rows of the table in docs/model.md §15 (from its heading to the next "## ").
std::vector<Row> equation_rows() {
  const std::vector<std::string> lines = split_lines(read_text(kRoot / "docs/model.md"));
  std::vector<Row> rows;
  bool inside = false;
  const std::regex row_start(R"(^\|\s*([0-9]+)\s*\|)");
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const std::string& l = lines[i];
    if (l.rfind("## ", 0) == 0) inside = l.rfind("## §15 ", 0) == 0;
    std::smatch m;
    if (!inside || !std::regex_search(l, m, row_start)) continue;
    std::vector<std::string> cells;
    std::stringstream ss(l);
    for (std::string c; std::getline(ss, c, '|');) cells.push_back(trim(c));
    // cells[0] is the empty text before the first '|'.
    Row r;
    r.equation = std::stoi(m[1]);
    r.implementation = cells.size() > 3 ? cells[3] : "";
    r.test = cells.size() > 4 ? cells[4] : "";
    r.note = cells.size() > 5 ? cells[5] : "";
    r.line = static_cast<int>(i) + 1;
    rows.push_back(r);
  }
  return rows;
}

bool is_comment(const std::string& line) {
  const std::string t = trim(line);
  return t.rfind("//", 0) == 0 || t.rfind("/*", 0) == 0 || t.rfind("*", 0) == 0;
}

// Index of the first line (0-based) and one past the last line of the body of class or struct
// `owner` in `lines`: from its "class owner" line to the next line that starts with "};".
std::pair<std::size_t, std::size_t> class_body(const std::vector<std::string>& lines,
                                               const std::string& owner) {
  const std::regex head("(class|struct) " + owner + R"(\b[^;]*$)");
  for (std::size_t i = 0; i < lines.size(); ++i) {
    if (!std::regex_search(lines[i], head)) continue;
    for (std::size_t j = i + 1; j < lines.size(); ++j)
      if (lines[j].rfind("};", 0) == 0) return {i, j + 1};
  }
  return {0, 0};
}

// True when `tag` sits in the comment block directly above a declaration of `function` in `lines`
// (or on the declaration line itself) and, for `Owner::function`, that declaration is inside the
// body of class Owner or spelled `Owner::function(` (an out-of-class definition).
bool tag_on_function(const std::vector<std::string>& lines, const std::string& tag,
                     const std::string& owner, const std::string& function) {
  const std::regex name("(^|[^A-Za-z0-9_~])" + function + R"(\s*\()");
  const auto body = owner.empty() ? std::pair<std::size_t, std::size_t>{0, lines.size()}
                                  : class_body(lines, owner);
  auto declares = [&](std::size_t k) {
    if (!std::regex_search(lines[k], name)) return false;
    if (owner.empty() || (k >= body.first && k < body.second)) return true;
    return lines[k].find(owner + "::" + function) != std::string::npos;
  };
  for (std::size_t i = 0; i < lines.size(); ++i) {
    if (lines[i].find(tag) == std::string::npos) continue;
    if (!is_comment(lines[i])) {
      if (declares(i)) return true;
      continue;
    }
    std::size_t j = i + 1;
    while (j < lines.size() && is_comment(lines[j])) ++j;
    for (int k = 0; k < kDeclarationLines && j + k < lines.size(); ++k)
      if (declares(j + k)) return true;
  }
  return false;
}

TEST(EquationTable, EveryPaperEquationHasExactlyOneRow) {
  std::map<int, int> count;
  for (const Row& r : equation_rows()) {
    EXPECT_TRUE(r.equation >= 1 && r.equation <= kPaperEquations)
        << "docs/model.md:" << r.line << ": the paper has no Eq. " << r.equation;
    ++count[r.equation];
  }
  for (int n = 1; n <= kPaperEquations; ++n)
    EXPECT_EQ(count[n], 1) << "docs/model.md §15 needs exactly one row for [Ling Eq. " << n << "]";
}

TEST(EquationTable, EveryRowNamesAFunctionThatCarriesTheTag) {
  for (const Row& r : equation_rows()) {
    const std::string where = "docs/model.md:" + std::to_string(r.line) + ": Eq. " +
                              std::to_string(r.equation) + ": ";
    if (r.implementation.rfind("not implemented", 0) == 0) {
      EXPECT_FALSE(r.note.empty()) << where << "an equation that is not implemented needs a reason";
      continue;
    }
    const auto colon = r.implementation.find(':');
    if (colon == std::string::npos) {
      ADD_FAILURE() << where << "expected `path:function`, got '" << r.implementation << "'";
      continue;
    }
    const fs::path file = kRoot / r.implementation.substr(0, colon);
    const std::string qualified = r.implementation.substr(colon + 1);
    if (!fs::is_regular_file(file)) {
      ADD_FAILURE() << where << file << " does not exist";
      continue;
    }
    const std::string text = read_text(file);
    const auto scope = qualified.rfind("::");
    const bool member = scope != std::string::npos;
    const std::string function = member ? qualified.substr(scope + 2) : qualified;
    const std::string owner = member ? qualified.substr(0, scope) : "";
    if (member) {
      EXPECT_TRUE(std::regex_search(text, std::regex("(class|struct) " + owner + R"(\b)")))
          << where << "no class " << owner << " in " << file;
    }
    const std::regex call("(^|[^A-Za-z0-9_~])" + function + R"(\s*\()");
    EXPECT_TRUE(std::regex_search(text, call)) << where << "no function " << function << " in "
                                               << file;
    const std::string tag = "[Ling Eq. " + std::to_string(r.equation) + "]";
    EXPECT_TRUE(tag_on_function(split_lines(text), tag, owner, function))
        << where << "the doc comment of " << qualified << " in " << file << " lacks " << tag;
  }
}

TEST(EquationTable, EveryTestNamedInTheTableExists) {
  for (const Row& r : equation_rows()) {
    const std::string where = "docs/model.md:" + std::to_string(r.line) + ": Eq. " +
                              std::to_string(r.equation) + ": ";
    if (r.implementation.rfind("not implemented", 0) == 0) continue;
    const auto colon = r.test.find(':');
    const fs::path file = kRoot / r.test.substr(0, colon);
    if (!fs::is_regular_file(file)) {
      ADD_FAILURE() << where << "test file " << file << " does not exist";
      continue;
    }
    if (colon == std::string::npos) continue;
    const std::string name = r.test.substr(colon + 1);
    const auto dot = name.find('.');
    if (dot == std::string::npos) {
      ADD_FAILURE() << where << "expected `path:Suite.Name`, got '" << r.test << "'";
      continue;
    }
    const std::regex test_macro(R"(TEST(_F|_P)?\(\s*)" + name.substr(0, dot) + R"(\s*,\s*)" +
                                name.substr(dot + 1) + R"(\s*\))");
    EXPECT_TRUE(std::regex_search(read_text(file), test_macro))
        << where << "no test " << name << " in " << file;
  }
}

TEST(EquationTags, EveryTagInTheCodeNamesOnePaperEquation) {
  const std::regex any_tag(R"(\[Ling Eqs?\.[^\]]*\])");
  const std::regex one_equation(R"(\[Ling Eq\. ([0-9]+)\])");
  int tags = 0;
  for (const char* folder : {"model", "tools", "reference"}) {
    for (const auto& e : fs::recursive_directory_iterator(kRoot / folder)) {
      const std::string ext = e.path().extension().string();
      if (!e.is_regular_file() || (ext != ".hpp" && ext != ".cpp")) continue;
      const std::vector<std::string> lines = split_lines(read_text(e.path()));
      for (std::size_t i = 0; i < lines.size(); ++i) {
        for (std::sregex_iterator it(lines[i].begin(), lines[i].end(), any_tag), end; it != end;
             ++it) {
          const std::string tag = it->str();
          const std::string where =
              fs::relative(e.path(), kRoot).string() + ":" + std::to_string(i + 1) + ": " + tag;
          std::smatch m;
          if (!std::regex_match(tag, m, one_equation)) {
            ADD_FAILURE() << where << ": write one tag per equation, `[Ling Eq. N]`";
            continue;
          }
          const int n = std::stoi(m[1]);
          EXPECT_TRUE(n >= 1 && n <= kPaperEquations) << where << ": the paper has no Eq. " << n;
          ++tags;
        }
      }
    }
  }
  EXPECT_GE(tags, kPaperEquations) << "fewer tags in the code than equations in the paper";
}

}  // namespace
