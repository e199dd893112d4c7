// ttdyn contact — contact geometry table of a wheel/rail profile pair for a rigid wheelset at its
// equilibrium height and roll (docs/model.md §7.1), optionally with the equivalent conicity.
//
// Lengths on the command line and in the table are in mm, angles in rad. y is the wheelset's lateral
// displacement (positive to the right); contact positions are track coordinates (mm from the track
// centre line, left negative); contact angles are positive when the normal leans toward the track
// centre (both sides); z is the axle centre's vertical displacement (down) from nominal_radius above
// the rail crown plane. The defaults are the Manchester benchmark set-up.
#include <algorithm>
#include <cmath>
#include <iostream>
#include <iterator>
#include <memory>
#include <stdexcept>
#include <string>

#include <fmt/format.h>

#include "model/contact/rigid_wheelset.hpp"
#include "model/parameters/parameter_error.hpp"
#include "tools/harness/input_error.hpp"
#include "tools/harness/profiles/profile_reader.hpp"
#include "tools/ttdyn/command_registry.hpp"

namespace ttdyn::cli::cmd_contact {

struct Options {
  std::string wheel, rail, y_range;
  double gauge = 1435.0, gauge_height = 14.0, flange_back_distance = 1360.0;
  double flange_back_position = -70.0, nominal_radius = 460.0, rail_inclination = 0.0;
  double yaw_per_mm = 0.0;
  double conicity_amplitude = 0.0;
  bool csv = false;
};

struct Range {
  double from, to, step;
};

Range parse_range(const std::string& text) {
  const auto a = text.find(':'), b = text.find(':', a == std::string::npos ? a : a + 1);
  auto fail = [&]() -> Range {
    throw ttdyn::harness::InputError("--y: expected FROM:TO:STEP in mm, got '" + text + "'");
  };
  if (a == std::string::npos || b == std::string::npos) return fail();
  Range r{};
  try {
    std::size_t used = 0;
    const std::string parts[] = {text.substr(0, a), text.substr(a + 1, b - a - 1), text.substr(b + 1)};
    double* out[] = {&r.from, &r.to, &r.step};
    for (int i = 0; i < 3; ++i) {
      *out[i] = std::stod(parts[i], &used);
      if (used != parts[i].size()) return fail();
    }
  } catch (const std::logic_error&) {
    return fail();
  }
  if (!(r.step > 0.0) || !(r.to >= r.from) || !std::isfinite(r.from) || !std::isfinite(r.to))
    throw ttdyn::harness::InputError("--y: need FROM <= TO and STEP > 0, got '" + text + "'");
  if ((r.to - r.from) / r.step > 1e6) throw ttdyn::harness::InputError("--y: more than 1e6 rows");
  return r;
}

// The mounting's table checks its keys in metres (docs/model.md §7.1); the user typed the options in
// millimetres (the inclination in rad): the message names the option.
[[noreturn]] void refuse_option(const ttdyn::parameters::ParameterError& e) {
  std::string option = e.key();
  std::replace(option.begin(), option.end(), '_', '-');
  const bool in_mm = e.key() != "rail_inclination";
  throw ttdyn::harness::InputError(fmt::format("--{}: {}{}", option, e.detail(),
                                               in_mm ? " (in m; the option is in mm)" : ""));
}

int run(const Options& o) {
  using namespace ttdyn;
  const Range range = parse_range(o.y_range);
  contact::Mounting m;
  m.gauge = o.gauge * 1e-3;
  m.gauge_height = o.gauge_height * 1e-3;
  m.flange_back_distance = o.flange_back_distance * 1e-3;
  m.flange_back_position = o.flange_back_position * 1e-3;
  m.nominal_radius = o.nominal_radius * 1e-3;
  m.rail_inclination = o.rail_inclination;
  const contact::Profile wheel = harness::load_profile(o.wheel);
  const contact::Profile rail = harness::load_profile(o.rail);
  try {
    m.validate();
  } catch (const parameters::ParameterError& e) {
    refuse_option(e);
  }
  const contact::WheelRailGeometry left(wheel, rail, m, contact::Side::left);
  const contact::WheelRailGeometry right(wheel, rail, m, contact::Side::right);
  const contact::RigidWheelset ws(left, right);

  double conicity = 0.0;
  if (o.conicity_amplitude > 0.0) {
    try {
      conicity = ws.equivalent_conicity(o.conicity_amplitude * 1e-3);
    } catch (const std::runtime_error& e) {
      throw harness::InputError(fmt::format("--conicity {}: {}", o.conicity_amplitude, e.what()));
    }
  }
  const bool with_conicity = o.conicity_amplitude > 0.0;
  const char* sep = o.csv ? "," : " ";
  std::cout << fmt::format(
      "y_mm{0}yaw_rad{0}roll_rad{0}z_mm{0}L_contact_y_mm{0}L_contact_angle_rad{0}"
      "L_rolling_radius_mm{0}R_contact_y_mm{0}R_contact_angle_rad{0}R_rolling_radius_mm{1}\n",
      sep, with_conicity ? fmt::format("{}equivalent_conicity", sep) : std::string());
  const auto rows = static_cast<long>(std::floor((range.to - range.from) / range.step + 1e-9)) + 1;
  for (long i = 0; i < rows; ++i) {
    const double y_mm = range.from + static_cast<double>(i) * range.step;
    const double yaw = o.yaw_per_mm * y_mm + 0.0;  // + 0.0 turns −0 into 0 in the table
    contact::RigidWheelsetState st;
    try {
      st = ws.equilibrium(y_mm * 1e-3, yaw);
    } catch (const std::runtime_error& e) {
      throw harness::InputError(fmt::format("--y: at y = {} mm: {}", y_mm, e.what()));
    }
    const double values[] = {y_mm,
                             yaw,
                             st.pose.roll,
                             st.pose.z * 1e3,
                             -st.left.y * 1e3,  // left contact: track y is negative
                             st.left.contact_angle,
                             st.left.rolling_radius * 1e3,
                             st.right.y * 1e3,
                             st.right.contact_angle,
                             st.right.rolling_radius * 1e3};
    for (std::size_t c = 0; c < std::size(values); ++c)
      std::cout << (c ? sep : "") << fmt::format("{:.10g}", values[c]);
    if (with_conicity) std::cout << fmt::format("{}{:.10g}", sep, conicity);
    std::cout << "\n";
  }
  return cli::exit_ok;
}

const bool registered = ttdyn::cli::register_command(
    "contact", "Contact geometry table of a wheel/rail profile pair (rigid wheelset at equilibrium)",
    [](CLI::App& sub) -> ttdyn::cli::Runner {
      auto o = std::make_shared<Options>();
      sub.add_option("--wheel", o->wheel, "wheel profile (.prw or .csv)")->required();
      sub.add_option("--rail", o->rail, "rail profile (.prr or .csv)")->required();
      sub.add_option("--gauge", o->gauge, "track gauge [mm]");
      sub.add_option("--gauge-height", o->gauge_height, "gauge measured this far below the rail top [mm]");
      sub.add_option("--flange-back-distance", o->flange_back_distance, "distance between flange backs [mm]");
      sub.add_option("--flange-back-position", o->flange_back_position,
                     "flange back's y in the wheel profile frame [mm] (S1002: -70)");
      sub.add_option("--nominal-radius", o->nominal_radius, "wheel radius at the profile's z = 0 [mm]");
      sub.add_option("--rail-inclination", o->rail_inclination,
                     "extra rail inclination toward the track centre [rad] (0: the file's own cant)");
      sub.add_option("--y", o->y_range,
                     "lateral displacements FROM:TO:STEP [mm] (write --y=-10:10:0.5 for a negative FROM)")
          ->required();
      sub.add_option("--yaw-per-mm", o->yaw_per_mm, "yaw angle per mm of y [rad/mm]");
      sub.add_option("--conicity", o->conicity_amplitude,
                     "add the equivalent conicity (harmonic method) at this amplitude [mm]");
      sub.add_flag("--csv", o->csv, "comma-separated output");
      return [o]() -> int { return run(*o); };
    });

}  // namespace ttdyn::cli::cmd_contact
