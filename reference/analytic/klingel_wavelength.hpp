#pragma once
// Klingel's kinematic oscillation of a free conical wheelset (Klingel 1883; Wickens, Fundamentals
// of Rail Vehicle Dynamics, 2003, §2.2; docs/model.md §10.7): rolling without slip on knife-edge rails,
// y'' = −(λ/(r0·b0))·y along the track, so the wavelength is L = 2π·sqrt(r0·b0/λ), with r0 the
// nominal rolling radius, b0 half the distance between the contact points and λ the conicity.
// The rolling-radius difference for a lateral shift y is Δr = 2λy.
#include <cmath>

namespace ttdyn::reference {

inline double klingel_wavelength(double r0, double b0, double conicity) {
  return 2.0 * M_PI * std::sqrt(r0 * b0 / conicity);
}

// The same pure-rolling kinematics with the wheelset's roll kept: on knife-edge rails the axle
// rolls by φ = −λy/b0, so the wheel material at the contact moves laterally at ẏ − r0·φ̇ =
// ẏ·(1 + λ·r0/b0); no lateral slip then gives ψ = y'·(1 + λ·r0/b0) and
// L = 2π·sqrt(r0·b0·(1 + λ·r0/b0)/λ). The classical formula drops the roll term (≈ +1.4 % at
// λ = 0.05, +4 % at λ = 0.15 for r0 = 0.43 m, b0 = 0.7465 m).
inline double klingel_wavelength_with_roll(double r0, double b0, double conicity) {
  return klingel_wavelength(r0, b0, conicity) * std::sqrt(1.0 + conicity * r0 / b0);
}

inline double rolling_radius_difference(double conicity, double y) { return 2.0 * conicity * y; }

}  // namespace ttdyn::reference
