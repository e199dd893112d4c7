#pragma once
// The gate for one case (docs/model.md §11): load it (with --set/--scale overrides), run it, compare with
// golden/<case-id>/, and on failure write under <out>/check/<case-id>/ a diff CSV
// (<channel>.diff.csv: abscissa, golden, new, diff) and an overlay figure (<channel>.overlay.*)
// for every failed channel. Shared by `ttdyn check`, `ttdyn report` and the Boost.Test
// verification runner, so all three judge a case the same way.
#include <string>
#include <vector>

#include "tools/harness/case/case_file.hpp"
#include "tools/harness/golden/golden_folder.hpp"
#include "tools/harness/report/figure.hpp"

namespace ttdyn::harness::golden {

struct CaseCheckOptions {
  std::vector<Override> overrides;
  std::string golden_root;             // empty: <source>/golden
  std::string out_dir = "reports/out";  // artifacts go to <out_dir>/check/<case-id>/
  bool write_artifacts = true;
  bool overlay_all = false;            // also draw golden-vs-new overlays of passing channels
  std::size_t max_overlays = 12;       // per case, when overlay_all (failures are always drawn)
};

struct CaseCheck {
  std::string case_path, case_id;
  Comparison comparison;
  std::vector<FigureFiles> figures;
  std::vector<std::string> figure_titles;  // parallel to figures
  std::vector<std::string> diff_files;
  double wall_s = 0.0;                     // of the run
  bool passed() const { return comparison.passed(); }
};

// <source>/golden.
std::string default_golden_root();

// A case argument as given: a path to a case file, or a bare case id looked up as
// <source>/suites/cases/<id>.toml, either optionally followed by "@<variant>" (kept in the result).
// Throws InputError when neither exists.
std::string resolve_case_path(const std::string& arg);

// Every case file of <source>/suites/cases/, sorted, whose tags hold `tier` (all when empty).
// Variants are not expanded (expand_variants in case_file.hpp); they share their case's tags.
std::vector<std::string> cases_of_tier(const std::string& tier);

// Runs and judges one case; against a metrics-only folder (manifest series = false) its metrics
// alone, with a note when the case's [golden] series says otherwise. A missing golden folder is a failed check ("golden" norm) with the
// command that creates it, so --all keeps going; a malformed case or golden folder throws
// InputError. Figures that cannot be drawn (no gnuplot) become notes, never a changed verdict.
CaseCheck check_case(const std::string& case_path, const CaseCheckOptions& opt = {});

// One line per failure, then a summary line: what `ttdyn check` prints.
std::string describe(const CaseCheck& c, bool verbose);

}  // namespace ttdyn::harness::golden
