// ttdyn sensitivity CASE [--params FILE] [--factors 0.5,2] [--vtm] [--set k=v]… [--scale k=f]…
//                        [--from S] [--segment S] [--sperling-window S] [--jobs N] [--out DIR]
// — the ride quantities of a train case (lateral/vertical floor-acceleration band power 0.5–4 Hz
// and Sperling per car) with each declared parameter scaled by each factor, one at a time
// (tools/harness/study/ride_sensitivity.hpp).
// Writes <out>/ride_sensitivity.{csv,md} and the figure ride_sensitivity_lateral.*, which
// `ttdyn report` shows when <report out>/sensitivity/ holds them. Exit 0, or 2 on bad input.
#include <iostream>
#include <memory>

#include <fmt/format.h>

#include "tools/harness/audit/gate_parameters.hpp"
#include "tools/harness/case/case_file.hpp"
#include "tools/harness/golden/check_case.hpp"
#include "tools/harness/io/interruption.hpp"
#include "tools/harness/study/ride_sensitivity.hpp"
#include "tools/ttdyn/case_options.hpp"
#include "tools/ttdyn/command_registry.hpp"

namespace ttdyn::cli::cmd_sensitivity {

struct Options {
  std::string case_file;
  std::string params;
  std::vector<double> factors{0.5, 2.0};
  bool vtm = false;
  double from_s = 1.5, segment_s = 4.0, sperling_window_s = 5.0;
  int jobs = 1;
  std::string out = "reports/out/sensitivity";
  ttdyn::cli::OverrideOptions overrides;
};

int run(const Options& o) {
  namespace st = ttdyn::harness::study;
  ttdyn::harness::install_interruption_handlers();
  st::SensitivityOptions so;
  so.case_spec = ttdyn::harness::golden::resolve_case_path(o.case_file);
  so.overrides = o.overrides.overrides();
  so.parameters = ttdyn::harness::audit::read_gate_parameters(
      o.params.empty() ? ttdyn::harness::reference_data_dir() + "/study/intercar-sensitivity.toml"
                       : o.params);
  so.factors = o.factors;
  so.with_vtm = o.vtm;
  so.ride.from_s = o.from_s;
  so.ride.segment_s = o.segment_s;
  so.ride.sperling_window_s = o.sperling_window_s;
  so.jobs = o.jobs;
  so.progress = &std::cerr;
  const auto study = st::run_sensitivity(so);
  st::write_sensitivity(study, o.out);
  std::cout << fmt::format("sensitivity: {} runs of {}; wrote {}/ride_sensitivity.{{csv,md}}\n",
                           study.runs.size(), study.case_id, o.out);
  return ttdyn::cli::exit_ok;
}

const bool registered = ttdyn::cli::register_command(
    "sensitivity",
    "Ride quantities per car with each declared parameter scaled by each factor (a train case)",
    [](CLI::App& sub) -> ttdyn::cli::Runner {
      auto o = std::make_shared<Options>();
      sub.add_option("case", o->case_file, "case file or id (optionally @variant)")->required();
      sub.add_option("--params", o->params,
                     "parameter list [[parameter]] key/why/also (default "
                     "reference/data/study/intercar-sensitivity.toml)");
      sub.add_option("--factors", o->factors, "scale factors, each run on its own")
          ->delimiter(',')
          ->capture_default_str();
      sub.add_flag("--vtm", o->vtm, "one more run with formation.cars=1 (the lone car)");
      sub.add_option("--from", o->from_s, "start of the evaluated record [s]")
          ->capture_default_str()
          ->check(CLI::NonNegativeNumber);
      sub.add_option("--segment", o->segment_s, "Welch segment for the band power [s]")
          ->capture_default_str()
          ->check(CLI::PositiveNumber);
      sub.add_option("--sperling-window", o->sperling_window_s,
                     "Sperling window [s]: 5 (GB/T 5599-2019) or 18 (GB 5599-85)")
          ->capture_default_str()
          ->check(CLI::PositiveNumber);
      sub.add_option("--jobs", o->jobs, "runs at once")->capture_default_str()->check(CLI::Range(1, 64));
      sub.add_option("--out", o->out, "output folder")->capture_default_str();
      o->overrides.add_to(sub);
      return [o]() -> int { return run(*o); };
    });

}  // namespace ttdyn::cli::cmd_sensitivity
