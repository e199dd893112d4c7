#pragma once
// Closed forms of the loads that a curve's geometry puts into a bogie vehicle's suspension when
// each body sits in the track frame at its own position (plane small-angle kinematics of rigid
// bodies on a circle or a transition; see e.g. Wickens, Fundamentals of Rail Vehicle Dynamics,
// 2003, ch. 5–6, for the rigid-bogie and primary-yaw-stiffness pictures).
#include <cmath>

namespace ttdyn::reference {

// A rigid bogie of wheelbase 2a on a circle of radius R: its wheelsets are parallel, while the
// track tangents at the two axles differ by 2a/R, so their yaw angles relative to their local
// track frames differ by 2a/R (trailing minus leading, the leading one turned away from radial).
inline double rigid_bogie_yaw_difference(double half_wheelbase, double radius) {
  return 2.0 * half_wheelbase / radius;
}

// Primary yaw moment on a radial wheelset of a bogie held at zero yaw on a circle of radius R:
// the wheelset is turned by a/R relative to the bogie, so the two longitudinal primary springs at
// ±b deflect by ∓b·a/R and give a couple 2·k_x·b²·a/R (k_x per axle box).
inline double primary_yaw_moment(double kx, double half_span, double half_wheelbase, double radius) {
  return 2.0 * kx * half_span * half_span * half_wheelbase / radius;
}

// Track twist inside a bogie: the two wheelsets' track frames are rolled by α1 and α2 (cant at
// each axle). A rigid bogie frame sits at their mean, so each wheelset is rolled by ±(α1 − α2)/2
// against it and its primary springs (vertical k_z per box at ±b_p: roll stiffness 2·k_z·b_p²,
// in series with the support of the wheels, vertical k_w per wheel at ±b0: 2·k_w·b0²) carry the
// moment M = k_eff·(α1 − α2)/2. The wheels carry it as a load difference P_L − P_R = ±M/b0;
// this returns half the leading-minus-trailing difference of P_L − P_R, i.e. M/b0 (the
// unloading of each wheel is half of it).
inline double in_bogie_twist_load_difference(double kz, double half_span, double k_wheel,
                                             double contact_half_distance, double dalpha) {
  const double k_primary = 2.0 * kz * half_span * half_span;
  const double k_wheels = 2.0 * k_wheel * contact_half_distance * contact_half_distance;
  const double k_eff = 1.0 / (1.0 / k_primary + 1.0 / k_wheels);
  return k_eff * 0.5 * dalpha / contact_half_distance;
}

// Half-cosine transition ramp r(u) = (1 − cos πu)/2, u ∈ [0, 1] (curvature and cant height both
// follow it from the tangent's 0 to the circle's value).
inline double half_cosine_ramp(double u) {
  if (u <= 0.0) return 0.0;
  if (u >= 1.0) return 1.0;
  return 0.5 * (1.0 - std::cos(M_PI * u));
}

// Stroke rate of a longitudinal damper at lateral arm y and height h above rail (z down: the
// point sits at z = −h) between a car body and a bogie whose track frames have curvatures and
// cants (κ_c, φ_c) and (κ_b, φ_b), both bodies at rest in their frames, moving at speed v: the
// frames turn relative to each other at v·(ω_b − ω_c), ω = (·, κ·sin φ, κ·cos φ) per unit length
// (heading rate about the frame's tilted vertical), so the bogie point moves along x at
//   v·[(κ_b sin φ_b − κ_c sin φ_c)·(−h) − (κ_b cos φ_b − κ_c cos φ_c)·y].
inline double yaw_damper_stroke_rate(double y, double h, double v, double kappa_body,
                                     double cant_body, double kappa_bogie, double cant_bogie) {
  const double dwy = kappa_bogie * std::sin(cant_bogie) - kappa_body * std::sin(cant_body);
  const double dwz = kappa_bogie * std::cos(cant_bogie) - kappa_body * std::cos(cant_body);
  return v * (dwy * (-h) - dwz * y);
}

}  // namespace ttdyn::reference
