// `ttdyn sperling`: Sperling ride index of one acceleration channel of a CSV file (docs/model.md §9, §12;
// model/metrics/sperling.hpp). The sample step comes from the time column t[s] or from --rate.
#include <cmath>
#include <iostream>
#include <memory>
#include <string>

#include <fmt/format.h>

#include "model/metrics/sperling.hpp"
#include "model/metrics/sperling_filter.hpp"
#include "tools/harness/input_error.hpp"
#include "tools/harness/io/channel_csv.hpp"
#include "tools/ttdyn/command_registry.hpp"

namespace ttdyn::cli::cmd_sperling {

using ttdyn::harness::InputError;
using ttdyn::harness::where;

struct Options {
  std::string in, column, direction, method = "spectral";
  double window_s = 5.0;
  double rate_hz = 0.0;
  bool json = false;
};

// Step of the time column t[s], which must be uniform (to 1e-3 of a step: the CSV's %.10e values
// carry ~1e-10 relative error of t, far below that).
double time_step(const ttdyn::system::ChannelTable& table, const std::string& file) {
  if (!table.has("t"))
    throw InputError(where(file, 0, "t[s]") + ": no time column; give the sample rate with --rate");
  const auto& t = table["t"].values;
  if (t.size() < 2) throw InputError(where(file, 0, "t[s]") + ": fewer than 2 rows");
  const double h = (t.back() - t.front()) / static_cast<double>(t.size() - 1);
  if (!(h > 0.0)) throw InputError(where(file, 0, "t[s]") + ": time does not increase");
  for (std::size_t i = 1; i < t.size(); ++i)
    if (std::abs(t[i] - t[i - 1] - h) > 1e-3 * h)
      throw InputError(where(file, 0, "t[s]") +
                       fmt::format(": sampling is not uniform (row {} steps {:.6g} s, mean {:.6g} s)",
                                   i + 1, t[i] - t[i - 1], h));
  return h;
}

// JSON string body: escapes the characters a path or channel name could carry.
std::string json_escape(const std::string& in) {
  std::string out;
  for (char c : in) {
    if (c == '"' || c == '\\') out += '\\';
    if (static_cast<unsigned char>(c) < 0x20) {
      out += fmt::format("\\u{:04x}", static_cast<int>(c));
      continue;
    }
    out += c;
  }
  return out;
}

int run(const Options& o) {
  const auto table = ttdyn::harness::read_channel_csv(o.in);
  if (!table.has(o.column))
    throw InputError(where(o.in, 0, "--column") + ": no column named '" + o.column + "'");
  const double dt = o.rate_hz > 0.0 ? 1.0 / o.rate_hz : time_step(table, o.in);
  const auto dir = o.direction == "vertical" ? ttdyn::metrics::RideDirection::vertical
                                             : ttdyn::metrics::RideDirection::lateral;
  ttdyn::metrics::SperlingOptions opt;
  opt.window_s = o.window_s;
  opt.method = o.method == "filter" ? ttdyn::metrics::SperlingMethod::filter
                                    : ttdyn::metrics::SperlingMethod::spectral;
  const auto& a = table[o.column].values;
  const auto r = o.method == "filter-time" ? ttdyn::metrics::sperling_filter_form_time_domain(a, dt, dir, opt)
                                           : ttdyn::metrics::sperling_index(a, dt, dir, opt);

  if (o.json) {
    std::string w;
    for (std::size_t i = 0; i < r.window_W.size(); ++i) w += fmt::format("{}{:.10g}", i ? ", " : "", r.window_W[i]);
    std::string s;
    for (std::size_t i = 0; i < r.window_start_s.size(); ++i)
      s += fmt::format("{}{:.10g}", i ? ", " : "", r.window_start_s[i]);
    std::cout << fmt::format(
        "{{\"file\": \"{}\", \"column\": \"{}\", \"direction\": \"{}\", \"method\": \"{}\", "
        "\"window_s\": {:.10g}, \"dt_s\": {:.10g}, \"W\": {:.10g}, \"W_windows\": [{}], "
        "\"window_start_s\": [{}]}}\n",
        json_escape(o.in), json_escape(o.column), o.direction, o.method, o.window_s, dt, r.W_max, w, s);
  } else {
    std::cout << fmt::format("Sperling index ({}, {} form, {} s windows, dt = {:.6g} s): W = {:.3f}\n",
                             o.direction, o.method, o.window_s, dt, r.W_max);
    for (std::size_t i = 0; i < r.window_W.size(); ++i)
      std::cout << fmt::format("  window {:3d}  t = {:8.3f} s  W = {:.3f}\n", i + 1, r.window_start_s[i],
                               r.window_W[i]);
  }
  return ttdyn::cli::exit_ok;
}

const bool registered = ttdyn::cli::register_command(
    "sperling", "Sperling ride index (GB 5599) of an acceleration channel of a CSV file",
    [](CLI::App& sub) -> ttdyn::cli::Runner {
      auto o = std::make_shared<Options>();
      sub.add_option("--in", o->in, "channel CSV file (header name[unit])")->required();
      sub.add_option("--column", o->column, "acceleration channel [m/s2], e.g. car1.body.ay")->required();
      sub.add_option("--direction", o->direction, "weighting: lateral or vertical")
          ->required()
          ->check(CLI::IsMember({"lateral", "vertical"}));
      sub.add_option("--window-s", o->window_s, "window length [s]: 5 (GB/T 5599-2019) or 18 (GB 5599-85)")
          ->capture_default_str()
          ->check(CLI::PositiveNumber);
      sub.add_option("--rate", o->rate_hz, "sample rate [Hz] (default: from the t[s] column)")
          ->check(CLI::PositiveNumber);
      sub.add_option("--method", o->method,
                     "spectral (GB 5599, default); filter (B(f) applied to each window's spectrum); "
                     "filter-time (B(f) as a causal filter, then RMS per window)")
          ->capture_default_str()
          ->check(CLI::IsMember({"spectral", "filter", "filter-time"}));
      sub.add_flag("--json", o->json, "machine-readable output");
      return [o]() -> int { return run(*o); };
    });

}  // namespace ttdyn::cli::cmd_sperling
