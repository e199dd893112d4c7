// ttdyn audit gate [--tier quick] [--case C]… [--params FILE] [--json] [--out DIR] — the gate,
// audited (mutation testing): each declared parameter scaled by ±1 %, one at a time, must make some
// case fail its golden check, and the cheapest case of each code path (every case with --repeat-all)
// must repeat bit for bit, a vehicle case with run.threads=2 (tools/harness/audit/gate_audit.hpp).
// Exit 0 when every perturbation is caught and every repeat is identical, 1 otherwise, 2 on bad input.
// The table goes to stdout (markdown, or JSON with --json) and to <out>/audit/gate-audit.{md,json}.
#include <filesystem>
#include <iostream>
#include <memory>

#include <fmt/format.h>

#include "tools/harness/audit/gate_audit.hpp"
#include "tools/harness/case/case_file.hpp"
#include "tools/harness/golden/check_case.hpp"
#include "tools/harness/input_error.hpp"
#include "tools/harness/io/atomic_file.hpp"
#include "tools/ttdyn/command_registry.hpp"

namespace ttdyn::cli::cmd_audit {

struct Options {
  std::string tier = "quick";
  std::vector<std::string> cases;
  std::string params;
  std::string out = "reports/out";
  std::string golden;
  double step = 0.01;
  bool json = false, no_determinism = false, repeat_all = false;
};

std::vector<std::string> case_specs(const Options& o) {
  namespace g = ttdyn::harness::golden;
  std::vector<std::string> specs;
  if (o.cases.empty()) {
    for (const auto& f : g::cases_of_tier(o.tier))
      for (const auto& v : ttdyn::harness::expand_variants(f)) specs.push_back(v);
  } else {
    for (const auto& c : o.cases)
      for (const auto& v : ttdyn::harness::expand_variants(g::resolve_case_path(c)))
        specs.push_back(v);
  }
  if (specs.empty())
    throw ttdyn::harness::InputError(
        fmt::format("audit gate: no case files tagged '{}' in suites/cases/", o.tier));
  return specs;
}

int run_audit(const Options& o) {
  namespace a = ttdyn::harness::audit;
  const auto params =
      a::read_gate_parameters(o.params.empty() ? a::default_gate_parameters_path() : o.params);
  a::GateAuditOptions ao;
  ao.case_specs = case_specs(o);
  ao.golden_root = o.golden;
  ao.step = o.step;
  ao.determinism = !o.no_determinism;
  ao.repeat_every_case = o.repeat_all;
  ao.progress = &std::cerr;
  const a::GateAudit audit = a::run_gate_audit(params, ao);
  const std::string md = a::gate_audit_markdown(audit);
  const std::string js = a::gate_audit_json(audit, params);
  const std::filesystem::path dir = std::filesystem::path(o.out) / "audit";
  std::filesystem::create_directories(dir);
  ttdyn::harness::write_file_atomically((dir / "gate-audit.md").string(), md);
  ttdyn::harness::write_file_atomically((dir / "gate-audit.json").string(), js);
  std::cout << (o.json ? js : md) << std::flush;
  return audit.passed() ? ttdyn::cli::exit_ok : ttdyn::cli::exit_check_failed;
}

const bool registered = ttdyn::cli::register_command(
    "audit", "Audit the gate: does a ±1 % parameter change fail some case; are runs bit-identical",
    [](CLI::App& sub) -> ttdyn::cli::Runner {
      auto opt = std::make_shared<Options>();
      sub.require_subcommand(1);
      CLI::App* gate = sub.add_subcommand(
          "gate", "Perturb each declared parameter by ±step, run the tier's cases cheapest first");
      gate->add_option("--tier", opt->tier, "cases tagged with this tier")
          ->check(CLI::IsMember({"quick", "full"}))
          ->capture_default_str();
      gate->add_option("--case", opt->cases,
                       "audit only these cases (files or ids, each with its variants; repeatable)");
      gate->add_option("--params", opt->params,
                       "declared parameter list (default reference/data/audit/gate-parameters.toml)");
      gate->add_option("--out", opt->out, "report folder; the table goes to <out>/audit/")
          ->capture_default_str();
      gate->add_option("--golden", opt->golden, "golden root (default <source>/golden)");
      gate->add_option("--step", opt->step, "relative perturbation, applied + and −")
          ->capture_default_str();
      gate->add_flag("--no-determinism", opt->no_determinism,
                     "skip the repeat runs (a partial audit: it then exits 1)");
      gate->add_flag("--repeat-all", opt->repeat_all,
                     "repeat every case, not only the cheapest case of each code path");
      gate->add_flag("--json", opt->json, "print the table as JSON instead of markdown");
      return [opt, gate]() -> int {
        if (!gate->parsed()) return ttdyn::cli::exit_bad_input;
        return run_audit(*opt);
      };
    });

}  // namespace ttdyn::cli::cmd_audit
