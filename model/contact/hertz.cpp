#include "model/contact/hertz.hpp"

#include <algorithm>
#include <array>
#include <cstddef>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include "model/contact/elliptic.hpp"

namespace ttdyn::contact {

double contact_modulus(double youngs_modulus, double poisson_ratio) {
  if (!(youngs_modulus > 0.0)) throw std::invalid_argument("hertz: E must be positive");
  if (!(poisson_ratio >= 0.0 && poisson_ratio < 0.5))
    throw std::invalid_argument("hertz: nu must be in [0, 0.5)");
  return youngs_modulus / (2.0 * (1.0 - poisson_ratio * poisson_ratio));
}

namespace {

// ln F(k) − t for F(k) = (3·R_F − R_D)/(k²·R_D) = (K − Q)/(k²·Q), Q = (K − E)/m = R_D/3, at
// x = ln k, with the integrals it used (the semi-axes and G need them at the root).
struct EllipseEquation {
  double value;
  CompleteElliptic integrals;
};
EllipseEquation ellipse_equation(double x, double t) {
  const CompleteElliptic e = complete_elliptic(std::exp(x), -std::expm1(x));
  const double k2 = std::exp(2.0 * x);
  return {std::log((e.K - e.K_minus_E_by_m) / (k2 * e.K_minus_E_by_m)) - t, e};
}

// Its root x = ln k for t = ln(B'/A') by Illinois regula falsi on ln k in [ln 1e-8, 0] from the
// classical k ≈ (B'/A')^(−2/3); F decreases in k from ∞ (k → 0) to 1 (k = 1).
EllipseEquation ellipse_root_bracketed(double t, double& x) {
  double lo = std::log(1e-8), hi = 0.0;
  EllipseEquation at_lo = ellipse_equation(lo, t), at_hi = ellipse_equation(hi, t);
  double flo = at_lo.value, fhi = at_hi.value;
  if (!(flo > 0.0)) throw std::invalid_argument("hertz: curvature ratio beyond 1e12");
  x = std::clamp(-2.0 / 3.0 * t, lo, hi);
  EllipseEquation at_x = ellipse_equation(x, t);
  int side = 0;
  for (int it = 0; it < 100 && std::abs(at_x.value) > 1e-15 && hi - lo > 1e-15; ++it) {
    if (at_x.value > 0.0) {
      lo = x;
      flo = at_x.value;
      if (side == 1) fhi *= 0.5;
      side = 1;
    } else {
      hi = x;
      fhi = at_x.value;
      if (side == -1) flo *= 0.5;
      side = -1;
    }
    x = (lo * fhi - hi * flo) / (fhi - flo);
    at_x = ellipse_equation(x, t);
  }
  return at_x;
}

// The root tabulated once over t = ln(B'/A') ∈ [0, kTableEnd] (ratios to e⁸ ≈ 3000: the conformal
// clamp's 100 and a flange's ≈ 30 lie well inside) with dx/dt, for a cubic Hermite start that
// the equation then corrects. A constant table: no state passes between evaluations.
constexpr std::size_t kTableNodes = 161;
constexpr double kTableEnd = 8.0, kTableStep = kTableEnd / (kTableNodes - 1);
struct RootNode {
  double x, slope;  // ln k and d(ln k)/dt
};
const std::array<RootNode, kTableNodes>& root_table() {
  static const std::array<RootNode, kTableNodes> table = [] {
    std::array<RootNode, kTableNodes> nodes{};
    for (std::size_t i = 0; i < kTableNodes; ++i) {
      const double t = kTableStep * static_cast<double>(i);
      double x = 0.0;
      if (i > 0) ellipse_root_bracketed(t, x);
      // dx/dt = 1/(d ln F/dx), by a difference of the equation (one-sided at the circle, x = 0).
      constexpr double dx = 1e-6;
      const double hi = std::min(x + dx, 0.0), lo = hi - 2.0 * dx;
      nodes[i] = {x, (hi - lo) / (ellipse_equation(hi, t).value - ellipse_equation(lo, t).value)};
    }
    return nodes;
  }();
  return table;
}

// The root for t: the table's cubic Hermite start (error ~1e-9) corrected by Newton steps with the
// table's slope (each step shrinks the error by that slope's relative error, ~1e-6), until the
// equation holds to the bracketed solve's 1e-15; outside the table or if that fails, the bracketed
// solve. Either way the root is the same to round-off (~1e-15 in ln k).
EllipseEquation ellipse_root(double t, double& x) {
  if (!(t < kTableEnd)) return ellipse_root_bracketed(t, x);
  const std::array<RootNode, kTableNodes>& table = root_table();
  const double u = t / kTableStep;
  const auto i = std::min(static_cast<std::size_t>(u), kTableNodes - 2);
  const double f = u - static_cast<double>(i), g = 1.0 - f;
  const RootNode& n0 = table[i];
  const RootNode& n1 = table[i + 1];
  x = (g * g * (1.0 + 2.0 * f)) * n0.x + (f * f * (3.0 - 2.0 * f)) * n1.x +
      kTableStep * (g * g * f * n0.slope - f * f * g * n1.slope);
  const double slope = g * n0.slope + f * n1.slope;
  EllipseEquation at_x = ellipse_equation(x, t);
  for (int it = 0; it < 6; ++it) {
    if (std::abs(at_x.value) <= 1e-15) return at_x;
    const double next = std::min(x - slope * at_x.value, 0.0);
    if (std::abs(next - x) <= 1e-15) return at_x;
    x = next;
    at_x = ellipse_equation(x, t);
  }
  return ellipse_root_bracketed(t, x);
}

}  // namespace

HertzShape hertz_shape(double A, double B, double e_star) {
  if (!(A > 0.0) || !(B > 0.0) || !std::isfinite(A) || !std::isfinite(B))
    throw std::invalid_argument("hertz: relative curvatures A and B must be positive and finite");
  if (!(e_star > 0.0)) throw std::invalid_argument("hertz: E* must be positive");
  const double a_small = std::min(A, B), ratio = std::max(A, B) / a_small;
  double x = 0.0;  // ln k
  CompleteElliptic e = complete_elliptic(1.0, 0.0);
  if (ratio > 1.0 + 1e-14) e = ellipse_root(std::log(ratio), x).integrals;
  const double k = std::exp(x);
  const double rf = e.K, rd = 3.0 * e.K_minus_E_by_m;
  const double major = std::cbrt(rd / (2.0 * std::numbers::pi * e_star * a_small));  // at N = 1
  const double minor = k * major;
  HertzShape s;
  s.k = k;
  // The major axis lies along the direction of the smaller relative curvature.
  s.a1 = A <= B ? major : minor;
  s.b1 = A <= B ? minor : major;
  s.G = 3.0 * rf / (2.0 * std::numbers::pi * major * e_star);
  return s;
}

HertzContact hertz_contact(const HertzShape& shape, double load) {
  if (!(load >= 0.0)) throw std::invalid_argument("hertz: load must be non-negative");
  HertzContact c;
  const double scale = std::cbrt(load);
  c.a = shape.a1 * scale;
  c.b = shape.b1 * scale;
  c.approach = shape.G * scale * scale;
  c.G = shape.G;
  c.max_pressure = load > 0.0 ? 3.0 * load / (2.0 * std::numbers::pi * c.a * c.b) : 0.0;
  return c;
}

double zhai_G_conical(double wheel_radius) {
  if (!(wheel_radius > 0.0)) throw std::invalid_argument("zhai G: wheel radius must be positive");
  return 4.57e-8 * std::pow(wheel_radius, -0.149);
}

double zhai_G_worn(double wheel_radius) {
  if (!(wheel_radius > 0.0)) throw std::invalid_argument("zhai G: wheel radius must be positive");
  return 3.86e-8 * std::pow(wheel_radius, -0.115);
}

double hertz_normal_force(double normal_approach, double G) {
  if (!(normal_approach > 0.0)) return 0.0;
  const double r = normal_approach / G;
  return r * std::sqrt(r);
}

}  // namespace ttdyn::contact

namespace ttdyn::contact {

HertzContact hertz_from_radii(double load, double wheel_rolling_radius,
                              double wheel_transverse_radius, double rail_rolling_radius,
                              double rail_transverse_radius, double youngs_modulus,
                              double poisson_ratio) {
  auto curvature = [](double r, const char* name) {
    if (r == 0.0 || std::isnan(r))
      throw std::invalid_argument(std::string("hertz: ") + name + " must be non-zero (inf = straight)");
    return std::isinf(r) ? 0.0 : 1.0 / r;
  };
  const double A = 0.5 * (curvature(wheel_rolling_radius, "wheel rolling radius") +
                          curvature(rail_rolling_radius, "rail rolling radius"));
  const double B = 0.5 * (curvature(wheel_transverse_radius, "wheel transverse radius") +
                          curvature(rail_transverse_radius, "rail transverse radius"));
  if (!(A > 0.0))
    throw std::invalid_argument("hertz: rolling radii give no positive relative curvature");
  if (!(B > 0.0))
    throw std::invalid_argument("hertz: transverse radii give no positive relative curvature "
                                "(conformal contact)");
  if (!(load > 0.0)) throw std::invalid_argument("hertz: load must be positive");
  return hertz_contact(hertz_shape(A, B, contact_modulus(youngs_modulus, poisson_ratio)), load);
}

}  // namespace ttdyn::contact
