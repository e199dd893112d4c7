#pragma once
// Spectra of uniformly sampled signals (docs/model.md §9, V2): the single-sided amplitude spectrum that the
// Sperling index is built on, and Welch's power spectral density for the spectra the report plots.
//
// The abscissa may be time or distance: `spacing` is the sample spacing in the abscissa's unit
// (s, or m for track irregularities and channels recorded against distance), and frequencies come
// out in cycles per that unit (Hz, or cycles/m). Nothing here knows which one it is.
#include <cstddef>
#include <vector>

namespace ttdyn::metrics {

// One-sided spectrum: frequencies f[k] = k / (N_fft · spacing), k = 0 … N_fft/2, and one value per line.
struct Spectrum {
  std::vector<double> f;      // cycles per abscissa unit (Hz for time-sampled signals)
  std::vector<double> value;  // meaning depends on the producer (see below)
};

// Single-sided PEAK amplitude spectrum of x (rectangular window, no mean removal), the convention
// GB 5599 uses for the Sperling index:
//   A[0] = |X_0| / N,  A[k] = 2·|X_k| / N for 0 < k < N/2,  A[N/2] = |X_N/2| / N (N even),
// where X_k = Σ x_n e^{-2πikn/N}. So a sinusoid a·sin(2π f0 t + φ) whose window holds a whole number
// of periods gives exactly one line, at f0, with value a (its peak amplitude, not its RMS).
// With a non-integer number of periods its amplitude leaks into neighbouring lines (rectangular
// window; see sperling.hpp for what that does to W). value is in the unit of x.
// Throws std::invalid_argument if x has fewer than 2 samples or spacing <= 0.
Spectrum amplitude_spectrum(const std::vector<double>& x, double spacing);

// Welch's method (Welch 1967): segments of `segment_samples` samples, overlapping by the fraction
// `overlap` (0 ≤ overlap < 1), each with its mean removed and a periodic Hann window applied; the
// periodograms are averaged. One-sided density with the window's power normalised out:
//   S[k] = c_k · spacing · |Σ w_n x_n e^{-2πikn/L}|² / Σ w_n²,  c_k = 2 except at k = 0 and k = L/2 (1),
// so Σ S[k]·Δf (Δf = 1/(L·spacing)) equals the mean-square of the de-meaned signal (Parseval) up to
// the estimator's variance. Unit: unit(x)² per (cycles per abscissa unit) — unit²/Hz for a time
// signal, unit²·m (= unit² per cycle/m) for a distance signal.
// Segments start at 0, step = round(L·(1 − overlap)) ≥ 1; a tail shorter than a segment is unused.
struct WelchParameters {
  std::size_t segment_samples = 0;  // L, ≥ 8 and ≤ the signal length
  double overlap = 0.5;             // fraction of L shared by consecutive segments
};
// Throws std::invalid_argument naming the parameter when L or overlap is out of range.
Spectrum welch_psd(const std::vector<double>& x, double spacing, const WelchParameters& p);

// Segment length in samples for a segment of `segment_length` abscissa units (e.g. 4 s): rounded to
// the nearest sample, and limited to the signal length so short records still give a spectrum.
std::size_t segment_samples_for(double segment_length, double spacing, std::size_t signal_samples);

// Σ value[k]·Δf over lines with f_lo ≤ f ≤ f_hi: the variance in a band of a PSD (rectangle rule on
// the uniform line grid — exactly Parseval's sum, not an approximation of an integral).
double band_power(const Spectrum& psd, double f_lo, double f_hi);

// A PSD's level over a band as the report's spectral metrics state it (docs/model.md §9, V2): the
// mean and the largest line value over the lines k·Δf in [f_lo, f_hi]. A line within 1e-6·Δf of an
// edge counts as on it, so a band edge written as a multiple of Δf (1 Hz at Δf = 0.25 Hz) keeps
// its line when Δf comes from a sample spacing rounded in a CSV. Unit: that of psd.value.
struct BandLevel {
  double mean = 0.0, peak = 0.0;
  std::size_t lines = 0;
};
// Throws std::invalid_argument when the band holds no line (f_hi < f_lo, or narrower than Δf
// between two lines, or outside the spectrum).
BandLevel band_level(const Spectrum& psd, double f_lo, double f_hi);

}  // namespace ttdyn::metrics
