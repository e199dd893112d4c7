// ttdyn report [--out reports/out] [--tier quick|full | --case ID...] — the quick audit: check
// every case of the tier (or only the chosen cases) against its golden folder and write
// <out>/index.html with every check and figure.
// Exit 1 when any check failed (the report says which), 2 on bad input.
#include <iostream>
#include <memory>

#include <fmt/format.h>

#include "tools/harness/report/ctest_junit.hpp"
#include "tools/harness/report/quick_audit.hpp"
#include "tools/harness/report/ride_figures.hpp"
#include "tools/harness/report/sensitivity_section.hpp"
#include "tools/harness/report/track_figures.hpp"
#include "tools/harness/report/v1_convergence.hpp"
#include "tools/harness/report/v2_spectra.hpp"
#include "tools/harness/report/v3_ride_comfort.hpp"
#include "tools/harness/report/v4_curve_safety.hpp"
#include "tools/harness/report/v5_small_curve.hpp"
#include "tools/harness/report/v1_track_comparison.hpp"
#include "tools/harness/case/case_file.hpp"
#include "tools/harness/golden/check_case.hpp"
#include "tools/harness/io/interruption.hpp"
#include "tools/ttdyn/command_registry.hpp"

namespace ttdyn::cli::cmd_report {

struct Options {
  std::string out = "reports/out";
  std::string tier = "quick";
  std::vector<std::string> cases;
  std::string golden;
  bool no_overlays = false, json = false;
  std::vector<std::string> junit;
  bool no_figures = false;
};

// The --case arguments as case specs, each case with its variants. Resolved and loaded before
// anything runs, so a mistyped case or variant is exit 2 with its name, not a failed row after
// the model figures.
std::vector<std::string> chosen_cases(const std::vector<std::string>& args) {
  std::vector<std::string> specs;
  for (const auto& c : args)
    for (const auto& v :
         ttdyn::harness::expand_variants(ttdyn::harness::golden::resolve_case_path(c))) {
      (void)ttdyn::harness::load_case(v);
      specs.push_back(v);
    }
  return specs;
}

// The figures and tables that are not part of one case (paper claims, convergence, track
// receptance, ride PSD, sensitivity), drawn from the golden series under `golden` (default root
// when empty). A signal between two of them stops the report.
ttdyn::harness::report::Report model_sections(const std::string& out_dir, const std::string& golden) {
  namespace rep = ttdyn::harness::report;
  using ttdyn::harness::throw_if_interrupted;
  const std::string root = golden.empty() ? ttdyn::harness::golden::default_golden_root() : golden;
  const std::string stop = "during the report's model figures; index.html not written";
  rep::Report r;
  r.append(rep::v1_track_comparison_section(out_dir, {root}));
  throw_if_interrupted(stop);
  r.append(rep::v1_convergence_section({root}));
  throw_if_interrupted(stop);
  r.append(rep::v2_spectra_section(out_dir, {root}));
  throw_if_interrupted(stop);
  r.append(rep::v3_ride_comfort_section(out_dir, {root}));
  throw_if_interrupted(stop);
  r.append(rep::v4_curve_safety_section(out_dir, {root}));
  throw_if_interrupted(stop);
  r.append(rep::v5_small_curve_section(out_dir, {root}));
  throw_if_interrupted(stop);
  r.append(rep::track_receptance_section(out_dir));
  throw_if_interrupted(stop);
  r.append(rep::ride_psd_section(out_dir, root));
  r.append(rep::sensitivity_section(out_dir));
  return r;
}

const bool registered = ttdyn::cli::register_command(
    "report", "Run the quick audit and write the HTML report (<out>/index.html)",
    [](CLI::App& sub) -> ttdyn::cli::Runner {
      auto opt = std::make_shared<Options>();
      sub.add_option("--out", opt->out, "report folder")->capture_default_str();
      auto* tier = sub.add_option("--tier", opt->tier, "which cases to check")
                       ->check(CLI::IsMember({"quick", "full"}))
                       ->capture_default_str();
      sub.add_option("--case", opt->cases,
                     "check only this case instead of the tier's (repeatable): a case file or "
                     "case id with all its variants, ID@VARIANT for one")
          ->excludes(tier);
      sub.add_option("--golden", opt->golden, "golden root (default <source>/golden)");
      sub.add_flag("--no-overlays", opt->no_overlays,
                   "draw figures only for failed channels (faster)");
      sub.add_flag("--json", opt->json, "print the summary as JSON");
      sub.add_flag("--no-figures", opt->no_figures,
                   "skip the model figures (track receptance) that are not part of a case");
      sub.add_option("--junit", opt->junit,
                     "CTest JUnit files (ctest --output-junit) whose tests join the report's checks "
                     "(the quick audit passes the unit and analytic tiers)");
      return [opt]() -> int {
        // A signal stops the report before index.html is written: the previous one, if any, stays.
        ttdyn::harness::install_interruption_handlers();
        using ttdyn::harness::throw_if_interrupted;
        ttdyn::harness::report::QuickAuditOptions qo;
        qo.out_dir = opt->out;
        qo.tier = opt->tier;
        qo.cases = chosen_cases(opt->cases);
        qo.golden_root = opt->golden;
        qo.overlays = !opt->no_overlays;
        qo.echo = !opt->json;
        if (!opt->no_figures) qo.extra.append(model_sections(qo.out_dir, opt->golden));
        for (const auto& f : opt->junit)
          ttdyn::harness::report::add_ctest_results(
              qo.extra, ttdyn::harness::report::read_ctest_junit(f), "ctest: unit + analytic");
        throw_if_interrupted("before the report's cases; index.html not written");
        const auto r = ttdyn::harness::report::build_quick_audit_report(qo);
        if (opt->json)
          std::cout << fmt::format("{{\"index\": \"{}\", \"cases\": {}, \"failed_cases\": {}, "
                                   "\"checks\": {}, \"failed_checks\": {}}}\n",
                                   r.index_html, r.cases, r.failed_cases, r.checks,
                                   r.failed_checks);
        else
          std::cout << fmt::format("report: {} ({} cases, {} checks, {} failed)\n", r.index_html,
                                   r.cases, r.checks, r.failed_checks);
        return r.passed() ? ttdyn::cli::exit_ok : ttdyn::cli::exit_check_failed;
      };
    });

}  // namespace ttdyn::cli::cmd_report
