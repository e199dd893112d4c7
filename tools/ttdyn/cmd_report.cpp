// ttdyn report [--out reports/out] [--tier quick|full] — the quick audit: check every case of the
// tier against its golden folder and write <out>/index.html with every check and figure.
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
#include "tools/harness/report/v3_ride_comfort.hpp"
#include "tools/harness/report/v1_track_comparison.hpp"
#include "tools/harness/golden/check_case.hpp"
#include "tools/harness/io/interruption.hpp"
#include "tools/ttdyn/command_registry.hpp"

namespace {

struct Options {
  std::string out = "reports/out";
  std::string tier = "quick";
  std::string golden;
  bool no_overlays = false, json = false;
  std::vector<std::string> junit;
  bool no_figures = false;
};

const bool registered = ttdyn::cli::register_command(
    "report", "Run the quick audit and write the HTML report (<out>/index.html)",
    [](CLI::App& sub) -> ttdyn::cli::Runner {
      auto opt = std::make_shared<Options>();
      sub.add_option("--out", opt->out, "report folder")->capture_default_str();
      sub.add_option("--tier", opt->tier, "which cases to check")
          ->check(CLI::IsMember({"quick", "full"}))
          ->capture_default_str();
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
        qo.golden_root = opt->golden;
        qo.overlays = !opt->no_overlays;
        qo.echo = !opt->json;
        if (!opt->no_figures) {
          const std::string golden_root =
              opt->golden.empty() ? ttdyn::harness::golden::default_golden_root() : opt->golden;
          const std::string stop = "during the report's model figures; index.html not written";
          qo.extra.append(ttdyn::harness::report::v1_track_comparison_section(qo.out_dir, {golden_root}));
          throw_if_interrupted(stop);
          qo.extra.append(ttdyn::harness::report::v1_convergence_section({golden_root}));
          throw_if_interrupted(stop);
          qo.extra.append(ttdyn::harness::report::v3_ride_comfort_section(qo.out_dir, {golden_root}));
          throw_if_interrupted(stop);
          qo.extra.append(ttdyn::harness::report::track_receptance_section(qo.out_dir));
          throw_if_interrupted(stop);
          qo.extra.append(ttdyn::harness::report::ride_psd_section(
              qo.out_dir, opt->golden.empty() ? ttdyn::harness::golden::default_golden_root()
                                              : opt->golden));
          qo.extra.append(ttdyn::harness::report::sensitivity_section(qo.out_dir));
        }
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

}  // namespace
