#include "tools/harness/report/check_junit.hpp"

#include <fmt/format.h>

#include "tools/harness/io/atomic_file.hpp"
#include "tools/harness/io/text_quoting.hpp"

namespace ttdyn::harness::report {
namespace {

std::string attr(const std::string& name, const std::string& value) {
  return " " + name + "=\"" + xml_escaped(value) + "\"";
}

// The failure's text: the fields of the check, one per line (the message holds them too, in one
// sentence; CI pages show the text below it).
std::string failure_details(const golden::CheckResult& r) {
  std::string s = fmt::format("{}: {}[{}]\nnorm: {}\nvalue: {:.6g}\ntolerance: {:.6g}\n",
                              r.is_metric ? "metric" : "channel", r.channel, r.unit, r.norm,
                              r.value, r.tolerance);
  if (r.worst_index >= 0)
    s += fmt::format("worst sample: {}\n{}: {:.6g}\ngolden: {:.6g}\nnew: {:.6g}\n", r.worst_index,
                     r.abscissa_name, r.abscissa, r.golden_value, r.new_value);
  else if (r.is_metric)
    s += fmt::format("golden: {:.6g}\nnew: {:.6g}\n", r.golden_value, r.new_value);
  return s;
}

std::string testcase_xml(const golden::CaseCheck& c) {
  std::string s = "    <testcase" + attr("classname", "ttdyn.check") + attr("name", c.case_id) +
                  attr("time", fmt::format("{:.3f}", c.wall_s));
  if (c.passed()) return s + "/>\n";
  s += ">\n";
  for (const auto& r : c.comparison.checks) {
    if (r.pass) continue;
    s += "      <failure" + attr("type", r.norm) + attr("message", r.message) + ">" +
         xml_escaped(failure_details(r)) + "</failure>\n";
  }
  return s + "    </testcase>\n";
}

}  // namespace

std::string check_junit_xml(const std::vector<golden::CaseCheck>& cases) {
  std::size_t failed = 0;
  double time = 0.0;
  for (const auto& c : cases) {
    failed += c.passed() ? 0 : 1;
    time += c.wall_s;
  }
  // The counts are of test cases (case variants), as JUnit readers count them.
  const std::string counts = attr("tests", std::to_string(cases.size())) +
                             attr("failures", std::to_string(failed)) + attr("errors", "0") +
                             attr("time", fmt::format("{:.3f}", time));
  std::string s = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  s += "<testsuites" + attr("name", "ttdyn check") + counts + ">\n";
  s += "  <testsuite" + attr("name", "ttdyn check") + counts + attr("skipped", "0") + ">\n";
  for (const auto& c : cases) s += testcase_xml(c);
  return s + "  </testsuite>\n</testsuites>\n";
}

void write_check_junit(const std::string& path, const std::vector<golden::CaseCheck>& cases) {
  write_file_atomically(path, check_junit_xml(cases));
}

}  // namespace ttdyn::harness::report
