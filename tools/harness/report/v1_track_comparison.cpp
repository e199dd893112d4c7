#include "tools/harness/report/v1_track_comparison.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <optional>

#include <fmt/format.h>

#include "model/metrics/low_pass.hpp"
#include "model/metrics/sampled_peak.hpp"
#include "tools/harness/io/channel_csv.hpp"
#include "tools/harness/report/figure.hpp"

namespace ttdyn::harness::report {
namespace fs = std::filesystem;

double peak_magnitude(const system::ChannelTable& table, const PeakQuantity& q) {
  const auto& t = table.channels.at(0).values;
  double peak = 0.0;
  for (const auto& name : q.channels) {
    std::vector<double> x = table[name].values;
    if (x.empty()) continue;
    const bool low_passed = q.low_pass_hz > 0.0 && x.size() > 1;
    if (low_passed) x = metrics::zero_phase_low_pass(x, t.at(1) - t.at(0), q.low_pass_hz);
    std::size_t i = 0;
    for (std::size_t k = 1; k < x.size(); ++k)
      if (std::abs(x[k]) > std::abs(x[i])) i = k;
    // A low-passed force is smooth at the series' rate: its peak lies between the samples.
    peak = std::max(peak, std::abs(low_passed ? metrics::interpolated_extreme(x, i) : x[i]));
  }
  return peak;
}

bool claim_holds(ClaimKind kind, double rel) {
  switch (kind) {
    case ClaimKind::slightly_larger: return rel > 0.0 && rel <= 0.20;
    case ClaimKind::about_ten_percent_more: return rel >= 0.05 && rel <= 0.15;
  }
  return false;
}

namespace {

// Display scale of SI units: displacements in mm, forces in kN.
struct DisplayUnit {
  double factor;
  std::string name;
};
DisplayUnit display_unit(const std::string& si) {
  if (si == "m") return {1e3, "mm"};
  if (si == "N") return {1e-3, "kN"};
  return {1.0, si};
}

std::string criterion(ClaimKind kind) {
  return kind == ClaimKind::slightly_larger ? "flexible larger by 0…20 %"
                                            : "flexible larger by 5…15 %";
}

}  // namespace

ClaimRow compare_peaks(const system::ChannelTable& flexible, const system::ChannelTable& equivalent,
                       const PeakQuantity& q, const std::string& case_label) {
  const double pf = peak_magnitude(flexible, q);
  const double pe = peak_magnitude(equivalent, q);
  const double rel = pe > 0.0 ? pf / pe - 1.0 : std::nan("");
  const DisplayUnit u = display_unit(q.unit);
  ClaimRow row;
  const std::string filter = q.low_pass_hz > 0.0 ? fmt::format(" ({:g} Hz low-passed)", q.low_pass_hz)
                             : q.unit == "N"     ? std::string(" (unfiltered series)")
                                                 : std::string();
  row.claim = fmt::format("{}: peak {}{} on the flexible track {}", case_label, q.label, filter,
                          q.kind == ClaimKind::slightly_larger ? "slightly larger"
                                                               : "larger by about 10 %");
  row.paper_value = q.kind == ClaimKind::slightly_larger ? "slightly larger" : "≈ +10 %";
  row.our_value = fmt::format("{:.4g} vs {:.4g} {} ({:+.1f} %)", pf * u.factor, pe * u.factor,
                              u.name, 100.0 * rel);
  row.holds = std::isfinite(rel) && claim_holds(q.kind, rel);
  row.note = fmt::format("max |x| over {} and the whole anti-aliased series (docs/model.md §17), "
                         "flexible vs equivalent; holds if {}",
                         fmt::join(q.channels, ", "), criterion(q.kind));
  return row;
}

namespace {

struct Pair {
  std::string flexible_id, equivalent_id, label;
};

std::optional<system::ChannelTable> golden_series(const std::string& root, const std::string& id) {
  const fs::path p = fs::path(root) / id / "series.csv";
  if (!fs::exists(p)) return std::nullopt;
  return read_channel_csv(p.string());
}

std::vector<PeakQuantity> quantities(bool vertical) {
  const std::string d = vertical ? "z" : "y";
  const std::string f = vertical ? "P" : "Q";
  const std::string dir = vertical ? "vertical" : "lateral";
  const std::vector<std::string> forces = {"car1.ws1.L." + f, "car1.ws1.R." + f};
  return {
      {"wheelset 1 " + dir + " displacement", {"car1.ws1." + d}, "m", 0.0,
       ClaimKind::slightly_larger},
      {"wheelset 1 " + dir + " wheel–rail force " + f, forces, "N", 0.0,
       ClaimKind::about_ten_percent_more},
      {"wheelset 1 " + dir + " wheel–rail force " + f, forces, "N", 30.0,
       ClaimKind::about_ten_percent_more},
  };
}

// One figure of the paper's pair: a channel on both tracks against time.
std::optional<FigureRef> draw_pair(const system::ChannelTable& flex, const system::ChannelTable& eq,
                                   const std::string& channel, const std::string& name,
                                   const std::string& title, const std::string& caption,
                                   const std::string& dir, std::vector<std::string>& notes) {
  if (!flex.has(channel) || !eq.has(channel)) {
    notes.push_back(fmt::format("{}: channel {} missing from a golden series", name, channel));
    return std::nullopt;
  }
  const DisplayUnit u = display_unit(flex[channel].unit);
  // Start 0.1 s before the first sample where either track's response leaves its initial value
  // by 2 % of its largest excursion: the run-in before the defect is flat and only squeezes it.
  std::size_t first = flex[channel].values.size();
  for (const auto* t : {&flex, &eq}) {
    const auto& y = (*t)[channel].values;
    double excursion = 0.0;
    for (double v : y) excursion = std::max(excursion, std::abs(v - y.front()));
    for (std::size_t i = 0; i < y.size(); ++i)
      if (std::abs(y[i] - y.front()) > 0.02 * excursion) {
        first = std::min(first, i);
        break;
      }
  }
  const auto& t0 = flex.channels[0].values;
  const double t_start = first < t0.size() ? t0[first] - 0.1 : t0.front();
  auto cropped = [&](const system::ChannelTable& t, bool abscissa) {
    const auto& x = t.channels[0].values;
    const auto& y = abscissa ? x : t[channel].values;
    std::vector<double> out;
    for (std::size_t i = 0; i < x.size() && i < y.size(); ++i)
      if (x[i] >= t_start) out.push_back(abscissa ? y[i] : y[i] * u.factor);
    return out;
  };
  Figure fig;
  fig.name = name;
  fig.title = title;
  fig.xlabel = "t [s]";
  fig.ylabel = fmt::format("{} [{}]", channel, u.name);
  fig.series.push_back({"flexible three-layer track", cropped(flex, true), cropped(flex, false)});
  fig.series.push_back({"equivalent single-layer track", cropped(eq, true), cropped(eq, false)});
  try {
    const FigureFiles files = write_figure(fig, dir);
    return FigureRef{title, files.png, files.svg, caption};
  } catch (const std::runtime_error& e) {
    notes.push_back(fmt::format("{} not drawn: {}", name, e.what()));
    return std::nullopt;
  }
}

}  // namespace

Report v1_track_comparison_section(const std::string& out_dir, const SeriesSource& source) {
  Report r;
  const std::string& golden_root = source.root;
  ClaimsTable table;
  table.title = "V1: flexible vs equivalent track (paper Figs. 9–10)";
  table.source =
      "Ling et al. §3: \"the vertical displacement calculated by HSTTSD is a little larger\", "
      "\"the relative errors [of the wheel/rail forces] are approximately 10 %\" — HSTTSD's flexible "
      "track against SIMPACK's simplified one; here the same model on the flexible vs the "
      "equivalent single-layer track (docs/model.md §6), from the " + source.name + " series";
  const std::string figure_dir = (fs::path(out_dir) / "v1").string();
  // The figures show the longest tier whose four sine-defect golden series all exist.
  auto sine_pair_exists = [&](const std::string& tier) {
    for (const char* d : {"v", "l"})
      for (const char* suffix : {"", "@equivalent"})
        if (!fs::exists(fs::path(golden_root) / fmt::format("V1{}-{}{}", d, tier, suffix) /
                        "series.csv"))
          return false;
    return true;
  };
  const std::string figure_tier = sine_pair_exists("full") ? "full" : "quick";
  for (const std::string tier : {"quick", "full"}) {
    if (!(tier == "quick" ? source.quick_tier : source.full_tier)) continue;
    for (const bool vertical : {true, false}) {
      const std::string base = fmt::format("V1{}-{}", vertical ? "v" : "l", tier);
      for (const std::string shape : {"", "versine"}) {
        const Pair p{shape.empty() ? base : base + "@" + shape,
                     base + (shape.empty() ? "@equivalent" : "@" + shape + "-equivalent"),
                     base + (shape.empty() ? " (sine)" : " (versine)")};
        const auto flex = golden_series(golden_root, p.flexible_id);
        const auto eq = golden_series(golden_root, p.equivalent_id);
        if (!flex || !eq) {
          if (shape.empty())
            r.notes.push_back(fmt::format(
                "V1 comparison {}: {} or {} absent ({} makes both)", p.label,
                source.folder(p.flexible_id), source.folder(p.equivalent_id),
                source.remedy_for(base)));
          continue;
        }
        try {
          for (const auto& q : quantities(vertical))
            table.rows.push_back(compare_peaks(*flex, *eq, q, p.label));
        } catch (const std::exception& e) {
          r.notes.push_back(fmt::format("V1 comparison {}: {}", p.label, e.what()));
          continue;
        }
        if (!shape.empty() || tier != figure_tier) continue;
        const std::string fig = vertical ? "9" : "10";
        const std::string what = vertical ? "vertical" : "lateral";
        const std::string caption = fmt::format(
            "{} series of {} and {}: one CRH380A-type car at 300 km/h over the 20 m / 10 mm "
            "{} sine defect; leading wheelset, left wheel",
            source.name, p.flexible_id, p.equivalent_id, what);
        const std::string disp = vertical ? "car1.ws1.z" : "car1.ws1.y";
        const std::string force = vertical ? "car1.ws1.L.P" : "car1.ws1.L.Q";
        if (auto f = draw_pair(*flex, *eq, disp, "fig" + fig + "a_" + base,
                               fmt::format("Fig. {}a: wheelset {} displacement, {}", fig, what, base),
                               caption, figure_dir, r.notes))
          r.figures.push_back(*f);
        if (auto f = draw_pair(*flex, *eq, force, "fig" + fig + "b_" + base,
                               fmt::format("Fig. {}b: wheel–rail {} force, {}", fig, what, base),
                               caption, figure_dir, r.notes))
          r.figures.push_back(*f);
      }
    }
  }
  if (!table.rows.empty()) r.claims.push_back(table);
  return r;
}

}  // namespace ttdyn::harness::report
