#pragma once
// The quick audit (README's main job): every case of a tier checked against its golden folder,
// collected with its figures into <out>/index.html. `ttdyn report` calls it; so can any job that
// wants to add its own sections (claims tables, analytic checks, more figures) through `extra`.
#include <string>
#include <vector>

#include "tools/harness/golden/check_case.hpp"
#include "tools/harness/report/html_report.hpp"

namespace ttdyn::harness::report {

struct QuickAuditOptions {
  std::string out_dir = "reports/out";
  std::string tier = "quick";
  // Case specs (paths, optionally "@variant") to check instead of the tier's cases: a report on
  // chosen cases only. The caller resolves and expands them (golden::resolve_case_path,
  // expand_variants), so a typo is bad input before anything runs.
  std::vector<std::string> cases;
  std::string golden_root;  // empty: <source>/golden
  bool overlays = true;     // golden-vs-new figures of passing channels too (capped per case)
  Report extra;             // appended to the collected content (title/header ignored)
  bool echo = true;         // print each case's verdict on stdout as it completes
};

struct QuickAuditResult {
  Report report;
  std::string index_html;
  std::size_t cases = 0, failed_cases = 0, checks = 0, failed_checks = 0;
  bool passed() const { return failed_checks == 0; }
};

// Runs the tier's cases (tools/harness/golden/check_case.hpp) and writes the report. Throws
// InputError on a malformed case or golden folder (a missing golden folder is a failed check).
QuickAuditResult build_quick_audit_report(const QuickAuditOptions& opt = {});

// Adds one case's gate results (rows, figures, notes) to a report, for callers that check cases
// themselves.
void add_case_check(Report& r, const golden::CaseCheck& c, const std::string& source = {});

}  // namespace ttdyn::harness::report
