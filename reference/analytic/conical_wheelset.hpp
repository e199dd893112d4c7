#pragma once
// Conical wheelset kinematics (docs/model.md §10.7; Klingel 1883, see e.g. Wickens, Fundamentals of Rail
// Vehicle Dynamics, 2003, ch. 2). A wheelset of cone slope λ displaced laterally by y rolls on
// radii r0 ± λy, so the rolling-radius difference is Δr = 2λy; free kinematic (Klingel) motion is
// harmonic with wavelength L = 2π·sqrt(r0·b0/λ), b0 half the distance between the contact points.
#include <cmath>
#include <numbers>

namespace ttdyn::reference {

inline double conical_rolling_radius_difference(double conicity, double y) { return 2.0 * conicity * y; }

// The same wheelset resting on knife-edge rails at its equilibrium roll φ = −Δr/(2·b0): rolling the
// axle moves each wheel's bottom point sideways by r0·φ, so the contacts shift along the cones and
// Δr = 2λy − 2λ·r0·φ, i.e. Δr = 2λy / (1 − λ·r0/b0) to first order in φ (this project's derivation).
inline double conical_rolled_radius_difference(double conicity, double y, double r0, double b0) {
  return 2.0 * conicity * y / (1.0 - conicity * r0 / b0);
}

inline double klingel_wavelength(double r0, double b0, double conicity) {
  return 2.0 * std::numbers::pi * std::sqrt(r0 * b0 / conicity);
}

}  // namespace ttdyn::reference
