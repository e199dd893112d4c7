#pragma once
// Closed-form Sperling index of pure sinusoids (docs/model.md §10.9), written from the formulas of GB 5599
// (as quoted in docs/model.md §9) independently of model/metrics — a reference must not be produced by the
// model it checks. Header-only.
//
// A sinusoid of PEAK amplitude a [m/s²] at f [Hz] occupies one line of the single-sided peak
// amplitude spectrum, with value a, when the window holds a whole number of its periods. Then
//   spectral form:  W = 3.57 · (a³ · F(f) / f)^{0.1}
//   filter form:    W = 4.42 · (B(f) · a / √2)^{0.3}            (a_w,rms = B·a/√2)
// and several such lines combine by W = (Σ W_i¹⁰)^{0.1}.
#include <cmath>
#include <complex>
#include <numbers>
#include <vector>

namespace ttdyn::reference::sperling {

enum class Branch { vertical, lateral };

// GB 5599 correction factor F(f): each branch written out separately (0.5–40 Hz, else 0).
inline double F_vertical(double f) {
  if (f < 0.5 || f > 40.0) return 0.0;
  if (f <= 5.9) return 0.325 * f * f;  // 0.5–5.9 Hz
  if (f <= 20.0) return 400.0 / (f * f);  // 5.9–20 Hz
  return 1.0;  // 20–40 Hz
}
inline double F_lateral(double f) {
  if (f < 0.5 || f > 40.0) return 0.0;
  if (f <= 5.4) return 0.8 * f * f;  // 0.5–5.4 Hz
  if (f <= 26.0) return 650.0 / (f * f);  // 5.4–26 Hz
  return 1.0;  // 26–40 Hz
}
inline double F(double f, Branch b) { return b == Branch::vertical ? F_vertical(f) : F_lateral(f); }

// Spectral-form W of a sinusoid of peak amplitude a [m/s²] at f [Hz] (integer periods per window).
inline double W_spectral(double a_peak, double f, Branch b) {
  return 3.57 * std::pow(a_peak * a_peak * a_peak * F(f, b) / f, 0.1);
}

// Sperling's weighting B(f) of the filter form (lateral; vertical = lateral / 1.25).
inline double B(double f, Branch b) {
  const double num = 1.911 * f * f + std::pow(0.25 * f * f, 2);
  const double den = std::pow(1.0 - 0.277 * f * f, 2) + std::pow(1.563 * f - 0.0368 * f * f * f, 2);
  const double lat = 0.737 * std::sqrt(num / den);
  return b == Branch::lateral ? lat : lat / 1.25;
}

// Filter-form W of the same sinusoid: its weighted RMS is B(f)·a/√2.
inline double W_filter(double a_peak, double f, Branch b) {
  return 4.42 * std::pow(B(f, b) * a_peak / std::numbers::sqrt2, 0.3);
}

// Combination of several lines' indices: (Σ W_i¹⁰)^{1/10}.
inline double combine(const std::vector<double>& W) {
  double s = 0.0;
  for (double w : W) s += std::pow(w, 10.0);
  return std::pow(s, 0.1);
}

// Leakage of a sinusoid that lies exactly half-way between two DFT lines under a rectangular window
// (many lines in the band, negative-frequency image negligible): the peak amplitudes of the lines at
// offsets ±(m + ½) bins are a·2/(π(2m+1)) (the Dirichlet kernel's magnitude in the large-N limit),
// so Σ A³ = a³ · 2 · (8/π³) · Σ_{m≥0} (2m+1)^{-3} = a³ · (16/π³) · (7/8) ζ(3) = a³ · 14 ζ(3) / π³.
// The spectral form therefore returns (14ζ(3)/π³)^{0.1} = 0.9407 times the closed form when F/f
// is constant across the few lines that carry the cubes.
inline double half_bin_cube_sum_factor() {
  constexpr double zeta3 = 1.2020569031595942;  // Apéry's constant ζ(3)
  return 14.0 * zeta3 / (std::numbers::pi * std::numbers::pi * std::numbers::pi);
}

// The same, exactly for N samples: single-sided peak amplitude 2|X_k|/N of line k (0 < k < N/2) for
// x_n = a·sin(2π k0 n/N + φ), rectangular window, with both the positive- and the negative-frequency
// term, from the geometric sum G(d) = Σ_{n<N} e^{2πi d n/N} = e^{iπd(N−1)/N} sin(πd)/sin(πd/N):
//   X_k = (a/2i)·[e^{iφ} G(k0 − k) − e^{−iφ} G(−k0 − k)].
// Written from the closed-form sum, not from an FFT.
inline double rectangular_window_line_amplitude(double a_peak, double phase, double k0, double k,
                                                double N) {
  auto G = [N](double d) -> std::complex<double> {
    const double s = std::sin(std::numbers::pi * d / N);
    if (std::abs(s) < 1e-15) return {N, 0.0};  // d a multiple of N: every term is 1
    return std::polar(std::sin(std::numbers::pi * d) / s, std::numbers::pi * d * (N - 1.0) / N);
  };
  const std::complex<double> X =
      (a_peak / std::complex<double>(0.0, 2.0)) *
      (std::polar(1.0, phase) * G(k0 - k) - std::polar(1.0, -phase) * G(-k0 - k));
  return 2.0 * std::abs(X) / N;
}

}  // namespace ttdyn::reference::sperling
