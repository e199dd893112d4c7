#include "tools/harness/report/track_figures.hpp"

#include <cmath>

#include <fmt/format.h>

#include "model/track/receptance.hpp"
#include "reference/analytic/pinned_pinned_frequency.hpp"
#include "tools/harness/params/param_tree.hpp"
#include "tools/harness/params/track_params.hpp"
#include "tools/harness/report/figure.hpp"

namespace ttdyn::harness::report {

Report track_receptance_section(const std::string& out_dir) {
  const auto tree = ParamTree::from_file(track_parameter_set_path("ballast-track-chn60"),
                                         "track_structure");
  const track::TrackParameters p = load_track_parameters(tree);
  // A 60 m window at two modes per sleeper spacing: the receptance converges in window length at
  // that mode density (track issue's convergence table), and it runs in seconds.
  track::TrackDiscretization d;
  d.window_length = 60.0;
  const int modes = 2 * static_cast<int>(std::lround(d.window_length / p.sleeper.spacing));
  d.modes_lateral = d.modes_vertical = d.modes_torsion = modes;

  struct Variant {
    const char* title;
    track::ReceptanceDirection dir;
    track::ReceptancePosition pos;
  };
  const Variant variants[] = {
      {"vertical, mid-span", track::ReceptanceDirection::vertical, track::ReceptancePosition::midspan},
      {"vertical, over a sleeper", track::ReceptanceDirection::vertical,
       track::ReceptancePosition::on_sleeper},
      {"lateral, mid-span", track::ReceptanceDirection::lateral, track::ReceptancePosition::midspan}};

  Report r;
  Figure fig;
  fig.name = "track_receptance";
  fig.title = "Point receptance of the flexible track (ballast-track-chn60, time-domain)";
  fig.xlabel = "frequency [Hz]";
  fig.ylabel = "|H| [m/N]";
  fig.logx = fig.logy = true;
  for (const auto& v : variants) {
    track::ReceptanceOptions o;
    o.direction = v.dir;
    o.position = v.pos;
    o.duration = 0.4;
    const auto res = track::point_receptance(p, d, o);
    FigureSeries s;
    s.title = v.title;
    for (const auto& pt : res.points) {
      s.x.push_back(pt.f_Hz);
      s.y.push_back(pt.magnitude);
    }
    fig.series.push_back(s);
    if (v.pos != track::ReceptancePosition::midspan) continue;
    // docs/model.md §10.5: the mid-span receptance peaks slightly above the Timoshenko pinned–pinned
    // frequency over the spacing; the check allows +0 … +10 % (−2 % for the 5 Hz frequency grid).
    const bool vert = v.dir == track::ReceptanceDirection::vertical;
    const double fpp = reference::pinned_pinned_frequency_hz(
        p.rail.E, p.rail.G, p.rail.rho, p.rail.A, vert ? p.rail.I_vertical : p.rail.I_lateral,
        vert ? p.rail.kappa_vertical : p.rail.kappa_lateral, p.sleeper.spacing);
    const double peak = track::receptance_peak(res, 0.7 * fpp, 1.5 * fpp);
    CheckRow row;
    row.group = "track receptance";
    row.name = fmt::format("{}: peak near pinned–pinned {:.0f} Hz (found {:.0f} Hz)", v.title, fpp, peak);
    row.norm = "relative offset";
    row.value = peak / fpp - 1.0;
    row.tolerance = 0.10;
    row.pass = row.value >= -0.02 && row.value <= 0.10;
    r.checks.push_back(row);
  }
  const auto files = write_figure(fig, out_dir + "/track");
  r.figures.push_back(FigureRef{fig.title, files.png, files.svg,
                                "60 m window, two rail modes per sleeper spacing, Δt = 1.4e-5 s; "
                                "the mid-span curve shows the pinned–pinned resonance (docs/model.md §10.5)"});
  return r;
}

}  // namespace ttdyn::harness::report
