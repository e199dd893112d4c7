#pragma once
// The track's critical speed: the lowest phase velocity of bending waves in the rail seen as an
// Euler–Bernoulli beam on an elastic (Winkler) foundation. A load moving at this speed meets no
// steady state in the undamped track (resonance), and the rail's deflection basin, which decays
// ahead of and behind the load over 1/β with β = (k/4EI)^(1/4) at low speed, spreads without bound
// as the speed approaches it [Kenney, "Steady-state vibrations of beam on elastic foundation for
// moving load", J. Appl. Mech. 21 (1954) 359–364; Frýba, Vibration of Solids and Structures under
// Moving Loads (1972)]. The moving window assumes the track at rest at
// both ends (hinged rails, sleepers re-entering in their static state at the front), which holds
// only while that basin fits in the clearances: so a case at or beyond this speed is outside the
// model, whatever Δt.
//
// Derivation. EI·w'''' + m·ẅ + k·w = 0 with w = exp(i(κx − ωt)) gives m·ω² = EI·κ⁴ + k, so the
// phase velocity c = ω/κ obeys c² = EI·κ²/m + k/(m·κ²); its minimum, at κ⁴ = k/EI, is
//   c_cr = (4·EI·k / m²)^(1/4).
//
// The three-layer track is lumped into one layer, as for its quasi-static point stiffness: per
// rail, k = (pad, sleeper–ballast and subgrade springs in series per rail seat) / spacing, and m =
// rail + half a sleeper + one ballast block per spacing (vertical; the long-wave limit in which the
// layers move together). Laterally, k = pad in series with half the sleeper's lateral ballast
// spring, m = rail + half a sleeper (the blocks do not move laterally). The smaller of the two is
// the bound.
#include <string>

#include "model/track/track_parameters.hpp"

namespace ttdyn::harness {

struct CriticalSpeed {
  double speed = 0.0;       // m/s, the smaller of the two directions
  std::string direction;    // "vertical" | "lateral"
  double bending_stiffness = 0.0;  // EI of the governing direction [N·m²]
  double foundation = 0.0;         // k [N/m²]
  double mass = 0.0;               // m [kg/m]
};

// c_cr = (4·EI·k/m²)^(1/4) [m/s] of a beam on an elastic foundation.
double beam_on_foundation_critical_speed(double EI, double k, double m);

// The lowest of the vertical and lateral critical speeds of the lumped track (see above).
CriticalSpeed track_critical_speed(const track::TrackParameters& p);

}  // namespace ttdyn::harness
