// ttdyn check CASE… | --all [--tier quick|full] — run cases (each with its variants) and compare
// them with their golden folders (docs/model.md §11). Exit 0 when every check passes, 1 when any fails, 2 on bad input.
// A failure prints case, channel, norm and the worst sample (abscissa, golden, new) and leaves a
// diff CSV and an overlay figure under <out>/check/<case-id>/. --junit FILE also writes the verdicts
// as JUnit XML for a CI server (tools/harness/report/check_junit.hpp).
#include <cmath>
#include <iostream>
#include <memory>

#include <fmt/format.h>

#include "tools/harness/golden/check_case.hpp"
#include "tools/harness/input_error.hpp"
#include "tools/harness/io/interruption.hpp"
#include "tools/harness/io/json_text.hpp"
#include "tools/harness/report/check_junit.hpp"
#include "tools/ttdyn/case_options.hpp"
#include "tools/ttdyn/command_registry.hpp"

namespace ttdyn::cli::cmd_check {

// Machine-readable forms of the results (--json / --csv). Strings are escaped by the shared
// helper; numbers keep the golden CSV's %.10e form, so JSON and CSV agree digit for digit.
using ttdyn::harness::json_string;

// JSON has no NaN/Inf: they become null.
std::string json_number(double v) {
  return std::isfinite(v) ? fmt::format("{:.10e}", v) : std::string("null");
}

std::string checks_json(const std::vector<ttdyn::harness::golden::CheckResult>& checks) {
  std::string s = "[\n";
  for (std::size_t i = 0; i < checks.size(); ++i) {
    const auto& r = checks[i];
    s += fmt::format(
        "  {{\"case\": {}, \"channel\": {}, \"unit\": {}, \"metric\": {}, \"norm\": {}, "
        "\"value\": {}, \"tolerance\": {}, \"pass\": {}, \"worst_index\": {}, \"abscissa\": {}, "
        "\"golden\": {}, \"new\": {}, \"message\": {}}}{}\n",
        json_string(r.case_id), json_string(r.channel), json_string(r.unit),
        r.is_metric ? "true" : "false", json_string(r.norm), json_number(r.value),
        json_number(r.tolerance), r.pass ? "true" : "false", r.worst_index,
        json_number(r.abscissa), json_number(r.golden_value), json_number(r.new_value),
        json_string(r.message), i + 1 < checks.size() ? "," : "");
  }
  return s + "]\n";
}

// CSV: one row per check; the message is quoted (it holds commas).
std::string checks_csv(const std::vector<ttdyn::harness::golden::CheckResult>& checks) {
  std::string s = "case,channel,unit,norm,value,tolerance,pass,worst_index,abscissa,golden,new,"
                  "message\n";
  for (const auto& r : checks) {
    std::string msg;
    for (char c : r.message) msg += c == '"' ? std::string("\"\"") : std::string(1, c);
    s += fmt::format("{},{},{},{},{:.10e},{:.10e},{},{},{:.10e},{:.10e},{:.10e},\"{}\"\n",
                     r.case_id, r.channel, r.unit, r.norm, r.value, r.tolerance,
                     r.pass ? 1 : 0, r.worst_index, r.abscissa, r.golden_value, r.new_value, msg);
  }
  return s;
}

struct Options {
  std::vector<std::string> cases;
  bool all = false;
  std::string tier;
  std::string out = "reports/out";
  std::string golden;
  std::string junit;
  bool verbose = false, json = false, csv = false;
  ttdyn::cli::OverrideOptions overrides;
};

const bool registered = ttdyn::cli::register_command(
    "check", "Run cases and compare them with their golden outputs (the CI gate)",
    [](CLI::App& sub) -> ttdyn::cli::Runner {
      auto opt = std::make_shared<Options>();
      sub.add_option("cases", opt->cases,
                     "case files (TOML) or case ids, each with all its variants; FILE@VARIANT for one");
      sub.add_flag("--all", opt->all, "every case in suites/cases/ (of --tier, if given)");
      sub.add_option("--tier", opt->tier, "only cases tagged with this tier (implies --all)")
          ->check(CLI::IsMember({"quick", "full"}));
      sub.add_option("--out", opt->out, "report folder; failures go to <out>/check/<case-id>/")
          ->capture_default_str();
      sub.add_option("--golden", opt->golden, "golden root (default <source>/golden)");
      sub.add_flag("-v,--verbose", opt->verbose, "print every check, not only failures");
      sub.add_flag("--json", opt->json, "print every check as JSON on stdout");
      sub.add_flag("--csv", opt->csv, "print every check as CSV on stdout");
      sub.add_option("--junit", opt->junit,
                     "also write the verdicts as JUnit XML to this file (one test case per case "
                     "variant, a failure per failing check)");
      opt->overrides.add_to(sub);
      return [opt]() -> int {
        namespace g = ttdyn::harness::golden;
        ttdyn::harness::install_interruption_handlers();
        if (opt->json && opt->csv) throw ttdyn::harness::InputError("check: --json or --csv, not both");
        const bool all = opt->all || !opt->tier.empty();
        if (all && !opt->cases.empty())
          throw ttdyn::harness::InputError("check: give case files or --all/--tier, not both");
        if (!all && opt->cases.empty())
          throw ttdyn::harness::InputError("check: no case given (CASE… or --all [--tier T])");
        std::vector<std::string> paths;
        if (all) {
          for (const auto& f : g::cases_of_tier(opt->tier))
            for (const auto& v : ttdyn::harness::expand_variants(f)) paths.push_back(v);
          if (paths.empty())
            throw ttdyn::harness::InputError(fmt::format(
                "check: no case files{} in suites/cases/",
                opt->tier.empty() ? "" : " tagged '" + opt->tier + "'"));
        } else {
          // FILE checks the case and each of its variants; FILE@VARIANT that variant only.
          for (const auto& c : opt->cases)
            for (const auto& v : ttdyn::harness::expand_variants(g::resolve_case_path(c)))
              paths.push_back(v);
        }
        g::CaseCheckOptions co;
        co.overrides = opt->overrides.overrides();
        co.golden_root = opt->golden;
        co.out_dir = opt->out;
        const bool machine = opt->json || opt->csv;
        std::ostream& human = machine ? std::cerr : std::cout;
        std::vector<g::CheckResult> every;
        std::vector<g::CaseCheck> judged;  // for --junit
        std::size_t failed_cases = 0;
        for (std::size_t k = 0; k < paths.size(); ++k) {
          const std::string& p = paths[k];
          g::CaseCheck r;
          try {
            ttdyn::harness::throw_if_interrupted("before the case");
            r = g::check_case(p, co);
          } catch (const ttdyn::harness::Interrupted& e) {
            throw ttdyn::harness::Interrupted(
                e.signal(), fmt::format("{}: {}; {} of {} cases checked ({} failed), no verdict",
                                        p, e.what(), k, paths.size(), failed_cases));
          }
          human << g::describe(r, opt->verbose) << std::flush;
          if (!r.passed()) ++failed_cases;
          every.insert(every.end(), r.comparison.checks.begin(), r.comparison.checks.end());
          if (!opt->junit.empty()) judged.push_back(std::move(r));
        }
        if (!opt->junit.empty()) ttdyn::harness::report::write_check_junit(opt->junit, judged);
        if (opt->json) std::cout << checks_json(every);
        if (opt->csv) std::cout << checks_csv(every);
        if (paths.size() > 1)
          human << fmt::format("check: {} of {} cases passed\n", paths.size() - failed_cases,
                               paths.size());
        return failed_cases == 0 ? ttdyn::cli::exit_ok : ttdyn::cli::exit_check_failed;
      };
    });

}  // namespace ttdyn::cli::cmd_check
