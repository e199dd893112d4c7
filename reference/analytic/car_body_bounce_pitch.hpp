#pragma once
// Two-DOF estimate of the car body's bounce and pitch natural frequencies (docs/model.md §10, issue 4):
// the car body as a rigid beam on two supports at ±l (the bogie centres), each support the series
// combination of the secondary vertical stiffness of one bogie (two air springs) and the primary
// vertical stiffness under it (four axle boxes); bogie and wheelset masses neglected (their own
// modes lie near 7 Hz and higher, an order above). Undamped:
//   k_b = 1 / (1/(2·k_sec) + 1/(4·k_prim)),  ω_bounce² = 2·k_b/M_c,  ω_pitch² = 2·k_b·l²/I_cy.
// Standard result, e.g. Garg & Dukkipati, Dynamics of Railway Vehicle Systems (1984), ch. 5.
#include <cmath>
#include <complex>

namespace ttdyn::reference {

struct BouncePitch {
  double bounce_hz, pitch_hz, support_stiffness;  // support_stiffness: k_b per bogie, N/m
};

inline BouncePitch car_body_bounce_pitch(double car_mass, double car_pitch_inertia,
                                         double half_bogie_distance, double air_spring_kz,
                                         double primary_kz) {
  const double kb = 1.0 / (1.0 / (2.0 * air_spring_kz) + 1.0 / (4.0 * primary_kz));
  const double wb = std::sqrt(2.0 * kb / car_mass);
  const double wp = std::sqrt(2.0 * kb * half_bogie_distance * half_bogie_distance / car_pitch_inertia);
  return {wb / (2.0 * M_PI), wp / (2.0 * M_PI), kb};
}

// The same two supports with the secondary vertical damping c (N·s/m per bogie) in parallel
// with the secondary stiffness and the primary in series (bogie mass still neglected): the
// support's impedance is Z(s) = (k_s + c·s)·k_p/(k_s + c·s + k_p), and the mode's pole solves
// m·s² + n·Z(s) = 0 (n = 2 supports; for pitch m = I_cy and Z scaled by l²). Returns the natural
// frequency |s|/2π of the oscillatory root, found by Newton's method from the undamped root.
// Heavy secondary damping (ζ ≈ 0.3–0.5 here) stiffens the series support, which is why the free
// decay sits a few per cent above the undamped estimate.
inline double damped_series_mode_hz(double m, double ks, double c, double kp, double n = 2.0) {
  using C = std::complex<double>;
  auto f = [&](C s) { return m * s * s * (ks + c * s + kp) + n * (ks + c * s) * kp; };
  auto df = [&](C s) { return 2.0 * m * s * (ks + c * s + kp) + m * s * s * c + n * c * kp; };
  C s(0.0, std::sqrt(n * ks * kp / (ks + kp) / m));
  for (int i = 0; i < 100; ++i) {
    const C step = f(s) / df(s);
    s -= step;
    if (std::abs(step) < 1e-14 * std::abs(s)) break;
  }
  return std::abs(s) / (2.0 * M_PI);
}

}  // namespace ttdyn::reference
