// ttdyn bench CASE [--distance M] [--cars N,N,…] [--json] — whole-run performance (docs/model.md §13):
// setup time and, for the time loop alone, wall time, simulated time, steps, steps/s and the
// real-time factor. --cars repeats the run with formation.cars = each N (a vehicle case; the
// window must hold the longest train) and adds the loop time per car and its ratio to the first
// N's (the cost-per-car ratio of docs/model.md §13). A benchmark, never a test: nothing here gates.
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "tools/harness/case/case_file.hpp"
#include "tools/harness/input_error.hpp"
#include "tools/harness/run/run_case.hpp"
#include "tools/ttdyn/case_options.hpp"
#include "tools/ttdyn/command_registry.hpp"
#include "tools/ttdyn/positive_finite_option.hpp"

namespace ttdyn::cli::cmd_bench {

using ttdyn::cli::kPositiveFinite;

struct Options {
  std::string case_path;
  double distance = 0.0;
  std::vector<int> cars;
  bool json = false;
  ttdyn::cli::OverrideOptions overrides;
};

const bool registered = ttdyn::cli::register_command(
    "bench", "Time a whole run: setup, time loop, steps/s, real-time factor",
    [](CLI::App& sub) -> ttdyn::cli::Runner {
      auto opt = std::make_shared<Options>();
      sub.add_option("case", opt->case_path, "case file (TOML)")->required();
      sub.add_option("--distance", opt->distance,
                     "simulated distance in m (replaces the case's run.distance, or its "
                     "run.duration at the case speed)")
          ->check(kPositiveFinite);
      sub.add_option("--cars", opt->cars,
                     "formation sizes to sweep (sets formation.cars), e.g. --cars 1,2,4,8,16")
          ->delimiter(',')
          ->check(CLI::Range(1, 64));
      sub.add_flag("--json", opt->json, "machine-readable output");
      opt->overrides.add_to(sub);
      return [opt]() -> int {
        auto ov = opt->overrides.overrides();
        if (opt->distance > 0.0) {
          const auto probe = ttdyn::harness::load_case(opt->case_path, ov);
          if (probe.tree.has("run.distance")) {
            ov.push_back({ttdyn::harness::Override::Kind::set, "run.distance",
                          fmt::format("{}", opt->distance)});
          } else if (probe.tree.has("run.duration") && probe.tree.has("run.speed_kmh")) {
            const double v = probe.tree.number("run.speed_kmh", ttdyn::harness::Range::positive()) / 3.6;
            ov.push_back({ttdyn::harness::Override::Kind::set, "run.duration",
                          fmt::format("{}", opt->distance / v)});
          } else {
            throw ttdyn::harness::InputError(
                opt->case_path + ": --distance needs run.distance or run.duration with run.speed_kmh");
          }
        }
        std::vector<int> sizes = opt->cars;
        if (sizes.empty()) sizes.push_back(0);  // 0: the case's own formation
        double first_per_car = 0.0;
        std::string json_rows;
        for (std::size_t j = 0; j < sizes.size(); ++j) {
          auto ovj = ov;
          if (sizes[j] > 0)
            ovj.push_back({ttdyn::harness::Override::Kind::set, "formation.cars",
                           fmt::format("{}", sizes[j])});
          const auto c = ttdyn::harness::load_case(opt->case_path, ovj);
          const auto run = ttdyn::harness::run_case(c);
          const auto& i = run.info;
          const double sps = i.loop_s > 0.0 ? static_cast<double>(i.steps) / i.loop_s : 0.0;
          const double rtf = i.loop_s > 0.0 ? i.simulated_s / i.loop_s : 0.0;
          const double us_per_step = i.steps > 0 ? i.loop_s / static_cast<double>(i.steps) * 1e6 : 0.0;
          const int n = sizes[j] > 0 ? sizes[j] : 1;
          const double per_car = us_per_step / n;
          if (j == 0) first_per_car = per_car;
          const double ratio = first_per_car > 0.0 ? per_car / first_per_car : 0.0;
          const std::string cars_json =
              sizes[j] > 0 ? fmt::format(", \"cars\": {}, \"us_per_step\": {:.3f}, \"us_per_step_per_car\": "
                                         "{:.3f}, \"per_car_ratio\": {:.4f}",
                                         n, us_per_step, per_car, ratio)
                           : std::string();
          if (opt->json) {
            json_rows += fmt::format(
                "{}{{\"case\": \"{}\", \"setup_s\": {:.6f}, \"wall_s\": {:.6f}, \"simulated_s\": {:.6f}, "
                "\"steps\": {}, \"steps_per_s\": {:.1f}, \"real_time_factor\": {:.6f}, "
                "\"dofs\": {}, \"dt\": {:.6e}, \"build_type\": \"{}\"{}}}",
                j ? ",\n " : "", i.case_id, i.setup_s, i.loop_s, i.simulated_s, i.steps, sps, rtf,
                i.dofs, i.dt, i.build_type, cars_json);
          } else {
            std::cout << fmt::format(
                "{}: setup {:.3f} s; loop {:.3f} s for {:.3f} s simulated ({} steps of {:.2e} s, "
                "{} DOF): {:.0f} steps/s, real-time factor {:.4f} [{} build]\n",
                i.case_id, i.setup_s, i.loop_s, i.simulated_s, i.steps, i.dt, i.dofs, sps, rtf,
                i.build_type);
            if (sizes[j] > 0)
              std::cout << fmt::format("  {} cars: {:.2f} us/step, {:.2f} us/step per car ({:.3f} x "
                                       "the {}-car value)\n",
                                       n, us_per_step, per_car, ratio, sizes[0]);
            std::cout.flush();
          }
        }
        if (opt->json)
          std::cout << (opt->cars.empty() ? json_rows : "[" + json_rows + "]") << "\n";
        return ttdyn::cli::exit_ok;
      };
    });

}  // namespace ttdyn::cli::cmd_bench
