#pragma once
// Sperling ride index W_z (GB 5599-85 as the paper cites it; windows of GB/T 5599-2019), docs/model.md §9.
//
// Spectral form (the standard's): per line i of the single-sided PEAK amplitude spectrum
// (spectrum.hpp, amplitude_spectrum: a sinusoid of peak a gives one line of value a),
//   W_i = 3.57 · (a_i³ · F(f_i) / f_i)^{1/10},   a_i in m/s², f_i in Hz, 0.5 ≤ f_i ≤ 40 Hz,
// (= 0.896·(…)^{1/10} with a_i in cm/s²: 0.896·100^{0.3} = 3.57), and W = (Σ W_i¹⁰)^{1/10}.
//   vertical F(f) = 0.325 f² (0.5–5.9 Hz), 400/f² (5.9–20 Hz), 1 (20–40 Hz)
//   lateral  F(f) = 0.8 f²   (0.5–5.4 Hz), 650/f² (5.4–26 Hz), 1 (26–40 Hz)
// Branch edges belong to the lower branch (F is continuous to within the table's rounding there:
// vertical 0.325·5.9² = 11.31 vs 400/5.9² = 11.49; lateral 0.8·5.4² = 23.3 vs 650/5.4² = 22.3).
//
// Windowing effect: the spectral form sums a_i³, not a_i², so it does not conserve energy when a
// line's amplitude leaks. A sinusoid with a whole number of periods per window gives its exact
// closed form; one that falls half-way between two lines (rectangular window) spreads into lines
// whose cubes sum to 14ζ(3)/π³ = 0.543 of a³, so W comes out 0.543^{0.1} = 0.941 times the closed
// form (−5.9 %). On broadband signals W grows as (window length)^{-1/20} for the same reason: a 5 s
// window gives ≈ (18/5)^{0.05} = 1.066 times the 18 s value. The filter form below has neither effect.
//
// Filter form (cross-check): a_w = acceleration weighted by |B(f)|, W = 4.42 · a_w,rms^{0.3}, a_w,rms
// in m/s². B is Sperling's weighting as the third-order rational magnitude
//   B_lat(f)  = 0.737 · sqrt[(1.911 f² + (0.25 f²)²) / ((1 − 0.277 f²)² + (1.563 f − 0.0368 f³)²)]
//   B_vert(f) = B_lat(f) / 1.25 (= 0.588·sqrt[…])
// (source: the Sperling weighting as coded in janiex/SimulinkMatlab Matlab/sperling.m, the "2nd power
// integration, 6.67th root" algorithm that the literature compares with the spectral one, e.g. Proc.
// IMechE Part F, doi:10.1177/09544097251358061). The constant 4.42 = 2^{0.15}·100^{0.3}: that algorithm's
// W = (2·∫B²S df in (cm/s²)²)^{1/6.67} written with a_w,rms in m/s². The weighting is applied in the
// frequency domain on the same 0.5–40 Hz band and window (Parseval: a_w,rms² = Σ (B_i a_i)²/2), so it
// is insensitive to leakage and window length. B approximates 0.694·(F/f)^{1/3}, the curve that would
// make both forms identical for sinusoids: for a sinusoid the forms agree within +2 %/−6 % from 0.5
// to 20 Hz (vertical −5 % at 20 Hz, lateral −6 % at 0.5 Hz) and part above 20 Hz (at 40 Hz the
// filter form reads −19 % vertical, −13 % lateral). On broadband signals they differ more, because
// of the spectral form's Δf^{1/20} dependence: on white noise the filter form reads 1.20 × the
// spectral form with 5 s windows and 1.28 × with 18 s windows (suites/analytic/metrics).
// sperling_filter.hpp realizes B as a causal time-domain filter (a third independent path).
#include <cstddef>
#include <vector>

#include "model/metrics/spectrum.hpp"

namespace ttdyn::metrics {

enum class RideDirection { vertical, lateral };

inline constexpr double sperling_f_min_hz = 0.5;
inline constexpr double sperling_f_max_hz = 40.0;

// Frequency correction F(f) of GB 5599; 0 outside 0.5–40 Hz.
double sperling_correction(double f_hz, RideDirection dir);

// W_i of one spectral line (peak amplitude a in m/s² at f in Hz); 0 outside the band.
double sperling_line_index(double a_peak_mps2, double f_hz, RideDirection dir);

// W of one window from its peak amplitude spectrum (value in m/s²).
double sperling_from_spectrum(const Spectrum& amplitude, RideDirection dir);

// |B(f)| of the filter form.
double sperling_filter_weight(double f_hz, RideDirection dir);

// Filter-form W of one window from its peak amplitude spectrum: 4.42·(Σ_band (B_i a_i)²/2)^{0.15}.
double sperling_filter_form_from_spectrum(const Spectrum& amplitude, RideDirection dir);

enum class SperlingMethod { spectral, filter };

struct SperlingOptions {
  double window_s = 5.0;  // GB/T 5599-2019; 18 s as in GB 5599-85
  SperlingMethod method = SperlingMethod::spectral;
};

struct SperlingResult {
  std::vector<double> window_start_s;  // start time of each window, from the first sample
  std::vector<double> window_W;        // W of each window
  double W_max = 0.0;                  // the reported index: maximum over windows
  std::size_t window_samples = 0;      // samples per window (round(window_s / dt))
};

// Sperling index of an acceleration record a (m/s², uniform step dt in s) over consecutive,
// non-overlapping windows of window_s; a tail shorter than a window is not evaluated.
// Throws std::invalid_argument naming the parameter if dt ≤ 0, window_s ≤ 0, or the record is
// shorter than one window.
SperlingResult sperling_index(const std::vector<double>& a_mps2, double dt_s,
                              RideDirection dir, const SperlingOptions& options = {});

}  // namespace ttdyn::metrics
