// ttdyn irregularity — synthesize a random track from a spectrum and write it as CSV, or read a
// measured irregularity file; either way report its RMS and PSD (third-octave bands), against the
// target spectrum when one is named (docs/model.md §8, §12).
//
//   ttdyn irregularity --spectrum chinese-hsr --length 5000 --seed 7 [--band 2:200] [--ds 0.25] --out FILE
//   ttdyn irregularity --from FILE [--spectrum NAME] [--band 2:200] [--ds 0.25] [--check] [--json]
//
// Output columns: s[m], left_vertical[m], right_vertical[m], left_lateral[m], right_lateral[m],
// vertical_profile[m], alignment[m], cross_level[m], gauge[m]. Signs (docs/model.md §3): vertical + = dip
// (z down), lateral + = right; cross_level = z_R − z_L (+ = left rail high), gauge = y_R − y_L
// (+ = wider). For the German spectra cross_level is the rail-height difference 2b·θ_c (m, b = 0.75 m)
// of the published cross-level angle θ_c.
#include <algorithm>
#include <cmath>
#include <iostream>
#include <memory>
#include <optional>

#include <fmt/format.h>

#include "model/excitation/measured_irregularity.hpp"
#include "model/excitation/random_track.hpp"
#include "model/excitation/track_spectra.hpp"
#include "model/system/channel_table.hpp"
#include "tools/harness/excitation/irregularity_report.hpp"
#include "tools/harness/excitation/measured_irregularity_csv.hpp"
#include "tools/harness/excitation/random_track_csv.hpp"
#include "tools/harness/input_error.hpp"
#include "tools/harness/io/atomic_file.hpp"
#include "tools/harness/io/channel_csv.hpp"
#include "tools/harness/io/json_text.hpp"
#include "tools/ttdyn/command_registry.hpp"

namespace ttdyn::cli::cmd_irregularity {

namespace ex = ttdyn::excitation;
namespace hn = ttdyn::harness;

struct Options {
  std::string spectrum, band = "2:200", out, from, psd_out;
  double length = 0.0, ds = 0.25;
  std::uint64_t seed = 1;
  bool seed_given = false, ds_given = false, json = false, csv = false, check = false;
};

// Band tolerances of `--check`, the acceptance criteria (issue 8, docs/model.md §8).
constexpr double kBandTolerance = 0.20, kRmsTolerance = 0.10;
constexpr std::size_t kMinBins = 4;

std::pair<double, double> parse_band(const std::string& text) {
  const auto colon = text.find(':');
  double a = 0.0, b = 0.0;
  try {
    if (colon == std::string::npos) throw std::invalid_argument("no colon");
    std::size_t ia = 0, ib = 0;
    a = std::stod(text.substr(0, colon), &ia);
    b = std::stod(text.substr(colon + 1), &ib);
    if (ia != colon || ib != text.size() - colon - 1) throw std::invalid_argument("trailing text");
  } catch (const std::exception&) {
    throw hn::InputError("--band: '" + text + "' is not SHORTEST:LONGEST wavelength in m (e.g. 2:200)");
  }
  if (!(a > 0.0 && b > a))
    throw hn::InputError("--band: need 0 < shortest < longest wavelength, got '" + text + "'");
  return {a, b};
}

void print_report(const hn::IrregularityReport& r, const std::string& source, bool json, bool csv) {
  const char* names[4] = {"vertical_profile", "alignment", "cross_level", "gauge"};
  if (csv) {  // the third-octave band table, SI: n in 1/m, PSD in m²/(1/m)
    std::cout << "n_lo[1/m],n_hi[1/m],bins[-]";
    for (const char* n : names) std::cout << fmt::format(",{0}[m2/(1/m)],{0}.target[m2/(1/m)]", n);
    std::cout << "\n";
    for (const auto& b : r.bands) {
      std::cout << fmt::format("{:.10e},{:.10e},{}", b.n_lo, b.n_hi, b.bins);
      for (std::size_t i = 0; i < 4; ++i) std::cout << fmt::format(",{:.10e},{:.10e}", b.estimate[i], b.target[i]);
      std::cout << "\n";
    }
    return;
  }
  if (json) {
    std::string s = fmt::format("{{\"source\": {}, \"ds\": {}, \"length\": {}, \"band\": [{}, {}], "
                                "\"segment_samples\": {}, \"segments\": {}, \"components\": {{",
                                hn::json_string(source), hn::json_number(r.ds),
                                hn::json_number(r.length), hn::json_number(1.0 / r.n_hi),
                                hn::json_number(1.0 / r.n_lo), r.segment_samples, r.segments);
    for (std::size_t i = 0; i < 4; ++i) {
      s += fmt::format("{}\"{}\": {{\"rms_m\": {}, \"band_rms_m\": {}, \"target_rms_m\": {}, \"bands\": [",
                       i ? ", " : "", names[i], hn::json_number(r.rms[i]), hn::json_number(r.band_rms[i]),
                       hn::json_number(r.target_rms[i]));
      for (std::size_t k = 0; k < r.bands.size(); ++k) {
        const auto& b = r.bands[k];
        s += fmt::format("{}{{\"n_lo\": {}, \"n_hi\": {}, \"bins\": {}, \"psd\": {}, \"target\": {}}}",
                         k ? ", " : "", hn::json_number(b.n_lo), hn::json_number(b.n_hi), b.bins,
                         hn::json_number(b.estimate[i]), hn::json_number(b.target[i]));
      }
      s += "]}";
    }
    std::cout << s << "}}\n";
    return;
  }
  std::cout << fmt::format("{}: {:.1f} m at ds = {:g} m; Welch PSD, Hann, {} segments of {} samples "
                           "({:.0f} m), band {:g}–{:g} m\n",
                           source, r.length, r.ds, r.segments, r.segment_samples,
                           static_cast<double>(r.segment_samples) * r.ds, 1.0 / r.n_hi, 1.0 / r.n_lo);
  std::cout << "component          rms [mm]   band rms [mm]" << (r.has_target ? "   target rms [mm]   ratio" : "")
            << "\n";
  for (std::size_t i = 0; i < 4; ++i) {
    std::cout << fmt::format("{:<17}  {:9.4f}   {:13.4f}", names[i], 1e3 * r.rms[i], 1e3 * r.band_rms[i]);
    if (r.has_target)
      std::cout << fmt::format("   {:15.4f}   {:5.3f}", 1e3 * r.target_rms[i], r.rms[i] / r.target_rms[i]);
    std::cout << "\n";
  }
  std::cout << "\nthird-octave band PSD [mm²/(1/m)]" << (r.has_target ? " (estimate / target)" : "") << "\n";
  std::cout << "  n [1/m]          bins";
  for (const char* n : names) std::cout << fmt::format("  {:>22}", n);
  std::cout << "\n";
  for (const auto& b : r.bands) {
    std::cout << fmt::format("  {:.4f}–{:.4f}  {:4}", b.n_lo, b.n_hi, b.bins);
    for (std::size_t i = 0; i < 4; ++i) {
      if (r.has_target)
        std::cout << fmt::format("  {:10.3e} / {:9.3e}", 1e6 * b.estimate[i], 1e6 * b.target[i]);
      else
        std::cout << fmt::format("  {:22.3e}", 1e6 * b.estimate[i]);
    }
    std::cout << "\n";
  }
}

void write_psd_csv(const hn::IrregularityReport& r, const std::string& path) {
  ttdyn::system::ChannelTable t;
  t.channels.push_back({"n", "1/m", r.psd[0].n});
  for (ex::Component c : ex::all_components)
    t.channels.push_back({ex::component_name(c), "m2/(1/m)", r.psd[static_cast<std::size_t>(c)].psd});
  hn::write_channel_csv(path, t);
}

int run(const Options& o) {
  if (o.json && o.csv) throw hn::InputError("--json and --csv: choose one");
  const auto [lmin, lmax] = parse_band(o.band);
  std::unique_ptr<ex::TrackSpectrum> spectrum;
  if (!o.spectrum.empty()) spectrum = ex::make_track_spectrum(o.spectrum);
  if (o.spectrum == "chinese-hsr" && (lmin < 2.0 || lmax > 200.0))
    std::cerr << "ttdyn irregularity: note: the TB/T 3352-2014 fits are published for 2–200 m; "
                 "outside that the power laws are extrapolated\n";
  hn::IrregularityReport report;
  std::string source;

  if (!o.from.empty()) {
    if (!o.out.empty() || o.length > 0.0 || o.seed_given)
      throw hn::InputError("--from reads a file: --out, --length and --seed do not apply");
    const auto data = hn::read_measured_irregularity_csv(o.from);
    const ex::MeasuredIrregularity m(data);
    // Resampled at ds by the Hermite table (exact at the file's own nodes when it is uniform at
    // ds). Without --ds: the file's median spacing, so that no content above its own Nyquist
    // frequency is folded back and none is invented.
    double ds = o.ds;
    if (!o.ds_given) {
      std::vector<double> steps(data.s.size() - 1);
      for (std::size_t i = 0; i + 1 < data.s.size(); ++i) steps[i] = data.s[i + 1] - data.s[i];
      std::nth_element(steps.begin(), steps.begin() + static_cast<long>(steps.size() / 2), steps.end());
      ds = std::round(steps[steps.size() / 2] * 1e9) * 1e-9;  // drop the decimal-to-binary noise
    }
    report = hn::analyse_irregularity(hn::sample_components(m, m.first(), m.last(), ds),
                                      spectrum.get(), lmin, lmax);
    source = o.from;
  } else {
    if (!spectrum) throw hn::InputError("--spectrum is required (or --from FILE)");
    if (o.out.empty()) throw hn::InputError("--out FILE is required when synthesizing");
    if (!(o.length > 0.0)) throw hn::InputError("--length must be > 0 (m)");
    ex::RandomTrackSettings st;
    st.min_wavelength = lmin;
    st.max_wavelength = lmax;
    st.length = o.length;
    st.ds = o.ds;
    st.seed = o.seed;
    const ex::RandomTrack track(*spectrum, st);
    hn::ComponentSamples smp;
    hn::write_file_atomically(o.out, hn::random_track_csv_text(track, o.spectrum, &smp));
    report = hn::analyse_irregularity(smp, spectrum.get(), lmin, lmax);
    source = o.out;
  }
  if (!o.psd_out.empty()) write_psd_csv(report, o.psd_out);
  print_report(report, source, o.json, o.csv);
  if (o.check) {
    if (!spectrum) throw hn::InputError("--check needs --spectrum (the target)");
    std::string why;
    if (!report.matches_target(kBandTolerance, kRmsTolerance, kMinBins, &why)) {
      std::cerr << "ttdyn irregularity: check failed (bands ±20 %, rms ±10 %):\n" << why;
      return ttdyn::cli::exit_check_failed;
    }
    if (!o.json && !o.csv) std::cout << "check: every band within ±20 % and every rms within ±10 % of the target\n";
  }
  return ttdyn::cli::exit_ok;
}

const bool registered = ttdyn::cli::register_command(
    "irregularity", "Synthesize a random track from a spectrum (or read a measured file) and report its PSD",
    [](CLI::App& sub) -> ttdyn::cli::Runner {
      auto opt = std::make_shared<Options>();
      sub.add_option("--spectrum", opt->spectrum, "chinese-hsr | german-low | german-high")
          ->check(CLI::IsMember({"chinese-hsr", "german-low", "german-high"}));
      sub.add_option("--length", opt->length, "track length to synthesize [m]");
      sub.add_option("--seed", opt->seed, "random seed (same seed → same track)")
          ->each([opt](const std::string&) { opt->seed_given = true; });
      sub.add_option("--band", opt->band, "wavelength band SHORTEST:LONGEST [m] (default 2:200)");
      sub.add_option("--ds", opt->ds, "sample spacing [m] (default 0.25; with --from: the file's median spacing)")
          ->each([opt](const std::string&) { opt->ds_given = true; });
      sub.add_option("--out", opt->out, "CSV file to write");
      sub.add_option("--from", opt->from, "read a measured irregularity CSV instead of synthesizing");
      sub.add_option("--psd-out", opt->psd_out, "also write the Welch PSD of the components as CSV");
      sub.add_flag("--check", opt->check,
                   "exit 1 unless every third-octave band is within 20 % and every rms within 10 % "
                   "of --spectrum");
      sub.add_flag("--json", opt->json, "print the report as JSON");
      sub.add_flag("--csv", opt->csv, "print the third-octave band table as CSV (SI; target columns nan without --spectrum)");
      return [opt]() -> int { return run(*opt); };
    });

}  // namespace ttdyn::cli::cmd_irregularity
