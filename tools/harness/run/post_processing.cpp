#include "tools/harness/run/post_processing.hpp"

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

const std::vector<double>& channel_of(const ParamTree& tree, const std::string& key,
                                      const system::ChannelTable& series, const std::string& name) {
  if (!series.has(name))
    throw InputError(fmt::format("{}: no output channel '{}'", tree.where(key), name));
  return series[name].values;
}

}  // namespace

void validate_post_processing(const ParamTree& tree) {
  (void)sperling_requests(tree);
  (void)safety_requests(tree);
}

void post_process(const ParamTree& tree, const system::ChannelTable& series,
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
  for (const auto& r : safety_requests(tree)) {
    std::vector<metrics::WheelsetForceHistory> ws(static_cast<std::size_t>(r.wheelsets));
    for (int k = 0; k < r.wheelsets; ++k) {
      const std::string base = fmt::format("{}.ws{}.", r.prefix, k + 1);
      auto& w = ws[static_cast<std::size_t>(k)];
      w.left.P = channel_of(tree, r.key + ".prefix", series, base + "L.P");
      w.left.Q = channel_of(tree, r.key + ".prefix", series, base + "L.Q");
      w.right.P = channel_of(tree, r.key + ".prefix", series, base + "R.P");
      w.right.Q = channel_of(tree, r.key + ".prefix", series, base + "R.Q");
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
    add_metric(metrics, r.prefix + ".Q_over_P_max", "-", res.filtered.q_over_p.value);
    add_metric(metrics, r.prefix + ".dP_over_P_max", "-", res.filtered.dp_over_p.value);
    add_metric(metrics, r.prefix + ".Q_over_P_max_unfiltered", "-", res.unfiltered.q_over_p.value);
    add_metric(metrics, r.prefix + ".dP_over_P_max_unfiltered", "-", res.unfiltered.dp_over_p.value);
  }
}

}  // namespace ttdyn::harness
