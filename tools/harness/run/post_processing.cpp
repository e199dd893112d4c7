#include "tools/harness/run/post_processing.hpp"

#include <stdexcept>

#include <fmt/format.h>

#include "model/metrics/sperling.hpp"
#include "model/metrics/wheel_rail_safety.hpp"
#include "tools/harness/input_error.hpp"
#include "tools/harness/run/run_output.hpp"

namespace ttdyn::harness {
namespace {

struct SperlingRequest {
  std::string key, channel, direction;
  double window_s = 5.0, from = 0.0;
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

const std::vector<double>& channel_of(const ParamTree& tree, const std::string& key,
                                      const system::ChannelTable& series, const std::string& name) {
  if (!series.has(name))
    throw InputError(fmt::format("{}: no output channel '{}'", tree.where(key), name));
  return series[name].values;
}

}  // namespace

FullRateMetrics::FullRateMetrics(const ParamTree& tree, const system::ChannelTable& layout) {
  for (const auto& r : safety_requests(tree)) {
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

void validate_post_processing(const ParamTree& tree) {
  (void)sperling_requests(tree);
  (void)safety_requests(tree);
}

void post_process(const ParamTree& tree, const system::ChannelTable& series,
                  const std::vector<metrics::SafetyMaxima>& full_rate_safety,
                  system::ChannelTable& metrics) {
  for (const auto& r : sperling_requests(tree)) {
    if (!series.has(r.channel))
      throw InputError(fmt::format("{}: no output channel '{}'", tree.where(r.key + ".channel"),
                                   r.channel));
    const auto& t = series.channels.at(0).values;
    const auto& a = series[r.channel].values;
    std::vector<double> tail;
    for (std::size_t i = 0; i < t.size(); ++i)
      if (t[i] >= r.from) tail.push_back(a[i]);
    if (t.size() < 2) throw InputError(fmt::format("{}: record too short", tree.where(r.key + ".channel")));
    const double dt = t[1] - t[0];
    const auto dir = r.direction == "vertical" ? metrics::RideDirection::vertical
                                               : metrics::RideDirection::lateral;
    metrics::SperlingResult res;
    try {
      res = metrics::sperling_index(tail, dt, dir, {r.window_s, metrics::SperlingMethod::spectral});
    } catch (const std::invalid_argument& e) {
      throw InputError(fmt::format("{}: {}", tree.where(r.key + ".channel"), e.what()));
    }
    add_metric(metrics, r.channel + ".sperling_" + r.direction, "-", res.W_max);
  }
  const auto safety = safety_requests(tree);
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
