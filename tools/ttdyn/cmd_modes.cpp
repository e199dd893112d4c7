// `ttdyn modes`: rail and sleeper modal frequencies of the flexible track (docs/model.md §6, §12),
// computed from the model's own modal matrices (the 2×2 Timoshenko systems, the torsion and the
// free–free sleeper stiffnesses), not from a closed form.
// `ttdyn modes CASE --vehicle`: the rigid-body modes of the case's train on rigid track at its
// speed (frequency, damping ratio, where the mode's kinetic energy sits; docs/model.md §5).
#include <cmath>
#include <iostream>
#include <memory>
#include <string>

#include <fmt/format.h>

#include "model/track/flexible_track.hpp"
#include "tools/harness/input_error.hpp"
#include "tools/harness/io/json_text.hpp"
#include "tools/harness/params/track_params.hpp"
#include "tools/harness/run/vehicle_modes.hpp"
#include "tools/ttdyn/case_options.hpp"
#include "tools/ttdyn/command_registry.hpp"

namespace ttdyn::cli::cmd_modes {

struct Options {
  double window_length = 420.0;
  int modes = 1000;
  int sleeper_modes = 6;
  std::string track = "ballast-track-chn60";
  bool csv = false, json = false;
  // --vehicle
  std::string case_path;
  bool vehicle = false;
  double min_hz = 0.1, max_hz = 20.0;
  ttdyn::cli::OverrideOptions overrides;
};

int run_vehicle(const Options& o) {
  using namespace ttdyn;
  if (o.case_path.empty()) throw harness::InputError("modes --vehicle: give the case file");
  auto overrides = o.overrides.overrides();
  overrides.push_back({harness::Override::Kind::set, "track.model", "rigid"});
  const auto c = harness::load_case(o.case_path, overrides);
  const auto r = harness::vehicle_modes(c, o.min_hz, o.max_hz);
  auto shares = [](const system::TrainMode& m, const char* sep) {
    std::string out;
    for (std::size_t k = 0; k < m.car_share.size(); ++k)
      out += fmt::format("{}{:.3f}", k ? sep : "", m.car_share[k]);
    return out;
  };
  if (o.json) {
    std::cout << fmt::format("{{\"case\": {}, \"cars\": {}, \"speed_m_s\": {}, \"track\": \"rigid\", \"modes\": [",
                             harness::json_string(c.id), r.cars, harness::json_number(r.speed));
    for (std::size_t i = 0; i < r.modes.size(); ++i) {
      const auto& m = r.modes[i];
      std::cout << fmt::format(
          "{}{{\"f_Hz\": {}, \"damped_f_Hz\": {}, \"damping_ratio\": {}, \"dominant\": {}, "
          "\"dominant_share\": {}, \"car_share\": [{}]}}",
          i ? ", " : "", harness::json_number(m.frequency_hz), harness::json_number(m.damped_frequency_hz),
          harness::json_number(m.damping_ratio), harness::json_string(m.dominant),
          harness::json_number(m.dominant_share),
          shares(m, ", "));
    }
    std::cout << "]}\n";
    return ttdyn::cli::exit_ok;
  }
  std::cout << fmt::format("Modes of {} ({} car{}, rigid track, {:.1f} km/h), {:.2g}–{:.3g} Hz; "
                           "energy share per car in car order\n",
                           c.id, r.cars, r.cars > 1 ? "s" : "", r.speed * 3.6, o.min_hz, o.max_hz);
  std::cout << "   #     f [Hz]   zeta     dominant (share)          car shares\n";
  for (std::size_t i = 0; i < r.modes.size(); ++i) {
    const auto& m = r.modes[i];
    std::cout << fmt::format("{:4}  {:9.4f}  {:6.3f}   {:<18} {:5.2f}   {}\n", i + 1, m.frequency_hz,
                             m.damping_ratio, m.dominant, m.dominant_share, shares(m, " "));
  }
  return ttdyn::cli::exit_ok;
}

// A parameter-set name in reference/data/params, or a path to a .toml file.
std::string resolve_set(const std::string& name) {
  if (name.find('/') != std::string::npos || name.ends_with(".toml")) return name;
  return ttdyn::harness::track_parameter_set_path(name);
}

int run(const Options& o) {
  using namespace ttdyn;
  const auto tree = harness::ParamTree::from_file(resolve_set(o.track), "track_structure");
  const track::TrackParameters p = harness::load_track_parameters(tree);
  tree.require_all_used();
  track::TrackDiscretization d;
  d.window_length = o.window_length;
  d.modes_lateral = d.modes_vertical = d.modes_torsion = o.modes;
  d.sleeper_modes = o.sleeper_modes;
  const track::FlexibleTrack t(p, d);  // validates l_r (whole spacings) and the counts
  struct Row {
    const char* family;
    int k;
    double f;
  };
  std::vector<Row> rows;
  const double hz = 1.0 / (2.0 * M_PI);
  for (int k = 1; k <= o.modes; ++k) rows.push_back({"rail_vertical_bending", k, t.vertical_bending().omega_bending(k) * hz});
  for (int k = 1; k <= o.modes; ++k) rows.push_back({"rail_vertical_shear", k, t.vertical_bending().omega_shear(k) * hz});
  for (int k = 1; k <= o.modes; ++k) rows.push_back({"rail_lateral_bending", k, t.lateral_bending().omega_bending(k) * hz});
  for (int k = 1; k <= o.modes; ++k) rows.push_back({"rail_lateral_shear", k, t.lateral_bending().omega_shear(k) * hz});
  for (int k = 1; k <= o.modes; ++k) rows.push_back({"rail_torsion", k, t.torsion().omega(k) * hz});
  for (int m = 2; m < t.sleeper_modes().modes(); ++m)
    rows.push_back({"sleeper_vertical_elastic", m - 1, t.sleeper_modes().omega(m) * hz});
  if (o.csv) {
    std::cout << "family,k,f_Hz\n";
    for (const auto& r : rows) std::cout << fmt::format("{},{},{:.10e}\n", r.family, r.k, r.f);
  } else if (o.json) {
    std::cout << "{\"window_length_m\": " << fmt::format("{:.17g}", o.window_length)
              << ", \"modes\": " << o.modes << ", \"frequencies\": [";
    for (std::size_t i = 0; i < rows.size(); ++i)
      std::cout << (i ? ", " : "") << fmt::format("{{\"family\": \"{}\", \"k\": {}, \"f_Hz\": {:.10e}}}",
                                                  rows[i].family, rows[i].k, rows[i].f);
    std::cout << "]}\n";
  } else {
    std::cout << fmt::format("Track modes: l_r = {} m, {} modes per family, {} sleepers\n",
                             o.window_length, o.modes, t.sleepers());
    const char* last = "";
    for (std::size_t i = 0; i < rows.size(); ++i) {
      const bool first = std::string(rows[i].family) != last;
      const bool final = i + 1 == rows.size() || std::string(rows[i + 1].family) != rows[i].family;
      if (first || final)
        std::cout << fmt::format("  {:<26} k = {:<5} {:12.6g} Hz\n", rows[i].family, rows[i].k, rows[i].f);
      last = rows[i].family;
    }
    std::cout << fmt::format("  highest (with supports): {:.1f} Hz, {}\n", t.highest_omega() * hz,
                             t.highest_mode_name());
  }
  return ttdyn::cli::exit_ok;
}

const bool registered = ttdyn::cli::register_command(
    "modes", "rail and sleeper modal frequencies of the flexible track; with CASE --vehicle, the train's rigid-body modes",
    [](CLI::App& sub) -> ttdyn::cli::Runner {
      auto opt = std::make_shared<Options>();
      sub.add_option("case", opt->case_path, "vehicle case (TOML), with --vehicle");
      sub.add_flag("--vehicle", opt->vehicle,
                   "modes of the case's train (VTM or TTM) on rigid track at the case's speed");
      sub.add_option("--min-hz", opt->min_hz, "with --vehicle: lowest frequency listed [Hz]")
          ->capture_default_str()
          ->check(CLI::PositiveNumber);
      sub.add_option("--max-hz", opt->max_hz, "with --vehicle: highest frequency listed [Hz]")
          ->capture_default_str()
          ->check(CLI::PositiveNumber);
      opt->overrides.add_to(sub);
      sub.add_option("--window-length", opt->window_length,
                     "calculation length l_r [m], a whole number of sleeper spacings")
          ->capture_default_str();
      sub.add_option("--modes", opt->modes, "modes per rail family (NMY = NMZ = NMT)")
          ->capture_default_str()
          ->check(CLI::Range(1, 100000));
      sub.add_option("--sleeper-modes", opt->sleeper_modes,
                     "sleeper vertical modes incl. rigid heave and roll")
          ->capture_default_str();
      sub.add_option("--track", opt->track, "track parameter set (name or .toml path)")
          ->capture_default_str();
      auto* csv = sub.add_flag("--csv", opt->csv, "CSV: family,k,f_Hz");
      sub.add_flag("--json", opt->json, "JSON output")->excludes(csv);
      return [opt]() -> int { return opt->vehicle ? run_vehicle(*opt) : run(*opt); };
    });

}  // namespace ttdyn::cli::cmd_modes
