#include "model/metrics/wheel_rail_safety.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "model/metrics/low_pass.hpp"
#include "model/metrics/sampled_peak.hpp"

namespace ttdyn::metrics {
namespace {

double dp_ratio(double pl, double pr) {
  pl = pl < 0.0 ? 0.0 : pl;
  pr = pr < 0.0 ? 0.0 : pr;
  const double sum = pl + pr;
  return sum > 0.0 ? std::abs(pl - pr) / sum : 1.0;
}

void check_lengths(const WheelForceHistory& w, std::size_t n, std::size_t ws, const char* side) {
  if (w.Q.size() != n || w.P.size() != n)
    throw std::invalid_argument("wheelsets[" + std::to_string(ws) + "]." + side +
                                ": Q and P must have the abscissa's length " + std::to_string(n));
}

double uniform_step(const std::vector<double>& x) {
  const double h = (x.back() - x.front()) / static_cast<double>(x.size() - 1);
  if (!(h > 0.0)) throw std::invalid_argument("abscissa: must increase");
  for (std::size_t i = 1; i < x.size(); ++i)
    if (std::abs((x[i] - x[i - 1]) - h) > 1e-6 * h)
      throw std::invalid_argument("abscissa: a filter needs uniform spacing; step " +
                                  std::to_string(i) + " differs from the mean step");
  return h;
}

SafetyMaxima maxima(const std::vector<WheelsetForceHistory>& wss, std::size_t i0, std::size_t i1,
                    double min_load) {
  SafetyMaximaTracker t(min_load);
  for (std::size_t w = 0; w < wss.size(); ++w) {
    const WheelsetForceHistory& ws = wss[w];
    for (std::size_t i = i0; i < i1; ++i)
      t.offer(w, i, ws.left.P[i], ws.left.Q[i], ws.right.P[i], ws.right.Q[i]);
  }
  return t.maxima();
}

// The maxima of a low-passed record between its samples (sampled_peak.hpp): the parabola through
// the largest sample and its neighbours inside [i0, i1), where Q/P is defined at all three.
void refine_between_samples(const std::vector<WheelsetForceHistory>& wss, std::size_t i0,
                            std::size_t i1, double min_load, SafetyMaxima& m) {
  auto around = [&](std::size_t i, auto value) {
    if (i <= i0 || i + 1 >= i1) return value(i);
    const double x[3] = {value(i - 1), value(i), value(i + 1)};
    return interpolated_extreme(x, 3, 1);
  };
  if (m.q_over_p.found) {
    const auto& ws = wss[m.q_over_p.wheelset];
    const WheelForceHistory& w = m.q_over_p.side == Side::left ? ws.left : ws.right;
    const std::size_t i = m.q_over_p.sample;
    const bool loaded = i > i0 && i + 1 < i1 && w.P[i - 1] >= min_load && w.P[i + 1] >= min_load;
    if (loaded) m.q_over_p.value = around(i, [&](std::size_t k) { return w.Q[k] / w.P[k]; });
  }
  const auto& ws = wss[m.dp_over_p.wheelset];
  m.dp_over_p.value =
      around(m.dp_over_p.sample, [&](std::size_t k) { return dp_ratio(ws.left.P[k], ws.right.P[k]); });
}

}  // namespace

void SafetyMaximaTracker::offer_wheel(std::size_t w, Side side, std::size_t i, double P,
                                      double Q) {
  if (P < min_load_) {
    ++m_.q_over_p.excluded_samples;
    return;
  }
  const double qp = Q / P;
  if (!m_.q_over_p.found || qp > m_.q_over_p.value) {
    m_.q_over_p.value = qp;
    m_.q_over_p.wheelset = w;
    m_.q_over_p.side = side;
    m_.q_over_p.sample = i;
    m_.q_over_p.found = true;
  }
}

void SafetyMaximaTracker::offer(std::size_t w, std::size_t i, double pl, double ql, double pr,
                                double qr) {
  offer_wheel(w, Side::left, i, pl, ql);
  offer_wheel(w, Side::right, i, pr, qr);
  const double dp = dp_ratio(pl, pr);
  if (dp > m_.dp_over_p.value) m_.dp_over_p = DPMaximum{dp, w, i};
}

std::vector<double> derailment_coefficient(const WheelForceHistory& w, double min_load) {
  if (w.Q.size() != w.P.size()) throw std::invalid_argument("wheel: Q and P lengths differ");
  std::vector<double> out(w.Q.size());
  for (std::size_t i = 0; i < out.size(); ++i)
    out[i] = w.P[i] < min_load ? std::nan("") : w.Q[i] / w.P[i];
  return out;
}

std::vector<double> wheel_load_reduction(const WheelsetForceHistory& ws) {
  if (ws.left.P.size() != ws.right.P.size())
    throw std::invalid_argument("wheelset: left and right P lengths differ");
  std::vector<double> out(ws.left.P.size());
  for (std::size_t i = 0; i < out.size(); ++i) out[i] = dp_ratio(ws.left.P[i], ws.right.P[i]);
  return out;
}

SafetyResult evaluate_wheel_rail_safety(const std::vector<double>& x,
                                        const std::vector<WheelsetForceHistory>& wss,
                                        const SafetyOptions& opt) {
  const std::size_t n = x.size();
  if (n < 2) throw std::invalid_argument("abscissa: needs at least 2 samples");
  if (wss.empty()) throw std::invalid_argument("wheelsets: none given");
  for (std::size_t w = 0; w < wss.size(); ++w) {
    check_lengths(wss[w].left, n, w, "left");
    check_lengths(wss[w].right, n, w, "right");
  }
  if (opt.cutoff_hz < 0.0) throw std::invalid_argument("cutoff_hz: must be ≥ 0 (0 = unfiltered)");

  std::size_t i0 = 0;
  while (i0 < n && x[i0] < opt.evaluation_start) ++i0;
  std::size_t i1 = i0;
  while (i1 < n && x[i1] <= opt.evaluation_end) ++i1;
  if (i1 == i0)
    throw std::invalid_argument("evaluation_start: the evaluation section [" +
                                std::to_string(opt.evaluation_start) + ", " +
                                std::to_string(opt.evaluation_end) + "] holds no samples");

  SafetyResult r;
  r.section_samples = i1 - i0;
  r.unfiltered = maxima(wss, i0, i1, opt.min_load_for_qp_N);
  if (opt.cutoff_hz == 0.0) {
    r.filtered = r.unfiltered;
    return r;
  }
  const double h = uniform_step(x);
  std::vector<WheelsetForceHistory> filtered(wss.size());
  for (std::size_t w = 0; w < wss.size(); ++w) {
    auto lp = [&](const std::vector<double>& v) {
      return zero_phase_low_pass(v, h, opt.cutoff_hz, opt.filter_order);
    };
    filtered[w].left = {lp(wss[w].left.Q), lp(wss[w].left.P)};
    filtered[w].right = {lp(wss[w].right.Q), lp(wss[w].right.P)};
  }
  r.filtered = maxima(filtered, i0, i1, opt.min_load_for_qp_N);
  refine_between_samples(filtered, i0, i1, opt.min_load_for_qp_N, r.filtered);
  r.filter_applied = true;
  return r;
}

}  // namespace ttdyn::metrics
