#pragma once
// Balance (equilibrium) speed of a canted curve: the speed at which gravity's component along the
// canted track plane balances the centrifugal acceleration, g·sin φ_se = v²/R·cos φ_se, i.e.
// v_b = sqrt(g·R·tan φ_se) with φ_se = asin(h / 1.5 m) (docs/model.md §3, §4, §10.8).
#include <cmath>

namespace ttdyn::reference {

inline double cant_angle(double cant_height_m, double base_m = 1.5) {
  return std::asin(cant_height_m / base_m);
}

inline double balance_speed(double radius_m, double cant_height_m, double g = 9.81) {
  return std::sqrt(g * radius_m * std::tan(cant_angle(cant_height_m)));
}

// Uncompensated lateral acceleration in the track plane at speed v (> 0 outward of the curve).
inline double cant_deficiency_acceleration(double v, double radius_m, double cant_height_m,
                                           double g = 9.81) {
  const double phi = cant_angle(cant_height_m);
  return v * v / radius_m * std::cos(phi) - g * std::sin(phi);
}

}  // namespace ttdyn::reference
