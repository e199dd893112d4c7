#pragma once
// Point receptance of the flexible track from a time-domain simulation (docs/model.md §10.5): a short
// smooth force pulse (Hann-shaped, F(t) = F0·sin²(πt/τ), 0 ≤ t ≤ τ) on one rail of the
// ground-fixed track, integrated with the Zhai method; H(f) = X(f)/F(f) with both Fourier
// transforms evaluated directly at the requested frequencies over a record long enough for the
// response to decay. The pulse's spectrum is smooth and non-zero below 2/τ (10 kHz for
// τ = 0.2 ms), so the ratio is well conditioned over 10–2000 Hz.
#include <vector>

#include "model/track/track_parameters.hpp"

namespace ttdyn::track {

enum class ReceptanceDirection { vertical, lateral };
enum class ReceptancePosition { midspan, on_sleeper };

struct ReceptanceOptions {
  ReceptanceDirection direction = ReceptanceDirection::vertical;
  ReceptancePosition position = ReceptancePosition::midspan;
  double fmin = 10.0, fmax = 2000.0, df = 5.0;  // [Hz]
  double dt = 1.4e-5;          // [s]
  double duration = 0.25;      // record length [s]
  double pulse_width = 2e-4;   // τ [s]
  double pulse_force = 10e3;   // F0 [N] (linear model: only the ratio matters)
};

struct ReceptancePoint {
  double f_Hz;
  double magnitude;  // |H| [m/N]
  double phase;      // arg H [rad], displacement relative to force
};

struct ReceptanceResult {
  std::vector<ReceptancePoint> points;
  double residual_ratio;  // |x| at the end of the record / max |x| (decay check)
  long steps;
};

// Loads the left rail at the window centre (between sleepers or over one).
ReceptanceResult point_receptance(const TrackParameters& p, const TrackDiscretization& d,
                                  const ReceptanceOptions& o);

// Frequency of the largest |H| within [f_lo, f_hi] (the points of `r` inside that band).
double receptance_peak(const ReceptanceResult& r, double f_lo, double f_hi);

}  // namespace ttdyn::track
