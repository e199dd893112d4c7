#include "model/vehicle/force_laws.hpp"

#include <cmath>

namespace ttdyn::vehicle {

double bilinear_damper_force(const BilinearDamperParameters& d, double v) {
  const double a = std::abs(v);
  if (a < d.v0) return d.c1 * v;
  return std::copysign(d.c1 * d.v0 + d.c2 * (a - d.v0), v);
}

double bilinear_damper_velocity(const BilinearDamperParameters& d, double force) {
  const double f0 = d.c1 * d.v0;  // force at the break velocity
  const double a = std::abs(force);
  if (a < f0) return force / d.c1;
  return std::copysign(d.v0 + (a - f0) / d.c2, force);
}

double bilinear_damper_slope(const BilinearDamperParameters& d, double v) {
  return std::abs(v) < d.v0 ? d.c1 : d.c2;
}

double bump_stop_force(const BumpStopParameters& b, double deflection) {
  const double e = std::abs(deflection) - b.clearance;
  if (e <= 0.0) return 0.0;
  const auto& x = b.deflection_beyond;
  const auto& f = b.force;
  const std::size_t n = x.size();
  double force;
  if (n == 1 || e <= x[0]) {
    // First segment from (0, 0); with a one-entry table it is the whole (linear) law.
    force = f[0] * e / x[0];
  } else {
    std::size_t i = 1;
    while (i < n - 1 && e > x[i]) ++i;
    // Segment [i−1, i]; beyond the last point this is the last segment, extended (docs/model.md §4).
    force = f[i - 1] + (f[i] - f[i - 1]) * (e - x[i - 1]) / (x[i] - x[i - 1]);
  }
  return std::copysign(force, deflection);
}

}  // namespace ttdyn::vehicle
