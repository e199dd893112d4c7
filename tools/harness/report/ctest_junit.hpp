#pragma once
// Reads the JUnit XML that `ctest --output-junit FILE` writes, so the quick audit's report lists the
// unit and analytic checks (closed-form sub-checks of docs/model.md §10) beside the golden-case checks.
#include <string>
#include <vector>

#include "tools/harness/report/html_report.hpp"

namespace ttdyn::harness::report {

struct CtestResult {
  std::string name;
  bool passed = false;
  bool skipped = false;
  double time_s = 0.0;
  std::string message;  // failure message, if any
};

// Throws InputError when the file cannot be read or holds no <testcase>.
std::vector<CtestResult> read_ctest_junit(const std::string& path);

// One check row per test (group = `group`, norm "ctest", value = seconds).
void add_ctest_results(Report& r, const std::vector<CtestResult>& results, const std::string& group);

}  // namespace ttdyn::harness::report
