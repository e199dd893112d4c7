// No function in the model (model/) or the harness library (tools/harness/) is longer than 80
// lines, so that each reads as one step with a name (docs/model.md §1, "Reading the code"). A longer
// function is split into named steps; an exception is listed in kExceptions with its reason.
// The length of a function is the number of lines from the line of its body's opening brace to the
// line of its closing brace. Function bodies are found by a brace scan of the source with comments,
// string and character literals and preprocessor lines removed: a brace opened at namespace or
// class scope whose preceding text ends in a parameter list (optionally followed by qualifiers, a
// trailing return type or a constructor's initialiser list) opens a function; lambdas inside a
// function count toward it.
#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

namespace ttdyn::test::function_length {

namespace fs = std::filesystem;

constexpr int kMaxLines = 80;
// Functions allowed to be longer, as {"path:name", "reason"}: none today.
const std::vector<std::pair<std::string, std::string>> kExceptions = {};

struct Function {
  std::string name;
  int first_line = 0, lines = 0;
};

std::string read_text(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// The source with comments, literals and preprocessor lines blanked; newlines are kept so that
// line numbers stay those of the file.
std::string code_only(const std::string& src) {
  std::string out;
  out.reserve(src.size());
  bool line_start = true;
  for (std::size_t i = 0; i < src.size();) {
    const char ch = src[i];
    auto skip_to = [&](std::size_t end) {  // blanks [i, end), keeping newlines
      for (; i < end && i < src.size(); ++i) out += src[i] == '\n' ? '\n' : ' ';
    };
    if (line_start && ch == '#') {  // a directive, with its continuation lines
      std::size_t e = i;
      while (e < src.size() && !(src[e] == '\n' && src[e - 1] != '\\')) ++e;
      skip_to(e);
      continue;
    }
    if (ch == '/' && i + 1 < src.size() && src[i + 1] == '/') {
      skip_to(src.find('\n', i) == std::string::npos ? src.size() : src.find('\n', i));
      continue;
    }
    if (ch == '/' && i + 1 < src.size() && src[i + 1] == '*') {
      const std::size_t e = src.find("*/", i + 2);
      skip_to(e == std::string::npos ? src.size() : e + 2);
      continue;
    }
    if (ch == 'R' && i + 1 < src.size() && src[i + 1] == '"') {  // raw string R"delim( … )delim"
      const std::size_t open = src.find('(', i);
      std::string close(1, ')');  // appended piece by piece (GCC 12 warns on "…" + string)
      close.append(src, i + 2, open - i - 2);
      close += '"';
      const std::size_t e = src.find(close, open);
      skip_to(e == std::string::npos ? src.size() : e + close.size());
      continue;
    }
    if (ch == '"' || (ch == '\'' && !(i > 0 && std::isxdigit(static_cast<unsigned char>(src[i - 1]))))) {
      std::size_t e = i + 1;  // (a ' after a hex digit is a digit separator, as in 1'000)
      while (e < src.size() && src[e] != ch && src[e] != '\n') e += src[e] == '\\' ? 2 : 1;
      skip_to(e + 1);
      continue;
    }
    if (ch == '\n') line_start = true;
    else if (!std::isspace(static_cast<unsigned char>(ch))) line_start = false;
    out += ch;
    ++i;
  }
  return out;
}

// The functions of one source text, with their lengths.
std::vector<Function> functions_of(const std::string& source) {
  const std::string code = code_only(source);
  static const std::regex function_head(
      R"(([A-Za-z_~][\w:~<>]*(?:operator\s*\S+)?)\s*\([^;]*\)\s*(?:const|noexcept(?:\([^)]*\))?|override|final|mutable|&|&&|\s)*(?:->[^;{}]*)?(?:\s*:[^;]*[)}])?\s*$)");
  // A constructor's initialiser list in progress: its member braces `w_{v}` belong to the head.
  static const std::regex init_list_head(R"(\)\s*(?:noexcept\s*)?:[^;{}]*[\w>]\s*$)");
  static const std::regex container_head(R"((^|\s)(namespace|class|struct|union|enum)\b|extern\s*$)");
  static const std::regex control_head(R"(\b(if|for|while|switch|catch)\s*\([^;]*\)\s*$|\b(do|else|try)\s*$)");
  enum class Scope { container, function, block, initialiser };
  struct Open {
    Scope scope;
    int line;
    std::string name;
  };
  std::vector<Open> stack;
  std::vector<Function> out;
  std::string head;  // the text since the last ';', '{' or '}'
  int line = 1;
  for (const char ch : code) {
    if (ch == '\n') ++line;
    if (ch == '{') {
      const bool at_container = stack.empty() || stack.back().scope == Scope::container;
      std::smatch m;
      Open o{Scope::block, line, ""};
      if (!at_container) {
        o.scope = Scope::block;
      } else if (std::regex_search(head, init_list_head)) {
        stack.push_back({Scope::initialiser, line, ""});
        head += ch;
        continue;
      } else if (std::regex_search(head, container_head) && head.find('(') == std::string::npos) {
        o.scope = Scope::container;
      } else if (!std::regex_search(head, control_head) && std::regex_search(head, m, function_head)) {
        o.scope = Scope::function;
        o.name = m[1];
      }
      stack.push_back(o);
      head.clear();
    } else if (ch == '}') {
      if (!stack.empty()) {
        const Open o = stack.back();
        stack.pop_back();
        if (o.scope == Scope::function) out.push_back({o.name, o.line, line - o.line + 1});
        if (o.scope == Scope::initialiser) {
          head += ch;
          continue;
        }
      }
      head.clear();
    } else if (ch == ';') {
      head.clear();
    } else {
      head += ch == '\n' ? ' ' : ch;
    }
  }
  return out;
}

std::vector<fs::path> sources_under(const fs::path& root) {
  std::vector<fs::path> files;
  for (const auto& e : fs::recursive_directory_iterator(root))
    if (e.is_regular_file() && (e.path().extension() == ".cpp" || e.path().extension() == ".hpp"))
      files.push_back(e.path());
  std::sort(files.begin(), files.end());
  return files;
}

// The scan itself, on text whose answer is known: it must find long functions, or the test below
// could never fail.
TEST(FunctionLength, ScanFindsFunctionsAndTheirLengths) {
  const std::string src =
      "#include <x>\n"                                       // 1
      "namespace a {\n"                                      // 2
      "struct S { int f() const { return 1; } };\n"          // 3: f, 1 line
      "// void g() {\n"                                      // 4: a comment, not a function
      "int S2::h(int x) noexcept\n"                          // 5
      "{\n"                                                  // 6: h opens
      "  if (x) { x = 2; }\n"                                // 7
      "  auto l = [](int y) { return \"}\"; };\n"            // 8: a lambda and a brace in a string
      "  return x;\n"                                        // 9
      "}\n"                                                  // 10: h closes, 5 lines
      "C::C(int v) : v_(v), w_{v} {\n"                       // 11: a constructor
      "}\n"                                                  // 12
      "}  // namespace a\n";
  const auto f = functions_of(src);
  ASSERT_GE(f.size(), 3u);
  EXPECT_EQ(f[0].name, "f");
  EXPECT_EQ(f[0].lines, 1);
  EXPECT_EQ(f[1].name, "S2::h");
  EXPECT_EQ(f[1].first_line, 6);
  EXPECT_EQ(f[1].lines, 5);
  EXPECT_EQ(f.back().lines, 2);
}

TEST(FunctionLength, NoFunctionInModelOrHarnessIsLongerThan80Lines) {
  const fs::path root = TTDYN_SOURCE_DIR;
  std::vector<std::string> too_long;
  std::size_t scanned = 0;
  for (const char* folder : {"model", "tools/harness"}) {
    for (const auto& file : sources_under(root / folder)) {
      const std::string rel = fs::relative(file, root).generic_string();
      for (const auto& f : functions_of(read_text(file))) {
        ++scanned;
        if (f.lines <= kMaxLines) continue;
        const std::string id = rel + ":" + f.name;
        bool excepted = false;
        for (const auto& e : kExceptions) excepted = excepted || e.first == id;
        if (!excepted)
          too_long.push_back(id + " (line " + std::to_string(f.first_line) + "): " +
                             std::to_string(f.lines) + " lines");
      }
    }
  }
  EXPECT_GT(scanned, 500u) << "the scan found too few functions to be reading the sources";
  std::string list;
  for (const auto& t : too_long) list += "\n  " + t;
  EXPECT_TRUE(too_long.empty()) << "functions longer than " << kMaxLines
                                << " lines: split them into named steps, or list one in kExceptions "
                                   "with its reason:"
                                << list;
}

}  // namespace ttdyn::test::function_length
