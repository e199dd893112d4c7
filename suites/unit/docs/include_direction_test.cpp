// The model's parts depend on each other one way, as docs/model.md §1 draws them: every
// `#include "model/<part>/…"` in model/ must be an edge of kAllowed below (a new dependency is a
// design decision: add it here and to docs/model.md §1 in the same change). Also: the model
// includes nothing of the harness or the program (tools/), and the closed forms of
// reference/analytic never include the model they check.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <string>
#include <vector>

namespace ttdyn::test::include_direction {

namespace fs = std::filesystem;

// part → the parts it may include (besides itself).
const std::map<std::string, std::set<std::string>> kAllowed = {
    {"kinematics", {}},
    {"parameters", {}},  // the rows that declare a set's keys, ranges and units
    {"line", {}},
    {"metrics", {}},
    {"integrator", {}},
    {"excitation", {}},
    {"parallel", {}},  // the thread count of the parallel loops (default 1)
    // The wheelset's and the rail's motion; its sets' tables.
    {"contact", {"kinematics", "parameters"}},
    // The rail's motion; the modal step's stability limit; its sets' tables.
    {"track", {"kinematics", "integrator", "parameters", "parallel"}},
    // The wheelsets' and the rails' motion; frames of the line; the quarter car's input.
    {"vehicle", {"kinematics", "line", "integrator", "excitation", "parameters"}},
    {"coupling", {"line", "vehicle", "parameters"}},  // connections join cars on the line
    {"system", {"kinematics", "line", "metrics", "integrator", "excitation", "contact", "track",
                "vehicle", "coupling", "parameters", "parallel"}},  // the assembly of them all
};

struct Include {
  fs::path file;
  int line = 0;
  std::string target;  // the quoted path
};

std::vector<Include> includes_under(const fs::path& root, const fs::path& folder) {
  static const std::regex quoted(R"re(^\s*#\s*include\s*"([^"]+)")re");
  std::vector<Include> out;
  for (const auto& e : fs::recursive_directory_iterator(root / folder)) {
    if (!e.is_regular_file()) continue;
    const auto ext = e.path().extension();
    if (ext != ".cpp" && ext != ".hpp") continue;
    std::ifstream in(e.path());
    int n = 0;
    for (std::string text; std::getline(in, text);) {
      ++n;
      std::smatch m;
      if (std::regex_search(text, m, quoted)) out.push_back({fs::relative(e.path(), root), n, m[1]});
    }
  }
  return out;
}

// "model/<part>/…" → part; "" for anything else.
std::string model_part(const std::string& path) {
  static const std::regex part(R"(^model/([a-z_]+)/)");
  std::smatch m;
  return std::regex_search(path, m, part) ? std::string(m[1]) : "";
}

TEST(IncludeDirection, ModelPartsIncludeOnlyWhatTheLayoutAllows) {
  const fs::path root = TTDYN_SOURCE_DIR;
  std::vector<std::string> wrong;
  std::set<std::string> parts_seen;
  // A part is seen by its sources, whether or not they include anything (kinematics/ does not).
  for (const auto& e : fs::recursive_directory_iterator(root / "model")) {
    const auto ext = e.path().extension();
    if (e.is_regular_file() && (ext == ".cpp" || ext == ".hpp"))
      parts_seen.insert(model_part(fs::relative(e.path(), root).generic_string()));
  }
  const auto all = includes_under(root, "model");
  for (const auto& inc : all) {
    const std::string from = model_part(inc.file.generic_string());
    const auto rule = kAllowed.find(from);
    if (rule == kAllowed.end()) {
      wrong.push_back(inc.file.generic_string() + ": part '" + from + "' is not in the layout");
      continue;
    }
    const std::string to = model_part(inc.target);
    const std::string where = inc.file.generic_string() + ":" + std::to_string(inc.line) + " includes " +
                              inc.target;
    if (inc.target.rfind("tools/", 0) == 0)
      wrong.push_back(where + " (the model never includes the harness or the program)");
    else if (!to.empty() && to != from && !rule->second.count(to))
      wrong.push_back(where + " (" + from + " may not depend on " + to + ")");
  }
  EXPECT_GT(all.size(), 100u) << "too few includes found to be reading model/";
  for (const auto& [part, allowed] : kAllowed)
    EXPECT_TRUE(parts_seen.count(part)) << "the layout names a part model/" << part << "/ that has no sources";
  std::string list;
  for (const auto& w : wrong) list += "\n  " + w;
  EXPECT_TRUE(wrong.empty()) << "includes against the layout of docs/model.md §1:" << list;
}

TEST(IncludeDirection, ReferenceClosedFormsNeverIncludeTheModel) {
  const fs::path root = TTDYN_SOURCE_DIR;
  std::vector<std::string> wrong;
  const auto all = includes_under(root, "reference/analytic");
  for (const auto& inc : all)
    if (inc.target.rfind("model/", 0) == 0 || inc.target.rfind("tools/", 0) == 0)
      wrong.push_back(inc.file.generic_string() + ":" + std::to_string(inc.line) + " includes " +
                      inc.target);
  std::string list;
  for (const auto& w : wrong) list += "\n  " + w;
  EXPECT_TRUE(wrong.empty()) << "a reference that includes what it checks proves nothing:" << list;
}

}  // namespace ttdyn::test::include_direction
