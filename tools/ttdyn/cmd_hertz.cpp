// ttdyn hertz — Hertz contact ellipse, approach and contact constant for given radii and load
// (docs/model.md §7.2, §10.3). Radii in metres; "inf" for a straight direction; negative = concave.
#include <cstdlib>
#include <iostream>
#include <memory>
#include <string>

#include <fmt/format.h>

#include "model/contact/hertz.hpp"
#include "tools/harness/input_error.hpp"
#include "tools/harness/io/json_text.hpp"
#include "tools/ttdyn/command_registry.hpp"

namespace ttdyn::cli::cmd_hertz {

struct Options {
  double load = 0.0;
  std::string wheel_rolling, wheel_transverse, rail_transverse, rail_rolling = "inf";
  double E = 2.1e11, nu = 0.28;
  bool json = false;
};

double radius(const std::string& text, const std::string& option) {
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);  // accepts inf / -inf
  if (end == text.c_str() || *end != '\0')
    throw ttdyn::harness::InputError(fmt::format("--{}: not a radius: '{}'", option, text));
  return v;
}

const bool registered = ttdyn::cli::register_command(
    "hertz", "Hertz contact ellipse, approach and contact constant G for given radii and load",
    [](CLI::App& sub) -> ttdyn::cli::Runner {
      auto opt = std::make_shared<Options>();
      sub.add_option("--load", opt->load, "normal load [N]")->required();
      sub.add_option("--wheel-rolling-radius", opt->wheel_rolling, "wheel radius in the rolling direction [m]")
          ->required();
      sub.add_option("--wheel-transverse-radius", opt->wheel_transverse,
                     "wheel profile radius [m] (negative = concave, inf = straight)")
          ->required();
      sub.add_option("--rail-transverse-radius", opt->rail_transverse,
                     "rail profile radius [m] (negative = concave, inf = straight)")
          ->required();
      sub.add_option("--rail-rolling-radius", opt->rail_rolling,
                     "rail radius along the rail [m], default inf (straight)");
      sub.add_option("--E", opt->E, "Young's modulus of both bodies [Pa]");
      sub.add_option("--nu", opt->nu, "Poisson's ratio of both bodies");
      sub.add_flag("--json", opt->json, "JSON object on stdout");
      return [opt]() -> int {
        using ttdyn::harness::json_number;
        const auto h = ttdyn::contact::hertz_from_radii(
            opt->load, radius(opt->wheel_rolling, "wheel-rolling-radius"),
            radius(opt->wheel_transverse, "wheel-transverse-radius"),
            radius(opt->rail_rolling, "rail-rolling-radius"),
            radius(opt->rail_transverse, "rail-transverse-radius"), opt->E, opt->nu);
        if (opt->json) {
          std::cout << fmt::format(
              "{{\"a_m\": {}, \"b_m\": {}, \"approach_m\": {}, \"max_pressure_Pa\": {}, "
              "\"contact_constant_G\": {}}}\n",
              json_number(h.a), json_number(h.b), json_number(h.approach),
              json_number(h.max_pressure), json_number(h.G));
        } else {
          std::cout << fmt::format(
              "a (rolling) = {:.6g} m\nb (lateral) = {:.6g} m\napproach    = {:.6g} m\n"
              "p_max       = {:.6g} Pa\nG           = {:.6g} m/N^(2/3)\n",
              h.a, h.b, h.approach, h.max_pressure, h.G);
        }
        return ttdyn::cli::exit_ok;
      };
    });

}  // namespace ttdyn::cli::cmd_hertz
