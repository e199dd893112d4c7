// `ttdyn receptance`: point receptance of the flexible track from a time-domain simulation with
// the Zhai integrator (impulse forcing; model/track/receptance.hpp), docs/model.md §10.5.
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <memory>
#include <string>

#include <fmt/format.h>

#include "model/track/receptance.hpp"
#include "reference/analytic/pinned_pinned_frequency.hpp"
#include "tools/harness/input_error.hpp"
#include "tools/harness/params/track_params.hpp"
#include "tools/ttdyn/command_registry.hpp"
#include "tools/ttdyn/positive_finite_option.hpp"

namespace ttdyn::cli::cmd_receptance {

using ttdyn::cli::kPositiveFinite;

struct Options {
  std::string direction = "vertical", position = "midspan";
  double fmin = 10.0, fmax = 2000.0, df = 5.0;
  double window_length = 60.0;
  int modes = 0;  // 0: 2 per sleeper (resolves the between-sleeper bending)
  double dt = 1.4e-5, duration = 0.4;
  bool shear = true;
  std::string track = "ballast-track-chn60";
  bool csv = false, json = false;
};

int run(const Options& o) {
  using namespace ttdyn;
  const std::string path = o.track.find('/') != std::string::npos || o.track.ends_with(".toml")
                               ? o.track
                               : harness::track_parameter_set_path(o.track);
  const auto tree = harness::ParamTree::from_file(path, "track_structure");
  const track::TrackParameters p = harness::load_track_parameters(tree);
  tree.require_all_used();
  track::TrackDiscretization d;
  d.window_length = o.window_length;
  const int modes = o.modes > 0 ? o.modes : 2 * static_cast<int>(std::lround(o.window_length / p.sleeper.spacing));
  d.modes_lateral = d.modes_vertical = d.modes_torsion = modes;
  d.ballast_shear = o.shear;
  track::ReceptanceOptions ro;
  ro.direction = o.direction == "lateral" ? track::ReceptanceDirection::lateral
                                          : track::ReceptanceDirection::vertical;
  ro.position = o.position == "on-sleeper" ? track::ReceptancePosition::on_sleeper
                                           : track::ReceptancePosition::midspan;
  ro.fmin = o.fmin;
  ro.fmax = o.fmax;
  ro.df = o.df;
  ro.dt = o.dt;
  ro.duration = o.duration;
  const auto r = track::point_receptance(p, d, ro);
  const bool vert = ro.direction == track::ReceptanceDirection::vertical;
  const double fpp = reference::pinned_pinned_frequency_hz(
      p.rail.E, p.rail.G, p.rail.rho, p.rail.A, vert ? p.rail.I_vertical : p.rail.I_lateral,
      vert ? p.rail.kappa_vertical : p.rail.kappa_lateral, p.sleeper.spacing);
  if (o.csv) {
    std::cout << "f[Hz],magnitude[m/N],phase[rad]\n";
    for (const auto& pt : r.points)
      std::cout << fmt::format("{:.10e},{:.10e},{:.10e}\n", pt.f_Hz, pt.magnitude, pt.phase);
  } else if (o.json) {
    std::cout << fmt::format("{{\"direction\": \"{}\", \"position\": \"{}\", \"pinned_pinned_Hz\": {:.6e}, "
                             "\"decay_residual\": {:.3e}, \"points\": [",
                             o.direction, o.position, fpp, r.residual_ratio);
    for (std::size_t i = 0; i < r.points.size(); ++i)
      std::cout << (i ? ", " : "")
                << fmt::format("{{\"f_Hz\": {:.10e}, \"magnitude\": {:.10e}, \"phase\": {:.10e}}}",
                               r.points[i].f_Hz, r.points[i].magnitude, r.points[i].phase);
    std::cout << "]}\n";
  } else {
    std::cout << fmt::format(
        "Track point receptance, {} at {} (l_r = {} m, {} modes, dt = {} s, {} steps)\n"
        "  largest |H| in [{}, {}] Hz: {:.1f} Hz; in 0.7–1.5·f_pp: {:.1f} Hz "
        "(Timoshenko pinned–pinned {:.1f} Hz); decay residual {:.1e}\n",
        o.direction, o.position, o.window_length, modes, o.dt, r.steps, o.fmin, o.fmax,
        track::receptance_peak(r, o.fmin, o.fmax), track::receptance_peak(r, 0.7 * fpp, 1.5 * fpp),
        fpp, r.residual_ratio);
  }
  return cli::exit_ok;
}

const bool registered = ttdyn::cli::register_command(
    "receptance", "point receptance of the flexible track (time-domain simulation)",
    [](CLI::App& sub) -> ttdyn::cli::Runner {
      auto opt = std::make_shared<Options>();
      sub.add_option("--direction", opt->direction, "vertical | lateral")
          ->check(CLI::IsMember({"vertical", "lateral"}))
          ->capture_default_str();
      sub.add_option("--position", opt->position, "midspan | on-sleeper")
          ->check(CLI::IsMember({"midspan", "on-sleeper"}))
          ->capture_default_str();
      sub.add_option("--fmin", opt->fmin, "lowest frequency [Hz]")->check(kPositiveFinite)->capture_default_str();
      sub.add_option("--fmax", opt->fmax, "highest frequency [Hz]")->check(kPositiveFinite)->capture_default_str();
      sub.add_option("--df", opt->df, "frequency step [Hz]")->check(kPositiveFinite)->capture_default_str();
      sub.add_option("--window-length", opt->window_length, "window length l_r [m]")
          ->check(kPositiveFinite)
          ->capture_default_str();
      sub.add_option("--modes", opt->modes, "rail modes per family (0: two per sleeper)")
          ->capture_default_str();
      sub.add_option("--dt", opt->dt, "time step [s]")->check(kPositiveFinite)->capture_default_str();
      sub.add_option("--duration", opt->duration, "simulated record [s]")->check(kPositiveFinite)->capture_default_str();
      sub.add_option("--ballast-shear", opt->shear, "ballast shear coupling on/off")
          ->capture_default_str();
      sub.add_option("--track", opt->track, "track parameter set (name or .toml path)")
          ->capture_default_str();
      auto* csv = sub.add_flag("--csv", opt->csv, "CSV: f[Hz],magnitude[m/N],phase[rad]");
      sub.add_flag("--json", opt->json, "JSON output")->excludes(csv);
      return [opt]() -> int { return run(*opt); };
    });

}  // namespace ttdyn::cli::cmd_receptance
