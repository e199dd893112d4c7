#include "tools/harness/report/v2_spectra.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <optional>

#include <fmt/format.h>

#include "model/metrics/spectrum.hpp"
#include "tools/harness/case/case_file.hpp"
#include "tools/harness/io/channel_csv.hpp"
#include "tools/harness/report/compared_models.hpp"
#include "tools/harness/report/figure.hpp"
#include "tools/harness/run/channel_glob.hpp"
#include "tools/harness/run/post_processing.hpp"

namespace ttdyn::harness::report {
namespace fs = std::filesystem;
namespace {
namespace v2_spectra_internal {  // distinct names: the report folder is built as one unity source

// "Close" force spectra: band means within 3 dB (a factor 2 in power). The band mean over 1–100 Hz
// averages ≥ 100 lines of a ≥ 2-segment Welch estimate, whose scatter is well below 1 dB, so 3 dB
// is a difference of the models, not of the estimator.
constexpr double kCloseDb = 3.0;

// The band levels the claims compare [dB re 1 unit²/Hz], of one model.
struct Levels {
  double az_1_3 = NAN, ay_below_4 = NAN;    // means, floor above bogie 1
  double az_peak = NAN, ay_peak = NAN;      // largest line, 0.25–20 Hz
  double p_low = NAN, p_high = NAN, q_low = NAN, q_high = NAN;  // means, 1–100 and 100–2000 Hz
};
using Table = std::map<int, Levels>;  // kVtm, or the TTM's car 1, 4, 8

struct Folders {
  LoadedCase ttm;
  fs::path ttm_dir, vtm_dir;
};

Levels levels_of(const system::ChannelTable& m, int car) {
  auto v = [&](const std::string& what) {
    const std::string name = fmt::format("car{}.{}", car, what);
    return m.has(name) ? m[name].values.at(0) : NAN;
  };
  Levels l;
  l.az_1_3 = v("body.floor1.az.psd_1-3Hz_mean");
  l.ay_below_4 = v("body.floor1.ay.psd_0.25-4Hz_mean");
  l.az_peak = v("body.floor1.az.psd_0.25-20Hz_peak");
  l.ay_peak = v("body.floor1.ay.psd_0.25-20Hz_peak");
  l.p_low = v("ws1.L.P.psd_1-100Hz_mean");
  l.p_high = v("ws1.L.P.psd_100-2000Hz_mean");
  l.q_low = v("ws1.L.Q.psd_1-100Hz_mean");
  l.q_high = v("ws1.L.Q.psd_100-2000Hz_mean");
  return l;
}

// The case whose TTM and VTM folders both exist, full tier first.
std::optional<Folders> find_folders(const SeriesSource& source, std::vector<std::string>& notes) {
  for (const char* id : {"V2-full", "V2-quick"}) {
    if (!(std::string(id) == "V2-quick" ? source.quick_tier : source.full_tier)) continue;
    const fs::path file = fs::path(source_dir()) / "suites" / "cases" / (std::string(id) + ".toml");
    if (!fs::exists(file)) continue;
    Folders f{load_case(file.string()), fs::path(source.root) / id,
              fs::path(source.root) / (std::string(id) + "@vtm")};
    bool complete = true;
    const std::vector<std::pair<fs::path, std::string>> wanted{{f.ttm_dir, f.ttm.path},
                                                               {f.vtm_dir, f.ttm.path + "@vtm"}};
    for (const auto& [dir, spec] : wanted)
      if (!fs::exists(dir / "metrics.csv")) {
        notes.push_back(fmt::format("V2: {} absent ({})", source.folder(dir.filename().string()),
                                    source.remedy_for(spec)));
        complete = false;
      }
    if (complete) return f;
  }
  return std::nullopt;
}

Table read_levels(const Folders& f) {
  Table t;
  t[kVtm] = levels_of(read_channel_csv((f.vtm_dir / "metrics.csv").string()), 1);
  const auto ttm = read_channel_csv((f.ttm_dir / "metrics.csv").string());
  for (int k : kTtmCars) t[k] = levels_of(ttm, k);
  return t;
}

// The Welch settings of the first [[metrics.psd]] request matching `channel`.
std::optional<PsdRequest> request_for(const LoadedCase& c, const std::string& channel) {
  for (const auto& r : psd_requests(c.tree))
    if (glob_match(r.channel, channel)) return r;
  return std::nullopt;
}

// One line of a figure: the channel's Welch PSD after the run-in, lines in (0, f_max].
std::optional<FigureSeries> psd_line(const system::ChannelTable& s, const std::string& channel,
                                     const PsdRequest& r, double f_max, const std::string& title) {
  if (!s.has(channel) || s.channels.at(0).values.size() < 2) return std::nullopt;
  const auto& t = s.channels.at(0).values;
  const std::vector<double> tail = s.values_from(channel, r.from);
  const double dt = t[1] - t[0];
  const std::size_t L = metrics::segment_samples_for(r.segment_s, dt, tail.size());
  if (L < 8) return std::nullopt;
  const auto psd = metrics::welch_psd(tail, dt, {L, r.overlap});
  FigureSeries line;
  line.title = title;
  for (std::size_t k = 1; k < psd.f.size() && psd.f[k] <= f_max; ++k)
    if (psd.value[k] > 0.0) {
      line.x.push_back(psd.f[k]);
      line.y.push_back(psd.value[k]);
    }
  return line;
}

struct FigureSpec {
  const char* name;     // file stem
  const char* label;    // "Fig. 11a: …"
  const char* channel;  // after "carK."
  const char* ylabel;
  double f_max;         // Hz: the paper's range
};
constexpr FigureSpec kFigures[4] = {
    {"v2_floor_az_psd", "Fig. 11a: car-body vertical acceleration PSD above bogie 1", "body.floor1.az",
     "PSD [(m/s2)^2/Hz]", 20.0},
    {"v2_floor_ay_psd", "Fig. 11b: car-body lateral acceleration PSD above bogie 1", "body.floor1.ay",
     "PSD [(m/s2)^2/Hz]", 20.0},
    {"v2_wheel_P_psd", "Fig. 12a: first left wheel's vertical force PSD", "ws1.L.P", "PSD [N^2/Hz]",
     2000.0},
    {"v2_wheel_Q_psd", "Fig. 12b: first left wheel's lateral force PSD", "ws1.L.Q", "PSD [N^2/Hz]",
     2000.0},
};

std::optional<Figure> spectrum_figure(const FigureSpec& spec, const Folders& f,
                                      const system::ChannelTable& ttm, const system::ChannelTable& vtm) {
  const auto r = request_for(f.ttm, fmt::format("car1.{}", spec.channel));
  if (!r) return std::nullopt;
  Figure fig;
  fig.name = spec.name;
  fig.title = fmt::format("{} ({})", spec.label, f.ttm.base_id);
  fig.xlabel = "frequency [Hz]";
  fig.ylabel = spec.ylabel;
  fig.logx = fig.logy = true;
  const auto add = [&](const system::ChannelTable& s, int car, const std::string& title) {
    if (auto line = psd_line(s, fmt::format("car{}.{}", car, spec.channel), *r, spec.f_max, title))
      fig.series.push_back(*line);
  };
  add(vtm, 1, "VTM");
  add(ttm, 1, "TTM leading (car 1)");
  add(ttm, 4, "TTM middle (car 4)");
  add(ttm, 8, "TTM trailing (car 8)");
  if (fig.series.size() != 4) return std::nullopt;
  return fig;
}

std::string db(double v) { return fmt::format("{:.1f}", v); }

std::string levels_text(const Table& t, double Levels::*q) {
  return fmt::format("VTM {} dB; TTM {} / {} / {} dB", db(t.at(kVtm).*q), db(t.at(1).*q),
                     db(t.at(4).*q), db(t.at(8).*q));
}

bool vtm_above_every_car(const Table& t, double Levels::*q) {
  return std::all_of(std::begin(kTtmCars), std::end(kTtmCars),
                     [&](int k) { return t.at(kVtm).*q > t.at(k).*q; });
}

// Whether car `car` has the highest value of q among the TTM's cars 1, 4, 8 (lowest with `lowest`).
bool car_extreme(const Table& t, double Levels::*q, int car, bool lowest) {
  return std::all_of(std::begin(kTtmCars), std::end(kTtmCars), [&](int k) {
    return k == car || (lowest ? t.at(car).*q < t.at(k).*q : t.at(car).*q > t.at(k).*q);
  });
}

bool close_to_vtm(const Table& t, double Levels::*q) {
  return std::all_of(std::begin(kTtmCars), std::end(kTtmCars),
                     [&](int k) { return std::abs(t.at(k).*q - t.at(kVtm).*q) <= kCloseDb; });
}

// Why a claim may fail here that the paper's run met (docs/model.md §9 V2), for a failing row.
constexpr const char* kLikelyReason =
    "; does not hold here — likely reasons: our track is synthesized from the spectrum (seed 2014) "
    "where the paper's is its own sample (above 100 Hz the paper's measured track has short-wave "
    "content ours lacks, docs/model.md §9), and the inter-car parameters are estimates whose "
    "diaphragm leaves the 8-car train a lateral mode at its tail with negative damping at "
    "350 km/h (docs/model.md §5)";

ClaimRow row(const std::string& claim, const std::string& paper, const std::string& ours, bool holds,
             const std::string& note) {
  return {claim, paper, ours, holds, holds ? note : note + kLikelyReason};
}

std::vector<ClaimRow> claims(const Table& t, const std::string& provenance) {
  const std::string cars = "TTM cars 1 / 4 / 8 (leading / middle / trailing)";
  std::vector<ClaimRow> rows;
  rows.push_back(row("The VTM's car-body vertical PSD lies above the TTM's at 1–3 Hz", "VTM > TTM",
                     levels_text(t, &Levels::az_1_3), vtm_above_every_car(t, &Levels::az_1_3),
                     fmt::format("mean PSD line over 1–3 Hz, VTM against each of {}; {}", cars,
                                 provenance)));
  rows.push_back(row("The VTM's car-body lateral PSD lies above the TTM's below 4 Hz", "VTM > TTM",
                     levels_text(t, &Levels::ay_below_4), vtm_above_every_car(t, &Levels::ay_below_4),
                     fmt::format("mean PSD line over 0.25–4 Hz, VTM against each of {}; {}", cars,
                                 provenance)));
  rows.push_back(row("The middle car's vertical PSD is the lowest of the train at 1–3 Hz", "car 4 lowest",
                     levels_text(t, &Levels::az_1_3), car_extreme(t, &Levels::az_1_3, 4, true),
                     fmt::format("mean PSD line over 1–3 Hz among {}; {}", cars, provenance)));
  rows.push_back(row("The vertical acceleration PSD peaks in the trailing car", "car 8 highest peak",
                     levels_text(t, &Levels::az_peak), car_extreme(t, &Levels::az_peak, 8, false),
                     fmt::format("largest PSD line over 0.25–20 Hz among {} (the paper: \"often\"); {}",
                                 cars, provenance)));
  rows.push_back(row("The lateral acceleration PSD peaks in the leading car", "car 1 highest peak",
                     levels_text(t, &Levels::ay_peak), car_extreme(t, &Levels::ay_peak, 1, false),
                     fmt::format("largest PSD line over 0.25–20 Hz among {}; {}", cars, provenance)));
  rows.push_back(row("The wheel–rail force PSDs of VTM and TTM are close below 100 Hz", "close",
                     "P: " + levels_text(t, &Levels::p_low) + "; Q: " + levels_text(t, &Levels::q_low),
                     close_to_vtm(t, &Levels::p_low) && close_to_vtm(t, &Levels::q_low),
                     fmt::format("holds when the mean PSD line over 1–100 Hz of each of {} is within "
                                 "{:g} dB of the VTM's, vertical (P) and lateral (Q); {}",
                                 cars, kCloseDb, provenance)));
  rows.push_back(row("At high frequency the VTM's wheel–rail force PSDs lie above the TTM's", "VTM > TTM",
                     "P: " + levels_text(t, &Levels::p_high) + "; Q: " + levels_text(t, &Levels::q_high),
                     vtm_above_every_car(t, &Levels::p_high) && vtm_above_every_car(t, &Levels::q_high),
                     fmt::format("mean PSD line over 100–2000 Hz, VTM against each of {}, P and Q; {}",
                                 cars, provenance)));
  return rows;
}

std::string provenance_of(const Folders& f, const SeriesSource& source) {
  const auto r = request_for(f.ttm, "car1.body.floor1.az");
  const std::string welch =
      r ? fmt::format("Welch PSD after t = {:g} s (the run-in), {:g} s periodic-Hann segments, "
                      "{:.0f} % overlap (Δf = {:g} Hz)",
                      r->from, r->segment_s, 100.0 * r->overlap, 1.0 / r->segment_s)
        : std::string("Welch PSD");
  return fmt::format("{} ({}) and its variant vtm, {} folders: {}; band levels in dB re 1 unit²/Hz "
                     "from their metrics.csv",
                     f.ttm.base_id, f.ttm.description, source.name, welch);
}

}  // namespace v2_spectra_internal
}  // namespace

Report v2_spectra_section(const std::string& out_dir, const SeriesSource& source) {
  using namespace v2_spectra_internal;
  Report r;
  const auto f = find_folders(source, r.notes);
  if (!f) return r;
  const std::string provenance = provenance_of(*f, source);
  const std::string dir = (fs::path(out_dir) / "v2").string();
  fs::create_directories(dir);
  const fs::path ttm_series = f->ttm_dir / "series.csv", vtm_series = f->vtm_dir / "series.csv";
  if (fs::exists(ttm_series) && fs::exists(vtm_series)) {
    const auto ttm = read_channel_csv(ttm_series.string());
    const auto vtm = read_channel_csv(vtm_series.string());
    for (const auto& spec : kFigures) {
      const auto fig = spectrum_figure(spec, *f, ttm, vtm);
      if (!fig) {
        r.notes.push_back(fmt::format("V2: {} not drawn: a channel or its [[metrics.psd]] request "
                                      "is missing, or the record is too short", spec.label));
        continue;
      }
      const auto files = write_figure(*fig, dir);
      r.figures.push_back({spec.label, files.png, files.svg,
                           fmt::format("{}; VTM and the TTM's cars 1, 4, 8", provenance)});
    }
  } else {
    r.notes.push_back(fmt::format("V2: no series.csv in {} and {}: the spectra are not drawn",
                                  f->ttm_dir.string(), f->vtm_dir.string()));
  }
  ClaimsTable c;
  c.title = "V2 (Figs. 11–12): car-body and wheel–rail force spectra, VTM and TTM";
  c.source = "the paper §4 (Figs. 11–12) and its conclusions";
  c.rows = claims(read_levels(*f), provenance);
  r.claims.push_back(c);
  return r;
}

}  // namespace ttdyn::harness::report
