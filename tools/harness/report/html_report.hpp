#pragma once
// The HTML report (reports/out/index.html): every check with its value, tolerance and verdict,
// every figure (PNG inline, SVG linked, paths relative to the index), notes, and "paper claims"
// tables (claim, paper value, our value, holds / does not hold — docs/model.md §9: a claim that fails is
// shown, never hidden). The caller collects the content; this only lays it out.
//
// The page is read from the top (issue 14): first a summary with one row per case (checks passed
// and failed, run time), failing cases first; then the figures, the claims, the free-text sections
// and the result tables; then every check row, in a collapsible block per case (with the case's
// own figures) that is open when the case failed; then the notes.
#include <cstddef>
#include <string>
#include <vector>

namespace ttdyn::harness::report {

struct CheckRow {
  std::string group;      // usually the case id
  std::string name;       // channel or metric
  std::string norm;
  double value = 0.0, tolerance = 0.0;
  bool pass = false;
  std::string message;    // shown for failures
};

struct FigureRef {
  std::string title;
  std::string png, svg;   // paths (absolute or relative to the current directory)
  std::string caption;
  // The check group (case) whose channels it shows: drawn in that case's block of check rows, so
  // hundreds of golden overlays do not stand between the summary and the model figures. Empty, or
  // a group without checks or run: under "Figures".
  std::string group{};
};

struct ClaimRow {
  std::string claim, paper_value, our_value;
  bool holds = false;
  std::string note;       // how it was evaluated, caveats
};

struct ClaimsTable {
  std::string title;
  std::string source;     // where the claims come from (paper section / figure)
  std::vector<ClaimRow> rows;
};

struct Section {          // free text section (preformatted or plain paragraphs)
  std::string title;
  std::vector<std::string> paragraphs;
};

struct DataTable {        // a table of results (study outputs): a header row and text cells
  std::string title;
  std::string caption;    // how the values were made, under the table
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
};

struct CaseRun {          // how long a case's run took, for the summary
  std::string group;      // as in CheckRow::group
  double wall_s = 0.0;
};

struct Report {
  std::string title = "ttdyn audit";
  std::vector<std::string> header_lines;  // provenance: revision, compiler, date, command
  std::vector<CheckRow> checks;
  std::vector<FigureRef> figures;
  std::vector<ClaimsTable> claims;
  std::vector<Section> sections;
  std::vector<DataTable> tables;
  std::vector<std::string> notes;
  std::vector<CaseRun> runs;
  // Appends every item of `other` (its title and header lines are ignored).
  void append(const Report& other);
  std::size_t failures() const;
};

// One summary row: a check group (a case id, or a group such as "track receptance").
struct CaseSummary {
  std::string group;
  std::size_t checks = 0, failed = 0;
  double wall_s = -1.0;   // < 0: no run recorded for the group
  bool failing() const { return failed > 0; }
};

// Every group of r.checks and r.runs, failing groups first, each part in order of first
// appearance (so the case order of the audit is kept within each part).
std::vector<CaseSummary> case_summaries(const Report& r);

// The page as text; figure paths are made relative to out_dir.
std::string report_html(const Report& r, const std::string& out_dir);
// Writes <out_dir>/index.html atomically and returns its path.
std::string write_html_report(const Report& r, const std::string& out_dir);

}  // namespace ttdyn::harness::report
