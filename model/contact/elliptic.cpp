#include "model/contact/elliptic.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace ttdyn::contact {

double carlson_rf(double x, double y, double z) {
  // Duplicate until the arguments agree to 1e-3 relative: the 5th-order tail's error is then below
  // ~1e-18 (Carlson 1995, eq. 2.2).
  for (int i = 0; i < 60; ++i) {
    const double mu = (x + y + z) / 3.0;
    const double spread = std::max({std::abs(mu - x), std::abs(mu - y), std::abs(mu - z)}) / mu;
    if (spread < 1e-3) break;
    const double sx = std::sqrt(x), sy = std::sqrt(y), sz = std::sqrt(z);
    const double lambda = sx * sy + sy * sz + sz * sx;
    x = 0.25 * (x + lambda);
    y = 0.25 * (y + lambda);
    z = 0.25 * (z + lambda);
  }
  const double a = (x + y + z) / 3.0;
  const double dx = 1.0 - x / a, dy = 1.0 - y / a, dz = -dx - dy;
  const double e2 = dx * dy - dz * dz, e3 = dx * dy * dz;
  return (1.0 - e2 / 10.0 + e3 / 14.0 + e2 * e2 / 24.0 - 3.0 * e2 * e3 / 44.0) / std::sqrt(a);
}

double carlson_rd(double x, double y, double z) {
  double sum = 0.0, factor = 1.0;
  for (int i = 0; i < 60; ++i) {
    const double mu = (x + y + 3.0 * z) / 5.0;
    const double spread = std::max({std::abs(mu - x), std::abs(mu - y), std::abs(mu - z)}) / mu;
    if (spread < 1e-3) break;
    const double sx = std::sqrt(x), sy = std::sqrt(y), sz = std::sqrt(z);
    const double lambda = sx * sy + sy * sz + sz * sx;
    sum += factor / (sz * (z + lambda));
    factor *= 0.25;
    x = 0.25 * (x + lambda);
    y = 0.25 * (y + lambda);
    z = 0.25 * (z + lambda);
  }
  const double a = (x + y + 3.0 * z) / 5.0;
  const double dx = 1.0 - x / a, dy = 1.0 - y / a, dz = -(dx + dy) / 3.0;
  const double xy = dx * dy, z2 = dz * dz;
  const double e2 = xy - 6.0 * z2, e3 = (3.0 * xy - 8.0 * z2) * dz, e4 = 3.0 * (xy - z2) * z2,
               e5 = xy * z2 * dz;
  const double tail = 1.0 - 3.0 * e2 / 14.0 + e3 / 6.0 + 9.0 * e2 * e2 / 88.0 - 3.0 * e4 / 22.0 -
                      9.0 * e2 * e3 / 52.0 + 3.0 * e5 / 26.0;
  return 3.0 * sum + factor * tail / (a * std::sqrt(a));
}

}  // namespace ttdyn::contact

namespace ttdyn::contact {

CompleteElliptic complete_elliptic(double k, double one_minus_k) {
  // a₀ = 1, b₀ = k, c₀² = m = 1 − k²; K = π/(2·a_N) and K − E = K·Σ 2ⁿ⁻¹·c_n², every term
  // positive. With c_{n+1} = c_n²/(4a_{n+1}) (a_n² − b_n² = 4a_{n+1}c_{n+1}) no difference of
  // nearly equal numbers is formed; the sum is kept divided by m.
  const double m = one_minus_k * (1.0 + k);
  if (!(m > 0.0)) return {0.5 * std::numbers::pi, 0.25 * std::numbers::pi};  // the circle
  double a = 0.5 * (1.0 + k), b = std::sqrt(k), c = 0.5 * one_minus_k;  // a₁, b₁, c₁
  double power = 1.0, sum = 0.5 + c * c / m;                            // n = 0 and 1
  for (int i = 0; i < 40 && c > 1e-17 * a; ++i) {
    const double next = 0.5 * (a + b);
    c = c * c / (4.0 * next);
    b = std::sqrt(a * b);
    a = next;
    power *= 2.0;
    sum += power * c * c / m;
  }
  const double K = 0.5 * std::numbers::pi / a;
  return {K, K * sum};
}

}  // namespace ttdyn::contact
