#include "model/contact/kik_piotrowski.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace ttdyn::contact {
namespace {

// 8-point Gauss–Legendre on (0, 1) (Abramowitz & Stegun Table 25.4, mapped from (−1, 1)).
constexpr std::array<double, 4> kGaussX{0.1834346424956498, 0.5255324099163290, 0.7966664774136267,
                                        0.9602898564975363};
constexpr std::array<double, 4> kGaussW{0.3626837833783620, 0.3137066458778873, 0.2223810344533745,
                                        0.1012285362903763};

// ∫_0^L J(a, y) dy: J ~ 2a·ln(4a/|y|) is log-singular at y = 0, so substitute y = L·u²
// (dy = 2L·u du), which makes the integrand bounded (∝ u·ln u).
double influence_from_zero(double a, double length) {
  if (!(length > 0.0)) return 0.0;
  double sum = 0.0;
  for (std::size_t i = 0; i < kGaussX.size(); ++i)
    for (const double sign : {-1.0, 1.0}) {
      const double u = 0.5 * (1.0 + sign * kGaussX[i]);
      sum += 0.5 * kGaussW[i] * kik_piotrowski_strip_influence(a, length * u * u) * 2.0 * length * u;
    }
  return sum;
}

// ∫ J(a, y) dy over one strip [y0 − h/2, y0 + h/2] seen from the compatibility point (y = 0).
// Near strips (|y0| < 2h) are integrated accurately (split at y = 0 when the strip holds it, else
// Gauss–Legendre), far ones by the midpoint rule (relative error ≈ (h/y0)²/(24·ln(4a/|y0|)) <
// 0.3 % of that strip's share), so the sum moves smoothly as the point moves across strips.
double strip_influence(double a, double y0, double h) {
  const double lo = y0 - 0.5 * h, hi = y0 + 0.5 * h;
  if (lo <= 0.0 && hi >= 0.0) return influence_from_zero(a, -lo) + influence_from_zero(a, hi);
  if (std::abs(y0) >= 2.0 * h) return kik_piotrowski_strip_influence(a, y0) * h;
  double sum = 0.0;
  for (std::size_t i = 0; i < kGaussX.size(); ++i)
    for (const double sign : {-1.0, 1.0})
      sum += 0.5 * kGaussW[i] * kik_piotrowski_strip_influence(a, y0 + 0.5 * sign * kGaussX[i] * h);
  return sum * h;
}

struct Peak {
  std::size_t index;
  double weight;
  double s = 0.0, penetration = 0.0;  // the maximum located between the strips (parabola)
};

// The local maxima of the virtual penetration g (given per strip by `virt`), each with its
// prominence weight (see the header) and located between the strips by the parabola through its
// strip and the two neighbours, so the compatibility point moves continuously rather than strip by
// strip. Returns their count.
template <class Virtual>
std::size_t located_maxima(std::span<const KikPiotrowskiStrip> strips, double h, Virtual virt,
                           std::array<Peak, 8>& peaks) {
  const std::size_t n = strips.size();
  std::size_t n_peaks = 0;
  double col = 0.0;  // lowest g since the previous peak (an edge counts as 0)
  for (std::size_t i = 0; i < n; ++i) {
    const double g = virt(i);
    col = std::min(col, g);
    const bool rises = i == 0 || g >= virt(i - 1);
    const bool falls = i + 1 == n || g > virt(i + 1);
    if (!(g > 0.0 && rises && falls)) continue;
    if (n_peaks > 0) {
      Peak& prev = peaks[n_peaks - 1];
      prev.weight = std::min(prev.weight, virt(prev.index) - col);
    }
    if (n_peaks == peaks.size()) break;  // g is smooth: more maxima than this do not occur
    peaks[n_peaks++] = {i, g - col};
    col = g;
  }
  // The last peak's right col is the edge (g = 0): its weight needs nothing more.
  for (std::size_t k = 0; k < n_peaks; ++k) {
    Peak& pk = peaks[k];
    const std::size_t c = pk.index;
    pk.s = strips[c].s;
    pk.penetration = strips[c].penetration;
    if (c == 0 || c + 1 == n) continue;
    const double gm = strips[c - 1].penetration, g0 = strips[c].penetration,
                 gp = strips[c + 1].penetration;
    const double curvature = gm - 2.0 * g0 + gp;
    if (!(curvature < 0.0)) continue;
    const double offset = std::clamp(0.5 * (gm - gp) / curvature, -0.5, 0.5);
    pk.s += offset * h;
    pk.penetration = g0 - 0.125 * (gm - gp) * (gm - gp) / curvature;
  }
  return n_peaks;
}

}  // namespace

double kik_piotrowski_strip_influence(double a, double y) {
  if (!(a > 0.0)) return 0.0;
  // J = 2c·(K(k) − E(k)), k = a/c, by the arithmetic–geometric mean (Abramowitz & Stegun 17.6):
  // a₀ = 1, b₀ = k' = |y|/c, c₀ = k; K = π/(2·a_N) and K − E = K·Σ 2ⁿ⁻¹·c_n², a sum of positive
  // terms (no cancellation near the circle, k → 0). Quadratic convergence: 4–8 square roots, about
  // a quarter of the cost of the duplication for R_D (the header's form, which the tests compare).
  // a and y are strip sizes (mm): a² + y² neither overflows nor underflows, so no hypot.
  const double c = std::sqrt(a * a + y * y), inv_c = 1.0 / c;
  double an = 1.0, bn = std::abs(y) * inv_c, cn = a * inv_c, power = 0.5, sum = 0.5 * cn * cn;
  for (int i = 0; i < 40 && cn > 1e-17 * an; ++i) {
    const double mean = 0.5 * (an + bn);
    cn = 0.5 * (an - bn);
    bn = std::sqrt(an * bn);
    an = mean;
    power *= 2.0;
    sum += power * cn * cn;
  }
  return 2.0 * c * (0.5 * std::numbers::pi / an) * sum;
}

KikPiotrowskiResult kik_piotrowski(std::span<const KikPiotrowskiStrip> strips, double h,
                                   double youngs_modulus, double poisson_ratio, double epsilon,
                                   std::span<double> strip_load) {
  if (!(epsilon > 0.0 && epsilon <= 1.0))
    throw std::invalid_argument("Kik–Piotrowski: virtual penetration factor must be in (0, 1]");
  if (strip_load.size() != strips.size() || !(h > 0.0))
    throw std::invalid_argument("Kik–Piotrowski: strip loads must match the strips, h > 0");
  KikPiotrowskiResult r;
  std::fill(strip_load.begin(), strip_load.end(), 0.0);
  const std::size_t n = strips.size();
  for (const KikPiotrowskiStrip& st : strips)
    r.max_penetration = std::max(r.max_penetration, st.penetration);
  if (!(r.max_penetration > 0.0)) return r;
  const double threshold = (1.0 - epsilon) * r.max_penetration;
  auto virt = [&](std::size_t i) { return std::max(strips[i].penetration - threshold, 0.0); };

  // Half-lengths x_f, kept in strip_load until the amplitude is known.
  for (std::size_t i = 0; i < n; ++i) {
    const double g = virt(i);
    if (g > 0.0 && !(strips[i].rolling_curvature > 0.0))
      throw std::invalid_argument("Kik–Piotrowski: rolling curvature must be positive");
    strip_load[i] = g > 0.0 ? std::sqrt(2.0 * g / strips[i].rolling_curvature) : 0.0;
  }

  std::array<Peak, 8> peaks{};
  const std::size_t n_peaks = located_maxima(strips, h, virt, peaks);
  if (n_peaks == 0) return r;

  double lhs = 0.0, rhs = 0.0;  // Σ w·I, Σ w·p
  for (std::size_t k = 0; k < n_peaks; ++k) {
    double influence = 0.0;
    for (std::size_t j = 0; j < n; ++j)
      if (strip_load[j] > 0.0) influence += strip_influence(strip_load[j], strips[j].s - peaks[k].s, h);
    lhs += peaks[k].weight * influence;
    rhs += peaks[k].weight * peaks[k].penetration;
  }
  if (!(lhs > 0.0)) return r;
  const double compliance = 2.0 * (1.0 - poisson_ratio * poisson_ratio) /
                            (std::numbers::pi * youngs_modulus);
  r.amplitude = rhs / (compliance * lhs);

  // Area and its spread across the rolling direction (x_f still in strip_load), then the loads.
  double area_s = 0.0, max_xf = 0.0;
  for (std::size_t j = 0; j < n; ++j) {
    r.area += 2.0 * strip_load[j] * h;
    area_s += 2.0 * strip_load[j] * h * strips[j].s;
    max_xf = std::max(max_xf, strip_load[j]);
  }
  const double mean_s = area_s / r.area;
  double variance = h * h / 12.0;  // a strip's own width
  double sum_s = 0.0;
  for (std::size_t j = 0; j < n; ++j) {
    const double xf = strip_load[j], ds = strips[j].s - mean_s;
    variance += 2.0 * xf * h * ds * ds / r.area;
    strip_load[j] = r.amplitude * 0.5 * std::numbers::pi * xf * xf * h;
    r.normal_force += strip_load[j];
    sum_s += strip_load[j] * strips[j].s;
  }
  r.max_pressure = r.amplitude * max_xf;
  r.centroid_s = sum_s / r.normal_force;
  r.equivalent_b = 2.0 * std::sqrt(variance);
  r.equivalent_a = r.area / (std::numbers::pi * r.equivalent_b);
  return r;
}

}  // namespace ttdyn::contact
