#include "tools/harness/report/quick_audit.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <ctime>
#include <filesystem>
#include <iostream>

#include <fmt/format.h>

#include "tools/harness/io/utc_time.hpp"
#include "tools/harness/run/run_case.hpp"

namespace ttdyn::harness::report {

void add_case_check(Report& r, const golden::CaseCheck& c, const std::string&) {
  for (const auto& k : c.comparison.checks)
    r.checks.push_back(CheckRow{k.case_id, k.unit.empty() ? k.channel : k.channel + "[" + k.unit + "]",
                                k.norm, k.value, k.tolerance, k.pass, k.message});
  for (std::size_t i = 0; i < c.figures.size(); ++i)
    r.figures.push_back(FigureRef{c.figure_titles.at(i), c.figures[i].png, c.figures[i].svg,
                                  "data and gnuplot script beside the image", c.case_id});
  r.runs.push_back(CaseRun{c.case_id, c.wall_s});
  for (const auto& d : c.diff_files) r.notes.push_back(c.case_id + ": diff CSV " + d);
  r.notes.insert(r.notes.end(), c.comparison.notes.begin(), c.comparison.notes.end());
}

namespace {

// The case specs to check: the chosen ones as given, or every case file (with its variants) of
// suites/cases/, whose tier is judged once each is loaded.
std::vector<std::string> audit_specs(const QuickAuditOptions& opt) {
  if (!opt.cases.empty()) return opt.cases;
  std::vector<std::string> specs;
  for (const auto& file : golden::cases_of_tier("")) {
    try {
      for (const auto& v : expand_variants(file)) specs.push_back(v);
    } catch (const std::exception&) {
      specs.push_back(file);  // its load error becomes the failed row below
    }
  }
  return specs;
}

// The group of a case that could not be loaded: its file name without ".toml", keeping an
// "@variant" (so two variants' failures stay two rows of the summary).
std::string group_of_spec(const std::string& spec) {
  std::string name = std::filesystem::path(spec).filename().string();
  const auto dot = name.find(".toml");
  if (dot != std::string::npos) name.erase(dot, 5);
  return name;
}

std::string audit_title(const QuickAuditOptions& opt) {
  if (!opt.cases.empty())
    return fmt::format("ttdyn audit — {} chosen case{}", opt.cases.size(),
                       opt.cases.size() == 1 ? "" : "s");
  return fmt::format("ttdyn audit — {} tier", opt.tier.empty() ? "every" : opt.tier);
}

}  // namespace

QuickAuditResult build_quick_audit_report(const QuickAuditOptions& opt) {
  QuickAuditResult out;
  Report& rep = out.report;
  rep.title = audit_title(opt);
  rep.header_lines.push_back(fmt::format("git revision {}, compiler {}, build type {}, written {}",
                                         git_revision(), TTDYN_COMPILER, TTDYN_BUILD_TYPE,
                                         utc_now_readable()));
  rep.header_lines.push_back(
      "Each case is run and compared with its golden folder (golden/<case-id>/manifest.toml holds "
      "the norm and tolerance of every channel); failures leave a diff CSV and an overlay figure "
      "under check/<case-id>/.");

  golden::CaseCheckOptions co;
  co.golden_root = opt.golden_root;
  co.out_dir = opt.out_dir;
  co.overlay_all = opt.overlays;
  const bool by_tier = opt.cases.empty() && !opt.tier.empty();
  // A case that cannot be loaded or run is a failed row of the report, not an aborted report: the
  // main job must still say what else passed.
  for (const auto& path : audit_specs(opt)) {
    try {
      const LoadedCase lc = load_case(path);
      if (by_tier && std::find(lc.tags.begin(), lc.tags.end(), opt.tier) == lc.tags.end())
        continue;
      const golden::CaseCheck c = golden::check_case(path, co);
      if (opt.echo) std::cout << golden::describe(c, false) << std::flush;
      ++out.cases;
      if (!c.passed()) ++out.failed_cases;
      add_case_check(rep, c);
    } catch (const std::exception& e) {  // InputError, std::invalid_argument from the model
      ++out.cases;
      ++out.failed_cases;
      rep.checks.push_back(CheckRow{group_of_spec(path), "(case)", "input", std::nan(""),
                                    std::nan(""), false,
                                    std::string("FAIL ") + path + ": " + e.what()});
      if (opt.echo) std::cout << "FAIL " << path << ": " << e.what() << "\n" << std::flush;
    }
  }
  if (out.cases == 0)
    rep.notes.push_back(fmt::format("no case file tagged '{}' in suites/cases/", opt.tier));
  rep.append(opt.extra);
  out.checks = rep.checks.size();
  out.failed_checks = rep.failures();
  out.index_html = write_html_report(rep, opt.out_dir);
  return out;
}

}  // namespace ttdyn::harness::report
