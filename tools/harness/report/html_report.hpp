#pragma once
// The HTML report (reports/out/index.html): every check with its value, tolerance and verdict,
// every figure (PNG inline, SVG linked, paths relative to the index), notes, and "paper claims"
// tables (claim, paper value, our value, holds / does not hold — docs/model.md §9: a claim that fails is
// shown, never hidden). The caller collects the content; this only lays it out.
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

struct Report {
  std::string title = "ttdyn audit";
  std::vector<std::string> header_lines;  // provenance: revision, compiler, date, command
  std::vector<CheckRow> checks;
  std::vector<FigureRef> figures;
  std::vector<ClaimsTable> claims;
  std::vector<Section> sections;
  std::vector<DataTable> tables;
  std::vector<std::string> notes;
  // Appends every item of `other` (its title and header lines are ignored).
  void append(const Report& other);
  std::size_t failures() const;
};

// The page as text; figure paths are made relative to out_dir.
std::string report_html(const Report& r, const std::string& out_dir);
// Writes <out_dir>/index.html atomically and returns its path.
std::string write_html_report(const Report& r, const std::string& out_dir);

}  // namespace ttdyn::harness::report
