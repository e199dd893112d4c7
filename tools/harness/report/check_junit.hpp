#pragma once
// The JUnit XML of `ttdyn check --junit FILE`, the format GitLab and Jenkins show test results in:
// one <testcase> per case variant (classname "ttdyn.check", name = the case id, time = its run's
// wall time) and, per failing check (a channel's norm or a metric), one <failure> whose message
// is the check's one-line report — case, channel, norm and value against the tolerance, the worst
// sample (index, abscissa, golden and new values) — and whose text lists the same fields one per
// line. Every string goes through xml_escaped (io/text_quoting.hpp).
#include <string>
#include <vector>

#include "tools/harness/golden/check_case.hpp"

namespace ttdyn::harness::report {

// The whole file, <?xml …?> declaration included.
std::string check_junit_xml(const std::vector<golden::CaseCheck>& cases);

// Writes check_junit_xml(cases) to `path` atomically (io/atomic_file.hpp; OutputError naming the
// path when it cannot be written).
void write_check_junit(const std::string& path, const std::vector<golden::CaseCheck>& cases);

}  // namespace ttdyn::harness::report
