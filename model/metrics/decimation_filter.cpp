#include "model/metrics/decimation_filter.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace ttdyn::metrics {
namespace {

// Modified Bessel function of the first kind, order 0, by its power series
// I0(x) = Σ ((x/2)^k / k!)², summed until a term no longer changes the sum (x ≤ ~20 here).
double bessel_i0(double x) {
  const double q = 0.25 * x * x;
  double term = 1.0, sum = 1.0;
  for (int k = 1; k < 500; ++k) {
    term *= q / (static_cast<double>(k) * static_cast<double>(k));
    sum += term;
    if (term < 1e-17 * sum) break;
  }
  return sum;
}

}  // namespace

DecimationFilter design_decimation_filter(long factor, double pass_edge, double stop_edge,
                                          double stopband_db) {
  if (factor < 1) throw std::invalid_argument("factor: must be ≥ 1");
  if (!(pass_edge > 0.0 && pass_edge < stop_edge && stop_edge <= 1.0))
    throw std::invalid_argument("pass_edge, stop_edge: need 0 < pass_edge < stop_edge ≤ 1");
  if (!(stopband_db >= 40.0 && stopband_db <= 200.0))
    throw std::invalid_argument("stopband_db: must lie in [40, 200]");
  DecimationFilter f;
  f.factor = factor;
  f.pass_edge = pass_edge;
  f.stop_edge = stop_edge;
  f.stopband_db = stopband_db;
  if (factor == 1) {
    f.taps = {1.0};
    return f;
  }
  const double pi = std::numbers::pi;
  const double fac = static_cast<double>(factor);
  const double transition = 2.0 * pi * (stop_edge - pass_edge) / fac;  // rad/sample
  const double span = (stopband_db - 8.0) / (2.285 * transition);        // length − 1
  f.half_length = static_cast<long>(std::ceil(0.5 * span));
  f.kaiser_beta = 0.1102 * (stopband_db - 8.7);
  const double cutoff = pi * (pass_edge + stop_edge) / fac;  // rad/sample: middle of the transition
  const long m = f.half_length;
  f.taps.resize(static_cast<std::size_t>(2 * m + 1));
  const double i0_beta = bessel_i0(f.kaiser_beta);
  double sum = 0.0;
  for (long n = -m; n <= m; ++n) {
    const double r = static_cast<double>(n) / static_cast<double>(m);
    const double window = bessel_i0(f.kaiser_beta * std::sqrt(std::max(0.0, 1.0 - r * r))) / i0_beta;
    const double ideal = n == 0 ? cutoff / pi : std::sin(cutoff * static_cast<double>(n)) /
                                                    (pi * static_cast<double>(n));
    const double h = window * ideal;
    f.taps[static_cast<std::size_t>(n + m)] = h;
    sum += h;
  }
  for (double& h : f.taps) h /= sum;  // exactly unit gain at DC: a constant records unchanged
  return f;
}

double decimation_filter_gain(const DecimationFilter& f, double nu) {
  // Symmetric taps: H(e^{iω}) = e^{−iωM} (h_M + 2 Σ_{k≥1} h_{M+k} cos ωk).
  const double w = 2.0 * std::numbers::pi * nu;
  const long m = f.half_length;
  double h = f.taps[static_cast<std::size_t>(m)];
  for (long k = 1; k <= m; ++k)
    h += 2.0 * f.taps[static_cast<std::size_t>(m + k)] * std::cos(w * static_cast<double>(k));
  return std::abs(h);
}

}  // namespace ttdyn::metrics
