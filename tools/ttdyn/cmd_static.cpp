// ttdyn static CASE [--json] — static equilibrium of a vehicle case on undisturbed track
// (docs/model.md §7.3): wheel loads per car, wheelset and side, total weight, largest residual; on the
// flexible / equivalent track also the coupled car↔track alternation count and the rail
// deflection under each wheel, per car; for trains the largest inter-car connection load.
#include <iostream>
#include <memory>

#include <fmt/format.h>

#include "tools/harness/case/case_file.hpp"
#include "tools/harness/input_error.hpp"
#include "tools/harness/io/json_text.hpp"
#include "tools/harness/run/vehicle_case.hpp"
#include "tools/ttdyn/case_options.hpp"
#include "tools/ttdyn/command_registry.hpp"

namespace ttdyn::cli::cmd_static {

struct Options {
  std::string case_path;
  bool json = false;
  ttdyn::cli::OverrideOptions overrides;
};

const bool registered = ttdyn::cli::register_command(
    "static", "Static equilibrium of a vehicle case: wheel loads, total weight, residual",
    [](CLI::App& sub) -> ttdyn::cli::Runner {
      auto opt = std::make_shared<Options>();
      sub.add_option("case", opt->case_path, "case file (TOML) of kind vehicle")->required();
      sub.add_flag("--json", opt->json, "machine-readable output");
      opt->overrides.add_to(sub);
      return [opt]() -> int {
        using ttdyn::harness::json_number;
        const auto c = ttdyn::harness::load_case(opt->case_path, opt->overrides.overrides());
        if (c.kind != "vehicle")
          throw ttdyn::harness::InputError(fmt::format(
              "{}: `static` needs a case of kind vehicle, not '{}'", c.tree.where("case.kind"), c.kind));
        const auto r = ttdyn::harness::static_vehicle_case(c);
        // [car][wheelset 1-4][left, right] as nested JSON arrays.
        auto per_wheel = [](const auto& v) {
          std::string out = "[";
          for (std::size_t car = 0; car < v.size(); ++car) {
            out += car ? ", [" : "[";
            for (int w = 0; w < 4; ++w)
              out += fmt::format("{}[{}, {}]", w ? ", " : "", json_number(v[car][w][0]),
                                 json_number(v[car][w][1]));
            out += "]";
          }
          return out + "]";
        };
        if (opt->json) {
          std::string coupled;
          if (r.moving_rails)
            coupled = fmt::format(", \"coupled_iterations\": {}, \"rail_deflection_m\": {}",
                                  r.coupled_iterations, per_wheel(r.rail_deflection));
          std::cout << fmt::format(
              "{{\"case\": \"{}\", \"cars\": {}, \"wheel_loads_N\": {}, \"wheel_loads_layout\": "
              "\"[car][wheelset 1-4][left, right]\", \"total_weight_N\": {}, "
              "\"wheel_load_sum_N\": {}, \"max_residual_N\": {}, \"max_relative_residual\": {}, "
              "\"residual_bound_relative\": {}, \"iterations\": {}{}, "
              "\"max_connection_force_N\": {}, \"max_connection_force_relative\": {}}}\n",
              c.id, r.wheel_loads.size(), per_wheel(r.wheel_loads), json_number(r.total_weight),
              json_number(r.wheel_load_sum), json_number(r.max_residual),
              json_number(r.max_relative_residual), json_number(r.bound), r.iterations, coupled,
              json_number(r.max_connection_force), json_number(r.max_connection_force_relative));
        } else {
          for (std::size_t car = 0; car < r.wheel_loads.size(); ++car)
            for (int w = 0; w < 4; ++w) {
              std::cout << fmt::format("car{}.ws{}: P_L = {:.1f} N, P_R = {:.1f} N", car + 1,
                                       w + 1, r.wheel_loads[car][w][0], r.wheel_loads[car][w][1]);
              if (r.moving_rails)
                std::cout << fmt::format("; rail deflection z_L = {:.4f} mm, z_R = {:.4f} mm",
                                         r.rail_deflection[car][w][0] * 1e3,
                                         r.rail_deflection[car][w][1] * 1e3);
              std::cout << "\n";
            }
          std::cout << fmt::format("total weight {:.1f} N, wheel loads sum {:.1f} N, largest residual "
                                   "{:.3e} N ({:.1e} of a body's weight; bound {:.0e}), {} Newton "
                                   "iterations\n",
                                   r.total_weight, r.wheel_load_sum, r.max_residual,
                                   r.max_relative_residual, r.bound, r.iterations);
          if (r.moving_rails)
            std::cout << fmt::format("coupled static: {} car-static / track-static alternations\n",
                                     r.coupled_iterations);
          if (r.wheel_loads.size() > 1)
            std::cout << fmt::format("largest inter-car connection load {:.3e} N ({:.1e} of a car's "
                                     "weight)\n",
                                     r.max_connection_force, r.max_connection_force_relative);
        }
        return ttdyn::cli::exit_ok;
      };
    });

}  // namespace ttdyn::cli::cmd_static
