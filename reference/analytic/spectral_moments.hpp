#pragma once
// Closed forms for checking PSD estimators (docs/model.md §10.9): what a density must integrate to.
// Header-only; independent of model/.
#include <cstddef>
#include <vector>

namespace ttdyn::reference::spectral {

// Sample variance (mean removed, divided by N) — the right-hand side of Parseval's relation
// Σ S_k Δf = mean square of the de-meaned signal.
inline double variance(const std::vector<double>& x) {
  double m = 0.0;
  for (double v : x) m += v;
  m /= static_cast<double>(x.size());
  double s = 0.0;
  for (double v : x) s += (v - m) * (v - m);
  return s / static_cast<double>(x.size());
}

// Mean square of a sinusoid of peak amplitude a: a²/2. A one-sided density carries this much power
// around the sinusoid's frequency.
inline double sinusoid_power(double a_peak) { return 0.5 * a_peak * a_peak; }

// One-sided density level of band-limited white noise of variance σ² sampled with spacing h:
// S = 2 σ² h, flat from 0 to the Nyquist frequency 1/(2h) — unit²/Hz for h in s, unit²·m for h in m.
inline double white_noise_one_sided_density(double sigma2, double spacing) { return 2.0 * sigma2 * spacing; }

// Equivalent noise bandwidth of the periodic Hann window in lines: 1.5. A sinusoid's power a²/2
// appears in the Welch density as a peak of height (a²/2) / (1.5 Δf) when it sits on a line.
inline constexpr double hann_enbw_lines = 1.5;

}  // namespace ttdyn::reference::spectral
