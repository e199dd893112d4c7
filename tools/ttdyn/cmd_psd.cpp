// `ttdyn psd`: Welch power spectral density of one channel of a CSV file (docs/model.md §9, §12;
// model/metrics/spectrum.hpp). Sampled against time (t[s] column or --rate) the density is in
// unit²/Hz; sampled against distance (an s[m] abscissa and no t[s]) it is in unit² per cycle/m.
#include <cmath>
#include <iostream>
#include <memory>
#include <string>

#include <fmt/format.h>

#include "model/metrics/spectrum.hpp"
#include "tools/harness/input_error.hpp"
#include "tools/harness/io/channel_csv.hpp"
#include "tools/ttdyn/command_registry.hpp"

namespace ttdyn::cli::cmd_psd {

using ttdyn::harness::InputError;
using ttdyn::harness::where;

struct Options {
  std::string in, column;
  double segment = 4.0, overlap = 0.5, rate_hz = 0.0;
  bool csv = false;
};

// Uniform step of an abscissa column (to 1e-3 of a step; the CSV's %.10e values are far finer).
double uniform_step(const std::vector<double>& x, const std::string& file, const std::string& key) {
  if (x.size() < 2) throw InputError(where(file, 0, key) + ": fewer than 2 rows");
  const double h = (x.back() - x.front()) / static_cast<double>(x.size() - 1);
  if (!(h > 0.0)) throw InputError(where(file, 0, key) + ": abscissa does not increase");
  for (std::size_t i = 1; i < x.size(); ++i)
    if (std::abs(x[i] - x[i - 1] - h) > 1e-3 * h)
      throw InputError(where(file, 0, key) +
                       fmt::format(": sampling is not uniform (row {} steps {:.6g}, mean {:.6g})", i + 1,
                                   x[i] - x[i - 1], h));
  return h;
}

int run(const Options& o) {
  const auto table = ttdyn::harness::read_channel_csv(o.in);
  if (!table.has(o.column))
    throw InputError(where(o.in, 0, "--column") + ": no column named '" + o.column + "'");
  double h = 0.0;
  bool distance = false;
  if (o.rate_hz > 0.0) {
    h = 1.0 / o.rate_hz;
  } else if (table.has("t")) {
    h = uniform_step(table["t"].values, o.in, "t[s]");
  } else if (table.has("s")) {
    h = uniform_step(table["s"].values, o.in, "s[m]");
    distance = true;
  } else {
    throw InputError(where(o.in, 0, "t[s]") + ": no t[s] or s[m] column; give the sample rate with --rate");
  }
  const auto& x = table[o.column].values;
  ttdyn::metrics::WelchParameters p;
  p.segment_samples = ttdyn::metrics::segment_samples_for(o.segment, h, x.size());
  p.overlap = o.overlap;
  const auto S = ttdyn::metrics::welch_psd(x, h, p);

  const std::string unit = table[o.column].unit;
  if (o.csv) {
    std::cout << (distance ? "f_cyc_per_m,psd\n" : "f_Hz,psd\n");
    for (std::size_t k = 0; k < S.f.size(); ++k) std::cout << fmt::format("{:.10e},{:.10e}\n", S.f[k], S.value[k]);
  } else {
    std::size_t kmax = 1;
    for (std::size_t k = 1; k < S.f.size(); ++k)
      if (S.value[k] > S.value[kmax]) kmax = k;
    const char* fu = distance ? "cycles/m" : "Hz";
    std::cout << fmt::format(
        "Welch PSD of {} [{}]: {} lines, Δf = {:.6g} {}, segment {} samples ({:.6g} {}), overlap {:.2f}\n"
        "  variance (Σ S Δf) = {:.6g} [({})²]; largest line at {:.6g} {}: {:.6g} [({})² per {}]\n",
        o.column, unit, S.f.size(), S.f[1], fu, p.segment_samples, static_cast<double>(p.segment_samples) * h,
        distance ? "m" : "s", o.overlap, ttdyn::metrics::band_power(S, 0.0, 1e300), unit, S.f[kmax], fu,
        S.value[kmax], unit, fu);
  }
  return ttdyn::cli::exit_ok;
}

const bool registered = ttdyn::cli::register_command(
    "psd", "Welch power spectral density of a channel of a CSV file",
    [](CLI::App& sub) -> ttdyn::cli::Runner {
      auto o = std::make_shared<Options>();
      sub.add_option("--in", o->in, "channel CSV file (header name[unit])")->required();
      sub.add_option("--column", o->column, "channel name, e.g. car1.body.az")->required();
      sub.add_option("--segment-s", o->segment,
                     "segment length in abscissa units (s, or m for an s[m] abscissa); limited to the record")
          ->capture_default_str()
          ->check(CLI::PositiveNumber);
      sub.add_option("--overlap", o->overlap, "overlap of consecutive segments, fraction in [0, 1)")
          ->capture_default_str()
          ->check(CLI::Range(0.0, 0.99));
      sub.add_option("--rate", o->rate_hz, "sample rate [Hz] (default: from the t[s] column)")
          ->check(CLI::PositiveNumber);
      sub.add_flag("--csv", o->csv, "print f_Hz,psd (f_cyc_per_m,psd for distance signals)");
      return [o]() -> int { return run(*o); };
    });

}  // namespace ttdyn::cli::cmd_psd
