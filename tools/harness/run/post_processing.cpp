#include "tools/harness/run/post_processing.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

#include "model/metrics/spectrum.hpp"
#include "model/metrics/sperling.hpp"
#include "model/metrics/wheel_rail_safety.hpp"
#include "tools/harness/input_error.hpp"
#include "tools/harness/run/channel_glob.hpp"
#include "tools/harness/run/run_output.hpp"

namespace ttdyn::harness {
namespace {

struct SperlingRequest {
  std::string key, channel, direction;  // channel: a name or a pattern (channel_glob.hpp)
  double window_s = 5.0, from = 0.0;
  bool per_car = false;
};

std::vector<SperlingRequest> sperling_requests(const ParamTree& t) {
  std::vector<SperlingRequest> out;
  const std::size_t n = t.count_elements("metrics.sperling");
  for (std::size_t i = 0; i < n; ++i) {
    const std::string k = fmt::format("metrics.sperling.{}", i);
    SperlingRequest r;
    r.key = k;
    r.channel = t.text(k + ".channel");
    r.direction = t.text(k + ".direction", {"vertical", "lateral"});
    r.window_s = t.number_or(k + ".window_s", 5.0, Range::positive());
    r.from = t.number_or(k + ".from", 0.0, Range::non_negative());
    r.per_car = t.flag_or(k + ".per_car", false);
    out.push_back(r);
  }
  return out;
}

struct SafetyRequest {
  std::string key, prefix;
  int wheelsets = 4;
  double cutoff_hz = 0.0, from = 0.0;
};

std::vector<SafetyRequest> safety_requests(const ParamTree& t) {
  std::vector<SafetyRequest> out;
  const std::size_t n = t.count_elements("metrics.safety");
  for (std::size_t i = 0; i < n; ++i) {
    const std::string k = fmt::format("metrics.safety.{}", i);
    SafetyRequest r;
    r.key = k;
    r.prefix = t.text(k + ".prefix");
    r.wheelsets = static_cast<int>(t.integer_or(k + ".wheelsets", 4, Range::between(1, 1000,
        "the wheelsets of one car up to a long train's")));
    r.cutoff_hz = t.number_or(k + ".cutoff_hz", 0.0, Range::non_negative());
    r.from = t.number_or(k + ".from", 0.0, Range::non_negative());
    out.push_back(r);
  }
  return out;
}

std::string wheel_channel(const std::string& prefix, int wheelset, const char* side,
                          const char* force) {
  return fmt::format("{}.ws{}.{}.{}", prefix, wheelset, side, force);
}

// The safety requests with each prefix pattern ("car*") replaced by the prefixes it matches in
// `table` (those with a channel <prefix>.ws1.L.P), in channel order; a plain prefix stays as it is.
std::vector<SafetyRequest> resolved_safety(const ParamTree& tree, const system::ChannelTable& table) {
  std::vector<SafetyRequest> out;
  for (const auto& r : safety_requests(tree)) {
    if (r.prefix.find('*') == std::string::npos) {
      out.push_back(r);
      continue;
    }
    const std::string pattern = wheel_channel(r.prefix, 1, "L", "P");
    const std::string suffix = wheel_channel("", 1, "L", "P");  // ".ws1.L.P"
    std::size_t found = 0;
    for (const auto& c : table.channels)
      if (glob_match(pattern, c.name) && c.name.size() > suffix.size()) {
        SafetyRequest q = r;
        q.prefix = c.name.substr(0, c.name.size() - suffix.size());
        out.push_back(q);
        ++found;
      }
    if (found == 0)
      throw InputError(fmt::format("{}: no output channel matches '{}'", tree.where(r.key + ".prefix"),
                                   pattern));
  }
  return out;
}

// The car of a channel name "carK.…" ("carK"), or "" when it belongs to none.
std::string car_of(const std::string& name) {
  if (name.rfind("car", 0) != 0) return {};
  const auto dot = name.find('.');
  if (dot == std::string::npos || dot == 3) return {};
  for (std::size_t i = 3; i < dot; ++i)
    if (name[i] < '0' || name[i] > '9') return {};
  return name.substr(0, dot);
}

double sperling_of(const ParamTree& tree, const SperlingRequest& r, const system::ChannelTable& series,
                   const std::string& channel) {
  const auto& t = series.channels.at(0).values;
  if (t.size() < 2) throw InputError(fmt::format("{}: record too short", tree.where(r.key + ".channel")));
  const std::vector<double> tail = series.values_from(channel, r.from);
  const auto dir = r.direction == "vertical" ? metrics::RideDirection::vertical
                                             : metrics::RideDirection::lateral;
  try {
    return metrics::sperling_index(tail, t[1] - t[0], dir,
                                   {r.window_s, metrics::SperlingMethod::spectral})
        .W_max;
  } catch (const std::invalid_argument& e) {
    throw InputError(fmt::format("{}: {}: {}", tree.where(r.key + ".channel"), channel, e.what()));
  }
}

// Sperling indices of one request: one per matching channel, or with per_car the largest of each
// car's matching channels (both bogie ends, all windows).
void add_sperling(const ParamTree& tree, const SperlingRequest& r, const system::ChannelTable& series,
                  system::ChannelTable& metrics) {
  std::vector<std::string> matches;
  for (std::size_t i = 1; i < series.channels.size(); ++i)
    if (glob_match(r.channel, series.channels[i].name)) matches.push_back(series.channels[i].name);
  if (matches.empty())
    throw InputError(fmt::format("{}: no output channel {} '{}'", tree.where(r.key + ".channel"),
                                 r.channel.find('*') == std::string::npos ? "named" : "matches",
                                 r.channel));
  const std::string suffix = ".sperling_" + r.direction;
  if (!r.per_car) {
    for (const auto& m : matches) add_metric(metrics, m + suffix, "-", sperling_of(tree, r, series, m));
    return;
  }
  std::vector<std::pair<std::string, double>> cars;  // in the order the cars first match
  for (const auto& m : matches) {
    const std::string car = car_of(m);
    if (car.empty())
      throw InputError(fmt::format("{}: per_car: channel '{}' belongs to no car (carK.…)",
                                   tree.where(r.key + ".per_car"), m));
    const double w = sperling_of(tree, r, series, m);
    auto it = std::find_if(cars.begin(), cars.end(), [&](const auto& c) { return c.first == car; });
    if (it == cars.end()) cars.emplace_back(car, w);
    else it->second = std::max(it->second, w);
  }
  for (const auto& [car, w] : cars) add_metric(metrics, car + suffix, "-", w);
}

std::vector<std::string> matching_channels(const ParamTree& tree, const std::string& key,
                                           const std::string& pattern,
                                           const system::ChannelTable& series) {
  std::vector<std::string> matches;
  for (std::size_t i = 1; i < series.channels.size(); ++i)
    if (glob_match(pattern, series.channels[i].name)) matches.push_back(series.channels[i].name);
  if (matches.empty())
    throw InputError(fmt::format("{}: no output channel {} '{}'", tree.where(key),
                                 pattern.find('*') == std::string::npos ? "named" : "matches",
                                 pattern));
  return matches;
}

// Band levels of one [[metrics.psd]] request, one mean and one peak per matching channel.
void add_psd(const ParamTree& tree, const PsdRequest& r, const system::ChannelTable& series,
             system::ChannelTable& metrics) {
  const auto& t = series.channels.at(0).values;
  for (const auto& name : matching_channels(tree, r.key + ".channel", r.channel, series)) {
    const std::vector<double> tail = series.values_from(name, r.from);
    metrics::BandLevel b;
    try {
      if (t.size() < 2) throw std::invalid_argument("record too short");
      const double dt = t[1] - t[0];
      const std::size_t L = metrics::segment_samples_for(r.segment_s, dt, tail.size());
      b = metrics::band_level(metrics::welch_psd(tail, dt, {L, r.overlap}), r.f_lo, r.f_hi);
    } catch (const std::invalid_argument& e) {
      throw InputError(fmt::format("{}: {}: {}", tree.where(r.key + ".channel"), name, e.what()));
    }
    const std::string stem = name + "." + r.metric_stem();
    add_metric(metrics, stem + "_mean", "dB", 10.0 * std::log10(b.mean));
    add_metric(metrics, stem + "_peak", "dB", 10.0 * std::log10(b.peak));
  }
}

const std::vector<double>& channel_of(const ParamTree& tree, const std::string& key,
                                      const system::ChannelTable& series, const std::string& name) {
  if (!series.has(name))
    throw InputError(fmt::format("{}: no output channel '{}'", tree.where(key), name));
  return series[name].values;
}

}  // namespace

FullRateMetrics::FullRateMetrics(const ParamTree& tree, const system::ChannelTable& layout) {
  for (const auto& r : resolved_safety(tree, layout)) {
    Request q;
    q.from = r.from;
    for (int k = 1; k <= r.wheelsets; ++k)
      for (const char* side : {"L", "R"})
        for (const char* force : {"P", "Q"}) {
          const std::string name = wheel_channel(r.prefix, k, side, force);
          if (!layout.has(name))
            throw InputError(fmt::format("{}: no output channel '{}'",
                                         tree.where(r.key + ".prefix"), name));
          q.columns.push_back(layout.index(name));
        }
    safety_.push_back(std::move(q));
  }
}

void FullRateMetrics::observe(long step, const double* row) {
  const auto sample = static_cast<std::size_t>(step);
  for (auto& q : safety_) {
    if (row[0] < q.from) continue;
    const auto& c = q.columns;
    for (std::size_t w = 0; 4 * w < c.size(); ++w)
      q.tracker.offer(w, sample, row[c[4 * w]], row[c[4 * w + 1]], row[c[4 * w + 2]],
                      row[c[4 * w + 3]]);
  }
}

std::vector<metrics::SafetyMaxima> FullRateMetrics::safety_maxima() const {
  std::vector<metrics::SafetyMaxima> out;
  for (const auto& q : safety_) out.push_back(q.tracker.maxima());
  return out;
}

std::string PsdRequest::metric_stem() const { return fmt::format("psd_{:g}-{:g}Hz", f_lo, f_hi); }

std::vector<PsdRequest> psd_requests(const ParamTree& t) {
  std::vector<PsdRequest> out;
  const std::size_t n = t.count_elements("metrics.psd");
  for (std::size_t i = 0; i < n; ++i) {
    const std::string k = fmt::format("metrics.psd.{}", i);
    PsdRequest r;
    r.key = k;
    r.channel = t.text(k + ".channel");
    const auto band = t.numbers(k + ".band", Range::non_negative());
    if (band.size() != 2 || !(band[1] > band[0]))
      throw InputError(fmt::format("{}: expected [lo, hi] with hi > lo (Hz)", t.where(k + ".band")));
    r.f_lo = band[0];
    r.f_hi = band[1];
    r.from = t.number_or(k + ".from", 0.0, Range::non_negative());
    r.segment_s = t.number_or(k + ".segment_s", 4.0, Range::positive());
    r.overlap = t.number_or(k + ".overlap", 0.5, Range::between(0.0, 0.95,
        "a Welch overlap: 0 (none) up to 95 % of a segment"));
    out.push_back(r);
  }
  return out;
}

void validate_post_processing(const ParamTree& tree) {
  (void)sperling_requests(tree);
  (void)psd_requests(tree);
  (void)safety_requests(tree);
}

void post_process(const ParamTree& tree, const system::ChannelTable& series,
                  const std::vector<metrics::SafetyMaxima>& full_rate_safety,
                  system::ChannelTable& metrics) {
  for (const auto& r : sperling_requests(tree)) add_sperling(tree, r, series, metrics);
  for (const auto& r : psd_requests(tree)) add_psd(tree, r, series, metrics);
  const auto safety = resolved_safety(tree, series);
  if (full_rate_safety.size() != safety.size())
    throw std::logic_error("post_process: one full-rate maximum per safety request expected");
  for (std::size_t i = 0; i < safety.size(); ++i) {
    const auto& r = safety[i];
    std::vector<metrics::WheelsetForceHistory> ws(static_cast<std::size_t>(r.wheelsets));
    for (int k = 0; k < r.wheelsets; ++k) {
      auto& w = ws[static_cast<std::size_t>(k)];
      const std::string key = r.key + ".prefix";
      w.left.P = channel_of(tree, key, series, wheel_channel(r.prefix, k + 1, "L", "P"));
      w.left.Q = channel_of(tree, key, series, wheel_channel(r.prefix, k + 1, "L", "Q"));
      w.right.P = channel_of(tree, key, series, wheel_channel(r.prefix, k + 1, "R", "P"));
      w.right.Q = channel_of(tree, key, series, wheel_channel(r.prefix, k + 1, "R", "Q"));
    }
    metrics::SafetyOptions o;
    o.evaluation_start = r.from;
    o.cutoff_hz = r.cutoff_hz;
    metrics::SafetyResult res;
    try {
      res = metrics::evaluate_wheel_rail_safety(series.channels.at(0).values, ws, o);
    } catch (const std::invalid_argument& e) {
      throw InputError(fmt::format("{}: {}", tree.where(r.key + ".prefix"), e.what()));
    }
    // The unfiltered maxima of every solver step: the series' rows may miss an impact's peak.
    const auto& full = full_rate_safety[i];
    const auto& filtered = r.cutoff_hz > 0.0 ? res.filtered : full;
    add_metric(metrics, r.prefix + ".Q_over_P_max", "-", filtered.q_over_p.value);
    add_metric(metrics, r.prefix + ".dP_over_P_max", "-", filtered.dp_over_p.value);
    add_metric(metrics, r.prefix + ".Q_over_P_max_unfiltered", "-", full.q_over_p.value);
    add_metric(metrics, r.prefix + ".dP_over_P_max_unfiltered", "-", full.dp_over_p.value);
  }
}

}  // namespace ttdyn::harness
